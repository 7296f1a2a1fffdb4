/* The linearised operator about a reference shape that is not a sphere (a red cell, a
 * spheroid), for the implicit steps: no rotational symmetry makes it block-diagonal, so
 * it is measured as a dense matrix in coefficient space, one column per coefficient
 * (N = 3 (p+1)² right-hand-side evaluations at start-up, by forward differences about
 * the reference, the columns shared among OpenMP threads), and brought once to real
 * Schur form L = Z T Zᵀ (GSL, Francis QR):
 * Z orthogonal, T quasi-upper-triangular with 1x1 and 2x2 diagonal blocks. Each solve
 * of (I − h L) y = b is then Zᵀ, a back substitution through I − h T and Z: O(N²) for
 * any h, stable (Z is orthogonal; an eigenvector basis of the non-normal L need not be).
 * Interface: denseop-internal.h (used by sphereop.c). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>

#include "denseop-internal.h"
#include "sht.h"
#include "status.h"
#include "threads-internal.h"

struct shcap_denseop {
	size_t n;
	double *L, *Z, *T;  /* n x n row-major */
	double *w, *y;      /* n scratch */
	double max_rate;
	long evals;
	int threads;        /* of the measurement */
};

void shcap_denseop_free(shcap_denseop *d)
{
	if (!d)
		return;
	free(d->L);
	free(d);
}

/* The capsule of one thread: as the scene (its wall already removed by the caller),
 * the integral equation solved close to round-off (its floor is about 2e-13 of the
 * right-hand side: the columns are differences of velocities) and the single layer on
 * the top quadrature degree (the rung rule depends on the direction of a perturbation,
 * as it is scale-free, and a linear operator must not: measured on a p = 6 red cell, L d
 * off by 2 % otherwise). */
static shcap_capsule *column_capsule(int p, int q, const double *ref,
                                     const struct shcap_scene *scene)
{
	shcap_capsule *cap = shcap_capsule_alloc(p, q, ref, scene);

	if (cap && (shcap_capsule_set_solve_tol(cap, 1e-11) || shcap_capsule_set_quad_tol(cap, 0))) {
		shcap_capsule_free(cap);
		return NULL;
	}
	return cap;
}

/* The columns of one thread's share, j = (v(ref + eps e_j) − v(ref))/eps, v the elastic
 * motion, on its own capsule; the integral equation of each column starts from the
 * reference's solution (shcap_capsule_hold_start), so that a column does not depend on
 * which columns the thread computed before it: the same L for any thread count. The
 * first failure (lowest column) is kept in *fail_j, *fail_st and msg. */
static void measure_share(shcap_denseop *d, int p, int q, const double *ref,
                          const struct shcap_scene *scene, size_t *fail_j, int *fail_st,
                          char msg[512])
{
	const size_t n = d->n;
	shcap_capsule *cap = column_capsule(p, q, ref, scene);
	double *x = malloc(3 * n * sizeof *x), *v0 = x ? x + n : NULL, *v = x ? v0 + n : NULL;
	int st = cap && x ? 0 : SHCAP_ENOMEM;
	size_t j_st = n; /* n: the set-up or the reference */

	if (!st) {
		memcpy(x, ref, n * sizeof *x);
		st = shcap_capsule_elastic_motion(cap, x, v0);
		shcap_capsule_hold_start(cap, 1);
		/* lambda != 1: each column's equation differs from the reference's by O(eps),
		 * so its dense operator, factorised once, solves it in one correction of the
		 * held first guess to O(eps^2): one application of the double layer a column
		 * (GMRES took 6.7 without the preconditioner, p = 12 red cell, lambda 5, and
		 * 2 with it: the one iteration and its residual) */
		if (!st)
			st = shcap_capsule_precondition(cap, 1);
#pragma omp atomic
		d->evals++;
	}
#pragma omp for schedule(dynamic, 1)
	for (size_t j = 0; j < n; j++) {
		/* a step of 1e-7 of the shape's size: the truncation error of the difference
		 * (eps times the curvature of the response) and its rounding (1e-16/eps) meet
		 * there */
		const double eps = 1e-7;
		if (st)
			continue;
		x[j] = ref[j] + eps;
		st = shcap_capsule_elastic_motion(cap, x, v);
		x[j] = ref[j];
		j_st = j;
#pragma omp atomic
		d->evals++;
		for (size_t i = 0; i < n && !st; i++)
			d->L[i * n + j] = (v[i] - v0[i]) / eps;
	}
	if (st)
#pragma omp critical(shcap_denseop_error)
		if (!*fail_st || j_st < *fail_j) {
			*fail_st = st, *fail_j = j_st;
			snprintf(msg, 512, "%s", cap && x ? shcap_errmsg() :
			         "no memory for the reference operator");
		}
	shcap_capsule_free(cap);
	free(x);
}

/* L on the threads of OpenMP, each with its capsule (one column an evaluation with no
 * barrier inside: under load, a team of threads inside every evaluation spends more in
 * its barriers than it gains, measured 3x the CPU time on two cores), plus one
 * evaluation of the reference per thread. */
static int measure(shcap_denseop *d, int p, int q, const double *ref,
                   const struct shcap_scene *scene)
{
	size_t fail_j = 0;
	int fail_st = 0, nthr = shcap_threads_team(SHCAP_THREADS_MAX);
	char msg[512] = "";

	if ((size_t)nthr > d->n)
		nthr = (int)d->n;
#pragma omp parallel num_threads(nthr)
	measure_share(d, p, q, ref, scene, &fail_j, &fail_st, msg);
	d->threads = nthr;
	if (fail_st && fail_j == d->n)
		return shcap_error(fail_st, "the reference operator, at the reference: %s", msg);
	return fail_st ? shcap_error(fail_st, "the reference operator, column %zu: %s", fail_j,
	                             msg) : 0;
}

/* T and Z of the real Schur form of L, and the largest |eigenvalue|. */
static int schur(shcap_denseop *d)
{
	const size_t n = d->n;
	gsl_eigen_nonsymm_workspace *ws = gsl_eigen_nonsymm_alloc(n);
	gsl_vector_complex *ev = gsl_vector_complex_alloc(n);
	gsl_matrix_view T = gsl_matrix_view_array(d->T, n, n), Z = gsl_matrix_view_array(d->Z, n, n);
	int st = 0;

	if (!ws || !ev) {
		st = shcap_error(SHCAP_ENOMEM, "no memory for the Schur form (n = %zu)", n);
		goto done;
	}
	memcpy(d->T, d->L, n * n * sizeof *d->T);
	gsl_eigen_nonsymm_params(1, 0, ws); /* compute T; no balancing: Z stays orthogonal */
	if (gsl_eigen_nonsymm_Z(&T.matrix, ev, &Z.matrix, ws)) {
		st = shcap_error(SHCAP_ENUMERIC, "the Schur form of the reference operator did "
		                 "not converge");
		goto done;
	}
	for (size_t i = 0; i < n; i++)
		d->max_rate = fmax(d->max_rate, gsl_complex_abs(gsl_vector_complex_get(ev, i)));
done:
	gsl_vector_complex_free(ev);
	gsl_eigen_nonsymm_free(ws);
	return st;
}

/* An operator of size n with its storage: L, Z, T (n x n each) and two n-vectors in one
 * block. NULL with shcap_errmsg() when there is no memory. */
static shcap_denseop *denseop_new(size_t n)
{
	shcap_denseop *d = calloc(1, sizeof *d);

	if (!d || !(d->L = malloc((3 * n * n + 2 * n) * sizeof(double)))) {
		free(d);
		shcap_error(SHCAP_ENOMEM, "no memory for the reference operator (%zu x %zu)", n, n);
		return NULL;
	}
	d->n = n;
	d->Z = d->L + n * n, d->T = d->Z + n * n;
	d->w = d->T + n * n, d->y = d->w + n;
	return d;
}

shcap_denseop *shcap_denseop_alloc(int p, int q, const double *ref,
                                   const struct shcap_scene *scene)
{
	shcap_denseop *d = denseop_new(3 * shcap_sht_ncoef(p));

	if (!d)
		return NULL;
	if (measure(d, p, q, ref, scene) || schur(d)) {
		shcap_denseop_free(d);
		return NULL;
	}
	return d;
}

shcap_denseop *shcap_denseop_from(size_t n, const double *LZT, double scale, double max_rate,
                                  long evals)
{
	shcap_denseop *d = denseop_new(n);

	if (!d)
		return NULL;
	memcpy(d->L, LZT, 3 * n * n * sizeof *d->L);
	/* L = Z T Zᵀ at another Ca: L and T scale, Z stays (scale 1 leaves every bit) */
	for (size_t i = 0; scale != 1 && i < n * n; i++)
		d->L[i] *= scale, d->T[i] *= scale;
	d->max_rate = max_rate * fabs(scale);
	d->evals = evals;
	return d;
}

size_t shcap_denseop_size(const shcap_denseop *d) { return d->n; }
const double *shcap_denseop_data(const shcap_denseop *d) { return d->L; }

/* y <- (I − h T)^-1 w: back substitution over the 1x1 and 2x2 diagonal blocks. */
static void back_substitute(const shcap_denseop *d, double h, const double *w, double *y)
{
	const size_t n = d->n;
	const double *T = d->T;

	for (size_t k = n; k-- > 0;) {
		int pair = k > 0 && T[k * n + k - 1] != 0;
		size_t r0 = pair ? k - 1 : k;
		double b[2];
		for (size_t r = r0; r <= k; r++) {
			double s = w[r];
			for (size_t c = k + 1; c < n; c++)
				s += h * T[r * n + c] * y[c];
			b[r - r0] = s;
		}
		if (!pair) {
			y[k] = b[0] / (1 - h * T[k * n + k]);
			continue;
		}
		double a00 = 1 - h * T[r0 * n + r0], a01 = -h * T[r0 * n + k];
		double a10 = -h * T[k * n + r0], a11 = 1 - h * T[k * n + k];
		double det = a00 * a11 - a01 * a10;
		y[r0] = (a11 * b[0] - a01 * b[1]) / det;
		y[k] = (a00 * b[1] - a10 * b[0]) / det;
		k = r0; /* the loop's k-- moves past the pair */
	}
}

void shcap_denseop_solve(shcap_denseop *d, double h, double *vec)
{
	const size_t n = d->n;

	for (size_t i = 0; i < n; i++) { /* w = Zᵀ vec */
		double s = 0;
		for (size_t r = 0; r < n; r++)
			s += d->Z[r * n + i] * vec[r];
		d->w[i] = s;
	}
	back_substitute(d, h, d->w, d->y);
	for (size_t r = 0; r < n; r++) { /* vec = Z y */
		double s = 0;
		for (size_t i = 0; i < n; i++)
			s += d->Z[r * n + i] * d->y[i];
		vec[r] = s;
	}
}

void shcap_denseop_apply(const shcap_denseop *d, const double *in, double *out)
{
	const size_t n = d->n;

	for (size_t r = 0; r < n; r++) {
		double s = 0;
		for (size_t c = 0; c < n; c++)
			s += d->L[r * n + c] * in[c];
		out[r] = s;
	}
}

double shcap_denseop_max_rate(const shcap_denseop *d) { return d->max_rate; }
long shcap_denseop_evals(const shcap_denseop *d) { return d->evals; }
int shcap_denseop_threads(const shcap_denseop *d) { return d->threads; }
size_t shcap_denseop_bytes(const shcap_denseop *d)
{
	return (3 * d->n * d->n + 2 * d->n) * sizeof(double);
}
