/* Vector spherical harmonics of Cartesian vector fields on the parameter sphere: the
 * radial, poloidal and toroidal coefficients by quadrature on the grid of degree p + 1
 * (exact), and back, for operators that are block-diagonal per degree (sphereop.c).
 * Interface and conventions: vsh.h. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "sht.h"
#include "status.h"
#include "vsh.h"

struct shcap_vsh {
	int p;            /* Cartesian degree; VSH and grid degree p + 1 */
	shcap_sht *sht;   /* grid of degree p + 1 */
	double *rhat[3], *that[3], *phat[3]; /* unit vectors at the nodes */
	double *ct, *st;  /* per node: cos t, sin t */
	double *buf;      /* scratch: 8 grids and three coefficient sets of degree p + 1 */
};

static void frame(shcap_vsh *v)
{
	int nlat = shcap_sht_nlat(v->sht), nlon = shcap_sht_nlon(v->sht), j, k;
	const double *c = shcap_sht_cos_theta(v->sht), *s = shcap_sht_sin_theta(v->sht);

	for (j = 0; j < nlat; j++)
		for (k = 0; k < nlon; k++) {
			size_t i = (size_t)j * nlon + k;
			double f = shcap_sht_phi(v->sht, k), cf = cos(f), sf = sin(f);
			v->rhat[0][i] = s[j] * cf, v->rhat[1][i] = s[j] * sf, v->rhat[2][i] = c[j];
			v->that[0][i] = c[j] * cf, v->that[1][i] = c[j] * sf, v->that[2][i] = -s[j];
			v->phat[0][i] = -sf, v->phat[1][i] = cf, v->phat[2][i] = 0;
			v->ct[i] = c[j], v->st[i] = s[j];
		}
}

shcap_vsh *shcap_vsh_alloc(int p)
{
	shcap_vsh *v = calloc(1, sizeof *v);
	size_t np, i;

	if (!v) {
		shcap_error(SHCAP_ENOMEM, "no memory for vector harmonics");
		return NULL;
	}
	v->p = p;
	v->sht = shcap_sht_alloc(p + 1);
	if (!v->sht) {
		free(v);
		return NULL;
	}
	np = shcap_sht_npoints(v->sht);
	v->rhat[0] = malloc((11 * np + 8 * np + 3 * shcap_sht_ncoef(p + 1)) * sizeof(double));
	if (!v->rhat[0]) {
		shcap_vsh_free(v);
		shcap_error(SHCAP_ENOMEM, "no memory for vector harmonics");
		return NULL;
	}
	for (i = 0; i < 3; i++) {
		v->rhat[i] = v->rhat[0] + i * np;
		v->that[i] = v->rhat[0] + (3 + i) * np;
		v->phat[i] = v->rhat[0] + (6 + i) * np;
	}
	v->ct = v->rhat[0] + 9 * np;
	v->st = v->ct + np;
	v->buf = v->st + np;
	frame(v);
	return v;
}

void shcap_vsh_free(shcap_vsh *v)
{
	if (!v)
		return;
	shcap_sht_free(v->sht);
	free(v->rhat[0]);
	free(v);
}

int shcap_vsh_from_cartesian(shcap_vsh *v, const double *cart, double *a, double *b,
                             double *c)
{
	int P = v->p + 1, n, m;
	size_t np = shcap_sht_npoints(v->sht), nc = shcap_sht_ncoef(v->p), i;
	double *g[3] = { v->buf, v->buf + np, v->buf + 2 * np };
	double *vr = v->buf + 3 * np, *vt = vr + np, *vp = vt + np, *h = vp + np;
	double *coef = v->buf + 8 * np;

	for (int k = 0; k < 3; k++) {
		shcap_sht_resize(v->p, cart + k * nc, P, coef);
		shcap_sht_synthesise(v->sht, coef, g[k]);
	}
	for (i = 0; i < np; i++) {
		vr[i] = vt[i] = vp[i] = 0;
		for (int k = 0; k < 3; k++) {
			vr[i] += g[k][i] * v->rhat[k][i];
			vt[i] += g[k][i] * v->that[k][i];
			vp[i] += g[k][i] * v->phat[k][i];
		}
	}
	shcap_sht_analyse(v->sht, vr, a);
	for (i = 0; i < np; i++)
		h[i] = vp[i] / v->st[i];
	shcap_sht_analyse_grad_adjoint(v->sht, vt, h, b);
	for (i = 0; i < np; i++)
		h[i] = -vt[i] / v->st[i];
	shcap_sht_analyse_grad_adjoint(v->sht, vp, h, c);
	b[0] = c[0] = 0;
	for (n = 1; n <= P; n++)
		for (m = -n; m <= n; m++) {
			b[shcap_sht_index(n, m)] /= n * (n + 1.0);
			c[shcap_sht_index(n, m)] /= n * (n + 1.0);
		}
	return 0;
}

int shcap_vsh_to_cartesian(shcap_vsh *v, const double *a, const double *b,
                           const double *c, double *cart)
{
	int P = v->p + 1, J, m;
	size_t np = shcap_sht_npoints(v->sht), nc = shcap_sht_ncoef(v->p), i;
	size_t ncP = shcap_sht_ncoef(P);
	double *A = v->buf, *Bt = A + np, *Bp = Bt + np, *Ct = Bp + np, *Cp = Ct + np;
	double *g = Cp + np, *coef = v->buf + 8 * np;
	double *ab = coef + ncP, *bb = ab + ncP;

	memcpy(ab, a, ncP * sizeof *ab);
	memcpy(bb, b, ncP * sizeof *bb);
	for (J = (P - 1 > 1 ? P - 1 : 1); J <= P; J++)
		for (m = -J; m <= J; m++) {
			int idx = shcap_sht_index(J, m);
			double al = shcap_vsh_top_alpha(J, ab[idx], bb[idx]);
			ab[idx] = al * J, bb[idx] = al;
		}
	shcap_sht_synthesise(v->sht, ab, A);
	shcap_sht_synthesise_grad(v->sht, bb, NULL, Bt, Bp);
	shcap_sht_synthesise_grad(v->sht, c, NULL, Ct, Cp);
	for (int k = 0; k < 3; k++) {
		for (i = 0; i < np; i++) {
			double vt = Bt[i] - Cp[i] / v->st[i], vp = Bp[i] / v->st[i] + Ct[i];
			g[i] = A[i] * v->rhat[k][i] + vt * v->that[k][i] + vp * v->phat[k][i];
		}
		shcap_sht_analyse(v->sht, g, coef);
		shcap_sht_resize(P, coef, v->p, cart + k * nc);
	}
	return 0;
}
