/* make bench: the start-up of a red cell's run, the dense operator that the implicit
 * methods measure for a reference that is not a sphere (lib/denseop.c: 3(p+1)^2
 * columns, one right-hand-side evaluation each, on the OpenMP threads), against the
 * one period of the paper's shear that follows it. The Evans-Fung cell (shcap-mesh
 * --shape rbc --reference initial, lying flat two radii above the wall) at p = 12 with
 * KB = 0.01, Skalak C = 1, Ca = 0.15, Omega = 5/3, imex4 at the default tolerance 1e-5
 * and the 40 outputs of shcap-step, for lambda = 1 and 5 and fine degrees 2p and 3p
 * (shcap-mesh -u 2, -u 3). Prints the operator's seconds, the period's, and the
 * start-up's share of the whole (start-up plus period), both measured in the same
 * process, so the share holds under a load that slows both alike. `bench-startup
 * LAMBDA U` runs one case. Timings only, no assertions. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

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

static void run(int p, double lambda, int u)
{
	struct shcap_scene sc = { .ca = 0.15, .omega = 5.0 / 3, .wall = 1, .law = SHCAP_LAW_SKALAK,
	                          .skalak_c = 1, .lambda = lambda, .kb = 0.01 };
	struct shcap_mesh_spec spec;
	struct shcap_stepper_limits limits = { .max_volume_drift = 1e-2, .max_top_energy = 1e-3,
	                                       .min_step = 1e-9 };
	shcap_mesh *m = NULL;
	shcap_capsule *cap = NULL;
	shcap_stepper *st = NULL;
	double T = 2 * M_PI / sc.omega, t = 0, h = 0, *x = NULL, t0, t1, c0, c1;
	int r;

	shcap_mesh_spec_default(&spec);
	spec.p = p, spec.u = u, spec.height = 2;
	spec.shape = SHCAP_MESH_RBC;
	spec.reference = SHCAP_MESH_REF_INITIAL;
	r = shcap_mesh_build(&spec, &m) || !(cap = shcap_capsule_alloc(p, m->q, m->ref, &sc)) ||
	    shcap_capsule_set_solve_tol(cap, shcap_run_solve_tol(1e-5)) ||
	    !(x = malloc(3 * m->ncoef * sizeof *x));
	for (size_t i = 0; !r && i < 3 * m->ncoef; i++)
		x[i] = m->x0[i];
	t0 = bench_now(), c0 = bench_clock(CLOCK_PROCESS_CPUTIME_ID);
	if (!r)
		r = !(st = shcap_stepper_alloc(cap, SHCAP_METHOD_IMEX4, 1e-5, &limits));
	t1 = bench_now(), c1 = bench_clock(CLOCK_PROCESS_CPUTIME_ID);
	for (int k = 1; k <= 40 && !r; k++) /* outputs every T/40 as shcap-step does */
		r = shcap_stepper_advance(st, &t, k * T / 40, x, &h, NULL);
	double t2 = bench_now(), c2 = bench_clock(CLOCK_PROCESS_CPUTIME_ID);
	const struct shcap_stepper_stats *S = st ? shcap_stepper_stats(st) : NULL;
	if (r)
		fprintf(stderr, "bench-startup: lambda %g -u %d: %s\n", lambda, u, shcap_errmsg());
	printf("%4d %6g %3d %4d %6ld %7ld %8ld %8.2f %8.2f %6.1f %8.1f %8.1f %6.1f%s\n", p, lambda,
	       u, m ? m->q : 0, S ? S->steps : 0, S ? S->rhs_evals : 0, S ? S->op_evals : 0,
	       t1 - t0, t2 - t1, 100 * (t1 - t0) / (t2 - t0), c1 - c0, c2 - c1,
	       100 * (c1 - c0) / (c2 - c0), r ? " stopped" : "");
	fflush(stdout);
	shcap_stepper_free(st);
	shcap_capsule_free(cap);
	shcap_mesh_free(m);
	free(x);
}

int main(int argc, char **argv)
{
	static const struct { double lambda; int u; } cases[] = { { 1, 2 }, { 1, 3 }, { 5, 2 }, { 5, 3 } };
	int threads = 1;

#ifdef _OPENMP
	threads = omp_get_max_threads();
#endif
	printf("# red cell p 12, KB 0.01, Skalak C 1, Ca 0.15, Omega 5/3, H 2, one period, imex4, "
	       "tol 1e-5, %d threads; start-up = the dense operator; share = start-up / (start-up "
	       "+ period), wall and CPU\n", threads);
	printf("%4s %6s %3s %4s %6s %7s %8s %8s %8s %6s %8s %8s %6s\n", "p", "lambda", "u", "q",
	       "steps", "evals", "op_evals", "op_s", "period_s", "share%", "op_cpu", "per_cpu",
	       "cpu%");
	if (argc == 3) {
		run(12, atof(argv[1]), atoi(argv[2]));
		return 0;
	}
	for (size_t i = 0; i < sizeof cases / sizeof *cases; i++)
		run(12, cases[i].lambda, cases[i].u);
	return 0;
}
