/* The capsule mesh: build the initial and reference surfaces by analysing grid values,
 * write group /mesh, read it back with every size checked. Conventions: mesh.h. */
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "h5io.h"
#include "mesh.h"
#include "sht.h"
#include "status.h"

#define BASIS "real orthonormal spherical harmonics Y_nm, no Condon-Shortley phase; " \
              "coefficient of (n, m) at index n*n+n+m, -n <= m <= n; m < 0 is sin(|m| f)"

void shcap_mesh_spec_default(struct shcap_mesh_spec *spec)
{
	spec->p = 16;
	spec->u = 2;
	spec->radius = 1;
	spec->height = 2;
	spec->shape = SHCAP_MESH_SPHERE;
	spec->axes[0] = spec->axes[1] = spec->axes[2] = 1;
	spec->reference = SHCAP_MESH_REF_SPHERE;
}

/* A positive finite number from s up to a character in stop; *end past it. */
static int positive(const char *s, const char *stop, double *v, const char **end)
{
	char *e;

	errno = 0;
	*v = strtod(s, &e);
	*end = e;
	return e != s && !errno && isfinite(*v) && *v > 0 && strchr(stop, *e);
}

int shcap_mesh_parse_shape(const char *s, struct shcap_mesh_spec *spec)
{
	static const char el[] = "ellipsoid:";
	double a[3];
	const char *p;
	int i;

	if (!strcmp(s, "sphere")) {
		spec->shape = SHCAP_MESH_SPHERE;
		return 0;
	}
	if (!strncmp(s, el, sizeof el - 1)) {
		p = s + sizeof el - 1;
		for (i = 0; i < 3; i++) {
			if (!positive(p, i < 2 ? "," : "", &a[i], &p))
				break;
			if (i < 2)
				p++;
		}
		if (i == 3) {
			spec->shape = SHCAP_MESH_ELLIPSOID;
			memcpy(spec->axes, a, sizeof a);
			return 0;
		}
	}
	return shcap_error(SHCAP_EINVAL,
	                   "expected sphere or ellipsoid:A,B,C with A, B, C > 0, got '%s'", s);
}

int shcap_mesh_parse_reference(const char *s, struct shcap_mesh_spec *spec)
{
	if (!strcmp(s, "sphere"))
		spec->reference = SHCAP_MESH_REF_SPHERE;
	else if (!strcmp(s, "initial"))
		spec->reference = SHCAP_MESH_REF_INITIAL;
	else
		return shcap_error(SHCAP_EINVAL, "expected sphere or initial, got '%s'", s);
	return 0;
}

/* Shortest %g text of v that reads back as v (at most 17 digits). */
static void shortest(char *buf, size_t n, double v)
{
	int d;

	for (d = 6; d < 17; d++) {
		snprintf(buf, n, "%.*g", d, v);
		if (strtod(buf, NULL) == v)
			return;
	}
	snprintf(buf, n, "%.17g", v);
}

int shcap_mesh_shape_text(const struct shcap_mesh_spec *spec, char *buf, size_t n)
{
	char a[3][32];
	int k, i;

	if (spec->shape == SHCAP_MESH_SPHERE) {
		k = snprintf(buf, n, "sphere");
	} else {
		for (i = 0; i < 3; i++)
			shortest(a[i], sizeof a[i], spec->axes[i]);
		k = snprintf(buf, n, "ellipsoid:%s,%s,%s", a[0], a[1], a[2]);
	}
	if (k < 0 || (size_t)k >= n)
		return shcap_error(SHCAP_EINVAL, "shape text longer than %zu characters", n);
	return 0;
}

static const char *reference_text(int ref)
{
	return ref == SHCAP_MESH_REF_INITIAL ? "initial" : "sphere";
}

int shcap_mesh_check(const struct shcap_mesh_spec *s)
{
	double low;
	int i;

	if (s->p < 1 || s->p > SHCAP_MESH_PMAX)
		return shcap_error(SHCAP_EINVAL, "degree %d outside 1..%d", s->p, SHCAP_MESH_PMAX);
	if (s->u < 1 || s->u > SHCAP_MESH_UMAX)
		return shcap_error(SHCAP_EINVAL, "upsampling factor %d outside 1..%d", s->u,
		                   SHCAP_MESH_UMAX);
	if (s->u * s->p > SHCAP_SHT_PMAX)
		return shcap_error(SHCAP_EINVAL, "fine degree %d x %d = %d exceeds %d", s->u, s->p,
		                   s->u * s->p, SHCAP_SHT_PMAX);
	if (!(isfinite(s->radius) && s->radius > 0))
		return shcap_error(SHCAP_EINVAL, "radius %g is not positive", s->radius);
	if (!isfinite(s->height))
		return shcap_error(SHCAP_EINVAL, "height %g is not finite", s->height);
	if (s->shape != SHCAP_MESH_SPHERE && s->shape != SHCAP_MESH_ELLIPSOID)
		return shcap_error(SHCAP_EINVAL, "unknown shape %d", s->shape);
	if (s->reference != SHCAP_MESH_REF_SPHERE && s->reference != SHCAP_MESH_REF_INITIAL)
		return shcap_error(SHCAP_EINVAL, "unknown reference %d", s->reference);
	if (s->shape == SHCAP_MESH_ELLIPSOID)
		for (i = 0; i < 3; i++)
			if (!(isfinite(s->axes[i]) && s->axes[i] > 0))
				return shcap_error(SHCAP_EINVAL, "semi-axis %g is not positive",
				                   s->axes[i]);
	/* the wall is y = 0 and the fluid y > 0: the whole capsule must be in the fluid */
	low = s->height - (s->shape == SHCAP_MESH_SPHERE ? s->radius : s->axes[1]);
	if (!(low > 0))
		return shcap_error(SHCAP_EINVAL, "the capsule cuts the wall y = 0: its lowest "
		                   "point is at y = %g", low);
	return 0;
}

void shcap_mesh_free(shcap_mesh *m)
{
	if (!m)
		return;
	free(m->ref);
	free(m->x0);
	free(m->cos_theta);
	free(m->cos_theta_fine);
	free(m);
}

/* Allocate a mesh of degree p and factor u (both already checked), sizes filled in. */
static int mesh_alloc(int p, int u, shcap_mesh **out)
{
	shcap_mesh *m = calloc(1, sizeof *m);

	*out = NULL;
	if (!m)
		return shcap_error(SHCAP_ENOMEM, "no memory for a mesh");
	m->p = p;
	m->u = u;
	m->q = u * p;
	m->nlat = p + 1;
	m->nlon = 2 * p + 2;
	m->nlat_fine = m->q + 1;
	m->nlon_fine = 2 * m->q + 2;
	m->ncoef = shcap_sht_ncoef(p);
	m->ref = malloc(3 * m->ncoef * sizeof *m->ref);
	m->x0 = malloc(3 * m->ncoef * sizeof *m->x0);
	m->cos_theta = malloc(2 * m->nlat * sizeof *m->cos_theta);
	m->cos_theta_fine = malloc(2 * m->nlat_fine * sizeof *m->cos_theta_fine);
	if (!m->ref || !m->x0 || !m->cos_theta || !m->cos_theta_fine) {
		shcap_mesh_free(m);
		return shcap_error(SHCAP_ENOMEM, "no memory for a mesh of degree %d", p);
	}
	m->weights = m->cos_theta + m->nlat;
	m->weights_fine = m->cos_theta_fine + m->nlat_fine;
	*out = m;
	return 0;
}

/* Gauss-Legendre nodes (cos t_j) and weights of the grid of degree deg, exactly as
 * lib/sht computes them (the transforms' tables come along; a tool working on the fine
 * grid allocates them anyway). */
static int gauss(int deg, double *x, double *w)
{
	shcap_sht *sht = shcap_sht_alloc(deg);

	if (!sht)
		return SHCAP_ENOMEM;
	memcpy(x, shcap_sht_cos_theta(sht), (deg + 1) * sizeof *x);
	memcpy(w, shcap_sht_weights(sht), (deg + 1) * sizeof *w);
	shcap_sht_free(sht);
	return 0;
}

/* Coefficients (3 ncoef) of the ellipsoid with semi-axes a centred at (0, H, 0):
 * analysis of its grid values (mesh.h), exact because the shape has degree 1. */
static int ellipsoid(shcap_sht *sht, const double a[3], double height, double *grid,
                     double *coef)
{
	const double *ct = shcap_sht_cos_theta(sht), *s = shcap_sht_sin_theta(sht);
	int nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht), j, k, c;
	size_t np = shcap_sht_npoints(sht), nc = shcap_sht_ncoef(shcap_sht_degree(sht));

	for (j = 0; j < nlat; j++)
		for (k = 0; k < nlon; k++) {
			double f = shcap_sht_phi(sht, k);
			size_t i = (size_t)j * nlon + k;
			grid[i] = a[0] * s[j] * cos(f);
			grid[np + i] = height + a[1] * s[j] * sin(f);
			grid[2 * np + i] = a[2] * ct[j];
		}
	for (c = 0; c < 3; c++)
		shcap_sht_analyse(sht, grid + c * np, coef + c * nc);
	return 0;
}

int shcap_mesh_build(const struct shcap_mesh_spec *spec, shcap_mesh **out)
{
	double sphere[3] = { spec->radius, spec->radius, spec->radius };
	shcap_mesh *m = NULL;
	shcap_sht *sht = NULL;
	double *grid = NULL;
	int st;

	*out = NULL;
	if ((st = shcap_mesh_check(spec)) || (st = mesh_alloc(spec->p, spec->u, &m)))
		return st;
	m->radius = spec->radius;
	m->height = spec->height;
	m->shape = spec->shape;
	m->reference = spec->reference;
	memcpy(m->axes, spec->shape == SHCAP_MESH_SPHERE ? sphere : spec->axes, sizeof m->axes);
	if (!(sht = shcap_sht_alloc(m->p))) {
		st = SHCAP_ENOMEM;
		goto done;
	}
	if (!(grid = malloc(3 * shcap_sht_npoints(sht) * sizeof *grid))) {
		st = shcap_error(SHCAP_ENOMEM, "no memory for a grid of degree %d", m->p);
		goto done;
	}
	memcpy(m->cos_theta, shcap_sht_cos_theta(sht), m->nlat * sizeof *m->cos_theta);
	memcpy(m->weights, shcap_sht_weights(sht), m->nlat * sizeof *m->weights);
	if ((st = gauss(m->q, m->cos_theta_fine, m->weights_fine)) ||
	    (st = ellipsoid(sht, m->axes, m->height, grid, m->x0)))
		goto done;
	if (m->reference == SHCAP_MESH_REF_INITIAL)
		memcpy(m->ref, m->x0, 3 * m->ncoef * sizeof *m->ref);
	else
		st = ellipsoid(sht, sphere, m->height, grid, m->ref);
done:
	free(grid);
	shcap_sht_free(sht);
	if (st) {
		shcap_mesh_free(m);
		return st;
	}
	*out = m;
	return 0;
}

static int spec_of(const shcap_mesh *m, struct shcap_mesh_spec *s)
{
	s->p = m->p;
	s->u = m->u;
	s->radius = m->radius;
	s->height = m->height;
	s->shape = m->shape;
	memcpy(s->axes, m->axes, sizeof s->axes);
	s->reference = m->reference;
	return 0;
}

int shcap_mesh_write(const shcap_mesh *m, shcap_h5 *f)
{
	struct shcap_mesh_spec spec;
	size_t d2[2] = { 3, m->ncoef }, dl = m->nlat, dlf = m->nlat_fine;
	char shape[128];
	int st;

	spec_of(m, &spec);
	if ((st = shcap_mesh_shape_text(&spec, shape, sizeof shape)) ||
	    (st = shcap_h5_mkgroup(f, "/mesh")) ||
	    (st = shcap_h5_set_int(f, "/mesh", "degree", m->p, NULL)) ||
	    (st = shcap_h5_set_int(f, "/mesh", "upsample", m->u, NULL)) ||
	    (st = shcap_h5_set_int(f, "/mesh", "fine_degree", m->q, NULL)) ||
	    (st = shcap_h5_set_int(f, "/mesh", "nlat", m->nlat, NULL)) ||
	    (st = shcap_h5_set_int(f, "/mesh", "nlon", m->nlon, NULL)) ||
	    (st = shcap_h5_set_int(f, "/mesh", "nlat_fine", m->nlat_fine, NULL)) ||
	    (st = shcap_h5_set_int(f, "/mesh", "nlon_fine", m->nlon_fine, NULL)) ||
	    (st = shcap_h5_set_int(f, "/mesh", "ncoef", (long)m->ncoef, NULL)) ||
	    (st = shcap_h5_set_double(f, "/mesh", "radius", m->radius, SHCAP_U_LENGTH)) ||
	    (st = shcap_h5_set_double(f, "/mesh", "height", m->height, SHCAP_U_LENGTH)) ||
	    (st = shcap_h5_set_string(f, "/mesh", "shape", shape)) ||
	    (st = shcap_h5_set_string(f, "/mesh", "reference_shape",
	                              reference_text(m->reference))) ||
	    (st = shcap_h5_set_string(f, "/mesh", "basis", BASIS)) ||
	    (st = shcap_h5_write_doubles(f, "/mesh/position", 2, d2, m->x0, SHCAP_U_LENGTH)) ||
	    (st = shcap_h5_write_doubles(f, "/mesh/reference", 2, d2, m->ref, SHCAP_U_LENGTH)) ||
	    (st = shcap_h5_write_doubles(f, "/mesh/cos_theta", 1, &dl, m->cos_theta, SHCAP_U_NONE)) ||
	    (st = shcap_h5_write_doubles(f, "/mesh/weights", 1, &dl, m->weights, SHCAP_U_NONE)) ||
	    (st = shcap_h5_write_doubles(f, "/mesh/cos_theta_fine", 1, &dlf, m->cos_theta_fine,
	                                 SHCAP_U_NONE)) ||
	    (st = shcap_h5_write_doubles(f, "/mesh/weights_fine", 1, &dlf, m->weights_fine,
	                                 SHCAP_U_NONE)))
		return st;
	return 0;
}

/* An integer attribute of /mesh that must lie in lo..hi. */
static int get_int(shcap_h5 *f, const char *name, long lo, long hi, int *v)
{
	long x;
	int st;

	if ((st = shcap_h5_get_int(f, "/mesh", name, &x)))
		return st;
	if (x < lo || x > hi)
		return shcap_error(SHCAP_EFORMAT, "/mesh attribute %s = %ld outside %ld..%ld",
		                   name, x, lo, hi);
	*v = (int)x;
	return 0;
}

static int expect(const char *name, long got, long want, int p)
{
	if (got != want)
		return shcap_error(SHCAP_EFORMAT, "/mesh attribute %s = %ld, expected %ld for "
		                   "degree %d", name, got, want, p);
	return 0;
}

static int finite(const char *path, const double *v, size_t n)
{
	size_t i;

	for (i = 0; i < n; i++)
		if (!isfinite(v[i]))
			return shcap_error(SHCAP_EFORMAT, "dataset %s has a non-finite value at %zu",
			                   path, i);
	return 0;
}

/* Stored grid nodes and weights must be those this library computes. */
static int same_grid(const char *what, const double *x, const double *w, int deg)
{
	int j, st, n = deg + 1;
	double *gx = malloc(2 * n * sizeof *gx), *gw = gx + n;

	if (!gx)
		return shcap_error(SHCAP_ENOMEM, "no memory for %d Gauss-Legendre nodes", n);
	if (!(st = gauss(deg, gx, gw)))
		for (j = 0; j < n; j++)
			if (fabs(x[j] - gx[j]) > 1e-13 || fabs(w[j] - gw[j]) > 1e-13) {
				st = shcap_error(SHCAP_EFORMAT, "/mesh/%s is not the Gauss-Legendre "
				                 "grid of degree %d", what, deg);
				break;
			}
	free(gx);
	return st;
}

static int read_doubles(shcap_h5 *f, const char *path, int rank, const size_t *dims,
                        double *v, size_t n)
{
	int st = shcap_h5_read_doubles(f, path, rank, dims, v);

	return st ? st : finite(path, v, n);
}

/* The initial surface itself (not only its stated height) must lie in the fluid y > 0:
 * its y on the grid of degree p. */
static int above_wall(const shcap_mesh *m)
{
	shcap_sht *sht = shcap_sht_alloc(m->p);
	double *y = sht ? malloc(shcap_sht_npoints(sht) * sizeof *y) : NULL, low = INFINITY;
	size_t i;
	int st = 0;

	if (!y) {
		shcap_sht_free(sht);
		return shcap_error(SHCAP_ENOMEM, "no memory for a grid of degree %d", m->p);
	}
	if (!(st = shcap_sht_synthesise(sht, m->x0 + m->ncoef, y))) {
		for (i = 0; i < shcap_sht_npoints(sht); i++)
			low = fmin(low, y[i]);
		if (!(low > 0))
			st = shcap_error(SHCAP_EFORMAT, "/mesh/position: the capsule cuts the wall "
			                 "y = 0: a grid point is at y = %g", low);
	}
	free(y);
	shcap_sht_free(sht);
	return st;
}

int shcap_mesh_read(shcap_h5 *f, shcap_mesh **out)
{
	struct shcap_mesh_spec spec;
	shcap_mesh *m = NULL;
	char *shape = NULL, *ref = NULL;
	int p, u, q, nlat, nlon, nlatf, nlonf, nc, st;
	size_t d2[2], dl, dlf;

	*out = NULL;
	if (!shcap_h5_has(f, "/mesh"))
		return shcap_error(SHCAP_EFORMAT, "no group /mesh");
	shcap_mesh_spec_default(&spec);
	if ((st = get_int(f, "degree", 1, SHCAP_MESH_PMAX, &p)) ||
	    (st = get_int(f, "upsample", 1, SHCAP_MESH_UMAX, &u)) ||
	    (st = get_int(f, "fine_degree", 1, SHCAP_SHT_PMAX, &q)) ||
	    (st = expect("fine_degree", q, (long)u * p, p)) ||
	    (st = get_int(f, "nlat", 0, 1L << 30, &nlat)) || (st = expect("nlat", nlat, p + 1, p)) ||
	    (st = get_int(f, "nlon", 0, 1L << 30, &nlon)) ||
	    (st = expect("nlon", nlon, 2 * p + 2, p)) ||
	    (st = get_int(f, "nlat_fine", 0, 1L << 30, &nlatf)) ||
	    (st = expect("nlat_fine", nlatf, q + 1, p)) ||
	    (st = get_int(f, "nlon_fine", 0, 1L << 30, &nlonf)) ||
	    (st = expect("nlon_fine", nlonf, 2 * q + 2, p)) ||
	    (st = get_int(f, "ncoef", 0, 1L << 30, &nc)) ||
	    (st = expect("ncoef", nc, (long)(p + 1) * (p + 1), p)) ||
	    (st = shcap_h5_get_double(f, "/mesh", "radius", &spec.radius)) ||
	    (st = shcap_h5_get_double(f, "/mesh", "height", &spec.height)))
		goto done;
	if (!(isfinite(spec.radius) && spec.radius > 0) || !isfinite(spec.height)) {
		st = shcap_error(SHCAP_EFORMAT, "/mesh radius %g or height %g out of range",
		                 spec.radius, spec.height);
		goto done;
	}
	if ((st = shcap_h5_get_string(f, "/mesh", "shape", &shape)) ||
	    (st = shcap_h5_get_string(f, "/mesh", "reference_shape", &ref)))
		goto done;
	if (shcap_mesh_parse_shape(shape, &spec) || shcap_mesh_parse_reference(ref, &spec)) {
		st = shcap_error(SHCAP_EFORMAT, "/mesh: shape '%s' or reference_shape '%s' not "
		                 "understood", shape, ref);
		goto done;
	}
	/* what shcap-mesh refuses to build, no reader takes: a capsule through the wall */
	spec.p = p, spec.u = u;
	if (shcap_mesh_check(&spec)) {
		char msg[300];
		snprintf(msg, sizeof msg, "%s", shcap_errmsg());
		st = shcap_error(SHCAP_EFORMAT, "/mesh: %s", msg);
		goto done;
	}
	if ((st = mesh_alloc(p, u, &m)))
		goto done;
	m->radius = spec.radius;
	m->height = spec.height;
	m->shape = spec.shape;
	m->reference = spec.reference;
	if (spec.shape == SHCAP_MESH_SPHERE)
		m->axes[0] = m->axes[1] = m->axes[2] = spec.radius;
	else
		memcpy(m->axes, spec.axes, sizeof m->axes);
	d2[0] = 3, d2[1] = m->ncoef, dl = m->nlat, dlf = m->nlat_fine;
	if ((st = read_doubles(f, "/mesh/position", 2, d2, m->x0, 3 * m->ncoef)) ||
	    (st = read_doubles(f, "/mesh/reference", 2, d2, m->ref, 3 * m->ncoef)) ||
	    (st = read_doubles(f, "/mesh/cos_theta", 1, &dl, m->cos_theta, dl)) ||
	    (st = read_doubles(f, "/mesh/weights", 1, &dl, m->weights, dl)) ||
	    (st = read_doubles(f, "/mesh/cos_theta_fine", 1, &dlf, m->cos_theta_fine, dlf)) ||
	    (st = read_doubles(f, "/mesh/weights_fine", 1, &dlf, m->weights_fine, dlf)) ||
	    (st = same_grid("cos_theta", m->cos_theta, m->weights, p)) ||
	    (st = same_grid("cos_theta_fine", m->cos_theta_fine, m->weights_fine, q)) ||
	    (st = above_wall(m)))
		goto done;
done:
	free(shape);
	free(ref);
	if (st) {
		shcap_mesh_free(m);
		return st;
	}
	*out = m;
	return 0;
}
