/* The near-singular rule (nearsing.h) against exact flows at targets down to a hundredth of
 * the radius from the surface, on a sphere and on an ellipsoid, in free space and above the
 * wall (the sources of the exact results: t-kernelsum.c):
 * - the single layer of a translating sphere's uniform traction;
 * - Lorentz's identity for a point force F at xp inside the body: with u, σ its flow,
 *   g = −σ·μ, μ = n dS/dΩ and v = u, the rule gives 8π S(x0, xp)·F outside.
 * On the ellipsoid X = (A sin θ cos φ, B sin θ sin φ, C cos θ), μ = (BC, AC, AB) times the
 * unit sphere's point: exactly degree 1. The fields of the point force are analysed on the
 * degree-qd grid; their harmonics fall as (|xp − c|/a)^n, below 1e-11 at qd 24 here. */
#include <math.h>
#include <stdlib.h>

#include "green.h"
#include "nearsing.h"
#include "sht.h"
#include "status.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

struct body { double A, B, C, c[3]; };

/* Coefficients of degree k of the three components of fn(body, unit point e) analysed on
 * the degree-k grid. */
typedef void field_fn(const struct body *b, const double e[3], const void *par, double out[3]);

static double *analyse(int k, field_fn *fn, const struct body *b, const void *par)
{
	shcap_sht *sht = shcap_sht_alloc(k);
	const int nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht);
	const size_t np = shcap_sht_npoints(sht), nc = shcap_sht_ncoef(k);
	const double *ct = shcap_sht_cos_theta(sht), *st = shcap_sht_sin_theta(sht);
	double *grid = malloc(3 * np * sizeof *grid), *coef = malloc(3 * nc * sizeof *coef);

	for (int j = 0; j < nlat; j++)
		for (int l = 0; l < nlon; l++) {
			const double ph = shcap_sht_phi(sht, l);
			const double e[3] = { st[j] * cos(ph), st[j] * sin(ph), ct[j] };
			double out[3];
			fn(b, e, par, out);
			for (int d = 0; d < 3; d++)
				grid[d * np + (size_t)j * nlon + l] = out[d];
		}
	for (int d = 0; d < 3; d++)
		shcap_sht_analyse(sht, grid + d * np, coef + d * nc);
	free(grid);
	shcap_sht_free(sht);
	return coef;
}

static void surface(const struct body *b, const double e[3], double X[3])
{
	X[0] = b->c[0] + b->A * e[0], X[1] = b->c[1] + b->B * e[1], X[2] = b->c[2] + b->C * e[2];
}

static void mu_of(const struct body *b, const double e[3], double mu[3])
{
	mu[0] = b->B * b->C * e[0], mu[1] = b->A * b->C * e[1], mu[2] = b->A * b->B * e[2];
}

static void position_fn(const struct body *b, const double e[3], const void *par, double o[3])
{
	(void)par;
	surface(b, e, o);
}

static void mu_fn(const struct body *b, const double e[3], const void *par, double o[3])
{
	(void)par;
	mu_of(b, e, o);
}

/* The point force's data: xp, F, the wall. */
struct pforce { double xp[3], F[3]; int wall; };

static void kernels(const struct pforce *pf, const double x[3], double S[9], double T[27])
{
	if (pf->wall) {
		shcap_green_blake(x, pf->xp, S);
		if (T)
			shcap_green_blake_stress(x, pf->xp, T);
	} else {
		const double r[3] = { x[0] - pf->xp[0], x[1] - pf->xp[1], x[2] - pf->xp[2] };
		shcap_green_stokeslet(r, S);
		if (T)
			shcap_green_stresslet(r, T);
	}
}

static void pf_velocity(const struct body *b, const double e[3], const void *par, double o[3])
{
	const struct pforce *pf = par;
	double X[3], S[9];
	surface(b, e, X);
	kernels(pf, X, S, NULL);
	for (int i = 0; i < 3; i++)
		o[i] = S[3 * i] * pf->F[0] + S[3 * i + 1] * pf->F[1] + S[3 * i + 2] * pf->F[2];
}

static void pf_traction(const struct body *b, const double e[3], const void *par, double o[3])
{
	const struct pforce *pf = par;
	double X[3], mu[3], S[9], T[27];
	surface(b, e, X);
	mu_of(b, e, mu);
	kernels(pf, X, S, T);
	for (int i = 0; i < 3; i++) {
		double f = 0;
		for (int j = 0; j < 3; j++)
			for (int k = 0; k < 3; k++)
				f += T[9 * i + 3 * j + k] * pf->F[j] * mu[k];
		o[i] = -f;
	}
}

static void uniform_fn(const struct body *b, const double e[3], const void *par, double o[3])
{
	const double *F = par;
	(void)e;
	for (int d = 0; d < 3; d++)
		o[d] = F[d] / (4 * M_PI) * b->A * b->A;   /* F/(4π a²) times dS/dΩ = a² */
}

/* Targets at distance gap along the outward normal of a few surface points, those above
 * the wall (y > 0.05) when there is one. */
#define NDIR 6
static const double dirs[NDIR][3] = {
	{ 0.48, 0.6, 0.64 }, { -0.8, 0.36, -0.48 }, { 0.0, 0.6, 0.8 }, { 0.6, 0.0, -0.8 },
	{ -0.36, -0.48, 0.8 }, { 0.28, 0.96, 0.0 }
};

static size_t targets(const struct body *b, double gap, int wall, double *x)
{
	size_t m = 0;
	for (int t = 0; t < NDIR; t++) {
		double e[3] = { dirs[t][0], dirs[t][1], dirs[t][2] }, X[3], mu[3];
		const double l = sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
		e[0] /= l, e[1] /= l, e[2] /= l;
		surface(b, e, X);
		mu_of(b, e, mu);
		const double ml = sqrt(mu[0] * mu[0] + mu[1] * mu[1] + mu[2] * mu[2]);
		for (int d = 0; d < 3; d++)
			x[3 * m + d] = X[d] + gap * mu[d] / ml;
		if (!wall || x[3 * m + 1] > 0.05)
			m++;
	}
	return m;
}

static double rel3(const double *a, const double *b)
{
	double d = 0, n = 0;
	for (int i = 0; i < 3; i++)
		d += (a[i] - b[i]) * (a[i] - b[i]), n += b[i] * b[i];
	return sqrt(d / n);
}

/* The worst relative error of Lorentz's identity over the targets at the gap. */
static double lorentz(const struct body *b, int wall, int p, int qd, double gap)
{
	const struct pforce pf = { { b->c[0] + 0.25, b->c[1] - 0.2, b->c[2] + 0.15 },
	                           { 0.3, 1.0, -0.6 }, wall };
	double *x = analyse(p, position_fn, b, NULL), *g = analyse(qd, pf_traction, b, &pf);
	double *mu = analyse(qd, mu_fn, b, NULL), *v = analyse(qd, pf_velocity, b, &pf);
	double x0[3 * NDIR], u[3 * NDIR], worst = 0;
	shcap_nearsing *ns = shcap_nearsing_alloc(p, qd, 0, 0);
	const size_t m = targets(b, gap, wall, x0);

	if (!ns || shcap_nearsing_bind(ns, x, g, mu, v) ||
	    shcap_nearsing_velocity(ns, m, x0, wall, u))
		worst = NAN;
	for (size_t t = 0; t < m && worst == worst; t++) {
		double S[9], want[3] = { 0, 0, 0 };
		kernels(&pf, x0 + 3 * t, S, NULL);
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				want[i] += 8 * M_PI * S[3 * i + j] * pf.F[j];
		const double e = rel3(u + 3 * t, want);
		worst = e > worst ? e : worst;
	}
	shcap_nearsing_free(ns);
	free(x), free(g), free(mu), free(v);
	return worst;
}

static double translating(int p, int qd, double gap)
{
	const struct body b = { 1, 1, 1, { 0.1, 0.2, -0.3 } };
	const double F[3] = { 1.0, -0.4, 0.7 };
	double *x = analyse(p, position_fn, &b, NULL), *g = analyse(qd, uniform_fn, &b, F);
	double x0[3 * NDIR], u[3 * NDIR], worst = 0;
	shcap_nearsing *ns = shcap_nearsing_alloc(p, qd, 0, 0);
	const size_t m = targets(&b, gap, 0, x0);

	if (!ns || shcap_nearsing_bind(ns, x, g, NULL, NULL) ||
	    shcap_nearsing_velocity(ns, m, x0, 0, u))
		worst = NAN;
	for (size_t t = 0; t < m && worst == worst; t++) {
		const double r[3] = { x0[3 * t] - b.c[0], x0[3 * t + 1] - b.c[1], x0[3 * t + 2] - b.c[2] };
		const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
		const double ir3 = 1 / (r2 * sqrt(r2)), ir5 = ir3 / r2;
		double G[9], want[3] = { 0, 0, 0 };
		shcap_green_stokeslet(r, G);
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				want[i] += (G[3 * i + j] + ((i == j) * ir3 - 3 * r[i] * r[j] * ir5) / 3) * F[j];
		const double e = rel3(u + 3 * t, want);
		worst = e > worst ? e : worst;
	}
	shcap_nearsing_free(ns);
	free(x), free(g);
	return worst;
}

/* The nearest point of targets placed along the ellipsoid's normals: the distance and the
 * parameter direction of the foot, worst errors over the targets. */
static void nearest(const struct body *b, double gap, double *derr, double *serr)
{
	double *x = analyse(12, position_fn, b, NULL), x0[3 * NDIR];
	shcap_nearsing *ns = shcap_nearsing_alloc(12, 12, 0, 0);
	const size_t m = targets(b, gap, 0, x0);

	*derr = *serr = 0;
	if (!ns || shcap_nearsing_bind(ns, x, NULL, NULL, NULL))
		*derr = *serr = NAN;
	for (size_t t = 0; t < m && ns; t++) {
		double d, s[3];
		const double l = sqrt(dirs[t][0] * dirs[t][0] + dirs[t][1] * dirs[t][1] +
		                      dirs[t][2] * dirs[t][2]);
		if (shcap_nearsing_nearest(ns, x0 + 3 * t, &d, s)) {
			*derr = *serr = NAN;
			break;
		}
		double e = 0;
		for (int i = 0; i < 3; i++)
			e += (s[i] - dirs[t][i] / l) * (s[i] - dirs[t][i] / l);
		*derr = fmax(*derr, fabs(d - gap) / gap);
		*serr = fmax(*serr, sqrt(e));
	}
	shcap_nearsing_free(ns);
	free(x);
}

int main(void)
{
	const struct body ell = { 1.2, 1.0, 0.8, { 0.1, 1.3, -0.2 } };
	const double gaps[] = { 0.5, 0.1, 0.02 };
	double derr, serr;

	/* The sphere's uniform traction is exact at degree 0, so the rule alone is measured:
	 * 2e-15..5e-15 at every gap from 0.5 to 0.01. */
	for (int k = 0; k < 3; k++) {
		const double e = translating(12, 12, gaps[k]);
		ok(e < 1e-13, "translating sphere, gap %g: single-layer error %.1e < 1e-13", gaps[k], e);
	}
	const double e01 = translating(12, 12, 0.01);
	ok(e01 < 1e-13, "translating sphere, gap 0.01: single-layer error %.1e < 1e-13", e01);

	/* The ellipsoid's point-force densities analysed at qd 32: measured worst errors (free,
	 * wall) 3.4e-12, 4.9e-12 at gap 0.5; 5.7e-10, 1.3e-9 at 0.1; 5.3e-9, 1.6e-8 at 0.02.
	 * They are the densities' truncation, not the rule's: doubling the rule's nodes in θ'
	 * or φ' changes none of them, and qd 40 takes them to 1e-10 at 0.02. Tolerances 4x. */
	const double tol[] = { 2e-11, 5e-9, 6e-8 };
	for (int k = 0; k < 3; k++)
		for (int wall = 0; wall < 2; wall++) {
			const double e = lorentz(&ell, wall, 12, 32, gaps[k]);
			ok(e < tol[k], "ellipsoid 1.2:1:0.8, %s, gap %g: Lorentz's identity, both "
			   "layers, error %.1e < %.0e", wall ? "above the wall" : "free space",
			   gaps[k], e, tol[k]);
		}
	/* The same at qd 16 (measured 9.6e-5 with the wall at gap 0.1): the density's
	 * resolution sets the error near the surface, as the thin-film note says. */
	const double coarse = lorentz(&ell, 1, 12, 16, 0.1);
	ok(coarse > 1e-5 && coarse < 3e-4, "qd 16 instead of 32 at gap 0.1: error %.1e, the "
	   "densities' truncation", coarse);

	nearest(&ell, 0.05, &derr, &serr);
	ok(derr < 1e-8 && serr < 1e-8, "nearest point of targets 0.05 off the ellipsoid: "
	   "distance %.1e, direction %.1e", derr, serr);
	return done_testing();
}
