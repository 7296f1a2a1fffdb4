/* The pair term (lib/pairs.c): the velocity one body's load induces at another's nodes,
 * against the gap between the two surfaces.
 * - Exact: the uniform force density f0 on a sphere of radius a induces outside
 *       int G0 . f0 dS = 4 pi a^2 [(I/r + r r/r^3) + (a^2/3)(I/r^3 - 3 r r/r^5)] . f0,
 *   the flow of the translating rigid sphere (Stokes' drag density); targets on a second
 *   sphere at gaps 2 down to 0.01 a, at p 12 (q 24), the goal: relative error
 *   <= 1e-5 at gaps >= 0.1 a and <= 1e-4 down to 0.02 a.
 * - A deformed capsule's real load above the wall: the automatic rule (plain sums at
 *   degree q, 2q, 4q where accurate, near-singular closer) against the near-singular
 *   rule at every target, which t-nearsing holds to 1e-8 on Lorentz's identity.
 * - The signed gap: two spheres' exact gap within the targets' grid resolution; a
 *   target inside the source is refused. */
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

/* A sphere of radius a about c on the grid of sht, point-major (pm) or component-major. */
static double *sphere_grid(shcap_sht *sht, double a, const double c[3], int pm)
{
	const int nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht);
	const size_t n = shcap_sht_npoints(sht);
	const double *ct = shcap_sht_cos_theta(sht), *stt = shcap_sht_sin_theta(sht);
	double *x = malloc(3 * n * sizeof *x);

	for (int j = 0; j < nlat; j++)
		for (int k = 0; k < nlon; k++) {
			size_t i = (size_t)j * nlon + k;
			double f = shcap_sht_phi(sht, k), e[3] = { stt[j] * cos(f), stt[j] * sin(f), ct[j] };
			for (int d = 0; d < 3; d++) {
				if (pm)
					x[3 * i + d] = c[d] + a * e[d];
				else
					x[d * n + i] = c[d] + a * e[d];
			}
		}
	return x;
}

static void translating_exact(const double x[3], const double f0[3], double u[3])
{
	double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2], r = sqrt(r2);
	double rf = x[0] * f0[0] + x[1] * f0[1] + x[2] * f0[2];

	for (int i = 0; i < 3; i++)
		u[i] = 4 * M_PI * (f0[i] / r + x[i] * rf / (r * r2) +
		                   (f0[i] / (r * r2) - 3 * x[i] * rf / (r2 * r2 * r)) / 3);
}

/* Worst relative error over the targets of a unit sphere at the gap from the unit
 * sphere at the origin carrying f0; *near the targets that took the near-singular rule. */
static double translating(int p, int q, double tol, double gap, long *near)
{
	const double f0[3] = { 0.3, -1, 0.5 }, c0[3] = { 0 }, c1[3] = { 2 + gap, 0.1, 0 };
	shcap_sht *sq = shcap_sht_alloc(q), *st = shcap_sht_alloc(p + 1);
	shcap_pairs *pp = shcap_pairs_alloc(p, q, 0, tol);
	const size_t nq = shcap_sht_npoints(sq), nt = shcap_sht_npoints(st);
	const size_t ncq = shcap_sht_ncoef(q);
	double *X = sphere_grid(sq, 1, c0, 0), *xt = sphere_grid(st, 1, c1, 1);
	double *xc = ellipsoid_coef(p, (double[3]){ 1, 1, 1 }, c0), *g = calloc(3 * ncq, sizeof *g);
	double *u = calloc(3 * nt, sizeof *u), err = 0, big = 0, gmin;
	struct shcap_capsule_load load = { q, nq, X, X, g };
	long counts[SHCAP_PAIRS_RULES_MAX];

	for (int k = 0; k < 3; k++)
		g[k * ncq] = f0[k] * 2 * sqrt(M_PI); /* f0 = f0 2 sqrt(pi) Y_00 */
	if (shcap_pairs_bind(pp, xc, &load) || shcap_pairs_add(pp, nt, xt, 1, u, &gmin))
		err = INFINITY;
	for (size_t t = 0; t < nt && isfinite(err); t++) {
		double ue[3], d = 0;
		translating_exact(xt + 3 * t, f0, ue);
		for (int k = 0; k < 3; k++)
			d += (u[3 * t + k] - ue[k]) * (u[3 * t + k] - ue[k]);
		err = fmax(err, sqrt(d));
		big = fmax(big, sqrt(ue[0] * ue[0] + ue[1] * ue[1] + ue[2] * ue[2]));
	}
	shcap_pairs_counts(pp, counts);
	*near = counts[shcap_pairs_rules(pp) - 1];
	shcap_pairs_free(pp);
	shcap_sht_free(sq);
	shcap_sht_free(st);
	free(X), free(xt), free(xc), free(g), free(u);
	return err / big;
}

/* "degree:targets ..." of the rules used, 0 the near-singular rule. */
static void rules_text(const shcap_pairs *pp, char *buf, size_t len)
{
	long c[SHCAP_PAIRS_RULES_MAX];
	size_t k = 0;

	shcap_pairs_counts(pp, c);
	buf[0] = 0;
	for (int l = 0; l < shcap_pairs_rules(pp) && k < len; l++)
		if (c[l])
			k += snprintf(buf + k, len - k, " %d:%ld", shcap_pairs_rule_degree(pp, l), c[l]);
}

/* The automatic rule against the near-singular one at every target, for the load of a
 * stretched capsule above the wall and targets on an ellipsoid at the gap beside it. */
static double against_near(int p, int q, double gap, char *rules, size_t len)
{
	const double ax[3] = { 1.25, 0.9, 0.95 }, c0[3] = { 0, 1.6, 0 };
	const double ay[3] = { 1.1, 0.85, 1.05 }, c1[3] = { 1.25 + 1.1 + gap, 1.7, 0.05 };
	struct shcap_scene scene = { .ca = 0.1, .wall = 1, .lambda = 1 };
	double *ref = ellipsoid_coef(p, (double[3]){ 1, 1, 1 }, c0), *x = ellipsoid_coef(p, ax, c0);
	double *y = ellipsoid_coef(p + 1, ay, c1), *xt, *u = NULL, *ur = NULL, err = 0, big = 0;
	shcap_capsule *cap = shcap_capsule_alloc(p, q, ref, &scene);
	shcap_pairs *pp = shcap_pairs_alloc(p, q, 1, 1e-6), *pr = shcap_pairs_alloc(p, q, 1, 1e-6);
	shcap_sht *st = shcap_sht_alloc(p + 1);
	const size_t nt = shcap_sht_npoints(st), nct = shcap_sht_ncoef(p + 1);
	double *v = malloc(3 * shcap_sht_ncoef(p) * sizeof *v), *grid = malloc(nt * sizeof *grid);
	struct shcap_capsule_load load;

	xt = malloc(3 * nt * sizeof *xt);
	u = calloc(3 * nt, sizeof *u), ur = calloc(3 * nt, sizeof *ur);
	for (int k = 0; k < 3; k++) { /* the targets: the ellipsoid on the degree p + 1 grid */
		shcap_sht_synthesise(st, y + k * nct, grid);
		for (size_t t = 0; t < nt; t++)
			xt[3 * t + k] = grid[t];
	}
	if (!cap || shcap_capsule_velocity(cap, 0, x, v) || shcap_capsule_last_load(cap, &load) ||
	    shcap_pairs_bind(pp, x, &load) || shcap_pairs_bind(pr, x, &load) ||
	    shcap_pairs_set_rule(pr, shcap_pairs_rules(pr) - 1) || shcap_pairs_add(pp, nt, xt, 1, u, NULL) ||
	    shcap_pairs_add(pr, nt, xt, 1, ur, NULL))
		err = INFINITY;
	for (size_t t = 0; t < 3 * nt && isfinite(err); t++) {
		err = fmax(err, fabs(u[t] - ur[t]));
		big = fmax(big, fabs(ur[t]));
	}
	rules_text(pp, rules, len);
	shcap_capsule_free(cap);
	shcap_pairs_free(pp), shcap_pairs_free(pr);
	shcap_sht_free(st);
	free(ref), free(x), free(y), free(xt), free(u), free(ur), free(v), free(grid);
	return err / big;
}

/* The smallest signed gap the targets of a sphere at centre distance 2 + gap see. */
static int sphere_gap(int p, int q, double gap, double *seen)
{
	const double c0[3] = { 0 }, c1[3] = { 0.6 * (2 + gap), 0.8 * (2 + gap), 0 };
	shcap_sht *sq = shcap_sht_alloc(q), *st = shcap_sht_alloc(p + 1);
	shcap_pairs *pp = shcap_pairs_alloc(p, q, 0, 1e-6);
	const size_t nq = shcap_sht_npoints(sq), nt = shcap_sht_npoints(st);
	const size_t ncq = shcap_sht_ncoef(q);
	double *X = sphere_grid(sq, 1, c0, 0), *xt = sphere_grid(st, 1, c1, 1);
	double *xc = ellipsoid_coef(p, (double[3]){ 1, 1, 1 }, c0), *g = calloc(3 * ncq, sizeof *g);
	double *u = calloc(3 * nt, sizeof *u);
	struct shcap_capsule_load load = { q, nq, X, X, g };
	int s;

	s = shcap_pairs_bind(pp, xc, &load);
	if (!s)
		s = shcap_pairs_add(pp, nt, xt, 1, u, seen);
	shcap_pairs_free(pp);
	shcap_sht_free(sq), shcap_sht_free(st);
	free(X), free(xt), free(xc), free(g), free(u);
	return s;
}

int main(void)
{
	const double gaps[] = { 2, 1, 0.5, 0.2, 0.1, 0.05, 0.02, 0.01 };
	const int ng = (int)(sizeof gaps / sizeof *gaps);

	/* measured at p 12, q 24, tol 1e-6: 1.3e-9 at gap 2, 3e-7 to 7.3e-7 at 1 to 0.01
	 * (each rule as accurate as asked); the bound 2 tol, and the goal */
	for (int i = 0; i < ng; i++) {
		long near;
		double e = translating(12, 24, 1e-6, gaps[i], &near);
		printf("# translating sphere, p 12 q 24 tol 1e-6, gap %5.2f: relative error %.2e, "
		       "%ld near-singular targets\n", gaps[i], e, near);
		ok(e < 2e-6 && e < (gaps[i] >= 0.1 ? 1e-5 : 1e-4), "translating sphere at gap "
		   "%g a: error %.2e within twice the tolerance 1e-6", gaps[i], e);
	}
	/* the default tolerance of shcap-step (--quad-tol 1e-5), the goal */
	for (int i = 3; i < ng; i += 2) {
		long near;
		double e = translating(12, 24, 1e-5, gaps[i], &near);
		ok(e < (gaps[i] >= 0.1 ? 1e-5 : 1e-4), "tolerance 1e-5, gap %g a: error %.2e "
		   "within the goal (1e-5 from 0.1 a, 1e-4 to 0.02 a)", gaps[i], e);
	}
	for (int i = 1; i < ng; i += 2) {
		char c[200];
		double e = against_near(12, 24, gaps[i], c, sizeof c);
		printf("# capsule load, wall, gap %5.2f: automatic against near-singular %.2e "
		       "(targets by degree, 0 near-singular:%s)\n", gaps[i], e, c);
		/* measured 1.4e-7 to 3.8e-7 */
		ok(e < 2e-6, "capsule load above the wall at gap %g a: the plain sums agree "
		   "with the near-singular rule to %.2e (tolerance 1e-6)", gaps[i], e);
	}
	for (int i = 2; i < ng; i += 2) {
		double seen = 0;
		int s = sphere_gap(12, 24, gaps[i], &seen);
		/* within two node spacings (2 pi/25 = 0.25 a) the nearest point, above the gap
		 * by the targets' grid resolution (a node 0.11 a off the line of centres sees
		 * 0.012 a more: measured 0.0324 at 0.02); beyond, a lower bound less half a
		 * spacing (0.4565 at 0.5) */
		double lo = gaps[i] < 0.25 ? gaps[i] - 1e-12 : gaps[i] - 0.5 * M_PI / 25;
		ok(!s && seen >= lo && seen < gaps[i] + 0.02,
		   "two spheres at gap %g a: the targets see %.4g", gaps[i], seen);
	}
	{
		double seen = 0;
		int s = sphere_gap(12, 24, -0.05, &seen);
		ok(s == SHCAP_EUNSTABLE && seen < 0, "overlapping spheres refused (gap seen %.3g): %s",
		   seen, shcap_errmsg());
	}
	return done_testing();
}
