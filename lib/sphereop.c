/* The linearised membrane-plus-Stokes operator of the reference sphere (DESIGN §6),
 * measured once, block by block per degree J in vector spherical harmonics (vsh.c), by
 * applying the discrete right-hand side to small perturbations; then applied and
 * inverted, (I − h L) y = b, in the frame of the capsule's rotation for the implicit
 * steps of stepper.c. A reference that is not a sphere has no such blocks: its operator
 * is the dense one of denseop.c, used through the same interface. Interface:
 * sphereop.h. */
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_linalg.h>

#include "denseop-internal.h"
#include "h5io.h"
#include "sht.h"
#include "sphereop.h"
#include "status.h"
#include "vsh.h"

struct shcap_sphereop {
	int p;
	double *blk;  /* (p+2) x 4: radial/poloidal blocks; top degrees use blk[0] only */
	double *tor;  /* p+2 toroidal rates */
	double max_rate;
	shcap_vsh *vsh;
	double *a, *b, *c, *tmp; /* scratch: 3 x ncoef(p+1) and 3 x ncoef(p) */
	long evals;              /* of the measurement */
	/* a reference that is not a sphere: the dense operator, the reference's degree-1
	 * map (3 x 3, row-major) whose inverse takes a shape's to its rotation */
	shcap_denseop *dense;
	double ref1[9];
};

/* Is ref_coef a sphere: degree-1 map a multiple of the identity, nothing above? */
static int is_sphere(int p, const double *ref)
{
	size_t nc = shcap_sht_ncoef(p);
	double s = sqrt(3 / (4 * M_PI)), A[9], r, dev = 0;
	int col[3] = { shcap_sht_index(1, 1), shcap_sht_index(1, -1), shcap_sht_index(1, 0) };

	for (int k = 0; k < 3; k++)
		for (int l = 0; l < 3; l++)
			A[3 * k + l] = ref[k * nc + col[l]] / s;
	r = (A[0] + A[4] + A[8]) / 3;
	for (int k = 0; k < 9; k++)
		dev = fmax(dev, fabs(A[k] - (k % 4 == 0 ? r : 0)));
	for (int k = 0; k < 3; k++)
		for (size_t i = 4; i < nc; i++)
			dev = fmax(dev, fabs(ref[k * nc + i]));
	return r > 0 && dev <= 1e-10 * r;
}

/* Response of the elastic velocity to one VSH perturbation (coefficient idx of field
 * which = 0 radial, 1 poloidal, 2 toroidal, top: radial J and poloidal 1 together). */
static int respond(shcap_sphereop *op, shcap_capsule *cap, const double *ref, int J,
                   int which, double eps, double *x, double *u)
{
	size_t ncP = shcap_sht_ncoef(op->p + 1), nc = shcap_sht_ncoef(op->p);
	int idx = shcap_sht_index(J, 0), st;

	memset(op->a, 0, 3 * ncP * sizeof(double));
	if (which == 0 || which == 3)
		op->a[idx] = which == 3 ? J : 1;
	if (which == 1 || which == 3)
		op->b[idx] = 1;
	if (which == 2)
		op->c[idx] = 1;
	shcap_vsh_to_cartesian(op->vsh, op->a, op->b, op->c, x);
	for (size_t i = 0; i < 3 * nc; i++)
		x[i] = ref[i] + eps * x[i];
	st = shcap_capsule_elastic_motion(cap, x, u);
	op->evals++;
	if (st)
		return st;
	for (size_t i = 0; i < 3 * nc; i++)
		u[i] /= eps;
	return shcap_vsh_from_cartesian(op->vsh, u, op->a, op->b, op->c);
}

/* The degree-1 map of a shape: a[3k + l] = coefficient of Y_1 column l in x_k. */
static void degree1_map(int p, const double *x_coef, double a[9])
{
	size_t nc = shcap_sht_ncoef(p);
	int col[3] = { shcap_sht_index(1, 1), shcap_sht_index(1, -1), shcap_sht_index(1, 0) };

	for (int k = 0; k < 3; k++)
		for (int l = 0; l < 3; l++)
			a[3 * k + l] = x_coef[k * nc + col[l]];
}

/* Not a sphere: the inverse of the reference's degree-1 map for the frame of a shape
 * (shcap_sphereop_frame), and the dense operator (scene NULL: that alone). */
static int measure_dense(shcap_sphereop *op, int q, const double *ref,
                         const struct shcap_scene *scene)
{
	double a[9], det;

	degree1_map(op->p, ref, a);
	det = a[0] * (a[4] * a[8] - a[5] * a[7]) - a[1] * (a[3] * a[8] - a[5] * a[6]) +
	      a[2] * (a[3] * a[7] - a[4] * a[6]);
	if (!(fabs(det) > 0))
		return shcap_error(SHCAP_EINVAL, "the reference shape has a degenerate degree-1 map");
	for (int i = 0; i < 3; i++) /* inverse by cofactors */
		for (int j = 0; j < 3; j++) {
			int i1 = (j + 1) % 3, i2 = (j + 2) % 3, j1 = (i + 1) % 3, j2 = (i + 2) % 3;
			op->ref1[3 * i + j] = (a[3 * i1 + j1] * a[3 * i2 + j2] -
			                       a[3 * i1 + j2] * a[3 * i2 + j1]) / det;
		}
	if (!scene) /* the operator comes from a file */
		return 0;
	if (!(op->dense = shcap_denseop_alloc(op->p, q, ref, scene)))
		return SHCAP_ENOMEM;
	op->evals = shcap_denseop_evals(op->dense);
	op->max_rate = shcap_denseop_max_rate(op->dense);
	return 0;
}

static int measure(shcap_sphereop *op, shcap_capsule *cap, const double *ref)
{
	int p = op->p, J, st = 0;
	size_t nc = shcap_sht_ncoef(p);
	double *x = malloc(6 * nc * sizeof *x), *u = x + 3 * nc, eps = 1e-7;

	if (!x)
		return shcap_error(SHCAP_ENOMEM, "no memory for the sphere operator");
	for (J = 1; J <= p + 1 && !st; J++) {
		int idx = shcap_sht_index(J, 0);
		double *B = op->blk + 4 * J;
		if (J <= p - 1) {
			st = respond(op, cap, ref, J, 0, eps, x, u);
			B[0] = op->a[idx], B[2] = op->b[idx];
			if (!st)
				st = respond(op, cap, ref, J, 1, eps / J, x, u);
			B[1] = op->a[idx], B[3] = op->b[idx];
		} else {
			st = respond(op, cap, ref, J, 3, eps / (2 * J), x, u);
			B[0] = shcap_vsh_top_alpha(J, op->a[idx], op->b[idx]);
		}
		if (!st && J <= p) {
			st = respond(op, cap, ref, J, 2, eps / J, x, u);
			op->tor[J] = op->c[idx];
		}
	}
	free(x);
	return st;
}

static double block_max_rate(const double *B, int full)
{
	double tr, det, disc;

	if (!full)
		return fabs(B[0]);
	tr = B[0] + B[3], det = B[0] * B[3] - B[1] * B[2], disc = tr * tr / 4 - det;
	if (disc >= 0)
		return fmax(fabs(tr / 2 + sqrt(disc)), fabs(tr / 2 - sqrt(disc)));
	return sqrt(fabs(det)); /* complex pair: modulus */
}

/* The handle without an operator; NULL with shcap_errmsg() on failure. */
static shcap_sphereop *op_new(int p)
{
	size_t ncP = shcap_sht_ncoef(p + 1), nc = shcap_sht_ncoef(p);
	shcap_sphereop *op = calloc(1, sizeof *op);

	if (!op || !(op->blk = calloc(5 * (p + 2) + 3 * ncP + 3 * nc, sizeof(double)))) {
		free(op);
		shcap_error(SHCAP_ENOMEM, "no memory for the sphere operator");
		return NULL;
	}
	op->p = p;
	op->tor = op->blk + 4 * (p + 2);
	op->a = op->tor + (p + 2), op->b = op->a + ncP, op->c = op->b + ncP;
	op->tmp = op->c + ncP;
	op->vsh = shcap_vsh_alloc(p);
	return op;
}

shcap_sphereop *shcap_sphereop_alloc(int p, int q, const double *ref_coef,
                                     const struct shcap_scene *scene)
{
	shcap_sphereop *op;
	struct shcap_scene free_space = *scene;
	shcap_capsule *cap = NULL;
	int st;

	if (!(op = op_new(p)))
		return NULL;
	free_space.wall = 0;
	/* the operator of the membrane and the fluid: a density difference moves the
	 * reference sphere rigidly (the responses divide by eps the velocity of a
	 * perturbation, which must vanish at eps = 0) and is left to the explicit part */
	free_space.gravity[0] = free_space.gravity[1] = free_space.gravity[2] = 0;
	if (!op->vsh) {
		st = SHCAP_ENOMEM;
	} else if (!is_sphere(p, ref_coef)) {
		st = measure_dense(op, q, ref_coef, &free_space); /* capsules of its own */
	} else {
		cap = shcap_capsule_alloc(p, q, ref_coef, &free_space);
		/* a viscosity contrast's integral equation solved close to round-off (its floor
		 * is about 2e-13 of the right-hand side): the responses are differences of
		 * velocities of perturbations */
		st = cap ? shcap_capsule_set_solve_tol(cap, 1e-11) : SHCAP_ENOMEM;
		if (!st)
			st = measure(op, cap, ref_coef);
		shcap_capsule_free(cap);
	}
	if (st) {
		shcap_sphereop_free(op);
		return NULL;
	}
	for (int J = 1; !op->dense && J <= p + 1; J++) {
		op->max_rate = fmax(op->max_rate, block_max_rate(op->blk + 4 * J, J <= p - 1));
		op->max_rate = fmax(op->max_rate, fabs(op->tor[J]));
	}
	return op;
}

/* ---- the dense operator in a file (shcap_sphereop_alloc_file) ---- */

#define OPFILE_FORMAT "shcap dense operator 1"
static const char *const OPG = "/operator";

/* The scene's values the operator depends on, besides p, q and the reference: not Ca
 * (L is proportional to 1/Ca), not the wall nor Omega (measured in free space, without
 * the background flow). */
static const struct { const char *name; size_t off; } op_keys[] = {
	{ "skalak_c", offsetof(struct shcap_scene, skalak_c) },
	{ "lambda", offsetof(struct shcap_scene, lambda) },
	{ "bending", offsetof(struct shcap_scene, kb) },
	{ "spontaneous_curvature", offsetof(struct shcap_scene, c0) },
};

static double key_of(const struct shcap_scene *sc, int k)
{
	return *(const double *)((const char *)sc + op_keys[k].off);
}

/* Write op (dense) to path: a file of its own renamed onto path, so that runs sharing
 * path may write it at the same time (they write the same operator). */
static int write_operator(const shcap_sphereop *op, int q, const double *ref,
                          const struct shcap_scene *sc, const char *path)
{
	const size_t n = shcap_denseop_size(op->dense), nc = shcap_sht_ncoef(op->p);
	const size_t dref[2] = { 3, nc }, dop[3] = { 3, n, n };
	char *tmp = malloc(strlen(path) + 32);
	shcap_h5 *f = NULL;
	int st;

	if (!tmp)
		return shcap_error(SHCAP_ENOMEM, "no memory for a file name");
	snprintf(tmp, strlen(path) + 32, "%s.%ld", path, (long)getpid());
	if (!(st = shcap_h5_create(tmp, &f)) && !(st = shcap_h5_mkgroup(f, OPG)) &&
	    !(st = shcap_h5_set_string(f, OPG, "format", OPFILE_FORMAT)) &&
	    !(st = shcap_h5_set_int(f, OPG, "degree", op->p, NULL)) &&
	    !(st = shcap_h5_set_int(f, OPG, "fine_degree", q, NULL)) &&
	    !(st = shcap_h5_set_int(f, OPG, "law", sc->law, NULL)) &&
	    !(st = shcap_h5_set_double(f, OPG, "ca", sc->ca, "1")) &&
	    !(st = shcap_h5_set_double(f, OPG, "max_rate", op->max_rate, "gamma_max")) &&
	    !(st = shcap_h5_set_int(f, OPG, "evals", op->evals, NULL)))
		for (int k = 0; k < (int)(sizeof op_keys / sizeof *op_keys) && !st; k++)
			st = shcap_h5_set_double(f, OPG, op_keys[k].name, key_of(sc, k), NULL);
	if (!st && !(st = shcap_h5_write_doubles(f, "/operator/reference", 2, dref, ref, "a")) &&
	    !(st = shcap_h5_write_doubles(f, "/operator/LZT", 3, dop,
	                                  shcap_denseop_data(op->dense), NULL)))
		st = shcap_h5_commit(f), f = NULL;
	shcap_h5_abort(f);
	if (!st && rename(tmp, path))
		st = shcap_error(SHCAP_EIO, "cannot rename %s to %s: %s", tmp, path, strerror(errno));
	if (st)
		remove(tmp);
	free(tmp);
	return st;
}

/* The dense operator of path into op when it is that of p, q, ref and the scene (scaled
 * to its Ca); SHCAP_EFORMAT naming what differs. */
static int read_operator(shcap_sphereop *op, int q, const double *ref,
                         const struct shcap_scene *sc, const char *path)
{
	const size_t nc = shcap_sht_ncoef(op->p), n = 3 * nc;
	const size_t dref[2] = { 3, nc }, dop[3] = { 3, n, n };
	shcap_h5 *f = NULL;
	char *format = NULL;
	double ca, rate, v, dmax = 0, rmax = 0, *buf = malloc((3 * nc + 3 * n * n) * sizeof *buf);
	long p_f, q_f, law, evals;
	int st;

	if (!buf)
		return shcap_error(SHCAP_ENOMEM, "no memory for the operator of %s", path);
	if ((st = shcap_h5_open(path, &f)))
		goto done;
	if (shcap_h5_get_string(f, OPG, "format", &format) || strcmp(format, OPFILE_FORMAT)) {
		st = shcap_error(SHCAP_EFORMAT, "%s: not an operator file of shcap-step --operator",
		                 path);
		goto done;
	}
	if ((st = shcap_h5_get_int(f, OPG, "degree", &p_f)) ||
	    (st = shcap_h5_get_int(f, OPG, "fine_degree", &q_f)) ||
	    (st = shcap_h5_get_int(f, OPG, "law", &law)) ||
	    (st = shcap_h5_get_double(f, OPG, "ca", &ca)) ||
	    (st = shcap_h5_get_double(f, OPG, "max_rate", &rate)) ||
	    (st = shcap_h5_get_int(f, OPG, "evals", &evals)))
		goto done;
	if (p_f != op->p || q_f != q || law != sc->law || !(ca > 0)) {
		st = shcap_error(SHCAP_EFORMAT, "%s: the operator of another mesh or law (degree %ld, "
		                 "fine degree %ld, law %ld; this run: %d, %d, %d)", path, p_f, q_f,
		                 law, op->p, q, sc->law);
		goto done;
	}
	for (int k = 0; k < (int)(sizeof op_keys / sizeof *op_keys); k++) {
		if ((st = shcap_h5_get_double(f, OPG, op_keys[k].name, &v)))
			goto done;
		if (v != key_of(sc, k)) {
			st = shcap_error(SHCAP_EFORMAT, "%s: the operator of another scene (%s %.17g; "
			                 "this run: %.17g)", path, op_keys[k].name, v, key_of(sc, k));
			goto done;
		}
	}
	if ((st = shcap_h5_read_doubles(f, "/operator/reference", 2, dref, buf)))
		goto done;
	/* the same shape, anywhere: L is measured in free space, where a translation (the
	 * degree-0 coefficients) changes nothing but the rounding, as does the rounding of a
	 * mesh built at another height (measured: 5e-16 of the size, heights 2 and 3) */
	for (int k = 0; k < 3; k++)
		for (size_t i = 1; i < nc; i++)
			dmax = fmax(dmax, fabs(buf[k * nc + i] - ref[k * nc + i])),
			rmax = fmax(rmax, fabs(ref[k * nc + i]));
	if (!(dmax <= 1e-14 * rmax)) {
		st = shcap_error(SHCAP_EFORMAT, "%s: the operator of another reference shape (its "
		                 "coefficients differ by %.3g of their size)", path, dmax / rmax);
		goto done;
	}
	if ((st = shcap_h5_read_doubles(f, "/operator/LZT", 3, dop, buf + 3 * nc)))
		goto done;
	if (!(op->dense = shcap_denseop_from(n, buf + 3 * nc, ca / sc->ca, rate, evals)))
		st = SHCAP_ENOMEM;
	else
		op->max_rate = shcap_denseop_max_rate(op->dense);
done:
	if (st == SHCAP_EFORMAT && !strstr(shcap_errmsg(), path)) {
		char why[400];
		snprintf(why, sizeof why, "%s", shcap_errmsg());
		st = shcap_error(SHCAP_EFORMAT, "%s: %s", path, why);
	}
	shcap_h5_close(f);
	free(format);
	free(buf);
	return st;
}

shcap_sphereop *shcap_sphereop_alloc_file(int p, int q, const double *ref_coef,
                                          const struct shcap_scene *scene, const char *path,
                                          int *loaded)
{
	shcap_sphereop *op;
	int st;

	*loaded = 0;
	if (!path || is_sphere(p, ref_coef))
		return shcap_sphereop_alloc(p, q, ref_coef, scene);
	if (access(path, F_OK)) { /* none yet: measured, and written for the next run */
		if ((op = shcap_sphereop_alloc(p, q, ref_coef, scene)) &&
		    write_operator(op, q, ref_coef, scene, path)) {
			shcap_sphereop_free(op);
			return NULL;
		}
		return op;
	}
	if (!(op = op_new(p)))
		return NULL;
	st = op->vsh ? measure_dense(op, q, ref_coef, NULL) : SHCAP_ENOMEM;
	if (!st)
		st = read_operator(op, q, ref_coef, scene, path);
	if (st) {
		shcap_sphereop_free(op);
		return NULL;
	}
	*loaded = 1;
	return op;
}

void shcap_sphereop_free(shcap_sphereop *op)
{
	if (!op)
		return;
	shcap_vsh_free(op->vsh);
	shcap_denseop_free(op->dense);
	free(op->blk);
	free(op);
}

/* v <- M v per coefficient for the 3-vectors (x_i, y_i, z_i); M row-major, T: transpose */
static void rotate(int p, const double *M, int transpose, double *v)
{
	size_t nc = shcap_sht_ncoef(p);

	for (size_t i = 0; i < nc; i++) {
		double in[3] = { v[i], v[nc + i], v[2 * nc + i] };
		for (int k = 0; k < 3; k++) {
			double s = 0;
			for (int l = 0; l < 3; l++)
				s += (transpose ? M[3 * l + k] : M[3 * k + l]) * in[l];
			v[k * nc + i] = s;
		}
	}
}

/* (a, b, c) <- (I - h L)^-1 (a, b, c) if solve, else L (a, b, c). */
static void per_degree(shcap_sphereop *op, double h, int solve)
{
	int p = op->p;

	for (int J = 1; J <= p + 1; J++) {
		const double *B = op->blk + 4 * J;
		double tor = J <= p ? op->tor[J] : 0;
		for (int m = -J; m <= J; m++) {
			int i = shcap_sht_index(J, m);
			double a = op->a[i], b = op->b[i];
			if (J <= p - 1 && solve) {
				double m00 = 1 - h * B[0], m01 = -h * B[1], m10 = -h * B[2], m11 = 1 - h * B[3];
				double det = m00 * m11 - m01 * m10;
				op->a[i] = (m11 * a - m01 * b) / det;
				op->b[i] = (m00 * b - m10 * a) / det;
			} else if (J <= p - 1) {
				op->a[i] = B[0] * a + B[1] * b;
				op->b[i] = B[2] * a + B[3] * b;
			} else {
				double al = shcap_vsh_top_alpha(J, a, b);
				al = solve ? al / (1 - h * B[0]) : B[0] * al;
				op->a[i] = J * al, op->b[i] = al;
			}
			op->c[i] = solve ? op->c[i] / (1 - h * tor) : tor * op->c[i];
		}
	}
	if (!solve)
		op->a[0] = 0;
}

int shcap_sphereop_solve(shcap_sphereop *op, double h, const double *R, double *vec)
{
	if (R)
		rotate(op->p, R, 1, vec);
	if (op->dense) {
		shcap_denseop_solve(op->dense, h, vec);
	} else {
		shcap_vsh_from_cartesian(op->vsh, vec, op->a, op->b, op->c);
		per_degree(op, h, 1);
		shcap_vsh_to_cartesian(op->vsh, op->a, op->b, op->c, vec);
	}
	if (R)
		rotate(op->p, R, 0, vec);
	return 0;
}

int shcap_sphereop_apply(shcap_sphereop *op, const double *R, const double *in, double *out)
{
	const size_t n = 3 * shcap_sht_ncoef(op->p);

	memcpy(out, in, n * sizeof *out);
	if (R)
		rotate(op->p, R, 1, out);
	if (op->dense) {
		memcpy(op->tmp, out, n * sizeof *out);
		shcap_denseop_apply(op->dense, op->tmp, out);
	} else {
		shcap_vsh_from_cartesian(op->vsh, out, op->a, op->b, op->c);
		per_degree(op, 0, 0);
		shcap_vsh_to_cartesian(op->vsh, op->a, op->b, op->c, out);
	}
	if (R)
		rotate(op->p, R, 0, out);
	return 0;
}

double shcap_sphereop_max_rate(const shcap_sphereop *op) { return op->max_rate; }

int shcap_sphereop_rates(const shcap_sphereop *op, int J, double blk[4], double *tor)
{
	if (op->dense)
		return shcap_error(SHCAP_EINVAL, "the reference is not a sphere: no rates per degree");
	if (J < 1 || J > op->p + 1)
		return shcap_error(SHCAP_EINVAL, "degree %d outside 1..%d", J, op->p + 1);
	memcpy(blk, op->blk + 4 * J, 4 * sizeof *blk);
	*tor = J <= op->p ? op->tor[J] : 0;
	return 0;
}

/* R <- the rotation of the polar decomposition of a (overwritten). */
static int polar_rotation(double a[9], double R[9])
{
	double v[9], s[3], w[3];
	gsl_matrix_view A = gsl_matrix_view_array(a, 3, 3), V = gsl_matrix_view_array(v, 3, 3);
	gsl_vector_view S = gsl_vector_view_array(s, 3), W = gsl_vector_view_array(w, 3);

	if (gsl_linalg_SV_decomp(&A.matrix, &V.matrix, &S.vector, &W.vector) || !(s[2] > 0))
		return shcap_error(SHCAP_ENUMERIC, "degenerate surface: no rotation");
	/* R = U V^T, U now in a */
	for (int k = 0; k < 3; k++)
		for (int l = 0; l < 3; l++)
			R[3 * k + l] = a[3 * k] * v[3 * l] + a[3 * k + 1] * v[3 * l + 1] +
			               a[3 * k + 2] * v[3 * l + 2];
	double det = R[0] * (R[4] * R[8] - R[5] * R[7]) - R[1] * (R[3] * R[8] - R[5] * R[6]) +
	             R[2] * (R[3] * R[7] - R[4] * R[6]);
	if (det < 0) /* a reflection: flip the weakest direction */
		for (int k = 0; k < 3; k++)
			for (int l = 0; l < 3; l++)
				R[3 * k + l] -= 2 * a[3 * k + 2] * v[3 * l + 2];
	return 0;
}

int shcap_sphereop_rotation_of(int p, const double *x_coef, double R[9])
{
	double a[9];

	degree1_map(p, x_coef, a);
	return polar_rotation(a, R);
}

int shcap_sphereop_frame(const shcap_sphereop *op, const double *x_coef, double R[9])
{
	double a[9], m[9];

	if (!op->dense)
		return shcap_sphereop_rotation_of(op->p, x_coef, R);
	/* the shape's degree-1 map over the reference's: a rotation for a rotated reference */
	degree1_map(op->p, x_coef, a);
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			m[3 * i + j] = a[3 * i] * op->ref1[j] + a[3 * i + 1] * op->ref1[3 + j] +
			               a[3 * i + 2] * op->ref1[6 + j];
	return polar_rotation(m, R);
}

long shcap_sphereop_evals(const shcap_sphereop *op) { return op->evals; }

size_t shcap_sphereop_bytes(const shcap_sphereop *op)
{
	size_t ncP = shcap_sht_ncoef(op->p + 1), nc = shcap_sht_ncoef(op->p);

	return (5 * (op->p + 2) + 3 * ncP + 3 * nc) * sizeof(double) +
	       (op->dense ? shcap_denseop_bytes(op->dense) : 0);
}
