/* The set of bodies: each capsule's own velocity, then the term of every other body at
 * its nodes (pairs.c), added before a drop's motion is formed. Interface: bodies.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bodies.h"
#include "mesh.h"
#include "pairs.h"
#include "sht.h"
#include "status.h"

struct shcap_bodies {
	int n, p, owned;
	shcap_capsule **cap;
	size_t ncp;            /* coefficients per component, (p+1)^2 */
	/* N > 1 only: the pair terms, on the targets of the degree p + 1 grid (the grid on
	 * which each capsule evaluates its own velocity, capsule.c) */
	shcap_pairs *pairs;
	shcap_sht *sht_t;
	size_t nt;             /* its nodes */
	double *xt, *ut;       /* 3 nt per body, point-major: targets and their pair velocity */
	double *grid, *coef;   /* nt, ncoef(p + 1): one component */
	double scale;          /* 1/(8 pi Ca) */
	/* a viscosity contrast (lambda != 1) only: the coupled equation (solve_coupled) */
	int contrast, have_dl;
	double lambda, dl_scale; /* (1 - lambda)/(8 pi) */
	double *wsl, *dl, *dln;  /* 3 nt per body, point-major: the others' single layers,
	                          * double layers used and of the new iterate */
	double *w;               /* 3 nt, component-major: one body's external velocity */
	long coupled, sweeps;
	int most;
	double gap_min, gap;
	int pair[2];
	long evals;
	char terms[128];
};

shcap_bodies *shcap_bodies_wrap(shcap_capsule *cap)
{
	shcap_bodies *b = calloc(1, sizeof *b);

	if (!b || !(b->cap = malloc(sizeof *b->cap))) {
		free(b);
		shcap_error(SHCAP_ENOMEM, "no memory for the bodies");
		return NULL;
	}
	b->n = 1, b->p = shcap_capsule_degree(cap), b->cap[0] = cap;
	b->ncp = shcap_sht_ncoef(b->p);
	b->gap = INFINITY, b->pair[0] = b->pair[1] = -1;
	snprintf(b->terms, sizeof b->terms, "%s", shcap_capsule_terms(cap));
	return b;
}

/* The pair terms' tables and scratch for N > 1. */
static int alloc_pairs(shcap_bodies *b, int q, const struct shcap_scene *scene)
{
	size_t nct = shcap_sht_ncoef(b->p + 1);

	if (!(b->pairs = shcap_pairs_alloc(b->p, q, scene->wall, SHCAP_BODIES_PAIR_TOL)) ||
	    !(b->sht_t = shcap_sht_alloc(b->p + 1)))
		return SHCAP_ENOMEM;
	b->nt = shcap_sht_npoints(b->sht_t);
	if (!(b->xt = malloc((6 * b->nt * (size_t)b->n + b->nt + nct) * sizeof *b->xt)))
		return shcap_error(SHCAP_ENOMEM, "no memory for the pair terms");
	b->ut = b->xt + 3 * b->nt * b->n, b->grid = b->ut + 3 * b->nt * b->n;
	b->coef = b->grid + b->nt;
	b->scale = 1 / (8 * M_PI * scene->ca);
	if (scene->lambda != 1) {
		const size_t m = 3 * b->nt * (size_t)b->n;
		if (!(b->wsl = malloc((3 * m + 3 * b->nt) * sizeof *b->wsl)))
			return shcap_error(SHCAP_ENOMEM, "no memory for the coupled equation");
		b->dl = b->wsl + m, b->dln = b->dl + m, b->w = b->dln + m;
		b->contrast = 1, b->lambda = scene->lambda;
		b->dl_scale = (1 - scene->lambda) / (8 * M_PI);
	}
	snprintf(b->terms, sizeof b->terms, "%s pair-interaction%s", shcap_capsule_terms(b->cap[0]),
	         b->contrast ? " pair-double-layer" : "");
	return 0;
}

shcap_bodies *shcap_bodies_alloc(int nbody, int p, int q, const double *ref,
                                 const struct shcap_scene *scene)
{
	shcap_bodies *b;
	int st = 0;

	if (nbody < 1) {
		shcap_error(SHCAP_EINVAL, "a set of %d bodies", nbody);
		return NULL;
	}
	if (!(b = calloc(1, sizeof *b)) || !(b->cap = calloc((size_t)nbody, sizeof *b->cap))) {
		free(b);
		shcap_error(SHCAP_ENOMEM, "no memory for the bodies");
		return NULL;
	}
	b->n = nbody, b->p = p, b->owned = 1, b->ncp = shcap_sht_ncoef(p);
	b->gap_min = SHCAP_BODIES_GAP_MIN, b->gap = INFINITY, b->pair[0] = b->pair[1] = -1;
	for (int i = 0; i < nbody && !st; i++)
		if (!(b->cap[i] = shcap_capsule_alloc(p, q, ref + 3 * b->ncp * i, scene)))
			st = SHCAP_EINVAL;
	if (!st && nbody == 1)
		snprintf(b->terms, sizeof b->terms, "%s", shcap_capsule_terms(b->cap[0]));
	else if (!st)
		st = alloc_pairs(b, q, scene);
	if (st) {
		shcap_bodies_free(b);
		return NULL;
	}
	return b;
}

void shcap_bodies_free(shcap_bodies *b)
{
	if (!b)
		return;
	for (int i = 0; b->owned && i < b->n; i++)
		shcap_capsule_free(b->cap[i]);
	free(b->cap);
	shcap_pairs_free(b->pairs);
	shcap_sht_free(b->sht_t);
	free(b->xt);
	free(b->wsl);
	free(b);
}

int shcap_bodies_count(const shcap_bodies *b) { return b->n; }
size_t shcap_bodies_size(const shcap_bodies *b) { return 3 * b->ncp * (size_t)b->n; }
const char *shcap_bodies_terms(const shcap_bodies *b) { return b->terms; }

shcap_capsule *shcap_bodies_capsule(const shcap_bodies *b, int i)
{
	return i >= 0 && i < b->n ? b->cap[i] : NULL;
}

long shcap_bodies_evals(const shcap_bodies *b)
{
	return b->n == 1 ? shcap_capsule_evals(b->cap[0]) : b->evals;
}

double shcap_bodies_gap(const shcap_bodies *b, int pair[2])
{
	pair[0] = b->pair[0], pair[1] = b->pair[1];
	return b->gap;
}

void shcap_bodies_pair_rules(const shcap_bodies *b, char *buf, size_t len)
{
	long counts[SHCAP_PAIRS_RULES_MAX];
	size_t k = 0;

	buf[0] = 0;
	if (!b->pairs)
		return;
	shcap_pairs_counts(b->pairs, counts);
	for (int l = 0, n = shcap_pairs_rules(b->pairs); l < n && k < len; l++) {
		int d = shcap_pairs_rule_degree(b->pairs, l);
		if (!counts[l])
			continue;
		k += d ? snprintf(buf + k, len - k, "%splain %d: %ld", k ? ", " : "", d, counts[l])
		       : snprintf(buf + k, len - k, "%snear-singular: %ld", k ? ", " : "", counts[l]);
	}
}

int shcap_bodies_set_quad_tol(shcap_bodies *b, double tol)
{
	int st = 0;

	for (int i = 0; i < b->n && !st; i++)
		st = shcap_capsule_set_quad_tol(b->cap[i], tol);
	if (!st && b->pairs)
		st = shcap_pairs_set_tol(b->pairs, tol > 0 ? tol : SHCAP_BODIES_PAIR_TOL);
	return st;
}

int shcap_bodies_set_gap_min(shcap_bodies *b, double gap_min)
{
	if (!(gap_min > 0 && gap_min < 1))
		return shcap_error(SHCAP_EINVAL, "contact gap %g outside (0, 1)", gap_min);
	b->gap_min = gap_min;
	return 0;
}

/* Body i's targets: its surface on the degree p + 1 grid, point-major. */
static void place_targets(shcap_bodies *b, int i, const double *x)
{
	double *xt = b->xt + 3 * b->nt * i;

	for (int k = 0; k < 3; k++) {
		shcap_sht_resize(b->p, x + (3 * (size_t)i + k) * b->ncp, b->p + 1, b->coef);
		shcap_sht_synthesise(b->sht_t, b->coef, b->grid);
		for (size_t t = 0; t < b->nt; t++)
			xt[3 * t + k] = b->grid[t];
	}
}

/* The smallest gap between two surfaces of x, to their nearest points
 * (shcap_mesh_closest); a contact when it is below the contact gap. */
static int check_contact(shcap_bodies *b, const double *x)
{
	int st = shcap_mesh_closest(b->p, b->n, x, &b->gap, b->pair);

	if (!st && !(b->gap >= b->gap_min))
		st = shcap_error(SHCAP_EUNSTABLE, "contact: bodies %d and %d %s (gap %.4g a, below "
		                 "the contact gap %.4g a)", b->pair[0] + 1, b->pair[1] + 1,
		                 b->gap > 0 ? "touch" : "overlap", b->gap, b->gap_min);
	return st;
}

/* u += the terms of every body at every other's targets (the capsules evaluated at x). */
static int add_pair_terms(shcap_bodies *b, const double *x, double *u)
{
	const size_t blk = 3 * b->ncp;
	struct shcap_capsule_load load;
	int st = 0;

	for (int i = 0; i < b->n; i++)
		place_targets(b, i, x);
	memset(b->ut, 0, 3 * b->nt * (size_t)b->n * sizeof *b->ut);
	for (int j = 0; j < b->n && !st; j++) {
		if ((st = shcap_capsule_last_load(b->cap[j], &load)) ||
		    (st = shcap_pairs_bind(b->pairs, x + blk * j, &load)))
			break;
		for (int i = 0; i < b->n && !st; i++)
			if (i != j)
				st = shcap_pairs_add(b->pairs, b->nt, b->xt + 3 * b->nt * i, b->scale,
				                     b->ut + 3 * b->nt * i, NULL);
	}
	for (int i = 0; i < b->n && !st; i++)
		for (int k = 0; k < 3; k++) {
			const double *ut = b->ut + 3 * b->nt * i;
			double *ui = u + blk * i + b->ncp * k;
			for (size_t t = 0; t < b->nt; t++)
				b->grid[t] = ut[3 * t + k];
			shcap_sht_analyse(b->sht_t, b->grid, b->coef);
			for (size_t c = 0; c < b->ncp; c++) /* truncated to degree p */
				ui[c] += b->coef[c];
		}
	return st;
}

/* out (3 nt per body, point-major) = the single layers (dl 0) or the double layers of
 * the densities u (the set's velocities, degree p) of every body at every other's
 * targets; scale included. */
static int pair_layers(shcap_bodies *b, const double *x, const double *u, int dl,
                       double *out)
{
	const size_t blk = 3 * b->ncp;
	struct shcap_capsule_load load;
	int st = 0;

	memset(out, 0, 3 * b->nt * (size_t)b->n * sizeof *out);
	for (int j = 0; j < b->n && !st; j++) {
		if ((st = shcap_capsule_last_load(b->cap[j], &load)) ||
		    (st = dl ? shcap_pairs_bind_double_layer(b->pairs, x + blk * j, &load,
		                                             u + blk * j, b->p)
		             : shcap_pairs_bind(b->pairs, x + blk * j, &load)))
			break;
		for (int i = 0; i < b->n && !st; i++)
			if (i != j)
				st = shcap_pairs_add(b->pairs, b->nt, b->xt + 3 * b->nt * i,
				                     dl ? b->dl_scale : b->scale, out + 3 * b->nt * i, NULL);
	}
	return st;
}

/* The squared norm of the coefficients (degree p + 1, as the integral equation's
 * stopping test measures its right-hand side) of c times the difference of two fields
 * of body i's targets (point-major). */
static double diff_norm2(shcap_bodies *b, const double *a, const double *d, double c)
{
	const size_t nct = shcap_sht_ncoef(b->p + 1);
	double sum = 0;

	for (int k = 0; k < 3; k++) {
		for (size_t t = 0; t < b->nt; t++)
			b->grid[t] = c * (a[3 * t + k] - d[3 * t + k]);
		shcap_sht_analyse(b->sht_t, b->grid, b->coef);
		for (size_t i = 0; i < nct; i++)
			sum += b->coef[i] * b->coef[i];
	}
	return sum;
}

/* The velocities u of all bodies with a viscosity contrast: on every S_i
 *     (1+lambda)/2 u_i - (1-lambda)/(8 pi) sum_j int_{S_j} D u_j dS
 *         = u_inf + sum_j 1/(8 pi Ca) int_{S_j} G f_j dS,
 * each capsule's own equation (its self terms, bie.h) with the others' single layers
 * and double layers as its external velocity w_i, by block Jacobi sweeps: every body
 * solves with the others' double layers of the last sweep, then those of the new
 * velocities are evaluated. A sweep's coupled residual is what the new double layers
 * change in the right-hand sides, 2/(1+lambda) |dl_new - dl|, the GMRES residual of each
 * body's own solve aside; the sweeps stop when it is within the bodies' GMRES tolerance
 * of the right-hand sides' norm (bodies.h). The first sweep of an evaluation starts from
 * the double layers of the last one (zero at first): the warm start. */
static int solve_coupled(shcap_bodies *b, double t, const double *x, double *u)
{
	const size_t blk = 3 * b->ncp, m = 3 * b->nt;
	const double c = 2 / (1 + b->lambda);
	double tol = shcap_capsule_solve_tol(b->cap[0]), r2 = 0, b2 = 0;
	int st = 0, it;

	for (int i = 0; i < b->n && !st; i++)
		st = shcap_capsule_velocity_begin(b->cap[i], t, x + blk * i);
	for (int i = 0; i < b->n; i++)
		place_targets(b, i, x);
	if (st || (st = pair_layers(b, x, NULL, 0, b->wsl)))
		return st;
	if (!b->have_dl)
		memset(b->dl, 0, m * (size_t)b->n * sizeof *b->dl);
	for (it = 1; it <= SHCAP_BODIES_SWEEPS_MAX; it++) {
		double *tmp;
		r2 = b2 = 0;
		for (int i = 0; i < b->n && !st; i++) {
			const double *ws = b->wsl + m * i, *dl = b->dl + m * i;
			double bn;
			for (int k = 0; k < 3; k++)
				for (size_t n = 0; n < b->nt; n++)
					b->w[k * b->nt + n] = ws[3 * n + k] + dl[3 * n + k];
			st = shcap_capsule_velocity_finish(b->cap[i], b->w, u + blk * i, &bn);
			b2 += bn * bn;
		}
		if (st || (st = pair_layers(b, x, u, 1, b->dln)))
			break;
		for (int i = 0; i < b->n; i++)
			r2 += diff_norm2(b, b->dln + m * i, b->dl + m * i, c);
		tmp = b->dl, b->dl = b->dln, b->dln = tmp; /* the new iterate's, for the next */
		b->have_dl = 1;
		if (!isfinite(r2))
			return shcap_error(SHCAP_ENUMERIC, "non-finite double layer of the bodies");
		if (r2 <= tol * tol * b2)
			break;
	}
	if (st)
		return st;
	b->coupled++, b->sweeps += it > SHCAP_BODIES_SWEEPS_MAX ? it - 1 : it;
	if (it > b->most)
		b->most = it > SHCAP_BODIES_SWEEPS_MAX ? it - 1 : it;
	if (it > SHCAP_BODIES_SWEEPS_MAX)
		return shcap_error(SHCAP_ENUMERIC, "the coupled equation of the bodies did not "
		                   "converge in %d sweeps (residual %.3g of %.3g wanted)",
		                   SHCAP_BODIES_SWEEPS_MAX, sqrt(r2), tol * sqrt(b2));
	return 0;
}

void shcap_bodies_sweeps(const shcap_bodies *b, long *solves, long *total, int *largest)
{
	*solves = b->coupled, *total = b->sweeps, *largest = b->most;
}

/* Each capsule's own velocity, the others' terms added (with a viscosity contrast, the
 * coupled equation solved); with motion, a drop's parameterisation motion formed from
 * the sum. */
static int evaluate(shcap_bodies *b, double t, const double *x, double *u, int motion)
{
	const size_t blk = 3 * b->ncp;
	int st = 0;

	if (b->n == 1)
		return motion ? shcap_capsule_motion(b->cap[0], t, x, u)
		              : shcap_capsule_velocity(b->cap[0], t, x, u);
	b->evals++;
	if ((st = check_contact(b, x)))
		return st;
	if (b->contrast)
		st = solve_coupled(b, t, x, u);
	for (int i = 0; i < b->n && !st && !b->contrast; i++)
		st = shcap_capsule_velocity(b->cap[i], t, x + blk * i, u + blk * i);
	if (!st && !b->contrast)
		st = add_pair_terms(b, x, u);
	for (int i = 0; i < b->n && !st && motion; i++)
		st = shcap_capsule_project_motion(b->cap[i], u + blk * i);
	return st;
}

int shcap_bodies_velocity(shcap_bodies *b, double t, const double *x, double *u)
{
	return evaluate(b, t, x, u, 0);
}

int shcap_bodies_motion(shcap_bodies *b, double t, const double *x, double *v)
{
	return evaluate(b, t, x, v, 1);
}
