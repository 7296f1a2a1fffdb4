/* Cost of a density difference (--gravity): milliseconds per evaluation of the velocity
 * (shcap_capsule_velocity) on the paper's scene (wall, shear, Ca 0.15, neo-Hookean, a
 * sheared sphere at H = 2) with G = 0 and with G = (0, -0.05, 0), at p = 8, 12, 16 with
 * q = 2p. The two capsules are timed in alternation (ABAB..., five rounds of at least
 * 0.2 s each, the least per evaluation of each kept), on CPU time, one thread, so that
 * the ratio is measured in one run under the same load. With the default --quad-tol
 * the two loads may pick other quadrature degrees (the degree each integrated on is
 * printed); with quad_tol 0 both integrate on the fine degree, which isolates the cost
 * of the term itself. Timings only, no assertions. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "capsule.h"
#include "membrane.h"
#include "sht.h"
#include "status.h"
#include "bench.h"

#ifdef _OPENMP
#include <omp.h>
#endif

/* CPU milliseconds per evaluation over at least 0.2 s. */
static double round_ms(shcap_capsule *c, const double *x, double *u)
{
	double t0 = bench_clock(CLOCK_PROCESS_CPUTIME_ID), t;
	int calls = 0;

	do {
		if (shcap_capsule_velocity(c, 0.1, x, u)) {
			fprintf(stderr, "bench-gravity: %s\n", shcap_errmsg());
			return NAN;
		}
		calls++;
	} while ((t = bench_clock(CLOCK_PROCESS_CPUTIME_ID) - t0) < 0.2 || calls < 3);
	return 1e3 * t / calls;
}

int main(void)
{
	static const int ps[] = { 8, 12, 16 };

#ifdef _OPENMP
	omp_set_num_threads(1);
#endif
	printf("bench-gravity: paper scene (wall, shear, Ca 0.15, H 2), one thread, CPU ms per evaluation\n");
	printf("%4s %9s %11s %11s %9s %9s\n", "p", "quad_tol", "G=0 ms", "G!=0 ms", "ratio",
	       "degrees");
	for (size_t r = 0; r < 2 * sizeof ps / sizeof *ps; r++) {
		const int p = ps[r / 2], q = 2 * p;
		const double qt = r % 2 ? 0 : SHCAP_CAPSULE_QUAD_TOL;
		int deg[2][4], nl;
		long ev[2][4];
		const size_t nc = shcap_sht_ncoef(p);
		struct shcap_scene s0 = { .ca = 0.15, .omega = 5.0 / 3, .wall = 1,
		                          .law = SHCAP_LAW_NEOHOOKEAN, .skalak_c = 1, .lambda = 1 };
		struct shcap_scene sg = s0;
		double *ref = calloc(9 * nc, sizeof *ref), *x = ref + 3 * nc, *u = x + 3 * nc;
		double best[2] = { INFINITY, INFINITY };
		shcap_capsule *c[2];

		sg.gravity[1] = -0.05;
		bench_sphere(ref, p, 0);
		bench_sphere(x, p, 2);
		for (size_t i = 0; i < nc; i++) /* sheared by 10 %: x += 0.1 (y - 2) */
			x[i] += 0.1 * x[nc + i] - (i == 0 ? 0.2 * sqrt(4 * M_PI) : 0);
		c[0] = shcap_capsule_alloc(p, q, ref, &s0);
		c[1] = shcap_capsule_alloc(p, q, ref, &sg);
		if (!c[0] || !c[1] || shcap_capsule_set_quad_tol(c[0], qt) ||
		    shcap_capsule_set_quad_tol(c[1], qt)) {
			fprintf(stderr, "bench-gravity: %s\n", shcap_errmsg());
			return 1;
		}
		for (int k = 0; k < 5; k++)
			for (int g = 0; g < 2; g++)
				best[g] = fmin(best[g], round_ms(c[g], x, u));
		/* the degree each integrated on most */
		for (int g = 0; g < 2; g++)
			nl = shcap_capsule_quad_levels(c[g], deg[g], ev[g]);
		for (int g = 0; g < 2; g++)
			for (int l = 1; l < nl; l++)
				if (ev[g][l] > ev[g][0])
					ev[g][0] = ev[g][l], deg[g][0] = deg[g][l];
		printf("%4d %9.0e %11.3f %11.3f %9.4f %4d/%d\n", p, qt, best[0], best[1],
		       best[1] / best[0], deg[0][0], deg[1][0]);
		shcap_capsule_free(c[0]);
		shcap_capsule_free(c[1]);
		free(ref);
	}
	return 0;
}
