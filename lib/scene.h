/* The scene of a run: the physics that one body's dynamics depends on (the background
 * flow, the wall, the membrane law, the fluids, bending), its shear rate and its units.
 * What /scene holds besides (the run's settings) and how it is read and written:
 * params.h. Units: length a, time 1/gamma_max, tension Gs. */
#ifndef SHCAP_SCENE_H
#define SHCAP_SCENE_H

#include <stddef.h>

enum shcap_scene_flow {
	SHCAP_FLOW_SHEAR = 0, /* u_inf = gamma(t) y e_x, units of time 1/gamma_max */
	SHCAP_FLOW_NONE       /* no background flow (relaxation): time unit mu a / Gs, Ca 1 */
};

/* The physics: what the right-hand side of the dynamics depends on. */
struct shcap_scene {
	double ca;       /* capillary number mu gamma_max a / Gs, > 0 (1 without flow) */
	double omega;    /* Omega = omega / gamma_max >= 0; 0 is steady shear */
	int flow;        /* enum shcap_scene_flow */
	int wall;        /* 1: plane wall at y = 0, 0: unbounded */
	int law;         /* enum shcap_membrane_law (tension: a drop; Ca = mu gamma a/sigma) */
	double skalak_c; /* Skalak area-dilation parameter C (Skalak law only) */
	double lambda;   /* viscosity ratio inside / outside (1: no double layer) */
	double kb;       /* Helfrich bending modulus KB, units Gs a^2 (0: no bending term) */
	double c0;       /* spontaneous curvature C0, units 1/a (bending.h) */
	/* Density difference as a vector Bond number G = (rho_in - rho_out) g a^2 / Gs
	 * (/ sigma for a drop), direction included; |G| <= SHCAP_SCENE_GRAVITY_MAX. Zero:
	 * no hydrostatic term (capsule.h). */
	double gravity[3];
};

/* The largest |G| of /scene@gravity (shcap-step --gravity). A red cell in plasma has
 * |G| ~ 1e-3; at |G| = 100 a capsule settles at (2/9) 100 / Ca a gamma_max and is
 * flattened against the wall long before. */
#define SHCAP_SCENE_GRAVITY_MAX 100
/* 1 when the scene has a density difference (a component of gravity nonzero). */
int shcap_scene_has_gravity(const struct shcap_scene *scene);

/* Background shear rate gamma(t) / gamma_max (0 without flow). */
double shcap_scene_shear(const struct shcap_scene *scene, double t);
/* The unit string of a quantity in this scene: without flow, time is in mu a/Gs
 * ("1/gamma_max" becomes "mu*a/Gs", "a*gamma_max" "Gs/mu", "gamma_max" "Gs/(mu*a)");
 * for a drop (law tension) the tension unit Gs becomes sigma ("Gs*a^2" "sigma*a^2", ...);
 * any other string is returned as it is. */
const char *shcap_scene_units(const struct shcap_scene *scene, const char *units);

#endif
