/* Benchmark of lib/stokes: seconds per velocity evaluation for p = 8, 12, 16, 24 (q = 2p),
 * 1 and 2 OpenMP threads, unbounded and with a wall, and the growth exponent fitted in p
 * (least squares of log t against log p). A deformed capsule (radius about 1) with a
 * smooth load, centre at height 2, so that the image part uses its degree-q grid.
 * Times are the best of repeated calls (the machine may be shared); the CPU time of the
 * 1-thread calls is printed too, as it is less affected by other load. No assertions. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <omp.h>

#include "sht.h"
#include "status.h"
#include "stokes.h"
#include "bench.h"

static void shape(double th, double ph, double X[3])
{
	double r = 1 + 0.15 * sin(th) * sin(th) * cos(2 * ph) + 0.1 * cos(th) * sin(th) * sin(ph);
	X[0] = r * sin(th) * cos(ph);
	X[1] = 2 + r * sin(th) * sin(ph);
	X[2] = r * cos(th);
}

/* Best wall time (and best process CPU time) of calls totalling at least `budget`
 * seconds (and at least 3 calls). */
static double best_time(shcap_stokes *st, const double *xc, const double *fdS, double *u,
                        double budget, double *cpu)
{
	double best = INFINITY, t0 = bench_now();
	int n = 0;

	*cpu = INFINITY;
	while (n < 3 || bench_now() - t0 < budget) {
		double t = bench_now(), c = bench_clock(CLOCK_PROCESS_CPUTIME_ID);
		if (shcap_stokes_velocity(st, xc, fdS, u)) {
			fprintf(stderr, "bench-stokes: %s\n", shcap_errmsg());
			exit(1);
		}
		t = bench_now() - t;
		c = bench_clock(CLOCK_PROCESS_CPUTIME_ID) - c;
		best = t < best ? t : best;
		*cpu = c < *cpu ? c : *cpu;
		n++;
	}
	return best;
}

int main(void)
{
	const int ps[] = { 8, 12, 16, 24 }, np = sizeof ps / sizeof *ps;
	double t[4][2][2], cpu[4][2][2]; /* [p][wall][threads-1] */

	printf("# bench-stokes: seconds per shcap_stokes_velocity, q = 2p (best of repeats;\n"
	       "# in brackets the CPU time of the 1-thread calls)\n");
	printf("#  p    q  unbounded 1 thr        2 thr  wall 1 thr           2 thr\n");
	for (int i = 0; i < np; i++) {
		const int p = ps[i], q = 2 * p;
		shcap_sht *sp = shcap_sht_alloc(p), *sq = shcap_sht_alloc(q);
		const size_t npp = shcap_sht_npoints(sp), npq = shcap_sht_npoints(sq);
		const size_t ncp = shcap_sht_ncoef(p);
		double *g = malloc(3 * npp * sizeof *g), *xc = malloc(3 * ncp * sizeof *xc);
		double *f = malloc(3 * npq * sizeof *f), *u = malloc(3 * npp * sizeof *u);
		const double *ct = shcap_sht_cos_theta(sp), *ctq = shcap_sht_cos_theta(sq);
		int nl = shcap_sht_nlon(sp), nlq = shcap_sht_nlon(sq);

		for (int j = 0; j <= p; j++)
			for (int k = 0; k < nl; k++) {
				double X[3];
				shape(acos(ct[j]), shcap_sht_phi(sp, k), X);
				for (int d = 0; d < 3; d++)
					g[d * npp + j * nl + k] = X[d];
			}
		for (int d = 0; d < 3; d++)
			shcap_sht_analyse(sp, g + d * npp, xc + d * ncp);
		for (int j = 0; j <= q; j++)
			for (int k = 0; k < nlq; k++) {
				double th = acos(ctq[j]), ph = shcap_sht_phi(sq, k);
				size_t n = (size_t)j * nlq + k;
				f[n] = 1 + 0.3 * cos(th);
				f[npq + n] = sin(th) * sin(2 * ph);
				f[2 * npq + n] = 0.2 * cos(ph);
			}
		for (int wall = 0; wall < 2; wall++) {
			omp_set_num_threads(2);
			shcap_stokes *st = shcap_stokes_alloc(p, q, wall);
			if (!st) {
				fprintf(stderr, "bench-stokes: %s\n", shcap_errmsg());
				return 1;
			}
			for (int th = 1; th <= 2; th++) {
				omp_set_num_threads(th);
				t[i][wall][th - 1] = best_time(st, xc, f, u, p < 20 ? 1.0 : 3.0,
				                               &cpu[i][wall][th - 1]);
			}
			shcap_stokes_free(st);
		}
		printf("  %2d  %3d  %.5f (%.5f)  %.5f  %.5f (%.5f)  %.5f\n", p, q, t[i][0][0],
		       cpu[i][0][0], t[i][0][1], t[i][1][0], cpu[i][1][0], t[i][1][1]);
		free(g), free(xc), free(f), free(u);
		shcap_sht_free(sp), shcap_sht_free(sq);
	}
	printf("# growth exponent b of t = c p^b (least squares over p = 8..24):\n#   ");
	for (int c = 0; c < 6; c++) {
		const int wall = c / 3 % 2, th = c % 3 == 1 ? 2 : 1, usecpu = c % 3 == 2;
		double sx = 0, sy = 0, sxx = 0, sxy = 0;
		for (int i = 0; i < np; i++) {
			double x = log(ps[i]);
			double y = log(usecpu ? cpu[i][wall][0] : t[i][wall][th - 1]);
			sx += x, sy += y, sxx += x * x, sxy += x * y;
		}
		printf(" %s %s: %.2f%s", wall ? "wall" : "unbounded",
		       usecpu ? "cpu" : th == 1 ? "1 thr" : "2 thr",
		       (np * sxy - sx * sy) / (np * sxx - sx * sx), c == 2 ? "\n#   " : "");
	}
	printf("\n#    speed-up with 2 threads at p = 16: unbounded %.2f, wall %.2f\n",
	       t[2][0][0] / t[2][0][1], t[2][1][0] / t[2][1][1]);
	return 0;
}
