/* Green's functions of Stokes flow: the free-space Stokeslet (Oseen tensor) and Blake's
 * tensor for a no-slip plane wall at y = 0 with the fluid in y > 0 (DESIGN §2).
 *
 * Normalisation: no 1/(8π) factor. The velocity at x due to a point force F at y in a
 * fluid of viscosity μ is u_i = S_ij F_j / (8π μ). Tensors are 3×3, row-major
 * (S[3*i + j]), in units of 1/length (lengths in any consistent unit, e.g. a).
 * Coordinates as in the paper: x streamwise, y wall-normal (index 1), z spanwise.
 *
 * These are the hot kernels of every velocity evaluation (~10^6 calls each), so they are
 * C99 inline definitions here, with the external definitions in green.c for calls that
 * are not inlined. They cannot fail and return nothing; outside their domain (stated per
 * function) they return inf/nan entries, never an error. Outputs may alias inputs. */
#ifndef SHCAP_GREEN_H
#define SHCAP_GREEN_H

#include <math.h>

/* Free-space Stokeslet G0_ij(r) = δ_ij/|r| + r_i r_j/|r|³ at separation r = x − y (r ≠ 0).
 * r[3] in length, G[9] in 1/length. */
inline void shcap_green_stokeslet(const double r[3], double G[9])
{
	const double r0 = r[0], r1 = r[1], r2 = r[2];
	const double ir = 1.0 / sqrt(r0 * r0 + r1 * r1 + r2 * r2);
	const double ir3 = ir * ir * ir;

	G[0] = r0 * r0 * ir3 + ir;
	G[1] = r0 * r1 * ir3;
	G[2] = r0 * r2 * ir3;
	G[3] = G[1];
	G[4] = r1 * r1 * ir3 + ir;
	G[5] = r1 * r2 * ir3;
	G[6] = G[2];
	G[7] = G[5];
	G[8] = r2 * r2 * ir3 + ir;
}

/* Image part of Blake's tensor, S(x, y) − G0(x − y): the flow of the image system at y*
 * (mirror of y in the wall) that makes the velocity vanish on y = 0. Smooth wherever
 * x ≠ y*, in particular for x and y both on or above the wall (x[1] ≥ 0, y[1] > 0),
 * including x = y. x[3], y[3] in length (x field point, y pole), S[9] in 1/length.
 *
 * DESIGN §2: image_ij = −G0_ij(R) + 2h D_jj ∂φ_i/∂R_j, R = x − y*, h = y[1],
 * D = diag(1, −1, 1). Since R_w − h = x_w, the h-terms of ∂φ_i/∂R_j collapse to
 *     ∂φ_i/∂R_j = x_w (3 R_i R_j/R⁵ − δ_ij/R³) + (δ_iw R_j − δ_jw R_i)/R³,
 * which is what is evaluated below (one square root, one division). */
inline void shcap_green_blake_image(const double x[3], const double y[3], double S[9])
{
	const double h = y[1], xw = x[1];
	const double R0 = x[0] - y[0], R1 = xw + h, R2 = x[2] - y[2];
	const double ir = 1.0 / sqrt(R0 * R0 + R1 * R1 + R2 * R2);
	const double ir2 = ir * ir;
	const double ir3 = ir * ir2;
	const double c = 2.0 * h * xw * ir3;  /* 2h x_w/R³ */
	const double b = 3.0 * c * ir2;       /* 6h x_w/R⁵ */
	const double t = 2.0 * h * ir3;       /* 2h/R³ */
	const double p = b - ir3;             /* R_i R_j coefficient, force parallel (D_jj = +1) */
	const double q = -b - ir3;            /* R_i R_j coefficient, force normal (D_jj = −1) */
	const double dp = -ir - c, dq = -ir + c; /* δ_ij coefficient, parallel and normal */

	S[0] = R0 * R0 * p + dp;
	S[1] = R0 * R1 * q + t * R0;
	S[2] = R0 * R2 * p;
	S[3] = R1 * R0 * p + t * R0;
	S[4] = R1 * R1 * q + dq;
	S[5] = R1 * R2 * p + t * R2;
	S[6] = R2 * R0 * p;
	S[7] = R2 * R1 * q + t * R2;
	S[8] = R2 * R2 * p + dp;
}

/* Blake's tensor S_ij(x, y) = G0_ij(x − y) + image_ij(x, y): velocity at x (x[1] ≥ 0) due
 * to a unit point force at the pole y (y[1] > 0, x ≠ y); zero for x on the wall.
 * Reciprocal: S_ij(x, y) = S_ji(y, x). x[3], y[3] in length, S[9] in 1/length. */
inline void shcap_green_blake(const double x[3], const double y[3], double S[9])
{
	const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
	double G[9];

	shcap_green_stokeslet(r, G);
	shcap_green_blake_image(x, y, S);
	for (int k = 0; k < 9; k++)
		S[k] += G[k];
}

#endif
