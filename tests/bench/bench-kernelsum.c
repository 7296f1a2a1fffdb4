/* The direct Stokes kernel sum (lib/kernelsum) of several bodies' single layers above the
 * wall: the cost of one all-pairs evaluation against the number of bodies N = 1 ... 32
 * on the degree-p grid (p = 8, 12), with 1 and 2 threads, and its fitted growth. N unit
 * spheres stand on a lattice of spacing 3 above the wall (centres at height >= 2); every
 * node is a source (f dS) and a target. Timings only, no assertions: the direct sum's
 * constant per pair, from which the N where a fast multipole method would pay follows. */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>

#include "bench.h"
#include "kernelsum.h"
#include "nearsing.h"
#include "sht.h"

static void place(int nbody, int p, double *y, double *f)
{
	const int nlat = p + 1, nlon = 2 * p + 2;
	double *x = malloc(nlat * sizeof *x), *w = malloc(nlat * sizeof *w);
	double *s = malloc(nlat * sizeof *s);
	size_t i = 0;

	shcap_sht_gauss_legendre(nlat, x, w, s);
	for (int b = 0; b < nbody; b++) {
		const double c[3] = { 3.0 * (b % 4), 2.0 + 3.0 * (b / 16), 3.0 * (b / 4 % 4) };
		for (int j = 0; j < nlat; j++)
			for (int k = 0; k < nlon; k++, i++) {
				const double ph = 2 * M_PI * k / nlon;
				const double e[3] = { s[j] * cos(ph), s[j] * sin(ph), x[j] };
				for (int d = 0; d < 3; d++) {
					y[3 * i + d] = c[d] + e[d];
					f[3 * i + d] = (d == 0 ? 1.0 : 0.1) * w[j] * 2 * M_PI / nlon;
				}
			}
	}
	free(x), free(w), free(s);
}

/* Seconds of one evaluation (best of reps). */
static double one_eval(int nbody, int p, int threads)
{
	const size_t n = (size_t)nbody * (p + 1) * (2 * p + 2);
	double *y = malloc(3 * n * sizeof *y), *f = malloc(3 * n * sizeof *f);
	double *u = malloc(3 * n * sizeof *u), best = INFINITY;
	const int reps = nbody <= 8 ? 5 : 2;

	place(nbody, p, y, f);
	omp_set_num_threads(threads);
	struct shcap_kernelsum_sources src = { n, y, f, NULL, NULL };
	for (int r = 0; r < reps; r++) {
		double t0 = bench_now();
		if (shcap_kernelsum_velocity(&src, n, y, SHCAP_KERNELSUM_WALL, 0, u))
			return NAN;
		double dt = bench_now() - t0;
		best = dt < best ? dt : best;
	}
	free(y), free(f), free(u);
	return best;
}

/* The near-singular rule's cost a target: a unit sphere at height 2, densities of degree
 * qd = 2p (a smooth traction and velocity), targets 0.05 off the surface; with the single
 * layer alone (lambda = 1) and with both layers. */
static void near_cost(int p, int both)
{
	const int qd = 2 * p, m = 64;
	const size_t np = shcap_sht_ncoef(p), nq = shcap_sht_ncoef(qd);
	double *x = calloc(3 * np, sizeof *x), *g = calloc(3 * nq, sizeof *g);
	double *mu = calloc(3 * nq, sizeof *mu), *x0 = malloc(3 * m * sizeof *x0);
	double *u = malloc(3 * m * sizeof *u);
	shcap_nearsing *ns = shcap_nearsing_alloc(p, qd, 0, 0);

	bench_sphere(x, p, 2.0);
	for (int d = 0; d < 3; d++)
		g[d * nq + d + 1] = mu[d * nq + shcap_sht_index(1, d == 0 ? 1 : d == 1 ? -1 : 0)] = 1;
	for (int t = 0; t < m; t++) {
		const double th = M_PI * (t + 0.5) / m, ph = 2.4 * t;
		x0[3 * t] = 1.05 * sin(th) * cos(ph);
		x0[3 * t + 1] = 2 + 1.05 * sin(th) * sin(ph);
		x0[3 * t + 2] = 1.05 * cos(th);
	}
	omp_set_num_threads(1);
	double t0 = bench_now();
	int st = !ns || shcap_nearsing_bind(ns, x, g, both ? mu : NULL, both ? g : NULL) ||
	         shcap_nearsing_velocity(ns, m, x0, 1, u);
	double dt = (bench_now() - t0) / m;
	printf("nearsing p %2d qd %2d %-13s: %s%.3g ms a target (%ld nodes), 1 thread\n", p, qd,
	       both ? "both layers" : "single layer", st ? "FAILED " : "", 1e3 * dt,
	       ns ? shcap_nearsing_nodes(ns) : 0L);
	shcap_nearsing_free(ns);
	free(x), free(g), free(mu), free(x0), free(u);
}

int main(void)
{
	for (int p = 8; p <= 12; p += 4)
		for (int both = 0; both < 2; both++)
			near_cost(p, both);
	const int ns[] = { 1, 2, 4, 8, 16, 32 }, nn = sizeof ns / sizeof *ns;
	const int ps[] = { 8, 12 };

	printf("bench-kernelsum: direct single-layer sum with Blake's images, all nodes of N "
	       "bodies on the degree-p grid (seconds per evaluation, best of 2-5)\n");
	printf("%4s %4s %8s %12s %12s %10s\n", "p", "N", "nodes", "1 thread", "2 threads",
	       "ns/pair(1)");
	for (int k = 0; k < 2; k++) {
		const int p = ps[k];
		double t1[6], t2[6];
		for (int i = 0; i < nn; i++) {
			const double n = (double)ns[i] * (p + 1) * (2 * p + 2);
			t1[i] = one_eval(ns[i], p, 1);
			t2[i] = one_eval(ns[i], p, 2);
			printf("%4d %4d %8.0f %12.4g %12.4g %10.2f\n", p, ns[i], n, t1[i], t2[i],
			       1e9 * t1[i] / (n * n));
		}
		printf("     p %d: growth from N = 8 to 32: N^%.2f (1 thread), N^%.2f (2 threads)\n", p,
		       log(t1[5] / t1[3]) / log(4.0), log(t2[5] / t2[3]) / log(4.0));
	}
	return 0;
}
