/* The Stokes kernel sum (kernelsum.h) against exact flows of a sphere's surface
 * densities, in free space and above the wall, and the plain quadrature's error against
 * the gap between a target and the source surface (the near-field problem of several
 * bodies: the table printed here is the measurement that chooses its cure).
 *
 * Exact results:
 * - a uniform traction F/(4π a²) on a sphere of radius a is the traction of a rigid sphere
 *   translating in free space; its single layer outside is that flow,
 *   ∫ G0 f dS = [G0(r) + (a²/3)(δ/r³ − 3 r r/r⁵)]·F (Stokes 1851; Pozrikidis 1992, §2.2:
 *   a Stokeslet and a potential dipole a²/6 ∇² G0);
 * - Lorentz's reciprocal identity for the flow of a point force F at x_p inside a closed
 *   surface S, exterior to S (green.h): −∫ f·S dS + ∫ u·D dS = 8π S(x0, x_p)·F outside S
 *   and 0 inside, with u = S(·, x_p)·F, f = T(·, x_p)·F·n its velocity and traction, for
 *   the free-space Stokeslet and for Blake's tensor alike. */
#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "green.h"
#include "kernelsum.h"
#include "sht.h"
#include "status.h"
#include "tap.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Quadrature nodes of a sphere (centre c, radius a) on the degree-q grid: positions,
 * outward normals, area weights. */
struct nodes {
	size_t n;
	double *y, *nrm, *w;
};

static struct nodes sphere_nodes(int q, double a, const double c[3])
{
	const int nlat = q + 1, nlon = 2 * q + 2;
	struct nodes S = { (size_t)nlat * nlon, NULL, NULL, NULL };
	double *x = malloc(nlat * sizeof *x), *gw = malloc(nlat * sizeof *gw);
	double *s = malloc(nlat * sizeof *s);

	S.y = malloc(3 * S.n * sizeof *S.y);
	S.nrm = malloc(3 * S.n * sizeof *S.nrm);
	S.w = malloc(S.n * sizeof *S.w);
	shcap_sht_gauss_legendre(nlat, x, gw, s);
	for (int j = 0; j < nlat; j++)
		for (int k = 0; k < nlon; k++) {
			const size_t i = (size_t)j * nlon + k;
			const double ph = 2 * M_PI * k / nlon;
			const double e[3] = { s[j] * cos(ph), s[j] * sin(ph), x[j] };
			for (int d = 0; d < 3; d++) {
				S.nrm[3 * i + d] = e[d];
				S.y[3 * i + d] = c[d] + a * e[d];
			}
			S.w[i] = a * a * gw[j] * 2 * M_PI / nlon;
		}
	free(x), free(gw), free(s);
	return S;
}

static void nodes_free(struct nodes *S) { free(S->y), free(S->nrm), free(S->w); }

static double norm3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

static double reldiff3(const double a[3], const double b[3])
{
	const double d[3] = { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
	return norm3(d) / norm3(b);
}

/* Targets at distance a + gap from the centre along a few directions, none through a
 * node's meridian on purpose. */
#define NDIR 4
static const double dirs[NDIR][3] = {
	{ 0.48, 0.6, 0.64 }, { -0.8, 0.36, -0.48 }, { 0.0, -0.6, 0.8 }, { 0.6, -0.8, 0.0 }
};

static void targets(const double c[3], double dist, double x[3 * NDIR])
{
	for (int t = 0; t < NDIR; t++) {
		const double l = norm3(dirs[t]);
		for (int d = 0; d < 3; d++)
			x[3 * t + d] = c[d] + dist * dirs[t][d] / l;
	}
}

/* Translating sphere, free space: the worst relative error over the targets. */
static double translating_error(int q, double gap)
{
	const double a = 1, c[3] = { 0.1, 0.2, -0.3 }, F[3] = { 1.0, -0.4, 0.7 };
	struct nodes S = sphere_nodes(q, a, c);
	double *f = malloc(3 * S.n * sizeof *f), x[3 * NDIR], u[3 * NDIR], worst = 0;

	for (size_t i = 0; i < S.n; i++)
		for (int d = 0; d < 3; d++)
			f[3 * i + d] = F[d] / (4 * M_PI * a * a) * S.w[i];
	targets(c, a + gap, x);
	struct shcap_kernelsum_sources src = { S.n, S.y, f, NULL, NULL };
	if (shcap_kernelsum_velocity(&src, NDIR, x, 0, 0, u))
		worst = NAN;
	for (int t = 0; t < NDIR && worst == worst; t++) {
		const double r[3] = { x[3 * t] - c[0], x[3 * t + 1] - c[1], x[3 * t + 2] - c[2] };
		const double r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2], ir = 1 / sqrt(r2);
		const double ir3 = ir / r2, ir5 = ir3 / r2;
		double G[9], want[3] = { 0, 0, 0 };
		shcap_green_stokeslet(r, G);
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				want[i] += (G[3 * i + j] + a * a / 3 *
				            ((i == j) * ir3 - 3 * r[i] * r[j] * ir5)) * F[j];
		const double e = reldiff3(u + 3 * t, want);
		worst = e > worst ? e : worst;
	}
	free(f);
	nodes_free(&S);
	return worst;
}

/* Lorentz's identity for a point force at xp inside the sphere (centre c, radius 1),
 * with the wall or without: the worst relative error at targets at the given distance
 * from the centre (outside), or the largest |sum| / |8π S F| inside (dist < 1). */
static double lorentz_error(int q, int wall, double dist)
{
	const double c[3] = { 0.2, 1.5, -0.1 }, xp[3] = { 0.45, 1.3, 0.05 };
	const double F[3] = { 0.3, 1.0, -0.6 };
	struct nodes S = sphere_nodes(q, 1.0, c);
	double *f = malloc(3 * S.n * sizeof *f), *v = malloc(3 * S.n * sizeof *v);
	double *m = malloc(3 * S.n * sizeof *m), x[3 * NDIR], u[3 * NDIR], worst = 0;

	for (size_t i = 0; i < S.n; i++) {
		const double *y = S.y + 3 * i, *n = S.nrm + 3 * i;
		double Sm[9], T[27];
		if (wall) {
			shcap_green_blake(y, xp, Sm);
			shcap_green_blake_stress(y, xp, T);
		} else {
			const double r[3] = { y[0] - xp[0], y[1] - xp[1], y[2] - xp[2] };
			shcap_green_stokeslet(r, Sm);
			shcap_green_stresslet(r, T);
		}
		for (int a = 0; a < 3; a++) {
			double ua = 0, fa = 0;
			for (int j = 0; j < 3; j++) {
				ua += Sm[3 * a + j] * F[j];
				for (int k = 0; k < 3; k++)
					fa += T[9 * a + 3 * j + k] * F[j] * n[k];
			}
			v[3 * i + a] = ua;
			f[3 * i + a] = -fa * S.w[i];
			m[3 * i + a] = n[a] * S.w[i];
		}
	}
	targets(c, dist, x);
	struct shcap_kernelsum_sources src = { S.n, S.y, f, m, v };
	if (shcap_kernelsum_velocity(&src, NDIR, x, wall ? SHCAP_KERNELSUM_WALL : 0, 0, u))
		worst = NAN;
	for (int t = 0; t < NDIR && worst == worst; t++) {
		const double *x0 = x + 3 * t;
		double Sm[9], want[3] = { 0, 0, 0 };
		if (wall)
			shcap_green_blake(x0, xp, Sm);
		else {
			const double r[3] = { x0[0] - xp[0], x0[1] - xp[1], x0[2] - xp[2] };
			shcap_green_stokeslet(r, Sm);
		}
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				want[i] += 8 * M_PI * Sm[3 * i + j] * F[j];
		double e;
		if (dist > 1)
			e = reldiff3(u + 3 * t, want);
		else
			e = norm3(u + 3 * t) / norm3(want);
		worst = e > worst ? e : worst;
	}
	free(f), free(v), free(m);
	nodes_free(&S);
	return worst;
}

/* The sum's result does not depend on the thread count, bit for bit. */
static int threads_agree(void)
{
	const double c[3] = { 0, 2, 0 };
	struct nodes S = sphere_nodes(16, 1.0, c);
	double x[3 * NDIR], u1[3 * NDIR], u2[3 * NDIR];
	int st;

	for (size_t i = 0; i < 3 * S.n; i++)
		S.nrm[i] *= 0.01;   /* any strengths will do: reuse the normals */
	targets(c, 1.3, x);
	struct shcap_kernelsum_sources src = { S.n, S.y, S.nrm, S.nrm, S.y };
	omp_set_num_threads(1);
	st = shcap_kernelsum_velocity(&src, NDIR, x, SHCAP_KERNELSUM_WALL, 0, u1);
	omp_set_num_threads(2);
	st |= shcap_kernelsum_velocity(&src, NDIR, x, SHCAP_KERNELSUM_WALL, 0, u2);
	nodes_free(&S);
	return st == 0 && memcmp(u1, u2, sizeof u1) == 0;
}

static void refusals(void)
{
	const double y[3] = { 0, 1, 0 }, below[3] = { 0, -0.1, 0 }, q[3] = { 1, 0, 0 };
	double x[3] = { 0, 3, 0 }, u[3];
	struct shcap_kernelsum_sources dl_alone = { 1, y, NULL, NULL, q };
	struct shcap_kernelsum_sources under = { 1, below, q, NULL, NULL };
	struct shcap_kernelsum_sources fine = { 1, y, q, NULL, NULL };

	ok(shcap_kernelsum_velocity(&dl_alone, 1, x, 0, 0, u) == SHCAP_EINVAL,
	   "a double-layer density without its normals is refused");
	ok(shcap_kernelsum_velocity(&under, 1, x, SHCAP_KERNELSUM_WALL, 0, u) == SHCAP_EINVAL,
	   "a source below the wall is refused with the wall");
	ok(shcap_kernelsum_velocity(&under, 1, x, 0, 0, u) == 0,
	   "the same source is summed in free space");
	ok(shcap_kernelsum_velocity(&fine, 1, x, 0, 1.5, u) == SHCAP_EINVAL,
	   "a precision outside [0, 1) is refused");
	x[1] = -1;
	ok(shcap_kernelsum_velocity(&fine, 1, x, SHCAP_KERNELSUM_WALL, 0, u) == SHCAP_EINVAL,
	   "a target below the wall is refused with the wall");
}

int main(void)
{
	/* Far targets: spectral accuracy. Measured: 6.5e-9 at gap 1, q 12 and 2.2e-10 at gap
	 * 0.5, q 24 (the integrand's nearest singularity is the target: its harmonics fall as
	 * (a/(a + gap))^n and the grid integrates to degree 2q + 1); Lorentz's identity at
	 * q 48: 1.5e-13 (free space), 2.8e-13 (wall) outside, 1e-16..2e-16 inside. Tolerances
	 * about 5x those. */
	const double e_far = translating_error(12, 1.0), e_fine = translating_error(24, 0.5);
	ok(e_far < 3e-8, "translating sphere, free space, gap 1, q 12: error %.2e < 3e-8", e_far);
	ok(e_fine < 1e-9, "translating sphere, gap 0.5, q 24: error %.2e < 1e-9", e_fine);
	for (int wall = 0; wall < 2; wall++) {
		const char *where = wall ? "above the wall" : "free space";
		const double out = lorentz_error(48, wall, 1.4), in = lorentz_error(48, wall, 0.3);
		ok(out < 1.5e-12, "Lorentz's identity, %s, outside: error %.2e < 1.5e-12", where, out);
		ok(in < 1e-15, "Lorentz's identity, %s, inside: |sum| %.2e < 1e-15 of 8pi S F",
		   where, in);
	}
	omp_set_num_threads(omp_get_num_procs());
	ok(threads_agree(), "the sum is the same with 1 and 2 threads, bit for bit");
	refusals();

	/* The degree rule: the error at its degree within tol; the degree within 2x (and 8) of
	 * the smallest even degree that meets tol. */
	const double rule_gaps[] = { 1.0, 0.5, 0.2, 0.1 }, tols[] = { 1e-5, 1e-8 };
	for (int k = 0; k < 2; k++)
		for (int g = 0; g < 4; g++) {
			const int d = shcap_kernelsum_degree(rule_gaps[g], 1.0, tols[k], 4);
			int best = 4;
			while (translating_error(best, rule_gaps[g]) > tols[k] && best < 400)
				best += 2;
			const double e = translating_error(d, rule_gaps[g]);
			ok(e <= tols[k] && d <= 2 * best + 8, "degree rule, gap %g, tol %g: degree %d "
			   "(smallest %d), error %.1e", rule_gaps[g], tols[k], d, best, e);
		}

	/* The plain quadrature against the gap, for the README's table. */
	const double gaps[] = { 1.0, 0.5, 0.2, 0.1, 0.05, 0.02 };
	const int qs[] = { 12, 24, 48 };
	printf("# plain quadrature of a translating sphere's single layer: relative error\n");
	printf("# gap/a   q=12      q=24      q=48\n");
	for (size_t g = 0; g < sizeof gaps / sizeof *gaps; g++) {
		printf("# %-6g", gaps[g]);
		for (size_t k = 0; k < sizeof qs / sizeof *qs; k++)
			printf("  %.2e", translating_error(qs[k], gaps[g]));
		printf("\n");
	}
	return done_testing();
}
