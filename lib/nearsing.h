/* Near-singular layer potentials of one body at targets close to its surface: the term of
 * body j at body i's nodes when the two nearly touch, where the plain quadrature of the
 * kernel sum (kernelsum.h) fails (its error at q = 12: 2e-3 at a gap of 0.2 a, 7e-2 at
 * 0.02 a; t-kernelsum prints the table).
 *
 * Method: a graded polar rule about the target's nearest surface point, the off-surface
 * extension of the rotation method that stokes.c uses on the surface (Graham & Sloan
 * 2002). The parameter sphere is rotated so that the nearest point's parameter direction
 * s* is the pole; in the rotated angles (θ', φ') the integrand of a target at distance d
 * is peaked over θ' ~ d/L (L the local stretch |∂X/∂θ'|) and smooth in φ', so θ' is split
 * into panels [0, θ0], [θ0, 2θ0], ... (θ0 = d/L, doubling up to π/4, then panels of
 * width at most π/4 to π), each with a Gauss-Legendre rule, times M equispaced φ'. The
 * rotation keeps the parameter sphere's area (dΩ = sin θ' dθ' dφ'), so a density given
 * per unit parameter area is integrated as it is. The fields' coefficients are rotated
 * (the real harmonics' rotation matrices, Ivanic & Ruedenberg's recurrence: O(L³) a
 * target), so that each θ' ring is a latitude of the rotated expansion: one Legendre
 * table a ring, O(L²) a field a ring and O(L) a node. The nearest point is found by
 * Gauss-Newton from the nearest node of the degree-p grid (it need only be within a
 * small fraction of d: the rule is graded about it). With the wall the whole kernel
 * (Blake's) is integrated by the same rule: its image part is smooth there. Cost
 * (bench-kernelsum): about 4800 nodes and 1.5-4 ms a target at p 12, qd 24.
 *
 * Normalisation as kernelsum.h (no 1/(8π)): for a target x0,
 *     u(x0) = ∫ S(x0, X)·g dΩ + ∫ D(x0, X; μ)·v dΩ,
 * X(s) the surface (3 fields of degree p), g a force density per unit parameter area
 * (f dS/dΩ: 3 fields of degree qd), μ = n dS/dΩ and v a double-layer density (3 fields
 * each of degree qd, or NULL). */
#ifndef SHCAP_NEARSING_H
#define SHCAP_NEARSING_H

#include <stddef.h>

typedef struct shcap_nearsing shcap_nearsing;

/* Tables for positions of degree p and densities of degree qd (1 <= p, qd <= 128), with
 * M = nphi equispaced φ' and ngl Gauss-Legendre nodes a panel (0: the defaults 2qd + 2
 * and 12). NULL with shcap_errmsg() on failure. */
shcap_nearsing *shcap_nearsing_alloc(int p, int qd, int nphi, int ngl);
void shcap_nearsing_free(shcap_nearsing *ns);

/* Bind the body: x_coef[3 (p+1)²] its position, g_coef[3 (qd+1)²] the force density (or
 * NULL), mu_coef and v_coef[3 (qd+1)²] the double layer (both or neither). The arrays are
 * read, not copied, until the next bind; the degree-p grid of x is synthesised here. */
int shcap_nearsing_bind(shcap_nearsing *ns, const double *x_coef, const double *g_coef,
                        const double *mu_coef, const double *v_coef);

/* u[3m] at the m targets x0[3m] (outside the body, not on it), with Blake's images when
 * wall is set (targets and surface above y = 0). Returns 0, SHCAP_EINVAL (unbound, a
 * target on the surface or below the wall), SHCAP_ENOMEM or SHCAP_ENUMERIC. */
int shcap_nearsing_velocity(shcap_nearsing *ns, size_t m, const double *x0, int wall,
                            double *u);

/* The distance from x0 to the bound surface and the parameter direction s[3] of its
 * nearest point (Gauss-Newton from the nearest grid node). */
int shcap_nearsing_nearest(shcap_nearsing *ns, const double x0[3], double *dist, double s[3]);

/* Quadrature nodes of the last target's rule (for benchmarks). */
long shcap_nearsing_nodes(const shcap_nearsing *ns);

#endif
