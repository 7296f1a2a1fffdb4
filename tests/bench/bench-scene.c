/* make bench: the paper's scene Ca = 0.15, Omega = 5/3, H = 2 over one period at p = 16
 * (steps, evaluations, wall time; 5 periods extrapolated), and the stiff Ca = 0.005 in
 * the same scene, for each time-stepping method worth comparing. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "capsule.h"
#include "membrane.h"
#include "sht.h"
#include "stepper.h"
#include "bench.h"

static void run(int p, double ca, int method, double tol, double quad_tol)
{
	struct shcap_scene sc = { .ca = ca, .omega = 5.0 / 3, .wall = 1, .lambda = 1 };
	size_t nc = shcap_sht_ncoef(p);
	double *x = calloc(3 * nc, sizeof *x), T = 2 * M_PI / sc.omega;
	double t = 0, h = 0, t0;
	long evals[4];

	bench_sphere(x, p, 2);
	t0 = bench_now();
	shcap_capsule *cap = shcap_capsule_alloc(p, 2 * p, x, &sc);
	shcap_capsule_set_quad_tol(cap, quad_tol);
	shcap_stepper *st = shcap_stepper_alloc(cap, method, tol, NULL);
	double setup = bench_now() - t0;
	int r = 0;
	for (int k = 1; k <= 40 && !r; k++) /* outputs every T/40 as shcap-step does */
		r = shcap_stepper_advance(st, &t, k * T / 40, x, &h, NULL);
	double wall = bench_now() - t0;
	const struct shcap_stepper_stats *S = shcap_stepper_stats(st);
	int deg[4], nlev = shcap_capsule_quad_levels(cap, deg, evals);
	char used[96] = "";
	for (int l = 0, k = 0; l < nlev; l++)
		if (evals[l])
			k += snprintf(used + k, sizeof used - k, "%s%dx%ld", k ? "," : "", deg[l], evals[l]);
	printf("%4d %7.3f %7s %8.0e %6.0e %6ld %6ld %7ld %9.2f %9.2f %8.1f %s%s\n", p, ca,
	       shcap_stepper_method_name(method), tol, quad_tol, S->steps, S->rejected, S->rhs_evals,
	       setup, wall, setup + 5 * (wall - setup), used, r ? " stopped" : "");
	shcap_stepper_free(st);
	shcap_capsule_free(cap);
	free(x);
}

int main(void)
{
	int threads = 1;
#ifdef _OPENMP
	threads = omp_get_max_threads();
#endif
	printf("# scene: Ca, Omega = 5/3, H = 2 (wall), one period, outputs every T/40, "
	       "%d threads\n", threads);
	printf("# quad: the quadrature tolerance (0: always the fine degree 2p); degrees: the\n"
	       "# quadrature degrees the evaluations used (degree x evaluations)\n");
	printf("%4s %7s %7s %8s %6s %6s %6s %7s %9s %9s %8s %s\n", "p", "Ca", "method", "tol",
	       "quad", "steps", "rej", "evals", "setup_s", "wall_s", "5T_s", "degrees");
	run(16, 0.15, SHCAP_METHOD_IMEX4, 1e-5, 0);
	run(16, 0.15, SHCAP_METHOD_IMEX4, 1e-5, SHCAP_CAPSULE_QUAD_TOL);
	run(16, 0.15, SHCAP_METHOD_RKF45, 1e-5, SHCAP_CAPSULE_QUAD_TOL);
	run(16, 0.005, SHCAP_METHOD_IMEX4, 1e-5, 0);
	run(16, 0.005, SHCAP_METHOD_IMEX4, 1e-5, SHCAP_CAPSULE_QUAD_TOL);
	run(16, 0.005, SHCAP_METHOD_IMEX3, 1e-5, SHCAP_CAPSULE_QUAD_TOL);
	return 0;
}
