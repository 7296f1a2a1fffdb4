/* Unit tests of lib/membrane: the load f = ∇s·τ of an elastic membrane (DESIGN §4).
 * Every check names the physical fact and its tolerance. Shapes are given as functions of
 * the label X on the unit sphere and turned into coefficients by exact analysis on the
 * degree-p grid; random shapes come from a fixed pseudo-random sequence, so a failure is
 * reproducible. Tolerances on f are in units of Gs/a (loads here are O(1)). */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "membrane.h"
#include "sht.h"
#include "status.h"
#include "tap.h"

static const double PI = 3.14159265358979323846;

static uint64_t rng_state = 0x5eedcafef00dULL;

/* Uniform in [lo, hi) (splitmix64). */
static double uniform(double lo, double hi)
{
	uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);

	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	z ^= z >> 31;
	return lo + (hi - lo) * (double)(z >> 11) * 0x1.0p-53;
}

/* Restart the sequence, so that each check sees the same shapes whatever runs before it. */
static void seed(uint64_t s) { rng_state = 0x5eedcafef00dULL ^ s; }

static const char *law_name(int law) { return law == SHCAP_LAW_SKALAK ? "Skalak" : "neo-Hookean"; }

/* ---- shapes ---------------------------------------------------------------------- */

typedef void shape_fn(const double X[3], const void *ctx, double x[3]);

/* Coefficients (3 x (p+1)^2) of x = fn(X) by analysis of its samples on the degree-p grid
 * (exact when fn is a polynomial of degree <= p in X). */
static double *shape_coef(int p, shape_fn *fn, const void *ctx)
{
	shcap_sht *sht = shcap_sht_alloc(p);
	int nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht);
	size_t np = shcap_sht_npoints(sht), nc = shcap_sht_ncoef(p);
	const double *ct = shcap_sht_cos_theta(sht), *st = shcap_sht_sin_theta(sht);
	double *g = malloc(3 * np * sizeof *g), *c = malloc(3 * nc * sizeof *c);

	for (int j = 0; j < nlat; j++)
		for (int k = 0; k < nlon; k++) {
			double ph = shcap_sht_phi(sht, k), x[3];
			double X[3] = { st[j] * cos(ph), st[j] * sin(ph), ct[j] };
			fn(X, ctx, x);
			for (int a = 0; a < 3; a++)
				g[a * np + j * nlon + k] = x[a];
		}
	for (int a = 0; a < 3; a++)
		shcap_sht_analyse(sht, g + a * np, c + a * nc);
	free(g);
	shcap_sht_free(sht);
	return c;
}

/* x = M X + t, M a 3x3 row-major matrix. */
struct affine { double M[9], t[3]; };

static void affine_fn(const double X[3], const void *ctx, double x[3])
{
	const struct affine *A = ctx;

	for (int a = 0; a < 3; a++)
		x[a] = A->M[3 * a] * X[0] + A->M[3 * a + 1] * X[1] + A->M[3 * a + 2] * X[2] + A->t[a];
}

static struct affine scaling(double sx, double sy, double sz)
{
	struct affine A = { { sx, 0, 0, 0, sy, 0, 0, 0, sz }, { 0, 0, 0 } };
	return A;
}

/* Rotation by angle about a (normalised here) axis, Rodrigues. */
static void rotation(const double axis[3], double angle, double R[9])
{
	double l = sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
	double u[3] = { axis[0] / l, axis[1] / l, axis[2] / l }, c = cos(angle), s = sin(angle);

	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++)
			R[3 * a + b] = c * (a == b) + (1 - c) * u[a] * u[b];
	R[1] -= s * u[2], R[2] += s * u[1];
	R[3] += s * u[2], R[5] -= s * u[0];
	R[6] -= s * u[1], R[7] += s * u[0];
}

static void matmul(const double A[9], const double B[9], double C[9])
{
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++)
			C[3 * a + b] = A[3 * a] * B[b] + A[3 * a + 1] * B[3 + b] + A[3 * a + 2] * B[6 + b];
}

/* out = R x + t in coefficient space: t only moves the n = 0 coefficient (Y_00 = 1/√4π). */
static void rigid_coef(int p, const double *in, const double R[9], const double t[3], double *out)
{
	size_t nc = shcap_sht_ncoef(p);

	for (int a = 0; a < 3; a++)
		for (size_t i = 0; i < nc; i++)
			out[a * nc + i] = R[3 * a] * in[i] + R[3 * a + 1] * in[nc + i] +
			                  R[3 * a + 2] * in[2 * nc + i];
	for (int a = 0; a < 3; a++)
		out[a * nc] += t[a] * sqrt(4 * PI);
}

/* Unit sphere plus a random vector perturbation of degrees 1..p, coefficients decaying as
 * e^{-n/2}, scaled to r.m.s. amplitude amp over the sphere. */
static double *random_shape(int p, double amp)
{
	struct affine I = scaling(1, 1, 1);
	double *c = shape_coef(p, affine_fn, &I), ss = 0, *d;
	size_t nc = shcap_sht_ncoef(p);

	d = calloc(3 * nc, sizeof *d);
	for (int a = 0; a < 3; a++)
		for (int n = 1; n <= p; n++)
			for (int mm = -n; mm <= n; mm++) {
				double v = uniform(-1, 1) * exp(-0.5 * n);
				d[a * nc + shcap_sht_index(n, mm)] = v;
				ss += v * v;
			}
	for (size_t i = 0; i < 3 * nc; i++)
		c[i] += amp * d[i] / sqrt(ss / (4 * PI));
	free(d);
	return c;
}

/* A smooth shape that is not band-limited: x = X + ε g(X), g entire. */
static void smooth_fn(const double X[3], const void *ctx, double x[3])
{
	double e = *(const double *)ctx;

	x[0] = X[0] + e * sin(1.3 * X[1] + 0.4 * X[2]);
	x[1] = X[1] + e * (cos(0.9 * X[0] - 1.1 * X[2]) - 1);
	x[2] = X[2] + e * 0.5 * exp(0.7 * X[0]) * X[1] + 0.3 * e * X[2];
}

/* ---- helpers on the fine grid ---------------------------------------------------- */

/* Integrals of f, x × f and the scales |f|, |x||f| over the surface. */
static void moments(const shcap_sht *sht, const double *x, const double *f, const double *dS,
                    double F[3], double T[3], double *fabs_int, double *xf_int)
{
	int nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht);
	size_t np = shcap_sht_npoints(sht);

	F[0] = F[1] = F[2] = T[0] = T[1] = T[2] = *fabs_int = *xf_int = 0;
	for (int j = 0; j < nlat; j++)
		for (int k = 0; k < nlon; k++) {
			size_t i = (size_t)j * nlon + k;
			double w = shcap_sht_area_weight(sht, j) * dS[i];
			double xi[3] = { x[i], x[np + i], x[2 * np + i] };
			double fi[3] = { f[i], f[np + i], f[2 * np + i] };
			double fl = sqrt(fi[0] * fi[0] + fi[1] * fi[1] + fi[2] * fi[2]);
			for (int a = 0; a < 3; a++)
				F[a] += w * fi[a];
			T[0] += w * (xi[1] * fi[2] - xi[2] * fi[1]);
			T[1] += w * (xi[2] * fi[0] - xi[0] * fi[2]);
			T[2] += w * (xi[0] * fi[1] - xi[1] * fi[0]);
			*fabs_int += w * fl;
			*xf_int += w * fl * sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
		}
}

static double norm3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/* ---- 1. Laplace law for a uniformly inflated sphere ------------------------------- */

static void check_inflated(int p, int q, int law, double C, double s)
{
	struct affine A = scaling(1, 1, 1), S = scaling(s, s, s);
	double *ref = shape_coef(p, affine_fn, &A), *cur = shape_coef(p, affine_fn, &S);
	shcap_membrane *m = shcap_membrane_alloc(p, q, ref, law, C);
	size_t np = shcap_membrane_npoints(m);
	double *f = malloc(4 * np * sizeof *f), *dS = f + 3 * np;
	double tau = law == SHCAP_LAW_SKALAK ? s * s - 1 + C * s * s * (s * s * s * s - 1)
	                                     : (s * s - pow(s, -4)) / (s * s);
	double want = -2 * tau / s, en = 0, et = 0, eA = 0, eN = 0;
	const double *n, *x;
	int st = shcap_membrane_load(m, cur, f, dS);

	n = shcap_membrane_normal(m);
	x = shcap_membrane_position(m);
	for (size_t i = 0; i < np; i++) {
		double fi[3] = { f[i], f[np + i], f[2 * np + i] }, fn = 0, ft[3];
		for (int a = 0; a < 3; a++)
			fn += fi[a] * n[a * np + i];
		for (int a = 0; a < 3; a++) {
			ft[a] = fi[a] - fn * n[a * np + i];
			/* outward normal of the sphere of radius s is x / s */
			eN = fmax(eN, fabs(n[a * np + i] - x[a * np + i] / s));
		}
		en = fmax(en, fabs(fn - want));
		et = fmax(et, norm3(ft));
		eA = fmax(eA, fabs(dS[i] - s * s));
	}
	ok(st == 0, "p=%d q=%d %s s=%g: load returns 0", p, q, law_name(law), s);
	ok_abs(en / fabs(want), 0, 1e-12, "p=%d q=%d %s s=%g: Laplace law f.n = -2 tau/s = %.6f "
	       "at every node, max relative error <= 1e-12", p, q, law_name(law), s, want);
	ok_abs(et / fabs(want), 0, 1e-12, "p=%d q=%d %s s=%g: tangential load zero, max |f_t|/|f.n| "
	       "<= 1e-12", p, q, law_name(law), s);
	ok_abs(eA + eN, 0, 1e-13, "p=%d q=%d s=%g: dS/dOmega = s^2 and n = x/s (outward) to 1e-13",
	       p, q, s);
	free(f), free(ref), free(cur);
	shcap_membrane_free(m);
}

/* ---- 2. global equilibrium: zero total force and torque --------------------------- */

/* ∫ f dS = ∫ ∂_α(√g a^α·τ) dθ dφ = 0 and likewise the torque, for any closed surface.
 * Discretely they vanish to the accuracy with which degree q resolves τ (not band-limited:
 * it holds 1/J factors), so the residuals measure aliasing and fall spectrally with q. */
static void balance(int p, int q, int law, double C, const double *ref, const double *cur,
                    double *eF, double *eT)
{
	shcap_membrane *m = shcap_membrane_alloc(p, q, ref, law, C);
	shcap_sht *sht = shcap_sht_alloc(q);
	size_t np = shcap_membrane_npoints(m);
	double *f = malloc(4 * np * sizeof *f), *dS = f + 3 * np, F[3], T[3], fa, xfa;

	shcap_membrane_load(m, cur, f, dS);
	moments(sht, shcap_membrane_position(m), f, dS, F, T, &fa, &xfa);
	*eF = norm3(F) / fa;
	*eT = norm3(T) / xfa;
	free(f);
	shcap_sht_free(sht);
	shcap_membrane_free(m);
}

/* rough: random shape, rms 0.1, coefficients ∝ e^{-n/2} up to n = p (large top degrees);
 * smooth: x = X + ε g(X), g entire, sampled at degree p. Both rotated and translated. */
static void check_balance(int p, int law, double C)
{
	/* tolerances for q = p, 2p, 3p, 4p: a few times the residuals observed at p = 8 (the
	 * rough ones vary by an order of magnitude from one random draw to another) */
	static const double tol_rough[4] = { 1e-2, 5e-4, 3e-5, 2e-6 };
	static const double tol_smooth[4] = { 1e-5, 1e-10, 1e-14, 1e-14 };
	struct affine I = scaling(1, 1, 1);
	double eps = 0.12, eF[2][4], eT[2][4], R[9];
	double *ref = shape_coef(p, affine_fn, &I), *x0[2], *cur = malloc(3 * shcap_sht_ncoef(p) * sizeof *cur);
	const double axis[3] = { 0.3, -1.0, 0.7 }, t[3] = { 0.4, 2.5, -1.2 };
	static const char *name[2] = { "rough", "smooth" };

	seed(2);
	x0[0] = random_shape(p, 0.1);
	x0[1] = shape_coef(p, smooth_fn, &eps);
	rotation(axis, 0.9, R);
	for (int s = 0; s < 2; s++) {
		const double *tol = s ? tol_smooth : tol_rough;
		rigid_coef(p, x0[s], R, t, cur);
		for (int r = 0; r < 4; r++) {
			balance(p, (r + 1) * p, law, C, ref, cur, &eF[s][r], &eT[s][r]);
			printf("# %s %s shape p=%d q=%2d: |int f dS|/int |f| dS = %.3e, "
			       "|int x×f dS|/int |x||f| dS = %.3e\n", law_name(law), name[s], p,
			       (r + 1) * p, eF[s][r], eT[s][r]);
		}
		for (int r = 0; r < 4; r++)
			ok(eF[s][r] <= tol[r] && eT[s][r] <= tol[r], "%s %s shape p=%d q=%dp: total "
			   "force and torque <= %.0e of int |f| dS, int |x||f| dS (got %.2e, %.2e)",
			   law_name(law), name[s], p, r + 1, tol[r], eF[s][r], eT[s][r]);
	}
	ok(eF[0][1] < eF[0][0] && eF[0][2] < eF[0][1] && eF[0][3] < eF[0][2] &&
	   eT[0][1] < eT[0][0] && eT[0][2] < eT[0][1] && eT[0][3] < eT[0][2],
	   "%s rough shape p=%d: force and torque residuals decrease strictly with q = p..4p",
	   law_name(law), p);
	free(ref), free(x0[0]), free(x0[1]), free(cur);
}

/* ---- 3. rigid motions are stress free --------------------------------------------- */

static void check_rigid(int p, int q, int law, double C)
{
	double *ref = (seed(3), random_shape(p, 0.1));
	double *cur = malloc(3 * shcap_sht_ncoef(p) * sizeof *cur), R[9], ef = 0, et = 0;
	const double axis[3] = { -0.5, 0.2, 1.0 }, t[3] = { 1.5, -0.3, 4.0 };
	shcap_membrane *m = shcap_membrane_alloc(p, q, ref, law, C);
	size_t np = shcap_membrane_npoints(m);
	double *f = malloc(3 * np * sizeof *f);
	const double *tau;

	rotation(axis, 2.1, R);
	rigid_coef(p, ref, R, t, cur);
	shcap_membrane_load(m, cur, f, NULL);
	tau = shcap_membrane_tension(m);
	for (size_t i = 0; i < 3 * np; i++)
		ef = fmax(ef, fabs(f[i]));
	for (size_t i = 0; i < 6 * np; i++)
		et = fmax(et, fabs(tau[i]));
	ok_abs(ef, 0, 1e-12, "%s p=%d q=%d: rotation + translation of a non-spherical reference "
	       "gives f = 0 (max |f| <= 1e-12)", law_name(law), p, q);
	ok_abs(et, 0, 1e-13, "%s p=%d q=%d: ... and tau = 0 (max |tau| <= 1e-13)", law_name(law), p, q);
	free(f), free(ref), free(cur);
	shcap_membrane_free(m);
}

/* ---- 4. tensor form against principal-stretch formulae ---------------------------- */

/* Principal tensions of the laws in Gs, from the stretches. */
static double principal(int law, double C, double l1, double l2)
{
	if (law == SHCAP_LAW_SKALAK)
		return l1 / l2 * (l1 * l1 - 1 + C * l2 * l2 * (l1 * l1 * l2 * l2 - 1));
	return (l1 * l1 - 1 / (l1 * l1 * l2 * l2)) / (l1 * l2);
}

/* Ellipsoid x = R diag(a, b, c) X of the unit sphere: at every node, principal stretches
 * and directions from the metrics g_αβ, G_αβ (analytic tangents, eigenproblem g V = λ² G V),
 * then τ = τ1 e1 e1 + τ2 e2 e2 against the tensor form computed by the library. */
static void check_principal(int p, int q, int law, double C)
{
	struct affine I = scaling(1, 1, 1), E = scaling(1.3, 0.8, 1.1);
	double R[9], M[9], err = 0, scale = 0, l1min = INFINITY, l1max = 0;
	const double axis[3] = { 1, 2, 3 };
	double *ref, *cur, *f;
	shcap_membrane *m;
	shcap_sht *sht = shcap_sht_alloc(q);
	int nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht);
	const double *ct = shcap_sht_cos_theta(sht), *st = shcap_sht_sin_theta(sht), *tau;
	size_t np = shcap_sht_npoints(sht);

	rotation(axis, 0.7, R);
	memcpy(M, E.M, sizeof M);
	matmul(R, M, E.M);
	ref = shape_coef(p, affine_fn, &I);
	cur = shape_coef(p, affine_fn, &E);
	m = shcap_membrane_alloc(p, q, ref, law, C);
	f = malloc(3 * np * sizeof *f);
	shcap_membrane_load(m, cur, f, NULL);
	tau = shcap_membrane_tension(m);
	for (int j = 0; j < nlat; j++)
		for (int k = 0; k < nlon; k++) {
			size_t i = (size_t)j * nlon + k;
			double ph = shcap_sht_phi(sht, k), cp = cos(ph), sp = sin(ph);
			double At[3] = { ct[j] * cp, ct[j] * sp, -st[j] };
			double Ap[3] = { -st[j] * sp, st[j] * cp, 0 }, at[3], ap[3];
			double gtt = 0, gtp = 0, gpp = 0, h[3], tr, dis, lam2[2], e[2][3], want[3][3];
			for (int a = 0; a < 3; a++) {
				at[a] = ap[a] = 0;
				for (int b = 0; b < 3; b++) {
					at[a] += E.M[3 * a + b] * At[b];
					ap[a] += E.M[3 * a + b] * Ap[b];
				}
			}
			for (int a = 0; a < 3; a++) {
				gtt += at[a] * at[a], gtp += at[a] * ap[a], gpp += ap[a] * ap[a];
			}
			/* G = diag(1, sin²θ): symmetric form ĝ = G^{-1/2} g G^{-1/2} */
			h[0] = gtt, h[1] = gtp / st[j], h[2] = gpp / (st[j] * st[j]);
			tr = h[0] + h[2];
			dis = sqrt((h[0] - h[2]) * (h[0] - h[2]) + 4 * h[1] * h[1]);
			lam2[0] = 0.5 * (tr + dis), lam2[1] = 0.5 * (tr - dis);
			{
				/* eigenvectors w of ĝ by its rotation angle; V = G^{-1/2} w, e ∝ a_α V^α */
				double th = 0.5 * atan2(2 * h[1], h[0] - h[2]);
				double w[2][2] = { { cos(th), sin(th) }, { -sin(th), cos(th) } };
				for (int r = 0; r < 2; r++) {
					double l;
					for (int a = 0; a < 3; a++)
						e[r][a] = at[a] * w[r][0] + ap[a] * w[r][1] / st[j];
					l = norm3(e[r]);
					for (int a = 0; a < 3; a++)
						e[r][a] /= l;
				}
			}
			{
				double l1 = sqrt(lam2[0]), l2 = sqrt(lam2[1]);
				double t1 = principal(law, C, l1, l2), t2 = principal(law, C, l2, l1);
				l1min = fmin(l1min, l1), l1max = fmax(l1max, l1);
				for (int a = 0; a < 3; a++)
					for (int b = 0; b < 3; b++)
						want[a][b] = t1 * e[0][a] * e[0][b] + t2 * e[1][a] * e[1][b];
				scale = fmax(scale, fmax(fabs(t1), fabs(t2)));
			}
			{
				static const int tj[6] = { 0, 0, 0, 1, 1, 2 }, tk[6] = { 0, 1, 2, 1, 2, 2 };
				for (int s = 0; s < 6; s++)
					err = fmax(err, fabs(tau[s * np + i] - want[tj[s]][tk[s]]));
			}
		}
	ok_abs(err / scale, 0, 1e-12, "%s%s p=%d q=%d: ellipsoid (1.3, 0.8, 1.1) rotated, stretches "
	       "%.3f..%.3f: tensor tau = sum tau_i(l1, l2) e_i e_i at every node, <= 1e-12 of max tau_i",
	       law_name(law), law == SHCAP_LAW_SKALAK ? (C == 1 ? " C=1" : " C=10") : "", p, q,
	       l1min, l1max);
	free(f), free(ref), free(cur);
	shcap_sht_free(sht);
	shcap_membrane_free(m);
}

/* ---- 5. spectral convergence ------------------------------------------------------ */

/* f of the smooth shape at fixed labels, by analysing f on the fine grid and evaluating. */
static void load_at(int p, int q, int law, double C, int npts, const double (*pts)[2], double *out)
{
	struct affine I = scaling(1, 1, 1);
	double eps = 0.12;
	double *ref = shape_coef(p, affine_fn, &I), *cur = shape_coef(p, smooth_fn, &eps);
	shcap_membrane *m = shcap_membrane_alloc(p, q, ref, law, C);
	shcap_sht *sht = shcap_sht_alloc(q);
	size_t np = shcap_membrane_npoints(m), nc = shcap_sht_ncoef(q);
	double *f = malloc(3 * np * sizeof *f), *c = malloc(nc * sizeof *c);

	shcap_membrane_load(m, cur, f, NULL);
	for (int a = 0; a < 3; a++) {
		shcap_sht_analyse(sht, f + a * np, c);
		for (int k = 0; k < npts; k++)
			out[3 * k + a] = shcap_sht_eval(q, c, pts[k][0], pts[k][1]);
	}
	free(f), free(c), free(ref), free(cur);
	shcap_sht_free(sht);
	shcap_membrane_free(m);
}

/* The reference is p = 40, q = 80, whose own error sets the floor: about 1e-8 with the
 * present sht.c, whose Gauss-Legendre weights (from GSL's glfixed, computed on the fly to
 * ~1e-11 for more than ~33 nodes) perturb the transforms at q >= 40; about 2e-12 with
 * weights accurate to round-off. Errors below 1e-7 are taken as the floor. */
static void check_convergence(int law, double C)
{
	enum { NPTS = 12, NP = 6 };
	static const int ps[NP] = { 4, 8, 12, 16, 20, 24 };
	double pts[NPTS][2], want[3 * NPTS], got[3 * NPTS], e2[NP], e1[NP], scale = 0;
	int mono2 = 1, mono1 = 1;

	seed(5);
	for (int k = 0; k < NPTS; k++) {
		pts[k][0] = acos(uniform(-1, 1));
		pts[k][1] = uniform(0, 2 * PI);
	}
	load_at(40, 80, law, C, NPTS, (const double (*)[2])pts, want);
	for (int k = 0; k < 3 * NPTS; k++)
		scale = fmax(scale, fabs(want[k]));
	for (int r = 0; r < NP; r++) {
		double d1 = 0, d2 = 0;
		load_at(ps[r], 2 * ps[r], law, C, NPTS, (const double (*)[2])pts, got);
		for (int k = 0; k < 3 * NPTS; k++)
			d2 = fmax(d2, fabs(got[k] - want[k]));
		load_at(ps[r], ps[r], law, C, NPTS, (const double (*)[2])pts, got);
		for (int k = 0; k < 3 * NPTS; k++)
			d1 = fmax(d1, fabs(got[k] - want[k]));
		e2[r] = d2 / scale, e1[r] = d1 / scale;
		printf("# %s smooth shape, p=%2d: max |f - f_ref|/max|f_ref| at %d points: "
		       "q=2p %.3e   q=p %.3e\n", law_name(law), ps[r], NPTS, e2[r], e1[r]);
		if (r && e2[r] >= e2[r - 1] && e2[r - 1] > 1e-7)
			mono2 = 0;
		if (r && e1[r] >= e1[r - 1] && e1[r - 1] > 1e-7)
			mono1 = 0;
	}
	ok(mono2 && mono1, "%s: load at %d fixed points converges monotonically with p = 4..24 "
	   "(q=2p and q=p) down to the 1e-7 floor, reference p=40 q=80", law_name(law), NPTS);
	ok(e2[1] < 1e-3 && e2[3] < 1e-7 && e1[NP - 1] < 1e-5, "%s: max relative error "
	   "< 1e-3 at p=8 q=16, < 1e-7 at p=16 q=32, < 1e-5 at p=q=24 (got %.2e, %.2e, %.2e)",
	   law_name(law), e2[1], e2[3], e1[NP - 1]);
	ok(e2[2] < 1e-3 * e2[0] && e1[NP - 1] < 1e-4 * e1[0], "%s: spectral rate, error "
	   "p=12 < 1e-3 x error p=4 (q=2p), p=24 < 1e-4 x p=4 (q=p)", law_name(law));
}

/* ---- 6. virtual work: f = −δW/δx ---------------------------------------------------- */

/* Elastic energy W = ∫ w dA_ref of a shape over the unit-sphere reference, computed here
 * independently of the library from tr B and J² of the degree-q synthesis. */
static double energy(int p, int q, int law, double C, const double *coef)
{
	shcap_sht *sht = shcap_sht_alloc(q);
	int nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht);
	size_t np = shcap_sht_npoints(sht), nc = shcap_sht_ncoef(q);
	const double *st = shcap_sht_sin_theta(sht);
	double *g = malloc(6 * np * sizeof *g), *c = malloc(nc * sizeof *c), W = 0;

	for (int a = 0; a < 3; a++) {
		shcap_sht_resize(p, coef + a * shcap_sht_ncoef(p), q, c);
		shcap_sht_synthesise_grad(sht, c, NULL, g + a * np, g + (3 + a) * np);
	}
	for (int j = 0; j < nlat; j++)
		for (int k = 0; k < nlon; k++) {
			size_t i = (size_t)j * nlon + k;
			double at[3] = { g[i], g[np + i], g[2 * np + i] };
			double ap[3] = { g[3 * np + i], g[4 * np + i], g[5 * np + i] };
			double gtt = at[0] * at[0] + at[1] * at[1] + at[2] * at[2];
			double gpp = ap[0] * ap[0] + ap[1] * ap[1] + ap[2] * ap[2];
			double gtp = at[0] * ap[0] + at[1] * ap[1] + at[2] * ap[2];
			double s2 = st[j] * st[j], trB = gtt + gpp / s2;
			double J2 = (gtt * gpp - gtp * gtp) / s2, w;
			if (law == SHCAP_LAW_SKALAK) {
				double I1 = trB - 2, I2 = J2 - 1;
				w = 0.25 * (I1 * I1 + 2 * I1 - 2 * I2 + C * I2 * I2);
			} else {
				w = 0.5 * (trB + 1 / J2 - 3);
			}
			W += shcap_sht_area_weight(sht, j) * w; /* dA_ref/dΩ = 1 */
		}
	free(g), free(c);
	shcap_sht_free(sht);
	return W;
}

/* Rough random shape (as in the balance check), random variation δx of degrees 1..p:
 * dW/dε by central differences of the independently computed energy against the work of
 * the load; both sides are quadratures on the degree-q grid, so they agree to the accuracy
 * with which q resolves the integrands, and the FD error is ~h² ~ 1e-8 relative. */
static void check_virtual_work(int p, int law, double C)
{
	static const double tol[3] = { 3e-3, 3e-4, 1e-5 }; /* above the observed at p = 8 */
	size_t nc = shcap_sht_ncoef(p);
	double *ref, *x0, *dx, *xp = malloc(3 * nc * sizeof *xp), *xm = malloc(3 * nc * sizeof *xm);
	double rel[3], h = 1e-4;

	seed(6);
	ref = random_shape(p, 0), x0 = random_shape(p, 0.1), dx = random_shape(p, 0.1);

	/* the variation: a random perturbation of the unit sphere, minus the sphere */
	for (size_t i = 0; i < 3 * nc; i++)
		dx[i] -= ref[i];
	for (size_t i = 0; i < 3 * nc; i++)
		xp[i] = x0[i] + h * dx[i], xm[i] = x0[i] - h * dx[i];
	for (int r = 0; r < 3; r++) {
		int q = (r + 2) * p, nlat;
		shcap_membrane *m = shcap_membrane_alloc(p, q, ref, law, C);
		shcap_sht *sht = shcap_sht_alloc(q);
		size_t np = shcap_membrane_npoints(m), nq = shcap_sht_ncoef(q), nlon;
		double *f = malloc(4 * np * sizeof *f), *dS = f + 3 * np, *v = malloc(3 * np * sizeof *v);
		double *c = malloc(nq * sizeof *c), work = 0, dW;

		nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht);
		dW = (energy(p, q, law, C, xp) - energy(p, q, law, C, xm)) / (2 * h);
		shcap_membrane_load(m, x0, f, dS);
		for (int a = 0; a < 3; a++) {
			shcap_sht_resize(p, dx + a * nc, q, c);
			shcap_sht_synthesise(sht, c, v + a * np);
		}
		for (int j = 0; j < nlat; j++)
			for (size_t k = 0; k < nlon; k++) {
				size_t i = (size_t)j * nlon + k;
				double fv = f[i] * v[i] + f[np + i] * v[np + i] + f[2 * np + i] * v[2 * np + i];
				work += shcap_sht_area_weight(sht, j) * fv * dS[i];
			}
		rel[r] = fabs(-work - dW) / fabs(dW);
		ok_rel(-work, dW, tol[r], "%s p=%d q=%d: virtual work, f = -dW/dx: -int f.dx dS = "
		       "dW/de (central difference, h=1e-4, W=%.4f) to %.0e relative", law_name(law),
		       p, q, energy(p, q, law, C, x0), tol[r]);
		free(f), free(v), free(c);
		shcap_sht_free(sht);
		shcap_membrane_free(m);
	}
	ok(rel[1] < rel[0] && rel[2] < rel[1], "%s p=%d: virtual-work mismatch decreases with "
	   "q = 2p, 3p, 4p", law_name(law), p);
	free(ref), free(x0), free(dx), free(xp), free(xm);
}

/* ---- errors ----------------------------------------------------------------------- */

static void check_errors(void)
{
	struct affine I = scaling(1, 1, 1), mirror = scaling(1, -1, 1);
	double *ref = shape_coef(8, affine_fn, &I), *inv = shape_coef(8, affine_fn, &mirror);
	double *fl = calloc(3 * shcap_sht_ncoef(8), sizeof *fl), *f;
	shcap_membrane *m;
	size_t np;
	int st;

	ok(!shcap_membrane_alloc(8, 7, ref, SHCAP_LAW_NEOHOOKEAN, 0) && *shcap_errmsg(),
	   "alloc refuses q < p with a message (%s)", shcap_errmsg());
	ok(!shcap_membrane_alloc(8, 16, ref, 7, 0), "alloc refuses an unknown law (%s)",
	   shcap_errmsg());
	ok(!shcap_membrane_alloc(8, 16, ref, SHCAP_LAW_SKALAK, -1),
	   "alloc refuses Skalak C <= -1/2 (%s)", shcap_errmsg());
	ok(!shcap_membrane_alloc(8, 16, inv, SHCAP_LAW_NEOHOOKEAN, 0),
	   "alloc refuses an inside-out (mirrored) reference (%s)", shcap_errmsg());
	m = shcap_membrane_alloc(8, 16, ref, SHCAP_LAW_NEOHOOKEAN, 0);
	np = shcap_membrane_npoints(m);
	f = malloc(3 * np * sizeof *f);
	st = shcap_membrane_load(m, fl, f, NULL);
	ok(st == SHCAP_ENUMERIC, "load of a collapsed surface (x = 0) returns SHCAP_ENUMERIC (%s)",
	   shcap_errmsg());
	shcap_membrane_free(NULL);
	ok(1, "shcap_membrane_free(NULL) is safe");
	ok(shcap_membrane_degree(m) == 8 && shcap_membrane_fine_degree(m) == 16 &&
	   np == 17 * 34, "degree 8, fine degree 16, 17 x 34 nodes");
	free(f), free(ref), free(inv), free(fl);
	shcap_membrane_free(m);
}

int main(void)
{
	static const int qs[2] = { 16, 8 };

	for (int r = 0; r < 2; r++) {
		check_inflated(8, qs[r], SHCAP_LAW_NEOHOOKEAN, 0, 1.1);
		check_inflated(8, qs[r], SHCAP_LAW_NEOHOOKEAN, 0, 0.9);
		check_inflated(8, qs[r], SHCAP_LAW_SKALAK, 1, 1.1);
		check_inflated(8, qs[r], SHCAP_LAW_SKALAK, 10, 0.9);
	}
	check_balance(8, SHCAP_LAW_NEOHOOKEAN, 0);
	check_balance(8, SHCAP_LAW_SKALAK, 1);
	for (int r = 0; r < 2; r++) {
		check_rigid(8, qs[r], SHCAP_LAW_NEOHOOKEAN, 0);
		check_rigid(8, qs[r], SHCAP_LAW_SKALAK, 10);
	}
	for (int r = 0; r < 2; r++) {
		check_principal(8, qs[r], SHCAP_LAW_NEOHOOKEAN, 0);
		check_principal(8, qs[r], SHCAP_LAW_SKALAK, 1);
		check_principal(8, qs[r], SHCAP_LAW_SKALAK, 10);
	}
	check_virtual_work(8, SHCAP_LAW_NEOHOOKEAN, 0);
	check_virtual_work(8, SHCAP_LAW_SKALAK, 1);
	check_convergence(SHCAP_LAW_NEOHOOKEAN, 0);
	check_convergence(SHCAP_LAW_SKALAK, 1);
	check_errors();
	return done_testing();
}
