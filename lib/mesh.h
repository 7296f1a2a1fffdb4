/* The capsule mesh: spectral surface description, stored in group /mesh (shcap(5)).
 *
 * A surface is x(t, f) = sum_nm c_nm Y_nm(t, f) per Cartesian component; coefficient
 * arrays are component-major, 3 x (p+1)^2 doubles: all x coefficients, then y, then z,
 * each in shcap_sht_index(n, m) order (sht.h). (t, f) label material points: the point
 * (t, f) of the initial shape is the point (t, f) of the reference shape.
 * Shapes, centred at (0, H, 0), parameter pole along +z, units a:
 *   sphere of radius r:        x = (r sin t cos f, H + r sin t sin f, r cos t);
 *   ellipsoid:A,B,C:           x = (A sin t cos f, H + B sin t sin f, C cos t),
 *                              semi-axes A, B, C along x, y, z, not scaled by r.
 * The reference (stress-free) shape is the sphere of radius r about the same centre,
 * or with SHCAP_MESH_REF_INITIAL the initial shape itself. Coefficients are obtained by
 * analysing grid values with lib/sht, which is exact for these degree-1 shapes. */
#ifndef SHCAP_MESH_H
#define SHCAP_MESH_H

#include <stddef.h>

#include "h5io.h"

#define SHCAP_MESH_PMAX 128   /* largest surface degree p */
#define SHCAP_MESH_UMAX 8     /* largest upsampling factor u; also u p <= SHCAP_SHT_PMAX */

enum shcap_mesh_shape { SHCAP_MESH_SPHERE, SHCAP_MESH_ELLIPSOID };
enum shcap_mesh_ref { SHCAP_MESH_REF_SPHERE, SHCAP_MESH_REF_INITIAL };

/* What to build; shcap_mesh_spec_default() gives p 16, u 2, r 1, H 2, sphere. */
struct shcap_mesh_spec {
	int p, u;              /* degree, upsampling factor */
	double radius, height; /* reference sphere radius r, centre height H (units a) */
	int shape;             /* enum shcap_mesh_shape */
	double axes[3];        /* ellipsoid semi-axes A, B, C (units a) */
	int reference;         /* enum shcap_mesh_ref */
};

typedef struct shcap_mesh {
	int p, u, q;            /* degree, upsampling factor, fine degree q = u p */
	int nlat, nlon;         /* grid of degree p: p+1 Gauss-Legendre x 2p+2 */
	int nlat_fine, nlon_fine; /* grid of degree q: q+1 x 2q+2 */
	size_t ncoef;           /* (p+1)^2 coefficients per component */
	double radius, height;  /* r and H (units a) */
	int shape;              /* enum shcap_mesh_shape */
	double axes[3];         /* semi-axes of the initial shape; (r, r, r) for a sphere */
	int reference;          /* enum shcap_mesh_ref */
	double *ref;            /* 3 ncoef: reference shape coefficients */
	double *x0;             /* 3 ncoef: initial position coefficients */
	double *cos_theta, *weights;           /* nlat: grid nodes cos t_j and Gauss weights */
	double *cos_theta_fine, *weights_fine; /* nlat_fine: the same on the fine grid */
} shcap_mesh;

void shcap_mesh_spec_default(struct shcap_mesh_spec *spec);
/* Parse "sphere" or "ellipsoid:A,B,C" into spec->shape and spec->axes (A, B, C > 0). */
int shcap_mesh_parse_shape(const char *s, struct shcap_mesh_spec *spec);
/* Parse "sphere" or "initial" into spec->reference. */
int shcap_mesh_parse_reference(const char *s, struct shcap_mesh_spec *spec);
/* Text of a shape as written to the file: "sphere" or "ellipsoid:A,B,C", each number
 * in the fewest digits that read back exactly. */
int shcap_mesh_shape_text(const struct shcap_mesh_spec *spec, char *buf, size_t n);
/* Check a spec: SHCAP_EINVAL naming the first bad parameter (degree out of range, a
 * non-positive size, a capsule whose lowest point y = H - B (or H - r) is <= 0). */
int shcap_mesh_check(const struct shcap_mesh_spec *spec);

/* Build the mesh described by spec; *out freed with shcap_mesh_free. */
int shcap_mesh_build(const struct shcap_mesh_spec *spec, shcap_mesh **out);
/* Write group /mesh of f (creating it, or overwriting what it holds). */
int shcap_mesh_write(const shcap_mesh *m, shcap_h5 *f);
/* Read and validate group /mesh of f: degree and factor in range, every size and
 * dataset shape consistent with the degree, grid nodes those of lib/sht, values
 * finite. SHCAP_EFORMAT with the first problem found. */
int shcap_mesh_read(shcap_h5 *f, shcap_mesh **out);
void shcap_mesh_free(shcap_mesh *m);

#endif
