/* The term of one body at another's nodes: plain sums on an upsampled source far away,
 * the near-singular rule close by, chosen per target by its distance (pairs.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "kernelsum.h"
#include "nearsing.h"
#include "pairs.h"
#include "sht.h"
#include "status.h"

/* The plain rules' degrees: a ladder from 8 (the lowest at which t-kernelsum measured the
 * quadrature envelope) up to 4q (rules 0 .. nplain - 1), then the
 * near-singular rule (rule nplain). */
static const int ladder[] = { 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384 };

/* A double layer takes the plain rule the single layer would at a tenth of the
 * tolerance: its kernel falls one power of the distance faster and the envelope of
 * shcap_kernelsum_degree (measured on single layers) misses it by about 4 (t-pair-double-
 * layer: a rigid density's layer, zero exactly, 4.0e-6 of 8 pi |v| at tol 1e-6 and gap 1 a
 * on a sphere with the single layer's degree; 8.2e-7 with this factor, 1.3e-7 with
 * 0.01 at about 10 % more nodes). */
#define DL_TOL_FACTOR 0.1
enum { LADDER = sizeof ladder / sizeof *ladder, PLAIN = SHCAP_PAIRS_RULES_MAX - 1 };

/* A plain rule: the source's surface and load (or double-layer density) on the grid of
 * degree deg, point-major. */
struct plain {
	int deg, built;         /* built for the bound source */
	shcap_sht *sht;         /* allocated on first use */
	double *y, *force;      /* 3 n each: positions, g dOmega (or n dS) at the nodes */
	double *dens;           /* 3 n: the double layer's density v at the nodes */
	double *cx, *cg;        /* ncoef(deg): a component resized */
	double *grid, *gt, *gp; /* npoints(deg) each: a field and its derivatives */
};

struct shcap_pairs {
	int p, q, wall;
	double tol;
	int forced;             /* shcap_pairs_set_rule: -1 automatic */
	int nplain;             /* plain rules, the last of degree 4q */
	struct plain rule[PLAIN];
	shcap_nearsing *ns;     /* allocated on first near target */
	int ns_bound;
	/* the bound source; dl: its double layer of the density v_coef (degree vdeg),
	 * on the fine grid mu = n dS/dOmega and v resized to q (3 ncoef(q) each) for the
	 * near-singular rule, made on its first use */
	const double *x_coef;
	struct shcap_capsule_load load;
	int dl, vdeg, mu_made;
	const double *v_coef;
	shcap_sht *sht_q;
	double *mu, *vq, *fq;   /* 3 ncoef(q) each, scratch 15 npoints(q) + 3 ncoef(q) */
	double centre[3], radius, spacing;
	double e[SHCAP_SHT_PMAX + 1];   /* the load's energy in each degree n <= q */
	/* per call: each target's rule, gathered targets and their velocities */
	size_t cap;
	int *which;
	double *xt, *ut;
	long counts[SHCAP_PAIRS_RULES_MAX];
};

shcap_pairs *shcap_pairs_alloc(int p, int q, int wall, double tol)
{
	shcap_pairs *pp;

	if (p < 1 || q < p + 1 || 4 * q > SHCAP_SHT_PMAX || q > 128 || !(tol > 0 && tol < 1)) {
		shcap_error(SHCAP_EINVAL, "pair term: degree %d, fine degree %d or tolerance %g "
		            "out of range", p, q, tol);
		return NULL;
	}
	if (!(pp = calloc(1, sizeof *pp))) {
		shcap_error(SHCAP_ENOMEM, "no memory for the pair term");
		return NULL;
	}
	pp->p = p, pp->q = q, pp->wall = wall, pp->tol = tol, pp->forced = -1;
	for (int l = 0; l < LADDER && ladder[l] < 4 * q; l++)
		pp->rule[pp->nplain++].deg = ladder[l];
	pp->rule[pp->nplain++].deg = 4 * q;
	return pp;
}

static void plain_free(struct plain *r)
{
	shcap_sht_free(r->sht);
	free(r->y);
}

void shcap_pairs_free(shcap_pairs *pp)
{
	if (!pp)
		return;
	for (int l = 0; l < pp->nplain; l++)
		plain_free(&pp->rule[l]);
	shcap_nearsing_free(pp->ns);
	shcap_sht_free(pp->sht_q);
	free(pp->mu);
	free(pp->which);
	free(pp->xt);
	free(pp);
}

int shcap_pairs_set_tol(shcap_pairs *pp, double tol)
{
	if (!(tol > 0 && tol < 1))
		return shcap_error(SHCAP_EINVAL, "pair term tolerance %g outside (0, 1)", tol);
	pp->tol = tol;
	return 0;
}

int shcap_pairs_set_rule(shcap_pairs *pp, int l)
{
	if (l < -1 || l > pp->nplain)
		return shcap_error(SHCAP_EINVAL, "pair term: no rule %d", l);
	pp->forced = l;
	return 0;
}

int shcap_pairs_rules(const shcap_pairs *pp)
{
	return pp->nplain + 1;
}

int shcap_pairs_rule_degree(const shcap_pairs *pp, int l)
{
	return l >= 0 && l < pp->nplain ? pp->rule[l].deg : 0;
}

void shcap_pairs_counts(const shcap_pairs *pp, long counts[SHCAP_PAIRS_RULES_MAX])
{
	memcpy(counts, pp->counts, sizeof pp->counts);
}

/* The bound load's (or double-layer density's) energy sum_k sum_m g_nm^2 in each
 * degree n. */
static void spectrum(shcap_pairs *pp)
{
	const int deg = pp->dl ? pp->vdeg : pp->q;
	const size_t nc = shcap_sht_ncoef(deg);
	const double *g = pp->dl ? pp->v_coef : pp->load.g_coef;

	for (int n = 0; n <= pp->q; n++) {
		pp->e[n] = 0;
		for (int k = 0; k < 3 && n <= deg; k++)
			for (size_t i = shcap_sht_ncoef(n - 1); i < shcap_sht_ncoef(n); i++)
				pp->e[n] += g[k * nc + i] * g[k * nc + i];
	}
}

/* The lowest degree L to which the load may be truncated for a target d from the
 * source: the field of its degree-n part falls as rho^(n+1), rho = R/(R + d), so the
 * tail beyond L weighs sum_{n>L} e_n rho^2n against the whole; q when nothing may go. */
static int truncation_degree(const shcap_pairs *pp, double d)
{
	double rho2 = pow(pp->radius / (pp->radius + d), 2), w = 1, all = 0, tail;
	double part[SHCAP_SHT_PMAX + 1];
	int L = pp->q;

	for (int n = 0; n <= pp->q; n++, w *= rho2)
		all += part[n] = pp->e[n] * w;
	tail = 0;
	while (L > 0 && tail + part[L] <= pp->tol * pp->tol * all)
		tail += part[L--];
	return L;
}

int shcap_pairs_bind(shcap_pairs *pp, const double *x_coef,
                     const struct shcap_capsule_load *load)
{
	const size_t nq = load->nq, ncp = shcap_sht_ncoef(pp->p);
	const double *X = load->x;

	if (load->q != pp->q)
		return shcap_error(SHCAP_EINVAL, "pair term: load of degree %d, expected %d",
		                   load->q, pp->q);
	pp->x_coef = x_coef, pp->load = *load, pp->ns_bound = 0;
	pp->dl = 0, pp->v_coef = NULL, pp->mu_made = 0;
	for (int l = 0; l < pp->nplain; l++)
		pp->rule[l].built = 0;
	spectrum(pp);
	for (int k = 0; k < 3; k++)
		pp->centre[k] = x_coef[k * ncp] * 0.5 / sqrt(M_PI); /* Y_00 = 1/(2 sqrt(pi)) */
	pp->radius = 0;
	for (size_t i = 0; i < nq; i++) {
		double d2 = 0;
		for (int k = 0; k < 3; k++)
			d2 += (X[k * nq + i] - pp->centre[k]) * (X[k * nq + i] - pp->centre[k]);
		pp->radius = fmax(pp->radius, sqrt(d2));
	}
	/* the widest gap between neighbouring nodes: pi R / (q + 1) along a meridian */
	pp->spacing = M_PI * pp->radius / (pp->q + 1);
	return 0;
}

int shcap_pairs_bind_double_layer(shcap_pairs *pp, const double *x_coef,
                                  const struct shcap_capsule_load *load,
                                  const double *v_coef, int vdeg)
{
	int st;

	if (vdeg < 0 || vdeg > pp->q || !v_coef)
		return shcap_error(SHCAP_EINVAL, "pair term: a double-layer density of degree %d "
		                   "(at most %d)", vdeg, pp->q);
	if ((st = shcap_pairs_bind(pp, x_coef, load)))
		return st;
	pp->dl = 1, pp->v_coef = v_coef, pp->vdeg = vdeg;
	spectrum(pp);
	return 0;
}

/* dS/dOmega n = (X_theta x X_phi)/sin(theta) at the nodes of sht from the surface's
 * coefficients c (3 ncoef(deg), the degree of sht): into nd (3 n, point-major when pm,
 * else component-major), the positions into y (the same layout), gt and gp 6 n scratch. */
static void area_normal(shcap_sht *sht, const double *c, size_t nc, int pm, double *y,
                        double *nd, double *gt, double *gp)
{
	const size_t n = shcap_sht_npoints(sht);
	const int nlon = shcap_sht_nlon(sht);
	const double *st = shcap_sht_sin_theta(sht);

	for (int k = 0; k < 3; k++)
		shcap_sht_synthesise_grad(sht, c + k * nc, gt + 2 * k * n, gt + (2 * k + 1) * n,
		                          gp + k * n);
	for (size_t i = 0; i < n; i++) {
		const double s = st[i / nlon];
		double xt[3], xp[3], N[3];
		for (int k = 0; k < 3; k++)
			xt[k] = gt[(2 * k + 1) * n + i], xp[k] = gp[k * n + i];
		N[0] = xt[1] * xp[2] - xt[2] * xp[1];
		N[1] = xt[2] * xp[0] - xt[0] * xp[2];
		N[2] = xt[0] * xp[1] - xt[1] * xp[0];
		for (int k = 0; k < 3; k++) {
			nd[pm ? 3 * i + k : k * n + i] = N[k] / s;
			y[pm ? 3 * i + k : k * n + i] = gt[2 * k * n + i];
		}
	}
}

/* Rule l's source arrays for the bound body: the surface (degree p) and the load
 * (degree q) resized to degree deg and put on its grid, g times the area weight; for a
 * double layer the surface's own n dS there (that of the surface resized: a closed
 * surface, so that a rigid density's layer vanishes outside to the quadrature's error)
 * and the density resized. */
static int plain_build(shcap_pairs *pp, struct plain *r)
{
	const int d = r->deg;
	const size_t ncd = shcap_sht_ncoef(d), ncp = shcap_sht_ncoef(pp->p);
	const size_t ncq = shcap_sht_ncoef(pp->q);
	size_t n;
	int nlon;

	if (!r->sht) {
		if (!(r->sht = shcap_sht_alloc(d)))
			return SHCAP_ENOMEM;
		n = shcap_sht_npoints(r->sht);
		if (!(r->y = malloc((9 * n + 6 * ncd + 10 * n) * sizeof *r->y)))
			return shcap_error(SHCAP_ENOMEM, "no memory for the pair term's degree %d", d);
		r->force = r->y + 3 * n, r->dens = r->force + 3 * n, r->cx = r->dens + 3 * n;
		r->cg = r->cx + 3 * ncd, r->grid = r->cg + 3 * ncd, r->gt = r->grid + n;
		r->gp = r->gt + 6 * n;
	}
	n = shcap_sht_npoints(r->sht), nlon = shcap_sht_nlon(r->sht);
	if (pp->dl) {
		const size_t ncv = shcap_sht_ncoef(pp->vdeg);
		for (int k = 0; k < 3; k++)
			shcap_sht_resize(pp->p, pp->x_coef + k * ncp, d, r->cx + k * ncd);
		area_normal(r->sht, r->cx, ncd, 1, r->y, r->force, r->gt, r->gp);
		for (size_t i = 0; i < n; i++)
			for (int k = 0; k < 3; k++)
				r->force[3 * i + k] *= shcap_sht_area_weight(r->sht, (int)(i / nlon));
		for (int k = 0; k < 3; k++) {
			shcap_sht_resize(pp->vdeg, pp->v_coef + k * ncv, d, r->cg);
			shcap_sht_synthesise(r->sht, r->cg, r->grid);
			for (size_t i = 0; i < n; i++)
				r->dens[3 * i + k] = r->grid[i];
		}
		r->built = 1;
		return 0;
	}
	for (int k = 0; k < 3; k++) {
		shcap_sht_resize(pp->p, pp->x_coef + k * ncp, d, r->cx);
		shcap_sht_synthesise(r->sht, r->cx, r->grid);
		for (size_t i = 0; i < n; i++)
			r->y[3 * i + k] = r->grid[i];
		shcap_sht_resize(pp->q, pp->load.g_coef + k * ncq, d, r->cg);
		shcap_sht_synthesise(r->sht, r->cg, r->grid);
		for (size_t i = 0; i < n; i++)
			r->force[3 * i + k] = r->grid[i] * shcap_sht_area_weight(r->sht, (int)(i / nlon));
	}
	r->built = 1;
	return 0;
}

static int grow(shcap_pairs *pp, size_t m)
{
	if (m <= pp->cap)
		return 0;
	free(pp->which);
	free(pp->xt);
	pp->which = malloc(m * sizeof *pp->which);
	pp->xt = malloc(6 * m * sizeof *pp->xt);
	if (!pp->which || !pp->xt) {
		pp->cap = 0;
		return shcap_error(SHCAP_ENOMEM, "no memory for the pair term's targets");
	}
	pp->ut = pp->xt + 3 * m, pp->cap = m;
	return 0;
}

/* For the near-singular rule of a double layer: mu = n dS/dOmega of the surface and the
 * density v, both as coefficients of degree q (mu of a degree-p surface has degree
 * 2p - 1 at most, within q = 2p, the fine degree's default). */
static int make_mu(shcap_pairs *pp)
{
	const int q = pp->q;
	const size_t ncq = shcap_sht_ncoef(q), ncp = shcap_sht_ncoef(pp->p);
	const size_t ncv = shcap_sht_ncoef(pp->vdeg);
	size_t nq;
	double *y, *nd, *g, *cx;

	if (!pp->sht_q && !(pp->sht_q = shcap_sht_alloc(q)))
		return SHCAP_ENOMEM;
	nq = shcap_sht_npoints(pp->sht_q);
	if (!pp->mu && !(pp->mu = malloc((9 * ncq + 15 * nq) * sizeof *pp->mu)))
		return shcap_error(SHCAP_ENOMEM, "no memory for the pair term's double layer");
	pp->vq = pp->mu + 3 * ncq, pp->fq = pp->vq + 3 * ncq;
	y = pp->fq, nd = y + 3 * nq, g = nd + 3 * nq, cx = g + 9 * nq;
	for (int k = 0; k < 3; k++)
		shcap_sht_resize(pp->p, pp->x_coef + k * ncp, q, cx + k * ncq);
	area_normal(pp->sht_q, cx, ncq, 0, y, nd, g, g + 6 * nq);
	for (int k = 0; k < 3; k++) {
		shcap_sht_analyse(pp->sht_q, nd + k * nq, pp->mu + k * ncq);
		shcap_sht_resize(pp->vdeg, pp->v_coef + k * ncv, q, pp->vq + k * ncq);
	}
	pp->mu_made = 1;
	return 0;
}

static int bind_near(shcap_pairs *pp)
{
	if (!pp->ns && !(pp->ns = shcap_nearsing_alloc(pp->p, pp->q, 0, 0)))
		return SHCAP_ENOMEM;
	if (!pp->ns_bound) {
		int s = pp->dl && !pp->mu_made ? make_mu(pp) : 0;
		if (!s)
			s = pp->dl ? shcap_nearsing_bind(pp->ns, pp->x_coef, NULL, pp->mu, pp->vq)
			           : shcap_nearsing_bind(pp->ns, pp->x_coef, pp->load.g_coef, NULL, NULL);
		if (s)
			return s;
		pp->ns_bound = 1;
	}
	return 0;
}

/* The signed distance of x0 to the source: the nearest fine-grid node's, refined to the
 * nearest surface point within two node spacings, negative inside (by the nearest node's
 * outward normal); far off, a lower bound from the bounding sphere. */
static int distance(shcap_pairs *pp, const double x0[3], double *dist)
{
	const size_t nq = pp->load.nq;
	const double *X = pp->load.x, *n = pp->load.normal;
	double lb, best = INFINITY, side = 0, s[3];
	size_t near = 0;

	lb = sqrt((x0[0] - pp->centre[0]) * (x0[0] - pp->centre[0]) +
	          (x0[1] - pp->centre[1]) * (x0[1] - pp->centre[1]) +
	          (x0[2] - pp->centre[2]) * (x0[2] - pp->centre[2])) - pp->radius;
	if (lb > pp->radius) { /* far: the bound is within a factor 2 of the distance */
		*dist = lb;
		return 0;
	}
	for (size_t i = 0; i < nq; i++) {
		double dx = x0[0] - X[i], dy = x0[1] - X[nq + i], dz = x0[2] - X[2 * nq + i];
		double d2 = dx * dx + dy * dy + dz * dz;
		if (d2 < best)
			best = d2, near = i;
	}
	for (int k = 0; k < 3; k++)
		side += (x0[k] - X[k * nq + near]) * n[k * nq + near];
	best = sqrt(best);
	if (best < 2 * pp->spacing) {
		int st = bind_near(pp);
		if (!st)
			st = shcap_nearsing_nearest(pp->ns, x0, &best, s);
		if (st)
			return st;
	} else {
		best -= 0.5 * pp->spacing; /* the surface may pass between the nodes */
	}
	*dist = side < 0 ? -best : best;
	return 0;
}

/* The rule of each target (nplain: near-singular), and the smallest distance. */
static int classify(shcap_pairs *pp, size_t m, const double *x0, double *gap)
{
	double dmin = INFINITY;

	for (size_t t = 0; t < m; t++) {
		double d;
		int s = distance(pp, x0 + 3 * t, &d), need, l = 0;
		if (s)
			return s;
		dmin = fmin(dmin, d);
		if (!(d > 0)) {
			*gap = dmin;
			return shcap_error(SHCAP_EUNSTABLE, "a target %.3g a inside the source body",
			                   -d);
		}
		/* the quadrature's degree and the load's truncation, both within tol */
		need = shcap_kernelsum_degree(d, pp->radius, pp->dl ? DL_TOL_FACTOR * pp->tol : pp->tol,
		                              pp->rule[0].deg);
		need = fmax(need, truncation_degree(pp, d));
		while (l < pp->nplain && pp->rule[l].deg < need)
			l++;
		pp->which[t] = pp->forced >= 0 ? pp->forced : l;
	}
	*gap = dmin;
	return 0;
}

/* The targets of rule l into xt, their velocities into ut, added to u times scale. */
static int sum_rule(shcap_pairs *pp, int l, size_t m, const double *x0, double scale,
                    double *u)
{
	size_t k = 0;
	int s;

	for (size_t t = 0; t < m; t++)
		if (pp->which[t] == l)
			memcpy(pp->xt + 3 * k++, x0 + 3 * t, 3 * sizeof *x0);
	if (!k)
		return 0;
	pp->counts[l] += (long)k;
	if (l == pp->nplain) {
		if ((s = bind_near(pp)) ||
		    (s = shcap_nearsing_velocity(pp->ns, k, pp->xt, pp->wall, pp->ut)))
			return s;
	} else {
		struct plain *r = &pp->rule[l];
		struct shcap_kernelsum_sources src = { 0 };
		if (!r->built && (s = plain_build(pp, r)))
			return s;
		src.n = shcap_sht_npoints(r->sht), src.y = r->y;
		if (pp->dl)
			src.dl_normal = r->force, src.dl_density = r->dens;
		else
			src.force = r->force;
		s = shcap_kernelsum_velocity(&src, k, pp->xt, pp->wall ? SHCAP_KERNELSUM_WALL : 0,
		                             pp->tol, pp->ut);
		if (s)
			return s;
	}
	k = 0;
	for (size_t t = 0; t < m; t++)
		if (pp->which[t] == l) {
			for (int c = 0; c < 3; c++)
				u[3 * t + c] += scale * pp->ut[3 * k + c];
			k++;
		}
	return 0;
}

int shcap_pairs_add(shcap_pairs *pp, size_t m, const double *x0, double scale, double *u,
                    double *gap)
{
	double g = INFINITY;
	int s;

	if (!pp->x_coef)
		return shcap_error(SHCAP_EINVAL, "pair term: no source bound");
	if ((s = grow(pp, m)) || (s = classify(pp, m, x0, &g))) {
		if (gap && s == SHCAP_EUNSTABLE)
			*gap = g;
		return s;
	}
	if (gap)
		*gap = g;
	for (int l = 0; l <= pp->nplain; l++)
		if ((s = sum_rule(pp, l, m, x0, scale, u)))
			return s;
	return 0;
}
