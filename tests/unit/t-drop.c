/* Drops (--law tension: a uniform interfacial tension, Ca = mu gamma a / sigma), viscosity
 * ratio 1, 0.2 and 5 (the double layer, bie.h), unbounded: in steady shear at small Ca
 * the Taylor deformation is Taylor's D = (19 lambda + 16)/(16 lambda + 16) Ca (Taylor
 * 1932), 35/32 Ca at lambda 1; without flow a slightly ellipsoidal drop relaxes at
 * Rallison's rate 40 (lambda + 1)/((2 lambda + 3)(19 lambda + 16)) sigma/(mu a), 16/35 at
 * lambda 1 (Rallison 1984, Annu. Rev. Fluid Mech. 16, eq. 3.4); the volume is
 * kept; the grid, moved rigidly along the surface (capsule.c), stays smooth over a long
 * run in shear while the fluid tank-treads (the top degrees hold almost no energy), and
 * the stored velocity is the fluid's, not the grid's. The steady drops' particle
 * stresslet, the double layer included for lambda != 1 (moments.h), gives Taylor's (1932)
 * emulsion viscosity and the normal stress differences of Schowalter, Chaffey & Brenner
 * (1968) at order Ca². TAP on stdout. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "capsule.h"
#include "membrane.h"
#include "mesh.h"
#include "moments.h"
#include "run.h"
#include "sht.h"
#include "status.h"
#include "stepper.h"
#include "tap.h"

struct run {
	shcap_mesh *m;
	shcap_capsule *cap;
	shcap_stepper *st;
	shcap_moments_workspace *mw;
	double *x, *u, t, h;
};

static int run_init(struct run *r, const struct shcap_scene *sc, double e, int p, double tol)
{
	struct shcap_mesh_spec spec;

	memset(r, 0, sizeof *r);
	shcap_mesh_spec_default(&spec);
	spec.p = p;
	if (e > 0) {
		spec.shape = SHCAP_MESH_ELLIPSOID;
		spec.axes[0] = 1 + e, spec.axes[1] = spec.axes[2] = 1 / sqrt(1 + e);
	}
	if (shcap_mesh_build(&spec, &r->m))
		return 1;
	r->x = malloc(6 * r->m->ncoef * sizeof *r->x);
	r->u = r->x ? r->x + 3 * r->m->ncoef : NULL;
	r->cap = shcap_capsule_alloc(p, r->m->q, r->m->ref, sc);
	/* the integral equation (lambda != 1) to the tolerance shcap-step ties to tol */
	if (r->cap && shcap_capsule_set_solve_tol(r->cap, shcap_run_solve_tol(tol)))
		return 1;
	r->st = r->cap ? shcap_stepper_alloc(r->cap, SHCAP_METHOD_IMEX4, tol, NULL) : NULL;
	r->mw = shcap_moments_alloc(p, r->m->q);
	if (!r->x || !r->st || !r->mw)
		return 1;
	memcpy(r->x, r->m->x0, 3 * r->m->ncoef * sizeof *r->x);
	return 0;
}

/* Advance to t1 and measure (the velocity stored: the fluid's); NaN on failure. */
static int run_to(struct run *r, double t1, struct shcap_moments *mo)
{
	const struct shcap_scene *sc = shcap_capsule_scene(r->cap);
	int st = shcap_stepper_advance(r->st, &r->t, t1, r->x, &r->h, NULL);

	if (!st)
		st = shcap_capsule_velocity(r->cap, r->t, r->x, r->u);
	if (!st)
		st = shcap_moments_eval(r->mw, r->t, shcap_scene_shear(sc, r->t), sc->ca, r->x,
		                        r->u, NULL, mo);
	if (st) {
		printf("# run failed at t = %g: %s\n", r->t, shcap_errmsg());
		mo->d_taylor = mo->volume = mo->velocity[0] = NAN;
	}
	return st;
}

static void run_free(struct run *r)
{
	shcap_moments_free(r->mw);
	shcap_stepper_free(r->st);
	shcap_capsule_free(r->cap);
	shcap_mesh_free(r->m);
	free(r->x);
}

static const double V0 = 4 * M_PI / 3;

/* Small-Ca limits of a drop in steady shear, unit σ a² for S (see taylor_contrast):
 * Taylor's S_xy/Ca and Schowalter, Chaffey & Brenner's N1, N2/(φ μ γ Ca). */
static double taylor_sxy(double l) { return 2 * M_PI / 3 * (2 + 5 * l) / (1 + l); }
static double scb_n1(double l) { return (19 * l + 16) * (19 * l + 16) / (40 * (l + 1) * (l + 1)); }
static double scb_n2(double l)
{
	return -(19 * l + 16) * (29 * l * l + 61 * l + 50) / (280 * (l + 1) * (l + 1) * (l + 1));
}

/* What a steady drop in unbounded shear at Ca gives, divided by Ca: D, the stresslet's
 * shear component and its normal stress differences (NaN if the run fails). */
struct steady { double d, sxy, n1, n2; };

/* The load on the fluid of the drop x (the tension law, membrane.h) into f, and the
 * moments with its double layer (shcap_moments_eval_lambda). */
static int steady_moments(struct run *r, double *f, struct shcap_moments *mo)
{
	const struct shcap_scene *sc = shcap_capsule_scene(r->cap);
	shcap_membrane *mem = shcap_membrane_alloc(r->m->p, r->m->q, r->m->ref, sc->law, 0);
	int st = mem ? shcap_membrane_load(mem, r->x, f, NULL) : 1;

	if (!st)
		st = shcap_moments_eval_lambda(r->mw, r->t, 1, sc->ca, sc->lambda, r->x, r->u, f, mo);
	shcap_membrane_free(mem);
	return st;
}

static struct steady steady_drop(double lambda, double ca)
{
	struct shcap_scene sc = { .ca = ca, .law = SHCAP_LAW_TENSION, .wall = 0, .lambda = lambda };
	struct shcap_moments mo = { 0 };
	struct steady out = { NAN, NAN, NAN, NAN };
	struct run r;
	int st = run_init(&r, &sc, 0, 6, 1e-7);
	double *f = st ? NULL : malloc(3 * (size_t)r.m->nlat_fine * r.m->nlon_fine * sizeof *f);

	ok(st == 0 && run_to(&r, 1, &mo) == 0, "drop, lambda %g, Ca %g, p = 6: runs to t = 1",
	   lambda, ca);
	ok_rel(mo.volume, V0, 1e-8, "volume kept to 1e-8 (measured up to 3e-9 at p 6, tol 1e-7)");
	{
		long solves, total;
		int most;
		shcap_capsule_solve_iterations(r.cap, &solves, &total, &most);
		printf("# %ld evaluations, %ld solves, %ld GMRES iterations (%.2f per solve, most %d)\n",
		       shcap_capsule_evals(r.cap), solves, total, (double)total / solves, most);
	}
	if (!st && f && isfinite(mo.volume) && steady_moments(&r, f, &mo) == 0)
		out = (struct steady){ mo.d_taylor / ca, mo.stresslet[0][1] / ca,
		                       (mo.stresslet[0][0] - mo.stresslet[1][1]) / ca,
		                       (mo.stresslet[1][1] - mo.stresslet[2][2]) / ca };
	printf("# S/Ca: xy %.10g, xx - yy %.6g, yy - zz %.6g, xz %.3g, yz %.3g\n", out.sxy,
	       out.n1, out.n2, mo.stresslet[0][2] / ca, mo.stresslet[1][2] / ca);
	free(f);
	run_free(&r);
	return out;
}

/* With a viscosity contrast the next term of D in Ca is larger (relative 1.4e-3 at
 * lambda 5, Ca 0.01, 3.4e-4 at 0.005, 5.6e-3 at 0.02: exactly Ca²), so the first-order
 * coefficient is extrapolated from Ca 0.01 and 0.005: measured to 3.9e-9 at lambda 0.2
 * and 1.3e-6 at lambda 5 (p = 6, tol 1e-7), where 2e-8 and 5e-6 are 5.2 and 3.7 times
 * those.
 * The same runs give the particle stresslet with its double layer (moments.h): Taylor's
 * (1932) emulsion viscosity, S = (4π/3) μ a³ (2 + 5λ)/(1 + λ) E, with E_xy = 1/2 and
 * μ γ a³ = Ca σ a², is S_xy/Ca -> (2π/3)(2 + 5λ)/(1 + λ) as Ca -> 0. S_xy is odd in Ca
 * (reversing the flow mirrors x), so its next term is Ca² and the same Richardson
 * extrapolation holds: measured to 1.5e-7 at lambda 0.2 and 1.0e-6 at lambda 5, where
 * 6e-7 and 5e-6 are 4 and 5 times those. The normal stress differences are even in Ca, of order
 * Ca² (their next term Ca⁴): with the particle stress S/V_box and φ = V/V_box,
 * Schowalter, Chaffey & Brenner (1968, J. Colloid Interface Sci. 26, 152) give
 *     N1/(φ μ γ) = (S_xx − S_yy)/(Ca V) =  Ca (19λ + 16)²/(40 (λ + 1)²),
 *     N2/(φ μ γ) = (S_yy − S_zz)/(Ca V) = −Ca (19λ + 16)(29λ² + 61λ + 50)/(280 (λ + 1)³).
 * At lambda 5 their Ca² term is large (relative 3.2e-3 and 3.6e-3 at Ca 0.01, 5.8e-4
 * and 6.7e-4 at 0.005), so they are extrapolated as D is: measured to 2.8e-4 and
 * 3.1e-4 (what is left is the discretisation's, p = 6). At lambda 0.2 the Ca² term is
 * small and Ca 0.005 holds a part of the stresslet so small (7e-4 σ a²) that the step
 * tolerance shows (1.2e-3): there Ca 0.01 alone, measured to 3.5e-4 and 3.2e-4. ntol
 * 1e-3 is 2.8 to 3.6 times each. (shcap-step through the same scene, as
 * tests/t0355-lambda-tools.sh runs it, gives the same numbers.) */
static void taylor_contrast(double lambda, double tol, double stol, double ntol, int xn)
{
	struct steady r1 = steady_drop(lambda, 0.01), r2 = steady_drop(lambda, 0.005);
	/* N/(Ca² V) at Ca 0.01, or extrapolated to Ca -> 0 from 0.01 and 0.005 */
	double n1 = xn ? (4 * r2.n1 / 0.005 - r1.n1 / 0.01) / 3 : r1.n1 / 0.01;
	double n2 = xn ? (4 * r2.n2 / 0.005 - r1.n2 / 0.01) / 3 : r1.n2 / 0.01;
	const char *how = xn ? "Richardson from Ca 0.01 and 0.005" : "Ca 0.01";

	ok_rel((4 * r2.d - r1.d) / 3, (19 * lambda + 16) / (16 * lambda + 16), tol, "D/Ca -> "
	       "(19 lambda + 16)/(16 lambda + 16) as Ca -> 0 (Taylor 1932; lambda = %g, "
	       "Richardson from Ca 0.01 and 0.005; rel %g)", lambda, tol);
	ok_rel((4 * r2.sxy - r1.sxy) / 3, taylor_sxy(lambda), stol, "S_xy/Ca -> (2 pi/3)(2 + "
	       "5 lambda)/(1 + lambda) as Ca -> 0, the stresslet with its double layer (Taylor "
	       "1932; lambda = %g, Richardson; rel %g)", lambda, stol);
	ok_rel(n1 / V0, scb_n1(lambda), ntol, "N1/(phi mu gamma Ca) = (S_xx - S_yy)/(Ca² V) -> "
	       "(19 lambda + 16)^2/(40 (lambda + 1)^2) (Schowalter, Chaffey & Brenner 1968; "
	       "lambda = %g, %s; rel %g)", lambda, how, ntol);
	ok_rel(n2 / V0, scb_n2(lambda), ntol, "N2/(phi mu gamma Ca) = (S_yy - S_zz)/(Ca² V) -> "
	       "-(19 lambda + 16)(29 lambda^2 + 61 lambda + 50)/(280 (lambda + 1)^3) "
	       "(Schowalter, Chaffey & Brenner 1968; lambda = %g, %s; rel %g)", lambda, how, ntol);
}

/* The stresslet of the steady drop of taylor() (p 8, tol 1e-8, one Ca: no Richardson);
 * see taylor_contrast. */
static void taylor_stresslet(struct run *r, double lambda)
{
	double *f = malloc(3 * (size_t)r->m->nlat_fine * r->m->nlon_fine * sizeof *f);
	struct shcap_moments mo;
	int st = f ? steady_moments(r, f, &mo) : 1;
	const double ca = shcap_capsule_scene(r->cap)->ca;

	ok(st == 0, "the load and the stresslet of the steady drop");
	/* measured at lambda 1, Ca 0.01: 7.328659 against 7.330383, 2.35e-4, the term in
	 * Ca² (2.2e-4 and 8.9e-4 at lambda 0.2 and 5, p 6), where 1e-3 is 4.3 times it;
	 * N1 and N2 to 5.0e-5 and 2.1e-4, where 1e-3 is 4.7 times the larger */
	ok_rel(st ? NAN : mo.stresslet[0][1] / ca, taylor_sxy(lambda), 1e-3, "S_xy/Ca = (2 "
	       "pi/3)(2 + 5 lambda)/(1 + lambda) (Taylor 1932; lambda %g, Ca %g; rel 1e-3)",
	       lambda, ca);
	ok_rel(st ? NAN : (mo.stresslet[0][0] - mo.stresslet[1][1]) / (ca * V0),
	       ca * scb_n1(lambda), 1e-3, "N1/(phi mu gamma) (Schowalter, Chaffey & Brenner "
	       "1968; lambda %g, Ca %g; rel 1e-3)", lambda, ca);
	ok_rel(st ? NAN : (mo.stresslet[1][1] - mo.stresslet[2][2]) / (ca * V0),
	       ca * scb_n2(lambda), 1e-3, "N2/(phi mu gamma) (Schowalter, Chaffey & Brenner "
	       "1968; lambda %g, Ca %g; rel 1e-3)", lambda, ca);
	free(f);
}

static void taylor(double lambda, double tol)
{
	struct shcap_scene sc = { .ca = 0.01, .law = SHCAP_LAW_TENSION, .wall = 0, .lambda = lambda };
	struct shcap_moments mo;
	struct run r;

	if (!ok(run_init(&r, &sc, 0, 8, 1e-8) == 0, "drop, Ca = 0.01, lambda %g, p = 8: set up", lambda)) {
		run_free(&r);
		return;
	}
	ok(run_to(&r, 1, &mo) == 0, "runs to t = 1 (about 45 relaxation times)");
	/* measured 0.01093798 against 0.01093750: 4.4e-5 (the higher-order terms in Ca:
	 * Ca = 0.1 gives 4.6e-3, a hundredfold for tenfold Ca); 2e-4 is 4.6 times that */
	ok_rel(mo.d_taylor, (19 * lambda + 16) / (16 * lambda + 16) * sc.ca, tol, "steady D = "
	       "(19 lambda + 16)/(16 lambda + 16) Ca (Taylor, lambda = %g; rel %g)", lambda, tol);
	ok_rel(mo.volume, V0, 2e-9, "volume kept to 2e-9 (measured 3.6e-10)");
	/* the centre sits at height 2 where the shear flow moves at 2: the drop moves with
	 * it, and the stored velocity is the fluid's (the grid moves rigidly too) */
	ok_rel(mo.velocity[0], 2, 1e-12, "centroid velocity U_x = 2, the flow at the centre "
	       "(measured 2e-15)");
	taylor_stresslet(&r, lambda);
	run_free(&r);
}

static void relaxation(double lambda, double tol)
{
	struct shcap_scene sc = { .ca = 1, .law = SHCAP_LAW_TENSION, .wall = 0, .lambda = lambda,
	                          .flow = SHCAP_FLOW_NONE };
	const double want = 40 * (lambda + 1) / ((2 * lambda + 3) * (19 * lambda + 16));
	struct shcap_moments m1, m2;
	struct run r;
	double rate;

	if (!ok(run_init(&r, &sc, 0.0005, 8, 1e-10) == 0, "relaxing drop, e = 0.0005: set up")) {
		run_free(&r);
		return;
	}
	ok(run_to(&r, 4 * 0.457 / want, &m1) == 0 && run_to(&r, 5 * 0.457 / want, &m2) == 0,
	   "relaxes to t = %g", 5 * 0.457 / want);
	rate = log(m1.d_taylor / m2.d_taylor) / (0.457 / want);
	/* measured 0.457119 against 16/35 = 0.457143: 5.2e-5, an independent check of the
	 * tension law, the single layer and the time unit of --flow none; 5.4e-5 and 4.3e-5
	 * at lambda 0.2 and 5 (the times scaled to the rate); 2e-4 is 3.7 times the largest */
	ok_rel(rate, want, tol, "D decays at Rallison's rate %.6f sigma/(mu a) (lambda = %g; "
	       "rel %g)", want, lambda, tol);
	ok_rel(m2.volume, V0, 1e-11, "volume kept to 1e-11 (measured 1.5e-13)");
	run_free(&r);
}

static void long_shear(void)
{
	struct shcap_scene sc = { .ca = 0.15, .law = SHCAP_LAW_TENSION, .wall = 0, .lambda = 1 };
	struct shcap_moments mo;
	struct run r;
	double top1, top2;

	if (!ok(run_init(&r, &sc, 0, 8, 1e-6) == 0, "drop, Ca = 0.15, p = 8: set up")) {
		run_free(&r);
		return;
	}
	ok(run_to(&r, 2.5, &mo) == 0, "steady by t = 2.5");
	top1 = shcap_capsule_top_energy(8, r.x);
	ok(run_to(&r, 10, &mo) == 0, "runs to t = 10 (the fluid tank-treads about 1.5 turns)");
	top2 = shcap_capsule_top_energy(8, r.x);
	/* measured 6.5e-6 at t = 2.5, 8.6e-6 at t = 10 (1.33 times): the shape is steady,
	 * its spectrum grows slowly as the grid turns through it at p = 8 (at p = 12 the
	 * volume then holds to 7e-7 over t = 20); points moved with the fluid drift in
	 * volume from t ~ 2 */
	ok(top2 < 2 * top1, "grid smooth: the top-degree energy %.3g at t = 10 is that of the "
	   "steady shape at t = 2.5 (%.3g; < 2 times)", top2, top1);
	/* measured 3.7e-5 */
	ok_rel(mo.volume, V0, 1e-4, "volume kept to 1e-4 over t = 10 at p = 8");
	run_free(&r);
}

int main(void)
{
	taylor(1, 2e-4);
	relaxation(1, 2e-4);
	taylor_contrast(0.2, 2e-8, 6e-7, 1e-3, 0);
	taylor_contrast(5, 5e-6, 5e-6, 1e-3, 1);
	relaxation(0.2, 2e-4);
	relaxation(5, 2e-4);
	long_shear();
	return done_testing();
}
