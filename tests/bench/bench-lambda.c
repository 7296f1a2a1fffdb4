/* make bench: the cost of a viscosity contrast. The paper's scene (Ca = 0.15, Omega = 5/3,
 * H = 2) over one period, imex4 at tol 1e-5 (the integral equation solved to
 * shcap_run_solve_tol), at lambda = 1 (no double layer) and lambda = 0.2, 5, 100, for
 * p = 8, 12, 16: steps, evaluations, GMRES iterations per solve and the most in one,
 * wall time and its ratio to lambda = 1 at the same p, and the growth of the lambda = 5
 * time with p. In one run, so the ratios share the machine's state. No assertions. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "capsule.h"
#include "run.h"
#include "sht.h"
#include "stepper.h"
#include "bench.h"

/* Wall time of one period (NaN when the run stops), printing the row. */
static double run(int p, double lambda, double base)
{
	struct shcap_scene sc = { .ca = 0.15, .omega = 5.0 / 3, .wall = 1, .lambda = lambda };
	size_t nc = shcap_sht_ncoef(p);
	double *x = calloc(3 * nc, sizeof *x), T = 2 * M_PI / sc.omega;
	double t = 0, h = 0, t0 = bench_now(), wall;
	long solves, iters;
	int most, r = 0;

	bench_sphere(x, p, 2);
	shcap_capsule *cap = shcap_capsule_alloc(p, 2 * p, x, &sc);
	shcap_stepper *st = cap ? shcap_stepper_alloc(cap, SHCAP_METHOD_IMEX4, 1e-5, NULL) : NULL;
	if (!st || shcap_capsule_set_solve_tol(cap, shcap_run_solve_tol(1e-5)))
		r = 1;
	for (int k = 1; k <= 40 && !r; k++) /* outputs every T/40 as shcap-step does */
		r = shcap_stepper_advance(st, &t, k * T / 40, x, &h, NULL);
	wall = bench_now() - t0;
	const struct shcap_stepper_stats *S = st ? shcap_stepper_stats(st) : NULL;
	shcap_capsule_solve_iterations(cap, &solves, &iters, &most);
	printf("%4d %7g %6ld %7ld %8.2f %6d %9.2f %7.2f%s\n", p, lambda, S ? S->steps : 0,
	       S ? S->rhs_evals : 0, solves ? (double)iters / solves : 0, most, wall,
	       base > 0 ? wall / base : 1, r ? " stopped" : "");
	shcap_stepper_free(st);
	shcap_capsule_free(cap);
	free(x);
	return r ? NAN : wall;
}

int main(void)
{
	const int ps[] = { 8, 12, 16 };
	const double lambdas[] = { 0.2, 5, 100 };
	double t5[3];
	int threads = 1;
#ifdef _OPENMP
	threads = omp_get_max_threads();
#endif
	printf("# viscosity contrast: Ca 0.15, Omega 5/3, H 2, one period, imex4, tol 1e-5, "
	       "%d threads\n", threads);
	printf("%4s %7s %6s %7s %8s %6s %9s %7s\n", "p", "lambda", "steps", "evals", "its/solve",
	       "most", "wall_s", "ratio");
	for (int i = 0; i < 3; i++) {
		double base = run(ps[i], 1, 0);
		for (int k = 0; k < 3; k++) {
			double w = run(ps[i], lambdas[k], base);
			if (lambdas[k] == 5)
				t5[i] = w;
		}
	}
	printf("# lambda = 5: time grows like p^%.2f from p = 8 to 16\n",
	       log(t5[2] / t5[0]) / log(16.0 / 8));
	return 0;
}
