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
	double *cphi;                        /* [nphi (L+1)]: cos mφ'_l, then sin mφ'_l */
	long nodes;
};

/* Per-thread scratch: the Legendre table and cos/sin mΦ of one point, the rotation
 * blocks of one target, the rotated fields and their values on one ring. */
struct point_eval {
	double *leg;   /* gsl_sf_legendre_array_n(L) */
	double *cs;    /* [2 (L+1)]: cos mΦ, sin mΦ */
	double *blk;   /* rotation blocks of degrees 0..L: block_offset(L + 1) */
	double *rot;   /* the bound fields rotated: 3 ncoef(p) + 9 ncoef(qd) */
	double *ring;  /* their values on a ring: 12 nphi */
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
	ns->cphi = malloc(2 * (size_t)ns->nphi * (ns->L + 1) * sizeof *ns->cphi);
	if (!ns->sht || !ns->grid || !ns->cphi) {
		shcap_nearsing_free(ns);
		shcap_error(SHCAP_ENOMEM, "near-singular rule: out of memory");
		return NULL;
	}
	for (int l = 0; l < ns->nphi; l++)
		for (int m = 0; m <= ns->L; m++) {
			const double ph = 2 * M_PI * l / ns->nphi;
			ns->cphi[(size_t)l * (ns->L + 1) + m] = cos(m * ph);
			ns->cphi[(size_t)(ns->nphi + l) * (ns->L + 1) + m] = sin(m * ph);
		}
	return ns;
}

void shcap_nearsing_free(shcap_nearsing *ns)
{
	if (!ns)
		return;
	shcap_sht_free(ns->sht);
	free(ns->grid);
	free(ns->cphi);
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

/* Σ_{k<l} (2k+1)²: where the rotation block of degree l starts. */
static size_t block_offset(int l) { return (size_t)l * (4 * (size_t)l * l - 1) / 3; }

static int scratch_alloc(const shcap_nearsing *ns, struct point_eval *pe)
{
	pe->leg = malloc(gsl_sf_legendre_array_n(ns->L) * sizeof *pe->leg);
	pe->cs = malloc(2 * (ns->L + 1) * sizeof *pe->cs);
	pe->blk = malloc(block_offset(ns->L + 1) * sizeof *pe->blk);
	pe->rot = malloc((3 * shcap_sht_ncoef(ns->p) + 9 * shcap_sht_ncoef(ns->qd)) *
	                 sizeof *pe->rot);
	pe->ring = malloc(12 * (size_t)ns->nphi * sizeof *pe->ring);
	return pe->leg && pe->cs && pe->blk && pe->rot && pe->ring ? 0 : SHCAP_ENOMEM;
}

static void scratch_free(struct point_eval *pe)
{
	free(pe->leg), free(pe->cs), free(pe->blk), free(pe->rot), free(pe->ring);
}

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

/* ---- Rotating the fields: the real harmonics' rotation matrices ----
 * For s = R s' (R's columns: the rotated frame's axes in the parameter sphere's), a field
 * f = Σ c_nm Y_nm(s) is, as a function of s', Σ c'_nm Y_nm(s') with c'_n = B_n^T c_n, B_n
 * the block of degree n of the real harmonics' rotation matrix of R, built from the
 * degree-1 block (the harmonics of degree 1 are y, z, x up to one factor in sht.h's
 * basis) by the recurrence of Ivanic & Ruedenberg (1996, J. Phys. Chem. 100, 6342;
 * erratum 1998, 102, 9099). */
#define BLK(l, m, n) blk[block_offset(l) + (size_t)((m) + (l)) * (2 * (l) + 1) + ((n) + (l))]

static double rot_p(const double *blk, int i, int l, int a, int b)
{
	const double r1 = BLK(1, i, 1), rm1 = BLK(1, i, -1), r0 = BLK(1, i, 0);

	if (b == l)
		return r1 * BLK(l - 1, a, l - 1) - rm1 * BLK(l - 1, a, -l + 1);
	if (b == -l)
		return r1 * BLK(l - 1, a, -l + 1) + rm1 * BLK(l - 1, a, l - 1);
	return r0 * BLK(l - 1, a, b);
}

static double rot_entry(const double *blk, int l, int m, int n)
{
	const int d = m == 0, am = abs(m);
	const double den = abs(n) < l ? (double)(l + n) * (l - n) : 2.0 * l * (2 * l - 1);
	const double u = sqrt((l + m) * (l - m) / den);
	const double v = 0.5 * sqrt((1 + d) * (l + am - 1.0) * (l + am) / den) * (1 - 2 * d);
	const double w = -0.5 * sqrt((l - am - 1.0) * (l - am) / den) * (1 - d);
	double val = 0;

	if (u != 0)
		val += u * rot_p(blk, 0, l, m, n);
	if (v != 0) {
		double V;
		if (m == 0)
			V = rot_p(blk, 1, l, 1, n) + rot_p(blk, -1, l, -1, n);
		else if (m > 0)
			V = rot_p(blk, 1, l, m - 1, n) * sqrt(1.0 + (m == 1)) -
			    rot_p(blk, -1, l, -m + 1, n) * (m != 1);
		else
			V = rot_p(blk, 1, l, m + 1, n) * (m != -1) +
			    rot_p(blk, -1, l, -m - 1, n) * sqrt(1.0 + (m == -1));
		val += v * V;
	}
	if (w != 0) {
		const double W = m > 0 ? rot_p(blk, 1, l, m + 1, n) + rot_p(blk, -1, l, -m - 1, n)
		                       : rot_p(blk, 1, l, m - 1, n) - rot_p(blk, -1, l, -m + 1, n);
		val += w * W;
	}
	return val;
}

/* The blocks of degrees 0..L of the rotation whose matrix has columns e1, e2, e3. */
static void rotation_blocks(int L, const double e1[3], const double e2[3], const double e3[3],
                            double *blk)
{
	const int sigma[3] = { 1, 2, 0 };   /* m = -1, 0, 1 -> y, z, x */
	const double *col[3] = { e1, e2, e3 };

	blk[0] = 1;
	for (int a = -1; a <= 1; a++)
		for (int b = -1; b <= 1; b++)
			BLK(1, a, b) = col[sigma[b + 1]][sigma[a + 1]];
	for (int l = 2; l <= L; l++)
		for (int m = -l; m <= l; m++)
			for (int n = -l; n <= l; n++)
				BLK(l, m, n) = rot_entry(blk, l, m, n);
}

/* c' = the three degree-k fields c rotated (B_n^T c_n, degree by degree). */
static void rotate_fields(const double *blk, int k, const double *c, double *cr)
{
	const size_t nc = shcap_sht_ncoef(k);

	for (int d = 0; d < 3; d++)
		for (int n = 0; n <= k; n++) {
			const double *in = c + d * nc + (size_t)n * n;
			double *out = cr + d * nc + (size_t)n * n;
			for (int mp = -n; mp <= n; mp++) {
				double sum = 0;
				for (int m = -n; m <= n; m++)
					sum += BLK(n, m, mp) * in[m + n];
				out[mp + n] = sum;
			}
		}
}

/* The three rotated degree-k fields cr on the ring at the prepared latitude (pe->leg),
 * at the nphi equispaced φ': out[3 nphi]. */
static void ring_fields(const shcap_nearsing *ns, const struct point_eval *pe, int k,
                        const double *cr, double *out)
{
	const size_t nc = shcap_sht_ncoef(k), stride = ns->L + 1;
	double a[DEGREE_MAX + 1], b[DEGREE_MAX + 1];

	for (int d = 0; d < 3; d++) {
		const double *c = cr + d * nc;
		for (int m = 0; m <= k; m++) {
			double sa = 0, sb = 0;
			for (int n = m; n <= k; n++) {
				const double P = pe->leg[gsl_sf_legendre_array_index(n, m)];
				sa += P * c[n * n + n + m];
				sb += P * c[n * n + n - m];
			}
			a[m] = m ? M_SQRT2 * sa : sa;
			b[m] = m ? M_SQRT2 * sb : 0;
		}
		for (int l = 0; l < ns->nphi; l++) {
			const double *cp = ns->cphi + l * stride, *sp = ns->cphi + (ns->nphi + l) * stride;
			double sum = 0;
			for (int m = 0; m <= k; m++)
				sum += a[m] * cp[m] + b[m] * sp[m];
			out[d * ns->nphi + l] = sum;
		}
	}
}

/* The kernel terms of node l of the current ring for the target x0, times the weight w,
 * added to u. */
static void add_node(const shcap_nearsing *ns, const struct point_eval *pe, const double x0[3],
                     int l, int wall, double w, double u[3])
{
	const int M = ns->nphi;
	const double *f = pe->ring;
	const double X[3] = { f[l], f[M + l], f[2 * M + l] };

	if (ns->g) {
		const double g[3] = { f[3 * M + l], f[4 * M + l], f[5 * M + l] };
		double S[9];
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
		const double mu[3] = { f[6 * M + l], f[7 * M + l], f[8 * M + l] };
		const double v[3] = { f[9 * M + l], f[10 * M + l], f[11 * M + l] };
		double D[9];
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

/* The bound fields rotated so that the frame (e1, e2, s0) is the pole's. */
static void rotate_bound(const shcap_nearsing *ns, struct point_eval *pe, const double e1[3],
                         const double e2[3], const double s0[3])
{
	const size_t np = 3 * shcap_sht_ncoef(ns->p), nq = 3 * shcap_sht_ncoef(ns->qd);

	rotation_blocks(ns->L, e1, e2, s0, pe->blk);
	rotate_fields(pe->blk, ns->p, ns->x, pe->rot);
	if (ns->g)
		rotate_fields(pe->blk, ns->qd, ns->g, pe->rot + np);
	if (ns->mu) {
		rotate_fields(pe->blk, ns->qd, ns->mu, pe->rot + np + nq);
		rotate_fields(pe->blk, ns->qd, ns->v, pe->rot + np + 2 * nq);
	}
}

/* The bound fields on the ring at polar angle th of the rotated frame (pe->ring). */
static int ring_all(const shcap_nearsing *ns, struct point_eval *pe, double th)
{
	const size_t np = 3 * shcap_sht_ncoef(ns->p), nq = 3 * shcap_sht_ncoef(ns->qd);
	const int M = ns->nphi;

	if (gsl_sf_legendre_array_e(GSL_SF_LEGENDRE_SPHARM, ns->L, cos(th), 1.0, pe->leg))
		return SHCAP_ENUMERIC;
	ring_fields(ns, pe, ns->p, pe->rot, pe->ring);
	if (ns->g)
		ring_fields(ns, pe, ns->qd, pe->rot + np, pe->ring + 3 * M);
	if (ns->mu) {
		ring_fields(ns, pe, ns->qd, pe->rot + np + nq, pe->ring + 6 * M);
		ring_fields(ns, pe, ns->qd, pe->rot + np + 2 * nq, pe->ring + 9 * M);
	}
	return 0;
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
	rotate_bound(ns, pe, e1, e2, s0);
	for (int k = 0; k < np && !st; k++) {
		const double half = 0.5 * (b[k + 1] - b[k]), mid = 0.5 * (b[k + 1] + b[k]);
		for (int j = 0; j < ns->ngl && !st; j++) {
			const double th = mid + half * ns->gl_x[j];
			const double w = half * ns->gl_w[j] * sin(th) * 2 * M_PI / ns->nphi;
			st = ring_all(ns, pe, th);
			for (int l = 0; l < ns->nphi && !st; l++)
				add_node(ns, pe, x0, l, wall, w, u);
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
