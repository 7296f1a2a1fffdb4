/* The per-run error estimate (estimate.h, stepper.h, issue 14): the companion's degree,
 * the space factor on spectra built to give known tail norms, the combination of the
 * two parts, and the stepper's accumulated error estimates against the true global
 * error of a short run (paper scene, p = 8): the sum must cover the error of every
 * method (ratio >= 1/2, the study's bound; each method's band is 3x either way of its
 * measured ratio) without exceeding it absurdly, and each method keeps its error near
 * what its tolerance gives. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "capsule.h"
#include "estimate.h"
#include "sht.h"
#include "stepper.h"
#include "tap.h"

static void test_degree(void)
{
	const int p[] = { 5, 6, 8, 9, 10, 12, 16, 20 }, pc[] = { -1, 4, 4, 5, 5, 6, 8, 10 };

	for (int i = 0; i < 8; i++)
		ok(shcap_estimate_degree(p[i]) == pc[i], "companion degree of p = %d is %d (got %d)",
		   p[i], pc[i], shcap_estimate_degree(p[i]));
}

/* u with one coefficient a at degree pc (component y) and one b at degree p (z): the
 * pair norms are then a and b exactly. */
static double factor_of(int p, int pc, double a, double b, double rest)
{
	size_t nc = shcap_sht_ncoef(p);
	double *u = calloc(3 * nc, sizeof *u), F;

	for (int n = 0; n < pc - 1; n++) /* lower degrees do not count */
		u[shcap_sht_index(n, 0)] = rest;
	u[nc + shcap_sht_index(pc, pc)] = a;
	u[2 * nc + shcap_sht_index(p - 1, -1)] = b;
	F = shcap_estimate_space_factor(p, pc, u);
	free(u);
	return F;
}

static void test_space_factor(void)
{
	ok_rel(factor_of(12, 6, 1e-2, 1e-5, 1), pow(1e-3, SHCAP_ESTIMATE_BETA), 1e-14,
	       "F = (tau_p/tau_pc)^beta for a fall of 1e-3");
	ok_rel(factor_of(16, 8, 3e-3, 3e-7, 0.5), pow(1e-4, SHCAP_ESTIMATE_BETA), 1e-14,
	       "F for a fall of 1e-4, whatever the lower degrees hold");
	ok(factor_of(12, 6, 1e-5, 1e-3, 1) == 1, "a rising spectrum gives F = 1 (no decay: the "
	   "companion's own difference)");
	ok(factor_of(12, 6, 0, 1e-3, 1) == 1, "nothing at degree pc, something at p: F = 1");
	ok(factor_of(12, 6, 0, 0, 1) == 0, "a velocity without degrees pc-1..p: F = 0");
	ok(SHCAP_ESTIMATE_BETA > 0.5 && SHCAP_ESTIMATE_BETA < 1, "beta between the square root "
	   "and the plain extrapolation (estimate.h)");
}

static void test_combine(void)
{
	ok_rel(shcap_estimate_error(1.0, 1.1, 1.0 + 1e-3, 0.2), 0.2 * 0.1 + 1e-3, 1e-12,
	       "F |q - q_pc| + |q_time - q|");
	ok_rel(shcap_estimate_error(-2.0, -2.5, -2.0 - 1e-4, 0.5), 0.25 + 1e-4, 1e-12,
	       "absolute values of both parts, whatever their signs");
	ok_rel(shcap_estimate_error(1.0, NAN, 1.5, 0.3), 0.5, 1e-15,
	       "a quantity the companion lacks: its time part alone");
	ok_rel(shcap_estimate_error(1.0, 0.5, NAN, 0.3), 0.15, 1e-15,
	       "a quantity the moved state lacks: its space part alone");
}

/* The paper's scene at p = 8 from the sphere at H = 2 to t = 0.5 (one output, so the
 * tolerance and not the output interval sets the steps): x and the error sum g. */
static int run_to(int method, double tol, double *x, double *g)
{
	const int p = 8;
	size_t nc = shcap_sht_ncoef(p);
	struct shcap_scene sc = { .ca = 0.15, .omega = 5.0 / 3, .wall = 1, .lambda = 1 };
	double s = sqrt(4 * M_PI / 3), t = 0, h = 0;
	int r = 1;

	memset(x, 0, 3 * nc * sizeof *x);
	x[shcap_sht_index(1, 1)] = s;
	x[nc + shcap_sht_index(1, -1)] = s;
	x[nc] = 2 * sqrt(4 * M_PI);
	x[2 * nc + shcap_sht_index(1, 0)] = s;
	shcap_capsule *cap = shcap_capsule_alloc(p, 2 * p, x, &sc);
	shcap_stepper *st = cap ? shcap_stepper_alloc(cap, method, tol, NULL) : NULL;
	if (st) {
		if (g)
			memset(g, 0, 3 * nc * sizeof *g);
		r = g && shcap_stepper_set_error_sum(st, g) ? 1
		                                          : shcap_stepper_advance(st, &t, 0.5, x, &h, NULL);
	}
	shcap_stepper_free(st);
	shcap_capsule_free(cap);
	return r;
}

/* |a - b| (b may be NULL) over the coefficients of degrees n0 .. p of the three
 * components of a degree-p field. */
static double norm_from(int p, int n0, const double *a, const double *b)
{
	size_t nc = shcap_sht_ncoef(p);
	double s = 0;

	for (int c = 0; c < 3; c++)
		for (size_t i = shcap_sht_ncoef(n0 - 1); n0 > 0 && i < nc; i++) {
			double d = a[c * nc + i] - (b ? b[c * nc + i] : 0);
			s += d * d;
		}
	for (int c = 0; c < 3 && n0 == 0; c++)
		for (size_t i = 0; i < nc; i++) {
			double d = a[c * nc + i] - (b ? b[c * nc + i] : 0);
			s += d * d;
		}
	return sqrt(s);
}

static double norm(const double *a, const double *b, size_t n)
{
	return norm_from((int)sqrt(n / 3.0) - 1, 0, a, b);
}

/* The sum of the step errors against the true error (a run at tol 1e-9), per method,
 * within 3x either way of the ratio measured: 3.08 (imex4), 120 (imex2), 3.14 (rkf45;
 * the imex sum is the error of the lower-order entry, larger by construction), every
 * lower bound at least the study's 1/2. In the stiff degrees 5-8 the sums are carried by
 * the linearised operator, so they decay as the true error does: measured 2.07, 14.1,
 * 2.51 (without the carrying imex2's was 74x and rkf45's 10x, and over two periods dN's
 * time part read 85x), bands 3x either way. A sum a quarter of its size (stepper.c, a
 * scratch copy) falls below every lower bound. Each method's true error at t = 0.5 is
 * held within 3.6x of what it is (2.75e-5 at imex4's tol 1e-4, 4.05e-5 at imex2's,
 * 3.9e-6 at rkf45's 1e-5). (This short run's steps are paced by their growth limit, not
 * by the tolerance: the error control itself is guarded by t0360's two periods.) The
 * sum also leaves the run itself unchanged, bit for bit. */
static void test_error_sum(void)
{
	const int methods[] = { SHCAP_METHOD_IMEX4, SHCAP_METHOD_IMEX2, SHCAP_METHOD_RKF45 };
	const double tols[] = { 1e-4, 1e-4, 1e-5 }, most[] = { 1e-4, 1.2e-4, 1.2e-5 };
	/* bands of est/err: all degrees, then degrees 5-8 */
	const double lo[] = { 1, 40, 1 }, hi[] = { 10, 400, 10 };
	const double lo5[] = { 0.7, 4.5, 0.8 }, hi5[] = { 7, 45, 8 };
	size_t n = 3 * shcap_sht_ncoef(8);
	double *ref = malloc(4 * n * sizeof *ref), *x = ref + n, *g = x + n, *y = g + n;

	ok(run_to(SHCAP_METHOD_IMEX4, 1e-9, ref, NULL) == 0, "the reference run (tol 1e-9)");
	for (int i = 0; i < 3; i++) {
		const char *name = shcap_stepper_method_name(methods[i]);
		int r = run_to(methods[i], tols[i], x, g);
		double err = norm(x, ref, n), est = norm(g, NULL, n);
		ok(r == 0 && run_to(methods[i], tols[i], y, NULL) == 0 &&
		   memcmp(x, y, n * sizeof *x) == 0, "%s: the error sum leaves the run unchanged", name);
		ok(r == 0 && err <= most[i], "%s tol %g: the true error %.3g at t = 0.5 is at most %g",
		   name, tols[i], err, most[i]);
		ok(est >= lo[i] * err && est <= hi[i] * err, "%s tol %g: error sum %.3g against the "
		   "true error %.3g (ratio %.3g, within %g..%g)", name, tols[i], est, err, est / err,
		   lo[i], hi[i]);
		err = norm_from(8, 5, x, ref), est = norm_from(8, 5, g, NULL);
		ok(est >= lo5[i] * err && est <= hi5[i] * err, "%s: its degrees 5-8 (the stiff "
		   "membrane modes) %.3g against the true %.3g (ratio %.3g, within %g..%g)", name, est,
		   err, est / err, lo5[i], hi5[i]);
	}
	free(ref);
}

int main(void)
{
	test_degree();
	test_space_factor();
	test_combine();
	test_error_sum();
	return done_testing();
}
