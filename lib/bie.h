/* The boundary integral equation of the second kind for a viscosity ratio λ ≠ 1
 * (green.h, derivation in its opening comment):
 *     u − κ A u = b,   κ = (1 − λ)/(1 + λ),   A u = (1/4π) PV ∫_S D·u dS,
 * b = 2/(1+λ) (u∞ + single layer / Ca), on the nodes of the degree-p grid (stokes.h).
 * A has the eigenvalue −1 on the six rigid motions and +1 on one mode whose adjoint is
 * the normal n, so I − κA is nearly singular as λ → ∞ (2/(1+λ)) and as λ → 0
 * (2λ/(1+λ)). Both are deflated (Wielandt): the equation solved is
 *     v − κ A_d v = b,   A_d = A + P − w ⟨n, ·⟩,
 * P the area-weighted L²(S) projection on rigid motions, ⟨n, v⟩ = ∫ n·v dS, w = n/|S|;
 * A_d has 0 where A had ∓1 and A's other eigenvalues (Wielandt's deflation moves only
 * the deflated ones), and since a rigid motion carries no flux and the true velocity
 * none either (⟨n, b⟩ = 0: b is divergence-free inside S), u = v − κ/(1+κ) P v solves
 * the original equation. Pozrikidis (1992) §6.3-6.4; Zinchenko, Rother & Davis (1997).
 * Solved in spherical-harmonic coefficients of degree p by restarted GMRES
 * (SUNDIALS SUNLinSol_SPGMR), from the last solution as first guess. */
#ifndef SHCAP_BIE_H
#define SHCAP_BIE_H

#include "stokes.h"

typedef struct shcap_bie shcap_bie;

/* Equation for targets of degree p (the degree of the Stokes handle's targets) and the
 * viscosity ratio lambda (0 < lambda, != 1). NULL with shcap_errmsg() on failure. */
shcap_bie *shcap_bie_alloc(int p, double lambda);
void shcap_bie_free(shcap_bie *e);

/* Solve for the velocity u_coef (3 x (p+1)^2 coefficients) of the surface x_coef
 * (3 x (p+1)^2) with the right-hand side b (3 x npoints(p), grid values), the double
 * layer from the handle s (targets of degree p, prepared here from x_coef and ndS: n dS/dΩ
 * on its quadrature grid, as shcap_stokes_double_layer_prepare wants). GMRES stops when
 * the residual's norm is at most tol times the right-hand side's (0 < tol < 1).
 * Returns 0; SHCAP_ENUMERIC when GMRES does not converge or a value is not finite;
 * what the Stokes handle returns. */
int shcap_bie_solve(shcap_bie *e, shcap_stokes *s, const double *x_coef, const double *ndS,
                    const double *b, double tol, double *u_coef);

/* on != 0: every later solve starts from the last solution so far (and the change of
 * the right-hand side since it), not from the solve before it, so that its result does
 * not depend on which solves came in between (the columns of a dense operator measured
 * on several threads, denseop.c); 0: from the solve before, the default. */
void shcap_bie_hold_start(shcap_bie *e, int on);

/* Precondition the later solves (GMRES from the right) with the dense deflated operator
 * of the surface of the last solve, LU-factorised: 3 (p+1)^2 applications of the double
 * layer and 3 (p+1)^2 x 3 (p+1)^2 doubles, for many solves on surfaces close to that
 * one (the columns of a dense operator, denseop.c), which then take an iteration or two
 * instead of several. Once: a second call keeps the first preconditioner. Returns 0,
 * SHCAP_EINVAL before any solve, SHCAP_ENOMEM, SHCAP_ENUMERIC (a singular operator).
 * one_step != 0: each later solve is instead one preconditioned correction of its first
 * guess x0, x = x0 + M0⁻¹ (b − A x0), one application of the double layer and no
 * residual test: for a surface ε from the preconditioner's (and a first guess held at
 * its solution, shcap_bie_hold_start) the error is O(ε²), below the O(ε) of the forward
 * differences that want it (denseop.c, ε = 1e-7); not for anything farther away. */
int shcap_bie_precondition(shcap_bie *e, int one_step);

/* The norm of the last solve's right-hand side b, as the stopping test measures it (the
 * L² norm of its coefficients); 0 before any. */
double shcap_bie_rhs_norm(const shcap_bie *e);

/* Iterations so far: solves, their total GMRES iterations, and the most in one solve. */
void shcap_bie_iterations(const shcap_bie *e, long *solves, long *total, int *largest);

/* The rigid motion V + W x (x − xc) closest to the velocity u at n points with weights
 * wgt (area elements: the area-weighted least-squares fit, the L²(S) projection): V the
 * weighted mean of u, xc that of X, W from the angular momentum about xc. X and u are
 * 3 x ld (component-major). Shared with the drop's grid motion (capsule.c). */
void shcap_bie_rigid_fit(size_t n, size_t ld, const double *X, const double *u,
                         const double *wgt, double V[3], double xc[3], double W[3]);

#endif
