/* A density difference (scene.gravity, shcap-step --gravity): the hydrostatic part of
 * the traction jump, (G.x) n added to the membrane load (capsule.c), against exact
 * settling results. Units without flow: length a, velocity Gs/mu (sigma/mu for a drop),
 * G = (rho_in - rho_out) g a^2 / Gs. The velocity of a sphere is the centre of mass's
 * (shcap_moments_eval, exact for a material volume) from the surface velocity of one
 * evaluation, or of a run for a capsule, which has to load its membrane first.
 *   1. Hadamard (1911) and Rybczynski (1911): a spherical drop of viscosity ratio lambda
 *      settles unbounded at U = (2/3) G (1 + lambda)/(2 + 3 lambda) (Happel & Brenner,
 *      Low Reynolds Number Hydrodynamics, 1965, eq. 4-21.25), 4/15 G at lambda 1, 4/17 G
 *      at lambda 5; a spherical drop is an exact solution at any Bond number.
 *   2. The load's total force is the buoyancy G V (Archimedes) in every state: a drop, a
 *      capsule running to its steady settling, an ellipsoid in shear near the wall with
 *      bending and a contrast.
 *   3. A capsule (neo-Hookean, and Skalak) settles at steady state at the rigid sphere's
 *      Stokes velocity (2/9) G (Stokes 1851): its membrane, once loaded, moves rigidly.
 *   4. Towards the wall: Brenner (1961, Chem. Eng. Sci. 16, 242), the exact bispherical
 *      series for a sphere moving normal to a plane, F = 6 pi mu a U beta(h),
 *          beta = (4/3) sinh(al) sum_{n>=1} n(n+1)/((2n-1)(2n+3))
 *                 [(2 sinh((2n+1) al) + (2n+1) sinh(2 al))
 *                  / (4 sinh^2((n+1/2) al) - (2n+1)^2 sinh^2(al)) - 1],  cosh(al) = h/a,
 *      implemented here (Brenner's table: beta = 3.0361 at al = 1, 1.4129 at al = 2,
 *      checked below), for the near-rigid sphere: a drop at lambda = 250, 500, 1000,
 *      extrapolated to lambda = infinity in 1/lambda (a drop at lambda 1000 is 1/(2+3
 *      lambda) = 3.3e-4 from rigid unbounded, and its velocity near the wall 4e-4 to 6e-3
 *      at these heights; the three-point extrapolation leaves 1e-6).
 *   5. Convergence in p at a gap of 0.1 a (h = 1.1), against Brenner.
 *   6. Parallel to the wall: the far-field expansion of the mobility of a torque-free
 *      sphere translating parallel to a plane, Faxen (1923),
 *          U / U_Stokes = 1 - (9/16)(a/h) + (1/8)(a/h)^3 - (45/256)(a/h)^4 - (1/16)(a/h)^5,
 *      which Goldman, Cox & Brenner (1967, Chem. Eng. Sci. 22, 637) derive as the
 *      far-field limit of their exact solution; its first neglected term is O((a/h)^6)
 *      (rotation enters the translation at O((a/h)^8)), which sets the tolerance.
 *   7. Off costs nothing: G = 0 names no term and gives the velocity of a scene without
 *      it bit for bit; the implicit methods' sphere operator is that of G = 0.
 *   8. /scene@gravity: |G| up to 100 passes, beyond it or NaN is refused; it reads back
 *      exactly, and a --resume with another G is refused naming it.
 * TAP on stdout. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "capsule.h"
#include "membrane.h"
#include "mesh.h"
#include "moments.h"
#include "params.h"
#include "scratch.h"
#include "sphereop.h"
#include "status.h"
#include "stepper.h"
#include "tap.h"

/* Brenner's (1961) beta(h) for a sphere of radius 1 whose centre is at height h > 1. */
static double brenner(double h)
{
	const double al = acosh(h);
	double s = 0;

	for (int n = 1; n < 1000; n++) {
		double num = 2 * sinh((2 * n + 1) * al) + (2 * n + 1) * sinh(2 * al);
		double sh = sinh((n + 0.5) * al), sa = (2 * n + 1) * sinh(al);
		double t = n * (n + 1.0) / ((2 * n - 1.0) * (2 * n + 3.0)) *
		           (num / (4 * sh * sh - sa * sa) - 1);
		s += t;
		if (fabs(t) < 1e-17 * fabs(s))
			break;
	}
	return 4.0 / 3.0 * sinh(al) * s;
}

/* Faxen's far-field parallel mobility, U / U_Stokes, as GCB (1967) state it. */
static double faxen(double h)
{
	const double r = 1 / h;
	return 1 - 9.0 / 16 * r + pow(r, 3) / 8 - 45.0 / 256 * pow(r, 4) - pow(r, 5) / 16;
}

static shcap_mesh *sphere(int p, double h)
{
	struct shcap_mesh_spec spec;
	shcap_mesh *m = NULL;

	shcap_mesh_spec_default(&spec);
	spec.p = p, spec.height = h;
	return shcap_mesh_build(&spec, &m) ? NULL : m;
}

/* One evaluation on the stress-free sphere of degree p at height h: the centre's
 * velocity U, the load's total force F and the volume V. */
static int settle_once(int p, double h, const struct shcap_scene *sc, double U[3],
                       double F[3], double *V)
{
	shcap_mesh *m = sphere(p, h);
	shcap_capsule *cap = m ? shcap_capsule_alloc(m->p, m->q, m->ref, sc) : NULL;
	shcap_moments_workspace *mw = m ? shcap_moments_alloc(m->p, m->q) : NULL;
	double *uc = m ? malloc(3 * m->ncoef * sizeof *uc) : NULL;
	struct shcap_moments mo;
	int st = cap && mw && uc ? 0 : SHCAP_ENOMEM;

	U[0] = U[1] = U[2] = F[0] = F[1] = F[2] = *V = NAN;
	/* the contrast's equation solved to near round-off: the extrapolation in 1/lambda
	 * differences velocities */
	if (!st && sc->lambda != 1)
		st = shcap_capsule_set_solve_tol(cap, 1e-12);
	if (!st)
		st = shcap_capsule_velocity(cap, 0, m->x0, uc);
	if (!st)
		shcap_capsule_load_force(cap, F);
	if (!st)
		st = shcap_moments_eval(mw, 0, 0, 1, m->x0, uc, NULL, &mo);
	if (!st) {
		memcpy(U, mo.velocity, sizeof mo.velocity);
		*V = mo.volume;
	} else
		printf("# evaluation failed: %s\n", shcap_errmsg());
	free(uc);
	shcap_moments_free(mw);
	shcap_capsule_free(cap);
	shcap_mesh_free(m);
	return st;
}

/* Component k of the velocity of a rigid sphere, a drop at lambda = 250, 500, 1000
 * extrapolated to infinity (U = U_inf + c1/lambda + c2/lambda^2). */
static double rigid_velocity(int p, double h, struct shcap_scene sc, int k)
{
	const double lam[3] = { 250, 500, 1000 }, w[3] = { 1.0 / 3, -2, 8.0 / 3 };
	double U[3], F[3], V, r = 0;

	sc.law = SHCAP_LAW_TENSION;
	for (int i = 0; i < 3; i++) {
		sc.lambda = lam[i];
		settle_once(p, h, &sc, U, F, &V);
		r += w[i] * U[k];
	}
	return r;
}

static double norm3(const double *v) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/* |F - G V| / |G V| */
static double balance(const double *F, const double *G, double V)
{
	double d[3] = { F[0] - G[0] * V, F[1] - G[1] * V, F[2] - G[2] * V };

	return norm3(d) / (norm3(G) * V);
}

/* Step the capsule of m in scene sc to the times t[0..n-1]; at each the centre's height
 * y[i] and the force balance |F - G V|/|G V| of that state's load, the worst in *worst.
 * tol: the stepper's. Returns the status. */
static int run(const shcap_mesh *m, const struct shcap_scene *sc, double tol, const double *t,
               int n, double *y, double *worst)
{
	const size_t nc = m->ncoef;
	double *x = malloc(6 * nc * sizeof *x), *u = x ? x + 3 * nc : NULL, now = 0, h = 0;
	shcap_capsule *cap = shcap_capsule_alloc(m->p, m->q, m->ref, sc);
	shcap_stepper *st = cap ? shcap_stepper_alloc(cap, SHCAP_METHOD_IMEX4, tol, NULL) : NULL;
	shcap_moments_workspace *mw = shcap_moments_alloc(m->p, m->q);
	struct shcap_moments mo;
	int r = x && st && mw ? 0 : SHCAP_ENOMEM;

	*worst = 0;
	if (!r)
		memcpy(x, m->x0, 3 * nc * sizeof *x);
	for (int i = 0; i < n; i++) {
		double F[3];
		if (!r)
			r = shcap_stepper_advance(st, &now, t[i], x, &h, NULL);
		/* the load of this state: its velocity evaluated once more */
		if (!r)
			r = shcap_capsule_velocity(cap, now, x, u);
		if (!r)
			r = shcap_moments_eval(mw, now, 0, sc->ca, x, u, NULL, &mo);
		if (r) {
			y[i] = NAN, *worst = INFINITY;
			continue;
		}
		shcap_capsule_load_force(cap, F);
		y[i] = mo.centroid[1];
		*worst = fmax(*worst, balance(F, sc->gravity, mo.volume));
	}
	if (r)
		printf("# run failed: %s\n", shcap_errmsg());
	shcap_moments_free(mw);
	shcap_stepper_free(st);
	shcap_capsule_free(cap);
	free(x);
	return r;
}

static void hadamard_rybczynski(void)
{
	struct shcap_scene sc = { .ca = 1, .flow = SHCAP_FLOW_NONE, .wall = 0,
	                          .law = SHCAP_LAW_TENSION, .skalak_c = 1, .lambda = 1,
	                          .gravity = { 0.03, -0.1, 0.02 } };
	const double lam[2] = { 1, 5 };
	double U[3], F[3], V;

	for (int i = 0; i < 2; i++) {
		double want = 2.0 / 3 * (1 + lam[i]) / (2 + 3 * lam[i]), e = 0;
		sc.lambda = lam[i];
		settle_once(8, 3, &sc, U, F, &V);
		for (int k = 0; k < 3; k++)
			e = fmax(e, fabs(U[k] - want * sc.gravity[k]) / (want * norm3(sc.gravity)));
		/* measured 2e-15 (lambda 1) and 6e-12 (lambda 5, the equation solved to 1e-12) */
		ok(e <= 1e-10, "Hadamard-Rybczynski, drop lambda = %g, p = 8, G = (0.03, -0.1, "
		   "0.02): U = %.6f G (exact %.6f), all components, relative error %.1e <= 1e-10",
		   lam[i], U[1] / sc.gravity[1], want, e);
		/* measured 3e-15 */
		ok(balance(F, sc.gravity, V) <= 1e-12, "force balance, drop lambda = %g: int f dS = "
		   "G V to %.1e (<= 1e-12)", lam[i], balance(F, sc.gravity, V));
	}
}

static void stokes_capsule(void)
{
	struct shcap_scene sc = { .ca = 1, .flow = SHCAP_FLOW_NONE, .wall = 0,
	                          .law = SHCAP_LAW_NEOHOOKEAN, .skalak_c = 1, .lambda = 1,
	                          .gravity = { 0, -0.05, 0 } };
	const double t[4] = { 0.5, 4, 7, 8 }, want = 2.0 / 9 * 0.05;
	shcap_mesh *m = sphere(8, 3);
	double y[4], worst;

	for (int law = SHCAP_LAW_NEOHOOKEAN; law <= SHCAP_LAW_SKALAK; law++) {
		sc.law = law;
		run(m, &sc, 1e-8, t, 4, y, &worst);
		/* measured 6e-5 (neo-Hookean) and 4e-5 (Skalak C = 1): the O(G^2) deformation */
		ok_rel((y[2] - y[3]) / (t[3] - t[2]), want, 3e-4,
		       "a %s capsule settles at the rigid sphere's Stokes velocity (2/9) |G| "
		       "(|G| = 0.05, unbounded, p = 8, mean over t = 7..8, rel 3e-4)",
		       law == SHCAP_LAW_SKALAK ? "Skalak" : "neo-Hookean");
		/* measured 3e-15 */
		ok(worst <= 1e-12, "force balance in every state of the %s run: int f dS = G V "
		   "to %.1e (<= 1e-12)", law == SHCAP_LAW_SKALAK ? "Skalak" : "neo-Hookean", worst);
	}
	shcap_mesh_free(m);
}

/* A deformed capsule in shear near the wall, with bending and a viscosity contrast:
 * the load still carries exactly the buoyancy. */
static void balance_everywhere(void)
{
	struct shcap_scene sc = { .ca = 0.2, .omega = 1, .flow = SHCAP_FLOW_SHEAR, .wall = 1,
	                          .law = SHCAP_LAW_SKALAK, .skalak_c = 1, .lambda = 1,
	                          .kb = 0.02, .gravity = { 0.1, -0.5, 0.05 } };
	struct shcap_mesh_spec spec;
	shcap_mesh *m = NULL;
	const double t[3] = { 0.1, 0.3, 0.5 };
	double y[3], worst = INFINITY;

	shcap_mesh_spec_default(&spec);
	spec.p = 6, spec.height = 2, spec.shape = SHCAP_MESH_ELLIPSOID;
	spec.axes[0] = 1.2, spec.axes[1] = 0.9, spec.axes[2] = 1;
	if (!shcap_mesh_build(&spec, &m))
		run(m, &sc, 1e-6, t, 3, y, &worst);
	/* measured 7e-10 at p = 6: on a shape that is not a sphere the area element is not
	 * band-limited and the divergence theorem holds to the quadrature's accuracy */
	ok(worst <= 5e-9, "force balance in every state of an ellipsoid in oscillating shear "
	   "near the wall, Skalak, bending: int f dS = G V to %.1e (<= 5e-9); its centre "
	   "went from y = 2 to %.4f", worst, y[2]);
	shcap_mesh_free(m);
}

static void wall_normal(void)
{
	struct shcap_scene sc = { .ca = 1, .flow = SHCAP_FLOW_NONE, .wall = 1, .skalak_c = 1,
	                          .gravity = { 0, -0.1, 0 } };
	const double h[3] = { 1.5, 2, 4 };
	double e[3];

	ok_rel(brenner(cosh(1.0)), 3.0361, 2e-5, "Brenner's beta at alpha = 1: his table's 3.0361");
	ok_rel(brenner(cosh(2.0)), 1.4129, 4e-5, "Brenner's beta at alpha = 2: his table's 1.4129");
	for (int i = 0; i < 3; i++) {
		double want = -0.1 * 2.0 / 9 / brenner(h[i]);
		/* measured 5e-8, 6e-9, 2e-9: the extrapolation's remainder */
		ok_rel(rigid_velocity(8, h[i], sc, 1), want, 5e-6, "a rigid sphere settles onto "
		       "the wall at h = %g at Brenner's (2/9) |G| / beta (beta = %.6f; p = 8, rel "
		       "5e-6)", h[i], brenner(h[i]));
	}
	/* at a gap of 0.2 a the image quadrature needs the degree */
	for (int i = 0; i < 3; i++)
		e[i] = fabs(rigid_velocity(4 + 2 * i, 1.2, sc, 1) / (-0.1 * 2.0 / 9 / brenner(1.2)) - 1);
	ok(e[0] < 2e-2 && e[1] < e[0] / 4 && e[2] < e[1] / 4 && e[2] < 2e-4,
	   "convergence in p at h = 1.2 (gap 0.2 a) against Brenner: relative errors %.1e, "
	   "%.1e, %.1e at p = 4, 6, 8 (each 4x smaller, the last < 2e-4)", e[0], e[1], e[2]);
}

static void wall_parallel(void)
{
	struct shcap_scene sc = { .ca = 1, .flow = SHCAP_FLOW_NONE, .wall = 1, .skalak_c = 1,
	                          .gravity = { 0.1, 0, 0 } };
	const double h[3] = { 3, 5, 10 };

	for (int i = 0; i < 3; i++) {
		double want = 0.1 * 2.0 / 9 * faxen(h[i]), tol = pow(h[i], -6) + 2e-6;
		/* measured 2.4e-4, 1e-5 (0.17 and 0.16 (a/h)^6), and 6e-7 */
		ok_rel(rigid_velocity(8, h[i], sc, 0), want, tol, "a rigid sphere settles parallel "
		       "to the wall at h = %g at the far-field mobility of Faxen and Goldman, Cox & "
		       "Brenner, %.6f (2/9) |G| (p = 8, rel (a/h)^6 + 2e-6 = %.1e)", h[i],
		       faxen(h[i]), tol);
	}
}

static void off(void)
{
	struct shcap_scene sc = { .ca = 0.3, .omega = 1, .wall = 1, .law = SHCAP_LAW_NEOHOOKEAN,
	                          .skalak_c = 1, .lambda = 1 };
	struct shcap_scene sg = sc;
	shcap_mesh *m = sphere(6, 2);
	shcap_capsule *a = shcap_capsule_alloc(m->p, m->q, m->ref, &sc);
	shcap_capsule *b, *g;
	shcap_sphereop *oa, *og;
	double *x = malloc(9 * m->ncoef * sizeof *x), *ua = x + 3 * m->ncoef, *ub = ua + 3 * m->ncoef;
	double ba[4], bg[4], ta, tg, same = 1;

	sg.gravity[1] = -0.3;
	b = shcap_capsule_alloc(m->p, m->q, m->ref, &sc);
	g = shcap_capsule_alloc(m->p, m->q, m->ref, &sg);
	for (size_t i = 0; i < 3 * m->ncoef; i++) /* a sheared shape */
		x[i] = m->x0[i] + (i < m->ncoef ? 0.1 * m->x0[m->ncoef + i] : 0);
	shcap_capsule_velocity(a, 0.3, x, ua);
	shcap_capsule_velocity(b, 0.3, x, ub);
	ok(!memcmp(ua, ub, 3 * m->ncoef * sizeof *ua) &&
	   !strcmp(shcap_capsule_terms(a), "single-layer blake-image neo-hookean") &&
	   !strcmp(shcap_capsule_terms(g), "single-layer blake-image neo-hookean gravity"),
	   "G = 0: no term (terms '%s'), velocity bit for bit; G != 0: '%s'",
	   shcap_capsule_terms(a), shcap_capsule_terms(g));
	oa = shcap_sphereop_alloc(m->p, m->q, m->ref, &sc);
	og = shcap_sphereop_alloc(m->p, m->q, m->ref, &sg);
	for (int n = 1; oa && og && n <= m->p; n++) {
		shcap_sphereop_rates(oa, n, ba, &ta);
		shcap_sphereop_rates(og, n, bg, &tg);
		same = same && !memcmp(ba, bg, sizeof ba) && ta == tg;
	}
	ok(oa && og && same, "the implicit methods' sphere operator with G != 0 is that of "
	   "G = 0 (the settling is explicit), every degree, bit for bit");
	shcap_sphereop_free(oa);
	shcap_sphereop_free(og);
	shcap_capsule_free(a);
	shcap_capsule_free(b);
	shcap_capsule_free(g);
	shcap_mesh_free(m);
	free(x);
}

static void scene_attr(void)
{
	struct shcap_run_params p, q;
	char *path = scratch_name("t-gravity", "scene");
	shcap_h5 *f = NULL;
	int st;

	shcap_params_defaults(&p);
	p.scene.ca = 0.15, p.height = 2, p.t_end = 1, p.dt_out = 0.1;
	p.scene.gravity[0] = 60, p.scene.gravity[1] = -80; /* |G| = 100 */
	st = shcap_params_check(&p);
	p.scene.gravity[2] = 1;
	ok(!st && shcap_params_check(&p) == SHCAP_EINVAL && strstr(shcap_errmsg(), "gravity"),
	   "|G| = 100 passes, |G| = 100.005 is refused naming gravity ('%s')", shcap_errmsg());
	p.scene.gravity[2] = NAN;
	ok(shcap_params_check(&p) == SHCAP_EINVAL, "a NaN component of G is refused");
	p.scene.gravity[0] = 0.1, p.scene.gravity[1] = -1.0 / 3, p.scene.gravity[2] = 1e-300;
	st = path ? shcap_h5_create(path, &f) : SHCAP_ENOMEM;
	if (!st && !(st = shcap_params_write(f, &p)))
		st = shcap_h5_commit(f);
	else
		shcap_h5_abort(f);
	if (!st && !(st = shcap_h5_open(path, &f))) {
		st = shcap_params_read(f, &q);
		shcap_h5_close(f);
	}
	ok(!st && !memcmp(q.scene.gravity, p.scene.gravity, sizeof p.scene.gravity) &&
	   shcap_params_compare(&p, &q) == 0, "/scene@gravity reads back bit for bit (%s)",
	   st ? shcap_errmsg() : "ok");
	q.scene.gravity[1] = -0.3;
	ok(shcap_params_compare(&p, &q) == SHCAP_EINVAL && strstr(shcap_errmsg(), "gravity"),
	   "another G on --resume is refused: '%s'", shcap_errmsg());
	if (path)
		remove(path);
	free(path);
}

int main(void)
{
	/* line by line: a run that a broken operator slows down still shows what failed */
	setvbuf(stdout, NULL, _IOLBF, 0);
	scene_attr();
	off(); /* before the runs, whose implicit steps use that operator */
	hadamard_rybczynski();
	stokes_capsule();
	balance_everywhere();
	wall_normal();
	wall_parallel();
	return done_testing();
}
