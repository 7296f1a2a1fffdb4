/* Micro-benchmark of lib/membrane: milliseconds per load evaluation (shcap_membrane_load,
 * neo-Hookean and Skalak) at p = 8, 16, 24, 32 with q = 2p, on a sphere stretched by 10 %
 * along x plus a small random perturbation. Single thread; timings only, no assertions. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "membrane.h"
#include "sht.h"
#include "status.h"
#include "bench.h"

/* Reference unit sphere and current shape, 3 x (p+1)^2 coefficients each. */
static void shapes(int p, double *ref, double *cur)
{
	size_t nc = shcap_sht_ncoef(p);
	double c1 = sqrt(4 * 3.14159265358979323846 / 3); /* X = c1 Y_11, Y = c1 Y_1-1, Z = c1 Y_10 */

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

int main(void)
{
	static const int ps[] = { 8, 16, 24, 32 };
	static const int laws[] = { SHCAP_LAW_NEOHOOKEAN, SHCAP_LAW_SKALAK };

	printf("%4s %4s %7s %12s %12s\n", "p", "q", "nodes", "neoHk ms", "Skalak ms");
	for (size_t r = 0; r < sizeof ps / sizeof *ps; r++) {
		int p = ps[r], q = 2 * p;
		size_t nc = shcap_sht_ncoef(p);
		double *ref = malloc(6 * nc * sizeof *ref), *cur = ref + 3 * nc, ms[2];
		size_t np = 0;

		shapes(p, ref, cur);
		for (int l = 0; l < 2; l++) {
			shcap_membrane *m = shcap_membrane_alloc(p, q, ref, laws[l], 1.0);
			double *f, *dS, t0, t;
			int calls = 0;

			if (!m) {
				fprintf(stderr, "bench-membrane: %s\n", shcap_errmsg());
				return 1;
			}
			np = shcap_membrane_npoints(m);
			f = malloc(4 * np * sizeof *f);
			dS = f + 3 * np;
			shcap_membrane_load(m, cur, f, dS); /* warm-up */
			t0 = bench_now();
			do {
				if (shcap_membrane_load(m, cur, f, dS)) {
					fprintf(stderr, "bench-membrane: %s\n", shcap_errmsg());
					return 1;
				}
				calls++;
			} while ((t = bench_now() - t0) < 0.5 || calls < 5);
			ms[l] = 1e3 * t / calls;
			free(f);
			shcap_membrane_free(m);
		}
		printf("%4d %4d %7zu %12.3f %12.3f\n", p, q, np, ms[0], ms[1]);
		free(ref);
	}
	return 0;
}
