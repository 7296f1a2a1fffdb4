/* The attributes of /scene, their ranges and defaults, and their reader and writer.
 * Interface: params.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bodies.h"
#include "capsule.h"
#include "membrane.h"
#include "params.h"
#include "status.h"

enum kind { REAL, FLAG, LAW, FLOW, METHOD, VEC3 };

struct row {
	struct shcap_params_attr a;
	enum kind kind;
	size_t offset; /* of the value in struct shcap_run_params */
	int may_differ; /* on --resume */
};

#define AT(member) offsetof(struct shcap_run_params, member)
#define REQUIRED NAN

/* The ranges are those of the options of shcap-step (and of shcap-mesh --height), so a
 * file holds nothing the tools would not have accepted. The end and the bounds that stop
 * a run may change on --resume (a run stopped by a bound continues with a looser one). */
static const struct row rows[] = {
	{ { "ca", "--ca", "1", 1e-6, 1e3, REQUIRED }, REAL, AT(scene.ca), 0 },
	{ { "omega", "--omega", "1", 0, 1e3, REQUIRED }, REAL, AT(scene.omega), 0 },
	/* files before relaxation runs were all in shear */
	{ { "flow", "--flow", NULL, 0, 0, SHCAP_FLOW_SHEAR }, FLOW, AT(scene.flow), 0 },
	{ { "wall", "--no-wall", NULL, 0, 1, REQUIRED }, FLAG, AT(scene.wall), 0 },
	{ { "law", "--law", NULL, 0, 0, REQUIRED }, LAW, AT(scene.law), 0 },
	{ { "skalak_c", "--skalak-c", "1", -0.499, 1e4, REQUIRED }, REAL, AT(scene.skalak_c), 0 },
	/* files before the viscosity contrast were all of lambda 1 */
	{ { "lambda", "--lambda", "1", 0.01, 1000, 1 }, REAL, AT(scene.lambda), 0 },
	/* files before the bending load had none */
	{ { "bending", "--bending", "Gs*a^2", 0, 1e3, 0 }, REAL, AT(scene.kb), 0 },
	{ { "spontaneous_curvature", "--spontaneous-curvature", "1/a", -100, 100, 0 }, REAL,
	  AT(scene.c0), 0 },
	/* files before the density difference were neutrally buoyant: G = (0, 0, 0) */
	{ { "gravity", "--gravity", "1", 0, SHCAP_SCENE_GRAVITY_MAX, 0 }, VEC3,
	  AT(scene.gravity), 0 },
	{ { "height", NULL, "a", 0, 1e6, REQUIRED }, REAL, AT(height), 0 },
	{ { "t_end", "--t-end", "1/gamma_max", 1e-9, SHCAP_PARAMS_T_END_MAX, REQUIRED }, REAL,
	  AT(t_end), 1 },
	{ { "dt_out", "--dt-out", "1/gamma_max", 1e-9, 1e7, REQUIRED }, REAL, AT(dt_out), 0 },
	{ { "tol", "--tol", "a", 1e-14, 0.1, REQUIRED }, REAL, AT(tol), 0 },
	/* files of shcap 0.1.0 before the quadrature rungs integrated at the fine degree */
	{ { "quad_tol", "--quad-tol", "1", 0, 0.1, 0 }, REAL, AT(quad_tol), 0 },
	{ { "method", "--method", NULL, 0, 0, REQUIRED }, METHOD, AT(method), 0 },
	/* files before several bodies had one: the default contact gap */
	{ { "contact_gap", "--contact-gap", "a", 1e-6, 0.5, SHCAP_BODIES_GAP_MIN }, REAL,
	  AT(contact_gap), 0 },
	{ { "max_volume_drift", "--max-volume-drift", "1", 1e-14, 1, REQUIRED }, REAL,
	  AT(limits.max_volume_drift), 1 },
	{ { "max_top_energy", "--max-top-energy", "1", 1e-16, 1, REQUIRED }, REAL,
	  AT(limits.max_top_energy), 1 },
	/* no option: the default 1e-9 of every run so far; a sensible bound still */
	{ { "min_step", NULL, "1/gamma_max", 1e-15, 1, REQUIRED }, REAL, AT(limits.min_step), 1 },
};
enum { NROWS = sizeof rows / sizeof rows[0] };

static const char *const law_names[] = { "neo-hookean", "skalak", "tension" };
static const char *const flow_names[] = { "shear", "none" };

static double *real_at(const struct shcap_run_params *par, const struct row *r)
{
	return (double *)((char *)par + r->offset);
}

static int *int_at(const struct shcap_run_params *par, const struct row *r)
{
	return (int *)((char *)par + r->offset);
}

const struct shcap_params_attr *shcap_params_attr(const char *name)
{
	for (int i = 0; i < NROWS; i++)
		if (!strcmp(rows[i].a.name, name))
			return &rows[i].a;
	return NULL;
}

void shcap_params_defaults(struct shcap_run_params *par)
{
	memset(par, 0, sizeof *par);
	par->scene.wall = 1;
	par->scene.law = SHCAP_LAW_NEOHOOKEAN;
	par->scene.skalak_c = 1;
	par->scene.lambda = 1;
	par->tol = 1e-5;
	par->quad_tol = SHCAP_CAPSULE_QUAD_TOL;
	par->contact_gap = SHCAP_BODIES_GAP_MIN;
	par->method = SHCAP_METHOD_IMEX4;
	par->limits = (struct shcap_stepper_limits){ 1e-2, 1e-3, 1e-9 };
}

/* The name of value v of a name attribute, NULL if v names nothing. */
static const char *choice(enum kind kind, int v)
{
	if (kind == LAW)
		return v >= 0 && v < 3 ? law_names[v] : NULL;
	if (kind == FLOW)
		return v >= 0 && v < 2 ? flow_names[v] : NULL;
	if (v < 0 || shcap_stepper_method_parse(shcap_stepper_method_name(v)) != v)
		return NULL;
	return shcap_stepper_method_name(v);
}

static const char *name_of(const struct shcap_run_params *par, const struct row *r)
{
	return choice(r->kind, *int_at(par, r));
}

static int check_row(const struct shcap_run_params *par, const struct row *r)
{
	const char *opt = r->a.option ? r->a.option : "";
	double v;

	if (r->kind == LAW || r->kind == FLOW || r->kind == METHOD) {
		if (!name_of(par, r))
			return shcap_error(SHCAP_EINVAL, "/scene@%s = %d is not a known %s",
			                   r->a.name, *int_at(par, r), r->a.name);
		return 0;
	}
	if (r->kind == VEC3) {
		const double *g = real_at(par, r);
		v = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
		/* a nan component makes the length nan, refused below; so does an infinite one */
		if (!(v >= r->a.min && v <= r->a.max))
			return shcap_error(SHCAP_EINVAL, "/scene@%s = (%g, %g, %g): its length %g is "
			                   "outside [%g, %g]%s%s%s", r->a.name, g[0], g[1], g[2], v,
			                   r->a.min, r->a.max, *opt ? " (shcap-step " : "", opt,
			                   *opt ? ")" : "");
		return 0;
	}
	v = r->kind == FLAG ? *int_at(par, r) : *real_at(par, r);
	/* !(v >= min) also refuses nan */
	if (!(v >= r->a.min && v <= r->a.max))
		return shcap_error(SHCAP_EINVAL, "/scene@%s = %g is outside [%g, %g]%s%s%s",
		                   r->a.name, v, r->a.min, r->a.max, *opt ? " (shcap-step " : "",
		                   opt, *opt ? ")" : "");
	return 0;
}

int shcap_params_check(const struct shcap_run_params *par)
{
	int st;

	for (int i = 0; i < NROWS; i++)
		if ((st = check_row(par, &rows[i])))
			return st;
	/* without flow the velocity scale is Gs/mu: Ca is 1 by definition, nothing oscillates */
	if (par->scene.flow == SHCAP_FLOW_NONE && (par->scene.ca != 1 || par->scene.omega != 0))
		return shcap_error(SHCAP_EINVAL, "/scene@flow = none with ca = %g and omega = %g "
		                   "(without flow ca is 1 and omega 0)", par->scene.ca,
		                   par->scene.omega);
	if (!(par->t_end / par->dt_out <= SHCAP_PARAMS_OUTPUTS_MAX))
		return shcap_error(SHCAP_EINVAL, "/scene: dt_out = %g up to t_end = %g would store "
		                   "%.3g states, more than %g", par->dt_out, par->t_end,
		                   par->t_end / par->dt_out, SHCAP_PARAMS_OUTPUTS_MAX);
	return 0;
}

static int write_row(shcap_h5 *f, const struct shcap_run_params *par, const struct row *r)
{
	const char *g = "/scene";

	switch (r->kind) {
	case REAL: return shcap_h5_set_double(f, g, r->a.name, *real_at(par, r),
	                                      shcap_scene_units(&par->scene, r->a.units));
	case FLAG: return shcap_h5_set_int(f, g, r->a.name, *int_at(par, r), NULL);
	case VEC3: return shcap_h5_set_vector(f, g, r->a.name, 3, real_at(par, r),
	                                      shcap_scene_units(&par->scene, r->a.units));
	default:   break;
	}
	if (!name_of(par, r))
		return shcap_error(SHCAP_EINVAL, "no %s numbered %d", r->a.name, *int_at(par, r));
	return shcap_h5_set_string(f, g, r->a.name, name_of(par, r));
}

int shcap_params_write(shcap_h5 *f, const struct shcap_run_params *par)
{
	int st = shcap_h5_mkgroup(f, "/scene");

	for (int i = 0; i < NROWS && !st; i++)
		st = write_row(f, par, &rows[i]);
	return st;
}

int shcap_params_write_resumed(shcap_h5 *f, const struct shcap_run_params *par)
{
	int st = 0;

	for (int i = 0; i < NROWS && !st; i++)
		if (rows[i].may_differ)
			st = write_row(f, par, &rows[i]);
	return st;
}

/* A name attribute: its index among the choices. */
static int read_name(shcap_h5 *f, const struct row *r, int *out)
{
	char *s = NULL;
	int st = shcap_h5_get_string(f, "/scene", r->a.name, &s);

	if (st)
		return st;
	*out = -1;
	for (int v = 0; choice(r->kind, v); v++)
		if (!strcmp(s, choice(r->kind, v)))
			*out = v;
	if (*out < 0)
		st = shcap_error(SHCAP_EFORMAT, "/scene@%s: unknown %s '%s'", r->a.name, r->a.name, s);
	free(s);
	return st;
}

static int read_row(shcap_h5 *f, struct shcap_run_params *par, const struct row *r)
{
	long v;
	int st;

	/* a required attribute goes to its reader, which tells a missing one from a
	 * damaged group */
	if (!isnan(r->a.absent) && !shcap_h5_has_attr(f, "/scene", r->a.name)) {
		if (r->kind == REAL)
			*real_at(par, r) = r->a.absent;
		else if (r->kind == VEC3)
			for (int k = 0; k < 3; k++)
				real_at(par, r)[k] = r->a.absent;
		else
			*int_at(par, r) = (int)r->a.absent;
		return 0;
	}
	switch (r->kind) {
	case REAL:
		return shcap_h5_get_double(f, "/scene", r->a.name, real_at(par, r));
	case VEC3:
		return shcap_h5_get_vector(f, "/scene", r->a.name, 3, real_at(par, r));
	case FLAG:
		if ((st = shcap_h5_get_int(f, "/scene", r->a.name, &v)))
			return st;
		if (v != 0 && v != 1)
			return shcap_error(SHCAP_EFORMAT, "/scene@%s = %ld is neither 0 nor 1",
			                   r->a.name, v);
		*int_at(par, r) = (int)v;
		return 0;
	default:
		return read_name(f, r, int_at(par, r));
	}
}

int shcap_params_read(shcap_h5 *f, struct shcap_run_params *par)
{
	int st;

	memset(par, 0, sizeof *par);
	if (!shcap_h5_has(f, "/scene"))
		return shcap_error(SHCAP_EFORMAT, "no group /scene");
	for (int i = 0; i < NROWS; i++)
		if ((st = read_row(f, par, &rows[i])))
			return st;
	/* a value out of range is a damaged or hand-edited file, not a bad argument */
	return shcap_params_check(par) ? SHCAP_EFORMAT : 0;
}

/* The value of an attribute as a message shows it. */
static void describe(const struct shcap_run_params *par, const struct row *r, char *buf,
                     size_t len)
{
	if (r->kind == REAL)
		snprintf(buf, len, "%.15g", *real_at(par, r));
	else if (r->kind == VEC3)
		snprintf(buf, len, "%.15g,%.15g,%.15g", real_at(par, r)[0], real_at(par, r)[1],
		         real_at(par, r)[2]);
	else if (r->kind == FLAG)
		snprintf(buf, len, "%d", *int_at(par, r));
	else
		snprintf(buf, len, "%s", name_of(par, r) ? name_of(par, r) : "?");
}

int shcap_params_compare(const struct shcap_run_params *a, const struct shcap_run_params *b)
{
	char msg[1024], va[80], vb[80];
	size_t k = 0;

	for (int i = 0; i < NROWS; i++) {
		const struct row *r = &rows[i];
		int same = r->kind == REAL ? *real_at(a, r) == *real_at(b, r)
		           : r->kind == VEC3 ? real_at(a, r)[0] == real_at(b, r)[0] &&
		                                 real_at(a, r)[1] == real_at(b, r)[1] &&
		                                 real_at(a, r)[2] == real_at(b, r)[2]
		                           : *int_at(a, r) == *int_at(b, r);
		if (same || r->may_differ || k >= sizeof msg)
			continue;
		describe(b, r, vb, sizeof vb);
		describe(a, r, va, sizeof va);
		k += snprintf(msg + k, sizeof msg - k, "%s %s %s (given %s)", k ? "," : "",
		              r->a.name, vb, va);
	}
	if (!k)
		return 0;
	return shcap_error(SHCAP_EINVAL, "--resume: the parameters differ from the run's "
	                   "/scene:%s", msg);
}
