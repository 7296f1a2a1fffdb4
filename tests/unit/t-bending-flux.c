/* The net flux of the single layer of the bending load (issue 24). The exact single layer
 * carries no net flux for any load: ∮ u·n dS = (1/8π) ∮ f(y) · [∮ G(x, y) n(x) dS(x)] dS(y)
 * = 0, because the velocity of a point force has no flux through a closed surface. What
 * the capsule's velocity (lib/capsule: load on the fine grid, single layer, velocity on
 * the grid of degree p + 1, truncated to p) puts through its surface is the volume drift
 * of a run, so it is measured here on fixed shapes with KB = 0.01 and Ca = 1, the
 * reference the shape itself (the elastic load vanishes: only bending loads the fluid),
 * against a much finer evaluation of the same integral (load and quadrature on the grid
 * of degree 8p, velocity on targets of degree 3p), whose flux is 1e-10 of ∮ |u·n| dS.
 *
 * Measured at p = 12 (relative flux: ∮ u·n dS over ∮ |u·n| dS):
 *   red cell (Evans-Fung), the load as it was (the whole load on the grid of degree 2p):
 *     4.3e-3, volume rate 1.3e-4 V per unit time, which at Ca = 0.01 is the 1.2e-2 a
 *     unit time that stopped the run;
 *   the same with the fine degree 3p: -1.1e-3 (converged in q: what is left is the
 *     velocity's content above degree p + 1 aliased by its grid, 1.7e-7 with targets of
 *     degree 2p);
 *   the load's spectrum (f dS, degree by degree) falls only like 0.58, 0.10, 0.21, 0.08,
 *     0.18 at degrees 11, 13, 15, 17, 19 (odd degrees only: the cell is symmetric), 3e-3
 *     at 37: most of it above what a degree-p surface moves.
 * The capsule now adds the bending load's f dS filtered to degree p + 1 (capsule.c),
 * which measures 2.4e-5 on the red cell. Tolerances below are set a few times above
 * what the filtered load achieves and below what the unfiltered one gives. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bending.h"
#include "capsule.h"
#include "membrane.h"
#include "mesh.h"
#include "sht.h"
#include "status.h"
#include "stokes.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* ∮ u·n dS and ∮ |u·n| dS of the velocity u (degree pu coefficients) over the surface x
 * (degree px), on a grid that integrates u·(x_θ × x_φ)/sin θ exactly. */
static void flux(int pu, const double *u, int px, const double *x, double *F, double *A)
{
	int D = pu + 2 * px + 2;
	shcap_sht *s = shcap_sht_alloc(D);
	size_t n = shcap_sht_npoints(s), nc = shcap_sht_ncoef(D);
	int nlon = shcap_sht_nlon(s);
	double *g = malloc(9 * n * sizeof *g), *c = malloc(nc * sizeof *c);
	double *U = g, *Xt = g + 3 * n, *Xp = g + 6 * n;

	for (int k = 0; k < 3; k++) {
		shcap_sht_resize(pu, u + k * shcap_sht_ncoef(pu), D, c);
		shcap_sht_synthesise(s, c, U + k * n);
		shcap_sht_resize(px, x + k * shcap_sht_ncoef(px), D, c);
		shcap_sht_synthesise_grad(s, c, NULL, Xt + k * n, Xp + k * n);
	}
	*F = *A = 0;
	for (size_t i = 0; i < n; i++) {
		int j = (int)(i / nlon);
		double w = shcap_sht_area_weight(s, j) / shcap_sht_sin_theta(s)[j];
		double nx = Xt[n + i] * Xp[2 * n + i] - Xt[2 * n + i] * Xp[n + i];
		double ny = Xt[2 * n + i] * Xp[i] - Xt[i] * Xp[2 * n + i];
		double nz = Xt[i] * Xp[n + i] - Xt[n + i] * Xp[i];
		double un = U[i] * nx + U[n + i] * ny + U[2 * n + i] * nz;
		*F += w * un, *A += w * fabs(un);
	}
	free(g), free(c);
	shcap_sht_free(s);
}

/* The fine evaluation: bending load f dS on the grid of degree Q, single layer on targets
 * of degree pt, velocity coefficients of degree pt in u (3 x ncoef(pt)). */
static int fine_velocity(int p, const double *x, double kb, int Q, int pt, double *u)
{
	shcap_bending *b = shcap_bending_alloc(p, Q, kb, 0);
	shcap_stokes *st = shcap_stokes_alloc(pt, Q, 0);
	shcap_sht *s = shcap_sht_alloc(pt);
	size_t nQ = (size_t)(Q + 1) * (2 * Q + 2), nt = (size_t)(pt + 1) * (2 * pt + 2);
	size_t nc = shcap_sht_ncoef(pt);
	double *f = malloc(4 * nQ * sizeof *f), *xt = calloc(3 * nc, sizeof *xt);
	double *g = malloc(3 * nt * sizeof *g);
	int r = !b || !st || !s || !f || !xt || !g;

	if (!r)
		r = shcap_bending_load(b, x, f, f + 3 * nQ);
	for (int k = 0; !r && k < 3; k++)
		for (size_t i = 0; i < nQ; i++)
			f[k * nQ + i] *= f[3 * nQ + i];
	for (int k = 0; !r && k < 3; k++)
		shcap_sht_resize(p, x + k * shcap_sht_ncoef(p), pt, xt + k * nc);
	if (!r)
		r = shcap_stokes_velocity(st, xt, f, g);
	for (int k = 0; !r && k < 3; k++)
		shcap_sht_analyse(s, g + k * nt, u + k * nc);
	shcap_bending_free(b);
	shcap_stokes_free(st);
	shcap_sht_free(s);
	free(f), free(xt), free(g);
	return r;
}

/* The mesh of a shape (shcap_mesh_parse_shape text) at degree p, reference initial. */
static shcap_mesh *mesh(int p, const char *shape)
{
	struct shcap_mesh_spec spec;
	shcap_mesh *m = NULL;

	shcap_mesh_spec_default(&spec);
	spec.p = p;
	if (shcap_mesh_parse_shape(shape, &spec) ||
	    shcap_mesh_parse_reference("initial", &spec) || shcap_mesh_build(&spec, &m))
		return NULL;
	return m;
}

/* The capsule's relative flux of the bending load on shape at degree p, and its velocity's
 * L2 distance from the fine one (truncated to degree p), relative. */
static void check(const char *shape, int p, double tol_flux, double tol_u)
{
	const double kb = 0.01;
	struct shcap_scene sc = { .ca = 1, .flow = SHCAP_FLOW_NONE, .wall = 0,
	                          .law = SHCAP_LAW_NEOHOOKEAN, .skalak_c = 1, .lambda = 1,
	                          .kb = kb };
	shcap_mesh *m = mesh(p, shape);
	shcap_capsule *c = m ? shcap_capsule_alloc(p, m->q, m->ref, &sc) : NULL;
	int pt = 3 * p;
	size_t ncp = shcap_sht_ncoef(p), nct = shcap_sht_ncoef(pt);
	double *u = malloc(3 * ncp * sizeof *u), *uf = malloc(3 * nct * sizeof *uf);
	double F, A, Ff, Af, du = 0, uu = 0;

	if (!c || shcap_capsule_elastic_velocity(c, m->x0, u) ||
	    fine_velocity(p, m->x0, kb, 8 * p, pt, uf)) {
		ok(0, "%s p=%d: capsule and fine velocity: %s", shape, p, shcap_errmsg());
		goto done;
	}
	flux(p, u, p, m->x0, &F, &A);
	flux(pt, uf, p, m->x0, &Ff, &Af);
	for (int k = 0; k < 3; k++)
		for (size_t i = 0; i < ncp; i++) {
			double d = u[k * ncp + i] - uf[k * nct + i];
			du += d * d, uu += uf[k * nct + i] * uf[k * nct + i];
		}
	printf("# %s p=%d: relative flux %.3e (volume rate %.3e), fine evaluation %.3e; "
	     "velocity off the fine one by %.3e\n", shape, p, F / A, F / (4 * M_PI / 3),
	     Ff / Af, sqrt(du / uu));
	ok(fabs(Ff / Af) < 1e-8, "%s p=%d: the fine evaluation's flux vanishes (%.1e of "
	   "int |u.n| dS, 1e-8)", shape, p, Ff / Af);
	ok(fabs(F / A) < tol_flux, "%s p=%d: the capsule's bending load puts %.2e of int |u.n| "
	   "dS through the surface, within %.0e of the fine evaluation's 0", shape, p, F / A,
	   tol_flux);
	ok(sqrt(du / uu) < tol_u, "%s p=%d: its velocity is the fine one's projection on degree "
	   "p to %.2e (%.0e)", shape, p, sqrt(du / uu), tol_u);
done:
	shcap_capsule_free(c);
	shcap_mesh_free(m);
	free(u), free(uf);
}

int main(void)
{
	/* measured 1.7e-4 and 7.8e-3 (the load as it was: 4.3e-3 and 8.9e-2) */
	check("rbc", 12, 5e-4, 2e-2);
	/* measured 6.7e-8 and 2.5e-4 (as it was: 8.5e-4 and 5.0e-2) */
	check("ellipsoid:1.5,1,0.5", 12, 3e-7, 1e-3);
	return done_testing();
}
