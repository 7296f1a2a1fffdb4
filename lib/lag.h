/* Time-series analysis of a run's moments (DESIGN §7): peak deformation, phase lag of the
 * deformation behind the shear, mean migration velocity and mean normal stress difference
 * over whole periods after the transient.
 *
 * Units as everywhere (DESIGN §1): time in 1/γ̇max, lengths in a, velocities in a γ̇max. The
 * shear is γ̇(t) = cos(Ω t), so |γ̇| is largest at t_k = k π/Ω, the starts of the half
 * periods. T = 2π/Ω.
 *
 * Which peaks count. D̂ responds to |γ̇| and oscillates at 2Ω: two maxima per period, one
 * in each half period [t_k, t_k + T/2). In each half period of the averaging window the
 * peak is the largest local maximum of D̂ whose (interpolated) time falls in it; a smaller
 * secondary maximum in the same half period is ignored, and a half period without a
 * maximum (the peak sits on the boundary and was counted in the neighbour) contributes
 * none. Its phase lag is (t_maxD − t_k)/T with t_k the start of that half period, the
 * preceding maximum of |γ̇|, so a lag lies in [0, 1/2); lags close to 0 or 1/2 are at the
 * edge of that convention.
 *
 * Interpolation. A local maximum of the samples (D̂_i > D̂_{i−1}, D̂_i >= D̂_{i+1}) is refined
 * on the polynomial of degree 7 through the 8 samples around it (4 each side of the
 * interval holding the maximum), maximised in [t_{i−1}, t_{i+1}] by safeguarded Newton
 * steps. Local, so a kink of D̂ elsewhere (where the farthest surface point jumps from one
 * tip to another, typically near the minima) does not reach the peak. The error falls as
 * (samples per period)^-8: for D̂ = A + B cos²(Ω(t − t0)), with B = 0.2, 6e-9 in D̂_peak and
 * 6e-8 in the lag at 40 samples per period, 2e-6 and 3e-6 at 20; write at least 40
 * outputs per period for lags to 1e-6. Heights at window ends between samples use the
 * same polynomial.
 *
 * Averages over the window [t_a, t_b] = [N T, (N + P) T], N the periods skipped, P the
 * whole periods left: u_lat_mean = (h(t_b) − h(t_a))/(t_b − t_a), exact for a height that
 * is linear plus T-periodic when t_a and t_b are output times (an integer number of
 * outputs per period), else to the interpolation error; ΔN_mean the mean over the P
 * periods of the constant term of a least-squares fit of a linear drift plus harmonics
 * k Ω, k <= K = min(8, (m − 3)/2), to the m outputs of each period [t, t + T): for
 * uniform outputs at an integer number per period that is the sample mean (spectrally
 * accurate), and for any sampling it is exact for a drift plus harmonics up to K.
 *
 * Steady shear (Ω = 0): the window is the final half of the run (from the first sample at
 * or after its midpoint to the end), d_hat_peak is the final D̂, the phase lag is NaN.
 *
 * Files: shcap_lag_read() reads the /moments of a run, shcap_lag_analyse() analyses its
 * series, shcap_lag_write() writes /lag, and shcap_lag_estimate() the errors of a run
 * with an error estimate; shcap-lag(1) is those calls apart from option parsing and
 * printing. */
#ifndef SHCAP_LAG_H
#define SHCAP_LAG_H

#include <stddef.h>

#include "h5io.h"

#define SHCAP_LAG_TOL 1e-2  /* default relative tolerance of the transient detection */

struct shcap_lag_series {
	size_t n;             /* number of samples */
	const double *t;      /* [n] output times, strictly increasing, 1/γ̇max */
	const double *d_hat;  /* [n] deformation index D̂ */
	const double *height; /* [n] height of the centre of mass x_c,y, a (NULL: no u_lat) */
	const double *dN;     /* [n] normal stress difference ΔN (NULL: no dN_mean) */
};

struct shcap_lag_params {
	double omega;       /* Ω = ω/γ̇max >= 0; 0 is steady shear */
	int auto_skip;      /* 1: detect the transient; 0: skip skip_periods periods */
	int skip_periods;   /* >= 0, used when auto_skip is 0 */
	double tol;         /* auto_skip: the transient ends with the first period k whose
	                       largest peak P_k has |P_k − P_{k+1}| <= tol P_{k+1} */
};

struct shcap_lag_result {
	double period;      /* T = 2π/Ω (NaN steady), 1/γ̇max */
	int auto_skip;      /* 1 when skip_periods was detected, 0 when given */
	int skip_periods;   /* whole periods taken as transient (0 steady) */
	int periods;        /* whole periods P in the window (0 steady) */
	int n_peaks;        /* peaks of D̂ averaged (at most 2P; 0 steady) */
	double t_start, t_end;  /* the window [t_a, t_b], 1/γ̇max */
	double d_hat_peak;  /* mean of the peak values (steady: final D̂) */
	double d_hat_max;   /* largest D̂ in the window (peaks; steady: samples) */
	double phase_lag;   /* mean (t_maxD − t_maxS)/T over the peaks, in [0, 1/2); NaN steady */
	double u_lat_mean;  /* mean migration velocity, a γ̇max (NaN without height) */
	double dN_mean;     /* mean ΔN (NaN without dN) */
};

/* Analyse series s with parameters par into res. Returns 0; SHCAP_EINVAL with a message
 * for bad input (times not increasing, non-finite values, Ω < 0), too sparse a sampling
 * (fewer than 7 samples per period), too short a run (less than one whole period after
 * the transient), a transient that never ends (auto_skip), or no peak found. */
int shcap_lag_analyse(const struct shcap_lag_series *s, const struct shcap_lag_params *par,
                      struct shcap_lag_result *res);

/* Peaks of D̂ by the rule above in the nhalf half periods [t_from + j T/2, t_from +
 * (j+1) T/2), t_from a multiple of T/2: time t_peak[j] and value v_peak[j] (arrays of
 * nhalf), NaN for a half period without a peak. omega > 0. Returns 0 or SHCAP_EINVAL/
 * SHCAP_ENOMEM. */
int shcap_lag_peaks(const struct shcap_lag_series *s, double omega, double t_from,
                    int nhalf, double *t_peak, double *v_peak);

/* The peaks that shcap_lag_analyse() averaged into res (res->periods >= 1, oscillating
 * shear): in time order, the n half periods of the window that have one, with time
 * t_peak, value v_peak and lag (t_peak − t_k)/T; arrays of 2 res->periods. Returns 0 or
 * SHCAP_EINVAL/SHCAP_ENOMEM. */
int shcap_lag_peak_list(const struct shcap_lag_series *s, const struct shcap_lag_params *par,
                        const struct shcap_lag_result *res, double *t_peak, double *v_peak,
                        double *lag, int *n);

/* ---- files (shcap(5)): the /moments of shcap-moments in, the group /lag out ---- */

/* The deformation measures a run's peaks may be taken of (shcap-moments' columns of
 * those names): D^ (the default), the deformation from the rest shape, Taylor's D. */
#define SHCAP_LAG_MEASURES "d_hat d_rest d_taylor"

struct shcap_lag_input {
	/* the deformation measure whose peaks are analysed (one of SHCAP_LAG_MEASURES): the
	 * series' d_hat holds it, and the results written are named after it
	 * (MEASURE_peak, MEASURE_max, peak_MEASURE, MEASURE_peak_err) */
	char measure[16];
	struct shcap_lag_series series; /* /moments/t, the measure, dN and the y of centroid */
	double ca, omega;   /* /moments@ca, @omega, else those of /scene; ca NaN if neither */
	double height;      /* /scene@height, else /mesh@height, else NaN */
	/* the error estimate, /moments/estimate of a run of shcap-step --estimate: the
	 * companions' series, read as series from /moments/estimate/space and time, and
	 * the space factor F(t) /moments/estimate/space_factor [n] */
	int has_estimate;
	struct shcap_lag_series space, time;
	const double *factor;
	double *buf;        /* owns the arrays of the series and factor */
	/* Several bodies (/moments@bodies = nbody > 1, shcap(5)): each body's series (and
	 * its companions'), and its height, the y of its initial centre /mesh/centre; the
	 * fields above are body 1's. For a pair, /moments/relative [n][3], the centre of
	 * mass of body 2 minus body 1's (NULL otherwise). One body: nbody 1, the arrays
	 * NULL. Owned (buf and bodies). */
	int nbody;
	struct shcap_lag_series *body, *body_space, *body_time; /* nbody each */
	double *heights;    /* nbody */
	const double *relative;
};

/* Read the /moments of f: t and d_hat required ([n], n >= 2), dN and centroid ([n][3])
 * optional (series.dN, series.height NULL without them), omega required; the same of
 * /moments/estimate/space and time, and space_factor [n], when /moments/estimate
 * exists. Returns 0 or a status (SHCAP_EFORMAT without /moments or omega, or for a
 * wrong shape), in holding nothing to free. */
int shcap_lag_read(shcap_h5 *f, struct shcap_lag_input *in);
/* Is m one of the words of SHCAP_LAG_MEASURES? 1 or 0. */
int shcap_lag_measure_known(const char *m);
/* The same with the deformation measure of that name in place of D^ (SHCAP_EINVAL for a
 * name not in SHCAP_LAG_MEASURES, SHCAP_EFORMAT for a file without its series). */
int shcap_lag_read_measure(shcap_h5 *f, const char *measure, struct shcap_lag_input *in);
/* Free what shcap_lag_read() allocated (NULL-safe, idempotent). */
void shcap_lag_input_free(struct shcap_lag_input *in);
/* Body b (0 .. nbody-1) of in as an input of one body, for shcap_lag_analyse(),
 * shcap_lag_estimate() and the writers: its series, companions and height, sharing in's
 * arrays (one owns nothing; do not free it). */
void shcap_lag_body(const struct shcap_lag_input *in, int b, struct shcap_lag_input *one);

/* A pair's net relative displacement per period: the change of the relative position
 * r = x_c(2) - x_c(1) over the window [t_a, t_b] of whole periods after the later of the
 * two bodies' transients (res[0], res[1] their results), divided by its periods P:
 * (r(t_b) - r(t_a))/P, a per period, r at the window's ends as heights are (lag.h
 * above). NaN in steady shear (no period). */
struct shcap_lag_pair {
	double drift[3];         /* a per period */
	double t_start, t_end;   /* the window, 1/γ̇max */
	int periods;             /* P */
};
/* Of in (nbody = 2, with relative) and its bodies' results res[2]. Returns 0, or
 * SHCAP_EINVAL for an input that is not a pair's. */
int shcap_lag_pair(const struct shcap_lag_input *in, const struct shcap_lag_result *res,
                   struct shcap_lag_pair *out);

/* Write into out the groups /mesh, /scene, /run and /moments of f that exist, and /lag:
 * attributes ca, omega, height, the results of res, the transient used (and the
 * tolerance par->tol of an automatic one), and for oscillating shear the peaks averaged
 * (datasets peak_t, peak_d_hat, peak_lag, shcap-lag(1)). The caller stamps the history and
 * commits out. */
int shcap_lag_write(shcap_h5 *f, const struct shcap_lag_input *in,
                    const struct shcap_lag_params *par, const struct shcap_lag_result *res,
                    shcap_h5 *out);

/* The estimated absolute errors of the results of a run with an error estimate
 * (estimate.h, shcap-step --estimate): X_err = F |X - X_space| + |X_time - X|, X_space
 * and X_time the same analysis of the companions' series in the run's window (its
 * transient given), F the largest space factor over the outputs of the window
 * [t_start, t_end]. NaN where X is NaN. */
struct shcap_lag_error {
	char measure[16];   /* the input's (a copy), naming MEASURE_peak_err ("": d_hat) */
	double factor;      /* F, the largest space factor in the window */
	double d_hat_peak, phase_lag, u_lat_mean, dN_mean; /* units of X */
};

/* The errors of res, analysed by shcap_lag_analyse(in->series, par), into err. Returns
 * 0; or, err NaN but its factor, SHCAP_EINVAL without an estimate, the status of a
 * companion's failed analysis (shcap_errmsg() naming the companion), or SHCAP_EFORMAT
 * for a companion whose window is not the run's (other output times). */
int shcap_lag_estimate(const struct shcap_lag_input *in, const struct shcap_lag_params *par,
                       const struct shcap_lag_result *res, struct shcap_lag_error *err);
/* Attributes d_hat_peak_err, phase_lag_err, u_lat_mean_err, dN_mean_err and space_factor
 * (F) of /lag in out, after shcap_lag_write(). */
int shcap_lag_write_error(const struct shcap_lag_error *err, shcap_h5 *out);

/* Several bodies: into out the groups of f as shcap_lag_write() copies them, /lag with
 * attributes ca, omega and bodies, and for each body b a group /lag/body_B (B = b + 1)
 * holding what /lag holds for one body (shcap_lag_write(), with err[b] when err is not
 * NULL shcap_lag_write_error()), res[b] analysed from shcap_lag_body(in, b); for a pair
 * (pair not NULL) /lag@pair_drift [3] and @pair_periods. */
int shcap_lag_write_bodies(shcap_h5 *f, const struct shcap_lag_input *in,
                           const struct shcap_lag_params *par,
                           const struct shcap_lag_result *res,
                           const struct shcap_lag_error *err,
                           const struct shcap_lag_pair *pair, shcap_h5 *out);

#endif
