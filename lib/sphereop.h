/* The linearised membrane-plus-Stokes operator of the reference sphere at rest,
 * L = d(dx/dt)/dx about x = X (unbounded, no background flow), in vector spherical
 * harmonics (vsh.h) where rotational symmetry makes it block-diagonal per degree J:
 * a 2x2 radial/poloidal block and a toroidal rate, independent of the order m
 * (DESIGN §6). Its rates reach ~ p/Ca: the stiff part of the dynamics. The blocks are
 * measured once by applying the discrete right-hand side to small perturbations, so L is
 * the Jacobian of the solver itself, whatever the membrane law and quadrature.
 * For a capsule rotated rigidly by R, the operator is R L R^T (frame indifference), so the
 * implicit solver applies it in the frame of the capsule's current rotation. */
#ifndef SHCAP_SPHEREOP_H
#define SHCAP_SPHEREOP_H

#include "capsule.h"

typedef struct shcap_sphereop shcap_sphereop;

/* Measure L for degree p, fine degree q, reference ref_coef (3 x (p+1)^2) and the
 * scene's law, Ca, lambda and bending (3p right-hand-side evaluations for a sphere). A
 * reference that is not a sphere (a red cell, a spheroid) has no rotational symmetry:
 * its L is measured as a dense matrix, 3 (p+1)^2 + 1 evaluations, and solved through its
 * real Schur form (denseop.c). NULL with shcap_errmsg() on failure. */
shcap_sphereop *shcap_sphereop_alloc(int p, int q, const double *ref_coef,
                                     const struct shcap_scene *scene);
/* The same, but the dense operator of a reference that is not a sphere kept in the
 * file path (shcap-step --operator): read when path exists and holds the operator of
 * the same p, q, reference shape (its coefficients to 1e-14 of their size, but for a
 * translation: measured in free space, L does not depend on it), law, Skalak C, lambda, bending
 * and spontaneous curvature, at any Ca (L is proportional to 1/Ca: scaled, exactly the
 * stored operator at its own Ca), *loaded = 1; measured and written to path (a file of
 * its own renamed onto it, so runs sharing path may write it together) when path does
 * not exist, *loaded = 0. A file that holds another operator is refused: NULL with
 * SHCAP_EFORMAT's message naming what differs. path NULL or a sphere reference: _alloc. */
shcap_sphereop *shcap_sphereop_alloc_file(int p, int q, const double *ref_coef,
                                          const struct shcap_scene *scene, const char *path,
                                          int *loaded);
void shcap_sphereop_free(shcap_sphereop *op);

/* vec (3 x (p+1)^2) <- R (I - h L)^-1 R^T vec; R a rotation (row-major), NULL = identity. */
int shcap_sphereop_solve(shcap_sphereop *op, double h, const double *R, double *vec);
/* out <- R L R^T in (3 x (p+1)^2 each, no aliasing). */
int shcap_sphereop_apply(shcap_sphereop *op, const double *R, const double *in, double *out);
/* Largest |rate| of L (units gamma_max), the explicit stability scale. */
double shcap_sphereop_max_rate(const shcap_sphereop *op);
/* Rates of degree J for tests and reports (a sphere only; SHCAP_EINVAL otherwise): the 2x2 radial/poloidal block (row-major,
 * acting on (a, b); for J = p, p+1 only blk[0] is set: the rate along (J, 1)) and the
 * toroidal rate. Returns SHCAP_EINVAL outside 1..p+1. */
int shcap_sphereop_rates(const shcap_sphereop *op, int J, double blk[4], double *tor);

/* Rotation R of the best rigid fit x ~ c + R U X of the degree-1 part of x_coef (polar
 * decomposition of the linear map), row-major 3x3. */
int shcap_sphereop_rotation_of(int p, const double *x_coef, double R[9]);

/* The frame R of the shape x_coef for _solve and _apply: for a sphere the rotation of
 * its degree-1 part (_rotation_of); for another reference the rotation of the polar
 * decomposition of x's degree-1 map times the inverse of the reference's, which is R
 * for x = R X. */
int shcap_sphereop_frame(const shcap_sphereop *op, const double *x_coef, double R[9]);
/* The right-hand-side evaluations of the measurement, and the memory held (bytes). */
long shcap_sphereop_evals(const shcap_sphereop *op);
size_t shcap_sphereop_bytes(const shcap_sphereop *op);

#endif
