/* Vector spherical harmonics of vector fields given by Cartesian coefficients on the
 * parameter sphere (unit directions r = (sin t cos f, sin t sin f, cos t)):
 *     v = sum_nm  a_nm Y_nm r  +  b_nm grad_s Y_nm  +  c_nm r x grad_s Y_nm
 * (radial, poloidal, toroidal). A Cartesian field of degree p has VSH components of
 * degree <= p+1, and at the two top degrees J = p, p+1 its radial/poloidal pair lies
 * along d = (a, b) ~ (J, 1) (the fields of orbital degree J-1). The transforms are exact
 * (quadrature on the grid of degree p+1). Used to apply operators that are block-diagonal
 * per degree, such as the membrane-plus-Stokes operator of a sphere at rest. */
#ifndef SHCAP_VSH_H
#define SHCAP_VSH_H

typedef struct shcap_vsh shcap_vsh;

/* Transforms for Cartesian degree p (VSH degree p+1); NULL + shcap_errmsg on failure. */
shcap_vsh *shcap_vsh_alloc(int p);
void shcap_vsh_free(shcap_vsh *v);

/* cart: 3 x (p+1)^2 (x, y, z components); a, b, c: (p+2)^2 each (degree p+1). */
int shcap_vsh_from_cartesian(shcap_vsh *v, const double *cart, double *a, double *b,
                             double *c);
/* Inverse of the above on its image: the top-degree radial/poloidal pairs are first
 * projected on d = (J, 1), so the result is a degree-p Cartesian field. */
int shcap_vsh_to_cartesian(shcap_vsh *v, const double *a, const double *b,
                           const double *c, double *cart);
/* Coefficient of (a, b) at degree J along d = (J, 1) in the L2 metric of vector fields:
 * alpha = (a + (J+1) b) / (2J+1), so that (a, b) = alpha (J, 1) on the Cartesian image. */
static inline double shcap_vsh_top_alpha(int J, double a, double b)
{
	return (a + (J + 1) * b) / (2 * J + 1);
}

#endif
