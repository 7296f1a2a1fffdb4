/* Real spherical-harmonic transforms: FFTW along longitude, Legendre sums with tables
 * built once per grid (GSL), O(p^3) per transform. Layout and basis: sht.h. */
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <fftw3.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_sf_legendre.h>

#include "sht.h"
#include "status.h"

struct shcap_sht {
	int p, nlat, nlon;
	size_t nm;          /* (n, m >= 0) pairs: (p+1)(p+2)/2 */
	double *x, *s, *w;  /* nlat: cos t, sin t, Gauss weight */
	double *P, *dP;     /* nlat * nm: scaled P_n^m(x_j) and d/dt, sqrt(2) folded in for m > 0 */
	double *row;        /* scratch: one latitude of values */
	fftw_complex *spec, *spec2; /* scratch: spectra, nlon/2 + 1 each */
	fftw_plan r2c, c2r;
};

/* Index of (n, m >= 0) in a Legendre table row (GSL's triangular order). */
static inline size_t lidx(int n, int m) { return (size_t)n * (n + 1) / 2 + m; }

/* By Newton's method on the three-term recurrence, in long double: GSL's glfixed weights
 * are only ~1e-11 accurate for sizes it has no stored table for, which would put a floor
 * under the transforms at high degree (and under the PoU patch, pou.c). */
void shcap_sht_gauss_legendre(int n, double *x, double *w, double *s)
{
	for (int j = 0; j < n; j++) {
		long double z = cosl(M_PI * (j + 0.75L) / (n + 0.5L)), dp = 1, dz;
		int it = 0;
		do {
			long double p0 = 1, p1 = z;
			for (int k = 2; k <= n; k++) {
				long double p2 = ((2 * k - 1) * z * p1 - (k - 1) * p0) / k;
				p0 = p1, p1 = p2;
			}
			dp = n * (z * p1 - p0) / (z * z - 1);
			dz = p1 / dp;
			z -= dz;
		} while (fabsl(dz) > 1e-19L && ++it < 100);
		x[j] = (double)z;
		w[j] = (double)(2 / ((1 - z * z) * dp * dp));
		if (s)
			s[j] = (double)sqrtl((1 - z) * (1 + z));
	}
}

static int legendre_tables(shcap_sht *sht)
{
	/* GSL's array routines need room beyond the (n, m) table for their own factors */
	size_t len = gsl_sf_legendre_array_n(sht->p);
	double *P = malloc(2 * len * sizeof *P), *dP = P + len;
	int j, n, m, st = 0;

	if (!P)
		return shcap_error(SHCAP_ENOMEM, "no memory for Legendre tables");
	for (j = 0; j < sht->nlat && !st; j++) {
		double *Pj = sht->P + j * sht->nm, *dPj = sht->dP + j * sht->nm;
		st = gsl_sf_legendre_deriv_alt_array_e(GSL_SF_LEGENDRE_SPHARM, sht->p,
		                                       sht->x[j], 1.0, P, dP);
		for (n = 0; n <= sht->p; n++)
			for (m = 0; m <= n; m++) {
				double scale = m ? M_SQRT2 : 1.0;
				Pj[lidx(n, m)] = scale * P[gsl_sf_legendre_array_index(n, m)];
				dPj[lidx(n, m)] = scale * dP[gsl_sf_legendre_array_index(n, m)];
			}
	}
	free(P);
	if (st)
		return shcap_error(SHCAP_ENUMERIC, "Legendre table: %s", gsl_strerror(st));
	return 0;
}

static int make_plans(shcap_sht *sht)
{
	int ok;

	/* The FFTW planner is not thread-safe; execution with new arrays is. Unaligned
	 * plans, because the transforms read and write rows of the caller's grids. */
#pragma omp critical(shcap_fftw_planner)
	{
		sht->r2c = fftw_plan_dft_r2c_1d(sht->nlon, sht->row, sht->spec,
		                                FFTW_ESTIMATE | FFTW_UNALIGNED);
		sht->c2r = fftw_plan_dft_c2r_1d(sht->nlon, sht->spec, sht->row,
		                                FFTW_ESTIMATE | FFTW_UNALIGNED);
		ok = sht->r2c && sht->c2r;
	}
	return ok ? 0 : shcap_error(SHCAP_ENOMEM, "cannot plan FFT of length %d", sht->nlon);
}

shcap_sht *shcap_sht_alloc(int p)
{
	shcap_sht *sht;
	size_t tab;

	if (p < 1 || p > SHCAP_SHT_PMAX) {
		shcap_error(SHCAP_EINVAL, "degree %d outside 1..%d", p, SHCAP_SHT_PMAX);
		return NULL;
	}
	sht = calloc(1, sizeof *sht);
	if (!sht) {
		shcap_error(SHCAP_ENOMEM, "no memory for transform of degree %d", p);
		return NULL;
	}
	sht->p = p;
	sht->nlat = p + 1;
	sht->nlon = 2 * p + 2;
	sht->nm = lidx(p, p) + 1;
	tab = sht->nlat * sht->nm;
	sht->x = malloc(3 * sht->nlat * sizeof(double));
	sht->P = malloc(2 * tab * sizeof(double));
	sht->row = fftw_malloc(sht->nlon * sizeof(double));
	sht->spec = fftw_malloc((sht->nlon + 2) * sizeof(fftw_complex));
	if (!sht->x || !sht->P || !sht->row || !sht->spec) {
		shcap_sht_free(sht);
		shcap_error(SHCAP_ENOMEM, "no memory for transform of degree %d", p);
		return NULL;
	}
	sht->s = sht->x + sht->nlat;
	sht->w = sht->s + sht->nlat;
	sht->dP = sht->P + tab;
	sht->spec2 = sht->spec + sht->nlon / 2 + 1;
	shcap_sht_gauss_legendre(sht->nlat, sht->x, sht->w, sht->s);
	if (legendre_tables(sht) || make_plans(sht)) {
		shcap_sht_free(sht);
		return NULL;
	}
	return sht;
}

void shcap_sht_free(shcap_sht *sht)
{
	if (!sht)
		return;
#pragma omp critical(shcap_fftw_planner)
	{
		if (sht->r2c)
			fftw_destroy_plan(sht->r2c);
		if (sht->c2r)
			fftw_destroy_plan(sht->c2r);
	}
	fftw_free(sht->row);
	fftw_free(sht->spec);
	free(sht->x);
	free(sht->P);
	free(sht);
}

int shcap_sht_degree(const shcap_sht *sht) { return sht->p; }
int shcap_sht_nlat(const shcap_sht *sht) { return sht->nlat; }
int shcap_sht_nlon(const shcap_sht *sht) { return sht->nlon; }
size_t shcap_sht_npoints(const shcap_sht *sht) { return (size_t)sht->nlat * sht->nlon; }
const double *shcap_sht_cos_theta(const shcap_sht *sht) { return sht->x; }
const double *shcap_sht_sin_theta(const shcap_sht *sht) { return sht->s; }
const double *shcap_sht_weights(const shcap_sht *sht) { return sht->w; }
double shcap_sht_phi(const shcap_sht *sht, int k) { return 2 * M_PI * k / sht->nlon; }

double shcap_sht_area_weight(const shcap_sht *sht, int j)
{
	return sht->w[j] * 2 * M_PI / sht->nlon;
}

int shcap_sht_analyse(shcap_sht *sht, const double *grid, double *coef)
{
	int j, n, m, p = sht->p;

	memset(coef, 0, shcap_sht_ncoef(p) * sizeof *coef);
	for (j = 0; j < sht->nlat; j++) {
		const double *P = sht->P + j * sht->nm;
		double scale = shcap_sht_area_weight(sht, j);

		/* out-of-place r2c preserves its input */
		fftw_execute_dft_r2c(sht->r2c, (double *)grid + (size_t)j * sht->nlon, sht->spec);
		for (m = 0; m <= p; m++) {
			double re = creal(sht->spec[m]) * scale, im = -cimag(sht->spec[m]) * scale;
			for (n = m; n <= p; n++) {
				double Pv = P[lidx(n, m)];
				coef[n * n + n + m] += Pv * re;
				if (m)
					coef[n * n + n - m] += Pv * im;
			}
		}
	}
	return 0;
}

int shcap_sht_analyse_grad_adjoint(shcap_sht *sht, const double *g, const double *h,
                                   double *coef)
{
	int j, n, m, p = sht->p;
	fftw_complex *G = sht->spec, *H = sht->spec2;

	memset(coef, 0, shcap_sht_ncoef(p) * sizeof *coef);
	for (j = 0; j < sht->nlat; j++) {
		const double *P = sht->P + j * sht->nm, *dP = sht->dP + j * sht->nm;
		double scale = shcap_sht_area_weight(sht, j);

		fftw_execute_dft_r2c(sht->r2c, (double *)g + (size_t)j * sht->nlon, G);
		fftw_execute_dft_r2c(sht->r2c, (double *)h + (size_t)j * sht->nlon, H);
		for (m = 0; m <= p; m++) {
			/* sum_k g cos = Re G, sum_k g sin = -Im G (FFTW's e^{-i m f}) */
			double gc = creal(G[m]) * scale, gs = -cimag(G[m]) * scale;
			double hc = creal(H[m]) * scale, hs = -cimag(H[m]) * scale;
			for (n = m; n <= p; n++) {
				double dPv = dP[lidx(n, m)], mPv = m * P[lidx(n, m)];
				/* d/df of cos(m f) is -m sin, of sin(m f) is m cos */
				coef[n * n + n + m] += dPv * gc - mPv * hs;
				if (m)
					coef[n * n + n - m] += dPv * gs + mPv * hc;
			}
		}
	}
	return 0;
}

/* One latitude's spectrum X_m of a field (table T = P or dP); X_m = (A_m - i B_m)/2
 * for m > 0 so that FFTW's c2r gives A_0 + sum A_m cos + B_m sin. */
static void latitude_spectrum(const shcap_sht *sht, const double *T, const double *coef,
                              fftw_complex *X)
{
	int n, m, p = sht->p;

	for (m = 0; m <= p; m++) {
		double a = 0, b = 0;
		for (n = m; n <= p; n++) {
			a += T[lidx(n, m)] * coef[n * n + n + m];
			if (m)
				b += T[lidx(n, m)] * coef[n * n + n - m];
		}
		X[m] = m ? 0.5 * (a - I * b) : a;
	}
	for (m = p + 1; m <= sht->nlon / 2; m++)
		X[m] = 0;
}

int shcap_sht_synthesise_grad(shcap_sht *sht, const double *coef, double *f,
                              double *f_theta, double *f_phi)
{
	int j, m, nh = sht->nlon / 2;
	size_t nl = sht->nlon;

	for (j = 0; j < sht->nlat; j++) {
		const double *P = sht->P + j * sht->nm, *dP = sht->dP + j * sht->nm;
		if (f || f_phi)
			latitude_spectrum(sht, P, coef, sht->spec2);
		if (f_phi) {
			for (m = 0; m <= nh; m++)
				sht->spec[m] = I * m * sht->spec2[m];
			fftw_execute_dft_c2r(sht->c2r, sht->spec, f_phi + j * nl);
		}
		if (f) /* c2r overwrites its input: spec2 is used last */
			fftw_execute_dft_c2r(sht->c2r, sht->spec2, f + j * nl);
		if (f_theta) {
			latitude_spectrum(sht, dP, coef, sht->spec);
			fftw_execute_dft_c2r(sht->c2r, sht->spec, f_theta + j * nl);
		}
	}
	return 0;
}

int shcap_sht_synthesise(shcap_sht *sht, const double *coef, double *grid)
{
	return shcap_sht_synthesise_grad(sht, coef, grid, NULL, NULL);
}

void shcap_sht_dphi(int p, const double *coef, double *dcoef)
{
	int n, m;

	for (n = 0; n <= p; n++) {
		dcoef[n * n + n] = 0;
		for (m = 1; m <= n; m++) {
			/* A cos + B sin -> m B cos - m A sin */
			dcoef[n * n + n + m] = m * coef[n * n + n - m];
			dcoef[n * n + n - m] = -m * coef[n * n + n + m];
		}
	}
}

void shcap_sht_resize(int p_in, const double *in, int p_out, double *out)
{
	size_t nin = shcap_sht_ncoef(p_in), nout = shcap_sht_ncoef(p_out);

	if (nout <= nin) {
		memmove(out, in, nout * sizeof *out);
	} else {
		memmove(out, in, nin * sizeof *out);
		memset(out + nin, 0, (nout - nin) * sizeof *out);
	}
}

double shcap_sht_eval(int p, const double *coef, double theta, double phi)
{
	double *tab = malloc(gsl_sf_legendre_array_n(p) * sizeof(double));
	double sum = 0;
	int n, m;

	if (!tab)
		return NAN;
	if (gsl_sf_legendre_array_e(GSL_SF_LEGENDRE_SPHARM, p, cos(theta), 1.0, tab)) {
		free(tab);
		return NAN;
	}
	for (m = 0; m <= p; m++) {
		double c = cos(m * phi), s = sin(m * phi);
		for (n = m; n <= p; n++) {
			double Pv = tab[gsl_sf_legendre_array_index(n, m)];
			if (m)
				sum += M_SQRT2 * Pv * (c * coef[n * n + n + m] + s * coef[n * n + n - m]);
			else
				sum += Pv * coef[n * n + n];
		}
	}
	free(tab);
	return sum;
}
