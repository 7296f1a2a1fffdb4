/* Copying an object (a group with all it holds, or a dataset) from one HDF5 file to
 * another through memory: groups with their creation properties, datasets with their
 * type, shape, maximum shape and creation properties (chunks, filters, fill value), and
 * every attribute.
 *
 * Why not H5Ocopy, which does all of this in one call: HDF5 1.10.8 crashes in it
 * (SIGSEGV in H5T_close_real under H5O_copy_header_map) when the destination's disk
 * fills during the copy. Here every step is one checked read or write, so a full disk
 * is a message ("file write failed: No space left on device") and the caller removes
 * its partial file. Datasets move in blocks of at most COPY_SLAB bytes, so a long run's
 * states are not all held at once.
 *
 * What is refused, with a message, rather than copied wrongly: links other than hard
 * links, named datatypes, references (they would point into the source file), external
 * and virtual storage (they would write outside the output file), datasets that declare
 * far more data than they store, and nesting deeper than COPY_DEPTH (a file whose group
 * holds a hard link to its parent). */
#include <stdlib.h>
#include <string.h>

#include <hdf5.h>

#include "h5copy-internal.h"
#include "h5err-internal.h"
#include "status.h"

#define COPY_SLAB ((size_t)8 << 20)
#define COPY_RATIO 1000.0               /* compression beyond that is not data */
#define COPY_FREE ((double)(64 << 20))  /* what may be declared beyond it anyway */
#define COPY_DEPTH 32
#define NAME_MAX_LEN 256

/* Where the copy is: the path asked for, and how many groups down from it. */
struct walk {
	const char *top;
	int depth;
};

static int copy_object(hid_t from, const char *name, hid_t to, hid_t lcpl,
                       const char *where, struct walk w);

/* ---- attributes ---- */

/* 1 when values of type t hold memory that H5Dvlen_reclaim must free. */
static int has_vlen(hid_t t)
{
	return H5Tdetect_class(t, H5T_VLEN) > 0 || H5Tis_variable_str(t) > 0;
}

/* 0 when values of type t can be copied as bytes into another file. */
static int check_type(hid_t t, const char *what)
{
	htri_t ref = H5Tdetect_class(t, H5T_REFERENCE);

	if (ref < 0)
		return shcap_h5_error(SHCAP_EFORMAT, "cannot read the type of %s", what);
	if (ref > 0)
		return shcap_error(SHCAP_EFORMAT, "cannot copy %s: it holds references", what);
	return 0;
}

static int copy_attr(hid_t a, hid_t to, const char *where)
{
	char name[NAME_MAX_LEN], what[2 * NAME_MAX_LEN + 16];
	hid_t t = -1, sp = -1, b = -1;
	hssize_t np;
	void *buf = NULL;
	int st = 0, vlen = 0;

	if (H5Aget_name(a, sizeof name, name) >= (ssize_t)sizeof name)
		return shcap_error(SHCAP_EFORMAT, "%s: attribute name too long", where);
	snprintf(what, sizeof what, "attribute %s of %s", name, where);
	if ((t = H5Aget_type(a)) < 0 || (sp = H5Aget_space(a)) < 0 ||
	    (np = H5Sget_select_npoints(sp)) < 0) {
		st = shcap_h5_error(SHCAP_EFORMAT, "cannot read %s", what);
		goto done;
	}
	if ((st = check_type(t, what)))
		goto done;
	vlen = has_vlen(t);
	if (!(buf = calloc((size_t)np + 1, H5Tget_size(t)))) {
		st = shcap_error(SHCAP_ENOMEM, "out of memory for %s", what);
		goto done;
	}
	if (np > 0 && H5Aread(a, t, buf) < 0) {
		st = shcap_h5_error(SHCAP_EFORMAT, "cannot read %s", what);
		vlen = 0; /* nothing was read, nothing to reclaim */
		goto done;
	}
	if ((b = H5Acreate2(to, name, t, sp, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
	    (np > 0 && H5Awrite(b, t, buf) < 0))
		st = shcap_h5_error(SHCAP_EIO, "cannot copy %s", what);
done:
	if (buf && vlen && np > 0)
		H5Dvlen_reclaim(t, sp, H5P_DEFAULT, buf);
	free(buf);
	if (b >= 0)
		H5Aclose(b);
	if (sp >= 0)
		H5Sclose(sp);
	if (t >= 0)
		H5Tclose(t);
	return st;
}

struct attr_walk {
	hid_t to;
	const char *where;
	int st;
};

static herr_t copy_attr_cb(hid_t from, const char *name, const H5A_info_t *info, void *data)
{
	struct attr_walk *w = data;
	hid_t a = H5Aopen(from, name, H5P_DEFAULT);

	(void)info;
	if (a < 0)
		w->st = shcap_h5_error(SHCAP_EFORMAT, "cannot read attribute %s of %s", name,
		                       w->where);
	else
		w->st = copy_attr(a, w->to, w->where);
	if (a >= 0)
		H5Aclose(a);
	return w->st ? 1 : 0;
}

/* H5Aiterate2 rather than H5Oget_info: its signature is the same in HDF5 1.8 to 1.14. */
static int copy_attrs(hid_t from, hid_t to, const char *where)
{
	struct attr_walk w = {to, where, 0};
	hsize_t idx = 0;

	if (H5Aiterate2(from, H5_INDEX_NAME, H5_ITER_INC, &idx, copy_attr_cb, &w) < 0 && !w.st)
		w.st = shcap_h5_error(SHCAP_EFORMAT, "cannot read the attributes of %s", where);
	return w.st;
}

/* ---- datasets ---- */

/* 0 when dataset storage described by dcpl lies inside its file. */
static int check_storage(hid_t dcpl, const char *where)
{
	H5D_layout_t layout = H5Pget_layout(dcpl);
	int ext = H5Pget_external_count(dcpl);

	if (layout < 0 || ext < 0)
		return shcap_h5_error(SHCAP_EFORMAT, "cannot read the storage of %s", where);
	if (layout == H5D_VIRTUAL || ext > 0)
		return shcap_error(SHCAP_EFORMAT, "cannot copy %s: its data is outside the file",
		                   where);
	return 0;
}

/* The block start[], count[] (all of a scalar: rank 0) from ds to out through buf. */
static int copy_block(hid_t ds, hid_t out, hid_t t, hid_t sp, int rank, const hsize_t *start,
                      const hsize_t *count, void *buf, const char *where)
{
	hid_t mem = -1;
	int st = 0, read = 0;

	if ((mem = rank ? H5Screate_simple(rank, count, NULL) : H5Screate(H5S_SCALAR)) < 0 ||
	    (rank && H5Sselect_hyperslab(sp, H5S_SELECT_SET, start, NULL, count, NULL) < 0)) {
		st = shcap_h5_error(SHCAP_EIO, "cannot select part of %s", where);
		goto done;
	}
	if (H5Dread(ds, t, mem, sp, H5P_DEFAULT, buf) < 0) {
		st = shcap_h5_error(SHCAP_EFORMAT, "cannot read %s", where);
		goto done;
	}
	read = 1;
	if (H5Dwrite(out, t, mem, sp, H5P_DEFAULT, buf) < 0)
		st = shcap_h5_error(SHCAP_EIO, "cannot copy %s", where);
done:
	if (read && has_vlen(t))
		H5Dvlen_reclaim(t, mem, H5P_DEFAULT, buf);
	if (mem >= 0)
		H5Sclose(mem);
	return st;
}

/* All of ds's data into out (same type and shape) in blocks of at most COPY_SLAB bytes:
 * whole trailing dimensions from dimension k on, k the first whose trailing block fits,
 * and a run along dimension k, for every index of the dimensions before k. */
static int copy_data(hid_t ds, hid_t out, hid_t t, hid_t sp, const char *where)
{
	hsize_t dims[H5S_MAX_RANK], start[H5S_MAX_RANK] = { 0 }, count[H5S_MAX_RANK], run;
	size_t inner = H5Tget_size(t);
	int rank = H5Sget_simple_extent_ndims(sp), k, i, st = 0;
	void *buf;

	if (rank < 0 || H5Sget_simple_extent_dims(sp, dims, NULL) < 0 || !inner)
		return shcap_h5_error(SHCAP_EFORMAT, "cannot read the shape of %s", where);
	if (H5Sget_simple_extent_type(sp) == H5S_NULL || H5Sget_simple_extent_npoints(sp) == 0)
		return 0;
	if (inner > COPY_SLAB)
		return shcap_error(SHCAP_EFORMAT, "cannot copy %s: elements of %zu bytes", where,
		                   inner);
	for (k = rank - 1; k > 0 && dims[k] <= COPY_SLAB / inner; k--)
		inner *= dims[k];
	/* now dims[k+1..] * size = inner <= COPY_SLAB; a run of dimension k fits with them */
	run = rank ? (dims[k] < COPY_SLAB / inner ? dims[k] : COPY_SLAB / inner) : 1;
	for (i = 0; i < rank; i++)
		count[i] = i < k ? 1 : dims[i];
	if (!(buf = calloc(run, inner)))
		return shcap_error(SHCAP_ENOMEM, "out of memory copying %s", where);
	for (;;) {
		if (rank == 0) {
			st = copy_block(ds, out, t, sp, 0, start, count, buf, where);
			break;
		}
		for (start[k] = 0; start[k] < dims[k] && !st; start[k] += run) {
			count[k] = dims[k] - start[k] < run ? dims[k] - start[k] : run;
			st = copy_block(ds, out, t, sp, rank, start, count, buf, where);
		}
		for (i = k - 1; i >= 0 && ++start[i] == dims[i]; i--)
			start[i] = 0; /* the next index of the dimensions before k */
		if (st || i < 0)
			break;
	}
	free(buf);
	return st;
}

/* 0 when the data ds declares is stored in the file, up to compression: a damaged or
 * hostile file can declare terabytes of never-written chunks, which a copy would write
 * out in full. */
static int check_declared(hid_t ds, hid_t t, hid_t sp, const char *where)
{
	hssize_t np = H5Sget_simple_extent_npoints(sp);
	double declared = (double)(np > 0 ? np : 0) * H5Tget_size(t);
	double stored = (double)H5Dget_storage_size(ds);

	if (declared > COPY_RATIO * stored + COPY_FREE)
		return shcap_error(SHCAP_EFORMAT, "cannot copy %s: it declares %.3g bytes but "
		                   "stores %.3g", where, declared, stored);
	return 0;
}

static int copy_dataset(hid_t from, const char *name, hid_t to, hid_t lcpl,
                        const char *where)
{
	hid_t ds = -1, t = -1, sp = -1, dcpl = -1, out = -1;
	int st;

	if ((ds = H5Dopen2(from, name, H5P_DEFAULT)) < 0 || (t = H5Dget_type(ds)) < 0 ||
	    (sp = H5Dget_space(ds)) < 0 || (dcpl = H5Dget_create_plist(ds)) < 0) {
		st = shcap_h5_error(SHCAP_EFORMAT, "cannot open %s", where);
		goto done;
	}
	if ((st = check_type(t, where)) || (st = check_storage(dcpl, where)) ||
	    (st = check_declared(ds, t, sp, where)))
		goto done;
	if ((out = H5Dcreate2(to, name, t, sp, lcpl, dcpl, H5P_DEFAULT)) < 0) {
		st = shcap_h5_error(SHCAP_EIO, "cannot copy %s", where);
		goto done;
	}
	if (!(st = copy_data(ds, out, t, sp, where)))
		st = copy_attrs(ds, out, where);
done:
	if (out >= 0)
		H5Dclose(out);
	if (dcpl >= 0)
		H5Pclose(dcpl);
	if (sp >= 0)
		H5Sclose(sp);
	if (t >= 0)
		H5Tclose(t);
	if (ds >= 0)
		H5Dclose(ds);
	return st;
}

/* ---- groups ---- */

/* Link i of group g (by name order), a hard link, copied into out. */
static int copy_member(hid_t g, hsize_t i, hid_t out, const char *where, struct walk w)
{
	char name[NAME_MAX_LEN], path[NAME_MAX_LEN * 2];
	H5L_info_t li;
	ssize_t len;

	len = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, name, sizeof name,
	                         H5P_DEFAULT);
	if (len < 0)
		return shcap_h5_error(SHCAP_EFORMAT, "cannot list %s", where);
	if (len >= (ssize_t)sizeof name)
		return shcap_error(SHCAP_EFORMAT, "%s: a member's name is too long", where);
	snprintf(path, sizeof path, "%s/%s", strcmp(where, "/") ? where : "", name);
	if (H5Lget_info(g, name, &li, H5P_DEFAULT) < 0)
		return shcap_h5_error(SHCAP_EFORMAT, "cannot read link %s", path);
	if (li.type != H5L_TYPE_HARD)
		return shcap_error(SHCAP_EFORMAT, "cannot copy %s: not a hard link", path);
	w.depth++;
	return copy_object(g, name, out, H5P_DEFAULT, path, w);
}

static int copy_group(hid_t from, const char *name, hid_t to, hid_t lcpl,
                      const char *where, struct walk w)
{
	hid_t g = -1, gcpl = -1, out = -1;
	H5G_info_t info;
	hsize_t i;
	int st = 0;

	if ((g = H5Gopen2(from, name, H5P_DEFAULT)) < 0 || (gcpl = H5Gget_create_plist(g)) < 0 ||
	    H5Gget_info(g, &info) < 0) {
		st = shcap_h5_error(SHCAP_EFORMAT, "cannot open %s", where);
		goto done;
	}
	if ((out = H5Gcreate2(to, name, lcpl, gcpl, H5P_DEFAULT)) < 0) {
		st = shcap_h5_error(SHCAP_EIO, "cannot copy %s", where);
		goto done;
	}
	for (i = 0; i < info.nlinks && !st; i++)
		st = copy_member(g, i, out, where, w);
	if (!st)
		st = copy_attrs(g, out, where);
done:
	if (out >= 0)
		H5Gclose(out);
	if (gcpl >= 0)
		H5Pclose(gcpl);
	if (g >= 0)
		H5Gclose(g);
	return st;
}

/* Object name under from (a group or a dataset) to the same name under to. */
static int copy_object(hid_t from, const char *name, hid_t to, hid_t lcpl,
                       const char *where, struct walk w)
{
	H5I_type_t type;
	hid_t id;

	if (w.depth > COPY_DEPTH)
		return shcap_error(SHCAP_EFORMAT, "cannot copy %s: groups nested deeper than %d "
		                   "(does a group hold a link to its parent?)", w.top, COPY_DEPTH);
	if ((id = H5Oopen(from, name, H5P_DEFAULT)) < 0)
		return shcap_h5_error(SHCAP_EFORMAT, "cannot open %s", where);
	type = H5Iget_type(id);
	H5Oclose(id);
	if (type == H5I_GROUP)
		return copy_group(from, name, to, lcpl, where, w);
	if (type == H5I_DATASET)
		return copy_dataset(from, name, to, lcpl, where);
	return shcap_error(SHCAP_EFORMAT, "cannot copy %s: neither a group nor a dataset",
	                   where);
}

int shcap_h5_copy_object(hid_t src, const char *path, hid_t dst, hid_t lcpl)
{
	struct walk w = {path, 0};

	return copy_object(src, path, dst, lcpl, path, w);
}
