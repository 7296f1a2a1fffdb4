/* Test surfaces for the single-layer tests (t-stokes, t-pou): shapes X(θ, φ) and loads
 * f(x, n) in closed form, a surface's position coefficients by analysis on the degree-p
 * grid and its load times area element on the degree-q grid (DESIGN §3). Header-only,
 * like tap.h; include it after tap.h. */
#ifndef SHCAP_SURFACE_H
#define SHCAP_SURFACE_H

#include <math.h>
#include <stdlib.h>

#include "sht.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* A surface: position X(θ, φ) of a parameter point. */
typedef void shape_fn(double th, double ph, const void *par, double X[3]);
/* A load f at the point x with outward unit normal n. */
typedef void load_fn(const double x[3], const double n[3], const void *par, double f[3]);

struct sphere { double R, c[3]; };

TAP_UNUSED static void shape_sphere(double th, double ph, const void *par, double X[3])
{
	const struct sphere *s = par;
	X[0] = s->c[0] + s->R * sin(th) * cos(ph);
	X[1] = s->c[1] + s->R * sin(th) * sin(ph);
	X[2] = s->c[2] + s->R * cos(th);
}

TAP_UNUSED static void shape_ellipsoid(double th, double ph, const void *par, double X[3])
{
	(void)par;
	X[0] = 1.2 * sin(th) * cos(ph);
	X[1] = 1.0 * sin(th) * sin(ph);
	X[2] = 0.8 * cos(th);
}

/* A smooth non-axisymmetric deformed sphere (centre height in par, may be 0). */
TAP_UNUSED static void shape_deformed(double th, double ph, const void *par, double X[3])
{
	const double *h = par;
	double r = 1 + 0.15 * sin(th) * sin(th) * cos(2 * ph) + 0.1 * cos(th) * sin(th) * sin(ph) +
	           0.05 * cos(3 * th);
	X[0] = r * sin(th) * cos(ph);
	X[1] = *h + r * sin(th) * sin(ph);
	X[2] = r * cos(th);
}

TAP_UNUSED static void load_const(const double x[3], const double n[3], const void *par, double f[3])
{
	const double *e = par;
	(void)x, (void)n;
	f[0] = e[0], f[1] = e[1], f[2] = e[2];
}

/* f = 3 Ω × (x − c): par = Ω[3], c[3] */
TAP_UNUSED static void load_rotation(const double x[3], const double n[3], const void *par, double f[3])
{
	const double *O = par, *c = O + 3, r[3] = { x[0] - c[0], x[1] - c[1], x[2] - c[2] };
	(void)n;
	f[0] = 3 * (O[1] * r[2] - O[2] * r[1]);
	f[1] = 3 * (O[2] * r[0] - O[0] * r[2]);
	f[2] = 3 * (O[0] * r[1] - O[1] * r[0]);
}

TAP_UNUSED static void load_normal(const double x[3], const double n[3], const void *par, double f[3])
{
	const double p0 = *(const double *)par;
	(void)x;
	f[0] = p0 * n[0], f[1] = p0 * n[1], f[2] = p0 * n[2];
}

/* Smooth, with normal and tangential parts; par: centre height. */
TAP_UNUSED static void load_smooth(const double x[3], const double n[3], const void *par, double f[3])
{
	const double y = x[1] - *(const double *)par;
	f[0] = 0.3 * x[2] + (1 + 0.5 * y) * n[0] + 0.2 * sin(x[0]);
	f[1] = 0.2 * x[0] + (1 + 0.5 * y) * n[1];
	f[2] = -0.1 + (1 + 0.5 * y) * n[2] + 0.3 * x[0] * y;
}

struct surf {
	int p, q;
	shcap_sht *sp, *sq;
	size_t npp, npq, ncp;
	double *xc;   /* 3 x (p+1)^2 */
	double *xp;   /* 3 x npp: positions at the degree-p nodes */
	double *fdS;  /* 3 x npq */
};

/* Position coefficients by analysis of grid values of the shape on the degree-p grid;
 * the load from the current normal and area element (derivatives of the coefficients
 * on the degree-q grid, DESIGN §3): fdS = f (x_θ × x_φ)/(|x_θ × x_φ| sin θ) |...|. */
TAP_UNUSED static void surf_init(struct surf *S, int p, int q, shape_fn *shape, const void *spar)
{
	S->p = p, S->q = q;
	S->sp = shcap_sht_alloc(p), S->sq = shcap_sht_alloc(q);
	S->npp = shcap_sht_npoints(S->sp), S->npq = shcap_sht_npoints(S->sq);
	S->ncp = shcap_sht_ncoef(p);
	S->xc = malloc(3 * S->ncp * sizeof(double));
	S->xp = malloc(3 * S->npp * sizeof(double));
	S->fdS = malloc(3 * S->npq * sizeof(double));
	int nlon = shcap_sht_nlon(S->sp);
	const double *ct = shcap_sht_cos_theta(S->sp);
	for (int j = 0; j <= p; j++)
		for (int k = 0; k < nlon; k++) {
			double X[3];
			shape(acos(ct[j]), shcap_sht_phi(S->sp, k), spar, X);
			for (int d = 0; d < 3; d++)
				S->xp[d * S->npp + j * nlon + k] = X[d];
		}
	for (int d = 0; d < 3; d++)
		shcap_sht_analyse(S->sp, S->xp + d * S->npp, S->xc + d * S->ncp);
	/* positions at the nodes as the solver sees them: synthesis of the coefficients */
	for (int d = 0; d < 3; d++)
		shcap_sht_synthesise(S->sp, S->xc + d * S->ncp, S->xp + d * S->npp);
}

TAP_UNUSED static void surf_load(struct surf *S, load_fn *load, const void *lpar)
{
	size_t n = S->npq, ncq = shcap_sht_ncoef(S->q);
	double *c = malloc(ncq * sizeof *c), *g = malloc(9 * n * sizeof *g);
	int nlon = shcap_sht_nlon(S->sq);
	const double *st = shcap_sht_sin_theta(S->sq);

	for (int d = 0; d < 3; d++) {
		shcap_sht_resize(S->p, S->xc + d * S->ncp, S->q, c);
		shcap_sht_synthesise_grad(S->sq, c, g + d * n, g + (3 + d) * n, g + (6 + d) * n);
	}
	for (int j = 0; j <= S->q; j++)
		for (int k = 0; k < nlon; k++) {
			size_t i = (size_t)j * nlon + k;
			double x[3], a[3], b[3], N[3], f[3], nn[3], J;
			for (int d = 0; d < 3; d++)
				x[d] = g[d * n + i], a[d] = g[(3 + d) * n + i], b[d] = g[(6 + d) * n + i];
			N[0] = a[1] * b[2] - a[2] * b[1];
			N[1] = a[2] * b[0] - a[0] * b[2];
			N[2] = a[0] * b[1] - a[1] * b[0];
			J = sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
			for (int d = 0; d < 3; d++)
				nn[d] = N[d] / J;
			load(x, nn, lpar, f);
			for (int d = 0; d < 3; d++)
				S->fdS[d * n + i] = f[d] * J / st[j];
		}
	free(c), free(g);
}

TAP_UNUSED static void surf_free(struct surf *S)
{
	shcap_sht_free(S->sp), shcap_sht_free(S->sq);
	free(S->xc), free(S->xp), free(S->fdS);
}

TAP_UNUSED static double maxabs(const double *a, size_t n)
{
	double m = 0;
	for (size_t i = 0; i < n; i++)
		m = fmax(m, fabs(a[i]));
	return m;
}

TAP_UNUSED static double maxdiff(const double *a, const double *b, size_t n)
{
	double m = 0;
	for (size_t i = 0; i < n; i++)
		m = fmax(m, fabs(a[i] - b[i]));
	return m;
}

/* Coefficients (3 x (p+1)^2) of the ellipsoid of semi-axes ax along x, y, z about c,
 * labelled as the unit sphere, by analysis on the degree-p grid. */
TAP_UNUSED static double *ellipsoid_coef(int p, const double ax[3], const double c[3])
{
	shcap_sht *s = shcap_sht_alloc(p);
	const size_t n = shcap_sht_npoints(s), nc = shcap_sht_ncoef(p);
	const int nlon = shcap_sht_nlon(s);
	const double *ct = shcap_sht_cos_theta(s), *st = shcap_sht_sin_theta(s);
	double *g = malloc(3 * n * sizeof *g), *x = malloc(3 * nc * sizeof *x);

	for (size_t i = 0; i < n; i++) {
		double f = shcap_sht_phi(s, (int)(i % nlon)), sj = st[i / nlon], cj = ct[i / nlon];
		g[i] = c[0] + ax[0] * sj * cos(f);
		g[n + i] = c[1] + ax[1] * sj * sin(f);
		g[2 * n + i] = c[2] + ax[2] * cj;
	}
	for (int k = 0; k < 3; k++)
		shcap_sht_analyse(s, g + k * n, x + k * nc);
	shcap_sht_free(s);
	free(g);
	return x;
}

/* Two bodies of degree p, body after body in x (2 x 3 (p+1)^2 coefficients): max
 * |x2_nm + (-1)^n x1_nm|, how far body 2 is from body 1 mirrored through the origin,
 * degree by degree (t-bodies, t-bodies-contrast). */
TAP_UNUSED static double point_asymmetry(int p, const double *x)
{
	const size_t ncp = shcap_sht_ncoef(p), nb = 3 * ncp;
	double e = 0;

	for (int k = 0; k < 3; k++)
		for (int n = 0; n <= p; n++)
			for (int m = -n; m <= n; m++) {
				size_t i = k * ncp + shcap_sht_index(n, m);
				e = fmax(e, fabs(x[nb + i] + (n % 2 ? -1 : 1) * x[i]));
			}
	return e;
}

#endif
