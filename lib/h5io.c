/* shcap files: HDF5 through paths or file images, temporary-then-rename writes,
 * checked helpers for datasets, attributes and time series. API and conventions: h5io.h;
 * layout: shcap(5). Every HDF5 call is checked; handles are released at one done:. */
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <hdf5.h>
#include <hdf5_hl.h>

#include "h5io.h"
#include "h5copy-internal.h"
#include "h5err-internal.h"
#include "status.h"

#ifndef SHCAP_VERSION
#define SHCAP_VERSION "unknown"
#endif

enum { MODE_READ, MODE_WRITE, MODE_STDOUT };

struct shcap_h5 {
	hid_t fid;
	int mode;
	int reopened; /* MODE_WRITE from reopen_partial: abort keeps tmp (older data) */
	char *path;   /* final name, or "-" */
	char *tmp;    /* MODE_WRITE: path.partial */
};

/* ---- errors ---- */

static void quiet(void)
{
	H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
}

static void shape_text(char *buf, size_t len, int rank, const hsize_t *d)
{
	size_t k = 0;
	int i;

	if (rank == 0) {
		snprintf(buf, len, "scalar");
		return;
	}
	buf[0] = 0;
	for (i = 0; i < rank && k < len; i++)
		k += snprintf(buf + k, len - k, "%s%llu", i ? "x" : "", (unsigned long long)d[i]);
}

/* ---- opening and closing ---- */

/* HDF5 signature, at offset 0 or a power of two >= 512 (after a user block). */
static const unsigned char signature[8] = { 0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n' };

static int image_is_hdf5(const unsigned char *buf, size_t len)
{
	size_t off;

	for (off = 0; off + 8 <= len; off = off ? 2 * off : 512)
		if (!memcmp(buf + off, signature, 8))
			return 1;
	return 0;
}

static int fd_is_hdf5(int fd, off_t len)
{
	unsigned char buf[8];
	off_t off;

	for (off = 0; off + 8 <= len; off = off ? 2 * off : 512)
		if (pread(fd, buf, 8, off) == 8 && !memcmp(buf, signature, 8))
			return 1;
	return 0;
}

/* Check that path is a regular file that starts like HDF5; flags for open(2). */
static int probe(const char *path, int flags)
{
	struct stat sb;
	int fd = open(path, flags), st = 0;

	if (fd < 0)
		return shcap_error(SHCAP_EIO, "cannot open: %s", strerror(errno));
	if (fstat(fd, &sb) < 0)
		st = shcap_error(SHCAP_EIO, "cannot open: %s", strerror(errno));
	else if (S_ISDIR(sb.st_mode))
		st = shcap_error(SHCAP_EIO, "cannot open: %s", strerror(EISDIR));
	else if (!S_ISREG(sb.st_mode))
		st = shcap_error(SHCAP_EIO, "not a regular file (read a pipe as -)");
	else if (sb.st_size == 0)
		st = shcap_error(SHCAP_EFORMAT, "not an HDF5 file (empty)");
	else if (!fd_is_hdf5(fd, sb.st_size))
		st = shcap_error(SHCAP_EFORMAT, "not an HDF5 file");
	close(fd);
	return st;
}

static hid_t file_access(void)
{
	hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);

	if (fapl < 0)
		return fapl;
	/* STRONG: close everything still open, so commit never renames a file that HDF5
	 * has not finished writing. */
	if (H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG) < 0) {
		H5Pclose(fapl);
		return -1;
	}
#if H5_VERSION_GE(1, 10, 7)
	/* lock when the file system can; do not fail where it cannot (some NFS) */
	if (H5Pset_file_locking(fapl, 1, 1) < 0) {
		H5Pclose(fapl);
		return -1;
	}
#endif
	return fapl;
}

static int new_handle(const char *path, const char *tmp, int mode, shcap_h5 **out)
{
	shcap_h5 *f = calloc(1, sizeof *f);

	if (!f || !(f->path = strdup(path)) || (tmp && !(f->tmp = strdup(tmp)))) {
		if (f)
			free(f->path);
		free(f);
		return shcap_error(SHCAP_ENOMEM, "no memory for a file handle");
	}
	f->fid = -1;
	f->mode = mode;
	*out = f;
	return 0;
}

static void free_handle(shcap_h5 *f)
{
	free(f->path);
	free(f->tmp);
	free(f);
}

static char *partial_name(const char *path)
{
	size_t n = strlen(path);
	char *s = malloc(n + sizeof SHCAP_H5_SUFFIX);

	if (s) {
		memcpy(s, path, n);
		memcpy(s + n, SHCAP_H5_SUFFIX, sizeof SHCAP_H5_SUFFIX);
	}
	return s;
}

static int read_stdin(unsigned char **buf, size_t *len)
{
	size_t cap = 1 << 16, n = 0;
	unsigned char *b = malloc(cap), *nb;
	ssize_t r;

	if (!b)
		return shcap_error(SHCAP_ENOMEM, "no memory for standard input");
	for (;;) {
		if (n == cap) {
			if (!(nb = realloc(b, 2 * cap))) {
				free(b);
				return shcap_error(SHCAP_ENOMEM, "no memory for standard input");
			}
			b = nb, cap *= 2;
		}
		r = read(STDIN_FILENO, b + n, cap - n);
		if (r < 0 && errno == EINTR)
			continue;
		if (r < 0) {
			free(b);
			return shcap_error(SHCAP_EIO, "cannot read: %s", strerror(errno));
		}
		if (r == 0)
			break;
		n += r;
	}
	*buf = b, *len = n;
	return 0;
}

int shcap_h5_open(const char *path, shcap_h5 **out)
{
	unsigned char *img = NULL;
	size_t len = 0;
	hid_t fapl = -1;
	shcap_h5 *f = NULL;
	int st;

	*out = NULL;
	quiet();
	if ((st = new_handle(path, NULL, MODE_READ, &f)))
		return st;
	if (!strcmp(path, "-")) {
		if (isatty(STDIN_FILENO)) {
			st = shcap_error(SHCAP_EIO, "will not read HDF5 from a terminal");
			goto done;
		}
		if ((st = read_stdin(&img, &len)))
			goto done;
		if (!image_is_hdf5(img, len)) {
			st = shcap_error(SHCAP_EFORMAT, "not an HDF5 file%s", len ? "" : " (empty)");
			goto done;
		}
		/* flags 0: HDF5 copies the image (read-only), so ours can go at once */
		f->fid = H5LTopen_file_image(img, len, 0);
	} else {
		if ((st = probe(path, O_RDONLY)))
			goto done;
		if ((fapl = file_access()) < 0) {
			st = shcap_h5_error(SHCAP_EIO, "cannot set up file access");
			goto done;
		}
		/* the reason is HDF5's ("truncated file: eof = ...", "unable to lock file") */
		if ((f->fid = H5Fopen(path, H5F_ACC_RDONLY, fapl)) < 0)
			st = shcap_h5_error(SHCAP_EFORMAT, "cannot read HDF5 file");
	}
	if (f->fid < 0 && !st)
		st = shcap_error(SHCAP_EFORMAT, "cannot read HDF5 data (truncated or damaged)");
done:
	free(img);
	if (fapl >= 0)
		H5Pclose(fapl);
	if (st) {
		shcap_h5_close(f);
		return st;
	}
	*out = f;
	return 0;
}

int shcap_h5_create(const char *path, shcap_h5 **out)
{
	hid_t fapl = -1;
	shcap_h5 *f = NULL;
	char *tmp = NULL;
	struct stat sb;
	int st, fd;

	*out = NULL;
	quiet();
	if (!strcmp(path, "-")) {
		if (isatty(STDOUT_FILENO))
			return shcap_error(SHCAP_EIO, "will not write HDF5 to a terminal "
			                   "(redirect it, or give an output file)");
		if ((st = new_handle(path, NULL, MODE_STDOUT, &f)))
			return st;
		if ((fapl = file_access()) < 0 || H5Pset_fapl_core(fapl, 1 << 20, 0) < 0) {
			st = shcap_h5_error(SHCAP_EIO, "cannot set up an in-memory file");
			goto done;
		}
		/* core driver without backing store: the name never reaches the disk */
		f->fid = H5Fcreate("standard output", H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
		if (f->fid < 0)
			st = shcap_h5_error(SHCAP_EIO, "cannot create an in-memory file");
		goto done;
	}
	if (stat(path, &sb) == 0 && S_ISDIR(sb.st_mode))
		return shcap_error(SHCAP_EIO, "cannot write: %s", strerror(EISDIR));
	if (!(tmp = partial_name(path)))
		return shcap_error(SHCAP_ENOMEM, "no memory for a file name");
	if ((st = new_handle(path, tmp, MODE_WRITE, &f)))
		goto done;
	/* open(2) first, for an errno-worded reason ("Permission denied") */
	if ((fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0666)) < 0) {
		st = shcap_error(SHCAP_EIO, "cannot create %s: %s", tmp, strerror(errno));
		goto done;
	}
	close(fd);
	if ((fapl = file_access()) < 0) {
		st = shcap_h5_error(SHCAP_EIO, "cannot set up file access");
		goto done;
	}
	f->fid = H5Fcreate(tmp, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
	if (f->fid < 0)
		st = shcap_h5_error(SHCAP_EIO, "cannot create HDF5 file %s", tmp);
done:
	free(tmp);
	if (fapl >= 0)
		H5Pclose(fapl);
	if (st) {
		shcap_h5_abort(f);
		return st;
	}
	*out = f;
	return 0;
}

int shcap_h5_reopen_partial(const char *path, shcap_h5 **out)
{
	hid_t fapl = -1;
	shcap_h5 *f = NULL;
	char *tmp = NULL;
	int st;

	*out = NULL;
	quiet();
	if (!strcmp(path, "-"))
		return shcap_error(SHCAP_EINVAL, "standard output cannot be resumed");
	if (!(tmp = partial_name(path)))
		return shcap_error(SHCAP_ENOMEM, "no memory for a file name");
	if ((st = probe(tmp, O_RDWR))) {
		char msg[400];
		snprintf(msg, sizeof msg, "%s", shcap_errmsg());
		st = shcap_error(st, "%s: %s", tmp, msg);
		goto done;
	}
	if ((st = new_handle(path, tmp, MODE_WRITE, &f)))
		goto done;
	f->reopened = 1;
	if ((fapl = file_access()) < 0) {
		st = shcap_h5_error(SHCAP_EIO, "cannot set up file access");
		goto done;
	}
	f->fid = H5Fopen(tmp, H5F_ACC_RDWR, fapl);
	if (f->fid < 0)
		st = shcap_h5_error(SHCAP_EFORMAT, "%s: cannot reopen HDF5 file (damaged?)", tmp);
done:
	free(tmp);
	if (fapl >= 0)
		H5Pclose(fapl);
	if (st) {
		/* never remove a partial file we failed to reopen: it is the user's data */
		if (f) {
			if (f->fid >= 0)
				H5Fclose(f->fid);
			free_handle(f);
		}
		return st;
	}
	*out = f;
	return 0;
}

static int write_all(int fd, const unsigned char *buf, size_t len)
{
	while (len) {
		ssize_t w = write(fd, buf, len);
		if (w < 0 && errno == EINTR)
			continue;
		if (w < 0)
			return shcap_error(SHCAP_EIO, "write error: %s", strerror(errno));
		buf += w, len -= w;
	}
	return 0;
}

static int commit_stdout(shcap_h5 *f)
{
	unsigned char *img = NULL;
	ssize_t len;
	int st = 0;

	/* the image is read from the driver as it stands: metadata must be flushed first */
	if (H5Fflush(f->fid, H5F_SCOPE_GLOBAL) < 0) {
		st = shcap_h5_error(SHCAP_EIO, "cannot flush the in-memory file");
		goto done;
	}
	if ((len = H5Fget_file_image(f->fid, NULL, 0)) < 0) {
		st = shcap_h5_error(SHCAP_EIO, "cannot get the file image");
		goto done;
	}
	if (!(img = malloc(len ? len : 1))) {
		st = shcap_error(SHCAP_ENOMEM, "no memory for a file image of %zd bytes", len);
		goto done;
	}
	if (H5Fget_file_image(f->fid, img, len) != len) {
		st = shcap_h5_error(SHCAP_EIO, "cannot get the file image");
		goto done;
	}
	if (H5Fclose(f->fid) < 0) {
		f->fid = -1;
		st = shcap_h5_error(SHCAP_EIO, "cannot close the in-memory file");
		goto done;
	}
	f->fid = -1;
	/* whatever stdio holds goes first; then the image straight to the descriptor */
	if (fflush(stdout) != 0)
		st = shcap_error(SHCAP_EIO, "write error: %s", strerror(errno));
	else
		st = write_all(STDOUT_FILENO, img, len);
done:
	free(img);
	return st;
}

static int commit_file(shcap_h5 *f)
{
	int fd, st = 0;

	if (H5Fclose(f->fid) < 0) {
		f->fid = -1;
		return shcap_h5_error(SHCAP_EIO, "cannot write %s", f->tmp);
	}
	f->fid = -1;
	/* sync before rename: after a crash the final name holds all of it or nothing */
	if ((fd = open(f->tmp, O_RDONLY)) < 0)
		return shcap_error(SHCAP_EIO, "cannot reopen %s: %s", f->tmp, strerror(errno));
	if (fsync(fd) < 0 && errno != EINVAL && errno != EROFS)
		st = shcap_error(SHCAP_EIO, "cannot sync %s: %s", f->tmp, strerror(errno));
	if (close(fd) < 0 && !st)
		st = shcap_error(SHCAP_EIO, "cannot close %s: %s", f->tmp, strerror(errno));
	if (!st && rename(f->tmp, f->path) < 0)
		st = shcap_error(SHCAP_EIO, "cannot rename %s: %s", f->tmp, strerror(errno));
	return st;
}

int shcap_h5_commit(shcap_h5 *f)
{
	int st;

	if (!f)
		return shcap_error(SHCAP_EINVAL, "no file to commit");
	if (f->mode == MODE_READ) {
		shcap_h5_close(f);
		return shcap_error(SHCAP_EINVAL, "cannot commit a file opened for reading");
	}
	st = f->mode == MODE_STDOUT ? commit_stdout(f) : commit_file(f);
	if (st) {
		shcap_h5_abort(f);
		return st;
	}
	free_handle(f);
	return 0;
}

void shcap_h5_abort(shcap_h5 *f)
{
	if (!f)
		return;
	if (f->fid >= 0)
		H5Fclose(f->fid);
	if (f->mode == MODE_WRITE && f->tmp && !f->reopened)
		unlink(f->tmp);
	free_handle(f);
}

int shcap_h5_close_keep(shcap_h5 *f)
{
	int st = 0;

	if (!f)
		return 0;
	if (f->mode == MODE_STDOUT) {
		shcap_h5_abort(f);
		return shcap_error(SHCAP_EINVAL, "standard output cannot be kept unfinished");
	}
	if (f->fid >= 0 && H5Fclose(f->fid) < 0)
		st = shcap_h5_error(SHCAP_EIO, "cannot close %s", f->tmp ? f->tmp : f->path);
	free_handle(f);
	return st;
}

void shcap_h5_close(shcap_h5 *f)
{
	if (!f)
		return;
	if (f->mode != MODE_READ) {
		shcap_h5_abort(f);
		return;
	}
	if (f->fid >= 0)
		H5Fclose(f->fid);
	free_handle(f);
}

int shcap_h5_flush(shcap_h5 *f)
{
	if (H5Fflush(f->fid, H5F_SCOPE_GLOBAL) < 0)
		return shcap_h5_error(SHCAP_EIO, "cannot flush");
	return 0;
}

hid_t shcap_h5_id(const shcap_h5 *f) { return f->fid; }

const char *shcap_h5_name(const shcap_h5 *f)
{
	if (strcmp(f->path, "-"))
		return f->path;
	return f->mode == MODE_READ ? "standard input" : "standard output";
}

const char *shcap_h5_tmpname(const shcap_h5 *f) { return f->tmp; }

/* ---- objects ---- */

static int writable(const shcap_h5 *f)
{
	if (f->mode == MODE_READ)
		return shcap_error(SHCAP_EINVAL, "file is open for reading only");
	return 0;
}

static int check_path(const char *path)
{
	if (!path || path[0] != '/')
		return shcap_error(SHCAP_EINVAL, "object path '%s' is not absolute",
		                   path ? path : "(null)");
	if (strlen(path) >= 256)
		return shcap_error(SHCAP_EINVAL, "object path too long: %.40s...", path);
	return 0;
}

/* 1 when every link along path exists and ends at an object. H5Lexists must be asked
 * one level at a time: it fails (not "no") when a parent is missing. */
static int exists(hid_t fid, const char *path)
{
	char buf[256];
	size_t i, n = strlen(path);

	if (n >= sizeof buf || path[0] != '/')
		return 0;
	if (n == 1)
		return 1;
	memcpy(buf, path, n + 1);
	for (i = 1; i <= n; i++) {
		if (buf[i] != '/' && buf[i] != 0)
			continue;
		buf[i] = 0;
		if (H5Lexists(fid, buf, H5P_DEFAULT) <= 0)
			return 0;
		if (i < n)
			buf[i] = '/';
	}
	return H5Oexists_by_name(fid, path, H5P_DEFAULT) > 0;
}

int shcap_h5_has(shcap_h5 *f, const char *path)
{
	return !check_path(path) && exists(f->fid, path);
}

enum { ANY = 0, GROUP = H5I_GROUP, DATASET = H5I_DATASET };

static const char *kind_name(int kind)
{
	return kind == GROUP ? "group" : kind == DATASET ? "dataset" : "object";
}

/* Open path as kind (ANY: group or dataset); *id >= 0 on success. */
static int open_obj(shcap_h5 *f, const char *path, int kind, hid_t *id)
{
	H5I_type_t t;
	int st;

	*id = -1;
	if ((st = check_path(path)))
		return st;
	if (!exists(f->fid, path))
		return shcap_error(SHCAP_EFORMAT, "no %s %s", kind_name(kind), path);
	if ((*id = H5Oopen(f->fid, path, H5P_DEFAULT)) < 0)
		return shcap_h5_error(SHCAP_EFORMAT, "cannot open %s", path);
	t = H5Iget_type(*id);
	if ((kind && (int)t != kind) || (t != H5I_GROUP && t != H5I_DATASET)) {
		H5Oclose(*id);
		*id = -1;
		return shcap_error(SHCAP_EFORMAT, "%s is not a %s", path, kind_name(kind));
	}
	return 0;
}

static hid_t intermediate_lcpl(void)
{
	hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);

	if (lcpl >= 0 && H5Pset_create_intermediate_group(lcpl, 1) < 0) {
		H5Pclose(lcpl);
		return -1;
	}
	return lcpl;
}

/* Remove what path names, so that it can be written afresh. */
static int unlink_existing(shcap_h5 *f, const char *path)
{
	if (exists(f->fid, path) && H5Ldelete(f->fid, path, H5P_DEFAULT) < 0)
		return shcap_h5_error(SHCAP_EIO, "cannot replace %s", path);
	return 0;
}

int shcap_h5_remove(shcap_h5 *f, const char *path)
{
	int st;

	if ((st = writable(f)) || (st = check_path(path)))
		return st;
	if (!exists(f->fid, path))
		return 0;
	if (H5Ldelete(f->fid, path, H5P_DEFAULT) < 0)
		return shcap_h5_error(SHCAP_EIO, "cannot remove %s", path);
	return 0;
}

int shcap_h5_mkgroup(shcap_h5 *f, const char *path)
{
	hid_t lcpl = -1, g = -1;
	int st;

	if ((st = writable(f)) || (st = check_path(path)))
		return st;
	if (exists(f->fid, path)) {
		if ((st = open_obj(f, path, GROUP, &g)))
			return st;
		H5Gclose(g);
		return 0;
	}
	if ((lcpl = intermediate_lcpl()) < 0) {
		st = shcap_h5_error(SHCAP_EIO, "cannot create group %s", path);
		goto done;
	}
	if ((g = H5Gcreate2(f->fid, path, lcpl, H5P_DEFAULT, H5P_DEFAULT)) < 0)
		st = shcap_h5_error(SHCAP_EIO, "cannot create group %s", path);
done:
	if (g >= 0)
		H5Gclose(g);
	if (lcpl >= 0)
		H5Pclose(lcpl);
	return st;
}

int shcap_h5_copy(shcap_h5 *src, const char *path, shcap_h5 *dst)
{
	hid_t lcpl = -1, id = -1;
	int st;

	if ((st = writable(dst)) || (st = check_path(path)))
		return st;
	if (!strcmp(path, "/"))
		return shcap_error(SHCAP_EINVAL, "cannot copy the root group");
	if ((st = open_obj(src, path, ANY, &id)))
		return st;
	H5Oclose(id);
	if ((st = unlink_existing(dst, path)))
		return st;
	if ((lcpl = intermediate_lcpl()) < 0 ||
	    (st = shcap_h5_copy_object(src->fid, path, dst->fid, lcpl)))
		st = st ? st : shcap_h5_error(SHCAP_EIO, "cannot copy %s", path);
	if (lcpl >= 0)
		H5Pclose(lcpl);
	return st;
}

/* ---- attributes ---- */

/* Write attribute name on object id (replacing it) from buf of memory type mtype. */
static int attr_write(hid_t id, const char *where, const char *name, hid_t ftype,
                      hid_t mtype, const void *buf)
{
	hid_t sp = -1, a = -1;
	htri_t e;
	int st = 0;

	if ((e = H5Aexists(id, name)) < 0 || (e > 0 && H5Adelete(id, name) < 0)) {
		st = shcap_h5_error(SHCAP_EIO, "cannot replace attribute %s of %s", name, where);
		goto done;
	}
	if ((sp = H5Screate(H5S_SCALAR)) < 0 ||
	    (a = H5Acreate2(id, name, ftype, sp, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
	    H5Awrite(a, mtype, buf) < 0)
		st = shcap_h5_error(SHCAP_EIO, "cannot write attribute %s of %s", name, where);
done:
	if (a >= 0)
		H5Aclose(a);
	if (sp >= 0)
		H5Sclose(sp);
	return st;
}

static int attr_write_string(hid_t id, const char *where, const char *name, const char *s)
{
	hid_t t = H5Tcopy(H5T_C_S1);
	int st;

	/* fixed length, NUL-terminated: h5dump shows it and every reader handles it */
	if (t < 0 || H5Tset_size(t, strlen(s) + 1) < 0 || H5Tset_strpad(t, H5T_STR_NULLTERM) < 0)
		st = shcap_h5_error(SHCAP_EIO, "cannot make a string type for %s", name);
	else
		st = attr_write(id, where, name, t, t, s);
	if (t >= 0)
		H5Tclose(t);
	return st;
}

static int attr_write_units(hid_t id, const char *where, const char *name,
                            const char *units)
{
	char uname[128];

	if (!units)
		return 0;
	if (snprintf(uname, sizeof uname, "%s_units", name) >= (int)sizeof uname)
		return shcap_error(SHCAP_EINVAL, "attribute name too long: %s", name);
	return attr_write_string(id, where, uname, units);
}

static int set_attr(shcap_h5 *f, const char *obj, const char *name, hid_t ftype,
                    hid_t mtype, const void *buf, const char *units)
{
	hid_t id = -1;
	int st;

	if ((st = writable(f)) || (st = open_obj(f, obj, ANY, &id)))
		return st;
	if (!(st = attr_write(id, obj, name, ftype, mtype, buf)))
		st = attr_write_units(id, obj, name, units);
	H5Oclose(id);
	return st;
}

int shcap_h5_set_double(shcap_h5 *f, const char *obj, const char *name, double v,
                        const char *units)
{
	return set_attr(f, obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &v, units);
}

int shcap_h5_set_int(shcap_h5 *f, const char *obj, const char *name, long v,
                     const char *units)
{
	return set_attr(f, obj, name, H5T_STD_I64LE, H5T_NATIVE_LONG, &v, units);
}

int shcap_h5_set_string(shcap_h5 *f, const char *obj, const char *name, const char *s)
{
	hid_t id = -1;
	int st;

	if ((st = writable(f)) || (st = open_obj(f, obj, ANY, &id)))
		return st;
	st = attr_write_string(id, obj, name, s);
	H5Oclose(id);
	return st;
}

int shcap_h5_set_vector(shcap_h5 *f, const char *obj, const char *name, size_t n,
                        const double *v, const char *units)
{
	hsize_t dim = n;
	hid_t id = -1, sp = -1, a = -1;
	htri_t e;
	int st;

	if ((st = writable(f)) || (st = open_obj(f, obj, ANY, &id)))
		return st;
	if ((e = H5Aexists(id, name)) < 0 || (e > 0 && H5Adelete(id, name) < 0))
		st = shcap_h5_error(SHCAP_EIO, "cannot replace attribute %s of %s", name, obj);
	else if ((sp = H5Screate_simple(1, &dim, NULL)) < 0 ||
	         (a = H5Acreate2(id, name, H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
	         H5Awrite(a, H5T_NATIVE_DOUBLE, v) < 0)
		st = shcap_h5_error(SHCAP_EIO, "cannot write attribute %s of %s", name, obj);
	if (a >= 0)
		H5Aclose(a);
	if (sp >= 0)
		H5Sclose(sp);
	if (!st)
		st = attr_write_units(id, obj, name, units);
	H5Oclose(id);
	return st;
}

int shcap_h5_has_attr(shcap_h5 *f, const char *obj, const char *name)
{
	hid_t id = -1;
	htri_t e = 0;

	if (open_obj(f, obj, ANY, &id))
		return 0;
	e = H5Aexists(id, name);
	H5Oclose(id);
	return e > 0;
}

/* ---- reading one value, whatever its encoding ----
 *
 * Files edited or made by other HDF5 writers (h5py above all) store the same value in
 * many encodings, all of which the getters accept: numbers as any integer or floating
 * type (of any size and byte order), strings fixed-length with any padding or
 * variable-length, ASCII or UTF-8; each scalar or an array of one element. One reader
 * does it for attributes and datasets alike (struct value). */

/* An attribute or a dataset that holds one value, named for messages as "attribute
 * law of /scene" or "dataset /scene/law". */
struct value {
	hid_t id;
	int attr;
	char what[300];
};

static herr_t value_read(const struct value *v, hid_t mtype, void *buf)
{
	if (v->attr)
		return H5Aread(v->id, mtype, buf);
	return H5Dread(v->id, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf);
}

static void value_close(struct value *v)
{
	if (v->id >= 0)
		v->attr ? H5Aclose(v->id) : H5Dclose(v->id);
	v->id = -1;
}

/* The value's type (the caller closes it); it must hold exactly one element. */
static int value_type(const struct value *v, hid_t *type)
{
	hid_t sp = v->attr ? H5Aget_space(v->id) : H5Dget_space(v->id);
	hssize_t np = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
	int st = 0;

	*type = -1;
	if (np < 0 || (*type = v->attr ? H5Aget_type(v->id) : H5Dget_type(v->id)) < 0)
		st = shcap_h5_error(SHCAP_EFORMAT, "cannot read %s", v->what);
	else if (np != 1)
		st = shcap_error(SHCAP_EFORMAT, "%s is not a single value", v->what);
	if (sp >= 0)
		H5Sclose(sp);
	if (st && *type >= 0) {
		H5Tclose(*type);
		*type = -1;
	}
	return st;
}

/* Open attribute name of obj as a value; *oid is obj, closed by the caller. */
static int attr_value(shcap_h5 *f, const char *obj, const char *name, hid_t *oid,
                      struct value *v)
{
	htri_t e;
	int st;

	v->id = -1;
	v->attr = 1;
	snprintf(v->what, sizeof v->what, "attribute %s of %s", name, obj);
	if ((st = open_obj(f, obj, ANY, oid)))
		return st;
	if ((e = H5Aexists(*oid, name)) < 0)
		return shcap_h5_error(SHCAP_EFORMAT, "cannot read attributes of %s", obj);
	if (!e)
		return shcap_error(SHCAP_EFORMAT, "%s has no attribute %s", obj, name);
	if ((v->id = H5Aopen(*oid, name, H5P_DEFAULT)) < 0)
		return shcap_h5_error(SHCAP_EFORMAT, "cannot read %s", v->what);
	return 0;
}

/* The bytes of a fixed-length string of n bytes in buf without their padding: up to
 * the first NUL (NULLTERM, NULLPAD; a NULLPAD string that fills its size has none),
 * trailing spaces dropped (SPACEPAD). Terminates buf (n + 1 bytes). */
static void strip_pad(char *buf, size_t n, H5T_str_t pad)
{
	char *nul = memchr(buf, 0, n);

	if (nul)
		n = nul - buf;
	if (pad == H5T_STR_SPACEPAD)
		while (n && buf[n - 1] == ' ')
			n--;
	buf[n] = 0;
}

/* Read the string held by v into *s (malloc'ed). The memory type copies the stored
 * one's character set and padding, so that HDF5 converts nothing: it has no
 * conversion between ASCII and UTF-8, and a NUL-terminated memory type would cut the
 * last character of a string that fills its size. */
static int read_string(const struct value *v, char **s)
{
	hid_t ft = -1, mt = -1;
	H5T_str_t pad = H5T_STR_NULLTERM;
	H5T_cset_t cset;
	char *vs = NULL;
	size_t n = 0;
	htri_t var;
	int st;

	*s = NULL;
	if ((st = value_type(v, &ft)))
		return st;
	if (H5Tget_class(ft) != H5T_STRING) {
		st = shcap_error(SHCAP_EFORMAT, "%s is not a string", v->what);
		goto done;
	}
	if ((var = H5Tis_variable_str(ft)) < 0 || (cset = H5Tget_cset(ft)) < 0 ||
	    (!var && (!(n = H5Tget_size(ft)) || (pad = H5Tget_strpad(ft)) < 0)) ||
	    (mt = H5Tcopy(H5T_C_S1)) < 0 || H5Tset_cset(mt, cset) < 0 ||
	    H5Tset_size(mt, var ? H5T_VARIABLE : n) < 0 || (!var && H5Tset_strpad(mt, pad) < 0)) {
		st = shcap_h5_error(SHCAP_EFORMAT, "cannot read %s", v->what);
		goto done;
	}
	if (var) {
		if (value_read(v, mt, &vs) < 0)
			st = shcap_h5_error(SHCAP_EFORMAT, "cannot read %s", v->what);
		else if (!(*s = strdup(vs ? vs : "")))
			st = shcap_error(SHCAP_ENOMEM, "no memory for %s", v->what);
		H5free_memory(vs); /* one string read with the default allocator */
		goto done;
	}
	if (!(*s = malloc(n + 1)))
		st = shcap_error(SHCAP_ENOMEM, "no memory for %s (%zu bytes)", v->what, n);
	else if (value_read(v, mt, *s) < 0)
		st = shcap_h5_error(SHCAP_EFORMAT, "cannot read %s", v->what);
	else
		strip_pad(*s, n, pad);
	if (st) {
		free(*s);
		*s = NULL;
	}
done:
	if (mt >= 0)
		H5Tclose(mt);
	H5Tclose(ft);
	return st;
}

/* A number read exactly: an integer type into *i (signed) or *u (unsigned, when
 * is_unsigned), a floating type into *d (is_float). */
struct number {
	int is_float, is_unsigned;
	long long i;
	unsigned long long u;
	double d;
};

/* The integer value of an enumeration of integers (h5py's booleans: an enum of int8,
 * FALSE 0 and TRUE 1). HDF5 converts an enum to no other type, so the value is read
 * as stored (in native order) and its base type converted. */
static herr_t read_enum(const struct value *v, hid_t ft, struct number *x)
{
	hid_t mt = H5Tget_native_type(ft, H5T_DIR_DEFAULT), base = mt >= 0 ? H5Tget_super(mt) : -1;
	long long buf[1] = { 0 }; /* room and alignment for the base type and the result */
	herr_t r = -1;

	if (base >= 0 && H5Tget_class(base) == H5T_INTEGER && H5Tget_size(mt) <= sizeof buf) {
		x->is_unsigned = H5Tget_sign(base) == H5T_SGN_NONE;
		if ((r = value_read(v, mt, buf)) >= 0)
			r = H5Tconvert(base, x->is_unsigned ? H5T_NATIVE_ULLONG : H5T_NATIVE_LLONG, 1,
			               buf, NULL, H5P_DEFAULT);
		if (r >= 0 && x->is_unsigned)
			memcpy(&x->u, buf, sizeof x->u);
		else if (r >= 0)
			memcpy(&x->i, buf, sizeof x->i);
	}
	if (base >= 0)
		H5Tclose(base);
	if (mt >= 0)
		H5Tclose(mt);
	return r;
}

/* Read the number held by v: any integer type up to 64 bits, an enumeration of them,
 * any floating type. Integers are read into 64-bit integers of their own signedness:
 * HDF5 converts an integer that does not fit its destination silently to the nearest
 * bound, which would make a huge unsigned count LONG_MAX. */
static int read_number(const struct value *v, struct number *x)
{
	H5T_class_t cls;
	hid_t ft = -1;
	herr_t r;
	int st;

	memset(x, 0, sizeof *x);
	if ((st = value_type(v, &ft)))
		return st;
	cls = H5Tget_class(ft);
	if (cls != H5T_FLOAT && cls != H5T_INTEGER && cls != H5T_ENUM) {
		st = shcap_error(SHCAP_EFORMAT, "%s is not a number", v->what);
	} else if (cls == H5T_INTEGER && H5Tget_precision(ft) > 64) {
		st = shcap_error(SHCAP_EFORMAT, "%s is an integer of more than 64 bits", v->what);
	} else {
		x->is_float = cls == H5T_FLOAT;
		x->is_unsigned = cls == H5T_INTEGER && H5Tget_sign(ft) == H5T_SGN_NONE;
		if (cls == H5T_ENUM)
			r = read_enum(v, ft, x);
		else if (x->is_float)
			r = value_read(v, H5T_NATIVE_DOUBLE, &x->d);
		else if (x->is_unsigned)
			r = value_read(v, H5T_NATIVE_ULLONG, &x->u);
		else
			r = value_read(v, H5T_NATIVE_LLONG, &x->i);
		if (r < 0)
			st = shcap_h5_error(SHCAP_EFORMAT, "cannot read %s", v->what);
	}
	H5Tclose(ft);
	return st;
}

static double number_double(const struct number *x)
{
	if (x->is_float)
		return x->d;
	return x->is_unsigned ? (double)x->u : (double)x->i;
}

/* The number as a long: an integer in range, or a float that is one exactly. */
static int number_long(const struct value *v, const struct number *x, long *l)
{
	/* -(double)LONG_MIN is 2^63 exactly; (double)LONG_MAX would round up to it */
	const double lo = (double)LONG_MIN, hi = -(double)LONG_MIN;
	const char *range = "is outside the range of a long integer";

	if (x->is_float && !(isfinite(x->d) && x->d == floor(x->d)))
		return shcap_error(SHCAP_EFORMAT, "%s = %.17g is not an integer", v->what, x->d);
	if (x->is_float && !(x->d >= lo && x->d < hi))
		return shcap_error(SHCAP_EFORMAT, "%s = %.17g %s", v->what, x->d, range);
	if (!x->is_float && x->is_unsigned && x->u > (unsigned long long)LONG_MAX)
		return shcap_error(SHCAP_EFORMAT, "%s = %llu %s", v->what, x->u, range);
	if (!x->is_float && !x->is_unsigned && (x->i < LONG_MIN || x->i > LONG_MAX))
		return shcap_error(SHCAP_EFORMAT, "%s = %lld %s", v->what, x->i, range);
	*l = x->is_float ? (long)x->d : x->is_unsigned ? (long)x->u : (long)x->i;
	return 0;
}

int shcap_h5_get_double(shcap_h5 *f, const char *obj, const char *name, double *v)
{
	struct value a;
	struct number x;
	hid_t oid = -1;
	int st;

	if (!(st = attr_value(f, obj, name, &oid, &a)) && !(st = read_number(&a, &x)))
		*v = number_double(&x);
	value_close(&a);
	if (oid >= 0)
		H5Oclose(oid);
	return st;
}

int shcap_h5_get_int(shcap_h5 *f, const char *obj, const char *name, long *v)
{
	struct value a;
	struct number x;
	hid_t oid = -1;
	int st;

	if (!(st = attr_value(f, obj, name, &oid, &a)) && !(st = read_number(&a, &x)))
		st = number_long(&a, &x, v);
	value_close(&a);
	if (oid >= 0)
		H5Oclose(oid);
	return st;
}

int shcap_h5_get_vector(shcap_h5 *f, const char *obj, const char *name, size_t n,
                        double *v)
{
	struct value a;
	hid_t oid = -1, sp = -1, ft = -1;
	hssize_t np;
	H5T_class_t cls;
	int st;

	if ((st = attr_value(f, obj, name, &oid, &a)))
		goto done;
	sp = H5Aget_space(a.id);
	np = sp >= 0 ? H5Sget_simple_extent_npoints(sp) : -1;
	ft = H5Aget_type(a.id);
	cls = ft >= 0 ? H5Tget_class(ft) : H5T_NO_CLASS;
	if (np < 0 || ft < 0)
		st = shcap_h5_error(SHCAP_EFORMAT, "cannot read %s", a.what);
	else if (np != (hssize_t)n)
		st = shcap_error(SHCAP_EFORMAT, "%s holds %lld values, not %zu", a.what,
		                 (long long)np, n);
	else if (cls != H5T_FLOAT && (cls != H5T_INTEGER || H5Tget_precision(ft) > 64))
		st = shcap_error(SHCAP_EFORMAT, "%s is not an array of numbers", a.what);
	/* HDF5 converts integers and floats of any size and order to doubles */
	else if (H5Aread(a.id, H5T_NATIVE_DOUBLE, v) < 0)
		st = shcap_h5_error(SHCAP_EFORMAT, "cannot read %s", a.what);
done:
	if (ft >= 0)
		H5Tclose(ft);
	if (sp >= 0)
		H5Sclose(sp);
	value_close(&a);
	if (oid >= 0)
		H5Oclose(oid);
	return st;
}

int shcap_h5_get_string(shcap_h5 *f, const char *obj, const char *name, char **s)
{
	struct value a;
	hid_t oid = -1;
	int st;

	*s = NULL;
	if (!(st = attr_value(f, obj, name, &oid, &a)))
		st = read_string(&a, s);
	value_close(&a);
	if (oid >= 0)
		H5Oclose(oid);
	return st;
}

int shcap_h5_read_string(shcap_h5 *f, const char *path, char **s)
{
	struct value d = { .id = -1, .attr = 0 };
	int st;

	*s = NULL;
	snprintf(d.what, sizeof d.what, "dataset %s", path);
	if (!(st = open_obj(f, path, DATASET, &d.id)))
		st = read_string(&d, s);
	value_close(&d);
	return st;
}

/* ---- datasets ---- */

static int to_hsize(int rank, const size_t *dims, hsize_t *hd)
{
	int i;

	if (rank < 0 || rank > SHCAP_H5_MAXRANK)
		return shcap_error(SHCAP_EINVAL, "rank %d outside 0..%d", rank, SHCAP_H5_MAXRANK);
	for (i = 0; i < rank; i++)
		hd[i] = dims[i];
	return 0;
}

int shcap_h5_write_doubles(shcap_h5 *f, const char *path, int rank, const size_t *dims,
                           const double *data, const char *units)
{
	hid_t sp = -1, ds = -1, lcpl = -1;
	hsize_t hd[SHCAP_H5_MAXRANK];
	int st;

	if ((st = writable(f)) || (st = check_path(path)) || (st = to_hsize(rank, dims, hd)) ||
	    (st = unlink_existing(f, path)))
		return st;
	sp = rank ? H5Screate_simple(rank, hd, NULL) : H5Screate(H5S_SCALAR);
	if (sp < 0 || (lcpl = intermediate_lcpl()) < 0 ||
	    (ds = H5Dcreate2(f->fid, path, H5T_IEEE_F64LE, sp, lcpl, H5P_DEFAULT,
	                     H5P_DEFAULT)) < 0 ||
	    H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
		st = shcap_h5_error(SHCAP_EIO, "cannot write dataset %s", path);
		goto done;
	}
	if (units)
		st = attr_write_string(ds, path, "units", units);
done:
	if (ds >= 0)
		H5Dclose(ds);
	if (lcpl >= 0)
		H5Pclose(lcpl);
	if (sp >= 0)
		H5Sclose(sp);
	return st;
}

/* Open dataset path of doubles; its rank and dims. */
static int dataset_open(shcap_h5 *f, const char *path, hid_t *ds, int *rank, hsize_t *hd)
{
	hid_t t = -1, sp = -1;
	int st = 0;

	if ((st = open_obj(f, path, DATASET, ds)))
		return st;
	if ((t = H5Dget_type(*ds)) < 0 || (sp = H5Dget_space(*ds)) < 0) {
		st = shcap_h5_error(SHCAP_EFORMAT, "cannot read dataset %s", path);
		goto done;
	}
	if (H5Tget_class(t) != H5T_FLOAT) {
		st = shcap_error(SHCAP_EFORMAT, "dataset %s is not floating-point", path);
		goto done;
	}
	if ((*rank = H5Sget_simple_extent_ndims(sp)) < 0 || *rank > SHCAP_H5_MAXRANK ||
	    H5Sget_simple_extent_dims(sp, hd, NULL) < 0) {
		st = shcap_error(SHCAP_EFORMAT, "dataset %s has an unusable shape", path);
		goto done;
	}
done:
	if (sp >= 0)
		H5Sclose(sp);
	if (t >= 0)
		H5Tclose(t);
	if (st && *ds >= 0) {
		H5Dclose(*ds);
		*ds = -1;
	}
	return st;
}

int shcap_h5_shape(shcap_h5 *f, const char *path, int *rank, size_t *dims)
{
	hsize_t hd[SHCAP_H5_MAXRANK];
	hid_t ds = -1;
	int i, st;

	if ((st = dataset_open(f, path, &ds, rank, hd)))
		return st;
	for (i = 0; i < *rank; i++)
		dims[i] = hd[i];
	H5Dclose(ds);
	return 0;
}

int shcap_h5_read_doubles(shcap_h5 *f, const char *path, int rank, const size_t *dims,
                          double *data)
{
	hsize_t hd[SHCAP_H5_MAXRANK], want[SHCAP_H5_MAXRANK];
	hid_t ds = -1;
	int r, i, st;

	if ((st = to_hsize(rank, dims, want)) || (st = dataset_open(f, path, &ds, &r, hd)))
		return st;
	for (i = 0; r == rank && i < r && hd[i] == want[i]; i++)
		;
	if (r != rank || i < r) {
		char got[96], exp[96];
		shape_text(got, sizeof got, r, hd);
		shape_text(exp, sizeof exp, rank, want);
		st = shcap_error(SHCAP_EFORMAT, "dataset %s has shape %s, expected %s", path,
		                 got, exp);
		goto done;
	}
	if (H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
		st = shcap_h5_error(SHCAP_EFORMAT, "cannot read dataset %s", path);
done:
	H5Dclose(ds);
	return st;
}

/* ---- time series ---- */

int shcap_h5_series_create(shcap_h5 *f, const char *path, int rowrank,
                           const size_t *rowdims, const char *units)
{
	hsize_t d[SHCAP_H5_MAXRANK], mx[SHCAP_H5_MAXRANK], ch[SHCAP_H5_MAXRANK];
	hid_t sp = -1, dcpl = -1, lcpl = -1, ds = -1;
	size_t row = 1;
	int i, st;

	if ((st = writable(f)) || (st = check_path(path)))
		return st;
	if (rowrank < 0 || rowrank >= SHCAP_H5_MAXRANK)
		return shcap_error(SHCAP_EINVAL, "row rank %d outside 0..%d", rowrank,
		                   SHCAP_H5_MAXRANK - 1);
	for (i = 0; i < rowrank; i++) {
		if (!rowdims[i])
			return shcap_error(SHCAP_EINVAL, "series %s: empty row dimension", path);
		d[i + 1] = mx[i + 1] = ch[i + 1] = rowdims[i];
		row *= rowdims[i];
	}
	if ((st = unlink_existing(f, path)))
		return st;
	d[0] = 0;
	mx[0] = H5S_UNLIMITED;
	/* chunks of about 8 KiB or one row: small rows (times) would make tiny chunks */
	ch[0] = row * sizeof(double) >= 8192 ? 1 : 8192 / (row * sizeof(double));
	if ((sp = H5Screate_simple(rowrank + 1, d, mx)) < 0 ||
	    (dcpl = H5Pcreate(H5P_DATASET_CREATE)) < 0 ||
	    H5Pset_chunk(dcpl, rowrank + 1, ch) < 0 || (lcpl = intermediate_lcpl()) < 0 ||
	    (ds = H5Dcreate2(f->fid, path, H5T_IEEE_F64LE, sp, lcpl, dcpl, H5P_DEFAULT)) < 0) {
		st = shcap_h5_error(SHCAP_EIO, "cannot create series %s", path);
		goto done;
	}
	if (units)
		st = attr_write_string(ds, path, "units", units);
done:
	if (ds >= 0)
		H5Dclose(ds);
	if (lcpl >= 0)
		H5Pclose(lcpl);
	if (dcpl >= 0)
		H5Pclose(dcpl);
	if (sp >= 0)
		H5Sclose(sp);
	return st;
}

/* Open series path; its rank, dims and number of doubles per row. */
static int series_open(shcap_h5 *f, const char *path, hid_t *ds, int *rank, hsize_t *hd,
                       size_t *row)
{
	int i, st;

	if ((st = dataset_open(f, path, ds, rank, hd)))
		return st;
	if (*rank < 1) {
		H5Dclose(*ds);
		*ds = -1;
		return shcap_error(SHCAP_EFORMAT, "dataset %s is not a time series", path);
	}
	for (*row = 1, i = 1; i < *rank; i++)
		*row *= hd[i];
	return 0;
}

/* Append wrow (when not NULL) or read row i into rrow. */
static int row_io(shcap_h5 *f, const char *path, const double *wrow, size_t i, double *rrow,
                  size_t rowlen)
{
	int write = wrow != NULL;
	hsize_t hd[SHCAP_H5_MAXRANK], start[SHCAP_H5_MAXRANK] = { 0 }, count[SHCAP_H5_MAXRANK];
	hsize_t mlen = rowlen;
	hid_t ds = -1, fsp = -1, msp = -1;
	size_t n;
	int rank, k, st;

	if ((write && (st = writable(f))) || (st = series_open(f, path, &ds, &rank, hd, &n)))
		return st;
	if (n != rowlen) {
		st = shcap_error(SHCAP_EFORMAT, "dataset %s has rows of %zu values, not %zu",
		                 path, n, rowlen);
		goto done;
	}
	if (write) {
		i = hd[0];
		hd[0] = i + 1;
		if (H5Dset_extent(ds, hd) < 0) {
			st = shcap_h5_error(SHCAP_EIO, "cannot extend %s", path);
			goto done;
		}
	} else if (i >= hd[0]) {
		st = shcap_error(SHCAP_EFORMAT, "dataset %s has %llu rows, no row %zu", path,
		                 (unsigned long long)hd[0], i);
		goto done;
	}
	start[0] = i;
	count[0] = 1;
	for (k = 1; k < rank; k++)
		count[k] = hd[k];
	if ((fsp = H5Dget_space(ds)) < 0 ||
	    H5Sselect_hyperslab(fsp, H5S_SELECT_SET, start, NULL, count, NULL) < 0 ||
	    (msp = H5Screate_simple(1, &mlen, NULL)) < 0 ||
	    (write ? H5Dwrite(ds, H5T_NATIVE_DOUBLE, msp, fsp, H5P_DEFAULT, wrow)
	           : H5Dread(ds, H5T_NATIVE_DOUBLE, msp, fsp, H5P_DEFAULT, rrow)) < 0)
		st = shcap_h5_error(SHCAP_EIO, "cannot %s row %zu of %s", write ? "write" : "read", i,
		             path);
done:
	if (msp >= 0)
		H5Sclose(msp);
	if (fsp >= 0)
		H5Sclose(fsp);
	H5Dclose(ds);
	return st;
}

int shcap_h5_series_append(shcap_h5 *f, const char *path, const double *row,
                           size_t rowlen)
{
	return row_io(f, path, row, 0, NULL, rowlen);
}

int shcap_h5_series_read_row(shcap_h5 *f, const char *path, size_t i, double *row,
                             size_t rowlen)
{
	return row_io(f, path, NULL, i, row, rowlen);
}

int shcap_h5_series_length(shcap_h5 *f, const char *path, size_t *n)
{
	hsize_t hd[SHCAP_H5_MAXRANK];
	hid_t ds = -1;
	size_t row;
	int rank, st;

	if ((st = series_open(f, path, &ds, &rank, hd, &row)))
		return st;
	*n = hd[0];
	H5Dclose(ds);
	return 0;
}

int shcap_h5_series_truncate(shcap_h5 *f, const char *path, size_t n)
{
	hsize_t hd[SHCAP_H5_MAXRANK];
	hid_t ds = -1;
	size_t row;
	int rank, st;

	if ((st = writable(f)) || (st = series_open(f, path, &ds, &rank, hd, &row)))
		return st;
	if (n > hd[0])
		st = shcap_error(SHCAP_EINVAL, "cannot truncate %s of %llu rows to %zu", path,
		                 (unsigned long long)hd[0], n);
	else if (n < hd[0] && (hd[0] = n, H5Dset_extent(ds, hd) < 0))
		st = shcap_h5_error(SHCAP_EIO, "cannot truncate %s", path);
	H5Dclose(ds);
	return st;
}

/* ---- provenance ---- */

/* Append s to the growing string *buf (length *len, capacity *cap). */
static int append(char **buf, size_t *len, size_t *cap, const char *s, size_t n)
{
	if (*len + n + 1 > *cap) {
		size_t nc = 2 * (*len + n + 1);
		char *nb = realloc(*buf, nc);
		if (!nb)
			return shcap_error(SHCAP_ENOMEM, "no memory for the history");
		*buf = nb, *cap = nc;
	}
	memcpy(*buf + *len, s, n);
	*len += n;
	(*buf)[*len] = 0;
	return 0;
}

/* Append arg quoted for a POSIX shell when it needs it. */
static int append_quoted(char **buf, size_t *len, size_t *cap, const char *arg)
{
	static const char safe[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
	                           "0123456789_./:=,+-@%^";
	const char *p;
	int st;

	if (*arg && strspn(arg, safe) == strlen(arg))
		return append(buf, len, cap, arg, strlen(arg));
	if ((st = append(buf, len, cap, "'", 1)))
		return st;
	for (p = arg; *p; p++)
		if ((st = *p == '\'' ? append(buf, len, cap, "'\\''", 4)
		                     : append(buf, len, cap, p, 1)))
			return st;
	return append(buf, len, cap, "'", 1);
}

static void timestamp(char *buf, size_t n)
{
	const char *sde = getenv("SOURCE_DATE_EPOCH");
	time_t now = time(NULL);
	struct tm tm;
	char *end;

	if (sde && *sde) { /* reproducible builds: a fixed date when asked for */
		long long v = strtoll(sde, &end, 10);
		if (!*end && v >= 0)
			now = (time_t)v;
	}
	if (!gmtime_r(&now, &tm) || !strftime(buf, n, "%Y-%m-%dT%H:%M:%SZ", &tm))
		snprintf(buf, n, "unknown-date");
}

int shcap_h5_stamp(shcap_h5 *f, shcap_h5 *from, int argc, char **argv)
{
	char *old = NULL, *h = NULL, date[32];
	size_t len = 0, cap = 0;
	const char *tool;
	int i, st;

	if ((st = writable(f)))
		return st;
	if (shcap_h5_has_attr(f, "/", "history"))
		st = shcap_h5_get_string(f, "/", "history", &old);
	else if (from && shcap_h5_has_attr(from, "/", "history"))
		st = shcap_h5_get_string(from, "/", "history", &old);
	if (st)
		goto done;
	if (old && *old) {
		size_t n = strlen(old);
		while (n && old[n - 1] == '\n')
			n--;
		if ((st = append(&h, &len, &cap, old, n)) || (st = append(&h, &len, &cap, "\n", 1)))
			goto done;
	}
	timestamp(date, sizeof date);
	if ((st = append(&h, &len, &cap, date, strlen(date))))
		goto done;
	for (i = 0; i < argc; i++) {
		const char *a = argv[i];
		if (i == 0 && (tool = strrchr(a, '/')))
			a = tool + 1;
		if ((st = append(&h, &len, &cap, " ", 1)) ||
		    (st = append_quoted(&h, &len, &cap, a)))
			goto done;
	}
	if (!(st = shcap_h5_set_string(f, "/", "history", h)))
		st = shcap_h5_set_string(f, "/", "shcap_version", SHCAP_VERSION);
done:
	free(old);
	free(h);
	return st;
}
