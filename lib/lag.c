/* Peak deformation, phase lag and period averages of a run's moments, and the reading of
 * /moments and writing of /lag; definitions, conventions and accuracy in lag.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>
#include <gsl/gsl_multifit.h>

#include "estimate.h"
#include "lag.h"
#include "mesh.h"
#include "status.h"

#define KMAX 8       /* highest harmonic of Ω in a period fit */
#define MIN_SPP 7    /* samples per period: a period fit with K >= 2 */
#define NP 8         /* points of the local interpolating polynomial (degree 7) */

/* Constant term c0 of the least-squares fit
 *     y(t) ≈ c0 + c1 τ/T + Σ_{k<=K} a_k cos kΩτ + b_k sin kΩτ,   τ = t − tc,
 * over the samples in the one period [tc − T/2, tc + T/2), K = min(KMAX, (m − 3)/2) for m
 * samples: the mean of y over that period. -1 when m < 7, else 0 or a status. For
 * uniform samples with an integer number N per period the fit is an orthogonal projection
 * and c0 the sample mean (= the trapezoid rule, spectrally accurate for periodic y). */
static int period_fit_mean(const double *t, const double *y, size_t n, double om,
                           double tc, double *c0)
{
	double T = 2 * M_PI / om, chisq;
	size_t lo = 0, hi, m, i;
	int K, ncol, st, j;
	gsl_matrix *X, *cov;
	gsl_vector *yv, *c;
	gsl_multifit_linear_workspace *ws;

	while (lo < n && t[lo] < tc - 0.5 * T * (1 + 1e-12))
		lo++;
	for (hi = lo; hi < n && t[hi] < tc + 0.5 * T * (1 - 1e-12); hi++)
		;
	m = hi - lo;
	if (m < 2 * 2 + 3)
		return -1;
	K = (int)((m - 3) / 2);
	if (K > KMAX)
		K = KMAX;
	ncol = 2 + 2 * K;
	X = gsl_matrix_alloc(m, ncol);
	cov = gsl_matrix_alloc(ncol, ncol);
	yv = gsl_vector_alloc(m);
	c = gsl_vector_alloc(ncol);
	ws = gsl_multifit_linear_alloc(m, ncol);
	if (!X || !cov || !yv || !c || !ws) {
		st = shcap_error(SHCAP_ENOMEM, "no memory for a fit of %zu samples", m);
		goto done;
	}
	for (i = 0; i < m; i++) {
		double tau = t[lo + i] - tc;
		gsl_matrix_set(X, i, 0, 1.0);
		gsl_matrix_set(X, i, 1, tau / T);
		for (j = 1; j <= K; j++) {
			gsl_matrix_set(X, i, 2 * j, cos(j * om * tau));
			gsl_matrix_set(X, i, 2 * j + 1, sin(j * om * tau));
		}
		gsl_vector_set(yv, i, y[lo + i]);
	}
	st = gsl_multifit_linear(X, yv, c, cov, &chisq, ws);
	if (st)
		st = shcap_error(SHCAP_ENUMERIC, "period fit at t = %g failed", tc);
	else
		*c0 = gsl_vector_get(c, 0);
done:
	gsl_matrix_free(X);
	gsl_matrix_free(cov);
	gsl_vector_free(yv);
	gsl_vector_free(c);
	gsl_multifit_linear_free(ws);
	return st;
}

/* The polynomial through the NP samples lo.. (fewer when n < NP), Newton form in the
 * scaled variable s = (t − t_lo)/scale for conditioning. */
struct poly {
	int n;
	double t0, scale, x[NP], c[NP];
};

static void poly_init(struct poly *P, const double *t, const double *y, size_t n, size_t lo)
{
	int k, j;

	P->n = n < NP ? (int)n : NP;
	P->t0 = t[lo];
	P->scale = (t[lo + P->n - 1] - t[lo]) / (P->n - 1);
	for (k = 0; k < P->n; k++) {
		P->x[k] = (t[lo + k] - P->t0) / P->scale;
		P->c[k] = y[lo + k];
	}
	for (j = 1; j < P->n; j++) /* divided differences in place */
		for (k = P->n - 1; k >= j; k--)
			P->c[k] = (P->c[k] - P->c[k - 1]) / (P->x[k] - P->x[k - j]);
}

/* Value, first and second derivative in t at time tt. */
static void poly_eval(const struct poly *P, double tt, double *v, double *d1, double *d2)
{
	double x = (tt - P->t0) / P->scale, p = P->c[P->n - 1], dp = 0, ddp = 0;

	for (int k = P->n - 2; k >= 0; k--) {
		ddp = ddp * (x - P->x[k]) + 2 * dp;
		dp = dp * (x - P->x[k]) + p;
		p = p * (x - P->x[k]) + P->c[k];
	}
	*v = p;
	if (d1)
		*d1 = dp / P->scale;
	if (d2)
		*d2 = ddp / (P->scale * P->scale);
}

/* First sample of the NP-point stencil whose middle interval is [t_i, t_{i+1}]. */
static size_t stencil(size_t n, size_t i)
{
	size_t lo = i >= NP / 2 - 1 ? i - (NP / 2 - 1) : 0;

	if (n < NP)
		return 0;
	return lo + NP > n ? n - NP : lo;
}

/* Maximum of P in [a, b] around t: Newton on P' safeguarded by bisection when P' falls
 * from + to − across [a, b], golden section otherwise. */
static double poly_argmax(const struct poly *P, double a, double b, double t)
{
	const double g = 0.5 * (sqrt(5.0) - 1), tol = 1e-15 * (fabs(a) + fabs(b)) + 1e-300;
	double v, da, db;

	poly_eval(P, a, &v, &da, NULL);
	poly_eval(P, b, &v, &db, NULL);
	if (da > 0 && db < 0) {
		for (int it = 0; it < 100 && b - a > tol; it++) {
			double d1, d2, tn;
			poly_eval(P, t, &v, &d1, &d2);
			if (d1 > 0)
				a = t;
			else if (d1 < 0)
				b = t;
			else
				return t;
			tn = d2 < 0 ? t - d1 / d2 : 0.5 * (a + b);
			if (!(tn > a && tn < b))
				tn = 0.5 * (a + b);
			if (fabs(tn - t) <= tol)
				return tn;
			t = tn;
		}
		return t;
	}
	{
		double x1 = b - g * (b - a), x2 = a + g * (b - a), f1, f2;
		poly_eval(P, x1, &f1, NULL, NULL);
		poly_eval(P, x2, &f2, NULL, NULL);
		for (int it = 0; it < 200 && b - a > tol; it++) {
			if (f1 < f2) {
				a = x1, x1 = x2, f1 = f2, x2 = a + g * (b - a);
				poly_eval(P, x2, &f2, NULL, NULL);
			} else {
				b = x2, x2 = x1, f2 = f1, x1 = b - g * (b - a);
				poly_eval(P, x1, &f1, NULL, NULL);
			}
		}
		return 0.5 * (a + b);
	}
}

/* Refine the discrete maximum at sample i (0 < i < n−1) into (*tp, *vp): the true maximum
 * lies between the neighbours, on the side of the larger one. */
static void refine_peak(const struct shcap_lag_series *s, size_t i, double *tp, double *vp)
{
	const double *t = s->t, *y = s->d_hat;
	struct poly P;

	poly_init(&P, t, y, s->n, stencil(s->n, y[i + 1] >= y[i - 1] ? i : i - 1));
	*tp = poly_argmax(&P, t[i - 1], t[i + 1], t[i]);
	poly_eval(&P, *tp, vp, NULL, NULL);
}

int shcap_lag_peaks(const struct shcap_lag_series *s, double omega, double t_from,
                    int nhalf, double *t_peak, double *v_peak)
{
	double half, t_to;
	int j;

	if (!(omega > 0) || !isfinite(omega) || nhalf < 0)
		return shcap_error(SHCAP_EINVAL, "peaks: need Ω > 0 and nhalf >= 0");
	half = M_PI / omega;
	t_to = t_from + nhalf * half;
	for (j = 0; j < nhalf; j++)
		t_peak[j] = v_peak[j] = NAN;
	for (size_t i = 1; i + 1 < s->n; i++) {
		double tp, vp;
		if (!(s->d_hat[i] > s->d_hat[i - 1] && s->d_hat[i] >= s->d_hat[i + 1]))
			continue;
		if (s->t[i + 1] < t_from || s->t[i - 1] >= t_to)
			continue;
		refine_peak(s, i, &tp, &vp);
		if (!(tp >= t_from && tp < t_to))
			continue;
		j = (int)floor((tp - t_from) / half);
		if (j >= nhalf) /* tp rounded onto t_to */
			continue;
		if (isnan(v_peak[j]) || vp > v_peak[j])
			t_peak[j] = tp, v_peak[j] = vp;
	}
	return 0;
}

/* y at time tt: the sample if one is within eps, else the local polynomial through the
 * NP samples around it. */
static double value_at(const double *t, const double *y, size_t n, double tt, double eps)
{
	size_t i = 0;
	struct poly P;
	double v;

	while (i + 1 < n && t[i + 1] <= tt)
		i++;
	if (fabs(t[i] - tt) <= eps)
		return y[i];
	if (i + 1 < n && fabs(t[i + 1] - tt) <= eps)
		return y[i + 1];
	poly_init(&P, t, y, n, stencil(n, i));
	poly_eval(&P, tt, &v, NULL, NULL);
	return v;
}

/* Mean of y over [ta, tb] by the trapezoid rule over the samples inside and the values at
 * the ends (second order): the fallback where a period holds too few samples to fit. */
static double window_mean(const struct shcap_lag_series *s, const double *y, double ta,
                          double tb, double eps)
{
	double tprev = ta, yprev = value_at(s->t, y, s->n, ta, eps), sum = 0;

	for (size_t i = 0; i < s->n; i++)
		if (s->t[i] > ta + eps && s->t[i] < tb - eps) {
			sum += 0.5 * (s->t[i] - tprev) * (y[i] + yprev);
			tprev = s->t[i], yprev = y[i];
		}
	sum += 0.5 * (tb - tprev) * (value_at(s->t, y, s->n, tb, eps) + yprev);
	return sum / (tb - ta);
}

/* Mean of y over the K whole periods from ta: the mean of the period means of
 * period_fit_mean(), exact for a linear drift plus harmonics up to K whatever the
 * sampling. */
static int periods_mean(const struct shcap_lag_series *s, const double *y, double om,
                        double ta, int K, double eps, double *mean)
{
	double T = 2 * M_PI / om, sum = 0, c0 = 0;

	for (int j = 0; j < K; j++) {
		int st = period_fit_mean(s->t, y, s->n, om, ta + (j + 0.5) * T, &c0);
		if (st > 0)
			return st;
		if (st < 0) {
			*mean = window_mean(s, y, ta, ta + K * T, eps);
			return 0;
		}
		sum += c0;
	}
	*mean = sum / K;
	return 0;
}

static int check_series(const struct shcap_lag_series *s)
{
	for (size_t i = 0; i < s->n; i++) {
		if (!isfinite(s->t[i]) || !isfinite(s->d_hat[i]) ||
		    (s->height && !isfinite(s->height[i])) || (s->dN && !isfinite(s->dN[i])))
			return shcap_error(SHCAP_EINVAL, "sample %zu (t = %g) is not finite", i, s->t[i]);
		if (i && !(s->t[i] > s->t[i - 1]))
			return shcap_error(SHCAP_EINVAL, "times not increasing: t[%zu] = %g after %g",
			                   i, s->t[i], s->t[i - 1]);
	}
	return 0;
}

static int analyse_steady(const struct shcap_lag_series *s, struct shcap_lag_result *r)
{
	size_t n = s->n, im = 0;
	double tmid = 0.5 * (s->t[0] + s->t[n - 1]);

	while (im < n - 2 && s->t[im] < tmid)
		im++;
	r->t_start = s->t[im];
	r->t_end = s->t[n - 1];
	r->d_hat_peak = s->d_hat[n - 1];
	r->d_hat_max = s->d_hat[im];
	for (size_t i = im; i < n; i++)
		r->d_hat_max = fmax(r->d_hat_max, s->d_hat[i]);
	if (s->height)
		r->u_lat_mean = (s->height[n - 1] - s->height[im]) / (r->t_end - r->t_start);
	if (s->dN) {
		double sum = 0;
		for (size_t i = im + 1; i < n; i++)
			sum += 0.5 * (s->t[i] - s->t[i - 1]) * (s->dN[i] + s->dN[i - 1]);
		r->dN_mean = sum / (r->t_end - r->t_start);
	}
	return 0;
}

/* auto_skip: the first period k whose largest peak is within tol of the next one's. */
static int detect_transient(const struct shcap_lag_series *s, double om, double tol,
                            double eps, int *skip)
{
	double T = 2 * M_PI / om, *tp, *vp, prev = NAN;
	int k0 = (int)ceil((s->t[0] - eps) / T), np, st, k;

	np = (int)floor((s->t[s->n - 1] + eps) / T) - k0;
	if (np < 2)
		return shcap_error(SHCAP_EINVAL,
		                   "run too short to detect the transient: %d whole periods, need 2 "
		                   "or more (or give the periods to skip)", np < 0 ? 0 : np);
	tp = malloc(4 * (size_t)np * sizeof *tp);
	if (!tp)
		return shcap_error(SHCAP_ENOMEM, "no memory for %d periods", np);
	vp = tp + 2 * (size_t)np;
	st = shcap_lag_peaks(s, om, k0 * T, 2 * np, tp, vp);
	for (k = 0; !st && k < np; k++) {
		double P = fmax(vp[2 * k], vp[2 * k + 1]); /* fmax ignores one NaN */
		if (k && isfinite(prev) && isfinite(P) && fabs(prev - P) <= tol * fabs(P)) {
			*skip = k0 + k - 1;
			break;
		}
		prev = P;
	}
	free(tp);
	if (st)
		return st;
	if (k == np)
		return shcap_error(SHCAP_EINVAL,
		                   "no periodic state: the peak of D̂ changes by more than %g "
		                   "(relative) from each period to the next over %d periods",
		                   tol, np);
	return 0;
}

/* Less than one whole period between the end of the transient ta and the end of the run
 * tb, which may come before ta. */
static int too_short(double tb, double ta, double T, int skip)
{
	if (tb < ta)
		return shcap_error(SHCAP_EINVAL,
		                   "run too short: it ends at t = %g, before the transient of %d "
		                   "period%s ends (t = %g); need at least one whole period (T = %g) "
		                   "after the transient",
		                   tb, skip, skip == 1 ? "" : "s", ta, T);
	return shcap_error(SHCAP_EINVAL,
	                   "run too short: it ends at t = %g, %.3g periods after the transient "
	                   "of %d period%s (t = %g); need at least one whole period (T = %g)",
	                   tb, (tb - ta) / T, skip, skip == 1 ? "" : "s", ta, T);
}

/* The peaks in the K whole periods from ta (shcap_lag_peaks), compacted to the n half
 * periods that have one: times tp, values vp and lags (t_peak − t_k)/T, t_k the start of
 * the half period; arrays of 2K. */
static int window_peaks(const struct shcap_lag_series *s, double om, double ta, int K,
                        double *tp, double *vp, double *lag, int *n)
{
	double T = 2 * M_PI / om;
	int st = shcap_lag_peaks(s, om, ta, 2 * K, tp, vp), k = 0;

	for (int j = 0; !st && j < 2 * K; j++)
		if (!isnan(vp[j])) {
			lag[k] = (tp[j] - (ta + j * 0.5 * T)) / T;
			tp[k] = tp[j];
			vp[k++] = vp[j];
		}
	*n = k;
	return st;
}

int shcap_lag_analyse(const struct shcap_lag_series *s, const struct shcap_lag_params *par,
                      struct shcap_lag_result *r)
{
	double om = par->omega, T, eps, ta, tb, *tp, lag = 0, sum = 0;
	int st, K, j;

	*r = (struct shcap_lag_result){ .period = NAN, .t_start = NAN, .t_end = NAN,
	                                .d_hat_peak = NAN, .d_hat_max = NAN, .phase_lag = NAN,
	                                .u_lat_mean = NAN, .dN_mean = NAN };
	if (!(om >= 0) || !isfinite(om))
		return shcap_error(SHCAP_EINVAL, "Ω = %g: need a finite Ω >= 0", om);
	if (s->n < 2)
		return shcap_error(SHCAP_EINVAL, "%zu samples: need at least 2", s->n);
	if ((st = check_series(s)))
		return st;
	if (om == 0)
		return analyse_steady(s, r);

	T = 2 * M_PI / om;
	if (!isfinite(T)) /* a subnormal Omega (found by make fuzz) */
		return shcap_error(SHCAP_EINVAL, "Omega = %g: the period 2 pi/Omega is not finite", om);
	eps = 1e-9 * T;
	r->period = T;
	if ((s->n - 1) * T / (s->t[s->n - 1] - s->t[0]) < MIN_SPP)
		return shcap_error(SHCAP_EINVAL,
		                   "%.3g samples per period: need at least %d to locate the peaks "
		                   "of D̂ (write outputs more often)",
		                   (s->n - 1) * T / (s->t[s->n - 1] - s->t[0]), MIN_SPP);
	if (par->auto_skip) {
		if (!(par->tol > 0))
			return shcap_error(SHCAP_EINVAL, "transient tolerance %g: need > 0", par->tol);
		if ((st = detect_transient(s, om, par->tol, eps, &r->skip_periods)))
			return st;
		r->auto_skip = 1;
	} else {
		if (par->skip_periods < 0)
			return shcap_error(SHCAP_EINVAL, "%d periods to skip: need >= 0",
			                   par->skip_periods);
		r->skip_periods = par->skip_periods;
	}
	ta = r->skip_periods * T;
	if (ta < s->t[0] - eps) /* a run that starts late: its first whole period */
		ta = ceil((s->t[0] - eps) / T) * T;
	K = (int)floor((s->t[s->n - 1] - ta) / T + 1e-9);
	if (K < 1)
		return too_short(s->t[s->n - 1], ta, T, r->skip_periods);
	tb = ta + K * T;
	r->periods = K;
	r->t_start = ta;
	r->t_end = tb;

	tp = malloc(6 * (size_t)K * sizeof *tp);
	if (!tp)
		return shcap_error(SHCAP_ENOMEM, "no memory for %d periods", K);
	st = window_peaks(s, om, ta, K, tp, tp + 2 * K, tp + 4 * K, &r->n_peaks);
	for (j = 0; !st && j < r->n_peaks; j++) {
		double v = tp[2 * K + j];
		sum += v;
		lag += tp[4 * K + j];
		r->d_hat_max = j == 0 ? v : fmax(r->d_hat_max, v);
	}
	free(tp);
	if (st)
		return st;
	if (!r->n_peaks)
		return shcap_error(SHCAP_EINVAL, "no maximum of D̂ between t = %g and %g", ta, tb);
	r->d_hat_peak = sum / r->n_peaks;
	r->phase_lag = lag / r->n_peaks;

	if (s->height) {
		double ha = value_at(s->t, s->height, s->n, ta, eps);
		double hb = value_at(s->t, s->height, s->n, tb, eps);
		r->u_lat_mean = (hb - ha) / (tb - ta);
	}
	if (s->dN && (st = periods_mean(s, s->dN, om, ta, K, eps, &r->dN_mean)))
		return st;
	return 0;
}

int shcap_lag_peak_list(const struct shcap_lag_series *s, const struct shcap_lag_params *par,
                        const struct shcap_lag_result *res, double *t_peak, double *v_peak,
                        double *lag, int *n)
{
	*n = 0;
	if (res->periods < 1 || !(par->omega > 0))
		return shcap_error(SHCAP_EINVAL, "peaks: no whole period analysed");
	return window_peaks(s, par->omega, res->t_start, res->periods, t_peak, v_peak, lag, n);
}

/* ---- files: /moments in, /lag out (shcap(5)) ---- */

/* The first of the attributes obj@name found, else NaN. */
static double attr_or_nan(shcap_h5 *f, const char *obj1, const char *obj2, const char *name)
{
	const char *objs[2] = { obj1, obj2 };
	double v;

	for (int i = 0; i < 2; i++)
		if (objs[i] && shcap_h5_has(f, objs[i]) && shcap_h5_has_attr(f, objs[i], name) &&
		    !shcap_h5_get_double(f, objs[i], name, &v))
			return v;
	return NAN;
}

/* Dataset path, which must be [n], into v. */
static int read_1d(shcap_h5 *f, const char *path, size_t n, double *v)
{
	size_t dims[SHCAP_H5_MAXRANK];
	int rank, st;

	if ((st = shcap_h5_shape(f, path, &rank, dims)))
		return st;
	if (rank != 1 || dims[0] != n)
		return shcap_error(SHCAP_EFORMAT, "dataset %s has the wrong shape, expected %zu",
		                   path, n);
	return shcap_h5_read_doubles(f, path, 1, dims, v);
}

/* The heights x_c,y of the centroids path [n][3] into h. */
static int read_height(shcap_h5 *f, const char *path, size_t n, double *h)
{
	size_t want[2] = { n, 3 };
	double *c = malloc(3 * n * sizeof *c);
	int st;

	if (!c)
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu centroids", n);
	st = shcap_h5_read_doubles(f, path, 2, want, c);
	for (size_t i = 0; i < n && !st; i++)
		h[i] = c[3 * i + 1];
	free(c);
	return st;
}

/* The n samples of the series of group g (g/t, the measure m, dN, centroid) into s, its
 * arrays in buf (4 n). */
static int read_group(shcap_h5 *f, const char *g, const char *m, size_t n, double *buf,
                      struct shcap_lag_series *s)
{
	double *t = buf, *d = t + n, *dN = d + n, *h = dN + n;
	char pt[96], pd[96], pN[96], pc[96];
	int st;

	snprintf(pt, sizeof pt, "%s/t", g);
	snprintf(pd, sizeof pd, "%s/%s", g, m);
	snprintf(pN, sizeof pN, "%s/dN", g);
	snprintf(pc, sizeof pc, "%s/centroid", g);
	if ((st = read_1d(f, pt, n, t)) || (st = read_1d(f, pd, n, d)))
		return st;
	if (shcap_h5_has(f, pN) && (st = read_1d(f, pN, n, dN)))
		return st;
	if (shcap_h5_has(f, pc) && (st = read_height(f, pc, n, h)))
		return st;
	*s = (struct shcap_lag_series){ n, t, d, shcap_h5_has(f, pc) ? h : NULL,
	                                shcap_h5_has(f, pN) ? dN : NULL };
	return 0;
}

/* Column b of the nb columns of rows [n][nb][k] at v into out[n] (component c of k). */
static void column(const double *v, size_t n, int nb, int k, int b, int c, double *out)
{
	for (size_t i = 0; i < n; i++)
		out[i] = v[((size_t)i * nb + b) * k + c];
}

/* The series of the nb bodies of group g (g/t [n], the measure m and dN [n][nb], centroid
 * [n][nb][3]) into s[nb], their arrays in buf (n + 3 n nb): t shared, then d_hat, dN
 * and height of each body. */
static int read_group_bodies(shcap_h5 *f, const char *g, const char *m, size_t n, int nb,
                             double *buf, struct shcap_lag_series *s)
{
	double *t = buf, *tmp = malloc(3 * n * nb * sizeof *tmp);
	size_t d2[2] = { n, (size_t)nb }, d3[3] = { n, (size_t)nb, 3 };
	char pt[96], pd[96], pN[96], pc[96];
	int st, hasN, hasc;

	if (!tmp)
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu times", n);
	snprintf(pt, sizeof pt, "%s/t", g);
	snprintf(pd, sizeof pd, "%s/%s", g, m);
	snprintf(pN, sizeof pN, "%s/dN", g);
	snprintf(pc, sizeof pc, "%s/centroid", g);
	hasN = shcap_h5_has(f, pN);
	hasc = shcap_h5_has(f, pc);
	st = read_1d(f, pt, n, t);
	for (int b = 0; b < nb && !st; b++) {
		double *d = buf + n + 3 * n * b, *dN = d + n, *h = dN + n;
		s[b] = (struct shcap_lag_series){ n, t, d, hasc ? h : NULL, hasN ? dN : NULL };
	}
	if (!st && !(st = shcap_h5_read_doubles(f, pd, 2, d2, tmp)))
		for (int b = 0; b < nb; b++)
			column(tmp, n, nb, 1, b, 0, (double *)s[b].d_hat);
	if (!st && hasN && !(st = shcap_h5_read_doubles(f, pN, 2, d2, tmp)))
		for (int b = 0; b < nb; b++)
			column(tmp, n, nb, 1, b, 0, (double *)s[b].dN);
	if (!st && hasc && !(st = shcap_h5_read_doubles(f, pc, 3, d3, tmp)))
		for (int b = 0; b < nb; b++)
			column(tmp, n, nb, 3, b, 1, (double *)s[b].height);
	free(tmp);
	return st;
}

/* Several bodies: each body's series (and its companions'), heights from /mesh/centre,
 * a pair's relative position. */
static int read_bodies(shcap_h5 *f, size_t n, struct shcap_lag_input *in)
{
	const int nb = in->nbody;
	const size_t G = n + 3 * n * nb, d3[2] = { n, 3 }, dc[2] = { (size_t)nb, 3 };
	double *rel, *centre;
	int st;

	in->body = calloc(3 * (size_t)nb, sizeof *in->body);
	in->heights = malloc((size_t)nb * sizeof *in->heights);
	in->buf = malloc(((in->has_estimate ? 3 * G + n : G) + 3 * n + 3 * (size_t)nb) *
	                 sizeof *in->buf);
	if (!in->body || !in->heights || !in->buf)
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu times of %d bodies", n, nb);
	in->body_space = in->body + nb;
	in->body_time = in->body_space + nb;
	rel = in->buf + (in->has_estimate ? 3 * G + n : G);
	centre = rel + 3 * n;
	if ((st = read_group_bodies(f, "/moments", in->measure, n, nb, in->buf, in->body)))
		return st;
	in->series = in->body[0];
	if (nb == 2 && shcap_h5_has(f, "/moments/relative")) {
		if ((st = shcap_h5_read_doubles(f, "/moments/relative", 2, d3, rel)))
			return st;
		in->relative = rel;
	}
	for (int b = 0; b < nb; b++)
		in->heights[b] = NAN;
	if (shcap_h5_has(f, "/mesh/centre")) {
		if ((st = shcap_h5_read_doubles(f, "/mesh/centre", 2, dc, centre)))
			return st;
		for (int b = 0; b < nb; b++)
			in->heights[b] = centre[3 * b + 1];
	}
	in->height = in->heights[0];
	if (!in->has_estimate)
		return 0;
	if ((st = read_group_bodies(f, "/moments/estimate/space", in->measure, n, nb, in->buf + G,
	                            in->body_space)) ||
	    (st = read_group_bodies(f, "/moments/estimate/time", in->measure, n, nb, in->buf + 2 * G,
	                            in->body_time)) ||
	    (st = read_1d(f, "/moments/estimate/space_factor", n, in->buf + 3 * G)))
		return st;
	in->space = in->body_space[0];
	in->time = in->body_time[0];
	in->factor = in->buf + 3 * G;
	return 0;
}

/* The number of bodies of /moments: @bodies, 1 without it (every older file). */
static int read_nbody(shcap_h5 *f, int *nb)
{
	long v = 1;
	int st;

	*nb = 1;
	if (!shcap_h5_has_attr(f, "/moments", "bodies"))
		return 0;
	if ((st = shcap_h5_get_int(f, "/moments", "bodies", &v)))
		return st;
	if (v < 1 || v > SHCAP_MESH_BODIES_MAX)
		return shcap_error(SHCAP_EFORMAT, "/moments@bodies %ld: need 1 to %d", v,
		                   SHCAP_MESH_BODIES_MAX);
	*nb = (int)v;
	return 0;
}

/* The run's series, and with /moments/estimate its companions' and the space factor. */
static int read_series(shcap_h5 *f, struct shcap_lag_input *in)
{
	size_t dims[SHCAP_H5_MAXRANK], n;
	int rank, st;

	if ((st = shcap_h5_shape(f, "/moments/t", &rank, dims)))
		return st;
	if (rank != 1 || dims[0] < 2)
		return shcap_error(SHCAP_EFORMAT, "/moments/t: need a series of 2 or more times");
	n = dims[0];
	in->has_estimate = shcap_h5_has(f, "/moments/estimate");
	if ((st = read_nbody(f, &in->nbody)))
		return st;
	if (in->nbody > 1)
		return read_bodies(f, n, in);
	if (!(in->buf = malloc((in->has_estimate ? 13 : 4) * n * sizeof *in->buf)))
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu times", n);
	if ((st = read_group(f, "/moments", in->measure, n, in->buf, &in->series)) || !in->has_estimate)
		return st;
	if ((st = read_group(f, "/moments/estimate/space", in->measure, n, in->buf + 4 * n, &in->space)) ||
	    (st = read_group(f, "/moments/estimate/time", in->measure, n, in->buf + 8 * n, &in->time)) ||
	    (st = read_1d(f, "/moments/estimate/space_factor", n, in->buf + 12 * n)))
		return st;
	in->factor = in->buf + 12 * n;
	return 0;
}

/* A relaxation run (/scene@flow none) has no shear to lag behind nor to migrate in. */
static int refuse_relaxation(shcap_h5 *f)
{
	char *flow = NULL;
	int st = 0;

	if (!shcap_h5_has(f, "/scene") || !shcap_h5_has_attr(f, "/scene", "flow"))
		return 0;
	if (!(st = shcap_h5_get_string(f, "/scene", "flow", &flow)) && strcmp(flow, "shear"))
		st = shcap_error(SHCAP_EFORMAT, "/scene@flow is '%s': a run without shear has no "
		                 "peaks, phase lag or migration to analyse (its D^(t) is in "
		                 "/moments)", flow);
	free(flow);
	return st;
}

int shcap_lag_read(shcap_h5 *f, struct shcap_lag_input *in)
{
	return shcap_lag_read_measure(f, "d_hat", in);
}

int shcap_lag_measure_known(const char *m)
{
	const char *w = SHCAP_LAG_MEASURES;
	size_t k = strlen(m);

	for (; *w; w += strcspn(w, " "), w += *w == ' ')
		if (k && k == strcspn(w, " ") && !strncmp(w, m, k))
			return 1;
	return 0;
}

int shcap_lag_read_measure(shcap_h5 *f, const char *measure, struct shcap_lag_input *in)
{
	char path[48];
	int st;

	memset(in, 0, sizeof *in);
	if (!shcap_lag_measure_known(measure))
		return shcap_error(SHCAP_EINVAL, "no deformation measure '%s' (one of: %s)", measure,
		                   SHCAP_LAG_MEASURES);
	snprintf(in->measure, sizeof in->measure, "%s", measure);
	snprintf(path, sizeof path, "/moments/%s", measure);
	if (!shcap_h5_has(f, "/moments"))
		return shcap_error(SHCAP_EFORMAT, "no group /moments (run shcap-moments first)");
	if ((st = refuse_relaxation(f)))
		return st;
	in->omega = attr_or_nan(f, "/moments", "/scene", "omega");
	in->ca = attr_or_nan(f, "/moments", "/scene", "ca");
	in->height = attr_or_nan(f, "/scene", "/mesh", "height");
	if (isnan(in->omega))
		return shcap_error(SHCAP_EFORMAT, "no attribute omega in /moments or /scene: not "
		                   "the moments of a run");
	if (shcap_h5_has(f, "/moments/t") && !shcap_h5_has(f, path))
		return shcap_error(SHCAP_EFORMAT, "no %s: the moments of another version of "
		                   "shcap-moments", path);
	if ((st = read_series(f, in)))
		shcap_lag_input_free(in);
	return st;
}

void shcap_lag_input_free(struct shcap_lag_input *in)
{
	if (!in)
		return;
	free(in->buf);
	free(in->body);
	free(in->heights);
	in->buf = in->heights = NULL;
	in->body = in->body_space = in->body_time = NULL;
	in->series = in->space = in->time = (struct shcap_lag_series){ 0 };
	in->factor = in->relative = NULL;
	in->has_estimate = 0;
	in->nbody = 0;
}

void shcap_lag_body(const struct shcap_lag_input *in, int b, struct shcap_lag_input *one)
{
	*one = *in;
	one->buf = NULL;
	one->body = one->body_space = one->body_time = NULL;
	one->heights = NULL;
	one->relative = NULL;
	one->nbody = 1;
	if (in->nbody < 2)
		return;
	one->series = in->body[b];
	one->height = in->heights[b];
	if (in->has_estimate) {
		one->space = in->body_space[b];
		one->time = in->body_time[b];
	}
}

int shcap_lag_pair(const struct shcap_lag_input *in, const struct shcap_lag_result *res,
                   struct shcap_lag_pair *out)
{
	const struct shcap_lag_series *s = &in->series;
	const struct shcap_lag_result *r = res[1].t_start > res[0].t_start ? &res[1] : &res[0];
	double T = r->period, ta = r->t_start, tb, eps;
	double *y;
	int K;

	*out = (struct shcap_lag_pair){ { NAN, NAN, NAN }, NAN, NAN, 0 };
	if (in->nbody != 2 || !in->relative)
		return shcap_error(SHCAP_EINVAL, "no pair: %d bodies%s", in->nbody,
		                   in->nbody == 2 ? " without /moments/relative" : "");
	if (!(in->omega > 0)) /* steady shear: no period to divide by */
		return 0;
	eps = 1e-9 * T;
	K = (int)floor((s->t[s->n - 1] - ta) / T + 1e-9);
	if (K < 1)
		return 0;
	tb = ta + K * T;
	if (!(y = malloc(s->n * sizeof *y)))
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu times", s->n);
	for (int c = 0; c < 3; c++) {
		for (size_t i = 0; i < s->n; i++)
			y[i] = in->relative[3 * i + c];
		out->drift[c] = (value_at(s->t, y, s->n, tb, eps) - value_at(s->t, y, s->n, ta, eps)) / K;
	}
	free(y);
	out->t_start = ta;
	out->t_end = tb;
	out->periods = K;
	return 0;
}

/* L/peak_t, peak_MEASURE, peak_lag: the peaks res averaged. */
static int write_peaks(const struct shcap_lag_input *in, const struct shcap_lag_params *par,
                       const struct shcap_lag_result *res, const char *L, shcap_h5 *out)
{
	size_t nh = 2 * (size_t)res->periods, k;
	double *tp = malloc(3 * nh * sizeof *tp), *vp = tp + nh, *lag = vp + nh;
	char path[64], vname[32];
	int st, n;

	snprintf(vname, sizeof vname, "peak_%s", in->measure);
	if (!tp)
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu peaks", nh);
	st = shcap_lag_peak_list(&in->series, par, res, tp, vp, lag, &n);
	k = (size_t)n;
#define W(name, v, units)                                                      \
	if (!st) {                                                             \
		snprintf(path, sizeof path, "%s/%s", L, name);                 \
		st = shcap_h5_write_doubles(out, path, 1, &k, v, units);       \
	}
	W("peak_t", tp, "1/gamma_max");
	W(vname, vp, "1");
	W("peak_lag", lag, "1");
#undef W
	free(tp);
	return st;
}

/* The groups of f that /lag's file carries. */
static int copy_groups(shcap_h5 *f, shcap_h5 *out)
{
	static const char *groups[] = { "/mesh", "/scene", "/run", "/estimate", "/moments" };
	int st = 0;

	for (size_t i = 0; i < sizeof groups / sizeof groups[0] && !st; i++)
		if (shcap_h5_has(f, groups[i]))
			st = shcap_h5_copy(f, groups[i], out);
	return st;
}

/* The results r of one body (in) into group L. */
static int write_results(const struct shcap_lag_input *in, const struct shcap_lag_params *par,
                         const struct shcap_lag_result *r, const char *L, shcap_h5 *out)
{
	char peak[32], max[32];
	int st = shcap_h5_mkgroup(out, L);

	snprintf(peak, sizeof peak, "%s_peak", in->measure);
	snprintf(max, sizeof max, "%s_max", in->measure);
	if (!st) st = shcap_h5_set_double(out, L, "ca", in->ca, "1");
	if (!st) st = shcap_h5_set_double(out, L, "omega", in->omega, "1");
	if (!st) st = shcap_h5_set_double(out, L, "height", in->height, "a");
	if (!st) st = shcap_h5_set_double(out, L, peak, r->d_hat_peak, "1");
	if (!st) st = shcap_h5_set_double(out, L, max, r->d_hat_max, "1");
	if (!st) st = shcap_h5_set_double(out, L, "phase_lag", r->phase_lag, "1");
	if (!st) st = shcap_h5_set_double(out, L, "u_lat_mean", r->u_lat_mean, "a*gamma_max");
	if (!st) st = shcap_h5_set_double(out, L, "dN_mean", r->dN_mean, "1");
	if (!st) st = shcap_h5_set_int(out, L, "periods_used", r->periods, NULL);
	if (!st) st = shcap_h5_set_int(out, L, "skip_periods", r->skip_periods, NULL);
	if (!st) st = shcap_h5_set_string(out, L, "transient", r->auto_skip ? "auto" : "given");
	if (!st && r->auto_skip)
		st = shcap_h5_set_double(out, L, "tolerance", par->tol, "1");
	if (!st) st = shcap_h5_set_int(out, L, "n_peaks", r->n_peaks, NULL);
	if (!st) st = shcap_h5_set_double(out, L, "period", r->period, "1/gamma_max");
	if (!st) st = shcap_h5_set_double(out, L, "t_start", r->t_start, "1/gamma_max");
	if (!st) st = shcap_h5_set_double(out, L, "t_end", r->t_end, "1/gamma_max");
	if (!st && r->periods > 0)
		st = write_peaks(in, par, r, L, out);
	return st;
}

int shcap_lag_write(shcap_h5 *f, const struct shcap_lag_input *in,
                    const struct shcap_lag_params *par, const struct shcap_lag_result *r,
                    shcap_h5 *out)
{
	int st = copy_groups(f, out);

	return st ? st : write_results(in, par, r, "/lag", out);
}

static int write_error_in(const struct shcap_lag_error *err, const char *L, shcap_h5 *out);

int shcap_lag_write_bodies(shcap_h5 *f, const struct shcap_lag_input *in,
                           const struct shcap_lag_params *par,
                           const struct shcap_lag_result *res,
                           const struct shcap_lag_error *err,
                           const struct shcap_lag_pair *pair, shcap_h5 *out)
{
	const char *L = "/lag";
	int st = copy_groups(f, out);

	if (!st) st = shcap_h5_mkgroup(out, L);
	if (!st) st = shcap_h5_set_double(out, L, "ca", in->ca, "1");
	if (!st) st = shcap_h5_set_double(out, L, "omega", in->omega, "1");
	if (!st) st = shcap_h5_set_int(out, L, "bodies", in->nbody, NULL);
	if (!st && pair)
		st = shcap_h5_set_vector(out, L, "pair_drift", 3, pair->drift, "a");
	if (!st && pair)
		st = shcap_h5_set_int(out, L, "pair_periods", pair->periods, NULL);
	for (int b = 0; b < in->nbody && !st; b++) {
		struct shcap_lag_input one;
		char g[32];
		snprintf(g, sizeof g, "%s/body_%d", L, b + 1);
		shcap_lag_body(in, b, &one);
		st = write_results(&one, par, &res[b], g, out);
		if (!st && err)
			st = write_error_in(&err[b], g, out);
	}
	return st;
}

/* ---- the error estimate (estimate.h) ---- */

/* Companion c analysed in the window of the run's result r: the same transient. */
static int analyse_companion(const struct shcap_lag_series *c, const char *name,
                             const struct shcap_lag_params *par,
                             const struct shcap_lag_result *r, struct shcap_lag_result *rc)
{
	struct shcap_lag_params pc = *par;
	char why[256];
	int st;

	pc.auto_skip = 0;
	pc.skip_periods = r->skip_periods;
	if (!(st = shcap_lag_analyse(c, &pc, rc)) &&
	    !(rc->t_start == r->t_start && rc->t_end == r->t_end))
		return shcap_error(SHCAP_EFORMAT, "the %s companion's window t = %g to %g is not "
		                   "the run's (%g to %g)", name, rc->t_start, rc->t_end, r->t_start,
		                   r->t_end);
	if (st) {
		snprintf(why, sizeof why, "%s", shcap_errmsg()); /* shcap_error() overwrites it */
		return shcap_error(st, "the %s companion: %s", name, why);
	}
	return 0;
}

/* The error of X; NaN when X is (a steady run's lag, a series without height). */
static double error_of(double x, double xs, double xt, double factor)
{
	return isnan(x) ? NAN : shcap_estimate_error(x, xs, xt, factor);
}

int shcap_lag_estimate(const struct shcap_lag_input *in, const struct shcap_lag_params *par,
                       const struct shcap_lag_result *r, struct shcap_lag_error *err)
{
	const double eps = 1e-9 * (fabs(r->t_start) + fabs(r->t_end));
	struct shcap_lag_result rs, rt;
	double F = 0;
	int st;

	*err = (struct shcap_lag_error){ "", NAN, NAN, NAN, NAN, NAN };
	snprintf(err->measure, sizeof err->measure, "%s", in->measure);
	if (!in->has_estimate)
		return shcap_error(SHCAP_EINVAL, "no /moments/estimate");
	for (size_t i = 0; i < in->series.n; i++)
		if (in->series.t[i] >= r->t_start - eps && in->series.t[i] <= r->t_end + eps)
			F = fmax(F, in->factor[i]);
	err->factor = F;
	if ((st = analyse_companion(&in->space, "space", par, r, &rs)) ||
	    (st = analyse_companion(&in->time, "time", par, r, &rt)))
		return st;
	err->d_hat_peak = error_of(r->d_hat_peak, rs.d_hat_peak, rt.d_hat_peak, F);
	err->phase_lag = error_of(r->phase_lag, rs.phase_lag, rt.phase_lag, F);
	err->u_lat_mean = error_of(r->u_lat_mean, rs.u_lat_mean, rt.u_lat_mean, F);
	err->dN_mean = error_of(r->dN_mean, rs.dN_mean, rt.dN_mean, F);
	return 0;
}

int shcap_lag_write_error(const struct shcap_lag_error *err, shcap_h5 *out)
{
	return write_error_in(err, "/lag", out);
}

static int write_error_in(const struct shcap_lag_error *err, const char *L, shcap_h5 *out)
{
	char name[32];
	int st;

	snprintf(name, sizeof name, "%s_peak_err", *err->measure ? err->measure : "d_hat");
	st = shcap_h5_set_double(out, L, name, err->d_hat_peak, "1");

	if (!st) st = shcap_h5_set_double(out, L, "phase_lag_err", err->phase_lag, "1");
	if (!st) st = shcap_h5_set_double(out, L, "u_lat_mean_err", err->u_lat_mean, "a*gamma_max");
	if (!st) st = shcap_h5_set_double(out, L, "dN_mean_err", err->dN_mean, "1");
	if (!st) st = shcap_h5_set_double(out, L, "space_factor", err->factor, "1");
	return st;
}
