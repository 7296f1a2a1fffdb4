/* Unit tests of the double-layer kernels of lib/green over closed surfaces above the wall
 * (green.h header comment): the rigid-motion identity, the rigid rotation, the Lorentz
 * reciprocal identity that joins the single and the double layer, no slip of the
 * double-layer potential, the adjoint's volume mode, and the second-kind equation of a
 * rigid sphere for several viscosity ratios. Two surfaces: the unit sphere and the
 * deformed sphere of surface.h, both centred at height 2 (lowest point 1 and 1.15).
 *
 * Targets off the surface: the spectral surface quadrature (degree-p positions, degree-q
 * grid, DESIGN §3) as the solver sees a capsule. Targets on the surface: the parameter
 * sphere rotated so that the target is its pole, Gauss-Legendre in the polar angle α
 * itself (not cos α) times the trapezoidal rule in β: dS = |N/sin θ| sin α dα dβ, and
 * the 1/r of both kernels (D0 = 6 (r·n) r r/r⁵ with r·n = O(r²) is O(1/r), like G0)
 * times sin α is smooth in (α, β), so this plain rule converges spectrally, with the
 * surface and its normal in closed form. */
#include <math.h>
#include <stdlib.h>

#include "green.h"
#include "sht.h"
#include "tap.h"
#include "surface.h"

#define W 1 /* wall-normal index */

static const double CEN[3] = { 0, 2, 0 };       /* centre of both surfaces */
static const double HGT = 2;                    /* its height, the par of shape_deformed */

/* ---- kernels: a kernel is (target x0, its normal n0, source x, its normal n) → 9
 * values; what a test integrates over the source (or, for the adjoint, the target). */
typedef void integrand_fn(const double x0[3], const double n0[3], const double x[3],
                          const double n[3], const void *par, double out[9]);

struct kpar {
	int wall;         /* Blake (1) or free space (0) */
	double om[3];     /* rotation rate of the rigid-rotation density */
	double z[3], c[3]; /* pole and strength of the Stokeslet flow of the Lorentz tests */
	double sgn;       /* +1 interior flow (pole outside S), −1 exterior flow */
	double lam;       /* viscosity ratio (second-kind equation) */
	int motion;       /* second-kind: 0 translation, 1 rotation, 2 held in a stream */
};

static void dl(int wall, const double x0[3], const double x[3], const double n[3],
               double D[9])
{
	if (wall) {
		shcap_green_blake_double_layer(x0, x, n, D);
	} else {
		const double r[3] = { x0[0] - x[0], x0[1] - x[1], x0[2] - x[2] };
		shcap_green_double_layer(r, n, D);
	}
}

static void sl(int wall, const double x0[3], const double x[3], double S[9])
{
	if (wall) {
		shcap_green_blake(x0, x, S);
	} else {
		const double r[3] = { x0[0] - x[0], x0[1] - x[1], x0[2] - x[2] };
		shcap_green_stokeslet(r, S);
	}
}

static void stress(int wall, const double x[3], const double y[3], double T[27])
{
	if (wall) {
		shcap_green_blake_stress(x, y, T);
	} else {
		const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
		shcap_green_stresslet(r, T);
	}
}

static void matvec(const double A[9], const double v[3], double out[3])
{
	for (int j = 0; j < 3; j++)
		out[j] = A[3 * j] * v[0] + A[3 * j + 1] * v[1] + A[3 * j + 2] * v[2];
}

static void cross(const double a[3], const double b[3], double out[3])
{
	out[0] = a[1] * b[2] - a[2] * b[1];
	out[1] = a[2] * b[0] - a[0] * b[2];
	out[2] = a[0] * b[1] - a[1] * b[0];
}

/* ∫ D(x0, x; n) dS(x): the matrix of the rigid-motion identity. */
static void k_identity(const double x0[3], const double n0[3], const double x[3],
                       const double n[3], const void *par, double out[9])
{
	(void)n0;
	dl(((const struct kpar *)par)->wall, x0, x, n, out);
}

/* ∫ D(x0, x; n)·(ω × (x − c)) dS(x). */
static void k_rotation(const double x0[3], const double n0[3], const double x[3],
                       const double n[3], const void *par, double out[9])
{
	const struct kpar *k = par;
	const double d[3] = { x[0] - CEN[0], x[1] - CEN[1], x[2] - CEN[2] };
	double D[9], u[3];

	(void)n0;
	dl(k->wall, x0, x, n, D);
	cross(k->om, d, u);
	matvec(D, u, out);
}

/* The flow of the Stokeslet c at the pole z, u = S(x, z)·c, and its traction on S with
 * the outward normal n, f_i = T_ilk(x, z) c_l n_k (μ = 1). */
static void stokeslet_flow(int wall, const double z[3], const double c[3],
                           const double x[3], const double n[3], double u[3], double f[3])
{
	double S[9], T[27];

	sl(wall, x, z, S);
	matvec(S, c, u);
	stress(wall, x, z, T);
	for (int i = 0; i < 3; i++) {
		f[i] = 0;
		for (int l = 0; l < 3; l++)
			for (int k = 0; k < 3; k++)
				f[i] += T[9 * i + 3 * l + k] * c[l] * n[k];
	}
}

/* sgn (∫ S(x0, x)·f dS − ∫ D(x0, x; n)·u dS) of the Stokeslet flow (header comment:
 * 8π u(x0), 4π u(x0) or 0). */
static void k_lorentz(const double x0[3], const double n0[3], const double x[3],
                      const double n[3], const void *par, double out[9])
{
	const struct kpar *k = par;
	double u[3], f[3], S[9], D[9], a[3], b[3];

	(void)n0;
	stokeslet_flow(k->wall, k->z, k->c, x, n, u, f);
	sl(k->wall, x0, x, S);
	dl(k->wall, x0, x, n, D);
	matvec(S, f, a);
	matvec(D, u, b);
	for (int j = 0; j < 3; j++)
		out[j] = k->sgn * (a[j] - b[j]);
}

/* The adjoint's volume mode, integrated over the target x0 for a fixed source x:
 * n_j(x0) D_ji(x0, x; n(x)). The roles are swapped by the caller: here the rotated
 * grid's pole is the source, passed as x0/n0, and the integration point is x. */
static void k_adjoint(const double xs[3], const double ns[3], const double xt[3],
                      const double nt[3], const void *par, double out[9])
{
	double D[9];

	dl(((const struct kpar *)par)->wall, xt, xs, ns, D);
	for (int i = 0; i < 3; i++)
		out[i] = nt[0] * D[i] + nt[1] * D[3 + i] + nt[2] * D[6 + i];
}

/* Right-hand side of the second-kind equation (green.h; Ca = 1, free space) for a rigid
 * sphere of radius 1 centred at CEN, with its exact surface velocity and load
 * f = −(σ_out − σ_in)·n (inside: rigid motion, no stress):
 *   translating with U:        u = U,          σ_out·n = −3U/2,     f = 3U/2;
 *   rotating with Ω:           u = Ω × n,      σ_out·n = −3 Ω × n,  f = 3 Ω × n;
 *   held fixed in a stream U:  u = 0, u∞ = U,  σ_out·n = +3U/2,     f = −3U/2.
 * Integrand of 1/(4π(1+λ)) ∫ G·f dS + (1−λ)/(4π(1+λ)) ∫ D·u dS; the caller adds
 * 2/(1+λ) u∞ and compares with u(x0). */
static void rigid_sphere(const struct kpar *k, const double x[3], const double n[3],
                         double u[3], double f[3], double uinf[3])
{
	static const double U[3] = { 0.3, -0.7, 0.4 };

	(void)x;
	for (int d = 0; d < 3; d++)
		u[d] = f[d] = uinf[d] = 0;
	if (k->motion == 0) {
		for (int d = 0; d < 3; d++)
			u[d] = U[d], f[d] = 1.5 * U[d];
	} else if (k->motion == 1) {
		cross(k->om, n, u);
		for (int d = 0; d < 3; d++)
			f[d] = 3 * u[d];
	} else {
		for (int d = 0; d < 3; d++)
			uinf[d] = U[d], f[d] = -1.5 * U[d];
	}
}

static void k_second_kind(const double x0[3], const double n0[3], const double x[3],
                          const double n[3], const void *par, double out[9])
{
	const struct kpar *k = par;
	double u[3], f[3], uinf[3], G[9], D[9], a[3], b[3];
	const double r[3] = { x0[0] - x[0], x0[1] - x[1], x0[2] - x[2] };

	(void)n0;
	rigid_sphere(k, x, n, u, f, uinf);
	shcap_green_stokeslet(r, G);
	shcap_green_double_layer(r, n, D);
	matvec(G, f, a);
	matvec(D, u, b);
	for (int j = 0; j < 3; j++)
		out[j] = (a[j] + (1 - k->lam) * b[j]) / (4 * M_PI * (1 + k->lam));
}

/* ---- off-surface: the spectral surface quadrature on the degree-q grid ---- */

struct grid {
	size_t n;
	double *x, *nrm, *w; /* positions, unit normals (3 x n), weights dS (n) */
};

/* Nodes of the degree-q grid: positions from the degree-p coefficients, the normal and
 * the area element N/sin θ from the gradient synthesis (surf_load with the load n), and
 * the weights area_weight(j) |N|/sin θ (sum = area). */
static void grid_init(struct grid *g, int p, int q, shape_fn *shape, const void *spar)
{
	struct surf S;
	double p0 = 1;

	surf_init(&S, p, q, shape, spar);
	surf_load(&S, load_normal, &p0);
	size_t n = S.npq, ncq = shcap_sht_ncoef(q);
	double *c = malloc(ncq * sizeof *c);
	g->n = n;
	g->x = malloc(3 * n * sizeof(double));
	g->nrm = malloc(3 * n * sizeof(double));
	g->w = malloc(n * sizeof(double));
	for (int d = 0; d < 3; d++) {
		shcap_sht_resize(p, S.xc + d * S.ncp, q, c);
		shcap_sht_synthesise(S.sq, c, g->x + d * n);
	}
	int nlon = shcap_sht_nlon(S.sq);
	for (size_t i = 0; i < n; i++) {
		const double *v = S.fdS;
		double J = sqrt(v[i] * v[i] + v[n + i] * v[n + i] + v[2 * n + i] * v[2 * n + i]);
		for (int d = 0; d < 3; d++)
			g->nrm[d * n + i] = v[d * n + i] / J;
		g->w[i] = J * shcap_sht_area_weight(S.sq, (int)(i / nlon));
	}
	free(c);
	surf_free(&S);
}

static void grid_free(struct grid *g)
{
	free(g->x), free(g->nrm), free(g->w);
}

/* out[9] = Σ_nodes w K(x0, ·, x, n). */
static void grid_integrate(const struct grid *g, integrand_fn *K, const void *par,
                           const double x0[3], double out[9])
{
	const double nil[3] = { 0, 0, 0 };

	for (int m = 0; m < 9; m++)
		out[m] = 0;
	for (size_t i = 0; i < g->n; i++) {
		const double x[3] = { g->x[i], g->x[g->n + i], g->x[2 * g->n + i] };
		const double n[3] = { g->nrm[i], g->nrm[g->n + i], g->nrm[2 * g->n + i] };
		double v[9];
		K(x0, nil, x, n, par, v);
		for (int m = 0; m < 9; m++)
			out[m] += g->w[i] * v[m];
	}
}

/* ---- on-surface: closed-form star-shaped surfaces and the rotated polar rule ---- */

/* r(θ, φ) = 1 + eps (0.15 sin²θ cos 2φ + 0.1 cos θ sin θ sin φ + 0.05 cos 3θ) about CEN,
 * polar axis z: eps = 1 is shape_deformed of surface.h, eps = 0 the unit sphere. From
 * the unit vector v of the parameter point: the position X and N/sin θ =
 * X_θ × (X_φ/sin θ), both smooth on the parameter sphere. */
static void star(double eps, const double v[3], double X[3], double Ns[3])
{
	double s = hypot(v[0], v[1]), c = v[2], cp = s > 0 ? v[0] / s : 1, sp = s > 0 ? v[1] / s : 0;
	double c2 = cp * cp - sp * sp, s2 = 2 * sp * cp;
	double r = 1 + eps * (0.15 * s * s * c2 + 0.1 * c * s * sp + 0.05 * (4 * c * c * c - 3 * c));
	double rt = eps * (0.3 * s * c * c2 + 0.1 * (c * c - s * s) * sp -
	                   0.15 * (3 * s - 4 * s * s * s));
	double rps = eps * (-0.3 * s * s2 + 0.1 * c * cp); /* r_φ / sin θ */
	const double er[3] = { s * cp, s * sp, c }, et[3] = { c * cp, c * sp, -s };
	const double ep[3] = { -sp, cp, 0 };
	double Xt[3], Xps[3];

	for (int d = 0; d < 3; d++) {
		X[d] = CEN[d] + r * er[d];
		Xt[d] = rt * er[d] + r * et[d];
		Xps[d] = rps * er[d] + r * ep[d];
	}
	cross(Xt, Xps, Ns);
}

static void unit_vec(double th, double ph, double v[3])
{
	v[0] = sin(th) * cos(ph), v[1] = sin(th) * sin(ph), v[2] = cos(th);
}

/* out[9] = ∫ K(X(v0), n(v0), X(v), n(v)) dS(v) over the star surface, v0 the target's
 * parameter point, on the rotated rule: na Gauss-Legendre nodes in α ∈ (0, π) about v0
 * (from the degree na−1 grid of sht.h), 2 na trapezoidal nodes in β. */
static void rotated_integrate(double eps, int na, integrand_fn *K, const void *par,
                              double th0, double ph0, double out[9])
{
	shcap_sht *gl = shcap_sht_alloc(na - 1);
	const double *t = shcap_sht_cos_theta(gl), *wt = shcap_sht_weights(gl);
	const int nb = 2 * na;
	double e0[3], et[3] = { cos(th0) * cos(ph0), cos(th0) * sin(ph0), -sin(th0) };
	double ep[3] = { -sin(ph0), cos(ph0), 0 }, x0[3], N0[3], n0[3];

	unit_vec(th0, ph0, e0);
	star(eps, e0, x0, N0);
	double J0 = sqrt(N0[0] * N0[0] + N0[1] * N0[1] + N0[2] * N0[2]);
	for (int d = 0; d < 3; d++)
		n0[d] = N0[d] / J0;
	for (int m = 0; m < 9; m++)
		out[m] = 0;
	for (int j = 0; j < na; j++) {
		double al = 0.5 * M_PI * (1 + t[j]), wa = 0.5 * M_PI * wt[j] * sin(al);
		for (int k = 0; k < nb; k++) {
			double be = 2 * M_PI * k / nb, v[3], x[3], N[3], n[3], val[9];
			for (int d = 0; d < 3; d++)
				v[d] = sin(al) * (cos(be) * et[d] + sin(be) * ep[d]) + cos(al) * e0[d];
			star(eps, v, x, N);
			double J = sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
			for (int d = 0; d < 3; d++)
				n[d] = N[d] / J;
			K(x0, n0, x, n, par, val);
			for (int m = 0; m < 9; m++)
				out[m] += wa * (2 * M_PI / nb) * J * val[m];
		}
	}
	shcap_sht_free(gl);
}

static double maxdev_identity(const double M[9], double want)
{
	double m = 0;

	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			m = fmax(m, fabs(M[3 * i + j] - (i == j) * want));
	return isnan(m) ? INFINITY : m;
}

static double maxdev3(const double a[3], const double b[3], double scale)
{
	double m = 0;

	for (int d = 0; d < 3; d++)
		m = fmax(m, fabs(a[d] - scale * b[d]));
	return isnan(m) ? INFINITY : m;
}

/* Targets off the surfaces (distance ≥ 0.5 from both): inside, and outside — below the
 * surface between it and the wall, beside and above. */
static const double IN[2][3] = { { 0, 2, 0 }, { 0.25, 1.7, 0.2 } };
static const double OUT[3][3] = { { 0.1, 0.3, -0.1 }, { 2.2, 2.5, -0.5 }, { 0, 3.9, 0.3 } };

struct surface_case {
	const char *name;
	shape_fn *shape;
	const void *par;
	double eps;
};

static struct sphere SPH = { 1.0, { 0, 2, 0 } };

static const struct surface_case SURF[2] = {
	{ "sphere", shape_sphere, &SPH, 0.0 },
	{ "deformed", shape_deformed, &HGT, 1.0 },
};

/* 1. Rigid-motion identity off the surface, ∫ D(x0, x; n) dS(x) = −8π I (x0 inside),
 * 0 (outside), free space and Blake, p = 16, q = 32; measured ≤ 2e-13 absolute on
 * entries of size 8π; tolerance 1e-12. The same at p = 8, q = 16 is reported and must be
 * worse by 100 or more (spectral convergence: the error falls like exp(−c q d), d the
 * distance of the target from the surface, here ≥ 0.5). */
static void test_identity_off(void)
{
	for (int s = 0; s < 2; s++)
		for (int wall = 0; wall < 2; wall++) {
			struct kpar k = { .wall = wall };
			double err[2] = { 0, 0 };
			for (int lev = 0; lev < 2; lev++) {
				struct grid g;
				grid_init(&g, lev ? 16 : 8, lev ? 32 : 16, SURF[s].shape, SURF[s].par);
				for (int a = 0; a < 2; a++) {
					double M[9];
					grid_integrate(&g, k_identity, &k, IN[a], M);
					err[lev] = fmax(err[lev], maxdev_identity(M, -8 * M_PI));
				}
				for (int a = 0; a < 3; a++) {
					double M[9];
					grid_integrate(&g, k_identity, &k, OUT[a], M);
					err[lev] = fmax(err[lev], maxdev_identity(M, 0));
				}
				grid_free(&g);
			}
			ok_abs(err[1], 0, 1e-12, "%s, %s: int D dS = -8 pi I inside, 0 outside "
			       "(p 16, q 32, 1e-12; p 8, q 16: %.2g)", SURF[s].name,
			       wall ? "Blake" : "free space", err[0]);
			ok(err[0] >= 100 * err[1], "%s, %s: spectral convergence "
			   "(error %.2g at q 16 -> %.2g at q 32)", SURF[s].name,
			   wall ? "Blake" : "free space", err[0], err[1]);
		}
}

/* 2. A rigid rotation, u = Ω × (x − c): ∫ D·u dS = −8π Ω × (x0 − c) inside, 0 outside
 * (the identity for a non-constant density), deformed surface, p = 16, q = 32, both
 * kernels; tolerance 1e-12 as in 1. */
static void test_rotation_off(void)
{
	struct grid g;

	grid_init(&g, 16, 32, shape_deformed, &HGT);
	for (int wall = 0; wall < 2; wall++) {
		struct kpar k = { .wall = wall, .om = { 0.4, -1.0, 0.7 } };
		double err = 0;
		for (int a = 0; a < 5; a++) {
			const double *x0 = a < 2 ? IN[a] : OUT[a - 2];
			const double d[3] = { x0[0] - CEN[0], x0[1] - CEN[1], x0[2] - CEN[2] };
			double v[9], u[3];
			grid_integrate(&g, k_rotation, &k, x0, v);
			cross(k.om, d, u);
			err = fmax(err, maxdev3(v, u, a < 2 ? -8 * M_PI : 0));
		}
		ok_abs(err, 0, 1e-12, "deformed, %s: int D.(Omega x (x - c)) dS = -8 pi Omega x "
		       "(x0 - c) inside, 0 outside (1e-12)", wall ? "Blake" : "free space");
	}
	grid_free(&g);
}

/* 3. The Lorentz reciprocal identity, which fixes the relative sign and weight of the two
 * layers: for the flow of a Stokeslet c at the pole z (u = S(x, z)·c, traction
 * f = T(x, z)·c·n),
 *   z outside S (flow inside):  ∫ S(x0, x)·f dS − ∫ D·u dS = 8π u(x0) inside, 0 outside;
 *   z inside S (flow outside): −∫ S(x0, x)·f dS + ∫ D·u dS = 8π u(x0) outside, 0 inside;
 * deformed surface, p = 16, q = 32, free space and Blake (the wall bounds the outer flow
 * and adds nothing). |u| = O(1); measured ≤ 6e-13, tolerance 2e-12. */
static void test_lorentz_off(void)
{
	struct grid g;

	grid_init(&g, 16, 32, shape_deformed, &HGT);
	for (int wall = 0; wall < 2; wall++)
		for (int side = 0; side < 2; side++) {
			struct kpar k = { .wall = wall, .c = { 0.6, -0.8, 0.5 }, .sgn = side ? -1 : 1 };
			const double zo[3] = { 1.8, 1.0, 1.2 }, zi[3] = { 0.2, 1.9, 0.15 };
			for (int d = 0; d < 3; d++)
				k.z[d] = side ? zi[d] : zo[d];
			double err = 0;
			for (int a = 0; a < 5; a++) {
				const double *x0 = a < 2 ? IN[a] : OUT[a - 2];
				int flow_here = side ? a >= 2 : a < 2;
				double v[9], S[9], u[3];
				grid_integrate(&g, k_lorentz, &k, x0, v);
				sl(wall, x0, k.z, S);
				matvec(S, k.c, u);
				err = fmax(err, maxdev3(v, u, flow_here ? 8 * M_PI : 0));
			}
			ok_abs(err, 0, 2e-12, "deformed, %s, flow %s S: Lorentz identity "
			       "+-(int S.f - int D.u) = 8 pi u or 0 (2e-12)",
			       wall ? "Blake" : "free space", side ? "outside" : "inside");
		}
	grid_free(&g);
}

/* 4. No slip of the double-layer potential: w(x0) = ∫ D(x0, x; n)·u dS vanishes for x0 on
 * the wall (smooth density u = (1 + x, y z, 0.5 − z²) on the deformed surface, 50
 * targets up to 6 away along the wall), |w| ≤ 1e-14 ∫|u| dS. Control: free space gives
 * O(0.1). */
static void k_smooth(const double x0[3], const double n0[3], const double x[3],
                     const double n[3], const void *par, double out[9])
{
	const double u[3] = { 1 + x[0], x[1] * x[2], 0.5 - x[2] * x[2] };
	double D[9];

	(void)n0;
	dl(((const struct kpar *)par)->wall, x0, x, n, D);
	matvec(D, u, out);
}

static void test_wall(void)
{
	struct grid g;
	struct kpar kb = { .wall = 1 }, kf = { .wall = 0 };
	double worst = 0, ctl = 0, unorm = 0;

	grid_init(&g, 16, 32, shape_deformed, &HGT);
	for (size_t i = 0; i < g.n; i++) {
		double x = g.x[i], y = g.x[g.n + i], z = g.x[2 * g.n + i];
		unorm += g.w[i] * sqrt((1 + x) * (1 + x) + y * z * y * z +
		                       (0.5 - z * z) * (0.5 - z * z));
	}
	for (int a = 0; a < 50; a++) {
		double x0[3] = { 6 * cos(0.7 * a) * a / 50.0, 0, 6 * sin(0.7 * a) * a / 50.0 };
		double w[9];
		grid_integrate(&g, k_smooth, &kb, x0, w);
		worst = fmax(worst, fmax(fabs(w[0]), fmax(fabs(w[1]), fabs(w[2]))));
		grid_integrate(&g, k_smooth, &kf, x0, w);
		ctl = fmax(ctl, fmax(fabs(w[0]), fmax(fabs(w[1]), fabs(w[2]))));
	}
	grid_free(&g);
	ok_abs(worst / unorm, 0, 1e-14, "no slip: the Blake double-layer potential of a smooth "
	       "density vanishes on the wall (50 targets, 1e-14 int|u| dS)");
	ok(ctl / unorm > 1e-3, "control: the free-space double layer does not (%.3g > 1e-3)",
	   ctl / unorm);
}

/* Target parameter points on the surfaces: generic, near the parameter pole, and the
 * lowest point (nearest the wall, θ = π/2, φ = −π/2). */
static const double ON[3][2] = { { 1.1, 0.4 }, { 0.05, 2.0 }, { M_PI / 2, -M_PI / 2 } };

static void k_area(const double x0[3], const double n0[3], const double x[3],
                   const double n[3], const void *par, double out[9])
{
	(void)x0, (void)n0, (void)x, (void)n, (void)par;
	for (int m = 0; m < 9; m++)
		out[m] = m == 0;
}

/* 5. The closed-form surfaces are those of the grid tests: star(eps = 1) = shape_deformed
 * at a few points to 1e-15, and the area by the rotated rule (na = 32) equals the area of
 * the degree-32 grid to 1e-12 (checks the normal's closed form). */
static void test_star(void)
{
	double worst = 0;

	for (int a = 0; a < 3; a++) {
		double v[3], X[3], Y[3], N[3];
		unit_vec(ON[a][0], ON[a][1], v);
		star(1.0, v, X, N);
		shape_deformed(ON[a][0], ON[a][1], &HGT, Y);
		worst = fmax(worst, maxdev3(X, Y, 1));
	}
	ok_abs(worst, 0, 1e-15, "closed-form star surface = shape_deformed (1e-15)");

	struct grid g;
	double A = 0, Ar[9];
	grid_init(&g, 16, 32, shape_deformed, &HGT);
	for (size_t i = 0; i < g.n; i++)
		A += g.w[i];
	grid_free(&g);
	struct kpar k = { 0 };
	rotated_integrate(1.0, 32, k_area, &k, ON[0][0], ON[0][1], Ar);
	ok_rel(Ar[0], A, 1e-12, "area of the deformed surface: rotated rule = grid (1e-12)");
}

/* 6. On the surface (principal value: the jump's mean), rotated rule with na = 32:
 *   ∫ D(x0, x; n) dS(x) = −4π I;     ∫ D·(Ω × (x − c)) dS = −4π Ω × (x0 − c);
 * sphere and deformed surface, free space and Blake, the three targets of ON; measured
 * ≤ 9e-13 (sphere) and 2.1e-12 (deformed) on entries of size 4π, tolerance 6e-12. The
 * error plateaus there from na ≈ 24 and grows slowly with na: r = x0 − x and r·n = O(r²)
 * lose eps/α² relative accuracy at the nodes nearest the target, which the solver's
 * on-surface quadrature will share. On the deformed surface the error at na = 8 is
 * reported and must be 100× larger (spectral convergence; the sphere's constant density
 * is integrated to 1e-11 already at na = 8). */
static void test_identity_on(void)
{
	for (int s = 0; s < 2; s++)
		for (int wall = 0; wall < 2; wall++) {
			struct kpar k = { .wall = wall, .om = { 0.4, -1.0, 0.7 } };
			double err[2] = { 0, 0 }, errr = 0;
			for (int lev = 0; lev < 2; lev++)
				for (int a = 0; a < 3; a++) {
					double M[9];
					rotated_integrate(SURF[s].eps, lev ? 32 : 8, k_identity, &k,
					                  ON[a][0], ON[a][1], M);
					err[lev] = fmax(err[lev], maxdev_identity(M, -4 * M_PI));
				}
			for (int a = 0; a < 3; a++) {
				double v[9], e0[3], x0[3], N0[3], u[3];
				rotated_integrate(SURF[s].eps, 32, k_rotation, &k, ON[a][0], ON[a][1], v);
				unit_vec(ON[a][0], ON[a][1], e0);
				star(SURF[s].eps, e0, x0, N0);
				const double d[3] = { x0[0] - CEN[0], x0[1] - CEN[1], x0[2] - CEN[2] };
				cross(k.om, d, u);
				errr = fmax(errr, maxdev3(v, u, -4 * M_PI));
			}
			const char *kn = wall ? "Blake" : "free space";
			ok_abs(err[1], 0, 6e-12, "%s, %s, x0 on S: PV int D dS = -4 pi I (6e-12; "
			       "na 8: %.2g)", SURF[s].name, kn, err[0]);
			if (s == 1)
				ok(err[0] >= 100 * err[1], "%s, %s, x0 on S: spectral convergence "
				   "(%.2g at na 8 -> %.2g at na 32)", SURF[s].name, kn, err[0], err[1]);
			ok_abs(errr, 0, 6e-12, "%s, %s, x0 on S: PV int D.(Omega x (x - c)) dS = "
			       "-4 pi Omega x (x0 - c) (6e-12)", SURF[s].name, kn);
		}
}

/* 7. The Lorentz identity on the surface, the two halves of the second-kind equation:
 *   flow inside (z outside):   ∫ S(x0, x)·f dS − PV ∫ D·u dS = 4π u(x0),
 *   flow outside (z inside):  −∫ S(x0, x)·f dS + PV ∫ D·u dS = 4π u(x0),
 * deformed surface, Blake and free space, the targets of ON, na = 48 (the pole z
 * outside is 1.1 from the surface, and at na = 32 its flow is resolved only to 4e-11);
 * measured ≤ 2e-12, tolerance 6e-12. */
static void test_lorentz_on(void)
{
	for (int wall = 0; wall < 2; wall++)
		for (int side = 0; side < 2; side++) {
			struct kpar k = { .wall = wall, .c = { 0.6, -0.8, 0.5 }, .sgn = side ? -1 : 1 };
			const double zo[3] = { 1.8, 1.0, 1.2 }, zi[3] = { 0.2, 1.9, 0.15 };
			for (int d = 0; d < 3; d++)
				k.z[d] = side ? zi[d] : zo[d];
			double err = 0;
			for (int a = 0; a < 3; a++) {
				double v[9], e0[3], x0[3], N0[3], S[9], u[3];
				rotated_integrate(1.0, 48, k_lorentz, &k, ON[a][0], ON[a][1], v);
				unit_vec(ON[a][0], ON[a][1], e0);
				star(1.0, e0, x0, N0);
				sl(wall, x0, k.z, S);
				matvec(S, k.c, u);
				err = fmax(err, maxdev3(v, u, 4 * M_PI));
			}
			ok_abs(err, 0, 6e-12, "deformed, %s, flow %s S, x0 on S: +-(int S.f - PV "
			       "int D.u) = 4 pi u (6e-12)", wall ? "Blake" : "free space",
			       side ? "outside" : "inside");
		}
}

/* 8. The adjoint's volume mode (what makes the equation nearly singular as λ → 0):
 * ∫ n_j(x0) D_ji(x0, x; n(x)) dS(x0) = 4π n_i(x) for x on S (the flux through S of the
 * source part of the double layer), integrated over the target on the grid rotated
 * about the source; sphere and deformed, free space and Blake, na = 32; measured
 * ≤ 3e-13, tolerance 1e-12. */
static void test_adjoint(void)
{
	for (int s = 0; s < 2; s++)
		for (int wall = 0; wall < 2; wall++) {
			struct kpar k = { .wall = wall };
			double err = 0;
			for (int a = 0; a < 3; a++) {
				double v[9], e0[3], x[3], N[3], n[3];
				rotated_integrate(SURF[s].eps, 32, k_adjoint, &k, ON[a][0], ON[a][1], v);
				unit_vec(ON[a][0], ON[a][1], e0);
				star(SURF[s].eps, e0, x, N);
				double J = sqrt(N[0] * N[0] + N[1] * N[1] + N[2] * N[2]);
				for (int d = 0; d < 3; d++)
					n[d] = N[d] / J;
				err = fmax(err, maxdev3(v, n, 4 * M_PI));
			}
			ok_abs(err, 0, 1e-12, "%s, %s: int n_j(x0) D_ji(x0, x) dS(x0) = 4 pi n_i(x) "
			       "(adjoint eigenvalue +1, 1e-12)", SURF[s].name,
			       wall ? "Blake" : "free space");
		}
}

/* 9. The second-kind equation of the header, every sign and weight at once: a rigid unit
 * sphere in free space (translating, rotating, held in a uniform stream; exact
 * tractions in rigid_sphere) satisfies
 *   u(x0) = 2/(1+λ) u∞ + 1/(4π(1+λ)) ∫ G·f dS + (1−λ)/(4π(1+λ)) PV ∫ D·u dS
 * for every λ; λ = 0.01, 0.2, 1, 5, 1000, the targets of ON, na = 32; measured ≤ 7e-14,
 * tolerance 3e-13 (|u| = O(1)). Control: with the double layer's sign flipped, (λ−1)
 * instead of (1−λ), λ = 5 fails by O(1). */
static void test_second_kind(void)
{
	static const double lams[] = { 0.01, 0.2, 1, 5, 1000 };
	static const char *mot[] = { "translating", "rotating", "held in a stream" };

	for (int m = 0; m < 3; m++) {
		double err = 0, bad = 0;
		for (unsigned l = 0; l < sizeof lams / sizeof lams[0]; l++)
			for (int a = 0; a < 3; a++) {
				struct kpar k = { .lam = lams[l], .motion = m, .om = { 0.4, -1.0, 0.7 } };
				double v[9], e0[3], x0[3], N0[3], n0[3], u[3], f[3], uinf[3], rhs[3];
				rotated_integrate(0.0, 32, k_second_kind, &k, ON[a][0], ON[a][1], v);
				unit_vec(ON[a][0], ON[a][1], e0);
				star(0.0, e0, x0, N0);
				for (int d = 0; d < 3; d++)
					n0[d] = e0[d];
				rigid_sphere(&k, x0, n0, u, f, uinf);
				for (int d = 0; d < 3; d++)
					rhs[d] = 2 / (1 + k.lam) * uinf[d] + v[d];
				err = fmax(err, maxdev3(rhs, u, 1));
				if (lams[l] == 5) {
					/* λ = 1 gives the single layer alone, sl/(8π); at λ = 5
					 * v = sl/(24π) − 4 dl/(24π), so the double-layer part is
					 * v − w1/3, and flipping its sign subtracts it twice */
					struct kpar k1 = k;
					double w1[9];
					k1.lam = 1;
					rotated_integrate(0.0, 32, k_second_kind, &k1, ON[a][0], ON[a][1], w1);
					for (int d = 0; d < 3; d++)
						rhs[d] = 2 / (1 + k.lam) * uinf[d] + v[d] -
						         2 * (v[d] - w1[d] / 3);
					bad = fmax(bad, maxdev3(rhs, u, 1));
				}
			}
		ok_abs(err, 0, 3e-13, "second-kind equation: rigid sphere %s, lambda 0.01..1000 "
		       "(3e-13)", mot[m]);
		if (m != 2) /* held still, u = 0: the double layer has nothing to act on */
			ok(bad > 0.1, "control: (lambda-1) for (1-lambda) fails (%.3g > 0.1)", bad);
	}
}

int main(void)
{
	test_identity_off();
	test_rotation_off();
	test_lorentz_off();
	test_wall();
	test_star();
	test_identity_on();
	test_lorentz_on();
	test_adjoint();
	test_second_kind();
	return done_testing();
}
