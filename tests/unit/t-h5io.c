/* shcap files: datasets and attributes survive a round trip bit for bit (through a path
 * and through a pipe as a file image); time series grow, shrink and resume after a
 * killed writer; every bad input gives its status and message; a failed or aborted
 * write leaves nothing under the final name; history accumulates. */
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "h5io.h"
#include "status.h"
#include "tap.h"

static char dir[64], pbuf[8][256];
static int pnext;

/* A path in the scratch directory (a few live at once). */
static const char *path(const char *name)
{
	char *p = pbuf[pnext++ % 8];
	snprintf(p, 256, "%s/%s", dir, name);
	return p;
}

static int exists(const char *p)
{
	struct stat sb;
	return stat(p, &sb) == 0;
}

static int has_msg(const char *want)
{
	int r = strstr(shcap_errmsg(), want) != NULL;
	if (!r)
		printf("#   message '%s', expected to contain '%s'\n", shcap_errmsg(), want);
	return r;
}

static const double A[2][3] = { { 1.5, -2.25, 1e-300 }, { 3.0, 1.0 / 3.0, -0.0 } };

/* A small file with a 2x3 dataset, a scalar and attributes of each kind. */
static int write_sample(shcap_h5 *f)
{
	size_t d[2] = { 2, 3 };
	double s = 42.5;
	int st;

	if ((st = shcap_h5_write_doubles(f, "/g/a", 2, d, &A[0][0], "a")) ||
	    (st = shcap_h5_write_doubles(f, "/g/s", 0, NULL, &s, NULL)) ||
	    (st = shcap_h5_set_double(f, "/g", "ca", 0.15, "1")) ||
	    (st = shcap_h5_set_int(f, "/g", "steps", 123456789012L, NULL)) ||
	    (st = shcap_h5_set_string(f, "/g", "law", "neo-Hookean")) ||
	    (st = shcap_h5_set_double(f, "/", "rootval", -1, NULL)))
		return st;
	return 0;
}

static void check_sample(shcap_h5 *f, const char *how)
{
	size_t d[2] = { 2, 3 }, dd[SHCAP_H5_MAXRANK];
	double b[2][3], s = 0, ca = 0;
	char *str = NULL;
	long steps = 0;
	int rank = -1, st, same;

	st = shcap_h5_read_doubles(f, "/g/a", 2, d, &b[0][0]);
	same = !st && !memcmp(A, b, sizeof A);
	ok(same, "%s: 2x3 dataset reads back bit for bit", how);
	ok(!shcap_h5_read_doubles(f, "/g/s", 0, NULL, &s) && s == 42.5,
	   "%s: scalar dataset reads back", how);
	ok(!shcap_h5_shape(f, "/g/a", &rank, dd) && rank == 2 && dd[0] == 2 && dd[1] == 3,
	   "%s: shape of /g/a is 2x3", how);
	ok(!shcap_h5_get_string(f, "/g/a", "units", &str) && !strcmp(str, "a"),
	   "%s: dataset units attribute 'a'", how);
	free(str), str = NULL;
	ok(!shcap_h5_get_double(f, "/g", "ca", &ca) && ca == 0.15, "%s: double attribute", how);
	ok(!shcap_h5_get_string(f, "/g", "ca_units", &str) && !strcmp(str, "1"),
	   "%s: ca_units attribute '1'", how);
	free(str), str = NULL;
	ok(!shcap_h5_get_int(f, "/g", "steps", &steps) && steps == 123456789012L,
	   "%s: 64-bit integer attribute", how);
	ok(!shcap_h5_has_attr(f, "/g", "steps_units"), "%s: no units attribute when none given",
	   how);
	ok(!shcap_h5_get_string(f, "/g", "law", &str) && !strcmp(str, "neo-Hookean"),
	   "%s: string attribute", how);
	free(str);
}

static void test_round_trip(void)
{
	const char *out = path("rt.h5"), *tmp = path("rt.h5.partial");
	size_t d[2] = { 3, 2 };
	double b[6], v;
	long n;
	shcap_h5 *f;
	int st;

	st = shcap_h5_create(out, &f);
	ok(!st, "create %s", out);
	if (st)
		return;
	ok(!strcmp(shcap_h5_tmpname(f), tmp), "writer's temporary is OUT.partial");
	ok(!write_sample(f), "write datasets and attributes");
	ok(exists(tmp) && !exists(out), "while writing only OUT.partial exists");
	ok(!shcap_h5_commit(f), "commit");
	ok(exists(out) && !exists(tmp), "after commit OUT exists and OUT.partial is gone");

	ok(!shcap_h5_open(out, &f), "open for reading");
	check_sample(f, "file");
	ok(shcap_h5_has(f, "/g") && shcap_h5_has(f, "/g/a") && !shcap_h5_has(f, "/h/a") &&
	   !shcap_h5_has(f, "/g/a/x"), "has() for present, missing and below-a-dataset paths");

	st = shcap_h5_read_doubles(f, "/g/a", 2, d, b);
	ok(st == SHCAP_EFORMAT && has_msg("dataset /g/a has shape 2x3, expected 3x2"),
	   "wrong shape: SHCAP_EFORMAT, 'dataset /g/a has shape 2x3, expected 3x2'");
	st = shcap_h5_read_doubles(f, "/g/a", 1, d, b);
	ok(st == SHCAP_EFORMAT && has_msg("has shape 2x3, expected 3"), "wrong rank");
	st = shcap_h5_read_doubles(f, "/g/missing", 1, d, b);
	ok(st == SHCAP_EFORMAT && has_msg("no dataset /g/missing"), "missing dataset named");
	st = shcap_h5_read_doubles(f, "/g", 1, d, b);
	ok(st == SHCAP_EFORMAT && has_msg("/g is not a dataset"), "a group is not a dataset");
	st = shcap_h5_get_int(f, "/g", "ca", &n);
	ok(st == SHCAP_EFORMAT && has_msg("not an integer"), "a double is not an integer");
	st = shcap_h5_get_double(f, "/g", "law", &v);
	ok(st == SHCAP_EFORMAT && has_msg("not a number"), "a string is not a number");
	st = shcap_h5_get_double(f, "/g", "omega", &v);
	ok(st == SHCAP_EFORMAT && has_msg("/g has no attribute omega"), "missing attribute named");
	st = shcap_h5_get_double(f, "/nowhere", "omega", &v);
	ok(st == SHCAP_EFORMAT && has_msg("no object /nowhere"), "attribute of a missing object");
	st = shcap_h5_set_double(f, "/g", "ca", 1, NULL);
	ok(st == SHCAP_EINVAL && has_msg("reading only"), "a reader cannot write");
	shcap_h5_close(f);
	ok(exists(out), "closing a reader leaves the file");
}

/* Standard input fed by a child process: the sample file written by shcap_h5_create
 * ("-") and committed as an image, or raw bytes. */
struct feed { int saved; pid_t pid; };

static int feed_start(struct feed *fd, int sample, const void *data, size_t n)
{
	int p[2];

	fflush(stdout);
	if ((fd->saved = dup(STDIN_FILENO)) < 0 || pipe(p) < 0)
		return -1;
	if ((fd->pid = fork()) == 0) {
		shcap_h5 *f;
		close(p[0]);
		if (sample) {
			if (dup2(p[1], STDOUT_FILENO) < 0)
				_exit(3);
			close(p[1]);
			if (shcap_h5_create("-", &f) || write_sample(f) || shcap_h5_commit(f))
				_exit(1);
			_exit(0);
		}
		_exit(write(p[1], data, n) != (ssize_t)n);
	}
	close(p[1]);
	dup2(p[0], STDIN_FILENO);
	close(p[0]);
	return 0;
}

/* Restore standard input; the child's exit status. */
static int feed_end(struct feed *fd)
{
	int wst = -1;

	waitpid(fd->pid, &wst, 0);
	dup2(fd->saved, STDIN_FILENO);
	close(fd->saved);
	return WIFEXITED(wst) ? WEXITSTATUS(wst) : -1;
}

static void test_pipe(void)
{
	static const char text[] = "this is not HDF5\n";
	shcap_h5 *f = NULL;
	struct feed fd;
	int st;

	if (feed_start(&fd, 1, NULL, 0)) {
		ok(0, "set up a pipe");
		return;
	}
	st = shcap_h5_open("-", &f);
	ok(feed_end(&fd) == 0, "writer to standard output succeeds");
	ok(!st, "open - reads the image from standard input");
	if (!st) {
		ok(!strcmp(shcap_h5_name(f), "standard input"), "named 'standard input'");
		check_sample(f, "pipe");
	}
	shcap_h5_close(f);

	feed_start(&fd, 0, text, sizeof text - 1);
	st = shcap_h5_open("-", &f);
	feed_end(&fd);
	ok(st == SHCAP_EFORMAT && has_msg("not an HDF5 file"), "text on standard input");

	feed_start(&fd, 0, "", 0);
	st = shcap_h5_open("-", &f);
	feed_end(&fd);
	ok(st == SHCAP_EFORMAT && has_msg("not an HDF5 file (empty)"), "empty standard input");
}

static void write_text(const char *p, const char *text)
{
	FILE *fp = fopen(p, "w");
	if (fp) {
		fputs(text, fp);
		fclose(fp);
	}
}

/* A valid file large enough that truncating it cuts data and metadata. */
static int write_big(const char *p)
{
	static double v[20000];
	size_t n = 20000;
	shcap_h5 *f;
	int i;

	for (i = 0; i < 20000; i++)
		v[i] = i;
	if (shcap_h5_create(p, &f))
		return -1;
	if (shcap_h5_write_doubles(f, "/big", 1, &n, v, NULL) ||
	    shcap_h5_set_string(f, "/", "note", "end of file")) {
		shcap_h5_abort(f);
		return -1;
	}
	return shcap_h5_commit(f);
}

static void test_bad_input(void)
{
	shcap_h5 *f = NULL;
	struct stat sb;
	const char *p;
	int st;

	st = shcap_h5_open(path("nonexistent.h5"), &f);
	ok(st == SHCAP_EIO && has_msg("cannot open: No such file or directory") && !f,
	   "missing file: SHCAP_EIO 'cannot open: No such file or directory'");

	write_text(p = path("text.h5"), "x y z\n1 2 3\n");
	st = shcap_h5_open(p, &f);
	ok(st == SHCAP_EFORMAT && has_msg("not an HDF5 file"), "text file: 'not an HDF5 file'");

	write_text(p = path("empty.h5"), "");
	st = shcap_h5_open(p, &f);
	ok(st == SHCAP_EFORMAT && has_msg("not an HDF5 file"), "empty file: 'not an HDF5 file'");

	st = shcap_h5_open(dir, &f);
	ok(st == SHCAP_EIO && has_msg("Is a directory"), "directory: 'Is a directory'");

	p = path("cut.h5");
	if (write_big(p) || stat(p, &sb)) {
		ok(0, "write a file to truncate");
		return;
	}
	if (truncate(p, sb.st_size / 2) < 0) {
		ok(0, "truncate the file");
		return;
	}
	st = shcap_h5_open(p, &f);
	ok(st == SHCAP_EFORMAT && has_msg("truncated"), "file cut in half: SHCAP_EFORMAT "
	   "'truncated'");
	if (st)
		printf("#   message: %s\n", shcap_errmsg());
	shcap_h5_close(f), f = NULL;
	if (truncate(p, 100) < 0) {
		ok(0, "truncate the file");
		return;
	}
	st = shcap_h5_open(p, &f);
	ok(st == SHCAP_EFORMAT, "file cut to 100 bytes (inside the superblock): %s",
	   shcap_errmsg());
	shcap_h5_close(f), f = NULL;

	/* the same truncated image through standard input */
	{
		static char img[100];
		FILE *fp = fopen(p, "rb");
		size_t n = fp ? fread(img, 1, sizeof img, fp) : 0;
		struct feed fd;
		if (fp)
			fclose(fp);
		if (n == 100 && !feed_start(&fd, 0, img, n)) {
			st = shcap_h5_open("-", &f);
			feed_end(&fd);
			ok(st == SHCAP_EFORMAT && !f, "truncated image on standard input: %s",
			   shcap_errmsg());
		} else {
			ok(0, "read the truncated file");
		}
	}
}

static void test_failed_writes(void)
{
	const char *out = path("ab.h5"), *tmp = path("ab.h5.partial");
	const char *bad = path("no/such/dir/x.h5");
	shcap_h5 *f = NULL;
	double v = 1;
	int st;

	st = shcap_h5_create(out, &f);
	if (!st)
		st = shcap_h5_write_doubles(f, "/v", 0, NULL, &v, NULL);
	shcap_h5_abort(f);
	ok(!st && !exists(out) && !exists(tmp), "aborted write leaves neither OUT nor partial");

	st = shcap_h5_create(out, &f);
	if (!st)
		st = shcap_h5_write_doubles(f, "/v", 0, NULL, &v, NULL);
	shcap_h5_close(f);
	ok(!st && !exists(out) && !exists(tmp), "closing an uncommitted writer aborts it");

	st = shcap_h5_create(bad, &f);
	ok(st == SHCAP_EIO && !f && has_msg("No such file or directory") && !exists(bad),
	   "missing directory: SHCAP_EIO, no file: %s", shcap_errmsg());

	st = shcap_h5_create(dir, &f);
	ok(st == SHCAP_EIO && has_msg("Is a directory"), "a directory as output is refused");

	/* an existing result survives a later failed write */
	write_text(out, "old result");
	st = shcap_h5_create(out, &f);
	shcap_h5_abort(f);
	{
		FILE *fp = fopen(out, "r");
		char buf[32] = "";
		if (fp) {
			if (!fgets(buf, sizeof buf, fp))
				buf[0] = 0;
			fclose(fp);
		}
		ok(!st && !strcmp(buf, "old result") && !exists(tmp),
		   "an aborted rewrite leaves the earlier OUT as it was");
	}
	unlink(out);

	/* commit that cannot rename: the final name became a directory meanwhile */
	st = shcap_h5_create(out, &f);
	if (!st && mkdir(out, 0755) == 0) {
		st = shcap_h5_commit(f);
		ok(st == SHCAP_EIO && !exists(tmp) && has_msg("cannot rename"),
		   "failed commit: SHCAP_EIO, partial removed: %s", shcap_errmsg());
		rmdir(out);
	} else {
		shcap_h5_abort(f);
		ok(0, "set up a failing commit");
	}
}

static void test_series(void)
{
	const char *out = path("ts.h5"), *tmp = path("ts.h5.partial");
	size_t rd[2] = { 3, 4 }, n = 99;
	double row[12], t, got[12];
	shcap_h5 *f;
	pid_t pid;
	int i, k, st, wst, good;

	/* a writer that dies after its second flushed output, never closing the file */
	fflush(stdout);
	if ((pid = fork()) == 0) {
		if (shcap_h5_create(out, &f) || shcap_h5_series_create(f, "/state/t", 0, NULL, "1") ||
		    shcap_h5_series_create(f, "/state/x", 2, rd, "a"))
			_exit(1);
		for (i = 0; i < 2; i++) {
			t = i;
			for (k = 0; k < 12; k++)
				row[k] = 100 * i + k;
			if (shcap_h5_series_append(f, "/state/t", &t, 1) ||
			    shcap_h5_series_append(f, "/state/x", row, 12) || shcap_h5_flush(f))
				_exit(1);
		}
		_exit(0);
	}
	waitpid(pid, &wst, 0);
	ok(WIFEXITED(wst) && !WEXITSTATUS(wst) && exists(tmp) && !exists(out),
	   "killed writer leaves only OUT.partial");

	st = shcap_h5_reopen_partial(out, &f);
	ok(!st, "reopen the partial file: %s", st ? shcap_errmsg() : "");
	if (st)
		return;
	ok(!shcap_h5_series_length(f, "/state/t", &n) && n == 2, "it kept 2 flushed rows");
	for (i = 2; i < 5; i++) {
		t = i;
		for (k = 0; k < 12; k++)
			row[k] = 100 * i + k;
		shcap_h5_series_append(f, "/state/t", &t, 1);
		shcap_h5_series_append(f, "/state/x", row, 12);
	}
	st = shcap_h5_series_append(f, "/state/x", row, 11);
	ok(st == SHCAP_EFORMAT && has_msg("rows of 12 values, not 11"), "row length checked");
	ok(!shcap_h5_series_length(f, "/state/x", &n) && n == 5, "5 rows after appending 3");
	ok(!shcap_h5_series_truncate(f, "/state/t", 4) && !shcap_h5_series_truncate(f, "/state/x", 4),
	   "truncate to 4 rows");
	st = shcap_h5_series_truncate(f, "/state/x", 9);
	ok(st == SHCAP_EINVAL, "cannot 'truncate' to more rows");
	ok(!shcap_h5_commit(f) && exists(out) && !exists(tmp), "commit the resumed run");

	if (shcap_h5_open(out, &f)) {
		ok(0, "open the result: %s", shcap_errmsg());
		return;
	}
	ok(!shcap_h5_series_length(f, "/state/t", &n) && n == 4, "result has 4 times");
	good = !shcap_h5_series_read_row(f, "/state/x", 3, got, 12);
	for (k = 0; good && k < 12; k++)
		good = got[k] == 300 + k;
	ok(good, "row 3 of /state/x holds what was appended after the resume");
	good = !shcap_h5_series_read_row(f, "/state/x", 1, got, 12) && got[11] == 111;
	ok(good, "row 1 (written before the kill) survived");
	{
		size_t d3[3] = { 4, 3, 4 };
		double all[48];
		good = !shcap_h5_read_doubles(f, "/state/x", 3, d3, all) && all[47] == 311 &&
		       all[12] == 100;
		ok(good, "a series reads whole as [n][3][4]");
	}
	st = shcap_h5_series_read_row(f, "/state/x", 4, got, 12);
	ok(st == SHCAP_EFORMAT && has_msg("no row 4"), "reading past the end is refused");
	shcap_h5_close(f);

	st = shcap_h5_reopen_partial(path("never.h5"), &f);
	ok(st == SHCAP_EIO && has_msg("never.h5.partial: cannot open"), "nothing to resume");

	/* a stopped run keeps its partial file; aborting a resumed run keeps it too */
	out = path("keep.h5"), tmp = path("keep.h5.partial");
	t = 0.5;
	st = shcap_h5_create(out, &f);
	if (!st && !(st = shcap_h5_series_create(f, "/state/t", 0, NULL, "1")) &&
	    !(st = shcap_h5_series_append(f, "/state/t", &t, 1)))
		st = shcap_h5_close_keep(f);
	ok(!st && exists(tmp) && !exists(out), "close_keep leaves OUT.partial, no OUT");
	st = shcap_h5_reopen_partial(out, &f);
	if (!st)
		st = shcap_h5_series_length(f, "/state/t", &n);
	shcap_h5_abort(f);
	ok(!st && n == 1 && exists(tmp), "aborting a reopened partial does not delete it");
	if (isatty(STDOUT_FILENO)) {
		ok(1, "standard output cannot be kept # skip standard output is a terminal");
		return;
	}
	st = shcap_h5_create("-", &f);
	ok(!st && shcap_h5_close_keep(f) == SHCAP_EINVAL, "standard output cannot be kept");
}

static void test_history_and_copy(void)
{
	char *argv1[] = { "/some/where/shcap-mesh", "-p", "8", "-o", "a.h5" };
	char *argv2[] = { "shcap-step", "--ca", "0.1", "it's a b" };
	const char *a = path("hist-a.h5"), *b = path("hist-b.h5");
	shcap_h5 *f = NULL, *g = NULL;
	char *h = NULL, *v = NULL;
	const char *want = "1970-01-01T00:00:00Z shcap-mesh -p 8 -o a.h5\n"
	                   "1970-01-01T00:00:00Z shcap-step --ca 0.1 'it'\\''s a b'";

	setenv("SOURCE_DATE_EPOCH", "0", 1);
	if (shcap_h5_create(a, &f) || write_sample(f) || shcap_h5_stamp(f, NULL, 5, argv1) ||
	    shcap_h5_commit(f) || shcap_h5_open(a, &f) || shcap_h5_create(b, &g) ||
	    shcap_h5_copy(f, "/g", g) || shcap_h5_stamp(g, f, 4, argv2) || shcap_h5_commit(g)) {
		ok(0, "write a file, then a second from it: %s", shcap_errmsg());
		return;
	}
	shcap_h5_close(f);
	if (shcap_h5_open(b, &f)) {
		ok(0, "open the second file");
		return;
	}
	ok(!shcap_h5_get_string(f, "/", "history", &h) && !strcmp(h, want),
	   "history keeps the input's line and appends the new command, quoted");
	for (v = h; v && *v; v++)
		if (*v == '\n')
			*v = '|'; /* one TAP comment line */
	printf("#   history: %s\n", h ? h : "(none)");
	v = NULL;
	ok(!shcap_h5_get_string(f, "/", "shcap_version", &v) && !strcmp(v, SHCAP_VERSION),
	   "shcap_version is %s", SHCAP_VERSION);
	check_sample(f, "copied group");
	ok(!shcap_h5_has_attr(f, "/", "rootval"), "copy takes the group, not root attributes");
	free(h);
	free(v);
	shcap_h5_close(f);
	unsetenv("SOURCE_DATE_EPOCH");
}

/* ---- values in the encodings of other writers (h5py, Fortran codes) ---- */

/* Put one value of file type ftype (memory type mtype, from buf) as attribute name of
 * /enc and as dataset /enc/name, in a dataspace of rank 0 (scalar) or rank dims of
 * which the first holds n elements and the others 1. */
static int raw_put(hid_t fid, const char *name, hid_t ftype, hid_t mtype, int rank,
                   hsize_t n, const void *buf)
{
	hsize_t d[3] = { n, 1, 1 };
	hid_t g = -1, sp = -1, a = -1, ds = -1;
	int bad;

	bad = (g = H5Gopen2(fid, "/enc", H5P_DEFAULT)) < 0 ||
	      (sp = rank ? H5Screate_simple(rank, d, NULL) : H5Screate(H5S_SCALAR)) < 0 ||
	      (a = H5Acreate2(g, name, ftype, sp, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
	      H5Awrite(a, mtype, buf) < 0 ||
	      (ds = H5Dcreate2(g, name, ftype, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)) < 0 ||
	      H5Dwrite(ds, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0;
	if (ds >= 0)
		H5Dclose(ds);
	if (a >= 0)
		H5Aclose(a);
	if (sp >= 0)
		H5Sclose(sp);
	if (g >= 0)
		H5Gclose(g);
	return bad ? -1 : 0;
}

/* A string encoding: fixed length (text plus extra bytes of padding; at least 1 byte)
 * with padding pad, or variable length (var); character set cset. */
struct strenc {
	const char *name;
	int var;
	H5T_str_t pad;
	H5T_cset_t cset;
	size_t extra;
};

static const struct strenc strencs[] = {
	{ "fixed NULLTERM ASCII (shcap's own)", 0, H5T_STR_NULLTERM, H5T_CSET_ASCII, 1 },
	{ "fixed NULLTERM UTF-8", 0, H5T_STR_NULLTERM, H5T_CSET_UTF8, 1 },
	{ "fixed NULLPAD ASCII filling its size (h5py np.bytes_)", 0, H5T_STR_NULLPAD,
	  H5T_CSET_ASCII, 0 },
	{ "fixed NULLPAD ASCII with 4 bytes of padding", 0, H5T_STR_NULLPAD, H5T_CSET_ASCII, 4 },
	{ "fixed NULLPAD UTF-8 filling its size (h5py string_dtype('utf-8', n))", 0,
	  H5T_STR_NULLPAD, H5T_CSET_UTF8, 0 },
	{ "fixed SPACEPAD ASCII filling its size", 0, H5T_STR_SPACEPAD, H5T_CSET_ASCII, 0 },
	{ "fixed SPACEPAD ASCII with 5 spaces (Fortran)", 0, H5T_STR_SPACEPAD, H5T_CSET_ASCII, 5 },
	{ "fixed SPACEPAD UTF-8 with 3 spaces", 0, H5T_STR_SPACEPAD, H5T_CSET_UTF8, 3 },
	{ "variable-length ASCII (h5py bytes)", 1, H5T_STR_NULLTERM, H5T_CSET_ASCII, 0 },
	{ "variable-length UTF-8 (h5py str)", 1, H5T_STR_NULLTERM, H5T_CSET_UTF8, 0 },
};

/* Store text in encoding e as /enc@name and /enc/name, rank 0, 1 or 2 (one element). */
static int put_string(hid_t fid, const char *name, const struct strenc *e, int rank,
                      const char *text)
{
	size_t len = strlen(text), size = len + e->extra ? len + e->extra : 1;
	char *buf = malloc(size);
	hid_t t = H5Tcopy(H5T_C_S1);
	int bad;

	if (!buf || t < 0) {
		free(buf);
		return -1;
	}
	memset(buf, e->pad == H5T_STR_SPACEPAD ? ' ' : 0, size);
	memcpy(buf, text, len);
	bad = H5Tset_cset(t, e->cset) < 0 || H5Tset_size(t, e->var ? H5T_VARIABLE : size) < 0 ||
	      (!e->var && H5Tset_strpad(t, e->pad) < 0) ||
	      raw_put(fid, name, t, t, rank, 1, e->var ? (const void *)&text : buf);
	H5Tclose(t);
	free(buf);
	return bad ? -1 : 0;
}

/* A number encoding: file type ftype holding the value want, written from memory type
 * mtype at buf. */
struct numenc {
	const char *name;
	hid_t ftype, mtype;
	const void *buf;
	double want;
};

/* h5py's float16: IEEE half precision, little-endian */
static hid_t half_type(void)
{
	hid_t t = H5Tcopy(H5T_IEEE_F32LE);

	if (t >= 0 && (H5Tset_fields(t, 15, 10, 5, 0, 10) < 0 || H5Tset_size(t, 2) < 0 ||
	               H5Tset_precision(t, 16) < 0 || H5Tset_ebias(t, 15) < 0)) {
		H5Tclose(t);
		return -1;
	}
	return t;
}

/* h5py's bool: an enum of int8 FALSE 0, TRUE 1 */
static hid_t bool_type(void)
{
	hid_t t = H5Tenum_create(H5T_NATIVE_SCHAR);
	signed char no = 0, yes = 1;

	if (t >= 0 && (H5Tenum_insert(t, "FALSE", &no) < 0 || H5Tenum_insert(t, "TRUE", &yes) < 0)) {
		H5Tclose(t);
		return -1;
	}
	return t;
}

static void test_encoded_strings(shcap_h5 *f)
{
	static const char *shapes[] = { "scalar", "array [1]", "array [1][1]" };
	const char *ascii = "neo-hookean law", *utf8 = "Skalak\xe2\x80\x93M\xc3\xbcller";
	hid_t fid = shcap_h5_id(f);
	char name[32], attr_path[64];
	size_t i;
	int rank;

	for (i = 0; i < sizeof strencs / sizeof strencs[0]; i++)
		for (rank = 0; rank < 3; rank++) {
			const struct strenc *e = &strencs[i];
			const char *text = e->cset == H5T_CSET_UTF8 ? utf8 : ascii;
			char *a = NULL, *d = NULL;
			int good;

			snprintf(name, sizeof name, "s%zu_%d", i, rank);
			snprintf(attr_path, sizeof attr_path, "/enc/%s", name);
			if (put_string(fid, name, e, rank, text)) {
				ok(0, "write a string %s", e->name);
				continue;
			}
			good = !shcap_h5_get_string(f, "/enc", name, &a) && !strcmp(a, text);
			if (!good)
				printf("#   attribute: '%s' (%s)\n", a ? a : "", shcap_errmsg());
			if (shcap_h5_read_string(f, attr_path, &d) || strcmp(d, text)) {
				printf("#   dataset: '%s' (%s)\n", d ? d : "", shcap_errmsg());
				good = 0;
			}
			ok(good, "string %s, %s: attribute and dataset read '%s'", e->name,
			   shapes[rank], text);
			free(a);
			free(d);
		}
}

static void test_encoded_numbers(shcap_h5 *f)
{
	static const signed char i8 = -7;
	static const unsigned char u8 = 200;
	static const short i16 = -300;
	static const unsigned u32 = 4000000000u;
	static const long long i64 = -123456789012LL;
	static const unsigned long long u64 = 9223372036854775807ULL;
	static const float half = 0.5f, f32 = 8;
	static const double f64 = 16;
	static const long double ld = 6;
	static const signed char yes = 1;
	hid_t fid = shcap_h5_id(f), ht = half_type(), bt = bool_type();
	const struct numenc nums[] = {
		{ "int8", H5T_STD_I8LE, H5T_NATIVE_SCHAR, &i8, -7 },
		{ "uint8 big-endian", H5T_STD_U8BE, H5T_NATIVE_UCHAR, &u8, 200 },
		{ "int16 big-endian", H5T_STD_I16BE, H5T_NATIVE_SHORT, &i16, -300 },
		{ "uint32", H5T_STD_U32LE, H5T_NATIVE_UINT, &u32, 4000000000.0 },
		{ "int64 big-endian", H5T_STD_I64BE, H5T_NATIVE_LLONG, &i64, -123456789012.0 },
		{ "uint64 2^63 - 1", H5T_STD_U64LE, H5T_NATIVE_ULLONG, &u64, 9223372036854775807.0 },
		{ "float16 (h5py)", ht, H5T_NATIVE_FLOAT, &half, 0.5 },
		{ "float32 big-endian", H5T_IEEE_F32BE, H5T_NATIVE_FLOAT, &f32, 8 },
		{ "float64 big-endian", H5T_IEEE_F64BE, H5T_NATIVE_DOUBLE, &f64, 16 },
		{ "long double", H5T_NATIVE_LDOUBLE, H5T_NATIVE_LDOUBLE, &ld, 6 },
		{ "bool (h5py's enum of int8)", bt, bt, &yes, 1 },
	};
	char name[32];
	size_t i;
	int rank;

	for (i = 0; i < sizeof nums / sizeof nums[0]; i++)
		for (rank = 0; rank < 2; rank++) {
			const struct numenc *e = &nums[i];
			double d = -1;
			long l = -1;
			int integral = e->want == floor(e->want) && fabs(e->want) < 1e18, good;

			snprintf(name, sizeof name, "n%zu_%d", i, rank);
			if (e->ftype < 0 || raw_put(fid, name, e->ftype, e->mtype, rank, 1, e->buf)) {
				ok(0, "write a number %s", e->name);
				continue;
			}
			good = !shcap_h5_get_double(f, "/enc", name, &d) && d == e->want;
			if (!good)
				printf("#   get_double: %.17g (%s)\n", d, shcap_errmsg());
			if (integral && (shcap_h5_get_int(f, "/enc", name, &l) || l != (long)e->want)) {
				printf("#   get_int: %ld (%s)\n", l, shcap_errmsg());
				good = 0;
			}
			ok(good, "number %s, %s: get_double%s read %.17g", e->name,
			   rank ? "array [1]" : "scalar", integral ? " and get_int" : "", e->want);
		}
	if (ht >= 0)
		H5Tclose(ht);
	if (bt >= 0)
		H5Tclose(bt);
}

/* get_int of a floating or wide value that is no long: refused, saying why. */
static void test_int_refusals(shcap_h5 *f)
{
	static const struct { const char *name; double v; const char *why; } fl[] = {
		{ "f_half", 8.5, "= 8.5 is not an integer" },
		{ "f_nan", NAN, "= nan is not an integer" },
		{ "f_inf", INFINITY, "= inf is not an integer" },
		{ "f_2p63", 9223372036854775808.0, "is outside the range of a long" },
		{ "f_1e30", -1e30, "is outside the range of a long" },
	};
	static const unsigned long long big = 9223372036854775808ULL;
	static const double lowest = -9223372036854775808.0;
	hid_t fid = shcap_h5_id(f), wide = H5Tcopy(H5T_STD_I64LE);
	unsigned char w16[16] = { 5 };
	size_t i;
	long l;
	int st;

	for (i = 0; i < sizeof fl / sizeof fl[0]; i++) {
		if (raw_put(fid, fl[i].name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 0, 1, &fl[i].v)) {
			ok(0, "write %s", fl[i].name);
			continue;
		}
		st = shcap_h5_get_int(f, "/enc", fl[i].name, &l);
		ok(st == SHCAP_EFORMAT && has_msg(fl[i].why), "get_int of the double %g: refused, "
		   "'attribute %s of /enc %s'", fl[i].v, fl[i].name, fl[i].why);
	}
	st = raw_put(fid, "u_2p63", H5T_STD_U64LE, H5T_NATIVE_ULLONG, 0, 1, &big);
	ok(!st && shcap_h5_get_int(f, "/enc", "u_2p63", &l) == SHCAP_EFORMAT &&
	   has_msg("u_2p63 of /enc = 9223372036854775808 is outside the range of a long"),
	   "get_int of the uint64 2^63: refused, not clipped to LONG_MAX");
	ok(!shcap_h5_get_int(f, "/enc", "n5_0", &l) && l == LONG_MAX,
	   "get_int of the uint64 2^63 - 1: LONG_MAX");
	st = raw_put(fid, "f_low", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 0, 1, &lowest);
	ok(!st && !shcap_h5_get_int(f, "/enc", "f_low", &l) && l == LONG_MIN,
	   "get_int of the double -2^63 (integral, in range): LONG_MIN");
	st = wide < 0 || H5Tset_size(wide, 16) < 0 || H5Tset_precision(wide, 128) < 0 ||
	     raw_put(fid, "i128", wide, wide, 0, 1, w16);
	ok(!st && shcap_h5_get_int(f, "/enc", "i128", &l) == SHCAP_EFORMAT &&
	   has_msg("i128 of /enc is an integer of more than 64 bits"),
	   "a 128-bit integer: refused, 'an integer of more than 64 bits'");
	if (wide >= 0)
		H5Tclose(wide);
}

/* Values that are not one string or one number: refused, saying why. */
static void test_value_refusals(shcap_h5 *f)
{
	static const double two[2] = { 1, 2 };
	static const char *texts[2] = { "a", "b" };
	hid_t fid = shcap_h5_id(f), vt = H5Tcopy(H5T_C_S1), sp = -1, g = -1, a = -1;
	char *s = NULL;
	double d;
	int st;

	st = raw_put(fid, "two", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, 1, 2, two);
	ok(!st && shcap_h5_get_double(f, "/enc", "two", &d) == SHCAP_EFORMAT &&
	   has_msg("attribute two of /enc is not a single value"),
	   "two numbers: 'attribute two of /enc is not a single value'");
	st = vt < 0 || H5Tset_size(vt, H5T_VARIABLE) < 0 ||
	     raw_put(fid, "two_s", vt, vt, 1, 2, texts);
	ok(!st && shcap_h5_get_string(f, "/enc", "two_s", &s) == SHCAP_EFORMAT && !s &&
	   has_msg("not a single value"), "two strings: 'not a single value'");
	ok(shcap_h5_read_string(f, "/enc/two_s", &s) == SHCAP_EFORMAT && !s &&
	   has_msg("dataset /enc/two_s is not a single value"),
	   "a dataset of two strings: 'dataset /enc/two_s is not a single value'");
	/* h5py's h5py.Empty: an attribute with a null dataspace */
	st = (g = H5Gopen2(fid, "/enc", H5P_DEFAULT)) < 0 || (sp = H5Screate(H5S_NULL)) < 0 ||
	     (a = H5Acreate2(g, "empty", H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT)) < 0;
	ok(!st && shcap_h5_get_double(f, "/enc", "empty", &d) == SHCAP_EFORMAT &&
	   has_msg("not a single value"), "an empty attribute (null dataspace): refused");
	ok(shcap_h5_get_double(f, "/enc", "s9_0", &d) == SHCAP_EFORMAT &&
	   has_msg("attribute s9_0 of /enc is not a number"), "a UTF-8 string is not a number");
	ok(shcap_h5_get_string(f, "/enc", "n0_0", &s) == SHCAP_EFORMAT && !s &&
	   has_msg("attribute n0_0 of /enc is not a string"), "an int8 is not a string");
	ok(shcap_h5_read_string(f, "/enc/n0_0", &s) == SHCAP_EFORMAT && !s &&
	   has_msg("dataset /enc/n0_0 is not a string"), "an int8 dataset is not a string");
	ok(shcap_h5_read_string(f, "/enc", &s) == SHCAP_EFORMAT && has_msg("/enc is not a dataset"),
	   "a group is not a string dataset");
	if (a >= 0)
		H5Aclose(a);
	if (sp >= 0)
		H5Sclose(sp);
	if (g >= 0)
		H5Gclose(g);
	if (vt >= 0)
		H5Tclose(vt);
}

/* Written with the HDF5 C API in each encoding, read back through a file and through
 * a pipe: the writers' own files are covered by check_sample. */
static void test_encodings(void)
{
	const char *p = path("enc.h5");
	shcap_h5 *f = NULL;

	if (shcap_h5_create(p, &f) || shcap_h5_mkgroup(f, "/enc")) {
		ok(0, "create a file for the encodings: %s", shcap_errmsg());
		shcap_h5_abort(f);
		return;
	}
	test_encoded_strings(f);
	test_encoded_numbers(f);
	test_int_refusals(f);
	test_value_refusals(f);
	shcap_h5_abort(f);
}

int main(void)
{
	snprintf(dir, sizeof dir, "/tmp/t-h5io.XXXXXX");
	if (!mkdtemp(dir)) {
		perror("mkdtemp");
		return 1;
	}
	test_round_trip();
	test_pipe();
	test_bad_input();
	test_failed_writes();
	test_series();
	test_history_and_copy();
	test_encodings();
	{
		char cmd[128];
		snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
		if (system(cmd) != 0)
			printf("# could not remove %s\n", dir);
	}
	return done_testing();
}
