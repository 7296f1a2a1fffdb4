/* The scene and the right-hand side of the dynamics: the velocity of every material
 * point of the membrane (DESIGN §2),
 *     u(x0) = u_inf(x0, t) + 1/(8 pi Ca) int_S G(x0, x) . f(x) dS(x),
 * u_inf = gamma(t) y e_x with gamma(t) = cos(Omega t) (1 in steady shear), G the free-space
 * Stokeslet or Blake's wall tensor; with a viscosity ratio lambda != 1 the equation of
 * the second kind of bie.h, whose double layer the scene's lambda = 1 never computes.
 * With a density difference (scene.gravity = G) the load f gains the hydrostatic jump
 * (G.x) n (derived in capsule.c), which makes the capsule settle.
 * Units: length a, time 1/gamma_max, tension Gs. */
#ifndef SHCAP_CAPSULE_H
#define SHCAP_CAPSULE_H

#include <stddef.h>

#include "scene.h"

typedef struct shcap_capsule shcap_capsule;

/* Capsule of surface degree p, fine degree q, reference shape ref_coef (3 x (p+1)^2) in
 * the given scene (copied). NULL with shcap_errmsg() on failure. */
shcap_capsule *shcap_capsule_alloc(int p, int q, const double *ref_coef,
                                   const struct shcap_scene *scene);
void shcap_capsule_free(shcap_capsule *c);

/* With a viscosity ratio lambda != 1 (scene) the velocity solves the integral equation
 * of the second kind (bie.h) by GMRES until the residual is this part of the right-hand
 * side (relative, L² over the surface), from the previous solution; lambda = 1 needs no
 * equation and allocates none of it. */
#define SHCAP_CAPSULE_SOLVE_TOL 1e-6
/* Set that tolerance, 0 < tol < 1 (SHCAP_EINVAL otherwise; ignored for lambda = 1). */
int shcap_capsule_set_solve_tol(shcap_capsule *c, double tol);
/* That tolerance (0 for lambda = 1). */
double shcap_capsule_solve_tol(const shcap_capsule *c);
/* on != 0: every later solve of that equation starts from the solution of the last
 * one so far instead of the one before it, so that an evaluation's result does not
 * depend on the evaluations in between (no effect for lambda = 1); 0: the default. */
void shcap_capsule_hold_start(shcap_capsule *c, int on);
/* With lambda != 1: precondition the later solves of that equation with its dense
 * operator on the surface of the last evaluation (3 (p+2)^2 double-layer applications
 * and an LU factorisation, once), for many evaluations of shapes close to that one (the
 * columns of the dense operator of a non-spherical reference); one_step != 0: those
 * solves are one preconditioned correction each, for shapes within 1e-7 or so of that
 * surface only (shcap_bie_precondition). Returns 0 (and does nothing for lambda = 1), or
 * as shcap_bie_precondition. */
int shcap_capsule_precondition(shcap_capsule *c, int one_step);
/* The integral-equation solves so far, their GMRES iterations in all and the most in one
 * (all 0 for lambda = 1). */
void shcap_capsule_solve_iterations(const shcap_capsule *c, long *solves, long *total,
                                    int *largest);

/* The single layer is integrated at the lowest of a few degrees between 5/8 of the fine
 * degree q and q (at least p + 1) on which the load f dS, truncated, loses at most this
 * relative part of its coefficient norm; 0 always takes the top degree. The quadrature
 * error is then about 0.1 to 0.2 of it (capsule.c). */
#define SHCAP_CAPSULE_QUAD_TOL 1e-5
/* Set that tolerance, 0 <= tol < 1 (SHCAP_EINVAL otherwise). */
int shcap_capsule_set_quad_tol(shcap_capsule *c, double tol);
/* The quadrature degrees (ascending, at most 4) and the evaluations that used each so
 * far; returns how many there are. degree and evals hold 4 entries. */
int shcap_capsule_quad_levels(const shcap_capsule *c, int *degree, long *evals);

/* With bending (scene.kb > 0) the load f dS (the membrane's plus the Helfrich load,
 * bending.h) goes on to the single layer filtered to degree p, the surface's own: the
 * bending load of a curved shape holds much of itself above p (on the red cell at
 * p = 12 its f dS falls only from 0.58 at degree 11 to 0.1-0.2 at 13-19, 3e-3 at 37,
 * and the elastic load that balances it carries the same tail), which the degree-p
 * surface cannot move and which the single layer's quadrature and the velocity's grid
 * of degree p + 1 aliased into a net flux through the surface: the exact single layer
 * has none. Measured at p = 12 (t-bending-flux, t0352): the red cell's velocity 8.9e-2
 * off a fine evaluation's before, 7.8e-3 after; its volume drift over a period of the
 * paper's scene at Ca 0.01 4.4e-2 before, 9e-5 after. The load's dipole (stresslet,
 * moments.h) integrates f dS against degree-p positions, so the filter leaves it as it
 * is. Without bending nothing is filtered. */

/* dx/dt at time t: u_coef (3 x (p+1)^2) from the position x_coef (3 x (p+1)^2).
 * Returns 0, or SHCAP_ENUMERIC when the surface degenerates or a value is not finite. */
int shcap_capsule_velocity(shcap_capsule *c, double t, const double *x_coef, double *u_coef);
/* With lambda != 1, the velocity of a body among others in two parts (bodies.c): _begin
 * evaluates the load at x_coef and its single layer at time t (as _velocity does);
 * _finish then solves the integral equation with w (3 x (p+2)(2p+4): the nodes of the
 * degree p + 1 grid, sht.h, component-major; NULL for none) added to the background
 * flow, u − κ A u = 2/(1+λ) (u_inf + u_sl + w), into u_coef as _velocity would, and
 * *bnorm (may be NULL) the norm of that right-hand side as its stopping test measures it
 * (shcap_bie_rhs_norm). _finish may be called again on the same load with another w.
 * _velocity is _begin and _finish with w NULL, bit for bit. SHCAP_EINVAL for lambda = 1,
 * or _finish without a _begin since the last evaluation. */
int shcap_capsule_velocity_begin(shcap_capsule *c, double t, const double *x_coef);
int shcap_capsule_velocity_finish(shcap_capsule *c, const double *w, double *u_coef,
                                  double *bnorm);
/* The same without the background flow: the velocity the membrane load induces. */
int shcap_capsule_elastic_velocity(shcap_capsule *c, const double *x_coef, double *u_coef);

/* The motion of the parameterisation, dx/dt: the velocity above for a capsule, whose
 * points are material; for a drop (law tension), the rigid motion closest to the
 * velocity plus the normal part of the rest, which moves the surface as the fluid does
 * but keeps the grid from being stretched along it (capsule.c). What the fluid does,
 * the centroid's velocity included, is the velocity: that is what a run stores. */
int shcap_capsule_motion(shcap_capsule *c, double t, const double *x_coef, double *v_coef);
int shcap_capsule_elastic_motion(shcap_capsule *c, const double *x_coef, double *v_coef);

/* Enclosed volume of the surface x_coef (units a^3), spectral quadrature on the fine grid. */
double shcap_capsule_volume(shcap_capsule *c, const double *x_coef);
/* Share of the energy sum |c_nm|^2 (all three components, degrees n >= 1) held by the top
 * two degrees p-1 and p: a smooth surface keeps it tiny; an instability piles it up. */
double shcap_capsule_top_energy(int p, const double *x_coef);

/* The terms of the right-hand side this capsule evaluates, space-separated, in the order
 * of the boundary integral: "single-layer", "double-layer" with lambda != 1, "blake-image"
 * with a wall, then the membrane law ("neo-hookean", "skalak", "tension"), then "helfrich"
 * with bending (scene.kb > 0), then "gravity" with a density difference (scene.gravity
 * not zero). What a scene does not switch on is not named (nor allocated, nor
 * evaluated). */
const char *shcap_capsule_terms(const shcap_capsule *c);

/* The total force int f dS of the load of the last evaluation (units Gs a), f the
 * membrane's load plus, with a density difference G (scene.gravity), the hydrostatic
 * part of the traction jump (G.x) n (capsule.c), whose force is G V: the membrane's is
 * zero for any shape, so this is the buoyancy G V up to quadrature. Zero before the
 * first evaluation. */
void shcap_capsule_load_force(const shcap_capsule *c, double force[3]);

/* The load of the last evaluation as a source of the velocity it induces elsewhere
 * (the term of this body at another's nodes, bodies.h): on the fine grid of degree q,
 * nq = (q+1)(2q+2) nodes, the positions x and outward normals normal (3 x nq each,
 * component-major) and the coefficients g_coef (3 x (q+1)^2) of the force density per
 * unit parameter area f dS/dOmega, filtered as the single layer took it (with bending, to
 * degree p). The velocity it induces at a point x0 is (1/(8 pi Ca)) int G(x0, X) g dOmega;
 * with lambda != 1 the velocity of the membrane adds a double layer that this does not
 * carry. The arrays stay valid until the next evaluation. SHCAP_EINVAL before the first. */
struct shcap_capsule_load {
	int q;
	size_t nq;
	const double *x, *normal;
	const double *g_coef;
};
int shcap_capsule_last_load(const shcap_capsule *c, struct shcap_capsule_load *load);

/* For a drop (law tension), v_coef (3 x (p+1)^2) <- the motion of its parameterisation
 * (shcap_capsule_motion) for the fluid velocity v_coef of the surface of the last
 * evaluation; nothing for a capsule. The motion of a drop among others: its velocity,
 * the others' terms added, then this. */
int shcap_capsule_project_motion(shcap_capsule *c, double *v_coef);

int shcap_capsule_degree(const shcap_capsule *c);
int shcap_capsule_fine_degree(const shcap_capsule *c);
const struct shcap_scene *shcap_capsule_scene(const shcap_capsule *c);
const double *shcap_capsule_reference(const shcap_capsule *c);
/* Right-hand-side evaluations so far (calls of _velocity and _elastic_velocity). */
long shcap_capsule_evals(const shcap_capsule *c);

#endif
