/* Export of a run for visualisation: fine-grid node fields, their HDF5 datasets and the
 * XDMF text that describes them. Interface and conventions: export.h. */
#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <hdf5.h>

#include "capsule.h"
#include "export.h"
#include "membrane.h"
#include "bending.h"
#include "sht.h"
#include "status.h"

struct shcap_export {
	int p, q, nlat, nlon;
	size_t ncp, ncq;           /* coefficients per component at degrees p and q */
	size_t ngrid, nnodes, ncells, ntopo;
	shcap_membrane *membrane;
	shcap_bending *bend;       /* the scene's Helfrich load, NULL without bending */
	shcap_sht *fine;           /* degree q */
	int *topo;
	double *f, *ugrid;         /* 3 x ngrid, component-major */
	double *coef, *ucoef;      /* (q+1)^2 scratch */
	double *pos, *vel, *load;  /* node-major fields */
	double *fn, *tau, *tmax, *tmin;
};

size_t shcap_export_nnodes(const shcap_export *e) { return e->nnodes; }
size_t shcap_export_ncells(const shcap_export *e) { return e->ncells; }

const int *shcap_export_topology(const shcap_export *e, size_t *len)
{
	*len = e->ntopo;
	return e->topo;
}

static void build_topology(shcap_export *e)
{
	const int nlon = e->nlon, q = e->q;
	const int north = (int)e->ngrid, south = north + 1;
	int *c = e->topo;

	/* a -> b runs along +t, b -> c along +f: t x f is the outward normal */
	for (int j = 0; j < q; j++)
		for (int k = 0; k < nlon; k++) {
			int k1 = (k + 1) % nlon;
			*c++ = SHCAP_EXPORT_QUAD;
			*c++ = j * nlon + k;
			*c++ = (j + 1) * nlon + k;
			*c++ = (j + 1) * nlon + k1;
			*c++ = j * nlon + k1;
		}
	for (int k = 0; k < nlon; k++) {
		int k1 = (k + 1) % nlon;
		*c++ = SHCAP_EXPORT_TRIANGLE;
		*c++ = north;
		*c++ = k;
		*c++ = k1;
	}
	for (int k = 0; k < nlon; k++) {
		int k1 = (k + 1) % nlon;
		*c++ = SHCAP_EXPORT_TRIANGLE;
		*c++ = q * nlon + k;
		*c++ = south;
		*c++ = q * nlon + k1;
	}
}

void shcap_export_free(shcap_export *e)
{
	if (!e)
		return;
	shcap_membrane_free(e->membrane);
	shcap_bending_free(e->bend);
	shcap_sht_free(e->fine);
	free(e->topo);
	free(e->f);
	free(e->ugrid);
	free(e->coef);
	free(e->ucoef);
	free(e->pos);
	free(e->vel);
	free(e->load);
	free(e->fn);
	free(e->tau);
	free(e->tmax);
	free(e->tmin);
	free(e);
}

shcap_export *shcap_export_alloc(const shcap_mesh *mesh, int law, double skalak_c)
{
	return shcap_export_alloc_body(mesh, 0, law, skalak_c);
}

shcap_export *shcap_export_alloc_body(const shcap_mesh *mesh, int b, int law,
                                      double skalak_c)
{
	shcap_export *e = calloc(1, sizeof *e);
	const double *ref = mesh->ref + (size_t)b * 3 * mesh->ncoef;
	size_t nn;

	if (!e) {
		shcap_error(SHCAP_ENOMEM, "no memory for the export");
		return NULL;
	}
	e->p = mesh->p;
	e->q = mesh->q;
	e->ncp = shcap_sht_ncoef(e->p);
	e->ncq = shcap_sht_ncoef(e->q);
	if (!(e->membrane = shcap_membrane_alloc(e->p, e->q, ref, law, skalak_c)) ||
	    !(e->fine = shcap_sht_alloc(e->q)))
		goto fail;
	e->nlat = shcap_sht_nlat(e->fine);
	e->nlon = shcap_sht_nlon(e->fine);
	e->ngrid = shcap_sht_npoints(e->fine);
	e->nnodes = nn = e->ngrid + 2;
	e->ncells = (size_t)(e->q + 2) * e->nlon;
	e->ntopo = (size_t)5 * e->q * e->nlon + (size_t)8 * e->nlon;
	e->topo = malloc(e->ntopo * sizeof *e->topo);
	e->f = malloc(3 * e->ngrid * sizeof *e->f);
	e->ugrid = malloc(3 * e->ngrid * sizeof *e->ugrid);
	e->coef = malloc(e->ncq * sizeof *e->coef);
	e->ucoef = malloc(e->ncq * sizeof *e->ucoef);
	e->pos = malloc(3 * nn * sizeof *e->pos);
	e->vel = malloc(3 * nn * sizeof *e->vel);
	e->load = malloc(3 * nn * sizeof *e->load);
	e->fn = malloc(nn * sizeof *e->fn);
	e->tau = malloc(6 * nn * sizeof *e->tau);
	e->tmax = malloc(nn * sizeof *e->tmax);
	e->tmin = malloc(nn * sizeof *e->tmin);
	if (!e->topo || !e->f || !e->ugrid || !e->coef || !e->ucoef || !e->pos || !e->vel || !e->load ||
	    !e->fn || !e->tau || !e->tmax || !e->tmin) {
		shcap_error(SHCAP_ENOMEM, "no memory for the export fields");
		goto fail;
	}
	build_topology(e);
	return e;
fail:
	shcap_export_free(e);
	return NULL;
}

/* Values at the north and south poles of the degree-q interpolant of a grid field. */
static void pole_values(shcap_export *e, const double *grid, double *north, double *south)
{
	shcap_sht_analyse(e->fine, grid, e->coef);
	*north = shcap_sht_eval(e->q, e->coef, 0.0, 0.0);
	*south = shcap_sht_eval(e->q, e->coef, M_PI, 0.0);
}

/* Component-major grid field src (ncomp x ngrid) to node-major dst (nnodes x ncomp),
 * poles included. */
static void to_nodes(shcap_export *e, const double *src, int ncomp, double *dst)
{
	const size_t ng = e->ngrid;

	for (int c = 0; c < ncomp; c++) {
		const double *g = src + c * ng;
		for (size_t i = 0; i < ng; i++)
			dst[i * ncomp + c] = g[i];
		pole_values(e, g, &dst[ng * ncomp + c], &dst[(ng + 1) * ncomp + c]);
	}
}

/* Principal tensions of a tangential tensor (eigenvalue 0 along n): the other two are
 * tr/2 +- sqrt(tr^2/4 - I2), I2 the sum of the principal 2x2 minors. */
static void principal(const double *t, double *tmax, double *tmin)
{
	double tr = t[0] + t[3] + t[5];
	double i2 = t[0] * t[3] + t[3] * t[5] + t[0] * t[5] - t[1] * t[1] - t[2] * t[2] -
	            t[4] * t[4];
	double d = tr * tr / 4 - i2;
	double s = d > 0 ? sqrt(d) : 0;

	*tmax = tr / 2 + s;
	*tmin = tr / 2 - s;
}

static int all_finite(const double *v, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!isfinite(v[i]))
			return 0;
	return 1;
}

int shcap_export_eval(shcap_export *e, const double *x_coef, const double *u_coef,
                      struct shcap_export_fields *out)
{
	const size_t ng = e->ngrid, nn = e->nnodes;
	const double *n, *tau;
	int st;

	if ((st = shcap_membrane_load(e->membrane, x_coef, e->f, NULL)) ||
	    (e->bend && (st = shcap_bending_add_load(e->bend, x_coef, e->f))))
		return st;
	n = shcap_membrane_normal(e->membrane);
	tau = shcap_membrane_tension(e->membrane);
	to_nodes(e, shcap_membrane_position(e->membrane), 3, e->pos);
	to_nodes(e, e->f, 3, e->load);
	to_nodes(e, tau, 6, e->tau);
	for (size_t i = 0; i < ng; i++)
		e->fn[i] = e->f[i] * n[i] + e->f[ng + i] * n[ng + i] + e->f[2 * ng + i] * n[2 * ng + i];
	pole_values(e, e->fn, &e->fn[ng], &e->fn[ng + 1]);
	for (size_t i = 0; i < nn; i++)
		principal(e->tau + 6 * i, &e->tmax[i], &e->tmin[i]);
	if (u_coef) {
		for (int c = 0; c < 3; c++) {
			shcap_sht_resize(e->p, u_coef + c * e->ncp, e->q, e->ucoef);
			shcap_sht_synthesise(e->fine, e->ucoef, e->ugrid + c * ng);
		}
		to_nodes(e, e->ugrid, 3, e->vel);
	}
	if (!all_finite(e->pos, 3 * nn) || !all_finite(e->load, 3 * nn) ||
	    !all_finite(e->fn, nn) || !all_finite(e->tau, 6 * nn) ||
	    (u_coef && !all_finite(e->vel, 3 * nn)))
		return shcap_error(SHCAP_ENUMERIC, "a node field is not finite");
	out->position = e->pos;
	out->velocity = u_coef ? e->vel : NULL;
	out->load = e->load;
	out->load_normal = e->fn;
	out->tension = e->tau;
	out->tension_max = e->tmax;
	out->tension_min = e->tmin;
	return 0;
}

/* z(t, f) = 0 along the latitude t near f: Newton in f with a central-difference
 * slope. Returns 0 and sets *f, or -1. */
static int cross_latitude(int p, const double *cz, double t, double *f)
{
	const double h = 1e-6, tol = 1e-12;
	double z = shcap_sht_eval(p, cz, t, *f);

	for (int it = 0; it < 60 && !(fabs(z) < tol); it++) {
		double dz = (shcap_sht_eval(p, cz, t, *f + h) - shcap_sht_eval(p, cz, t, *f - h)) /
		            (2 * h);
		if (!(fabs(dz) > 0) || !isfinite(dz))
			return -1;
		*f -= z / dz;
		z = shcap_sht_eval(p, cz, t, *f);
	}
	return fabs(z) < tol ? 0 : -1;
}

/* A mesh whose pole axis lies in the plane z = 0 (a red cell on its default y axis)
 * meets the plane along two meridian-like branches through both poles: n/2 points per
 * branch at the latitudes t_k = pi (k + 1/2)/(n/2), each the f where z(t_k, f) = 0,
 * continued from latitude to latitude out of the two crossings of the equator; branch
 * one from pole to pole, then branch two back, so the points go round the loop. */
static int profile_latitudes(int p, const double *x_coef, size_t n, double *theta,
                             double *phi, double *xyz)
{
	const size_t nc = shcap_sht_ncoef(p), m = n / 2;
	const double *cz = x_coef + 2 * nc;
	double start[2];
	int found = 0;

	if (n < 2 || n % 2)
		return shcap_error(SHCAP_EINVAL, "a profile through the poles needs an even number "
		                   "of points, got %zu", n);
	for (int k = 0; k < 256 && found < 2; k++) { /* the equator's sign changes */
		double f0 = 2 * M_PI * k / 256, f1 = 2 * M_PI * (k + 1) / 256, f = f0;
		if (shcap_sht_eval(p, cz, M_PI / 2, f0) * shcap_sht_eval(p, cz, M_PI / 2, f1) <= 0 &&
		    !cross_latitude(p, cz, M_PI / 2, &f))
			start[found++] = f;
	}
	if (found < 2)
		return shcap_error(SHCAP_ENUMERIC, "the surface does not cross z = 0 twice on its "
		                   "equator");
	for (int b = 0; b < 2; b++)
		for (int half = 0; half < 2; half++) { /* from the equator to each pole */
			double f = start[b];
			for (size_t j = 0; j < (half ? m - m / 2 : m / 2); j++) {
				size_t k = half ? m / 2 + j : m / 2 - 1 - j, i = b ? n - 1 - k : k;
				double t = M_PI * (k + 0.5) / m;
				if (cross_latitude(p, cz, t, &f))
					return shcap_error(SHCAP_ENUMERIC, "the latitude t = %g does not cross "
					                   "z = 0 near f = %g", t, f);
				theta[i] = t;
				phi[i] = f;
				xyz[3 * i] = shcap_sht_eval(p, x_coef, t, f);
				xyz[3 * i + 1] = shcap_sht_eval(p, x_coef + nc, t, f);
				xyz[3 * i + 2] = 0;
			}
		}
	return 0;
}

/* z(t, f) = 0 along each meridian: Newton with a central-difference slope; for a mesh
 * whose poles lie in the plane, along latitudes instead (profile_latitudes). */
int shcap_export_profile(int p, const double *x_coef, size_t n, double *theta,
                         double *phi, double *xyz)
{
	const size_t nc = shcap_sht_ncoef(p);
	const double *cz = x_coef + 2 * nc, h = 1e-6, tol = 1e-12;
	const double pole_n = shcap_sht_eval(p, cz, 0, 0), pole_s = shcap_sht_eval(p, cz, M_PI, 0);
	const double R = fabs(shcap_sht_eval(p, cz, M_PI / 2, 0)) + fabs(pole_n) + fabs(pole_s);

	/* both poles on (or at a hundredth of the size from) the plane: the latitudes */
	if (fabs(pole_n) < 1e-2 * R && fabs(pole_s) < 1e-2 * R)
		return profile_latitudes(p, x_coef, n, theta, phi, xyz);
	for (size_t i = 0; i < n; i++) {
		double f = 2 * M_PI * i / n, t = M_PI / 2, z = shcap_sht_eval(p, cz, t, f);
		int it;
		for (it = 0; it < 60 && !(fabs(z) < tol); it++) {
			double dz = (shcap_sht_eval(p, cz, t + h, f) - shcap_sht_eval(p, cz, t - h, f)) /
			            (2 * h);
			if (!(fabs(dz) > 0) || !isfinite(dz))
				break;
			t -= z / dz;
			if (!(t > 0 && t < M_PI))
				break;
			z = shcap_sht_eval(p, cz, t, f);
		}
		if (!(fabs(z) < tol))
			return shcap_error(SHCAP_ENUMERIC, "the meridian f = %g does not cross z = 0 "
			                   "near the equator (z = %g at t = %g)", f, z, t);
		theta[i] = t;
		phi[i] = f;
		xyz[3 * i] = shcap_sht_eval(p, x_coef, t, f);
		xyz[3 * i + 1] = shcap_sht_eval(p, x_coef + nc, t, f);
		xyz[3 * i + 2] = z;
	}
	return 0;
}

void shcap_export_input_free(struct shcap_export_input *in)
{
	if (!in)
		return;
	shcap_mesh_free(in->mesh);
	in->mesh = NULL;
}


int shcap_export_input_read(shcap_h5 *run, struct shcap_export_input *in)
{
	int st;

	memset(in, 0, sizeof *in);
	if ((st = shcap_mesh_read(run, &in->mesh)))
		return st;
	if (!shcap_h5_has(run, "/state") || !shcap_h5_has(run, "/state/t") ||
	    !shcap_h5_has(run, "/state/x")) {
		st = shcap_error(SHCAP_EFORMAT, "no /state/t and /state/x: not a run of shcap-step");
		goto fail;
	}
	if ((st = shcap_params_read(run, &in->par)) ||
	    (st = shcap_state_count(run, &in->nt)))
		goto fail;
	if (in->nt == 0) {
		st = shcap_error(SHCAP_EFORMAT, "/state holds no states");
		goto fail;
	}
	in->nbody = in->mesh->nbody; /* >= 1 for every mesh read */
	if ((st = shcap_state_check_bodies(run, "/state/x", in->nt, in->nbody, in->mesh->ncoef)))
		goto fail;
	in->has_u = shcap_h5_has(run, "/state/u");
	if (in->has_u &&
	    (st = shcap_state_check_bodies(run, "/state/u", in->nt, in->nbody, in->mesh->ncoef)))
		goto fail;
	return 0;
fail:
	shcap_export_input_free(in);
	return st;
}

/* Dataset of 32-bit ints (the cells): lib/h5io writes doubles only. */
static int write_ints(shcap_h5 *f, const char *path, int rank, const size_t *dims,
                      const int *data)
{
	hsize_t hd[2];
	hid_t sp = -1, ds = -1;
	int st = 0;

	for (int i = 0; i < rank; i++)
		hd[i] = dims[i];
	sp = H5Screate_simple(rank, hd, NULL);
	if (sp < 0 ||
	    (ds = H5Dcreate2(shcap_h5_id(f), path, H5T_STD_I32LE, sp, H5P_DEFAULT, H5P_DEFAULT,
	                     H5P_DEFAULT)) < 0 ||
	    H5Dwrite(ds, H5T_NATIVE_INT, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
		st = shcap_error(SHCAP_EIO, "cannot write dataset %s", path);
	if (ds >= 0)
		H5Dclose(ds);
	if (sp >= 0)
		H5Sclose(sp);
	return st;
}

/* The shear grid: a few planes of nodes above the wall. */
enum { SHEAR_NX = 11, SHEAR_NY = 4, SHEAR_NZ = 5 };
#define MARGIN 1.0 /* space around the capsule's path on the wall and shear grids, a */

/* Shortest decimal text that reads back as v exactly. */
static void print_exact(FILE *out, double v)
{
	char buf[32];

	for (int prec = 6; prec <= 17; prec++) {
		snprintf(buf, sizeof buf, "%.*g", prec, v);
		if (strtod(buf, NULL) == v)
			break;
	}
	fputs(buf, out);
}

struct exported {
	size_t state;
	double t, gamma;
	/* of the scene (shcap_scene_units): without flow, and for a drop */
	const char *time_units, *velocity_units, *load_units, *tension_units;
};

static void xml_escaped(FILE *out, const char *s)
{
	for (; *s; s++)
		switch (*s) {
		case '&': fputs("&amp;", out); break;
		case '<': fputs("&lt;", out); break;
		case '>': fputs("&gt;", out); break;
		case '"': fputs("&quot;", out); break;
		default: fputc(*s, out);
		}
}

/* <DataItem> naming dataset path of ref, with dims (rank 1..4) */
static void data_item(FILE *out, const char *indent, const char *ref, const char *path,
                      int rank, const size_t *dims, int integer)
{
	fprintf(out, "%s<DataItem Dimensions=\"", indent);
	for (int i = 0; i < rank; i++)
		fprintf(out, "%s%zu", i ? " " : "", dims[i]);
	fprintf(out, "\" NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\">",
	        integer ? "Int" : "Float", integer ? 4 : 8);
	xml_escaped(out, ref);
	fprintf(out, ":%s</DataItem>\n", path);
}

static void attribute(FILE *out, const char *ref, const char *group, const char *name,
                      const char *type, size_t nn, size_t ncomp)
{
	size_t dims[2] = { nn, ncomp };
	char path[128];

	snprintf(path, sizeof path, "%s/%s", group, name);
	fprintf(out, "        <Attribute Name=\"%s\" AttributeType=\"%s\" Center=\"Node\">\n",
	        name, type);
	data_item(out, "          ", ref, path, ncomp > 1 ? 2 : 1, dims, 0);
	fputs("        </Attribute>\n", out);
}

static void write_xdmf(FILE *out, const shcap_export *e, const struct shcap_export_input *in,
                       const struct exported *ex, size_t nex, const char *ref)
{
	const size_t nn = e->nnodes;
	size_t d1[1], d2[2], d4[4];

	fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
	      "<Xdmf Version=\"3.0\">\n"
	      "  <Domain>\n", out);
	/* one temporal collection per body: "capsule" for one (every older export), "body B"
	 * for several, each a block of its own in ParaView */
	for (int b = 0; b < in->nbody; b++) {
		char name[32], sub[32] = "";
		if (in->nbody == 1)
			snprintf(name, sizeof name, "capsule");
		else {
			snprintf(name, sizeof name, "body %d", b + 1);
			snprintf(sub, sizeof sub, "/body_%d", b + 1);
		}
		fprintf(out, "    <Grid Name=\"%s\" GridType=\"Collection\" "
		        "CollectionType=\"Temporal\">\n", name);
		for (size_t i = 0; i < nex; i++) {
			char g[64];
			fprintf(out, "      <Grid Name=\"%s %06zu\" GridType=\"Uniform\">\n"
			        "        <Time Value=\"", name, ex[i].state);
			print_exact(out, ex[i].t);
			fprintf(out, "\"/>\n"
			        "        <Topology TopologyType=\"Mixed\" NumberOfElements=\"%zu\">\n",
			        e->ncells);
			d1[0] = e->ntopo;
			data_item(out, "          ", ref, "/surface/topology", 1, d1, 1);
			fputs("        </Topology>\n"
			      "        <Geometry GeometryType=\"XYZ\">\n", out);
			d2[0] = nn, d2[1] = 3;
			snprintf(g, sizeof g, "/surface/%06zu%s/position", ex[i].state, sub);
			data_item(out, "          ", ref, g, 2, d2, 0);
			fputs("        </Geometry>\n", out);
			snprintf(g, sizeof g, "/surface/%06zu%s", ex[i].state, sub);
			if (in->has_u)
				attribute(out, ref, g, "velocity", "Vector", nn, 3);
			attribute(out, ref, g, "load", "Vector", nn, 3);
			attribute(out, ref, g, "load_normal", "Scalar", nn, 1);
			attribute(out, ref, g, "tension", "Tensor6", nn, 6);
			attribute(out, ref, g, "tension_max", "Scalar", nn, 1);
			attribute(out, ref, g, "tension_min", "Scalar", nn, 1);
			fputs("      </Grid>\n", out);
		}
		fputs("    </Grid>\n", out);
	}
	/* The wall does not move, but ParaView's Xdmf3 reader drops a grid without a time
	 * beside temporal ones: the same rectangle at every time. */
	if (in->par.scene.wall)
		fputs("    <Grid Name=\"wall\" GridType=\"Collection\" CollectionType=\"Temporal\">\n",
		      out);
	for (size_t i = 0; i < nex && in->par.scene.wall; i++) {
		fprintf(out, "      <Grid Name=\"wall %06zu\" GridType=\"Uniform\">\n"
		        "        <Time Value=\"", ex[i].state);
		print_exact(out, ex[i].t);
		fputs("\"/>\n"
		      "        <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"1\">\n",
		      out);
		d2[0] = 1, d2[1] = 4;
		data_item(out, "          ", ref, "/wall/topology", 2, d2, 1);
		fputs("        </Topology>\n"
		      "        <Geometry GeometryType=\"XYZ\">\n", out);
		d2[0] = 4, d2[1] = 3;
		data_item(out, "          ", ref, "/wall/position", 2, d2, 0);
		fputs("        </Geometry>\n"
		      "      </Grid>\n", out);
	}
	if (in->par.scene.wall)
		fputs("    </Grid>\n", out);
	fputs("    <Grid Name=\"shear\" GridType=\"Collection\" CollectionType=\"Temporal\">\n",
	      out);
	for (size_t i = 0; i < nex; i++) {
		char path[64];
		fprintf(out, "      <Grid Name=\"shear %06zu\" GridType=\"Uniform\">\n"
		        "        <Time Value=\"", ex[i].state);
		print_exact(out, ex[i].t);
		fprintf(out, "\"/>\n"
		        "        <Topology TopologyType=\"3DRectMesh\" Dimensions=\"%d %d %d\"/>\n"
		        "        <Geometry GeometryType=\"VXVYVZ\">\n",
		        SHEAR_NZ, SHEAR_NY, SHEAR_NX);
		d1[0] = SHEAR_NX;
		data_item(out, "          ", ref, "/shear/x", 1, d1, 0);
		d1[0] = SHEAR_NY;
		data_item(out, "          ", ref, "/shear/y", 1, d1, 0);
		d1[0] = SHEAR_NZ;
		data_item(out, "          ", ref, "/shear/z", 1, d1, 0);
		fputs("        </Geometry>\n"
		      "        <Attribute Name=\"velocity\" AttributeType=\"Vector\" "
		      "Center=\"Node\">\n", out);
		d4[0] = SHEAR_NZ, d4[1] = SHEAR_NY, d4[2] = SHEAR_NX, d4[3] = 3;
		snprintf(path, sizeof path, "/shear/%06zu/velocity", ex[i].state);
		data_item(out, "          ", ref, path, 4, d4, 0);
		fputs("        </Attribute>\n"
		      "      </Grid>\n", out);
	}
	fputs("    </Grid>\n"
	      "  </Domain>\n"
	      "</Xdmf>\n", out);
}

static int write_state(shcap_h5 *out, const char *g, const shcap_export *e,
                       const struct shcap_export_fields *fl, const struct exported *ex)
{
	const size_t nn = e->nnodes;
	size_t d3[2] = { nn, 3 }, d6[2] = { nn, 6 }, d1[1] = { nn };
	char path[128];
	int st = 0;

#define W(name, rank, dims, data, units)                                         \
	if (!st) {                                                                 \
		snprintf(path, sizeof path, "%s/%s", g, name);                         \
		st = shcap_h5_write_doubles(out, path, rank, dims, data, units);       \
	}
	W("position", 2, d3, fl->position, SHCAP_U_LENGTH);
	if (fl->velocity)
		W("velocity", 2, d3, fl->velocity, ex->velocity_units);
	W("load", 2, d3, fl->load, ex->load_units);
	W("load_normal", 1, d1, fl->load_normal, ex->load_units);
	W("tension", 2, d6, fl->tension, ex->tension_units);
	W("tension_max", 1, d1, fl->tension_max, ex->tension_units);
	W("tension_min", 1, d1, fl->tension_min, ex->tension_units);
#undef W
	if (!st)
		st = shcap_h5_set_double(out, g, "t", ex->t, ex->time_units);
	if (!st)
		st = shcap_h5_set_double(out, g, "gamma", ex->gamma, SHCAP_U_NONE);
	if (!st)
		st = shcap_h5_set_int(out, g, "state", (long)ex->state, NULL);
	return st;
}

/* /wall (a rectangle on y = 0 under the capsule's path) and /shear (the grid and the
 * background velocity gamma(t) y e_x at each exported time). */
static int write_flow(shcap_h5 *out, const struct shcap_export_input *in,
                      const struct exported *ex, size_t nex, double box[2][3])
{
	double x[SHEAR_NX], y[SHEAR_NY], z[SHEAR_NZ];
	double *v = malloc((size_t)SHEAR_NX * SHEAR_NY * SHEAR_NZ * 3 * sizeof *v);
	size_t d1[1], d4[4] = { SHEAR_NZ, SHEAR_NY, SHEAR_NX, 3 };
	int st = 0;

	if (!v)
		return shcap_error(SHCAP_ENOMEM, "no memory for the shear grid");
	for (int i = 0; i < SHEAR_NX; i++)
		x[i] = box[0][0] + (box[1][0] - box[0][0]) * i / (SHEAR_NX - 1);
	for (int i = 0; i < SHEAR_NY; i++)
		y[i] = box[0][1] + (box[1][1] - box[0][1]) * i / (SHEAR_NY - 1);
	for (int i = 0; i < SHEAR_NZ; i++)
		z[i] = box[0][2] + (box[1][2] - box[0][2]) * i / (SHEAR_NZ - 1);
	if (in->par.scene.wall) {
		/* (x0,z0) -> (x0,z1) -> (x1,z1) -> (x1,z0): normal +y, into the fluid */
		const double w[4][3] = { { box[0][0], 0, box[0][2] }, { box[0][0], 0, box[1][2] },
		                         { box[1][0], 0, box[1][2] }, { box[1][0], 0, box[0][2] } };
		const int quad[4] = { 0, 1, 2, 3 };
		size_t d2[2] = { 4, 3 }, dq[2] = { 1, 4 };
		if (!(st = shcap_h5_write_doubles(out, "/wall/position", 2, d2, &w[0][0],
		                                  SHCAP_U_LENGTH)))
			st = write_ints(out, "/wall/topology", 2, dq, quad);
	}
	d1[0] = SHEAR_NX;
	if (!st)
		st = shcap_h5_write_doubles(out, "/shear/x", 1, d1, x, SHCAP_U_LENGTH);
	d1[0] = SHEAR_NY;
	if (!st)
		st = shcap_h5_write_doubles(out, "/shear/y", 1, d1, y, SHCAP_U_LENGTH);
	d1[0] = SHEAR_NZ;
	if (!st)
		st = shcap_h5_write_doubles(out, "/shear/z", 1, d1, z, SHCAP_U_LENGTH);
	for (size_t i = 0; i < nex && !st; i++) {
		char path[64];
		size_t m = 0;
		for (int kz = 0; kz < SHEAR_NZ; kz++)
			for (int ky = 0; ky < SHEAR_NY; ky++)
				for (int kx = 0; kx < SHEAR_NX; kx++, m += 3) {
					v[m] = ex[i].gamma * y[ky];
					v[m + 1] = v[m + 2] = 0;
				}
		snprintf(path, sizeof path, "/shear/%06zu/velocity", ex[i].state);
		st = shcap_h5_write_doubles(out, path, 4, d4, v, ex[i].velocity_units);
		if (!st)
			st = shcap_h5_set_double(out, path, "t", ex[i].t, ex[i].time_units);
	}
	free(v);
	return st;
}

/* The handles of the nb bodies, each with its reference and the scene's bending. */
static int alloc_bodies(const struct shcap_export_input *in, shcap_export **e)
{
	const shcap_mesh *m = in->mesh;

	for (int b = 0; b < in->nbody; b++) {
		if (!(e[b] = shcap_export_alloc_body(m, b, in->par.scene.law, in->par.scene.skalak_c)))
			return SHCAP_ENOMEM;
		/* the load exported is the whole of it: the membrane's and the bending load */
		if (in->par.scene.kb > 0 &&
		    !(e[b]->bend = shcap_bending_alloc(m->p, m->q, in->par.scene.kb, in->par.scene.c0)))
			return SHCAP_ENOMEM;
	}
	return 0;
}

int shcap_export_write(shcap_h5 *run, const struct shcap_export_input *in, size_t every,
                       shcap_h5 *out, const char *ref, FILE *xmf,
                       struct shcap_export_report *report)
{
	const shcap_mesh *m = in->mesh;
	const int nb = in->nbody;
	const size_t nc = 3 * m->ncoef;
	const size_t nex = every ? (in->nt + every - 1) / every : 0;
	shcap_export **e = calloc((size_t)nb, sizeof *e);
	struct exported *ex = malloc((nex ? nex : 1) * sizeof *ex);
	double *x = malloc(2 * nc * nb * sizeof *x), *u = x ? x + nc * nb : NULL;
	double lo[3] = { INFINITY, INFINITY, INFINITY }, hi[3] = { -INFINITY, -INFINITY, -INFINITY };
	size_t len, dims[1];
	const int *topo;
	int st = 0;

	memset(report, 0, sizeof *report);
	if (every == 0) {
		st = shcap_error(SHCAP_EINVAL, "every must be at least 1");
		goto done;
	}
	if (!e || !ex || !x) {
		st = shcap_error(SHCAP_ENOMEM, "no memory for the export");
		goto done;
	}
	if ((st = alloc_bodies(in, e)))
		goto done;
	if ((st = shcap_h5_copy(run, "/mesh", out)) || (st = shcap_h5_copy(run, "/scene", out)) ||
	    (st = shcap_h5_mkgroup(out, "/surface")))
		goto done;
	topo = shcap_export_topology(e[0], &len);
	dims[0] = len;
	if ((st = write_ints(out, "/surface/topology", 1, dims, topo)) ||
	    (st = shcap_h5_set_int(out, "/surface", "degree", m->p, NULL)) ||
	    (st = shcap_h5_set_int(out, "/surface", "fine_degree", m->q, NULL)) ||
	    (st = shcap_h5_set_int(out, "/surface", "nnodes", (long)e[0]->nnodes, NULL)) ||
	    (st = shcap_h5_set_int(out, "/surface", "ncells", (long)e[0]->ncells, NULL)) ||
	    (st = shcap_h5_set_int(out, "/surface", "exported", (long)nex, NULL)) ||
	    (st = shcap_h5_set_int(out, "/surface", "every", (long)every, NULL)) ||
	    (nb > 1 && (st = shcap_h5_set_int(out, "/surface", "bodies", nb, NULL))))
		goto done;
	for (size_t k = 0; k < nex; k++) {
		ex[k].state = k * every;
		/* a state of several bodies read as one of nb ncoef coefficients a row */
		if ((st = shcap_state_read(run, nb * m->ncoef, ex[k].state, &ex[k].t, x,
		                           in->has_u ? u : NULL, NULL)))
			goto done;
		ex[k].gamma = shcap_scene_shear(&in->par.scene, ex[k].t);
		ex[k].time_units = shcap_scene_units(&in->par.scene, SHCAP_U_TIME);
		ex[k].velocity_units = shcap_scene_units(&in->par.scene, SHCAP_U_VELOCITY);
		ex[k].load_units = shcap_scene_units(&in->par.scene, SHCAP_U_LOAD);
		ex[k].tension_units = shcap_scene_units(&in->par.scene, SHCAP_U_TENSION);
		for (int b = 0; b < nb; b++) {
			struct shcap_export_fields fl;
			char g[64], body[32] = "";
			if (nb > 1)
				snprintf(body, sizeof body, ", body %d", b + 1);
			if ((st = shcap_export_eval(e[b], x + b * nc, in->has_u ? u + b * nc : NULL,
			                            &fl))) {
				st = shcap_error(st, "state %zu (t = %g%s): %s", ex[k].state, ex[k].t, body,
				                 shcap_errmsg());
				goto done;
			}
			for (size_t i = 0; i < e[b]->nnodes; i++)
				for (int c = 0; c < 3; c++) {
					double v = fl.position[3 * i + c];
					lo[c] = v < lo[c] ? v : lo[c];
					hi[c] = v > hi[c] ? v : hi[c];
				}
			if (nb > 1)
				snprintf(g, sizeof g, "/surface/%06zu/body_%d", ex[k].state, b + 1);
			else
				snprintf(g, sizeof g, "/surface/%06zu", ex[k].state);
			if ((st = write_state(out, g, e[b], &fl, &ex[k])))
				goto done;
		}
	}
	for (int c = 0; c < 3; c++) {
		report->box[0][c] = lo[c] - MARGIN;
		report->box[1][c] = hi[c] + MARGIN;
	}
	if (in->par.scene.wall)
		report->box[0][1] = 0;
	if ((st = write_flow(out, in, ex, nex, report->box)))
		goto done;
	write_xdmf(xmf, e[0], in, ex, nex, ref);
	if (fflush(xmf) != 0 || ferror(xmf)) {
		st = shcap_error(SHCAP_EIO, "cannot write the XDMF text: %s", strerror(errno));
		goto done;
	}
	report->exported = nex;
	report->t_first = ex[0].t;
	report->t_last = ex[nex - 1].t;
done:
	for (int b = 0; e && b < nb; b++)
		shcap_export_free(e[b]);
	free(e);
	free(ex);
	free(x);
	return st;
}

int shcap_export_commit_text(const char *path, const char *text, size_t len)
{
	size_t n = strlen(path) + sizeof SHCAP_H5_SUFFIX;
	char *tmp = malloc(n);
	int fd, st = 0;

	if (!tmp)
		return shcap_error(SHCAP_ENOMEM, "no memory for a file name");
	snprintf(tmp, n, "%s%s", path, SHCAP_H5_SUFFIX);
	if ((fd = open(tmp, O_WRONLY | O_CREAT | O_TRUNC, 0666)) < 0) {
		st = shcap_error(SHCAP_EIO, "cannot create %s: %s", tmp, strerror(errno));
		free(tmp);
		return st;
	}
	while (len > 0) {
		ssize_t w = write(fd, text, len);
		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0) {
			st = shcap_error(SHCAP_EIO, "cannot write %s: %s", tmp,
			                 w < 0 ? strerror(errno) : "short write");
			break;
		}
		text += w;
		len -= (size_t)w;
	}
	if (!st && fsync(fd) != 0)
		st = shcap_error(SHCAP_EIO, "cannot sync %s: %s", tmp, strerror(errno));
	if (close(fd) != 0 && !st)
		st = shcap_error(SHCAP_EIO, "cannot close %s: %s", tmp, strerror(errno));
	if (!st && rename(tmp, path) != 0)
		st = shcap_error(SHCAP_EIO, "cannot rename %s to %s: %s", tmp, path,
		                 strerror(errno));
	if (st)
		unlink(tmp);
	free(tmp);
	return st;
}
