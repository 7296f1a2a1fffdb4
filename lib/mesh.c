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
	spec->axis = SHCAP_MESH_AXIS_DEFAULT;
	spec->reference = SHCAP_MESH_REF_SPHERE;
	spec->ref_axes[0] = spec->ref_axes[1] = 0;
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

/* n positive numbers separated by commas after the prefix of s (which must match): 1 if
 * s is exactly that. */
static int numbers_after(const char *s, const char *prefix, int n, double *a)
{
	size_t k = strlen(prefix);
	const char *p = s + k;
	int i;

	if (strncmp(s, prefix, k))
		return 0;
	for (i = 0; i < n; i++) {
		if (!positive(p, i < n - 1 ? "," : "", &a[i], &p))
			return 0;
		if (i < n - 1)
			p++;
	}
	return 1;
}

int shcap_mesh_parse_shape(const char *s, struct shcap_mesh_spec *spec)
{
	double a[3];

	if (!strcmp(s, "sphere")) {
		spec->shape = SHCAP_MESH_SPHERE;
	} else if (!strcmp(s, "rbc")) {
		spec->shape = SHCAP_MESH_RBC;
	} else if (numbers_after(s, "ellipsoid:", 3, a)) {
		spec->shape = SHCAP_MESH_ELLIPSOID;
		memcpy(spec->axes, a, sizeof a);
	} else {
		/* the first words are those of the two older shapes, which scripts may match */
		return shcap_error(SHCAP_EINVAL, "expected sphere or ellipsoid:A,B,C with A, B, "
		                   "C > 0, got '%s'; the third shape is rbc", s);
	}
	return 0;
}

static const char axis_name[] = "xyz";

int shcap_mesh_parse_axis(const char *s, struct shcap_mesh_spec *spec)
{
	const char *c = s[0] && !s[1] ? strchr(axis_name, s[0]) : NULL;

	if (!c)
		return shcap_error(SHCAP_EINVAL, "expected x, y or z, got '%s'", s);
	spec->axis = (int)(c - axis_name);
	return 0;
}

int shcap_mesh_parse_reference(const char *s, struct shcap_mesh_spec *spec)
{
	double a[2];

	if (!strcmp(s, "sphere")) {
		spec->reference = SHCAP_MESH_REF_SPHERE;
	} else if (!strcmp(s, "initial")) {
		spec->reference = SHCAP_MESH_REF_INITIAL;
	} else if (numbers_after(s, "spheroid:", 2, a)) {
		spec->reference = SHCAP_MESH_REF_SPHEROID;
		memcpy(spec->ref_axes, a, sizeof a);
		return 0;
	} else {
		return shcap_error(SHCAP_EINVAL, "expected sphere or initial or spheroid:A,C "
		                   "with A, C > 0, got '%s'", s);
	}
	spec->ref_axes[0] = spec->ref_axes[1] = 0;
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

/* buf = name, or name:v0,v1,... for n > 0 numbers. */
static int text_of(char *buf, size_t size, const char *name, const double *v, int n)
{
	char num[32];
	size_t len;
	int k = snprintf(buf, size, "%s", name), i;

	for (i = 0; i < n && k >= 0 && (size_t)k < size; i++) {
		shortest(num, sizeof num, v[i]);
		len = (size_t)k;
		k += snprintf(buf + len, size - len, "%c%s", i ? ',' : ':', num);
	}
	if (k < 0 || (size_t)k >= size)
		return shcap_error(SHCAP_EINVAL, "%s text longer than %zu characters", name, size);
	return 0;
}

int shcap_mesh_shape_text(const struct shcap_mesh_spec *spec, char *buf, size_t n)
{
	if (spec->shape == SHCAP_MESH_ELLIPSOID)
		return text_of(buf, n, "ellipsoid", spec->axes, 3);
	return text_of(buf, n, spec->shape == SHCAP_MESH_RBC ? "rbc" : "sphere", NULL, 0);
}

int shcap_mesh_reference_text(const struct shcap_mesh_spec *spec, char *buf, size_t n)
{
	if (spec->reference == SHCAP_MESH_REF_SPHEROID)
		return text_of(buf, n, "spheroid", spec->ref_axes, 2);
	return text_of(buf, n, spec->reference == SHCAP_MESH_REF_INITIAL ? "initial" : "sphere",
	               NULL, 0);
}

int shcap_mesh_axis(const struct shcap_mesh_spec *spec)
{
	if (spec->axis != SHCAP_MESH_AXIS_DEFAULT)
		return spec->axis;
	return spec->shape == SHCAP_MESH_RBC ? 1 : 2;
}

/* Volume of the rbc over 2 pi R0^3: int_0^1 rho sqrt(1 - rho^2) (c0 + c1 rho^2 +
 * c2 rho^4) d rho, with u = 1 - rho^2 a sum of int u^(k+1/2) du. */
static double rbc_volume_factor(void)
{
	return SHCAP_MESH_RBC_C0 / 3 + 2 * SHCAP_MESH_RBC_C1 / 15 + 8 * SHCAP_MESH_RBC_C2 / 105;
}

double shcap_mesh_rbc_radius(double r)
{
	/* 2 pi R0^3 I = (4 pi / 3) r^3 */
	return r * cbrt(2 / (3 * rbc_volume_factor()));
}

/* z'/R0 at rho^2 = u. */
static double rbc_half(double u)
{
	return 0.5 * sqrt(1 - u) *
	       (SHCAP_MESH_RBC_C0 + SHCAP_MESH_RBC_C1 * u + SHCAP_MESH_RBC_C2 * u * u);
}

double shcap_mesh_rbc_half_thickness(void)
{
	/* d/du of [(1 - u) f(u)^2] = 0 with f = c0 + c1 u + c2 u^2, f != 0, is the quadratic
	 * 5 c2 u^2 + (3 c1 - 4 c2) u + (c0 - 2 c1) = 0; the maximum is at one of its roots
	 * in [0, 1] or at an end */
	const double a = 5 * SHCAP_MESH_RBC_C2, b = 3 * SHCAP_MESH_RBC_C1 - 4 * SHCAP_MESH_RBC_C2,
	             c = SHCAP_MESH_RBC_C0 - 2 * SHCAP_MESH_RBC_C1, d = b * b - 4 * a * c;
	double h = fmax(rbc_half(0), rbc_half(1)), u;
	int s;

	for (s = -1; d >= 0 && s <= 1; s += 2) {
		u = (-b + s * sqrt(d)) / (2 * a);
		if (u >= 0 && u <= 1)
			h = fmax(h, rbc_half(u));
	}
	return h;
}

double shcap_mesh_lowest(const struct shcap_mesh_spec *s)
{
	double r0;

	switch (s->shape) {
	case SHCAP_MESH_ELLIPSOID:
		return s->height - s->axes[1];
	case SHCAP_MESH_RBC:
		/* across its axis the rbc reaches R0 (the rim, rho = 1); along it R0 h_max */
		r0 = shcap_mesh_rbc_radius(s->radius);
		return s->height - (shcap_mesh_axis(s) == 1 ? r0 * shcap_mesh_rbc_half_thickness()
		                                             : r0);
	default:
		return s->height - s->radius;
	}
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
	if (s->shape != SHCAP_MESH_SPHERE && s->shape != SHCAP_MESH_ELLIPSOID &&
	    s->shape != SHCAP_MESH_RBC)
		return shcap_error(SHCAP_EINVAL, "unknown shape %d", s->shape);
	if (s->axis != SHCAP_MESH_AXIS_DEFAULT && (s->axis < 0 || s->axis > 2))
		return shcap_error(SHCAP_EINVAL, "unknown axis %d", s->axis);
	if (s->reference != SHCAP_MESH_REF_SPHERE && s->reference != SHCAP_MESH_REF_INITIAL &&
	    s->reference != SHCAP_MESH_REF_SPHEROID)
		return shcap_error(SHCAP_EINVAL, "unknown reference %d", s->reference);
	if (s->shape == SHCAP_MESH_ELLIPSOID)
		for (i = 0; i < 3; i++)
			if (!(isfinite(s->axes[i]) && s->axes[i] > 0))
				return shcap_error(SHCAP_EINVAL, "semi-axis %g is not positive",
				                   s->axes[i]);
	if (s->reference == SHCAP_MESH_REF_SPHEROID)
		for (i = 0; i < 2; i++)
			if (!(isfinite(s->ref_axes[i]) && s->ref_axes[i] > 0))
				return shcap_error(SHCAP_EINVAL, "reference spheroid semi-axis %g is "
				                   "not positive", s->ref_axes[i]);
	if (s->shape == SHCAP_MESH_RBC && s->p < SHCAP_MESH_RBC_PMIN)
		return shcap_error(SHCAP_EINVAL, "degree %d is below %d, the degree of the rbc "
		                   "shape", s->p, SHCAP_MESH_RBC_PMIN);
	/* the wall is y = 0 and the fluid y > 0: the whole capsule must be in the fluid */
	low = shcap_mesh_lowest(s);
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
	free(m->body);
	free(m->cos_theta);
	free(m->cos_theta_fine);
	free(m);
}

/* Allocate a mesh of degree p, factor u and nbody bodies (all already checked), sizes
 * filled in. */
static int mesh_alloc(int p, int u, int nbody, shcap_mesh **out)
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
	m->nbody = nbody;
	m->body = calloc(nbody, sizeof *m->body);
	m->ref = malloc(3 * m->ncoef * nbody * sizeof *m->ref);
	m->x0 = malloc(3 * m->ncoef * nbody * sizeof *m->x0);
	m->cos_theta = malloc(2 * m->nlat * sizeof *m->cos_theta);
	m->cos_theta_fine = malloc(2 * m->nlat_fine * sizeof *m->cos_theta_fine);
	if (!m->body || !m->ref || !m->x0 || !m->cos_theta || !m->cos_theta_fine) {
		shcap_mesh_free(m);
		return shcap_error(SHCAP_ENOMEM, "no memory for a mesh of degree %d and %d "
		                   "bodies", p, nbody);
	}
	m->weights = m->cos_theta + m->nlat;
	m->weights_fine = m->cos_theta_fine + m->nlat_fine;
	*out = m;
	return 0;
}

/* The one-body fields of m are body 0's (mesh.h). */
static void one_body_fields(shcap_mesh *m)
{
	const struct shcap_mesh_body *b = &m->body[0];

	m->radius = b->radius;
	m->height = b->centre[1];
	m->shape = b->shape;
	memcpy(m->axes, b->axes, sizeof m->axes);
	m->axis = b->axis;
	m->reference = b->reference;
	memcpy(m->ref_axes, b->ref_axes, sizeof m->ref_axes);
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

int shcap_mesh_resize(const shcap_mesh *m, int p, shcap_mesh **out)
{
	shcap_mesh *r;
	size_t b, c, mb = 3 * m->ncoef, rb;
	int st;

	*out = NULL;
	if (p < 1 || p > SHCAP_MESH_PMAX || m->u * p > SHCAP_SHT_PMAX)
		return shcap_error(SHCAP_EINVAL, "cannot resize a mesh to degree %d", p);
	if ((st = mesh_alloc(p, m->u, m->nbody, &r)))
		return st;
	memcpy(r->body, m->body, m->nbody * sizeof *r->body);
	one_body_fields(r);
	rb = 3 * r->ncoef;
	for (b = 0; b < (size_t)m->nbody; b++)
		for (c = 0; c < 3; c++) {
			shcap_sht_resize(m->p, m->ref + b * mb + c * m->ncoef, p,
			                 r->ref + b * rb + c * r->ncoef);
			shcap_sht_resize(m->p, m->x0 + b * mb + c * m->ncoef, p,
			                 r->x0 + b * rb + c * r->ncoef);
		}
	if ((st = gauss(p, r->cos_theta, r->weights)) ||
	    (st = gauss(r->q, r->cos_theta_fine, r->weights_fine))) {
		shcap_mesh_free(r);
		return st;
	}
	*out = r;
	return 0;
}

/* A shape in its local frame (mesh.h): semi-axes a (x', y', z'), z' = a[2] cos t for
 * an ellipsoid, a[2] times the Evans-Fung profile for an rbc; z' put on world axis. */
struct local_shape {
	double a[3];
	int rbc, axis;
};

/* The local ellipsoid of the world semi-axes w whose pole is on axis k. */
static struct local_shape ellipsoid_on(const double w[3], int k)
{
	struct local_shape s = { { w[(k + 1) % 3], w[(k + 2) % 3], w[k] }, 0, k };
	return s;
}

/* z'/R0 of the rbc at cos t = ct, sin t = st: the profile of mesh.h. */
static double rbc_profile(double ct, double st)
{
	double s2 = st * st;
	return 0.5 * ct * (SHCAP_MESH_RBC_C0 + s2 * (SHCAP_MESH_RBC_C1 + s2 * SHCAP_MESH_RBC_C2));
}

/* Coefficients (3 ncoef) of the shape s about centre: analysis of its grid values,
 * exact because the shape has degree 1 (5 for the rbc) and p >= that. A zero
 * component of the centre is not added, so that a centre (0, H, 0) gives the
 * coefficients of one body bit for bit as before the centre existed (x + 0 turns a
 * -0 into +0). */
static int analyse_shape(shcap_sht *sht, const struct local_shape *s, const double *centre,
                         double *grid, double *coef)
{
	const double *ct = shcap_sht_cos_theta(sht), *st = shcap_sht_sin_theta(sht);
	int nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht), j, k, c;
	size_t np = shcap_sht_npoints(sht), nc = shcap_sht_ncoef(shcap_sht_degree(sht));
	double *x1 = grid + ((s->axis + 1) % 3) * np, *x2 = grid + ((s->axis + 2) % 3) * np,
	       *x3 = grid + s->axis * np;

	for (j = 0; j < nlat; j++) {
		double z = s->a[2] * (s->rbc ? rbc_profile(ct[j], st[j]) : ct[j]);
		for (k = 0; k < nlon; k++) {
			double f = shcap_sht_phi(sht, k);
			size_t i = (size_t)j * nlon + k;
			x1[i] = s->a[0] * st[j] * cos(f);
			x2[i] = s->a[1] * st[j] * sin(f);
			x3[i] = z;
		}
	}
	for (c = 0; c < 3; c++)
		if (centre[c] != 0)
			for (size_t i = 0; i < np; i++)
				grid[c * np + i] += centre[c];
	for (c = 0; c < 3; c++)
		shcap_sht_analyse(sht, grid + c * np, coef + c * nc);
	return 0;
}

/* The initial shape of body b (its shape, axes, axis, radius set) in the local frame. */
static struct local_shape initial_shape(const struct shcap_mesh_body *b)
{
	struct local_shape s = ellipsoid_on(b->axes, b->axis);

	if (b->shape == SHCAP_MESH_RBC) {
		double r0 = shcap_mesh_rbc_radius(b->radius);
		s.a[0] = s.a[1] = s.a[2] = r0;
		s.rbc = 1;
	}
	return s;
}

/* Half extents of the initial shape along world x, y, z (mesh.h: shcap_mesh.axes). */
static void extents(const struct shcap_mesh_spec *spec, double *axes)
{
	double r0;
	int k = shcap_mesh_axis(spec);

	if (spec->shape == SHCAP_MESH_ELLIPSOID) {
		memcpy(axes, spec->axes, 3 * sizeof *axes);
	} else if (spec->shape == SHCAP_MESH_RBC) {
		r0 = shcap_mesh_rbc_radius(spec->radius);
		axes[0] = axes[1] = axes[2] = r0;
		axes[k] = r0 * shcap_mesh_rbc_half_thickness();
	} else {
		axes[0] = axes[1] = axes[2] = spec->radius;
	}
}

/* Reference coefficients ref of body b, whose initial coefficients are x0. */
static int analyse_reference(shcap_sht *sht, const struct shcap_mesh_body *b,
                             const double *x0, size_t ncoef, double *grid, double *ref)
{
	double r[3] = { b->radius, b->radius, b->radius };
	double sph[3] = { b->ref_axes[0], b->ref_axes[0], b->ref_axes[1] };
	struct local_shape s;

	switch (b->reference) {
	case SHCAP_MESH_REF_INITIAL:
		memcpy(ref, x0, 3 * ncoef * sizeof *ref);
		return 0;
	case SHCAP_MESH_REF_SPHEROID:
		/* local (A, A, C): semi-axis C on the pole, which is on the body's axis */
		s = ellipsoid_on(sph, 2);
		s.axis = b->axis;
		return analyse_shape(sht, &s, b->centre, grid, ref);
	default:
		/* pole along z whatever the axis: the same metric, recognised by sphereop */
		s = ellipsoid_on(r, 2);
		return analyse_shape(sht, &s, b->centre, grid, ref);
	}
}

/* Body b as described by a checked spec, centred at c. */
static void body_of_spec(const struct shcap_mesh_spec *spec, const double *c,
                         struct shcap_mesh_body *b)
{
	b->radius = spec->radius;
	memcpy(b->centre, c, sizeof b->centre);
	b->shape = spec->shape;
	extents(spec, b->axes);
	b->axis = shcap_mesh_axis(spec);
	b->reference = spec->reference;
	memcpy(b->ref_axes, spec->ref_axes, sizeof b->ref_axes);
}

/* The spec of body b of m: m's degree and factor, height its centre's y. */
static void spec_of_body(const shcap_mesh *m, int b, struct shcap_mesh_spec *s)
{
	const struct shcap_mesh_body *y = &m->body[b];

	shcap_mesh_spec_default(s);
	s->p = m->p;
	s->u = m->u;
	s->radius = y->radius;
	s->height = y->centre[1];
	s->shape = y->shape;
	memcpy(s->axes, y->axes, sizeof s->axes);
	s->axis = y->axis;
	s->reference = y->reference;
	memcpy(s->ref_axes, y->ref_axes, sizeof s->ref_axes);
}

/* Check body b's spec, with height the y of its centre c; a refusal of one body among
 * several names it (numbered from 1). */
static int check_body(const struct shcap_mesh_spec *spec, const double *c, int b, int nbody,
                      int status)
{
	struct shcap_mesh_spec s = *spec;
	char msg[300];
	int k;

	/* y is the height, which shcap_mesh_check judges */
	for (k = 0; k < 3; k += 2)
		if (!isfinite(c[k]))
			return shcap_error(status, "body %d: centre (%g, %g, %g) is not finite",
			                   b + 1, c[0], c[1], c[2]);
	s.height = c[1];
	if (!shcap_mesh_check(&s))
		return 0;
	if (nbody == 1 && status == SHCAP_EINVAL)
		return SHCAP_EINVAL;
	snprintf(msg, sizeof msg, "%s", shcap_errmsg());
	if (nbody == 1)
		return shcap_error(status, "/mesh: %s", msg);
	return shcap_error(status, "%sbody %d: %s", status == SHCAP_EINVAL ? "" : "/mesh: ",
	                   b + 1, msg);
}

/* No two bodies of m may overlap or touch: SHCAP_EINVAL (building) or SHCAP_EFORMAT
 * (reading) naming the closest pair, numbered from 1, and its gap. */
static int apart(const shcap_mesh *m, int status)
{
	const char *where = status == SHCAP_EINVAL ? "" : "/mesh: ";
	double g;
	int pair[2], st;

	if (m->nbody < 2)
		return 0;
	if ((st = shcap_mesh_closest(m->p, m->nbody, m->x0, &g, pair)))
		return st;
	if (g > 0)
		return 0;
	return shcap_error(status, "%sbodies %d and %d %s (gap %g a)", where, pair[0] + 1,
	                   pair[1] + 1, g < 0 ? "overlap" : "touch", g);
}

/* Initial and reference coefficients of every body of m (bodies and grids set). */
static int analyse_bodies(shcap_mesh *m)
{
	shcap_sht *sht = shcap_sht_alloc(m->p);
	double *grid = sht ? malloc(3 * shcap_sht_npoints(sht) * sizeof *grid) : NULL;
	size_t nb = 3 * m->ncoef;
	int b, st = 0;

	if (!grid) {
		shcap_sht_free(sht);
		return shcap_error(SHCAP_ENOMEM, "no memory for a grid of degree %d", m->p);
	}
	for (b = 0; b < m->nbody && !st; b++) {
		struct local_shape s = initial_shape(&m->body[b]);
		if (!(st = analyse_shape(sht, &s, m->body[b].centre, grid, m->x0 + b * nb)))
			st = analyse_reference(sht, &m->body[b], m->x0 + b * nb, m->ncoef, grid,
			                       m->ref + b * nb);
	}
	free(grid);
	shcap_sht_free(sht);
	return st;
}

int shcap_mesh_build_bodies(int nbody, const struct shcap_mesh_spec *spec,
                            const double *centre, shcap_mesh **out)
{
	shcap_mesh *m = NULL;
	int b, st;

	*out = NULL;
	if (nbody < 1 || nbody > SHCAP_MESH_BODIES_MAX)
		return shcap_error(SHCAP_EINVAL, "%d bodies: expected 1 to %d", nbody,
		                   SHCAP_MESH_BODIES_MAX);
	for (b = 0; b < nbody; b++) {
		if (spec[b].p != spec[0].p || spec[b].u != spec[0].u)
			return shcap_error(SHCAP_EINVAL, "body %d: degree %d and factor %d are not "
			                   "body 1's (%d, %d)", b + 1, spec[b].p, spec[b].u,
			                   spec[0].p, spec[0].u);
		if ((st = check_body(&spec[b], centre + 3 * b, b, nbody, SHCAP_EINVAL)))
			return st;
	}
	if ((st = mesh_alloc(spec[0].p, spec[0].u, nbody, &m)))
		return st;
	for (b = 0; b < nbody; b++)
		body_of_spec(&spec[b], centre + 3 * b, &m->body[b]);
	one_body_fields(m);
	if ((st = gauss(m->p, m->cos_theta, m->weights)) ||
	    (st = gauss(m->q, m->cos_theta_fine, m->weights_fine)) ||
	    (st = analyse_bodies(m)) || (st = apart(m, SHCAP_EINVAL))) {
		shcap_mesh_free(m);
		return st;
	}
	*out = m;
	return 0;
}

int shcap_mesh_build(const struct shcap_mesh_spec *spec, shcap_mesh **out)
{
	double c[3] = { 0, spec->height, 0 };

	return shcap_mesh_build_bodies(1, spec, c, out);
}

/* Whether m is written in the layout of files older than several bodies: one body
 * centred on the y axis (shcap(5)). */
static int one_body_layout(const shcap_mesh *m)
{
	return m->nbody == 1 && m->body[0].centre[0] == 0 && m->body[0].centre[2] == 0;
}

/* The string attribute name of /mesh: for each body the text text() gives of its spec,
 * separated by single spaces (one body: its text alone). */
static int write_words(const shcap_mesh *m, shcap_h5 *f, const char *name,
                       int (*text)(const struct shcap_mesh_spec *, char *, size_t))
{
	struct shcap_mesh_spec s;
	size_t size = (size_t)m->nbody * 128, len = 0;
	char *buf = malloc(size);
	int b, st = 0;

	if (!buf)
		return shcap_error(SHCAP_ENOMEM, "no memory for /mesh attribute %s", name);
	for (b = 0; b < m->nbody && !st; b++) {
		spec_of_body(m, b, &s);
		if (b)
			buf[len++] = ' ';
		if (!(st = text(&s, buf + len, size - len)))
			len += strlen(buf + len);
	}
	if (!st)
		st = shcap_h5_set_string(f, "/mesh", name, buf);
	free(buf);
	return st;
}

static int axis_text(const struct shcap_mesh_spec *s, char *buf, size_t n)
{
	return snprintf(buf, n, "%c", axis_name[s->axis]) == 1 ? 0 :
	       shcap_error(SHCAP_EINVAL, "no room for an axis");
}

/* What only a file of several bodies holds: /mesh@bodies, /mesh/centre, /mesh/body_radius. */
static int write_bodies(const shcap_mesh *m, shcap_h5 *f)
{
	size_t n = (size_t)m->nbody, d2[2] = { n, 3 };
	double *v = malloc(4 * n * sizeof *v);
	int st;

	if (!v)
		return shcap_error(SHCAP_ENOMEM, "no memory for %zu bodies' centres", n);
	for (size_t b = 0; b < n; b++) {
		memcpy(v + 3 * b, m->body[b].centre, 3 * sizeof *v);
		v[3 * n + b] = m->body[b].radius;
	}
	if (!(st = shcap_h5_set_int(f, "/mesh", "bodies", m->nbody, NULL)) &&
	    !(st = shcap_h5_write_doubles(f, "/mesh/centre", 2, d2, v, SHCAP_U_LENGTH)))
		st = shcap_h5_write_doubles(f, "/mesh/body_radius", 1, &n, v + 3 * n,
		                            SHCAP_U_LENGTH);
	free(v);
	return st;
}

int shcap_mesh_write(const shcap_mesh *m, shcap_h5 *f)
{
	size_t d2[2] = { 3 * (size_t)m->nbody, m->ncoef }, dl = m->nlat, dlf = m->nlat_fine;
	int st;

	if ((st = shcap_h5_mkgroup(f, "/mesh")) ||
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
	    (st = write_words(m, f, "shape", shcap_mesh_shape_text)) ||
	    (st = write_words(m, f, "axis", axis_text)) ||
	    (st = write_words(m, f, "reference_shape", shcap_mesh_reference_text)) ||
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
	return one_body_layout(m) ? 0 : write_bodies(m, f);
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

/* Each initial surface itself (not only its stated centre) must lie in the fluid y > 0:
 * its y on the grid of degree p. */
static int above_wall(const shcap_mesh *m)
{
	shcap_sht *sht = shcap_sht_alloc(m->p);
	double *y = sht ? malloc(shcap_sht_npoints(sht) * sizeof *y) : NULL, low;
	size_t i;
	int b, st = 0;

	if (!y) {
		shcap_sht_free(sht);
		return shcap_error(SHCAP_ENOMEM, "no memory for a grid of degree %d", m->p);
	}
	for (b = 0; b < m->nbody && !st; b++) {
		if ((st = shcap_sht_synthesise(sht, m->x0 + (3 * b + 1) * m->ncoef, y)))
			break;
		for (low = INFINITY, i = 0; i < shcap_sht_npoints(sht); i++)
			low = fmin(low, y[i]);
		if (!(low > 0) && m->nbody == 1)
			st = shcap_error(SHCAP_EFORMAT, "/mesh/position: the capsule cuts the wall "
			                 "y = 0: a grid point is at y = %g", low);
		else if (!(low > 0))
			st = shcap_error(SHCAP_EFORMAT, "/mesh/position: body %d cuts the wall "
			                 "y = 0: a grid point is at y = %g", b + 1, low);
	}
	free(y);
	shcap_sht_free(sht);
	return st;
}

/* The text attribute name of /mesh, n words separated by single spaces (one body: the
 * whole text), word b parsed into spec[b] by parse; a refusal names the attribute (and
 * the body, among several). */
static int text_attr(shcap_h5 *f, const char *name,
                     int (*parse)(const char *, struct shcap_mesh_spec *),
                     int n, struct shcap_mesh_spec *spec)
{
	char *text = NULL, *w, *sp, msg[300];
	int st = shcap_h5_get_string(f, "/mesh", name, &text), b, words = 1;

	for (w = text; !st && n > 1 && *w; w++)
		words += *w == ' ';
	if (!st && words != n)
		st = shcap_error(SHCAP_EFORMAT, "/mesh attribute %s has %d words, expected %d "
		                 "(one per body, separated by single spaces)", name, words, n);
	for (b = 0, w = text; !st && b < n; b++, w = sp + 1) {
		sp = n > 1 ? strchr(w, ' ') : NULL;
		if (sp)
			*sp = 0;
		else
			sp = w + strlen(w) - 1;
		if (!parse(w, &spec[b]))
			continue;
		snprintf(msg, sizeof msg, "%s", shcap_errmsg());
		if (n == 1)
			st = shcap_error(SHCAP_EFORMAT, "/mesh attribute %s: %s", name, msg);
		else
			st = shcap_error(SHCAP_EFORMAT, "/mesh attribute %s, body %d: %s", name,
			                 b + 1, msg);
	}
	free(text);
	return st;
}

/* The sizes every /mesh states, checked against one another. */
struct sizes {
	int p, u, q, nbody;
};

static int read_sizes(shcap_h5 *f, struct sizes *z)
{
	int q, nlat, nlon, nlatf, nlonf, nc, p, u, st;

	z->nbody = 1;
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
	    (st = expect("ncoef", nc, (long)(p + 1) * (p + 1), p)))
		return st;
	/* files older than several bodies hold one */
	if (shcap_h5_has_attr(f, "/mesh", "bodies") &&
	    (st = get_int(f, "bodies", 1, SHCAP_MESH_BODIES_MAX, &z->nbody)))
		return st;
	z->p = p, z->u = u, z->q = q;
	return 0;
}

/* Centres and radii of the n bodies: /mesh/centre and /mesh/body_radius, whose first
 * body must be the one /mesh@radius and @height describe; for a file without them
 * (one body) the centre (0, height, 0). */
static int read_centres(shcap_h5 *f, int n, double radius, double height, double *c,
                        double *r)
{
	size_t d2[2] = { (size_t)n, 3 }, d1 = (size_t)n;
	int st;

	if (n == 1 && !shcap_h5_has(f, "/mesh/centre") && !shcap_h5_has(f, "/mesh/body_radius")) {
		c[0] = c[2] = 0, c[1] = height, r[0] = radius;
		return 0;
	}
	if ((st = read_doubles(f, "/mesh/centre", 2, d2, c, 3 * d1)) ||
	    (st = read_doubles(f, "/mesh/body_radius", 1, &d1, r, d1)))
		return st;
	if (r[0] != radius || c[1] != height)
		return shcap_error(SHCAP_EFORMAT, "/mesh radius %g and height %g are not body 1's "
		                   "(radius %g, centre y %g)", radius, height, r[0], c[1]);
	return 0;
}

/* Every body's parameters (shape, axis, reference, centre, radius), each checked as
 * shcap-mesh checks what it builds, into m->body. */
static int read_bodies(shcap_h5 *f, shcap_mesh *m)
{
	int n = m->nbody, b, st;
	struct shcap_mesh_spec *spec = malloc(n * sizeof *spec);
	double *c = malloc(4 * (size_t)n * sizeof *c), *r = c + 3 * n, radius, height;

	if (!spec || !c) {
		st = shcap_error(SHCAP_ENOMEM, "no memory for %d bodies", n);
		goto done;
	}
	if ((st = shcap_h5_get_double(f, "/mesh", "radius", &radius)) ||
	    (st = shcap_h5_get_double(f, "/mesh", "height", &height)))
		goto done;
	if (!(isfinite(radius) && radius > 0) || !isfinite(height)) {
		st = shcap_error(SHCAP_EFORMAT, "/mesh radius %g or height %g out of range",
		                 radius, height);
		goto done;
	}
	if ((st = read_centres(f, n, radius, height, c, r)))
		goto done;
	for (b = 0; b < n; b++) {
		shcap_mesh_spec_default(&spec[b]);
		spec[b].p = m->p, spec[b].u = m->u, spec[b].radius = r[b];
		/* files older than the axis have every pole along z */
		spec[b].axis = 2;
		if (!(r[b] > 0)) {
			st = shcap_error(SHCAP_EFORMAT, "/mesh/body_radius: body %d has radius %g",
			                 b + 1, r[b]);
			goto done;
		}
	}
	if ((st = text_attr(f, "shape", shcap_mesh_parse_shape, n, spec)) ||
	    (st = text_attr(f, "reference_shape", shcap_mesh_parse_reference, n, spec)) ||
	    (shcap_h5_has_attr(f, "/mesh", "axis") &&
	     (st = text_attr(f, "axis", shcap_mesh_parse_axis, n, spec))))
		goto done;
	/* what shcap-mesh refuses to build, no reader takes: a capsule through the wall */
	for (b = 0; b < n && !st; b++)
		if (!(st = check_body(&spec[b], c + 3 * b, b, n, SHCAP_EFORMAT)))
			body_of_spec(&spec[b], c + 3 * b, &m->body[b]);
done:
	free(spec);
	free(c);
	return st;
}

int shcap_mesh_read(shcap_h5 *f, shcap_mesh **out)
{
	struct sizes z;
	shcap_mesh *m = NULL;
	size_t d2[2], dl, dlf, nx;
	int st;

	*out = NULL;
	if (!shcap_h5_has(f, "/mesh"))
		return shcap_error(SHCAP_EFORMAT, "no group /mesh");
	if ((st = read_sizes(f, &z)) || (st = mesh_alloc(z.p, z.u, z.nbody, &m)) ||
	    (st = read_bodies(f, m)))
		goto done;
	one_body_fields(m);
	d2[0] = 3 * (size_t)m->nbody, d2[1] = m->ncoef, dl = m->nlat, dlf = m->nlat_fine;
	nx = d2[0] * d2[1];
	if ((st = read_doubles(f, "/mesh/position", 2, d2, m->x0, nx)) ||
	    (st = read_doubles(f, "/mesh/reference", 2, d2, m->ref, nx)) ||
	    (st = read_doubles(f, "/mesh/cos_theta", 1, &dl, m->cos_theta, dl)) ||
	    (st = read_doubles(f, "/mesh/weights", 1, &dl, m->weights, dl)) ||
	    (st = read_doubles(f, "/mesh/cos_theta_fine", 1, &dlf, m->cos_theta_fine, dlf)) ||
	    (st = read_doubles(f, "/mesh/weights_fine", 1, &dlf, m->weights_fine, dlf)) ||
	    (st = same_grid("cos_theta", m->cos_theta, m->weights, z.p)) ||
	    (st = same_grid("cos_theta_fine", m->cos_theta_fine, m->weights_fine, z.q)) ||
	    (st = above_wall(m)) || (st = apart(m, SHCAP_EFORMAT)))
		goto done;
done:
	if (st) {
		shcap_mesh_free(m);
		return st;
	}
	*out = m;
	return 0;
}
