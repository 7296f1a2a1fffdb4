/* The states of a run in /state (shcap(5)): created empty, appended one by one and
 * flushed, counted, read back, checked and realigned after a kill. Interface: state.h. */
#include <math.h>
#include <stddef.h>
#include <stdio.h>

#include "h5io.h"
#include "scene.h"
#include "state.h"
#include "status.h"

/* A series path "G/NAME" into buf. */
static const char *series(char *buf, size_t len, const char *g, const char *name)
{
	snprintf(buf, len, "%s/%s", g, name);
	return buf;
}

int shcap_state_count_in(shcap_h5 *f, const char *g, size_t *n)
{
	char p[SHCAP_STATE_PATHMAX];
	return shcap_h5_series_length(f, series(p, sizeof p, g, "t"), n);
}

int shcap_state_count(shcap_h5 *f, size_t *n)
{
	return shcap_state_count_in(f, "/state", n);
}

int shcap_state_read_in(shcap_h5 *f, const char *g, size_t ncoef, size_t i, double *t,
                        double *x, double *u, double *h)
{
	char p[SHCAP_STATE_PATHMAX];
	int st;

	if ((st = shcap_h5_series_read_row(f, series(p, sizeof p, g, "t"), i, t, 1)) ||
	    (st = shcap_h5_series_read_row(f, series(p, sizeof p, g, "x"), i, x, 3 * ncoef)) ||
	    (u && (st = shcap_h5_series_read_row(f, series(p, sizeof p, g, "u"), i, u, 3 * ncoef))) ||
	    (h && (st = shcap_h5_series_read_row(f, series(p, sizeof p, g, "h"), i, h, 1))))
		return st;
	return 0;
}

int shcap_state_read(shcap_h5 *f, size_t ncoef, size_t i, double *t, double *x, double *u,
                     double *h)
{
	return shcap_state_read_in(f, "/state", ncoef, i, t, x, u, h);
}

int shcap_state_check(shcap_h5 *f, const char *path, size_t nt, size_t ncoef)
{
	return shcap_state_check_bodies(f, path, nt, 1, ncoef);
}

int shcap_state_check_bodies(shcap_h5 *f, const char *path, size_t nt, int nbody,
                             size_t ncoef)
{
	size_t dims[SHCAP_H5_MAXRANK];
	int rank, st;

	if ((st = shcap_h5_shape(f, path, &rank, dims)))
		return st;
	if (rank != 3 || dims[0] != nt || dims[1] != 3 * (size_t)nbody || dims[2] != ncoef)
		return shcap_error(SHCAP_EFORMAT, "dataset %s has the wrong shape, expected "
		                   "%zux%zux%zu", path, nt, 3 * (size_t)nbody, ncoef);
	return 0;
}

int shcap_state_create_in(shcap_h5 *f, const char *g, size_t ncoef,
                          const struct shcap_scene *scene, int with_uh)
{
	return shcap_state_create_bodies_in(f, g, 1, ncoef, scene, with_uh);
}

int shcap_state_create_gap(shcap_h5 *f)
{
	size_t two = 2;
	int st;

	if ((st = shcap_h5_series_create(f, "/state/gap", 0, NULL, "a")))
		return st;
	return shcap_h5_series_create(f, "/state/gap_pair", 1, &two, "1");
}

int shcap_state_append_gap(shcap_h5 *f, double gap, const int pair[2])
{
	double ij[2] = { pair[0] + 1, pair[1] + 1 };
	int st;

	if (!isfinite(gap))
		return shcap_error(SHCAP_ENUMERIC, "no gap to store (%g)", gap);
	if ((st = shcap_h5_series_append(f, "/state/gap", &gap, 1)))
		return st;
	return shcap_h5_series_append(f, "/state/gap_pair", ij, 2);
}

int shcap_state_create_bodies_in(shcap_h5 *f, const char *g, int nbody, size_t ncoef,
                                 const struct shcap_scene *scene, int with_uh)
{
	const char *tu = shcap_scene_units(scene, SHCAP_U_TIME);
	const char *vu = shcap_scene_units(scene, SHCAP_U_VELOCITY);
	size_t dims[2] = { 3 * (size_t)nbody, ncoef };
	char p[SHCAP_STATE_PATHMAX];
	int st;

	if ((st = shcap_h5_mkgroup(f, g)) ||
	    (st = shcap_h5_series_create(f, series(p, sizeof p, g, "x"), 2, dims, "a")) ||
	    (with_uh && (st = shcap_h5_series_create(f, series(p, sizeof p, g, "u"), 2, dims, vu))) ||
	    (with_uh && (st = shcap_h5_series_create(f, series(p, sizeof p, g, "h"), 0, NULL, tu))) ||
	    (st = shcap_h5_series_create(f, series(p, sizeof p, g, "t"), 0, NULL, tu)) ||
	    (st = shcap_h5_set_int(f, g, "complete", 0, NULL)))
		return st;
	return 0;
}

int shcap_state_create(shcap_h5 *f, size_t ncoef, const struct shcap_scene *scene)
{
	return shcap_state_create_in(f, "/state", ncoef, scene, 1);
}

/* G/t is appended last, so its length counts the complete states */
int shcap_state_append_in(shcap_h5 *f, const char *g, size_t ncoef, double t,
                          const double *x, const double *u, double h)
{
	char p[SHCAP_STATE_PATHMAX];
	int st;

	if ((st = shcap_h5_series_append(f, series(p, sizeof p, g, "x"), x, 3 * ncoef)) ||
	    (u && (st = shcap_h5_series_append(f, series(p, sizeof p, g, "u"), u, 3 * ncoef))) ||
	    (u && (st = shcap_h5_series_append(f, series(p, sizeof p, g, "h"), &h, 1))) ||
	    (st = shcap_h5_series_append(f, series(p, sizeof p, g, "t"), &t, 1)))
		return st;
	return shcap_h5_flush(f);
}

int shcap_state_append(shcap_h5 *f, size_t ncoef, double t, const double *x,
                       const double *u, double h)
{
	return shcap_state_append_in(f, "/state", ncoef, t, x, u, h);
}

/* The series G/x, G/u, G/h and, for several bodies, G/gap and G/gap_pair, that exist,
 * in has[NSERIES]. */
enum { NSERIES = 5 };
static const char *const state_series[NSERIES] = { "x", "u", "h", "gap", "gap_pair" };

static void series_present(shcap_h5 *f, const char *g, int has[NSERIES])
{
	char p[SHCAP_STATE_PATHMAX];

	for (int i = 0; i < NSERIES; i++)
		has[i] = shcap_h5_has(f, series(p, sizeof p, g, state_series[i]));
}

int shcap_state_truncate_in(shcap_h5 *f, const char *g, size_t n)
{
	char p[SHCAP_STATE_PATHMAX];
	int has[NSERIES], st = 0;

	series_present(f, g, has);
	for (int i = 0; i < NSERIES && !st; i++)
		if (has[i])
			st = shcap_h5_series_truncate(f, series(p, sizeof p, g, state_series[i]), n);
	return st ? st : shcap_h5_series_truncate(f, series(p, sizeof p, g, "t"), n);
}

/* Realign the series of group g of a partial file on the shortest (a kill between
 * appends). */
int shcap_state_realign_in(shcap_h5 *f, const char *g, size_t *n)
{
	char p[SHCAP_STATE_PATHMAX];
	int st = shcap_state_count_in(f, g, n), has[NSERIES];

	series_present(f, g, has);
	for (int i = 0; i < NSERIES && !st; i++) {
		size_t len;
		if (has[i] && !(st = shcap_h5_series_length(f, series(p, sizeof p, g, state_series[i]),
		                                              &len)) && len < *n)
			*n = len;
	}
	if (!st)
		st = shcap_state_truncate_in(f, g, *n);
	if (!st && *n == 0)
		st = shcap_error(SHCAP_EFORMAT, "no state to resume from");
	return st;
}

int shcap_state_realign(shcap_h5 *f, size_t *n)
{
	return shcap_state_realign_in(f, "/state", n);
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
