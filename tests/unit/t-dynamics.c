/* Dynamics of the capsule against exact and published facts (DESIGN §7, §9; issue 3):
 * unbounded steady shear at Ca = 0.15 follows the independent reference D(t) and reaches
 * the published steady Taylor D (0.26-0.28); early times D ~ t/2; small Ca gives
 * D ~ (25/12) Ca; volume is conserved; D converges with p; far from a wall the capsule
 * behaves as unbounded, near it it migrates away; the stiff Ca = 0.005 runs with steps
 * set by accuracy (imex4) at a step count comparable with Ca = 0.15. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "capsule.h"
#include "membrane.h"
#include "moments.h"
#include "sht.h"
#include "stepper.h"
#include "tap.h"

struct sim {
	int p;
	shcap_capsule *cap;
	shcap_stepper *st;
	shcap_moments_workspace *mw;
	double *x, t, h;
	struct shcap_moments m;
};

static void sphere(int p, double H, double *x)
{
	size_t nc = shcap_sht_ncoef(p);
	double s = sqrt(4 * M_PI / 3);

	memset(x, 0, 3 * nc * sizeof *x);
	x[shcap_sht_index(1, 1)] = s;
	x[nc + shcap_sht_index(1, -1)] = s;
	x[nc] = H * sqrt(4 * M_PI); /* y of the centre: Y_00 = 1/sqrt(4 pi) */
	x[2 * nc + shcap_sht_index(1, 0)] = s;
}

static int sim_init(struct sim *s, int p, double ca, int wall, double H, int method, double tol)
{
	struct shcap_scene sc = { .ca = ca, .omega = 0, .wall = wall,
	                          .law = SHCAP_LAW_NEOHOOKEAN };
	size_t n = 3 * shcap_sht_ncoef(p);

	memset(s, 0, sizeof *s);
	s->p = p;
	s->x = malloc(n * sizeof *s->x);
	sphere(p, H, s->x);
	s->cap = shcap_capsule_alloc(p, 2 * p, s->x, &sc);
	s->st = s->cap ? shcap_stepper_alloc(s->cap, method, tol, NULL) : NULL;
	s->mw = shcap_moments_alloc(p, 2 * p);
	return s->st && s->mw ? 0 : -1;
}

/* advance to t1 and measure */
static int sim_to(struct sim *s, double t1)
{
	int r = shcap_stepper_advance(s->st, &s->t, t1, s->x, &s->h, NULL);
	if (!r)
		r = shcap_moments_eval(s->mw, s->t, 1, shcap_capsule_scene(s->cap)->ca, s->x, NULL,
		                       NULL, &s->m);
	return r;
}

static void sim_free(struct sim *s)
{
	shcap_stepper_free(s->st);
	shcap_capsule_free(s->cap);
	shcap_moments_free(s->mw);
	free(s->x);
}

/* D(t) of the independent p = 8 run in shared/reference (the same discretisation) */
static const double ref_t[] = { 0.5, 1, 1.5, 2, 2.5, 3, 3.5, 4 };
static const double ref_d[] = { 0.16987, 0.23445, 0.25870, 0.26761,
                                0.27067, 0.27164, 0.27189, 0.27194 };

static void unbounded_shear(int method, int nref)
{
	struct sim s;
	double worst = 0, V0;

	if (!ok(sim_init(&s, 8, 0.15, 0, 0, method, 1e-6) == 0, "%s: set up p = 8, Ca = 0.15",
	        shcap_stepper_method_name(method)))
		return;
	/* the membrane starts stress-free: D = t/2 + O(t^2), ~0.6% low at t = 0.01 */
	sim_to(&s, 0.01);
	V0 = 4 * M_PI / 3;
	ok_rel(s.m.d_taylor, 0.01 / 2, 0.01, "%s: early time D = t/2 (t = 0.01, 1%%)",
	       shcap_stepper_method_name(method));
	for (int i = 0; i < nref; i++) {
		if (sim_to(&s, ref_t[i]))
			break;
		worst = fmax(worst, fabs(s.m.d_taylor - ref_d[i]));
	}
	ok_abs(worst, 0, 3e-4, "%s: D(t) follows the independent reference run, t = 0.5..%g "
	       "(abs 3e-4; the reference holds ~3 digits)", shcap_stepper_method_name(method),
	       ref_t[nref - 1]);
	if (nref == 8)
		ok(s.m.d_taylor > 0.26 && s.m.d_taylor < 0.28,
		   "%s: steady Taylor D = %.4f within the published 0.26-0.28",
		   shcap_stepper_method_name(method), s.m.d_taylor);
	ok_rel(s.m.volume, V0, 1e-4, "%s: volume conserved to 1e-4 over t = %g",
	       shcap_stepper_method_name(method), ref_t[nref - 1]);
	sim_free(&s);
}

static void small_ca(void)
{
	struct sim s;
	double ca = 0.01;

	if (!ok(sim_init(&s, 8, ca, 0, 0, SHCAP_METHOD_IMEX4, 1e-7) == 0, "set up Ca = 0.01"))
		return;
	sim_to(&s, 1);
	ok_rel(s.m.d_taylor, 25.0 / 12 * ca, 0.03,
	       "small deformation: steady D = (25/12) Ca at Ca = 0.01 (3%%)");
	sim_free(&s);
}

static void convergence_in_p(void)
{
	double d[3];
	int ps[3] = { 6, 8, 10 };

	for (int i = 0; i < 3; i++) {
		struct sim s;
		sim_init(&s, ps[i], 0.15, 0, 0, SHCAP_METHOD_IMEX4, 1e-7);
		sim_to(&s, 2);
		d[i] = s.m.d_taylor;
		sim_free(&s);
	}
	printf("# D(t=2): p=6 %.6f, p=8 %.6f, p=10 %.6f\n", d[0], d[1], d[2]);
	ok(fabs(d[1] - d[2]) < 0.5 * fabs(d[0] - d[2]) && fabs(d[1] - d[2]) < 1e-3,
	   "D(t = 2) converges as p grows: |D8 - D10| = %.2g < |D6 - D10|/2 = %.2g",
	   fabs(d[1] - d[2]), fabs(d[0] - d[2]) / 2);
}

static void wall(void)
{
	struct sim far, free_sp, near;
	double h1;

	sim_init(&far, 8, 0.15, 1, 20, SHCAP_METHOD_IMEX4, 1e-6);
	sim_init(&free_sp, 8, 0.15, 0, 20, SHCAP_METHOD_IMEX4, 1e-6);
	sim_to(&far, 1);
	sim_to(&free_sp, 1);
	ok_abs(far.m.d_taylor - free_sp.m.d_taylor, 0, 2e-3,
	       "H = 20: the wall changes D(t = 1) by less than 2e-3 (O((a/h)^3))");
	ok_abs(far.m.centroid[1] - 20, 0, 1e-4, "H = 20: no measurable migration by t = 1");
	sim_free(&far);
	sim_free(&free_sp);

	sim_init(&near, 8, 0.15, 1, 2, SHCAP_METHOD_IMEX4, 1e-6);
	sim_to(&near, 1);
	h1 = near.m.centroid[1];
	sim_to(&near, 3);
	printf("# H = 2: h(1) = %.6f, h(3) = %.6f\n", h1, near.m.centroid[1]);
	ok(near.m.centroid[1] - h1 > 1e-3,
	   "H = 2, steady shear: the capsule migrates away from the wall (dh = %.3g over t 1..3)",
	   near.m.centroid[1] - h1);
	sim_free(&near);
}

static void stiff(void)
{
	struct sim soft, stiff;
	long n_soft, n_stiff;

	sim_init(&soft, 8, 0.15, 0, 0, SHCAP_METHOD_IMEX4, 1e-5);
	sim_init(&stiff, 8, 0.005, 0, 0, SHCAP_METHOD_IMEX4, 1e-5);
	sim_to(&soft, 2);
	ok(sim_to(&stiff, 2) == 0, "Ca = 0.005 (stiff) runs to t = 2 with imex4");
	n_soft = shcap_stepper_stats(soft.st)->steps + shcap_stepper_stats(soft.st)->rejected;
	n_stiff = shcap_stepper_stats(stiff.st)->steps + shcap_stepper_stats(stiff.st)->rejected;
	ok(n_stiff <= 3 * n_soft, "Ca = 0.005 takes %ld steps, at most 3x the %ld of Ca = 0.15",
	   n_stiff, n_soft);
	ok_rel(stiff.m.d_taylor, 25.0 / 12 * 0.005, 0.03, "Ca = 0.005: D = (25/12) Ca (3%%)");
	sim_free(&soft);
	sim_free(&stiff);
}

int main(void)
{
	unbounded_shear(SHCAP_METHOD_IMEX4, 8);
	unbounded_shear(SHCAP_METHOD_RKF45, 2);
	small_ca();
	convergence_in_p();
	wall();
	stiff();
	return done_testing();
}
