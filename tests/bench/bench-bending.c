/* Micro-benchmark of lib/bending: milliseconds per Helfrich load (shcap_bending_load) at
 * p = 8, 12, 16, 24 with q = 2p, beside the neo-Hookean membrane load of the same shape
 * and the whole elastic right-hand side of an unbounded capsule with and without bending
 * (shcap_capsule_elastic_velocity), on a sphere stretched by 10 % along x plus a small
 * random perturbation. Then what bending costs a run (issue 24 asks for at most 1.5x):
 * the red cell (shcap-mesh --shape rbc --reference initial, H 2) at p = 12 in the
 * paper's scene (Omega 5/3, neo-Hookean), one period, imex4 at tol 1e-5 with the 40
 * outputs of shcap-step, with KB = 0.01 and without bending, at Ca 0.01 and 0.15: CPU
 * seconds (the dense operator's start-up included), steps, evaluations, the volume
 * drift, and the ratio of the two runs' CPU time measured in this one process.
 * Single thread; timings only, no assertions. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "bending.h"
#include "capsule.h"
#include "membrane.h"
#include "mesh.h"
#include "run.h"
#include "sht.h"
#include "stepper.h"
#include "status.h"
#include "bench.h"

#ifdef _OPENMP
#include <omp.h>
#endif

/* Reference unit sphere and current shape, 3 x (p+1)^2 coefficients each. */
static void shapes(int p, double *ref, double *cur)
{
	size_t nc = shcap_sht_ncoef(p);
	double c1 = sqrt(4 * 3.14159265358979323846 / 3);

	for (size_t i = 0; i < 3 * nc; i++)
		ref[i] = 0;
	ref[shcap_sht_index(1, 1)] = c1;
	ref[nc + shcap_sht_index(1, -1)] = c1;
	ref[2 * nc + shcap_sht_index(1, 0)] = c1;
	srand(1);
	for (size_t i = 0; i < 3 * nc; i++)
		cur[i] = ref[i];
	cur[shcap_sht_index(1, 1)] *= 1.1;
	for (int a = 0; a < 3; a++)
		for (int n = 2; n <= p; n++)
			for (int m = -n; m <= n; m++)
				cur[a * nc + shcap_sht_index(n, m)] +=
					0.02 * exp(-0.5 * n) * (2.0 * rand() / RAND_MAX - 1);
}

/* Nodes of the degree-q grid (sht.h). */
static size_t grid_points(int q) { return (size_t)(q + 1) * (2 * q + 2); }

enum { BENDING, MEMBRANE, RHS, RHS_BENDING };

/* Milliseconds per call of one kind, repeated for at least 0.3 s. */
static double time_one(int kind, int p, int q, const double *ref, const double *cur)
{
	struct shcap_scene sc = { .ca = 1, .flow = SHCAP_FLOW_NONE, .wall = 0,
	                          .law = SHCAP_LAW_NEOHOOKEAN, .skalak_c = 1, .lambda = 1,
	                          .kb = kind == RHS_BENDING ? 0.01 : 0 };
	shcap_bending *b = kind == BENDING ? shcap_bending_alloc(p, q, 0.01, 0) : NULL;
	shcap_membrane *m = kind == MEMBRANE ? shcap_membrane_alloc(p, q, ref, sc.law, 1) : NULL;
	shcap_capsule *c = kind >= RHS ? shcap_capsule_alloc(p, q, ref, &sc) : NULL;
	size_t np = grid_points(q);
	double *f = malloc(4 * np * sizeof *f), *u = malloc(3 * shcap_sht_ncoef(p) * sizeof *u);
	double t0, t, ms = NAN;
	int calls = 0, st = 0;

	if ((kind == BENDING && !b) || (kind == MEMBRANE && !m) || (kind >= RHS && !c) || !f || !u)
		st = 1;
	for (t0 = bench_now(); !st && ((t = bench_now() - t0) < 0.3 || calls < 5); calls++)
		st = kind == BENDING    ? shcap_bending_load(b, cur, f, f + 3 * np)
		   : kind == MEMBRANE   ? shcap_membrane_load(m, cur, f, f + 3 * np)
		                        : shcap_capsule_elastic_velocity(c, cur, u);
	if (st)
		fprintf(stderr, "bench-bending: %s\n", shcap_errmsg());
	else
		ms = 1e3 * t / calls;
	free(f), free(u);
	shcap_bending_free(b);
	shcap_membrane_free(m);
	shcap_capsule_free(c);
	return ms;
}

/* One period of the red cell of degree p at Ca with bending kb: prints its row, returns
 * its CPU seconds (NAN when it fails). */
static double rbc_run(int p, double ca, double kb)
{
	struct shcap_mesh_spec spec;
	struct shcap_scene sc = { .ca = ca, .omega = 5.0 / 3, .wall = 1,
	                          .law = SHCAP_LAW_NEOHOOKEAN, .skalak_c = 1, .lambda = 1,
	                          .kb = kb };
	struct shcap_stepper_limits limits = { .max_volume_drift = 1e-2, .max_top_energy = 1e-3,
	                                       .min_step = 1e-9 };
	shcap_mesh *m = NULL;
	shcap_capsule *cap = NULL;
	shcap_stepper *st = NULL;
	double T = 2 * M_PI / sc.omega, t = 0, h = 0, *x = NULL, cpu = NAN;
	double c0 = bench_clock(CLOCK_PROCESS_CPUTIME_ID);
	int r;

	shcap_mesh_spec_default(&spec);
	spec.p = p, spec.height = 2, spec.shape = SHCAP_MESH_RBC;
	spec.reference = SHCAP_MESH_REF_INITIAL;
	r = shcap_mesh_build(&spec, &m) || !(cap = shcap_capsule_alloc(p, m->q, m->ref, &sc)) ||
	    !(x = malloc(3 * m->ncoef * sizeof *x));
	if (!r) {
		for (size_t i = 0; i < 3 * m->ncoef; i++)
			x[i] = m->x0[i];
		r = !(st = shcap_stepper_alloc(cap, SHCAP_METHOD_IMEX4, 1e-5, &limits));
	}
	for (int k = 1; k <= 40 && !r; k++) /* outputs every T/40 as shcap-step does */
		r = shcap_stepper_advance(st, &t, k * T / 40, x, &h, NULL);
	const struct shcap_stepper_stats *S = st ? shcap_stepper_stats(st) : NULL;
	if (r)
		fprintf(stderr, "bench-bending: red cell p %d Ca %g KB %g: %s\n", p, ca, kb,
		        shcap_errmsg());
	else
		cpu = bench_clock(CLOCK_PROCESS_CPUTIME_ID) - c0;
	printf("%4d %6g %6g %8.2f %6ld %7ld %10.2e%s\n", p, ca, kb, cpu, S ? S->steps : 0,
	       S ? S->rhs_evals + S->op_evals : 0,
	       S ? S->volume / S->volume0 - 1 : 0, r ? " stopped" : "");
	fflush(stdout);
	shcap_stepper_free(st);
	shcap_capsule_free(cap);
	shcap_mesh_free(m);
	free(x);
	return cpu;
}

int main(void)
{
	static const int ps[] = { 8, 12, 16, 24 };

#ifdef _OPENMP
	omp_set_num_threads(1);
#endif
	printf("%4s %4s %7s %11s %11s %11s %11s\n", "p", "q", "nodes", "bending ms",
	       "neoHk ms", "rhs ms", "rhs+KB ms");
	for (size_t r = 0; r < sizeof ps / sizeof *ps; r++) {
		int p = ps[r], q = 2 * p;
		size_t nc = shcap_sht_ncoef(p);
		double *ref = malloc(6 * nc * sizeof *ref), *cur = ref + 3 * nc, ms[4];

		shapes(p, ref, cur);
		for (int k = 0; k < 4; k++)
			ms[k] = time_one(k, p, q, ref, cur);
		printf("%4d %4d %7zu %11.3f %11.3f %11.3f %11.3f\n", p, q,
		       grid_points(q), ms[0], ms[1], ms[2], ms[3]);
		free(ref);
	}
	printf("# red cell, p 12, Omega 5/3, H 2, neo-Hookean, one period, imex4 tol 1e-5, "
	       "1 thread\n");
	printf("%4s %6s %6s %8s %6s %7s %10s\n", "p", "Ca", "KB", "cpu_s", "steps", "evals",
	       "vol_drift");
	for (int i = 0; i < 2; i++) {
		double ca = i ? 0.15 : 0.01, with = rbc_run(12, ca, 0.01), without = rbc_run(12, ca, 0);
		printf("# p 12 Ca %g: red cell with bending / without = %.2f (at most 1.5 wanted)\n",
		       ca, with / without);
	}
	return 0;
}
