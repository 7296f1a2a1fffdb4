/* The particle stresslet with a viscosity contrast (moments.c, add_double_layer): exact
 * Stokes flows past a sphere fed through shcap_moments_eval_lambda(), the function
 * shcap-moments calls, as a state on the grid (positions and velocity as coefficients of
 * degree p, the load on the degree-q grid).
 *
 * Einstein (1906; Batchelor 1970, J. Fluid Mech. 41, 545; Kim & Karrila 1991,
 * Microhydrodynamics, ch. 2): a rigid sphere of radius a held fixed in the pure strain
 * u∞ = E·r has the stresslet S = (20/3) π μ a³ E.
 * Taylor (1932, Proc. R. Soc. Lond. A 138, 41): a spherical drop of viscosity λμ in the
 * same strain (the limit Ca → 0, where it stays spherical) has
 * S = (4/3) π μ a³ (2 + 5λ)/(1 + λ) E, Taylor's emulsion viscosity
 * μ_eff = μ (1 + φ (1 + 5λ/2)/(1 + λ)).
 * The fields (Lamb's general solution, Lamb 1932 Hydrodynamics §335; Happel & Brenner 1965
 * §3.2; derived for this test with sympy), r = x − c, s = |r|, q = r·E·r, μ = 1:
 *     outside  u = E r + A a³ q r/s⁵ + B a⁵ (E r/s⁵ − (5/2) q r/s⁷),  p = 2 A a³ q/s⁵,
 *     inside   u = C E r + (D/a²)(5 s² E r − 2 q r),                  p = 21 λ D q/a²,
 * drop: A = −(2 + 5λ)/(2(1 + λ)), B = −λ/(1 + λ), C = −3/(2(1 + λ)), D = 1/(2(1 + λ)),
 * rigid sphere: A = −5/2, B = −1 and no inside flow. The test does not take them on trust:
 * it checks the Stokes equations (div σ = 0, div u = 0) by central differences and the
 * boundary conditions (velocity continuous, u·n = 0, tangential traction continuous; u = 0
 * on the rigid sphere) at the nodes, which make the solution unique.
 * On the drop, u = (E r − (r̂·E·r̂) r)/(1 + λ), and the traction jump is normal,
 * (σ⁺ − σ⁻)·n = (16 + 19λ)/(2(1 + λ)) (n·E·n) n, so that the load's dipole and the double
 * layer are separately (4π/15) a³ (16 + 19λ)/(1 + λ) E and −(8π/5) a³ (1 − λ)/(1 + λ) E.
 *
 * Units of shcap (moments.h): with μ = γ̇max = 1 in the fields, the load in Gs/a is Ca
 * times the traction, the stresslet in Gs a² Ca times μ a³ E; u is already in a γ̇max. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "moments.h"
#include "sht.h"
#include "status.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Every integrand is band-limited at p = 4, q = 8, so the quadratures are exact up to
 * round-off: achieved at most 2.5e-15 relative (λ = 0.01, printed as "achieved"); 1e-14
 * leaves a factor of 4 and fails for any error in a coefficient of the formula. */
#define RTOL 1e-14

static const double CA = 0.37;   /* any Ca: it scales the double layer against the load */
static const double RAD = 1.1;   /* sphere radius, a */
static const double CEN[3] = { 0.1, 1.8, 0.2 };
/* a general symmetric traceless strain, not aligned with the grid */
static const double E[3][3] = { { 0.3, 0.2, -0.1 }, { 0.2, -0.5, 0.15 }, { -0.1, 0.15, 0.2 } };

struct flow {
	double lambda, A, B, C, D;
	int rigid;        /* a rigid sphere held fixed: no inside flow */
	double U0[3], Om[3]; /* a rigid motion added to the surface velocity */
};

static struct flow drop(double lambda)
{
	return (struct flow){ lambda, -(2 + 5 * lambda) / (2 * (1 + lambda)), -lambda / (1 + lambda),
	                      -3 / (2 * (1 + lambda)), 1 / (2 * (1 + lambda)), 0, { 0 }, { 0 } };
}

static struct flow rigid(void)
{
	return (struct flow){ INFINITY, -2.5, -1, 0, 0, 1, { 0 }, { 0 } };
}

static double qform(const double r[3], double Er[3])
{
	double q = 0;
	for (int i = 0; i < 3; i++) {
		Er[i] = E[i][0] * r[0] + E[i][1] * r[1] + E[i][2] * r[2];
		q += r[i] * Er[i];
	}
	return q;
}

/* Velocity, its gradient G[i][k] = ∂u_i/∂x_k and the pressure at r = x − c; inside the
 * sphere the inner flow, outside the outer one. */
static void flow_at(const struct flow *fl, const double r[3], int inside, double u[3],
                    double G[3][3], double *p)
{
	double Er[3], q = qform(r, Er), s2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
	double s = sqrt(s2), a = RAD, a2 = a * a, a3 = a2 * a, a5 = a3 * a2;
	int i, k;

	if (inside && fl->rigid) {
		memset(u, 0, 3 * sizeof *u), memset(G, 0, 9 * sizeof **G), *p = 0;
		return;
	}
	if (inside) {
		double C = fl->C, D = fl->D / a2;
		for (i = 0; i < 3; i++) {
			u[i] = C * Er[i] + D * (5 * s2 * Er[i] - 2 * q * r[i]);
			for (k = 0; k < 3; k++)
				G[i][k] = C * E[i][k] + D * (10 * r[k] * Er[i] + 5 * s2 * E[i][k] -
				                             4 * Er[k] * r[i] - 2 * q * (i == k));
		}
		*p = 21 * fl->lambda * D * q;
		return;
	}
	{
		double A = fl->A * a3, B = fl->B * a5, s5 = s2 * s2 * s, s7 = s5 * s2, s9 = s7 * s2;
		for (i = 0; i < 3; i++) {
			u[i] = Er[i] + A * q * r[i] / s5 + B * (Er[i] / s5 - 2.5 * q * r[i] / s7);
			for (k = 0; k < 3; k++)
				G[i][k] = E[i][k] +
				          A * (2 * Er[k] * r[i] / s5 + q * (i == k) / s5 - 5 * q * r[i] * r[k] / s7) +
				          B * (E[i][k] / s5 - 5 * (Er[i] * r[k] + Er[k] * r[i]) / s7 -
				               2.5 * q * (i == k) / s7 + 17.5 * q * r[i] * r[k] / s9);
		}
		*p = 2 * A * q / s5;
	}
}

/* σ = −p I + μ (∇u + ∇uᵀ), μ = λ inside the drop, 1 outside. */
static void stress_at(const struct flow *fl, const double r[3], int inside, double S[3][3])
{
	double u[3], G[3][3], p, mu = inside ? fl->lambda : 1;

	flow_at(fl, r, inside, u, G, &p);
	for (int i = 0; i < 3; i++)
		for (int k = 0; k < 3; k++)
			S[i][k] = -p * (i == k) + (inside && fl->rigid ? 0 : mu * (G[i][k] + G[k][i]));
}

/* The surface velocity at r = a n: the inside flow (which is the outside one there)
 * plus the rigid motion U0 + Ω × r. */
static void surface_velocity(const struct flow *fl, const double n[3], double u[3])
{
	double r[3] = { RAD * n[0], RAD * n[1], RAD * n[2] }, G[3][3], p;

	flow_at(fl, r, 1, u, G, &p);
	u[0] += fl->U0[0] + fl->Om[1] * r[2] - fl->Om[2] * r[1];
	u[1] += fl->U0[1] + fl->Om[2] * r[0] - fl->Om[0] * r[2];
	u[2] += fl->U0[2] + fl->Om[0] * r[1] - fl->Om[1] * r[0];
}

/* The load the interface exerts on the fluid, f = −(σ⁺ − σ⁻)·n, in Gs/a (Ca times the
 * traction jump), plus a uniform tension tau's Laplace load −2 tau n/a that a drop's
 * interface also carries (and that the traceless stresslet must not see). */
static void load(const struct flow *fl, const double n[3], double tau, double f[3])
{
	double r[3] = { RAD * n[0], RAD * n[1], RAD * n[2] }, So[3][3], Si[3][3];

	stress_at(fl, r, 0, So);
	stress_at(fl, r, 1, Si);
	for (int i = 0; i < 3; i++) {
		f[i] = -2 * tau * n[i] / RAD;
		for (int k = 0; k < 3; k++)
			f[i] -= CA * (So[i][k] - Si[i][k]) * n[k];
	}
}

/* ---- a state on the grid, built as shcap-moments sees one ---- */

struct state {
	int p, q;
	double *x, *u, *f; /* 3 (p+1)² coefficients, 3 (p+1)², 3 npoints(q) */
};

typedef void vec_fn(const void *ctx, const double n[3], double v[3]);

/* Values of fn at the nodes of the degree-d grid, 3 x npoints(d), component-major; with
 * coef, analysed into 3 x (d+1)² coefficients instead. */
static void on_grid(int d, vec_fn *fn, const void *ctx, double *out, int coef)
{
	shcap_sht *sht = shcap_sht_alloc(d);
	size_t np = shcap_sht_npoints(sht), nc = shcap_sht_ncoef(d);
	int nlat = shcap_sht_nlat(sht), nlon = shcap_sht_nlon(sht);
	const double *ct = shcap_sht_cos_theta(sht), *st = shcap_sht_sin_theta(sht);
	double *g = coef ? malloc(3 * np * sizeof *g) : out;

	for (int j = 0; j < nlat; j++)
		for (int k = 0; k < nlon; k++) {
			double ph = shcap_sht_phi(sht, k), v[3];
			double n[3] = { st[j] * cos(ph), st[j] * sin(ph), ct[j] };
			fn(ctx, n, v);
			for (int c = 0; c < 3; c++)
				g[c * np + (size_t)j * nlon + k] = v[c];
		}
	if (coef) {
		for (int c = 0; c < 3; c++)
			shcap_sht_analyse(sht, g + c * np, out + c * nc);
		free(g);
	}
	shcap_sht_free(sht);
}

static void position_fn(const void *ctx, const double n[3], double x[3])
{
	(void)ctx;
	for (int i = 0; i < 3; i++)
		x[i] = CEN[i] + RAD * n[i];
}

static void velocity_fn(const void *ctx, const double n[3], double u[3])
{
	surface_velocity(ctx, n, u);
}

struct load_ctx { const struct flow *fl; double tau; };

static void load_fn(const void *ctx, const double n[3], double f[3])
{
	const struct load_ctx *c = ctx;
	load(c->fl, n, c->tau, f);
}

/* The state of flow fl on the sphere; u, the surface velocity, degree 3 in n, and the
 * position, degree 1, are exact at p = 4. */
static struct state state_of(const struct flow *fl, double tau)
{
	struct state s = { 4, 8, NULL, NULL, NULL };
	struct load_ctx lc = { fl, tau };
	shcap_sht *sht = shcap_sht_alloc(s.q);
	size_t nc = shcap_sht_ncoef(s.p), nq = shcap_sht_npoints(sht);

	shcap_sht_free(sht);
	s.x = malloc(3 * nc * sizeof *s.x);
	s.u = malloc(3 * nc * sizeof *s.u);
	s.f = malloc(3 * nq * sizeof *s.f);
	on_grid(s.p, position_fn, NULL, s.x, 1);
	on_grid(s.p, velocity_fn, fl, s.u, 1);
	on_grid(s.q, load_fn, &lc, s.f, 0);
	return s;
}

static void state_free(struct state *s)
{
	free(s->x), free(s->u), free(s->f);
}

static int measure(const struct state *s, double lambda, int with_u, struct shcap_moments *m)
{
	shcap_moments_workspace *w = shcap_moments_alloc(s->p, s->q);
	int st = w ? shcap_moments_eval_lambda(w, 0, 1, CA, lambda, s->x, with_u ? s->u : NULL,
	                                       s->f, m)
	           : -1;

	if (st)
		printf("# moments: %s\n", shcap_errmsg());
	shcap_moments_free(w);
	return st;
}

/* max |got − k E| / max |k E| */
static double rel_to_E(const double got[3][3], double k)
{
	double d = 0, e = 0;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			d = fmax(d, fabs(got[i][j] - k * E[i][j]));
			e = fmax(e, fabs(k * E[i][j]));
		}
	return d / e;
}

/* the traceless symmetric part of the load's dipole, as moments.c forms it */
static void dipole_part(const struct shcap_moments *m, double S[3][3])
{
	double tr = (m->dipole[0][0] + m->dipole[1][1] + m->dipole[2][2]) / 3;
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++)
			S[a][b] = 0.5 * (m->dipole[a][b] + m->dipole[b][a]) - (a == b ? tr : 0);
}

/* ---- the fields are Stokes flows satisfying the boundary conditions ---- */

static void check_fields(const struct flow *fl, const char *name)
{
	const double h = 1e-4;
	double div_sigma = 0, div_u = 0, grad = 0, jump_u = 0, un = 0, tang = 0;
	/* points inside and outside the sphere, and on it */
	const double pts[4][3] = { { 0.3, -0.2, 0.5 }, { 0.9, 1.4, -0.7 }, { -2.1, 0.4, 1.3 },
	                           { 0.2, 0.5, -0.6 } };

	for (int t = 0; t < 4; t++) {
		const double *r = pts[t];
		int inside = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] < RAD * RAD;
		double u[3], G[3][3], p, dv[3] = { 0 };
		flow_at(fl, r, inside, u, G, &p);
		for (int k = 0; k < 3; k++) {
			double rp[3] = { r[0], r[1], r[2] }, rm[3] = { r[0], r[1], r[2] };
			double up[3], um[3], Gx[3][3], Sp[3][3], Sm[3][3];
			rp[k] += h, rm[k] -= h;
			flow_at(fl, rp, inside, up, Gx, &p);
			flow_at(fl, rm, inside, um, Gx, &p);
			stress_at(fl, rp, inside, Sp);
			stress_at(fl, rm, inside, Sm);
			for (int i = 0; i < 3; i++) {
				grad = fmax(grad, fabs((up[i] - um[i]) / (2 * h) - G[i][k]));
				dv[i] += (Sp[i][k] - Sm[i][k]) / (2 * h);
			}
		}
		div_u = fmax(div_u, fabs(G[0][0] + G[1][1] + G[2][2]));
		for (int i = 0; i < 3; i++)
			div_sigma = fmax(div_sigma, fabs(dv[i]));
	}
	/* on the surface, at scattered points */
	for (int t = 0; t < 50; t++) {
		double th = M_PI * (t + 0.5) / 50, ph = 2.4 * t;
		double n[3] = { sin(th) * cos(ph), sin(th) * sin(ph), cos(th) };
		double r[3] = { RAD * n[0], RAD * n[1], RAD * n[2] }, ui[3], uo[3], G[3][3], p;
		double So[3][3], Si[3][3], tj[3], tn = 0;
		flow_at(fl, r, 1, ui, G, &p);
		flow_at(fl, r, 0, uo, G, &p);
		stress_at(fl, r, 0, So);
		stress_at(fl, r, 1, Si);
		for (int i = 0; i < 3; i++) {
			tj[i] = 0;
			for (int k = 0; k < 3; k++)
				tj[i] += (So[i][k] - Si[i][k]) * n[k];
			tn += tj[i] * n[i];
			jump_u = fmax(jump_u, fabs(uo[i] - ui[i]));
		}
		un = fmax(un, fabs(uo[0] * n[0] + uo[1] * n[1] + uo[2] * n[2]));
		for (int i = 0; i < 3 && !fl->rigid; i++)
			tang = fmax(tang, fabs(tj[i] - tn * n[i]));
	}
	/* central differences of step 1e-4 on O(1) fields: errors O(1e-8) */
	ok(grad < 1e-7 && div_sigma < 1e-6 && div_u < 1e-14,
	   "%s: the fields are Stokes flows (gradient %.1e, div σ %.1e, div u %.1e)", name, grad,
	   div_sigma, div_u);
	ok(jump_u < 1e-14 && un < 1e-14 && tang < 1e-14,
	   "%s: on r = a: u continuous (%.1e)%s, u·n = 0 (%.1e), tangential traction "
	   "continuous (%.1e)", name, jump_u, fl->rigid ? " and zero" : "", un, tang);
}

/* ---- the stresslets ---- */

static double einstein_check(void)
{
	const double want = 20 * M_PI / 3 * RAD * RAD * RAD * CA;
	struct flow fl = rigid();
	struct state s = state_of(&fl, 0.6); /* with an ambient pressure: isotropic, no effect */
	struct shcap_moments m, m1;
	double S[3][3];

	check_fields(&fl, "rigid sphere");
	/* a rigid sphere's surface does not move: its double layer is zero for any λ */
	ok(!measure(&s, 1000, 1, &m) && !measure(&s, 1, 1, &m1), "rigid sphere: measured at λ = "
	   "1000 and 1");
	printf("# Einstein: achieved %.2g\n", rel_to_E(m.stresslet, want));
	ok(rel_to_E(m.stresslet, want) < RTOL,
	   "Einstein: rigid sphere held fixed in pure strain, S = (20/3) π μ a³ E (λ = 1000)");
	dipole_part(&m, S);
	ok(rel_to_E(S, want) < RTOL && rel_to_E(m1.stresslet, want) < RTOL,
	   "Einstein: all of it the traction's dipole; the same at λ = 1");
	ok_rel(m.dN, 5 * (E[0][0] - 2 * E[1][1] + E[2][2]), RTOL,
	       "Einstein: dN = 5 (E_xx - 2 E_yy + E_zz) (φ-coefficient 5/2 of μ_eff, per strain)");
	state_free(&s);
	return m.stresslet[0][1];
}

static void taylor_check(double lambda, double *s01)
{
	const double a3 = RAD * RAD * RAD, l1 = 1 + lambda;
	const double want = CA * 4 * M_PI / 3 * a3 * (2 + 5 * lambda) / l1;
	const double want_dip = CA * 4 * M_PI / 15 * a3 * (16 + 19 * lambda) / l1;
	const double want_dl = -CA * 8 * M_PI / 5 * a3 * (1 - lambda) / l1;
	struct flow fl = drop(lambda);
	struct state s = state_of(&fl, 0.8);
	struct shcap_moments m;
	double S[3][3], D[3][3];
	char name[64];

	snprintf(name, sizeof name, "Taylor drop λ = %g", lambda);
	check_fields(&fl, name);
	ok(!measure(&s, lambda, 1, &m), "%s: measured", name);
	printf("# %s: achieved %.2g\n", name, rel_to_E(m.stresslet, want));
	ok(rel_to_E(m.stresslet, want) < RTOL,
	   "%s: S = (4/3) π μ a³ (2 + 5λ)/(1 + λ) E (Taylor 1932)", name);
	dipole_part(&m, S);
	ok(rel_to_E(S, want_dip) < RTOL,
	   "%s: load's dipole (4π/15) a³ (16 + 19λ)/(1 + λ) E", name);
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++)
			D[a][b] = m.stresslet[a][b] - S[a][b];
	if (lambda != 1)
		/* the difference of two results, each within RTOL of |S| */
		ok(rel_to_E(D, want_dl) < 2 * RTOL * fabs(want / want_dl),
		   "%s: double layer -Ca (1 - λ) W = -(8π/5) a³ (1 - λ)/(1 + λ) E", name);
	else
		ok(!memcmp(S, m.stresslet, sizeof S), "%s: no double layer, S = the dipole's, bit for bit",
		   name);
	ok_rel(m.dN, (2 + 5 * lambda) / l1 * (E[0][0] - 2 * E[1][1] + E[2][2]), RTOL,
	       "%s: dN = (2 + 5λ)/(1 + λ) (E_xx - 2 E_yy + E_zz)", name);
	if (s01)
		*s01 = m.stresslet[0][1];
	state_free(&s);
}

/* A rigid motion of the surface adds nothing: ∫ n dS = 0 and ∫ (Ω × r) n dS is
 * antisymmetric. */
static void rigid_motion_check(void)
{
	struct flow fl = drop(5), moved = fl;
	struct state s, t;
	struct shcap_moments m, mm;
	double d = 0;

	moved.U0[0] = 0.4, moved.U0[1] = -0.3, moved.U0[2] = 0.2;
	moved.Om[0] = 0.1, moved.Om[1] = -0.5, moved.Om[2] = 0.35; /* the vorticity of a shear */
	s = state_of(&fl, 0);
	t = state_of(&moved, 0);
	ok(!measure(&s, 5, 1, &m) && !measure(&t, 5, 1, &mm), "λ = 5: the drop measured, with "
	   "and without the rigid motion");
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++)
			d = fmax(d, fabs(m.stresslet[a][b] - mm.stresslet[a][b]));
	ok(d < RTOL * fabs(m.stresslet[0][1]) / fabs(E[0][1]),
	   "λ = 5: adding a translation and a rotation to u leaves S unchanged (%.1e)", d);
	state_free(&s), state_free(&t);
}

/* On an ellipsoid with u = E r + Ω × r (r = x − c, any shape): W = ∫ (u n + n u) dS =
 * 2 V E by the divergence theorem, so the double layer is −2 Ca (1 − λ) V E. */
struct ell { double ax[3]; };

static void ell_position(const void *ctx, const double n[3], double x[3])
{
	const struct ell *e = ctx;
	for (int i = 0; i < 3; i++)
		x[i] = CEN[i] + e->ax[i] * (i == 0 ? 0.8 * n[0] + 0.6 * n[1]
		                                  : i == 1 ? -0.6 * n[0] + 0.8 * n[1] : n[2]);
}

static void ell_velocity(const void *ctx, const double n[3], double u[3])
{
	double r[3], x[3], Er[3];
	ell_position(ctx, n, x);
	for (int i = 0; i < 3; i++)
		r[i] = x[i] - CEN[i];
	qform(r, Er);
	u[0] = Er[0] + 0.3 * r[2] - 0.2 * r[1];
	u[1] = Er[1] + 0.2 * r[0] - 0.1 * r[2];
	u[2] = Er[2] + 0.1 * r[1] - 0.3 * r[0];
}

static void ell_load(const void *ctx, const double n[3], double f[3])
{
	(void)ctx; /* any load: it cancels in the difference */
	f[0] = 0.3 * n[0] + 0.2 * n[1] * n[2], f[1] = -0.1 * n[1] + 0.4 * n[0], f[2] = 0.2 * n[2];
}

static void ellipsoid_check(void)
{
	const int p = 4, q = 8;
	const double lambda = 5;
	struct ell e = { { 1.3, 0.9, 0.75 } };
	shcap_sht *sht = shcap_sht_alloc(q);
	size_t nc = shcap_sht_ncoef(p), nq = shcap_sht_npoints(sht);
	double *x = malloc(3 * nc * sizeof *x), *u = malloc(3 * nc * sizeof *u);
	double *f = malloc(3 * nq * sizeof *f), D[3][3];
	shcap_moments_workspace *w = shcap_moments_alloc(p, q);
	struct shcap_moments m1, m5;

	on_grid(p, ell_position, &e, x, 1);
	on_grid(p, ell_velocity, &e, u, 1);
	on_grid(q, ell_load, NULL, f, 0);
	ok(w && !shcap_moments_eval_lambda(w, 0, 1, CA, 1, x, u, f, &m1) &&
	   !shcap_moments_eval_lambda(w, 0, 1, CA, lambda, x, u, f, &m5),
	   "tilted ellipsoid: measured at λ = 1 and 5");
	for (int a = 0; a < 3; a++)
		for (int b = 0; b < 3; b++)
			D[a][b] = m5.stresslet[a][b] - m1.stresslet[a][b];
	printf("# ellipsoid: achieved %.2g\n", rel_to_E(D, -2 * CA * (1 - lambda) * m5.volume));
	ok(rel_to_E(D, -2 * CA * (1 - lambda) * m5.volume) < RTOL,
	   "tilted ellipsoid, u = E r + Ω × r, λ = 5: double layer = -2 Ca (1 - λ) V E "
	   "(divergence theorem)");
	ok_rel(m5.dN - m1.dN, -2 * (1 - lambda) * (E[0][0] - 2 * E[1][1] + E[2][2]), RTOL,
	       "tilted ellipsoid: dN gains -2 (1 - λ)(E_xx - 2 E_yy + E_zz)");
	shcap_moments_free(w);
	shcap_sht_free(sht);
	free(x), free(u), free(f);
}

/* λ = 1: the double layer is not evaluated at all (a NaN velocity does not reach the
 * stresslet); λ ≠ 1 without u: no stresslet, the dipole stays; bad λ refused. */
static void lambda_one_and_errors(void)
{
	struct flow fl = drop(0.2);
	struct state s = state_of(&fl, 0.3);
	size_t nc = shcap_sht_ncoef(s.p);
	shcap_moments_workspace *w = shcap_moments_alloc(s.p, s.q);
	struct shcap_moments a, b, c;
	double *nanu = malloc(3 * nc * sizeof *nanu);

	for (size_t i = 0; i < 3 * nc; i++)
		nanu[i] = NAN;
	ok(w && !shcap_moments_eval(w, 0, 1, CA, s.x, NULL, s.f, &a) &&
	   !shcap_moments_eval_lambda(w, 0, 1, CA, 1, s.x, nanu, s.f, &b),
	   "λ = 1: measured without u and with a NaN velocity");
	ok(!memcmp(a.stresslet, b.stresslet, sizeof a.stresslet) && a.dN == b.dN &&
	   isfinite(b.dN), "λ = 1: a NaN velocity leaves S and dN as without u, bit for bit");
	ok(!shcap_moments_eval_lambda(w, 0, 1, CA, 5, s.x, NULL, s.f, &c),
	   "λ = 5 without u: measured (the stresslet left out)");
	ok(isnan(c.stresslet[0][1]) && isnan(c.dN) && c.dipole[0][1] == a.dipole[0][1],
	   "λ = 5 without u: S and dN NaN, the load's dipole as at λ = 1");
	ok(shcap_moments_eval_lambda(w, 0, 1, CA, -0.5, s.x, s.u, s.f, &c) == SHCAP_EINVAL &&
	   shcap_moments_eval_lambda(w, 0, 1, CA, NAN, s.x, s.u, s.f, &c) == SHCAP_EINVAL,
	   "λ = -0.5 and NaN refused (EINVAL): %s", shcap_errmsg());
	shcap_moments_free(w);
	state_free(&s);
	free(nanu);
}

int main(void)
{
	const double lambdas[] = { 0.01, 0.2, 1, 5, 100 };
	double s_rigid, s_big;

	s_rigid = einstein_check();
	for (size_t i = 0; i < sizeof lambdas / sizeof *lambdas; i++)
		taylor_check(lambdas[i], NULL);
	/* λ → ∞: the drop becomes Einstein's sphere, S(λ) − S(∞) = −4π μ a³ E/(1 + λ) */
	taylor_check(1e6, &s_big);
	ok_rel(s_big, s_rigid, 1e-6, "λ = 1e6: the drop's S_xy is the rigid sphere's within 1e-6 "
	       "(gap 3/(5(1 + λ)) = 6e-7)");
	/* a difference 6e-7 of the values, so round-off 1e-15 of them is 2e-9 of it */
	ok_rel(s_rigid - s_big, 4 * M_PI * RAD * RAD * RAD * CA * E[0][1] / (1 + 1e6), 1e-8,
	       "λ = 1e6: the gap is 4π Ca a³ E_xy/(1 + λ) within 1e-8");
	rigid_motion_check();
	ellipsoid_check();
	lambda_one_and_errors();
	return done_testing();
}
