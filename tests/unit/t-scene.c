/* The /scene module: shcap-step's defaults pass the checks; a written scene reads back
 * bit for bit; every attribute out of its range, or the outputs too many, is refused by
 * _check naming the attribute; _compare finds a difference in every attribute but t_end
 * and the limits;
 * each attribute's range is the one shcap-step's options use. TAP on stdout. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "capsule.h"
#include "h5io.h"
#include "membrane.h"
#include "params.h"
#include "status.h"
#include "stepper.h"
#include "tap.h"

/* Every number of /scene: its name and where it lives in the parameters. */
static double *real_of(struct shcap_run_params *p, const char *name)
{
	static const struct { const char *name; size_t off; } at[] = {
		{ "ca", offsetof(struct shcap_run_params, scene.ca) },
		{ "omega", offsetof(struct shcap_run_params, scene.omega) },
		{ "skalak_c", offsetof(struct shcap_run_params, scene.skalak_c) },
		{ "height", offsetof(struct shcap_run_params, height) },
		{ "t_end", offsetof(struct shcap_run_params, t_end) },
		{ "dt_out", offsetof(struct shcap_run_params, dt_out) },
		{ "tol", offsetof(struct shcap_run_params, tol) },
		{ "quad_tol", offsetof(struct shcap_run_params, quad_tol) },
		{ "max_volume_drift", offsetof(struct shcap_run_params, limits.max_volume_drift) },
		{ "max_top_energy", offsetof(struct shcap_run_params, limits.max_top_energy) },
		{ "min_step", offsetof(struct shcap_run_params, limits.min_step) },
	};
	for (size_t i = 0; i < sizeof at / sizeof at[0]; i++)
		if (!strcmp(at[i].name, name))
			return (double *)((char *)p + at[i].off);
	return NULL;
}

static const char *reals[] = { "ca", "omega", "skalak_c", "height", "t_end", "dt_out", "tol",
                               "quad_tol", "max_volume_drift", "max_top_energy", "min_step" };
enum { NREALS = sizeof reals / sizeof reals[0] };

static void paper_scene(struct shcap_run_params *p)
{
	shcap_params_defaults(p);
	p->scene.ca = 0.15, p->scene.omega = 5.0 / 3, p->height = 2;
	p->t_end = 5 * 2 * M_PI / p->scene.omega, p->dt_out = p->t_end / 200;
}

/* Both ends of the attribute's range pass; t_end and dt_out move together so that the
 * number of outputs stays one. */
static int ends_taken(struct shcap_run_params *p, double *v, const struct shcap_params_attr *a)
{
	struct shcap_run_params keep = *p;
	int pass = 1, times = v == &p->t_end || v == &p->dt_out;

	for (int k = 0; k < 2; k++) {
		*v = k ? a->max : a->min;
		if (times)
			p->t_end = p->dt_out = *v;
		pass &= shcap_params_check(p) == 0;
	}
	*p = keep;
	return pass;
}

static void ranges(void)
{
	struct shcap_run_params p;

	paper_scene(&p);
	ok(shcap_params_check(&p) == 0, "the paper's scene with shcap-step's defaults passes");
	for (int i = 0; i < NREALS; i++) {
		const struct shcap_params_attr *a = shcap_params_attr(reals[i]);
		double *v = real_of(&p, reals[i]), keep = *v, bad[3];
		int refused = 0, named = 0;

		if (!ok(a != NULL, "attribute %s is in the table", reals[i]))
			continue;
		bad[0] = a->min - fmax(fabs(a->min) * 1e-9, 1e-300), bad[1] = a->max * (1 + 1e-9);
		bad[2] = NAN;
		for (int k = 0; k < 3; k++) {
			*v = bad[k];
			refused += shcap_params_check(&p) == SHCAP_EINVAL;
			named += strstr(shcap_errmsg(), reals[i]) != NULL;
		}
		refused += ends_taken(&p, v, a);
		*v = keep;
		ok(refused == 4 && named == 3, "%s: just below %g, just above %g and nan refused, "
		   "naming it; the ends of the range taken", reals[i], a->min, a->max);
	}
	p.scene.wall = 2;
	ok(shcap_params_check(&p) == SHCAP_EINVAL, "wall = 2 refused");
	p.scene.wall = 1, p.scene.law = 7;
	ok(shcap_params_check(&p) == SHCAP_EINVAL, "an unknown law refused");
	p.scene.law = SHCAP_LAW_SKALAK, p.method = -1;
	ok(shcap_params_check(&p) == SHCAP_EINVAL, "an unknown method refused");
	paper_scene(&p);
	p.dt_out = p.t_end / (SHCAP_PARAMS_OUTPUTS_MAX * 1.01);
	ok(shcap_params_check(&p) == SHCAP_EINVAL && strstr(shcap_errmsg(), "states"),
	   "more than %g outputs refused", SHCAP_PARAMS_OUTPUTS_MAX);
	ok(shcap_params_attr("ca") && !strcmp(shcap_params_attr("ca")->option, "--ca") &&
	   shcap_params_attr("quad_tol")->absent == 0 && isnan(shcap_params_attr("ca")->absent) &&
	   !shcap_params_attr("nonsense"), "attribute table: options, optional quad_tol");
}

static void round_trip(const char *path)
{
	struct shcap_run_params p, q;
	shcap_h5 *f;
	int st;

	paper_scene(&p);
	p.scene.wall = 0, p.scene.law = SHCAP_LAW_SKALAK, p.scene.skalak_c = 0.3;
	p.method = SHCAP_METHOD_RK8PD, p.quad_tol = 0;
	st = shcap_h5_create(path, &f);
	if (!st && !(st = shcap_params_write(f, &p)))
		st = shcap_h5_commit(f);
	if (!ok(st == 0, "write /scene (%s)", st ? shcap_errmsg() : "ok"))
		return;
	if (!ok(shcap_h5_open(path, &f) == 0, "reopen"))
		return;
	st = shcap_params_read(f, &q);
	ok(st == 0 && shcap_params_compare(&p, &q) == 0 && q.t_end == p.t_end &&
	   q.scene.law == SHCAP_LAW_SKALAK && q.method == SHCAP_METHOD_RK8PD && q.scene.wall == 0,
	   "/scene reads back equal in every attribute (%s)", st ? shcap_errmsg() : "ok");
	shcap_h5_close(f);
}

/* What --resume may change: the end, and the bounds that stop a run. */
static int may_differ(const char *name)
{
	return !strcmp(name, "t_end") || !strcmp(name, "max_volume_drift") ||
	       !strcmp(name, "max_top_energy") || !strcmp(name, "min_step");
}

static void compare(void)
{
	struct shcap_run_params a, b;
	int found = 0;

	paper_scene(&a);
	for (int i = 0; i < NREALS; i++) {
		b = a;
		*real_of(&b, reals[i]) *= 1.5;
		if (may_differ(reals[i]))
			found += shcap_params_compare(&a, &b) == 0;
		else
			found += shcap_params_compare(&a, &b) == SHCAP_EINVAL &&
			         strstr(shcap_errmsg(), reals[i]) != NULL;
	}
	ok(found == NREALS, "--resume: every number but t_end and the limits must agree, and "
	   "is named");
	b = a, b.scene.wall = 0;
	found = shcap_params_compare(&a, &b) == SHCAP_EINVAL;
	b = a, b.scene.law = SHCAP_LAW_SKALAK;
	found += shcap_params_compare(&a, &b) == SHCAP_EINVAL;
	b = a, b.method = SHCAP_METHOD_RKF45;
	found += shcap_params_compare(&a, &b) == SHCAP_EINVAL &&
	         strstr(shcap_errmsg(), "method rkf45 (given imex4)") != NULL;
	ok(found == 3, "--resume: wall, law and method must agree");
}

int main(void)
{
	char dir[] = "/tmp/t-scene.XXXXXX", path[64];

	H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
	if (!mkdtemp(dir))
		return ok(0, "scratch directory"), done_testing();
	snprintf(path, sizeof path, "%s/s.h5", dir);
	ranges();
	round_trip(path);
	compare();
	unlink(path);
	rmdir(dir);
	return done_testing();
}
