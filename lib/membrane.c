/* Membrane load f = ∇s·τ in Cartesian form (DESIGN §4): the tension is formed node by node
 * on the fine grid of degree q, each of its six Cartesian components is analysed there and
 * differentiated spectrally, and f_k = a^α_j ∂_α τ_jk. Differentiating the Cartesian
 * components of τ (rather than its surface components) is what makes Christoffel symbols
 * unnecessary: the normal (curvature) part of the load comes from ∂_α P = −∂_α(n n). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "membrane.h"
#include "sht.h"
#include "status.h"

struct shcap_membrane {
	int p, q, law;
	double c;                 /* Skalak C */
	size_t ncp, ncq, np;      /* coefficients at p and q, nodes of the degree-q grid */
	shcap_sht *sht;           /* degree q */
	double *Ginv;             /* 3 x np: reference G^θθ, G^θφ, G^φφ */
	double *dA;               /* np: reference |A_θ × A_φ| */
	double *x, *xt, *xp;      /* 3 x np each: position and its θ, φ derivatives */
	double *n;                /* 3 x np: unit outward normal */
	double *tau;              /* 6 x np: xx, xy, xz, yy, yz, zz */
	double *up, *uq;          /* 3 x np each: contravariant tangents a^θ, a^φ */
	double *dt, *dp;          /* np each: derivatives of one tension component */
	double *coef;             /* ncq: one field's coefficients at degree q */
	double *block;            /* the one allocation behind every array above */
};

/* Component s of the symmetric tensor storage and its (j, k). */
static const int tj[6] = { 0, 0, 0, 1, 1, 2 }, tk[6] = { 0, 1, 2, 1, 2, 2 };

static inline void cross(const double a[3], const double b[3], double c[3])
{
	c[0] = a[1] * b[2] - a[2] * b[1];
	c[1] = a[2] * b[0] - a[0] * b[2];
	c[2] = a[0] * b[1] - a[1] * b[0];
}

static inline double dot(const double a[3], const double b[3])
{
	return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/* Upsample the three components of a degree-p shape to q and synthesise x, x_θ, x_φ. */
static void synthesise_shape(shcap_membrane *m, const double *coef_p)
{
	for (int c = 0; c < 3; c++) {
		shcap_sht_resize(m->p, coef_p + c * m->ncp, m->q, m->coef);
		shcap_sht_synthesise_grad(m->sht, m->coef, m->x + c * m->np, m->xt + c * m->np,
		                          m->xp + c * m->np);
	}
}

/* Reference metric inverse and area factor, once per handle. Fails on a degenerate or
 * inside-out reference. */
static int reference_metric(shcap_membrane *m, const double *ref_coef)
{
	size_t np = m->np, i;
	int nlat = shcap_sht_nlat(m->sht), nlon = shcap_sht_nlon(m->sht);
	const double *st = shcap_sht_sin_theta(m->sht);
	double vol = 0;

	synthesise_shape(m, ref_coef);
	for (int j = 0; j < nlat; j++)
		for (int k = 0; k < nlon; k++) {
			double At[3], Ap[3], N[3], X[3], Gtt, Gtp, Gpp, det;

			i = (size_t)j * nlon + k;
			for (int c = 0; c < 3; c++) {
				At[c] = m->xt[c * np + i];
				Ap[c] = m->xp[c * np + i];
				X[c] = m->x[c * np + i];
			}
			cross(At, Ap, N);
			Gtt = dot(At, At), Gtp = dot(At, Ap), Gpp = dot(Ap, Ap);
			/* |A_θ × A_φ|² = det G, computed from the cross product: no cancellation */
			det = dot(N, N);
			m->dA[i] = sqrt(det);
			if (!(m->dA[i] > 0) || !isfinite(det))
				return shcap_error(SHCAP_EINVAL,
				                   "degenerate reference surface at node (%d, %d)", j, k);
			m->Ginv[i] = Gpp / det;
			m->Ginv[np + i] = -Gtp / det;
			m->Ginv[2 * np + i] = Gtt / det;
			vol += shcap_sht_area_weight(m->sht, j) * dot(X, N) / st[j];
		}
	if (!(vol > 0))
		return shcap_error(SHCAP_EINVAL, "reference surface has volume %g: inside out or "
		                   "degenerate", vol / 3);
	return 0;
}

shcap_membrane *shcap_membrane_alloc(int p, int q, const double *ref_coef, int law,
                                     double skalak_c)
{
	shcap_membrane *m;
	size_t np;

	if (p < 1 || q < p || q > SHCAP_SHT_PMAX) {
		shcap_error(SHCAP_EINVAL, "membrane degrees p = %d, q = %d: need 1 <= p <= q <= %d",
		            p, q, SHCAP_SHT_PMAX);
		return NULL;
	}
	if (law != SHCAP_LAW_NEOHOOKEAN && law != SHCAP_LAW_SKALAK && law != SHCAP_LAW_TENSION) {
		shcap_error(SHCAP_EINVAL, "unknown membrane law %d", law);
		return NULL;
	}
	if (law == SHCAP_LAW_SKALAK && !(skalak_c > -0.5 && isfinite(skalak_c))) {
		shcap_error(SHCAP_EINVAL, "Skalak C = %g: need C > -1/2", skalak_c);
		return NULL;
	}
	if (!ref_coef) {
		shcap_error(SHCAP_EINVAL, "no reference shape");
		return NULL;
	}
	m = calloc(1, sizeof *m);
	if (!m) {
		shcap_error(SHCAP_ENOMEM, "no memory for membrane of degree %d", q);
		return NULL;
	}
	m->p = p, m->q = q, m->law = law;
	m->c = law == SHCAP_LAW_SKALAK ? skalak_c : 0;
	m->ncp = shcap_sht_ncoef(p);
	m->ncq = shcap_sht_ncoef(q);
	m->sht = shcap_sht_alloc(q);
	if (!m->sht) {
		free(m);
		return NULL;
	}
	m->np = np = shcap_sht_npoints(m->sht);
	m->block = calloc(30 * np + m->ncq, sizeof(double));
	if (!m->block) {
		shcap_membrane_free(m);
		shcap_error(SHCAP_ENOMEM, "no memory for membrane of degree %d", q);
		return NULL;
	}
	m->Ginv = m->block;
	m->dA = m->Ginv + 3 * np;
	m->x = m->dA + np;
	m->xt = m->x + 3 * np;
	m->xp = m->xt + 3 * np;
	m->n = m->xp + 3 * np;
	m->tau = m->n + 3 * np;
	m->up = m->tau + 6 * np;
	m->uq = m->up + 3 * np;
	m->dt = m->uq + 3 * np;
	m->dp = m->dt + np;
	m->coef = m->dp + np;
	if (reference_metric(m, ref_coef)) {
		shcap_membrane_free(m);
		return NULL;
	}
	return m;
}

void shcap_membrane_free(shcap_membrane *m)
{
	if (!m)
		return;
	shcap_sht_free(m->sht);
	free(m->block);
	free(m);
}

/* Kinematics and tension at node i; returns |a_θ × a_φ| (0 or non-finite: degenerate). */
static double node_tension(shcap_membrane *m, size_t i)
{
	const size_t np = m->np;
	double at[3], ap[3], c[3], n[3], B[3][3], BB[3][3], P[3][3], t[6];
	double Gtt = m->Ginv[i], Gtp = m->Ginv[np + i], Gpp = m->Ginv[2 * np + i];
	double len, J;

	for (int a = 0; a < 3; a++) {
		at[a] = m->xt[a * np + i];
		ap[a] = m->xp[a * np + i];
	}
	cross(at, ap, c);
	len = sqrt(dot(c, c));
	J = len / m->dA[i];
	for (int a = 0; a < 3; a++)
		n[a] = c[a] / len;
	/* B = G^αβ a_α ⊗ a_β, left Cauchy-Green tensor of the surface (tangential) */
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++) {
			B[a][b] = Gtt * at[a] * at[b] + Gtp * (at[a] * ap[b] + ap[a] * at[b]) +
			          Gpp * ap[a] * ap[b];
			P[a][b] = (a == b) - n[a] * n[b];
		}
	if (m->law == SHCAP_LAW_TENSION) {
		/* no elasticity: the isotropic tension of an interface, f = ∇s·P = −(∇s·n) n */
		for (int s = 0; s < 6; s++)
			t[s] = P[tj[s]][tk[s]];
	} else if (m->law == SHCAP_LAW_NEOHOOKEAN) {
		double iJ2 = 1 / (J * J);
		for (int s = 0; s < 6; s++)
			t[s] = (B[tj[s]][tk[s]] - iJ2 * P[tj[s]][tk[s]]) / J;
	} else {
		double cj = m->c * J * J * (J * J - 1);
		for (int a = 0; a < 3; a++)
			for (int b = 0; b < 3; b++)
				BB[a][b] = B[a][0] * B[0][b] + B[a][1] * B[1][b] + B[a][2] * B[2][b];
		for (int s = 0; s < 6; s++) {
			int a = tj[s], b = tk[s];
			t[s] = (BB[a][b] - B[a][b] + cj * P[a][b]) / J;
		}
	}
	for (int s = 0; s < 6; s++)
		m->tau[s * np + i] = t[s];
	/* contravariant tangents a^θ = a_φ × n / |c|, a^φ = n × a_θ / |c| (= g^αβ a_β) */
	{
		double u[3], v[3];
		cross(ap, n, u);
		cross(n, at, v);
		for (int a = 0; a < 3; a++) {
			m->n[a * np + i] = n[a];
			m->up[a * np + i] = u[a] / len;
			m->uq[a * np + i] = v[a] / len;
		}
	}
	return len;
}

int shcap_membrane_load(shcap_membrane *m, const double *x_coef, double *f, double *dS)
{
	const size_t np = m->np;
	const int nlon = shcap_sht_nlon(m->sht), nlat = shcap_sht_nlat(m->sht);
	const double *st = shcap_sht_sin_theta(m->sht);
	size_t bad = np;

	synthesise_shape(m, x_coef);
	for (int j = 0; j < nlat; j++)
		for (int k = 0; k < nlon; k++) {
			size_t i = (size_t)j * nlon + k;
			double len = node_tension(m, i);
			if (!(len > 0 && isfinite(len)) && bad == np)
				bad = i;
			if (dS)
				dS[i] = len / st[j];
		}
	if (bad < np)
		return shcap_error(SHCAP_ENUMERIC, "degenerate surface at node (%zu, %zu)",
		                   bad / nlon, bad % nlon);

	/* f_k = a^α_j ∂_α τ_jk; an off-diagonal component τ_jk = τ_kj feeds f_k and f_j */
	memset(f, 0, 3 * np * sizeof *f);
	for (int s = 0; s < 6; s++) {
		const int a = tj[s], b = tk[s];
		const double *ua = m->up + a * np, *va = m->uq + a * np;
		const double *ub = m->up + b * np, *vb = m->uq + b * np;
		double *fa = f + a * np, *fb = f + b * np;

		shcap_sht_analyse(m->sht, m->tau + s * np, m->coef);
		shcap_sht_synthesise_grad(m->sht, m->coef, NULL, m->dt, m->dp);
		for (size_t i = 0; i < np; i++)
			fb[i] += ua[i] * m->dt[i] + va[i] * m->dp[i];
		if (a != b)
			for (size_t i = 0; i < np; i++)
				fa[i] += ub[i] * m->dt[i] + vb[i] * m->dp[i];
	}
	for (size_t i = 0; i < 3 * np; i++)
		if (!isfinite(f[i]))
			return shcap_error(SHCAP_ENUMERIC, "non-finite membrane load at node "
			                   "(%zu, %zu)", (i % np) / nlon, (i % np) % nlon);
	return 0;
}

const double *shcap_membrane_position(const shcap_membrane *m) { return m->x; }
const double *shcap_membrane_normal(const shcap_membrane *m) { return m->n; }
const double *shcap_membrane_tension(const shcap_membrane *m) { return m->tau; }
int shcap_membrane_degree(const shcap_membrane *m) { return m->p; }
int shcap_membrane_fine_degree(const shcap_membrane *m) { return m->q; }
size_t shcap_membrane_npoints(const shcap_membrane *m) { return m->np; }
