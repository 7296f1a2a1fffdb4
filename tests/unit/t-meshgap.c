/* Gaps between surfaces (shcap_mesh_gap, shcap_mesh_wall_gap, shcap_mesh_closest)
 * against exact values: two spheres, |c1 - c2| - r1 - r2 apart or overlapping, in any
 * direction (through the labels' poles too); two ellipsoids centred on one of their
 * common axes, whose nearest points are the tips on it (every point of one lies on its
 * side of the plane through its tip), so the gap is d - A1 - A2; the lowest point of
 * spheres, ellipsoids and red cells above the wall. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mesh.h"
#include "status.h"
#include "tap.h"

/* One body of degree p built from spec at centre c; NULL on failure. */
static shcap_mesh *body(int p, const char *shape, const char *axis, double r, const double *c)
{
	struct shcap_mesh_spec s;
	shcap_mesh *m;

	shcap_mesh_spec_default(&s);
	s.p = p, s.radius = r;
	if ((shape && shcap_mesh_parse_shape(shape, &s)) ||
	    (axis && shcap_mesh_parse_axis(axis, &s)) || shcap_mesh_build_bodies(1, &s, c, &m)) {
		printf("# %s: %s\n", shape ? shape : "sphere", shcap_errmsg());
		return NULL;
	}
	return m;
}

static double gap_of(const shcap_mesh *a, const shcap_mesh *b)
{
	double g = NAN;
	if (shcap_mesh_gap(a->p, a->x0, b->x0, &g))
		printf("# gap: %s\n", shcap_errmsg());
	return g;
}

/* Spheres of radius r1 at c1 and r2 at c1 + d n, n random: the gap, both ways. */
static void test_spheres(void)
{
	static const int ps[] = { 4, 8, 12, 16 };
	static const double ds[] = { 5, 2.5, 2.05, 2.01, 1.99, 1.95, 1.9, 1.5, 1.2 };
	double worst = 0, worst_sym = 0;
	int ip, id, k, neg = 0, pos = 0;

	srand(3);
	for (ip = 0; ip < 4; ip++)
		for (id = 0; id < 9; id++)
			for (k = 0; k < 3; k++) {
				double r1 = 1, r2 = 0.6 + 0.8 * rand() / RAND_MAX, n[3], l = 0;
				double c1[3] = { 0.3, 6, -0.2 }, c2[3], d = ds[id] * (r1 + r2) / 2;
				shcap_mesh *a, *b;
				int c;
				/* a random direction, and the pole (z) and the equator (x) exactly */
				for (c = 0; c < 3; c++)
					n[c] = k == 0 ? c == 2 : k == 1 ? c == 0 :
					       2.0 * rand() / RAND_MAX - 1, l += n[c] * n[c];
				for (c = 0; c < 3; c++)
					c2[c] = c1[c] + d * n[c] / sqrt(l);
				if (!(a = body(ps[ip], NULL, NULL, r1, c1)) ||
				    !(b = body(ps[ip], NULL, NULL, r2, c2))) {
					ok(0, "build the spheres");
					shcap_mesh_free(a);
					continue;
				}
				double want = d - r1 - r2, g = gap_of(a, b), g2 = gap_of(b, a);
				/* neither centre inside the other sphere, where the deepest point is
				 * no longer on the line of centres */
				if (d < 1.05 * fmax(r1, r2)) {
					shcap_mesh_free(a);
					shcap_mesh_free(b);
					continue;
				}
				{
					worst = fmax(worst, fabs(g - want));
					if (fabs(g - want) > 1e-13) printf("# BAD p %d d %g r2 %g k %d: %g want %g\n", ps[ip], d, r2, k, g, want);
					neg += want < 0, pos += want > 0;
				}
				worst_sym = fmax(worst_sym, fabs(g - g2));
				shcap_mesh_free(a);
				shcap_mesh_free(b);
			}
	printf("# spheres: %d apart, %d overlapping: largest error %.3g, asymmetry %.3g\n",
	       pos, neg, worst, worst_sym);
	/* measured 2.4e-14 (along z, where both nearest points are labels' poles; coordinates
	 * of size 11, 10 ulp) */
	ok_abs(worst, 0, 1e-13, "two spheres, p 4 to 16, apart and overlapping, along z (the "
	       "poles), x and at random: gap |c1 - c2| - r1 - r2 to 1e-13");
	ok_abs(worst_sym, 0, 1e-13, "gap(a, b) = gap(b, a) to 1e-13");
	ok(pos > 30 && neg > 20, "both cases tested: %d apart, %d overlapping", pos, neg);
}

/* Spheres nearly touching: the gap, down to where they touch (1e-10), and touching. A common slide
 * of both labels costs only gap/R there, so a search that stops early errs by much
 * more than round-off. */
static void test_near_touch(void)
{
	static const double gs[] = { 1e-3, 1e-5, 1e-7, 1e-9, 0 };
	double worst = 0, c1[3] = { 0, 3, 0 }, c2[3];
	int k, p;

	for (p = 6; p <= 12; p += 6)
		for (k = 0; k < 5; k++) {
			shcap_mesh *a, *b;
			c2[0] = 0.6 * (1.7 + gs[k]), c2[1] = 3, c2[2] = 0.8 * (1.7 + gs[k]);
			if (!(a = body(p, NULL, NULL, 1, c1)) || !(b = body(p, NULL, NULL, 0.7, c2))) {
				ok(0, "build the spheres");
				shcap_mesh_free(a);
				continue;
			}
			double want = hypot(c2[0], c2[2]) - 1.7;
			worst = fmax(worst, fabs(gap_of(a, b) - want));
			shcap_mesh_free(a);
			shcap_mesh_free(b);
		}
	/* measured 1.4e-15 */
	ok_abs(worst, 0, 1e-14, "spheres 1e-3 to 1e-9 apart and touching, p 6 and 12: the gap to 1e-14");
}

/* Ellipsoids centred on their common axis k, both with their pole on z. */
static void test_ellipsoids(void)
{
	static const char *shapes[2] = { "ellipsoid:1.3,0.8,1.1", "ellipsoid:0.7,1.2,0.9" };
	static const double ax[2][3] = { { 1.3, 0.8, 1.1 }, { 0.7, 1.2, 0.9 } };
	static const double ds[] = { 4, 2.5, 2.1, 2.02, 2.005 };
	double worst = 0;
	int p, k, id;

	for (p = 8; p <= 16; p += 4)
		for (k = 0; k < 3; k++)
			for (id = 0; id < 5; id++) {
				double c1[3] = { 0.5, 4, 0 }, c2[3] = { 0.5, 4, 0 };
				double d = ds[id] * (ax[0][k] + ax[1][k]) / 2, want, g;
				shcap_mesh *a, *b;
				c2[k] += d;
				if (!(a = body(p, shapes[0], NULL, 1, c1)) ||
				    !(b = body(p, shapes[1], NULL, 1, c2))) {
					ok(0, "build the ellipsoids");
					shcap_mesh_free(a);
					continue;
				}
				want = d - ax[0][k] - ax[1][k];
				g = gap_of(a, b);
				worst = fmax(worst, fabs(g - want) / want);
				shcap_mesh_free(a);
				shcap_mesh_free(b);
			}
	printf("# aligned ellipsoids: largest relative error %.3g\n", worst);
	/* measured 2e-14 (gap 0.005 a between coordinates of size 4) */
	ok_abs(worst, 0, 1e-12, "two ellipsoids on a common axis (x, y, z), p 8 to 16, gaps "
	       "0.005 to 3 a: gap d - A1 - A2 to 1e-12 relative");
}

static void test_wall(void)
{
	double c[3] = { 0.2, 1.7, -0.4 }, g, worst = 0;
	shcap_mesh *m;
	int k;

	for (k = 0; k < 4; k++) {
		const char *shape = k == 0 ? NULL : k == 1 ? "ellipsoid:1.3,0.8,1.1" : "rbc";
		const char *axis = k == 3 ? "x" : NULL;
		double r = 1.1, want;
		struct shcap_mesh_spec s;
		if (!(m = body(12, shape, axis, r, c)))
			continue;
		shcap_mesh_spec_default(&s);
		s.p = 12, s.radius = r, s.height = c[1];
		if (shape)
			shcap_mesh_parse_shape(shape, &s);
		if (axis)
			shcap_mesh_parse_axis(axis, &s);
		want = shcap_mesh_lowest(&s);
		if (!shcap_mesh_wall_gap(m->p, m->x0, &g))
			worst = fmax(worst, fabs(g - want));
		printf("# wall gap of %s%s: %.17g, exact %.17g\n", shape ? shape : "sphere",
		       axis ? " on axis x" : "", g, want);
		shcap_mesh_free(m);
	}
	/* the rbc on axis y is lowest along a ring (a minimum along a curve): measured
	 * 4e-16, as the others */
	ok_abs(worst, 0, 1e-13, "wall gap: the lowest y of a sphere, an ellipsoid, an rbc flat "
	       "(its ring of lowest points) and on its rim, to 1e-13");
}

/* The closest pair among several bodies, and what it costs. */
static void test_closest(void)
{
	double c[5][3] = { { 0, 2, 0 }, { 3, 2, 0 }, { 0, 2, 2.4 }, { 6, 5, 0 }, { -3, 3, 3 } };
	double x[5][3 * 169], g;
	shcap_mesh *m;
	int b, pair[2];
	clock_t t0;

	for (b = 0; b < 5; b++) {
		if (!(m = body(12, NULL, NULL, 1, c[b])))
			return ok(0, "build body %d", b + 1), (void)0;
		memcpy(x[b], m->x0, sizeof x[b]);
		shcap_mesh_free(m);
	}
	ok(!shcap_mesh_closest(12, 5, x[0], &g, pair) && pair[0] == 0 && pair[1] == 2,
	   "five spheres: the closest pair is bodies 1 and 3");
	ok_abs(g, 0.4, 1e-14, "five spheres: their gap 0.4");
	ok(!shcap_mesh_closest(12, 1, x[0], &g, pair) && isinf(g) && pair[0] == -1,
	   "one body: no pair, gap infinite");
	t0 = clock();
	for (b = 0; b < 20; b++)
		shcap_mesh_gap(12, x[0], x[1], &g);
	printf("# shcap_mesh_gap at p = 12: %.3f ms a pair (CPU time, this machine)\n",
	       1e3 * (double)(clock() - t0) / CLOCKS_PER_SEC / 20);
	ok(shcap_mesh_gap(0, x[0], x[1], &g) == SHCAP_EINVAL, "degree 0 refused");
}

int main(void)
{
	test_spheres();
	test_near_touch();
	test_ellipsoids();
	test_wall();
	test_closest();
	return done_testing();
}
