/* The error estimate through the files (issue 14, shcap(5) /estimate, /moments/estimate,
 * /lag): shcap-moments' library on a run built by hand, its companions the run's states
 * truncated to degree pc and moved by a known G, gives /moments/NAME_err =
 * F |Q - Q_pc| + |Q(x+G) - Q|: exactly |G| for the centroid of a translation G with a
 * truncation that changes nothing, and in general the same combination of the
 * quantities measured here state by state (the time part of the velocity 0, x+G having
 * none); shcap-lag's library on series whose companions are shifted by known amounts
 * gives those shifts (times the largest space factor of the window for the space
 * companion); a companion that cannot be analysed gives NaN. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_math.h>

#include "estimate.h"
#include "h5io.h"
#include "lag.h"
#include "membrane.h"
#include "mesh.h"
#include "moments.h"
#include "run.h"
#include "sht.h"
#include "state.h"
#include "status.h"
#include "scratch.h"
#include "tap.h"
#include "meshes.h"

/* ---- a run with an estimate, built by hand ---- */

#define P 8   /* the run's degree; the companion's is shcap_estimate_degree(8) = 4 */
#define NT 4  /* states, t = 0, 0.5, 1, 1.5 */

static const double U0[3] = { 0.1, 0.02, -0.03 };
static const double STRAIN[3][3] = { { 0.2, 0.1, 0 }, { 0.1, -0.3, 0.05 }, { 0, 0.05, 0.1 } };

struct run_spec {
	double bump;     /* the run's coefficient of degree 5 (order 2) in y; 0: an ellipsoid */
	double stretch;  /* G stretches x along x by stretch t and adds a ripple of degree 6
	                    (stretch t to Y_6^-3 in y) to the translation; 0: a translation */
	int complete;    /* /estimate@complete */
	size_t nt_space; /* states of the space companion (NT: all of them) */
};

/* G's translation at time t, a. */
static void translation(double t, double g[3])
{
	g[0] = 1e-3 * t, g[1] = -2e-3 * t, g[2] = 5e-4 * t;
}

/* F(t_k), made up (the files carry it; nothing here derives it from u). */
static double factor_at(size_t k)
{
	return 0.2 + 0.1 * k;
}


static struct shcap_run_params steady_scene(const shcap_mesh *m)
{
	return (struct shcap_run_params){
		.scene = { .ca = 0.15, .omega = 0, .wall = 1, .law = SHCAP_LAW_NEOHOOKEAN, .lambda = 1 },
		.height = m->height, .t_end = 1.5, .dt_out = 0.5, .tol = 1e-5,
		.method = SHCAP_METHOD_IMEX4, .limits = { 1e-2, 1e-3, 1e-9 }, .contact_gap = 1e-3 };
}

/* The run's state at t (x, u, 3 x ncoef of m): the ellipsoid (with the bump) translating
 * at U0, u = U0 + STRAIN x + the bump's growth; xg its time companion x + G. */
static void run_state(const shcap_mesh *m, const struct run_spec *rs, double t, double *x,
                      double *u, double *xg)
{
	const size_t nc = m->ncoef;
	const double y00 = sqrt(4 * M_PI); /* Y_00 = 1/sqrt(4 pi) */
	double g[3];

	memcpy(x, m->x0, 3 * nc * sizeof *x);
	x[nc + shcap_sht_index(5, 2)] += rs->bump;
	for (int c = 0; c < 3; c++)
		x[c * nc] += U0[c] * t * y00;
	for (int c = 0; c < 3; c++)
		for (size_t i = 0; i < nc; i++)
			u[c * nc + i] = (i == 0 ? U0[c] * y00 : 0) + STRAIN[c][0] * x[i] +
			                STRAIN[c][1] * x[nc + i] + STRAIN[c][2] * x[2 * nc + i];
	/* a velocity of degree 6 that moves the centre of the bumpy shape (U_y through
	 * Y_5^2 n_y Y_6^-3 dS), which the truncated companion does not see */
	u[nc + shcap_sht_index(6, -3)] += 10 * rs->bump;
	memcpy(xg, x, 3 * nc * sizeof *x);
	for (size_t i = 1; i < nc; i++)
		xg[i] *= 1 + rs->stretch * t;
	/* and not only affinely (which would leave the centre's velocity as it was) */
	xg[nc + shcap_sht_index(6, -3)] += rs->stretch * t;
	translation(t, g);
	for (int c = 0; c < 3; c++)
		xg[c * nc] += g[c] * y00;
}

/* The three components of a (degree p) truncated to b (degree pc). */
static void truncate3(int p, const double *a, int pc, double *b)
{
	for (int c = 0; c < 3; c++)
		shcap_sht_resize(p, a + c * shcap_sht_ncoef(p), pc, b + c * shcap_sht_ncoef(pc));
}

static int write_estimate_attrs(shcap_h5 *f, const struct run_spec *rs, int pc)
{
	const char *E = "/estimate";
	int st;

	if ((st = shcap_h5_set_string(f, E, "method", "companion at degree pc scaled by "
	                              "sqrt(tau_p/tau_pc) + accumulated step errors")) ||
	    (st = shcap_h5_set_int(f, E, "space_degree", pc, NULL)) ||
	    (st = shcap_h5_set_int(f, E, "complete", rs->complete, NULL)) ||
	    (st = shcap_h5_set_string(f, E, "status", rs->complete ? "complete"
	                              : "the space companion stopped at t = 1")) ||
	    (st = shcap_h5_set_double(f, E, "seconds", 0.1, "s")))
		return st;
	return shcap_h5_set_int(f, E, "rhs_evals", 100, NULL);
}

/* The run of rs as shcap-step --estimate lays it out (shcap(5)). */
static int write_run(const char *path, const struct run_spec *rs)
{
	const int pc = shcap_estimate_degree(P);
	shcap_mesh *m = ellipsoid_mesh(P), *mc = NULL;
	struct shcap_run_params par;
	double *x = NULL, factor[NT];
	shcap_h5 *f = NULL;
	size_t nc, ncs, nt = NT;
	int st;

	if (!m || (st = shcap_mesh_resize(m, pc, &mc)))
		return shcap_error(SHCAP_EINVAL, "cannot build the meshes");
	par = steady_scene(m);
	nc = m->ncoef, ncs = mc->ncoef;
	if (!(x = malloc((9 * nc + 6 * ncs) * sizeof *x))) {
		st = shcap_error(SHCAP_ENOMEM, "no memory");
		goto done;
	}
	if ((st = shcap_h5_create(path, &f)) || (st = shcap_mesh_write(m, f)) ||
	    (st = shcap_params_write(f, &par)) || (st = shcap_state_create(f, nc, &par.scene)) ||
	    (st = shcap_state_create_in(f, "/estimate/space", ncs, &par.scene, 1)) ||
	    (st = shcap_state_create_in(f, "/estimate/time", nc, &par.scene, 0)))
		goto done;
	for (size_t k = 0; k < NT && !st; k++) {
		double t = 0.5 * k, *u = x + 3 * nc, *xg = u + 3 * nc, *xs = xg + 3 * nc;
		double *us = xs + 3 * ncs;
		run_state(m, rs, t, x, u, xg);
		truncate3(P, x, pc, xs);
		truncate3(P, u, pc, us);
		factor[k] = factor_at(k);
		if (!(st = shcap_state_append(f, nc, t, x, u, 0.1)) && k < rs->nt_space)
			st = shcap_state_append_in(f, "/estimate/space", ncs, t, xs, us, 0.1);
		if (!st)
			st = shcap_state_append_in(f, "/estimate/time", nc, t, xg, NULL, 0);
	}
	if (!st)
		st = shcap_h5_write_doubles(f, "/estimate/space_factor", 1, &nt, factor, "1");
	if (!st && !(st = shcap_h5_set_int(f, "/state", "complete", 1, NULL)) &&
	    !(st = write_estimate_attrs(f, rs, pc)))
		st = shcap_h5_commit(f);
	else
		shcap_h5_abort(f);
done:
	free(x);
	shcap_mesh_free(m);
	shcap_mesh_free(mc);
	return st;
}

/* shcap-moments' library calls on the file in, output out: the run, its estimate read
 * (est), and when complete the companions measured and /moments/estimate written. */
static int moments_of(const char *in, const char *out, struct shcap_moments_estimate *est)
{
	struct shcap_moments_source src;
	struct shcap_moments res[3 * NT];
	shcap_h5 *f = NULL, *g = NULL;
	int st;

	memset(est, 0, sizeof *est);
	if ((st = shcap_h5_open(in, &f)) || (st = shcap_moments_source_read(f, &src)))
		goto done;
	if (!(st = shcap_moments_estimate_read(f, &src, est)) &&
	    !(st = shcap_moments_measure(f, &src, res)) && est->complete &&
	    !(st = shcap_moments_measure(f, &est->space, res + NT)))
		st = shcap_moments_measure(f, &est->time, res + 2 * NT);
	if (!st && !(st = shcap_h5_create(out, &g)) &&
	    !(st = shcap_moments_write(f, &src, res, 0, g)) &&
	    !(est->complete && (st = shcap_moments_estimate_write(&src, est, res, res + NT,
	                                                          res + 2 * NT, g))))
		st = shcap_h5_commit(g);
	else
		shcap_h5_abort(g);
	shcap_moments_source_free(&src);
done:
	shcap_h5_close(f);
	return st;
}

/* What /moments/NAME_err must hold, measured here state by state: Q on the run's state,
 * Q_pc on its truncation at degree pc (a mesh of degree pc, its own velocity and load),
 * Q(x+G) without a velocity. err [NT][4]: volume, centroid y, d_hat, dN; verr [NT][3]
 * the velocity. */
static int expected_errors(const struct run_spec *rs, double err[NT][4], double verr[NT][3])
{
	const int pc = shcap_estimate_degree(P);
	shcap_mesh *m = ellipsoid_mesh(P), *mc = NULL;
	shcap_moments_workspace *wp = NULL, *wc = NULL;
	shcap_membrane *mp = NULL, *mcb = NULL;
	double *x = NULL, *fp = NULL, *fc = NULL;
	int st = m ? shcap_mesh_resize(m, pc, &mc) : SHCAP_ENOMEM;

	if (!st && (!(wp = shcap_moments_alloc(P, m->q)) || !(wc = shcap_moments_alloc(pc, mc->q)) ||
	            !(mp = shcap_membrane_alloc(P, m->q, m->ref, SHCAP_LAW_NEOHOOKEAN, 0)) ||
	            !(mcb = shcap_membrane_alloc(pc, mc->q, mc->ref, SHCAP_LAW_NEOHOOKEAN, 0)) ||
	            !(x = malloc((9 * m->ncoef + 6 * mc->ncoef) * sizeof *x)) ||
	            !(fp = malloc(3 * shcap_membrane_npoints(mp) * sizeof *fp)) ||
	            !(fc = malloc(3 * shcap_membrane_npoints(mcb) * sizeof *fc))))
		st = SHCAP_ENOMEM;
	for (size_t k = 0; k < NT && !st; k++) {
		double t = 0.5 * k, F = factor_at(k), *u = x + 3 * m->ncoef, *xg = u + 3 * m->ncoef;
		double *xs = xg + 3 * m->ncoef, *us = xs + 3 * mc->ncoef;
		struct shcap_moments q, qs, qt;
		run_state(m, rs, t, x, u, xg);
		truncate3(P, x, pc, xs);
		truncate3(P, u, pc, us);
		if ((st = shcap_membrane_load(mp, x, fp, NULL)) ||
		    (st = shcap_moments_eval(wp, t, 1, 0.15, x, u, fp, &q)) ||
		    (st = shcap_membrane_load(mcb, xs, fc, NULL)) ||
		    (st = shcap_moments_eval(wc, t, 1, 0.15, xs, us, fc, &qs)) ||
		    (st = shcap_membrane_load(mp, xg, fp, NULL)) ||
		    (st = shcap_moments_eval(wp, t, 1, 0.15, xg, NULL, fp, &qt)))
			break;
		err[k][0] = F * fabs(q.volume - qs.volume) + fabs(qt.volume - q.volume);
		err[k][1] = F * fabs(q.centroid[1] - qs.centroid[1]) +
		            fabs(qt.centroid[1] - q.centroid[1]);
		err[k][2] = F * fabs(q.d_hat - qs.d_hat) + fabs(qt.d_hat - q.d_hat);
		err[k][3] = F * fabs(q.dN - qs.dN) + fabs(qt.dN - q.dN);
		for (int c = 0; c < 3; c++) /* x+G has no velocity: no time part */
			verr[k][c] = F * fabs(q.velocity[c] - qs.velocity[c]);
	}
	shcap_moments_free(wp), shcap_moments_free(wc);
	shcap_membrane_free(mp), shcap_membrane_free(mcb);
	shcap_mesh_free(m), shcap_mesh_free(mc);
	free(x), free(fp), free(fc);
	return st;
}

/* /moments/NAME of g into v ([NT] or [NT][3]). */
static int read_q(shcap_h5 *g, const char *path, int ncomp, double *v)
{
	size_t dims[2] = { NT, 3 };

	return shcap_h5_read_doubles(g, path, ncomp == 1 ? 1 : 2, dims, v);
}

/* An ellipsoid (degree 1, unchanged by the truncation) moved by a translation G: the
 * centroid's error is |G| exactly, the volume's 0. */
static void check_translation(void)
{
	char *in = scratch_name("t-estimate-files", "run"), *out = scratch_name("t-estimate-files", "mom");
	struct run_spec rs = { 0, 0, 1, NT };
	struct shcap_moments_estimate est;
	double c[NT][3], v[NT], worst = 0, vol = 0;
	shcap_h5 *g = NULL;
	int st;

	st = write_run(in, &rs);
	st = st ? st : moments_of(in, out, &est);
	ok(!st && est.present && est.complete && est.space_degree == 4 && est.space.mesh->p == 4 &&
	   est.time.mesh->p == P && est.time.borrowed_u && !est.space.borrowed_u,
	   "a complete estimate: companions at degree 4 (space) and 8 (time, the run's "
	   "velocity borrowed) (%s)", st ? shcap_errmsg() : "ok");
	shcap_moments_estimate_free(&est);
	shcap_moments_estimate_free(&est);
	ok(!est.factor && !est.space.mesh, "shcap_moments_estimate_free twice is safe");
	st = st ? st : shcap_h5_open(out, &g);
	st = st ? st : read_q(g, "/moments/centroid_err", 3, &c[0][0]);
	st = st ? st : read_q(g, "/moments/volume_err", 1, v);
	for (size_t k = 0; k < NT && !st; k++) {
		double tr[3];
		translation(0.5 * k, tr);
		for (int i = 0; i < 3; i++)
			worst = fmax(worst, fabs(c[k][i] - fabs(tr[i])));
		vol = fmax(vol, v[k]);
	}
	/* exact quadrature (q = 2p): the centroid moves by G to round-off of |x_c| ~ 2,
	 * achieved 4e-16 */
	ok(!st && worst < 1e-14 && c[NT - 1][1] > 1e-3,
	   "translation G: centroid_err = |G| component by component (off by %.1e), space part "
	   "0 (%s)", worst, st ? shcap_errmsg() : "ok");
	/* the volume 4.5 is unchanged by both to round-off, achieved 1e-15 */
	ok(!st && vol < 1e-13, "translation G, a truncation that changes nothing: volume_err "
	   "%.1e = 0", vol);
	shcap_h5_close(g);
	remove(in), remove(out);
	free(in), free(out);
}

/* Things of the output file: the companions' datasets, the factor, attributes, what is
 * left out. */
static void check_layout(shcap_h5 *g)
{
	double F[NT];
	size_t nt = NT;
	char *def = NULL, *units = NULL, *method = NULL;
	long pc = 0;
	int st, same = 1;

	st = shcap_h5_read_doubles(g, "/moments/estimate/space_factor", 1, &nt, F);
	for (size_t k = 0; k < NT && !st; k++)
		same &= F[k] == factor_at(k);
	ok(!st && same, "/moments/estimate/space_factor: /estimate/space_factor copied");
	ok(shcap_h5_has(g, "/moments/estimate/space/d_hat") &&
	   shcap_h5_has(g, "/moments/estimate/space/velocity") &&
	   shcap_h5_has(g, "/moments/estimate/time/dN") &&
	   !shcap_h5_has(g, "/moments/estimate/time/velocity") &&
	   !shcap_h5_has(g, "/moments/estimate/time/u_lat"),
	   "companions' quantities written; the time companion has no velocity, u_lat");
	ok(shcap_h5_has(g, "/moments/velocity_err") && shcap_h5_has(g, "/moments/stresslet_err") &&
	   !shcap_h5_has(g, "/moments/t_err") && !shcap_h5_has(g, "/moments/gamma_err"),
	   "NAME_err for the quantities, none for t and gamma");
	st = shcap_h5_get_string(g, "/moments/centroid_err", "definition", &def);
	st = st ? st : shcap_h5_get_string(g, "/moments/centroid_err", "units", &units);
	st = st ? st : shcap_h5_get_string(g, "/moments/estimate", "method", &method);
	st = st ? st : shcap_h5_get_int(g, "/moments/estimate", "space_degree", &pc);
	ok(!st && strstr(def, "estimated absolute error of centroid: F |Q - Q_pc| + |Q(x+G) - Q|") &&
	   !strcmp(units, "a") && strstr(method, "companion at degree pc") && pc == 4,
	   "centroid_err: definition, units a; /moments/estimate@method copied, @space_degree 4");
	ok(shcap_h5_has(g, "/estimate/space/x") && shcap_h5_has(g, "/estimate/time/x"),
	   "/estimate carried along");
	free(def), free(units), free(method);
}

/* A bumpy run (degree 5: the truncation to 4 changes it) moved by a stretch and a ripple
 * (which would move its centre with the run's velocity, were it measured): the errors
 * are those measured here state by state. */
static void check_combination(void)
{
	char *in = scratch_name("t-estimate-files", "run"), *out = scratch_name("t-estimate-files", "mom");
	struct run_spec rs = { 0.05, 2e-3, 1, NT };
	struct shcap_moments_estimate est;
	double want[NT][4], vwant[NT][3], got[4][NT], c[NT][3], vel[NT][3];
	double d = 0, dv = 0, sp = 0, vmax = 0;
	shcap_h5 *g = NULL;
	int st;

	st = write_run(in, &rs);
	st = st ? st : moments_of(in, out, &est);
	shcap_moments_estimate_free(&est);
	st = st ? st : expected_errors(&rs, want, vwant);
	st = st ? st : shcap_h5_open(out, &g);
	st = st ? st : read_q(g, "/moments/volume_err", 1, got[0]);
	st = st ? st : read_q(g, "/moments/centroid_err", 3, &c[0][0]);
	st = st ? st : read_q(g, "/moments/d_hat_err", 1, got[2]);
	st = st ? st : read_q(g, "/moments/dN_err", 1, got[3]);
	st = st ? st : read_q(g, "/moments/velocity_err", 3, &vel[0][0]);
	ok(!st, "bumpy run, G a stretch and a ripple: moments with the estimate (%s)", st ? shcap_errmsg() : "ok");
	if (st)
		goto done;
	for (size_t k = 0; k < NT; k++) {
		got[1][k] = c[k][1];
		for (int j = 0; j < 4; j++)
			d = fmax(d, fabs(got[j][k] - want[k][j]));
		for (int i = 0; i < 3; i++) {
			dv = fmax(dv, fabs(vel[k][i] - vwant[k][i]));
			vmax = fmax(vmax, vwant[k][i]);
		}
		sp = fmin(sp ? sp : INFINITY, want[k][3]);
	}
	/* the same quadratures in the same order: equal to round-off (achieved 0) */
	ok(d < 1e-13 && sp > 1e-4, "volume, centroid y, d_hat, dN errors = F |Q - Q_pc| + "
	   "|Q(x+G) - Q| measured state by state (off by %.1e; dN_err >= %.2g)", d, sp);
	ok(dv < 1e-13 && vmax > 1e-6, "velocity_err = F |U - U_pc| (up to %.2g), no time part "
	   "(off by %.1e)", vmax, dv);
	check_layout(g);
done:
	shcap_h5_close(g);
	remove(in), remove(out);
	free(in), free(out);
}

/* An incomplete estimate is not measured; companions that are not the run's are refused. */
static void check_refusals(void)
{
	char *in = scratch_name("t-estimate-files", "run"), *out = scratch_name("t-estimate-files", "mom");
	struct run_spec rs = { 0, 0, 0, NT };
	struct shcap_moments_estimate est;
	shcap_h5 *g = NULL;
	int st;

	st = write_run(in, &rs);
	st = st ? st : moments_of(in, out, &est);
	ok(!st && est.present && !est.complete && est.status && strstr(est.status, "stopped"),
	   "@complete 0: present, not complete, its status read (%s)", st ? shcap_errmsg() : "ok");
	shcap_moments_estimate_free(&est);
	st = st ? st : shcap_h5_open(out, &g);
	ok(!st && !shcap_h5_has(g, "/moments/estimate") && !shcap_h5_has(g, "/moments/d_hat_err") &&
	   shcap_h5_has(g, "/moments/d_hat") && shcap_h5_has(g, "/estimate"),
	   "@complete 0: the run's moments, no estimate written, /estimate carried");
	shcap_h5_close(g);

	rs.complete = 1, rs.nt_space = NT - 1;
	st = write_run(in, &rs);
	ok(!st && moments_of(in, out, &est) == SHCAP_EFORMAT &&
	   strstr(shcap_errmsg(), "/estimate/space holds 3 states"),
	   "a space companion with a state fewer: EFORMAT, \"%s\"", shcap_errmsg());
	remove(in), remove(out);
	free(in), free(out);
}

/* ---- shcap-lag: /moments with companions shifted by known amounts ---- */

#define NS 241 /* 6 periods at 40 outputs per period */

static const double OMEGA = 5.0 / 3;
/* the space companion: D^ + A_S, height + B_S t, dN + D_S; the time companion: D^ delayed
 * by TAU_T (a tenth of... of the period below), + A_T, height + C_T t, dN + D_T */
#define A_S 1e-3
#define B_S 2e-4
#define D_S 5e-2
#define A_T 5e-4
#define C_T 3e-5
#define D_T 2e-2
#define TAU_T 0.01 /* in periods */
#define F_WIN 0.3  /* the largest space factor in the window [T, 6T] */

/* Series of t-lag's check_cos2: D^ = 0.05 + 0.2 cos^2(Omega (t - t0)), t0 = 0.13 T, height
 * 2 + 3e-3 t + 0.02 sin(Omega t), dN = 1.5 + 0.4 cos(2 Omega t); delayed by tau (a time),
 * with the offsets a, b t, dd. */
static void series(const double *t, double tau, double a, double b, double dd, double *dh,
                   double *c, double *dn)
{
	const double T = 2 * M_PI / OMEGA;

	for (size_t i = 0; i < NS; i++) {
		double ph = OMEGA * (t[i] - 0.13 * T - tau);
		dh[i] = 0.05 + 0.2 * cos(ph) * cos(ph) + a;
		c[3 * i] = 0.1 * t[i];
		c[3 * i + 1] = 2 + 3e-3 * t[i] + 0.02 * sin(OMEGA * t[i]) + b * t[i];
		c[3 * i + 2] = 0;
		dn[i] = 1.5 + 0.4 * cos(2 * OMEGA * t[i]) + dd;
	}
}

/* The series of one group g of /moments (t, d_hat, dN, centroid). */
static int write_group(shcap_h5 *f, const char *g, const double *t, const double *dh,
                       const double *c, const double *dn)
{
	size_t dims[2] = { NS, 3 };
	char p[4][96];
	int st;

	snprintf(p[0], sizeof p[0], "%s/t", g);
	snprintf(p[1], sizeof p[1], "%s/d_hat", g);
	snprintf(p[2], sizeof p[2], "%s/dN", g);
	snprintf(p[3], sizeof p[3], "%s/centroid", g);
	if ((st = shcap_h5_write_doubles(f, p[0], 1, dims, t, "1/gamma_max")) ||
	    (st = shcap_h5_write_doubles(f, p[1], 1, dims, dh, "1")) ||
	    (st = shcap_h5_write_doubles(f, p[2], 1, dims, dn, "1")))
		return st;
	return shcap_h5_write_doubles(f, p[3], 2, dims, c, "a");
}

/* Helper for tests/t0420-estimate.sh too: /moments of a run with an estimate as
 * shcap-moments writes it, from the series above; broken: the space companion's D^ has a
 * NaN (its analysis fails). The space factor is F_WIN at the window's last output, 0.2
 * elsewhere in it, and 0.9 in the transient (t < T), which must not count. */
static int write_lag_moments(const char *out, int broken)
{
	const double T = 2 * M_PI / OMEGA;
	static double t[NS], dh[NS], c[3 * NS], dn[NS], F[NS];
	size_t n = NS;
	shcap_h5 *f = NULL;
	int st;

	for (size_t i = 0; i < NS; i++) {
		t[i] = i * T / 40;
		F[i] = i == 10 ? 0.9 : i == NS - 1 ? F_WIN : 0.2;
	}
	if ((st = shcap_h5_create(out, &f)) || (st = shcap_h5_mkgroup(f, "/scene")) ||
	    (st = shcap_h5_set_double(f, "/scene", "ca", 0.15, "1")) ||
	    (st = shcap_h5_set_double(f, "/scene", "height", 2, "a")) ||
	    (st = shcap_h5_set_double(f, "/scene", "omega", OMEGA, "1")))
		goto done;
	series(t, 0, 0, 0, 0, dh, c, dn);
	if ((st = write_group(f, "/moments", t, dh, c, dn)) ||
	    (st = shcap_h5_set_double(f, "/moments", "omega", OMEGA, "1")) ||
	    (st = shcap_h5_set_double(f, "/moments", "ca", 0.15, "1")))
		goto done;
	series(t, 0, A_S, B_S, D_S, dh, c, dn);
	if (broken)
		dh[100] = NAN;
	if ((st = write_group(f, "/moments/estimate/space", t, dh, c, dn)))
		goto done;
	series(t, TAU_T * T, A_T, C_T, D_T, dh, c, dn);
	if ((st = write_group(f, "/moments/estimate/time", t, dh, c, dn)) ||
	    (st = shcap_h5_write_doubles(f, "/moments/estimate/space_factor", 1, &n, F, "1")) ||
	    (st = shcap_h5_set_int(f, "/moments/estimate", "space_degree", 4, NULL)))
		goto done;
	st = shcap_h5_commit(f);
	f = NULL;
done:
	shcap_h5_abort(f);
	return st;
}

static int lag_of(const char *path, struct shcap_lag_input *in, struct shcap_lag_result *r,
                  struct shcap_lag_error *err)
{
	struct shcap_lag_params par = { OMEGA, 0, 1, SHCAP_LAG_TOL };
	shcap_h5 *f = NULL;
	int st;

	if (!(st = shcap_h5_open(path, &f)) && !(st = shcap_lag_read(f, in)) &&
	    !(st = shcap_lag_analyse(&in->series, &par, r)))
		st = shcap_lag_estimate(in, &par, r, err);
	shcap_h5_close(f);
	return st;
}

static void check_lag(void)
{
	char *path = scratch_name("t-estimate-files", "lag");
	struct shcap_lag_input in;
	struct shcap_lag_result r;
	struct shcap_lag_error e;
	int st;

	st = write_lag_moments(path, 0);
	st = st ? st : lag_of(path, &in, &r, &e);
	shcap_lag_input_free(&in);
	ok(!st && r.periods == 5 && e.factor == F_WIN, "companions analysed in the window of 5 "
	   "periods, F = %g its largest space factor (the transient's 0.9 left out) (%s)",
	   e.factor, st ? shcap_errmsg() : "ok");
	/* D^_peak of the run and of the delayed time companion each to 6e-9 (t-lag) */
	ok_abs(e.d_hat_peak, F_WIN * A_S + A_T, 5e-8, "d_hat_peak_err = F a_S + a_T");
	/* each lag to 6e-8 at 40 outputs per period (t-lag) */
	ok_abs(e.phase_lag, TAU_T, 5e-7, "phase_lag_err = the time companion's delay, 0.01 T");
	/* linear plus periodic heights, window ends on outputs: exact to round-off */
	ok_abs(e.u_lat_mean, F_WIN * B_S + C_T, 1e-14, "u_lat_mean_err = F b_S + c_T exactly");
	ok_abs(e.dN_mean, F_WIN * D_S + D_T, 1e-12, "dN_mean_err = F d_S + d_T exactly");

	st = write_lag_moments(path, 1);
	st = st ? st : lag_of(path, &in, &r, &e);
	ok(st == SHCAP_EINVAL && strstr(shcap_errmsg(), "space companion") && isnan(e.d_hat_peak) &&
	   isnan(e.phase_lag) && isnan(e.u_lat_mean) && isnan(e.dN_mean) && isfinite(r.d_hat_peak),
	   "a space companion with a NaN: its status, \"%s\", the errors NaN, the run's result "
	   "stands", shcap_errmsg());
	shcap_lag_input_free(&in);
	remove(path);
	free(path);
}

int main(int argc, char **argv)
{
	if (argc >= 3 && !strcmp(argv[1], "--write-run")) {
		struct run_spec rs = { 0.05, 2e-3, argc == 4 && !strcmp(argv[3], "incomplete") ? 0 : 1,
		                       NT };
		int st = write_run(argv[2], &rs);
		if (st)
			fprintf(stderr, "t-estimate-files: %s\n", shcap_errmsg());
		return st ? 1 : 0;
	}
	if (argc >= 3 && !strcmp(argv[1], "--write-lag-moments")) {
		int st = write_lag_moments(argv[2], argc == 4 && !strcmp(argv[3], "broken"));
		if (st)
			fprintf(stderr, "t-estimate-files: %s\n", shcap_errmsg());
		return st ? 1 : 0;
	}
	check_translation();
	check_combination();
	check_refusals();
	check_lag();
	return done_testing();
}
