/* Export of a run for visualisation (shcap-export(1)): the capsule surface on the fine
 * grid of degree q with its node fields, the wall and the background shear, written as
 * HDF5 datasets plus an XDMF (XML) description that ParaView and VisIt open; and the
 * profile of the surface in the shear plane z = 0.
 *
 * Surface nodes: the (q+1) x (2q+2) nodes of the fine grid in the layout of sht.h (node
 * j*nlon + k at (t_j, f_k)), then the north pole (t = 0, node nlat*nlon) and the south
 * pole (t = pi, the next). Cells close the surface: quadrilaterals between neighbouring
 * latitudes (nodes (j,k), (j+1,k), (j+1,k+1), (j,k+1), longitudes wrapping round), and
 * triangles from each pole to the nearest latitude; every cell is ordered
 * counter-clockwise seen from outside (outward normal by the right-hand rule). Pole
 * values of every field are those of its degree-q spherical-harmonic interpolant.
 *
 * Units (DESIGN §1): lengths a, velocities a γ̇max, tensions Gs, loads Gs/a. Node fields
 * are node-major ([nnodes][3], [nnodes][6]), as XDMF expects. */
#ifndef SHCAP_EXPORT_H
#define SHCAP_EXPORT_H

#include <stddef.h>
#include <stdio.h>

#include "h5io.h"
#include "mesh.h"
#include "run.h"

typedef struct shcap_export shcap_export;

/* XDMF Mixed-topology codes of the cells. */
enum { SHCAP_EXPORT_TRIANGLE = 4, SHCAP_EXPORT_QUAD = 5 };

/* Handle for the surface of mesh (degree p, fine degree q, reference shape) with the
 * membrane law (enum shcap_membrane_law) and Skalak C of the run. NULL with
 * shcap_errmsg() on failure. _alloc_body: the same for body b of a mesh of several
 * (its reference); _alloc is body 0's. */
shcap_export *shcap_export_alloc(const shcap_mesh *mesh, int law, double skalak_c);
shcap_export *shcap_export_alloc_body(const shcap_mesh *mesh, int b, int law,
                                      double skalak_c);
void shcap_export_free(shcap_export *e);

size_t shcap_export_nnodes(const shcap_export *e); /* (q+1)(2q+2) + 2 */
size_t shcap_export_ncells(const shcap_export *e); /* q (2q+2) quads + 2 (2q+2) triangles */
/* The cells as an XDMF Mixed topology: for each cell its code, then its node indices
 * (3 or 4); *len ints (5 q (2q+2) + 8 (2q+2)). Owned by e. */
const int *shcap_export_topology(const shcap_export *e, size_t *len);

/* Node fields of one state, owned by the handle, valid until the next _eval or _free. */
struct shcap_export_fields {
	const double *position;    /* [nnodes][3], a */
	const double *velocity;    /* [nnodes][3], a γ̇max; NULL when no u was given */
	const double *load;        /* [nnodes][3] membrane load f = ∇s·τ on the fluid, Gs/a */
	const double *load_normal; /* [nnodes] f·n, n the outward normal, Gs/a */
	const double *tension;     /* [nnodes][6] τ: xx, xy, xz, yy, yz, zz, Gs */
	const double *tension_max; /* [nnodes] principal tensions τ1 >= τ2 in the surface, Gs */
	const double *tension_min;
};

/* Fields of the state with position coefficients x_coef and velocity coefficients u_coef
 * (3 x (p+1)^2 each, component-major; u_coef may be NULL). Returns 0, or
 * SHCAP_ENUMERIC when the surface degenerates or a value is not finite. */
int shcap_export_eval(shcap_export *e, const double *x_coef, const double *u_coef,
                      struct shcap_export_fields *out);

/* Profile of the surface x_coef (3 x (p+1)^2) of degree p in the plane z = 0: n points
 * at f = 2 pi i / n, i = 0..n-1, each at the t (Newton from t = pi/2, the initial
 * equator, which the symmetry of the scene keeps at z = 0) where z(t, f) = 0 to 1e-12.
 * Outputs theta[n], phi[n], xyz[n][3]. SHCAP_ENUMERIC when some meridian does not cross
 * z = 0 near the equator (a capsule that left the plane). A surface whose poles lie in
 * the plane (an rbc on the y or x axis) is followed along latitudes instead: n/2 points
 * on each of its two branches through the poles (n even). */
int shcap_export_profile(int p, const double *x_coef, size_t n, double *theta,
                         double *phi, double *xyz);

/* A run file checked for export: its mesh (owned, free with shcap_export_input_free),
 * scene, number of states and whether it stores velocities; its bodies, nbody >= 1
 * (a state's rows 3b..3b+2 are body b's, shcap(5)). */
struct shcap_export_input {
	shcap_mesh *mesh;
	struct shcap_run_params par;
	size_t nt;
	int has_u;
	int nbody;
};
/* Read /mesh and /scene of a run and check /state (at least one state, /state/x and
 * /state/u [nt][3][ncoef], [nt][3 nbody][ncoef] for several bodies). SHCAP_EFORMAT
 * naming the problem. */
int shcap_export_input_read(shcap_h5 *run, struct shcap_export_input *in);
void shcap_export_input_free(struct shcap_export_input *in);

struct shcap_export_report {
	size_t exported;      /* states exported */
	double t_first, t_last;
	double box[2][3];     /* lower and upper corner of the wall and shear grids, a */
};

/* Export the states 0, every, 2 every, ... of run into out (an HDF5 writer, layout in
 * shcap-export(1): several bodies each in /surface/STATE/body_B, B = 1..nbody, and a
 * temporal collection "body B" each) and write the XDMF text describing them to xmf; ref is the name of
 * out as the XDMF refers to it (normally its base name: XDMF resolves it relative to the
 * XDMF file). Returns 0 or a status with shcap_errmsg() set; on failure xmf holds an
 * incomplete text that the caller discards. */
int shcap_export_write(shcap_h5 *run, const struct shcap_export_input *in, size_t every,
                       shcap_h5 *out, const char *ref, FILE *xmf,
                       struct shcap_export_report *report);

/* Write text (len bytes) to path atomically: into path.partial, synced, renamed onto
 * path; on failure nothing is left under either name. */
int shcap_export_commit_text(const char *path, const char *text, size_t len);

#endif
