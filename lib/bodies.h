/* The set of bodies of a scene and their interactions (issue 20): N capsules or drops
 * (capsule.h) above the wall, each with its own reference and state, and the term of
 * every body in every other's velocity,
 *     u_i(x0) = u_i,self(x0) + sum_{j != i} 1/(8 pi Ca) int_{S_j} G(x0, X) f_j dS_j,
 * G Blake's tensor with a wall, each pair term resolved at every distance (pairs.h). The
 * state of the set is the bodies' states one after another, 3 (p+1)^2 coefficients each.
 * One body is the capsule itself: every call goes straight to it, nothing else is
 * allocated or evaluated, and its results are the capsule's bit for bit.
 * With a viscosity contrast (lambda != 1) the velocities solve the second-kind equation
 * of all bodies together: on every S_i
 *     (1+lambda)/2 u_i - (1-lambda)/(8 pi) sum_j int_{S_j} D(x0, X; n) u_j dS_j
 *         = u_inf + sum_j 1/(8 pi Ca) int_{S_j} G(x0, X) f_j dS_j
 * (green.h's D, principal value for j = i), the self terms each capsule's (bie.h), the
 * others' single and double layers (pairs.h) its external velocity
 * (shcap_capsule_velocity_finish), by block Jacobi sweeps (bodies.c) until the coupled
 * residual is within the capsules' GMRES tolerance (shcap_capsule_set_solve_tol) of
 * the right-hand side. */
#ifndef SHCAP_BODIES_H
#define SHCAP_BODIES_H

#include <stddef.h>

#include "capsule.h"

typedef struct shcap_bodies shcap_bodies;

/* nbody bodies of degree p and fine degree q in one scene, ref the references
 * (nbody x 3 (p+1)^2, body after body). NULL with shcap_errmsg() on failure. */
shcap_bodies *shcap_bodies_alloc(int nbody, int p, int q, const double *ref,
                                 const struct shcap_scene *scene);
/* The one body cap as a set (cap not owned: freed by its owner after the set). */
shcap_bodies *shcap_bodies_wrap(shcap_capsule *cap);
void shcap_bodies_free(shcap_bodies *b);

int shcap_bodies_count(const shcap_bodies *b);
shcap_capsule *shcap_bodies_capsule(const shcap_bodies *b, int i);
/* Doubles in the state of the set: nbody 3 (p+1)^2. */
size_t shcap_bodies_size(const shcap_bodies *b);

/* The single layer's quadrature tolerance of every body (shcap_capsule_set_quad_tol)
 * and the relative accuracy of the pair terms (0: SHCAP_BODIES_PAIR_TOL). */
#define SHCAP_BODIES_PAIR_TOL 1e-6
int shcap_bodies_set_quad_tol(shcap_bodies *b, double tol);
/* The smallest gap between two surfaces below which an evaluation or a step stops
 * (SHCAP_EUNSTABLE, "contact"): 0 < gap_min (units a). Default SHCAP_BODIES_GAP_MIN. */
#define SHCAP_BODIES_GAP_MIN 1e-3
int shcap_bodies_set_gap_min(shcap_bodies *b, double gap_min);

/* The fluid velocity of every body (x, u: the set's state), as shcap_capsule_velocity;
 * and the motion of the parameterisations, as shcap_capsule_motion. SHCAP_EUNSTABLE when
 * two surfaces come closer than the contact gap. */
int shcap_bodies_velocity(shcap_bodies *b, double t, const double *x, double *u);
int shcap_bodies_motion(shcap_bodies *b, double t, const double *x, double *v);

/* Evaluations of the set so far (calls of _velocity and _motion; for one body the
 * capsule's). */
long shcap_bodies_evals(const shcap_bodies *b);

/* The smallest surface gap of the last evaluation between any two bodies, to their
 * nearest points (shcap_mesh_closest), and the pair (0-based, i < j); INFINITY and -1, -1
 * for one body or before any evaluation. Every evaluation of several bodies measures it
 * first and stops at a contact, so that no velocity of surfaces closer than the contact
 * gap is computed. */
double shcap_bodies_gap(const shcap_bodies *b, int pair[2]);

/* The targets of the pair terms so far by rule, as text: "plain 8: 3920, plain 12: 412,
 * near-singular: 6" (the rules used, pairs.h); "" for one body. */
void shcap_bodies_pair_rules(const shcap_bodies *b, char *buf, size_t len);

/* With a viscosity contrast and N > 1: the coupled solves so far (one an evaluation),
 * their sweeps in all and the most in one (all 0 otherwise). A solve that has not
 * converged in SHCAP_BODIES_SWEEPS_MAX sweeps fails with SHCAP_ENUMERIC. */
#define SHCAP_BODIES_SWEEPS_MAX 60
void shcap_bodies_sweeps(const shcap_bodies *b, long *solves, long *total, int *largest);

/* The terms evaluated: the capsules', "pair-interaction" for N > 1 and
 * "pair-double-layer" for N > 1 with lambda != 1. */
const char *shcap_bodies_terms(const shcap_bodies *b);

#endif
