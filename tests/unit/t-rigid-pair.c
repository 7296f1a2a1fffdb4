/* Two stiff capsules, the rigid limit of the pair interaction (no wall, p 8): a capsule
 * whose membrane barely strains moves as a rigid sphere once its load has built up
 * (within some relaxation times), so its centroid velocity tends to a rigid sphere's.
 * - Shear (Batchelor & Green 1972, J. Fluid Mech. 56, 375): at separation r (units a)
 *   the relative velocity of two equal spheres in u = y e_x is
 *       dr/dt = Omega x r + E.r - [A r^ r^ + B (I - r^ r^)].E.r,
 *   Omega = -e_z/2, E = (e_x e_y + e_y e_x)/2, with the far-field series
 *       A = 5/r^3 - 8/r^5 + 25/r^6 - 35/r^8 + 125/r^9 - 102/r^10 + 12.5/r^11 + 430/r^12,
 *       B = (16/r^5 + 10/r^8 - 36/r^10 - 25/r^11 + 36/r^12)/3
 *   (accurate to well under 1e-3 at r = 3); at Ca 0.001 after t = 0.03 (30 Ca).
 * - Settling: two equal spheres settling along their line of centres at separation r
 *   move at U0 / lambda (Stimson & Jeffery 1926, Proc. R. Soc. A 111, 110), with
 *       lambda = (4/3) sinh a sum_n n(n+1)/((2n-1)(2n+3)) [1 - (4 sinh^2((n+1/2)a)
 *                - (2n+1)^2 sinh^2 a) / (2 sinh((2n+1)a) + (2n+1) sinh 2a)],
 *   cosh a = r/2 (1/lambda = 1.347240 at r = 4); side by side at
 *   U/U0 = B11 + B12 = 1 + 3/(4r) + 1/(2r^3) + O(r^-6) (Batchelor 1976, J. Fluid Mech.
 *   74, 1); U0 = (2/9) G the single sphere's (capsule.c); without flow, G = 0.02
 *   (halving it changes U/U0 by 1e-4: the rigid limit), t = 6. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bodies.h"
#include "sht.h"
#include "status.h"
#include "stepper.h"
#include "tap.h"
#include "surface.h"

enum { P = 8, Q = 16 };
static const double one[3] = { 1, 1, 1 };

/* Two unit spheres about c1, c2 in scene sc stepped to t1; mean velocities V[2][3] and
 * the final separation r[3] = c2 - c1. */
static int settle(const struct shcap_scene *sc, const double c1[3], const double c2[3],
                  double t1, double V[2][3], double r[3])
{
	const size_t ncp = shcap_sht_ncoef(P), nb = 3 * ncp;
	double *r1 = ellipsoid_coef(P, one, c1), *r2 = ellipsoid_coef(P, one, c2);
	double *ref = malloc(4 * nb * sizeof *ref), *x = ref + 2 * nb, *u = malloc(2 * nb * sizeof *u);
	double t = 0, h = 1e-3;
	shcap_bodies *b;
	shcap_stepper *st = NULL;
	int s;

	memcpy(ref, r1, nb * sizeof *ref), memcpy(ref + nb, r2, nb * sizeof *ref);
	memcpy(x, ref, 2 * nb * sizeof *x);
	b = shcap_bodies_alloc(2, P, Q, ref, sc);
	if (b)
		st = shcap_stepper_alloc_bodies(b, SHCAP_METHOD_IMEX4, 1e-7, NULL, NULL);
	s = st ? shcap_stepper_advance(st, &t, t1, x, &h, NULL) : SHCAP_ENOMEM;
	if (!s)
		s = shcap_bodies_velocity(b, t1, x, u);
	for (int i = 0; i < 2; i++)
		for (int k = 0; k < 3; k++)
			V[i][k] = u[nb * i + ncp * k] * 0.5 / sqrt(M_PI); /* the mean: a rigid V */
	for (int k = 0; k < 3; k++)
		r[k] = (x[nb + ncp * k] - x[ncp * k]) * 0.5 / sqrt(M_PI);
	shcap_stepper_free(st);
	shcap_bodies_free(b);
	free(r1), free(r2), free(ref), free(u);
	return s;
}

static void batchelor_green(double angle)
{
	struct shcap_scene sc = { .ca = 0.001, .wall = 0, .lambda = 1 };
	const double c1[3] = { -1.5 * cos(angle), -1.5 * sin(angle), 0 };
	const double c2[3] = { -c1[0], -c1[1], 0 };
	double V[2][3], r[3], dv[3], want[3], rr, e[3], A, B, Er[3], rEr, err = 0, big = 0;
	int s = settle(&sc, c1, c2, 0.03, V, r);

	rr = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
	A = 5 / pow(rr, 3) - 8 / pow(rr, 5) + 25 / pow(rr, 6) - 35 / pow(rr, 8) +
	    125 / pow(rr, 9) - 102 / pow(rr, 10) + 12.5 / pow(rr, 11) + 430 / pow(rr, 12);
	B = (16 / pow(rr, 5) + 10 / pow(rr, 8) - 36 / pow(rr, 10) - 25 / pow(rr, 11) +
	     36 / pow(rr, 12)) / 3;
	for (int k = 0; k < 3; k++)
		e[k] = r[k] / rr;
	Er[0] = r[1] / 2, Er[1] = r[0] / 2, Er[2] = 0;
	rEr = e[0] * Er[0] + e[1] * Er[1] + e[2] * Er[2];
	for (int k = 0; k < 3; k++) {
		double omr = k == 0 ? r[1] / 2 : k == 1 ? -r[0] / 2 : 0; /* Omega x r */
		want[k] = omr + Er[k] - (A * rEr * e[k] + B * (Er[k] - rEr * e[k]));
		dv[k] = V[1][k] - V[0][k];
		err = fmax(err, fabs(dv[k] - want[k]));
		big = fmax(big, fabs(want[k]));
	}
	printf("# shear, line of centres at %.0f deg, r = %.4f: A %.4f B %.4f; relative velocity "
	       "(%.5f, %.5f, %.5f), Batchelor-Green (%.5f, %.5f, %.5f)\n", angle * 180 / M_PI,
	       rr, A, B, dv[0], dv[1], dv[2], want[0], want[1], want[2]);
	/* measured 1.8e-4 and 1.6e-4 of |dr/dt| at 45 and 60 degrees (5.8e-3 at Ca 0.002,
	 * t = 0.03: the load not yet built up); the interaction A r^.E.r is 0.27 of it, B's
	 * part 0.016: without the pair term the error would be 0.1 */
	ok(!s && err < 1e-3 * big, "stiff pair in shear at %.0f deg: relative velocity within "
	   "%.1e of Batchelor & Green's rigid spheres (%.2e of it)", angle * 180 / M_PI,
	   err, err / big);
}

/* 1/lambda of Stimson & Jeffery at separation r > 2 (units a), converged. */
static double stimson_jeffery_speed(double r)
{
	double a = acosh(r / 2), s = 0;

	for (int n = 1; n <= 200 && (n + 0.5) * a < 300; n++) {
		double num = 4 * pow(sinh((n + 0.5) * a), 2) - pow(2 * n + 1, 2) * pow(sinh(a), 2);
		double den = 2 * sinh((2 * n + 1) * a) + (2 * n + 1) * sinh(2 * a);
		s += n * (n + 1.0) / ((2 * n - 1) * (2 * n + 3)) * (1 - num / den);
	}
	return 1 / (4.0 / 3 * sinh(a) * s);
}

static void stimson_jeffery(int along)
{
	struct shcap_scene sc = { .ca = 1, .wall = 0, .lambda = 1, .flow = SHCAP_FLOW_NONE,
	                          .gravity = { 0, -0.02, 0 } };
	const double c1[3] = { 0, along ? -2 : 0, along ? 0 : -2 };
	const double c2[3] = { 0, along ? 2 : 0, along ? 0 : 2 };
	double V[2][3], r[3], U0 = 2.0 / 9 * 0.02, rr, want, got[2];
	int s = settle(&sc, c1, c2, 6, V, r);

	rr = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
	want = along ? stimson_jeffery_speed(rr) : 1 + 0.75 / rr + 0.5 / pow(rr, 3);
	for (int i = 0; i < 2; i++)
		got[i] = -V[i][1] / U0;
	printf("# settling %s, r = %.4f: U/U0 = %.5f, %.5f; rigid spheres %.5f\n",
	       along ? "along the line of centres" : "side by side", rr, got[0], got[1], want);
	/* measured 1.3e-3 and 1.5e-3 along (8e-5, 5e-4 at p 12, t 12), 2.3e-4 side by side
	 * (the series' O(r^-6)); the interaction is 35 % and 20 % of U */
	ok(!s && fabs(got[0] / want - 1) < 4e-3 && fabs(got[1] / want - 1) < 4e-3,
	   "two stiff capsules settling %s at r = %.2f: U/U0 %.4f and %.4f against the rigid "
	   "spheres' %.4f", along ? "along their line of centres" : "side by side", rr, got[0],
	   got[1], want);
}

int main(void)
{
	batchelor_green(M_PI / 4);
	batchelor_green(M_PI / 3);
	stimson_jeffery(1);
	stimson_jeffery(0);
	return done_testing();
}
