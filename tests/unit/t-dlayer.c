/* The double layer of lib/stokes (shcap_stokes_double_layer_*): rigid motions give
 * w = −u; the Lorentz reciprocal identity of a Stokes flow inside the surface,
 *     (1/4π) PV ∫ D·u dS = 2 (1/8π) ∫ G·f dS − u,   f = σ·n,
 * exact for any closed surface and for Blake's kernels above the wall (the flow inside S
 * is regular and the image singularities lie below the wall), checked against the
 * single layer of the same handle, for a linear flow and the flow of a point force
 * outside S; spectral convergence in q, with and without the subtraction of u(x0);
 * bitwise independence of the thread count. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <omp.h>

#include "green.h"
#include "sht.h"
#include "status.h"
#include "stokes.h"
#include "tap.h"
#include "surface.h"

/* An interior Stokes flow: u = A x (tr A = 0, σ = A + Aᵀ) plus, with quad, the
 * Poiseuille-like (y², 0, 0) of pressure 2x; or (point) the flow of the point force F at
 * xs (outside S): u = G0(x − xs) F/(8π), σ_ik = T0_ijk F_j/(8π). */
struct flow { int point, quad; double A[9], xs[3], F[3]; };

static void flow_at(const struct flow *fl, const double x[3], double u[3], double sig[9])
{
	if (!fl->point) {
		for (int i = 0; i < 3; i++) {
			u[i] = 0;
			for (int k = 0; k < 3; k++) {
				u[i] += fl->A[3 * i + k] * x[k];
				sig[3 * i + k] = fl->A[3 * i + k] + fl->A[3 * k + i];
			}
		}
		if (fl->quad) {
			u[0] += x[1] * x[1];
			sig[1] += 2 * x[1], sig[3] += 2 * x[1];
			sig[0] -= 2 * x[0], sig[4] -= 2 * x[0], sig[8] -= 2 * x[0];
		}
		return;
	}
	double r[3] = { x[0] - fl->xs[0], x[1] - fl->xs[1], x[2] - fl->xs[2] }, G[9], T[27];
	shcap_green_stokeslet(r, G);
	shcap_green_stresslet(r, T);
	for (int i = 0; i < 3; i++) {
		u[i] = 0;
		for (int j = 0; j < 3; j++)
			u[i] += G[3 * i + j] * fl->F[j] / (8 * M_PI);
		for (int k = 0; k < 3; k++) {
			sig[3 * i + k] = 0;
			for (int j = 0; j < 3; j++)
				sig[3 * i + k] += T[9 * i + 3 * j + k] * fl->F[j] / (8 * M_PI);
		}
	}
}

static void load_traction(const double x[3], const double n[3], const void *par, double f[3])
{
	double u[3], sig[9];

	flow_at(par, x, u, sig);
	for (int i = 0; i < 3; i++)
		f[i] = sig[3 * i] * n[0] + sig[3 * i + 1] * n[1] + sig[3 * i + 2] * n[2];
}

/* Coefficients of the flow's velocity by analysis on the degree-p grid. */
static void density(const struct surf *S, const struct flow *fl, double *uc)
{
	double *ug = malloc(3 * S->npp * sizeof *ug);

	for (size_t i = 0; i < S->npp; i++) {
		double x[3] = { S->xp[i], S->xp[S->npp + i], S->xp[2 * S->npp + i] }, u[3], sig[9];
		flow_at(fl, x, u, sig);
		for (int d = 0; d < 3; d++)
			ug[d * S->npp + i] = u[d];
	}
	for (int d = 0; d < 3; d++)
		shcap_sht_analyse(S->sp, ug + d * S->npp, uc + d * S->ncp);
	free(ug);
}

static shcap_stokes *handle(const struct surf *S, int wall)
{
	shcap_stokes *st = shcap_stokes_alloc(S->p, S->q, wall);

	if (!st) {
		ok(0, "shcap_stokes_alloc(%d, %d, %d): %s", S->p, S->q, wall, shcap_errmsg());
		exit(done_testing());
	}
	return st;
}

/* n dS/dΩ of S on its degree-q grid (the normal load of unit pressure). */
static double *normal_area(struct surf *S)
{
	const double one = 1;
	double *n = malloc(3 * S->npq * sizeof *n);

	surf_load(S, load_normal, &one);
	memcpy(n, S->fdS, 3 * S->npq * sizeof *n);
	return n;
}

/* Largest |w − (2 u_SL − u)| over the nodes, relative to the largest |u|, for the flow fl
 * on S (fine degree q), subtract on or off. */
static double lorentz_error(struct surf *S, int wall, const struct flow *fl, int subtract)
{
	shcap_stokes *st = handle(S, wall);
	size_t n3 = 3 * S->npp;
	double *ndS = normal_area(S), *uc = malloc(3 * S->ncp * sizeof *uc);
	double *w = malloc(n3 * sizeof *w), *sl = malloc(n3 * sizeof *sl), *ug = malloc(n3 * sizeof *ug);
	double err = 0, umax = 0;

	density(S, fl, uc);
	for (int d = 0; d < 3; d++)
		shcap_sht_synthesise(S->sp, uc + d * S->ncp, ug + d * S->npp);
	surf_load(S, load_traction, fl);
	if (shcap_stokes_velocity(st, S->xc, S->fdS, sl) ||
	    shcap_stokes_double_layer_subtract(st, subtract) ||
	    shcap_stokes_double_layer_prepare(st, S->xc, ndS) ||
	    shcap_stokes_double_layer_apply(st, uc, w))
		ok(0, "single or double layer failed: %s", shcap_errmsg());
	for (size_t i = 0; i < n3; i++) {
		err = fmax(err, fabs(w[i] - (2 * sl[i] - ug[i])));
		umax = fmax(umax, fabs(ug[i]));
	}
	shcap_stokes_free(st);
	free(ndS), free(uc), free(w), free(sl), free(ug);
	return err / umax;
}

/* 1. Rigid motions: w = −u exactly in theory. With the subtraction a translation is
 * exact by construction, so the rotation is the test; without it both. */
static void test_rigid(int p, int q, int wall, int subtract, double tol)
{
	const double h = wall ? 1.4 : 0;
	struct surf S;
	double *ndS, *uc, *w, *ug, err = 0;
	const double V[3] = { 0.3, -0.7, 0.2 }, W[3] = { 0.4, 0.1, -0.9 };
	shcap_stokes *st;

	surf_init(&S, p, q, shape_deformed, &h);
	st = handle(&S, wall);
	ndS = normal_area(&S);
	uc = calloc(3 * S.ncp, sizeof *uc);
	w = malloc(3 * S.npp * sizeof *w), ug = malloc(3 * S.npp * sizeof *ug);
	for (size_t i = 0; i < S.npp; i++) {
		double x[3] = { S.xp[i], S.xp[S.npp + i] - h, S.xp[2 * S.npp + i] };
		for (int a = 0; a < 3; a++)
			ug[a * S.npp + i] = V[a] + W[(a + 1) % 3] * x[(a + 2) % 3] -
			                    W[(a + 2) % 3] * x[(a + 1) % 3];
	}
	for (int d = 0; d < 3; d++)
		shcap_sht_analyse(S.sp, ug + d * S.npp, uc + d * S.ncp);
	if (shcap_stokes_double_layer_subtract(st, subtract) ||
	    shcap_stokes_double_layer_prepare(st, S.xc, ndS) ||
	    shcap_stokes_double_layer_apply(st, uc, w))
		ok(0, "double layer failed: %s", shcap_errmsg());
	for (size_t i = 0; i < 3 * S.npp; i++)
		err = fmax(err, fabs(w[i] + ug[i]));
	ok_abs(err, 0, tol, "p=%d q=%d %s, subtract %s: a rigid motion V + W x r on the deformed "
	       "sphere gives w = -u", p, q, wall ? "above the wall (H 1.4)" : "unbounded",
	       subtract ? "on" : "off");
	shcap_stokes_free(st);
	surf_free(&S);
	free(ndS), free(uc), free(w), free(ug);
}

static const struct flow linear = { 0, 0, { 0.2, 0.5, -0.1, 0.3, -0.6, 0.25, 0.05, -0.4, 0.4 },
                                    { 0 }, { 0 } };
static const struct flow quadratic = { 0, 1, { 0.2, 0.5, -0.1, 0.3, -0.6, 0.25, 0.05, -0.4, 0.4 },
                                       { 0 }, { 0 } };
static const struct flow point = { 1, 0, { 0 }, { 0.4, 4.5, -0.5 }, { 0.6, -1.0, 0.8 } };

static void test_lorentz(void)
{
	const double h0 = 0, h = 1.3;
	struct surf S;
	double e;

	/* the linear flow: u has degree 1 exactly, the error is the quadrature's */
	surf_init(&S, 8, 16, shape_ellipsoid, NULL);
	e = lorentz_error(&S, 0, &linear, 1);
	ok_abs(e, 0, 1e-10, "Lorentz identity, linear flow, ellipsoid 1.2:1:0.8, p=8 q=16, "
	       "unbounded (relative max error)");
	surf_free(&S);
	surf_init(&S, 12, 24, shape_deformed, &h0);
	e = lorentz_error(&S, 0, &linear, 1);
	ok_abs(e, 0, 2e-10, "Lorentz identity, linear flow, deformed sphere, p=12 q=24, unbounded");
	surf_free(&S);
	surf_init(&S, 12, 24, shape_deformed, &h);
	e = lorentz_error(&S, 1, &linear, 1);
	ok_abs(e, 0, 1e-10, "Lorentz identity, linear flow, deformed sphere at H 1.3, p=12 q=24, "
	       "Blake");
	e = lorentz_error(&S, 1, &quadratic, 1);
	ok_abs(e, 0, 1e-10, "Lorentz identity, quadratic flow, p=12 q=24, Blake");
	/* the point force's density is not band-limited: its truncation at degree p (1.0e-6
	 * at p = 12, 2.1e-8 at 16 measured) is the error here, the quadrature's is far below */
	e = lorentz_error(&S, 1, &point, 1);
	ok_abs(e, 0, 3e-6, "Lorentz identity, flow of a point force 2 above the surface, p=12 "
	       "q=24, Blake");
	surf_free(&S);
	surf_init(&S, 16, 32, shape_deformed, &h);
	e = lorentz_error(&S, 1, &point, 1);
	ok_abs(e, 0, 6e-8, "... p=16 q=32: converging in p");
	surf_free(&S);
}

/* 3. Convergence in q at p = 8 (ellipsoid, quadratic flow) with and without the
 * subtraction (printed: the measurement behind the default), and that both converge. */
static void test_convergence(void)
{
	double e_on[3], e_off[3];
	int qs[3] = { 9, 12, 16 };

	for (int k = 0; k < 3; k++) {
		struct surf S;
		surf_init(&S, 8, qs[k], shape_ellipsoid, NULL);
		e_on[k] = lorentz_error(&S, 0, &quadratic, 1);
		e_off[k] = lorentz_error(&S, 0, &quadratic, 0);
		printf("# p=8 q=%d quadratic flow, ellipsoid, unbounded: error %.2e (u - u(x0)), %.2e (u)\n",
		     qs[k], e_on[k], e_off[k]);
		surf_free(&S);
	}
	ok(e_on[2] < e_on[0] / 30 && e_off[2] < e_off[0] / 30,
	   "q 9 -> 16: both quadratures converge (30x at least: %.1e -> %.1e, %.1e -> %.1e)",
	   e_on[0], e_on[2], e_off[0], e_off[2]);
	ok(e_on[2] <= e_off[2], "at q = 16 the subtraction is at least as accurate "
	   "(%.1e <= %.1e)", e_on[2], e_off[2]);
}

/* The near-wall rule of the image quadrature (stokes.c, set for the single layer's
 * image) measured for the double layer's, whose kernel is one power more singular at
 * the mirror point: the Lorentz identity of the quadratic flow on a unit sphere at gaps
 * 0.1 to 1 (p = 12, image degree the rule's 96, 48, 24, 24): measured 1.0e-15, 2.0e-14,
 * 8.5e-12, 1.4e-15; the rule's degree minus one level gives 2.8e-8, 8.9e-8, 1.3e-15
 * at the first three (so the rule is needed, and enough). */
static void test_near_wall(void)
{
	const double gaps[] = { 0.1, 0.2, 0.35, 0.6 };

	for (int i = 0; i < 4; i++) {
		const struct sphere sph = { 1, { 0, 1 + gaps[i], 0 } };
		struct surf S;
		double e;
		surf_init(&S, 12, 24, shape_sphere, &sph);
		e = lorentz_error(&S, 1, &quadratic, 1);
		ok_abs(e, 0, 5e-11, "near the wall, gap %.2f, p=12 q=24, the automatic image degree: "
		       "the Lorentz identity holds (double layer's image as accurate as the single "
		       "layer's)", gaps[i]);
		surf_free(&S);
	}
}

static void test_threads(void)
{
	const double h = 1.3;
	struct surf S;
	double *w[2], *ndS, *uc;

	surf_init(&S, 8, 16, shape_deformed, &h);
	ndS = normal_area(&S);
	uc = malloc(3 * S.ncp * sizeof *uc);
	density(&S, &point, uc);
	for (int t = 0; t < 2; t++) {
		shcap_stokes *st;
		omp_set_num_threads(t ? 2 : 1);
		st = handle(&S, 1);
		w[t] = malloc(3 * S.npp * sizeof *w[t]);
		if (shcap_stokes_double_layer_prepare(st, S.xc, ndS) ||
		    shcap_stokes_double_layer_apply(st, uc, w[t]))
			ok(0, "double layer failed: %s", shcap_errmsg());
		shcap_stokes_free(st);
	}
	ok(!memcmp(w[0], w[1], 3 * S.npp * sizeof *w[0]), "1 and 2 threads: the same double "
	   "layer to the last bit");
	surf_free(&S);
	free(w[0]), free(w[1]), free(ndS), free(uc);
}

/* The store of n dS and the position at the rotated nodes (stokes.c): the applies after
 * the first on one surface reuse it, a new _prepare renews it. On one handle, surface A
 * and then B with two densities each: every result bit for bit a fresh handle's. */
static void test_store(void)
{
	const double ha = 1.3, hb = 1.8;
	struct surf A, B;
	double *nA, *nB, *u1, *u2, *w = NULL, *want = NULL;
	int same = 1;

	surf_init(&A, 8, 16, shape_deformed, &ha);
	surf_init(&B, 8, 16, shape_deformed, &hb);
	nA = normal_area(&A), nB = normal_area(&B);
	u1 = malloc(2 * 3 * A.ncp * sizeof *u1), u2 = u1 + 3 * A.ncp;
	w = malloc(2 * 3 * A.npp * sizeof *w), want = w + 3 * A.npp;
	density(&A, &point, u1);
	density(&A, &linear, u2);
	shcap_stokes *st = handle(&A, 1);
	for (int k = 0; k < 2; k++) {
		struct surf *S = k ? &B : &A;
		const double *nS = k ? nB : nA;
		shcap_stokes *fresh = handle(S, 1);
		if (shcap_stokes_double_layer_prepare(st, S->xc, nS) ||
		    shcap_stokes_double_layer_prepare(fresh, S->xc, nS))
			ok(0, "prepare: %s", shcap_errmsg());
		for (int j = 0; j < 2; j++) {
			if (shcap_stokes_double_layer_apply(st, j ? u2 : u1, w) ||
			    shcap_stokes_double_layer_apply(fresh, j ? u2 : u1, want))
				ok(0, "double layer failed: %s", shcap_errmsg());
			same = same && !memcmp(w, want, 3 * A.npp * sizeof *w);
		}
		shcap_stokes_free(fresh);
	}
	ok(same, "two surfaces on one handle, two densities each: a fresh handle's double "
	   "layer to the last bit (the stored fields renewed at each _prepare)");
	shcap_stokes_free(st);
	surf_free(&A), surf_free(&B);
	free(nA), free(nB), free(u1), free(w);
}

int main(void)
{
	test_rigid(8, 16, 0, 1, 1e-10);
	test_rigid(8, 16, 0, 0, 1e-7);
	test_rigid(12, 24, 1, 1, 1e-9);
	test_lorentz();
	test_convergence();
	test_near_wall();
	test_threads();
	test_store();
	return done_testing();
}
