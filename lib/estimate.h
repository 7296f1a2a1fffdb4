/* The error estimate of a run (shcap-step --estimate, group /estimate of shcap(5)).
 *
 * Space. A companion solution at the lower degree pc (shcap_estimate_degree) is stepped
 * through the same scene, tolerance and output times. Its error is close to its
 * difference from the run's, and the run's error at degree p is that difference scaled
 * by how far the run's spectrum has fallen between the two degrees:
 *     e_space(Q) = F |Q_p - Q_pc|,   F = min(1, (tau_p / tau_pc)^beta),
 * tau_k the norm of the run's velocity coefficients of degrees k - 1 and k (pairs of
 * degrees, as odd and even degrees decay at different rates). beta = 1 would be the
 * extrapolation of a geometric decay at the velocity's rate; the quantities' errors
 * decay more slowly, and on the paper's central scene (p 6..16, companions at p/2) it
 * understated the phase lag's error by up to 2x (p 10) where beta = 1/2 overstated
 * D_peak's by up to 31x (p 12); beta = 3/4 kept every error there within 0.9x..14x of
 * its estimate. That calibration is checked on the other scenes of
 * share/studies/convergence, which did not set it.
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
#define SHCAP_ESTIMATE_BETA 0.75 /* the power of the spectrum's fall (above) */

/* The companion's degree for a run of degree p: max(4, ceil(p/2)) (a cost of about
 * 0.15 of the run's, as a run costs about p^3), or -1 when p < SHCAP_ESTIMATE_PMIN.
 * (shcap-step moves a companion that stops two degrees up, lib/run.c.) */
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
