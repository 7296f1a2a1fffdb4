/* Stokes kernel sums: the velocity that a set of source points induces at a set of
 * targets, through the Stokeslet (single layer) and the double-layer kernel, in free
 * space or with Blake's image system for the wall y = 0 (green.h).
 *
 * This is the one interface of every body-to-body term (STYLE §10): a body's quadrature
 * nodes become sources, their quadrature weights folded into the strengths, and another
 * body's nodes are the targets. It is shaped like the fast summation libraries' calls
 * (FMM3D's stfmm3d, STKFMM: sources with their strengths, targets, what to evaluate, a
 * requested precision), so that a fast multipole method can later replace the direct sum
 * behind it without its callers changing. The implementation here is the direct sum,
 * O(sources x targets), over targets in OpenMP threads; its result does not depend on the
 * thread count (each target's sum runs over the sources in order).
 *
 * Normalisation as green.h (no 1/(8π)), for target x and sources y_s:
 *     u(x) = Σ_s S(x, y_s)·q_s + Σ_s D(x, y_s; m_s)·v_s,
 * S the Stokeslet G0 (free space) or Blake's tensor, q_s a point force (for a single
 * layer, f dS at the node), D the double-layer kernel with m_s = n dS (the outward normal
 * times the area weight) and v_s its density (for a double layer, the surface velocity).
 * Positions in length, strengths in the caller's units; u in strength/length. A pair
 * whose target coincides with its source exactly (r = 0) is left out, as the fast
 * multipole libraries do; closeness is otherwise the caller's affair: the sum is the
 * plain quadrature, accurate only where the targets are far from the sources compared
 * with the nodes' spacing (kernelsum's unit test tabulates its error against the gap). */
#ifndef SHCAP_KERNELSUM_H
#define SHCAP_KERNELSUM_H

#include <stddef.h>

/* A set of source points; a kind of strength not wanted is NULL. */
struct shcap_kernelsum_sources {
	size_t n;              /* number of points */
	const double *y;       /* [3n] positions; with the wall, y[3s+1] > 0 */
	const double *force;   /* [3n] Stokeslet strengths q_s, or NULL */
	const double *dl_normal;  /* [3n] m_s = n dS of the double layer, or NULL */
	const double *dl_density; /* [3n] v_s, given with dl_normal */
};

enum shcap_kernelsum_flags {
	SHCAP_KERNELSUM_WALL = 1 /* Blake's image system for the wall y = 0 */
};

/* u[3m] = the sum above at the m targets x[3m] (with the wall, x[3t+1] >= 0). eps is the
 * requested relative precision of a fast method (the direct sum is exact to round-off and
 * only checks 0 <= eps < 1). Returns 0, or SHCAP_EINVAL for a missing array, a density
 * without its normals, or a source or target below the wall. */
int shcap_kernelsum_velocity(const struct shcap_kernelsum_sources *src, size_t m,
                             const double *x, int flags, double eps, double *u);

/* The degree of the source grid at which the plain sum is accurate to tol (relative) at
 * targets at least gap away from a body whose nodes lie within R of its centre: the
 * smallest d >= dmin with 10^(-0.9 - 0.6 d gap/R) <= tol, the envelope of the errors that
 * t-kernelsum measures on a sphere for gap/R in 0.05..1 and d in 8..128 (the error is a
 * function of d gap/R to within a factor 30, the envelope its worst). 0 < tol < 1,
 * gap > 0, R > 0; the caller decides where the degree is too high for the plain sum and
 * the near-singular rule (nearsing.h) takes over. */
int shcap_kernelsum_degree(double gap, double R, double tol, int dmin);

#endif
