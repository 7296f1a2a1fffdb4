/* Green's functions of Stokes flow: the free-space Stokeslet (Oseen tensor) and Blake's
 * tensor for a no-slip plane wall at y = 0 with the fluid in y > 0 (DESIGN §2), their
 * pressure and stress fields, and the double-layer kernel built from the stress.
 *
 * Normalisation: no 1/(8π) factor. The velocity at x due to a point force F at y in a
 * fluid of viscosity μ is u_i = S_ij F_j / (8π μ). Tensors are 3×3, row-major
 * (S[3*i + j]), in units of 1/length (lengths in any consistent unit, e.g. a).
 * Coordinates as in the paper: x streamwise, y wall-normal (index 1), z spanwise.
 *
 * These are the hot kernels of every velocity evaluation (~10^6 calls each), so they are
 * C99 inline definitions here, with the external definitions in green.c for calls that
 * are not inlined. They cannot fail and return nothing; outside their domain (stated per
 * function) they return inf/nan entries, never an error. Outputs may alias inputs.
 *
 * ---- Pressure and stress (the normalisation of Pozrikidis 1992, ch. 2) ----
 * The flow of the point force F at the pole y, viscosity μ, has
 *     u_i(x) = S_ij(x, y) F_j/(8πμ),  p(x) = P_j(x, y) F_j/(8π),  σ_ik(x) = T_ijk(x, y) F_j/(8π),
 *     T_ijk = −δ_ik P_j + ∂S_ij/∂x_k + ∂S_kj/∂x_i,       ∂T_ijk/∂x_k = −8π δ_ij δ(x − y).
 * Index j is the force index (at the pole y); i and k are the indices of the stress at the
 * field point x (T_ijk = T_kji). Stress tensors are stored T[9*i + 3*j + k] (1/length²),
 * pressure vectors P[j] (1/length²). Free space, r = x − y:
 *     P0_j = 2 r_j/r³,   T0_ijk = −6 r_i r_j r_k/r⁵                   (Pozrikidis 1992, ch. 2).
 * Blake (1971): the image system at y* = (y_0, −y_1, y_2), R = x − y*, h = y_1 (pole
 * height), x_w = x_1 = R_w − h (field height), D = diag(1, −1, 1), is a Stokeslet −F, a
 * Stokes doublet −2h D_jj ∂_j G0_iw and a source dipole 2h² D_jj ∂_j(R_i/R³) (DESIGN §2:
 * S = G0(r) − G0(R) + 2h D_jj ∂φ_i/∂R_j). The source dipole is a potential flow, no
 * pressure; the rest carries the Stokeslet's pressure, so
 *     P^B_j = 2 r_j/r³ − 2 R_j/R³ − 4h D_jj ∂_j(R_w/R³)
 *           = 2 r_j/r³ − 2 R_j/R³ − 4h D_jj (δ_jw/R³ − 3 R_w R_j/R⁵)    (Blake 1971, J. Fluid
 *                                                                       Mech. 70, 303),
 * and differentiating the three image singularities (h T^dipole + T^doublet, with
 * R_w − h = x_w collapsing the h terms) gives the image stress
 *     T^B_ijk − T0_ijk(r) = 6 R_i R_j R_k/R⁵
 *         + 12h D_jj { [x_w (δ_ij R_k + δ_jk R_i) − h δ_ik R_j + δ_jw R_i R_k]/R⁵
 *                      − 5 x_w R_i R_j R_k/R⁷ }                         (no sum over j in D_jj).
 * It is symmetric in i, k and traceless up to the pressure: T_iji = −3 P_j.
 *
 * ---- The double layer (Pozrikidis 1992, ch. 2, 4 and 5) ----
 * A closed surface S above the wall, n its outward unit normal, x0 the target. The
 * reciprocal theorem for a Stokes flow (u, σ) of viscosity μ inside S, f = σ·n, gives
 *     8π u_j(x0) [x0 inside], 4π u_j(x0) [on S, PV], 0 [outside]
 *         = (1/μ) ∫ f_i S_ij(x, x0) dS(x) − ∫ u_i T_ijk(x, x0) n_k(x) dS(x),
 * and for a flow outside S decaying at infinity and vanishing on the wall (the wall's
 * integral is zero: S(x, x0) and u vanish there), f = σ·n the outer fluid's traction,
 *     8π u_j(x0) [outside], 4π u_j(x0) [on S, PV], 0 [inside]
 *         = −(1/μ) ∫ f_i S_ij(x, x0) dS(x) + ∫ u_i T_ijk(x, x0) n_k(x) dS(x).
 * With u = const (f = 0) the first is the rigid-motion identity
 *     ∫ T_ijk(x, x0) n_k(x) dS(x) = −8π δ_ij, −4π δ_ij, 0   (x0 inside, on, outside S),
 * which holds for T0 and for T^B alike (Blake's image pole is below the wall).
 * The double-layer kernels below are written for the solver as (target, source):
 *     D_ji(x0, x; n) = T_ijk(x, x0) n_k(x),      w_j(x0) = ∫ D_ji(x0, x; n(x)) u_i(x) dS(x),
 * D[3*j + i], 1/length², so that w = ∫ D·u dS like u = ∫ S·f dS. As a function of x0 it
 * is the flow of a stresslet and a source at x (Lorentz reciprocity): solenoidal in x0
 * and, for Blake, zero for x0 on the wall. Free space, r = x0 − x (note the sign):
 *     D0_ji = 6 (r·n) r_i r_j/r⁵,
 * O(1/r) as x → x0 on a smooth surface (r·n = O(r²)), a singularity of the Stokeslet's
 * kind (on a sphere of radius a, r·n = −r²/(2a) and D0 = −(3/a) r r/r³ exactly), so the
 * polar rotation of stokes.c applies to it as to G0; t-doublelayer.c integrates it on the
 * surface with plain Gauss-Legendre in the polar angle of a rotated grid (2e-12 at 32
 * nodes on a deformed sphere). The image part is smooth on and above the wall but, at
 * the mirror point, one order more singular than the image velocity (1/R² against 1/R):
 * the near-wall degree rule of stokes.c is to be measured again for it.
 * Adding the outer equation and λ times the inner one (inner viscosity λμ) at x0 on S,
 * with the load f = ∇s·τ that the membrane exerts on the fluid (f = −(σ_out − σ_in)·n),
 * gives the second-kind equation of a capsule or drop with viscosity ratio λ, in shcap's
 * units (μ = 1, f in Gs/a, hence 1/Ca; the drop equation of Pozrikidis (1992) ch. 5
 * with his Δf = −f):
 *     u(x0) = 2/(1+λ) u∞(x0) + 1/(4π(1+λ) Ca) ∫ S(x0, x)·f(x) dS(x)
 *           + (1−λ)/(4π(1+λ)) PV ∫ D(x0, x; n(x))·u(x) dS(x),
 * S Blake's tensor (or G0), D the matching double-layer kernel; λ = 1 is DESIGN §2. Rigid
 * motions are eigenfunctions of (1/4π) PV ∫ D·u dS with eigenvalue −1 and n is one of
 * its adjoint with eigenvalue +1 (∫ n_j(x0) D_ji(x0, x) dS(x0) = 4π n_i(x)), the modes
 * that make the equation nearly singular as λ → ∞ (its eigenvalue 2/(1+λ)) and λ → 0
 * (2λ/(1+λ)); their deflation: Pozrikidis (1992) ch. 6, Power & Miranda (1987).
 * tests/unit/t-green.c and t-doublelayer.c check every statement of this comment. */
#ifndef SHCAP_GREEN_H
#define SHCAP_GREEN_H

#include <math.h>

/* The double-layer kernels are long enough that GCC's -O2 heuristics would call rather
 * than inline them, which also stops the vectorisation of the caller's loop; force it. */
#if defined(__GNUC__)
#define SHCAP_GREEN_HOT inline __attribute__((always_inline))
#else
#define SHCAP_GREEN_HOT inline
#endif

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

/* ---- Pressure, stress and double layer (header comment) ---- */

/* Pressure vector of the Stokeslet, P0_j(r) = 2 r_j/|r|³, r = x − y (r ≠ 0): the pressure
 * at x of a unit point force at y is P0_j F_j/(8π). r[3] in length, P[3] in 1/length². */
inline void shcap_green_stokeslet_pressure(const double r[3], double P[3])
{
	const double ir = 1.0 / sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
	const double c = 2.0 * ir * ir * ir;

	P[0] = c * r[0];
	P[1] = c * r[1];
	P[2] = c * r[2];
}

/* Free-space stresslet T0_ijk(r) = −6 r_i r_j r_k/|r|⁵, r = x − y (r ≠ 0): the stress at
 * x of a unit point force at y along j is T0_ijk/(8π). Fully symmetric.
 * r[3] in length, T[27] = T[9*i + 3*j + k] in 1/length². */
inline void shcap_green_stresslet(const double r[3], double T[27])
{
	const double ir2 = 1.0 / (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
	const double c = -6.0 * ir2 * ir2 * sqrt(ir2);

	for (int i = 0; i < 3; i++)
		for (int j = 0; j < 3; j++) {
			const double cij = c * r[i] * r[j];
			for (int k = 0; k < 3; k++)
				T[9 * i + 3 * j + k] = cij * r[k];
		}
}

/* Image part of the pressure of Blake's solution, P^B_j(x, y) − P0_j(x − y) =
 * −2 R_j/R³ − 4h D_jj (δ_jw/R³ − 3 R_w R_j/R⁵), R = x − y*, h = y[1]. Smooth where
 * x ≠ y*. x[3] field point, y[3] pole (length), P[3] in 1/length². */
inline void shcap_green_blake_pressure_image(const double x[3], const double y[3],
                                             double P[3])
{
	const double h = y[1];
	const double R0 = x[0] - y[0], R1 = x[1] + h, R2 = x[2] - y[2];
	const double ir2 = 1.0 / (R0 * R0 + R1 * R1 + R2 * R2);
	const double ir3 = ir2 * sqrt(ir2);
	const double par = -2.0 * ir3 + 12.0 * h * R1 * ir3 * ir2; /* R_j coefficient, j ≠ w */

	P[0] = par * R0;
	P[1] = -2.0 * R1 * ir3 + 4.0 * h * ir3 - 12.0 * h * R1 * R1 * ir3 * ir2;
	P[2] = par * R2;
}

/* Pressure vector of Blake's solution, P^B_j(x, y) = P0_j(x − y) + image: the pressure
 * at x (x[1] ≥ 0, x ≠ y) of a unit point force along j at the pole y (y[1] > 0) is
 * P^B_j/(8π). It decays at infinity (no additive constant). P[3] in 1/length². */
inline void shcap_green_blake_pressure(const double x[3], const double y[3], double P[3])
{
	const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
	double P0[3];

	shcap_green_stokeslet_pressure(r, P0);
	shcap_green_blake_pressure_image(x, y, P);
	for (int j = 0; j < 3; j++)
		P[j] += P0[j];
}

/* Image part of the stress of Blake's solution, T^B_ijk(x, y) − T0_ijk(x − y) (header
 * comment): R = x − y*, h = y[1], x_w = x[1]. Smooth where x ≠ y*, in particular for x,
 * y both on or above the wall including x = y. T[27] = T[9*i + 3*j + k], 1/length². */
inline void shcap_green_blake_stress_image(const double x[3], const double y[3],
                                           double T[27])
{
	const double h = y[1], xw = x[1];
	const double R[3] = { x[0] - y[0], xw + h, x[2] - y[2] };
	const double ir2 = 1.0 / (R[0] * R[0] + R[1] * R[1] + R[2] * R[2]);
	const double ir5 = ir2 * ir2 * sqrt(ir2);
	const double c = 12.0 * h * ir5;                 /* 12h/R⁵ */
	const double e = 60.0 * h * xw * ir5 * ir2;      /* 60h x_w/R⁷ */

	for (int j = 0; j < 3; j++) {
		const double d = j == 1 ? -1.0 : 1.0;    /* D_jj */
		const double a = 6.0 * ir5 - d * e;      /* R_i R_j R_k coefficient */
		const double cd = d * c;
		for (int i = 0; i < 3; i++)
			for (int k = 0; k < 3; k++) {
				double b = 0;                    /* the bracket */
				if (i == j)
					b += xw * R[k];
				if (j == k)
					b += xw * R[i];
				if (i == k)
					b -= h * R[j];
				if (j == 1)
					b += R[i] * R[k];
				T[9 * i + 3 * j + k] = a * R[i] * R[j] * R[k] + cd * b;
			}
	}
}

/* Stress of Blake's solution, T^B_ijk(x, y) = T0_ijk(x − y) + image: the stress at x
 * (x[1] ≥ 0, x ≠ y) of a unit point force along j at the pole y (y[1] > 0) is
 * T^B_ijk/(8π); zero when the pole is on the wall. T[27] in 1/length². */
inline void shcap_green_blake_stress(const double x[3], const double y[3], double T[27])
{
	const double r[3] = { x[0] - y[0], x[1] - y[1], x[2] - y[2] };
	double T0[27];

	shcap_green_stresslet(r, T0);
	shcap_green_blake_stress_image(x, y, T);
	for (int m = 0; m < 27; m++)
		T[m] += T0[m];
}

/* Free-space double-layer kernel D0_ji = T0_ijk(x − x0) n_k = 6 (r·n) r_i r_j/|r|⁵ with
 * r = x0 − x target minus source (r ≠ 0), n[3] the unit normal at the source x:
 * w_j(x0) = Σ_i D[3*j + i] u_i(x) (a symmetric matrix here). D[9] in 1/length². */
SHCAP_GREEN_HOT void shcap_green_double_layer(const double r[3], const double n[3], double D[9])
{
	const double r0 = r[0], r1 = r[1], r2 = r[2];
	const double ir2 = 1.0 / (r0 * r0 + r1 * r1 + r2 * r2);
	const double c = 6.0 * (r0 * n[0] + r1 * n[1] + r2 * n[2]) * ir2 * ir2 * sqrt(ir2);

	D[0] = c * r0 * r0;
	D[1] = c * r0 * r1;
	D[2] = c * r0 * r2;
	D[3] = D[1];
	D[4] = c * r1 * r1;
	D[5] = c * r1 * r2;
	D[6] = D[2];
	D[7] = D[5];
	D[8] = c * r2 * r2;
}

/* Image part of Blake's double-layer kernel, D^img_ji(x0, x; n) = T^img_ijk(x, x0) n_k:
 * target x0 (the Green's function's pole, h = x0[1] > 0), source x (x[1] ≥ 0) with unit
 * normal n. With R = x − x0*, x_w = x[1], R·n = Rn, contracting the image stress gives
 *     D^img_ji = R_i R_j Rn (6/R⁵ − 60 h x_w D_jj/R⁷)
 *              + 12h D_jj/R⁵ [x_w Rn δ_ij + x_w n_j R_i − h n_i R_j + δ_jw R_i Rn],
 * smooth for both points on or above the wall, x = x0 included. D[3*j + i], 1/length². */
SHCAP_GREEN_HOT void shcap_green_blake_double_layer_image(const double x0[3], const double x[3],
                                                 const double n[3], double D[9])
{
	const double h = x0[1], xw = x[1];
	const double R0 = x[0] - x0[0], R1 = xw + h, R2 = x[2] - x0[2];
	const double n0 = n[0], n1 = n[1], n2 = n[2];
	const double ir2 = 1.0 / (R0 * R0 + R1 * R1 + R2 * R2);
	const double ir5 = ir2 * ir2 * sqrt(ir2);
	const double Rn = R0 * n0 + R1 * n1 + R2 * n2;
	const double c = 12.0 * h * ir5;                    /* 12h/R⁵ */
	const double e = 60.0 * h * xw * Rn * ir5 * ir2;    /* 60h x_w Rn/R⁷ */
	const double a = 6.0 * Rn * ir5;
	const double ap = a - e, an = a + e;                /* R_i R_j coefficient, D_jj = ±1 */
	const double cx = c * xw, cxRn = cx * Rn, ch = c * h;

	/* rows j = 0, 2 (force parallel to the wall, D_jj = +1) */
	D[0] = R0 * R0 * ap + cxRn + cx * n0 * R0 - ch * n0 * R0;
	D[1] = R0 * R1 * ap + cx * n0 * R1 - ch * n1 * R0;
	D[2] = R0 * R2 * ap + cx * n0 * R2 - ch * n2 * R0;
	D[6] = R2 * R0 * ap + cx * n2 * R0 - ch * n0 * R2;
	D[7] = R2 * R1 * ap + cx * n2 * R1 - ch * n1 * R2;
	D[8] = R2 * R2 * ap + cxRn + cx * n2 * R2 - ch * n2 * R2;
	/* row j = w = 1 (D_ww = −1, and the δ_jw R_i Rn term) */
	const double cRn = c * Rn;
	D[3] = R1 * R0 * an - cx * n1 * R0 + ch * n0 * R1 - cRn * R0;
	D[4] = R1 * R1 * an - cxRn - cx * n1 * R1 + ch * n1 * R1 - cRn * R1;
	D[5] = R1 * R2 * an - cx * n1 * R2 + ch * n2 * R1 - cRn * R2;
}

/* Blake's double-layer kernel D^B_ji(x0, x; n) = T^B_ijk(x, x0) n_k(x) = D0(x0 − x) +
 * image: velocity at the target x0 (index j) of a double-layer element at the source x
 * with unit normal n; zero for x0 on the wall. x0[1] > 0, x[1] ≥ 0, x ≠ x0.
 * D[3*j + i] in 1/length². */
SHCAP_GREEN_HOT void shcap_green_blake_double_layer(const double x0[3], const double x[3],
                                           const double n[3], double D[9])
{
	const double r[3] = { x0[0] - x[0], x0[1] - x[1], x0[2] - x[2] };
	double D0[9];

	shcap_green_double_layer(r, n, D0);
	shcap_green_blake_double_layer_image(x0, x, n, D);
	for (int m = 0; m < 9; m++)
		D[m] += D0[m];
}

#endif
