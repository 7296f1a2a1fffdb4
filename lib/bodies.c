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

	if (scene->lambda != 1)
		return shcap_error(SHCAP_EINVAL, "several bodies with a viscosity ratio lambda != 1 "
		                   "are not supported yet (the other bodies' double layers would "
		                   "enter each body's integral equation)");
	if (!(b->pairs = shcap_pairs_alloc(b->p, q, scene->wall, SHCAP_BODIES_PAIR_TOL)) ||
	    !(b->sht_t = shcap_sht_alloc(b->p + 1)))
		return SHCAP_ENOMEM;
	b->nt = shcap_sht_npoints(b->sht_t);
	if (!(b->xt = malloc((6 * b->nt * (size_t)b->n + b->nt + nct) * sizeof *b->xt)))
		return shcap_error(SHCAP_ENOMEM, "no memory for the pair terms");
	b->ut = b->xt + 3 * b->nt * b->n, b->grid = b->ut + 3 * b->nt * b->n;
	b->coef = b->grid + b->nt;
	b->scale = 1 / (8 * M_PI * scene->ca);
	snprintf(b->terms, sizeof b->terms, "%s pair-interaction", shcap_capsule_terms(b->cap[0]));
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

/* Each capsule's own velocity, the others' terms added; with motion, a drop's
 * parameterisation motion formed from the sum. */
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
	for (int i = 0; i < b->n && !st; i++)
		st = shcap_capsule_velocity(b->cap[i], t, x + blk * i, u + blk * i);
	if (!st)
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
