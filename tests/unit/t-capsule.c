/* The right-hand side's quadrature degrees (capsule.c): four rungs from 5/8 of the fine
 * degree up to it, never below the target degree p + 1; a smooth capsule is integrated
 * on a lower rung with an error below the tolerance, a rough one, or one so close to the
 * wall that its image quadrature needs the finest grids, on the top rung, and
 * tolerance 0 always takes the top. A mesh without upsampling (fine degree q = p, below
 * the targets' p + 1) gives the velocity of an upsampled one to its aliasing error (it
 * read the load off the wrong grid before). The volume of two ellipsoids against
 * (4π/3) abc. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "capsule.h"
#include "sht.h"
#include "status.h"
#include "tap.h"

/* An ellipsoid of semi-axes (1.2, 0.9, 1/1.08) centred at height h, plus amp times
 * Y_p^1 in its x component (a ripple at the top degree). */
static void shape(int p, double h, double amp, double *x)
{
	size_t nc = shcap_sht_ncoef(p);
	double s = sqrt(4 * M_PI / 3);

	memset(x, 0, 3 * nc * sizeof *x);
	x[shcap_sht_index(1, 1)] = 1.2 * s;
	x[nc + shcap_sht_index(1, -1)] = 0.9 * s;
	x[2 * nc + shcap_sht_index(1, 0)] = s / 1.08;
	x[nc] = h * sqrt(4 * M_PI);
	x[shcap_sht_index(p, 1)] += amp;
}

static void sphere(int p, double *x) { shape(p, 0, 0, x), x[shcap_sht_index(1, 1)] /= 1.2; }

static double maxabs(const double *a, size_t n)
{
	double m = 0;
	for (size_t i = 0; i < n; i++)
		m = fmax(m, fabs(a[i]));
	return m;
}

/* The elastic velocity of x with quadrature tolerance tol; the rung used (index). */
static int velocity(shcap_capsule *c, double tol, const double *x, double *u)
{
	int deg[4], before[4] = { 0 }, n;
	long ev[4];

	n = shcap_capsule_quad_levels(c, deg, ev);
	for (int l = 0; l < n; l++)
		before[l] = (int)ev[l];
	if (shcap_capsule_set_quad_tol(c, tol) || shcap_capsule_elastic_velocity(c, x, u))
		return -1;
	shcap_capsule_quad_levels(c, deg, ev);
	for (int l = 0; l < n; l++)
		if (ev[l] != before[l])
			return l;
	return -1;
}

static void test_levels(void)
{
	struct shcap_scene sc = { .ca = 1, .wall = 1, .lambda = 1 };
	const int p = 16;
	size_t n = 3 * shcap_sht_ncoef(p);
	double *ref = malloc(3 * n * sizeof *ref), *x = ref + n, *u = x + n;
	int deg[4], nl;
	long ev[4];
	shcap_capsule *c;

	sphere(p, ref);
	c = shcap_capsule_alloc(p, 2 * p, ref, &sc);
	if (!c) {
		ok(0, "capsule p = 16: %s", shcap_errmsg());
		return;
	}
	nl = shcap_capsule_quad_levels(c, deg, ev);
	ok(nl == 4 && deg[0] == 20 && deg[1] == 24 && deg[2] == 28 && deg[3] == 32,
	   "p = 16, q = 32: quadrature degrees 20 24 28 32");
	ok(shcap_capsule_set_quad_tol(c, -1) == SHCAP_EINVAL &&
	   shcap_capsule_set_quad_tol(c, 1) == SHCAP_EINVAL &&
	   shcap_capsule_set_quad_tol(c, NAN) == SHCAP_EINVAL, "tolerances -1, 1, NaN refused");

	shape(p, 3, 0, x);
	double *uf = malloc(n * sizeof *uf);
	int top = velocity(c, 0, x, uf), low = velocity(c, 1e-5, x, u);
	for (size_t i = 0; i < n; i++)
		u[i] -= uf[i];
	ok(top == 3, "tolerance 0: the top degree (used %d)", top >= 0 ? deg[top] : -1);
	ok(low >= 0 && low < 3, "smooth ellipsoid at h = 3: a lower degree (%d)",
	   low >= 0 ? deg[low] : -1);
	ok(maxabs(u, n) <= 1e-5 * maxabs(uf, n),
	   "... whose velocity is the top degree's within 1e-5 of its size (%.1e)",
	   maxabs(u, n) / maxabs(uf, n));
	shape(p, 3, 0.05, x);
	ok(velocity(c, 1e-5, x, u) == 3, "a ripple of degree p: the top degree");
	shape(p, 0.96, 0, x);
	ok(velocity(c, 1e-5, x, u) == 3,
	   "the smooth ellipsoid 0.06 above the wall: the top degree (its image grids reach 4q)");
	shcap_capsule_free(c);
	free(uf);
	free(ref);
}

/* q = p: the load is resampled to the targets' degree p + 1. */
static void test_no_upsampling(void)
{
	struct shcap_scene sc = { .ca = 1, .wall = 0, .lambda = 1 };
	const int p = 10;
	size_t n = 3 * shcap_sht_ncoef(p);
	double *ref = malloc(4 * n * sizeof *ref), *x = ref + n, *u1 = x + n, *u2 = u1 + n;
	shcap_capsule *c1, *c2;
	int deg[4];
	long ev[4];

	sphere(p, ref);
	shape(p, 0, 0, x);
	c1 = shcap_capsule_alloc(p, p, ref, &sc);
	c2 = shcap_capsule_alloc(p, 2 * p, ref, &sc);
	if (!c1 || !c2 || shcap_capsule_elastic_velocity(c1, x, u1) ||
	    shcap_capsule_elastic_velocity(c2, x, u2)) {
		ok(0, "capsules p = 10, q = 10 and 20: %s", shcap_errmsg());
		return;
	}
	ok(shcap_capsule_quad_levels(c1, deg, ev) == 1 && deg[0] == p + 1,
	   "q = p: one quadrature degree, p + 1");
	for (size_t i = 0; i < n; i++)
		u1[i] -= u2[i];
	ok(maxabs(u1, n) <= 1e-3 * maxabs(u2, n),
	   "q = p gives the velocity of q = 2p within 1e-3 (aliasing of the load: %.1e)",
	   maxabs(u1, n) / maxabs(u2, n));
	shcap_capsule_free(c1);
	shcap_capsule_free(c2);
	free(ref);
}

/* The volume (1/3) ∫ x·n dS that the volume-drift bound watches (capsule.c), against
 * the exact volume of two ellipsoids (4π/3) abc: shape() has abc = 1.2 x 0.9/1.08 = 1,
 * and (1.5, 0.8, 0.6) scaled from it, off-centre. Degree-1 shapes are band-limited, so
 * the quadrature is exact: measured to 8.5e-16 and 8.8e-16; 1e-13 leaves room for any
 * libm. Only ratios to the initial volume reach a run, so this is the one check of its
 * scale (a volume 0.1 % off passed every other test). */
static void test_volume(void)
{
	struct shcap_scene sc = { .ca = 1, .wall = 1, .lambda = 1 };
	const int p = 8;
	size_t nc = shcap_sht_ncoef(p);
	double *x = malloc(3 * nc * sizeof *x);
	shcap_capsule *c;

	shape(p, 2, 0, x);
	c = shcap_capsule_alloc(p, 2 * p, x, &sc);
	if (!c) {
		ok(0, "capsule p = 8: %s", shcap_errmsg());
		free(x);
		return;
	}
	ok_rel(shcap_capsule_volume(c, x), 4 * M_PI / 3, 1e-13, "volume of the ellipsoid "
	       "(1.2, 0.9, 1/1.08) at height 2: (4 pi/3) abc = 4 pi/3 (rel 1e-13)");
	x[shcap_sht_index(1, 1)] *= 1.5 / 1.2;
	x[nc + shcap_sht_index(1, -1)] *= 0.8 / 0.9;
	x[2 * nc + shcap_sht_index(1, 0)] *= 0.6 * 1.08;
	x[0] = 0.3 * sqrt(4 * M_PI);
	ok_rel(shcap_capsule_volume(c, x), 4 * M_PI / 3 * 1.5 * 0.8 * 0.6, 1e-13, "volume of "
	       "the ellipsoid (1.5, 0.8, 0.6) centred at x = 0.3: (4 pi/3) abc (rel 1e-13)");
	shcap_capsule_free(c);
	free(x);
}

int main(void)
{
	test_volume();
	test_levels();
	test_no_upsampling();
	return done_testing();
}
