/* Membrane load of an elastic capsule, f = ∇s·τ, from the position coefficients
 * (DESIGN §4). Units: lengths in a, tensions in Gs, loads (force per current area) in Gs/a.
 *
 * Sign convention: f is the force per area that the membrane exerts on the fluid, which is
 * ∇s·τ as written, with no extra sign: membrane equilibrium reads ∇s·τ + t = 0, t the
 * traction of the fluid on the membrane, so the membrane pushes on the fluid with −t = ∇s·τ.
 * For a sphere of radius R under isotropic tension τ > 0, ∇s·(τ P) = −τ (∇s·n) n =
 * −(2τ/R) n: a stretched membrane squeezes the fluid, the load points inward (Laplace law).
 * Equivalently f = −δW/δx per current area, W the elastic energy.
 *
 * Fields live on the grid of the fine degree q (grid layout of sht.h, npoints(q) nodes),
 * vectors and tensors component-major: all x values, then all y, then all z. Position
 * coefficients are 3 x (p+1)^2 doubles, component-major, in the basis of sht.h. (θ, φ) are
 * Lagrangian labels; the normal n = a_θ × a_φ / |a_θ × a_φ| is outward for surfaces
 * parameterised with the orientation of the unit sphere (positive volume; checked for the
 * reference in _alloc). A handle holds its transform and scratch: one handle per thread. */
#ifndef SHCAP_MEMBRANE_H
#define SHCAP_MEMBRANE_H

#include <stddef.h>

enum shcap_membrane_law {
	SHCAP_LAW_NEOHOOKEAN = 0, /* τ = (B − J⁻² P)/J */
	SHCAP_LAW_SKALAK,         /* τ = (B·B − B + C J²(J²−1) P)/J, area dilation C */
	SHCAP_LAW_TENSION         /* τ = P: a drop's uniform interfacial tension (unit σ) */
};

typedef struct shcap_membrane shcap_membrane;

/* Handle for surface degree p and fine degree q >= p, reference (stress-free) shape
 * ref_coef (3 x (p+1)^2), law (enum above), skalak_c the Skalak C (ignored for neo-Hookean;
 * C > −1/2 so that the small-strain area modulus Gs (1 + 2C) is positive).
 * Computes the reference metric once. NULL with shcap_errmsg() on failure. */
shcap_membrane *shcap_membrane_alloc(int p, int q, const double *ref_coef, int law,
                                     double skalak_c);
void shcap_membrane_free(shcap_membrane *m);

/* Load for current position coefficients x_coef (3 x (p+1)^2): f (3 x npoints(q)) the
 * load in Gs/a, and dS (npoints(q), may be NULL) the area element dS/dΩ =
 * |a_θ × a_φ| / sin θ, so that ∫ g dS = Σ area_weight(j) g dS. Also updates the fields
 * returned by _position, _normal and _tension. f is not filtered back to degree p: it is
 * meant for quadrature on the fine grid. Returns 0, or SHCAP_ENUMERIC when the
 * surface degenerates (a_θ × a_φ = 0) or a value is not finite. */
int shcap_membrane_load(shcap_membrane *m, const double *x_coef, double *f, double *dS);

/* Fields of the last _load on the fine grid (undefined before the first), valid until the
 * next _load or _free: positions (3 x npoints(q)), unit outward normals (3 x npoints(q))
 * and the tension tensor τ in Gs (6 x npoints(q), components xx, xy, xz, yy, yz, zz). */
const double *shcap_membrane_position(const shcap_membrane *m);
const double *shcap_membrane_normal(const shcap_membrane *m);
const double *shcap_membrane_tension(const shcap_membrane *m);

int shcap_membrane_degree(const shcap_membrane *m);      /* p */
int shcap_membrane_fine_degree(const shcap_membrane *m); /* q */
size_t shcap_membrane_npoints(const shcap_membrane *m);  /* nodes of the degree-q grid */

#endif
