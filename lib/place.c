/* Placing several bodies: a table line parsed, random sequential addition (place.h). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_rng.h>

#include "mesh.h"
#include "place.h"
#include "sht.h"
#include "status.h"

#define LINE_MAX_FIELDS 8

/* A finite number that is the whole of s. */
static int number(const char *s, double *v)
{
	char *e;

	errno = 0;
	*v = strtod(s, &e);
	return e != s && !*e && !errno && isfinite(*v);
}

/* Split s in place at blanks into at most max fields (one more means too many). */
static int fields(char *s, char **f, int max)
{
	int n = 0;

	char *save = NULL;

	for (char *t = strtok_r(s, " \t\r\n", &save); t && n <= max;
	     t = strtok_r(NULL, " \t\r\n", &save))
		f[n++] = t;
	return n;
}

/* The parser's refusal of field name, named. */
static int field_error(const char *name)
{
	char msg[300];

	snprintf(msg, sizeof msg, "%s", shcap_errmsg());
	return shcap_error(SHCAP_EINVAL, "%s: %s", name, msg);
}

int shcap_place_parse_line(const char *line, const struct shcap_mesh_spec *def,
                           struct shcap_mesh_spec *spec, double *centre, int *used)
{
	char buf[1024], *f[LINE_MAX_FIELDS + 1], *hash;
	int n, k;

	*used = 0;
	if (strlen(line) >= sizeof buf)
		return shcap_error(SHCAP_EINVAL, "line longer than %zu characters", sizeof buf - 1);
	strcpy(buf, line);
	if ((hash = strchr(buf, '#')))
		*hash = 0;
	if (!(n = fields(buf, f, 7)))
		return 0;
	if (n < 5 || n > 7)
		return shcap_error(SHCAP_EINVAL, "expected x y z radius shape [axis [reference]], "
		                   "got %d field%s", n, n == 1 ? "" : "s");
	*spec = *def;
	for (k = 0; k < 3; k++)
		if (!number(f[k], &centre[k]))
			return shcap_error(SHCAP_EINVAL, "centre %c: expected a number, got '%s'",
			                   "xyz"[k], f[k]);
	if (!number(f[3], &spec->radius) || !(spec->radius > 0))
		return shcap_error(SHCAP_EINVAL, "radius: expected a positive number, got '%s'",
		                   f[3]);
	if (shcap_mesh_parse_shape(f[4], spec))
		return field_error("shape");
	if (n > 5 && strcmp(f[5], "-") && shcap_mesh_parse_axis(f[5], spec))
		return field_error("axis");
	if (n > 6 && strcmp(f[6], "-") && shcap_mesh_parse_reference(f[6], spec))
		return field_error("reference");
	spec->height = centre[1];
	*used = 1;
	return 0;
}

/* What random placement keeps: the body's coefficients about a reference centre c0
 * (not for spheres, whose gaps are exact), its bounding radius, and the bodies
 * placed so far. */
struct placing {
	const struct shcap_mesh_spec *spec;
	int sphere;
	double bound, c0[3], min_gap;
	size_t nb;          /* 3 ncoef */
	double *x0, *x;     /* nb at c0; nb per body placed */
	double *centre;
};

/* Coefficients of the body at c: those at c0 with the mean moved (Y_00 = 1/sqrt(4 pi)). */
static void shifted(const struct placing *w, const double *c, double *x)
{
	size_t nc = w->nb / 3;
	int k;

	memcpy(x, w->x0, w->nb * sizeof *x);
	for (k = 0; k < 3; k++)
		x[k * nc] += (c[k] - w->c0[k]) * sqrt(4 * M_PI);
}

/* Whether a body centred at c is at least min_gap (and more than 0) from the wall and
 * from the k bodies placed; *st a failure of the gap computation. */
static int fits(struct placing *w, const double *c, int k, int *st)
{
	struct shcap_mesh_spec s = *w->spec;
	double low, d, g;
	int j;

	s.height = c[1];
	low = shcap_mesh_lowest(&s);
	if (!(low >= w->min_gap && low > 0))
		return 0;
	if (!w->sphere)
		shifted(w, c, w->x + k * w->nb);
	for (j = 0; j < k; j++) {
		const double *cj = w->centre + 3 * j;
		d = sqrt((c[0] - cj[0]) * (c[0] - cj[0]) + (c[1] - cj[1]) * (c[1] - cj[1]) +
		         (c[2] - cj[2]) * (c[2] - cj[2]));
		if (d - 2 * w->bound > w->min_gap)
			continue;
		if (w->sphere)
			g = d - 2 * w->spec->radius;
		else if ((*st = shcap_mesh_gap(s.p, w->x + j * w->nb, w->x + k * w->nb, &g)))
			return 0;
		if (!(g >= w->min_gap && g > 0))
			return 0;
	}
	return 1;
}

/* The body at c0, clear of the wall, for its coefficients and bounding radius. */
static int template(struct placing *w, int n)
{
	shcap_mesh *m;
	int st, k;

	w->sphere = w->spec->shape == SHCAP_MESH_SPHERE;
	w->c0[0] = w->c0[2] = 0;
	w->c0[1] = 1e3;
	if ((st = shcap_mesh_build_bodies(1, w->spec, w->c0, &m)))
		return st;
	/* the half extents of a sphere, an ellipsoid or an rbc about its centre: the
	 * largest is the radius of the smallest sphere about the centre that holds it */
	for (w->bound = 0, k = 0; k < 3; k++)
		w->bound = fmax(w->bound, m->body[0].axes[k]);
	w->nb = 3 * m->ncoef;
	if (!w->sphere) {
		w->x0 = malloc((size_t)(n + 1) * w->nb * sizeof *w->x0);
		if (!w->x0) {
			shcap_mesh_free(m);
			return shcap_error(SHCAP_ENOMEM, "no memory for %d bodies", n);
		}
		memcpy(w->x0, m->x0, w->nb * sizeof *w->x0);
		w->x = w->x0 + w->nb;
	}
	shcap_mesh_free(m);
	return 0;
}

int shcap_place_random(int n, const struct shcap_mesh_spec *spec, const double *region,
                       unsigned long seed, double min_gap, double *centre)
{
	struct placing w = { spec, 0, 0, { 0 }, min_gap, 0, NULL, NULL, centre };
	gsl_rng *rng = NULL;
	int k, t, i, st = 0;

	if (n < 1 || n > SHCAP_MESH_BODIES_MAX)
		return shcap_error(SHCAP_EINVAL, "%d bodies: expected 1 to %d", n,
		                   SHCAP_MESH_BODIES_MAX);
	for (i = 0; i < 3; i++)
		if (!(isfinite(region[2 * i]) && isfinite(region[2 * i + 1]) &&
		      region[2 * i] <= region[2 * i + 1]))
			return shcap_error(SHCAP_EINVAL, "region: %c from %g to %g is not a range",
			                   "xyz"[i], region[2 * i], region[2 * i + 1]);
	if (!(isfinite(min_gap) && min_gap >= 0))
		return shcap_error(SHCAP_EINVAL, "minimum gap %g is not >= 0", min_gap);
	if ((st = template(&w, n)))
		goto done;
	if (!(rng = gsl_rng_alloc(gsl_rng_mt19937))) {
		st = shcap_error(SHCAP_ENOMEM, "no memory for a random number generator");
		goto done;
	}
	gsl_rng_set(rng, seed);
	for (k = 0; k < n && !st; k++) {
		double *c = centre + 3 * k;
		for (t = 0; t < SHCAP_PLACE_TRIES; t++) {
			for (i = 0; i < 3; i++)
				c[i] = region[2 * i] + (region[2 * i + 1] - region[2 * i]) *
				       gsl_rng_uniform(rng);
			if (fits(&w, c, k, &st) || st)
				break;
		}
		if (!st && t == SHCAP_PLACE_TRIES)
			st = shcap_error(SHCAP_EINVAL, "cannot place body %d of %d in the region "
			                 "with every gap >= %g a: %d tries failed", k + 1, n,
			                 min_gap, SHCAP_PLACE_TRIES);
	}
done:
	gsl_rng_free(rng);
	free(w.x0);
	return st;
}
