/* Meshes of several bodies: each body's coefficients are those of the same body built
 * alone at its centre, bit for bit; /mesh of N bodies reads back exactly what was
 * written, and resized keeps every body; one body on the y axis is written without
 * any of the new objects; every inconsistency in a stored /mesh of N bodies is refused
 * with a message naming it (and the body, numbered from 1). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <hdf5.h>

#include "h5io.h"
#include "mesh.h"
#include "sht.h"
#include "status.h"
#include "tap.h"

static char dir[64];

static int has_msg(const char *want)
{
	int r = strstr(shcap_errmsg(), want) != NULL;
	if (!r)
		printf("#   message '%s', expected to contain '%s'\n", shcap_errmsg(), want);
	return r;
}

static const char *path(const char *name)
{
	static char p[4][128];
	static int k;
	snprintf(p[k % 4], 128, "%s/%s", dir, name);
	return p[k++ % 4];
}

/* Three bodies of degree 8: a sphere, an ellipsoid on axis x and an rbc stress-free as
 * it is, all clear of the wall and of one another. */
#define NB 3
static const double centres[3 * NB] = { 0, 2, 0, 4, 3, 0.5, -4, 1.5, 2 };

static void three_specs(struct shcap_mesh_spec *s)
{
	int b;

	for (b = 0; b < NB; b++) {
		shcap_mesh_spec_default(&s[b]);
		s[b].p = 8;
	}
	shcap_mesh_parse_shape("ellipsoid:1.2,0.9,1", &s[1]);
	shcap_mesh_parse_axis("x", &s[1]);
	shcap_mesh_parse_reference("spheroid:1.1,0.7", &s[1]);
	shcap_mesh_parse_shape("rbc", &s[2]);
	shcap_mesh_parse_reference("initial", &s[2]);
	s[2].radius = 1.1;
}

static int same_doubles(const double *a, const double *b, size_t n)
{
	return !memcmp(a, b, n * sizeof *a);
}

static int same_body(const struct shcap_mesh_body *a, const struct shcap_mesh_body *b)
{
	return a->radius == b->radius && !memcmp(a->centre, b->centre, sizeof a->centre) &&
	       a->shape == b->shape && !memcmp(a->axes, b->axes, sizeof a->axes) &&
	       a->axis == b->axis && a->reference == b->reference &&
	       !memcmp(a->ref_axes, b->ref_axes, sizeof a->ref_axes);
}

static void test_build(void)
{
	struct shcap_mesh_spec s[NB];
	shcap_mesh *m, *one;
	size_t nb;
	int b, same;

	three_specs(s);
	if (!ok(!shcap_mesh_build_bodies(NB, s, centres, &m), "build three bodies"))
		return;
	nb = 3 * m->ncoef;
	ok(m->nbody == NB && m->radius == 1 && m->height == 2 && m->shape == SHCAP_MESH_SPHERE,
	   "three bodies: the one-body fields are body 1's");
	for (b = 0; b < NB; b++) {
		if (shcap_mesh_build_bodies(1, &s[b], centres + 3 * b, &one)) {
			ok(0, "body %d alone: %s", b + 1, shcap_errmsg());
			continue;
		}
		same = same_doubles(m->x0 + b * nb, one->x0, nb) &&
		       same_doubles(m->ref + b * nb, one->ref, nb) && same_body(&m->body[b],
		       &one->body[0]);
		ok(same, "body %d: coefficients, reference and parameters those of the body "
		   "built alone at its centre, bit for bit", b + 1);
		/* Y_00 = 1/sqrt(4 pi): the mean of each coordinate is the centre for these
		 * shapes, symmetric about it */
		for (int c = 0; c < 3; c++)
			ok_abs(m->x0[b * nb + c * m->ncoef] / sqrt(4 * M_PI), centres[3 * b + c],
			       1e-14, "body %d: mean %c is the centre's", b + 1, "xyz"[c]);
		shcap_mesh_free(one);
	}
	ok(m->body[1].axis == 0 && m->body[2].axis == 1 && m->body[0].axis == 2,
	   "axes: x as asked, the rbc's default y, the sphere's default z");
	shcap_mesh_free(m);

	/* body 1 on the y axis: the one-body build of shcap_mesh_build, bit for bit */
	if (!shcap_mesh_build(&s[0], &one) && !shcap_mesh_build_bodies(NB, s, centres, &m)) {
		ok(same_doubles(one->x0, m->x0, 3 * one->ncoef) &&
		   same_doubles(one->ref, m->ref, 3 * one->ncoef) && one->nbody == 1 &&
		   one->body[0].centre[0] == 0 && one->body[0].centre[1] == 2 &&
		   one->body[0].centre[2] == 0, "one body: body[0] filled, centre (0, H, 0); "
		   "coefficients those of body 1 of three");
		shcap_mesh_free(m);
	}
	shcap_mesh_free(one);

	{
		struct shcap_mesh_spec t[NB];
		double c[3 * NB];
		memcpy(t, s, sizeof t);
		memcpy(c, centres, sizeof c);
		c[3 * 2 + 1] = 0.4; /* the rbc lying flat reaches 0.455 below its centre */
		ok(shcap_mesh_build_bodies(NB, t, c, &m) == SHCAP_EINVAL && !m &&
		   has_msg("body 3: the capsule cuts the wall y = 0"),
		   "a body through the wall refused, naming it: 'body 3: the capsule cuts "
		   "the wall'");
		t[1].p = 9;
		ok(shcap_mesh_build_bodies(NB, t, centres, &m) == SHCAP_EINVAL &&
		   has_msg("body 2: degree 9 and factor 2 are not body 1's (8, 2)"),
		   "bodies of different degrees refused");
		ok(shcap_mesh_build_bodies(0, t, centres, &m) == SHCAP_EINVAL &&
		   has_msg("0 bodies: expected 1 to 1024"), "no body refused");
		{
			/* two unit spheres 1.75 apart: the exact gap -0.25 */
			double cs[6] = { 0, 2, 0, 1.75, 2, 0 };
			t[1] = t[0];
			ok(shcap_mesh_build_bodies(2, t, cs, &m) == SHCAP_EINVAL && !m &&
			   has_msg("bodies 1 and 2 overlap (gap -0.25 a)"), "overlapping spheres "
			   "refused: 'bodies 1 and 2 overlap (gap -0.25 a)'");
			cs[3] = 2;
			ok(shcap_mesh_build_bodies(2, t, cs, &m) == SHCAP_EINVAL &&
			   has_msg("bodies 1 and 2 touch (gap 0 a)"), "touching spheres refused");
			cs[3] = 2.001;
			ok(!shcap_mesh_build_bodies(2, t, cs, &m), "spheres 0.001 apart built");
			shcap_mesh_free(m);
		}
		memcpy(t, s, sizeof t);
		c[3 * 2 + 1] = 1.5, c[3 * 1 + 2] = NAN;
		ok(shcap_mesh_build_bodies(NB, t, c, &m) == SHCAP_EINVAL &&
		   has_msg("body 2: centre (4, 3, nan) is not finite"), "a centre not finite "
		   "refused");
	}
}

/* Write the mesh of n bodies to name; then let edit (may be NULL) spoil it. */
static int write_mesh(const char *name, int n, const struct shcap_mesh_spec *s,
                      const double *c, int (*edit)(shcap_h5 *))
{
	shcap_mesh *m;
	shcap_h5 *f;
	int st;

	if ((st = shcap_mesh_build_bodies(n, s, c, &m)))
		return st;
	if (!(st = shcap_h5_create(path(name), &f))) {
		if ((st = shcap_mesh_write(m, f)) || (edit && (st = edit(f))))
			shcap_h5_abort(f);
		else
			st = shcap_h5_commit(f);
	}
	shcap_mesh_free(m);
	return st;
}

static int read_mesh(const char *name, shcap_mesh **m)
{
	shcap_h5 *f;
	int st;

	*m = NULL;
	if ((st = shcap_h5_open(path(name), &f)))
		return st;
	st = shcap_mesh_read(f, m);
	shcap_h5_close(f);
	return st;
}

static int has_object(const char *name, const char *obj, int attr)
{
	hid_t f = H5Fopen(path(name), H5F_ACC_RDONLY, H5P_DEFAULT);
	int r = 0;

	if (f >= 0) {
		r = attr ? H5Aexists_by_name(f, "/mesh", obj, H5P_DEFAULT) > 0 :
		           H5Lexists(f, obj, H5P_DEFAULT) > 0;
		H5Fclose(f);
	}
	return r;
}

static void test_round_trip(void)
{
	struct shcap_mesh_spec s[NB];
	shcap_mesh *a = NULL, *b = NULL, *r = NULL, *one = NULL;
	size_t nb;
	int k, same, st;

	three_specs(s);
	if ((st = write_mesh("three.h5", NB, s, centres, NULL)) ||
	    (st = read_mesh("three.h5", &b)) || (st = shcap_mesh_build_bodies(NB, s, centres, &a))) {
		ok(0, "write and read three bodies: %s", shcap_errmsg());
		shcap_mesh_free(a);
		return;
	}
	nb = 3 * a->ncoef;
	same = b->nbody == NB && a->p == b->p && a->u == b->u && a->radius == b->radius &&
	       a->height == b->height && a->shape == b->shape;
	for (k = 0; k < NB; k++)
		same = same && same_body(&a->body[k], &b->body[k]);
	ok(same, "three bodies read back: every body's shape, axes, axis, reference, "
	   "centre and radius as written");
	ok(same_doubles(a->x0, b->x0, NB * nb) && same_doubles(a->ref, b->ref, NB * nb),
	   "three bodies read back: coefficients [9][81] bit for bit");
	ok(has_object("three.h5", "bodies", 1) && has_object("three.h5", "/mesh/centre", 0) &&
	   has_object("three.h5", "/mesh/body_radius", 0), "three bodies: /mesh@bodies, "
	   "/mesh/centre and /mesh/body_radius written");

	/* resize: every body truncated, then padded back, exactly */
	if (!shcap_mesh_resize(b, 5, &r)) {
		shcap_mesh_free(b);
		b = NULL;
		if (!shcap_mesh_resize(r, 8, &b)) {
			double big = 0;
			for (k = 0; k < NB; k++)
				same = same && same_body(&a->body[k], &r->body[k]);
			ok(r->nbody == NB && same, "resize to p = 5: the three bodies kept");
			/* the sphere, the ellipsoid and the rbc (degree 5) survive p = 5 exactly */
			for (size_t i = 0; i < NB * nb; i++)
				big = fmax(big, fabs(a->x0[i] - b->x0[i]));
			/* the rbc's coefficients above degree 5 are round-off, 1e-14 */
			ok_abs(big, 0, 1e-13, "resize 8 -> 5 -> 8: every body's coefficients kept "
			       "(all have degree <= 5)");
		}
	}
	shcap_mesh_free(r);
	shcap_mesh_free(a);
	shcap_mesh_free(b);

	/* one body on the y axis: today's layout; off it: the layout of several */
	write_mesh("one.h5", 1, s, centres, NULL);
	ok(!has_object("one.h5", "bodies", 1) && !has_object("one.h5", "/mesh/centre", 0) &&
	   !has_object("one.h5", "/mesh/body_radius", 0), "one body at (0, H, 0): no "
	   "/mesh@bodies, /mesh/centre nor /mesh/body_radius (the older layout)");
	{
		double c[3] = { 1.5, 2, -0.5 };
		write_mesh("one-off.h5", 1, s, c, NULL);
		st = read_mesh("one-off.h5", &one);
		ok(!st && has_object("one-off.h5", "/mesh/centre", 0) && one->nbody == 1 &&
		   !memcmp(one->body[0].centre, c, sizeof c), "one body off the y axis: "
		   "written with its centre, read back at (1.5, 2, -0.5)");
		shcap_mesh_free(one);
	}
}

/* ---- hostile files of three bodies ---- */
static int edit_bodies0(shcap_h5 *f) { return shcap_h5_set_int(f, "/mesh", "bodies", 0, NULL); }
static int edit_bodies4(shcap_h5 *f) { return shcap_h5_set_int(f, "/mesh", "bodies", 4, NULL); }
static int edit_bodies2(shcap_h5 *f) { return shcap_h5_set_int(f, "/mesh", "bodies", 2, NULL); }
static int edit_words(shcap_h5 *f)
{
	return shcap_h5_set_string(f, "/mesh", "shape", "sphere rbc");
}
static int edit_spaces(shcap_h5 *f)
{
	return shcap_h5_set_string(f, "/mesh", "reference_shape", "sphere  initial");
}
static int edit_axis(shcap_h5 *f) { return shcap_h5_set_string(f, "/mesh", "axis", "z x w"); }
static int edit_centre(shcap_h5 *f)
{
	double c[3 * NB];
	size_t d[2] = { NB, 3 };
	memcpy(c, centres, sizeof c);
	c[3 * 1 + 1] = 0.5; /* the ellipsoid reaches 0.9 below its centre */
	return shcap_h5_write_doubles(f, "/mesh/centre", 2, d, c, "a");
}
static int edit_centre_shape(shcap_h5 *f)
{
	size_t d[2] = { NB, 2 };
	return shcap_h5_write_doubles(f, "/mesh/centre", 2, d, centres, "a");
}
static int edit_radius(shcap_h5 *f)
{
	double r[NB] = { 1, 1, -1 };
	size_t d = NB;
	return shcap_h5_write_doubles(f, "/mesh/body_radius", 1, &d, r, "a");
}
static int edit_radius_attr(shcap_h5 *f)
{
	return shcap_h5_set_double(f, "/mesh", "radius", 0.9, "a");
}
static int edit_position(shcap_h5 *f)
{
	static double v[3 * 81];
	size_t d[2] = { 3, 81 };
	return shcap_h5_write_doubles(f, "/mesh/position", 2, d, v, "a");
}
static int edit_no_centre(shcap_h5 *f) { return shcap_h5_remove(f, "/mesh/centre"); }
/* the surface of body 3 moved through the wall, its stated centre left alone */
static int edit_sunk(shcap_h5 *f)
{
	static double v[3 * NB * 81];
	size_t d[2] = { 3 * NB, 81 };
	int st = shcap_h5_read_doubles(f, "/mesh/position", 2, d, v);
	v[(3 * 2 + 1) * 81] -= 1.5 * sqrt(4 * M_PI);
	return st ? st : shcap_h5_write_doubles(f, "/mesh/position", 2, d, v, "a");
}

/* body 2's surface moved onto body 1 (x mean 4 -> 0.5), its stated centre left alone */
static int edit_overlap(shcap_h5 *f)
{
	static double v[3 * NB * 81];
	size_t d[2] = { 3 * NB, 81 };
	int st = shcap_h5_read_doubles(f, "/mesh/position", 2, d, v);
	v[3 * 81] -= 3.5 * sqrt(4 * M_PI);
	return st ? st : shcap_h5_write_doubles(f, "/mesh/position", 2, d, v, "a");
}

static void refused(int (*edit)(shcap_h5 *), const char *msg, const char *what)
{
	struct shcap_mesh_spec s[NB];
	shcap_mesh *b = NULL;
	int st;

	three_specs(s);
	st = write_mesh("bad.h5", NB, s, centres, edit);
	if (!st)
		st = read_mesh("bad.h5", &b);
	ok(st == SHCAP_EFORMAT && !b && has_msg(msg), "%s: '%s'", what, msg);
	shcap_mesh_free(b);
}

static void test_format(void)
{
	refused(edit_bodies0, "/mesh attribute bodies = 0 outside 1..1024", "bodies 0");
	refused(edit_bodies4, "dataset /mesh/centre has shape 3x3, expected 4x3",
	        "bodies 4 with three bodies' data");
	refused(edit_bodies2, "dataset /mesh/centre has shape 3x3, expected 2x3",
	        "bodies 2 with three bodies' data");
	refused(edit_words, "/mesh attribute shape has 2 words, expected 3 (one per body",
	        "two shapes for three bodies");
	refused(edit_spaces, "/mesh attribute reference_shape, body 2: expected sphere or "
	        "initial or spheroid:A,C with A, C > 0, got ''", "two spaces between words");
	refused(edit_axis, "/mesh attribute axis, body 3: expected x, y or z, got 'w'",
	        "a bad axis word");
	refused(edit_centre, "/mesh: body 2: the capsule cuts the wall y = 0",
	        "a centre that puts body 2 through the wall");
	refused(edit_centre_shape, "dataset /mesh/centre has shape 3x2, expected 3x3",
	        "centre of two coordinates");
	refused(edit_radius, "/mesh/body_radius: body 3 has radius -1", "a negative radius");
	refused(edit_radius_attr, "/mesh radius 0.9 and height 2 are not body 1's",
	        "/mesh@radius not body 1's");
	refused(edit_position, "dataset /mesh/position has shape 3x81, expected 9x81",
	        "one body's coefficients for three");
	refused(edit_no_centre, "/mesh/centre", "no /mesh/centre with three bodies");
	refused(edit_sunk, "/mesh/position: body 3 cuts the wall y = 0", "body 3's surface "
	        "through the wall");
	refused(edit_overlap, "/mesh: bodies 1 and 2 overlap (gap -", "bodies 1 and 2 "
	        "overlapping");
}

int main(void)
{
	char cmd[128];

	snprintf(dir, sizeof dir, "/tmp/t-mesh-bodies.XXXXXX");
	if (!mkdtemp(dir)) {
		perror("mkdtemp");
		return 1;
	}
	test_build();
	test_round_trip();
	test_format();
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", dir);
	return done_testing();
}
