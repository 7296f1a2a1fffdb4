/* The scene of a run and the settings it was stepped with: what group /scene of a run
 * file holds (shcap(5)). One table in scene.c names every attribute with its units, its
 * range, its default and the shcap-step option that sets it; the writer, the reader (which
 * validates every attribute against that range), the --resume comparison and
 * shcap-step's option parsing all go through it, so a new scene parameter is a field
 * here and a row there. Units: length a, time 1/gamma_max, tension Gs. */
#ifndef SHCAP_SCENE_H
#define SHCAP_SCENE_H

#include <stddef.h>

#include "h5io.h"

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

/* When the stepper gives up (stepper.h). */
struct shcap_stepper_limits {
	double max_volume_drift; /* |V/V0 - 1| that stops the run (default 1e-2) */
	double max_top_energy;   /* top-degree energy share that stops it (default 1e-3) */
	double min_step;         /* smallest step before giving up (default 1e-9) */
};

/* Everything /scene holds: the physics and the settings of the run. */
struct shcap_run_params {
	struct shcap_scene scene;
	double height;      /* initial centre height H (from the mesh; units a) */
	double t_end;       /* final time (units 1/gamma_max) */
	double dt_out;      /* output interval; the last output is at t_end */
	double tol;         /* per-step absolute error bound (units a) */
	double quad_tol;    /* quadrature tolerance of the single layer (capsule.h) */
	int method;         /* enum shcap_method */
	struct shcap_stepper_limits limits;
	int estimate;       /* shcap-step --estimate: also write /estimate (estimate.h); a
	                       choice of the run, not part of /scene */
};

/* The largest final time, and the most states a run may store (14 GB at p = 16). */
#define SHCAP_SCENE_T_END_MAX 1e7
#define SHCAP_SCENE_OUTPUTS_MAX 1e6

/* One attribute of /scene. Numbers (reals, and the integer flag wall) must lie in
 * [min, max]; names (law, method) are one of the choices; a vector (gravity: 3 reals)
 * must have a finite length in [min, max]. */
struct shcap_scene_attr {
	const char *name;    /* attribute of /scene */
	const char *option;  /* the shcap-step option that sets it ("--ca"), or NULL */
	const char *units;   /* NULL for the flag and the names */
	double min, max;     /* closed range of a number */
	double absent;       /* value for a file written before the attribute existed;
	                        NAN: the attribute is required */
};

/* The attribute called name, NULL if there is none. */
const struct shcap_scene_attr *shcap_scene_attr(const char *name);

/* The defaults of shcap-step: wall, neo-Hookean, C = 1, tol 1e-5, quad_tol 1e-5, imex4,
 * limits 1e-2, 1e-3, 1e-9. ca, height, t_end and dt_out are left 0 (to be given). */
void shcap_scene_defaults(struct shcap_run_params *par);

/* 0 when every value lies in its attribute's range and the outputs fit
 * (t_end / dt_out <= SHCAP_SCENE_OUTPUTS_MAX); else SHCAP_EINVAL naming the attribute
 * ("/scene@skalak_c = -1 is outside [-0.499, 10000] (shcap-step --skalak-c)"). */
int shcap_scene_check(const struct shcap_run_params *par);

/* Write /scene: every attribute, with NAME_units for the numbers that have units. */
int shcap_scene_write(shcap_h5 *f, const struct shcap_run_params *par);
/* Read /scene and check it as _check does; SHCAP_EFORMAT naming the attribute that is
 * missing, of the wrong kind or out of range. A file without an attribute added later
 * (quad_tol) reads as the value that file was run with. */
int shcap_scene_read(shcap_h5 *f, struct shcap_run_params *par);

/* A resumed run: rewrite the attributes that may change on --resume (t_end, limits). */
int shcap_scene_write_resumed(shcap_h5 *f, const struct shcap_run_params *par);
/* For --resume: 0 when b (the stored scene) agrees with a in everything but t_end and
 * the limits, else SHCAP_EINVAL naming each attribute that differs and its stored value. */
int shcap_scene_compare(const struct shcap_run_params *a, const struct shcap_run_params *b);

#endif
