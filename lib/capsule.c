/* The right-hand side of the dynamics, u = u_inf + (1/8πCa) ∫ G·f dS (DESIGN §2): the
 * membrane load of membrane.c on the fine grid, the single layer of stokes.c at the
 * lowest adequate quadrature rung (below), the background shear, and the volume and
 * top-degree energy that the stepper watches. Interface, scene and units: capsule.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bie.h"
#include "bending.h"
#include "capsule.h"
#include "membrane.h"
#include "sht.h"
#include "status.h"
#include "stokes.h"

/* Quadrature degrees of the single layer: QLEVELS rungs from 5/8 of the fine degree up
 * to the fine degree itself (at least p + 1, the target grid). Each evaluation takes the
 * lowest rung whose load, truncated there, keeps all but a relative quad_tol of its
 * norm (beyond-degree coefficient norm over the whole): the quadrature error of
 * Graham-Sloan follows that tail (measured, 0.1 to 0.2 of it, p = 8 to 16, with and
 * without a wall), and its cost grows like the degree to the fourth power, so a capsule
 * away from the wall runs on about 3/4 of the fine degree at half the cost. */
enum { QLEVELS = 4 };

struct shcap_capsule {
	int p, q;
	struct shcap_scene scene;
	shcap_membrane *mem;
	shcap_bending *bend;           /* Helfrich load: allocated only when scene.kb > 0 */
	double quad_tol;               /* relative load tail allowed; 0: always the top rung */
	int nlev, qdeg[QLEVELS];       /* distinct rungs, ascending */
	shcap_stokes *stokes[QLEVELS]; /* per rung, allocated on first use */
	shcap_sht *sht_l[QLEVELS];     /* per rung: the grid of the load (NULL at degree q) */
	long level_evals[QLEVELS];
	/* Velocities are evaluated on the grid of degree p+1 and truncated to p: the linear
	 * response to a degree-p shape has degree p+2, which the degree-p grid would alias
	 * into the top coefficients differently for each order m (measured: rates of the
	 * top degree off by up to 8x), breaking the rotational symmetry of the operator. */
	shcap_sht *sht_p, *sht_q;
	double *xt;       /* x_coef zero-padded to degree p+1 */
	double *ref;      /* 3 x ncoef(p) */
	double *f, *dS;   /* fine grid: load (3 x nq), area element (nq); f is scaled to f dS */
	double *fc;       /* 3 x ncoef(q): coefficients of f dS */
	double *fl;       /* 3 x npoints(top rung): f dS on the grid of the rung in use */
	double *cl;       /* ncoef(top rung): one component resized to the rung */
	double *u;        /* coarse grid: velocity, 3 x np */
	double *vol;      /* fine grid scratch for the volume: 9 x nq + 3 x ncoef(q) */
	/* viscosity contrast only (lambda != 1; NULL otherwise): the integral equation, its
	 * tolerance, n dS on the fine grid and on the rung's, its right-hand side b */
	shcap_bie *bie;
	double solve_tol;
	double *ndS, *ndl, *b;
	int level, begun; /* the rung of the last load, its single layer in u (membrane_begin) */
	double shear;     /* and the shear rate it was begun for */
	int gravity;      /* scene.gravity is not zero: the hydrostatic load (add_gravity) */
	long evals;
	char terms[96];   /* shcap_capsule_terms */
};

/* The terms evaluated, for the record (/run@terms). */
static void name_terms(shcap_capsule *c)
{
	snprintf(c->terms, sizeof c->terms, "single-layer%s%s %s%s%s",
	         c->bie ? " double-layer" : "", c->scene.wall ? " blake-image" : "",
	         c->scene.law == SHCAP_LAW_SKALAK ? "skalak" :
	         c->scene.law == SHCAP_LAW_TENSION ? "tension" : "neo-hookean",
	         c->scene.kb > 0 ? " helfrich" : "", /* bending (bending.h) */
	         c->gravity ? " gravity" : "");
}

/* The rungs for fine degree q and targets of degree p + 1. */
static void set_levels(shcap_capsule *c)
{
	int top = c->q > c->p ? c->q : c->p + 1;

	c->nlev = 0;
	for (int k = 5; k <= 8; k++) {
		int d = (top * k + 7) / 8;
		if (d < c->p + 1)
			d = c->p + 1;
		if (!c->nlev || d > c->qdeg[c->nlev - 1])
			c->qdeg[c->nlev++] = d;
	}
}

/* What a viscosity contrast needs beyond the single layer (bie.h). */
static int alloc_contrast(shcap_capsule *c)
{
	const int top = c->qdeg[c->nlev - 1];
	size_t nq = (size_t)(c->q + 1) * (2 * c->q + 2), nl = (size_t)(top + 1) * (2 * top + 2);
	size_t nt = (size_t)(c->p + 2) * (2 * c->p + 4);

	if (!(c->scene.lambda >= 0.01 && c->scene.lambda <= 1000))
		return shcap_error(SHCAP_EINVAL, "viscosity ratio %g outside [0.01, 1000]",
		                   c->scene.lambda);
	if (!(c->bie = shcap_bie_alloc(c->p + 1, c->scene.lambda)))
		return SHCAP_ENOMEM;
	c->solve_tol = SHCAP_CAPSULE_SOLVE_TOL;
	if (!(c->ndS = malloc((3 * nq + 3 * nl + 3 * nt) * sizeof(double))))
		return shcap_error(SHCAP_ENOMEM, "no memory for the capsule");
	c->ndl = c->ndS + 3 * nq;
	c->b = c->ndl + 3 * nl;
	return 0;
}

shcap_capsule *shcap_capsule_alloc(int p, int q, const double *ref_coef,
                                   const struct shcap_scene *scene)
{
	shcap_capsule *c = calloc(1, sizeof *c);
	size_t nq, np, nl, ncp = shcap_sht_ncoef(p), ncq = shcap_sht_ncoef(q), ncl;
	int fail = 0;

	if (!c) {
		shcap_error(SHCAP_ENOMEM, "no memory for the capsule");
		return NULL;
	}
	if (!(scene->ca > 0) || !(scene->omega >= 0) || !isfinite(scene->omega) ||
	    !(scene->kb >= 0) || /* kb: bending */
	    !(fabs(scene->gravity[0]) + fabs(scene->gravity[1]) + fabs(scene->gravity[2]) <
	      INFINITY)) {
		free(c);
		shcap_error(SHCAP_EINVAL, "Ca must be > 0, Omega finite and >= 0, KB >= 0, G finite");
		return NULL;
	}
	c->p = p, c->q = q, c->scene = *scene;
	c->gravity = shcap_scene_has_gravity(scene);
	c->quad_tol = SHCAP_CAPSULE_QUAD_TOL;
	set_levels(c);
	if (scene->lambda != 1 && alloc_contrast(c)) {
		shcap_capsule_free(c);
		return NULL;
	}
	name_terms(c);
	c->mem = shcap_membrane_alloc(p, q, ref_coef, scene->law, scene->skalak_c);
	/* bending: a scene without it allocates and evaluates nothing */
	if (c->mem && scene->kb > 0 && !(c->bend = shcap_bending_alloc(p, q, scene->kb, scene->c0)))
		fail = 1;
	c->sht_p = c->mem ? shcap_sht_alloc(p + 1) : NULL;
	c->sht_q = c->sht_p ? shcap_sht_alloc(q) : NULL;
	for (int l = 0; c->sht_q && l < c->nlev; l++) /* the rung of degree q uses sht_q */
		if (c->qdeg[l] != q && !(c->sht_l[l] = shcap_sht_alloc(c->qdeg[l])))
			fail = 1;
	if (!c->sht_q || fail) {
		shcap_capsule_free(c);
		return NULL;
	}
	nq = shcap_sht_npoints(c->sht_q), np = shcap_sht_npoints(c->sht_p);
	ncl = shcap_sht_ncoef(c->qdeg[c->nlev - 1]);
	nl = (size_t)(c->qdeg[c->nlev - 1] + 1) * (2 * c->qdeg[c->nlev - 1] + 2); /* its grid */
	c->ref = malloc((3 * ncp + 4 * nq + 3 * ncq + 3 * nl + ncl + 3 * np + 9 * nq + 3 * ncq +
	                 6 * shcap_sht_ncoef(p + 1)) * sizeof(double));
	if (!c->ref) {
		shcap_capsule_free(c);
		shcap_error(SHCAP_ENOMEM, "no memory for the capsule");
		return NULL;
	}
	memcpy(c->ref, ref_coef, 3 * ncp * sizeof(double));
	c->f = c->ref + 3 * ncp;
	c->dS = c->f + 3 * nq;
	c->fc = c->dS + nq;
	c->fl = c->fc + 3 * ncq;
	c->cl = c->fl + 3 * nl;
	c->u = c->cl + ncl;
	c->vol = c->u + 3 * np;
	c->xt = c->vol + 9 * nq + 3 * ncq;
	return c;
}

void shcap_capsule_free(shcap_capsule *c)
{
	if (!c)
		return;
	shcap_membrane_free(c->mem);
	shcap_bending_free(c->bend);
	for (int l = 0; l < QLEVELS; l++) {
		shcap_stokes_free(c->stokes[l]);
		shcap_sht_free(c->sht_l[l]);
	}
	shcap_sht_free(c->sht_p);
	shcap_sht_free(c->sht_q);
	shcap_bie_free(c->bie);
	free(c->ndS);
	free(c->ref);
	free(c);
}

int shcap_capsule_set_quad_tol(shcap_capsule *c, double tol)
{
	if (!(tol >= 0 && tol < 1))
		return shcap_error(SHCAP_EINVAL, "quadrature tolerance %g: need 0 <= tol < 1", tol);
	c->quad_tol = tol;
	return 0;
}

int shcap_capsule_quad_levels(const shcap_capsule *c, int *degree, long *evals)
{
	for (int l = 0; l < c->nlev; l++)
		degree[l] = c->qdeg[l], evals[l] = c->level_evals[l];
	return c->nlev;
}

/* Near the wall a rung of degree d reaches image grids up to 4d only: the lowest rung
 * whose 4d covers what the image rule wants (up to what the top rung reaches), from the
 * positions of the last load on the fine grid (lowest height, largest distance from the
 * mean position). */
static int wall_level(const shcap_capsule *c, const double *x_coef)
{
	const double *X = shcap_membrane_position(c->mem);
	const size_t nq = shcap_sht_npoints(c->sht_q), ncp = shcap_sht_ncoef(c->p);
	double hmin = INFINITY, R = 0, m[3], want;
	int l = 0;

	for (int k = 0; k < 3; k++)
		m[k] = x_coef[k * ncp] * 0.5 / sqrt(M_PI); /* mean over the parameter sphere */
	for (size_t i = 0; i < nq; i++) {
		double dx = X[i] - m[0], dy = X[nq + i] - m[1], dz = X[2 * nq + i] - m[2];
		hmin = fmin(hmin, X[nq + i]);
		R = fmax(R, sqrt(dx * dx + dy * dy + dz * dz));
	}
	if (!(hmin > 0))
		return c->nlev - 1; /* the Stokes call reports it */
	want = shcap_stokes_image_degree_wanted(hmin, R);
	while (l < c->nlev - 1 && 4.0 * c->qdeg[l] < want)
		l++;
	return l;
}

/* The lowest rung on which the load (coefficients c->fc, degree q) loses at most quad_tol
 * of its norm, and (with a wall) whose image grids reach what the capsule's height needs. */
static int choose_level(const shcap_capsule *c, const double *x_coef)
{
	const size_t ncq = shcap_sht_ncoef(c->q);
	double e[SHCAP_SHT_PMAX + 1] = { 0 }, all = 0, tail = 0;
	int l;

	if (c->quad_tol == 0)
		return c->nlev - 1;
	for (int n = 0; n <= c->q; n++)
		for (int k = 0; k < 3; k++)
			for (size_t i = shcap_sht_ncoef(n - 1); i < shcap_sht_ncoef(n); i++)
				e[n] += c->fc[k * ncq + i] * c->fc[k * ncq + i];
	for (int n = 0; n <= c->q; n++)
		all += e[n];
	for (l = c->nlev - 1; l > 0; l--) { /* tail beyond rung l - 1, growing downwards */
		for (int n = c->qdeg[l - 1] + 1; n <= (l == c->nlev - 1 ? c->q : c->qdeg[l]); n++)
			tail += e[n];
		if (!(tail <= c->quad_tol * c->quad_tol * all))
			break;
	}
	if (c->scene.wall) {
		int lw = wall_level(c, x_coef);
		if (lw > l)
			l = lw;
	}
	return l;
}

/* f dS (c->f, grid q) onto the grid of the rung chosen for it, in c->fl; x_coef the
 * position of that load. With bending the load goes on filtered to degree p, the
 * surface's own (capsule.h): its coefficients above p are zeroed after the rung is
 * chosen from the whole of them (the tail of the unfiltered load measures how hard the
 * shape is to integrate on: the filtered one has none, and on the red cell the lowest
 * rung it would pick puts 50 times more flux through the surface, measured). */
static const double *load_on_level(shcap_capsule *c, const double *x_coef, int *level)
{
	const size_t nq = shcap_sht_npoints(c->sht_q), ncq = shcap_sht_ncoef(c->q);
	int l, d;

	for (int k = 0; k < 3; k++)
		shcap_sht_analyse(c->sht_q, c->f + k * nq, c->fc + k * ncq);
	*level = l = choose_level(c, x_coef);
	d = c->qdeg[l];
	if (c->bend) { /* bending: the load filtered to degree p (capsule.h), rung chosen above */
		const size_t keep = shcap_sht_ncoef(c->p);
		for (int k = 0; k < 3; k++)
			memset(c->fc + k * ncq + keep, 0, (ncq - keep) * sizeof *c->fc);
		if (d == c->q) {
			for (int k = 0; k < 3; k++)
				shcap_sht_synthesise(c->sht_q, c->fc + k * ncq, c->fl + k * nq);
			return c->fl;
		}
	}
	if (d == c->q)
		return c->f;
	for (int k = 0; k < 3; k++) {
		shcap_sht_resize(c->q, c->fc + k * ncq, d, c->cl);
		shcap_sht_synthesise(c->sht_l[l], c->cl, c->fl + k * shcap_sht_npoints(c->sht_l[l]));
	}
	return c->fl;
}

/* n dS of the last load (fine grid) on the grid of rung l, as the double layer wants. */
static const double *normal_on_level(shcap_capsule *c, int l)
{
	const size_t nq = shcap_sht_npoints(c->sht_q);
	const double *n = shcap_membrane_normal(c->mem);
	double *cq = c->vol; /* the volume's scratch, free here */

	for (int k = 0; k < 3; k++)
		for (size_t i = 0; i < nq; i++)
			c->ndS[k * nq + i] = n[k * nq + i] * c->dS[i];
	if (c->qdeg[l] == c->q)
		return c->ndS;
	for (int k = 0; k < 3; k++) {
		shcap_sht_analyse(c->sht_q, c->ndS + k * nq, cq);
		shcap_sht_resize(c->q, cq, c->qdeg[l], c->cl);
		shcap_sht_synthesise(c->sht_l[l], c->cl, c->ndl + k * shcap_sht_npoints(c->sht_l[l]));
	}
	return c->ndl;
}

/* The hydrostatic part of the traction jump, for a density difference (scene.gravity).
 * In each fluid -grad p + mu lap u + rho g = 0, so the modified stress
 * Sigma = sigma + rho (g.x) I (pressure p - rho g.x) is divergence-free on either side and
 * the boundary integral equation holds for it as it does without gravity. Its jump,
 *     (Sigma_out - Sigma_in).n = (sigma_out - sigma_in).n - (rho_in - rho_out)(g.x) n
 *                              = -f_membrane - (rho_in - rho_out)(g.x) n,
 * because the membrane's equilibrium is f_membrane + (sigma_out - sigma_in).n = 0 (f the
 * load the membrane exerts on the fluid, n outward: green.h). The single layer takes
 * minus the jump, so the load it integrates is
 *     f = f_membrane + (G.(x - x0)) n,   G = (rho_in - rho_out) g a^2 / Gs,
 * in units Gs/a with x in a: a denser capsule (G along g) pushes the fluid along g. Its
 * total force is int (G.(x - x0)) n dS = int_V G dV = G V, the weight less the buoyancy
 * (Archimedes), and its torque about the centre of mass is zero: a rigid sphere settles
 * at G V / (6 pi mu a) = (2/9) G (units Gs/mu; (2/9) G / Ca a gamma_max in shear). Any
 * constant x0 gives the same velocity (a uniform normal load on a closed surface drives
 * no flow, with or without the wall); x0 is the mean of the parameter sphere's positions
 * (the degree-0 coefficient), near the centre, so that a capsule far from the origin
 * does not add a large uniform pressure that the quadrature would have to cancel. On
 * the fine grid of the load, positions and normals from the membrane's last load. The
 * term is per capsule: each body of a scene carries its own G. */
static void add_gravity(shcap_capsule *c, const double *x_coef)
{
	const size_t nq = shcap_sht_npoints(c->sht_q), ncp = shcap_sht_ncoef(c->p);
	const double *X = shcap_membrane_position(c->mem), *n = shcap_membrane_normal(c->mem);
	const double *G = c->scene.gravity;
	double x0[3];

	for (int k = 0; k < 3; k++)
		x0[k] = x_coef[k * ncp] * 0.5 / sqrt(M_PI); /* Y_00 = 1/(2 sqrt(pi)) */
	for (size_t i = 0; i < nq; i++) {
		double h = G[0] * (X[i] - x0[0]) + G[1] * (X[nq + i] - x0[1]) +
		           G[2] * (X[2 * nq + i] - x0[2]);
		for (int k = 0; k < 3; k++)
			c->f[k * nq + i] += h * n[k * nq + i];
	}
}

/* The viscosity contrast: solve u − κ A u = 2/(1+λ) (u_sl + g y e_x + w) (bie.h) with the
 * single layer u_sl = c->u at the nodes of degree p+1 and w, when given, the other
 * bodies' terms at those nodes (shcap_capsule_velocity_finish), into ut
 * (3 x ncoef(p+1)). */
static int solve_contrast(shcap_capsule *c, int l, double g, const double *w, double *ut)
{
	const size_t np = shcap_sht_npoints(c->sht_p), nct = shcap_sht_ncoef(c->p + 1);
	const double lam = c->scene.lambda, *y = c->b;

	/* the nodes' heights y in b's x part, each read before its own node is written */
	shcap_sht_synthesise(c->sht_p, c->xt + nct, c->b);
	for (int k = 0; k < 3; k++)
		for (size_t i = 0; i < np; i++)
			c->b[k * np + i] = 2 / (1 + lam) * (c->u[k * np + i] + (k == 0 ? g * y[i] : 0));
	if (w) /* apart, so that a body alone computes what it always did, bit for bit */
		for (size_t i = 0; i < 3 * np; i++)
			c->b[i] += 2 / (1 + lam) * w[i];
	return shcap_bie_solve(c->bie, c->stokes[l], c->xt, normal_on_level(c, l), c->b,
	                       c->solve_tol, ut);
}

/* The first part of the membrane's velocity in the background shear g y e_x: the load
 * at x_coef and its single layer c->u on the nodes of degree p+1, the rung in c->level
 * and g in c->shear for the second part. */
static int membrane_begin(shcap_capsule *c, double g, const double *x_coef)
{
	size_t nq = shcap_sht_npoints(c->sht_q), np = shcap_sht_npoints(c->sht_p), i;
	size_t ncp = shcap_sht_ncoef(c->p), nct = shcap_sht_ncoef(c->p + 1);
	double scale = 1 / c->scene.ca;
	const double *fdS;
	int st, l;

	c->evals++;
	c->begun = 0;
	st = shcap_membrane_load(c->mem, x_coef, c->f, c->dS);
	if (!st && c->bend) /* the Helfrich load adds to the membrane's (bending.h) */
		st = shcap_bending_add_load(c->bend, x_coef, c->f);
	if (st)
		return st;
	if (c->gravity) /* a density difference: the hydrostatic jump (add_gravity) */
		add_gravity(c, x_coef);
	for (int k = 0; k < 3; k++)
		for (i = 0; i < nq; i++)
			c->f[k * nq + i] *= c->dS[i];
	for (int k = 0; k < 3; k++)
		shcap_sht_resize(c->p, x_coef + k * ncp, c->p + 1, c->xt + k * nct);
	fdS = load_on_level(c, x_coef, &l);
	if (!c->stokes[l] &&
	    !(c->stokes[l] = shcap_stokes_alloc(c->p + 1, c->qdeg[l], c->scene.wall)))
		return shcap_error(SHCAP_ENOMEM, "no memory for the quadrature of degree %d",
		                   c->qdeg[l]);
	c->level_evals[l]++;
	st = shcap_stokes_velocity(c->stokes[l], c->xt, fdS, c->u);
	if (st)
		return st;
	for (i = 0; i < 3 * np; i++)
		c->u[i] *= scale;
	c->level = l, c->shear = g, c->begun = 1;
	return 0;
}

/* The second part: with λ = 1 the single layer alone, the background flow left to the
 * caller (exact in coefficients); with a contrast the integral equation's solution,
 * background flow and w (may be NULL) included. */
static int membrane_finish(shcap_capsule *c, const double *w, double *u_coef)
{
	size_t np = shcap_sht_npoints(c->sht_p), i;
	size_t ncp = shcap_sht_ncoef(c->p), nct = shcap_sht_ncoef(c->p + 1);
	double *ut = c->xt + 3 * nct;
	int st;

	if (c->bie) {
		if ((st = solve_contrast(c, c->level, c->shear, w, ut)))
			return st;
		for (int k = 0; k < 3; k++)
			shcap_sht_resize(c->p + 1, ut + k * nct, c->p, u_coef + k * ncp);
	} else {
		for (int k = 0; k < 3; k++) {
			shcap_sht_analyse(c->sht_p, c->u + k * np, ut);
			shcap_sht_resize(c->p + 1, ut, c->p, u_coef + k * ncp);
		}
	}
	for (i = 0; i < 3 * ncp; i++)
		if (!isfinite(u_coef[i]))
			return shcap_error(SHCAP_ENUMERIC, "non-finite membrane velocity");
	return 0;
}

/* The velocity of the membrane's points in the background shear g y e_x: with λ = 1 the
 * single layer alone, the background flow left to the caller (exact in coefficients);
 * with a contrast the integral equation's solution, background flow included. */
static int membrane_velocity(shcap_capsule *c, double g, const double *x_coef, double *u_coef)
{
	int st = membrane_begin(c, g, x_coef);

	return st ? st : membrane_finish(c, NULL, u_coef);
}

int shcap_capsule_velocity_begin(shcap_capsule *c, double t, const double *x_coef)
{
	if (!c->bie)
		return shcap_error(SHCAP_EINVAL, "the velocity in two parts is for a viscosity "
		                   "ratio lambda != 1");
	return membrane_begin(c, shcap_scene_shear(&c->scene, t), x_coef);
}

int shcap_capsule_velocity_finish(shcap_capsule *c, const double *w, double *u_coef,
                                  double *bnorm)
{
	int st;

	if (!c->bie || !c->begun)
		return shcap_error(SHCAP_EINVAL, "no velocity begun (lambda != 1) to finish");
	st = membrane_finish(c, w, u_coef);
	if (!st && bnorm)
		*bnorm = shcap_bie_rhs_norm(c->bie);
	return st;
}

int shcap_capsule_elastic_velocity(shcap_capsule *c, const double *x_coef, double *u_coef)
{
	return membrane_velocity(c, 0, x_coef, u_coef);
}

/* A drop (law tension) has no shear elasticity, so how its points move along the
 * surface is free. Moving them with the fluid lets the tank-treading flow stretch and
 * crowd the grid until it tangles (measured: volume drift from t ~ 2 at Ca 0.1, p 8);
 * moving them with the normal velocity alone leaves them behind as the drop translates
 * (gone unstable by t ~ 0.65). They move instead with the rigid motion closest to the
 * fluid's plus the normal part of the rest,
 *     v = g + ((u - g).n) n,    g = V + W x (x - xc)   (shcap_bie_rigid_fit),
 * which moves the surface exactly as u does (same normal velocity) and the grid only
 * rigidly along it. Formed on the fine grid, with the load's normals and positions for
 * the same shape, and filtered back to degree p. */
static int drop_motion(shcap_capsule *c, double *u_coef)
{
	const size_t nq = shcap_sht_npoints(c->sht_q), ncp = shcap_sht_ncoef(c->p);
	const double *n = shcap_membrane_normal(c->mem), *X = shcap_membrane_position(c->mem);
	double *ug = c->vol, *wgt = ug + 3 * nq, *cq = c->vol + 9 * nq; /* the volume's scratch */
	const int nlon = shcap_sht_nlon(c->sht_q);
	double V[3], xc[3], W[3];

	for (int k = 0; k < 3; k++) {
		shcap_sht_resize(c->p, u_coef + k * ncp, c->q, cq);
		shcap_sht_synthesise(c->sht_q, cq, ug + k * nq);
	}
	for (size_t i = 0; i < nq; i++)
		wgt[i] = shcap_sht_area_weight(c->sht_q, (int)(i / nlon)) * c->dS[i];
	shcap_bie_rigid_fit(nq, nq, X, ug, wgt, V, xc, W);
	for (size_t i = 0; i < nq; i++) {
		double r[3], g[3], un = 0;
		for (int a = 0; a < 3; a++)
			r[a] = X[a * nq + i] - xc[a];
		for (int a = 0; a < 3; a++)
			g[a] = V[a] + W[(a + 1) % 3] * r[(a + 2) % 3] - W[(a + 2) % 3] * r[(a + 1) % 3];
		for (int a = 0; a < 3; a++)
			un += (ug[a * nq + i] - g[a]) * n[a * nq + i];
		for (int a = 0; a < 3; a++)
			ug[a * nq + i] = g[a] + un * n[a * nq + i];
	}
	for (int k = 0; k < 3; k++) {
		shcap_sht_analyse(c->sht_q, ug + k * nq, cq);
		shcap_sht_resize(c->q, cq, c->p, u_coef + k * ncp);
	}
	return 0;
}

int shcap_capsule_project_motion(shcap_capsule *c, double *v_coef)
{
	if (c->scene.law != SHCAP_LAW_TENSION)
		return 0;
	if (!c->evals)
		return shcap_error(SHCAP_EINVAL, "no evaluation yet to project");
	return drop_motion(c, v_coef);
}

int shcap_capsule_last_load(const shcap_capsule *c, struct shcap_capsule_load *load)
{
	if (!c->evals)
		return shcap_error(SHCAP_EINVAL, "no load yet: the capsule was not evaluated");
	load->q = c->q;
	load->nq = shcap_sht_npoints(c->sht_q);
	load->x = shcap_membrane_position(c->mem);
	load->normal = shcap_membrane_normal(c->mem);
	load->g_coef = c->fc;
	return 0;
}

int shcap_capsule_motion(shcap_capsule *c, double t, const double *x_coef, double *v_coef)
{
	int st = shcap_capsule_velocity(c, t, x_coef, v_coef);

	if (st || c->scene.law != SHCAP_LAW_TENSION)
		return st;
	return drop_motion(c, v_coef);
}

int shcap_capsule_elastic_motion(shcap_capsule *c, const double *x_coef, double *v_coef)
{
	int st = shcap_capsule_elastic_velocity(c, x_coef, v_coef);

	if (st || c->scene.law != SHCAP_LAW_TENSION)
		return st;
	return drop_motion(c, v_coef);
}

int shcap_capsule_velocity(shcap_capsule *c, double t, const double *x_coef, double *u_coef)
{
	size_t ncp = shcap_sht_ncoef(c->p), i;
	double g = shcap_scene_shear(&c->scene, t);
	int st = membrane_velocity(c, g, x_coef, u_coef);

	if (st || c->bie)
		return st;
	/* u_inf = gamma y e_x is linear in position: exact in coefficient space */
	for (i = 0; i < ncp; i++)
		u_coef[i] += g * x_coef[ncp + i];
	return 0;
}

double shcap_capsule_volume(shcap_capsule *c, const double *x_coef)
{
	shcap_sht *s = c->sht_q;
	size_t nq = shcap_sht_npoints(s), ncp = shcap_sht_ncoef(c->p), i;
	int nlon = shcap_sht_nlon(s);
	double *x = c->vol, *xt = x + 3 * nq, *xp = xt + 3 * nq, *coef = xp + 3 * nq;
	double V = 0;

	for (int k = 0; k < 3; k++) {
		shcap_sht_resize(c->p, x_coef + k * ncp, c->q, coef);
		shcap_sht_synthesise_grad(s, coef, x + k * nq, xt + k * nq, xp + k * nq);
	}
	/* V = (1/3) int x . n dS, n dS = (x_t x x_f) dt df = (x_t x x_f)/sin t dOmega */
	for (i = 0; i < nq; i++) {
		int j = (int)(i / nlon);
		double nx = xt[nq + i] * xp[2 * nq + i] - xt[2 * nq + i] * xp[nq + i];
		double ny = xt[2 * nq + i] * xp[i] - xt[i] * xp[2 * nq + i];
		double nz = xt[i] * xp[nq + i] - xt[nq + i] * xp[i];
		double dot = x[i] * nx + x[nq + i] * ny + x[2 * nq + i] * nz;
		V += shcap_sht_area_weight(s, j) * dot / shcap_sht_sin_theta(s)[j];
	}
	return V / 3;
}

double shcap_capsule_top_energy(int p, const double *x_coef)
{
	size_t nc = shcap_sht_ncoef(p);
	double top = 0, all = 0;

	if (p < 3) /* no degrees above the shape's own */
		return 0;
	for (int k = 0; k < 3; k++)
		for (size_t i = 1; i < nc; i++) {
			double e = x_coef[k * nc + i] * x_coef[k * nc + i];
			all += e;
			if (i >= shcap_sht_ncoef(p - 2))
				top += e;
		}
	return all > 0 ? top / all : 0;
}

void shcap_capsule_load_force(const shcap_capsule *c, double force[3])
{
	const size_t nq = shcap_sht_npoints(c->sht_q);
	const int nlon = shcap_sht_nlon(c->sht_q);

	force[0] = force[1] = force[2] = 0;
	if (!c->evals)
		return;
	for (size_t i = 0; i < nq; i++) /* c->f holds f dS/dOmega on the fine grid */
		for (int k = 0; k < 3; k++)
			force[k] += shcap_sht_area_weight(c->sht_q, (int)(i / nlon)) * c->f[k * nq + i];
}

int shcap_capsule_degree(const shcap_capsule *c) { return c->p; }
int shcap_capsule_fine_degree(const shcap_capsule *c) { return c->q; }
const struct shcap_scene *shcap_capsule_scene(const shcap_capsule *c) { return &c->scene; }
const char *shcap_capsule_terms(const shcap_capsule *c) { return c->terms; }

int shcap_capsule_set_solve_tol(shcap_capsule *c, double tol)
{
	if (!(tol > 0 && tol < 1))
		return shcap_error(SHCAP_EINVAL, "integral-equation tolerance %g: need 0 < tol < 1",
		                   tol);
	c->solve_tol = tol;
	return 0;
}

double shcap_capsule_solve_tol(const shcap_capsule *c)
{
	return c->bie ? c->solve_tol : 0;
}

void shcap_capsule_hold_start(shcap_capsule *c, int on)
{
	if (c->bie)
		shcap_bie_hold_start(c->bie, on);
}

int shcap_capsule_precondition(shcap_capsule *c, int one_step)
{
	return c->bie ? shcap_bie_precondition(c->bie, one_step) : 0;
}

void shcap_capsule_solve_iterations(const shcap_capsule *c, long *solves, long *total,
                                    int *largest)
{
	*solves = *total = 0, *largest = 0;
	if (c->bie)
		shcap_bie_iterations(c->bie, solves, total, largest);
}
const double *shcap_capsule_reference(const shcap_capsule *c) { return c->ref; }
long shcap_capsule_evals(const shcap_capsule *c) { return c->evals; }
