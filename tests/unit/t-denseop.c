/* The dense linearised operator of a non-spherical reference (lib/denseop.c, through
 * sphereop.h): on a sphere it equals the block operator measured the symmetric way; on
 * a red cell it is the Jacobian of the solver (a random direction, central differences),
 * its solve inverts I - h L through the Schur form, its frame follows a rigid rotation
 * of the reference as R L R^T, and its measurement costs 3 (p+1)^2 + 1 evaluations. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "capsule.h"
#include "denseop-internal.h"
#include "membrane.h"
#include "mesh.h"
#include "sht.h"
#include "sphereop.h"
#include "status.h"
#include "tap.h"

static double urand(void) { return 2.0 * rand() / RAND_MAX - 1.0; }

static double maxabs(const double *a, size_t n)
{
	double m = 0;
	for (size_t i = 0; i < n; i++)
		m = fmax(m, fabs(a[i]));
	return m;
}

/* random smooth direction: degree-n coefficients ~ 1/n^2 */
static void direction(int p, double *d)
{
	size_t nc = shcap_sht_ncoef(p);
	for (int k = 0; k < 3; k++)
		for (int n = 0; n <= p; n++)
			for (int m = -n; m <= n; m++)
				d[k * nc + shcap_sht_index(n, m)] = urand() / (1.0 + n * n);
}

/* J(x0) d by a central difference of the elastic motion */
static void jacobian_fd(shcap_capsule *cap, const double *x0, const double *d, double *out,
                        size_t n)
{
	double *x = malloc(2 * n * sizeof *x), *u = x + n, eps = 1e-6;

	for (size_t i = 0; i < n; i++)
		x[i] = x0[i] + eps * d[i];
	shcap_capsule_elastic_motion(cap, x, out);
	for (size_t i = 0; i < n; i++)
		x[i] = x0[i] - eps * d[i];
	shcap_capsule_elastic_motion(cap, x, u);
	for (size_t i = 0; i < n; i++)
		out[i] = (out[i] - u[i]) / (2 * eps);
	free(x);
}

static double rel_diff(const double *a, const double *b, size_t n)
{
	double m = 0;
	for (size_t i = 0; i < n; i++)
		m = fmax(m, fabs(a[i] - b[i]));
	return m / maxabs(b, n);
}

/* 1. On the unit sphere: the dense operator (forced) against the block operator. */
static void sphere(void)
{
	const int p = 6, q = 12;
	struct shcap_mesh_spec spec;
	shcap_mesh *m = NULL;
	struct shcap_scene sc = { .ca = 0.1, .wall = 0, .law = SHCAP_LAW_NEOHOOKEAN, .lambda = 1 };
	shcap_mesh_spec_default(&spec);
	spec.p = p, spec.u = 2;
	if (!ok(shcap_mesh_build(&spec, &m) == 0, "unit sphere, p = 6: mesh"))
		return;
	size_t n = 3 * shcap_sht_ncoef(p);
	double *d = malloc(3 * n * sizeof *d), *a = d + n, *b = a + n;
	shcap_capsule *cap = shcap_capsule_alloc(p, q, m->ref, &sc);
	shcap_denseop *dense = cap ? shcap_denseop_alloc(p, q, m->ref, &sc) : NULL;
	shcap_sphereop *blk = shcap_sphereop_alloc(p, q, m->ref, &sc);

	if (ok(dense && blk, "dense and block operators measured")) {
		direction(p, d);
		shcap_denseop_apply(dense, d, a);
		shcap_sphereop_apply(blk, NULL, d, b);
		/* measured 2.4e-7: the forward difference of the dense columns (eps 1e-7) */
		ok_abs(rel_diff(a, b, n), 0, 1e-6, "dense L d equals the block operator's (rel)");
		ok_rel(shcap_denseop_max_rate(dense), shcap_sphereop_max_rate(blk), 1e-5,
		       "the same largest rate %.6g", shcap_sphereop_max_rate(blk));
		ok(shcap_denseop_evals(dense) == (long)n + shcap_denseop_threads(dense),
		   "%ld evaluations: 3 (p+1)^2 + 1 per thread (%d)", shcap_denseop_evals(dense),
		   shcap_denseop_threads(dense));
	}
	shcap_sphereop_free(blk);
	shcap_denseop_free(dense);
	shcap_capsule_free(cap);
	shcap_mesh_free(m);
	free(d);
}

/* 2. A red cell (Evans-Fung, stress-free as it is) with bending and lambda 5. */
static void red_cell(void)
{
	const int p = 6, q = 12;
	struct shcap_mesh_spec spec;
	shcap_mesh *m = NULL;
	struct shcap_scene sc = { .ca = 0.1, .wall = 0, .law = SHCAP_LAW_SKALAK, .skalak_c = 1,
	                          .lambda = 5, .kb = 0.01 };
	shcap_mesh_spec_default(&spec);
	spec.p = p, spec.u = 2;
	spec.shape = SHCAP_MESH_RBC;
	spec.reference = SHCAP_MESH_REF_INITIAL;
	if (!ok(shcap_mesh_build(&spec, &m) == 0, "red cell, p = 6: mesh"))
		return;
	size_t n = 3 * shcap_sht_ncoef(p), nc = n / 3;
	double *d = malloc(6 * n * sizeof *d), *fd = d + n, *lin = fd + n, *v = lin + n;
	double *xr = v + n, *y = xr + n, R[9], Rf[9];
	shcap_capsule *cap = shcap_capsule_alloc(p, q, m->ref, &sc);
	shcap_sphereop *op = shcap_sphereop_alloc(p, q, m->ref, &sc);

	/* the top quadrature degree and the integral equation to 1e-11, as the dense
	 * operator is measured (sphereop.c): the central differences would otherwise see
	 * the solver's tolerance (1e-6 of a bending load of 0.1 over 2e-6: 3 %) */
	if (cap)
		shcap_capsule_set_quad_tol(cap, 0), shcap_capsule_set_solve_tol(cap, 1e-11);
	if (!ok(cap && op, "red cell, Skalak, lambda 5, KB 0.01: operator measured (%s)",
	        op ? "dense" : shcap_errmsg()))
		goto done;
	ok(shcap_sphereop_evals(op) >= (long)n + 1, "dense: %ld evaluations",
	   shcap_sphereop_evals(op));
	direction(p, d);
	jacobian_fd(cap, m->ref, d, fd, n);
	shcap_sphereop_apply(op, NULL, d, lin);
	/* measured 4.1e-7 (7.3e-7 rotated): the forward differences of the columns, each
	 * column's equation solved by one preconditioned correction (bie.h: its O(eps^2)
	 * error; 3.9e-7 and 6.5e-7 with GMRES to 1e-11, 2.1e-6 without the preconditioner,
	 * 8.8e-6 with each column started from the one before); 2e-6 is 3 times the
	 * larger */
	ok_abs(rel_diff(lin, fd, n), 0, 2e-6, "L d equals the solver's Jacobian (central "
	       "differences) in a random direction");
	/* solve inverts I - h L */
	memcpy(y, d, n * sizeof *y);
	shcap_sphereop_solve(op, 0.3, NULL, y);
	shcap_sphereop_apply(op, NULL, y, lin);
	for (size_t i = 0; i < n; i++)
		v[i] = y[i] - 0.3 * lin[i] - d[i];
	ok_abs(maxabs(v, n) / maxabs(d, n), 0, 1e-11, "solve(h = 0.3) inverts I - h L "
	       "(Schur form, back substitution)");
	/* a rotated red cell: the frame is the rotation, the Jacobian R L R^T */
	double c = cos(0.6), s = sin(0.6), Rz[9] = { c, -s, 0, s, c, 0, 0, 0, 1 };
	for (size_t i = 0; i < nc; i++)
		for (int k = 0; k < 3; k++)
			xr[k * nc + i] = Rz[3 * k] * m->ref[i] + Rz[3 * k + 1] * m->ref[nc + i] +
			                 Rz[3 * k + 2] * m->ref[2 * nc + i];
	ok(shcap_sphereop_frame(op, xr, Rf) == 0, "the frame of the rotated cell is found");
	memcpy(R, Rf, sizeof R);
	double re = 0;
	for (int i = 0; i < 9; i++)
		re = fmax(re, fabs(R[i] - Rz[i]));
	ok_abs(re, 0, 1e-12, "it is the rotation applied");
	jacobian_fd(cap, xr, d, fd, n);
	shcap_sphereop_apply(op, R, d, lin);
	ok_abs(rel_diff(lin, fd, n), 0, 2e-6, "for the rotated cell the Jacobian is R L R^T");
done:
	shcap_sphereop_free(op);
	shcap_capsule_free(cap);
	shcap_mesh_free(m);
	free(d);
}

/* 3. The columns on threads and the preconditioned integral equation: the same L for 1
 * and 2 threads, bit for bit; a held, preconditioned capsule gives a perturbed shape's
 * velocity as the plain one does, in an iteration or two. */
static void threads_and_preconditioner(void)
{
	const int p = 5, q = 10;
	struct shcap_mesh_spec spec;
	shcap_mesh *m = NULL;
	struct shcap_scene sc = { .ca = 0.1, .wall = 0, .law = SHCAP_LAW_SKALAK, .skalak_c = 1,
	                          .lambda = 5, .kb = 0.01 };
	shcap_mesh_spec_default(&spec);
	spec.p = p, spec.u = 2;
	spec.shape = SHCAP_MESH_RBC;
	spec.reference = SHCAP_MESH_REF_INITIAL;
	if (!ok(shcap_mesh_build(&spec, &m) == 0, "red cell, p = 5: mesh"))
		return;
	size_t n = 3 * shcap_sht_ncoef(p);
	double *d = malloc(6 * n * sizeof *d), *a = d + n, *b = a + n, *x = b + n, *v = x + n;
	double *c = v + n;
	shcap_denseop *one, *two;
	int before = 1;
#ifdef _OPENMP
	before = omp_get_max_threads();
	omp_set_num_threads(1);
#endif
	one = shcap_denseop_alloc(p, q, m->ref, &sc);
#ifdef _OPENMP
	omp_set_num_threads(2);
#endif
	two = shcap_denseop_alloc(p, q, m->ref, &sc);
#ifdef _OPENMP
	omp_set_num_threads(before);
#endif
	if (ok(one && two, "lambda 5 operator measured on 1 and on %d threads",
	       two ? shcap_denseop_threads(two) : 0)) {
		int same = 1;
		for (size_t j = 0; j < n && same; j++) {
			memset(d, 0, n * sizeof *d);
			d[j] = 1;
			shcap_denseop_apply(one, d, a);
			shcap_denseop_apply(two, d, b);
			same = !memcmp(a, b, n * sizeof *a);
		}
		ok(same, "the same L to the last bit");
	}
	/* a perturbed shape on a plain capsule and on a held, preconditioned one */
	shcap_capsule *plain = shcap_capsule_alloc(p, q, m->ref, &sc);
	shcap_capsule *pre = shcap_capsule_alloc(p, q, m->ref, &sc);
	shcap_capsule *once = shcap_capsule_alloc(p, q, m->ref, &sc);
	long s0, s1, it0, it1, it2;
	int most;
	shcap_capsule_set_solve_tol(plain, 1e-11), shcap_capsule_set_solve_tol(pre, 1e-11);
	shcap_capsule_elastic_motion(pre, m->ref, v);
	shcap_capsule_hold_start(pre, 1);
	ok(shcap_capsule_precondition(pre, 0) == 0, "preconditioner at the reference");
	ok(shcap_capsule_precondition(plain, 0) != 0, "no preconditioner before a solve (%s)",
	   shcap_errmsg());
	direction(p, d);
	for (size_t i = 0; i < n; i++)
		x[i] = m->ref[i] + 1e-7 * d[i]; /* a column's step */
	shcap_capsule_solve_iterations(pre, &s0, &it0, &most);
	shcap_capsule_elastic_motion(pre, x, a);
	shcap_capsule_solve_iterations(pre, &s1, &it1, &most);
	shcap_capsule_elastic_motion(plain, x, b);
	shcap_capsule_solve_iterations(plain, &s0, &it2, &most);
	/* both solves stop at 1e-11 of the right-hand side: measured 5.5e-12 apart */
	ok_abs(rel_diff(a, b, n), 0, 2e-11, "preconditioned: the same velocity as without");
	/* measured 1 (the plain capsule, from its first guess: 12) */
	ok(it1 - it0 <= 2, "in %ld GMRES iterations (without: %ld)", it1 - it0, it2);
	/* one correction instead of GMRES (the dense operator's columns), against the
	 * preconditioned GMRES to 1e-11 (a): its error is O(eps^2) of the velocity, eps =
	 * 1e-7 the step, and O(eps) of the column, the velocity's change a - v. Measured:
	 * 1.1e-14 of the velocity, 2.7e-9 of the change; bounds 4-5x that */
	shcap_capsule_elastic_motion(once, m->ref, v);
	shcap_capsule_hold_start(once, 1);
	ok(shcap_capsule_precondition(once, 1) == 0, "one-step preconditioner at the reference");
	shcap_capsule_elastic_motion(once, x, c);
	double dv = 0, dn = 0, an = 0;
	for (size_t i = 0; i < n; i++)
		dv = fmax(dv, fabs(c[i] - a[i])), dn = fmax(dn, fabs(a[i] - v[i])),
		an = fmax(an, fabs(a[i]));
	ok_abs(dv / an, 0, 5e-14, "one correction: the velocity of the perturbed shape");
	ok_abs(dv / dn, 0, 1e-8, "one correction: the change of the velocity (the column)");
	shcap_capsule_free(once);
	shcap_capsule_free(plain);
	shcap_capsule_free(pre);
	shcap_denseop_free(one);
	shcap_denseop_free(two);
	shcap_mesh_free(m);
	free(d);
}

int main(void)
{
	srand(7);
	sphere();
	red_cell();
	threads_and_preconditioner();
	return done_testing();
}
