/* make bench: the stiffness of a red cell with bending. The Evans-Fung cell (shcap-mesh
 * --shape rbc --reference initial: stress-free biconcave, lying flat on the wall) with
 * KB = 0.01, Skalak C = 1 (the red-cell study's law), two radii above the wall in the
 * paper's oscillating shear (Omega = 5/3) over one period, imex4 at tol 1e-5 with the 40
 * outputs of shcap-step, at Ca = 0.01 against Ca = 0.15: accepted steps and their ratio
 * (issue 12 asks for at most 3), evaluations, and the dense operator that the
 * non-spherical reference makes imex measure at start-up (3(p+1)^2 + 1 evaluations):
 * its evaluations, seconds and memory. lambda = 1 at p = 8, 12 and 16, lambda = 5 at p = 8.
 * The volume bound is lifted (1 instead of 1e-2): at these degrees the red cell's
 * bending load leaks volume through the single layer's quadrature, the more the smaller
 * Ca (share/studies/redcell/REPORT.md), and the bench counts steps, so it prints the
 * drift instead of stopping. Timings only, no assertions. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "capsule.h"
#include "membrane.h"
#include "mesh.h"
#include "run.h"
#include "status.h"
#include "stepper.h"
#include "bench.h"

/* The red cell of degree p (fine degree 2p) at height 2; NULL on failure. */
static shcap_mesh *red_cell(int p)
{
	struct shcap_mesh_spec spec;
	shcap_mesh *m = NULL;

	shcap_mesh_spec_default(&spec);
	spec.p = p;
	spec.height = 2;
	spec.shape = SHCAP_MESH_RBC;
	spec.reference = SHCAP_MESH_REF_INITIAL;
	return shcap_mesh_build(&spec, &m) ? NULL : m;
}

/* One period at Ca; prints the row and returns the accepted steps (-1 when it stops). */
static long run(int p, double lambda, double ca)
{
	struct shcap_scene sc = { .ca = ca, .omega = 5.0 / 3, .wall = 1, .law = SHCAP_LAW_SKALAK,
	                          .skalak_c = 1, .lambda = lambda, .kb = 0.01 };
	shcap_mesh *m = red_cell(p);
	double T = 2 * M_PI / sc.omega, t = 0, h = 0, t0 = bench_now(), *x = NULL;
	shcap_capsule *cap = m ? shcap_capsule_alloc(p, m->q, m->ref, &sc) : NULL;
	struct shcap_stepper_limits limits = { .max_volume_drift = 1, .max_top_energy = 1e-3,
	                                       .min_step = 1e-9 };
	shcap_stepper *st = NULL;
	int r = !cap;

	if (!r && (!(x = malloc(3 * m->ncoef * sizeof *x)) ||
	           shcap_capsule_set_solve_tol(cap, shcap_run_solve_tol(1e-5))))
		r = 1;
	if (!r) {
		for (size_t i = 0; i < 3 * m->ncoef; i++)
			x[i] = m->x0[i];
		r = !(st = shcap_stepper_alloc(cap, SHCAP_METHOD_IMEX4, 1e-5, &limits));
	}
	for (int k = 1; k <= 40 && !r; k++) /* outputs every T/40 as shcap-step does */
		r = shcap_stepper_advance(st, &t, k * T / 40, x, &h, NULL);
	const struct shcap_stepper_stats *S = st ? shcap_stepper_stats(st) : NULL;
	if (r)
		fprintf(stderr, "bench-rbc: p %d lambda %g Ca %g: %s\n", p, lambda, ca, shcap_errmsg());
	printf("%4d %6g %6g %6ld %5ld %7ld %8ld %8.2f %7.2f %9.2f %9.2e%s\n", p, lambda, ca,
	       S ? S->steps : 0, S ? S->rejected : 0, S ? S->rhs_evals : 0, S ? S->op_evals : 0,
	       S ? S->op_seconds : 0, S ? S->op_bytes / 1048576 : 0, bench_now() - t0,
	       S ? fabs(S->volume / S->volume0 - 1) : 0, r ? " stopped" : "");
	fflush(stdout);
	long steps = r || !S ? -1 : S->steps;
	shcap_stepper_free(st);
	shcap_capsule_free(cap);
	shcap_mesh_free(m);
	free(x);
	return steps;
}

int main(void)
{
	static const struct { int p; double lambda; } cases[] = { { 8, 1 }, { 12, 1 }, { 16, 1 }, { 8, 5 } };
	int threads = 1;

#ifdef _OPENMP
	threads = omp_get_max_threads();
#endif
	printf("# red cell, KB 0.01, Skalak C 1, Omega 5/3, H 2, one period, imex4, tol 1e-5, "
	       "%d threads\n", threads);
	printf("%4s %6s %6s %6s %5s %7s %8s %8s %7s %9s %9s\n", "p", "lambda", "Ca", "steps", "rej",
	       "evals", "op_evals", "op_s", "op_MiB", "wall_s", "vol_drift");
	for (size_t i = 0; i < sizeof cases / sizeof *cases; i++) {
		long hard = run(cases[i].p, cases[i].lambda, 0.01);
		long easy = run(cases[i].p, cases[i].lambda, 0.15);
		if (hard > 0 && easy > 0)
			printf("# p %d lambda %g: steps at Ca 0.01 / Ca 0.15 = %.2f (at most 3 wanted)\n",
			       cases[i].p, cases[i].lambda, (double)hard / easy);
	}
	return 0;
}
