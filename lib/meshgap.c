/* Distances between spectral surfaces (mesh.h: shcap_mesh_gap, shcap_mesh_wall_gap,
 * shcap_mesh_closest): nearest nodes of a sampling grid, then Newton steps on the
 * labels.
 *
 * A surface x(u) is a function of its label u on the unit sphere. Near a label u0 it is
 * charted by u(a, b) = (u0 + a e1 + b e2) / |u0 + a e1 + b e2| with e1 x e2 = u0, a chart
 * without the poles' singularity of (t, f); x_a x x_b is then the outward normal (the
 * orientation of the unit sphere, mesh.h). Derivatives in the chart are central
 * differences of step H_FD: their truncation error (H_FD^2 / 6 of the third derivative,
 * 2e-9 of the size) moves the stationary point found by that much along the surface,
 * which changes a distance only at second order (1e-17), so the distances come out to
 * round-off; Newton converges quadratically from the nearest nodes. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_sf_legendre.h>

#include "mesh.h"
#include "sht.h"
#include "status.h"

#define H_FD 1e-4     /* chart step of the differences */
#define NEWTON_MAX 40 /* Newton steps; quadratic convergence needs fewer than 10 */
#define STEP_MAX 0.5  /* largest chart step (radians of label) in one Newton step */
#define SAMPLE_MIN 8  /* the sampling grid has degree max(p, SAMPLE_MIN) */
/* a Newton step this short ends the search: the labels are then within it of the
 * stationary point, and the distance within its square times the curvature */
#define STEP_TOL 1e-9
/* surfaces nearer than this (units a) touch */
#define TOUCH 1e-10

/* A surface of degree p (coefficients x, 3 ncoef) and a table for its evaluation. */
struct surf {
	int p;
	size_t nc;
	const double *x;
	double *tab; /* gsl_sf_legendre_array_n(p) */
};

/* x(u) for a unit vector u: the expansion of sht.h (Y_nm orthonormal, no
 * Condon-Shortley phase, sqrt 2 P cos(m f) for m > 0, sqrt 2 P sin(|m| f) for m < 0). */
static void eval(const struct surf *s, const double *u, double *x)
{
	double ct = fmax(-1, fmin(1, u[2])), phi = atan2(u[1], u[0]);
	int n, m, c;

	gsl_sf_legendre_array_e(GSL_SF_LEGENDRE_SPHARM, s->p, ct, 1.0, s->tab);
	for (c = 0; c < 3; c++)
		x[c] = 0;
	for (m = 0; m <= s->p; m++) {
		double cm = M_SQRT2 * cos(m * phi), sm = M_SQRT2 * sin(m * phi);
		for (n = m; n <= s->p; n++) {
			double P = s->tab[gsl_sf_legendre_array_index(n, m)];
			size_t k = (size_t)n * n + n;
			for (c = 0; c < 3; c++) {
				const double *a = s->x + c * s->nc;
				x[c] += m ? P * (cm * a[k + m] + sm * a[k - m]) : P * a[k];
			}
		}
	}
}

static double dot(const double *a, const double *b)
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void cross(const double *a, const double *b, double *c)
{
	c[0] = a[1] * b[2] - a[2] * b[1];
	c[1] = a[2] * b[0] - a[0] * b[2];
	c[2] = a[0] * b[1] - a[1] * b[0];
}

/* A label and its chart: u, tangent e1, e2 with e1 x e2 = u. */
struct label {
	double u[3], e1[3], e2[3];
};

static void label_set(struct label *l, const double *u)
{
	double n = sqrt(dot(u, u)), t[3] = { 1, 0, 0 };
	int k;

	for (k = 0; k < 3; k++)
		l->u[k] = u[k] / n;
	if (fabs(l->u[0]) > 0.6)
		t[0] = 0, t[1] = 1;
	cross(t, l->u, l->e2);
	n = sqrt(dot(l->e2, l->e2));
	for (k = 0; k < 3; k++)
		l->e2[k] /= n;
	cross(l->e2, l->u, l->e1);
}

/* The label at chart coordinates (a, b) of l. */
static void label_at(const struct label *l, double a, double b, double *u)
{
	double n;
	int k;

	for (k = 0; k < 3; k++)
		u[k] = l->u[k] + a * l->e1[k] + b * l->e2[k];
	n = sqrt(dot(u, u));
	for (k = 0; k < 3; k++)
		u[k] /= n;
}

/* x and its chart derivatives at l: d[0] x, d[1] x_a, d[2] x_b, d[3] x_aa, d[4] x_ab,
 * d[5] x_bb. */
static void jet(const struct surf *s, const struct label *l, double d[6][3])
{
	static const int off[8][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 },
	                               { 1, 1 }, { 1, -1 }, { -1, 1 }, { -1, -1 } };
	const double h = H_FD;
	double v[8][3], u[3];
	int i, c;

	eval(s, l->u, d[0]);
	for (i = 0; i < 8; i++) {
		label_at(l, off[i][0] * h, off[i][1] * h, u);
		eval(s, u, v[i]);
	}
	for (c = 0; c < 3; c++) {
		d[1][c] = (v[0][c] - v[1][c]) / (2 * h);
		d[2][c] = (v[2][c] - v[3][c]) / (2 * h);
		d[3][c] = (v[0][c] - 2 * d[0][c] + v[1][c]) / (h * h);
		d[5][c] = (v[2][c] - 2 * d[0][c] + v[3][c]) / (h * h);
		d[4][c] = (v[4][c] - v[5][c] - v[6][c] + v[7][c]) / (4 * h * h);
	}
}

/* Solve the n x n system a y = b (n <= 4) by Gaussian elimination with partial
 * pivoting; 0 when singular. */
static int solve(int n, double a[4][4], double *b)
{
	int i, j, k, piv;

	for (k = 0; k < n; k++) {
		for (piv = k, i = k + 1; i < n; i++)
			if (fabs(a[i][k]) > fabs(a[piv][k]))
				piv = i;
		if (!(fabs(a[piv][k]) > 0))
			return 0;
		for (j = 0; j < n; j++) {
			double t = a[k][j];
			a[k][j] = a[piv][j], a[piv][j] = t;
		}
		double t = b[k];
		b[k] = b[piv], b[piv] = t;
		for (i = k + 1; i < n; i++) {
			double f = a[i][k] / a[k][k];
			for (j = k; j < n; j++)
				a[i][j] -= f * a[k][j];
			b[i] -= f * b[k];
		}
	}
	for (k = n - 1; k >= 0; k--) {
		for (j = k + 1; j < n; j++)
			b[k] -= a[k][j] * b[j];
		b[k] /= a[k][k];
	}
	return 1;
}

/* The Hessian of the pair problem is singular where the minimum is degenerate (two
 * surfaces touching, whose labels can slide together; coaxial rims): a relative 1e-12
 * added to its diagonal keeps the step finite. Larger, it would stop the search early
 * at small gaps, where the curvature of a common slide is only gap/R. */
static void regularise(int n, double h[4][4])
{
	double t = 0;
	int i;

	for (i = 0; i < n; i++)
		t += fabs(h[i][i]);
	for (i = 0; i < n; i++)
		h[i][i] += 1e-12 * t;
}

/* Move the labels by the chart step y (2 per label), its length clipped to STEP_MAX;
 * the length taken. */
static double move(struct label *l, int nl, const double *y)
{
	double len = 0, s, u[3];
	int i;

	for (i = 0; i < 2 * nl; i++)
		len += y[i] * y[i];
	len = sqrt(len);
	s = len > STEP_MAX ? STEP_MAX / len : 1;
	for (i = 0; i < nl; i++) {
		label_at(&l[i], s * y[2 * i], s * y[2 * i + 1], u);
		label_set(&l[i], u);
	}
	return s * len;
}

/* Newton on the stationary points of f = |xa(la) - xb(lb)|^2 / 2 in the four chart
 * coordinates, from la, lb: the nearest points (a minimum) or, from a point of a inside
 * b, the deepest one (a saddle: largest over a of the smallest over b). On return r =
 * xa - xb at the labels found and nb the outward normal of b there. */
static void newton_pair(const struct surf *a, const struct surf *b, struct label *l,
                        double *r, double *nb)
{
	double da[6][3], db[6][3], g[4], h[4][4];
	int it, i, j, c;

	for (it = 0; it < NEWTON_MAX; it++) {
		jet(a, &l[0], da);
		jet(b, &l[1], db);
		for (c = 0; c < 3; c++)
			r[c] = da[0][c] - db[0][c];
		/* f_i = r . x_i (x_i = xa_a, xa_b, -xb_a, -xb_b); f_ij = x_i . x_j + r . x_ij */
		const double *t[4] = { da[1], da[2], db[1], db[2] };
		const double sg[4] = { 1, 1, -1, -1 };
		for (i = 0; i < 4; i++) {
			g[i] = -sg[i] * dot(r, t[i]);
			for (j = 0; j < 4; j++)
				h[i][j] = sg[i] * sg[j] * dot(t[i], t[j]);
		}
		h[0][0] += dot(r, da[3]), h[0][1] += dot(r, da[4]), h[1][1] += dot(r, da[5]);
		h[2][2] -= dot(r, db[3]), h[2][3] -= dot(r, db[4]), h[3][3] -= dot(r, db[5]);
		h[1][0] = h[0][1], h[3][2] = h[2][3];
		regularise(4, h);
		if (!solve(4, h, g) || move(l, 2, g) < STEP_TOL)
			break;
	}
	jet(a, &l[0], da);
	jet(b, &l[1], db);
	for (c = 0; c < 3; c++)
		r[c] = da[0][c] - db[0][c];
	cross(db[1], db[2], nb);
}

/* Samples of a surface on the grid of degree ps: labels u, points x, outward normals n
 * (each 3 per node, node j * nlon + k). */
struct samples {
	int n;
	double *u, *x, *nrm;
};

/* The sums over n of component c at one latitude: cm[m] the cos(m f) part, sm[m] the
 * sin(m f) part, of the values (tab) or of their t-derivatives (dtab). */
static void lat_sums(const struct surf *s, const double *tab, int c, double *cm, double *sm)
{
	const double *a = s->x + c * s->nc;
	int n, m;

	for (m = 0; m <= s->p; m++) {
		double cs = 0, ss = 0, w = m ? M_SQRT2 : 1;
		for (n = m; n <= s->p; n++) {
			double P = tab[gsl_sf_legendre_array_index(n, m)];
			size_t k = (size_t)n * n + n;
			cs += P * a[k + m];
			if (m)
				ss += P * a[k - m];
		}
		cm[m] = w * cs, sm[m] = w * ss;
	}
}

static int sample(const struct surf *s, int ps, struct samples *out)
{
	int nlat = ps + 1, nlon = 2 * ps + 2, np1 = s->p + 1, j, k, m, c;
	size_t nt = gsl_sf_legendre_array_n(s->p), i;
	size_t ntrig = (size_t)nlon * np1;
	double *ct = malloc((3 * nlat + 2 * nt + 4 * np1 + 6 * nlon + 2 * ntrig) * sizeof *ct),
	       *w = ct + nlat, *st = w + nlat, *tab = st + nlat, *dtab = tab + nt,
	       *cm = dtab + nt, *sm = cm + np1, *dcm = sm + np1, *dsm = dcm + np1,
	       *xt = dsm + np1, *xf = xt + 3 * nlon, *cs = xf + 3 * nlon, *sn = cs + ntrig;

	out->n = nlat * nlon;
	out->u = malloc(9 * (size_t)out->n * sizeof *out->u);
	if (!ct || !out->u) {
		free(ct);
		free(out->u);
		out->u = NULL;
		return shcap_error(SHCAP_ENOMEM, "no memory for %d samples", out->n);
	}
	out->x = out->u + 3 * out->n;
	out->nrm = out->x + 3 * out->n;
	shcap_sht_gauss_legendre(nlat, ct, w, st);
	for (k = 0; k < nlon; k++)
		for (m = 0; m <= s->p; m++) {
			cs[k * np1 + m] = cos(2 * M_PI * k * m / nlon);
			sn[k * np1 + m] = sin(2 * M_PI * k * m / nlon);
		}
	for (j = 0; j < nlat; j++) {
		gsl_sf_legendre_deriv_alt_array_e(GSL_SF_LEGENDRE_SPHARM, s->p, ct[j], 1.0, tab,
		                                  dtab);
		for (c = 0; c < 3; c++) {
			lat_sums(s, tab, c, cm, sm);
			lat_sums(s, dtab, c, dcm, dsm);
			for (k = 0; k < nlon; k++) {
				double x = 0, dt = 0, df = 0;
				for (m = 0; m <= s->p; m++) {
					double co = cs[k * np1 + m], si = sn[k * np1 + m];
					x += cm[m] * co + sm[m] * si;
					dt += dcm[m] * co + dsm[m] * si;
					df += m * (sm[m] * co - cm[m] * si);
				}
				i = (size_t)j * nlon + k;
				out->x[3 * i + c] = x;
				xt[3 * k + c] = dt, xf[3 * k + c] = df;
			}
		}
		for (k = 0; k < nlon; k++) {
			double f = 2 * M_PI * k / nlon;
			i = (size_t)j * nlon + k;
			out->u[3 * i] = st[j] * cos(f);
			out->u[3 * i + 1] = st[j] * sin(f);
			out->u[3 * i + 2] = ct[j];
			/* x_t x x_f is outward (mesh.h) */
			cross(xt + 3 * k, xf + 3 * k, out->nrm + 3 * i);
		}
	}
	free(ct);
	return 0;
}

static void samples_free(struct samples *s)
{
	free(s->u);
}

static double dist2(const double *a, const double *b)
{
	double d[3] = { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
	return dot(d, d);
}

/* For each node of a the nearest node of b (near_a[i]) and the other way round
 * (near_b[j], dist2 db[j]); the node of a of the pair nearest of all. */
static void nearest(const struct samples *a, const struct samples *b, int *near_a,
                    int *near_b, double *db, int *ia)
{
	double best = INFINITY, d, bi;
	int i, j;

	for (j = 0; j < b->n; j++)
		db[j] = INFINITY;
	for (i = 0; i < a->n; i++) {
		const double *x = a->x + 3 * i;
		for (bi = INFINITY, j = 0; j < b->n; j++) {
			d = dist2(x, b->x + 3 * j);
			if (d < bi)
				bi = d, near_a[i] = j;
			if (d < db[j])
				db[j] = d, near_b[j] = i;
		}
		if (bi < best)
			best = bi, *ia = i;
	}
}

/* The deepest node of a inside b, judged by the normal at its nearest node of b: its
 * index, or -1 when none is inside. */
static int deepest(const struct samples *a, const struct samples *b, const int *near)
{
	double best = -1, d[3];
	int i, c, k = -1;

	for (i = 0; i < a->n; i++) {
		const double *y = b->x + 3 * near[i];
		for (c = 0; c < 3; c++)
			d[c] = a->x[3 * i + c] - y[c];
		if (dot(d, b->nrm + 3 * near[i]) < 0 && dot(d, d) > best)
			best = dot(d, d), k = i;
	}
	return k;
}

/* Newton from the node pair (i of a, j of b) to the nearest points: labels l, r =
 * xa - xb and the outward normal nb of b there. */
static void nearest_from(const struct surf *a, const struct surf *b, const struct samples *sa,
                         const struct samples *sb, int i, int j, struct label *l, double *r,
                         double *nb)
{
	label_set(&l[0], sa->u + 3 * i);
	label_set(&l[1], sb->u + 3 * j);
	newton_pair(a, b, l, r, nb);
}

/* A smooth function of a label, with what it needs. */
typedef double (*chart_fn)(const double *u, void *ctx);

/* The smallest value of fn near the label l (moved there): Newton in the chart of l on
 * differences of fn over the 3 x 3 stencil of step H_FD, the Hessian shifted to be
 * positive definite, and the step halved until fn decreases. */
static double chart_min(struct label *l, chart_fn fn, void *ctx)
{
	static const int off[8][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 },
	                               { 1, 1 }, { 1, -1 }, { -1, 1 }, { -1, -1 } };
	const double h = H_FD;
	double f0 = fn(l->u, ctx), v[8], u[3], hs[4][4], g[4], fn1, t, lam, tr;
	int it, i, k;

	for (it = 0; it < NEWTON_MAX; it++) {
		for (i = 0; i < 8; i++) {
			label_at(l, off[i][0] * h, off[i][1] * h, u);
			v[i] = fn(u, ctx);
		}
		g[0] = -(v[0] - v[1]) / (2 * h), g[1] = -(v[2] - v[3]) / (2 * h);
		hs[0][0] = (v[0] - 2 * f0 + v[1]) / (h * h);
		hs[1][1] = (v[2] - 2 * f0 + v[3]) / (h * h);
		hs[0][1] = hs[1][0] = (v[4] - v[5] - v[6] + v[7]) / (4 * h * h);
		/* the smaller eigenvalue; below 1e-6 of the trace, shift it there */
		tr = fabs(hs[0][0]) + fabs(hs[1][1]);
		lam = 0.5 * (hs[0][0] + hs[1][1] - hypot(hs[0][0] - hs[1][1], 2 * hs[0][1]));
		if (lam < 1e-6 * tr)
			for (k = 0; k < 2; k++)
				hs[k][k] += 1e-6 * tr - lam;
		if (!solve(2, hs, g))
			break;
		t = hypot(g[0], g[1]);
		if (t > STEP_MAX)
			g[0] *= STEP_MAX / t, g[1] *= STEP_MAX / t, t = STEP_MAX;
		for (k = 0; k < 30; k++, g[0] /= 2, g[1] /= 2, t /= 2) {
			label_at(l, g[0], g[1], u);
			if ((fn1 = fn(u, ctx)) <= f0)
				break;
		}
		if (k == 30)
			break;
		label_set(l, u);
		f0 = fn1;
		if (t < STEP_TOL)
			break;
	}
	return f0;
}

/* Half the squared distance of the point of a surface at label u from a point q. */
struct to_point {
	const struct surf *s;
	double q[3];
};

static double half_dist2(const double *u, void *ctx)
{
	struct to_point *c = ctx;
	double x[3];

	eval(c->s, u, x);
	return 0.5 * dist2(x, c->q);
}

/* The signed distance of q from surface a (negative inside), the nearest point of a
 * searched from label la (moved there); sign by the outward normal there. */
static double signed_distance(const struct surf *a, struct label *la, const double *q)
{
	struct to_point c = { a, { q[0], q[1], q[2] } };
	double d[6][3], r[3], n[3];
	int k;

	chart_min(la, half_dist2, &c);
	jet(a, la, d);
	for (k = 0; k < 3; k++)
		r[k] = q[k] - d[0][k];
	cross(d[1], d[2], n);
	return dot(r, n) < 0 ? -sqrt(dot(r, r)) : sqrt(dot(r, r));
}

/* The signed distance from a of the point of b at label u; la follows the nearest
 * point of a from one call to the next. */
struct depth {
	const struct surf *a, *b;
	struct label la;
};

static double depth_at(const double *u, void *ctx)
{
	struct depth *c = ctx;
	double x[3];

	eval(c->b, u, x);
	return signed_distance(c->a, &c->la, x);
}

/* The smallest signed distance from a of the points of b, searched from label ub of b
 * and the label ua of a nearest it: minus the depth of the deepest point of b in a. */
static double deepest_in(const struct surf *a, const struct surf *b, const double *ua,
                         const double *ub)
{
	struct depth c = { a, b, { { 0 }, { 0 }, { 0 } } };
	struct label lb;

	label_set(&c.la, ua);
	label_set(&lb, ub);
	return chart_min(&lb, depth_at, &c);
}

struct pair_ws {
	struct surf a, b;
	struct samples sa, sb;
	int *near_a, *near_b;
	double *db;
};

static void pair_free(struct pair_ws *w)
{
	free(w->a.tab);
	free(w->b.tab);
	samples_free(&w->sa);
	samples_free(&w->sb);
	free(w->near_a);
	free(w->near_b);
	free(w->db);
}

static int pair_alloc(int p, const double *xa, const double *xb, struct pair_ws *w)
{
	int ps = p > SAMPLE_MIN ? p : SAMPLE_MIN, st;
	size_t nt = gsl_sf_legendre_array_n(p);

	memset(w, 0, sizeof *w);
	w->a.p = w->b.p = p;
	w->a.nc = w->b.nc = shcap_sht_ncoef(p);
	w->a.x = xa, w->b.x = xb;
	w->a.tab = malloc(nt * sizeof *w->a.tab);
	w->b.tab = malloc(nt * sizeof *w->b.tab);
	if (!w->a.tab || !w->b.tab)
		return shcap_error(SHCAP_ENOMEM, "no memory for a surface of degree %d", p);
	if ((st = sample(&w->a, ps, &w->sa)) || (st = sample(&w->b, ps, &w->sb)))
		return st;
	w->near_a = malloc(w->sa.n * sizeof *w->near_a);
	w->near_b = malloc(w->sb.n * sizeof *w->near_b);
	w->db = malloc(w->sb.n * sizeof *w->db);
	if (!w->near_a || !w->near_b || !w->db)
		return shcap_error(SHCAP_ENOMEM, "no memory for %d samples", w->sa.n);
	return 0;
}

int shcap_mesh_gap(int p, const double *xa, const double *xb, double *gap)
{
	struct pair_ws w;
	struct label l[2];
	int st, ia = 0, ka, kb;
	double g, r[3], nb[3];

	*gap = NAN;
	if (p < 1 || p > SHCAP_MESH_PMAX)
		return shcap_error(SHCAP_EINVAL, "degree %d outside 1..%d", p, SHCAP_MESH_PMAX);
	if ((st = pair_alloc(p, xa, xb, &w))) {
		pair_free(&w);
		return st;
	}
	nearest(&w.sa, &w.sb, w.near_a, w.near_b, w.db, &ia);
	ka = deepest(&w.sa, &w.sb, w.near_a);
	kb = deepest(&w.sb, &w.sa, w.near_b);
	if (ka < 0 && kb < 0) {
		/* no node inside the other surface: the nearest points, from the nearest nodes */
		nearest_from(&w.a, &w.b, &w.sa, &w.sb, ia, w.near_a[ia], l, r, nb);
		if (dot(r, nb) > 0 && dot(r, r) > TOUCH * TOUCH) {
			*gap = sqrt(dot(r, r));
			goto done;
		}
		/* they cross, too shallowly for a node to be inside: search the overlap from
		 * the point where they meet */
		g = fmin(deepest_in(&w.a, &w.b, l[0].u, l[1].u),
		         deepest_in(&w.b, &w.a, l[1].u, l[0].u));
	} else {
		/* a node inside (as the normal at its nearest node judges it): the deeper of
		 * the deepest point of a in b and of b in a; a positive depth means none is
		 * inside after all, and is then the distance */
		g = INFINITY;
		if (ka >= 0)
			g = deepest_in(&w.b, &w.a, w.sb.u + 3 * w.near_a[ka], w.sa.u + 3 * ka);
		if (kb >= 0)
			g = fmin(g, deepest_in(&w.a, &w.b, w.sa.u + 3 * w.near_b[kb],
			                       w.sb.u + 3 * kb));
	}
	*gap = fabs(g) < TOUCH ? 0 : g;
done:
	pair_free(&w);
	return 0;
}

static double lowest_y(const double *u, void *ctx)
{
	double x[3];

	eval(ctx, u, x);
	return x[1];
}

int shcap_mesh_wall_gap(int p, const double *x, double *gap)
{
	struct surf s = { p, shcap_sht_ncoef(p), x, NULL };
	struct samples sa = { 0, NULL, NULL, NULL };
	struct label l;
	double best = INFINITY;
	int i, k = 0, st;

	*gap = NAN;
	if (p < 1 || p > SHCAP_MESH_PMAX)
		return shcap_error(SHCAP_EINVAL, "degree %d outside 1..%d", p, SHCAP_MESH_PMAX);
	if (!(s.tab = malloc(gsl_sf_legendre_array_n(p) * sizeof *s.tab)))
		return shcap_error(SHCAP_ENOMEM, "no memory for a surface of degree %d", p);
	if ((st = sample(&s, p > SAMPLE_MIN ? p : SAMPLE_MIN, &sa))) {
		free(s.tab);
		return st;
	}
	for (i = 0; i < sa.n; i++)
		if (sa.x[3 * i + 1] < best)
			best = sa.x[3 * i + 1], k = i;
	/* the lowest y near the lowest node */
	label_set(&l, sa.u + 3 * k);
	*gap = fmin(best, chart_min(&l, lowest_y, &s));
	samples_free(&sa);
	free(s.tab);
	return 0;
}

/* Centre (mean of the labels' points, from Y_00) and a bound on the distance of every
 * point from it: sum over n >= 1 of |c_nm| max |Y_nm|, max |Y_nm| <= sqrt((2n+1)/(4 pi)),
 * per component. */
static void bound(int p, const double *x, double *c, double *rad)
{
	size_t nc = shcap_sht_ncoef(p);
	double r2 = 0;
	int k, n, m;

	for (k = 0; k < 3; k++) {
		const double *a = x + k * nc;
		double s = 0;
		c[k] = a[0] / sqrt(4 * M_PI);
		for (n = 1; n <= p; n++)
			for (m = -n; m <= n; m++)
				s += fabs(a[shcap_sht_index(n, m)]) * sqrt((2 * n + 1) / (4 * M_PI));
		r2 += s * s;
	}
	*rad = sqrt(r2);
}

/* A pair of bodies and the lower bound of its gap from the bounding spheres. */
struct cand {
	double low;
	int i, j;
};

static int by_low(const void *a, const void *b)
{
	const struct cand *x = a, *y = b;
	return (x->low > y->low) - (x->low < y->low);
}

int shcap_mesh_closest(int p, int nbody, const double *x, double *gap, int *pair)
{
	size_t nb = 3 * shcap_sht_ncoef(p), np = (size_t)nbody * (nbody - 1) / 2, k = 0;
	double *c = malloc(4 * (size_t)nbody * sizeof *c), *rad = c + 3 * nbody, g;
	struct cand *q = malloc((np ? np : 1) * sizeof *q);
	int i, j, st = 0;

	*gap = INFINITY;
	pair[0] = pair[1] = -1;
	if (!c || !q) {
		free(c);
		free(q);
		return shcap_error(SHCAP_ENOMEM, "no memory for %d bodies", nbody);
	}
	for (i = 0; i < nbody; i++)
		bound(p, x + i * nb, c + 3 * i, &rad[i]);
	for (i = 0; i < nbody; i++)
		for (j = i + 1; j < nbody; j++, k++) {
			q[k].low = sqrt(dist2(c + 3 * i, c + 3 * j)) - rad[i] - rad[j];
			q[k].i = i, q[k].j = j;
		}
	/* nearest bounding spheres first: once a pair's bound exceeds the best gap found,
	 * no later pair can do better */
	qsort(q, np, sizeof *q, by_low);
	for (k = 0; k < np && q[k].low < *gap && !st; k++)
		if (!(st = shcap_mesh_gap(p, x + q[k].i * nb, x + q[k].j * nb, &g)) && g < *gap)
			*gap = g, pair[0] = q[k].i, pair[1] = q[k].j;
	free(c);
	free(q);
	return st;
}
