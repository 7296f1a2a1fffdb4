/* The direct Stokes kernel sum (kernelsum.h): every target against every source. */
#include <math.h>

#include "green.h"
#include "kernelsum.h"
#include "status.h"

/* Above the wall (or on it), as Blake's tensor needs: y >= 0 for a target, > 0 for a
 * source (a pole on the wall carries no flow and its image coincides with it). */
static int below_wall(size_t n, const double *x, int strict)
{
	for (size_t i = 0; i < n; i++)
		if (strict ? !(x[3 * i + 1] > 0) : !(x[3 * i + 1] >= 0))
			return 1;
	return 0;
}

static int check_args(const struct shcap_kernelsum_sources *src, size_t m,
                      const double *x, int flags, double eps, const double *u)
{
	if (!src || (src->n && !src->y) || (m && (!x || !u)))
		return shcap_error(SHCAP_EINVAL, "kernel sum: missing positions or output");
	if (!!src->dl_normal != !!src->dl_density)
		return shcap_error(SHCAP_EINVAL, "kernel sum: a double layer needs its normals "
		                   "and its density");
	if (!(eps >= 0 && eps < 1))
		return shcap_error(SHCAP_EINVAL, "kernel sum: precision %g not in [0, 1)", eps);
	if (flags & ~SHCAP_KERNELSUM_WALL)
		return shcap_error(SHCAP_EINVAL, "kernel sum: unknown flags %#x", (unsigned)flags);
	if ((flags & SHCAP_KERNELSUM_WALL) &&
	    (below_wall(src->n, src->y, 1) || below_wall(m, x, 0)))
		return shcap_error(SHCAP_EINVAL, "kernel sum: a point below the wall y = 0");
	return 0;
}

/* u += S(x, y)·q, S = G0 + (with the wall) Blake's image. */
static inline void add_stokeslet(const double x[3], const double y[3], const double q[3],
                                 const double r[3], double ir, int wall, double u[3])
{
	const double ir3 = ir * ir * ir;
	const double rq = (r[0] * q[0] + r[1] * q[1] + r[2] * q[2]) * ir3;

	for (int i = 0; i < 3; i++)
		u[i] += q[i] * ir + r[i] * rq;
	if (wall) {
		double S[9];
		shcap_green_blake_image(x, y, S);
		for (int i = 0; i < 3; i++)
			u[i] += S[3 * i] * q[0] + S[3 * i + 1] * q[1] + S[3 * i + 2] * q[2];
	}
}

/* u += D(x, y; m)·v, the double-layer kernel (green.h) with m = n dS. */
static inline void add_double_layer(const double x[3], const double y[3], const double m[3],
                                    const double v[3], const double r[3], int wall,
                                    double u[3])
{
	double D[9];

	if (wall)
		shcap_green_blake_double_layer(x, y, m, D);
	else
		shcap_green_double_layer(r, m, D);
	for (int j = 0; j < 3; j++)
		u[j] += D[3 * j] * v[0] + D[3 * j + 1] * v[1] + D[3 * j + 2] * v[2];
}

int shcap_kernelsum_velocity(const struct shcap_kernelsum_sources *src, size_t m,
                             const double *x, int flags, double eps, double *u)
{
	int st = check_args(src, m, x, flags, eps, u);
	if (st)
		return st;
	const int wall = flags & SHCAP_KERNELSUM_WALL;
	const size_t n = src->n;
	const double *y = src->y, *q = src->force, *mn = src->dl_normal, *v = src->dl_density;

	#pragma omp parallel for schedule(static)
	for (size_t t = 0; t < m; t++) {
		const double *xt = x + 3 * t;
		double ut[3] = { 0, 0, 0 };
		for (size_t s = 0; s < n; s++) {
			const double *ys = y + 3 * s;
			const double r[3] = { xt[0] - ys[0], xt[1] - ys[1], xt[2] - ys[2] };
			const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
			if (r2 == 0)
				continue;
			if (q)
				add_stokeslet(xt, ys, q + 3 * s, r, 1.0 / sqrt(r2), wall, ut);
			if (mn)
				add_double_layer(xt, ys, mn + 3 * s, v + 3 * s, r, wall, ut);
		}
		for (int i = 0; i < 3; i++)
			u[3 * t + i] = ut[i];
	}
	return 0;
}

int shcap_kernelsum_degree(double gap, double R, double tol, int dmin)
{
	const double x = (-0.9 - log10(tol)) / 0.6;   /* the wanted d gap/R */
	const double d = ceil(x * R / gap);

	if (!(d < 1e6))
		return 1000000;
	return d > dmin ? (int)d : dmin;
}
