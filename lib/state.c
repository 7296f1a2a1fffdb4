/* The states of a run in /state (shcap(5)): created empty, appended one by one and
 * flushed, counted, read back, checked and realigned after a kill. Interface: state.h. */
#include <stddef.h>

#include "h5io.h"
#include "scene.h"
#include "state.h"
#include "status.h"

int shcap_state_count(shcap_h5 *f, size_t *n)
{
	return shcap_h5_series_length(f, "/state/t", n);
}

int shcap_state_read(shcap_h5 *f, size_t ncoef, size_t i, double *t, double *x, double *u,
                     double *h)
{
	int st;

	if ((st = shcap_h5_series_read_row(f, "/state/t", i, t, 1)) ||
	    (st = shcap_h5_series_read_row(f, "/state/x", i, x, 3 * ncoef)) ||
	    (u && (st = shcap_h5_series_read_row(f, "/state/u", i, u, 3 * ncoef))) ||
	    (h && (st = shcap_h5_series_read_row(f, "/state/h", i, h, 1))))
		return st;
	return 0;
}

int shcap_state_check(shcap_h5 *f, const char *path, size_t nt, size_t ncoef)
{
	size_t dims[SHCAP_H5_MAXRANK];
	int rank, st;

	if ((st = shcap_h5_shape(f, path, &rank, dims)))
		return st;
	if (rank != 3 || dims[0] != nt || dims[1] != 3 || dims[2] != ncoef)
		return shcap_error(SHCAP_EFORMAT, "dataset %s has the wrong shape, expected "
		                   "%zux3x%zu", path, nt, ncoef);
	return 0;
}

int shcap_state_create(shcap_h5 *f, size_t ncoef, const struct shcap_scene *scene)
{
	const char *tu = shcap_scene_units(scene, SHCAP_U_TIME);
	const char *vu = shcap_scene_units(scene, SHCAP_U_VELOCITY);
	size_t dims[2] = { 3, ncoef };
	int st;

	if ((st = shcap_h5_mkgroup(f, "/state")) ||
	    (st = shcap_h5_series_create(f, "/state/x", 2, dims, "a")) ||
	    (st = shcap_h5_series_create(f, "/state/u", 2, dims, vu)) ||
	    (st = shcap_h5_series_create(f, "/state/h", 0, NULL, tu)) ||
	    (st = shcap_h5_series_create(f, "/state/t", 0, NULL, tu)) ||
	    (st = shcap_h5_set_int(f, "/state", "complete", 0, NULL)))
		return st;
	return 0;
}

/* /state/t is appended last, so its length counts the complete states */
int shcap_state_append(shcap_h5 *f, size_t ncoef, double t, const double *x,
                        const double *u, double h)
{
	int st;

	if ((st = shcap_h5_series_append(f, "/state/x", x, 3 * ncoef)) ||
	    (st = shcap_h5_series_append(f, "/state/u", u, 3 * ncoef)) ||
	    (st = shcap_h5_series_append(f, "/state/h", &h, 1)) ||
	    (st = shcap_h5_series_append(f, "/state/t", &t, 1)))
		return st;
	return shcap_h5_flush(f);
}

/* Realign the series of a partial file on /state/t (a kill between appends). */
int shcap_state_realign(shcap_h5 *f, size_t *n)
{
	const char *names[] = { "/state/x", "/state/u", "/state/h" };
	int st = shcap_state_count(f, n);

	for (int i = 0; i < 3 && !st; i++) {
		size_t len;
		if (!(st = shcap_h5_series_length(f, names[i], &len)) && len < *n)
			*n = len;
	}
	for (int i = 0; i < 3 && !st; i++)
		st = shcap_h5_series_truncate(f, names[i], *n);
	if (!st)
		st = shcap_h5_series_truncate(f, "/state/t", *n);
	if (!st && *n == 0)
		st = shcap_error(SHCAP_EFORMAT, "no state to resume from");
	return st;
}

/* The time of the last complete state: /state/t is appended last (shcap_state_append). */
int shcap_state_last_time(shcap_h5 *f, double *t)
{
	size_t n;
	int st = shcap_state_count(f, &n);

	if (!st && n == 0)
		st = shcap_error(SHCAP_EFORMAT, "no state to resume from");
	return st ? st : shcap_h5_series_read_row(f, "/state/t", n - 1, t, 1);
}
