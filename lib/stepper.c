/* Adaptive time stepping of the capsule (DESIGN §6): GSL odeiv2 for the explicit
 * Runge-Kutta pairs, and the extrapolated linearly implicit Euler methods imex2/3/4 with
 * the sphere operator of sphereop.c as implicit part; every accepted step checked for
 * instability (volume drift, top-degree energy, step size). Interface: stepper.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "bodies.h"
#include "sht.h"
#include "sphereop.h"
#include "status.h"
#include "stepper.h"

static const char *method_names[] = { "rkf45", "rkck", "rk8pd", "imex2", "imex3", "imex4" };

struct shcap_stepper {
	shcap_bodies *bodies;     /* the set stepped (bodies.h) */
	int own_bodies;           /* made here around one capsule (_alloc_file) */
	int nbody, method, p;
	size_t nb;                /* a body's state, 3 (p+1)^2 */
	size_t n;                 /* the state, nbody nb */
	double *vol0;             /* nbody: each body's volume at the start */
	double tol;
	struct shcap_stepper_limits lim;
	struct shcap_stepper_stats stats;
	long evals0;              /* capsule evaluations before this stepper */
	int rhs_status;           /* status of the last right-hand side */
	char rhs_msg[256];        /* and its message when it failed */
	gsl_odeiv2_system sys;
	gsl_odeiv2_step *step;
	gsl_odeiv2_control *ctl;
	gsl_odeiv2_evolve *evo;
	/* each body's linearised operator (sphereop.h; the imex methods, and the explicit
	 * ones with an error sum), one for all bodies whose references are translates of
	 * each other (ops[i] == ops[k]); R its frame at the step's start, 9 nbody */
	shcap_sphereop **ops;
	double *R;
	int order;                /* imex: extrapolation order */
	double *k0, *k1, *y1, *y2, *save; /* scratch, n each */
	double *table;            /* imex: extrapolation table, (order + 1) x n */
	void (*progress)(void *, double, const struct shcap_stepper_stats *);
	void *progress_ctx;
	double *err_sum;          /* n: the accepted steps' error estimates added up, or NULL */
};

int shcap_stepper_method_parse(const char *name)
{
	for (int i = 0; i < (int)(sizeof method_names / sizeof *method_names); i++)
		if (!strcmp(name, method_names[i]))
			return i;
	return -1;
}

const char *shcap_stepper_method_name(int method)
{
	return method >= 0 && method <= SHCAP_METHOD_IMEX4 ? method_names[method] : "unknown";
}

static int gsl_rhs(double t, const double y[], double dydt[], void *params)
{
	shcap_stepper *st = params;

	st->rhs_status = shcap_bodies_motion(st->bodies, t, y, dydt);
	if (st->rhs_status) /* remember why: GSL retries the step with half the size */
		snprintf(st->rhs_msg, sizeof st->rhs_msg, "%s", shcap_errmsg());
	return st->rhs_status ? GSL_FAILURE : GSL_SUCCESS;
}

static int alloc_gsl(shcap_stepper *st)
{
	const gsl_odeiv2_step_type *types[] = { gsl_odeiv2_step_rkf45, gsl_odeiv2_step_rkck,
	                                        gsl_odeiv2_step_rk8pd };

	st->sys = (gsl_odeiv2_system){ gsl_rhs, NULL, st->n, st };
	st->step = gsl_odeiv2_step_alloc(types[st->method], st->n);
	st->ctl = gsl_odeiv2_control_y_new(st->tol, 0);
	st->evo = gsl_odeiv2_evolve_alloc(st->n);
	if (!st->step || !st->ctl || !st->evo)
		return shcap_error(SHCAP_ENOMEM, "no memory for the time stepper");
	return 0;
}

/* Whether the references of bodies a and b differ only by a translation (the degree-0
 * coefficients): then one operator serves both. */
static int same_reference(const shcap_stepper *st, int a, int b)
{
	const double *ra = shcap_capsule_reference(shcap_bodies_capsule(st->bodies, a));
	const double *rb = shcap_capsule_reference(shcap_bodies_capsule(st->bodies, b));
	const size_t ncp = st->nb / 3;

	for (size_t i = 0; i < st->nb; i++)
		if (i % ncp && ra[i] != rb[i])
			return 0;
	return 1;
}

/* The linearised operator (sphereop.h) of each body, shared between bodies with the
 * same reference shape, its cost in the stats. */
static int measure_operator(shcap_stepper *st, const char *op_path)
{
	struct timespec t0, t1;

	if (!(st->ops = calloc((size_t)st->nbody, sizeof *st->ops)))
		return shcap_error(SHCAP_ENOMEM, "no memory for the operators");
	clock_gettime(CLOCK_MONOTONIC, &t0);
	for (int i = 0; i < st->nbody; i++) {
		shcap_capsule *cap = shcap_bodies_capsule(st->bodies, i);
		for (int k = 0; k < i && !st->ops[i]; k++)
			if (same_reference(st, i, k))
				st->ops[i] = st->ops[k];
		if (st->ops[i])
			continue;
		if (i > 0 && op_path)
			return shcap_error(SHCAP_EINVAL, "%s: an operator file holds one reference "
			                   "shape, and body %d's differs from body 1's", op_path, i + 1);
		st->ops[i] = shcap_sphereop_alloc_file(st->p, shcap_capsule_fine_degree(cap),
		                                       shcap_capsule_reference(cap),
		                                       shcap_capsule_scene(cap), op_path,
		                                       &st->stats.op_loaded);
		if (!st->ops[i])
			return SHCAP_ENOMEM;
		st->stats.op_evals += shcap_sphereop_evals(st->ops[i]);
		st->stats.op_bytes += (double)shcap_sphereop_bytes(st->ops[i]);
	}
	clock_gettime(CLOCK_MONOTONIC, &t1);
	st->stats.op_seconds = (t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec);
	return 0;
}

shcap_stepper *shcap_stepper_alloc(shcap_capsule *cap, int method, double tol,
                                   const struct shcap_stepper_limits *limits)
{
	return shcap_stepper_alloc_file(cap, method, tol, limits, NULL);
}

shcap_stepper *shcap_stepper_alloc_file(shcap_capsule *cap, int method, double tol,
                                        const struct shcap_stepper_limits *limits,
                                        const char *op_path)
{
	shcap_bodies *b = shcap_bodies_wrap(cap);
	shcap_stepper *st = b ? shcap_stepper_alloc_bodies(b, method, tol, limits, op_path) : NULL;

	if (st)
		st->own_bodies = 1;
	else
		shcap_bodies_free(b);
	return st;
}

/* The state's scratch: k0, k1, y1, y2, save, the table, each body's volume and frame. */
static int alloc_scratch(shcap_stepper *st)
{
	st->k0 = malloc(((6 + SHCAP_IMEX_MAXORDER) * st->n + 10 * (size_t)st->nbody) *
	                sizeof(double));
	if (!st->k0)
		return shcap_error(SHCAP_ENOMEM, "no memory for the time stepper");
	st->k1 = st->k0 + st->n, st->y1 = st->k1 + st->n, st->y2 = st->y1 + st->n;
	st->save = st->y2 + st->n, st->table = st->save + st->n;
	st->vol0 = st->table + (1 + SHCAP_IMEX_MAXORDER) * st->n;
	st->R = st->vol0 + st->nbody;
	for (int i = 0; i < st->nbody; i++)
		st->vol0[i] = 0;
	return 0;
}

shcap_stepper *shcap_stepper_alloc_bodies(shcap_bodies *b, int method, double tol,
                                          const struct shcap_stepper_limits *limits,
                                          const char *op_path)
{
	shcap_stepper *st;
	int s;

	if (method < 0 || method > SHCAP_METHOD_IMEX4 || !(tol > 0) || !(tol < 1)) {
		shcap_error(SHCAP_EINVAL, "unknown method or tolerance outside (0, 1)");
		return NULL;
	}
	st = calloc(1, sizeof *st);
	if (!st) {
		shcap_error(SHCAP_ENOMEM, "no memory for the time stepper");
		return NULL;
	}
	st->bodies = b, st->nbody = shcap_bodies_count(b), st->method = method, st->tol = tol;
	st->p = shcap_capsule_degree(shcap_bodies_capsule(b, 0));
	st->nb = 3 * shcap_sht_ncoef(st->p), st->n = shcap_bodies_size(b);
	st->lim = limits ? *limits
	                 : (struct shcap_stepper_limits){ 1e-2, 1e-3, 1e-9 };
	st->evals0 = shcap_bodies_evals(b);
	st->stats.h_min = INFINITY;
	if (!(s = alloc_scratch(st))) {
		if (method >= SHCAP_METHOD_IMEX2) {
			st->order = 2 + method - SHCAP_METHOD_IMEX2;
			s = measure_operator(st, op_path);
		} else {
			s = alloc_gsl(st);
		}
	}
	if (s) {
		shcap_stepper_free(st);
		return NULL;
	}
	return st;
}

void shcap_stepper_free(shcap_stepper *st)
{
	if (!st)
		return;
	if (st->step)
		gsl_odeiv2_step_free(st->step);
	if (st->ctl)
		gsl_odeiv2_control_free(st->ctl);
	if (st->evo)
		gsl_odeiv2_evolve_free(st->evo);
	for (int i = 0; st->ops && i < st->nbody; i++) {
		int first = 1; /* a shared operator is freed at its first holder only */
		for (int k = 0; k < i; k++)
			first &= st->ops[k] != st->ops[i];
		if (first)
			shcap_sphereop_free(st->ops[i]);
	}
	free(st->ops);
	free(st->k0);
	if (st->own_bodies)
		shcap_bodies_free(st->bodies);
	free(st);
}

void shcap_stepper_set_volume0(shcap_stepper *st, double volume0)
{
	st->vol0[0] = st->stats.volume0 = volume0;
}

void shcap_stepper_set_volumes0(shcap_stepper *st, const double *volume0)
{
	for (int i = 0; i < st->nbody; i++)
		st->vol0[i] = volume0[i];
	st->stats.volume0 = volume0[0];
}

/* vec <- R_i (I - h L_i)^-1 R_i^T vec for every body i (the frames in st->R). */
static int solve_blocks(shcap_stepper *st, double h, double *vec)
{
	int s = 0;

	for (int i = 0; i < st->nbody && !s; i++)
		s = shcap_sphereop_solve(st->ops[i], h, st->R + 9 * i, vec + st->nb * i);
	return s;
}

/* Each body's frame for the state x, into st->R. */
static int frames(shcap_stepper *st, const double *x)
{
	int s = 0;

	for (int i = 0; i < st->nbody && !s; i++)
		s = shcap_sphereop_frame(st->ops[i], x + st->nb * i, st->R + 9 * i);
	return s;
}

const struct shcap_stepper_stats *shcap_stepper_stats(const shcap_stepper *st)
{
	return &st->stats;
}

int shcap_stepper_set_error_sum(shcap_stepper *st, double *g)
{
	st->err_sum = g;
	/* the explicit methods measure the operator that carries the sum */
	return g && !st->ops ? measure_operator(st, NULL) : 0;
}

/* g += a - b over the state, for an accepted step's error estimate. */
static void add_error(shcap_stepper *st, const double *a, const double *b)
{
	for (size_t i = 0; i < st->n; i++)
		st->err_sum[i] += b ? a[i] - b[i] : a[i];
}

void shcap_stepper_set_progress(shcap_stepper *st,
                                void (*fn)(void *, double, const struct shcap_stepper_stats *),
                                void *ctx)
{
	st->progress = fn, st->progress_ctx = ctx;
}

/* The volume and top-degree energy of every body in the stats: the volume and initial
 * volume of the body whose volume drifted most, the largest energy share. */
static void body_checks(shcap_stepper *st, const double *x)
{
	struct shcap_stepper_stats *s = &st->stats;
	double worst = -1;

	s->top_energy = 0;
	for (int i = 0; i < st->nbody; i++) {
		shcap_capsule *cap = shcap_bodies_capsule(st->bodies, i);
		double v = shcap_capsule_volume(cap, x + st->nb * i), d = fabs(v / st->vol0[i] - 1);
		double e = shcap_capsule_top_energy(st->p, x + st->nb * i);
		if (!(d <= worst)) /* NaN counts as worst */
			worst = d, s->volume = v, s->volume0 = st->vol0[i];
		s->top_energy = i ? fmax(s->top_energy, e) : e;
		if (isnan(e))
			s->top_energy = e;
	}
}

/* After an accepted step from (t_old, save) to (t, x): the instability checks. */
static int check_step(shcap_stepper *st, double t_old, double *t, double *x, double dt)
{
	struct shcap_stepper_stats *s = &st->stats;
	const char *why = NULL;
	double drift;

	s->steps++;
	s->h_min = fmin(s->h_min, dt);
	for (size_t i = 0; i < st->n && !why; i++)
		if (!isfinite(x[i]))
			why = "non-finite position";
	if (!why) {
		body_checks(st, x);
		drift = fabs(s->volume / s->volume0 - 1);
		if (!(drift <= st->lim.max_volume_drift))
			why = "volume drift past its bound";
		else if (!(s->top_energy <= st->lim.max_top_energy))
			why = "energy piling up in the top degrees";
	}
	if (!why && dt < st->lim.min_step && *t > t_old)
		why = "step size below its bound";
	s->rhs_evals = shcap_bodies_evals(st->bodies) - st->evals0;
	if (why) {
		int r = shcap_error(SHCAP_EUNSTABLE,
		                    "unstable at t = %.6g (%s): volume drift %.3g (bound %.3g), "
		                    "top-degree energy %.3g (bound %.3g), step %.3g",
		                    *t, why, fabs(s->volume / s->volume0 - 1),
		                    st->lim.max_volume_drift, s->top_energy,
		                    st->lim.max_top_energy, dt);
		memcpy(x, st->save, st->n * sizeof *x);
		*t = t_old;
		return r;
	}
	if (st->progress)
		st->progress(st->progress_ctx, *t, s);
	return 0;
}

static int advance_gsl(shcap_stepper *st, double *t, double t1, double *x, double *h,
                       volatile sig_atomic_t *stop)
{
	int r = 0;

	gsl_odeiv2_evolve_reset(st->evo);
	gsl_odeiv2_step_reset(st->step);
	while (*t < t1 && !r) {
		double t_old = *t, h_old = *h;
		long failed = st->evo->failed_steps;
		int s;

		memcpy(st->save, x, st->n * sizeof *x);
		s = gsl_odeiv2_evolve_apply(st->evo, st->ctl, st->step, &st->sys, t, t1, h, x);
		st->stats.rejected += st->evo->failed_steps - failed;
		if (s) {
			memcpy(x, st->save, st->n * sizeof *x);
			*t = t_old;
			return shcap_error(SHCAP_EUNSTABLE, "unstable at t = %.6g: %s", t_old,
			                   st->rhs_status ? st->rhs_msg : gsl_strerror(s));
		}
		/* GSL lands a hair short of t1 when the step equals t1 - t up to rounding:
		 * that is t1 (a sliver step of 1e-17 would follow otherwise) */
		if (*t < t1 && t1 - *t <= 1e-12 * fmax(1, fabs(t1)))
			*t = t1;
		r = check_step(st, t_old, t, x, *t - t_old);
		/* the sum carried through the step by the linearised operator in the frame of
		 * the new state, then the embedded pair's difference of the accepted step */
		if (!r && st->err_sum) {
			if (!(r = frames(st, x)) && !(r = solve_blocks(st, *t - t_old, st->err_sum)))
				add_error(st, st->evo->yerr, NULL);
		}
		if (*t >= t1) /* the last step was clipped to land on t1: keep the pace */
			*h = fmax(*h, h_old);
		if (!r && stop && *stop)
			r = shcap_error(SHCAP_EINTR, "interrupted at t = %.6g", *t);
	}
	return r;
}

/* y <- x + (I - h L_R)^-1 h k : one linearly implicit Euler step. */
static void imex_euler(shcap_stepper *st, double h, const double *x, const double *k,
                       double *y)
{
	for (size_t i = 0; i < st->n; i++)
		y[i] = h * k[i];
	solve_blocks(st, h, y);
	for (size_t i = 0; i < st->n; i++)
		y[i] += x[i];
}

/* Level j of the extrapolation: n = j + 1 linearly implicit Euler substeps of H/n from
 * (t, x), whose first right-hand side k0 is shared by all levels. Result in T[j]. */
static int imex_level(shcap_stepper *st, int j, double t, double H, const double *x,
                      double *T)
{
	int n = j + 1, s;
	double h = H / n;

	imex_euler(st, h, x, st->k0, T);
	for (int i = 1; i < n; i++) {
		if ((s = shcap_bodies_motion(st->bodies, t + i * h, T, st->k1)))
			return s;
		memcpy(st->y1, T, st->n * sizeof *T);
		imex_euler(st, h, st->y1, st->k1, T);
	}
	return 0;
}

/* One step of size H of the extrapolated linearly implicit Euler method of order
 * k = st->order (harmonic sequence n_j = 1, 2, ..., k; Aitken-Neville in powers of h):
 * T_{j,l+1} = T_{j,l} + (T_{j,l} - T_{j-1,l}) / (n_j / n_{j-l} - 1). Result T_{k,k} in
 * st->y2, error estimate |T_{k,k} - T_{k,k-1}| in *err. */
static int imex_step(shcap_stepper *st, double t, double H, const double *x, double *err)
{
	int k = st->order, s;
	double *row = st->table, *cur = st->table + k * st->n;

	for (int j = 0; j < k; j++) {
		if ((s = imex_level(st, j, t, H, x, cur)))
			return s;
		/* before: row[l] = T_{j-1,l}; after: row[l] = T_{j,l}, l = 0..j */
		for (int l = 1; l <= j; l++) {
			double r = (double)(j + 1) / (j - l + 1) - 1, *prev = row + (l - 1) * st->n;
			for (size_t i = 0; i < st->n; i++) {
				double c = cur[i];
				cur[i] = c + (c - prev[i]) / r;
				prev[i] = c;
			}
		}
		memcpy(row + j * st->n, cur, st->n * sizeof *cur);
	}
	*err = 0;
	for (size_t i = 0; i < st->n; i++)
		*err = fmax(*err, fabs(row[(k - 1) * st->n + i] - row[(k - 2) * st->n + i]));
	if (!isfinite(*err))
		*err = INFINITY;
	memcpy(st->y2, row + (k - 1) * st->n, st->n * sizeof *st->y2);
	return 0;
}

static int advance_imex(shcap_stepper *st, double *t, double t1, double *x, double *h,
                        volatile sig_atomic_t *stop)
{
	int have_k0 = 0, r = 0, s;

	while (*t < t1 && !r) {
		double dt = fmin(*h, t1 - *t), err, fac;

		if (t1 - (*t + dt) <= 1e-12 * fmax(1, fabs(t1))) /* no sliver step after this */
			dt = t1 - *t;

		if (!have_k0) {
			if ((s = frames(st, x)) || (s = shcap_bodies_motion(st->bodies, *t, x, st->k0)))
				return shcap_error(SHCAP_EUNSTABLE, "unstable at t = %.6g: %s", *t,
				                   shcap_errmsg());
			have_k0 = 1;
		}
		if ((s = imex_step(st, *t, dt, x, &err))) {
			/* a trial state the right-hand side cannot take: a rejected step */
			snprintf(st->rhs_msg, sizeof st->rhs_msg, "%s", shcap_errmsg());
			err = INFINITY;
		}
		fac = err > 0 ? 0.9 * pow(st->tol / err, 1.0 / st->order) : 4;
		fac = fmin(4, fmax(0.2, fac));
		if (!(err <= st->tol)) {
			st->stats.rejected++;
			*h = dt * fac;
			if (*h < st->lim.min_step)
				return shcap_error(SHCAP_EUNSTABLE,
				                   "unstable at t = %.6g: step %.3g below its bound %.3g%s%s",
				                   *t, *h, st->lim.min_step, s ? ": " : "",
				                   s ? st->rhs_msg : "");
			continue;
		}
		double t_old = *t;
		memcpy(st->save, x, st->n * sizeof *x);
		memcpy(x, st->y2, st->n * sizeof *x);
		*t = (dt == t1 - *t) ? t1 : *t + dt;
		/* a step clipped to land on t1 keeps the proposal of the unclipped one */
		*h = fmax(dt * fac, dt < *h ? *h : 0);
		have_k0 = 0;
		r = check_step(st, t_old, t, x, dt);
		/* the sum so far carried through the step by the stiff part, as the global error
		 * is (its membrane modes decay), then T_{k,k-1} - T_{k,k}: the error of the order
		 * k-1 entry, an upper estimate of the accepted one's (the table is intact until
		 * the next step) */
		if (!r && st->err_sum && !(r = solve_blocks(st, dt, st->err_sum)))
			add_error(st, st->table + (st->order - 2) * st->n,
			          st->table + (st->order - 1) * st->n);
		if (!r && stop && *stop)
			r = shcap_error(SHCAP_EINTR, "interrupted at t = %.6g", *t);
	}
	return r;
}

int shcap_stepper_advance(shcap_stepper *st, double *t, double t1, double *x, double *h,
                          volatile sig_atomic_t *stop)
{
	for (int i = 0; i < st->nbody; i++)
		if (st->vol0[i] == 0)
			st->vol0[i] = shcap_capsule_volume(shcap_bodies_capsule(st->bodies, i),
			                                   x + st->nb * i);
	if (st->stats.volume0 == 0)
		st->stats.volume0 = st->vol0[0];
	if (!(*h > 0))
		*h = 1e-3;
	int r = st->method >= SHCAP_METHOD_IMEX2 ? advance_imex(st, t, t1, x, h, stop)
	                                         : advance_gsl(st, t, t1, x, h, stop);
	st->stats.h_last = *h;
	st->stats.rhs_evals = shcap_bodies_evals(st->bodies) - st->evals0;
	return r;
}
