/* Fuzz target for the readers of shcap files (libFuzzer; `make fuzz`).
 *
 * One input is one file image. It is handed to shcap_h5_open("-") on standard input,
 * as a tool in a pipe receives it (read whole, checked for the HDF5 signature, opened
 * as a read-only file image), and then read the way the tools read it: /mesh through
 * shcap_mesh_read (with the moments and the membrane load of its initial shape when
 * the degree is small), /scene through shcap_params_read, the first and last states
 * through shcap_state_read, the /moments series as shcap-lag reads them and analysed
 * by shcap_lag_analyse, the root attributes (history, version), and, for a file they
 * all took, the groups the tools copy from input to output (shcap_h5_copy). Every reader must
 * return a status for whatever bytes it is given: a crash, a sanitizer report, a leak
 * or a hang is a bug. The replay also keeps what each reader refused (fuzz_message),
 * which tests/fuzz/regress/EXPECT holds it to.
 *
 * Built with clang -fsanitize=fuzzer,address,undefined (the library with
 * -fsanitize=fuzzer-no-link, so coverage guides the mutations through shcap's own code;
 * HDF5 itself is not instrumented). With -DFUZZ_REPLAY it is instead a plain program,
 * fuzz-replay.c, that feeds the files of tests/fuzz/regress/ through the same function
 * in `make check`. */
#define _GNU_SOURCE /* memfd_create */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>
#include <hdf5.h>

#include "fuzz.h"
#include "h5io.h"
#include "lag.h"
#include "membrane.h"
#include "mesh.h"
#include "moments.h"
#include "run.h"
#include "sht.h"
#include "status.h"

/* Degrees up to which the numerics run on what was read: enough to reach the
 * moments and the membrane load, cheap enough to keep thousands of inputs a second. */
#define NUMERICS_PMAX 6
#define SERIES_MAX 100000  /* longest /moments series read (the tools read any length) */

/* The refusals of the readers of one input, "reader: message" joined by "; " in the
 * order read, and the status of the first; the replay compares them with
 * tests/fuzz/regress/EXPECT. A part that is absent (no /state in a mesh file, no
 * /moments before shcap-moments) is not a refusal. */
static char refusals[1000];
static int first_status;

/* Record that reader refused the input with status st and the message msg. */
static void refuse(const char *reader, int st, const char *msg)
{
	size_t k = strlen(refusals);

	if (!first_status)
		first_status = st;
	snprintf(refusals + k, sizeof refusals - k, "%s%s: %s", k ? "; " : "", reader, msg);
}

/* Put data on standard input (a memory file, rewound), as a pipe would deliver it. */
static int stdin_from(const uint8_t *data, size_t size)
{
	int fd = memfd_create("shcap-fuzz", 0);
	size_t off = 0;

	if (fd < 0)
		return -1;
	while (off < size) {
		ssize_t w = write(fd, data + off, size - off);
		if (w <= 0) {
			close(fd);
			return -1;
		}
		off += (size_t)w;
	}
	if (lseek(fd, 0, SEEK_SET) != 0 || dup2(fd, STDIN_FILENO) < 0) {
		close(fd);
		return -1;
	}
	close(fd);
	return 0;
}

/* The numerics on a shape read from a file: moments (and the load, when there is a
 * law). Degenerate shapes must give a status, not a crash. */
static void measure(const shcap_mesh *m, const double *x, const double *u, int law,
                    double ca)
{
	shcap_moments_workspace *w;
	shcap_membrane *mb;
	struct shcap_moments res;
	double *f = NULL;

	if (m->p > NUMERICS_PMAX)
		return;
	if (!(w = shcap_moments_alloc(m->p, m->q)))
		return;
	mb = law >= 0 ? shcap_membrane_alloc(m->p, m->q, m->ref, law, 1.0) : NULL;
	if (mb && (f = malloc(3 * shcap_membrane_npoints(mb) * sizeof *f)) &&
	    shcap_membrane_load(mb, x, f, NULL)) {
		free(f);
		f = NULL;
	}
	shcap_moments_eval(w, 0, 1, ca > 0 ? ca : 0.1, x, u, f, &res);
	free(f);
	shcap_membrane_free(mb);
	shcap_moments_free(w);
}

/* /state: the count, the first and the last state, as shcap-step --resume and
 * shcap-moments read them. */
static void read_states(shcap_h5 *f, const shcap_mesh *m, int law, double ca)
{
	size_t n = 0, nc = m->ncoef, pick[2];
	double *x = malloc(6 * nc * sizeof *x), *u = x ? x + 3 * nc : NULL, t, h;
	int st;

	if (!x || !shcap_h5_has(f, "/state")) {
		free(x);
		return;
	}
	if ((st = shcap_state_count(f, &n))) {
		refuse("state", st, shcap_errmsg());
		free(x);
		return;
	}
	pick[0] = 0, pick[1] = n ? n - 1 : 0;
	for (int k = 0; k < (n ? 2 : 0); k++) {
		if ((st = shcap_state_read(f, nc, pick[k], &t, x, u, &h))) {
			refuse("state", st, shcap_errmsg());
			break;
		}
		measure(m, x, u, law, ca);
	}
	free(x);
}

/* A 1-d series of /moments, as shcap-lag reads it (NULL when absent or unusable). */
static double *read_series(shcap_h5 *f, const char *path, size_t n)
{
	size_t dims[SHCAP_H5_MAXRANK];
	int rank;
	double *v;

	if (!shcap_h5_has(f, path) || shcap_h5_shape(f, path, &rank, dims) || rank != 1 ||
	    dims[0] != n || !(v = malloc(n * sizeof *v)))
		return NULL;
	if (shcap_h5_read_doubles(f, path, 1, dims, v)) {
		free(v);
		return NULL;
	}
	return v;
}

static void read_moments(shcap_h5 *f)
{
	struct shcap_lag_params par = { 0, 0, 1, SHCAP_LAG_TOL };
	struct shcap_lag_result r;
	size_t dims[SHCAP_H5_MAXRANK], n, want[2];
	double *t, *d, *dn, *c = NULL, *hgt = NULL;
	int rank, st;

	if (!shcap_h5_has(f, "/moments"))
		return;
	if ((st = shcap_h5_shape(f, "/moments/t", &rank, dims))) {
		refuse("moments", st, shcap_errmsg());
		return;
	}
	if (rank != 1 || dims[0] < 2 || dims[0] > SERIES_MAX) {
		refuse("moments", SHCAP_EFORMAT, "/moments/t is not a series of 2 to 100000 times");
		return;
	}
	n = dims[0];
	if (shcap_h5_get_double(f, "/moments", "omega", &par.omega))
		par.omega = 0;
	t = read_series(f, "/moments/t", n);
	d = read_series(f, "/moments/d_hat", n);
	dn = read_series(f, "/moments/dN", n);
	want[0] = n, want[1] = 3;
	if ((c = malloc(3 * n * sizeof *c)) && (hgt = malloc(n * sizeof *hgt)) &&
	    !shcap_h5_read_doubles(f, "/moments/centroid", 2, want, c)) {
		for (size_t i = 0; i < n; i++)
			hgt[i] = c[3 * i + 1];
	} else {
		free(hgt);
		hgt = NULL;
	}
	if (t && d) {
		struct shcap_lag_series s = { n, t, d, hgt, dn };
		if ((st = shcap_lag_analyse(&s, &par, &r)))
			refuse("lag", st, shcap_errmsg());
		par.auto_skip = 1;
		if ((st = shcap_lag_analyse(&s, &par, &r)))
			refuse("lag --auto", st, shcap_errmsg());
	} else
		refuse("moments", SHCAP_EFORMAT, "/moments/t or /moments/d_hat cannot be read");
	free(t), free(d), free(dn), free(c), free(hgt);
}

/* The groups the tools carry from their input to their output (shcap_h5_copy, through
 * memory), into an output in memory that is then dropped. Only for a file the readers
 * took, as in the tools: on damaged attribute tables HDF5 1.10.8 itself crashes while
 * iterating over them (H5A__attr_release_table), which no caller can prevent. */
static void copy_groups(shcap_h5 *f)
{
	static const char *groups[] = { "/mesh", "/scene", "/run", "/state", "/moments", "/lag" };
	shcap_h5 *o = NULL;

	if (shcap_h5_create("-", &o))
		return;
	for (size_t i = 0; i < sizeof groups / sizeof groups[0]; i++) {
		int st = shcap_h5_has(f, groups[i]) ? shcap_h5_copy(f, groups[i], o) : 0;
		if (st)
			refuse("copy", st, shcap_errmsg());
	}
	shcap_h5_abort(o);
}

/* Every HDF5 object a reader opened must be closed again on every path, error paths
 * included: a leaked identifier keeps the file open (and its memory) for the rest of
 * the process, which LeakSanitizer cannot see (HDF5 still holds it). */
static void check_closed(void)
{
	ssize_t n = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL);

	if (n != 0) {
		fprintf(stderr, "fuzz-read: %zd HDF5 objects left open after shcap_h5_close\n", n);
		abort();
	}
}

const char *fuzz_message(void) { return refusals; }

/* Whatever the readers say, say nothing: only crashes count. Returns the status of
 * the first reader that refused the file (0 when all of them took it) and keeps every
 * refusal (fuzz_message), for the replay. */
int fuzz_read_image(const uint8_t *data, size_t size)
{
	struct shcap_run_params par;
	shcap_mesh *m = NULL;
	shcap_h5 *f = NULL;
	char *s = NULL;
	double ca;
	long v;
	int st, law = -1, taken;

	refusals[0] = 0, first_status = 0;
	if (stdin_from(data, size))
		return shcap_error(SHCAP_EIO, "cannot put the input on standard input");
	if ((st = shcap_h5_open("-", &f))) {
		refuse("open", st, shcap_errmsg());
		return st;
	}
	if (!shcap_h5_get_string(f, "/", "history", &s))
		free(s);
	if (!shcap_h5_get_string(f, "/", "shcap_version", &s))
		free(s);
	shcap_h5_get_int(f, "/state", "complete", &v);
	if ((st = shcap_params_read(f, &par)))
		refuse("scene", st, shcap_errmsg());
	else
		law = par.scene.law;
	if ((st = shcap_mesh_read(f, &m)))
		refuse("mesh", st, shcap_errmsg());
	taken = !first_status; /* a mesh with its scene, what a tool takes */
	ca = law >= 0 ? par.scene.ca : 0; /* par is not set when /scene was refused */
	if (m) {
		measure(m, m->x0, NULL, law, ca);
		read_states(f, m, law, ca);
	}
	read_moments(f);
	if (taken) /* as the tools do: they copy what their readers took */
		copy_groups(f);
	shcap_mesh_free(m);
	shcap_h5_close(f);
	check_closed();
	return first_status;
}

void fuzz_init(void)
{
	gsl_set_error_handler_off();
	H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
}

#ifndef FUZZ_REPLAY
int LLVMFuzzerInitialize(int *argc, char ***argv)
{
	(void)argc, (void)argv;
	fuzz_init();
	return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	fuzz_read_image(data, size);
	return 0;
}
#endif
