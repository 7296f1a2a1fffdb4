/* shcap-moments: measured quantities of every stored state of a run, group /moments
 * (shcap-moments(1)). */
#include <getopt.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <omp.h>

#include "h5io.h"
#include "membrane.h"
#include "mesh.h"
#include "moments.h"
#include "run.h"
#include "status.h"
#include "tool.h"

static const char usage[] =
	"usage: shcap-moments [-hqV] [--tsv] [--keep-state] [-o file] [file]\n";

static const char help[] =
	"Measure every stored state of a run (or the initial state of a mesh file): volume,\n"
	"area, centroids, velocity, stresslet, normal stress difference, deformation index\n"
	"and Taylor parameter. Writes group /moments, with /mesh, /scene and /run, to a new\n"
	"shcap file (see shcap-moments(1) and shcap(5)).\n"
	"\n"
	"      --tsv                print a table with a header line on standard output;\n"
	"                           no shcap file is written unless -o is given\n"
	"      --keep-state         carry /state along (dropped by default)\n"
	"  -o, --output=FILE        write FILE (default -, standard output)\n"
	"  -q, --quiet              do not print the summary line\n"
	"  -h, --help               print this help and exit\n"
	"  -V, --version            print the version and exit\n"
	"\n"
	"FILE is a run from shcap-step or a mesh from shcap-mesh (default -, standard input).\n";

enum { OPT_TSV = 256, OPT_KEEP };

static const struct option longopts[] = {
	{ "tsv", no_argument, NULL, OPT_TSV },
	{ "keep-state", no_argument, NULL, OPT_KEEP },
	{ "output", required_argument, NULL, 'o' },
	{ "quiet", no_argument, NULL, 'q' },
	{ "help", no_argument, NULL, 'h' },
	{ "version", no_argument, NULL, 'V' },
	{ NULL, 0, NULL, 0 }
};

enum { NEED_X, NEED_U, NEED_F };

/* The datasets of /moments: a field of struct shcap_moments with ncomp doubles. */
static const struct quantity {
	const char *name, *units, *definition;
	size_t off;
	int ncomp, need;
} quantities[] = {
#define Q(field, units, ncomp, need, def) \
	{ #field, units, def, offsetof(struct shcap_moments, field), ncomp, need }
	Q(t, "1/gamma_max", 1, NEED_X, "output time"),
	Q(gamma, "1", 1, NEED_X, "shear rate gamma(t)/gamma_max = cos(Omega t), 1 in steady shear"),
	Q(volume, "a^3", 1, NEED_X, "V = (1/3) int x.n dS"),
	Q(area, "a^2", 1, NEED_X, "A = int dS"),
	Q(centroid, "a", 3, NEED_X, "centre of mass x_c = (1/2V) int |x|^2 n dS"),
	Q(surface_centroid, "a", 3, NEED_X, "int x dS / int dS"),
	Q(velocity, "a*gamma_max", 3, NEED_U, "U = dx_c/dt = (1/V) int (x - x_c)(u.n) dS"),
	Q(u_lat, "a*gamma_max", 1, NEED_U, "lateral (wall-normal) velocity U_y"),
	Q(u_slip, "a*gamma_max", 1, NEED_U, "slip velocity gamma(t) x_c,y - U_x"),
	Q(stresslet, "Gs*a^2", 9, NEED_F,
	  "S = sym(M) - tr(M)/3 I, M_ij = -int f_i (x_j - x_c,j) dS, f the membrane load"),
	Q(dN, "1", 1, NEED_F,
	  "(N1 - N2)/(mu phi gamma_max) = (M_xx - 2 M_yy + M_zz)/(Ca V)"),
	Q(d_hat, "1", 1, NEED_X,
	  "deformation index (L'max - L'min)/(L'max + L'min), L' = |x - x_c| on the surface"),
	Q(l_max, "a", 1, NEED_X, "L'max, largest distance from x_c to the surface"),
	Q(l_min, "a", 1, NEED_X, "L'min, smallest distance from x_c to the surface"),
	Q(d_taylor, "1", 1, NEED_X,
	  "Taylor parameter (L - B)/(L + B) of the equivalent ellipse of the volume's second "
	  "moment in the shear plane x-y"),
	Q(inclination, "rad", 1, NEED_X,
	  "angle of the L axis of the equivalent ellipse to x, towards +y"),
#undef Q
};
#define NQ (sizeof quantities / sizeof quantities[0])

struct input {
	shcap_mesh *mesh;
	int scene, state, has_u;  /* /scene present; /state present; /state/u present */
	struct shcap_run_params par; /* from /scene */
	size_t nt;
};

static void parse(int argc, char **argv, int *tsv, int *keep, const char **out,
                  const char **in)
{
	int c;

	while ((c = getopt_long(argc, argv, ":o:qhV", longopts, NULL)) != -1) {
		switch (c) {
		case OPT_TSV: *tsv = 1; break;
		case OPT_KEEP: *keep = 1; break;
		case 'o': *out = optarg; break;
		case 'q': tool_quiet = 1; break;
		case 'h': tool_help(help);
		case 'V': tool_version();
		default: tool_getopt_error(c, argv);
		}
	}
	if (optind + 1 < argc)
		tool_usage("unexpected argument '%s'", argv[optind + 1]);
	if (optind < argc)
		*in = argv[optind];
	if (*tsv && *out && !strcmp(*out, "-"))
		tool_usage("--tsv and -o - would both write to standard output");
	if (!*tsv && !*out)
		*out = "-";
}

/* The scene gives the membrane law (for the load) and Ca, Omega; a bare mesh has none. */
static void read_scene(shcap_h5 *f, struct input *in)
{
	int st;

	in->scene = shcap_h5_has(f, "/scene");
	if (in->scene && (st = shcap_scene_read(f, &in->par)))
		tool_die(st, shcap_h5_name(f), NULL);
}

/* /state/NAME must be [nt][3][ncoef] */
static void check_state_shape(shcap_h5 *f, const char *path, size_t nt, size_t ncoef)
{
	size_t dims[SHCAP_H5_MAXRANK];
	int rank, st;

	if ((st = shcap_h5_shape(f, path, &rank, dims)))
		tool_die(st, shcap_h5_name(f), NULL);
	if (rank != 3 || dims[0] != nt || dims[1] != 3 || dims[2] != ncoef)
		tool_die(SHCAP_EFORMAT, shcap_h5_name(f), "dataset %s has the wrong shape, expected "
		         "%zux3x%zu", path, nt, ncoef);
}

static void read_input(shcap_h5 *f, struct input *in)
{
	int st;

	if ((st = shcap_mesh_read(f, &in->mesh)))
		tool_die(st, shcap_h5_name(f), NULL);
	read_scene(f, in);
	in->state = shcap_h5_has(f, "/state");
	in->nt = 1;
	if (!in->state)
		return;
	if ((st = shcap_h5_series_length(f, "/state/t", &in->nt)))
		tool_die(st, shcap_h5_name(f), NULL);
	if (in->nt == 0)
		tool_die(SHCAP_EFORMAT, shcap_h5_name(f), "/state holds no states");
	check_state_shape(f, "/state/x", in->nt, in->mesh->ncoef);
	in->has_u = shcap_h5_has(f, "/state/u");
	if (in->has_u)
		check_state_shape(f, "/state/u", in->nt, in->mesh->ncoef);
}

/* Per-thread handles; the load needs the membrane law, hence /scene. */
struct worker {
	shcap_membrane *membrane;
	shcap_moments_workspace *moments;
	double *f;
};

#define CHUNK 64 /* states read at a time, then measured in parallel */

static void measure(shcap_h5 *f, const struct input *in, struct shcap_moments *res)
{
	const shcap_mesh *m = in->mesh;
	const size_t nc = 3 * m->ncoef;
	int nw = omp_get_max_threads(), failed = 0;
	struct worker *w = calloc(nw, sizeof *w);
	double *t = malloc(CHUNK * sizeof *t), *x = malloc(2 * CHUNK * nc * sizeof *x);
	double *u = x + CHUNK * nc;
	char msg[512] = "";

	if (!w || !t || !x)
		tool_die(SHCAP_ENOMEM, NULL, "out of memory for %d threads", nw);
	for (int i = 0; i < nw; i++) {
		w[i].moments = shcap_moments_alloc(m->p, m->q);
		if (!w[i].moments)
			tool_die(SHCAP_ENOMEM, NULL, NULL);
		if (!in->scene)
			continue;
		w[i].membrane = shcap_membrane_alloc(m->p, m->q, m->ref, in->par.scene.law,
		                                      in->par.scene.skalak_c);
		w[i].f = malloc(3 * shcap_membrane_npoints(w[i].membrane) * sizeof(double));
		if (!w[i].membrane || !w[i].f)
			tool_die(SHCAP_ENOMEM, NULL, NULL);
	}
	for (size_t i0 = 0; i0 < in->nt; i0 += CHUNK) {
		size_t n = in->nt - i0 < CHUNK ? in->nt - i0 : CHUNK;
		for (size_t k = 0; k < n && in->state; k++) {
			int st;
			if ((st = shcap_h5_series_read_row(f, "/state/t", i0 + k, t + k, 1)) ||
			    (st = shcap_h5_series_read_row(f, "/state/x", i0 + k, x + k * nc, nc)) ||
			    (in->has_u &&
			     (st = shcap_h5_series_read_row(f, "/state/u", i0 + k, u + k * nc, nc))))
				tool_die(st, shcap_h5_name(f), NULL);
		}
		if (!in->state) {
			t[0] = 0;
			memcpy(x, m->x0, nc * sizeof *x);
		}
#pragma omp parallel for schedule(dynamic)
		for (size_t k = 0; k < n; k++) {
			struct worker *me = &w[omp_get_thread_num()];
			double gamma = in->scene ? shcap_scene_shear(&in->par.scene, t[k]) : 1.0;
			int st = 0, stop;
#pragma omp atomic read
			stop = failed;
			if (stop)
				continue;
			if (in->scene)
				st = shcap_membrane_load(me->membrane, x + k * nc, me->f, NULL);
			if (!st)
				st = shcap_moments_eval(me->moments, t[k], gamma, in->scene ? in->par.scene.ca : 0,
				                        x + k * nc, in->has_u ? u + k * nc : NULL,
				                        in->scene ? me->f : NULL, &res[i0 + k]);
			if (st)
#pragma omp critical(shcap_moments_error)
				if (!failed) {
#pragma omp atomic write
					failed = st;
					snprintf(msg, sizeof msg, "state %zu (t = %g): %s", i0 + k, t[k],
					         shcap_errmsg());
				}
		}
		if (failed)
			tool_die(failed, shcap_h5_name(f), "%s", msg);
	}
	for (int i = 0; i < nw; i++) {
		shcap_moments_free(w[i].moments);
		shcap_membrane_free(w[i].membrane);
		free(w[i].f);
	}
	free(w), free(t), free(x);
}

static int available(const struct input *in, const struct quantity *q)
{
	return q->need == NEED_X || (q->need == NEED_U && in->has_u) ||
	       (q->need == NEED_F && in->scene);
}

static void write_output(const char *out, shcap_h5 *src, const struct input *in,
                         const struct shcap_moments *res, int keep, int argc, char **argv)
{
	shcap_h5 *g = tool_create(out);
	double *buf = malloc(9 * in->nt * sizeof *buf);
	int st = 0;

	if (!buf)
		tool_die(SHCAP_ENOMEM, NULL, "out of memory");
	st = shcap_h5_copy(src, "/mesh", g);
	if (!st && in->scene)
		st = shcap_h5_copy(src, "/scene", g);
	if (!st && shcap_h5_has(src, "/run"))
		st = shcap_h5_copy(src, "/run", g);
	if (!st && keep && in->state)
		st = shcap_h5_copy(src, "/state", g);
	if (!st)
		st = shcap_h5_mkgroup(g, "/moments");
	for (size_t j = 0; j < NQ && !st; j++) {
		const struct quantity *q = &quantities[j];
		size_t dims[3] = { in->nt, 3, 3 };
		char path[128];
		if (!available(in, q))
			continue;
		for (size_t i = 0; i < in->nt; i++)
			memcpy(buf + i * q->ncomp, (const char *)&res[i] + q->off,
			       q->ncomp * sizeof(double));
		snprintf(path, sizeof path, "/moments/%s", q->name);
		st = shcap_h5_write_doubles(g, path, q->ncomp == 1 ? 1 : q->ncomp == 3 ? 2 : 3,
		                            dims, buf, q->units);
		if (!st)
			st = shcap_h5_set_string(g, path, "definition", q->definition);
	}
	if (!st)
		st = shcap_h5_set_int(g, "/moments", "quadrature_degree", in->mesh->q, NULL);
	if (!st)
		st = shcap_h5_set_string(g, "/moments", "source", in->state ? "state" : "mesh");
	if (!st && in->scene)
		st = shcap_h5_set_double(g, "/moments", "ca", in->par.scene.ca, "1");
	if (!st && in->scene)
		st = shcap_h5_set_double(g, "/moments", "omega", in->par.scene.omega, "1");
	if (!st)
		st = shcap_h5_stamp(g, src, argc, argv);
	if (st)
		tool_die(st, shcap_h5_name(g), NULL);
	free(buf);
	tool_commit(g);
}

/* One column per component; the stresslet by its six independent components. */
static void print_tsv(const struct input *in, const struct shcap_moments *res)
{
	static const char *xyz[] = { "x", "y", "z" };
	static const int sym[6][2] = { { 0, 0 }, { 0, 1 }, { 0, 2 }, { 1, 1 }, { 1, 2 }, { 2, 2 } };
	const char *sep = "";
	size_t j, i;
	int c;

	for (j = 0; j < NQ; j++, sep = "\t") {
		const struct quantity *q = &quantities[j];
		if (q->ncomp == 1)
			printf("%s%s", sep, q->name);
		for (c = 0; c < 3 && q->ncomp == 3; c++)
			printf("%s%s_%s", c ? "\t" : sep, q->name, xyz[c]);
		for (c = 0; c < 6 && q->ncomp == 9; c++)
			printf("%s%s_%s%s", c ? "\t" : sep, q->name, xyz[sym[c][0]], xyz[sym[c][1]]);
	}
	putchar('\n');
	for (i = 0; i < in->nt; i++) {
		for (j = 0, sep = ""; j < NQ; j++, sep = "\t") {
			const struct quantity *q = &quantities[j];
			const double *v = (const double *)((const char *)&res[i] + q->off);
			int ok = available(in, q);
			for (c = 0; c < (q->ncomp == 9 ? 6 : q->ncomp); c++) {
				double val = q->ncomp == 9 ? v[3 * sym[c][0] + sym[c][1]] : v[c];
				if (ok)
					printf("%s%.12g", c ? "\t" : sep, val);
				else
					printf("%snan", c ? "\t" : sep);
			}
		}
		putchar('\n');
	}
}

int main(int argc, char **argv)
{
	const char *out = NULL, *inpath = "-";
	int tsv = 0, keep = 0;
	struct input in = { 0 };
	struct shcap_moments *res;
	shcap_h5 *f;

	tool_init(argv[0], usage);
	parse(argc, argv, &tsv, &keep, &out, &inpath);
	f = tool_open(inpath);
	read_input(f, &in);
	res = calloc(in.nt, sizeof *res);
	if (!res)
		tool_die(SHCAP_ENOMEM, NULL, "out of memory for %zu states", in.nt);
	measure(f, &in, res);
	if (out)
		write_output(out, f, &in, res, keep, argc, argv);
	if (tsv)
		print_tsv(&in, res);
	tool_note("%s: %zu state%s, t = %g to %g%s%s", shcap_h5_name(f), in.nt,
	          in.nt == 1 ? "" : "s", res[0].t, res[in.nt - 1].t,
	          in.has_u ? "" : "; no velocity", in.scene ? "" : "; no scene, so no stresslet");
	shcap_h5_close(f);
	shcap_mesh_free(in.mesh);
	free(res);
	return 0;
}
