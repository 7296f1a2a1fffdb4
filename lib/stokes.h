/* Single-layer Stokes velocity on the capsule surface (DESIGN §2, §5), μ = 1:
 *
 *     u(x0) = 1/(8π) ∫_S G(x0, x) · f(x) dS(x)
 *
 * at the nodes x0 of the degree-p grid, with G the free-space Stokeslet G0 (green.h),
 * plus the image part of Blake's tensor when there is a wall at y = 0. The caller
 * multiplies by 1/Ca and adds the background flow.
 *
 * Free-space part: rotation method of Graham & Sloan on rotated Gauss-Legendre x uniform
 * grids of degree q (spectrally accurate), O(p q^4) per call by sharing the Legendre sums
 * of all targets of one latitude and of its mirror latitude. Image part: plain quadrature
 * on the degree-q grid, or on the degree-2q or 4q grid when the capsule is close to the
 * wall (rule in stokes.c; shcap_stokes_image_degree() tells which).
 *
 * Layouts (sht.h): coefficients component-major, 3 x (p+1)^2 for x, y, z; grid values
 * component-major, 3 x npoints, npoints(p) = (p+1)(2p+2), node (j, k) at [j*nlon + k].
 * A handle keeps all its tables and scratch (nothing is allocated per call); one call at
 * a time per handle. A call runs on OpenMP threads (at most as many as the handle was
 * allocated for: max(omp_get_max_threads(), omp_get_num_procs()) at _alloc) and its
 * result does not depend on the number of threads, to the last bit. */
#ifndef SHCAP_STOKES_H
#define SHCAP_STOKES_H

typedef struct shcap_stokes shcap_stokes;

/* Tables for targets on the degree-p grid and loads on the degree-q grid, 1 <= p <= q
 * (q = 2p is the usual choice); wall != 0 adds the image system of a no-slip wall at
 * y = 0 (fluid in y > 0). NULL with shcap_errmsg() on failure. */
shcap_stokes *shcap_stokes_alloc(int p, int q, int wall);
void shcap_stokes_free(shcap_stokes *s);

/* x_coef: surface position, 3 x (p+1)^2 coefficients (length a).
 * fdS: load times area element f (dS/dΩ) on the degree-q grid, 3 x npoints(q)
 *      (units Gs a; f the force per area the membrane exerts on the fluid).
 * u: velocity at the degree-p grid nodes, 3 x npoints(p), units of 1/(8π) ∫ G f dS
 *    with μ = 1 (multiply by 1/Ca for units of γ̇max a).
 * Returns 0; SHCAP_EINVAL when a surface node is not above the wall (wall scenes);
 * SHCAP_ENUMERIC when the result is not finite (self-intersecting surface). */
int shcap_stokes_velocity(shcap_stokes *s, const double *x_coef, const double *fdS,
                          double *u);

/* Degree of the grid that the last call used for the image quadrature (0 without a
 * wall): q, or 2q or 4q when the capsule was close to the wall. For diagnostics. */
int shcap_stokes_image_degree(const shcap_stokes *s);

/* The image quadrature degree the near-wall rule wants for a surface whose lowest node
 * is at height hmin > 0 with every node within R of its mean position (stokes.c):
 * IMAGE_XI π R / hmin, to compare with the 4q that a handle of degree q can reach. */
double shcap_stokes_image_degree_wanted(double hmin, double R);

/* Force the image quadrature degree for later calls: 0 = the automatic rule, else q,
 * 2q or 4q (tests, accuracy studies). Returns 0, or SHCAP_EINVAL for another degree. */
int shcap_stokes_set_image_degree(shcap_stokes *s, int degree);

/* Double layer at the degree-p nodes x0 (green.h, D the free-space kernel or Blake's,
 * n the outward normal):
 *     w(x0) = (1/4π) PV ∫_S D(x0, x; n(x)) · u(x) dS(x),
 * which is −u for a rigid motion u. For densities on one surface: _prepare once with
 * the position x_coef (3 x (p+1)^2) and n dS/dΩ on the degree-q grid, ndS (3 x npoints(q),
 * as fdS: the unit normal times the area element), then _apply per density u_coef
 * (3 x (p+1)^2 coefficients), w (3 x npoints(p)). Free-space part by the rotation method
 * of the single layer (the kernel is as weakly singular, 1/r on a smooth surface) on the
 * density minus its value at the target, u − u(x0), whose rigid-motion identity supplies
 * the −u(x0) (subtract on, the default; _subtract(s, 0) integrates u itself, to compare);
 * image part by plain quadrature on the image grid the near-wall rule picks at _prepare.
 * The first _prepare allocates the double layer's tables (a handle used only for the
 * single layer never does), among them the store of n dS and the position at the rotated
 * nodes that the first _apply of a surface fills and the others reuse, summing and
 * transforming the density alone (bit for bit what they would compute again):
 * 4 x 6 x (2p+2) doubles for each rotated node of each latitude pair, 25 MB for
 * targets of degree 13 and q = 24, 53 MB at q = 36, 70 MB at degree 17 and q = 32. A single-layer call between _prepare and _apply needs a new
 * _prepare. Returns as shcap_stokes_velocity. */
int shcap_stokes_double_layer_prepare(shcap_stokes *s, const double *x_coef, const double *ndS);
int shcap_stokes_double_layer_apply(shcap_stokes *s, const double *u_coef, double *w);
int shcap_stokes_double_layer_subtract(shcap_stokes *s, int on);

#endif
