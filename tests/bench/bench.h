/* What the benchmarks share: clocks, and the paper's initial sphere. Header only. */
#ifndef SHCAP_BENCH_H
#define SHCAP_BENCH_H

#include <math.h>
#include <stddef.h>
#include <time.h>

#include "sht.h"

/* Seconds on the clock id (CLOCK_MONOTONIC: wall; CLOCK_PROCESS_CPUTIME_ID: the
 * process's CPU time, all threads, less disturbed by other jobs on the machine). */
static inline double bench_clock(clockid_t id)
{
	struct timespec ts;

	clock_gettime(id, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static inline double bench_now(void) { return bench_clock(CLOCK_MONOTONIC); }

/* x[3 ncoef(p)], zeroed: the unit sphere with its centre at height h above the wall
 * y = 0, as position coefficients (x = sin θ cos φ, y = h + sin θ sin φ, z = cos θ). */
static inline void bench_sphere(double *x, int p, double h)
{
	size_t nc = shcap_sht_ncoef(p);
	double s = sqrt(4 * M_PI / 3);

	x[shcap_sht_index(1, 1)] = s;
	x[nc + shcap_sht_index(1, -1)] = s;
	x[nc] = h * sqrt(4 * M_PI);
	x[2 * nc + shcap_sht_index(1, 0)] = s;
}

#endif
