/* make bench: several capsules (lib/bodies.c).
 * 1. A pair 4 a apart (centres (-2, 2, 0), (2, 2, 0)) in the paper's scene (Ca 0.15,
 *    Omega 5/3, wall) over one period at p = 12, imex4, tol 1e-5, quad_tol 1e-5, against
 *    one capsule at (0, 2, 0): the ratio of their times (the bound: 3).
 * 2. One evaluation of N = 1 ... 32 capsules on a square lattice 2.5 a apart (gap 0.5 a)
 *    at height 2, p = 8 and 12, 1 thread (CPU seconds) and 2 (wall): its time, the pair
 *    terms' share, the fitted growth, and the N from which the pairs cost more than the
 *    bodies themselves (beyond it the direct sum's N^2 dominates: where a fast
 *    multipole method behind lib/kernelsum.h would pay).
 * 3. One period of 16 capsules (4 x 4 lattice) at p = 8 in the paper's scene.
 * 4. The pair of 1. against one capsule with a viscosity ratio lambda = 5 at p = 8: the
 *    coupled equation of both bodies (block Jacobi sweeps) against one body's.
 * Wall and CPU seconds; on a loaded machine read the ratios, measured in one run. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "bodies.h"
#include "sht.h"
#include "stepper.h"
#include "bench.h"

static const struct shcap_scene paper = { .ca = 0.15, .omega = 5.0 / 3, .wall = 1,
                                          .lambda = 1 };
static struct shcap_scene scene = { .ca = 0.15, .omega = 5.0 / 3, .wall = 1, .lambda = 1 };

/* n unit spheres at the centres c[3n] as states and references. */
static shcap_bodies *spheres(int n, int p, const double *c, double **x)
{
	const size_t nb = 3 * shcap_sht_ncoef(p);
	shcap_bodies *b;

	*x = calloc(nb * n, sizeof **x);
	for (int i = 0; i < n; i++) {
		double *xi = *x + nb * i;
		bench_sphere(xi, p, c[3 * i + 1]);
		xi[0] = c[3 * i] * sqrt(4 * M_PI);
		xi[2 * nb / 3] = c[3 * i + 2] * sqrt(4 * M_PI);
	}
	b = shcap_bodies_alloc(n, p, 2 * p, *x, &scene);
	if (b)
		shcap_bodies_set_quad_tol(b, 1e-5);
	return b;
}

/* One period of the bodies at centres c (outputs every T/40 as shcap-step makes them):
 * wall and CPU seconds, accepted steps and evaluations. */
static int period(int n, int p, const double *c, double *wall, double *cpu, long *steps,
                  long *evals)
{
	double *x, T = 2 * M_PI / paper.omega, t = 0, h = 0;
	double w0 = bench_now(), c0 = bench_clock(CLOCK_PROCESS_CPUTIME_ID);
	shcap_bodies *b = spheres(n, p, c, &x);
	shcap_stepper *st = b ? shcap_stepper_alloc_bodies(b, SHCAP_METHOD_IMEX4, 1e-5, NULL,
	                                                   NULL) : NULL;
	int r = st ? 0 : 1;

	for (int k = 1; k <= 40 && !r; k++)
		r = shcap_stepper_advance(st, &t, k * T / 40, x, &h, NULL);
	*wall = bench_now() - w0, *cpu = bench_clock(CLOCK_PROCESS_CPUTIME_ID) - c0;
	if (st)
		*steps = shcap_stepper_stats(st)->steps, *evals = shcap_stepper_stats(st)->rhs_evals;
	shcap_stepper_free(st);
	shcap_bodies_free(b);
	free(x);
	return r;
}

static void pair_against_one(void)
{
	const double one[3] = { 0, 2, 0 }, two[6] = { -2, 2, 0, 2, 2, 0 };
	double w1, c1, w2, c2;
	long s1, e1, s2, e2;

	printf("bench-bodies: one period of the paper's scene (Ca 0.15, Omega 5/3), p 12, imex4, "
	       "tol 1e-5\n");
	if (period(1, 12, one, &w1, &c1, &s1, &e1) || period(2, 12, two, &w2, &c2, &s2, &e2)) {
		printf("  failed\n");
		return;
	}
	printf("  one capsule:           %4ld steps %5ld evaluations %7.2f s wall %7.2f s CPU\n",
	       s1, e1, w1, c1);
	printf("  a pair 4 a apart:      %4ld steps %5ld evaluations %7.2f s wall %7.2f s CPU\n",
	       s2, e2, w2, c2);
	printf("  ratio pair / one: %.2f wall, %.2f CPU (the issue's bound: 3)\n", w2 / w1, c2 / c1);
}

/* Seconds of one evaluation of n bodies on the lattice, and the pair terms' share: CPU
 * seconds with one thread (what a loaded machine disturbs least), wall with more. */
static double one_eval(int n, int p, int threads, double *share)
{
	clockid_t clk = threads == 1 ? CLOCK_PROCESS_CPUTIME_ID : CLOCK_MONOTONIC;
	double *c = malloc(3 * n * sizeof *c), *x, *u, t0, t1, tself = 0;
	const size_t nb = 3 * shcap_sht_ncoef(p);
	shcap_bodies *b;
	int reps = n <= 4 ? 3 : 1;

	for (int i = 0; i < n; i++)
		c[3 * i] = 2.5 * (i % 4), c[3 * i + 1] = 2, c[3 * i + 2] = 2.5 * (i / 4);
#ifdef _OPENMP
	omp_set_num_threads(threads);
#else
	(void)threads;
#endif
	b = spheres(n, p, c, &x);
	u = malloc(nb * n * sizeof *u);
	x[0] += 0.01; /* off the reference, so that every body has a load */
	shcap_bodies_motion(b, 0, x, u); /* warm: tables made on first use */
	t0 = bench_clock(clk);
	for (int r = 0; r < reps; r++)
		shcap_bodies_motion(b, 0, x, u);
	t1 = (bench_clock(clk) - t0) / reps;
	t0 = bench_clock(clk);
	for (int r = 0; r < reps; r++)
		for (int i = 0; i < n; i++)
			shcap_capsule_velocity(shcap_bodies_capsule(b, i), 0, x + nb * i, u + nb * i);
	tself = (bench_clock(clk) - t0) / reps;
	*share = n > 1 ? fmax(0, 1 - tself / t1) : 0;
	shcap_bodies_free(b);
	free(c), free(x), free(u);
	return t1;
}

static void cost_against_n(void)
{
	const int ns[] = { 1, 2, 4, 8, 16, 32 };

	printf("bench-bodies: one evaluation of N capsules 2.5 a apart at height 2 (seconds; "
	       "pair terms' share)\n");
	printf("%4s %4s %18s %18s\n", "p", "N", "1 thread (CPU)", "2 threads (wall)");
	for (int p = 8; p <= 12; p += 4) {
		double t[6][2];
		for (int k = 0; k < 6; k++) {
			double s1, s2;
			t[k][0] = one_eval(ns[k], p, 1, &s1);
			t[k][1] = one_eval(ns[k], p, 2, &s2);
			printf("%4d %4d %10.4f (%3.0f%%) %10.4f (%3.0f%%)\n", p, ns[k], t[k][0],
			       100 * s1, t[k][1], 100 * s2);
		}
		printf("     p %d: growth from N = 8 to 32: N^%.2f (1 thread), N^%.2f (2 threads)\n",
		       p, log(t[5][0] / t[3][0]) / log(4), log(t[5][1] / t[3][1]) / log(4));
		/* t(N) = a N + b N (N - 1): the self terms and the pairs */
		double a = t[0][0], bb = (t[1][0] - 2 * a) / 2;
		printf("     p %d: self %.4f s a body, %.4f s a pair (1 thread): the pairs cost as "
		       "much as the bodies at N = %.0f\n", p, a, bb, bb > 0 ? 1 + a / bb : INFINITY);
	}
#ifdef _OPENMP
	omp_set_num_threads(omp_get_num_procs());
#endif
}

static void suspension(void)
{
	double c[48], w, cpu;
	long s, e;

	for (int i = 0; i < 16; i++)
		c[3 * i] = 2.5 * (i % 4), c[3 * i + 1] = 2, c[3 * i + 2] = 2.5 * (i / 4);
	printf("bench-bodies: one period of 16 capsules (4 x 4, 2.5 a apart) at p 8, paper's "
	       "scene\n");
	if (period(16, 8, c, &w, &cpu, &s, &e))
		printf("  failed: %s\n", "the run stopped");
	else
		printf("  %ld steps %ld evaluations %.1f s wall %.1f s CPU\n", s, e, w, cpu);
}

/* One period of the pair against one capsule at lambda 5, p 8. */
static void contrast(void)
{
	const double one[3] = { 0, 2, 0 }, two[6] = { -2, 2, 0, 2, 2, 0 };
	double w1, c1, w2, c2;
	long s1, e1, s2, e2;

	scene.lambda = 5;
	printf("bench-bodies: one period of the paper's scene with lambda 5, p 8, imex4, "
	       "tol 1e-5\n");
	if (period(1, 8, one, &w1, &c1, &s1, &e1) || period(2, 8, two, &w2, &c2, &s2, &e2)) {
		printf("  failed\n");
		scene.lambda = 1;
		return;
	}
	scene.lambda = 1;
	printf("  one capsule:           %4ld steps %5ld evaluations %7.2f s wall %7.2f s CPU\n",
	       s1, e1, w1, c1);
	printf("  a pair 4 a apart:      %4ld steps %5ld evaluations %7.2f s wall %7.2f s CPU\n",
	       s2, e2, w2, c2);
	printf("  ratio pair / one: %.2f wall, %.2f CPU\n", w2 / w1, c2 / c1);
}

/* No argument: all four; "pair", "cost", "suspension" or "lambda": that part alone. */
int main(int argc, char **argv)
{
	const char *part = argc > 1 ? argv[1] : "";

	setvbuf(stdout, NULL, _IOLBF, 0); /* each figure as it is measured */
	if (!*part || !strcmp(part, "pair"))
		pair_against_one();
	if (!*part || !strcmp(part, "cost"))
		cost_against_n();
	if (!*part || !strcmp(part, "suspension"))
		suspension();
	if (!*part || !strcmp(part, "lambda"))
		contrast();
	return 0;
}
