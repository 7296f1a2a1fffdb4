/* A run of the solver as stored in a file (shcap(5)): the scene and its settings
 * (/scene, params.h), the states at the output times (/state/t, /state/x, /state/u,
 * /state/h), streamed and flushed one by one so that a killed run keeps what it
 * computed, and the run's record (/run).
 * shcap_run_execute() is the whole of shcap-step apart from option parsing. */
#ifndef SHCAP_RUN_H
#define SHCAP_RUN_H

#include <signal.h>

#include "capsule.h"
#include "h5io.h"
#include "mesh.h"
#include "params.h"
#include "state.h"
#include "stepper.h"

/* For --resume: 0 when f's /scene agrees with par in everything but t_end
 * (shcap_params_compare), par->t_end is not before the last stored state and f has an
 * /estimate exactly when par->estimate asks for one; else
 * SHCAP_EINVAL saying what differs, or another status when f cannot be read. */
int shcap_run_check_resume(shcap_h5 *f, const struct shcap_run_params *par);

struct shcap_run_report {
	struct shcap_stepper_stats stats;
	double wall_seconds;
	double t;            /* time reached */
	size_t outputs;      /* states stored */
	int threads;
	int quad_levels;     /* quadrature degrees of the capsule, and the evaluations */
	int quad_degree[4];  /* of this invocation that used each */
	long quad_evals[4];
	char terms[128];     /* the terms evaluated (shcap_bodies_terms) */
	int bodies;          /* several bodies: how many, the targets of their pair terms */
	char pair_rules[240]; /* by rule (shcap_bodies_pair_rules), the smallest gap stored */
	double gap_min;
	long solves;         /* integral-equation solves (lambda != 1), GMRES iterations */
	long iterations;     /* in all and the most in one solve; 0 for lambda = 1 */
	int iterations_max;
	long sweeps;         /* several bodies with lambda != 1: the coupled solves' block */
	int sweeps_max;      /* Jacobi sweeps in all and the most in one (bodies.h) */
	/* with an estimate (par->estimate): the companion's steps, evaluations, wall time
	 * (in wall_seconds too) and outcome ("complete" or why not) */
	int estimate_degree;
	long estimate_steps, estimate_evals;
	double estimate_seconds;
	char estimate_status[600];
};

/* The relative residual to which a run solves the integral equation of a viscosity
 * contrast (capsule.h) for the per-step error bound tol: 0.1 tol (velocities are of
 * order 1 in units a gamma_max and move the surface by a fraction of that per step),
 * at most 1e-6 and at least 1e-12; 1e-6 at the default tol. The cap: the step's error
 * control does not see the solve's error, which acts on every step alike and adds up,
 * and the residual is relative to the whole right-hand side, of order 1, where the
 * mean migration is 1e-3 of it; at lambda = 5, tol 1e-3, p 12 (share/studies/
 * convergence, where the run's own error estimate missed it) a residual of 1e-4 (0.1
 * tol) put the mean migration's error at 14 %, 1e-5 at 0.25 %, 1e-6 at 0.014 %. */
double shcap_run_solve_tol(double tol);

/* Run the scene from the mesh's initial state (or, with resume, from the last state
 * stored in f), writing /scene, /state and /run into f and flushing after every state.
 * stop: set from a signal handler to stop cleanly after the current step. progress:
 * optional, called after each accepted step. Returns 0 when t_end was reached (and
 * /state@complete is 1), or the stepper's status (SHCAP_EUNSTABLE, SHCAP_EINTR, ...)
 * with /run@status saying why; the states stored before stay valid in every case. */
int shcap_run_execute(shcap_h5 *f, const shcap_mesh *mesh,
                      const struct shcap_run_params *par, int resume,
                      volatile sig_atomic_t *stop,
                      void (*progress)(void *ctx, double t,
                                       const struct shcap_stepper_stats *s),
                      void *ctx, struct shcap_run_report *report);

#endif
