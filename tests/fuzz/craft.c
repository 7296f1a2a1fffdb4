/* craft: hostile shcap files made from good ones, for the shell tests of faults and
 * absurd input (tests/t0600-faults.sh, tests/t0610-absurd.sh). Not installed.
 *
 *   craft wall IN OUT H       the mesh of IN moved to centre height H (attribute and
 *                             surface both): the files shcap-mesh refuses to write
 *   craft wall-surface IN OUT H   only the surface moved, /mesh@height left as it was
 *   craft series OUT extra    OUT.partial as a run killed between its appends leaves
 *                             it: /state/x, /state/u and /state/h one row longer than
 *                             /state/t (a copy of their last row)
 *   craft attr IN OUT OBJ NAME V  IN copied with the number attribute OBJ@NAME set to V
 *                             (nan and inf allowed): a scene or moments out of range
 *   craft attr-int IN OUT OBJ NAME V     the same with an integer attribute
 *   craft attr-string IN OUT OBJ NAME S  the same with a string attribute (a number
 *                             given as text: the wrong kind)
 *   craft attr-delete IN OUT OBJ NAME    IN copied without attribute OBJ@NAME
 *   craft series OUT short    /state/x and /state/u one row shorter than /state/t and
 *                             /state/h (a damaged file; the resume realigns on the
 *                             shortest series)
 * Exit 0, or 1 with a message. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <hdf5.h>

#include "h5io.h"
#include "mesh.h"
#include "status.h"

static int fail(const char *what, int st)
{
	fprintf(stderr, "craft: %s: %s\n", what, st ? shcap_errmsg() : "bad arguments");
	return 1;
}

/* The y coefficient of Y_00 holds the height: y = c_00 Y_00 + ..., Y_00 = 1/sqrt(4 pi). */
static void shift_y(shcap_mesh *m, double *coef, double dh)
{
	coef[m->ncoef] += dh * sqrt(4 * M_PI);
}

static int wall(const char *in, const char *out, double h, int surface_only)
{
	shcap_h5 *f, *g;
	shcap_mesh *m;
	int st;

	if ((st = shcap_h5_open(in, &f)) || (st = shcap_mesh_read(f, &m)))
		return fail(in, st);
	shcap_h5_close(f);
	shift_y(m, m->x0, h - m->height);
	if (!surface_only) {
		shift_y(m, m->ref, h - m->height);
		m->height = h;
	}
	if ((st = shcap_h5_create(out, &g)) || (st = shcap_mesh_write(m, g)) ||
	    (st = shcap_h5_commit(g)))
		return fail(out, st);
	shcap_mesh_free(m);
	return 0;
}

static int series(const char *out, const char *how)
{
	const char *grow[] = { "/state/x", "/state/u", "/state/h" };
	size_t n, len, rowlen[] = { 0, 0, 1 }, dims[SHCAP_H5_MAXRANK];
	shcap_h5 *f;
	double *row;
	int rank, st, i;

	if ((st = shcap_h5_reopen_partial(out, &f)) || (st = shcap_h5_shape(f, "/state/x", &rank, dims)))
		return fail(out, st);
	rowlen[0] = rowlen[1] = dims[1] * dims[2];
	if (!(row = malloc(rowlen[0] * sizeof *row)))
		return fail("memory", 0);
	if ((st = shcap_h5_series_length(f, "/state/t", &n)) || n == 0)
		return fail(out, st);
	for (i = 0; i < 3 && !st; i++) {
		if (!strcmp(how, "extra")) {
			if (!(st = shcap_h5_series_read_row(f, grow[i], n - 1, row, rowlen[i])))
				st = shcap_h5_series_append(f, grow[i], row, rowlen[i]);
		} else if (i < 2) {
			if (!(st = shcap_h5_series_length(f, grow[i], &len)))
				st = shcap_h5_series_truncate(f, grow[i], len - 1);
		}
	}
	free(row);
	if (st || (st = shcap_h5_close_keep(f)))
		return fail(out, st);
	return 0;
}

/* Set (double, int, string) or delete OBJ@NAME in g. */
static int set_attr(shcap_h5 *g, const char *kind, const char *obj, const char *name,
                    const char *value)
{
	if (!strcmp(kind, "attr"))
		return shcap_h5_set_double(g, obj, name, strtod(value, NULL), NULL);
	if (!strcmp(kind, "attr-int"))
		return shcap_h5_set_int(g, obj, name, strtol(value, NULL, 10), NULL);
	if (!strcmp(kind, "attr-string"))
		return shcap_h5_set_string(g, obj, name, value);
	if (H5Adelete_by_name(shcap_h5_id(g), obj, name, H5P_DEFAULT) < 0)
		return shcap_error(SHCAP_EFORMAT, "cannot delete %s@%s", obj, name);
	return 0;
}

static int attr(const char *kind, const char *in, const char *out, const char *obj,
                const char *name, const char *value)
{
	static const char *groups[] = { "/mesh", "/scene", "/state", "/run", "/moments", "/lag" };
	shcap_h5 *f, *g;
	char *hist = NULL;
	int st = 0;

	if ((st = shcap_h5_open(in, &f)) || (st = shcap_h5_create(out, &g)))
		return fail(in, st);
	for (size_t i = 0; i < sizeof groups / sizeof groups[0] && !st; i++)
		if (shcap_h5_has(f, groups[i]))
			st = shcap_h5_copy(f, groups[i], g);
	if (!st && shcap_h5_has_attr(f, "/", "history") &&
	    !(st = shcap_h5_get_string(f, "/", "history", &hist)))
		st = shcap_h5_set_string(g, "/", "history", hist);
	free(hist);
	if (st || (st = set_attr(g, kind, obj, name, value)) || (st = shcap_h5_commit(g)))
		return fail(out, st);
	shcap_h5_close(f);
	return 0;
}

int main(int argc, char **argv)
{
	char *end;
	double h;

	H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
	if (argc == 5 && (!strcmp(argv[1], "wall") || !strcmp(argv[1], "wall-surface"))) {
		h = strtod(argv[4], &end);
		if (*end || !isfinite(h))
			return fail(argv[4], 0);
		return wall(argv[2], argv[3], h, !strcmp(argv[1], "wall-surface"));
	}
	if (argc == 7 && (!strcmp(argv[1], "attr") || !strcmp(argv[1], "attr-int") ||
	                  !strcmp(argv[1], "attr-string")))
		return attr(argv[1], argv[2], argv[3], argv[4], argv[5], argv[6]);
	if (argc == 6 && !strcmp(argv[1], "attr-delete"))
		return attr(argv[1], argv[2], argv[3], argv[4], argv[5], NULL);
	if (argc == 4 && !strcmp(argv[1], "series") &&
	    (!strcmp(argv[3], "extra") || !strcmp(argv[3], "short")))
		return series(argv[2], argv[3]);
	fprintf(stderr, "usage: craft wall|wall-surface IN OUT H |\n"
	                "       craft attr|attr-int|attr-string IN OUT OBJ NAME V |\n"
	                "       craft attr-delete IN OUT OBJ NAME | craft series OUT extra|short\n");
	return 2;
}
