/* The capsule mesh: spectral surface description, stored in group /mesh (shcap(5)).
 *
 * A surface is x(t, f) = sum_nm c_nm Y_nm(t, f) per Cartesian component; coefficient
 * arrays are component-major, 3 x (p+1)^2 doubles: all x coefficients, then y, then z,
 * each in shcap_sht_index(n, m) order (sht.h). (t, f) label material points: the point
 * (t, f) of the initial shape is the point (t, f) of the reference shape.
 *
 * Every shape is written in a local frame (x', y', z') whose z' is the parameter pole
 * (and the symmetry axis of the rbc and of the reference spheroid), then carried to the
 * world by the cyclic permutation that puts z' on the chosen axis k (x' on k+1, y' on
 * k+2, mod 3): a proper rotation, so every shape keeps the orientation of the unit
 * sphere (positive volume, x_t x x_f outward, as membrane.h and moments.h assume).
 * The centre is then moved to (0, H, 0). Local shapes, units a:
 *   sphere of radius r:   (r sin t cos f, r sin t sin f, r cos t);
 *   ellipsoid:A,B,C:      semi-axes A, B, C along world x, y, z, not scaled by r;
 *   rbc (Evans & Fung 1972, Microvasc. Res. 4, 335):
 *       (R0 sin t cos f, R0 sin t sin f, (R0/2) cos t (c0 + c1 sin^2 t + c2 sin^4 t)),
 *       i.e. z' = ±(R0/2) sqrt(1 - rho^2) (c0 + c1 rho^2 + c2 rho^4), rho = r'/R0, a
 *       polynomial of degree 5 in cos t: exact for p >= 5. R0 makes its volume that of
 *       the sphere of radius r (shcap_mesh_rbc_radius).
 * The axis k defaults to y for the rbc (the disk lies flat on the wall) and z otherwise
 * (the layout of files written before the axis existed).
 * The reference (stress-free) shape about the same centre is
 *   sphere:          the sphere of radius r, pole along z whatever the axis (a rotation
 *                    leaves its metric in the labels, all the membrane sees, unchanged,
 *                    and lib/sphereop recognises this sphere);
 *   initial:         the initial shape itself;
 *   spheroid:A,C:    (A sin t cos f, A sin t sin f, C cos t) in the local frame: semi-axis
 *                    A across the axis, C along it, pole on it, not scaled by r.
 * Coefficients are obtained by analysing grid values with lib/sht, which is exact for
 * these shapes of degree 1 (and 5 for the rbc). */
#ifndef SHCAP_MESH_H
#define SHCAP_MESH_H

#include <stddef.h>

#include "h5io.h"

#define SHCAP_MESH_PMAX 128   /* largest surface degree p */
#define SHCAP_MESH_UMAX 8     /* largest upsampling factor u; also u p <= SHCAP_SHT_PMAX */

/* Evans-Fung coefficients of the red-cell profile (mesh.h above). */
#define SHCAP_MESH_RBC_C0 0.2072
#define SHCAP_MESH_RBC_C1 2.0026
#define SHCAP_MESH_RBC_C2 (-1.1228)
#define SHCAP_MESH_RBC_PMIN 5 /* the rbc's degree in cos t: lower p would truncate it */

enum shcap_mesh_shape { SHCAP_MESH_SPHERE, SHCAP_MESH_ELLIPSOID, SHCAP_MESH_RBC };
enum shcap_mesh_ref { SHCAP_MESH_REF_SPHERE, SHCAP_MESH_REF_INITIAL, SHCAP_MESH_REF_SPHEROID };
#define SHCAP_MESH_AXIS_DEFAULT (-1) /* y for the rbc, z for the other shapes */

/* What to build; shcap_mesh_spec_default() gives p 16, u 2, r 1, H 2, sphere, axis
 * default, reference sphere. */
struct shcap_mesh_spec {
	int p, u;              /* degree, upsampling factor */
	double radius, height; /* reference sphere radius r, centre height H (units a) */
	int shape;             /* enum shcap_mesh_shape */
	double axes[3];        /* ellipsoid semi-axes A, B, C (units a) */
	int axis;              /* pole and symmetry axis 0 x, 1 y, 2 z, or _AXIS_DEFAULT */
	int reference;         /* enum shcap_mesh_ref */
	double ref_axes[2];    /* reference spheroid: A across the axis, C along it (units a) */
};

/* Several bodies (shcap(5) /mesh): each has its own shape, size, axis, centre and
 * reference, all share the degree p and factor u. Body b's coefficients are the 3 ncoef
 * doubles at b * 3 ncoef of ref and x0 (body after body, each component-major as
 * above), the layout of /mesh/position, /mesh/reference and /state/x [3 nbody][ncoef]. */
#define SHCAP_MESH_BODIES_MAX 1024
struct shcap_mesh_body {
	double radius;          /* r: radius of the reference sphere, or volume-equivalent */
	double centre[3];       /* initial centre (units a) */
	int shape;              /* enum shcap_mesh_shape */
	double axes[3];         /* half extents along x, y, z, as shcap_mesh.axes */
	int axis;               /* 0 x, 1 y, 2 z */
	int reference;          /* enum shcap_mesh_ref */
	double ref_axes[2];     /* reference spheroid A, C; 0 for the other references */
};

typedef struct shcap_mesh {
	int p, u, q;            /* degree, upsampling factor, fine degree q = u p */
	int nlat, nlon;         /* grid of degree p: p+1 Gauss-Legendre x 2p+2 */
	int nlat_fine, nlon_fine; /* grid of degree q: q+1 x 2q+2 */
	size_t ncoef;           /* (p+1)^2 coefficients per component */
	double radius, height;  /* r and H (units a) */
	int shape;              /* enum shcap_mesh_shape */
	double axes[3];         /* half extents of the initial shape along x, y, z: (r, r, r)
	                           for a sphere, R0 across and R0 h_max along an rbc's axis */
	int axis;               /* pole and symmetry axis, 0 x, 1 y, 2 z (never the default) */
	int reference;          /* enum shcap_mesh_ref */
	double ref_axes[2];     /* reference spheroid A, C; 0 for the other references */
	double *ref;            /* 3 ncoef nbody: reference shape coefficients */
	double *x0;             /* 3 ncoef nbody: initial position coefficients */
	/* The bodies: nbody >= 1 of them; the one-body fields above (radius, height, shape,
	 * axes, axis, reference, ref_axes) are body 0's, height its centre's y. */
	int nbody;
	struct shcap_mesh_body *body; /* nbody */
	double *cos_theta, *weights;           /* nlat: grid nodes cos t_j and Gauss weights */
	double *cos_theta_fine, *weights_fine; /* nlat_fine: the same on the fine grid */
} shcap_mesh;

void shcap_mesh_spec_default(struct shcap_mesh_spec *spec);
/* Parse "sphere", "ellipsoid:A,B,C" (A, B, C > 0) or "rbc" into spec->shape and
 * spec->axes. */
int shcap_mesh_parse_shape(const char *s, struct shcap_mesh_spec *spec);
/* Parse "x", "y" or "z" into spec->axis. */
int shcap_mesh_parse_axis(const char *s, struct shcap_mesh_spec *spec);
/* Parse "sphere", "initial" or "spheroid:A,C" (A, C > 0) into spec->reference and
 * spec->ref_axes. */
int shcap_mesh_parse_reference(const char *s, struct shcap_mesh_spec *spec);
/* Text of a shape as written to the file: "sphere", "ellipsoid:A,B,C" or "rbc", each
 * number in the fewest digits that read back exactly. */
int shcap_mesh_shape_text(const struct shcap_mesh_spec *spec, char *buf, size_t n);
/* Text of a reference as written to the file: "sphere", "initial" or "spheroid:A,C". */
int shcap_mesh_reference_text(const struct shcap_mesh_spec *spec, char *buf, size_t n);
/* The axis spec->axis stands for (the shape's default resolved): 0, 1 or 2. */
int shcap_mesh_axis(const struct shcap_mesh_spec *spec);
/* R0 of the rbc whose volume is that of the sphere of radius r: closed form,
 * V = 2 pi R0^3 (c0/3 + 2 c1/15 + 8 c2/105). */
double shcap_mesh_rbc_radius(double r);
/* Largest half thickness of the rbc, max over rho of z'/R0 (about 0.328). */
double shcap_mesh_rbc_half_thickness(void);
/* Lowest y of the initial shape of a checked spec: H - r, H - B, or for the rbc
 * H - R0 h_max with its axis along y and H - R0 otherwise. */
double shcap_mesh_lowest(const struct shcap_mesh_spec *spec);
/* Check a spec: SHCAP_EINVAL naming the first bad parameter (degree out of range, an
 * rbc below degree 5, a non-positive size, an unknown axis, a capsule whose lowest point
 * is at y <= 0). */
int shcap_mesh_check(const struct shcap_mesh_spec *spec);

/* Build the mesh described by spec (one body centred at (0, H, 0)); *out freed with
 * shcap_mesh_free. */
int shcap_mesh_build(const struct shcap_mesh_spec *spec, shcap_mesh **out);
/* Build nbody (1 to SHCAP_MESH_BODIES_MAX) bodies: body b as spec[b] describes it
 * (every spec[b] of the same degree and factor; spec[b].height is not used), centred at
 * centre[3b..3b+2] (units a). SHCAP_EINVAL naming the first bad body ("body 2: ...",
 * numbered from 1) for a spec that shcap_mesh_check refuses with that centre's y as its
 * height; shcap_mesh_build's messages for one body. */
int shcap_mesh_build_bodies(int nbody, const struct shcap_mesh_spec *spec,
                            const double *centre, shcap_mesh **out);
/* Write group /mesh of f (creating it, or overwriting what it holds): one body centred
 * on the y axis in the layout of files older than several bodies, byte for byte; else
 * with /mesh@bodies, /mesh/centre and /mesh/body_radius (shcap(5)). */
int shcap_mesh_write(const shcap_mesh *m, shcap_h5 *f);
/* Read and validate group /mesh of f: degree and factor in range, every size and
 * dataset shape consistent with the degree and the number of bodies (an absent
 * /mesh@bodies is 1), shape, axis and reference_shape known, one word per body (an
 * absent axis is z, as in files older than it), grid nodes those of lib/sht, values
 * finite, every surface above the wall. SHCAP_EFORMAT with the first problem found. */
int shcap_mesh_read(shcap_h5 *f, shcap_mesh **out);
/* The mesh m at degree p (same factor u, fine degree u p): its initial and reference
 * coefficients truncated (or zero-padded) to degree p, the grids of degree p. The
 * companion of an error estimate (estimate.h) is stepped on it. SHCAP_EINVAL for a
 * degree out of range. */
int shcap_mesh_resize(const shcap_mesh *m, int p, shcap_mesh **out);
void shcap_mesh_free(shcap_mesh *m);

/* Distances between surfaces of degree p (1 to SHCAP_MESH_PMAX), each 3 ncoef
 * coefficients as in x0 (lib/meshgap.c). From the nearest nodes of a sampling grid of
 * degree max(p, 8), Newton steps on the labels (in a chart without the poles'
 * singularity, derivatives by differences) find the nearest points to round-off.
 * shcap_mesh_gap: the signed surface-to-surface gap of xa and xb (units a): their
 * distance when apart (surfaces nearer than 1e-10 touch: gap 0); when they overlap,
 * minus the depth of the deepest point of either inside the other, which for two
 * spheres neither of which holds the other's centre is |c1 - c2| - r1 - r2. Measured
 * (t-meshgap): spheres and ellipsoids on a common axis to 1e-13. Cost at p = 12
 * (bench-gap): 0.3 ms (two spheres) to 0.7 ms (an ellipsoid and an rbc) a pair when
 * apart, against 5.8 ms for one velocity evaluation; 2.5 to 5.4 ms when they overlap
 * (the depth is a minimum over one surface of the distance to the other, a search
 * within a search). */
int shcap_mesh_gap(int p, const double *xa, const double *xb, double *gap);
/* The lowest y of the surface x: its gap to the wall y = 0 (units a). */
int shcap_mesh_wall_gap(int p, const double *x, double *gap);
/* The smallest shcap_mesh_gap over the pairs of nbody surfaces x (3 ncoef each, body
 * after body) and the pair (pair[0] < pair[1], numbered from 0); pairs whose bounding
 * spheres (from the coefficients, a rigorous bound) are farther apart than the best gap
 * so far are skipped. *gap = INFINITY and pair -1 for one body. */
int shcap_mesh_closest(int p, int nbody, const double *x, double *gap, int *pair);

#endif
