/* Peak deformation, phase lag and period means from synthetic series with known answers
 * (DESIGN §7, issue 4): D̂ = A + B cos²(Ω(t − t0)) sampled at 40 outputs per period (and a
 * non-commensurate 37.3) gives D̂_peak = A + B and lag t0/T mod 1/2 to 1e-6 (the peaks are
 * located by a degree-7 local polynomial, error ~ (samples per period)^-8: about 1e-8 at
 * 40, a few 1e-6 at 20, which is checked at 1e-5); a height linear plus periodic gives its
 * drift exactly; the mean ΔN over whole periods is exact; secondary maxima are ignored;
 * transients, steady shear and bad input. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "h5io.h"
#include "lag.h"
#include "status.h"
#include "scratch.h"
#include "tap.h"

#define NMAX 4000

static double t[NMAX], d[NMAX], h[NMAX], dn[NMAX];

struct sig { double om, A, B, t0, eps6, h0, v, a, b, c0, c1, c2, amp, tau; };

/* D̂ = (A + B cos²φ + eps6 cos 6φ)(1 + amp e^{−t/τ}), φ = Ω(t − t0) */
static double dhat_of(const struct sig *g, double tt)
{
	double ph = g->om * (tt - g->t0);
	double v = g->A + g->B * cos(ph) * cos(ph) + g->eps6 * cos(6 * ph);
	return g->amp ? v * (1 + g->amp * exp(-tt / g->tau)) : v;
}

static size_t sample(const struct sig *g, double tstart, double dt, double tend)
{
	size_t n = 0;

	for (; n < NMAX; n++) {
		double tt = tstart + n * dt;
		if (tt > tend + 1e-12)
			break;
		t[n] = tt;
		d[n] = dhat_of(g, tt);
		h[n] = g->h0 + g->v * tt + g->a * sin(g->om * tt) + g->b * sin(2 * g->om * tt);
		dn[n] = g->c0 + g->c1 * cos(2 * g->om * tt) + g->c2 * sin(g->om * tt + 0.3);
	}
	return n;
}

static int run(size_t n, double om, int autos, int skip, struct shcap_lag_result *r)
{
	struct shcap_lag_series s = { n, t, d, h, dn };
	struct shcap_lag_params p = { om, autos, skip, SHCAP_LAG_TOL };
	int st = shcap_lag_analyse(&s, &p, r);

	if (st)
		printf("# lag: %s\n", shcap_errmsg());
	return st;
}

static void check_cos2(double spp, double t0frac, double tol, const char *what)
{
	struct sig g = { 5.0 / 3, 0.05, 0.2, 0, 0, 2.0, 3e-3, 0.02, -0.01, 1.5, 0.4, -0.3, 0, 1 };
	double T = 2 * M_PI / g.om;
	struct shcap_lag_result r;
	size_t n;
	int whole = spp == floor(spp);

	g.t0 = t0frac * T;
	n = sample(&g, whole ? 0 : 0.0123, T / spp, 6 * T);
	ok(run(n, g.om, 0, 2, &r) == 0, "%s: analysis succeeds", what);
	ok(r.periods == (whole ? 4 : 3) && r.skip_periods == 2 && !r.auto_skip,
	   "%s: skip 2 periods, %d whole periods used", what, r.periods);
	ok(r.n_peaks == 2 * r.periods, "%s: two peaks per period (%d)", what, r.n_peaks);
	ok_abs(r.d_hat_peak, g.A + g.B, tol, "%s: D̂_peak = A + B", what);
	ok_abs(r.d_hat_max, g.A + g.B, tol, "%s: largest D̂ = A + B", what);
	ok_abs(r.phase_lag, fmod(t0frac, 0.5), tol, "%s: phase lag = t0/T mod 1/2", what);
	/* exact when the window ends are samples; else h there is interpolated */
	ok_abs(r.u_lat_mean, g.v, whole ? 1e-15 : 1e-11,
	       "%s: mean migration = drift v of h0 + vt + periodic", what);
	ok_abs(r.dN_mean, g.c0, 1e-12, "%s: mean dN over whole periods", what);
	ok_abs(r.t_start, 2 * T, 1e-12, "%s: window starts at 2T", what);
}

static void check_secondary(void)
{
	/* cos²φ + 0.1 cos 6φ: a secondary local maximum near φ = ±π/3 in every half period */
	struct sig g = { 1.0, 0, 1, 0, 0.1, 0, 0, 0, 0, 0, 0, 0, 0, 1 };
	double T = 2 * M_PI;
	struct shcap_lag_result r;
	size_t n;

	g.t0 = 0.21 * T;
	n = sample(&g, 0, T / 80, 5 * T);
	run(n, g.om, 0, 1, &r);
	ok(r.n_peaks == 8, "secondary maxima ignored: one peak per half period (%d of 8)",
	   r.n_peaks);
	ok_abs(r.d_hat_peak, 1.1, 1e-6, "secondary maxima: D̂_peak = main maximum 1.1");
	ok_abs(r.phase_lag, 0.21, 1e-6, "secondary maxima: lag of the main maximum 0.21");
}

static void check_auto(void)
{
	/* decaying transient (1 + 0.8 e^{−t/T}): expected skip from a dense scan */
	struct sig g = { 5.0 / 3, 0.05, 0.2, 0, 0, 2.0, 1e-3, 0.02, 0, 1, 0, 0, 0.8, 0 };
	double T = 2 * M_PI / g.om, P[12];
	struct shcap_lag_result r;
	int want = -1;
	size_t n;

	g.t0 = 0.1 * T;
	g.tau = T;
	for (int k = 0; k < 12; k++) {
		P[k] = 0;
		for (int i = 0; i < 200000; i++)
			P[k] = fmax(P[k], dhat_of(&g, (k + i / 200000.0) * T));
		if (k && want < 0 && fabs(P[k - 1] - P[k]) <= SHCAP_LAG_TOL * P[k])
			want = k - 1;
	}
	printf("# transient: dense-scan period peaks, relative changes:");
	for (int k = 1; k < 8; k++)
		printf(" %.3g", fabs(P[k - 1] - P[k]) / P[k]);
	printf("\n");
	n = sample(&g, 0, T / 30, 12 * T);
	ok(run(n, g.om, 1, 0, &r) == 0, "auto transient: analysis succeeds");
	ok(r.auto_skip && r.skip_periods == want,
	   "auto transient: detected %d periods, dense scan says %d (tol %g)", r.skip_periods,
	   want, SHCAP_LAG_TOL);
	ok(r.periods == 12 - want, "auto transient: %d whole periods used", r.periods);
	/* no periodic state: a transient that outlasts the run */
	g.tau = 5 * T;
	n = sample(&g, 0, T / 30, 4 * T);
	ok(run(n, g.om, 1, 0, &r) == SHCAP_EINVAL && strstr(shcap_errmsg(), "no periodic state"),
	   "auto transient longer than the run: clear error");
}

static void check_steady(void)
{
	struct shcap_lag_series s = { 0, t, d, h, dn };
	struct shcap_lag_params p = { 0, 0, 1, SHCAP_LAG_TOL };
	struct shcap_lag_result r;
	size_t n = 101;

	for (size_t i = 0; i < n; i++) {
		t[i] = 0.1 * i;
		d[i] = 0.3 - 0.1 * exp(-t[i]);
		h[i] = 2 + 0.01 * t[i];
		dn[i] = 1 + t[i];
	}
	s.n = n;
	ok(shcap_lag_analyse(&s, &p, &r) == 0, "steady shear: analysis succeeds");
	ok(isnan(r.phase_lag) && isnan(r.period), "steady shear: phase lag and period are NaN");
	ok_abs(r.d_hat_peak, d[n - 1], 0, "steady shear: D̂ is the final value");
	ok_abs(r.u_lat_mean, 0.01, 1e-12, "steady shear: migration over the final half");
	ok_abs(r.t_start, 5, 1e-12, "steady shear: window from the midpoint t = 5");
	ok_abs(r.dN_mean, 1 + 7.5, 1e-12, "steady shear: mean dN over [5, 10]");
	ok(r.periods == 0 && r.n_peaks == 0, "steady shear: no periods, no peaks");
}

static void check_errors(void)
{
	struct sig g = { 5.0 / 3, 0.05, 0.2, 0, 0, 2.0, 1e-3, 0, 0, 1, 0, 0, 0, 1 };
	double T = 2 * M_PI / g.om;
	struct shcap_lag_result r;
	size_t n;

	n = sample(&g, 0, T / 20, 1.5 * T);
	ok(run(n, g.om, 0, 1, &r) == SHCAP_EINVAL && strstr(shcap_errmsg(), "too short"),
	   "1.5 periods, skip 1: 'run too short' error");
	ok(run(n, g.om, 0, 0, &r) == 0 && r.periods == 1, "1.5 periods, skip 0: one period used");
	ok(run(n, g.om, 0, 3, &r) == SHCAP_EINVAL && strstr(shcap_errmsg(), "too short") &&
	   strstr(shcap_errmsg(), "before the transient of 3 periods ends") &&
	   !strstr(shcap_errmsg(), "-"),
	   "1.5 periods, skip 3: the run ends before the transient does, said without a "
	   "negative count of periods");
	n = sample(&g, 0, T / 5, 6 * T);
	ok(run(n, g.om, 0, 1, &r) == SHCAP_EINVAL && strstr(shcap_errmsg(), "samples per period"),
	   "5 samples per period: refused as too sparse");
	n = sample(&g, 0, T / 20, 3 * T);
	t[7] = t[6];
	ok(run(n, g.om, 0, 1, &r) == SHCAP_EINVAL && strstr(shcap_errmsg(), "not increasing"),
	   "repeated time: refused");
	n = sample(&g, 0, T / 20, 3 * T);
	d[9] = NAN;
	ok(run(n, g.om, 0, 1, &r) == SHCAP_EINVAL && strstr(shcap_errmsg(), "not finite"),
	   "NaN in D̂: refused");
	n = sample(&g, 0, T / 20, 3 * T);
	ok(run(n, -1, 0, 1, &r) == SHCAP_EINVAL, "negative Ω: refused");
	ok(run(n, g.om, 0, -2, &r) == SHCAP_EINVAL, "negative skip: refused");
}

/* Helper for tests/t0410-lag.sh, not a test: "t-lag --write-moments OUT OMEGA" writes
 * /moments and /scene as shcap-moments would (shcap(5)), Ca 0.15, height 2, from the
 * series of check_cos2 (lag 0.13, D̂_peak 0.25, drift 3e-3, mean ΔN 1.5, 40 samples per
 * period, 6 periods), and a second deformation series /moments/d_rest = 0.02 + 0.1
 * cos²(Ω (t − 0.21 T)) (peak 0.12, lag 0.21, for shcap-lag --deformation d_rest); OMEGA 0
 * gives a steady series (D̂ → 0.3, d_rest → 0.2, drift 0.01, ΔN = 1 + t). */
static int write_moments(const char *out, double om)
{
	struct sig g = { om, 0.05, 0.2, 0, 0, 2.0, 3e-3, 0.02, -0.01, 1.5, 0.4, -0.3, 0, 1 };
	double *c = malloc(4 * NMAX * sizeof *c), *dr = c + 3 * NMAX;
	shcap_h5 *f = NULL;
	size_t n = 101, dims[2];
	int st;

	if (om > 0) {
		double T = 2 * M_PI / om;
		g.t0 = 0.13 * T;
		n = sample(&g, 0, T / 40, 6 * T);
	} else {
		for (size_t i = 0; i < n; i++) {
			t[i] = 0.1 * i;
			d[i] = 0.3 - 0.1 * exp(-t[i]);
			h[i] = 2 + 0.01 * t[i];
			dn[i] = 1 + t[i];
		}
	}
	for (size_t i = 0; i < n; i++) {
		double cs = om > 0 ? cos(om * (t[i] - 0.21 * 2 * M_PI / om)) : 0;
		c[3 * i] = 0.1 * t[i], c[3 * i + 1] = h[i], c[3 * i + 2] = 0;
		dr[i] = om > 0 ? 0.02 + 0.1 * cs * cs : 0.2 - 0.1 * exp(-t[i]);
	}
	dims[0] = n, dims[1] = 3;
	if (!(st = shcap_h5_create(out, &f)) && !(st = shcap_h5_mkgroup(f, "/scene")) &&
	    !(st = shcap_h5_set_double(f, "/scene", "ca", 0.15, "1")) &&
	    !(st = shcap_h5_set_double(f, "/scene", "omega", om, "1")) &&
	    !(st = shcap_h5_set_double(f, "/scene", "height", 2, "a")) &&
	    !(st = shcap_h5_write_doubles(f, "/moments/t", 1, dims, t, "1/gamma_max")) &&
	    !(st = shcap_h5_write_doubles(f, "/moments/d_hat", 1, dims, d, "1")) &&
	    !(st = shcap_h5_write_doubles(f, "/moments/d_rest", 1, dims, dr, "1")) &&
	    !(st = shcap_h5_write_doubles(f, "/moments/dN", 1, dims, dn, "1")) &&
	    !(st = shcap_h5_write_doubles(f, "/moments/centroid", 2, dims, c, "a")) &&
	    !(st = shcap_h5_set_double(f, "/moments", "ca", 0.15, "1")) &&
	    !(st = shcap_h5_set_double(f, "/moments", "omega", om, "1")))
		st = shcap_h5_commit(f);
	else
		shcap_h5_abort(f);
	if (st)
		fprintf(stderr, "t-lag: %s\n", shcap_errmsg());
	free(c);
	return st ? 1 : 0;
}

/* The file functions: /moments of write_moments() read, analysed, the peaks listed and
 * /lag written and read back, as shcap-lag does. */
static void check_files(void)
{
	char *in = scratch_name("t-lag", "in"), *out = scratch_name("t-lag", "out");
	struct shcap_lag_params par = { 0, 0, 1, SHCAP_LAG_TOL };
	struct shcap_lag_input li;
	struct shcap_lag_result r;
	double tp[12], vp[12], lag[12], sum = 0, back[12], v;
	size_t dims[1] = { 10 };
	shcap_h5 *f = NULL, *g = NULL;
	int st, np = 0, worst = 0;

	st = write_moments(in, 5.0 / 3) ? SHCAP_EIO : 0;
	st = st ? st : shcap_h5_open(in, &f);
	st = st ? st : shcap_lag_read(f, &li);
	ok(!st && li.series.n == 241 && li.series.height && li.series.dN && li.ca == 0.15 &&
	   li.omega == 5.0 / 3 && li.height == 2,
	   "shcap_lag_read: 241 samples with height and dN, Ca, Omega and H (%s)",
	   st ? shcap_errmsg() : "ok");
	if (st)
		goto done;
	par.omega = li.omega;
	st = shcap_lag_analyse(&li.series, &par, &r);
	st = st ? st : shcap_lag_peak_list(&li.series, &par, &r, tp, vp, lag, &np);
	for (int k = 0; k < np; k++) {
		sum += lag[k];
		worst |= fabs(lag[k] - 0.13) > 1e-6 || fabs(vp[k] - 0.25) > 1e-6;
		worst |= k && !(tp[k] > tp[k - 1]);
	}
	ok(!st && np == 10 && np == r.n_peaks && !worst,
	   "peak list: the 10 peaks of 5 periods in time order, each lag 0.13 and D^ 0.25 "
	   "to 1e-6 (the accuracy of t-lag's cos² checks)");
	ok(np > 0 && sum / np == r.phase_lag, "peak list: its mean lag is the phase lag, bit for bit");
	ok(shcap_lag_peak_list(&li.series, &par, &(struct shcap_lag_result){ .periods = 0 }, tp,
	                       vp, lag, &np) == SHCAP_EINVAL && np == 0,
	   "peak list of a result without whole periods: EINVAL");

	st = shcap_h5_create(out, &g);
	st = st ? st : shcap_lag_write(f, &li, &par, &r, g);
	st = st ? st : shcap_h5_commit(g);
	g = NULL;
	st = st ? st : shcap_h5_open(out, &g);
	st = st ? st : shcap_h5_get_double(g, "/lag", "phase_lag", &v);
	st = st ? st : shcap_h5_read_doubles(g, "/lag/peak_lag", 1, dims, back);
	ok(!st && v == r.phase_lag && !memcmp(back, lag, 10 * sizeof *back) &&
	   shcap_h5_has(g, "/moments/d_hat") && shcap_h5_has(g, "/scene"),
	   "shcap_lag_write: /lag@phase_lag and /lag/peak_lag as computed, /moments and /scene "
	   "carried (%s)", st ? shcap_errmsg() : "ok");
	shcap_lag_input_free(&li);
	shcap_lag_input_free(&li);
	ok(li.buf == NULL && li.series.n == 0, "shcap_lag_input_free twice is safe");
	st = shcap_lag_read(g, &li);
	shcap_lag_input_free(&li);
	ok(!st, "the written file reads back as moments too");
	shcap_h5_close(g);
	g = NULL;

	/* a file without /moments */
	st = shcap_h5_create(out, &g);
	st = st ? st : shcap_h5_mkgroup(g, "/scene");
	st = st ? st : shcap_h5_commit(g);
	g = NULL;
	st = st ? st : shcap_h5_open(out, &g);
	ok(!st && shcap_lag_read(g, &li) == SHCAP_EFORMAT && strstr(shcap_errmsg(), "/moments") &&
	   li.buf == NULL, "no /moments: EFORMAT naming it, nothing to free");
done:
	shcap_h5_close(f);
	shcap_h5_close(g);
	if (in)
		remove(in);
	if (out)
		remove(out);
	free(in), free(out);
}

/* A pair's drift (shcap_lag_pair): the relative position r(t) = v t + c t² e_x +
 * A sin(Ω t) over the window after the later transient, (r(t_b) − r(t_a))/P =
 * v T + c (t_b² − t_a²)/P e_x: exact at output times (40 a period: measured 4e-16, the
 * round-off of values near 1, checked at 2e-15), to the interpolation error between them
 * (37.3 a period: measured 3.5e-11, checked at 2e-10). Steady shear gives NaN, one body SHCAP_EINVAL. */
static void check_pair_at(double spp, double tol)
{
	const double om = 1.5, T = 2 * M_PI / om, v[3] = { 0.01, -0.02, 0.003 }, c = 2e-3;
	static double rel[3 * NMAX];
	struct shcap_lag_series s[2];
	struct shcap_lag_input in = { 0 };
	struct shcap_lag_result r[2];
	struct shcap_lag_pair pr;
	size_t n = 0;
	double ta = 2 * T, tb, want;
	int K;

	for (; n < NMAX && n * T / spp <= 5 * T + 1e-9; n++) {
		double tt = n * T / spp;
		t[n] = tt;
		for (int k = 0; k < 3; k++)
			rel[3 * n + k] = v[k] * tt + (k == 0 ? c * tt * tt : 0) + 0.3 * sin(om * tt + k);
	}
	s[0] = s[1] = (struct shcap_lag_series){ n, t, t, NULL, NULL };
	in.nbody = 2, in.body = s, in.series = s[0], in.omega = om, in.relative = rel;
	memset(r, 0, sizeof r);
	r[0].period = r[1].period = T;
	r[0].t_start = T, r[1].t_start = 2 * T; /* the later transient: body 2's */
	ok(shcap_lag_pair(&in, r, &pr) == 0, "pair drift, %g outputs a period: computed", spp);
	K = (int)floor((t[n - 1] - ta) / T + 1e-9);
	tb = ta + K * T;
	ok(pr.periods == K && pr.t_start == ta, "the window: %d whole periods after the later "
	   "transient (t = %g)", pr.periods, pr.t_start);
	for (int k = 0; k < 3; k++) {
		want = v[k] * T + (k == 0 ? c * (tb * tb - ta * ta) / K : 0);
		ok_abs(pr.drift[k], want, tol, "drift %c = (r(t_b) - r(t_a))/P", "xyz"[k]);
	}
	in.omega = 0;
	ok(shcap_lag_pair(&in, r, &pr) == 0 && isnan(pr.drift[0]), "steady shear: no drift (NaN)");
	in.nbody = 1;
	ok(shcap_lag_pair(&in, r, &pr) == SHCAP_EINVAL, "one body: no pair (SHCAP_EINVAL)");
}

int main(int argc, char **argv)
{
	if (argc == 4 && !strcmp(argv[1], "--write-moments"))
		return write_moments(argv[2], strtod(argv[3], NULL));
	check_cos2(40, 0.13, 1e-6, "cos², 40 samples/period, lag 0.13");
	check_cos2(40, 0.37, 1e-6, "cos², 40 samples/period, lag 0.37");
	check_cos2(37.3, 0.02, 1e-6, "cos², 37.3 samples/period, lag 0.02");
	check_cos2(37.3, 0.61, 1e-6, "cos², 37.3 samples/period, t0 = 0.61 T (lag 0.11)");
	check_cos2(20, 0.13, 1e-5, "cos², 20 samples/period, lag 0.13");
	check_secondary();
	check_auto();
	check_steady();
	check_errors();
	check_files();
	check_pair_at(40, 2e-15);
	check_pair_at(37.3, 2e-10);
	return done_testing();
}
