/* The error estimate of a run: the companion's degree, the space factor and the
 * combination of the two parts (estimate.h). */
#include <math.h>
#include <stddef.h>

#include "estimate.h"
#include "sht.h"

int shcap_estimate_degree(int p)
{
	if (p < SHCAP_ESTIMATE_PMIN)
		return -1;
	return (p + 1) / 2 > 4 ? (p + 1) / 2 : 4;
}

/* Norm of the coefficients of degrees k - 1 and k of u (3 x (p+1)^2). */
static double degree_pair_norm(int p, const double *u, int k)
{
	size_t nc = shcap_sht_ncoef(p);
	double s = 0;

	for (int c = 0; c < 3; c++)
		for (int n = k - 1; n <= k; n++)
			for (int m = -n; m <= n; m++) {
				double v = u[c * nc + shcap_sht_index(n, m)];
				s += v * v;
			}
	return sqrt(s);
}

double shcap_estimate_space_factor(int p, int pc, const double *u)
{
	double tp = degree_pair_norm(p, u, p), tc = degree_pair_norm(p, u, pc);

	if (!(tc > 0))
		return tp > 0 ? 1 : 0;
	return fmin(1, pow(tp / tc, SHCAP_ESTIMATE_BETA));
}

double shcap_estimate_error(double q, double q_space, double q_time, double factor)
{
	double es = factor * fabs(q - q_space), et = fabs(q_time - q);

	return (isnan(es) ? 0 : es) + (isnan(et) ? 0 : et);
}
