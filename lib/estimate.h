/* The error estimate of a run (shcap-step --estimate, group /estimate of shcap(5)).
 *
 * Space. A companion solution at the lower degree pc (shcap_estimate_degree) is stepped
 * through the same scene, tolerance and output times. Its error is close to its
 * difference from the run's, and the run's error at degree p is that difference scaled
 * by how far the run's spectrum has fallen between the two degrees:
 *     e_space(Q) = F |Q_p - Q_pc|,   F = min(1, sqrt(tau_p / tau_pc)),
 * tau_k the norm of the run's velocity coefficients of degrees k - 1 and k (pairs of
 * degrees, as odd and even degrees decay at different rates). The plain ratio
 * tau_p/tau_pc (the extrapolation of a geometric decay) understated the errors of the
 * convergence study by up to 2.3x, as the quantities' errors decay more slowly than the
 * velocity's spectrum (0.6 against 0.53 per degree); its square root, between that
 * and no decay at all (F = 1, the companion's own error), is the margin measured there
 * (share/studies/convergence).
 *
 * Time. The stepper adds the error estimate of every accepted step (the difference of
 * its embedded pair, or of the last two extrapolation entries) to a running sum G(t)
 * (shcap_stepper_set_error_sum); the run's states moved by G are a solution perturbed
 * by the accumulated local errors, and e_time(Q) = |Q(x + G) - Q(x)|.
 *
 * A quantity's estimate is the sum e_space + e_time (shcap_estimate_error). */
#ifndef SHCAP_ESTIMATE_H
#define SHCAP_ESTIMATE_H

#define SHCAP_ESTIMATE_PMIN 6 /* the lowest degree with a companion (pc = 4) */

/* The companion's degree for a run of degree p: max(4, ceil(p/2)) (a cost of about
 * 0.15 of the run's, as a run costs about p^3), or -1 when p < SHCAP_ESTIMATE_PMIN. */
int shcap_estimate_degree(int p);

/* F above from the run's velocity coefficients u (3 x (p+1)^2, component-major, sht.h
 * order), pc < p: 0 for a velocity without degrees pc - 1 .. p. */
double shcap_estimate_space_factor(int p, int pc, const double *u);

/* The estimate of a quantity q from its values at the companion (q_space) and at the
 * state moved by the accumulated step errors (q_time), with space factor F:
 * F |q - q_space| + |q_time - q|; a NaN value (a quantity one of them lacks) counts 0
 * in its term. */
double shcap_estimate_error(double q, double q_space, double q_time, double factor);

#endif
