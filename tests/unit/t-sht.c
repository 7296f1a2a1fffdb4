/* Spherical-harmonic transforms: exactness of analysis/synthesis, derivatives against
 * the analytic derivative of Cartesian polynomials (band-limited fields whose every
 * derivative is known in closed form), and exact quadrature of harmonic products. */
#include <math.h>
#include <stdlib.h>

#include "sht.h"
#include "tap.h"

static double urand(void) { return 2.0 * rand() / RAND_MAX - 1.0; }

/* A random polynomial of total degree <= p in (X, Y, Z), as monomial coefficients. */
struct poly { int p; double *a; };

static double poly_eval(const struct poly *f, const double X[3], double grad[3])
{
	double v = 0, xp[3][64];
	int i, j, k, c = 0;

	for (i = 0; i < 3; i++) {
		xp[i][0] = 1;
		for (j = 1; j <= f->p; j++)
			xp[i][j] = xp[i][j - 1] * X[i];
	}
	grad[0] = grad[1] = grad[2] = 0;
	for (i = 0; i <= f->p; i++)
		for (j = 0; i + j <= f->p; j++)
			for (k = 0; i + j + k <= f->p; k++, c++) {
				double a = f->a[c];
				v += a * xp[0][i] * xp[1][j] * xp[2][k];
				if (i) grad[0] += a * i * xp[0][i - 1] * xp[1][j] * xp[2][k];
				if (j) grad[1] += a * j * xp[0][i] * xp[1][j - 1] * xp[2][k];
				if (k) grad[2] += a * k * xp[0][i] * xp[1][j] * xp[2][k - 1];
			}
	return v;
}

static double maxabs_diff(const double *a, const double *b, size_t n, double *scale)
{
	double d = 0, s = 0;
	for (size_t i = 0; i < n; i++) {
		d = fmax(d, fabs(a[i] - b[i]));
		s = fmax(s, fabs(b[i]));
	}
	if (scale)
		*scale = s;
	return d;
}

static void check_identity(int p)
{
	shcap_sht *sht = shcap_sht_alloc(p);
	size_t nc = shcap_sht_ncoef(p), np = shcap_sht_npoints(sht);
	double *c = malloc(nc * sizeof *c), *c2 = malloc(nc * sizeof *c), *g = malloc(np * sizeof *g);

	for (size_t i = 0; i < nc; i++)
		c[i] = urand();
	shcap_sht_synthesise(sht, c, g);
	shcap_sht_analyse(sht, g, c2);
	ok_abs(maxabs_diff(c2, c, nc, NULL), 0, 1e-13,
	       "p=%d: analysis(synthesis(c)) = c, unit-size random coefficients", p);
	free(c), free(c2), free(g);
	shcap_sht_free(sht);
}

static void check_derivatives(int p)
{
	shcap_sht *sht = shcap_sht_alloc(p);
	int nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht), j, k;
	size_t nc = shcap_sht_ncoef(p), np = shcap_sht_npoints(sht), nmono = 0;
	const double *ct = shcap_sht_cos_theta(sht), *st = shcap_sht_sin_theta(sht);
	double *g = malloc(5 * np * sizeof *g), *c = malloc(nc * sizeof *c);
	double *gt = g + np, *gp = gt + np, *want_t = gp + np, *want_p = want_t + np, s1, s2;
	double *f = malloc(3 * np * sizeof *f), *back = f + np, *want_f = back + np, s0;
	struct poly poly = { p, NULL };

	for (int i = 0; i <= p; i++)
		nmono += (size_t)(p - i + 1) * (p - i + 2) / 2;
	poly.a = malloc(nmono * sizeof *poly.a);
	for (size_t i = 0; i < nmono; i++)
		poly.a[i] = urand();
	for (j = 0; j < nlat; j++)
		for (k = 0; k < nlon; k++) {
			double ph = shcap_sht_phi(sht, k), cp = cos(ph), sp = sin(ph), gr[3];
			double X[3] = { st[j] * cp, st[j] * sp, ct[j] };
			size_t i = (size_t)j * nlon + k;
			want_f[i] = poly_eval(&poly, X, gr);
			want_t[i] = gr[0] * ct[j] * cp + gr[1] * ct[j] * sp - gr[2] * st[j];
			want_p[i] = -gr[0] * st[j] * sp + gr[1] * st[j] * cp;
		}
	shcap_sht_analyse(sht, want_f, c);
	shcap_sht_synthesise_grad(sht, c, back, gt, gp);
	double e0 = maxabs_diff(back, want_f, np, &s0);
	double e1 = maxabs_diff(gt, want_t, np, &s1);
	double e2 = maxabs_diff(gp, want_p, np, &s2);
	ok_abs(e0 / s0, 0, 1e-13, "p=%d: a degree-p polynomial is reproduced exactly", p);
	ok_abs(e1 / s1, 0, 1e-12, "p=%d: d/dtheta matches the analytic derivative (relative)", p);
	ok_abs(e2 / s2, 0, 1e-12, "p=%d: d/dphi matches the analytic derivative (relative)", p);
	/* d/dphi in coefficient space agrees with the grid derivative */
	double *dc = malloc(nc * sizeof *dc);
	shcap_sht_dphi(p, c, dc);
	shcap_sht_synthesise(sht, dc, g);
	ok_abs(maxabs_diff(g, gp, np, NULL) / s2, 0, 1e-12,
	       "p=%d: coefficient d/dphi equals grid d/dphi", p);
	/* off-grid evaluation agrees with the synthesis at a node */
	j = nlat / 3, k = nlon / 5;
	ok_abs(shcap_sht_eval(p, c, acos(ct[j]), shcap_sht_phi(sht, k)), back[j * nlon + k],
	       1e-12 * s0, "p=%d: point evaluation equals synthesis at a node", p);
	free(dc), free(poly.a), free(g), free(c), free(f);
	shcap_sht_free(sht);
}

/* sum_w Y_a Y_b = delta_ab for random pairs: Gauss x trapezoid quadrature is exact for
 * products of two degree-p harmonics. */
static void check_orthonormality(int p)
{
	shcap_sht *sht = shcap_sht_alloc(p);
	size_t nc = shcap_sht_ncoef(p), np = shcap_sht_npoints(sht);
	int nlon = shcap_sht_nlon(sht), t;
	double *c = calloc(nc, sizeof *c), *ya = malloc(2 * np * sizeof *ya), *yb = ya + np;
	double worst = 0;

	for (t = 0; t < 200; t++) {
		size_t a = rand() % nc, b = (t % 4 == 0) ? a : rand() % nc;
		double sum = 0;
		c[a] = 1, shcap_sht_synthesise(sht, c, ya), c[a] = 0;
		c[b] = 1, shcap_sht_synthesise(sht, c, yb), c[b] = 0;
		for (size_t i = 0; i < np; i++)
			sum += shcap_sht_area_weight(sht, (int)(i / nlon)) * ya[i] * yb[i];
		worst = fmax(worst, fabs(sum - (a == b)));
	}
	ok_abs(worst, 0, 1e-13, "p=%d: quadrature of Y_a Y_b gives delta_ab (200 pairs)", p);
	free(c), free(ya);
	shcap_sht_free(sht);
}

int main(void)
{
	int p;

	srand(12345);
	for (p = 4; p <= 32; p += (p < 8 ? 1 : 4))
		check_identity(p);
	for (p = 2; p <= 24; p += 5)
		check_derivatives(p);
	check_orthonormality(6);
	check_orthonormality(17);
	ok(shcap_sht_alloc(0) == NULL, "degree 0 is refused");
	shcap_sht_free(NULL);
	ok(1, "shcap_sht_free(NULL) is safe");
	/* resize nests: degree-8 coefficients truncated to 4 are the first 25 */
	double in[81], out[81];
	for (int i = 0; i < 81; i++)
		in[i] = i;
	shcap_sht_resize(8, in, 4, out);
	ok(out[24] == 24, "resize 8 -> 4 keeps the first (4+1)^2 coefficients");
	shcap_sht_resize(4, in, 8, out);
	ok(out[24] == 24 && out[25] == 0 && out[80] == 0, "resize 4 -> 8 zero-pads");
	return done_testing();
}
