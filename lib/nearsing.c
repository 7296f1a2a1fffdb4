/* Near-singular layer potentials by a graded polar rule about the nearest point
 * (nearsing.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_legendre.h>

#include "green.h"
#include "nearsing.h"
#include "sht.h"
#include "status.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef M_SQRT2
#define M_SQRT2 1.41421356237309504880
#endif

enum { DEGREE_MAX = 128, PANELS_MAX = 64, GL_MAX = 32, NEWTON_STEPS = 8 };

struct shcap_nearsing {
	int p, qd, L, nphi, ngl;
	double gl_x[GL_MAX], gl_w[GL_MAX];   /* Gauss-Legendre on [-1, 1] */
	shcap_sht *sht;                      /* degree-p grid: the nearest-node search */
	double *grid;                        /* [3 npoints] the bound surface on it */
	const double *x, *g, *mu, *v;        /* bound coefficients */
	long nodes;
};

/* Per-thread scratch: the Legendre table and the fields at one point. */
struct point_eval {
	double *leg;   /* gsl_sf_legendre_array_n(L) */
	double *cs;    /* [2 (L+1)]: cos mΦ, sin mΦ */
};

shcap_nearsing *shcap_nearsing_alloc(int p, int qd, int nphi, int ngl)
{
	shcap_nearsing *ns;

	if (p < 1 || qd < 1 || p > DEGREE_MAX || qd > DEGREE_MAX || nphi < 0 || ngl < 0 ||
	    ngl > GL_MAX) {
		shcap_error(SHCAP_EINVAL, "near-singular rule: degrees %d, %d or nodes %d, %d out "
		            "of range", p, qd, nphi, ngl);
		return NULL;
	}
	ns = calloc(1, sizeof *ns);
	if (!ns) {
		shcap_error(SHCAP_ENOMEM, "near-singular rule: out of memory");
		return NULL;
	}
	ns->p = p, ns->qd = qd, ns->L = p > qd ? p : qd;
	ns->nphi = nphi ? nphi : 2 * qd + 2;
	ns->ngl = ngl ? ngl : 12;
	shcap_sht_gauss_legendre(ns->ngl, ns->gl_x, ns->gl_w, NULL);
	ns->sht = shcap_sht_alloc(p);
	if (ns->sht)
		ns->grid = malloc(3 * shcap_sht_npoints(ns->sht) * sizeof *ns->grid);
	if (!ns->sht || !ns->grid) {
		shcap_nearsing_free(ns);
		shcap_error(SHCAP_ENOMEM, "near-singular rule: out of memory");
		return NULL;
	}
	return ns;
}

void shcap_nearsing_free(shcap_nearsing *ns)
{
	if (!ns)
		return;
	shcap_sht_free(ns->sht);
	free(ns->grid);
	free(ns);
}

int shcap_nearsing_bind(shcap_nearsing *ns, const double *x_coef, const double *g_coef,
                        const double *mu_coef, const double *v_coef)
{
	const size_t nc = shcap_sht_ncoef(ns->p), np = shcap_sht_npoints(ns->sht);

	if (!x_coef || !!mu_coef != !!v_coef)
		return shcap_error(SHCAP_EINVAL, "near-singular rule: no surface, or a double "
		                   "layer without its normals or density");
	ns->x = x_coef, ns->g = g_coef, ns->mu = mu_coef, ns->v = v_coef;
	for (int d = 0; d < 3; d++)
		shcap_sht_synthesise(ns->sht, x_coef + d * nc, ns->grid + d * np);
	return 0;
}

long shcap_nearsing_nodes(const shcap_nearsing *ns) { return ns->nodes; }

/* The Legendre table and cos/sin mΦ of the parameter direction s (unit vector). */
static int point_prepare(const shcap_nearsing *ns, struct point_eval *pe, const double s[3])
{
	const double z = s[2] > 1 ? 1 : s[2] < -1 ? -1 : s[2];
	const double phi = atan2(s[1], s[0]);

	if (gsl_sf_legendre_array_e(GSL_SF_LEGENDRE_SPHARM, ns->L, z, 1.0, pe->leg))
		return SHCAP_ENUMERIC;
	for (int m = 0; m <= ns->L; m++) {
		pe->cs[2 * m] = cos(m * phi);
		pe->cs[2 * m + 1] = sin(m * phi);
	}
	return 0;
}

/* The three fields of degree k (coef[3 (k+1)²]) at the prepared point. */
static void point_field(const struct point_eval *pe, int k, const double *coef, double out[3])
{
	const size_t nc = shcap_sht_ncoef(k);

	for (int d = 0; d < 3; d++) {
		const double *c = coef + d * nc;
		double sum = 0;
		for (int m = 0; m <= k; m++) {
			const double cm = pe->cs[2 * m], sm = pe->cs[2 * m + 1];
			for (int n = m; n <= k; n++) {
				const double P = pe->leg[gsl_sf_legendre_array_index(n, m)];
				if (m)
					sum += M_SQRT2 * P * (cm * c[n * n + n + m] + sm * c[n * n + n - m]);
				else
					sum += P * c[n * n + n];
			}
		}
		out[d] = sum;
	}
}

static void position(const shcap_nearsing *ns, struct point_eval *pe, const double s[3],
                     double X[3], int *st)
{
	if (point_prepare(ns, pe, s))
		*st = SHCAP_ENUMERIC;
	point_field(pe, ns->p, ns->x, X);
}

static void unit(double v[3])
{
	const double l = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
	v[0] /= l, v[1] /= l, v[2] /= l;
}

/* An orthonormal pair e1, e2 completing the unit vector e3. */
static void frame(const double e3[3], double e1[3], double e2[3])
{
	const double a[3] = { fabs(e3[0]) < 0.6 ? 1 : 0, fabs(e3[0]) < 0.6 ? 0 : 1, 0 };
	const double d = a[0] * e3[0] + a[1] * e3[1];

	for (int i = 0; i < 3; i++)
		e1[i] = a[i] - d * e3[i];
	unit(e1);
	e2[0] = e3[1] * e1[2] - e3[2] * e1[1];
	e2[1] = e3[2] * e1[0] - e3[0] * e1[2];
	e2[2] = e3[0] * e1[1] - e3[1] * e1[0];
}

/* The direction of the chart point (α, β) about s0: normalise(s0 + α e1 + β e2). */
static void chart(const double s0[3], const double e1[3], const double e2[3], double a,
                  double b, double s[3])
{
	for (int i = 0; i < 3; i++)
		s[i] = s0[i] + a * e1[i] + b * e2[i];
	unit(s);
}

static int nearest_with(shcap_nearsing *ns, struct point_eval *pe, const double x0[3],
                        double *dist, double s[3])
{
	const size_t np = shcap_sht_npoints(ns->sht);
	const int nlon = shcap_sht_nlon(ns->sht);
	const double *ct = shcap_sht_cos_theta(ns->sht), *stt = shcap_sht_sin_theta(ns->sht);
	size_t best = 0;
	double bd = INFINITY;
	int st = 0;

	for (size_t i = 0; i < np; i++) {
		const double d0 = ns->grid[i] - x0[0], d1 = ns->grid[np + i] - x0[1];
		const double d2 = ns->grid[2 * np + i] - x0[2], dd = d0 * d0 + d1 * d1 + d2 * d2;
		if (dd < bd)
			bd = dd, best = i;
	}
	const int j = (int)(best / nlon), k = (int)(best % nlon);
	const double ph = shcap_sht_phi(ns->sht, k);
	s[0] = stt[j] * cos(ph), s[1] = stt[j] * sin(ph), s[2] = ct[j];

	/* Gauss-Newton on |X(s) - x0|² in a tangent chart about the current s, the
	 * Jacobian by central differences (the nearest point is wanted to a small fraction
	 * of the distance, far coarser than their error). */
	for (int it = 0; it < NEWTON_STEPS && !st; it++) {
		const double h = 1e-5;
		double e1[3], e2[3], X[3], Xp[3], Xm[3], J[2][3], sp[3];
		frame(s, e1, e2);
		position(ns, pe, s, X, &st);
		for (int c = 0; c < 2; c++) {
			chart(s, e1, e2, c ? 0 : h, c ? h : 0, sp);
			position(ns, pe, sp, Xp, &st);
			chart(s, e1, e2, c ? 0 : -h, c ? -h : 0, sp);
			position(ns, pe, sp, Xm, &st);
			for (int i = 0; i < 3; i++)
				J[c][i] = (Xp[i] - Xm[i]) / (2 * h);
		}
		double A = 0, B = 0, C = 0, r0 = 0, r1 = 0;
		for (int i = 0; i < 3; i++) {
			const double r = x0[i] - X[i];
			A += J[0][i] * J[0][i], B += J[0][i] * J[1][i], C += J[1][i] * J[1][i];
			r0 += J[0][i] * r, r1 += J[1][i] * r;
		}
		const double det = A * C - B * B;
		if (!(det > 0))
			break;
		double da = (C * r0 - B * r1) / det, db = (A * r1 - B * r0) / det;
		const double step = sqrt(da * da + db * db);
		if (step > 0.3)   /* a chart step of at most 0.3 rad: stay where the chart holds */
			da *= 0.3 / step, db *= 0.3 / step;
		chart(s, e1, e2, da, db, sp);
		memcpy(s, sp, sizeof sp);
		if (step < 1e-10)
			break;
	}
	double X[3];
	position(ns, pe, s, X, &st);
	*dist = sqrt((X[0] - x0[0]) * (X[0] - x0[0]) + (X[1] - x0[1]) * (X[1] - x0[1]) +
	             (X[2] - x0[2]) * (X[2] - x0[2]));
	return st;
}

static int scratch_alloc(const shcap_nearsing *ns, struct point_eval *pe)
{
	pe->leg = malloc(gsl_sf_legendre_array_n(ns->L) * sizeof *pe->leg);
	pe->cs = malloc(2 * (ns->L + 1) * sizeof *pe->cs);
	return pe->leg && pe->cs ? 0 : SHCAP_ENOMEM;
}

static void scratch_free(struct point_eval *pe) { free(pe->leg), free(pe->cs); }

int shcap_nearsing_nearest(shcap_nearsing *ns, const double x0[3], double *dist, double s[3])
{
	struct point_eval pe;
	int st;

	if (!ns->x)
		return shcap_error(SHCAP_EINVAL, "near-singular rule: no surface bound");
	st = scratch_alloc(ns, &pe);
	if (!st)
		st = nearest_with(ns, &pe, x0, dist, s);
	scratch_free(&pe);
	return st ? shcap_error(st, "near-singular rule: cannot find the nearest point") : 0;
}

/* The θ' panels' ends for a target at parameter distance t0 = d/L: t0, 2 t0, ... up to
 * π/4, then steps of at most π/4 to π. Returns the number of panels. */
static int panels(double t0, double *b)
{
	int n = 0;

	b[0] = 0;
	if (t0 > M_PI / 4)
		t0 = M_PI / 4;
	for (double t = t0; t < M_PI / 4 && n < PANELS_MAX - 8; t *= 2)
		b[++n] = t;
	const double rest = M_PI - b[n];
	const int k = (int)ceil(rest / (M_PI / 4));
	for (int i = 1; i <= k; i++)
		b[n + i] = b[n] + rest * i / k;
	return n + k;
}

/* The kernel terms at the surface point X (parameter direction s) for the target x0,
 * times the weight w, added to u. */
static void add_node(const shcap_nearsing *ns, struct point_eval *pe, const double x0[3],
                     const double X[3], int wall, double w, double u[3])
{
	if (ns->g) {
		double g[3], S[9];
		point_field(pe, ns->qd, ns->g, g);
		if (wall)
			shcap_green_blake(x0, X, S);
		else {
			const double r[3] = { x0[0] - X[0], x0[1] - X[1], x0[2] - X[2] };
			shcap_green_stokeslet(r, S);
		}
		for (int i = 0; i < 3; i++)
			u[i] += w * (S[3 * i] * g[0] + S[3 * i + 1] * g[1] + S[3 * i + 2] * g[2]);
	}
	if (ns->mu) {
		double mu[3], v[3], D[9];
		point_field(pe, ns->qd, ns->mu, mu);
		point_field(pe, ns->qd, ns->v, v);
		if (wall)
			shcap_green_blake_double_layer(x0, X, mu, D);
		else {
			const double r[3] = { x0[0] - X[0], x0[1] - X[1], x0[2] - X[2] };
			shcap_green_double_layer(r, mu, D);
		}
		for (int j = 0; j < 3; j++)
			u[j] += w * (D[3 * j] * v[0] + D[3 * j + 1] * v[1] + D[3 * j + 2] * v[2]);
	}
}

/* One target: the nearest point, the local stretch, the graded rule. */
static int one_target(shcap_nearsing *ns, struct point_eval *pe, const double x0[3],
                      int wall, double u[3], long *nodes)
{
	double d, s0[3], e1[3], e2[3], b[PANELS_MAX + 1], X[3], Xh[3], sh[3];
	int st = nearest_with(ns, pe, x0, &d, s0);

	if (st)
		return st;
	if (!(d > 0))
		return SHCAP_EINVAL;
	frame(s0, e1, e2);
	/* L: |dX/dθ'| at the pole, the smaller of the two chart directions (the tighter
	 * peak sets the grading). */
	double Lmin = INFINITY;
	position(ns, pe, s0, X, &st);
	for (int c = 0; c < 2; c++) {
		chart(s0, e1, e2, c ? 0 : 1e-4, c ? 1e-4 : 0, sh);
		position(ns, pe, sh, Xh, &st);
		const double l = sqrt((Xh[0] - X[0]) * (Xh[0] - X[0]) + (Xh[1] - X[1]) * (Xh[1] - X[1]) +
		                      (Xh[2] - X[2]) * (Xh[2] - X[2])) / 1e-4;
		Lmin = l < Lmin ? l : Lmin;
	}
	const int np = panels(d / (Lmin > 0 ? Lmin : 1), b);
	u[0] = u[1] = u[2] = 0;
	for (int k = 0; k < np && !st; k++) {
		const double half = 0.5 * (b[k + 1] - b[k]), mid = 0.5 * (b[k + 1] + b[k]);
		for (int j = 0; j < ns->ngl; j++) {
			const double th = mid + half * ns->gl_x[j], sth = sin(th), cth = cos(th);
			const double w = half * ns->gl_w[j] * sth * 2 * M_PI / ns->nphi;
			for (int l = 0; l < ns->nphi; l++) {
				const double ph = 2 * M_PI * l / ns->nphi;
				double s[3];
				for (int i = 0; i < 3; i++)
					s[i] = cth * s0[i] + sth * (cos(ph) * e1[i] + sin(ph) * e2[i]);
				position(ns, pe, s, X, &st);
				add_node(ns, pe, x0, X, wall, w, u);
			}
		}
	}
	*nodes = (long)np * ns->ngl * ns->nphi;
	return st;
}

int shcap_nearsing_velocity(shcap_nearsing *ns, size_t m, const double *x0, int wall,
                            double *u)
{
	int st = 0;
	long nodes = 0;

	if (!ns->x)
		return shcap_error(SHCAP_EINVAL, "near-singular rule: no surface bound");
	for (size_t t = 0; t < m; t++)
		if (wall && !(x0[3 * t + 1] >= 0))
			return shcap_error(SHCAP_EINVAL, "near-singular rule: a target below the wall");
	#pragma omp parallel reduction(max:st, nodes)
	{
		struct point_eval pe;
		int mine = scratch_alloc(ns, &pe);
		#pragma omp for schedule(dynamic)
		for (size_t t = 0; t < m; t++)
			if (!mine)
				mine = one_target(ns, &pe, x0 + 3 * t, wall, u + 3 * t, &nodes);
		scratch_free(&pe);
		st = mine > st ? mine : st;
	}
	ns->nodes = nodes;
	if (st == SHCAP_EINVAL)
		return shcap_error(st, "near-singular rule: a target on the surface");
	return st ? shcap_error(st, "near-singular rule: %s", shcap_strerror(st)) : 0;
}
