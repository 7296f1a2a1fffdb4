/* The deflated second-kind equation of a viscosity contrast and its GMRES solve
 * (SUNDIALS SPGMR); the equation, the deflation and why: bie.h. The unknown lives in
 * coefficient space, 3 (p+1)² values, where the norm is the L² norm over the parameter
 * sphere; the operator goes to the grid for the double layer (stokes.c), the rigid
 * projection and the flux, and back by exact analysis. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_spgmr.h>

#include <gsl/gsl_linalg.h>

#include "bie.h"
#include "sht.h"
#include "status.h"

/* Krylov dimension and restarts: the deflated operator's eigenvalues lie within
 * |κ| of 1, so GMRES needs tens of iterations at most; 5 x 40 is a generous bound whose
 * excess means the equation is broken (a tangled surface), reported as such. */
enum { KRYLOV = 40, RESTARTS = 4 };

struct shcap_bie {
	int p;
	double kappa;
	size_t nc, np;        /* coefficients and nodes of one component */
	shcap_sht *sht;
	double *X, *nrm, *wgt; /* grid: position, unit normal (3 x np), area weights (np) */
	double *wcoef;        /* 3 x nc: coefficients of n/|S| */
	double *g, *dl, *c;   /* scratch: 3 x np, 3 x np, 3 x nc */
	double *v, *bv;       /* 3 x nc: the last solution of the deflated equation, its b */
	int have_v;
	int hold;             /* keep v, bv as they are (shcap_bie_hold_start) */
	int one_step;         /* solve by one preconditioned correction (shcap_bie_precondition) */
	/* shcap_bie_precondition: the dense deflated operator, LU-factorised, and scratch */
	double *M;
	gsl_matrix_view lu;
	gsl_permutation *perm;
	shcap_stokes *s;      /* during a solve */
	int status;           /* of the operator inside a solve */
	long solves, iters;
	int most;
	double bnorm;         /* the last solve's right-hand side, its norm */
	SUNContext ctx;
	N_Vector x, rhs;
	SUNLinearSolver ls;
};

void shcap_bie_free(shcap_bie *e)
{
	if (!e)
		return;
	if (e->ls)
		SUNLinSolFree(e->ls);
	if (e->x)
		N_VDestroy(e->x);
	if (e->rhs)
		N_VDestroy(e->rhs);
	if (e->ctx)
		SUNContext_Free(&e->ctx);
	shcap_sht_free(e->sht);
	free(e->X);
	free(e->M);
	gsl_permutation_free(e->perm);
	free(e);
}

static int atimes(void *data, N_Vector v, N_Vector z);

static int alloc_solver(shcap_bie *e)
{
	sunindextype n = (sunindextype)(3 * e->nc);

	if (SUNContext_Create(NULL, &e->ctx))
		return shcap_error(SHCAP_ENOMEM, "no memory for the SUNDIALS context");
	e->x = N_VNew_Serial(n, e->ctx);
	e->rhs = e->x ? N_VNew_Serial(n, e->ctx) : NULL;
	e->ls = e->rhs ? SUNLinSol_SPGMR(e->x, SUN_PREC_NONE, KRYLOV, e->ctx) : NULL;
	if (!e->ls || SUNLinSol_SPGMRSetMaxRestarts(e->ls, RESTARTS) ||
	    SUNLinSol_SPGMRSetGSType(e->ls, SUN_MODIFIED_GS) ||
	    SUNLinSolSetATimes(e->ls, e, atimes) || SUNLinSolInitialize(e->ls) ||
	    SUNLinSolSetup(e->ls, NULL))
		return shcap_error(SHCAP_ENOMEM, "no memory for GMRES (SUNDIALS SPGMR)");
	return 0;
}

shcap_bie *shcap_bie_alloc(int p, double lambda)
{
	shcap_bie *e;

	if (!(lambda > 0 && lambda != 1 && isfinite(lambda))) {
		shcap_error(SHCAP_EINVAL, "viscosity ratio %g: need 0 < lambda != 1", lambda);
		return NULL;
	}
	if (!(e = calloc(1, sizeof *e))) {
		shcap_error(SHCAP_ENOMEM, "no memory for the integral equation");
		return NULL;
	}
	e->p = p, e->kappa = (1 - lambda) / (1 + lambda);
	if (!(e->sht = shcap_sht_alloc(p))) {
		shcap_bie_free(e);
		return NULL;
	}
	e->nc = shcap_sht_ncoef(p), e->np = shcap_sht_npoints(e->sht);
	e->X = malloc((3 * e->np * 4 + e->np + 3 * e->nc * 4) * sizeof(double));
	if (!e->X) {
		shcap_bie_free(e);
		shcap_error(SHCAP_ENOMEM, "no memory for the integral equation");
		return NULL;
	}
	e->nrm = e->X + 3 * e->np;
	e->g = e->nrm + 3 * e->np;
	e->dl = e->g + 3 * e->np;
	e->wgt = e->dl + 3 * e->np;
	e->wcoef = e->wgt + e->np;
	e->c = e->wcoef + 3 * e->nc;
	e->v = e->c + 3 * e->nc;
	e->bv = e->v + 3 * e->nc;
	if (alloc_solver(e)) {
		shcap_bie_free(e);
		return NULL;
	}
	return e;
}

void shcap_bie_rigid_fit(size_t n, size_t ld, const double *X, const double *u,
                         const double *wgt, double V[3], double xc[3], double W[3])
{
	double A = 0, L[3] = { 0 }, J[9] = { 0 }, T[9], d;

	memset(V, 0, 3 * sizeof *V), memset(xc, 0, 3 * sizeof *xc);
	for (size_t i = 0; i < n; i++) {
		A += wgt[i];
		for (int a = 0; a < 3; a++)
			V[a] += wgt[i] * u[a * ld + i], xc[a] += wgt[i] * X[a * ld + i];
	}
	for (int a = 0; a < 3; a++)
		V[a] /= A, xc[a] /= A;
	for (size_t i = 0; i < n; i++) {
		double r[3], q[3], r2;
		for (int a = 0; a < 3; a++)
			r[a] = X[a * ld + i] - xc[a], q[a] = u[a * ld + i] - V[a];
		r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
		for (int a = 0; a < 3; a++) {
			int b = (a + 1) % 3, c = (a + 2) % 3;
			L[a] += wgt[i] * (r[b] * q[c] - r[c] * q[b]);
			for (int k = 0; k < 3; k++)
				J[3 * a + k] += wgt[i] * ((a == k) * r2 - r[a] * r[k]);
		}
	}
	/* W = J^-1 L by Cramer's rule: J = ∫ (|r|² I − r r) dS is positive definite for any
	 * surface that is not a line */
	d = J[0] * (J[4] * J[8] - J[5] * J[7]) - J[1] * (J[3] * J[8] - J[5] * J[6]) +
	    J[2] * (J[3] * J[7] - J[4] * J[6]);
	for (int col = 0; col < 3; col++) {
		memcpy(T, J, sizeof T);
		for (int a = 0; a < 3; a++)
			T[3 * a + col] = L[a];
		W[col] = (T[0] * (T[4] * T[8] - T[5] * T[7]) - T[1] * (T[3] * T[8] - T[5] * T[6]) +
		          T[2] * (T[3] * T[7] - T[4] * T[6])) / d;
	}
}

/* Grid geometry of the surface: positions, unit normals, area weights; w = n/|S|. */
static void geometry(shcap_bie *e, const double *x_coef)
{
	const size_t np = e->np, nc = e->nc;
	const int nlon = shcap_sht_nlon(e->sht);
	double *xt = e->g, *xp = e->dl, area = 0;

	for (int k = 0; k < 3; k++)
		shcap_sht_synthesise_grad(e->sht, x_coef + k * nc, e->X + k * np, xt + k * np,
		                          xp + k * np);
	for (size_t i = 0; i < np; i++) {
		int j = (int)(i / (size_t)nlon);
		double N[3], J;
		N[0] = xt[np + i] * xp[2 * np + i] - xt[2 * np + i] * xp[np + i];
		N[1] = xt[2 * np + i] * xp[i] - xt[i] * xp[2 * np + i];
		N[2] = xt[i] * xp[np + i] - xt[np + i] * xp[i];
		J = sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
		for (int a = 0; a < 3; a++)
			e->nrm[a * np + i] = N[a] / J;
		/* dS = |x_θ × x_φ| dθ dφ = (|x_θ × x_φ| / sin θ) dΩ */
		e->wgt[i] = shcap_sht_area_weight(e->sht, j) * J / shcap_sht_sin_theta(e->sht)[j];
		area += e->wgt[i];
	}
	for (int a = 0; a < 3; a++) {
		for (size_t i = 0; i < np; i++)
			e->g[a * np + i] = e->nrm[a * np + i] / area;
		shcap_sht_analyse(e->sht, e->g + a * np, e->wcoef + a * nc);
	}
}

/* ⟨n, v⟩ = ∫ n·v dS of the grid values v (3 x np). */
static double flux_of(const shcap_bie *e, const double *v)
{
	const size_t np = e->np;
	double flux = 0;

	for (size_t i = 0; i < np; i++)
		flux += e->wgt[i] * (e->nrm[i] * v[i] + e->nrm[np + i] * v[np + i] +
		                     e->nrm[2 * np + i] * v[2 * np + i]);
	return flux;
}

/* out (3 x nc) <- P v, the rigid motion closest to v (3 x nc); returns ⟨n, v⟩. */
static double project(shcap_bie *e, const double *v, double *out)
{
	const size_t np = e->np, nc = e->nc;
	double V[3], xc[3], W[3], flux;

	for (int k = 0; k < 3; k++)
		shcap_sht_synthesise(e->sht, v + k * nc, e->g + k * np);
	flux = flux_of(e, e->g);
	shcap_bie_rigid_fit(np, np, e->X, e->g, e->wgt, V, xc, W);
	for (size_t i = 0; i < np; i++) {
		double r[3] = { e->X[i] - xc[0], e->X[np + i] - xc[1], e->X[2 * np + i] - xc[2] };
		for (int a = 0; a < 3; a++)
			e->g[a * np + i] = V[a] + W[(a + 1) % 3] * r[(a + 2) % 3] -
			                   W[(a + 2) % 3] * r[(a + 1) % 3];
	}
	for (int k = 0; k < 3; k++)
		shcap_sht_analyse(e->sht, e->g + k * np, out + k * nc);
	return flux;
}

/* z = v − κ (A v + P v − w ⟨n, v⟩): the deflated operator. */
static int deflated(shcap_bie *e, const double *v, double *z)
{
	const size_t nc = e->nc, np = e->np;
	double flux;
	int st;

	if ((st = shcap_stokes_double_layer_apply(e->s, v, e->dl)))
		return st;
	for (int k = 0; k < 3; k++)
		shcap_sht_analyse(e->sht, e->dl + k * np, z + k * nc);
	flux = project(e, v, e->c);
	for (size_t i = 0; i < 3 * nc; i++)
		z[i] = v[i] - e->kappa * (z[i] + e->c[i] - e->wcoef[i] * flux);
	return 0;
}

/* The deflated operator for GMRES. */
static int atimes(void *data, N_Vector vv, N_Vector zz)
{
	shcap_bie *e = data;
	int st = deflated(e, N_VGetArrayPointer(vv), N_VGetArrayPointer(zz));

	if (st) {
		e->status = st;
		return -1; /* unrecoverable: SPGMR stops */
	}
	return 0;
}

/* z = M0⁻¹ r, M0 the dense deflated operator of shcap_bie_precondition. */
static int psolve(void *data, N_Vector rr, N_Vector zz, sunrealtype tol, int lr)
{
	shcap_bie *e = data;
	const size_t n = 3 * e->nc;
	gsl_vector_view r = gsl_vector_view_array(N_VGetArrayPointer(rr), n);
	gsl_vector_view z = gsl_vector_view_array(N_VGetArrayPointer(zz), n);

	(void)tol, (void)lr;
	return gsl_linalg_LU_solve(&e->lu.matrix, e->perm, &r.vector, &z.vector) ? -1 : 0;
}

int shcap_bie_precondition(shcap_bie *e, int one_step)
{
	const size_t n = 3 * e->nc;
	double *v, *z;
	int st = 0, sign;

	if (!e->have_v || !e->s)
		return shcap_error(SHCAP_EINVAL, "no surface to precondition at: solve first");
	if (e->M)
		return 0;
	e->one_step = one_step != 0;
	e->M = malloc((n * n + 2 * n) * sizeof *e->M);
	e->perm = gsl_permutation_alloc(n);
	if (!e->M || !e->perm)
		return shcap_error(SHCAP_ENOMEM, "no memory for the preconditioner (%zu x %zu)", n, n);
	v = e->M + n * n, z = v + n;
	memset(v, 0, n * sizeof *v);
	/* column k: the operator on the unit vector e_k (row-major M, hence the stride) */
	for (size_t k = 0; k < n && !st; k++) {
		v[k] = 1;
		st = deflated(e, v, z);
		v[k] = 0;
		for (size_t i = 0; i < n; i++)
			e->M[i * n + k] = z[i];
	}
	e->lu = gsl_matrix_view_array(e->M, n, n);
	if (!st && gsl_linalg_LU_decomp(&e->lu.matrix, e->perm, &sign))
		st = shcap_error(SHCAP_ENUMERIC, "the preconditioner's LU factorisation failed");
	if (!st && (SUNLinSol_SPGMRSetPrecType(e->ls, SUN_PREC_RIGHT) ||
	            SUNLinSolSetPreconditioner(e->ls, e, NULL, psolve) ||
	            SUNLinSolInitialize(e->ls) || SUNLinSolSetup(e->ls, NULL)))
		st = shcap_error(SHCAP_ENOMEM, "GMRES (SUNDIALS SPGMR): cannot set the preconditioner");
	if (st) {
		free(e->M), e->M = NULL;
		gsl_permutation_free(e->perm), e->perm = NULL;
		e->one_step = 0;
	}
	return st;
}

/* x <- x + M0⁻¹ (rhs − A x), the one step of shcap_bie_precondition's one_step: on a
 * surface ε from M0's, M0 − A is O(ε) and the residual of the first guess is O(ε), so
 * the step leaves an error of O(ε²) where GMRES would spend a second application of A
 * to find it. */
static int correct_once(shcap_bie *e, const double *rhs, double *x)
{
	const size_t n = 3 * e->nc;
	double *r = e->M + n * n, *z = r + n;
	int st;

	if ((st = deflated(e, x, r)))
		return st;
	for (size_t i = 0; i < n; i++)
		r[i] = rhs[i] - r[i];
	gsl_vector_view rv = gsl_vector_view_array(r, n), zv = gsl_vector_view_array(z, n);
	if (gsl_linalg_LU_solve(&e->lu.matrix, e->perm, &rv.vector, &zv.vector))
		return shcap_error(SHCAP_ENUMERIC, "the preconditioner's LU solve failed");
	for (size_t i = 0; i < n; i++)
		x[i] += z[i];
	return 0;
}

int shcap_bie_solve(shcap_bie *e, shcap_stokes *s, const double *x_coef, const double *ndS,
                    const double *b, double tol, double *u_coef)
{
	const size_t nc = e->nc, np = e->np;
	double *rhs = N_VGetArrayPointer(e->rhs), *x = N_VGetArrayPointer(e->x), bnorm = 0;
	double flux_b, flux_v, xnorm = 0, delta;
	int st, r, it;

	if ((st = shcap_stokes_double_layer_prepare(s, x_coef, ndS)))
		return st;
	geometry(e, x_coef);
	for (int k = 0; k < 3; k++)
		shcap_sht_analyse(e->sht, b + k * np, rhs + k * nc);
	for (size_t i = 0; i < 3 * nc; i++)
		bnorm += rhs[i] * rhs[i];
	e->bnorm = bnorm = sqrt(bnorm);
	if (!isfinite(bnorm))
		return shcap_error(SHCAP_ENUMERIC, "non-finite right-hand side of the integral "
		                   "equation");
	/* first guess: the last solution plus the change of the right-hand side, which
	 * the operator I − κ A_d (eigenvalues within |κ| of 1) passes on about as it is
	 * (measured: 3.3 iterations a solve instead of 4.2, paper scene, lambda 5); the
	 * right-hand side itself at the start */
	for (size_t i = 0; i < 3 * nc; i++)
		x[i] = e->have_v ? e->v[i] + (rhs[i] - e->bv[i]) : rhs[i];
	e->s = s, e->status = 0;
	/* floors: GMRES cannot reduce the residual below the rounding of A applied to its
	 * first guess, about 1e-13 of the guess, nor need it go below 1e-20 (no velocity of
	 * a scene is that small); they matter for a right-hand side that is round-off
	 * itself, as the sphere operator's tangential perturbations of a drop give */
	for (size_t i = 0; i < 3 * nc; i++)
		xnorm += x[i] * x[i];
	delta = fmax(fmax(tol * bnorm, 1e-12 * sqrt(xnorm)), 1e-20);
	if (e->one_step) {
		if ((st = correct_once(e, rhs, x)))
			return st;
		r = SUNLS_SUCCESS, it = 1;
	} else {
		r = SUNLinSolSolve(e->ls, NULL, e->x, e->rhs, delta);
		it = SUNLinSolNumIters(e->ls);
	}
	e->solves++, e->iters += it;
	if (it > e->most)
		e->most = it;
	if (e->status)
		return e->status;
	if (r != SUNLS_SUCCESS)
		return shcap_error(SHCAP_ENUMERIC, "the integral equation did not converge in %d "
		                   "GMRES iterations (residual %.3g of %.3g wanted)", it,
		                   SUNLinSolResNorm(e->ls), delta);
	if (!e->hold || !e->have_v) {
		memcpy(e->v, x, 3 * nc * sizeof *x);
		memcpy(e->bv, rhs, 3 * nc * sizeof *x);
		e->have_v = 1;
	}
	/* u = v − κ/(1+κ) P v, with the flux of b: GMRES leaves a flux of the order of its
	 * residual, which the volume would integrate (measured: a drift of 3e-6 per unit
	 * time at tol 1e-6 where lambda = 1 keeps 4e-10); the exact solution's flux is
	 * b's (⟨n, b⟩ = 0 up to the single layer's quadrature, as for lambda = 1) */
	flux_b = flux_of(e, b);
	flux_v = project(e, x, e->c);
	for (size_t i = 0; i < 3 * nc; i++)
		u_coef[i] = x[i] - e->kappa / (1 + e->kappa) * e->c[i] -
		            (flux_v - flux_b) * e->wcoef[i];
	return 0;
}

void shcap_bie_hold_start(shcap_bie *e, int on) { e->hold = on != 0; }
double shcap_bie_rhs_norm(const shcap_bie *e) { return e->bnorm; }

void shcap_bie_iterations(const shcap_bie *e, long *solves, long *total, int *largest)
{
	*solves = e->solves, *total = e->iters, *largest = e->most;
}
