/* Unit tests of lib/green: the Stokeslet and Blake's wall tensor (DESIGN §2), their
 * pressure and stress, and the double-layer kernels, point by point (the surface
 * integrals of the double layer are in t-doublelayer.c).
 * Every check names the physical fact and its tolerance; sample points come from a fixed
 * pseudo-random sequence, so a failure is reproducible. */
#include <math.h>
#include <stdint.h>

#include "green.h"
#include "tap.h"

#define W 1 /* wall-normal index */

static uint64_t rng_state = 0x5eedcafef00dULL;

/* Uniform in [lo, hi) (splitmix64). */
static double uniform(double lo, double hi)
{
	uint64_t z = (rng_state += 0x9e3779b97f4a7c15ULL);

	z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
	z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
	z ^= z >> 31;
	return lo + (hi - lo) * (double)(z >> 11) * 0x1.0p-53;
}

static double maxabs(const double *a, int n)
{
	double m = 0;

	for (int k = 0; k < n; k++)
		if (fabs(a[k]) > m || isnan(a[k]))
			m = isnan(a[k]) ? INFINITY : fabs(a[k]);
	return m;
}

static void oseen_ref(const double r[3], double G[9])
{
	double n = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);

	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			G[3 * i + j] = (i == j) / n + r[i] * r[j] / (n * n * n);
}

/* Literal transcription of DESIGN §2, independent of the rearranged kernel:
 * S_ij = G0_ij(r) − G0_ij(R) + 2h D_jj ∂φ_i/∂R_j. dw is D_ww (−1 is Blake; +1 is a
 * deliberately wrong tensor, to show that the checks can fail). */
static void blake_ref(const double x[3], const double y[3], double dw, double S[9])
{
	double h = y[W], r[3], R[3], g[9], gR[9];

	for (int k = 0; k < 3; k++) {
		r[k] = x[k] - y[k];
		R[k] = x[k] - (k == W ? -y[k] : y[k]);
	}
	oseen_ref(r, g);
	oseen_ref(R, gR);
	double Rn = sqrt(R[0] * R[0] + R[1] * R[1] + R[2] * R[2]);
	double R3 = Rn * Rn * Rn, R5 = R3 * Rn * Rn;
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			double dij = i == j, diw = i == W, djw = j == W;
			double D = j == W ? dw : 1.0;
			double dphi = h * (dij / R3 - 3 * R[i] * R[j] / R5) + diw * R[j] / R3
			    - (dij * R[W] + djw * R[i]) / R3 + 3 * R[i] * R[W] * R[j] / R5;
			S[3 * i + j] = g[3 * i + j] - gR[3 * i + j] + 2 * h * D * dphi;
		}
}

static void random_above(double p[3], double hmin, double hmax, double span)
{
	p[0] = uniform(-span, span);
	p[1] = uniform(hmin, hmax);
	p[2] = uniform(-span, span);
}

/* A pair above the wall with |x − y| in [dmin, dmax], heights in [hmin, hmax]. */
static void random_pair(double x[3], double y[3], double hmin, double hmax, double dmin,
                        double dmax)
{
	for (;;) {
		random_above(x, hmin, hmax, 2.0);
		random_above(y, hmin, hmax, 2.0);
		double d = hypot(hypot(x[0] - y[0], x[1] - y[1]), x[2] - y[2]);
		if (d >= dmin && d <= dmax)
			return;
	}
}

typedef void tensor_fn(const double x[3], const double y[3], double T[9]);

static void stokeslet_xy(const double x[3], const double y[3], double T[9])
{
	const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };

	shcap_green_stokeslet(r, T);
}

/* r_i r_j/|r|³ alone: not solenoidal, ∂_i (r_i r_j/r³) = r_j/r³ (FD control). */
static void dyad_xy(const double x[3], const double y[3], double T[9])
{
	double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
	double n = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);

	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			T[3 * i + j] = r[i] * r[j] / (n * n * n);
}

/* div[j] = ∂T_ij/∂x_i by the 4th-order central difference
 * f' = (f(−2e) − 8 f(−e) + 8 f(e) − f(2e))/(12e) + O(e⁴). */
static void fd_div(tensor_fn *T, const double x[3], const double y[3], double e,
                   double div[3])
{
	static const double c[4] = { 1, -8, 8, -1 }, s[4] = { -2, -1, 1, 2 };

	div[0] = div[1] = div[2] = 0;
	for (int i = 0; i < 3; i++)
		for (int k = 0; k < 4; k++) {
			double xs[3] = { x[0], x[1], x[2] }, t[9];
			xs[i] += s[k] * e;
			T(xs, y, t);
			for (int j = 0; j < 3; j++)
				div[j] += c[k] * t[3 * i + j] / (12 * e);
		}
}

/* 1. No slip: S(x, y) = 0 for x on the wall, |S| ≤ 1e-14 max|G0(x − y)| (max-abs entries),
 * poles at heights 0.01..10 and field points up to 20 away along the wall. */
static void test_wall(void)
{
	double worst = 0, worst_bad = 0;

	for (int n = 0; n < 2000; n++) {
		double y[3], x[3], S[9], G[9], bad[9];
		random_above(y, 0.01, 10.0, 10.0);
		x[0] = uniform(-10, 10), x[1] = 0, x[2] = uniform(-10, 10);
		const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
		shcap_green_blake(x, y, S);
		shcap_green_stokeslet(r, G);
		blake_ref(x, y, +1.0, bad);
		worst = fmax(worst, maxabs(S, 9) / maxabs(G, 9));
		worst_bad = fmax(worst_bad, maxabs(bad, 9) / maxabs(G, 9));
	}
	ok_abs(worst, 0, 1e-14, "no slip: max|S(x on wall, y)|/max|G0| <= 1e-14 (2000 pairs)");
	ok(worst_bad > 0.1, "control: with D = I instead of diag(1,-1,1) this check fails "
	   "(max ratio %.3g > 0.1)", worst_bad);
}

/* 2. Incompressibility: ∂S_ij/∂x_i = 0, by 4th-order FD with e = 1e-3, |div| ≤ 1e-7
 * (absolute; |x − y| in 0.5..3, heights 0.5..3, so |S| = O(1), |∇S| = O(10)). */
static void test_divergence(void)
{
	double worst = 0;

	for (int n = 0; n < 200; n++) {
		double x[3], y[3], div[3];
		random_pair(x, y, 0.5, 3.0, 0.5, 3.0);
		fd_div(shcap_green_blake, x, y, 1e-3, div);
		worst = fmax(worst, maxabs(div, 3));
	}
	ok_abs(worst, 0, 1e-7, "solenoidal: max_j |d S_ij/d x_i| <= 1e-7 (FD, 200 pairs)");

	worst = 0;
	for (int n = 0; n < 200; n++) {
		double x[3], y[3], div[3];
		random_pair(x, y, 0.5, 3.0, 0.5, 3.0);
		fd_div(shcap_green_blake_image, x, y, 1e-3, div);
		worst = fmax(worst, maxabs(div, 3));
	}
	ok_abs(worst, 0, 1e-7, "the image part alone is solenoidal: <= 1e-7 (FD, 200 pairs)");
}

/* 3. Reciprocity (Lorentz): S_ij(x, y) = S_ji(y, x), max diff ≤ 1e-13 max|S|, heights
 * 0.01..10 including near-wall and near-contact pairs. */
static void test_reciprocity(void)
{
	double worst = 0;

	for (int n = 0; n < 2000; n++) {
		double x[3], y[3], Sxy[9], Syx[9], d[9];
		random_pair(x, y, 0.01, 10.0, 1e-3, 40.0);
		shcap_green_blake(x, y, Sxy);
		shcap_green_blake(y, x, Syx);
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				d[3 * i + j] = Sxy[3 * i + j] - Syx[3 * j + i];
		worst = fmax(worst, maxabs(d, 9) / maxabs(Sxy, 9));
	}
	ok_abs(worst, 0, 1e-13, "reciprocity: max|S_ij(x,y) - S_ji(y,x)|/max|S| <= 1e-13 "
	       "(2000 pairs)");
}

/* 4. Far from the wall the wall is felt only through the O(1/h) self-image:
 * pair at height ~1e4, separation 0.5..2: max|S − G0|/max|G0| ≤ 1e-3, and S − G0 equals
 * its value at the pole, image_xx(y, y) = −3/(4h) (test 5), to relative 1e-3 ~ |r|/h. */
static void test_far(void)
{
	double worst = 0, worst_xx = 0;

	for (int n = 0; n < 200; n++) {
		double y[3] = { uniform(-1, 1), 1e4 + uniform(-1, 1), uniform(-1, 1) };
		double x[3], S[9], G[9], d[9];
		double len = uniform(0.5, 2.0), u[3], un;
		do {
			u[0] = uniform(-1, 1), u[1] = uniform(-1, 1), u[2] = uniform(-1, 1);
			un = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
		} while (un < 0.1 || un > 1);
		for (int k = 0; k < 3; k++)
			x[k] = y[k] + len * u[k] / un;
		const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
		shcap_green_blake(x, y, S);
		shcap_green_stokeslet(r, G);
		for (int k = 0; k < 9; k++)
			d[k] = S[k] - G[k];
		worst = fmax(worst, maxabs(d, 9) / maxabs(G, 9));
		double want = -3.0 / (4.0 * y[W]);
		worst_xx = fmax(worst_xx, fabs(d[0] - want) / fabs(want));
	}
	ok_abs(worst, 0, 1e-3, "far from the wall (h ~ 1e4, |r| 0.5..2): max|S - G0|/max|G0| "
	       "<= 1e-3");
	ok_abs(worst_xx, 0, 1e-3, "far from the wall: (S - G0)_xx = -3/(4h) to relative 1e-3");
}

/* 5. Wall mobility of a sphere (radius a, force F at height h), leading reflection:
 * u = F/(6π μ a) [1 − (9/16)(a/h)] parallel, [1 − (9/8)(a/h)] normal. The correction is
 * the image flow at the pole, Δu = image(y, y)·F/(8π μ), so relative to F/(6π μ a)
 *     (6π a/8π) image(y, y) = (3a/4) image(y, y) = −(9/16)(a/h) ∥, −(9/8)(a/h) ⊥,
 * i.e. image_xx = image_zz = −3/(4h), image_yy = −3/(2h), off-diagonal 0.
 * By hand from DESIGN §2 at x = y: R = 2h e_y, |R| = 2h,
 *     G0(R): xx = 1/(2h), yy = 1/(2h) + (2h)²/(2h)³ = 1/h;
 *     ∂φ_x/∂R_x = h/R³ − R_w/R³ = −h/(8h³) = −1/(8h²)             → 2h·(+1)·that = −1/(4h);
 *     ∂φ_y/∂R_y = h(1/R³ − 3/R³) + R_w/R³ − 2R_w/R³ + 3R_w/R³ = 2h/R³ = 1/(4h²)
 *                                                                  → 2h·(−1)·that = −1/(2h);
 *     image_xx = −1/(2h) − 1/(4h) = −3/(4h),  image_yy = −1/h − 1/(2h) = −3/(2h).
 * Checked for several h (a = 1) to relative 1e-12, off-diagonals to 1e-12/h. */
static void test_self_image(void)
{
	static const double hs[] = { 0.05, 0.5, 1.0, 2.0, 7.5, 100.0 };
	const double a = 1.0;

	for (unsigned n = 0; n < sizeof hs / sizeof hs[0]; n++) {
		double h = hs[n], y[3] = { uniform(-5, 5), h, uniform(-5, 5) }, S[9];
		shcap_green_blake_image(y, y, S);
		ok_rel(0.75 * a * S[0], -9.0 / 16.0 * a / h, 1e-12,
		       "h = %g: parallel (x) mobility correction -(9/16)(a/h)", h);
		ok_rel(0.75 * a * S[8], -9.0 / 16.0 * a / h, 1e-12,
		       "h = %g: parallel (z) mobility correction -(9/16)(a/h)", h);
		ok_rel(0.75 * a * S[4], -9.0 / 8.0 * a / h, 1e-12,
		       "h = %g: normal mobility correction -(9/8)(a/h)", h);
		double off[6] = { S[1], S[2], S[3], S[5], S[6], S[7] };
		ok_abs(maxabs(off, 6), 0, 1e-12 / h,
		       "h = %g: self-image is diagonal (no force-velocity coupling)", h);
	}
}

/* 6. The Stokeslet: symmetric exactly, solenoidal (FD as in 2, ≤ 1e-7), known values,
 * and the FD divergence measures a non-solenoidal field correctly (control). */
static void test_stokeslet(void)
{
	double asym = 0, worst = 0, ctl = 0;

	for (int n = 0; n < 200; n++) {
		double x[3], y[3], G[9], div[3];
		random_pair(x, y, 0.5, 3.0, 0.5, 3.0);
		const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
		shcap_green_stokeslet(r, G);
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				asym = fmax(asym, fabs(G[3 * i + j] - G[3 * j + i]));
		fd_div(stokeslet_xy, x, y, 1e-3, div);
		worst = fmax(worst, maxabs(div, 3));
		fd_div(dyad_xy, x, y, 1e-3, div);
		double n3 = pow(r[0] * r[0] + r[1] * r[1] + r[2] * r[2], 1.5);
		for (int j = 0; j < 3; j++)
			ctl = fmax(ctl, fabs(div[j] - r[j] / n3));
	}
	ok(asym == 0, "Stokeslet symmetric G_ij = G_ji exactly (max diff %g)", asym);
	ok_abs(worst, 0, 1e-7, "Stokeslet solenoidal: max_j |d G_ij/d x_i| <= 1e-7 (FD)");
	ok_abs(ctl, 0, 1e-7, "control: FD recovers d_i(r_i r_j/r^3) = r_j/r^3 to 1e-7");

	double G[9];
	shcap_green_stokeslet((const double[3]){ 0, 0, 2 }, G);
	ok(G[0] == 0.5 && G[4] == 0.5 && G[8] == 1.0 && G[1] == 0 && G[2] == 0 && G[5] == 0,
	   "G0(2 e_z) = diag(1/2, 1/2, 1) exactly");
}

/* 7. The rearranged kernel agrees with the literal DESIGN §2 formula, and
 * shcap_green_blake = Stokeslet + image: max diff ≤ 1e-13 max|G0(x − y)|. */
static void test_reference(void)
{
	double worst = 0, split = 0;

	for (int n = 0; n < 5000; n++) {
		double x[3], y[3], S[9], ref[9], G[9], I[9], d[9], e[9];
		random_pair(x, y, 0.001, 10.0, 1e-3, 40.0);
		if (n % 5 == 0)
			x[W] = 0; /* on the wall too */
		const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
		shcap_green_blake(x, y, S);
		blake_ref(x, y, -1.0, ref);
		shcap_green_stokeslet(r, G);
		shcap_green_blake_image(x, y, I);
		for (int k = 0; k < 9; k++) {
			d[k] = S[k] - ref[k];
			e[k] = S[k] - (G[k] + I[k]);
		}
		worst = fmax(worst, maxabs(d, 9) / maxabs(G, 9));
		split = fmax(split, maxabs(e, 9) / maxabs(G, 9));
	}
	ok_abs(worst, 0, 1e-13, "kernel = literal DESIGN 2 formula to 1e-13 max|G0| (5000 pairs)");
	ok_abs(split, 0, 1e-15, "blake = stokeslet + blake_image to 1e-15 max|G0|");
}

/* ---- pressure, stress and double layer (green.h header comment) ---- */

typedef void vector_fn(const double x[3], const double y[3], double P[3]);
typedef void stress_fn(const double x[3], const double y[3], double T[27]);

static void blake_ref_xy(const double x[3], const double y[3], double S[9])
{
	blake_ref(x, y, -1.0, S);
}

/* Image of the literal formula: blake_ref − G0(x − y). */
static void blake_ref_image(const double x[3], const double y[3], double S[9])
{
	const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
	double G[9];

	blake_ref(x, y, -1.0, S);
	oseen_ref(r, G);
	for (int k = 0; k < 9; k++)
		S[k] -= G[k];
}

/* The same kernels with field point and pole swapped: S(y, x) as a function of x. */
static void blake_ref_yx(const double x[3], const double y[3], double S[9])
{
	blake_ref(y, x, -1.0, S);
}

static void stokeslet_pressure_xy(const double x[3], const double y[3], double P[3])
{
	const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };

	shcap_green_stokeslet_pressure(r, P);
}

static void stresslet_xy(const double x[3], const double y[3], double T[27])
{
	const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };

	shcap_green_stresslet(r, T);
}

/* Control: Blake's pressure with the doublet's pressure term of the wrong sign (+4h). */
static void blake_pressure_bad(const double x[3], const double y[3], double P[3])
{
	const double h = y[W], R[3] = { x[0] - y[0], x[1] + h, x[2] - y[2] };
	double Rn = sqrt(R[0] * R[0] + R[1] * R[1] + R[2] * R[2]), R3 = Rn * Rn * Rn;

	shcap_green_blake_pressure(x, y, P);
	for (int j = 0; j < 3; j++) {
		double D = j == W ? -1.0 : 1.0;
		P[j] += 8 * h * D * ((j == W) / R3 - 3 * R[W] * R[j] / (R3 * Rn * Rn));
	}
}

/* g[9*k + 3*i + j] = ∂S_ij/∂x_k by the 4th-order central difference of fd_div. */
static void fd_grad(tensor_fn *S, const double x[3], const double y[3], double e,
                    double g[27])
{
	static const double c[4] = { 1, -8, 8, -1 }, s[4] = { -2, -1, 1, 2 };

	for (int m = 0; m < 27; m++)
		g[m] = 0;
	for (int k = 0; k < 3; k++)
		for (int l = 0; l < 4; l++) {
			double xs[3] = { x[0], x[1], x[2] }, t[9];
			xs[k] += s[l] * e;
			S(xs, y, t);
			for (int m = 0; m < 9; m++)
				g[9 * k + m] += c[l] * t[m] / (12 * e);
		}
}

/* The stress from its definition, T_ijk = −δ_ik P_j + ∂_k S_ij + ∂_i S_kj, with the
 * velocity gradient by FD (g from fd_grad). */
static void stress_from(const double g[27], const double P[3], double T[27])
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			for (int k = 0; k < 3; k++)
				T[9 * i + 3 * j + k] = -(i == k) * P[j] + g[9 * k + 3 * i + j] +
				                       g[9 * i + 3 * k + j];
}

static double maxdiff(const double *a, const double *b, int n)
{
	double m = 0;

	for (int k = 0; k < n; k++)
		m = fmax(m, isnan(a[k] - b[k]) ? INFINITY : fabs(a[k] - b[k]));
	return m;
}

/* 8. The stress kernels against the definition T = −δ P + ∇S + ∇Sᵀ with ∇S by 4th-order
 * FD (e = 1e-3) of the literal velocity kernels (blake_ref, oseen_ref), pairs with
 * |x − y| and heights in 0.5..3: max|T − T_FD|/max|T| measured 5e-11 (2e-12 for the
 * image alone; truncation e⁴ ∂⁵S); tolerances 3e-10 and 1e-11. Also with the derivatives taken with respect to the pole of
 * S(x0, ·): T_ijk(x, x0) = −δ_ik P_j(x, x0) + ∂_{x_k} S_ji(x0, x) + ∂_{x_i} S_jk(x0, x)
 * (the double layer is the flow at x0 of a force dipole and a source at x, Lorentz). */
static void test_stress_fd(void)
{
	double w0 = 0, wb = 0, wi = 0, wp = 0;

	for (int n = 0; n < 200; n++) {
		double x[3], y[3], g[27], P[3], T[27], F[27], gt[27];
		random_pair(x, y, 0.5, 3.0, 0.5, 3.0);
		fd_grad(stokeslet_xy, x, y, 1e-3, g);
		stokeslet_pressure_xy(x, y, P);
		stress_from(g, P, F);
		stresslet_xy(x, y, T);
		w0 = fmax(w0, maxdiff(T, F, 27) / maxabs(T, 27));

		fd_grad(blake_ref_xy, x, y, 1e-3, g);
		shcap_green_blake_pressure(x, y, P);
		stress_from(g, P, F);
		shcap_green_blake_stress(x, y, T);
		wb = fmax(wb, maxdiff(T, F, 27) / maxabs(T, 27));

		/* ∂_{x_k} S_ji(x0 = y, x): transpose the FD gradient of S(y, ·) */
		fd_grad(blake_ref_yx, x, y, 1e-3, gt);
		for (int k = 0; k < 3; k++)
			for (int i = 0; i < 3; i++)
				for (int j = 0; j < 3; j++)
					g[9 * k + 3 * i + j] = gt[9 * k + 3 * j + i];
		stress_from(g, P, F);
		wp = fmax(wp, maxdiff(T, F, 27) / maxabs(T, 27));

		fd_grad(blake_ref_image, x, y, 1e-3, g);
		shcap_green_blake_pressure_image(x, y, P);
		stress_from(g, P, F);
		shcap_green_blake_stress_image(x, y, T);
		wi = fmax(wi, maxdiff(T, F, 27) / maxabs(T, 27));
	}
	ok_abs(w0, 0, 3e-10, "stresslet T0 = -6 rrr/r^5 is the stress of G0 with P0 = 2r/r^3 "
	       "(FD, 200 pairs, rel. 3e-10)");
	ok_abs(wb, 0, 3e-10, "Blake stress = -delta P^B + grad S + grad S^T (FD of the literal "
	       "DESIGN 2 tensor, 200 pairs, rel. 3e-10)");
	ok_abs(wi, 0, 1e-11, "image stress = stress of the image velocity and pressure (FD, "
	       "rel. 1e-11)");
	ok_abs(wp, 0, 3e-10, "reciprocal form: T_ijk(x,x0) = -d_ik P_j + d/dx_k S_ji(x0,x) + "
	       "d/dx_i S_jk(x0,x) (FD in the pole, rel. 3e-10)");
}

/* ∇P_j and ∇²S_ij by 4th-order FD: res = max_ij |∂_i P_j − ∇²S_ij|. */
static double stokes_residual(tensor_fn *S, vector_fn *P, const double x[3],
                              const double y[3], double e)
{
	static const double c1[4] = { 1, -8, 8, -1 }, s1[4] = { -2, -1, 1, 2 };
	static const double c2[5] = { -1, 16, -30, 16, -1 }, s2[5] = { -2, -1, 0, 1, 2 };
	double gp[9] = { 0 }, lap[9] = { 0 };

	for (int k = 0; k < 3; k++) {
		for (int l = 0; l < 4; l++) {
			double xs[3] = { x[0], x[1], x[2] }, p[3];
			xs[k] += s1[l] * e;
			P(xs, y, p);
			for (int j = 0; j < 3; j++)
				gp[3 * k + j] += c1[l] * p[j] / (12 * e);
		}
		for (int l = 0; l < 5; l++) {
			double xs[3] = { x[0], x[1], x[2] }, t[9];
			xs[k] += s2[l] * e;
			S(xs, y, t);
			for (int m = 0; m < 9; m++)
				lap[m] += c2[l] * t[m] / (12 * e * e);
		}
	}
	return maxdiff(gp, lap, 9);
}

/* 9. Stokes equations of the pressure: ∇P_j = ∇²S_ij (μ = 1) for the image system alone,
 * for Blake's full tensor and for the Stokeslet, 4th-order FD with e = 2e-3 (pairs with
 * separation and heights in 0.5..3, |∇P| = O(1..10)); measured 1.7e-8 absolute, 1e-9
 * for the image alone (truncation e⁴ ∂⁶S, roundoff 1e-16|S|/e²); tolerances 1e-7 and
 * 5e-9. Control: the image pressure
 * with the doublet term of the wrong sign fails by O(1). */
static void test_pressure(void)
{
	double wi = 0, wb = 0, w0 = 0, bad = 0;

	for (int n = 0; n < 200; n++) {
		double x[3], y[3];
		random_pair(x, y, 0.5, 3.0, 0.5, 3.0);
		wi = fmax(wi, stokes_residual(blake_ref_image, shcap_green_blake_pressure_image,
		                              x, y, 2e-3));
		wb = fmax(wb, stokes_residual(blake_ref_xy, shcap_green_blake_pressure, x, y,
		                              2e-3));
		w0 = fmax(w0, stokes_residual(stokeslet_xy, stokeslet_pressure_xy, x, y, 2e-3));
		bad = fmax(bad, stokes_residual(blake_ref_xy, blake_pressure_bad, x, y, 2e-3));
	}
	ok_abs(wi, 0, 5e-9, "image pressure: grad P^img_j = lap image_ij (FD, 200 pairs, 5e-9)");
	ok_abs(wb, 0, 1e-7, "Blake pressure: grad P^B_j = lap S_ij (FD, 200 pairs, 1e-7)");
	ok_abs(w0, 0, 1e-7, "Stokeslet pressure: grad P0_j = lap G0_ij (FD, 200 pairs, 1e-7)");
	ok(bad > 1e-2, "control: +4h instead of -4h in the image pressure fails (%.3g > 1e-2)",
	   bad);

	/* The pressure decays, no additive constant: the wall cancels the Stokeslet's 2/d²
	 * (|P0| d³ ~ 2d ~ 2e3) and |P^B| d³ ≤ 100 at distance d ~ 1e3 (measured 30). */
	double worst = 0;
	for (int n = 0; n < 100; n++) {
		double y[3], x[3], P[3];
		random_above(y, 0.1, 3.0, 1.0);
		x[0] = 1e3 * uniform(-1, 1), x[1] = uniform(0, 1e3), x[2] = 1e3;
		double d = hypot(hypot(x[0] - y[0], x[1] - y[1]), x[2] - y[2]);
		shcap_green_blake_pressure(x, y, P);
		worst = fmax(worst, maxabs(P, 3) * d * d * d);
	}
	ok(worst <= 100, "Blake pressure decays like 1/d^3 (max |P| d^3 = %.3g <= 100 at "
	   "d ~ 1e3)", worst);
}

/* ∂_k T_ijk by 4th-order FD. */
static void fd_stress_div(stress_fn *T, const double x[3], const double y[3], double e,
                          double div[9])
{
	static const double c[4] = { 1, -8, 8, -1 }, s[4] = { -2, -1, 1, 2 };

	for (int m = 0; m < 9; m++)
		div[m] = 0;
	for (int k = 0; k < 3; k++)
		for (int l = 0; l < 4; l++) {
			double xs[3] = { x[0], x[1], x[2] }, t[27];
			xs[k] += s[l] * e;
			T(xs, y, t);
			for (int i = 0; i < 3; i++)
				for (int j = 0; j < 3; j++)
					div[3 * i + j] += c[l] * t[9 * i + 3 * j + k] / (12 * e);
		}
}

/* 10. Algebra of the stress: T_ijk = T_kji (symmetric stress) to 2e-14 max|T| (rounding:
 * measured 5e-15), T0 fully symmetric to 1e-15 max|T0|, T_iji = −3 P_j (incompressible:
 * tr σ = −3p) to 2e-13 max|T| (measured 6e-14: cancellation in the trace near contact,
 * pairs down to |r| = 1e-3), and the
 * force balance ∂_k T_ijk = 0 away from the pole (FD e = 1e-3, |T| = O(1..10) for
 * separations and heights 0.5..3; measured 5e-9, 1e-11 for the image alone; tolerances
 * 3e-8 and 1e-10). */
static void test_stress_algebra(void)
{
	double sym = 0, sym0 = 0, tr = 0, div = 0, divi = 0;

	for (int n = 0; n < 2000; n++) {
		double x[3], y[3], T[27], T0[27], P[3], P0[3];
		random_pair(x, y, 0.01, 10.0, 1e-3, 40.0);
		const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
		shcap_green_blake_stress(x, y, T);
		shcap_green_blake_pressure(x, y, P);
		shcap_green_stresslet(r, T0);
		shcap_green_stokeslet_pressure(r, P0);
		double s = 0, s0 = 0, t = 0, nt = maxabs(T, 27);
		for (int i = 0; i < 3; i++)
			for (int j = 0; j < 3; j++)
				for (int k = 0; k < 3; k++) {
					s = fmax(s, fabs(T[9 * i + 3 * j + k] - T[9 * k + 3 * j + i]));
					s0 = fmax(s0, fabs(T0[9 * i + 3 * j + k] - T0[9 * j + 3 * i + k]));
					s0 = fmax(s0, fabs(T0[9 * i + 3 * j + k] - T0[9 * k + 3 * j + i]));
				}
		for (int j = 0; j < 3; j++) {
			double trB = T[3 * j] + T[9 + 3 * j + 1] + T[18 + 3 * j + 2];
			double tr0 = T0[3 * j] + T0[9 + 3 * j + 1] + T0[18 + 3 * j + 2];
			t = fmax(t, fabs(trB + 3 * P[j]) / nt);
			t = fmax(t, fabs(tr0 + 3 * P0[j]) / maxabs(T0, 27));
		}
		sym = fmax(sym, s / nt), sym0 = fmax(sym0, s0 / maxabs(T0, 27)), tr = fmax(tr, t);
	}
	ok_abs(sym, 0, 2e-14, "Blake stress symmetric in its stress indices: T_ijk = T_kji "
	       "(2000 pairs, 2e-14 max|T|)");
	ok_abs(sym0, 0, 1e-15, "stresslet T0 fully symmetric in i, j, k (1e-15 max|T0|)");
	ok_abs(tr, 0, 2e-13, "trace T_iji = -3 P_j for T0 and Blake (2e-13 max|T|)");

	for (int n = 0; n < 200; n++) {
		double x[3], y[3], d[9];
		random_pair(x, y, 0.5, 3.0, 0.5, 3.0);
		fd_stress_div(shcap_green_blake_stress, x, y, 1e-3, d);
		div = fmax(div, maxabs(d, 9));
		fd_stress_div(shcap_green_blake_stress_image, x, y, 1e-3, d);
		divi = fmax(divi, maxabs(d, 9));
	}
	ok_abs(div, 0, 3e-8, "force balance: d T^B_ijk/d x_k = 0 away from the pole (FD, 3e-8)");
	ok_abs(divi, 0, 1e-10, "force balance of the image stress alone (FD, 1e-10)");
}

static void random_unit(double n[3])
{
	double m;

	do {
		n[0] = uniform(-1, 1), n[1] = uniform(-1, 1), n[2] = uniform(-1, 1);
		m = sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
	} while (m < 0.1 || m > 1);
	n[0] /= m, n[1] /= m, n[2] /= m;
}

/* 11. The double-layer kernels are the stress contracted with n at the source, in
 * (target, source) order: D_ji(x0, x; n) = T_ijk(x, x0) n_k, to 1e-14 max|T|, for the
 * free-space kernel (r = x0 − x), the image and the full Blake kernel, near the wall,
 * near contact and x = x0 for the image. */
static void test_double_layer_contraction(void)
{
	double w0 = 0, wi = 0, wb = 0;

	for (int n = 0; n < 5000; n++) {
		double x0[3], x[3], nn[3], T[27], Ti[27], T0[27], D[9], Di[9], D0[9];
		double C[9], Ci[9], C0[9];
		random_pair(x0, x, 0.001, 10.0, 1e-3, 40.0);
		if (n % 5 == 0)
			x[W] = 0; /* source on the wall too */
		random_unit(nn);
		const double r[3] = { x0[0] - x[0], x0[1] - x[1], x0[2] - x[2] };
		const double mr[3] = { -r[0], -r[1], -r[2] };
		shcap_green_stresslet(mr, T0);
		shcap_green_blake_stress(x, x0, T);
		shcap_green_blake_stress_image(x, x0, Ti);
		shcap_green_double_layer(r, nn, D0);
		shcap_green_blake_double_layer(x0, x, nn, D);
		shcap_green_blake_double_layer_image(x0, x, nn, Di);
		for (int j = 0; j < 3; j++)
			for (int i = 0; i < 3; i++) {
				C[3 * j + i] = Ci[3 * j + i] = C0[3 * j + i] = 0;
				for (int k = 0; k < 3; k++) {
					C[3 * j + i] += T[9 * i + 3 * j + k] * nn[k];
					Ci[3 * j + i] += Ti[9 * i + 3 * j + k] * nn[k];
					C0[3 * j + i] += T0[9 * i + 3 * j + k] * nn[k];
				}
			}
		w0 = fmax(w0, maxdiff(D0, C0, 9) / maxabs(T0, 27));
		wb = fmax(wb, maxdiff(D, C, 9) / maxabs(T0, 27));
		wi = fmax(wi, maxdiff(Di, Ci, 9) / maxabs(Ti, 27));
	}
	ok_abs(w0, 0, 1e-14, "free-space double layer D0_ji(x0,x;n) = T0_ijk(x - x0) n_k "
	       "(5000 pairs, 1e-14)");
	ok_abs(wb, 0, 1e-14, "Blake double layer D_ji(x0,x;n) = T^B_ijk(x, x0) n_k (1e-14 "
	       "max|T0|)");
	ok_abs(wi, 0, 1e-14, "image double layer = image stress contracted with n (1e-14)");

	/* x = x0: the image kernel is smooth there */
	double x0[3] = { 0.3, 1.7, -0.2 }, nn[3] = { 0.6, 0.0, 0.8 }, Di[9], Ti[27], Ci[9];
	shcap_green_blake_double_layer_image(x0, x0, nn, Di);
	shcap_green_blake_stress_image(x0, x0, Ti);
	for (int j = 0; j < 3; j++)
		for (int i = 0; i < 3; i++)
			Ci[3 * j + i] = Ti[9 * i + 3 * j] * nn[0] + Ti[9 * i + 3 * j + 1] * nn[1] +
			                Ti[9 * i + 3 * j + 2] * nn[2];
	ok_abs(maxdiff(Di, Ci, 9), 0, 1e-15, "image double layer finite at x = x0 and equal to "
	       "the contraction there");
}

/* 12. No slip of the double layer: the flow it induces at a target x0 on the wall is zero,
 * D^B(x0, x; n) = 0 for x0[1] = 0 (and T^B(x, y) = 0 for the pole y on the wall), to
 * 1e-14 max|D0|; sources at heights 0.01..10, targets up to 20 away along the wall.
 * Control: the free-space kernel is O(1) there. */
static void test_double_layer_wall(void)
{
	double worst = 0, worstT = 0, ctl = 0;

	for (int n = 0; n < 2000; n++) {
		double x[3], x0[3], nn[3], D[9], D0[9], T[27], T0[27];
		random_above(x, 0.01, 10.0, 10.0);
		x0[0] = uniform(-10, 10), x0[1] = 0, x0[2] = uniform(-10, 10);
		random_unit(nn);
		const double r[3] = { x0[0] - x[0], x0[1] - x[1], x0[2] - x[2] };
		const double mr[3] = { -r[0], -r[1], -r[2] };
		shcap_green_blake_double_layer(x0, x, nn, D);
		shcap_green_double_layer(r, nn, D0);
		shcap_green_blake_stress(x, x0, T);
		shcap_green_stresslet(mr, T0);
		worst = fmax(worst, maxabs(D, 9) / maxabs(T0, 27));
		worstT = fmax(worstT, maxabs(T, 27) / maxabs(T0, 27));
		ctl = fmax(ctl, maxabs(D0, 9) / maxabs(T0, 27));
	}
	ok_abs(worst, 0, 1e-14, "no slip: D^B(x0 on the wall, x; n) = 0 (2000 pairs, 1e-14 "
	       "max|T0|)");
	ok_abs(worstT, 0, 1e-14, "T^B(x, y) = 0 for the pole y on the wall (1e-14 max|T0|)");
	ok(ctl > 0.1, "control: the free-space double layer does not vanish there (%.3g > 0.1)",
	   ctl);
}

/* 13. As a function of the target the double layer is a Stokes flow, solenoidal:
 * ∂/∂x0_j T_ijk(x, x0) = 0 for every i, k (all normals), 4th-order FD in x0 with
 * e = 1e-3, pairs with separation and heights 0.5..3; measured 5e-9, tolerance 3e-8.
 * Control: the same FD of ∂/∂x_j (derivative in the source) is O(1). */
static void test_double_layer_solenoidal(void)
{
	static const double c[4] = { 1, -8, 8, -1 }, s[4] = { -2, -1, 1, 2 };
	const double e = 1e-3;
	double worst = 0, ctl = 0;

	for (int n = 0; n < 200; n++) {
		double x[3], x0[3], div[9] = { 0 }, dsrc[9] = { 0 };
		random_pair(x, x0, 0.5, 3.0, 0.5, 3.0);
		for (int j = 0; j < 3; j++)
			for (int l = 0; l < 4; l++) {
				double xs[3] = { x0[0], x0[1], x0[2] }, xt[3] = { x[0], x[1], x[2] };
				double T[27], Tc[27];
				xs[j] += s[l] * e, xt[j] += s[l] * e;
				shcap_green_blake_stress(x, xs, T);
				shcap_green_blake_stress(xt, x0, Tc);
				for (int i = 0; i < 3; i++)
					for (int k = 0; k < 3; k++) {
						div[3 * i + k] += c[l] * T[9 * i + 3 * j + k] / (12 * e);
						dsrc[3 * i + k] += c[l] * Tc[9 * i + 3 * j + k] / (12 * e);
					}
			}
		worst = fmax(worst, maxabs(div, 9));
		ctl = fmax(ctl, maxabs(dsrc, 9));
	}
	ok_abs(worst, 0, 3e-8, "the double layer is solenoidal in the target: d/dx0_j "
	       "T^B_ijk(x, x0) = 0 (FD, 200 pairs, 3e-8)");
	ok(ctl > 0.1, "control: d/dx_j T^B_ijk(x, x0) in the source is not zero (%.3g > 0.1)",
	   ctl);
}

/* 14. Far from the wall the image stress is the value at the pole,
 *     T^img_ijk(y, y) = (1/h²) [3/2 δ_iw δ_jw δ_kw + D_jj (3/4 (δ_ij δ_kw + δ_jk δ_iw
 *                        − δ_ik δ_jw + 2 δ_iw δ_jw δ_kw) − 15/4 δ_iw δ_jw δ_kw)]
 * (the header formula at x = y, R = 2h e_w, by hand: T_www = 3/h², T_xwx = T_xxw =
 * T_wxx = 3/(4h²), likewise z, the rest 0), checked to 1e-12 for several h; a pair at
 * height ~1e4 with separation 0.5..2 sees T^B − T0 = that to relative 1e-3 (~|r|/h), so
 * |T^B − T0|/|T0| = O(|r|²/h²) ≤ 3e-7 (measured 5e-8). Along the wall (both points at heights 0.5..2,
 * horizontal distance ρ) the image cancels T0's ρ⁻² decay: |T^B| ~ ρ⁻³ for a force
 * parallel to the wall (the wall shear of Blake's ρ⁻³ far field, Blake & Chwang 1974)
 * and ρ⁻⁴ for a normal force; log-slopes between ρ = 100 and 1000 within 0.02 (measured
 * within 0.002: the next order is O(h/ρ)). */
static void self_stress(double h, double T[27])
{
	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++)
			for (int k = 0; k < 3; k++) {
				double dij = i == j, djk = j == k, dik = i == k;
				double diw = i == W, djw = j == W, dkw = k == W, D = j == W ? -1 : 1;
				double www = diw * djw * dkw;
				T[9 * i + 3 * j + k] = (1.5 * www + D * (0.75 * (dij * dkw + djk * diw -
				                         dik * djw + 2 * www) - 3.75 * www)) / (h * h);
			}
}

static void test_stress_far(void)
{
	static const double hs[] = { 0.05, 0.5, 1.0, 2.0, 7.5, 100.0 };
	double worst = 0;

	for (unsigned n = 0; n < sizeof hs / sizeof hs[0]; n++) {
		double h = hs[n], y[3] = { uniform(-5, 5), h, uniform(-5, 5) }, T[27], want[27];
		shcap_green_blake_stress_image(y, y, T);
		self_stress(h, want);
		worst = fmax(worst, maxdiff(T, want, 27) * h * h);
	}
	ok_abs(worst, 0, 1e-12, "image stress at the pole = the hand-derived table/h^2 (6 h, "
	       "1e-12)");

	double wrel = 0, wtab = 0;
	for (int n = 0; n < 200; n++) {
		double y[3] = { uniform(-1, 1), 1e4 + uniform(-1, 1), uniform(-1, 1) }, x[3], u[3];
		double T[27], T0[27], d[27], want[27], len = uniform(0.5, 2.0);
		random_unit(u);
		for (int k = 0; k < 3; k++)
			x[k] = y[k] + len * u[k];
		const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
		shcap_green_blake_stress(x, y, T);
		shcap_green_stresslet(r, T0);
		self_stress(y[W], want);
		for (int m = 0; m < 27; m++)
			d[m] = T[m] - T0[m];
		wrel = fmax(wrel, maxabs(d, 27) / maxabs(T0, 27));
		wtab = fmax(wtab, maxdiff(d, want, 27) / maxabs(want, 27));
	}
	ok_abs(wrel, 0, 3e-7, "far from the wall (h ~ 1e4, |r| 0.5..2): max|T^B - T0|/max|T0| "
	       "<= 3e-7");
	ok_abs(wtab, 0, 1e-3, "far from the wall: T^B - T0 = the pole value to relative 1e-3");

	/* decay along the wall: max over i, k of |T^B_ijk| for j parallel and j normal */
	double slope_par = 0, slope_nor = 0, slope0 = 0;
	const int ntry = 20;
	for (int n = 0; n < ntry; n++) {
		double y[3] = { 0, uniform(0.5, 2), 0 }, xh = uniform(0.5, 2), ph = uniform(0, 6.3);
		double m[2][3];
		for (int s = 0; s < 2; s++) {
			double rho = s ? 1000 : 100, x[3] = { rho * cos(ph), xh, rho * sin(ph) };
			double T[27], T0[27];
			const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
			shcap_green_blake_stress(x, y, T);
			shcap_green_stresslet(r, T0);
			m[s][0] = m[s][1] = 0;
			for (int i = 0; i < 3; i++)
				for (int k = 0; k < 3; k++) {
					m[s][0] = fmax(m[s][0], fmax(fabs(T[9 * i + k]),
					                             fabs(T[9 * i + 6 + k])));
					m[s][1] = fmax(m[s][1], fabs(T[9 * i + 3 + k]));
				}
			m[s][2] = maxabs(T0, 27);
		}
		slope_par += log10(m[1][0] / m[0][0]) / ntry;
		slope_nor += log10(m[1][1] / m[0][1]) / ntry;
		slope0 += log10(m[1][2] / m[0][2]) / ntry;
	}
	ok_abs(slope_par, -3, 0.02, "along the wall |T^B| (force parallel) decays like rho^-3");
	ok_abs(slope_nor, -4, 0.02, "along the wall |T^B| (force normal) decays like rho^-4");
	ok_abs(slope0, -2, 0.02, "while the free-space T0 decays like rho^-2");
}

int main(void)
{
	test_wall();
	test_divergence();
	test_reciprocity();
	test_far();
	test_self_image();
	test_stokeslet();
	test_reference();
	test_stress_fd();
	test_pressure();
	test_stress_algebra();
	test_double_layer_contraction();
	test_double_layer_wall();
	test_double_layer_solenoidal();
	test_stress_far();
	return done_testing();
}
