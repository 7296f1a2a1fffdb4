/* make bench: seconds per shcap_mesh_gap of two surfaces (an ellipsoid and an rbc
 * 0.3 a apart, and the two overlapping by 0.1 a) and per shcap_mesh_wall_gap, p = 8,
 * 12, 16; and per shcap_mesh_closest of N rbcs placed at random (N = 2 ... 32, p = 8),
 * to set against one velocity evaluation (doc/PERFORMANCE.md: 5.8 ms at p = 12). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mesh.h"
#include "place.h"
#include "bench.h"

/* Best of 5 batches of reps calls of the gap of a and b (wall: of a alone). */
static double time_gap(int p, const double *a, const double *b, int reps)
{
	double best = INFINITY, g;

	for (int k = 0; k < 5; k++) {
		double t0 = bench_now();
		for (int r = 0; r < reps; r++)
			if (b)
				shcap_mesh_gap(p, a, b, &g);
			else
				shcap_mesh_wall_gap(p, a, &g);
		best = fmin(best, (bench_now() - t0) / reps);
	}
	return best;
}

static shcap_mesh *pair(int p, double dx)
{
	struct shcap_mesh_spec s[2];
	/* the ellipsoid reaches 1.3 along x, the rbc lying flat 1.386 */
	double c[6] = { 0, 3, 0, 1.3 + 1.385738 * 1.0 + dx, 3, 0 };
	shcap_mesh *m;

	for (int b = 0; b < 2; b++) {
		shcap_mesh_spec_default(&s[b]);
		s[b].p = p;
	}
	shcap_mesh_parse_shape("ellipsoid:1.3,0.8,1.1", &s[0]);
	shcap_mesh_parse_shape("rbc", &s[1]);
	/* building refuses an overlap: build apart, then move body 2's mean */
	c[3] += 1;
	if (shcap_mesh_build_bodies(2, s, c, &m))
		return NULL;
	m->x0[3 * m->ncoef] -= sqrt(4 * M_PI);
	return m;
}

int main(void)
{
	int ps[] = { 8, 12, 16 }, ns[] = { 2, 4, 8, 16, 32 };

	printf("# shcap_mesh_gap and shcap_mesh_wall_gap: seconds a call (best of 5 batches)\n");
	printf("%4s %14s %14s %14s\n", "p", "apart 0.3 a", "overlap 0.1 a", "wall");
	for (int i = 0; i < 3; i++) {
		shcap_mesh *a = pair(ps[i], 0.3), *o = pair(ps[i], -0.1);
		size_t nb = a && o ? 3 * a->ncoef : 0;
		if (!nb) {
			printf("# cannot build the pair at p = %d\n", ps[i]);
			return 1;
		}
		printf("%4d %14.3e %14.3e %14.3e\n", ps[i], time_gap(ps[i], a->x0, a->x0 + nb, 20),
		       time_gap(ps[i], o->x0, o->x0 + nb, 5), time_gap(ps[i], a->x0, NULL, 50));
		shcap_mesh_free(a);
		shcap_mesh_free(o);
	}
	printf("# shcap_mesh_closest of N rbcs at random, p = 8, every gap >= 0.1 a\n");
	printf("%4s %14s\n", "N", "seconds");
	for (int i = 0; i < 5; i++) {
		struct shcap_mesh_spec s;
		double region[6] = { -6, 6, 1, 3, -6, 6 }, *c = malloc(3 * ns[i] * sizeof *c), g;
		shcap_mesh *m = NULL;
		int pr[2];
		shcap_mesh_spec_default(&s);
		s.p = 8;
		shcap_mesh_parse_shape("rbc", &s);
		if (!c || shcap_place_random(ns[i], &s, region, 1, 0.1, c)) {
			printf("# cannot place %d rbcs\n", ns[i]);
			free(c);
			return 1;
		}
		struct shcap_mesh_spec *sp = malloc(ns[i] * sizeof *sp);
		for (int b = 0; b < ns[i]; b++)
			sp[b] = s;
		if (!sp || shcap_mesh_build_bodies(ns[i], sp, c, &m)) {
			printf("# cannot build %d rbcs\n", ns[i]);
			return 1;
		}
		double best = INFINITY;
		for (int k = 0; k < 3; k++) {
			double t0 = bench_now();
			shcap_mesh_closest(8, ns[i], m->x0, &g, pr);
			best = fmin(best, bench_now() - t0);
		}
		printf("%4d %14.3e\n", ns[i], best);
		shcap_mesh_free(m);
		free(sp);
		free(c);
	}
	return 0;
}
