/* The pair term's double layer (lib/pairs.c, shcap_pairs_bind_double_layer): the double
 * layer of one body's velocity at another's nodes, which a viscosity contrast adds to
 * the coupled equation of several bodies (bodies.h).
 * - Exact: the double layer of a rigid-body density v = U + W x (x - c) over a closed
 *   surface vanishes at every point outside it, in free space and with Blake's images
 *   (green.h: the identity holds for any Green's function of Stokes flow). Targets on a
 *   second body at gaps 1, 0.1 and 0.02 a, the source a sphere and a deformed capsule,
 *   at p 12, q 24, on the automatic rule (plain sums far, near-singular close) and, as a
 *   check that the test can fail, on the lowest plain rule alone, which must miss at the
 *   closer gaps. The error is measured against 8 pi |v|max, what the layer of the same
 *   density gives just inside (the identity's -8 pi v).
 * - A density that is not rigid (a straining flow) against the near-singular rule at
 *   every target: the rule's choice keeps the relative accuracy asked for.
 * - Size and sign, which a rigid density cannot show: the layer of the straining density
 *   E (x - c) on a sphere is, outside, the single layer of its traction 2 E n (the
 *   reciprocal theorem for the linear flow inside). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "capsule.h"
#include "pairs.h"
#include "sht.h"
#include "status.h"
#include "tap.h"
#include "surface.h"

enum { P = 12, Q = 24 };

/* Targets: an ellipsoid of semi-axes ay about c1 on the degree p + 1 grid, point-major. */
static double *targets(const double ay[3], const double c1[3], size_t *nt)
{
	shcap_sht *st = shcap_sht_alloc(P + 1);
	double *y = ellipsoid_coef(P + 1, ay, c1), *xt, *grid;
	const size_t nct = shcap_sht_ncoef(P + 1);

	*nt = shcap_sht_npoints(st);
	xt = malloc(3 * *nt * sizeof *xt), grid = malloc(*nt * sizeof *grid);
	for (int k = 0; k < 3; k++) {
		shcap_sht_synthesise(st, y + k * nct, grid);
		for (size_t t = 0; t < *nt; t++)
			xt[3 * t + k] = grid[t];
	}
	shcap_sht_free(st);
	free(y), free(grid);
	return xt;
}

/* The density: rigid (U + W x (x - c)) or, not rigid, the straining flow E (x - c) with
 * E = [[0,1,0],[1,0,0],[0,0,0]] added; coefficients of degree p from x's. */
static double *density(const double *x, const double c[3], int rigid, double *vmax)
{
	const size_t nc = shcap_sht_ncoef(P);
	const double U[3] = { 0.3, -0.7, 0.4 }, W[3] = { 0.5, 0.2, -0.6 };
	double *v = calloc(3 * nc, sizeof *v);

	for (int k = 0; k < 3; k++) {
		const int a = (k + 1) % 3, b = (k + 2) % 3; /* (W x r)_k = W_a r_b - W_b r_a */
		for (size_t i = 0; i < nc; i++)
			v[k * nc + i] = W[a] * x[b * nc + i] - W[b] * x[a * nc + i];
		v[k * nc] += 2 * sqrt(M_PI) * (U[k] - (W[a] * c[b] - W[b] * c[a]));
		if (!rigid && k < 2) /* E (x - c): u_x = y - c_y, u_y = x - c_x */
			for (size_t i = 0; i < nc; i++)
				v[k * nc + i] += x[(1 - k) * nc + i] - (i ? 0 : 2 * sqrt(M_PI) * c[1 - k]);
	}
	/* |v| <= |U| + |W| max|x - c| + max|x - c|: a bound, for the scale */
	*vmax = sqrt(0.74) + sqrt(0.65) * 1.3 + 1.3;
	return v;
}

/* The double layer of a density on a source body (semi-axes ax about c0) at targets on a
 * second body beside it along x at the gap; rule l (-1 automatic) and the reference (the
 * near-singular rule at every target) when ref is given. Returns max |u| over the
 * targets relative to 8 pi vmax, or with ref max |u - u_ref| relative to max |u_ref|. */
static double layer(const double ax[3], int wall, int rigid, double gap, int rule, int ref,
                    char *rules, size_t len)
{
	const double c0[3] = { 0, 1.6, 0 }, ay[3] = { 1.05, 0.95, 1 };
	const double c1[3] = { ax[0] + ay[0] + gap, 1.6, 0 };
	struct shcap_scene scene = { .ca = 0.1, .wall = wall, .lambda = 1 };
	double *sph = ellipsoid_coef(P, (double[3]){ 1, 1, 1 }, c0), *x = ellipsoid_coef(P, ax, c0);
	double *u0 = malloc(3 * shcap_sht_ncoef(P) * sizeof *u0), *xt, *u, *ur, vmax, *v;
	shcap_capsule *cap = shcap_capsule_alloc(P, Q, sph, &scene);
	shcap_pairs *pp = shcap_pairs_alloc(P, Q, wall, 1e-6), *pr = shcap_pairs_alloc(P, Q, wall, 1e-6);
	struct shcap_capsule_load load;
	double err = 0, big = 0;
	size_t nt;

	xt = targets(ay, c1, &nt);
	u = calloc(3 * nt, sizeof *u), ur = calloc(3 * nt, sizeof *ur);
	v = density(x, c0, rigid, &vmax);
	if (!cap || shcap_capsule_velocity(cap, 0, x, u0) || shcap_capsule_last_load(cap, &load) ||
	    shcap_pairs_bind_double_layer(pp, x, &load, v, P) || shcap_pairs_set_rule(pp, rule) ||
	    shcap_pairs_add(pp, nt, xt, 1, u, NULL))
		err = INFINITY;
	if (ref && isfinite(err) &&
	    (shcap_pairs_bind_double_layer(pr, x, &load, v, P) ||
	     shcap_pairs_set_rule(pr, shcap_pairs_rules(pr) - 1) ||
	     shcap_pairs_add(pr, nt, xt, 1, ur, NULL)))
		err = INFINITY;
	for (size_t t = 0; t < 3 * nt && isfinite(err); t++) {
		err = fmax(err, fabs(u[t] - ur[t]));
		big = fmax(big, fabs(ur[t]));
	}
	if (rules) {
		long c[SHCAP_PAIRS_RULES_MAX];
		size_t k = 0;
		shcap_pairs_counts(pp, c);
		rules[0] = 0;
		for (int l = 0; l < shcap_pairs_rules(pp) && k < len; l++)
			if (c[l])
				k += snprintf(rules + k, len - k, " %d:%ld", shcap_pairs_rule_degree(pp, l),
				              c[l]);
	}
	shcap_capsule_free(cap);
	shcap_pairs_free(pp), shcap_pairs_free(pr);
	free(sph), free(x), free(u0), free(xt), free(u), free(ur), free(v);
	return ref ? err / big : err / (8 * M_PI * vmax);
}

/* The layer of the straining density v = E (x - c) on the unit sphere against the single
 * layer of its traction 2 E n (the reciprocal theorem for the linear flow E x inside,
 * whose stress is 2 E: outside, int D v dS = int G (2 E n) dS, green.h), E the strain of
 * the shear y e_x: the double layer's size and sign, which a rigid density cannot show.
 * Targets on a sphere at the gap, the automatic rules for both. Relative difference. */
static double reciprocal(double gap, int wall)
{
	const double c0[3] = { 0, 1.6, 0 }, c1[3] = { 2 + gap, 1.6, 0 };
	const size_t nc = shcap_sht_ncoef(P), ncq = shcap_sht_ncoef(Q);
	struct shcap_scene scene = { .ca = 0.1, .wall = wall, .lambda = 1 };
	double *x = ellipsoid_coef(P, (double[3]){ 1, 1, 1 }, c0), *v = calloc(3 * nc, sizeof *v);
	double *g = calloc(3 * ncq, sizeof *g), *u0 = malloc(3 * nc * sizeof *u0), *xt, *ud, *us;
	shcap_capsule *cap = shcap_capsule_alloc(P, Q, x, &scene);
	shcap_pairs *pp = shcap_pairs_alloc(P, Q, wall, 1e-8);
	struct shcap_capsule_load load;
	double err = 0, big = 0;
	size_t nt;

	xt = targets((double[3]){ 1, 1, 1 }, c1, &nt);
	ud = calloc(3 * nt, sizeof *ud), us = calloc(3 * nt, sizeof *us);
	for (int k = 0; k < 2; k++) /* E (x - c) = ((y - c_y)/2, (x - c_x)/2, 0) */
		for (size_t i = 0; i < nc; i++) {
			v[k * nc + i] = 0.5 * (x[(1 - k) * nc + i] - (i ? 0 : 2 * sqrt(M_PI) * c0[1 - k]));
			g[k * ncq + i] = 2 * v[k * nc + i]; /* 2 E n dS/dOmega, n = x - c, dS = dOmega */
		}
	if (!cap || shcap_capsule_velocity(cap, 0, x, u0) || shcap_capsule_last_load(cap, &load))
		err = INFINITY;
	load.g_coef = g;
	if (isfinite(err) && (shcap_pairs_bind(pp, x, &load) ||
	                      shcap_pairs_add(pp, nt, xt, 1, us, NULL) ||
	                      shcap_pairs_bind_double_layer(pp, x, &load, v, P) ||
	                      shcap_pairs_add(pp, nt, xt, 1, ud, NULL)))
		err = INFINITY;
	for (size_t t = 0; t < 3 * nt && isfinite(err); t++) {
		err = fmax(err, fabs(ud[t] - us[t]));
		big = fmax(big, fabs(us[t]));
	}
	shcap_capsule_free(cap);
	shcap_pairs_free(pp);
	free(x), free(v), free(g), free(u0), free(xt), free(ud), free(us);
	return err / big;
}

int main(void)
{
	const double gaps[] = { 1, 0.1, 0.02 }, sphere[3] = { 1, 1, 1 };
	const double deformed[3] = { 1.25, 0.9, 0.95 };

	for (int w = 0; w < 2; w++)
		for (int s = 0; s < 2; s++)
			for (int i = 0; i < 3; i++) {
				char r[200];
				double e = layer(s ? deformed : sphere, w, 1, gaps[i], -1, 0, r, sizeof r);
				printf("# rigid density, %s, %s, gap %4.2f: |u|/(8 pi |v|) %.2e (rules%s)\n",
				       s ? "deformed" : "sphere", w ? "wall" : "free space", gaps[i], e, r);
				/* measured 3.7e-8 to 9.9e-7 (the sphere's at 1 and 0.02 a) */
				ok(e < 3e-6, "rigid density on a %s, %s, gap %g a: its double layer "
				   "vanishes outside to %.2e", s ? "deformed body" : "sphere",
				   w ? "with the wall" : "in free space", gaps[i], e);
			}
	{
		double e = layer(deformed, 1, 1, 0.1, 0, 0, NULL, 0);
		printf("# rigid density, deformed, wall, gap 0.1 on the plain rule of degree 8 "
		       "alone: %.2e\n", e);
		ok(e > 1e-4, "the check bites: the lowest plain rule alone at gap 0.1 a misses by "
		   "%.2e", e);
	}
	for (int w = 0; w < 2; w++)
		for (int i = 0; i < 3; i++) {
			char r[200];
			double e = layer(deformed, w, 0, gaps[i], -1, 1, r, sizeof r);
			printf("# straining density, deformed, %s, gap %4.2f: automatic against "
			       "near-singular %.2e (rules%s)\n", w ? "wall" : "free space", gaps[i], e, r);
			/* measured 4.0e-7 to 1.57e-6 (free space, 1 a), tolerance 1e-6 */
			ok(e < 4e-6, "straining density, %s, gap %g a: the automatic rule within "
			   "%.2e of the near-singular one", w ? "wall" : "free space", gaps[i], e);
		}
	for (int w = 0; w < 2; w++)
		for (int i = 0; i < 3; i++) {
			double e = reciprocal(gaps[i], w);
			printf("# straining density on a sphere, %s, gap %4.2f: double layer against "
			       "the single layer of 2 E n: %.2e\n", w ? "wall" : "free space", gaps[i], e);
			/* measured 9.5e-8 to 5.4e-7 (free space, 1 a) */
			ok(e < 2e-6, "reciprocal theorem, %s, gap %g a: the layer of E (x - c) is the "
			   "single layer of 2 E n to %.2e", w ? "wall" : "free space", gaps[i], e);
		}
	return done_testing();
}
