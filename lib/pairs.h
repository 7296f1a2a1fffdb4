/* The term of one body in the velocity of another (issue 20): the single layer of a
 * source body's load, with Blake's images when there is a wall, at the nodes of a target
 * body, to a relative accuracy tol at every distance down to contact.
 *
 * How (pairs.c): each target's distance d to the source surface picks its rule. Far
 * targets take the plain quadrature of the kernel sum (kernelsum.h) on the source grid
 * of the lowest degree L of a ladder (8, 12, 16, 24, ... up to 4q: the load truncated to L
 * below q, the load and the surface upsampled above) at which both errors are within
 * tol: the quadrature's, by shcap_kernelsum_degree(d, R, tol), and the truncation's,
 * the load's energy beyond L weighted by rho^2n, rho = R/(R + d) (the field of its
 * degree-n part falls as rho^(n+1)), against the whole so weighted; targets closer than
 * the top degree reaches take the near-singular rule (nearsing.h), a graded polar
 * quadrature about their nearest surface point. The distance is the nearest fine-grid
 * node's less half the node spacing, refined to the nearest point by Gauss-Newton
 * (shcap_nearsing_nearest) within two spacings, signed by the nearest node's normal: a
 * target inside the source is an overlap, reported, not integrated.
 * Normalisation: u += scale * int G(x0, X) g dOmega (green.h, no 1/(8 pi)): the caller
 * passes scale = 1/(8 pi Ca). */
#ifndef SHCAP_PAIRS_H
#define SHCAP_PAIRS_H

#include <stddef.h>

#include "capsule.h"

typedef struct shcap_pairs shcap_pairs;

/* For sources of degree p with loads of fine degree q, with or without the wall, to the
 * relative accuracy tol (0 < tol < 1). NULL with shcap_errmsg() on failure. */
shcap_pairs *shcap_pairs_alloc(int p, int q, int wall, double tol);
void shcap_pairs_free(shcap_pairs *pp);
int shcap_pairs_set_tol(shcap_pairs *pp, double tol);

/* The source for the later _add calls: x_coef (3 (p+1)^2) its surface, load its last
 * load (shcap_capsule_last_load, the same surface), both read, not copied, until the
 * next bind. */
int shcap_pairs_bind(shcap_pairs *pp, const double *x_coef,
                     const struct shcap_capsule_load *load);

/* The source's double layer for the later _add calls, in place of its single layer:
 * u += scale * int D(x0, X; n dS/dOmega) v dOmega (green.h, no 1/(8 pi); the caller passes
 * scale = (1 - lambda)/(8 pi)), v_coef (3 (vdeg+1)^2, vdeg <= q) the density, read, not
 * copied; x_coef and load as _bind (the load for the distances, its force unused). The
 * rules are chosen as for the single layer, the density's energy in place of the load's;
 * the plain rules take the n dS of the surface resized to their degree (a closed surface,
 * on which a rigid density's layer vanishes outside: the check of t-pairs), the
 * near-singular rule n dS/dOmega of degree q. */
int shcap_pairs_bind_double_layer(shcap_pairs *pp, const double *x_coef,
                                  const struct shcap_capsule_load *load,
                                  const double *v_coef, int vdeg);

/* u[3m] += scale times the source's velocity at the m targets x0[3m] (point after
 * point); *gap (may be NULL) the smallest signed distance of a target to the source
 * surface, accurate (to the nearest point) where it is below two node spacings.
 * Returns 0; SHCAP_EUNSTABLE when a target lies on or inside the source (u untouched);
 * SHCAP_ENOMEM, SHCAP_EINVAL (unbound, a target below the wall) or SHCAP_ENUMERIC. */
int shcap_pairs_add(shcap_pairs *pp, size_t m, const double *x0, double scale, double *u,
                    double *gap);

/* The rules: _rules() of them, rule l < _rules() - 1 the plain sum of degree
 * _rule_degree(l), ascending, the last the near-singular rule (degree 0). At most
 * SHCAP_PAIRS_RULES_MAX. */
#define SHCAP_PAIRS_RULES_MAX 16
int shcap_pairs_rules(const shcap_pairs *pp);
int shcap_pairs_rule_degree(const shcap_pairs *pp, int l);
/* Put every later target on rule l, or back on the automatic choice (-1): for tests
 * and benchmarks. SHCAP_EINVAL for another l. */
int shcap_pairs_set_rule(shcap_pairs *pp, int l);
/* Targets so far by rule (SHCAP_PAIRS_RULES_MAX entries, the unused ones 0). */
void shcap_pairs_counts(const shcap_pairs *pp, long counts[SHCAP_PAIRS_RULES_MAX]);

#endif
