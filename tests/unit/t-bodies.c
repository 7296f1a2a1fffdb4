/* The set of bodies (lib/bodies.c) and the stepper over it:
 * - one body is the capsule: the set's velocity equals the capsule's bit for bit;
 * - far field: a deformed capsule's term at a distant body at rest (whose own load is
 *   zero) against the force dipole of its load, u_i = -(1/8 pi Ca) d_k G_ij D_jk,
 *   D_jk = int f_j (x - c)_k dS; the next terms fall as 1/D^2 relative to it (the load of
 *   a centrally symmetric shape has no quadrupole), so the difference must fall about 4
 *   times per doubling of the distance D (measured 3.96, 3.99);
 * - symmetry: two spheres placed point-symmetrically about the origin in unbounded shear
 *   stay so (x_2 = -(-1)^n x_1 degree by degree); above the wall, moving both along x
 *   changes nothing but the x positions; swapping the bodies' order swaps the results;
 * - each body's volume kept and each load force-free during the pair's passage. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bodies.h"
#include "sht.h"
#include "status.h"
#include "stepper.h"
#include "tap.h"
#include "surface.h"

enum { P = 8, Q = 16 };

/* Two bodies of degree p (fine degree 2p) with sphere references about c1, c2. */
static shcap_bodies *pair_p(int p, const struct shcap_scene *sc, const double c1[3],
                            const double c2[3], const double a1[3], const double a2[3],
                            double *x);
static const double one[3] = { 1, 1, 1 };

/* Two bodies with sphere references about c1, c2, initial shapes of semi-axes a1, a2. */
static shcap_bodies *pair(const struct shcap_scene *sc, const double c1[3],
                          const double c2[3], const double a1[3], const double a2[3],
                          double *x)
{
	return pair_p(P, sc, c1, c2, a1, a2, x);
}

static shcap_bodies *pair_p(int p, const struct shcap_scene *sc, const double c1[3],
                            const double c2[3], const double a1[3], const double a2[3],
                            double *x)
{
	const size_t nb = 3 * shcap_sht_ncoef(p);
	double *r1 = ellipsoid_coef(p, one, c1), *r2 = ellipsoid_coef(p, one, c2);
	double *x1 = ellipsoid_coef(p, a1, c1), *x2 = ellipsoid_coef(p, a2, c2);
	double *ref = malloc(2 * nb * sizeof *ref);
	shcap_bodies *b;

	memcpy(ref, r1, nb * sizeof *ref), memcpy(ref + nb, r2, nb * sizeof *ref);
	memcpy(x, x1, nb * sizeof *x), memcpy(x + nb, x2, nb * sizeof *x);
	b = shcap_bodies_alloc(2, p, 2 * p, ref, sc);
	free(r1), free(r2), free(x1), free(x2), free(ref);
	return b;
}

/* Step the set from 0 to t1 (imex4, tol 1e-8). */
static int run(shcap_bodies *b, double t1, double *x)
{
	shcap_stepper *st = shcap_stepper_alloc_bodies(b, SHCAP_METHOD_IMEX4, 1e-8, NULL, NULL);
	double t = 0, h = 1e-2;
	int s = st ? shcap_stepper_advance(st, &t, t1, x, &h, NULL) : SHCAP_ENOMEM;

	shcap_stepper_free(st);
	return s;
}

static void one_body(void)
{
	struct shcap_scene sc = { .ca = 0.1, .wall = 1, .lambda = 1 };
	const double c[3] = { 0, 2, 0 }, ax[3] = { 1.2, 0.9, 0.95 };
	double *ref = ellipsoid_coef(P, one, c), *x = ellipsoid_coef(P, ax, c);
	const size_t nb = 3 * shcap_sht_ncoef(P);
	double *u1 = malloc(nb * sizeof *u1), *u2 = malloc(nb * sizeof *u2);
	shcap_capsule *cap = shcap_capsule_alloc(P, Q, ref, &sc);
	shcap_bodies *b = shcap_bodies_alloc(1, P, Q, ref, &sc);
	int s = !cap || !b || shcap_capsule_motion(cap, 0.3, x, u1) ||
	        shcap_bodies_motion(b, 0.3, x, u2);

	ok(!s && !memcmp(u1, u2, nb * sizeof *u1), "one body: the set's motion is the "
	   "capsule's, bit for bit");
	ok(!strcmp(shcap_bodies_terms(b), shcap_capsule_terms(cap)), "one body: the terms "
	   "are the capsule's (%s)", shcap_bodies_terms(b));
	shcap_capsule_free(cap);
	shcap_bodies_free(b);
	free(ref), free(x), free(u1), free(u2);
}

/* The far field of body 1's load at body 2's centre, relative difference. */
static double far_field(double D)
{
	struct shcap_scene sc = { .ca = 1, .wall = 0, .lambda = 1, .flow = SHCAP_FLOW_NONE };
	const double c1[3] = { 0.1, 0.2, -0.1 }, ax[3] = { 1.2, 0.9, 0.95 };
	const double e[3] = { 0.6, 0.64, 0.48 }, c2[3] = { c1[0] + D * e[0], c1[1] + D * e[1],
	                                                  c1[2] + D * e[2] };
	const size_t ncp = shcap_sht_ncoef(P), nb = 3 * ncp, ncq = shcap_sht_ncoef(Q);
	double *x = malloc(2 * nb * sizeof *x), *u = malloc(2 * nb * sizeof *u);
	shcap_bodies *b = pair(&sc, c1, c2, ax, one, x);
	struct shcap_capsule_load L;
	shcap_sht *sq = shcap_sht_alloc(Q);
	double Dm[3][3] = { { 0 } }, uf[3] = { 0 }, r[3], rr, err = 0, big = 0, *g, cen[3];
	int nlon = shcap_sht_nlon(sq);

	if (!b || shcap_bodies_velocity(b, 0, x, u) ||
	    shcap_capsule_last_load(shcap_bodies_capsule(b, 0), &L))
		return INFINITY;
	g = malloc(L.nq * sizeof *g);
	for (int k = 0; k < 3; k++)
		cen[k] = x[k * ncp] * 0.5 / sqrt(M_PI);
	for (int j = 0; j < 3; j++) { /* D_jk = sum g_j (X - c)_k w */
		shcap_sht_synthesise(sq, L.g_coef + j * ncq, g);
		for (size_t i = 0; i < L.nq; i++)
			for (int k = 0; k < 3; k++)
				Dm[j][k] += g[i] * (L.x[k * L.nq + i] - cen[k]) *
				            shcap_sht_area_weight(sq, (int)(i / nlon));
	}
	for (int k = 0; k < 3; k++)
		r[k] = c2[k] - cen[k];
	rr = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			for (int k = 0; k < 3; k++) {
				double dG = ((i == k) * r[j] + (j == k) * r[i] - (i == j) * r[k]) /
				            (rr * rr * rr) - 3 * r[i] * r[j] * r[k] / pow(rr, 5);
				uf[i] -= dG * Dm[j][k] / (8 * M_PI * sc.ca);
			}
	for (int k = 0; k < 3; k++) { /* body 2's mean velocity over its parameter sphere */
		double um = u[nb + k * ncp] * 0.5 / sqrt(M_PI);
		err += (um - uf[k]) * (um - uf[k]), big += uf[k] * uf[k];
	}
	shcap_bodies_free(b);
	shcap_sht_free(sq);
	free(x), free(u), free(g);
	return sqrt(err / big);
}

static void symmetry(void)
{
	struct shcap_scene sc = { .ca = 0.2, .wall = 0, .lambda = 1 };
	const double c1[3] = { -1.4, 0.3, 0.2 }, c2[3] = { 1.4, -0.3, -0.2 };
	const size_t ncp = shcap_sht_ncoef(P), nb = 3 * ncp;
	double *x = malloc(2 * nb * sizeof *x), v0[2];
	shcap_bodies *b = pair(&sc, c1, c2, one, one, x);
	int s = !b;

	for (int i = 0; i < 2 && !s; i++)
		v0[i] = shcap_capsule_volume(shcap_bodies_capsule(b, i), x + nb * i);
	if (!s)
		s = run(b, 1, x);
	ok(!s, "the point-symmetric pair in unbounded shear runs to t = 1 (%s)",
	   s ? shcap_errmsg() : "ok");
	/* measured 9.9e-14 (round-off over 1 time unit): the grids and rules are symmetric */
	double e = s ? INFINITY : point_asymmetry(P, x);
	ok(e < 1e-12, "and stays point-symmetric about the origin: %.2e", e);
	for (int i = 0; i < 2 && !s; i++) {
		double v = shcap_capsule_volume(shcap_bodies_capsule(b, i), x + nb * i), F[3];
		shcap_capsule_load_force(shcap_bodies_capsule(b, i), F);
		ok(fabs(v / v0[i] - 1) < 1e-5, "body %d keeps its volume: drift %.2e", i + 1,
		   v / v0[i] - 1);
		/* measured 2.8e-8: the membrane load's quadrature at q 16 */
		ok(sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]) < 2e-7, "body %d's load is "
		   "force-free: |F| = %.2e", i + 1, sqrt(F[0] * F[0] + F[1] * F[1] + F[2] * F[2]));
	}
	shcap_bodies_free(b);
	free(x);
}

/* The pair above the wall in shear from t = 0 to 0.5, centres shifted by dx along x,
 * the bodies in the given order. */
static int wall_pair(double dx, int swap, double *x)
{
	struct shcap_scene sc = { .ca = 0.2, .wall = 1, .lambda = 1 };
	double c1[3] = { -1.25 + dx, 1.5, 0 }, c2[3] = { 1.25 + dx, 2.1, 0.1 };
	const double a1[3] = { 1.1, 0.9, 1.0 }, a2[3] = { 1, 1, 1 };
	shcap_bodies *b = swap ? pair(&sc, c2, c1, a2, a1, x) : pair(&sc, c1, c2, a1, a2, x);
	int s = b ? run(b, 0.5, x) : SHCAP_ENOMEM;

	shcap_bodies_free(b);
	return s;
}

static void translation_and_swap(void)
{
	const size_t ncp = shcap_sht_ncoef(P), nb = 3 * ncp;
	double *x = malloc(6 * nb * sizeof *x), *y = x + 2 * nb, *z = y + 2 * nb, et = 0, es = 0;
	int s = wall_pair(0, 0, x) || wall_pair(0.75, 0, y) || wall_pair(0, 1, z);

	ok(!s, "the pair above the wall runs three ways (%s)", s ? shcap_errmsg() : "ok");
	for (size_t i = 0; i < 2 * nb && !s; i++) {
		double shift = i % nb == 0 ? 0.75 * 2 * sqrt(M_PI) : 0; /* x's degree 0 */
		et = fmax(et, fabs(y[i] - x[i] - shift));
		es = fmax(es, fabs(z[(i + nb) % (2 * nb)] - x[i]));
	}
	/* measured: translation 2e-13 (the positions' round-off), swap 0 */
	ok(!s && et < 1e-11, "moving both bodies 0.75 a along the wall moves them and changes "
	   "nothing else: %.2e", et);
	ok(!s && es < 1e-13, "swapping the bodies swaps the results: %.2e", es);
	free(x);
}

/* The relative velocity of two stretched capsules 0.05 a apart without flow at degree
 * p: how well p resolves the loads facing each other across the film. */
static int close_pass(int p, double dv[3])
{
	struct shcap_scene sc = { .ca = 1, .wall = 0, .lambda = 1, .flow = SHCAP_FLOW_NONE };
	const double a1[3] = { 1.15, 0.9, 0.95 }, a2[3] = { 0.95, 1.1, 1.0 };
	const double c1[3] = { 0 }, c2[3] = { 1.15 + 0.95 + 0.05, 0, 0.02 };
	const size_t ncp = shcap_sht_ncoef(p), nb = 3 * ncp;
	double *x = malloc(2 * nb * sizeof *x), *u = malloc(2 * nb * sizeof *u);
	shcap_bodies *b = pair_p(p, &sc, c1, c2, a1, a2, x);
	int s = b ? shcap_bodies_velocity(b, 0, x, u) : SHCAP_ENOMEM;

	for (int k = 0; k < 3; k++)
		dv[k] = (u[nb + k * ncp] - u[k * ncp]) * 0.5 / sqrt(M_PI);
	shcap_bodies_free(b);
	free(x), free(u);
	return s;
}

static void close_pass_in_p(void)
{
	const int ps[] = { 6, 8, 12, 16 };
	double dv[4][3], e[3];
	int s = 0;

	for (int i = 0; i < 4; i++)
		s |= close_pass(ps[i], dv[i]);
	for (int i = 0; i < 3; i++) {
		double d = 0, n = 0;
		for (int k = 0; k < 3; k++)
			d += pow(dv[i][k] - dv[3][k], 2), n += pow(dv[3][k], 2);
		e[i] = sqrt(d / n);
		printf("# close pass (gap 0.05 a, no flow), p %d: relative velocity (%.6f, %.6f, "
		       "%.6f), %.2e off p 16's\n", ps[i], dv[i][0], dv[i][1], dv[i][2], e[i]);
	}
	/* measured against p 24 (too slow for make check): 4.4e-4, 2.5e-5, 1.3e-6 at p 8,
	 * 12, 16; against p 16 see the lines above */
	ok(!s && e[1] < e[0] / 3 && e[2] < e[1] / 3 && e[2] < 1e-4, "a close pass converges "
	   "in p: the relative velocity %.1e, %.1e, %.1e off p 16's at p 6, 8, 12", e[0],
	   e[1], e[2]);
}

int main(void)
{
	double e[3];

	one_body();
	/* measured 0.53, 0.134, 0.034 at D = 10, 20, 40: the octupole of this load is large
	 * beside its dipole (its tension nearly isotropic), (R/D)^2 times about 50 */
	for (int i = 0; i < 3; i++) {
		e[i] = far_field(10 << i);
		printf("# far field at D = %d: relative difference %.3e\n", 10 << i, e[i]);
	}
	ok(e[2] < 0.06, "far field: the term of a deformed capsule at D = 40 a is its load's "
	   "force dipole to %.2e", e[2]);
	ok(e[0] / e[1] > 3.5 && e[1] / e[2] > 3.5, "and the difference falls like 1/D^2: "
	   "%.2e, %.2e, %.2e at D = 10, 20, 40", e[0], e[1], e[2]);
	symmetry();
	translation_and_swap();
	close_pass_in_p();
	return done_testing();
}
