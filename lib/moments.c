/* Measured quantities of a capsule state by spectral quadrature (DESIGN §7), and of every
 * state of a file; see moments.h for definitions, units and the layout of /moments. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_sf_legendre.h>

#include "bending.h"
#include "estimate.h"
#include "membrane.h"
#include "moments.h"
#include "sht.h"
#include "status.h"

struct shcap_moments_workspace {
	int p, q, nlat, nlon;
	size_t np, ncp, ncq;
	shcap_sht *sht;           /* degree q */
	double *cq;               /* one field padded to degree q */
	double *X, *Xt, *Xp, *U;  /* 3 * np each: position, its derivatives, velocity */
	double *nS;               /* 3 * np: n dS/dΩ = x_θ × x_φ / sin θ */
	double *dS;               /* np: dS/dΩ */
	double *g;                /* np: |x − x_c|² on the grid */
	double *leg;              /* Legendre table for off-grid evaluation, degree p */
	double *cs;               /* 2 (p+1): cos m φ, sin m φ */
	const double *coef;       /* position coefficients of the current state */
	double xc[3];             /* centre of mass of the current state */
	/* the rest shape (shcap_moments_set_reference): its area element dA₀/dΩ times the
	 * quadrature weight (np), its mean X̄ over dA₀ and the inverse of its second moment
	 * G = ∫ (X − X̄)(X − X̄)ᵀ dA₀; its positions on the grid R (3 * np) */
	int have_ref;
	double *R, *wA0, A0, Xm[3], Ginv[9];
};

shcap_moments_workspace *shcap_moments_alloc(int p, int q)
{
	shcap_moments_workspace *w;

	if (p < 1 || q < p || q > SHCAP_SHT_PMAX) {
		shcap_error(SHCAP_EINVAL, "moments: degrees p = %d, q = %d: need 1 <= p <= q <= %d",
		            p, q, SHCAP_SHT_PMAX);
		return NULL;
	}
	w = calloc(1, sizeof *w);
	if (!w) {
		shcap_error(SHCAP_ENOMEM, "no memory for moments of degree %d", q);
		return NULL;
	}
	w->p = p;
	w->q = q;
	w->sht = shcap_sht_alloc(q);
	if (!w->sht) {
		free(w);
		return NULL;
	}
	w->nlat = shcap_sht_nlat(w->sht);
	w->nlon = shcap_sht_nlon(w->sht);
	w->np = shcap_sht_npoints(w->sht);
	w->ncp = shcap_sht_ncoef(p);
	w->ncq = shcap_sht_ncoef(q);
	w->cq = malloc(w->ncq * sizeof(double));
	w->X = malloc(21 * w->np * sizeof(double));
	w->leg = malloc(gsl_sf_legendre_array_n(p) * sizeof(double));
	w->cs = malloc(2 * (size_t)(p + 1) * sizeof(double));
	if (!w->cq || !w->X || !w->leg || !w->cs) {
		shcap_moments_free(w);
		shcap_error(SHCAP_ENOMEM, "no memory for moments of degree %d", q);
		return NULL;
	}
	w->Xt = w->X + 3 * w->np;
	w->Xp = w->Xt + 3 * w->np;
	w->U = w->Xp + 3 * w->np;
	w->nS = w->U + 3 * w->np;
	w->dS = w->nS + 3 * w->np;
	w->g = w->dS + w->np;
	w->R = w->g + w->np;
	w->wA0 = w->R + 3 * w->np;
	return w;
}

void shcap_moments_free(shcap_moments_workspace *w)
{
	if (!w)
		return;
	shcap_sht_free(w->sht);
	free(w->cq);
	free(w->X);
	free(w->leg);
	free(w->cs);
	free(w);
}

int shcap_moments_degree(const shcap_moments_workspace *w) { return w->p; }
int shcap_moments_fine_degree(const shcap_moments_workspace *w) { return w->q; }

/* Synthesise the three components of a degree-p vector field on the degree-q grid. */
static void synth3(shcap_moments_workspace *w, const double *coef, double *f, double *ft,
                   double *fp)
{
	for (int c = 0; c < 3; c++) {
		shcap_sht_resize(w->p, coef + c * w->ncp, w->q, w->cq);
		shcap_sht_synthesise_grad(w->sht, w->cq, f + c * w->np, ft ? ft + c * w->np : NULL,
		                          fp ? fp + c * w->np : NULL);
	}
}

/* The position x(ŷ) of the current state at the unit vector ŷ of the parameter sphere,
 * O(p^2): one Legendre table for the three components (basis of sht.h, as
 * shcap_sht_eval). Returns 0 or a GSL status. */
static int position_at(shcap_moments_workspace *w, const double y[3], double x[3])
{
	int p = w->p, n, m, st;
	double ct = fmax(-1.0, fmin(1.0, y[2])), rho = hypot(y[0], y[1]);
	double c1 = rho > 0 ? y[0] / rho : 1.0, s1 = rho > 0 ? y[1] / rho : 0.0;
	double *cm = w->cs, *sm = w->cs + p + 1;

	st = gsl_sf_legendre_array_e(GSL_SF_LEGENDRE_SPHARM, p, ct, 1.0, w->leg);
	if (st)
		return st;
	cm[0] = 1, sm[0] = 0;
	for (m = 1; m <= p; m++) {
		cm[m] = cm[m - 1] * c1 - sm[m - 1] * s1;
		sm[m] = sm[m - 1] * c1 + cm[m - 1] * s1;
	}
	for (int c = 0; c < 3; c++) {
		const double *a = w->coef + c * w->ncp;
		double sum = 0;
		for (m = 0; m <= p; m++) {
			double part = 0;
			for (n = m; n <= p; n++) {
				double Pv = w->leg[gsl_sf_legendre_array_index(n, m)];
				part += Pv * (m ? cm[m] * a[n * n + n + m] + sm[m] * a[n * n + n - m]
				                : a[n * n + n]);
			}
			sum += m ? M_SQRT2 * part : part;
		}
		x[c] = sum;
	}
	return 0;
}

/* s |x(ŷ) − x_c|², s = ±1, at ŷ = normalise(y0 + a e1 + b e2). */
static double chart_value(shcap_moments_workspace *w, double s, const double y0[3],
                          const double e1[3], const double e2[3], double a, double b,
                          double ynew[3])
{
	double y[3], x[3], r = 0, g = 0;
	int i;

	for (i = 0; i < 3; i++) {
		y[i] = y0[i] + a * e1[i] + b * e2[i];
		r += y[i] * y[i];
	}
	r = sqrt(r);
	for (i = 0; i < 3; i++)
		y[i] /= r;
	if (ynew)
		memcpy(ynew, y, sizeof y);
	if (position_at(w, y, x))
		return NAN;
	for (i = 0; i < 3; i++)
		g += (x[i] - w->xc[i]) * (x[i] - w->xc[i]);
	return s * g;
}

static void tangents(const double y[3], double e1[3], double e2[3])
{
	double a[3] = { 0, 0, 1 }, d, r = 0;
	int i;

	if (fabs(y[2]) > 0.9)
		a[0] = 1, a[2] = 0;
	d = a[0] * y[0] + a[1] * y[1] + a[2] * y[2];
	for (i = 0; i < 3; i++) {
		e1[i] = a[i] - d * y[i];
		r += e1[i] * e1[i];
	}
	r = sqrt(r);
	for (i = 0; i < 3; i++)
		e1[i] /= r;
	e2[0] = y[1] * e1[2] - y[2] * e1[1];
	e2[1] = y[2] * e1[0] - y[0] * e1[2];
	e2[2] = y[0] * e1[1] - y[1] * e1[0];
}

/* Maximise s |x − x_c|² over the parameter sphere from ŷ = y: Newton steps in a local
 * chart (re-centred at every step, so the poles are ordinary points), with central
 * differences of step H for gradient and Hessian and a trust radius that falls back to
 * gradient steps where the Hessian is not definite. Returns the maximum of s g. The
 * extremal value is second-order in the position error, so the O(H²) difference error
 * leaves it exact to round-off. */
static double refine_extremum(shcap_moments_workspace *w, double s, double y[3])
{
	const double H = 1e-4;
	double trust = M_PI / (w->q + 1), F0 = chart_value(w, s, y, y, y, 0, 0, NULL);
	double e1[3], e2[3];

	for (int it = 0; it < 100 && isfinite(F0); it++) {
		double fp0, fm0, f0p, f0m, fpp, fpm, fmp, fmm, g1, g2, h11, h22, h12, det, d1, d2;
		double len, ytry[3];

		tangents(y, e1, e2);
		fp0 = chart_value(w, s, y, e1, e2, H, 0, NULL);
		fm0 = chart_value(w, s, y, e1, e2, -H, 0, NULL);
		f0p = chart_value(w, s, y, e1, e2, 0, H, NULL);
		f0m = chart_value(w, s, y, e1, e2, 0, -H, NULL);
		fpp = chart_value(w, s, y, e1, e2, H, H, NULL);
		fpm = chart_value(w, s, y, e1, e2, H, -H, NULL);
		fmp = chart_value(w, s, y, e1, e2, -H, H, NULL);
		fmm = chart_value(w, s, y, e1, e2, -H, -H, NULL);
		g1 = (fp0 - fm0) / (2 * H);
		g2 = (f0p - f0m) / (2 * H);
		h11 = (fp0 - 2 * F0 + fm0) / (H * H);
		h22 = (f0p - 2 * F0 + f0m) / (H * H);
		h12 = (fpp - fpm - fmp + fmm) / (4 * H * H);
		det = h11 * h22 - h12 * h12;
		if (!(hypot(g1, g2) > 0))
			break;
		if (h11 < 0 && det > 0) {
			d1 = -(h22 * g1 - h12 * g2) / det;
			d2 = -(h11 * g2 - h12 * g1) / det;
		} else {
			double gn = hypot(g1, g2);
			d1 = trust * g1 / gn;
			d2 = trust * g2 / gn;
		}
		len = hypot(d1, d2);
		if (len > trust)
			d1 *= trust / len, d2 *= trust / len, len = trust;
		for (;;) {
			double Ft = chart_value(w, s, y, e1, e2, d1, d2, ytry);
			if (Ft >= F0) {
				memcpy(y, ytry, sizeof ytry);
				F0 = Ft;
				break;
			}
			d1 *= 0.25, d2 *= 0.25, len *= 0.25;
			if (len < 1e-13)
				break;
		}
		if (len < 1e-10)
			break;
		trust = fmin(fmax(trust, 2 * len), 0.5);
	}
	return F0;
}

/* Local extremum of s g on the grid, with neighbours across the poles. */
static int grid_extremum(const shcap_moments_workspace *w, double s, int j, int k)
{
	int nlat = w->nlat, nlon = w->nlon;
	double v = s * w->g[(size_t)j * nlon + k];

	for (int dj = -1; dj <= 1; dj++)
		for (int dk = -1; dk <= 1; dk++) {
			int jj = j + dj, kk = k + dk;
			if (!dj && !dk)
				continue;
			if (jj < 0 || jj >= nlat) /* over the pole: same row, opposite meridian */
				jj = jj < 0 ? 0 : nlat - 1, kk += nlon / 2;
			kk = ((kk % nlon) + nlon) % nlon;
			if (s * w->g[(size_t)jj * nlon + kk] > v)
				return 0;
		}
	return 1;
}

#define NCAND 4 /* grid extrema refined: the best few, in case a lower one rises higher */

/* The largest s g over the spectral surface. */
static double surface_extremum(shcap_moments_workspace *w, double s)
{
	size_t cand[NCAND];
	int nc = 0, j, k, c;
	double best = -INFINITY;
	const double *ct = shcap_sht_cos_theta(w->sht), *st = shcap_sht_sin_theta(w->sht);

	for (j = 0; j < w->nlat; j++)
		for (k = 0; k < w->nlon; k++) {
			size_t i = (size_t)j * w->nlon + k;
			double v = s * w->g[i];
			if (!grid_extremum(w, s, j, k))
				continue;
			/* keep the NCAND best, in descending order of s g */
			if (nc < NCAND)
				c = nc++;
			else if (v > s * w->g[cand[NCAND - 1]])
				c = NCAND - 1;
			else
				continue;
			for (; c > 0 && s * w->g[cand[c - 1]] < v; c--)
				cand[c] = cand[c - 1];
			cand[c] = i;
		}
	for (c = 0; c < nc; c++) {
		int jj = (int)(cand[c] / w->nlon), kk = (int)(cand[c] % w->nlon);
		double phi = shcap_sht_phi(w->sht, kk);
		double y[3] = { st[jj] * cos(phi), st[jj] * sin(phi), ct[jj] };
		double v = refine_extremum(w, s, y);
		best = fmax(best, fmax(v, s * w->g[cand[c]]));
	}
	return s * best;
}

/* The double-layer part of the particle stresslet (moments.h), for a viscosity ratio
 * lambda != 1. Batchelor (1970) and Kim & Karrila (1991, §2.3) define the stresslet of a
 * particle bounded by S in a fluid of viscosity μ as
 *     S_ij = ∫ ½[(σ⁺·n)_i x_j + (σ⁺·n)_j x_i] dS − μ ∫ (u_i n_j + u_j n_i) dS,
 * σ⁺ the outer fluid's stress on S, n the outward normal, u the surface velocity. shcap's
 * load is f = −(σ⁺ − σ⁻)·n (green.h), so σ⁺·n = σ⁻·n − f, and the inner fluid, viscosity
 * λμ and divergence-free stress, gives by the divergence theorem
 *     ∫ (σ⁻·n)_i x_j dS = ∫_V σ⁻_ij dV = −(∫_V p⁻ dV) δ_ij + λμ ∫ (u_i n_j + u_j n_i) dS.
 * Hence, up to an isotropic part,
 *     S_ij = −½ ∫ (f_i x_j + f_j x_i) dS − (1 − λ) μ ∫ (u_i n_j + u_j n_i) dS,
 * the dipole of the load and the double layer: the viscous stress the particle's
 * interior lacks (λ < 1) or adds (λ > 1) compared with the outer fluid. In shcap's units
 * (f in Gs/a, u in a γ̇max, lengths in a) the second term is μ γ̇max a³ = Ca Gs a² times
 * the dimensionless integral, so S = sym(M) − Ca (1 − λ) W, W_ij = ∫ (u_i n_j + u_j n_i) dS;
 * without flow u is in Gs/μ and Ca is 1, the same formula. W vanishes for a rigid motion
 * (∫ n dS = 0, ∫ x n dS = V I), so it does not depend on the origin, and its trace,
 * 2 ∫ u·n dS, is zero for an incompressible interior. Taylor's (1932) drop in pure strain
 * E checks the signs: S = (4π/3) μ a³ (2 + 5λ)/(1 + λ) E, of which the double layer is
 * −(8π/5) μ a³ (1 − λ)/(1 + λ) E (tests/unit/t-stresslet.c). Uses w->U and w->nS of the
 * state; adds the term to the stresslet and to dN of out. */
static void add_double_layer(const shcap_moments_workspace *w, double ca, double lambda,
                             struct shcap_moments *out)
{
	const size_t np = w->np;
	double W[3][3] = { { 0 } }, c = ca * (1 - lambda), tr;
	int a, b;

	for (int j = 0; j < w->nlat; j++) {
		double wj = shcap_sht_area_weight(w->sht, j);
		for (int k = 0; k < w->nlon; k++) {
			size_t i = (size_t)j * w->nlon + k;
			for (a = 0; a < 3; a++)
				for (b = a; b < 3; b++)
					W[a][b] += wj * (w->U[a * np + i] * w->nS[b * np + i] +
					                 w->U[b * np + i] * w->nS[a * np + i]);
		}
	}
	for (a = 0; a < 3; a++)
		for (b = 0; b < a; b++)
			W[a][b] = W[b][a];
	tr = (W[0][0] + W[1][1] + W[2][2]) / 3;
	for (a = 0; a < 3; a++)
		for (b = 0; b < 3; b++)
			out->stresslet[a][b] -= c * (W[a][b] - (a == b ? tr : 0));
	out->dN -= c * (W[0][0] - 2 * W[1][1] + W[2][2]) / (ca * out->volume);
}

int shcap_moments_set_reference(shcap_moments_workspace *w, const double *ref_coef)
{
	const size_t np = w->np;
	const double *sn = shcap_sht_sin_theta(w->sht);
	double G[9] = { 0 }, det;

	w->have_ref = 0;
	if (!ref_coef)
		return 0;
	/* the derivatives in the state's scratch: an evaluation synthesises its own */
	synth3(w, ref_coef, w->R, w->Xt, w->Xp);
	w->A0 = 0;
	memset(w->Xm, 0, sizeof w->Xm);
	for (size_t i = 0; i < np; i++) {
		const double *xt = w->Xt, *xp = w->Xp;
		double n0 = xt[np + i] * xp[2 * np + i] - xt[2 * np + i] * xp[np + i];
		double n1 = xt[2 * np + i] * xp[i] - xt[i] * xp[2 * np + i];
		double n2 = xt[i] * xp[np + i] - xt[np + i] * xp[i];
		int j = (int)(i / w->nlon);
		w->wA0[i] = shcap_sht_area_weight(w->sht, j) * sqrt(n0 * n0 + n1 * n1 + n2 * n2) / sn[j];
		w->A0 += w->wA0[i];
		for (int a = 0; a < 3; a++)
			w->Xm[a] += w->wA0[i] * w->R[a * np + i];
	}
	for (int a = 0; a < 3; a++)
		w->Xm[a] /= w->A0;
	for (size_t i = 0; i < np; i++)
		for (int a = 0; a < 3; a++)
			for (int b = 0; b < 3; b++)
				G[3 * a + b] += w->wA0[i] * (w->R[a * np + i] - w->Xm[a]) *
				                (w->R[b * np + i] - w->Xm[b]);
	det = G[0] * (G[4] * G[8] - G[5] * G[7]) - G[1] * (G[3] * G[8] - G[5] * G[6]) +
	      G[2] * (G[3] * G[7] - G[4] * G[6]);
	/* G is positive definite unless the rest surface lies in a plane */
	if (!(w->A0 > 0) || !(det > 1e-12 * pow(G[0] + G[4] + G[8], 3)) || !isfinite(det))
		return shcap_error(SHCAP_ENUMERIC, "moments: the rest shape is degenerate (area %g)",
		                   w->A0);
	for (int i = 0; i < 3; i++) /* inverse by cofactors (G symmetric) */
		for (int j = 0; j < 3; j++) {
			int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
			w->Ginv[3 * i + j] = (G[3 * i1 + j1] * G[3 * i2 + j2] -
			                      G[3 * i1 + j2] * G[3 * i2 + j1]) / det;
		}
	w->have_ref = 1;
	return 0;
}

/* d_rest and the stretches of the state on the grid (w->X) against the rest shape. */
static int rest_deformation(const shcap_moments_workspace *w, struct shcap_moments *out)
{
	const size_t np = w->np;
	double xm[3] = { 0 }, C[9] = { 0 }, F[9], V[9], s[3], work[3];
	gsl_matrix_view Fm = gsl_matrix_view_array(F, 3, 3), Vm = gsl_matrix_view_array(V, 3, 3);
	gsl_vector_view sv = gsl_vector_view_array(s, 3), wv = gsl_vector_view_array(work, 3);

	out->d_rest = out->stretch_max = out->stretch_min = NAN;
	if (!w->have_ref)
		return 0;
	for (size_t i = 0; i < np; i++)
		for (int a = 0; a < 3; a++)
			xm[a] += w->wA0[i] * w->X[a * np + i];
	for (int a = 0; a < 3; a++)
		xm[a] /= w->A0;
	for (size_t i = 0; i < np; i++)
		for (int a = 0; a < 3; a++)
			for (int b = 0; b < 3; b++)
				C[3 * a + b] += w->wA0[i] * (w->X[a * np + i] - xm[a]) *
				                (w->R[b * np + i] - w->Xm[b]);
	for (int a = 0; a < 3; a++) /* F = C G⁻¹ */
		for (int b = 0; b < 3; b++)
			F[3 * a + b] = C[3 * a] * w->Ginv[b] + C[3 * a + 1] * w->Ginv[3 + b] +
			               C[3 * a + 2] * w->Ginv[6 + b];
	/* singular values, descending (Golub-Reinsch) */
	if (gsl_linalg_SV_decomp(&Fm.matrix, &Vm.matrix, &sv.vector, &wv.vector) ||
	    !isfinite(s[0]) || !(s[2] >= 0))
		return shcap_error(SHCAP_ENUMERIC, "moments: no stretches of the deformation");
	out->stretch_max = s[0];
	out->stretch_min = s[2];
	out->d_rest = (s[0] - s[2]) / (s[0] + s[2]);
	return 0;
}

int shcap_moments_eval(shcap_moments_workspace *w, double t, double gamma, double ca,
                       const double *x_coef, const double *u_coef, const double *f,
                       struct shcap_moments *out)
{
	return shcap_moments_eval_lambda(w, t, gamma, ca, 1.0, x_coef, u_coef, f, out);
}

int shcap_moments_eval_lambda(shcap_moments_workspace *w, double t, double gamma, double ca,
                              double lambda, const double *x_coef, const double *u_coef,
                              const double *f, struct shcap_moments *out)
{
	const size_t np = w->np;
	const double *sn = shcap_sht_sin_theta(w->sht);
	double V = 0, A = 0, xs[3] = { 0 }, xc[3] = { 0 }, I[3] = { 0 };
	size_t i;
	int j, k, a, b;

	if (f && !(ca > 0 && isfinite(ca)))
		return shcap_error(SHCAP_EINVAL, "moments: capillary number %g, need > 0", ca);
	if (!(lambda >= 0 && isfinite(lambda)))
		return shcap_error(SHCAP_EINVAL, "moments: viscosity ratio %g, need >= 0", lambda);
	memset(out, 0, sizeof *out);
	out->t = t;
	out->gamma = gamma;
	synth3(w, x_coef, w->X, w->Xt, w->Xp);
	for (i = 0; i < np; i++) {
		const double *xt = w->Xt, *xp = w->Xp;
		double is = 1.0 / sn[i / w->nlon], n0, n1, n2;
		n0 = (xt[np + i] * xp[2 * np + i] - xt[2 * np + i] * xp[np + i]) * is;
		n1 = (xt[2 * np + i] * xp[i] - xt[i] * xp[2 * np + i]) * is;
		n2 = (xt[i] * xp[np + i] - xt[np + i] * xp[i]) * is;
		w->nS[i] = n0, w->nS[np + i] = n1, w->nS[2 * np + i] = n2;
		w->dS[i] = sqrt(n0 * n0 + n1 * n1 + n2 * n2);
	}

	/* Area and surface centroid first: the centroid is the origin of the other moments,
	 * which keeps a capsule far from the coordinate origin free of cancellation. */
	for (j = 0; j < w->nlat; j++) {
		double wj = shcap_sht_area_weight(w->sht, j);
		for (k = 0; k < w->nlon; k++) {
			i = (size_t)j * w->nlon + k;
			A += wj * w->dS[i];
			for (a = 0; a < 3; a++)
				xs[a] += wj * w->dS[i] * w->X[a * np + i];
		}
	}
	for (a = 0; a < 3; a++)
		xs[a] /= A;
	/* V = (1/3) ∫ r·n dS and ∫ |r|² n dS = 2 V (x_c − x_s), r = x − x_s */
	for (j = 0; j < w->nlat; j++) {
		double wj = shcap_sht_area_weight(w->sht, j);
		for (k = 0; k < w->nlon; k++) {
			double r[3], rn = 0, rr = 0;
			i = (size_t)j * w->nlon + k;
			for (a = 0; a < 3; a++) {
				r[a] = w->X[a * np + i] - xs[a];
				rn += r[a] * w->nS[a * np + i];
				rr += r[a] * r[a];
			}
			V += wj * rn;
			for (a = 0; a < 3; a++)
				xc[a] += wj * rr * w->nS[a * np + i];
		}
	}
	V /= 3;
	if (!(V > 0) || !isfinite(V) || !isfinite(A))
		return shcap_error(SHCAP_ENUMERIC,
		                   "moments: volume %g: surface inverted, degenerate or not finite", V);
	for (a = 0; a < 3; a++)
		xc[a] = xs[a] + xc[a] / (2 * V);
	out->volume = V;
	out->area = A;
	memcpy(out->centroid, xc, sizeof xc);
	memcpy(out->surface_centroid, xs, sizeof xs);
	memcpy(w->xc, xc, sizeof xc);

	/* about x_c: g = |r|² for D̂, the shear-plane second moment, velocity, dipole */
	{
		double Us[3] = { 0 }, M[3][3] = { { 0 } };
		if (u_coef)
			synth3(w, u_coef, w->U, NULL, NULL);
		for (j = 0; j < w->nlat; j++) {
			double wj = shcap_sht_area_weight(w->sht, j);
			for (k = 0; k < w->nlon; k++) {
				double r[3], rn = 0, un = 0;
				i = (size_t)j * w->nlon + k;
				for (a = 0; a < 3; a++) {
					r[a] = w->X[a * np + i] - xc[a];
					rn += r[a] * w->nS[a * np + i];
				}
				w->g[i] = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
				I[0] += wj * r[0] * r[0] * rn;
				I[1] += wj * r[0] * r[1] * rn;
				I[2] += wj * r[1] * r[1] * rn;
				if (u_coef) {
					for (a = 0; a < 3; a++)
						un += w->U[a * np + i] * w->nS[a * np + i];
					for (a = 0; a < 3; a++)
						Us[a] += wj * r[a] * un;
				}
				if (f)
					for (a = 0; a < 3; a++)
						for (b = 0; b < 3; b++)
							M[a][b] -= wj * f[a * np + i] * r[b] * w->dS[i];
			}
		}
		for (a = 0; a < 3; a++)
			out->velocity[a] = u_coef ? Us[a] / V : NAN;
		out->u_lat = out->velocity[1];
		out->u_slip = gamma * xc[1] - out->velocity[0];
		if (f) {
			double tr = (M[0][0] + M[1][1] + M[2][2]) / 3;
			for (a = 0; a < 3; a++)
				for (b = 0; b < 3; b++) {
					out->dipole[a][b] = M[a][b];
					out->stresslet[a][b] = 0.5 * (M[a][b] + M[b][a]) - (a == b ? tr : 0);
				}
			out->dN = (M[0][0] - 2 * M[1][1] + M[2][2]) / (ca * V);
		} else {
			for (a = 0; a < 3; a++)
				for (b = 0; b < 3; b++)
					out->dipole[a][b] = out->stresslet[a][b] = NAN;
			out->dN = NAN;
		}
		/* λ = 1 evaluates nothing more: the load's stresslet alone, bit for bit */
		if (f && lambda != 1 && u_coef)
			add_double_layer(w, ca, lambda, out);
		else if (f && lambda != 1) { /* the double layer needs u: the dipole alone stays */
			for (a = 0; a < 3; a++)
				for (b = 0; b < 3; b++)
					out->stresslet[a][b] = NAN;
			out->dN = NAN;
		}
	}

	/* Taylor parameter from the x–y block [I0 I1; I1 I2] / 5 of the second moment */
	{
		double ixx = I[0] / 5, ixy = I[1] / 5, iyy = I[2] / 5;
		double m = 0.5 * (ixx + iyy), d = hypot(0.5 * (ixx - iyy), ixy);
		out->taylor_l = sqrt(5 * (m + d) / V);
		out->taylor_b = sqrt(5 * fmax(m - d, 0) / V);
		out->d_taylor = (out->taylor_l - out->taylor_b) / (out->taylor_l + out->taylor_b);
		out->inclination = 0.5 * atan2(2 * ixy, ixx - iyy);
	}

	w->coef = x_coef;
	out->l_max = sqrt(surface_extremum(w, 1.0));
	out->l_min = sqrt(surface_extremum(w, -1.0));
	w->coef = NULL;
	out->d_hat = (out->l_max - out->l_min) / (out->l_max + out->l_min);
	if (!isfinite(out->d_hat) || !isfinite(out->d_taylor) || !isfinite(xc[0] + xc[1] + xc[2]))
		return shcap_error(SHCAP_ENUMERIC, "moments: non-finite shape measures");
	return rest_deformation(w, out);
}

/* ---- a whole file ---- */

const struct shcap_moments_quantity shcap_moments_quantities[] = {
#define Q(field, units, ncomp, needs, def) \
	{ #field, units, def, offsetof(struct shcap_moments, field), ncomp, SHCAP_MOMENTS_NEEDS_##needs }
	Q(t, "1/gamma_max", 1, X, "output time"),
	Q(gamma, "1", 1, X, "shear rate gamma(t)/gamma_max = cos(Omega t), 1 in steady shear"),
	Q(volume, "a^3", 1, X, "V = (1/3) int x.n dS"),
	Q(area, "a^2", 1, X, "A = int dS"),
	Q(centroid, "a", 3, X, "centre of mass x_c = (1/2V) int |x|^2 n dS"),
	Q(surface_centroid, "a", 3, X, "int x dS / int dS"),
	Q(velocity, "a*gamma_max", 3, U, "U = dx_c/dt = (1/V) int (x - x_c)(u.n) dS"),
	Q(u_lat, "a*gamma_max", 1, U, "lateral (wall-normal) velocity U_y"),
	Q(u_slip, "a*gamma_max", 1, U, "slip velocity gamma(t) x_c,y - U_x"),
	Q(stresslet, "Gs*a^2", 9, F,
	  "S = sym(M) - tr(M)/3 I, M_ij = -int f_i (x_j - x_c,j) dS, f the membrane load"),
	Q(dN, "1", 1, F,
	  "(N1 - N2)/(mu phi gamma_max) = (M_xx - 2 M_yy + M_zz)/(Ca V)"),
	Q(d_hat, "1", 1, X,
	  "deformation index (L'max - L'min)/(L'max + L'min), L' = |x - x_c| on the surface"),
	Q(l_max, "a", 1, X, "L'max, largest distance from x_c to the surface"),
	Q(l_min, "a", 1, X, "L'min, smallest distance from x_c to the surface"),
	Q(d_taylor, "1", 1, X,
	  "Taylor parameter (L - B)/(L + B) of the equivalent ellipse of the volume's second "
	  "moment in the shear plane x-y"),
	Q(inclination, "rad", 1, X,
	  "angle of the L axis of the equivalent ellipse to x, towards +y"),
	Q(d_rest, "1", 1, X,
	  "deformation from the rest shape X (the mesh's reference): (s1 - s3)/(s1 + s3), s the "
	  "principal stretches of F, the homogeneous deformation x - xm = F (X - Xm) closest to "
	  "the surface's (least squares over the rest surface); 0 at rest for any reference"),
	Q(stretch_max, "1", 1, X, "s1, the largest principal stretch of F (d_rest)"),
	Q(stretch_min, "1", 1, X, "s3, the smallest principal stretch of F (d_rest)"),
#undef Q
};
const size_t shcap_moments_nquantities =
	sizeof shcap_moments_quantities / sizeof shcap_moments_quantities[0];

/* The load needs the law of /scene; with a viscosity contrast the double layer needs u. */
static int load_available(const struct shcap_moments_source *src)
{
	return src->has_scene && (src->par.scene.lambda == 1 || src->has_u);
}

int shcap_moments_available(const struct shcap_moments_source *src,
                            const struct shcap_moments_quantity *q)
{
	return q->needs == SHCAP_MOMENTS_NEEDS_X ||
	       (q->needs == SHCAP_MOMENTS_NEEDS_U && src->has_u && !src->borrowed_u) ||
	       (q->needs == SHCAP_MOMENTS_NEEDS_F && load_available(src));
}

/* The first n rows of the numeric dataset path [>= n][2] into v (2 n): integers (as
 * shcap(5) has them) or doubles (as lib/state streams them); lib/h5io reads
 * floating-point data only. */
static int read_pairs(shcap_h5 *f, const char *path, size_t n, double *v)
{
	hid_t ds = H5Dopen2(shcap_h5_id(f), path, H5P_DEFAULT), sp = -1, mem = -1, ty = -1;
	hsize_t hd[2], start[2] = { 0, 0 }, count[2] = { n, 2 };
	int st = 0;

	if (ds < 0 || (sp = H5Dget_space(ds)) < 0 || (ty = H5Dget_type(ds)) < 0 ||
	    H5Sget_simple_extent_ndims(sp) != 2 || H5Sget_simple_extent_dims(sp, hd, NULL) < 0 ||
	    (H5Tget_class(ty) != H5T_INTEGER && H5Tget_class(ty) != H5T_FLOAT) || hd[0] < n ||
	    hd[1] != 2)
		st = shcap_error(SHCAP_EFORMAT, "%s: need numbers [%zu][2]", path, n);
	else if (H5Sselect_hyperslab(sp, H5S_SELECT_SET, start, NULL, count, NULL) < 0 ||
	         (mem = H5Screate_simple(2, count, NULL)) < 0 ||
	         H5Dread(ds, H5T_NATIVE_DOUBLE, mem, sp, H5P_DEFAULT, v) < 0)
		st = shcap_error(SHCAP_EFORMAT, "cannot read %s", path);
	if (mem >= 0)
		H5Sclose(mem);
	if (ty >= 0)
		H5Tclose(ty);
	if (sp >= 0)
		H5Sclose(sp);
	if (ds >= 0)
		H5Dclose(ds);
	return st;
}

/* /state/gap [nt] and /state/gap_pair [nt][2] of a run of several bodies, when there. */
static int gap_scan(shcap_h5 *f, struct shcap_moments_source *src)
{
	int st = 0;

	if (src->nbody < 2 || !shcap_h5_has(f, "/state/gap"))
		return 0;
	if (!(src->gap = malloc(3 * src->nt * sizeof *src->gap)))
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu gaps", src->nt);
	src->gap_pair = src->gap + src->nt;
	/* row by row: a series a run streams, /state/t (which counts the states) last */
	for (size_t i = 0; i < src->nt && !st; i++)
		st = shcap_h5_series_read_row(f, "/state/gap", i, &src->gap[i], 1);
	if (st || (st = read_pairs(f, "/state/gap_pair", src->nt, src->gap_pair)))
		return st;
	for (size_t i = 0; i < 2 * src->nt; i++)
		if (!(src->gap_pair[i] >= 1 && src->gap_pair[i] <= src->nbody))
			return shcap_error(SHCAP_EFORMAT, "/state/gap_pair: body %g of state %zu is "
			                   "not one of 1 to %d", src->gap_pair[i], i / 2, src->nbody);
	return 0;
}

/* ---- several bodies: the suspension's totals ---- */

const struct shcap_moments_quantity shcap_moments_total_quantities[] = {
#define Q(name, field, units, ncomp, needs, def) \
	{ name, units, def, offsetof(struct shcap_moments_total, field), ncomp, \
	  SHCAP_MOMENTS_NEEDS_##needs }
	Q("stresslet_total", stresslet, "Gs*a^2", 9, F,
	  "the suspension's stresslet, the sum of its bodies' stresslets"),
	Q("volume_total", volume, "a^3", 1, X, "the bodies' volume, the sum of their V"),
	Q("dN_total", dN, "1", 1, F,
	  "the suspension's normal stress difference sum(V dN)/sum(V) = (S_xx - 2 S_yy + "
	  "S_zz)/(Ca sum(V)) of stresslet_total"),
	Q("relative", relative, "a", 3, X,
	  "a pair's relative position, the centre of mass of body 2 minus body 1's"),
	Q("gap", gap, "a", 1, X,
	  "the smallest surface-to-surface distance over all pairs, /state/gap of the run"),
	Q("gap_pair", gap_pair, "1", 2, X,
	  "the pair of bodies (numbered from 1) of gap, /state/gap_pair of the run"),
#undef Q
};
const size_t shcap_moments_total_nquantities =
	sizeof shcap_moments_total_quantities / sizeof shcap_moments_total_quantities[0];

int shcap_moments_total_available(const struct shcap_moments_source *src,
                                  const struct shcap_moments_quantity *q)
{
	if (src->nbody < 2)
		return 0;
	if (!strcmp(q->name, "relative"))
		return src->nbody == 2;
	if (!strcmp(q->name, "gap") || !strcmp(q->name, "gap_pair"))
		return src->gap != NULL;
	return shcap_moments_available(src, q);
}

int shcap_moments_total_has_error(const struct shcap_moments_quantity *q)
{
	return strcmp(q->name, "gap") && strcmp(q->name, "gap_pair");
}

void shcap_moments_total(const struct shcap_moments_source *src,
                         const struct shcap_moments *res, size_t i,
                         struct shcap_moments_total *out)
{
	const size_t nb = (size_t)src->nbody;
	const struct shcap_moments *r = res + i * nb;
	double vdN = 0;

	memset(out, 0, sizeof *out);
	out->t = r[0].t;
	for (size_t b = 0; b < nb; b++) {
		for (int a = 0; a < 3; a++)
			for (int c = 0; c < 3; c++)
				out->stresslet[a][c] += r[b].stresslet[a][c];
		out->volume += r[b].volume;
		vdN += r[b].volume * r[b].dN;
	}
	out->dN = vdN / out->volume;
	for (int a = 0; a < 3; a++)
		out->relative[a] = nb == 2 ? r[1].centroid[a] - r[0].centroid[a] : NAN;
	out->gap = src->gap ? src->gap[i] : NAN;
	out->gap_pair[0] = src->gap ? src->gap_pair[2 * i] : NAN;
	out->gap_pair[1] = src->gap ? src->gap_pair[2 * i + 1] : NAN;
}

/* The states of src->group (their number and shape) and the velocities of src->u_path. */
static int states_scan(shcap_h5 *f, struct shcap_moments_source *src)
{
	char x[SHCAP_STATE_PATHMAX];
	int st;

	src->nbody = src->mesh->nbody; /* >= 1 for every mesh read */
	src->has_state = shcap_h5_has(f, src->group);
	src->nt = 1;
	if (!src->has_state)
		return 0;
	if ((st = shcap_state_count_in(f, src->group, &src->nt)))
		return st;
	if (src->nt == 0)
		return shcap_error(SHCAP_EFORMAT, "%s holds no states", src->group);
	snprintf(x, sizeof x, "%s/x", src->group);
	if ((st = shcap_state_check_bodies(f, x, src->nt, src->nbody, src->mesh->ncoef)))
		return st;
	src->has_u = shcap_h5_has(f, src->u_path);
	if (src->has_u &&
	    (st = shcap_state_check_bodies(f, src->u_path, src->nt, src->nbody,
	                                   src->mesh->ncoef)))
		return st;
	return 0;
}

/* The scene gives the membrane law (for the load) and Ca, Omega; a bare mesh has none. */
static int source_scan(shcap_h5 *f, struct shcap_moments_source *src)
{
	int st;

	src->has_scene = shcap_h5_has(f, "/scene");
	if (src->has_scene && (st = shcap_params_read(f, &src->par)))
		return st;
	if ((st = states_scan(f, src)))
		return st;
	return src->has_state ? gap_scan(f, src) : 0;
}

int shcap_moments_source_read(shcap_h5 *f, struct shcap_moments_source *src)
{
	int st;

	memset(src, 0, sizeof *src);
	src->group = "/state";
	src->u_path = "/state/u";
	if ((st = shcap_mesh_read(f, &src->mesh)))
		return st;
	if ((st = source_scan(f, src)))
		shcap_moments_source_free(src);
	return st;
}

void shcap_moments_source_free(struct shcap_moments_source *src)
{
	if (!src)
		return;
	shcap_mesh_free(src->mesh);
	free(src->gap);
	src->mesh = NULL;
	src->gap = src->gap_pair = NULL;
}

/* Per-thread handles; the load needs the membrane law, hence /scene. The reference of
 * the membrane and of d_rest is one body's: body, set by worker_body(). */
struct worker {
	shcap_membrane *membrane;
	shcap_bending *bend;      /* the scene's Helfrich load, NULL without bending */
	shcap_moments_workspace *moments;
	double *f;
	int body;
};

static void workers_free(struct worker *w, int nw)
{
	for (int i = 0; w && i < nw; i++) {
		shcap_moments_free(w[i].moments);
		shcap_membrane_free(w[i].membrane);
		shcap_bending_free(w[i].bend);
		free(w[i].f);
	}
	free(w);
}

/* Worker w measures body b from now on: the membrane and d_rest of b's reference
 * (body after body in the mesh's ref). Nothing to do when it measures b already. */
static int worker_body(struct worker *w, const struct shcap_moments_source *src, int b)
{
	const shcap_mesh *m = src->mesh;
	const struct shcap_scene *sc = &src->par.scene;
	const double *ref = m->ref + (size_t)b * 3 * m->ncoef;
	int st;

	if (w->body == b)
		return 0;
	w->body = -1;
	if ((st = shcap_moments_set_reference(w->moments, ref)))
		return st;
	if (src->has_scene) {
		shcap_membrane_free(w->membrane);
		/* NULL for a law the membrane refuses (a Skalak C <= -1/2 read from /scene) */
		if (!(w->membrane = shcap_membrane_alloc(m->p, m->q, ref, sc->law, sc->skalak_c))) {
			char why[256]; /* shcap_error() overwrites shcap_errmsg() */
			snprintf(why, sizeof why, "%s", shcap_errmsg());
			return shcap_error(SHCAP_EINVAL, "/scene: cannot set up the membrane law: %s",
			                   why);
		}
	}
	w->body = b;
	return 0;
}

static int workers_alloc(const struct shcap_moments_source *src, int nw, struct worker **out)
{
	const shcap_mesh *m = src->mesh;
	const struct shcap_scene *sc = &src->par.scene;
	struct worker *w = calloc(nw, sizeof *w);
	int st = 0;

	if (!w)
		return shcap_error(SHCAP_ENOMEM, "no memory for %d threads", nw);
	for (int i = 0; i < nw && !st; i++) {
		w[i].body = -1;
		if (!(w[i].moments = shcap_moments_alloc(m->p, m->q))) {
			st = SHCAP_ENOMEM;
			break;
		}
		if ((st = worker_body(&w[i], src, 0)) || !src->has_scene)
			continue;
		if (!(w[i].f = malloc(3 * shcap_membrane_npoints(w[i].membrane) * sizeof(double))))
			st = shcap_error(SHCAP_ENOMEM, "no memory for the membrane load");
		else if (sc->kb > 0 && !(w[i].bend = shcap_bending_alloc(m->p, m->q, sc->kb, sc->c0)))
			st = SHCAP_ENOMEM;
	}
	if (st)
		workers_free(w, nw);
	else
		*out = w;
	return st;
}

#define CHUNK 64 /* states read at a time, then measured in parallel */

/* States i0 .. i0+n-1 into t, x, u (u only with src->u_path); the mesh's initial state
 * for a bare mesh. */
static int read_chunk(shcap_h5 *f, const struct shcap_moments_source *src, size_t i0,
                      size_t n, double *t, double *x, double *u)
{
	/* a state of several bodies is read as one of nbody ncoef coefficients a row */
	const size_t ncoef = src->nbody * src->mesh->ncoef, nc = 3 * ncoef;
	int st;

	if (!src->has_state) {
		t[0] = 0;
		memcpy(x, src->mesh->x0, nc * sizeof *x);
		return 0;
	}
	for (size_t k = 0; k < n; k++)
		if ((st = shcap_state_read_in(f, src->group, ncoef, i0 + k, t + k, x + k * nc,
		                              NULL, NULL)) ||
		    (src->has_u &&
		     (st = shcap_h5_series_read_row(f, src->u_path, i0 + k, u + k * nc, nc))))
			return st;
	return 0;
}

/* The quantities src cannot give NaN (a borrowed velocity's). */
static void blank_unavailable(const struct shcap_moments_source *src,
                              struct shcap_moments *res)
{
	for (size_t j = 0; j < shcap_moments_nquantities; j++) {
		const struct shcap_moments_quantity *q = &shcap_moments_quantities[j];
		double *v = (double *)((char *)res + q->offset);
		for (int c = 0; c < q->ncomp && !shcap_moments_available(src, q); c++)
			v[c] = NAN;
	}
}

/* Body b of one state with the thread's handles; x and u that body's coefficients. */
static int measure_one(struct worker *me, const struct shcap_moments_source *src, int b,
                       double t, const double *x, const double *u, struct shcap_moments *res)
{
	const struct shcap_scene *sc = &src->par.scene;
	double gamma = src->has_scene ? shcap_scene_shear(sc, t) : 1.0;
	int st = worker_body(me, src, b);

	if (!st && src->has_scene)
		st = shcap_membrane_load(me->membrane, x, me->f, NULL);
	/* the load's dipole is the whole load's: the bending load too */
	if (!st && me->bend)
		st = shcap_bending_add_load(me->bend, x, me->f);
	if (!st)
		st = shcap_moments_eval_lambda(me->moments, t, gamma, src->has_scene ? sc->ca : 0,
		                               src->has_scene ? sc->lambda : 1, x,
		                               src->has_u ? u : NULL, src->has_scene ? me->f : NULL,
		                               res);
	if (!st)
		blank_unavailable(src, res);
	return st;
}

/* Measure the n states of a chunk in parallel, body after body (so that a thread
 * changes its body's reference seldom); the first failure (its message copied from the
 * failing thread, shcap_errmsg() being per thread) stops the others. */
static int measure_chunk(struct worker *w, const struct shcap_moments_source *src,
                         size_t i0, size_t n, const double *t, const double *x,
                         const double *u, struct shcap_moments *res)
{
	const size_t nb = (size_t)src->nbody, nc = 3 * src->mesh->ncoef;
	char msg[512] = "";
	int failed = 0;

#pragma omp parallel for schedule(dynamic)
	for (size_t kb = 0; kb < n * nb; kb++) {
		size_t k = kb % n, b = kb / n;
		int tid = 0, st, stop;
#ifdef _OPENMP
		tid = omp_get_thread_num();
#endif
#pragma omp atomic read
		stop = failed;
		if (stop)
			continue;
		st = measure_one(&w[tid], src, (int)b, t[k], x + (k * nb + b) * nc,
		                 u + (k * nb + b) * nc, &res[(i0 + k) * nb + b]);
		if (st)
#pragma omp critical(shcap_moments_error)
			if (!failed) {
				char body[32] = "";
#pragma omp atomic write
				failed = st;
				if (nb > 1)
					snprintf(body, sizeof body, ", body %zu", b + 1);
				snprintf(msg, sizeof msg, "%s%sstate %zu (t = %g%s): %s",
				         strcmp(src->group, "/state") ? src->group : "",
				         strcmp(src->group, "/state") ? " " : "", i0 + k, t[k], body,
				         shcap_errmsg());
			}
	}
	return failed ? shcap_error(failed, "%s", msg) : 0;
}

int shcap_moments_measure(shcap_h5 *f, const struct shcap_moments_source *src,
                          struct shcap_moments *res)
{
	const size_t nc = 3 * src->nbody * src->mesh->ncoef;
	/* about CHUNK bodies' states at a time: fewer states of many bodies */
	const size_t chunk = src->nbody < CHUNK ? CHUNK / src->nbody : 1;
	int nw = 1, st;
	struct worker *w = NULL;
	double *t = malloc(chunk * sizeof *t), *x = malloc(2 * chunk * nc * sizeof *x);
	double *u = x ? x + chunk * nc : NULL;

#ifdef _OPENMP
	nw = omp_get_max_threads();  /* the team of the parallel loop below */
#endif
	if (!t || !x)
		st = shcap_error(SHCAP_ENOMEM, "no memory for %zu states", chunk);
	else
		st = workers_alloc(src, nw, &w);
	for (size_t i0 = 0; i0 < src->nt && !st; i0 += chunk) {
		size_t n = src->nt - i0 < chunk ? src->nt - i0 : chunk;
		if (!(st = read_chunk(f, src, i0, n, t, x, u)))
			st = measure_chunk(w, src, i0, n, t, x, u, res);
	}
	workers_free(w, nw);
	free(t), free(x);
	return st;
}

/* The units of a quantity in the source's scene: without flow, times and velocities
 * are in mu a/Gs and Gs/mu, and Delta N, not normalised by a shear rate, in Gs/a. */
static const char *units_of(const struct shcap_moments_source *src,
                            const struct shcap_moments_quantity *q)
{
	if (!src->has_scene)
		return q->units;
	if (src->par.scene.flow == SHCAP_FLOW_NONE && !strcmp(q->name, "dN"))
		return "Gs/a";
	return shcap_scene_units(&src->par.scene, q->units);
}

/* The definition of a quantity in the source's scene: with a viscosity contrast the
 * stresslet and dN carry the double layer. */
static const char *definition_of(const struct shcap_moments_source *src,
                                 const struct shcap_moments_quantity *q)
{
	if (!src->has_scene || src->par.scene.lambda == 1)
		return q->definition;
	if (!strcmp(q->name, "stresslet"))
		return "S = sym(M) - Ca (1 - lambda) W - tr/3 I, M_ij = -int f_i (x_j - x_c,j) dS, "
		       "f the membrane load, W_ij = int (u_i n_j + u_j n_i) dS";
	if (!strcmp(q->name, "dN"))
		return "(N1 - N2)/(mu phi gamma_max) = (S_xx - 2 S_yy + S_zz)/(Ca V), S the stresslet "
		       "with the double layer";
	return q->definition;
}

/* t and gamma are the state's, the same for all its bodies: [nt] however many. */
static int per_state(const struct shcap_moments_quantity *q)
{
	return !strcmp(q->name, "t") || !strcmp(q->name, "gamma");
}

/* Dataset G/NAME[SUFFIX] of quantity q from the values in buf, [nt][nb][ncomp] for nb
 * bodies (nb > 1) or [nt][ncomp], with its units in src's scene and the definition def. */
static int write_quantity(const struct shcap_moments_source *src,
                          const struct shcap_moments_quantity *q, size_t nb, const char *g,
                          const char *suffix, const double *buf, const char *def,
                          shcap_h5 *out)
{
	size_t dims[4], k = 0;
	char path[128];
	int st;

	dims[k++] = src->nt;
	if (nb > 1)
		dims[k++] = nb;
	if (q->ncomp == 2 || q->ncomp == 3)
		dims[k++] = (size_t)q->ncomp;
	else if (q->ncomp == 9)
		dims[k++] = 3, dims[k++] = 3;
	snprintf(path, sizeof path, "%s/%s%s", g, q->name, suffix);
	st = shcap_h5_write_doubles(out, path, (int)k, dims, buf, units_of(src, q));
	return st ? st : shcap_h5_set_string(out, path, "definition", def);
}

/* Quantity q of the n records of size bytes at base, every stride-th, into buf
 * ([n][ncomp]). */
static void gather(const struct shcap_moments_quantity *q, const void *base, size_t size,
                   size_t n, size_t stride, double *buf)
{
	for (size_t j = 0; j < n; j++)
		memcpy(buf + j * q->ncomp, (const char *)base + j * stride * size + q->offset,
		       q->ncomp * sizeof(double));
}

/* G/NAME for each quantity available in src, gathered from res (nt nbody) into buf
 * (9 nt nbody). */
static int write_quantities(const struct shcap_moments_source *src,
                            const struct shcap_moments *res, const char *g, double *buf,
                            shcap_h5 *out)
{
	const size_t nb = (size_t)src->nbody;
	int st = 0;

	for (size_t j = 0; j < shcap_moments_nquantities && !st; j++) {
		const struct shcap_moments_quantity *q = &shcap_moments_quantities[j];
		size_t qb = per_state(q) ? 1 : nb;
		if (!shcap_moments_available(src, q))
			continue;
		gather(q, res, sizeof *res, src->nt * qb, nb / qb, buf);
		st = write_quantity(src, q, qb, g, "", buf, definition_of(src, q), out);
	}
	return st;
}

/* G/NAME of the suspension's totals available in src (several bodies), buf 9 nt. */
static int write_totals(const struct shcap_moments_source *src,
                        const struct shcap_moments *res, const char *g, double *buf,
                        shcap_h5 *out)
{
	struct shcap_moments_total *tot = malloc(src->nt * sizeof *tot);
	int st = 0;

	if (!tot)
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu states", src->nt);
	for (size_t i = 0; i < src->nt; i++)
		shcap_moments_total(src, res, i, &tot[i]);
	for (size_t j = 0; j < shcap_moments_total_nquantities && !st; j++) {
		const struct shcap_moments_quantity *q = &shcap_moments_total_quantities[j];
		if (!shcap_moments_total_available(src, q))
			continue;
		gather(q, tot, sizeof *tot, src->nt, 1, buf);
		st = write_quantity(src, q, 1, g, "", buf, q->definition, out);
	}
	free(tot);
	return st;
}

int shcap_moments_write(shcap_h5 *f, const struct shcap_moments_source *src,
                        const struct shcap_moments *res, int keep_state, shcap_h5 *out)
{
	const char *M = "/moments";
	double *buf = malloc(9 * src->nt * src->nbody * sizeof *buf);
	int st = 0;

	if (!buf)
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu states", src->nt);
	st = shcap_h5_copy(f, "/mesh", out);
	if (!st && src->has_scene)
		st = shcap_h5_copy(f, "/scene", out);
	if (!st && shcap_h5_has(f, "/run"))
		st = shcap_h5_copy(f, "/run", out);
	if (!st && shcap_h5_has(f, "/estimate"))
		st = shcap_h5_copy(f, "/estimate", out);
	if (!st && keep_state && src->has_state)
		st = shcap_h5_copy(f, "/state", out);
	if (!st)
		st = shcap_h5_mkgroup(out, M);
	if (!st)
		st = write_quantities(src, res, M, buf, out);
	/* one body: the layout of every older file, no attribute more */
	if (!st && src->nbody > 1)
		st = write_totals(src, res, M, buf, out);
	if (!st && src->nbody > 1)
		st = shcap_h5_set_int(out, M, "bodies", src->nbody, NULL);
	if (!st)
		st = shcap_h5_set_int(out, M, "quadrature_degree", src->mesh->q, NULL);
	if (!st)
		st = shcap_h5_set_string(out, M, "source", src->has_state ? "state" : "mesh");
	if (!st && src->has_scene)
		st = shcap_h5_set_double(out, M, "ca", src->par.scene.ca, "1");
	if (!st && src->has_scene)
		st = shcap_h5_set_double(out, M, "omega", src->par.scene.omega, "1");
	if (!st && src->has_scene)
		st = shcap_h5_set_double(out, M, "lambda", src->par.scene.lambda, "1");
	if (!st && load_available(src))
		st = shcap_h5_set_string(out, M, "stresslet_terms", src->par.scene.lambda == 1
		                         ? "load-dipole" : "load-dipole double-layer");
	free(buf);
	return st;
}

/* ---- the error estimate ---- */

/* The companion's output times must be the run's: the errors are combined output by
 * output. Both come from the same output schedule, so they agree to round-off. */
static int same_times(shcap_h5 *f, const char *g, size_t nt)
{
	char path[SHCAP_STATE_PATHMAX];
	double *t = malloc(2 * nt * sizeof *t);
	int st;

	if (!t)
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu times", nt);
	snprintf(path, sizeof path, "%s/t", g);
	st = shcap_h5_read_doubles(f, "/state/t", 1, &nt, t);
	st = st ? st : shcap_h5_read_doubles(f, path, 1, &nt, t + nt);
	for (size_t i = 0; i < nt && !st; i++)
		if (!(fabs(t[nt + i] - t[i]) <= 1e-9 * fmax(1, fabs(t[i]))))
			st = shcap_error(SHCAP_EFORMAT, "%s: output %zu at t = %.17g, the run's at %.17g",
			                 path, i, t[nt + i], t[i]);
	free(t);
	return st;
}

/* Companion c of the run src: the states of group g on src's mesh at degree p, the
 * velocities of u_path (borrowed: not g's own). */
static int companion_read(shcap_h5 *f, const struct shcap_moments_source *src,
                          const char *g, int p, const char *u_path, int borrowed,
                          struct shcap_moments_source *c)
{
	int st;

	*c = *src;
	c->mesh = NULL;
	c->gap = c->gap_pair = NULL; /* the run's: a companion has no gaps of its own */
	c->group = g, c->u_path = u_path, c->borrowed_u = borrowed;
	if ((st = shcap_mesh_resize(src->mesh, p, &c->mesh)) || (st = states_scan(f, c)))
		return st;
	if (!c->has_state)
		return shcap_error(SHCAP_EFORMAT, "no group %s in a complete /estimate", g);
	if (c->nt != src->nt)
		return shcap_error(SHCAP_EFORMAT, "%s holds %zu states, /state %zu", g, c->nt,
		                   src->nt);
	return same_times(f, g, src->nt);
}

static int estimate_scan(shcap_h5 *f, const struct shcap_moments_source *src,
                         struct shcap_moments_estimate *est)
{
	const char *E = "/estimate";
	long complete = 0, pc = 0;
	int st;

	if (shcap_h5_has_attr(f, E, "status") &&
	    (st = shcap_h5_get_string(f, E, "status", &est->status)))
		return st;
	if ((st = shcap_h5_get_int(f, E, "complete", &complete)) || complete != 1)
		return st;
	if (!src->has_state)
		return shcap_error(SHCAP_EFORMAT, "/estimate of a file without /state");
	if ((st = shcap_h5_get_string(f, E, "method", &est->method)) ||
	    (st = shcap_h5_get_int(f, E, "space_degree", &pc)))
		return st;
	if (pc < 1 || pc >= src->mesh->p)
		return shcap_error(SHCAP_EFORMAT, "/estimate@space_degree %ld: need 1 to %d, below "
		                   "the run's degree", pc, src->mesh->p - 1);
	est->space_degree = (int)pc;
	if ((st = companion_read(f, src, "/estimate/space", est->space_degree,
	                         "/estimate/space/u", 0, &est->space)) ||
	    (st = companion_read(f, src, "/estimate/time", src->mesh->p, "/state/u", 1,
	                         &est->time)))
		return st;
	if (!(est->factor = malloc(src->nt * sizeof *est->factor)))
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu states", src->nt);
	if ((st = shcap_h5_read_doubles(f, "/estimate/space_factor", 1, &src->nt, est->factor)))
		return st;
	est->complete = 1;
	return 0;
}

int shcap_moments_estimate_read(shcap_h5 *f, const struct shcap_moments_source *src,
                                struct shcap_moments_estimate *est)
{
	int st;

	memset(est, 0, sizeof *est);
	if (!(est->present = shcap_h5_has(f, "/estimate")))
		return 0;
	if ((st = estimate_scan(f, src, est)))
		shcap_moments_estimate_free(est);
	return st;
}

void shcap_moments_estimate_free(struct shcap_moments_estimate *est)
{
	if (!est)
		return;
	shcap_moments_source_free(&est->space);
	shcap_moments_source_free(&est->time);
	free(est->status), free(est->method), free(est->factor);
	est->status = est->method = NULL;
	est->factor = NULL;
	est->complete = 0;
}

int shcap_moments_has_error(const struct shcap_moments_quantity *q)
{
	return strcmp(q->name, "t") && strcmp(q->name, "gamma");
}

/* The estimate of quantity q from three records of one type (a body's moments or the
 * suspension's totals), q->offset within them. */
static void error_in(const struct shcap_moments_quantity *q, double factor, const void *r,
                     const void *rs, const void *rt, double *err)
{
	for (int c = 0; c < q->ncomp; c++) {
		size_t at = q->offset + c * sizeof(double);
		double v = *(const double *)((const char *)r + at);
		double vs = *(const double *)((const char *)rs + at);
		double vt = *(const double *)((const char *)rt + at);
		err[c] = shcap_estimate_error(v, vs, vt, factor);
	}
}

void shcap_moments_error(const struct shcap_moments_quantity *q, double factor,
                         const struct shcap_moments *r, const struct shcap_moments *rs,
                         const struct shcap_moments *rt, double *err)
{
	error_in(q, factor, r, rs, rt, err);
}

void shcap_moments_total_error(const struct shcap_moments_quantity *q, double factor,
                               const struct shcap_moments_total *r,
                               const struct shcap_moments_total *rs,
                               const struct shcap_moments_total *rt, double *err)
{
	error_in(q, factor, r, rs, rt, err);
}

/* The definition of NAME_err. */
static void error_definition(const struct shcap_moments_quantity *q, char *def, size_t n)
{
	/* the time companion has no velocity of its own (shcap_moments_source) */
	snprintf(def, n, "estimated absolute error of %s: F |Q - Q_pc| + |Q(x+G) - Q|%s",
	         q->name, q->needs == SHCAP_MOMENTS_NEEDS_U ?
	         " (the time part 0: x+G has no velocity)" : "");
}

/* /moments/NAME_err of each quantity of /moments but t and gamma into out, buf
 * 9 nt nbody; for several bodies the totals' too. */
static int write_errors(const struct shcap_moments_source *src, const double *factor,
                        const struct shcap_moments *res, const struct shcap_moments *rs,
                        const struct shcap_moments *rt, double *buf, shcap_h5 *out)
{
	const size_t nb = (size_t)src->nbody;
	struct shcap_moments_total *tot = NULL;
	char def[160];
	int st = 0;

	for (size_t j = 0; j < shcap_moments_nquantities && !st; j++) {
		const struct shcap_moments_quantity *q = &shcap_moments_quantities[j];
		if (!shcap_moments_available(src, q) || !shcap_moments_has_error(q))
			continue;
		for (size_t i = 0; i < src->nt * nb; i++)
			shcap_moments_error(q, factor[i / nb], &res[i], &rs[i], &rt[i],
			                    buf + i * q->ncomp);
		error_definition(q, def, sizeof def);
		st = write_quantity(src, q, nb, "/moments", "_err", buf, def, out);
	}
	if (st || nb == 1)
		return st;
	if (!(tot = malloc(3 * src->nt * sizeof *tot)))
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu states", src->nt);
	for (size_t i = 0; i < src->nt; i++) {
		shcap_moments_total(src, res, i, &tot[3 * i]);
		shcap_moments_total(src, rs, i, &tot[3 * i + 1]);
		shcap_moments_total(src, rt, i, &tot[3 * i + 2]);
	}
	for (size_t j = 0; j < shcap_moments_total_nquantities && !st; j++) {
		const struct shcap_moments_quantity *q = &shcap_moments_total_quantities[j];
		if (!shcap_moments_total_available(src, q) || !shcap_moments_total_has_error(q))
			continue;
		for (size_t i = 0; i < src->nt; i++)
			shcap_moments_total_error(q, factor[i], &tot[3 * i], &tot[3 * i + 1],
			                          &tot[3 * i + 2], buf + i * q->ncomp);
		error_definition(q, def, sizeof def);
		st = write_quantity(src, q, 1, "/moments", "_err", buf, def, out);
	}
	free(tot);
	return st;
}

int shcap_moments_estimate_write(const struct shcap_moments_source *src,
                                 const struct shcap_moments_estimate *est,
                                 const struct shcap_moments *res,
                                 const struct shcap_moments *res_space,
                                 const struct shcap_moments *res_time, shcap_h5 *out)
{
	const char *E = "/moments/estimate";
	double *buf = malloc(9 * src->nt * src->nbody * sizeof *buf);
	int st;

	if (!buf)
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu states", src->nt);
	st = shcap_h5_mkgroup(out, E);
	st = st ? st : shcap_h5_set_int(out, E, "space_degree", est->space_degree, NULL);
	st = st ? st : shcap_h5_set_string(out, E, "method", est->method);
	st = st ? st : write_quantities(&est->space, res_space, "/moments/estimate/space", buf, out);
	st = st ? st : write_quantities(&est->time, res_time, "/moments/estimate/time", buf, out);
	st = st ? st : shcap_h5_write_doubles(out, "/moments/estimate/space_factor", 1, &src->nt,
	                                      est->factor, "1");
	st = st ? st : shcap_h5_set_string(out, "/moments/estimate/space_factor", "definition",
	                                   "the space factor F of the run's velocity spectrum, "
	                                   "/estimate/space_factor (shcap-step --estimate)");
	st = st ? st : write_errors(src, est->factor, res, res_space, res_time, buf, out);
	free(buf);
	return st;
}
