/* make bench: seconds per analysis + synthesis pair of one scalar field, p = 8 ... 64,
 * and the growth exponent against p (the transforms are O(p^3)). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "sht.h"
#include "bench.h"

int main(void)
{
	int ps[] = { 8, 16, 32, 64 }, np = 4;
	double sec[4];

	printf("# sht: one analysis + synthesis pair (best of 5 batches)\n");
	printf("%6s %14s %12s\n", "p", "seconds", "exponent");
	for (int i = 0; i < np; i++) {
		shcap_sht *s = shcap_sht_alloc(ps[i]);
		size_t nc = shcap_sht_ncoef(ps[i]), n = shcap_sht_npoints(s);
		double *c = malloc(nc * sizeof *c), *g = malloc(n * sizeof *g), best = INFINITY;
		int reps = 20000 / (ps[i] * ps[i] / 16 + 1) + 3;

		for (size_t k = 0; k < nc; k++)
			c[k] = 1.0 / (1 + k);
		for (int b = 0; b < 5; b++) {
			double t0 = bench_now();
			for (int r = 0; r < reps; r++) {
				shcap_sht_synthesise(s, c, g);
				shcap_sht_analyse(s, g, c);
			}
			best = fmin(best, (bench_now() - t0) / reps);
		}
		sec[i] = best;
		if (i)
			printf("%6d %14.3e %12.2f\n", ps[i], sec[i], log(sec[i] / sec[i - 1]) / log(2.0));
		else
			printf("%6d %14.3e %12s\n", ps[i], sec[i], "-");
		free(c), free(g);
		shcap_sht_free(s);
	}
	printf("# growth exponent p=8..64: %.2f (O(p^3) transforms: 3)\n",
	       log(sec[np - 1] / sec[0]) / log((double)ps[np - 1] / ps[0]));
	return 0;
}
