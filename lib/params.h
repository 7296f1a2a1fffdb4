/* The parameters of a run, what group /scene of a run file holds (shcap(5)): the scene
 * (scene.h) and the settings it was stepped with. One table in params.c names every
 * attribute with its units, its range, its default and the shcap-step option that sets
 * it; the writer, the reader (which validates every attribute against that range), the
 * --resume comparison and shcap-step's option parsing all go through it, so a new
 * parameter is a field here (or in struct shcap_scene) and a row there. */
#ifndef SHCAP_PARAMS_H
#define SHCAP_PARAMS_H

#include <stddef.h>

#include "h5io.h"
#include "scene.h"
#include "stepper.h"

/* Everything /scene holds: the physics and the settings of the run. */
struct shcap_run_params {
	struct shcap_scene scene;
	double height;      /* initial centre height H (from the mesh; units a) */
	double t_end;       /* final time (units 1/gamma_max) */
	double dt_out;      /* output interval; the last output is at t_end */
	double tol;         /* per-step absolute error bound (units a) */
	double quad_tol;    /* quadrature tolerance of the single layer (capsule.h) */
	double contact_gap; /* several bodies: the gap between two surfaces that stops the
	                       run (bodies.h; units a) */
	int method;         /* enum shcap_method */
	struct shcap_stepper_limits limits;
	const char *operator_path; /* shcap-step --operator: the dense operator's file
	                       (sphereop.h), NULL without; a choice of the run, not in /scene */
	int estimate;       /* shcap-step --estimate: also write /estimate (estimate.h); a
	                       choice of the run, not part of /scene */
};

/* The largest final time, and the most states a run may store (14 GB at p = 16). */
#define SHCAP_PARAMS_T_END_MAX 1e7
#define SHCAP_PARAMS_OUTPUTS_MAX 1e6

/* One attribute of /scene. Numbers (reals, and the integer flag wall) must lie in
 * [min, max]; names (law, method) are one of the choices; a vector (gravity: 3 reals)
 * must have a finite length in [min, max]. */
struct shcap_params_attr {
	const char *name;    /* attribute of /scene */
	const char *option;  /* the shcap-step option that sets it ("--ca"), or NULL */
	const char *units;   /* NULL for the flag and the names */
	double min, max;     /* closed range of a number */
	double absent;       /* value for a file written before the attribute existed;
	                        NAN: the attribute is required */
};

/* The attribute called name, NULL if there is none. */
const struct shcap_params_attr *shcap_params_attr(const char *name);

/* The defaults of shcap-step: wall, neo-Hookean, C = 1, tol 1e-5, quad_tol 1e-5, imex4,
 * limits 1e-2, 1e-3, 1e-9. ca, height, t_end and dt_out are left 0 (to be given). */
void shcap_params_defaults(struct shcap_run_params *par);

/* 0 when every value lies in its attribute's range and the outputs fit
 * (t_end / dt_out <= SHCAP_PARAMS_OUTPUTS_MAX); else SHCAP_EINVAL naming the attribute
 * ("/scene@skalak_c = -1 is outside [-0.499, 10000] (shcap-step --skalak-c)"). */
int shcap_params_check(const struct shcap_run_params *par);

/* Write /scene: every attribute, with NAME_units for the numbers that have units. */
int shcap_params_write(shcap_h5 *f, const struct shcap_run_params *par);
/* Read /scene and check it as _check does; SHCAP_EFORMAT naming the attribute that is
 * missing, of the wrong kind or out of range. A file without an attribute added later
 * (quad_tol) reads as the value that file was run with. */
int shcap_params_read(shcap_h5 *f, struct shcap_run_params *par);

/* A resumed run: rewrite the attributes that may change on --resume (t_end, limits). */
int shcap_params_write_resumed(shcap_h5 *f, const struct shcap_run_params *par);
/* For --resume: 0 when b (the stored scene) agrees with a in everything but t_end and
 * the limits, else SHCAP_EINVAL naming each attribute that differs and its stored value. */
int shcap_params_compare(const struct shcap_run_params *a, const struct shcap_run_params *b);

#endif
