/* Unit tests of lib/green: the Stokeslet and Blake's wall tensor (DESIGN §2).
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

int main(void)
{
	test_wall();
	test_divergence();
	test_reciprocity();
	test_far();
	test_self_image();
	test_stokeslet();
	test_reference();
	return done_testing();
}
