/* Several bodies with a viscosity contrast (lib/bodies.c, solve_coupled): the
 * second-kind equation of all bodies together,
 *     (1+lambda)/2 u_i - (1-lambda)/(8 pi) sum_j int_{S_j} D u_j = u_inf + sum_j SL_j/Ca.
 * - The fixed point: body 1's velocity from the coupled solve is what its own one-body
 *   equation gives with the other body's single and double layer, written here from the
 *   formula above (the top plain rule, gap 0.5 a) as its external velocity; without the
 *   double layer it is not (how much the pair double layer moves it is printed).
 * - lambda = 1 + 1e-6 is lambda = 1 (the old path, no double layer) to O(1e-6).
 * - The sweeps against the gap and lambda, from a cold start: converged, and the
 *   solution at the run's tolerance within a few of it of a tight solve's.
 * - Far apart each body tends to its velocity alone, the difference the other's
 *   stresslet field (closed form, the viscous sphere at rest), to (a/D)^2.
 * - Symmetry: a point-symmetric pair in unbounded shear stays so; above the wall moving
 *   both along x changes nothing else; swapping the bodies swaps the results.
 * - lambda -> infinity: each body's velocity tends to a rigid motion (its non-rigid part
 *   falling like 1/lambda).
 * - Each body's volume is kept: its rate int u.n dS vanishes (the exact equation's u.n
 *   integrates to 0 on each body for lambda != 1 too). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bie.h"
#include "bodies.h"
#include "capsule.h"
#include "pairs.h"
#include "sht.h"
#include "status.h"
#include "tap.h"
#include "surface.h"

enum { P = 6, Q = 12 };
static const double one[3] = { 1, 1, 1 };

/* Two bodies (fine degree 2p) with sphere references about c1, c2 and initial shapes of
 * semi-axes a1, a2 into x; every capsule's GMRES tolerance tol. */
static shcap_bodies *pair(const struct shcap_scene *sc, const double c1[3],
                          const double c2[3], const double a1[3], const double a2[3],
                          double tol, double *x)
{
	const size_t nb = 3 * shcap_sht_ncoef(P);
	double *r1 = ellipsoid_coef(P, one, c1), *r2 = ellipsoid_coef(P, one, c2);
	double *x1 = ellipsoid_coef(P, a1, c1), *x2 = ellipsoid_coef(P, a2, c2);
	double *ref = malloc(2 * nb * sizeof *ref);
	shcap_bodies *b;

	memcpy(ref, r1, nb * sizeof *ref), memcpy(ref + nb, r2, nb * sizeof *ref);
	memcpy(x, x1, nb * sizeof *x), memcpy(x + nb, x2, nb * sizeof *x);
	b = shcap_bodies_alloc(2, P, Q, ref, sc);
	for (int i = 0; b && i < 2 && sc->lambda != 1; i++)
		if (shcap_capsule_set_solve_tol(shcap_bodies_capsule(b, i), tol)) {
			shcap_bodies_free(b);
			b = NULL;
		}
	free(r1), free(r2), free(x1), free(x2), free(ref);
	return b;
}

static double norm(size_t n, const double *a, const double *b)
{
	double s = 0;
	for (size_t i = 0; i < n; i++)
		s += (a[i] - (b ? b[i] : 0)) * (a[i] - (b ? b[i] : 0));
	return sqrt(s);
}

/* The fixed point, above the wall, lambda 5: body 1 alone with w written here. Returns
 * |u1 - u1'| / |u1|; *without that with w lacking the double layer. */
static double fixed_point(double *without)
{
	const double lam = 5, ca = 0.2;
	struct shcap_scene sc = { .ca = ca, .wall = 1, .lambda = lam };
	const double c1[3] = { -1.2, 1.6, 0 }, c2[3] = { 1.3, 1.75, 0.1 };
	const double a1[3] = { 1.15, 0.9, 0.95 }, a2[3] = { 0.95, 1.05, 1 }; /* gap 0.35 a */
	const size_t ncp = shcap_sht_ncoef(P), nb = 3 * ncp, nct = shcap_sht_ncoef(P + 1);
	double *x = malloc(2 * nb * sizeof *x), *u = malloc(2 * nb * sizeof *u);
	double *u1 = malloc(2 * nb * sizeof *u1), *u0 = u1 + nb, e;
	shcap_bodies *b = pair(&sc, c1, c2, a1, a2, 1e-11, x);
	const double *ref1 = shcap_capsule_reference(shcap_bodies_capsule(b, 0));
	const double *ref2 = shcap_capsule_reference(shcap_bodies_capsule(b, 1));
	shcap_capsule *k1 = shcap_capsule_alloc(P, Q, ref1, &sc), *k2 = shcap_capsule_alloc(P, Q, ref2, &sc);
	shcap_pairs *pp = shcap_pairs_alloc(P, Q, 1, 1e-6);
	shcap_sht *st = shcap_sht_alloc(P + 1);
	const size_t nt = shcap_sht_npoints(st);
	double *xt = malloc(3 * nt * sizeof *xt), *ws = calloc(3 * nt, sizeof *ws);
	double *wd = calloc(3 * nt, sizeof *wd), *w = malloc(3 * nt * sizeof *w);
	double *grid = malloc(nt * sizeof *grid), *cf = malloc(nct * sizeof *cf);
	struct shcap_capsule_load load;
	int s = !b || !k1 || !k2 || !pp || shcap_bodies_velocity(b, 0.3, x, u) ||
	        shcap_capsule_set_solve_tol(k1, 1e-11) || shcap_capsule_set_solve_tol(k2, 1e-11);

	for (int k = 0; k < 3 && !s; k++) { /* body 1's targets, point-major */
		shcap_sht_resize(P, x + k * ncp, P + 1, cf);
		shcap_sht_synthesise(st, cf, grid);
		for (size_t t = 0; t < nt; t++)
			xt[3 * t + k] = grid[t];
	}
	/* body 2's load and its layers at the top plain rule (4q), whatever the distance */
	if (!s)
		s = shcap_capsule_velocity_begin(k2, 0.3, x + nb) ||
		    shcap_capsule_last_load(k2, &load) || shcap_pairs_bind(pp, x + nb, &load) ||
		    shcap_pairs_set_rule(pp, shcap_pairs_rules(pp) - 2) ||
		    shcap_pairs_add(pp, nt, xt, 1 / (8 * M_PI * ca), ws, NULL) ||
		    shcap_pairs_bind_double_layer(pp, x + nb, &load, u + nb, P) ||
		    shcap_pairs_add(pp, nt, xt, (1 - lam) / (8 * M_PI), wd, NULL);
	for (int pass = 0; pass < 2 && !s; pass++) {
		for (int k = 0; k < 3; k++)
			for (size_t t = 0; t < nt; t++)
				w[k * nt + t] = ws[3 * t + k] + (pass ? 0 : wd[3 * t + k]);
		s = shcap_capsule_velocity_begin(k1, 0.3, x) ||
		    shcap_capsule_velocity_finish(k1, w, pass ? u0 : u1, NULL);
	}
	e = s ? INFINITY : norm(nb, u, u1) / norm(nb, u, NULL);
	*without = s ? 0 : norm(nb, u, u0) / norm(nb, u, NULL);
	shcap_bodies_free(b);
	shcap_capsule_free(k1), shcap_capsule_free(k2);
	shcap_pairs_free(pp);
	shcap_sht_free(st);
	free(x), free(u), free(u1), free(xt), free(ws), free(wd), free(w), free(grid), free(cf);
	return e;
}

/* The pair's velocity at lambda (gap 0.5 a, wall, deformed) relative to lam0's. */
static double against_lambda(double lam, double lam0)
{
	struct shcap_scene sc = { .ca = 0.2, .wall = 1, .lambda = lam }, s0 = sc;
	const double c1[3] = { -1.2, 1.6, 0 }, c2[3] = { 1.45, 1.75, 0.1 };
	const double a1[3] = { 1.15, 0.9, 0.95 }, a2[3] = { 1, 1.05, 1 };
	const size_t nb = 3 * shcap_sht_ncoef(P);
	double *x = malloc(2 * nb * sizeof *x), *u = malloc(4 * nb * sizeof *u), e;
	shcap_bodies *b, *b0;

	s0.lambda = lam0;
	b = pair(&sc, c1, c2, a1, a2, 1e-11, x), b0 = pair(&s0, c1, c2, a1, a2, 1e-11, x);
	e = !b || !b0 || shcap_bodies_velocity(b, 0.2, x, u) ||
	    shcap_bodies_velocity(b0, 0.2, x, u + 2 * nb) ? INFINITY
	    : norm(2 * nb, u, u + 2 * nb) / norm(2 * nb, u + 2 * nb, NULL);
	shcap_bodies_free(b), shcap_bodies_free(b0);
	free(x), free(u);
	return e;
}

/* One evaluation from a cold start at the gap and lambda, the GMRES tolerance tol: the
 * sweeps it took; u (2 nb) the velocities. */
static int sweeps(double gap, double lam, double tol, double *u)
{
	struct shcap_scene sc = { .ca = 0.2, .wall = 1, .lambda = lam };
	const double a1[3] = { 1.15, 0.9, 0.95 }, a2[3] = { 1, 1.05, 1 };
	const double c1[3] = { -1.2, 1.6, 0 }, c2[3] = { -1.2 + 1.15 + 1 + gap, 1.6, 0 };
	const size_t nb = 3 * shcap_sht_ncoef(P);
	double *x = malloc(2 * nb * sizeof *x);
	shcap_bodies *b = pair(&sc, c1, c2, a1, a2, tol, x);
	long solves = 0, total = 0;
	int most = 0, s = !b || shcap_bodies_velocity(b, 0.2, x, u);

	if (!s)
		shcap_bodies_sweeps(b, &solves, &total, &most);
	shcap_bodies_free(b);
	free(x);
	return s || solves != 1 ? -1 : most;
}

/* Body 1's mean velocity at distance D from body 2 less its mean velocity alone, in
 * unbounded shear, against the far field of body 2: two spheres at rest (no load), so
 * that each is a sphere of viscosity lambda in the shear with the traction continuous
 * across it, whose disturbance is the stresslet field
 *     u'(x) = -C (r.E.r) r / r^5,  C = 5 (lambda - 1)/(2 lambda + 3),  r = x - c_2
 * (the solution of the matched interior and exterior Lamb series for a linear flow:
 * 5/2 for a rigid sphere, 0 for lambda = 1; its surface strain rate 5/(2 lambda + 3)
 * of E, which the one-body solve gives, 0.3846 at lambda 5), and a sphere in a distant
 * flow moves with its velocity at the centre (Faxen; the next terms 1/D^2 smaller).
 * Relative difference. */
static double far(double D)
{
	const double lam = 5;
	struct shcap_scene sc = { .ca = 0.2, .wall = 0, .lambda = lam };
	const double e[3] = { 0.6, 0.64, 0.48 }, c1[3] = { 0 };
	const double c2[3] = { D * e[0], D * e[1], D * e[2] };
	const size_t ncp = shcap_sht_ncoef(P), nb = 3 * ncp;
	double *x = malloc(2 * nb * sizeof *x), *u = malloc(3 * nb * sizeof *u), d = 0, n = 0;
	shcap_bodies *b = pair(&sc, c1, c2, one, one, 1e-12, x);
	shcap_capsule *k = shcap_capsule_alloc(P, Q, x, &sc);
	int s = !b || !k || shcap_capsule_set_solve_tol(k, 1e-12) ||
	        shcap_bodies_velocity(b, 0, x, u) || shcap_capsule_velocity(k, 0, x, u + 2 * nb);
	const double C = 5 * (lam - 1) / (2 * lam + 3), r[3] = { -c2[0], -c2[1], -c2[2] };

	for (int c = 0; c < 3; c++) {
		double du = (u[c * ncp] - u[2 * nb + c * ncp]) * 0.5 / sqrt(M_PI);
		double uf = -C * r[0] * r[1] * r[c] / pow(D, 5); /* r.E.r = r_x r_y */
		d += (du - uf) * (du - uf), n += uf * uf;
	}
	shcap_bodies_free(b);
	shcap_capsule_free(k);
	free(x), free(u);
	return s ? INFINITY : sqrt(d / n);
}

static void symmetry(void)
{
	struct shcap_scene sc = { .ca = 0.2, .wall = 0, .lambda = 5 };
	const double c1[3] = { -1.3, 0.3, 0.2 }, c2[3] = { 1.3, -0.3, -0.2 };
	const double ax[3] = { 1.15, 0.9, 0.95 };
	const size_t nb = 3 * shcap_sht_ncoef(P);
	double *x = malloc(4 * nb * sizeof *x), *u = x + 2 * nb;
	shcap_bodies *b = pair(&sc, c1, c2, ax, ax, 1e-10, x);
	int s = !b || shcap_bodies_velocity(b, 0.3, x, u);
	double big = 0, e;

	for (size_t i = 0; i < 2 * nb; i++)
		big = fmax(big, fabs(u[i]));
	e = s ? INFINITY : point_asymmetry(P, u) / big;
	printf("# point-symmetric pair, lambda 5, unbounded shear: velocity asymmetry %.2e "
	       "(shapes %.2e)\n", e, point_asymmetry(P, x));
	/* measured 3.4e-15, relative to the largest coefficient */
	ok(e < 1e-12, "lambda 5: the velocities of a point-symmetric pair in unbounded shear "
	   "are point-symmetric: %.2e", e);
	shcap_bodies_free(b);
	free(x);
}

/* The velocities of a pair above the wall, lambda 5, centres shifted by dx, the bodies
 * in the given order. */
static int wall_pair(double dx, int swap, double *x, double *u)
{
	struct shcap_scene sc = { .ca = 0.2, .wall = 1, .lambda = 5 };
	double c1[3] = { -1.2 + dx, 1.5, 0 }, c2[3] = { 1.2 + dx, 2.0, 0.1 };
	const double a1[3] = { 1.1, 0.9, 1.0 }, a2[3] = { 1, 1.05, 0.95 };
	shcap_bodies *b = swap ? pair(&sc, c2, c1, a2, a1, 1e-10, x)
	                       : pair(&sc, c1, c2, a1, a2, 1e-10, x);
	int s = b ? shcap_bodies_velocity(b, 0.3, x, u) : SHCAP_ENOMEM;

	shcap_bodies_free(b);
	return s;
}

static void translation_swap(void)
{
	const size_t nb = 3 * shcap_sht_ncoef(P);
	double *x = malloc(12 * nb * sizeof *x), *y = x + 2 * nb, *z = y + 2 * nb;
	double *ux = z + 2 * nb, *uy = ux + 2 * nb, *uz = uy + 2 * nb, et = 0, es = 0, big = 0;
	int s = wall_pair(0, 0, x, ux) || wall_pair(0.75, 0, y, uy) || wall_pair(0, 1, z, uz);

	ok(!s, "lambda 5: the pair above the wall three ways (%s)", s ? shcap_errmsg() : "ok");
	for (size_t i = 0; i < 2 * nb && !s; i++) {
		et = fmax(et, fabs(uy[i] - ux[i])), big = fmax(big, fabs(ux[i]));
		es = fmax(es, fabs(uz[(i + nb) % (2 * nb)] - ux[i]));
	}
	printf("# lambda 5 above the wall: translation %.2e, swap %.2e\n", et / big, es);
	/* measured: translation 8e-16 (round-off), swap 0 (Jacobi sweeps: each body's
	 * solve sees the same numbers in either order) */
	ok(!s && et < 1e-13 * big, "lambda 5: moving both bodies 0.75 a along the wall "
	   "changes no velocity: %.2e", et / big);
	ok(!s && es == 0, "lambda 5: swapping the bodies swaps the velocities bit for bit: "
	   "%.2e", es);
	free(x);
}

/* Each body's rate of change of volume, int u.n dS, for a pair of capsules 0.2 a apart
 * above the wall: by central differences of the volume along the velocity (step 1e-4:
 * an error of about 1e-8 of the rate). */
static void volume(void)
{
	struct shcap_scene sc = { .ca = 0.2, .wall = 1, .lambda = 5 };
	const double c1[3] = { -1.2, 1.5, 0 }, c2[3] = { 1.1, 2.0, 0.1 };
	const double a1[3] = { 1.1, 0.9, 1.0 }, a2[3] = { 1, 1.05, 0.95 };
	const size_t nb = 3 * shcap_sht_ncoef(P);
	double *x = malloc(4 * nb * sizeof *x), *u = x + 2 * nb, d[2] = { 1, 1 };
	shcap_bodies *b = pair(&sc, c1, c2, a1, a2, 1e-6, x);
	shcap_capsule *cap = b ? shcap_bodies_capsule(b, 0) : NULL;
	int s = !b || shcap_bodies_velocity(b, 0.3, x, u);

	for (int i = 0; !s && i < 2; i++) {
		double *xp = malloc(2 * nb * sizeof *xp), *xm = xp + nb, h = 1e-4, un;
		for (size_t k = 0; k < nb; k++) {
			xp[k] = x[nb * i + k] + h * u[nb * i + k];
			xm[k] = x[nb * i + k] - h * u[nb * i + k];
		}
		/* the scale: 4 pi times the largest velocity coefficient, about the area
		 * times the speed */
		un = 0;
		for (size_t k = 0; k < nb; k++)
			un = fmax(un, fabs(u[nb * i + k]));
		d[i] = (shcap_capsule_volume(cap, xp) - shcap_capsule_volume(cap, xm)) / (2 * h) /
		       (4 * M_PI * un);
		free(xp);
	}
	printf("# lambda 5, capsules 0.2 a apart above the wall: dV/dt / (4 pi |u|) %.2e, "
	       "%.2e\n", d[0], d[1]);
	for (int i = 0; i < 2; i++) /* measured 7.4e-8, 1.2e-7: GMRES at 1e-6 */
		ok(!s && fabs(d[i]) < 1e-6, "lambda 5: body %d's volume is kept, dV/dt = int u.n "
		   "dS = %.2e of 4 pi |u|", i + 1, d[i]);
	shcap_bodies_free(b);
	free(x);
}

/* Body 1's velocity's part that is not rigid, relative to its part that is not uniform,
 * for two spheres 0.3 a apart above the wall at lambda. */
static double non_rigid(double lam)
{
	struct shcap_scene sc = { .ca = 0.2, .wall = 1, .lambda = lam };
	const double c1[3] = { -1.15, 1.6, 0 }, c2[3] = { 1.15, 1.8, 0 };
	const size_t ncp = shcap_sht_ncoef(P), nb = 3 * ncp;
	shcap_sht *sh = shcap_sht_alloc(P);
	const size_t np = shcap_sht_npoints(sh);
	const int nlon = shcap_sht_nlon(sh);
	double *x = malloc(2 * nb * sizeof *x), *u = malloc(2 * nb * sizeof *u);
	double *X = malloc(7 * np * sizeof *X), *U = X + 3 * np, *wgt = U + 3 * np;
	double V[3], xc[3], W[3], r = 0, a = 0;
	shcap_bodies *b = pair(&sc, c1, c2, one, one, 1e-10, x);
	int s = !b || shcap_bodies_velocity(b, 0, x, u);

	for (int k = 0; k < 3; k++)
		shcap_sht_synthesise(sh, x + k * ncp, X + k * np),
		shcap_sht_synthesise(sh, u + k * ncp, U + k * np);
	for (size_t i = 0; i < np; i++)
		wgt[i] = shcap_sht_area_weight(sh, (int)(i / nlon)); /* a unit sphere: dS = dOmega */
	shcap_bie_rigid_fit(np, np, X, U, wgt, V, xc, W);
	for (size_t i = 0; i < np; i++)
		for (int k = 0; k < 3; k++) {
			const int p = (k + 1) % 3, q = (k + 2) % 3;
			double g = V[k] + W[p] * (X[q * np + i] - xc[q]) - W[q] * (X[p * np + i] - xc[p]);
			r += wgt[i] * pow(U[k * np + i] - g, 2), a += wgt[i] * pow(U[k * np + i] - V[k], 2);
		}
	shcap_bodies_free(b);
	shcap_sht_free(sh);
	free(x), free(u), free(X);
	return s ? INFINITY : sqrt(r / a);
}

int main(void)
{
	const size_t nb = 3 * shcap_sht_ncoef(P);
	double without, e, *u = malloc(4 * nb * sizeof *u);

	e = fixed_point(&without);
	printf("# fixed point, lambda 5, gap 0.35 a: %.2e off body 1's own equation with the "
	       "other's layers; %.2e without the pair double layer\n", e, without);
	/* measured 7.6e-8 (the pair rules at tol 1e-6 against the top plain rule); the
	 * pair double layer moves body 1 by 3.1e-2 */
	ok(e < 1e-6 && without > 100 * e, "the coupled solve's body 1 solves its own equation "
	   "with the other body's layers: %.2e (%.2e without the double layer)", e, without);

	e = against_lambda(1 + 1e-6, 1);
	/* measured 1.25e-7: the velocity's derivative in lambda, times 1e-6 */
	ok(e < 1e-6, "lambda = 1 + 1e-6 through the coupled solve is lambda = 1 (no double "
	   "layer, the old path) to %.2e", e);

	{
		const double gaps[] = { 1, 0.3, 0.05, 0.3, 0.3 }, lams[] = { 5, 5, 5, 0.2, 50 };
		int worst = 0, fail = 0;
		for (int i = 0; i < 5; i++)
			for (int l = i; l == i; l++) {
				int n = sweeps(gaps[i], lams[l], 1e-6, u);
				printf("# cold start, gap %4.2f, lambda %4.1f: %d sweeps at tol 1e-6\n",
				       gaps[i], lams[l], n);
				fail |= n < 0, worst = n > worst ? n : worst;
			}
		ok(!fail, "the coupled solve converges at gaps 1, 0.3, 0.05 a (lambda 5) and lambda "
		   "0.2, 50 (gap 0.3 a): at most %d sweeps from a cold start", worst);
		fail = sweeps(0.3, 5, 1e-6, u) < 0 || sweeps(0.3, 5, 1e-11, u + 2 * nb) < 0;
		e = fail ? INFINITY : norm(2 * nb, u, u + 2 * nb) / norm(2 * nb, u + 2 * nb, NULL);
		/* measured 2.9e-7: the residual 1e-6 of a right-hand side of norm 3.5 */
		ok(e < 3e-6, "gap 0.3 a, lambda 5: the solve at tol 1e-6 within %.2e of one at "
		   "1e-11", e);
	}

	{
		double d[3];
		for (int i = 0; i < 3; i++) {
			d[i] = far(5 << i);
			printf("# lambda 5, unbounded shear, D = %d: body 1's velocity less its own "
			       "alone against body 2's stresslet field: %.3e\n", 5 << i, d[i]);
		}
		/* measured 4.0e-2, 1.3e-2, 3.3e-3: the next terms' (a/D)^2 */
		ok(d[2] < 1e-2 && d[0] / d[1] > 2.5 && d[1] / d[2] > 3, "far apart body 1 feels "
		   "body 2's stresslet 5 (lambda - 1)/(2 lambda + 3): %.2e, %.2e, %.2e off at D = "
		   "5, 10, 20", d[0], d[1], d[2]);
	}

	symmetry();
	translation_swap();
	volume();

	{
		double n10 = non_rigid(10), n100 = non_rigid(100), n1000 = non_rigid(1000);
		printf("# spheres 0.3 a apart, wall: non-rigid part of body 1's velocity %.2e, "
		       "%.2e, %.2e at lambda 10, 100, 1000\n", n10, n100, n1000);
		/* measured 0.274, 3.56e-2, 3.66e-3 */
		ok(n100 < n10 / 5 && n1000 < n100 / 8 && n1000 < 1e-2, "lambda -> infinity: the "
		   "bodies move rigidly, the rest falling like 1/lambda: %.2e, %.2e, %.2e", n10,
		   n100, n1000);
	}
	free(u);
	return done_testing();
}
