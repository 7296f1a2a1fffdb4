/* Micro-benchmark of lib/green: nanoseconds per kernel evaluation in the pattern of a
 * velocity evaluation, u(x_a) += K(x_a, y_b)·f_b over all pairs of N points on a sphere
 * of radius 1 at height 1.5 above the wall, and for the double layer
 * w(x_a) += D(x_a, x_b; n_b)·u_b (n_b the sphere's normal). "stress27" forms the
 * whole stress tensor T(x_b, x_a) and contracts it with n_b in the loop, the cost the
 * contracted double-layer kernels avoid. Single thread; timings only, no assertions.
 * "inline" is the header definition inlined into the loop, "call" the external
 * definition in libshcap.a reached through a function pointer (no inlining). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "green.h"
#include "bench.h"

enum { N = 2048, REPS = 9 };

typedef void kernel_fn(const double x[3], const double y[3], double K[9]);

static double pts[N][3], nrm[N][3], frc[N][3], vel[N][3];

static void stokeslet_xy(const double x[3], const double y[3], double K[9])
{
	const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };

	shcap_green_stokeslet(r, K);
}

/* The loop body is written once per kernel so that the inline variants really inline. */
#define SWEEP(CALL)                                                                     \
	for (int a = 0; a < N; a++) {                                                   \
		double u0 = 0, u1 = 0, u2 = 0, K[9];                                    \
		for (int b = 0; b < N; b++) {                                           \
			if (b == a && skip_self)                                        \
				continue;                                               \
			CALL(pts[a], pts[b], K);                                        \
			u0 += K[0] * frc[b][0] + K[1] * frc[b][1] + K[2] * frc[b][2];   \
			u1 += K[3] * frc[b][0] + K[4] * frc[b][1] + K[5] * frc[b][2];   \
			u2 += K[6] * frc[b][0] + K[7] * frc[b][1] + K[8] * frc[b][2];   \
		}                                                                       \
		vel[a][0] = u0, vel[a][1] = u1, vel[a][2] = u2;                         \
	}

static void double_layer_xy(const double x0[3], const double x[3], const double n[3],
                            double D[9])
{
	const double r[3] = { x0[0] - x[0], x0[1] - x[1], x0[2] - x[2] };

	shcap_green_double_layer(r, n, D);
}

/* D_ji = T_ijk(x, x0) n_k from the 27 components (as a caller without the contracted
 * kernels would). */
static void stress27_xy(const double x0[3], const double x[3], const double n[3],
                        double D[9])
{
	double T[27];

	shcap_green_blake_stress(x, x0, T);
	for (int j = 0; j < 3; j++)
		for (int i = 0; i < 3; i++)
			D[3 * j + i] = T[9 * i + 3 * j] * n[0] + T[9 * i + 3 * j + 1] * n[1] +
			               T[9 * i + 3 * j + 2] * n[2];
}

typedef void dl_fn(const double x0[3], const double x[3], const double n[3], double D[9]);

#define SWEEP_DL(CALL)                                                                  \
	for (int a = 0; a < N; a++) {                                                   \
		double u0 = 0, u1 = 0, u2 = 0, K[9];                                    \
		for (int b = 0; b < N; b++) {                                           \
			if (b == a && skip_self)                                        \
				continue;                                               \
			CALL(pts[a], pts[b], nrm[b], K);                                \
			u0 += K[0] * frc[b][0] + K[1] * frc[b][1] + K[2] * frc[b][2];   \
			u1 += K[3] * frc[b][0] + K[4] * frc[b][1] + K[5] * frc[b][2];   \
			u2 += K[6] * frc[b][0] + K[7] * frc[b][1] + K[8] * frc[b][2];   \
		}                                                                       \
		vel[a][0] = u0, vel[a][1] = u1, vel[a][2] = u2;                         \
	}

static double checksum(void)
{
	double s = 0;

	for (int a = 0; a < N; a++)
		s += vel[a][0] + vel[a][1] + vel[a][2];
	return s;
}

#define BENCH(name, CALL, self) BENCH_WITH(name, SWEEP, CALL, self)
#define BENCH_DL(name, CALL, self) BENCH_WITH(name, SWEEP_DL, CALL, self)
#define BENCH_WITH(name, LOOP, CALL, self)                                              \
	do {                                                                            \
		int skip_self = (self);                                                 \
		double best = INFINITY, sum = 0;                                        \
		for (int rep = 0; rep < REPS; rep++) {                                  \
			double t0 = bench_now();                                              \
			LOOP(CALL);                                                     \
			best = fmin(best, bench_now() - t0);                                  \
			sum = checksum();                                               \
		}                                                                       \
		double evals = (double)N * (skip_self ? N - 1 : N);                     \
		printf("%-26s %7.2f ns/eval  (%.3g evals, checksum %.6g)\n", name,      \
		       1e9 * best / evals, evals, sum);                                 \
	} while (0)

int main(void)
{
	/* Fibonacci points on the unit sphere centred at (0, 1.5, 0); smooth load. */
	for (int k = 0; k < N; k++) {
		double z = 1 - (2 * k + 1.0) / N, s = sqrt(1 - z * z), ph = 2.399963229728653 * k;
		pts[k][0] = s * cos(ph), pts[k][1] = 1.5 + z, pts[k][2] = s * sin(ph);
		nrm[k][0] = s * cos(ph), nrm[k][1] = z, nrm[k][2] = s * sin(ph);
		frc[k][0] = z, frc[k][1] = pts[k][0], frc[k][2] = 0.5;
	}
	kernel_fn *volatile image_call = shcap_green_blake_image;
	kernel_fn *volatile blake_call = shcap_green_blake;
	dl_fn *volatile dl_image_call = shcap_green_blake_double_layer_image;
	dl_fn *volatile dl_blake_call = shcap_green_blake_double_layer;

	printf("bench-green: N = %d points, all pairs, best of %d, single thread\n", N, REPS);
	BENCH("blake_image (inline)", shcap_green_blake_image, 0);
	BENCH("blake_image (call)", image_call, 0);
	BENCH("blake (inline)", shcap_green_blake, 1);
	BENCH("blake (call)", blake_call, 1);
	BENCH("stokeslet (inline)", stokeslet_xy, 1);
	BENCH_DL("double_layer (inline)", double_layer_xy, 1);
	BENCH_DL("blake_dl_image (inline)", shcap_green_blake_double_layer_image, 0);
	BENCH_DL("blake_dl_image (call)", dl_image_call, 0);
	BENCH_DL("blake_dl (inline)", shcap_green_blake_double_layer, 1);
	BENCH_DL("blake_dl (call)", dl_blake_call, 1);
	BENCH_DL("blake stress27 (inline)", stress27_xy, 1);
	return 0;
}
