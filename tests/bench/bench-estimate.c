/* make bench: the cost of shcap-step --estimate (estimate.h). The paper's scene (Ca 0.15,
 * Omega 5/3, H 2, neo-Hookean) over one period at p = 8, 12, 16, and with the viscosity
 * contrast lambda = 5 at p = 8, 12 (the migration drift's evaluation solves the
 * double-layer equation again), imex4 at tol 1e-5, as
 * shcap-step runs it (shcap_run_execute into a file: set-up, stepping, output), without
 * and with the estimate, in one run so the ratios share the machine's state: the wall
 * and CPU times, their ratios (the bound 1.5, its aim 1.3) and the companion's
 * wall time (the rest of the difference is the drift's one evaluation per output).
 * No assertions. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "estimate.h"
#include "h5io.h"
#include "mesh.h"
#include "run.h"
#include "params.h"
#include "bench.h"

/* One run of mesh m into a scratch file: its report and the process's CPU time (less
 * disturbed than wall time by other jobs on the machine); a status. */
static int run_once(const shcap_mesh *m, double lambda, int estimate,
                    struct shcap_run_report *rep, double *cpu)
{
	struct shcap_run_params par;
	char path[64];
	shcap_h5 *f;
	int st;

	shcap_params_defaults(&par);
	par.scene.ca = 0.15;
	par.scene.omega = 5.0 / 3;
	par.scene.lambda = lambda;
	par.height = m->height;
	par.t_end = 2 * M_PI / par.scene.omega;
	par.dt_out = par.t_end / 40;
	par.estimate = estimate;
	snprintf(path, sizeof path, "/tmp/bench-estimate-%ld.h5", (long)getpid());
	*cpu = bench_clock(CLOCK_PROCESS_CPUTIME_ID);
	if ((st = shcap_h5_create(path, &f)))
		return st;
	if ((st = shcap_mesh_write(m, f)) ||
	    (st = shcap_run_execute(f, m, &par, 0, NULL, NULL, NULL, rep))) {
		shcap_h5_abort(f);
		return st;
	}
	st = shcap_h5_commit(f);
	unlink(path);
	*cpu = bench_clock(CLOCK_PROCESS_CPUTIME_ID) - *cpu;
	return st;
}

int main(void)
{
	const int ps[] = { 8, 12, 16, 8, 12 };
	const double lambdas[] = { 1, 1, 1, 5, 5 };
	int threads = 1;
#ifdef _OPENMP
	threads = omp_get_max_threads();
#endif
	printf("# --estimate: Ca 0.15, Omega 5/3, H 2, one period, imex4, tol 1e-5, %d threads\n",
	       threads);
	printf("%4s %6s %4s %9s %9s %7s %9s %9s %7s %9s\n", "p", "lambda", "pc", "plain_s", "est_s", "ratio",
	       "plain_cpu", "est_cpu", "ratio", "compan_s");
	for (int i = 0; i < 5; i++) {
		struct shcap_mesh_spec spec;
		struct shcap_run_report plain, est;
		shcap_mesh *m = NULL;
		double c0, c1;

		shcap_mesh_spec_default(&spec);
		spec.p = ps[i];
		if (shcap_mesh_build(&spec, &m) || run_once(m, lambdas[i], 0, &plain, &c0) ||
		    run_once(m, lambdas[i], 1, &est, &c1)) {
			printf("%4d  failed\n", ps[i]);
			shcap_mesh_free(m);
			return 1;
		}
		printf("%4d %6g %4d %9.2f %9.2f %7.3f %9.2f %9.2f %7.3f %9.2f\n", ps[i], lambdas[i],
		       shcap_estimate_degree(ps[i]), plain.wall_seconds, est.wall_seconds,
		       est.wall_seconds / plain.wall_seconds, c0, c1, c1 / c0, est.estimate_seconds);
		shcap_mesh_free(m);
	}
	return 0;
}
