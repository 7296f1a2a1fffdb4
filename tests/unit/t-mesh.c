/* The capsule mesh: a sphere and an ellipsoid have only degree-0 and degree-1
 * coefficients, with the closed-form values of mesh.h to 1e-14; the expansion lands on
 * the analytic surface off the grid; /mesh reads back exactly what was written, and every
 * inconsistency in a stored /mesh is refused with a message naming it. */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <hdf5.h>

#include "h5io.h"
#include "mesh.h"
#include "moments.h"
#include "sht.h"
#include "status.h"
#include "tap.h"

static char dir[64];

static int has_msg(const char *want)
{
	int r = strstr(shcap_errmsg(), want) != NULL;
	if (!r)
		printf("#   message '%s', expected to contain '%s'\n", shcap_errmsg(), want);
	return r;
}

/* Largest |coefficient| of component c of coef outside the expected nonzero ones. */
static double others(const shcap_mesh *m, const double *coef, int c, const int *idx,
                     int nidx)
{
	double big = 0;
	size_t i;
	int k, skip;

	for (i = 0; i < m->ncoef; i++) {
		for (skip = 0, k = 0; k < nidx; k++)
			skip |= (int)i == idx[k];
		if (!skip && fabs(coef[c * m->ncoef + i]) > big)
			big = fabs(coef[c * m->ncoef + i]);
	}
	return big;
}

/* Rounding of a degree-p evaluation of coordinates up to H + max a: 32 ulp of that
 * (natively ~10 ulp; under valgrind's emulated CPU libm rounds differently). */
static double surface_tol(const double a[3], double H)
{
	return 32 * DBL_EPSILON * (H + fmax(a[0], fmax(a[1], a[2])));
}

/* Coefficients of the ellipsoid about (0, H, 0) with local semi-axes a (x', y', z'), pole
 * z' on world axis k, x' on k+1, y' on k+2 (mesh.h): Y_11 = c sin t cos f,
 * Y_1-1 = c sin t sin f, Y_10 = c cos t with c = sqrt(3/(4 pi)), Y_00 = 1/sqrt(4 pi). */
static void check_local(const shcap_mesh *m, const double *coef, const double a[3], int k,
                        double H, const char *what)
{
	static const char name[] = "xyz";
	const double c = sqrt(4 * M_PI / 3), c0 = sqrt(4 * M_PI);
	const int i11 = shcap_sht_index(1, 1), i1m = shcap_sht_index(1, -1),
	          i10 = shcap_sht_index(1, 0), i00 = shcap_sht_index(0, 0);
	int comp[3] = { (k + 1) % 3, (k + 2) % 3, k }, idx[3] = { i11, i1m, i10 }, l;
	/* analysis rounds like a synthesis of the coordinates: 7e-15 at H = 2.5 */
	double tol = surface_tol(a, H);

	for (l = 0; l < 3; l++) {
		int want[2] = { idx[l], i00 }, nw = comp[l] == 1 ? 2 : 1;
		const double *x = coef + comp[l] * m->ncoef;
		ok_rel(x[idx[l]], a[l] * c, 1e-14, "%s: %c coefficient of Y_1,%d = %g sqrt(4 pi/3)",
		       what, name[comp[l]], l == 0 ? 1 : l == 1 ? -1 : 0, a[l]);
		if (comp[l] == 1)
			ok_rel(x[i00], H * c0, 1e-14, "%s: y coefficient of Y_0,0 = H sqrt(4 pi)",
			       what);
		ok_abs(others(m, coef, comp[l], want, nw), 0, tol,
		       "%s: every other %c coefficient is 0", what, name[comp[l]]);
	}
}

/* The ellipsoid with semi-axes a along x, y, z, pole along z (the older layout). */
static void check_ellipsoid(const shcap_mesh *m, const double *coef, const double a[3],
                            double H, const char *what)
{
	check_local(m, coef, a, 2, H, what);
}

/* Off the grid the expansion is the analytic surface: max distance over random points. */
static double surface_error(const shcap_mesh *m, const double a[3], double H)
{
	double err = 0;
	int i;

	srand(7);
	for (i = 0; i < 50; i++) {
		double t = M_PI * rand() / RAND_MAX, f = 2 * M_PI * rand() / RAND_MAX;
		double want[3] = { a[0] * sin(t) * cos(f), H + a[1] * sin(t) * sin(f),
		                   a[2] * cos(t) };
		int c;
		for (c = 0; c < 3; c++) {
			double got = shcap_sht_eval(m->p, m->x0 + c * m->ncoef, t, f);
			err = fmax(err, fabs(got - want[c]));
		}
	}
	return err;
}

static void test_sphere(void)
{
	struct shcap_mesh_spec s;
	shcap_mesh *m;
	shcap_sht *fine;
	double r[3] = { 1, 1, 1 };
	int st, j, same;

	shcap_mesh_spec_default(&s);
	ok(s.p == 16 && s.u == 2 && s.radius == 1 && s.height == 2 &&
	   s.shape == SHCAP_MESH_SPHERE && s.reference == SHCAP_MESH_REF_SPHERE,
	   "defaults: p 16, u 2, radius 1, height 2, sphere, reference sphere");
	st = shcap_mesh_build(&s, &m);
	ok(!st, "build the default mesh");
	if (st)
		return;
	ok(m->p == 16 && m->u == 2 && m->q == 32 && m->nlat == 17 && m->nlon == 34 &&
	   m->nlat_fine == 33 && m->nlon_fine == 66 && m->ncoef == 289,
	   "sizes: q 32, grid 17x34, fine grid 33x66, 289 coefficients");
	check_ellipsoid(m, m->x0, r, 2, "unit sphere at H = 2");
	ok(!memcmp(m->x0, m->ref, 3 * m->ncoef * sizeof *m->x0),
	   "a sphere's reference is its initial shape");
	ok_abs(surface_error(m, r, 2), 0, surface_tol(r, 2),
	       "expansion lies on the sphere off the grid (32 ulp of the largest coordinate)");

	/* fine-grid nodes are those a transform of degree q would use */
	fine = shcap_sht_alloc(m->q);
	same = fine != NULL;
	for (j = 0; same && j < m->nlat_fine; j++)
		same = m->cos_theta_fine[j] == shcap_sht_cos_theta(fine)[j] &&
		       m->weights_fine[j] == shcap_sht_weights(fine)[j];
	ok(same, "fine nodes and weights equal lib/sht's of degree %d", m->q);
	shcap_sht_free(fine);
	shcap_mesh_free(m);

	s.p = 5, s.radius = 0.5, s.height = 0.75;
	if (!shcap_mesh_build(&s, &m)) {
		double h[3] = { 0.5, 0.5, 0.5 };
		check_ellipsoid(m, m->x0, h, 0.75, "p = 5, radius 0.5 at H = 0.75");
		shcap_mesh_free(m);
	} else {
		ok(0, "build p = 5: %s", shcap_errmsg());
	}
}

static void test_ellipsoid(void)
{
	struct shcap_mesh_spec s;
	double a[3] = { 1.25, 0.8, 1.1 }, r[3] = { 0.9, 0.9, 0.9 };
	shcap_mesh *m;

	shcap_mesh_spec_default(&s);
	s.p = 12, s.u = 3, s.height = 3, s.radius = 0.9;
	ok(!shcap_mesh_parse_shape("ellipsoid:1.25,0.8,1.1", &s) &&
	   s.shape == SHCAP_MESH_ELLIPSOID && s.axes[0] == 1.25 && s.axes[1] == 0.8 &&
	   s.axes[2] == 1.1, "parse ellipsoid:1.25,0.8,1.1");
	if (shcap_mesh_build(&s, &m)) {
		ok(0, "build the ellipsoid: %s", shcap_errmsg());
		return;
	}
	check_ellipsoid(m, m->x0, a, 3, "ellipsoid 1.25,0.8,1.1 at H = 3");
	check_ellipsoid(m, m->ref, r, 3, "its reference sphere of radius 0.9");
	ok_abs(surface_error(m, a, 3), 0, surface_tol(a, 3),
	       "expansion lies on the ellipsoid off the grid (32 ulp of the largest coordinate)");
	shcap_mesh_free(m);

	ok(!shcap_mesh_parse_reference("initial", &s) && s.reference == SHCAP_MESH_REF_INITIAL,
	   "parse --reference initial");
	if (shcap_mesh_build(&s, &m)) {
		ok(0, "build: %s", shcap_errmsg());
		return;
	}
	ok(!memcmp(m->x0, m->ref, 3 * m->ncoef * sizeof *m->x0),
	   "reference initial: reference = initial ellipsoid");
	shcap_mesh_free(m);

	/* the pole on x: the same ellipsoid, labelled from x (local y', z' on z, x) */
	s.reference = SHCAP_MESH_REF_SPHERE;
	shcap_mesh_parse_axis("x", &s);
	if (shcap_mesh_build(&s, &m)) {
		ok(0, "build: %s", shcap_errmsg());
		return;
	}
	{
		double local[3] = { a[1], a[2], a[0] };
		check_local(m, m->x0, local, 0, 3, "ellipsoid 1.25,0.8,1.1, axis x");
		check_ellipsoid(m, m->ref, r, 3, "axis x: its reference sphere, pole still on z");
	}
	shcap_mesh_free(m);
}

/* The spec a mesh was built from. */
static void spec_of_mesh(const shcap_mesh *m, struct shcap_mesh_spec *s)
{
	shcap_mesh_spec_default(s);
	s->p = m->p, s->u = m->u, s->radius = m->radius, s->height = m->height;
	s->shape = m->shape, s->axis = m->axis, s->reference = m->reference;
	memcpy(s->axes, m->axes, sizeof s->axes);
	memcpy(s->ref_axes, m->ref_axes, sizeof s->ref_axes);
}

/* ---- the red cell ---- */

/* Evans & Fung (1972), written here again so that the mesh is checked against the
 * paper's numbers rather than against its own constants. */
static const double ef_c0 = 0.2072, ef_c1 = 2.0026, ef_c2 = -1.1228;

/* Half thickness z(r) of the Evans-Fung disk of radius R0: the paper's formula. */
static double ef_z(double r, double r0)
{
	double rho2 = (r / r0) * (r / r0);
	return 0.5 * r0 * sqrt(fmax(0, 1 - rho2)) * (ef_c0 + ef_c1 * rho2 + ef_c2 * rho2 * rho2);
}

/* The profile as a curve in t: r = R0 sin t, z = (R0/2) cos t (c0 + c1 s^2 + c2 s^4)
 * and their t-derivatives. */
static void ef_curve(double t, double r0, double *r, double *z, double *dr, double *dz)
{
	double s = sin(t), c = cos(t), s2 = s * s, f = ef_c0 + ef_c1 * s2 + ef_c2 * s2 * s2;
	double df = (2 * ef_c1 + 4 * ef_c2 * s2) * s * c; /* d f / d t */

	*r = r0 * s, *dr = r0 * c;
	*z = 0.5 * r0 * c * f, *dz = 0.5 * r0 * (-s * f + c * df);
}

static double vol_disk(double r, void *par)   /* V = 2 int 2 pi r z(r) dr */
{
	double r0 = *(double *)par;
	return 4 * M_PI * r * ef_z(r, r0);
}
static double vol_curve(double t, void *par)  /* V = -pi int r^2 z_t dt */
{
	double r, z, dr, dz;
	ef_curve(t, *(double *)par, &r, &z, &dr, &dz);
	return -M_PI * r * r * dz;
}
static double area_curve(double t, void *par) /* A = 2 pi int r |(r_t, z_t)| dt */
{
	double r, z, dr, dz;
	ef_curve(t, *(double *)par, &r, &z, &dr, &dz);
	return 2 * M_PI * r * hypot(dr, dz);
}

/* Adaptive Gauss-Kronrod (61 points) of fn over [lo, hi] to 1e-13 relative. */
static double quad(double (*fn)(double, void *), double r0, double lo, double hi)
{
	gsl_integration_workspace *w = gsl_integration_workspace_alloc(200);
	gsl_function F = { fn, &r0 };
	double v = NAN, err;

	if (w && gsl_integration_qag(&F, lo, hi, 0, 1e-13, 200, GSL_INTEG_GAUSS61, w, &v, &err))
		v = NAN;
	gsl_integration_workspace_free(w);
	return v;
}

/* Volume and area of coefficients x (degree p) by shcap's own spectral quadrature on the
 * fine grid of degree q (lib/moments). */
static int measure(int p, int q, const double *x, double *vol, double *area)
{
	shcap_moments_workspace *w = shcap_moments_alloc(p, q);
	struct shcap_moments mo;
	int st = w ? shcap_moments_eval(w, 0, 1, 1, x, NULL, NULL, &mo) : SHCAP_ENOMEM;

	*vol = st ? NAN : mo.volume;
	*area = st ? NAN : mo.area;
	shcap_moments_free(w);
	return st;
}

static double reduced_volume(double v, double a)
{
	return 6 * sqrt(M_PI) * v / pow(a, 1.5);
}

/* Build an rbc of degree p on axis k (radius r, height H) and the given reference. */
static shcap_mesh *rbc(int p, int k, double r, double H, const char *ref)
{
	struct shcap_mesh_spec s;
	shcap_mesh *m;

	shcap_mesh_spec_default(&s);
	s.p = p, s.radius = r, s.height = H;
	if (shcap_mesh_parse_shape("rbc", &s) ||
	    (k >= 0 && shcap_mesh_parse_axis((char[]){ "xyz"[k], 0 }, &s)) ||
	    shcap_mesh_parse_reference(ref, &s) || shcap_mesh_build(&s, &m)) {
		printf("# rbc p %d axis %d: %s\n", p, k, shcap_errmsg());
		return NULL;
	}
	return m;
}

/* Largest distance, over random labels, between the expansion and the formula carried
 * to the world: local (R0 sin t cos f, R0 sin t sin f, z(t)), z' on axis k. */
static double rbc_surface_error(const shcap_mesh *m, double r0, int k)
{
	double err = 0;
	int i, c;

	srand(11);
	for (i = 0; i < 200; i++) {
		double t = M_PI * rand() / RAND_MAX, f = 2 * M_PI * rand() / RAND_MAX, r, z, dr, dz;
		double want[3];
		ef_curve(t, r0, &r, &z, &dr, &dz);
		want[(k + 1) % 3] = r * cos(f);
		want[(k + 2) % 3] = r * sin(f);
		want[k] = z;
		want[1] += m->height;
		for (c = 0; c < 3; c++)
			err = fmax(err, fabs(shcap_sht_eval(m->p, m->x0 + c * m->ncoef, t, f) -
			                     want[c]));
	}
	return err;
}

/* Half extents of the surface about its centre (0, H, 0) along x, y, z and its lowest y,
 * sampled on a 721 x 72 grid of labels that holds the equator and the meridians f =
 * 0, pi/2, pi, 3 pi/2 (where the rim's extremes are). */
static void sampled_extents(const shcap_mesh *m, double ext[3], double *low)
{
	int i, j, c;

	ext[0] = ext[1] = ext[2] = 0;
	*low = INFINITY;
	for (i = 0; i <= 720; i++)
		for (j = 0; j < 72; j++) {
			double t = M_PI * i / 720, f = 2 * M_PI * j / 72, x[3];
			for (c = 0; c < 3; c++)
				x[c] = shcap_sht_eval(m->p, m->x0 + c * m->ncoef, t, f);
			x[1] -= m->height;
			for (c = 0; c < 3; c++)
				ext[c] = fmax(ext[c], fabs(x[c]));
			*low = fmin(*low, m->height + x[1]);
		}
}

/* Largest |coefficient| of degree n > nmax over the three components. */
static double above_degree(const shcap_mesh *m, const double *coef, int nmax)
{
	double big = 0;
	int c;

	for (c = 0; c < 3; c++)
		for (size_t i = shcap_sht_ncoef(nmax); i < m->ncoef; i++)
			big = fmax(big, fabs(coef[c * m->ncoef + i]));
	return big;
}

static void test_rbc(void)
{
	const double r = 1.3, H = 2.5, r0 = shcap_mesh_rbc_radius(r);
	const double v_sphere = 4 * M_PI * r * r * r / 3;
	double v_formula, v_curve, a_formula, vol, area, v12 = NAN, a12 = NAN;
	shcap_mesh *m, *m5;
	int k;

	/* the formula, integrated independently of the mesh, both ways */
	v_formula = quad(vol_disk, r0, 0, r0);
	v_curve = quad(vol_curve, r0, 0, M_PI);
	a_formula = quad(area_curve, r0, 0, M_PI);
	/* the closed form of R0 is exact; qag reaches 2e-16 here */
	ok_rel(v_formula, v_sphere, 1e-14, "rbc: R0 = %.6f r makes the Evans-Fung volume (GSL "
	       "quadrature in r) that of the sphere of radius r", r0 / r);
	ok_rel(v_curve, v_formula, 1e-14, "rbc: the profile in t has the volume of the formula "
	       "in r (GSL quadrature both)");
	/* the paper's R0 = 3.91 um and the human cell's a = 2.82 um carry three digits */
	ok_rel(r0 / r, 3.91 / 2.82, 1e-3, "rbc: R0/r = Evans-Fung's R0 = 3.91 um over the human "
	       "cell's volume-equivalent radius 2.82 um (0.1%%)");
	printf("# Evans-Fung shape: reduced volume %.6f, area %.6f x the sphere's\n",
	       reduced_volume(v_formula, a_formula), a_formula / (4 * M_PI * r * r));
	ok_abs(reduced_volume(v_formula, a_formula), 0.64, 0.01, "rbc: reduced volume of the "
	       "formula 6 sqrt(pi) V / A^1.5 is the published ~0.64 (+-0.01)");

	if (!(m = rbc(12, -1, r, H, "sphere")))
		return ok(0, "build the rbc"), (void)0;
	ok(m->axis == 1 && m->shape == SHCAP_MESH_RBC, "rbc: default axis y");
	/* analysis is exact for p >= 5: rounding of the coordinates only */
	ok_abs(rbc_surface_error(m, r0, 1), 0, 32 * DBL_EPSILON * (H + r0), "rbc p = 12: the "
	       "expansion lies on the Evans-Fung surface off the grid (32 ulp of H + R0)");
	if (!measure(m->p, m->q, m->x0, &vol, &area)) {
		v12 = vol, a12 = area;
		/* q = 2p integrates the volume exactly: round-off ~1e-16 */
		ok_rel(vol, v_sphere, 1e-13, "rbc p = 12: spectral volume = 4 pi r^3/3");
		/* the area converges spectrally in q: 8e-10 at q = 24 */
		ok_rel(area, a_formula, 4e-9, "rbc p = 12, q = 24: spectral area = GSL quadrature "
		       "of the formula");
		ok_rel(reduced_volume(vol, area), reduced_volume(v_formula, a_formula), 5e-9,
		       "rbc p = 12: reduced volume of the mesh = that of the formula");
	} else {
		ok(0, "moments of the rbc: %s", shcap_errmsg());
	}
	{
		double s[3] = { r, r, r };
		check_ellipsoid(m, m->ref, s, H, "rbc: its reference sphere (pole along z)");
	}

	/* exactness: a polynomial of degree 5 in cos t */
	if ((m5 = rbc(5, -1, r, H, "sphere"))) {
		double diff = 0;
		int c;
		for (c = 0; c < 3; c++)
			for (size_t i = 0; i < m5->ncoef; i++)
				diff = fmax(diff, fabs(m5->x0[c * m5->ncoef + i] -
				                       m->x0[c * m->ncoef + i]));
		ok_abs(above_degree(m, m->x0, 5), 0, 1e-14, "rbc p = 12: every coefficient of "
		       "degree > 5 is 0 (round-off)");
		ok_abs(diff, 0, 1e-14, "rbc: the coefficients at p = 5 are those of p = 12");
		ok(above_degree(m, m->x0, 4) > 1e-3, "rbc: and it does have degree 5 (a "
		   "degree-5 coefficient is not small)");
		if (!measure(m5->p, m5->q, m5->x0, &vol, &area))
			ok_rel(vol, v_sphere, 1e-13, "rbc p = 5: spectral volume = 4 pi r^3/3");
		shcap_mesh_free(m5);
	} else {
		ok(0, "build the rbc at p = 5");
	}
	shcap_mesh_free(m);

	/* every axis: the same shape, turned by a proper rotation, thin along the axis */
	for (k = 0; k < 3; k++) {
		struct shcap_mesh_spec s;
		double ext[3], low, want[3] = { r0, r0, r0 };
		if (!(m = rbc(12, k, r, H, "sphere"))) {
			ok(0, "build the rbc on axis %c", "xyz"[k]);
			continue;
		}
		want[k] = r0 * shcap_mesh_rbc_half_thickness();
		ok_abs(rbc_surface_error(m, r0, k), 0, 32 * DBL_EPSILON * (H + r0), "rbc axis %c: "
		       "on the Evans-Fung surface with z' along %c", "xyz"[k], "xyz"[k]);
		if (!measure(m->p, m->q, m->x0, &vol, &area)) {
			/* positive: the orientation of the unit sphere is kept */
			ok(vol > 0, "rbc axis %c: positive volume %g (outward orientation)",
			   "xyz"[k], vol);
			ok_rel(vol, v12, 1e-13, "rbc axis %c: volume as on axis y", "xyz"[k]);
			ok_rel(area, a12, 1e-13, "rbc axis %c: area as on axis y", "xyz"[k]);
		}
		sampled_extents(m, ext, &low);
		/* the rim lies on the sampled labels; the thickest ring (t = asin 0.7), off them,
		 * is missed by 1.6e-6 at this spacing */
		ok(ext[k] < 0.5 * ext[(k + 1) % 3] && ext[k] < 0.5 * ext[(k + 2) % 3],
		   "rbc axis %c: thin along %c (%.4f against %.4f, %.4f)", "xyz"[k], "xyz"[k],
		   ext[k], ext[(k + 1) % 3], ext[(k + 2) % 3]);
		for (int c = 0; c < 3; c++)
			ok_abs(ext[c], want[c], 5e-6, "rbc axis %c: half extent along %c = %s",
			       "xyz"[k], "xyz"[c], c == k ? "R0 h_max" : "R0");
		spec_of_mesh(m, &s);
		ok_abs(shcap_mesh_lowest(&s), low, 5e-6, "rbc axis %c: the wall check's lowest "
		       "point is the surface's", "xyz"[k]);
		shcap_mesh_free(m);
	}
}

/* The stress-free spheroid: local semi-axes (A, A, C) on the shape's axis, volume
 * 4 pi A^2 C / 3; with the rbc or a sphere, and the initial reference of the rbc. */
static void test_spheroid(void)
{
	const double A = 1.2, C = 0.7, H = 2.5;
	struct shcap_mesh_spec s;
	shcap_mesh *m;
	double vol, area, a[3] = { A, A, C };
	int k;

	shcap_mesh_spec_default(&s);
	ok(!shcap_mesh_parse_reference("spheroid:1.2,0.7", &s) &&
	   s.reference == SHCAP_MESH_REF_SPHEROID && s.ref_axes[0] == 1.2 && s.ref_axes[1] == 0.7,
	   "parse spheroid:1.2,0.7");
	for (k = 0; k < 3; k++) {
		char what[64];
		if (!(m = rbc(8, k, 1, H, "spheroid:1.2,0.7")))
			continue;
		snprintf(what, sizeof what, "rbc axis %c: reference spheroid", "xyz"[k]);
		check_local(m, m->ref, a, k, H, what);
		if (!measure(m->p, m->q, m->ref, &vol, &area))
			ok_rel(vol, 4 * M_PI * A * A * C / 3, 1e-13, "%s: volume 4 pi A^2 C/3", what);
		shcap_mesh_free(m);
	}
	shcap_mesh_spec_default(&s);
	shcap_mesh_parse_reference("spheroid:0.8,1.25", &s);
	if (!shcap_mesh_build(&s, &m)) {
		double b[3] = { 0.8, 0.8, 1.25 }, r[3] = { 1, 1, 1 };
		check_ellipsoid(m, m->x0, r, 2, "sphere with a prolate reference: the sphere");
		check_ellipsoid(m, m->ref, b, 2, "sphere with a prolate reference: spheroid on z");
		shcap_mesh_free(m);
	}
	if ((m = rbc(6, 1, 1, H, "initial"))) {
		ok(!memcmp(m->x0, m->ref, 3 * m->ncoef * sizeof *m->x0),
		   "rbc with reference initial: reference = the biconcave shape");
		shcap_mesh_free(m);
	}
}

static void test_check(void)
{
	static const char *bad_shapes[] = { "cube", "ellipsoid:1,2", "ellipsoid:1,2,3,4",
		"ellipsoid:1,-2,3", "ellipsoid:1,2,3x", "ellipsoid:1,nan,3", "ellipsoid:",
		"ellipsoid:0,1,1", "sphere:1", "" };
	struct shcap_mesh_spec s, d;
	size_t i;
	int st;

	for (i = 0; i < sizeof bad_shapes / sizeof *bad_shapes; i++) {
		st = shcap_mesh_parse_shape(bad_shapes[i], &s);
		ok(st == SHCAP_EINVAL && has_msg("expected sphere or ellipsoid:A,B,C"),
		   "shape '%s' refused", bad_shapes[i]);
	}
	ok(shcap_mesh_parse_reference("sphere ", &s) == SHCAP_EINVAL, "reference 'sphere ' refused");
	{
		static const char *bad_refs[] = { "spheroid:0,1", "spheroid:1", "spheroid:1,2,3",
			"spheroid:-1,1", "spheroid:1,nan", "spheroid:", "spheroid", "ellipsoid" };
		static const char *bad_axes[] = { "w", "", "xy", "X", "1" };
		for (i = 0; i < sizeof bad_refs / sizeof *bad_refs; i++) {
			st = shcap_mesh_parse_reference(bad_refs[i], &s);
			ok(st == SHCAP_EINVAL && has_msg("expected sphere or initial or spheroid:A,C"),
			   "reference '%s' refused", bad_refs[i]);
		}
		for (i = 0; i < sizeof bad_axes / sizeof *bad_axes; i++) {
			st = shcap_mesh_parse_axis(bad_axes[i], &s);
			ok(st == SHCAP_EINVAL && has_msg("expected x, y or z"), "axis '%s' refused",
			   bad_axes[i]);
		}
		ok(!shcap_mesh_parse_axis("x", &s) && s.axis == 0 && !shcap_mesh_parse_axis("z", &s)
		   && s.axis == 2, "axis x and z parse to 0 and 2");
		ok(!shcap_mesh_parse_shape("rbc", &s) && s.shape == SHCAP_MESH_RBC, "parse rbc");
	}
	{
		char text[128];
		struct shcap_mesh_spec r;
		s.shape = SHCAP_MESH_ELLIPSOID;
		s.axes[0] = 1.2, s.axes[1] = 0.9, s.axes[2] = 1;
		ok(!shcap_mesh_shape_text(&s, text, sizeof text) &&
		   !strcmp(text, "ellipsoid:1.2,0.9,1"), "shape text ellipsoid:1.2,0.9,1");
		s.axes[0] = 0.1 + 0.2, s.axes[1] = 1.0 / 3, s.axes[2] = 1e-7;
		ok(!shcap_mesh_shape_text(&s, text, sizeof text) &&
		   !shcap_mesh_parse_shape(text, &r) && !memcmp(r.axes, s.axes, sizeof r.axes),
		   "shape text %s reads back exactly", text);
		s.shape = SHCAP_MESH_RBC;
		ok(!shcap_mesh_shape_text(&s, text, sizeof text) && !strcmp(text, "rbc"),
		   "shape text rbc");
		s.reference = SHCAP_MESH_REF_SPHEROID;
		s.ref_axes[0] = 1.0 / 3, s.ref_axes[1] = 0.7;
		ok(!shcap_mesh_reference_text(&s, text, sizeof text) &&
		   !shcap_mesh_parse_reference(text, &r) &&
		   !memcmp(r.ref_axes, s.ref_axes, sizeof r.ref_axes) &&
		   !strncmp(text, "spheroid:0.333", 14), "reference text %s reads back exactly",
		   text);
	}

	shcap_mesh_spec_default(&d);
	s = d, s.p = 0;
	ok(shcap_mesh_check(&s) == SHCAP_EINVAL && has_msg("degree 0 outside 1..128"), "p = 0");
	s = d, s.p = 129;
	ok(shcap_mesh_check(&s) == SHCAP_EINVAL, "p = 129");
	s = d, s.u = 0;
	ok(shcap_mesh_check(&s) == SHCAP_EINVAL && has_msg("upsampling factor 0"), "u = 0");
	s = d, s.p = 128, s.u = 8;
	ok(shcap_mesh_check(&s) == SHCAP_EINVAL && has_msg("exceeds 512"), "u p = 1024 > 512");
	s = d, s.radius = 0;
	ok(shcap_mesh_check(&s) == SHCAP_EINVAL && has_msg("radius"), "radius 0");
	s = d, s.height = 1;
	ok(shcap_mesh_check(&s) == SHCAP_EINVAL && has_msg("cuts the wall"),
	   "unit sphere at H = 1 touches the wall");
	s = d, s.height = 1.0001;
	ok(shcap_mesh_check(&s) == 0, "unit sphere at H = 1.0001 is clear of it");
	s = d, s.height = -1;
	ok(shcap_mesh_check(&s) == SHCAP_EINVAL && has_msg("cuts the wall"), "H = -1");
	s = d, shcap_mesh_parse_shape("ellipsoid:0.5,2,0.5", &s);
	ok(shcap_mesh_check(&s) == SHCAP_EINVAL && has_msg("lowest point is at y = 0"),
	   "ellipsoid with B = H touches the wall (B, not the radius, counts)");
	{
		double r0 = shcap_mesh_rbc_radius(1), h = r0 * shcap_mesh_rbc_half_thickness();
		s = d, shcap_mesh_parse_shape("rbc", &s), s.p = 4;
		ok(shcap_mesh_check(&s) == SHCAP_EINVAL && has_msg("degree 4 is below 5"),
		   "rbc at p = 4 refused: it would be truncated");
		s.p = 5, s.height = h * (1 - 1e-9);
		ok(shcap_mesh_check(&s) == SHCAP_EINVAL && has_msg("cuts the wall"),
		   "rbc on axis y at H = R0 h_max (1 - 1e-9) cuts the wall");
		s.height = h * (1 + 1e-9);
		ok(shcap_mesh_check(&s) == 0, "rbc on axis y at H = R0 h_max (1 + 1e-9) is clear");
		shcap_mesh_parse_axis("x", &s);
		ok(shcap_mesh_check(&s) == SHCAP_EINVAL && has_msg("cuts the wall"),
		   "rbc on axis x at that height cuts the wall (its rim reaches R0)");
		s.height = r0 * (1 + 1e-9);
		ok(shcap_mesh_check(&s) == 0, "rbc on axis x at H = R0 (1 + 1e-9) is clear");
		s = d, shcap_mesh_parse_reference("spheroid:1,1", &s), s.ref_axes[1] = 0;
		ok(shcap_mesh_check(&s) == SHCAP_EINVAL && has_msg("spheroid semi-axis 0"),
		   "reference spheroid with C = 0 refused");
		s = d, s.axis = 3;
		ok(shcap_mesh_check(&s) == SHCAP_EINVAL && has_msg("unknown axis 3"), "axis 3");
	}
}

static const char *path(const char *name)
{
	static char p[4][128];
	static int k;
	snprintf(p[k % 4], 128, "%s/%s", dir, name);
	return p[k++ % 4];
}

/* Write the mesh of spec to name; then let edit (may be NULL) spoil it. */
static int write_mesh(const char *name, const struct shcap_mesh_spec *s,
                      int (*edit)(shcap_h5 *))
{
	shcap_mesh *m;
	shcap_h5 *f;
	int st;

	if ((st = shcap_mesh_build(s, &m)))
		return st;
	if (!(st = shcap_h5_create(path(name), &f))) {
		if ((st = shcap_mesh_write(m, f)) || (edit && (st = edit(f))))
			shcap_h5_abort(f);
		else
			st = shcap_h5_commit(f);
	}
	shcap_mesh_free(m);
	return st;
}

static int read_mesh(const char *name, shcap_mesh **m)
{
	shcap_h5 *f;
	int st;

	*m = NULL;
	if ((st = shcap_h5_open(path(name), &f)))
		return st;
	st = shcap_mesh_read(f, m);
	shcap_h5_close(f);
	return st;
}

static int edit_shape(shcap_h5 *f)
{
	static double v[3 * 81];
	size_t d[2] = { 3, 81 };
	return shcap_h5_write_doubles(f, "/mesh/position", 2, d, v, "a");
}
static int edit_degree0(shcap_h5 *f) { return shcap_h5_set_int(f, "/mesh", "degree", 0, NULL); }
static int edit_degree8(shcap_h5 *f) { return shcap_h5_set_int(f, "/mesh", "degree", 8, NULL); }
static int edit_nan(shcap_h5 *f)
{
	static double v[3 * 289];
	size_t d[2] = { 3, 289 };
	v[400] = NAN;
	return shcap_h5_write_doubles(f, "/mesh/reference", 2, d, v, "a");
}
static int edit_nodes(shcap_h5 *f)
{
	static double v[17];
	size_t d = 17;
	return shcap_h5_write_doubles(f, "/mesh/cos_theta", 1, &d, v, "1");
}
static int edit_shape_text(shcap_h5 *f)
{
	return shcap_h5_set_string(f, "/mesh", "shape", "dodecahedron");
}
static int edit_axis_text(shcap_h5 *f) { return shcap_h5_set_string(f, "/mesh", "axis", "w"); }
static int edit_ref_text(shcap_h5 *f)
{
	return shcap_h5_set_string(f, "/mesh", "reference_shape", "spheroid:0,1");
}
/* the rbc on axis y reaches R0 h_max = 0.455 below its centre */
static int edit_low(shcap_h5 *f) { return shcap_h5_set_double(f, "/mesh", "height", 0.4, "a"); }
static int edit_radius_text(shcap_h5 *f)
{
	return shcap_h5_set_string(f, "/mesh", "radius", "one");
}
static int no_mesh(shcap_h5 *f)
{
	double v = 1;
	return shcap_h5_write_doubles(f, "/other", 0, NULL, &v, NULL);
}

/* A file from before the axis existed (the attribute removed) reads with the pole on z. */
static void test_old_file(void)
{
	struct shcap_mesh_spec s;
	shcap_mesh *b = NULL;
	hid_t f;
	int st;

	shcap_mesh_spec_default(&s);
	shcap_mesh_parse_shape("ellipsoid:1.2,0.9,1", &s);
	if ((st = write_mesh("old.h5", &s, NULL))) {
		ok(0, "write old.h5: %s", shcap_errmsg());
		return;
	}
	f = H5Fopen(path("old.h5"), H5F_ACC_RDWR, H5P_DEFAULT);
	st = f < 0 || H5Adelete_by_name(f, "/mesh", "axis", H5P_DEFAULT) < 0;
	if (f >= 0)
		H5Fclose(f);
	ok(!st, "remove /mesh@axis as in files older than it");
	st = read_mesh("old.h5", &b);
	ok(!st && b->axis == 2 && b->shape == SHCAP_MESH_ELLIPSOID,
	   "a file without /mesh@axis reads, with the pole along z");
	shcap_mesh_free(b);
}

static void test_file(void)
{
	struct shcap_mesh_spec s;
	shcap_mesh *a = NULL, *b = NULL;
	int st, same;

	shcap_mesh_spec_default(&s);
	shcap_mesh_parse_shape("ellipsoid:1.2,0.9,1", &s);
	if ((st = write_mesh("m.h5", &s, NULL)) || (st = read_mesh("m.h5", &b)) ||
	    (st = shcap_mesh_build(&s, &a))) {
		ok(0, "write and read a mesh: %s", shcap_errmsg());
		return;
	}
	same = a->p == b->p && a->u == b->u && a->q == b->q && a->nlat == b->nlat &&
	       a->nlon == b->nlon && a->nlat_fine == b->nlat_fine &&
	       a->nlon_fine == b->nlon_fine && a->ncoef == b->ncoef &&
	       a->radius == b->radius && a->height == b->height && a->shape == b->shape &&
	       !memcmp(a->axes, b->axes, sizeof a->axes) && a->reference == b->reference;
	ok(same, "read-back sizes and parameters equal those written");
	same = !memcmp(a->x0, b->x0, 3 * a->ncoef * sizeof(double)) &&
	       !memcmp(a->ref, b->ref, 3 * a->ncoef * sizeof(double)) &&
	       !memcmp(a->cos_theta, b->cos_theta, a->nlat * sizeof(double)) &&
	       !memcmp(a->weights, b->weights, a->nlat * sizeof(double)) &&
	       !memcmp(a->cos_theta_fine, b->cos_theta_fine, a->nlat_fine * sizeof(double)) &&
	       !memcmp(a->weights_fine, b->weights_fine, a->nlat_fine * sizeof(double));
	ok(same, "read-back coefficients and grids equal those written, bit for bit");
	shcap_mesh_free(a);
	shcap_mesh_free(b);

	/* the rbc on axis x with a spheroid reference */
	shcap_mesh_spec_default(&s);
	shcap_mesh_parse_shape("rbc", &s);
	shcap_mesh_parse_axis("x", &s);
	shcap_mesh_parse_reference("spheroid:1.1,0.6", &s);
	if ((st = write_mesh("rbc.h5", &s, NULL)) || (st = read_mesh("rbc.h5", &b)) ||
	    (st = shcap_mesh_build(&s, &a))) {
		ok(0, "write and read an rbc mesh: %s", shcap_errmsg());
		return;
	}
	ok(b->shape == SHCAP_MESH_RBC && b->axis == 0 && b->reference == SHCAP_MESH_REF_SPHEROID
	   && b->ref_axes[0] == 1.1 && b->ref_axes[1] == 0.6 && !memcmp(a->axes, b->axes,
	   sizeof a->axes), "rbc read back: shape rbc, axis x, reference spheroid:1.1,0.6");
	ok(!memcmp(a->x0, b->x0, 3 * a->ncoef * sizeof(double)) &&
	   !memcmp(a->ref, b->ref, 3 * a->ncoef * sizeof(double)),
	   "rbc read back: coefficients bit for bit");
	shcap_mesh_free(a);
	shcap_mesh_free(b);
	shcap_mesh_spec_default(&s);
	shcap_mesh_parse_shape("rbc", &s);
	st = write_mesh("bad.h5", &s, edit_low) || read_mesh("bad.h5", &b);
	ok(st && has_msg("/mesh: the capsule cuts the wall y = 0: its lowest point is at y = -0.05"),
	   "an rbc whose stated height puts it through the wall refused");
	shcap_mesh_spec_default(&s);
	st = write_mesh("bad.h5", &s, edit_axis_text) || read_mesh("bad.h5", &b);
	ok(st && has_msg("/mesh attribute axis: expected x, y or z, got 'w'"),
	   "unknown axis refused, naming the attribute");
	st = write_mesh("bad.h5", &s, edit_ref_text) || read_mesh("bad.h5", &b);
	ok(st && has_msg("/mesh attribute reference_shape: expected sphere or initial or "
	                 "spheroid:A,C with A, C > 0, got 'spheroid:0,1'"),
	   "bad reference spheroid refused, naming the attribute");
	test_old_file();

	shcap_mesh_spec_default(&s);
	st = write_mesh("bad.h5", &s, edit_shape) || read_mesh("bad.h5", &b);
	ok(st && has_msg("dataset /mesh/position has shape 3x81, expected 3x289") && !b,
	   "wrong-shape position: 'dataset /mesh/position has shape 3x81, expected 3x289'");
	st = write_mesh("bad.h5", &s, edit_degree0) || read_mesh("bad.h5", &b);
	ok(st && has_msg("degree = 0 outside 1..128"), "degree 0 refused");
	st = write_mesh("bad.h5", &s, edit_degree8) || read_mesh("bad.h5", &b);
	ok(st && has_msg("expected 16 for degree 8"), "degree 8 with degree-16 data refused");
	st = write_mesh("bad.h5", &s, edit_nan) || read_mesh("bad.h5", &b);
	ok(st && has_msg("/mesh/reference has a non-finite value"), "NaN coefficient refused");
	st = write_mesh("bad.h5", &s, edit_nodes) || read_mesh("bad.h5", &b);
	ok(st && has_msg("not the Gauss-Legendre grid of degree 16"), "wrong grid nodes refused");
	st = write_mesh("bad.h5", &s, edit_shape_text) || read_mesh("bad.h5", &b);
	ok(st && has_msg("/mesh attribute shape: expected sphere or ellipsoid:A,B,C with A, B, "
	                 "C > 0, got 'dodecahedron'"), "unknown shape text refused, naming the "
	   "attribute");
	st = write_mesh("bad.h5", &s, edit_radius_text) || read_mesh("bad.h5", &b);
	ok(st && has_msg("radius of /mesh is not a number"), "string radius refused");
	st = write_mesh("bad.h5", &s, no_mesh);
	if (!st) {
		shcap_h5 *f;
		/* a file whose only group is not /mesh */
		if (!shcap_h5_create(path("none.h5"), &f)) {
			no_mesh(f);
			shcap_h5_commit(f);
		}
		st = read_mesh("none.h5", &b);
		ok(st == SHCAP_EFORMAT && has_msg("no group /mesh"), "HDF5 without /mesh: "
		   "'no group /mesh'");
	}
}

int main(void)
{
	char cmd[128];

	snprintf(dir, sizeof dir, "/tmp/t-mesh.XXXXXX");
	if (!mkdtemp(dir)) {
		perror("mkdtemp");
		return 1;
	}
	test_sphere();
	test_ellipsoid();
	gsl_set_error_handler_off();
	test_rbc();
	test_spheroid();
	test_check();
	test_file();
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	if (system(cmd) != 0)
		printf("# could not remove %s\n", dir);
	return done_testing();
}
