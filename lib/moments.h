/* Measured quantities of one capsule state (DESIGN §7): volume, area, centroids, capsule
 * velocity, particle stresslet, normal stress difference, deformation index and Taylor
 * parameter, all by spectral quadrature on the grid of a degree q >= p.
 *
 * Units (DESIGN §1): lengths in a, times in 1/γ̇max, velocities in a γ̇max, tensions in Gs,
 * loads in Gs/a. Inputs: position coefficients x_coef and surface velocity coefficients
 * u_coef, 3 x (p+1)^2 doubles each, component-major (x, y, z), basis of sht.h; the
 * membrane load f on the degree-q grid, 3 x npoints(q), component-major, as
 * shcap_membrane_load() returns it (the load the membrane exerts on the fluid).
 *
 * Quadrature: n dS = (x_θ × x_φ / sin θ) dΩ, and x_θ × x_φ / sin θ = cof(∇x) x̂ is a
 * polynomial of degree 2p − 1 on the unit sphere, so the integrands of the volume (degree
 * 3p − 1), centre of mass (4p − 1), volume second moment (5p − 1), velocity of the centre
 * (4p − 1) and the stresslet's double layer ∫ u n dS (3p − 1) are band-limited and
 * integrated exactly when 2q + 1 reaches that degree: q = 2p makes the volume, centre of
 * mass and double layer exact to round-off for any surface of degree p. The area, surface centroid and
 * stresslet involve |x_θ × x_φ| and converge spectrally in q.
 *
 * A handle holds the transform of degree q and scratch: one handle per thread.
 *
 * A whole file (below): shcap_moments_source_read() finds what a run or a mesh file holds,
 * shcap_moments_measure() measures every stored state (in parallel, OpenMP) into memory,
 * shcap_moments_write() writes them as the group /moments of shcap(5); the companions of
 * a run's error estimate are sources too (shcap_moments_estimate_read), measured the same
 * way. A run of several bodies is measured body by body, each from its own rows of the
 * states with its own reference, and shcap_moments_total() gives the suspension's
 * quantities of a state. shcap-moments(1) is those calls apart from option parsing and
 * the table of --tsv. */
#ifndef SHCAP_MOMENTS_H
#define SHCAP_MOMENTS_H

#include <stddef.h>

#include "h5io.h"
#include "mesh.h"
#include "run.h"

typedef struct shcap_moments_workspace shcap_moments_workspace;

struct shcap_moments {
	double t;                   /* time, 1/γ̇max (as passed) */
	double gamma;               /* shear rate γ̇(t)/γ̇max (as passed) */
	double volume;              /* V = (1/3) ∫ x·n dS, a^3 */
	double area;                /* ∫ dS, a^2 */
	double centroid[3];         /* centre of mass x_c = (1/2V) ∫ |x|² n dS, a */
	double surface_centroid[3]; /* ∫ x dS / ∫ dS, a */
	/* Velocity of the centre of mass, U = dx_c/dt = (1/V) ∫ (x − x_c)(u·n) dS, a γ̇max
	 * (Reynolds transport; equals DESIGN's (1/V) ∫ x (u·n) dS when ∫ u·n dS = 0).
	 * NaN without u. */
	double velocity[3];
	double u_lat;               /* U_y, a γ̇max */
	double u_slip;              /* γ̇(t) h_cw − U_x, h_cw = x_c,y, a γ̇max */
	/* Elastic force dipole M_ij = −∫ f_i (x_j − x_c,j) dS, Gs a^2, row-major [i][j]; NaN
	 * without f. The particle stresslet (Batchelor 1970), traceless,
	 *     S = sym(M) − Ca (1 − λ) W − (tr/3) I,   W_ij = ∫ (u_i n_j + u_j n_i) dS,
	 * the load's dipole and, for a viscosity ratio λ ≠ 1, the double layer (derived in
	 * moments.c); Gs a^2. NaN without f, and for λ ≠ 1 without u. */
	double dipole[3][3];
	double stresslet[3][3];
	/* Normal stress difference ΔN = (N1 − N2)/(μ φ γ̇max) with particle stress
	 * σ_ij = S_ij/V_box, φ = V/V_box:
	 *     ΔN = (S_xx − 2 S_yy + S_zz)/(Ca V),
	 * for λ = 1 −(1/(Ca V)) ∫ (f_x x − 2 f_y y + f_z z) dS = (M_xx − 2 M_yy + M_zz)/(Ca V),
	 * dimensionless; the moments are taken about x_c, which is the same for a force-free
	 * load and removes the origin from the round-off. Positive when the capsule is
	 * stretched along the flow (x) and compressed along the wall normal (y), the usual
	 * sign for a deformed capsule in shear. The isotropic tension drops out. NaN when S is. */
	double dN;
	/* Deformation index D̂ = (L'max − L'min)/(L'max + L'min), L' = |x − x_c| extremised over
	 * the spectral surface (grid extremum refined by Newton steps), dimensionless. */
	double d_hat;
	double l_max, l_min;        /* L'max, L'min, a */
	/* Taylor parameter D = (L − B)/(L + B) of the equivalent ellipsoid of the volume's
	 * second moment I_ij = ∫_V r_i r_j dV = (1/5) ∫ r_i r_j (r·n) dS, r = x − x_c, in the
	 * shear plane: L, B = sqrt(5 λ/V), λ the eigenvalues of the x–y block of I (an
	 * ellipsoid of semi-axes a_i has ∫ x_i² dV = V a_i²/5). */
	double d_taylor;
	double taylor_l, taylor_b;  /* L, B, a */
	/* Inclination of the L axis to the flow direction x in the shear plane, radians in
	 * (−π/2, π/2], positive towards +y. */
	double inclination;
	/* Deformation from the rest shape X (the reference, shcap_moments_set_reference):
	 * F, the homogeneous deformation x − x̄ ≈ F (X − X̄) closest to the surface's in
	 * least squares over the rest surface (material points: the same parameter label),
	 *     F = [∫ (x − x̄)(X − X̄)ᵀ dA₀] [∫ (X − X̄)(X − X̄)ᵀ dA₀]⁻¹,
	 * x̄, X̄ the means over dA₀, the rest shape's area element; its principal stretches
	 * (singular values) s₁ >= s₂ >= s₃, and D_rest = (s₁ − s₃)/(s₁ + s₃), the D̂ of a
	 * sphere deformed by F. 0 at rest and for any rigid motion of the rest shape, F
	 * itself for an affine deformation of any rest shape. Dimensionless; NaN without a
	 * reference. */
	double d_rest;
	double stretch_max, stretch_min;  /* s₁, s₃ */
};

/* Handle for surface degree p and quadrature degree q >= p (1 <= p). NULL with
 * shcap_errmsg() on failure. */
shcap_moments_workspace *shcap_moments_alloc(int p, int q);
void shcap_moments_free(shcap_moments_workspace *w);

/* The rest shape ref_coef (3 x (p+1)^2, the mesh's reference) for d_rest and the
 * stretches of later evaluations; NULL forgets it (they are NaN). Returns 0, or
 * SHCAP_ENUMERIC for a degenerate rest shape (no area, or flat: no inverse). */
int shcap_moments_set_reference(shcap_moments_workspace *w, const double *ref_coef);

int shcap_moments_degree(const shcap_moments_workspace *w);      /* p */
int shcap_moments_fine_degree(const shcap_moments_workspace *w); /* q */

/* Moments of one state at time t with shear rate gamma = γ̇(t)/γ̇max and capillary number
 * ca (used only for ΔN; must be > 0 when f is given). x_coef (3 x (p+1)^2) required;
 * u_coef (3 x (p+1)^2) and f (3 x npoints(q)) may be NULL, leaving the quantities that
 * need them NaN. Returns 0, SHCAP_EINVAL for a bad ca, or SHCAP_ENUMERIC when the surface
 * degenerates (non-positive volume, non-finite values). */
int shcap_moments_eval(shcap_moments_workspace *w, double t, double gamma, double ca,
                       const double *x_coef, const double *u_coef, const double *f,
                       struct shcap_moments *out);
/* The same for an inside fluid lambda >= 0 times as viscous as the outside one: the
 * stresslet and ΔN gain the double layer, which needs u_coef (without it they are NaN).
 * lambda = 1 is shcap_moments_eval(), bit for bit: the double layer is not evaluated.
 * SHCAP_EINVAL also for a negative or non-finite lambda. */
int shcap_moments_eval_lambda(shcap_moments_workspace *w, double t, double gamma, double ca,
                              double lambda, const double *x_coef, const double *u_coef,
                              const double *f, struct shcap_moments *out);

/* ---- a whole file: /mesh, /scene, /state in; /moments out (shcap(5)) ---- */

/* What a quantity needs besides the position: the stored velocity /state/u, or the
 * membrane load, which needs the law of /scene (and, with /scene@lambda != 1, the
 * velocity too: the stresslet's double layer). */
enum shcap_moments_needs { SHCAP_MOMENTS_NEEDS_X, SHCAP_MOMENTS_NEEDS_U, SHCAP_MOMENTS_NEEDS_F };

/* One dataset /moments/NAME: ncomp doubles (1, 3 or 9, row-major 3 x 3) at byte offset
 * of struct shcap_moments, its units attribute (shcap(5)) and definition attribute. */
struct shcap_moments_quantity {
	const char *name, *units, *definition;
	size_t offset;
	int ncomp;
	int needs;  /* enum shcap_moments_needs */
};

/* The datasets of /moments, in the order of the columns of shcap-moments --tsv. */
extern const struct shcap_moments_quantity shcap_moments_quantities[];
extern const size_t shcap_moments_nquantities;

/* What a file offers to measure: a run of shcap-step, or a bare mesh of shcap-mesh (its
 * initial state, measured once at t = 0, with no velocity and no load); or a companion
 * of the run's error estimate (below), its states in another group. */
struct shcap_moments_source {
	shcap_mesh *mesh;            /* /mesh (a companion's: at its degree), owned */
	const char *group;           /* the states: "/state", or a companion's group */
	const char *u_path;          /* their velocities: "/state/u", or the companion's */
	int has_scene;               /* /scene present (par holds it): the load is computed */
	int has_state;               /* group present; else the mesh's initial state */
	int has_u;                   /* u_path present */
	/* u_path is another series' (the time companion's positions moved by its step
	 * errors, with the run's velocities): u serves the stresslet's double layer, but
	 * velocity, u_lat and u_slip are not these states' and are not available */
	int borrowed_u;
	struct shcap_run_params par; /* /scene, when has_scene */
	size_t nt;                   /* states to measure, >= 1 */
	/* Several bodies (shcap(5)): nbody >= 1, the mesh's; the states' rows 3b..3b+2 are
	 * body b's. With nbody > 1 and /state/gap in the run, gap[nt] and gap_pair[2 nt]
	 * (bodies numbered from 1, as stored) hold the smallest surface gap of each state
	 * and its pair (NULL otherwise; owned, the run's source only). */
	int nbody;
	double *gap, *gap_pair;
};

/* Read /mesh and /scene of f and check that /state/x and /state/u (when present) are
 * [nt][3][ncoef] ([nt][3 nbody][ncoef] for several bodies), and /state/gap [nt] and
 * /state/gap_pair [nt][2] when present. Returns 0, or a status with src holding nothing
 * to free. */
int shcap_moments_source_read(shcap_h5 *f, struct shcap_moments_source *src);
/* Free what _source_read allocated (NULL-safe, idempotent). */
void shcap_moments_source_free(struct shcap_moments_source *src);
/* 1 when quantity q can be computed from src, else 0 (its values are NaN). */
int shcap_moments_available(const struct shcap_moments_source *src,
                            const struct shcap_moments_quantity *q);

/* Moments of every state of src, read from f, into res (src->nt src->nbody entries,
 * state after state, body after body within a state: res[i nbody + b]), the load from
 * the membrane law of /scene: the states are read a chunk at a time and measured on
 * OpenMP threads, one workspace each, with the same result for any thread count.
 * Returns 0; SHCAP_EINVAL when the membrane law cannot be set up (a Skalak C out of
 * range); a state's status with shcap_errmsg() naming the state; or an I/O status. */
int shcap_moments_measure(shcap_h5 *f, const struct shcap_moments_source *src,
                          struct shcap_moments *res);

/* Write into out the groups /mesh, /scene and /run of f as read, /state too when
 * keep_state, and /moments: one dataset per available quantity ([nt], [nt][3] or
 * [nt][3][3]; for several bodies t and gamma [nt], the others [nt][nbody], [nt][nbody][3]
 * or [nt][nbody][3][3], the totals below and /moments@bodies) and the attributes quadrature_degree, source ("state" or "mesh"), with a
 * scene ca, omega and lambda, and with a stresslet stresslet_terms ("load-dipole", or
 * "load-dipole double-layer" for lambda != 1). The caller stamps the history and
 * commits out. */
int shcap_moments_write(shcap_h5 *f, const struct shcap_moments_source *src,
                        const struct shcap_moments *res, int keep_state, shcap_h5 *out);

/* ---- several bodies: the suspension's quantities of one state ---- */

/* The suspension of nbody > 1 bodies at one state, from its bodies' moments: the total
 * stresslet Σ S_b (the particle stress of the suspension is its sum over the box's
 * volume), the total volume Σ V_b, the normal stress difference of the suspension
 * Σ V_b ΔN_b / Σ V_b (= (Σ S_xx − 2 Σ S_yy + Σ S_zz)/(Ca Σ V_b)); for a pair the
 * relative position of the centres of mass x_c of body 2 − x_c of body 1; the smallest
 * surface gap and its pair as the run stored them (/state/gap, NaN without). */
struct shcap_moments_total {
	double t;
	double stresslet[3][3];   /* Gs a^2, NaN without the stresslet */
	double volume;            /* a^3 */
	double dN;                /* as ΔN; NaN without the stresslet */
	double relative[3];       /* a; NaN unless nbody = 2 */
	double gap;               /* a; NaN without /state/gap */
	double gap_pair[2];       /* the two bodies, numbered 1..nbody; NaN without */
};

/* The datasets of the totals (/moments/NAME: [nt], [nt][3], [nt][3][3], gap_pair
 * [nt][2]), in the order of their columns of --tsv; ncomp 2 for gap_pair. */
extern const struct shcap_moments_quantity shcap_moments_total_quantities[];
extern const size_t shcap_moments_total_nquantities;
/* 1 when total quantity q can be computed from src (several bodies; relative for a
 * pair; gap and gap_pair with /state/gap; the stresslet and dN as shcap_moments_available
 * says of the bodies' stresslet), else 0. */
int shcap_moments_total_available(const struct shcap_moments_source *src,
                                  const struct shcap_moments_quantity *q);
/* The totals of state i of src from res (nt nbody entries, as _measure fills them). */
void shcap_moments_total(const struct shcap_moments_source *src,
                         const struct shcap_moments *res, size_t i,
                         struct shcap_moments_total *out);
/* Whether total quantity q has an estimated error (all but gap and gap_pair, which
 * the run stores), and its error from the totals of the run and of its companions (as
 * shcap_moments_error). */
int shcap_moments_total_has_error(const struct shcap_moments_quantity *q);
void shcap_moments_total_error(const struct shcap_moments_quantity *q, double factor,
                               const struct shcap_moments_total *r,
                               const struct shcap_moments_total *rs,
                               const struct shcap_moments_total *rt, double *err);

/* ---- the error estimate of a run: /estimate in (shcap-step --estimate, estimate.h),
 * /moments/estimate and /moments/NAME_err out (shcap(5)) ---- */

/* The companions as sources measured like the run: space, the states /estimate/space
 * of degree pc on /mesh truncated to pc (shcap_mesh_resize), with their own velocities;
 * time, the states /estimate/time (the run's moved by its accumulated step errors) on
 * /mesh, with the run's velocities /state/u borrowed. */
struct shcap_moments_estimate {
	int present;        /* /estimate exists */
	int complete;       /* /estimate@complete is 1: the fields below are set */
	char *status;       /* /estimate@status, NULL without it (malloc'ed) */
	char *method;       /* /estimate@method (malloc'ed) */
	int space_degree;   /* pc, /estimate@space_degree */
	struct shcap_moments_source space, time;
	double *factor;     /* [nt] /estimate/space_factor, F(t) of estimate.h */
};

/* Read /estimate of f, whose run src was read by _source_read: est->present and
 * est->complete say whether there is an estimate to measure. Returns 0, or
 * SHCAP_EFORMAT for a complete estimate whose companions are not the run's (another
 * number of states or other times, a wrong shape, a degree not below the run's), est
 * holding nothing to free. */
int shcap_moments_estimate_read(shcap_h5 *f, const struct shcap_moments_source *src,
                                struct shcap_moments_estimate *est);
/* Free what _estimate_read allocated (NULL-safe, idempotent). */
void shcap_moments_estimate_free(struct shcap_moments_estimate *est);

/* Whether quantity q has an estimated error (every quantity but t and gamma). */
int shcap_moments_has_error(const struct shcap_moments_quantity *q);
/* q's estimated absolute error at one state, component by component into err[ncomp]:
 * shcap_estimate_error(Q, Q_space, Q_time, factor) with Q from r, Q_space from rs and
 * Q_time from rt, the run's and its companions' moments of that state. */
void shcap_moments_error(const struct shcap_moments_quantity *q, double factor,
                         const struct shcap_moments *r, const struct shcap_moments *rs,
                         const struct shcap_moments *rt, double *err);

/* Into out, after shcap_moments_write(): group /moments/estimate with attributes
 * space_degree and method, the companions' quantities (res_space, res_time, measured
 * by shcap_moments_measure) as /moments/estimate/space/NAME and time/NAME, the space
 * factor /moments/estimate/space_factor, and for every quantity of /moments but t and
 * gamma its estimated absolute error /moments/NAME_err, component by component
 * shcap_estimate_error(Q, Q_space, Q_time, F(t)), same shape and units. */
int shcap_moments_estimate_write(const struct shcap_moments_source *src,
                                 const struct shcap_moments_estimate *est,
                                 const struct shcap_moments *res,
                                 const struct shcap_moments *res_space,
                                 const struct shcap_moments *res_time, shcap_h5 *out);

#endif
