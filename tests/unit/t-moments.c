/* Moments of analytic shapes (DESIGN §7): spheres and rotated, translated ellipsoids,
 * whose positions are degree-1 fields and so exact in the basis. Volume, centre of mass,
 * velocity and the linear-load dipole are exact at q = 2p (band-limited integrands); the
 * area converges spectrally and is checked at a converged q against the exact
 * elliptic-integral formula; D̂ checks the refined extremum of |x − x_c| off the grid and
 * at a pole. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <gsl/gsl_math.h>
#include <gsl/gsl_sf_ellint.h>

#include "h5io.h"
#include "membrane.h"
#include "mesh.h"
#include "moments.h"
#include "run.h"
#include "sht.h"
#include "status.h"
#include "scratch.h"
#include "tap.h"
#include "meshes.h"

/* A shape x = c + R diag(a) ŷ (R a rotation), velocity u = U0 + Ω × x + E x. */
struct shape { double a[3], R[3][3], c[3]; };

static void rotation(double R[3][3], double alpha, double beta, double gamma_)
{
	/* R = Rz(alpha) Ry(beta) Rz(gamma) */
	double ca = cos(alpha), sa = sin(alpha), cb = cos(beta), sb = sin(beta);
	double cg = cos(gamma_), sg = sin(gamma_);
	double Rz1[3][3] = { { ca, -sa, 0 }, { sa, ca, 0 }, { 0, 0, 1 } };
	double Ry[3][3] = { { cb, 0, sb }, { 0, 1, 0 }, { -sb, 0, cb } };
	double Rz2[3][3] = { { cg, -sg, 0 }, { sg, cg, 0 }, { 0, 0, 1 } }, T[3][3];

	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			T[i][j] = 0;
			for (int k = 0; k < 3; k++)
				T[i][j] += Ry[i][k] * Rz2[k][j];
		}
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			R[i][j] = 0;
			for (int k = 0; k < 3; k++)
				R[i][j] += Rz1[i][k] * T[k][j];
		}
}

static void shape_at(const struct shape *s, const double y[3], double x[3])
{
	for (int i = 0; i < 3; i++) {
		x[i] = s->c[i];
		for (int j = 0; j < 3; j++)
			x[i] += s->R[i][j] * s->a[j] * y[j];
	}
}

/* Coefficients (3 x (p+1)^2) of a vector field given pointwise on the unit sphere,
 * by analysis of its values on the degree-p grid (exact for band-limited fields). */
typedef void field_fn(const void *ctx, const double y[3], double v[3]);

static void analyse_field(int p, field_fn *fn, const void *ctx, double *coef)
{
	shcap_sht *sht = shcap_sht_alloc(p);
	size_t np = shcap_sht_npoints(sht), nc = shcap_sht_ncoef(p);
	int nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht);
	const double *ct = shcap_sht_cos_theta(sht), *st = shcap_sht_sin_theta(sht);
	double *g = malloc(3 * np * sizeof *g);

	for (int j = 0; j < nlat; j++)
		for (int k = 0; k < nlon; k++) {
			double ph = shcap_sht_phi(sht, k), y[3] = { st[j] * cos(ph), st[j] * sin(ph), ct[j] };
			double v[3];
			fn(ctx, y, v);
			for (int c = 0; c < 3; c++)
				g[c * np + (size_t)j * nlon + k] = v[c];
		}
	for (int c = 0; c < 3; c++)
		shcap_sht_analyse(sht, g + c * np, coef + c * nc);
	free(g);
	shcap_sht_free(sht);
}

static void shape_fn(const void *ctx, const double y[3], double v[3])
{
	shape_at(ctx, y, v);
}

struct flow { const struct shape *s; double U0[3], Om[3], E[3][3]; };

static void flow_at(const struct flow *fl, const double x[3], double u[3])
{
	u[0] = fl->U0[0] + fl->Om[1] * x[2] - fl->Om[2] * x[1];
	u[1] = fl->U0[1] + fl->Om[2] * x[0] - fl->Om[0] * x[2];
	u[2] = fl->U0[2] + fl->Om[0] * x[1] - fl->Om[1] * x[0];
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			u[i] += fl->E[i][j] * x[j];
}

static void flow_fn(const void *ctx, const double y[3], double u[3])
{
	const struct flow *fl = ctx;
	double x[3];

	shape_at(fl->s, y, x);
	flow_at(fl, x, u);
}

/* Exact area of an ellipsoid (semi-axes in any order), Legendre's formula. */
static double ellipsoid_area(const double s[3])
{
	double a = fmax(s[0], fmax(s[1], s[2])), c = fmin(s[0], fmin(s[1], s[2]));
	double b = s[0] + s[1] + s[2] - a - c, phi = acos(c / a);
	double k = sqrt(a * a * (b * b - c * c) / (b * b * (a * a - c * c)));
	double sp = sin(phi), cp = cos(phi);

	return 2 * M_PI * c * c + 2 * M_PI * a * b / sp *
	       (gsl_sf_ellint_E(phi, k, GSL_PREC_DOUBLE) * sp * sp +
	        gsl_sf_ellint_F(phi, k, GSL_PREC_DOUBLE) * cp * cp);
}

static double *coef_of(int p, const struct shape *s)
{
	double *c = malloc(3 * shcap_sht_ncoef(p) * sizeof *c);
	analyse_field(p, shape_fn, s, c);
	return c;
}

static int eval(int p, int q, const double *x, const double *u, const double *f, double ca,
                double t, double gamma, struct shcap_moments *m)
{
	shcap_moments_workspace *w = shcap_moments_alloc(p, q);
	int st = w ? shcap_moments_eval(w, t, gamma, ca, x, u, f, m) : -1;

	if (st)
		printf("# moments: %s\n", shcap_errmsg());
	shcap_moments_free(w);
	return st;
}

static void check_sphere(void)
{
	const int p = 8, q = 16;
	const double r = 0.7, H = 2.5;
	struct shape s = { { r, r, r }, { { 0 } }, { 0, H, 0 } };
	struct shcap_moments m;
	double *x;

	rotation(s.R, 0, 0, 0);
	x = coef_of(p, &s);
	ok(eval(p, q, x, NULL, NULL, 0, 0.5, 0.25, &m) == 0, "sphere: eval succeeds");
	ok_rel(m.volume, 4 * M_PI * r * r * r / 3, 1e-13, "sphere r=0.7: V = 4πr³/3");
	ok_rel(m.area, 4 * M_PI * r * r, 1e-13, "sphere r=0.7: area = 4πr²");
	ok_abs(m.centroid[0], 0, 1e-13, "sphere at (0,H,0): x_c = 0");
	ok_rel(m.centroid[1], H, 1e-13, "sphere at (0,H,0): y_c = H");
	ok_abs(m.centroid[2], 0, 1e-13, "sphere at (0,H,0): z_c = 0");
	ok_rel(m.surface_centroid[1], H, 1e-13, "sphere: surface centroid y = H");
	ok_abs(m.d_hat, 0, 1e-13, "sphere: D̂ = 0");
	ok_abs(m.d_taylor, 0, 1e-10, "sphere: Taylor D = 0");
	ok_rel(m.l_max, r, 1e-13, "sphere: L'max = r");
	ok(isnan(m.velocity[0]) && isnan(m.stresslet[1][1]) && isnan(m.dN),
	   "sphere: velocity, stresslet, dN are NaN without u and f");
	ok(m.t == 0.5 && m.gamma == 0.25, "sphere: t and gamma passed through");
	free(x);
}

static void check_translated_sphere(void)
{
	const int p = 6, q = 12;
	struct shape s = { { 1, 1, 1 }, { { 0 } }, { 1.3, -40.4, 22.2 } };
	struct shcap_moments m;
	double *x;

	rotation(s.R, 0.3, 1.1, -0.7);
	x = coef_of(p, &s);
	eval(p, q, x, NULL, NULL, 0, 0, 1, &m);
	for (int i = 0; i < 3; i++) {
		ok_abs(m.centroid[i], s.c[i], 1e-12, "sphere translated to (1.3,-40.4,22.2): x_c[%d]", i);
		ok_abs(m.surface_centroid[i], s.c[i], 1e-12,
		       "translated sphere: surface centroid[%d]", i);
	}
	ok_rel(m.volume, 4 * M_PI / 3, 1e-12, "translated sphere: volume unchanged");
	free(x);
}

static void check_ellipsoid_shear_plane(void)
{
	/* tilted by alpha in the shear plane: Taylor D and inclination exact */
	const int p = 4;
	const double A = 1.3, B = 1.0, C = 0.8, alpha = 0.4;
	struct shape s = { { A, B, C }, { { 0 } }, { 0.2, 3, -0.1 } };
	struct shcap_moments m;
	double *x;

	rotation(s.R, alpha, 0, 0);
	x = coef_of(p, &s);
	eval(p, 2 * p, x, NULL, NULL, 0, 0, 1, &m);
	ok_rel(m.volume, 4 * M_PI * A * B * C / 3, 1e-13, "ellipsoid 1.3,1,0.8: V = 4πABC/3");
	for (int i = 0; i < 3; i++)
		ok_abs(m.centroid[i], s.c[i], 1e-13, "ellipsoid: x_c[%d] = centre", i);
	ok_rel(m.d_hat, (A - C) / (A + C), 1e-10, "ellipsoid: D̂ = (A-C)/(A+C)");
	ok_rel(m.l_max, A, 1e-12, "ellipsoid: L'max = A (off the grid)");
	ok_rel(m.l_min, C, 1e-12, "ellipsoid: L'min = C (at a pole)");
	ok_rel(m.d_taylor, (A - B) / (A + B), 1e-12, "ellipsoid tilted in x-y: D = (A-B)/(A+B)");
	ok_rel(m.taylor_l, A, 1e-12, "ellipsoid: equivalent-ellipse L = A");
	ok_rel(m.taylor_b, B, 1e-12, "ellipsoid: equivalent-ellipse B = B");
	ok_rel(m.inclination, alpha, 1e-12, "ellipsoid: inclination = tilt 0.4");
	free(x);
	/* area converges spectrally in q: the exact value from elliptic integrals */
	x = coef_of(p, &s);
	eval(p, 24, x, NULL, NULL, 0, 0, 1, &m);
	printf("# area at q=24: rel error %.3g\n", fabs(m.area / ellipsoid_area(s.a) - 1));
	eval(p, 32, x, NULL, NULL, 0, 0, 1, &m);
	ok_rel(m.area, ellipsoid_area(s.a), 1e-13, "ellipsoid: area (q=32) = Legendre's formula");
	for (int i = 0; i < 3; i++)
		ok_abs(m.surface_centroid[i], s.c[i], 1e-12, "ellipsoid: surface centroid[%d]", i);
	free(x);
}

static void check_ellipsoid_general(void)
{
	/* generic orientation: both extrema off the grid and off the poles; and the
	 * principal axes along the coordinate axes with the longest one at a pole */
	const int p = 6;
	struct shape s = { { 0.9, 1.45, 0.7 }, { { 0 } }, { -0.3, 1.7, 0.5 } };
	struct shape t = { { 0.9, 0.8, 1.4 }, { { 0 } }, { 0, 2, 0 } };
	struct shcap_moments m;
	double *x;

	rotation(s.R, 0.7, 1.2, 2.1);
	x = coef_of(p, &s);
	eval(p, 2 * p, x, NULL, NULL, 0, 0, 1, &m);
	ok_rel(m.d_hat, (1.45 - 0.7) / (1.45 + 0.7), 1e-10, "rotated ellipsoid: D̂ = (A-C)/(A+C)");
	ok_rel(m.volume, 4 * M_PI * 0.9 * 1.45 * 0.7 / 3, 1e-13, "rotated ellipsoid: V");
	ok_rel(m.area, ellipsoid_area(s.a), 1e-8, "rotated ellipsoid: area at q=12 within 1e-8 (spectral)");
	free(x);
	rotation(t.R, 0, 0, 0);
	x = coef_of(p, &t);
	eval(p, 2 * p, x, NULL, NULL, 0, 0, 1, &m);
	ok_rel(m.l_max, 1.4, 1e-12, "ellipsoid with long axis on z: L'max found at the pole");
	ok_rel(m.d_hat, (1.4 - 0.8) / (1.4 + 0.8), 1e-10, "ellipsoid long axis z: D̂");
	ok_rel(m.d_taylor, (0.9 - 0.8) / (0.9 + 0.8), 1e-12, "ellipsoid long axis z: D in x-y");
	free(x);
}

/* x = d + F X per coefficient: an affine map of the shape X (3 x ncoef(p)). */
static void affine(int p, const double F[3][3], const double d[3], const double *X, double *x)
{
	size_t nc = shcap_sht_ncoef(p);

	for (size_t i = 0; i < nc; i++)
		for (int a = 0; a < 3; a++) {
			x[a * nc + i] = (i == 0 ? d[a] * sqrt(4 * M_PI) : 0); /* Y_00 = 1/sqrt(4 pi) */
			for (int b = 0; b < 3; b++)
				x[a * nc + i] += F[a][b] * X[b * nc + i];
		}
}

/* d_rest and the stretches against the rest shape: exact for an affine deformation of
 * any rest shape (a rotated ellipsoid; the red cell), 0 at rest and for rigid motions,
 * D̂ itself for a sphere deformed affinely, NaN without a reference. */
static void check_rest_deformation(void)
{
	const int p = 8, q = 16;
	const double s[3] = { 1.3, 1.0, 0.8 }, d[3] = { 0.4, 2.1, -0.3 }, zero[3] = { 0 };
	struct shape ref = { { 1.2, 0.7, 0.9 }, { { 0 } }, { 0.2, 1.5, -0.1 } };
	struct shape sph = { { 1, 1, 1 }, { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } }, { 0, 2, 0 } };
	double Q[3][3], P[3][3], F[3][3], *X, *S, *x = malloc(3 * shcap_sht_ncoef(p) * sizeof *x);
	shcap_moments_workspace *w = shcap_moments_alloc(p, q);
	struct shcap_moments m;
	struct shcap_mesh_spec spec;
	shcap_mesh *rbc = NULL;

	/* F = Q diag(s) P^T: principal stretches s, a rotation on either side */
	rotation(Q, 0.4, 1.1, -0.6);
	rotation(P, -1.3, 0.5, 2.2);
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++) {
			F[a][b] = 0;
			for (int k = 0; k < 3; k++)
				F[a][b] += Q[a][k] * s[k] * P[b][k];
		}
	rotation(ref.R, 0.9, 0.3, 1.7);
	X = coef_of(p, &ref);
	shcap_moments_eval(w, 0, 1, 0, X, NULL, NULL, &m);
	ok(isnan(m.d_rest) && isnan(m.stretch_max) && isnan(m.stretch_min),
	   "no reference: d_rest and the stretches are NaN");
	ok(shcap_moments_set_reference(w, X) == 0, "rest shape: a rotated ellipsoid 1.2 : 0.7 : 0.9");
	affine(p, F, d, X, x);
	shcap_moments_eval(w, 0, 1, 0, x, NULL, NULL, &m);
	/* measured up to 2.6e-15: the least-squares fit is exact for an affine map, with
	 * any quadrature, so round-off alone */
	ok_rel(m.stretch_max, 1.3, 1e-13, "affine map of an ellipsoid: largest stretch 1.3");
	ok_rel(m.stretch_min, 0.8, 1e-13, "affine map of an ellipsoid: smallest stretch 0.8");
	ok_rel(m.d_rest, 0.5 / 2.1, 1e-13, "d_rest = (1.3 - 0.8)/(1.3 + 0.8)");
	affine(p, Q, d, X, x); /* a rigid motion of the rest shape */
	shcap_moments_eval(w, 0, 1, 0, x, NULL, NULL, &m);
	ok_abs(m.d_rest, 0, 1e-14, "rotated and translated rest shape: d_rest = 0");
	ok_rel(m.stretch_max, 1, 1e-14, "and the stretches 1");
	/* a sphere: d_rest is D̂ for an affine deformation (an ellipsoid of semi-axes s) */
	S = coef_of(p, &sph);
	shcap_moments_set_reference(w, S);
	affine(p, F, zero, S, x);
	shcap_moments_eval(w, 0, 1, 0, x, NULL, NULL, &m);
	/* measured 5e-15: D̂ is refined to round-off (its own tests allow 1e-10) */
	ok_rel(m.d_rest, m.d_hat, 1e-10, "sphere deformed by F: d_rest = D̂ = %.6f", m.d_hat);
	ok_rel(m.stretch_max, m.l_max, 1e-10, "and the largest stretch is L'max");
	/* the red cell at rest: D̂ measures the disc's own shape, d_rest none */
	shcap_mesh_spec_default(&spec);
	spec.p = p, spec.shape = SHCAP_MESH_RBC, spec.reference = SHCAP_MESH_REF_INITIAL;
	if (ok(shcap_mesh_build(&spec, &rbc) == 0, "red cell mesh, stress-free as it is")) {
		shcap_moments_set_reference(w, rbc->ref);
		shcap_moments_eval(w, 0, 1, 0, rbc->x0, NULL, NULL, &m);
		ok(m.d_hat > 0.8, "red cell at rest: D̂ = %.3f", m.d_hat);
		ok_abs(m.d_rest, 0, 1e-14, "red cell at rest: d_rest = 0");
		affine(p, F, d, rbc->ref, x);
		shcap_moments_eval(w, 0, 1, 0, x, NULL, NULL, &m);
		ok_rel(m.d_rest, 0.5 / 2.1, 1e-13, "red cell deformed by F: d_rest (s1 - s3)/(s1 + s3)");
	}
	ok(shcap_moments_set_reference(w, NULL) == 0, "the reference forgotten");
	shcap_moments_eval(w, 0, 1, 0, x, NULL, NULL, &m);
	ok(isnan(m.d_rest), "and d_rest NaN again");
	shcap_mesh_free(rbc);
	shcap_moments_free(w);
	free(X), free(S), free(x);
}

/* A genuinely degree-p shape: D̂ from the refined extremum bounds a dense scan from
 * above and exceeds it by no more than the scan's resolution. */
static void check_bumpy(void)
{
	const int p = 8;
	size_t nc = shcap_sht_ncoef(p);
	struct shape s = { { 1.1, 1, 0.9 }, { { 0 } }, { 0, 2, 0 } };
	struct shcap_moments m;
	double *x, smax = 0, smin = INFINITY;

	rotation(s.R, 0.3, 0.2, 0.1);
	x = coef_of(p, &s);
	srand(7);
	for (int c = 0; c < 3; c++)
		for (int n = 2; n <= p; n++)
			for (int k = -n; k <= n; k++)
				x[c * nc + shcap_sht_index(n, k)] += 0.04 * (2.0 * rand() / RAND_MAX - 1) / n;
	eval(p, 2 * p, x, NULL, NULL, 0, 0, 1, &m);
	for (int i = 0; i < 400; i++)
		for (int k = 0; k < 800; k++) {
			double th = M_PI * (i + 0.5) / 400, ph = 2 * M_PI * k / 800, d = 0;
			for (int c = 0; c < 3; c++) {
				double v = shcap_sht_eval(p, x + c * nc, th, ph) - m.centroid[c];
				d += v * v;
			}
			smax = fmax(smax, sqrt(d));
			smin = fmin(smin, sqrt(d));
		}
	ok(m.l_max >= smax - 1e-14 && m.l_max - smax < 1e-4,
	   "random degree-8 shape: L'max %.15f >= dense-scan max %.15f, within 1e-4", m.l_max, smax);
	ok(m.l_min <= smin + 1e-14 && smin - m.l_min < 1e-4,
	   "random degree-8 shape: L'min %.15f <= dense-scan min %.15f, within 1e-4", m.l_min, smin);
	/* exact quadrature: q = 2p and q = 4p agree for V and x_c */
	{
		struct shcap_moments m4;
		eval(p, 4 * p, x, NULL, NULL, 0, 0, 1, &m4);
		ok_rel(m.volume, m4.volume, 1e-13, "random shape: V exact at q=2p (agrees with q=4p)");
		ok_rel(m.centroid[1], m4.centroid[1], 1e-13, "random shape: y_c exact at q=2p");
		ok_rel(m.d_hat, m4.d_hat, 1e-12, "random shape: D̂ independent of q");
	}
	free(x);
}

static void check_velocity(void)
{
	const int p = 4, q = 8;
	struct shape s = { { 1.2, 0.9, 0.8 }, { { 0 } }, { 0.5, 2.0, -0.3 } };
	struct flow trans = { &s, { 0.3, -0.2, 0.7 }, { 0 }, { { 0 } } };
	struct flow lin = { &s, { 0.3, -0.2, 0.7 }, { 0.1, -0.4, 0.25 },
	                    { { 0.2, 0.1, -0.3 }, { 0.1, -0.5, 0.05 }, { -0.3, 0.05, 0.3 } } };
	size_t nc = shcap_sht_ncoef(p);
	double *x, *u = malloc(3 * nc * sizeof *u), want[3];
	struct shcap_moments m;

	rotation(s.R, 0.2, 0.5, 0.9);
	x = coef_of(p, &s);
	analyse_field(p, flow_fn, &trans, u);
	eval(p, q, x, u, NULL, 0, 0, 0.6, &m);
	for (int i = 0; i < 3; i++)
		ok_abs(m.velocity[i], trans.U0[i], 1e-13, "rigid translation: U[%d] = U0", i);
	ok_abs(m.u_lat, trans.U0[1], 1e-13, "rigid translation: u_lat = U0_y");
	ok_abs(m.u_slip, 0.6 * 2.0 - 0.3, 1e-13, "u_slip = gamma y_c - U_x");
	/* U0 + Ω × x + E x (E traceless) moves the centre of mass at U0 + Ω × x_c + E x_c */
	analyse_field(p, flow_fn, &lin, u);
	eval(p, q, x, u, NULL, 0, 0, 1, &m);
	flow_at(&lin, s.c, want);
	for (int i = 0; i < 3; i++)
		ok_abs(m.velocity[i], want[i], 1e-13, "linear flow: U[%d] = u(x_c)", i);
	free(x), free(u);
}

/* Loads on the sphere of radius r about c, on the degree-q grid. */
static void check_stresslet(void)
{
	const int p = 6, q = 12;
	const double r = 1.1, tau = 0.37, ca = 0.2;
	const double L[3][3] = { { 0.3, -0.2, 0.1 }, { 0.5, -0.1, 0.4 }, { -0.25, 0.15, 0.6 } };
	struct shape s = { { r, r, r }, { { 0 } }, { 0.1, 1.8, 0.2 } };
	shcap_sht *sht = shcap_sht_alloc(q);
	size_t np = shcap_sht_npoints(sht);
	int nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht);
	const double *ct = shcap_sht_cos_theta(sht), *st = shcap_sht_sin_theta(sht);
	double *x, *fiso = malloc(6 * np * sizeof *fiso), *flin = fiso + 3 * np, maxs = 0;
	double c43 = 4 * M_PI * r * r * r * r / 3, V = 4 * M_PI * r * r * r / 3, S[3][3], tr;
	struct shcap_moments m;

	rotation(s.R, 0, 0, 0);
	x = coef_of(p, &s);
	for (int j = 0; j < nlat; j++)
		for (int k = 0; k < nlon; k++) {
			double ph = shcap_sht_phi(sht, k), n[3] = { st[j] * cos(ph), st[j] * sin(ph), ct[j] };
			size_t i = (size_t)j * nlon + k;
			for (int a = 0; a < 3; a++) {
				fiso[a * np + i] = -2 * tau * n[a] / r; /* Laplace: tension τ pulls inward */
				flin[a * np + i] = 0;
				for (int b = 0; b < 3; b++)
					flin[a * np + i] += L[a][b] * r * n[b];
			}
		}
	ok(eval(p, q, x, NULL, fiso, -1, 0, 1, &m) == SHCAP_EINVAL,
	   "load with Ca = -1 is refused (EINVAL)");
	eval(p, q, x, NULL, fiso, ca, 0, 1, &m);
	ok_rel(m.dipole[1][1], 8 * M_PI * r * r * tau / 3, 1e-13,
	       "isotropic tension: M_yy = 8πr²τ/3");
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++)
			maxs = fmax(maxs, fabs(m.stresslet[a][b]) + (a != b ? fabs(m.dipole[a][b]) : 0));
	ok_abs(maxs, 0, 1e-13, "isotropic tension: traceless stresslet S = 0, M isotropic");
	ok_abs(m.dN, 0, 1e-12, "isotropic tension: dN = 0");
	/* f = L (x − c): M = −(4π r⁴/3) L, index order f_i (x_j − x_c,j) */
	eval(p, q, x, NULL, flin, ca, 0, 1, &m);
	maxs = 0;
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++)
			maxs = fmax(maxs, fabs(m.dipole[a][b] + c43 * L[a][b]));
	ok_abs(maxs, 0, 1e-13, "linear load f = L r: M_ij = -(4πr⁴/3) L_ij");
	tr = -c43 * (L[0][0] + L[1][1] + L[2][2]) / 3;
	maxs = 0;
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++) {
			S[a][b] = -c43 * 0.5 * (L[a][b] + L[b][a]) - (a == b ? tr : 0);
			maxs = fmax(maxs, fabs(m.stresslet[a][b] - S[a][b]));
		}
	ok_abs(maxs, 0, 1e-13, "linear load: S = sym(M) - tr(M)/3 I");
	ok_rel(m.dN, -c43 * (L[0][0] - 2 * L[1][1] + L[2][2]) / (ca * V), 1e-13,
	       "linear load: dN = (M_xx - 2 M_yy + M_zz)/(Ca V)");
	free(x), free(fiso);
	shcap_sht_free(sht);
}

static void check_errors(void)
{
	shcap_moments_workspace *w = shcap_moments_alloc(8, 4);

	ok(w == NULL && strstr(shcap_errmsg(), "q = 4"), "q < p refused: %s", shcap_errmsg());
	shcap_moments_free(NULL);
	ok(1, "shcap_moments_free(NULL) is safe");
	{
		const int p = 3;
		struct shape s = { { 1, 1, -1 }, { { 0 } }, { 0, 0, 0 } }; /* inside out */
		struct shcap_moments m;
		double *x;
		rotation(s.R, 0, 0, 0);
		x = coef_of(p, &s);
		ok(eval(p, 2 * p, x, NULL, NULL, 0, 0, 1, &m) == SHCAP_ENUMERIC,
		   "inverted surface (V < 0) gives ENUMERIC");
		free(x);
	}
}

/* The strain of the velocity of write_states(..., STRAIN, ...): symmetric, traceless. */
static const double STRAIN[3][3] = { { 0.2, 0.1, 0 }, { 0.1, -0.3, 0.05 }, { 0, 0.05, 0.1 } };

/* A run of mesh m written as shcap-step lays it out (shcap(5)), in scene par: nt states
 * at t = k dt_out, k = 0 .. nt-1, translating at U0 = (0.1, 0.02, -0.03) (x = x0 + U0 t,
 * u = U0, or u = U0 + E x with a strain E) and, when stretch != 0, stretched along x by
 * the factor 1 + stretch sin t (the x coefficients of degree n >= 1 scaled), so that the
 * load changes from state to state; no /state/u unless with_u. */
static int write_states(const shcap_mesh *m, const struct shcap_run_params *par, size_t nt,
                        double stretch, const double (*E)[3], int with_u, const char *out)
{
	const double U0[3] = { 0.1, 0.02, -0.03 }, y00 = sqrt(4 * M_PI); /* Y_00 = 1/√(4π) */
	const size_t nc = m->ncoef, row[2] = { 3, nc };
	double *x = calloc(6 * nc, sizeof *x), *u = x + 3 * nc;
	shcap_h5 *f = NULL;
	int st;

	if (!x)
		return shcap_error(SHCAP_ENOMEM, "no memory");
	if ((st = shcap_h5_create(out, &f)) || (st = shcap_mesh_write(m, f)) ||
	    (st = shcap_params_write(f, par)) ||
	    (st = shcap_h5_series_create(f, "/state/t", 0, NULL, "1/gamma_max")) ||
	    (st = shcap_h5_series_create(f, "/state/x", 2, row, "a")) ||
	    (with_u && (st = shcap_h5_series_create(f, "/state/u", 2, row, "a*gamma_max"))))
		goto done;
	for (int c = 0; c < 3; c++)
		u[c * nc] = U0[c] * y00;
	for (size_t k = 0; k < nt && !st; k++) {
		double t = par->dt_out * k;
		memcpy(x, m->x0, 3 * nc * sizeof *x);
		for (size_t i = 1; i < nc; i++)
			x[i] *= 1 + stretch * sin(t);
		for (int c = 0; c < 3; c++)
			x[c * nc] += U0[c] * t * y00;
		for (int c = 0; c < 3 && E; c++) /* u = U0 + E x, coefficient by coefficient */
			for (size_t i = 0; i < nc; i++)
				u[c * nc + i] = (i == 0 ? U0[c] * y00 : 0) + E[c][0] * x[i] +
				                E[c][1] * x[nc + i] + E[c][2] * x[2 * nc + i];
		if (!(st = shcap_h5_series_append(f, "/state/t", &t, 1)) &&
		    !(st = shcap_h5_series_append(f, "/state/x", x, 3 * nc)) && with_u)
			st = shcap_h5_series_append(f, "/state/u", u, 3 * nc);
	}
	if (!st && !(st = shcap_h5_set_int(f, "/state", "complete", 1, NULL)))
		st = shcap_h5_commit(f);
	f = NULL;
done:
	shcap_h5_abort(f);
	free(x);
	return st;
}

static struct shcap_run_params steady_scene(const shcap_mesh *m, int law, double skalak_c)
{
	return (struct shcap_run_params){
		.scene = { .ca = 0.15, .omega = 0, .wall = 1, .law = law, .skalak_c = skalak_c, .lambda = 1 },
		.height = m->height, .t_end = 2, .dt_out = 0.5, .tol = 1e-5,
		.method = SHCAP_METHOD_IMEX4, .limits = { 1e-2, 1e-3, 1e-9 }, .contact_gap = 1e-3 };
}

/* Helper for tests/t0400-moments.sh, not a test: "t-moments --write-run MESH OUT" writes
 * OUT, a run of the mesh's initial shape translating rigidly (write_states, t = 0, 0.5,
 * ..., 2) in steady shear, Ca 0.15, neo-Hookean, lambda 1; "--write-strain-run" the
 * same stretched (0.1) with the velocity U0 + E x, E = STRAIN. */
static int write_run(const char *meshfile, const char *out, int strain)
{
	shcap_h5 *in = NULL;
	shcap_mesh *m = NULL;
	int st;

	if (!(st = shcap_h5_open(meshfile, &in)) && !(st = shcap_mesh_read(in, &m))) {
		struct shcap_run_params par = steady_scene(m, SHCAP_LAW_NEOHOOKEAN, 0);
		st = write_states(m, &par, 5, strain ? 0.1 : 0, strain ? STRAIN : NULL, 1, out);
	}
	if (st)
		fprintf(stderr, "t-moments: %s\n", shcap_errmsg());
	shcap_h5_close(in);
	shcap_mesh_free(m);
	return st ? 1 : 0;
}

/* ---- a whole file through the library (shcap_moments_source_read, _measure, _write) ---- */


/* The moments of state i of f, read and evaluated one by one with one set of handles:
 * what shcap_moments_measure() must reproduce. */
static int measure_by_hand(shcap_h5 *f, const struct shcap_moments_source *src,
                           struct shcap_moments *res)
{
	const shcap_mesh *m = src->mesh;
	const struct shcap_scene *sc = &src->par.scene;
	shcap_moments_workspace *w = shcap_moments_alloc(m->p, m->q);
	shcap_membrane *mb = shcap_membrane_alloc(m->p, m->q, m->ref, sc->law, sc->skalak_c);

	shcap_moments_set_reference(w, m->ref);
	double *x = malloc(6 * m->ncoef * sizeof *x), *u = x + 3 * m->ncoef, t;
	double *load = malloc(3 * shcap_membrane_npoints(mb) * sizeof *load);
	int st = 0;

	for (size_t i = 0; i < src->nt && !st; i++)
		if (!(st = shcap_state_read(f, m->ncoef, i, &t, x, src->has_u ? u : NULL, NULL)) &&
		    !(st = shcap_membrane_load(mb, x, load, NULL)))
			st = shcap_moments_eval_lambda(w, t, shcap_scene_shear(sc, t), sc->ca, sc->lambda,
			                               x, src->has_u ? u : NULL, load, &res[i]);
	shcap_moments_free(w);
	shcap_membrane_free(mb);
	free(x), free(load);
	return st;
}

/* Bitwise equality of n results (NaN included). */
static int same_moments(const struct shcap_moments *a, const struct shcap_moments *b, size_t n)
{
	return !memcmp(a, b, n * sizeof *a);
}

static void check_whole_run(void)
{
	/* 150 states: more than the 64 read at a time, so the chunks are exercised */
	const size_t nt = 150;
	shcap_mesh *m = ellipsoid_mesh(6);
	struct shcap_run_params par = steady_scene(m, SHCAP_LAW_SKALAK, 1.5);
	char *run = scratch_name("t-moments", "run"), *out = scratch_name("t-moments", "out");
	struct shcap_moments_source src;
	struct shcap_moments *res = calloc(3 * nt, sizeof *res), *ref = res + nt, *one = ref + nt;
	shcap_h5 *f = NULL, *g = NULL;
	double *back = malloc(9 * nt * sizeof *back);
	size_t dims[3] = { nt, 3, 3 };
	char *source = NULL;
	long qdeg = 0;
	int st;

	par.dt_out = 0.05;
	st = write_states(m, &par, nt, 0.1, NULL, 1, run);
	st = st ? st : shcap_h5_open(run, &f);
	st = st ? st : shcap_moments_source_read(f, &src);
	ok(!st, "a Skalak run of 150 states: source read (%s)", st ? shcap_errmsg() : "ok");
	if (st)
		goto done;
	ok(src.has_scene && src.has_state && src.has_u && src.nt == nt && src.mesh->p == 6,
	   "source: scene, state and velocity found, 150 states, degree 6");
	ok(!shcap_moments_measure(f, &src, res), "shcap_moments_measure of the whole run");
	ok(!measure_by_hand(f, &src, ref) && same_moments(res, ref, nt),
	   "whole run equals the states read and measured one by one, bit for bit");
	ok(res[nt - 1].t == par.dt_out * (nt - 1) && fabs(res[40].dN) > 1e-3 &&
	   isfinite(res[nt - 1].velocity[0]),
	   "the last state is measured, the load is not trivial (|dN| %.3g), velocity finite",
	   res[40].dN);
#ifdef _OPENMP
	{
		int nthr = omp_get_max_threads();
		omp_set_num_threads(1);
		st = shcap_moments_measure(f, &src, one);
		omp_set_num_threads(3);
		st = st ? st : shcap_moments_measure(f, &src, ref);
		omp_set_num_threads(nthr);
		ok(!st && same_moments(res, one, nt) && same_moments(res, ref, nt),
		   "the same, bit for bit, on 1, 3 and %d threads", nthr);
	}
#endif

	/* /moments written and read back */
	st = shcap_h5_create(out, &g);
	st = st ? st : shcap_moments_write(f, &src, res, 0, g);
	st = st ? st : shcap_h5_commit(g);
	g = NULL;
	st = st ? st : shcap_h5_open(out, &g);
	ok(!st, "shcap_moments_write, committed (%s)", st ? shcap_errmsg() : "ok");
	if (st)
		goto done;
	st = shcap_h5_read_doubles(g, "/moments/stresslet", 3, dims, back);
	for (size_t i = 0; i < nt && !st; i++)
		st = memcmp(back + 9 * i, res[i].stresslet, sizeof res[i].stresslet) != 0;
	ok(!st, "/moments/stresslet [150][3][3] holds the measured stresslets");
	st = shcap_h5_read_doubles(g, "/moments/d_hat", 1, dims, back);
	for (size_t i = 0; i < nt && !st; i++)
		st = back[i] != res[i].d_hat;
	ok(!st, "/moments/d_hat [150] holds the measured D^");
	ok(shcap_h5_has(g, "/mesh") && shcap_h5_has(g, "/scene") && !shcap_h5_has(g, "/state") &&
	   shcap_h5_has(g, "/moments/velocity") && shcap_h5_has(g, "/moments/dN"),
	   "written: /mesh and /scene carried, /state dropped, velocity and dN present");
	ok(!shcap_h5_get_string(g, "/moments", "source", &source) && !strcmp(source, "state") &&
	   !shcap_h5_get_int(g, "/moments", "quadrature_degree", &qdeg) && qdeg == src.mesh->q,
	   "/moments@source = state, @quadrature_degree = q");
	shcap_h5_close(g);
	g = NULL;

	/* defence in depth: a law the membrane refuses, whatever the scene reader let through */
	src.par.scene.skalak_c = -1;
	st = shcap_moments_measure(f, &src, one);
	ok(st == SHCAP_EINVAL && strstr(shcap_errmsg(), "Skalak C = -1"),
	   "Skalak C = -1: EINVAL, no crash (%s)", shcap_errmsg());
	shcap_moments_source_free(&src);
	shcap_moments_source_free(&src);
	ok(src.mesh == NULL, "shcap_moments_source_free twice is safe");
done:
	shcap_h5_close(f);
	shcap_h5_close(g);
	if (run)
		remove(run);
	if (out)
		remove(out);
	free(run), free(out), free(res), free(back), free(source);
	shcap_mesh_free(m);
}

/* A bare mesh: its initial state once at t = 0; a run without /state/u: no velocity. */
static void check_mesh_and_no_velocity(void)
{
	shcap_mesh *m = ellipsoid_mesh(4);
	struct shcap_run_params par = steady_scene(m, SHCAP_LAW_NEOHOOKEAN, 0);
	char *path = scratch_name("t-moments", "mesh");
	struct shcap_moments_source src;
	struct shcap_moments res[3];
	shcap_h5 *f = NULL;
	int st;

	if (!(st = shcap_h5_create(path, &f)) && !(st = shcap_mesh_write(m, f)))
		st = shcap_h5_commit(f);
	else
		shcap_h5_abort(f);
	st = st ? st : shcap_h5_open(path, &f);
	st = st ? st : shcap_moments_source_read(f, &src);
	st = st ? st : shcap_moments_measure(f, &src, res);
	ok(!st && src.nt == 1 && !src.has_state && !src.has_scene && res[0].t == 0,
	   "mesh file: one state at t = 0, no scene (%s)", st ? shcap_errmsg() : "ok");
	if (!st)
		ok_rel(res[0].volume, 4 * M_PI * 1.2 * 1.0 * 0.9 / 3, 1e-12,
		       "mesh file: the volume of its ellipsoid 1.2 x 1 x 0.9");
	ok(!st && isnan(res[0].dN) && isnan(res[0].velocity[1]) &&
	   !shcap_moments_available(&src, &shcap_moments_quantities[9]) &&
	   shcap_moments_available(&src, &shcap_moments_quantities[0]),
	   "mesh file: no load, no velocity; %s not available, %s available",
	   shcap_moments_quantities[9].name, shcap_moments_quantities[0].name);
	shcap_moments_source_free(&src);
	shcap_h5_close(f);
	f = NULL;

	st = write_states(m, &par, 3, 0, NULL, 0, path);
	st = st ? st : shcap_h5_open(path, &f);
	st = st ? st : shcap_moments_source_read(f, &src);
	st = st ? st : shcap_moments_measure(f, &src, res);
	ok(!st && src.has_state && !src.has_u && src.nt == 3 && isnan(res[2].velocity[0]) &&
	   isfinite(res[2].dN), "run without /state/u: 3 states, velocity NaN, dN finite");
	shcap_moments_source_free(&src);
	shcap_h5_close(f);
	f = NULL;

	/* with a viscosity contrast the stresslet's double layer needs the velocity */
	par.scene.lambda = 5;
	st = write_states(m, &par, 3, 0.1, NULL, 0, path);
	st = st ? st : shcap_h5_open(path, &f);
	st = st ? st : shcap_moments_source_read(f, &src);
	st = st ? st : shcap_moments_measure(f, &src, res);
	ok(!st && src.par.scene.lambda == 5 && isnan(res[2].dN) && isnan(res[2].stresslet[0][1]) &&
	   isfinite(res[2].dipole[0][0]) && isfinite(res[2].d_hat) &&
	   !shcap_moments_available(&src, &shcap_moments_quantities[9]) &&
	   !shcap_moments_available(&src, &shcap_moments_quantities[10]),
	   "lambda 5 without /state/u: %s and %s NaN and not available, the dipole finite",
	   shcap_moments_quantities[9].name, shcap_moments_quantities[10].name);
	shcap_moments_source_free(&src);
	shcap_h5_close(f);
	remove(path);
	free(path);
	shcap_mesh_free(m);
}

/* Two runs of the same states, the velocity U0 + E x (E = STRAIN), lambda 1 and 5: by the
 * divergence theorem W = ∫ (u n + n u) dS = 2 V E for any shape, so the stresslet of the
 * second exceeds the first's by −Ca (1 − λ) 2 V E = 8 Ca V E and dN by
 * 8 (E_xx − 2 E_yy + E_zz); the file records lambda and the terms. */
static void check_lambda_run(void)
{
	const size_t nt = 10;
	shcap_mesh *m = ellipsoid_mesh(6);
	struct shcap_run_params par = steady_scene(m, SHCAP_LAW_NEOHOOKEAN, 0);
	char *run[2] = { scratch_name("t-moments", "run1"), scratch_name("t-moments", "run5") };
	char *out = scratch_name("t-moments", "out5"), *terms = NULL, *def = NULL;
	struct shcap_moments *res = calloc(3 * nt, sizeof *res), *r5 = res + nt, *ref = r5 + nt;
	struct shcap_moments_source src[2];
	shcap_h5 *f[2] = { NULL, NULL }, *g = NULL;
	double dS = 0, ddN = 0, lam = 0, s = 0, sN = 0;
	int st = 0;

	par.dt_out = 0.3;
	for (int k = 0; k < 2 && !st; k++) {
		par.scene.lambda = k ? 5 : 1;
		st = write_states(m, &par, nt, 0.1, STRAIN, 1, run[k]);
		st = st ? st : shcap_h5_open(run[k], &f[k]);
		st = st ? st : shcap_moments_source_read(f[k], &src[k]);
		st = st ? st : shcap_moments_measure(f[k], &src[k], k ? r5 : res);
	}
	ok(!st, "lambda 1 and 5 runs with a straining velocity measured (%s)",
	   st ? shcap_errmsg() : "ok");
	if (st)
		goto done;
	ok(!measure_by_hand(f[1], &src[1], ref) && same_moments(r5, ref, nt),
	   "lambda 5: the whole run equals the states measured one by one, bit for bit");
	for (size_t i = 0; i < nt; i++) {
		double c = 8 * par.scene.ca * res[i].volume;
		for (int a = 0; a < 3; a++)
			for (int b = 0; b < 3; b++)
				dS = fmax(dS, fabs(r5[i].stresslet[a][b] - res[i].stresslet[a][b] -
				                   c * STRAIN[a][b]));
		ddN = fmax(ddN, fabs(r5[i].dN - res[i].dN -
		                     8 * (STRAIN[0][0] - 2 * STRAIN[1][1] + STRAIN[2][2])));
		s = fmax(s, fabs(r5[i].stresslet[0][0]));
		sN = fmax(sN, fabs(r5[i].dN));
	}
	/* exact quadrature (q >= 3p/2): round-off, achieved 1e-15 relative to the largest
	 * value */
	ok(dS < 5e-15 * s && ddN < 5e-15 * sN && fabs(res[0].stresslet[0][0]) > 1e-3,
	   "lambda 5 - lambda 1: stresslet + 8 Ca V E (%.1e of |S|), dN + 8 (E_xx - 2 E_yy + "
	   "E_zz) (%.1e of |dN|), the load's stresslet not trivial", dS / s, ddN / sN);

	st = shcap_h5_create(out, &g);
	st = st ? st : shcap_moments_write(f[1], &src[1], r5, 0, g);
	st = st ? st : shcap_h5_commit(g);
	g = NULL;
	st = st ? st : shcap_h5_open(out, &g);
	st = st ? st : shcap_h5_get_double(g, "/moments", "lambda", &lam);
	st = st ? st : shcap_h5_get_string(g, "/moments", "stresslet_terms", &terms);
	st = st ? st : shcap_h5_get_string(g, "/moments/stresslet", "definition", &def);
	ok(!st && lam == 5 && !strcmp(terms, "load-dipole double-layer") && strstr(def, "W_ij"),
	   "/moments@lambda = 5, @stresslet_terms = \"%s\", the definition names W",
	   terms ? terms : "?");
done:
	for (int k = 0; k < 2; k++) {
		shcap_moments_source_free(&src[k]);
		shcap_h5_close(f[k]);
		remove(run[k]);
		free(run[k]);
	}
	shcap_h5_close(g);
	remove(out);
	free(out), free(terms), free(def), free(res);
	shcap_mesh_free(m);
}

/* The suspension's totals (shcap_moments_total) of three bodies with made-up moments:
 * the stresslet and volume are sums, dN the volume-weighted mean (exact sums of a few
 * doubles: 1e-15), the relative position only for a pair, the gap as stored; one body
 * has no totals, a pair no gap without /state/gap. */
static void check_totals(void)
{
	struct shcap_moments res[6] = { { 0 } };
	struct shcap_moments_source src = { 0 };
	struct shcap_moments_total tot;
	double gap[2] = { 0.5, 0.25 }, pairs[4] = { 1, 2, 3, 1 }, S = 0, V = 0, VdN = 0;
	const struct shcap_moments_quantity *rel = NULL, *g = NULL, *st = NULL;

	for (size_t j = 0; j < shcap_moments_total_nquantities; j++) {
		const struct shcap_moments_quantity *q = &shcap_moments_total_quantities[j];
		if (!strcmp(q->name, "relative"))
			rel = q;
		else if (!strcmp(q->name, "gap"))
			g = q;
		else if (!strcmp(q->name, "stresslet_total"))
			st = q;
	}
	for (int k = 0; k < 6; k++) {
		res[k].t = k / 3;
		res[k].volume = 1 + 0.5 * k;
		res[k].dN = 0.1 * (k + 1);
		res[k].stresslet[0][1] = 0.01 * (k + 2);
		for (int c = 0; c < 3; c++)
			res[k].centroid[c] = k + 0.25 * c;
		if (k >= 3)
			S += res[k].stresslet[0][1], V += res[k].volume, VdN += res[k].volume * res[k].dN;
	}
	src.nbody = 3, src.nt = 2, src.has_state = 1, src.gap = gap, src.gap_pair = pairs;
	shcap_moments_total(&src, res, 1, &tot);
	ok_rel(tot.stresslet[0][1], S, 1e-15, "three bodies: stresslet_total the sum of theirs");
	ok_rel(tot.volume, V, 1e-15, "volume_total the sum of their volumes");
	ok_rel(tot.dN, VdN / V, 1e-15, "dN_total the volume-weighted mean of their dN");
	ok(tot.t == 1 && isnan(tot.relative[0]) && !shcap_moments_total_available(&src, rel),
	   "three bodies: no relative position");
	ok(tot.gap == 0.25 && tot.gap_pair[0] == 3 && tot.gap_pair[1] == 1 &&
	   shcap_moments_total_available(&src, g), "the gap and its pair of the state, as stored");
	src.nbody = 2, src.gap = src.gap_pair = NULL;
	shcap_moments_total(&src, res, 1, &tot);
	ok(tot.relative[0] == res[3].centroid[0] - res[2].centroid[0] &&
	   tot.relative[2] == res[3].centroid[2] - res[2].centroid[2] &&
	   shcap_moments_total_available(&src, rel), "a pair: relative = x_c(2) - x_c(1)");
	ok(isnan(tot.gap) && !shcap_moments_total_available(&src, g), "no /state/gap: gap NaN");
	src.nbody = 1;
	ok(!shcap_moments_total_available(&src, st) && !shcap_moments_total_available(&src, rel),
	   "one body: no totals");
}

int main(int argc, char **argv)
{
	if (argc == 4 && !strcmp(argv[1], "--write-run"))
		return write_run(argv[2], argv[3], 0);
	if (argc == 4 && !strcmp(argv[1], "--write-strain-run"))
		return write_run(argv[2], argv[3], 1);
	check_sphere();
	check_translated_sphere();
	check_ellipsoid_shear_plane();
	check_ellipsoid_general();
	check_rest_deformation();
	check_bumpy();
	check_velocity();
	check_stresslet();
	check_errors();
	check_whole_run();
	check_mesh_and_no_velocity();
	check_lambda_run();
	check_totals();
	return done_testing();
}
