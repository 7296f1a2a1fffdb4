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
 *   craft encode FILE ENC     every attribute of FILE rewritten in place in encoding ENC
 *                             (nullpad, spacepad, utf8, vlen, array, int-float, bool,
 *                             narrow: below), as h5py and other writers store them
 *   craft pair IN OUT DX,DY,DZ [swap] [GAP]   the run (or mesh) IN of one body as a run
 *                             of two (shcap(5)): body 2 is body 1 translated by
 *                             (DX, DY, DZ), its positions and reference shifted in the
 *                             degree-0 coefficients, its velocities equal, in /state and
 *                             the estimate's companions; /mesh of two bodies through
 *                             shcap_mesh_write. swap: the translated body first. GAP:
 *                             /state/gap = GAP and /state/gap_pair = (1, 2) at every state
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

/* ---- craft pair: a run of two bodies, one the other translated ---- */

/* The 3 ncoef coefficients at c translated by d: Y_00 = 1/sqrt(4 pi). */
static void translate(double *c, size_t ncoef, const double d[3])
{
	for (int k = 0; k < 3; k++)
		c[k * ncoef] += d[k] * sqrt(4 * M_PI);
}

/* Rows [n][3][nc] of one body into [n][6][nc]: the body and its translate by d (d NULL:
 * the same rows twice, velocities), the translate first when swap. */
static void pair_rows(const double *one, size_t n, size_t nc, const double *d, int swap,
                      double *two)
{
	for (size_t i = 0; i < n; i++) {
		double *a = two + 6 * nc * i, *b = a + 3 * nc;
		memcpy(a, one + 3 * nc * i, 3 * nc * sizeof *a);
		memcpy(b, one + 3 * nc * i, 3 * nc * sizeof *b);
		if (d)
			translate(swap ? a : b, nc, d);
	}
}

/* Dataset path of g (a series [n][3][nc]) replaced by its pair, units kept. */
static int pair_dataset(shcap_h5 *f, shcap_h5 *g, const char *path, const double *d, int swap)
{
	size_t dims[SHCAP_H5_MAXRANK];
	char *units = NULL;
	double *one = NULL, *two = NULL;
	int rank, st;

	if ((st = shcap_h5_shape(f, path, &rank, dims)))
		return st;
	if (rank != 3 || dims[1] != 3)
		return shcap_error(SHCAP_EFORMAT, "%s is not a series of one body", path);
	if (!(one = malloc(3 * dims[0] * dims[2] * sizeof *one)) ||
	    !(two = malloc(6 * dims[0] * dims[2] * sizeof *two)))
		st = shcap_error(SHCAP_ENOMEM, "no memory for %s", path);
	if (!st && !(st = shcap_h5_read_doubles(f, path, 3, dims, one)) &&
	    !(st = shcap_h5_get_string(f, path, "units", &units))) {
		pair_rows(one, dims[0], dims[2], d, swap, two);
		dims[1] = 6;
		st = shcap_h5_write_doubles(g, path, 3, dims, two, units);
	}
	free(units), free(one), free(two);
	return st;
}

/* /state/gap [n] = gap and /state/gap_pair [n][2] = (1, 2) as 32-bit integers (lib/state
 * streams doubles; a reader takes either, and a real run of the tests gives the
 * doubles). */
static int pair_gap(shcap_h5 *g, size_t n, double gap)
{
	double *v = malloc(n * sizeof *v);
	int *pairs = malloc(2 * n * sizeof *pairs), st = 0;
	hsize_t hd[2] = { n, 2 };
	hid_t sp = -1, ds = -1;

	if (!v || !pairs)
		st = shcap_error(SHCAP_ENOMEM, "no memory for the gaps");
	for (size_t i = 0; !st && i < n; i++)
		v[i] = gap, pairs[2 * i] = 1, pairs[2 * i + 1] = 2;
	if (!st)
		st = shcap_h5_write_doubles(g, "/state/gap", 1, &n, v, "a");
	if (!st && ((sp = H5Screate_simple(2, hd, NULL)) < 0 ||
	            (ds = H5Dcreate2(shcap_h5_id(g), "/state/gap_pair", H5T_STD_I32LE, sp,
	                             H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
	            H5Dwrite(ds, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, pairs) < 0))
		st = shcap_error(SHCAP_EIO, "cannot write /state/gap_pair");
	if (ds >= 0)
		H5Dclose(ds);
	if (sp >= 0)
		H5Sclose(sp);
	free(v), free(pairs);
	return st;
}

/* The mesh m of one body as a mesh of two: the second m translated by d (positions,
 * reference, centre), the translate first when swap. */
static int pair_mesh(shcap_mesh *m, const double *d, int swap)
{
	const size_t nc = 3 * m->ncoef;
	struct shcap_mesh_body one = { 0 }, *body = malloc(2 * sizeof *body);
	double *x0 = malloc(2 * nc * sizeof *x0), *ref = malloc(2 * nc * sizeof *ref);

	if (!body || !x0 || !ref) {
		free(body), free(x0), free(ref);
		return shcap_error(SHCAP_ENOMEM, "no memory for two bodies");
	}
	if (m->nbody >= 1 && m->body)
		one = m->body[0];
	else { /* a reader of one body: its fields */
		one.radius = m->radius;
		one.centre[1] = m->height;
		one.shape = m->shape;
		memcpy(one.axes, m->axes, sizeof one.axes);
		one.axis = m->axis;
		one.reference = m->reference;
		memcpy(one.ref_axes, m->ref_axes, sizeof one.ref_axes);
	}
	pair_rows(m->x0, 1, m->ncoef, d, swap, x0);
	pair_rows(m->ref, 1, m->ncoef, d, swap, ref);
	body[0] = body[1] = one;
	for (int k = 0; k < 3; k++)
		body[swap ? 0 : 1].centre[k] += d[k];
	free(m->x0), free(m->ref), free(m->body);
	m->x0 = x0, m->ref = ref, m->body = body, m->nbody = 2;
	/* the one-body fields are body 1's */
	m->height = body[0].centre[1];
	return 0;
}

static int pair(const char *in, const char *out, const char *offset, int swap,
                const char *gaptext)
{
	static const char *groups[] = { "/scene", "/run", "/state", "/estimate" };
	static const char *series2[] = { "/state/x", "/state/u", "/estimate/space/x",
	                                 "/estimate/space/u", "/estimate/time/x" };
	double d[3], gap = 0;
	char *end, *hist = NULL;
	shcap_h5 *f, *g;
	shcap_mesh *m;
	size_t n;
	int st = 0;

	if (sscanf(offset, "%lf,%lf,%lf", &d[0], &d[1], &d[2]) != 3)
		return fail(offset, 0);
	if (gaptext && (gap = strtod(gaptext, &end), *end || !isfinite(gap)))
		return fail(gaptext, 0);
	if ((st = shcap_h5_open(in, &f)) || (st = shcap_mesh_read(f, &m)))
		return fail(in, st);
	if ((st = pair_mesh(m, d, swap)) || (st = shcap_h5_create(out, &g)) ||
	    (st = shcap_mesh_write(m, g)))
		return fail(out, st);
	for (size_t i = 0; i < sizeof groups / sizeof groups[0] && !st; i++)
		if (shcap_h5_has(f, groups[i]))
			st = shcap_h5_copy(f, groups[i], g);
	for (size_t i = 0; i < sizeof series2 / sizeof series2[0] && !st; i++)
		if (shcap_h5_has(f, series2[i]))
			st = pair_dataset(f, g, series2[i], strstr(series2[i], "/x") ? d : NULL, swap);
	if (!st && gaptext && !(st = shcap_h5_series_length(f, "/state/t", &n)))
		st = pair_gap(g, n, gap);
	if (!st && shcap_h5_has_attr(f, "/", "history") &&
	    !(st = shcap_h5_get_string(f, "/", "history", &hist)))
		st = shcap_h5_set_string(g, "/", "history", hist);
	free(hist);
	if (st || (st = shcap_h5_commit(g)))
		return fail(out, st);
	shcap_h5_close(f);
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

/* ---- craft encode FILE ENC: the attributes of FILE as other writers store them ----
 *
 * Every attribute of every object of FILE (a file shcap wrote: fixed NUL-terminated
 * ASCII strings, 64-bit integers and doubles) is rewritten in place, same name and
 * value, in the encoding ENC:
 *   nullpad    strings fixed-length NULLPAD ASCII filling their size, no NUL (h5py's
 *              np.bytes_)
 *   spacepad   strings fixed-length SPACEPAD ASCII of 16 bytes, longer ones filling
 *              their size (a Fortran CHARACTER(LEN=16) where the text fits)
 *   utf8       strings fixed-length NULLTERM UTF-8
 *   vlen       strings variable-length UTF-8 (h5py's str)
 *   array      every value an array of one element, strings variable-length UTF-8
 *              (h5py: attrs[name] = [value])
 *   int-float  integers as 64-bit floats (h5py: attrs['degree'] = 8.0)
 *   bool       integers 0 and 1 as h5py's bool (an enum of int8 FALSE, TRUE)
 *   narrow     integers as big-endian int32, doubles as big-endian float64
 * A vector of doubles (/scene@gravity) stays an array of its length, big-endian with
 * narrow. */

enum { MAXATTR = 64, MAXOBJ = 4096 };

struct names {
	size_t n;
	char *v[MAXOBJ];
};

static herr_t add_name(struct names *s, const char *name)
{
	if (s->n == MAXOBJ || !(s->v[s->n] = strdup(name)))
		return -1;
	s->n++;
	return 0;
}

static herr_t link_cb(hid_t g, const char *name, const H5L_info_t *info, void *data)
{
	(void)g, (void)info;
	return add_name(data, name);
}

static herr_t attr_cb(hid_t o, const char *name, const H5A_info_t *info, void *data)
{
	(void)o, (void)info;
	return add_name(data, name);
}

static void free_names(struct names *s)
{
	while (s->n)
		free(s->v[--s->n]);
}

/* An attribute as shcap writes it: a string, a 64-bit integer or a double. */
struct plain {
	H5T_class_t cls;
	char *s;
	long long i;
	double d;
	signed char b; /* the one byte of a bool */
};

static int read_plain(hid_t a, struct plain *p)
{
	hid_t t = H5Aget_type(a), mt = -1;
	size_t n = H5Tget_size(t);
	int bad = t < 0;

	p->s = NULL;
	p->cls = H5Tget_class(t);
	if (p->cls == H5T_STRING && !H5Tis_variable_str(t) && (p->s = calloc(n + 1, 1)) &&
	    (mt = H5Tcopy(H5T_C_S1)) >= 0 && H5Tset_size(mt, n + 1) >= 0)
		bad = H5Aread(a, mt, p->s) < 0;
	else if (p->cls == H5T_INTEGER)
		bad = H5Aread(a, H5T_NATIVE_LLONG, &p->i) < 0;
	else if (p->cls == H5T_FLOAT)
		bad = H5Aread(a, H5T_NATIVE_DOUBLE, &p->d) < 0;
	else
		bad = 1;
	if (mt >= 0)
		H5Tclose(mt);
	if (t >= 0)
		H5Tclose(t);
	return bad ? -1 : 0;
}

/* File type ft, memory type mt and buffer of string p in encoding enc; the padded
 * text (malloc'ed) in *text. */
static int encode_string(const char *enc, const struct plain *p, hid_t *ft, hid_t *mt,
                         const void **buf, char **text)
{
	int var = !strcmp(enc, "vlen") || !strcmp(enc, "array");
	int nullpad = !strcmp(enc, "nullpad"), spacepad = !strcmp(enc, "spacepad");
	size_t len = strlen(p->s), size = len + 1;

	if (nullpad) /* filling the size: no NUL (at least one byte) */
		size = len ? len : 1;
	if (spacepad) /* a Fortran CHARACTER(LEN=16), longer strings filling their size */
		size = len > 16 ? len : 16;
	if ((*ft = H5Tcopy(H5T_C_S1)) < 0 || !(*text = calloc(size + 1, 1)))
		return -1;
	memcpy(*text, p->s, len);
	if (spacepad)
		memset(*text + len, ' ', size - len);
	*buf = var ? (const void *)&p->s : *text;
	if (H5Tset_size(*ft, var ? H5T_VARIABLE : size) < 0 ||
	    ((var || !strcmp(enc, "utf8")) && H5Tset_cset(*ft, H5T_CSET_UTF8) < 0) ||
	    (nullpad && H5Tset_strpad(*ft, H5T_STR_NULLPAD) < 0) ||
	    (spacepad && H5Tset_strpad(*ft, H5T_STR_SPACEPAD) < 0))
		return -1;
	return (*mt = H5Tcopy(*ft)) < 0 ? -1 : 0;
}

/* The same for the number p. */
static int encode_number(const char *enc, struct plain *p, hid_t *ft, hid_t *mt,
                         const void **buf)
{
	int narrow = !strcmp(enc, "narrow");
	signed char no = 0, yes = 1;

	if (p->cls == H5T_FLOAT) {
		*buf = &p->d;
		*ft = H5Tcopy(narrow ? H5T_IEEE_F64BE : H5T_IEEE_F64LE);
		*mt = H5Tcopy(H5T_NATIVE_DOUBLE);
	} else if (!strcmp(enc, "int-float")) {
		p->d = (double)p->i;
		*buf = &p->d;
		*ft = H5Tcopy(H5T_IEEE_F64LE);
		*mt = H5Tcopy(H5T_NATIVE_DOUBLE);
	} else if (!strcmp(enc, "bool") && (p->i == 0 || p->i == 1)) {
		p->b = (signed char)p->i;
		*buf = &p->b;
		if ((*ft = H5Tenum_create(H5T_STD_I8LE)) < 0 ||
		    H5Tenum_insert(*ft, "FALSE", &no) < 0 || H5Tenum_insert(*ft, "TRUE", &yes) < 0)
			return -1;
		*mt = H5Tget_native_type(*ft, H5T_DIR_DEFAULT);
	} else {
		*buf = &p->i;
		*ft = H5Tcopy(narrow ? H5T_STD_I32BE : H5T_STD_I64LE);
		*mt = H5Tcopy(H5T_NATIVE_LLONG);
	}
	return *ft < 0 || *mt < 0 ? -1 : 0;
}

/* A vector attribute of n > 1 doubles: rewritten as an array of n, big-endian with
 * narrow, little-endian otherwise (the other encodings concern scalars). */
static int encode_vector(hid_t o, const char *name, hssize_t n, const char *enc)
{
	hsize_t dim = (hsize_t)n;
	hid_t a = H5Aopen(o, name, H5P_DEFAULT), sp = -1;
	double *v = malloc((size_t)n * sizeof *v);
	int bad = a < 0 || !v || H5Aread(a, H5T_NATIVE_DOUBLE, v) < 0;

	if (a >= 0)
		H5Aclose(a);
	bad = bad || H5Adelete(o, name) < 0 || (sp = H5Screate_simple(1, &dim, NULL)) < 0 ||
	      (a = H5Acreate2(o, name, strcmp(enc, "narrow") ? H5T_IEEE_F64LE : H5T_IEEE_F64BE,
	                      sp, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
	      H5Awrite(a, H5T_NATIVE_DOUBLE, v) < 0 || H5Aclose(a) < 0;
	if (sp >= 0)
		H5Sclose(sp);
	free(v);
	return bad ? -1 : 0;
}

/* The number of elements of attribute name of o, -1 if it cannot be read. */
static hssize_t attr_npoints(hid_t o, const char *name)
{
	hid_t a = H5Aopen(o, name, H5P_DEFAULT), sp = a >= 0 ? H5Aget_space(a) : -1;
	hssize_t n = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;

	if (sp >= 0)
		H5Sclose(sp);
	if (a >= 0)
		H5Aclose(a);
	return n;
}

/* Rewrite attribute name of object o in encoding enc. */
static int encode_attr(hid_t o, const char *name, const char *enc)
{
	hsize_t one = 1;
	hid_t a = H5Aopen(o, name, H5P_DEFAULT), ft = -1, mt = -1, sp = -1;
	struct plain p = { 0 };
	const void *buf = NULL;
	char *padded = NULL;
	hssize_t np = attr_npoints(o, name);
	int bad;

	if (np > 1) {
		if (a >= 0)
			H5Aclose(a);
		return encode_vector(o, name, np, enc);
	}
	bad = a < 0 || read_plain(a, &p) < 0;
	if (a >= 0)
		H5Aclose(a);
	bad = bad ||
	      (p.cls == H5T_STRING ? encode_string(enc, &p, &ft, &mt, &buf, &padded)
	                           : encode_number(enc, &p, &ft, &mt, &buf)) < 0 ||
	      H5Adelete(o, name) < 0 ||
	      (sp = !strcmp(enc, "array") ? H5Screate_simple(1, &one, NULL)
	                                  : H5Screate(H5S_SCALAR)) < 0 ||
	      (a = H5Acreate2(o, name, ft, sp, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
	      H5Awrite(a, mt, buf) < 0 || H5Aclose(a) < 0;
	if (sp >= 0)
		H5Sclose(sp);
	if (ft >= 0)
		H5Tclose(ft);
	if (mt >= 0)
		H5Tclose(mt);
	free(padded);
	free(p.s);
	return bad ? -1 : 0;
}

static int encode(const char *path, const char *enc)
{
	static const char *encs[] = { "nullpad", "spacepad", "utf8", "vlen", "array",
	                              "int-float", "bool", "narrow" };
	static struct names objs, attrs;
	size_t i, k, known = 0;
	hid_t fid, o;
	int bad;

	for (i = 0; i < sizeof encs / sizeof encs[0]; i++)
		known |= !strcmp(enc, encs[i]);
	if (!known)
		return fail(enc, 0);
	if ((fid = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT)) < 0)
		return fail(path, 0);
	bad = add_name(&objs, ".") < 0 ||
	      H5Lvisit(fid, H5_INDEX_NAME, H5_ITER_INC, link_cb, &objs) < 0;
	for (i = 0; !bad && i < objs.n; i++) {
		if ((o = H5Oopen(fid, objs.v[i], H5P_DEFAULT)) < 0) {
			bad = 1;
			break;
		}
		bad = H5Aiterate2(o, H5_INDEX_NAME, H5_ITER_INC, NULL, attr_cb, &attrs) < 0;
		for (k = 0; !bad && k < attrs.n; k++)
			bad = encode_attr(o, attrs.v[k], enc) < 0;
		free_names(&attrs);
		H5Oclose(o);
	}
	free_names(&objs);
	if (H5Fclose(fid) < 0 || bad) {
		fprintf(stderr, "craft: %s: cannot rewrite the attributes as %s\n", path, enc);
		return 1;
	}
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
	if (argc == 4 && !strcmp(argv[1], "encode"))
		return encode(argv[2], argv[3]);
	if (argc >= 5 && argc <= 7 && !strcmp(argv[1], "pair")) {
		int swap = argc > 5 && !strcmp(argv[5], "swap");
		const char *gap = argc > 5 + swap ? argv[5 + swap] : NULL;
		if (argc > 6 + swap)
			return fail(argv[argc - 1], 0);
		return pair(argv[2], argv[3], argv[4], swap, gap);
	}
	if (argc == 4 && !strcmp(argv[1], "series") &&
	    (!strcmp(argv[3], "extra") || !strcmp(argv[3], "short")))
		return series(argv[2], argv[3]);
	fprintf(stderr, "usage: craft wall|wall-surface IN OUT H |\n"
	                "       craft attr|attr-int|attr-string IN OUT OBJ NAME V |\n"
	                "       craft attr-delete IN OUT OBJ NAME | craft series OUT extra|short |\n"
	                "       craft encode FILE ENC | craft pair IN OUT DX,DY,DZ [swap] [GAP]\n");
	return 2;
}
