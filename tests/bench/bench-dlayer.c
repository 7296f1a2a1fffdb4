/* Benchmark of the double layer of lib/stokes against its single layer: seconds per
 * shcap_stokes_velocity, per _double_layer_prepare and per _double_layer_apply (one GMRES
 * iteration of a viscosity contrast, bie.h), one thread, with a wall (centre height 2,
 * image grid of degree q), for the target degrees p + 1 of a capsule of degree p and the
 * lowest and highest quadrature rungs (5/8 of 2p and 2p). Best of repeats. No assertions. */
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

static void die(void)
{
	fprintf(stderr, "bench-dlayer: %s\n", shcap_errmsg());
	exit(1);
}

enum { SL, PREP, APPLY };

/* Best time of one of the three calls over at least 0.3 s and 3 calls. */
static double best(shcap_stokes *st, int what, const double *xc, const double *f,
                   const double *uc, double *out)
{
	double b = INFINITY, t0 = bench_now();

	for (int n = 0; n < 3 || bench_now() - t0 < 0.3; n++) {
		double t = bench_now();
		int r = what == SL ? shcap_stokes_velocity(st, xc, f, out) :
		        what == PREP ? shcap_stokes_double_layer_prepare(st, xc, f) :
		        shcap_stokes_double_layer_apply(st, uc, out);
		if (r)
			die();
		t = bench_now() - t;
		b = t < b ? t : b;
	}
	return b;
}

static void row(int p, int q)
{
	shcap_sht *sp = shcap_sht_alloc(p), *sq = shcap_sht_alloc(q);
	const size_t npp = shcap_sht_npoints(sp), npq = shcap_sht_npoints(sq), ncp = shcap_sht_ncoef(p);
	double *g = malloc(3 * npp * sizeof *g), *xc = malloc(3 * ncp * sizeof *xc);
	double *f = malloc(3 * npq * sizeof *f), *u = malloc(3 * npp * sizeof *u);
	double *uc = malloc(3 * ncp * sizeof *uc), t[3];
	shcap_stokes *st = shcap_stokes_alloc(p, q, 1);
	int nl = shcap_sht_nlon(sp);

	if (!st || !sp || !sq)
		die();
	for (int j = 0; j <= p; j++)
		for (int k = 0; k < nl; k++) {
			double X[3];
			shape(acos(shcap_sht_cos_theta(sp)[j]), shcap_sht_phi(sp, k), X);
			for (int d = 0; d < 3; d++)
				g[d * npp + j * nl + k] = X[d];
		}
	for (int d = 0; d < 3; d++)
		shcap_sht_analyse(sp, g + d * npp, xc + d * ncp);
	/* load and normal: any smooth field serves for timing; the density: the position */
	for (size_t i = 0; i < 3 * npq; i++)
		f[i] = cos(0.001 * i);
	for (size_t i = 0; i < 3 * ncp; i++)
		uc[i] = xc[i];
	t[SL] = best(st, SL, xc, f, NULL, u);
	t[PREP] = best(st, PREP, xc, f, NULL, NULL);
	t[APPLY] = best(st, APPLY, xc, f, uc, u);
	printf("%4d %4d  %10.5f %10.5f %10.5f  %6.2f\n", p, q, t[SL], t[PREP], t[APPLY],
	       t[APPLY] / t[SL]);
	shcap_stokes_free(st);
	shcap_sht_free(sp), shcap_sht_free(sq);
	free(g), free(xc), free(f), free(u), free(uc);
}

int main(void)
{
	const int ps[] = { 8, 12, 16 };

	omp_set_num_threads(1);
	printf("# bench-dlayer: seconds per call, 1 thread, wall (targets of degree p + 1)\n");
	printf("# p+1    q  single-lyr    prepare      apply  apply/single\n");
	for (int i = 0; i < 3; i++) {
		int p = ps[i];
		row(p + 1, (2 * p * 5 + 7) / 8 < p + 1 ? p + 1 : (2 * p * 5 + 7) / 8);
		row(p + 1, 2 * p);
	}
	return 0;
}
