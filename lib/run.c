/* A run of the solver: the initial state or the resumed one, the stepping between
 * output times, the states streamed into /state and the record in /run. Interface:
 * run.h. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "estimate.h"
#include "membrane.h"
#include "run.h"
#include "state.h"
#include "status.h"

int shcap_run_check_resume(shcap_h5 *f, const struct shcap_run_params *par)
{
	struct shcap_run_params stored;
	double t_last;
	int st;

	if ((st = shcap_params_read(f, &stored)) || (st = shcap_params_compare(par, &stored)) ||
	    (st = shcap_state_last_time(f, &t_last)))
		return st;
	/* an estimate is part of the run: its series must go on with the states */
	if (shcap_h5_has(f, "/estimate") != (par->estimate != 0))
		return shcap_error(SHCAP_EINVAL, par->estimate
		                   ? "--resume --estimate: the run has no estimate (resume it without --estimate)"
		                   : "--resume: the run has an estimate (/estimate): resume it with --estimate");
	/* the states past the new end would stay, contradicting /scene@t_end */
	if (par->t_end < t_last)
		return shcap_error(SHCAP_EINVAL, "--resume: --t-end %g is before the last stored "
		                   "state, t = %g (give --t-end %g or later)", par->t_end, t_last,
		                   t_last);
	return 0;
}

static double now(void)
{
	struct timespec ts;
	clock_gettime(CLOCK_MONOTONIC, &ts);
	return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

double shcap_run_solve_tol(double tol)
{
	return fmax(fmin(0.1 * tol, 1e-6), 1e-12);
}

/* "20:251 24:215 28:83 32:1": each quadrature degree and the evaluations that used it. */
static const char *quad_text(const struct shcap_run_report *r, char *buf, size_t len)
{
	size_t k = 0;

	buf[0] = 0;
	for (int l = 0; l < r->quad_levels && k < len; l++)
		k += snprintf(buf + k, len - k, "%s%d:%ld", l ? " " : "", r->quad_degree[l],
		              r->quad_evals[l]);
	return buf;
}

static int write_record(shcap_h5 *f, const struct shcap_scene *scene,
                        const struct shcap_run_report *r, const char *status,
                        const char *par_operator)
{
	char used[128];
	const char *g = "/run";
	const struct shcap_stepper_stats *s = &r->stats;
	const char *tu = shcap_scene_units(scene, SHCAP_U_TIME);
	int st;

	if ((st = shcap_h5_mkgroup(f, g)) ||
	    (st = shcap_h5_set_int(f, g, "steps", s->steps, NULL)) ||
	    (st = shcap_h5_set_int(f, g, "rejected", s->rejected, NULL)) ||
	    (st = shcap_h5_set_int(f, g, "rhs_evals", s->rhs_evals, NULL)) ||
	    (st = shcap_h5_set_double(f, g, "wall_seconds", r->wall_seconds, "s")) ||
	    (st = shcap_h5_set_double(f, g, "h_min", isfinite(s->h_min) ? s->h_min : 0, tu)) ||
	    (st = shcap_h5_set_double(f, g, "volume_drift", s->volume0 > 0 ? fabs(s->volume / s->volume0 - 1) : 0, "1")) ||
	    (st = shcap_h5_set_double(f, g, "top_energy", s->top_energy, "1")) ||
	    (st = shcap_h5_set_double(f, g, "t_reached", r->t, tu)) ||
	    (st = shcap_h5_set_int(f, g, "threads", r->threads, NULL)) ||
	    (st = shcap_h5_set_string(f, g, "quad_degrees", quad_text(r, used, sizeof used))) ||
	    (st = shcap_h5_set_string(f, g, "terms", r->terms)) ||
	    (st = shcap_h5_set_string(f, g, "status", status)))
		return st;
	/* the implicit methods' operator */
	if ((s->op_evals || s->op_loaded) &&
	    ((st = shcap_h5_set_int(f, g, "operator_evals", s->op_evals, NULL)) ||
	     (st = shcap_h5_set_double(f, g, "operator_seconds", s->op_seconds, "s")) ||
	     (st = shcap_h5_set_double(f, g, "operator_bytes", s->op_bytes, "B"))))
		return st;
	/* --operator: read from the file (1), or measured and written there (0) */
	if (par_operator && (st = shcap_h5_set_int(f, g, "operator_loaded", s->op_loaded, NULL)))
		return st;
	/* what the estimate did (--estimate only; /estimate holds it all) */
	if (r->estimate_degree > 0) {
		char what[700];
		snprintf(what, sizeof what, "space: companion at degree %d; time: step errors; %s",
		         r->estimate_degree, r->estimate_status[0] ? r->estimate_status : "not made");
		if ((st = shcap_h5_set_string(f, g, "estimate", what)) ||
		    (st = shcap_h5_set_double(f, g, "estimate_seconds", r->estimate_seconds, "s")))
			return st;
	}
	/* several bodies: the pair terms' targets by rule, the smallest gap stored */
	if (r->bodies > 1) {
		if ((st = shcap_h5_set_int(f, g, "bodies", r->bodies, NULL)) ||
		    (st = shcap_h5_set_string(f, g, "pair_targets", r->pair_rules)) ||
		    (isfinite(r->gap_min) &&
		     (st = shcap_h5_set_double(f, g, "gap_min", r->gap_min, "a"))))
			return st;
	}
	/* the viscosity contrast's integral equation (lambda != 1 only) */
	if (r->solves && ((st = shcap_h5_set_int(f, g, "solves", r->solves, NULL)) ||
	                  (st = shcap_h5_set_int(f, g, "iterations", r->iterations, NULL)) ||
	                  (st = shcap_h5_set_int(f, g, "iterations_max", r->iterations_max, NULL))))
		return st;
	/* several bodies with lambda != 1: the coupled equation's sweeps */
	if (r->sweeps && ((st = shcap_h5_set_int(f, g, "sweeps", r->sweeps, NULL)) ||
	                  (st = shcap_h5_set_int(f, g, "sweeps_max", r->sweeps_max, NULL))))
		return st;
	return shcap_h5_flush(f);
}

/* A capsule marched through the output times of the run, its states appended to a
 * group laid out as /state: the run itself, or the companion of its estimate. */
struct leg {
	shcap_h5 *f;
	const char *group;
	const shcap_mesh *mesh;
	int nbody;           /* bodies of the mesh */
	size_t nc;           /* coefficients of a component row over all bodies, nbody ncoef */
	shcap_capsule *cap;  /* one body: its capsule (bodies wraps it); NULL for several */
	shcap_bodies *bodies;
	shcap_stepper *stp;
	double *x, *u, t, h;
	size_t n;            /* states stored */
	double t_stored;     /* time of the last one */
	double *g, *xg;      /* with an estimate, the run's leg: the step errors' sum, x + g */
	int pc;              /* and the companion's degree */
	shcap_capsule *cap_g; /* the velocity of x + g (its own: a contrast's GMRES history) */
	shcap_bodies *bodies_g;
	double *ug, *drift, t_drift; /* u(x + g), each body's translation change at t_drift */
	double gap_min;      /* several bodies: the smallest gap stored */
};

static void leg_free(struct leg *L)
{
	shcap_stepper_free(L->stp);
	shcap_bodies_free(L->bodies);
	shcap_capsule_free(L->cap);
	shcap_bodies_free(L->bodies_g);
	shcap_capsule_free(L->cap_g);
	free(L->x);
	free(L->g);
}

/* The bodies of mesh m (one: its capsule) for the scene, with the run's quadrature and
 * solve tolerances. */
static int bodies_open(shcap_bodies **b, shcap_capsule **cap, const shcap_mesh *m,
                       const struct shcap_scene *scene, const struct shcap_run_params *par)
{
	int n = m->nbody > 1 ? m->nbody : 1, st = 0;

	if (n == 1 && (*cap = shcap_capsule_alloc(m->p, m->q, m->ref, scene)))
		*b = shcap_bodies_wrap(*cap);
	else if (n > 1)
		*b = shcap_bodies_alloc(n, m->p, m->q, m->ref, scene);
	if (!*b)
		return SHCAP_EINVAL;
	if ((st = shcap_bodies_set_quad_tol(*b, par->quad_tol)) ||
	    (n > 1 && (st = shcap_bodies_set_gap_min(*b, par->contact_gap))))
		return st;
	for (int i = 0; i < n && !st; i++)
		st = shcap_capsule_set_solve_tol(shcap_bodies_capsule(*b, i),
		                                 shcap_run_solve_tol(par->tol));
	return st;
}

/* The capsule and stepper of mesh m; limits may differ from the scene's (companion). */
static int leg_alloc(struct leg *L, shcap_h5 *f, const char *group, const shcap_mesh *m,
                     const struct shcap_run_params *par,
                     const struct shcap_stepper_limits *limits, const char *op_path)
{
	size_t nc;
	double *v0;
	int st;

	memset(L, 0, sizeof *L);
	L->f = f, L->group = group, L->mesh = m, L->gap_min = INFINITY;
	L->nbody = m->nbody > 1 ? m->nbody : 1;
	L->nc = nc = m->ncoef * (size_t)L->nbody;
	if (!(L->x = malloc((6 * nc + (size_t)L->nbody) * sizeof *L->x)))
		return shcap_error(SHCAP_ENOMEM, "no memory for the state");
	L->u = L->x + 3 * nc, v0 = L->u + 3 * nc;
	if ((st = bodies_open(&L->bodies, &L->cap, m, &par->scene, par)))
		return st;
	if (!(L->stp = shcap_stepper_alloc_bodies(L->bodies, par->method, par->tol, limits,
	                                          op_path)))
		return strstr(shcap_errmsg(), "operator") && op_path ? SHCAP_EFORMAT : SHCAP_EINVAL;
	for (int i = 0; i < L->nbody; i++)
		v0[i] = shcap_capsule_volume(shcap_bodies_capsule(L->bodies, i),
		                             m->x0 + 3 * m->ncoef * i);
	shcap_stepper_set_volumes0(L->stp, v0);
	return 0;
}

/* The state's velocity at the leg's time, and with several bodies the smallest gap
 * between two surfaces (shcap_mesh_closest: to their nearest points), appended before
 * the state (whose time is appended last). */
static int leg_velocity(struct leg *L, int with_gap)
{
	int st = shcap_bodies_velocity(L->bodies, L->t, L->x, L->u), pair[2];
	double gap;

	if (st || L->nbody == 1 || !with_gap)
		return st;
	gap = shcap_bodies_gap(L->bodies, pair); /* of this state (bodies.h) */
	L->gap_min = fmin(L->gap_min, gap);
	return shcap_state_append_gap(L->f, gap, pair);
}

/* ---- the time part of an estimate: x + g and the space factor at every output ---- */

static const char *const EST = "/estimate", *const EST_TIME = "/estimate/time",
                  *const EST_SPACE = "/estimate/space", *const EST_F = "/estimate/space_factor";

/* The drift the shape's error drives in the migration, which the step errors carried
 * by the linearised membrane operator miss: the translation velocity (degree-0
 * coefficients) of x + g against x's. With first 0, g's translation first gains the
 * last output's drift times the time since (the rule of the left end, so that a resumed
 * run, which has x + g as stored, goes on identically); then the drift at x + g is
 * measured for the next interval. */
static int estimate_drift(struct leg *L, int first)
{
	size_t nc = L->mesh->ncoef, nb = 3 * nc;
	int st;

	for (int b = 0; b < L->nbody && !first; b++)
		for (int c = 0; c < 3; c++)
			L->g[b * nb + c * nc] += L->drift[3 * b + c] * (L->t - L->t_drift);
	for (size_t i = 0; i < 3 * L->nc; i++)
		L->xg[i] = L->x[i] + L->g[i];
	if ((st = shcap_bodies_velocity(L->bodies_g, L->t, L->xg, L->ug)))
		return st;
	for (int b = 0; b < L->nbody; b++)
		for (int c = 0; c < 3; c++)
			L->drift[3 * b + c] = L->ug[b * nb + c * nc] - L->u[b * nb + c * nc];
	L->t_drift = L->t;
	return 0;
}

static int estimate_append(struct leg *L)
{
	double F = 0;
	int st;

	for (int b = 0; b < L->nbody; b++) /* the largest of the bodies' */
		F = fmax(F, shcap_estimate_space_factor(L->mesh->p, L->pc,
		                                        L->u + 3 * L->mesh->ncoef * b));
	if ((st = estimate_drift(L, L->t == 0)))
		return st;
	if ((st = shcap_h5_series_append(L->f, EST_F, &F, 1)))
		return st;
	return shcap_state_append_in(L->f, EST_TIME, L->nc, L->t, L->xg, NULL, 0);
}

static int estimate_create(struct leg *L, const struct shcap_run_params *par)
{
	char method[256];
	int st;

	snprintf(method, sizeof method, "companion at degree space_degree, its difference "
	         "scaled by (tau_p/tau_pc)^%g; accumulated step error estimates carried by "
	         "the linearised operator, and the migration drift of x + G at each output",
	         SHCAP_ESTIMATE_BETA);
	if ((st = shcap_h5_mkgroup(L->f, EST)) ||
	    (st = shcap_h5_set_string(L->f, EST, "method", method)) ||
	    (st = shcap_h5_set_int(L->f, EST, "space_degree", L->pc, NULL)) ||
	    (st = shcap_h5_set_int(L->f, EST, "complete", 0, NULL)) ||
	    (st = shcap_h5_set_string(L->f, EST, "status", "running")) ||
	    (st = shcap_state_create_bodies_in(L->f, EST_TIME, L->nbody, L->mesh->ncoef,
	                                       &par->scene, 0)) ||
	    (st = shcap_h5_series_create(L->f, EST_F, 0, NULL, "1")))
		return st;
	return 0;
}

/* The run's leg with an estimate: g, x + g and the capsule of its velocity; the
 * companion's degree. */
static int estimate_alloc(struct leg *L, const struct shcap_run_params *par)
{
	int st;
	size_t nc = 3 * L->nc;

	if ((L->pc = shcap_estimate_degree(L->mesh->p)) < 0)
		return shcap_error(SHCAP_EINVAL, "--estimate needs a degree p >= %d (the companion "
		                   "is at degree max(4, p/2)), the mesh has p = %d",
		                   SHCAP_ESTIMATE_PMIN, L->mesh->p);
	if (!(L->g = calloc(3 * nc + 3 * (size_t)L->nbody, sizeof *L->g)))
		return shcap_error(SHCAP_ENOMEM, "no memory for the error estimate");
	L->xg = L->g + nc, L->ug = L->xg + nc, L->drift = L->ug + nc;
	if ((st = bodies_open(&L->bodies_g, &L->cap_g, L->mesh, &par->scene, par)))
		return st;
	return shcap_stepper_set_error_sum(L->stp, L->g);
}

/* A resumed run with an estimate: the run's states and the estimate's series cut to
 * the n they share; x + g of the last one in L->xg. */
static int estimate_resume(struct leg *L, size_t *n)
{
	size_t nt, nf;
	double t;
	int st;

	if ((st = shcap_state_realign_in(L->f, EST_TIME, &nt)) ||
	    (st = shcap_h5_series_length(L->f, EST_F, &nf)))
		return st;
	*n = nt < *n ? nt : *n;
	*n = nf < *n ? nf : *n;
	if ((st = shcap_h5_series_truncate(L->f, EST_F, *n)) ||
	    (st = shcap_state_truncate_in(L->f, EST_TIME, *n)) ||
	    (st = shcap_state_truncate_in(L->f, "/state", *n)))
		return st;
	return shcap_state_read_in(L->f, EST_TIME, L->nc, *n - 1, &t, L->xg, NULL, NULL);
}

/* Start: a fresh run writes the scene and state 0; a resumed one reads its last state. */
static int start(struct leg *L, const struct shcap_run_params *par, int resume)
{
	shcap_h5 *f = L->f;
	const shcap_mesh *mesh = L->mesh;
	int st;

	if (!resume) {
		memcpy(L->x, mesh->x0, 3 * L->nc * sizeof *L->x);
		L->t = 0, L->h = 0, L->n = 1;
		if ((st = shcap_params_write(f, par)) ||
		    (st = shcap_state_create_bodies_in(f, "/state", L->nbody, mesh->ncoef,
		                                       &par->scene, 1)) ||
		    (L->nbody > 1 && (st = shcap_state_create_gap(f))) ||
		    (st = leg_velocity(L, 1)) ||
		    (st = shcap_state_append(f, L->nc, 0, L->x, L->u, 0)))
			return st;
		return L->g ? (st = estimate_create(L, par)) ? st : estimate_append(L) : 0;
	}
	if ((st = shcap_run_check_resume(f, par)) || (st = shcap_state_realign(f, &L->n)))
		return st;
	if (L->g && (st = estimate_resume(L, &L->n)))
		return st;
	if ((st = shcap_params_write_resumed(f, par)) ||
	    (st = shcap_state_read(f, L->nc, L->n - 1, &L->t, L->x, L->u, &L->h)))
		return st;
	if (!L->g)
		return 0;
	for (size_t i = 0; i < 3 * L->nc; i++)
		L->g[i] = L->xg[i] - L->x[i];
	return estimate_drift(L, 1); /* the drift at the last output, for the next interval */
}

/* The companion's start: its group's first state, or its last one when resumed. */
static int start_companion(struct leg *L, const struct shcap_run_params *par)
{
	const shcap_mesh *m = L->mesh;
	int st;

	if (shcap_h5_has(L->f, L->group)) {
		if ((st = shcap_state_realign_in(L->f, L->group, &L->n)))
			return st;
		return shcap_state_read_in(L->f, L->group, L->nc, L->n - 1, &L->t, L->x, NULL,
		                           &L->h);
	}
	memcpy(L->x, m->x0, 3 * L->nc * sizeof *L->x);
	L->t = 0, L->h = 0, L->n = 1;
	if ((st = shcap_state_create_bodies_in(L->f, L->group, L->nbody, m->ncoef, &par->scene,
	                                       1)) ||
	    (st = leg_velocity(L, 0)))
		return st;
	return shcap_state_append_in(L->f, L->group, L->nc, 0, L->x, L->u, 0);
}

/* March from the leg's last state to t_end: outputs at k dt_out (computed, not
 * accumulated) and at t_end, each appended to the leg's group. */
static int march(struct leg *L, const struct shcap_run_params *par,
                 volatile sig_atomic_t *stop)
{
	size_t nc = L->nc;
	int st = 0;

	L->t_stored = L->t;
	for (size_t k = L->n; !st; k++) {
		double t1 = k * par->dt_out;
		/* an output within rounding of the end is the end (3 x 0.3 < 0.9) */
		if (t1 > par->t_end - 1e-9 * par->dt_out)
			t1 = par->t_end;
		if (L->t >= par->t_end)
			break;
		if (t1 <= L->t)
			continue;
		if ((st = shcap_stepper_advance(L->stp, &L->t, t1, L->x, &L->h, stop)) ||
		    (st = leg_velocity(L, !strcmp(L->group, "/state"))) ||
		    (st = shcap_state_append_in(L->f, L->group, nc, L->t, L->x, L->u, L->h)) ||
		    (L->g && (st = estimate_append(L))))
			break;
		L->n++;
		L->t_stored = L->t;
	}
	return st;
}

/* The space factor of every stored state for the companion's degree pc, rewritten
 * (a companion that moved up a degree changes it). */
static int rewrite_space_factor(shcap_h5 *f, const shcap_mesh *mesh, int pc)
{
	const int nbody = mesh->nbody > 1 ? mesh->nbody : 1;
	size_t n, nc = 3 * mesh->ncoef * (size_t)nbody;
	double *u = malloc(nc * sizeof *u), F;
	int st;

	if (!u)
		return shcap_error(SHCAP_ENOMEM, "no memory for a velocity");
	if (!(st = shcap_state_count(f, &n)))
		st = shcap_h5_series_truncate(f, EST_F, 0);
	for (size_t i = 0; i < n && !st; i++) {
		if ((st = shcap_h5_series_read_row(f, "/state/u", i, u, nc)))
			break;
		F = 0;
		for (int b = 0; b < nbody; b++) /* the largest of the bodies' */
			F = fmax(F, shcap_estimate_space_factor(mesh->p, pc, u + 3 * mesh->ncoef * b));
		st = shcap_h5_series_append(f, EST_F, &F, 1);
	}
	free(u);
	return st;
}

/* One companion at degree pc: stepped from its first state, or from the last one a
 * resumed run stored. */
static int companion_leg(shcap_h5 *f, const shcap_mesh *mesh, int pc,
                         const struct shcap_run_params *par, volatile sig_atomic_t *stop,
                         struct shcap_run_report *report)
{
	struct shcap_stepper_limits lim = par->limits;
	shcap_mesh *mc = NULL;
	struct leg L = { 0 };
	int st;

	lim.max_top_energy = INFINITY;
	if (!(st = shcap_mesh_resize(mesh, pc, &mc)) &&
	    !(st = leg_alloc(&L, f, EST_SPACE, mc, par, &lim, NULL)) &&
	    !(st = start_companion(&L, par)))
		st = march(&L, par, stop);
	if (L.stp) {
		report->estimate_steps += shcap_stepper_stats(L.stp)->steps;
		report->estimate_evals += shcap_stepper_stats(L.stp)->rhs_evals;
	}
	leg_free(&L);
	shcap_mesh_free(mc);
	return st;
}

/* The companion of the estimate: the mesh at degree pc, the same scene, tolerance and
 * outputs, no top-degree limit (a low degree piles energy there by design; its volume
 * drift still stops it). A companion that stops on an instability is tried once more
 * two degrees up (still below p - 1): a large deformation that degree pc cannot hold.
 * Records its outcome in /estimate; a companion that stops there too leaves the run
 * complete and the estimate incomplete (@complete 0, @status why). */
static int run_companion(shcap_h5 *f, const shcap_mesh *mesh, const struct shcap_run_params *par,
                         volatile sig_atomic_t *stop, struct shcap_run_report *report)
{
	double t0 = now();
	char status[600] = "complete";
	long pc;
	int st;

	if ((st = shcap_h5_get_int(f, EST, "space_degree", &pc)))
		return st;
	st = companion_leg(f, mesh, (int)pc, par, stop, report);
	if (st == SHCAP_EUNSTABLE && pc + 2 <= mesh->p - 2) {
		snprintf(status, sizeof status, "%s", shcap_errmsg());
		pc += 2;
		if ((st = shcap_h5_remove(f, EST_SPACE)) ||
		    (st = shcap_h5_set_int(f, EST, "space_degree", pc, NULL)) ||
		    (st = shcap_h5_set_string(f, EST, "moved_up", status)) ||
		    (st = rewrite_space_factor(f, mesh, (int)pc)))
			return st;
		st = companion_leg(f, mesh, (int)pc, par, stop, report);
		snprintf(status, sizeof status, "complete");
	}
	report->estimate_degree = (int)pc;
	report->estimate_seconds += now() - t0;
	if (st)
		snprintf(status, sizeof status, "companion at degree %ld: %s: %s", pc,
		         shcap_strerror(st), shcap_errmsg());
	snprintf(report->estimate_status, sizeof report->estimate_status, "%s", status);
	/* an interrupted companion resumes; any other stop is the estimate's outcome */
	if (st == SHCAP_EINTR)
		return st;
	if ((st = shcap_h5_set_int(f, EST, "complete", strcmp(status, "complete") ? 0 : 1, NULL)) ||
	    (st = shcap_h5_set_string(f, EST, "status", status)) ||
	    (st = shcap_h5_set_double(f, EST, "seconds", report->estimate_seconds, "s")) ||
	    (st = shcap_h5_set_int(f, EST, "steps", report->estimate_steps, NULL)) ||
	    (st = shcap_h5_set_int(f, EST, "rhs_evals", report->estimate_evals, NULL)))
		return st;
	return shcap_h5_flush(f);
}

static void report_leg(const struct leg *L, struct shcap_run_report *report)
{
	report->stats = L->stp ? *shcap_stepper_stats(L->stp) : report->stats;
	for (int i = 0; L->bodies && i < L->nbody; i++) { /* the bodies' sums */
		shcap_capsule *cap = shcap_bodies_capsule(L->bodies, i);
		long evals[4], solves, iterations;
		int largest;
		report->quad_levels = shcap_capsule_quad_levels(cap, report->quad_degree, evals);
		shcap_capsule_solve_iterations(cap, &solves, &iterations, &largest);
		for (int l = 0; l < report->quad_levels; l++)
			report->quad_evals[l] += evals[l];
		report->solves += solves, report->iterations += iterations;
		report->iterations_max = largest > report->iterations_max ? largest
		                                                          : report->iterations_max;
	}
	if (L->bodies)
		snprintf(report->terms, sizeof report->terms, "%s", shcap_bodies_terms(L->bodies));
	if (L->bodies && L->nbody > 1) {
		report->bodies = L->nbody, report->gap_min = L->gap_min;
		shcap_bodies_pair_rules(L->bodies, report->pair_rules, sizeof report->pair_rules);
		{
			long solves, sweeps;
			int most;
			shcap_bodies_sweeps(L->bodies, &solves, &sweeps, &most);
			report->sweeps += sweeps;
			report->sweeps_max = most > report->sweeps_max ? most : report->sweeps_max;
		}
	}
	report->t = L->t_stored;
	report->outputs = L->n;
}

int shcap_run_execute(shcap_h5 *f, const shcap_mesh *mesh,
                      const struct shcap_run_params *par, int resume,
                      volatile sig_atomic_t *stop,
                      void (*progress)(void *, double, const struct shcap_stepper_stats *),
                      void *ctx, struct shcap_run_report *report)
{
	double t0 = now();
	struct leg L;
	int st;
	char status[600];

	memset(report, 0, sizeof *report);
#ifdef _OPENMP
	report->threads = omp_get_max_threads();
#else
	report->threads = 1;
#endif
	if (!(st = leg_alloc(&L, f, "/state", mesh, par, &par->limits, par->operator_path))) {
		shcap_stepper_set_progress(L.stp, progress, ctx);
		if (!par->estimate || !(st = estimate_alloc(&L, par)))
			if (!(st = start(&L, par, resume)))
				st = march(&L, par, stop);
	}
	report_leg(&L, report);
	report->estimate_degree = L.pc;
	if (!st && par->estimate)
		st = run_companion(f, mesh, par, stop, report);
	else if (L.g && L.n > 0 && st != SHCAP_EINTR) /* not resumable: the estimate says so */
		shcap_h5_set_string(f, EST, "status", "not made: the run stopped");
	report->wall_seconds = now() - t0;
	if (!st)
		snprintf(status, sizeof status, "complete");
	else
		snprintf(status, sizeof status, "%s: %s", shcap_strerror(st), shcap_errmsg());
	if (L.n > 0) {
		int s2 = write_record(f, &par->scene, report, status, par->operator_path);
		if (!st && !s2)
			s2 = shcap_h5_set_int(f, "/state", "complete", 1, NULL);
		if (!st)
			st = s2;
	}
	leg_free(&L);
	return st;
}
