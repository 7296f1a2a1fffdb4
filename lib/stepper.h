/* Adaptive, error-controlled time stepping of the capsule (DESIGN §6).
 * Methods: explicit embedded Runge-Kutta pairs from GSL odeiv2 (rkf45, rkck, rk8pd),
 * whose step is bounded by the membrane stiffness (dt ~ Ca/p), and imex2/3/4: the
 * linearly implicit Euler method extrapolated to order 2, 3 or 4 (harmonic step
 * sequence, the difference of the last two table entries as error estimate; 2, 4 or 7
 * evaluations a step), with the linearised sphere operator (sphereop.h) as its implicit
 * part, so its step is set by accuracy rather than by the membrane stiffness. Every
 * accepted step is checked for instability. */
#ifndef SHCAP_STEPPER_H
#define SHCAP_STEPPER_H

#include <signal.h>

#include "bodies.h"
#include "capsule.h"

enum shcap_method {
	SHCAP_METHOD_RKF45 = 0,
	SHCAP_METHOD_RKCK,
	SHCAP_METHOD_RK8PD,
	SHCAP_METHOD_IMEX2,
	SHCAP_METHOD_IMEX3,
	SHCAP_METHOD_IMEX4
};
#define SHCAP_IMEX_MAXORDER 4

/* Method by name ("rkf45", "rkck", "rk8pd", "imex2", "imex3", "imex4"); -1 if unknown. */
int shcap_stepper_method_parse(const char *name);
const char *shcap_stepper_method_name(int method);

struct shcap_stepper_stats {
	long steps;        /* accepted steps */
	long rejected;     /* rejected step attempts */
	long rhs_evals;    /* right-hand-side evaluations */
	double h_min;      /* smallest accepted step */
	double h_last;     /* proposed next step */
	double volume0;    /* volume at the start */
	double volume;     /* volume after the last accepted step */
	double top_energy; /* shcap_capsule_top_energy after the last accepted step */
	/* the implicit methods' operator (sphereop.h), measured at set-up: its evaluations
	 * (not in rhs_evals), wall time and memory; 0 for the explicit methods */
	long op_evals;
	double op_seconds, op_bytes;
	int op_loaded;     /* the operator was read from a file (_alloc_file), not measured */
};

/* When the stepper gives up (part of /scene: params.h). */
struct shcap_stepper_limits {
	double max_volume_drift; /* |V/V0 - 1| that stops the run (default 1e-2) */
	double max_top_energy;   /* top-degree energy share that stops it (default 1e-3) */
	double min_step;         /* smallest step before giving up (default 1e-9) */
};


typedef struct shcap_stepper shcap_stepper;

/* Stepper for capsule cap (not owned) with method and tolerance tol (absolute error per
 * step in the position coefficients, units a). limits may be NULL (defaults). The imex2
 * method measures its sphere operator here. NULL with shcap_errmsg() on failure. */
shcap_stepper *shcap_stepper_alloc(shcap_capsule *cap, int method, double tol,
                                   const struct shcap_stepper_limits *limits);
/* The same with the dense operator of a reference that is not a sphere kept in the file
 * op_path (shcap_sphereop_alloc_file: read when it holds this capsule's, written when
 * it does not exist, refused when it holds another); NULL op_path: _alloc. */
shcap_stepper *shcap_stepper_alloc_file(shcap_capsule *cap, int method, double tol,
                                        const struct shcap_stepper_limits *limits,
                                        const char *op_path);
/* The same for a set of bodies (bodies.h; not owned): the state is the set's, the step
 * error controlled over all of it; the implicit methods take each body's linearised
 * operator (one for all bodies whose references are translates), the interactions
 * explicit; the volume of every body watched. For one body the same steps, bit for bit,
 * as the capsule's own. */
shcap_stepper *shcap_stepper_alloc_bodies(shcap_bodies *b, int method, double tol,
                                          const struct shcap_stepper_limits *limits,
                                          const char *op_path);
void shcap_stepper_free(shcap_stepper *st);

/* Integrate x (3 x (p+1)^2 coefficients) from *t to exactly t1, starting with step *h
 * (updated to the proposal for the next step). The step history restarts at every call,
 * so runs cut at the same output times give identical results (resume).
 * Returns 0; SHCAP_EUNSTABLE (non-finite state, volume drift, energy pile-up in the top
 * degrees, step below min_step) with x and *t left at the last accepted step;
 * SHCAP_EINTR when *stop became nonzero; another status on failure of the right-hand side. */
int shcap_stepper_advance(shcap_stepper *st, double *t, double t1, double *x, double *h,
                          volatile sig_atomic_t *stop);

/* Volume against which drift is measured (default: that of the first state advanced);
 * a resumed run passes the volume of the run's initial state. */
void shcap_stepper_set_volume0(shcap_stepper *st, double volume0);
/* The same for every body of the set (nbody volumes); the stats report the volume and
 * initial volume of the body that drifted most. */
void shcap_stepper_set_volumes0(shcap_stepper *st, const double *volume0);

const struct shcap_stepper_stats *shcap_stepper_stats(const shcap_stepper *st);
/* Optional: add the error estimate of every accepted step (the difference of the
 * embedded pair of the explicit methods; of the last two extrapolation entries,
 * T_{k,k-1} - T_{k,k}, of the imex methods: an upper estimate) to g (3 x (p+1)^2, not
 * owned), a running sum of the local errors: the time part of an error estimate
 * (estimate.h). Each step first carries g by the linearised operator (sphereop.h),
 * g <- (I - h L)^-1 g, as the global error is carried (its stiff membrane modes decay
 * within a few steps, its rigid and slow modes stay): the imex methods' own operator;
 * the explicit methods measure one here (its cost in the stats' op_*). NULL (the
 * default) adds nothing. Returns 0, or the status of measuring the operator. */
int shcap_stepper_set_error_sum(shcap_stepper *st, double *g);
/* Optional callback after each accepted step (progress display). */
void shcap_stepper_set_progress(shcap_stepper *st,
                                void (*fn)(void *ctx, double t,
                                           const struct shcap_stepper_stats *s),
                                void *ctx);

#endif
