/* Real spherical-harmonic transforms on a Gauss-Legendre x uniform grid (DESIGN §3).
 *
 * Coefficients of a real field of degree p: (p+1)^2 doubles, index
 *     shcap_sht_index(n, m) = n*n + n + m,   0 <= n <= p, -n <= m <= n,
 * in the orthonormal real basis (integral of Y_nm^2 over the unit sphere = 1, no
 * Condon-Shortley phase):
 *     Y_n0  = N_n0 P_n^0(cos t),
 *     Y_nm  = sqrt(2) N_nm P_n^m(cos t) cos(m f)   (m > 0),
 *     Y_n-m = sqrt(2) N_nm P_n^m(cos t) sin(m f)   (m > 0),
 *     N_nm  = sqrt((2n+1)/(4 pi) (n-m)!/(n+m)!).
 * The ordering nests: the first (q+1)^2 coefficients of a degree-p field (q < p) are its
 * truncation to degree q, so changing degree is a copy (shcap_sht_resize).
 *
 * Grid of degree p: nlat = p+1 Gauss-Legendre nodes in cos t (t increasing from near
 * the north pole, no node on a pole) times nlon = 2p+2 equispaced f_k = 2 pi k / nlon;
 * values stored row by row, grid[j*nlon + k]. Analysis is exact for fields of degree
 * <= p. A handle keeps its tables and scratch: one handle per thread. */
#ifndef SHCAP_SHT_H
#define SHCAP_SHT_H

#include <stddef.h>

typedef struct shcap_sht shcap_sht;

static inline int shcap_sht_index(int n, int m) { return n * n + n + m; }
static inline size_t shcap_sht_ncoef(int p) { return (size_t)(p + 1) * (p + 1); }

/* Tables for degree p (1 <= p <= SHCAP_SHT_PMAX); NULL with shcap_errmsg() on failure. */
#define SHCAP_SHT_PMAX 512
shcap_sht *shcap_sht_alloc(int p);
void shcap_sht_free(shcap_sht *sht);

int shcap_sht_degree(const shcap_sht *sht);
int shcap_sht_nlat(const shcap_sht *sht);
int shcap_sht_nlon(const shcap_sht *sht);
size_t shcap_sht_npoints(const shcap_sht *sht);        /* nlat * nlon */
const double *shcap_sht_cos_theta(const shcap_sht *sht); /* nlat nodes cos t_j */
const double *shcap_sht_sin_theta(const shcap_sht *sht); /* nlat values sin t_j > 0 */
const double *shcap_sht_weights(const shcap_sht *sht);   /* nlat Gauss weights, sum 2 */
double shcap_sht_phi(const shcap_sht *sht, int k);        /* 2 pi k / nlon */
/* Quadrature weight of node (j, k) for integrals over the unit sphere (sum 4 pi). */
double shcap_sht_area_weight(const shcap_sht *sht, int j);

/* The n-point Gauss-Legendre rule on [-1, 1] (n >= 1), the latitudes of the degree n-1
 * grid: nodes x (n, decreasing), weights w (n, sum 2) and, when s is not NULL,
 * s_j = sqrt(1 - x_j^2) (n), computed before x_j is rounded. Accurate to round-off. */
void shcap_sht_gauss_legendre(int n, double *x, double *w, double *s);

/* grid (npoints) -> coef ((p+1)^2). Returns 0. */
int shcap_sht_analyse(shcap_sht *sht, const double *grid, double *coef);
/* coef ((p+1)^2) -> grid (npoints). Returns 0. */
int shcap_sht_synthesise(shcap_sht *sht, const double *coef, double *grid);
/* coef -> the field and its derivatives d/dt and d/df on the grid, in one pass; any
 * output may be NULL. Returns 0. */
int shcap_sht_synthesise_grad(shcap_sht *sht, const double *coef, double *f,
                              double *f_theta, double *f_phi);
/* Adjoint of the gradient synthesis: coef_nm = sum over nodes of area_weight *
 * (g dY_nm/dt + h dY_nm/df), i.e. the quadrature of the integral of g dY/dt + h dY/df
 * (exact when the integrands are band-limited to degree 2p+1). With g = v_t and
 * h = v_f / sin t it gives the integral of v . grad_s Y_nm of a tangent field. */
int shcap_sht_analyse_grad_adjoint(shcap_sht *sht, const double *g, const double *h,
                                   double *coef);
/* Coefficients of d/df of a degree-p field (exact; in and out must not alias). */
void shcap_sht_dphi(int p, const double *coef, double *dcoef);
/* Copy a degree-p_in field to degree p_out: truncate (filter) or zero-pad. */
void shcap_sht_resize(int p_in, const double *in, int p_out, double *out);
/* Value of a degree-p field at (t, f), O(p^2); for off-grid evaluation (extrema). */
double shcap_sht_eval(int p, const double *coef, double theta, double phi);

#endif
