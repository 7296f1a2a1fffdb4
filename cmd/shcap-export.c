/* shcap-export: XDMF + HDF5 of a run for ParaView and VisIt, and the capsule profile in
 * the shear plane (shcap-export(1)). */
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "export.h"
#include "h5io.h"
#include "run.h"
#include "status.h"
#include "tool.h"

static const char usage[] =
	"usage: shcap-export [-hqV] [--every N] [--profile T1,T2,...] [-o file.xmf] file\n";

static const char help[] =
	"Write an XDMF file (file.xmf) and the HDF5 file it points into (file.fields.h5)\n"
	"that ParaView and VisIt open: the capsule surface on the fine grid over time with\n"
	"its velocity, membrane load and tension, the wall and the background shear.\n"
	"The run file is only read (see shcap-export(1)).\n"
	"\n"
	"      --every=N            export every N-th stored state, from the first (default 1)\n"
	"      --profile=T1,T2,...  print the section of the surface with the plane z = 0 at\n"
	"                           the stored states nearest to these times, as a table on\n"
	"                           standard output; no XDMF is written unless -o is given\n"
	"  -o, --output=FILE.xmf    write FILE.xmf and FILE.fields.h5 (default: the run's\n"
	"                           name with .h5 replaced by .xmf)\n"
	"  -q, --quiet              do not print the summary line\n"
	"  -h, --help               print this help and exit\n"
	"  -V, --version            print the version and exit\n"
	"\n"
	"FILE is a run from shcap-step (- for standard input, which needs -o or --profile).\n";

enum { OPT_EVERY = 256, OPT_PROFILE };

static const struct option longopts[] = {
	{ "every", required_argument, NULL, OPT_EVERY },
	{ "profile", required_argument, NULL, OPT_PROFILE },
	{ "output", required_argument, NULL, 'o' },
	{ "quiet", no_argument, NULL, 'q' },
	{ "help", no_argument, NULL, 'h' },
	{ "version", no_argument, NULL, 'V' },
	{ NULL, 0, NULL, 0 }
};

struct args {
	const char *in;
	char *xmf, *fields;   /* output names; NULL: no XDMF */
	int every;
	double *times;        /* --profile */
	size_t ntimes;
};

static int ends_with(const char *s, const char *suffix)
{
	size_t n = strlen(s), k = strlen(suffix);
	return n >= k && !strcmp(s + n - k, suffix);
}

/* NAME.xmf (or NAME.xdmf, or NAME) -> NAME.fields.h5 */
static char *fields_name(const char *xmf)
{
	size_t n = strlen(xmf), cut = ends_with(xmf, ".xmf") ? 4 : ends_with(xmf, ".xdmf") ? 5 : 0;
	char *s = malloc(n + sizeof ".fields.h5");

	if (!s)
		tool_die(SHCAP_ENOMEM, NULL, "out of memory");
	snprintf(s, n + sizeof ".fields.h5", "%.*s.fields.h5", (int)(n - cut), xmf);
	return s;
}

/* RUN.h5 -> RUN.xmf */
static char *default_xmf(const char *in)
{
	size_t n = strlen(in), cut = ends_with(in, ".h5") ? 3 : 0;
	char *s = malloc(n + sizeof ".xmf");

	if (!s)
		tool_die(SHCAP_ENOMEM, NULL, "out of memory");
	snprintf(s, n + sizeof ".xmf", "%.*s.xmf", (int)(n - cut), in);
	return s;
}

static void parse_times(const char *arg, struct args *a)
{
	const char *s = arg;

	a->ntimes = 0;
	free(a->times);
	a->times = NULL;
	for (;;) {
		char *end;
		double v;
		double *t;
		errno = 0;
		v = strtod(s, &end);
		if (end == s || (*end && *end != ',') || errno == ERANGE || !isfinite(v) || v < 0)
			tool_usage("--profile: expected times >= 0 separated by commas, got '%s'", arg);
		if (!(t = realloc(a->times, (a->ntimes + 1) * sizeof *t)))
			tool_die(SHCAP_ENOMEM, NULL, "out of memory");
		a->times = t;
		a->times[a->ntimes++] = v;
		if (!*end)
			break;
		s = end + 1;
	}
}

static const char *base_name(const char *path)
{
	const char *s = strrchr(path, '/');
	return s ? s + 1 : path;
}

static void parse(int argc, char **argv, struct args *a)
{
	const char *out = NULL;
	int c;

	a->every = 1;
	while ((c = getopt_long(argc, argv, ":o:qhV", longopts, NULL)) != -1) {
		switch (c) {
		case OPT_EVERY: tool_parse_int("--every", optarg, 1, INT_MAX, &a->every); break;
		case OPT_PROFILE: parse_times(optarg, a); break;
		case 'o': out = optarg; break;
		case 'q': tool_quiet = 1; break;
		case 'h': tool_help(help);
		case 'V': tool_version();
		default: tool_getopt_error(c, argv);
		}
	}
	if (optind >= argc)
		tool_usage("no run file given");
	if (optind + 1 < argc)
		tool_usage("unexpected argument '%s'", argv[optind + 1]);
	a->in = argv[optind];
	if (out && !strcmp(out, "-"))
		tool_usage("-o -: the XDMF file must be a file, beside the HDF5 file it names");
	if (!out && !a->ntimes && !strcmp(a->in, "-"))
		tool_usage("reading standard input needs -o (or --profile)");
	if (!out && !a->ntimes)
		a->xmf = default_xmf(a->in);
	else if (out && !(a->xmf = strdup(out)))
		tool_die(SHCAP_ENOMEM, NULL, "out of memory");
	if (!a->xmf)
		return;
	a->fields = fields_name(a->xmf);
	if (strchr(base_name(a->fields), ':'))
		tool_usage("%s: XDMF cannot name an HDF5 file with ':' in its name", a->fields);
}

/* The stored state nearest to each requested time, checked against the run's span. */
static size_t *profile_states(shcap_h5 *f, const struct shcap_export_input *in,
                              const struct args *a)
{
	double *t = malloc(in->nt * sizeof *t);
	size_t *s = malloc(a->ntimes * sizeof *s);
	int st;

	if (!t || !s)
		tool_die(SHCAP_ENOMEM, NULL, "out of memory");
	for (size_t i = 0; i < in->nt; i++)
		if ((st = shcap_h5_series_read_row(f, "/state/t", i, &t[i], 1)))
			tool_die(st, shcap_h5_name(f), NULL);
	for (size_t k = 0; k < a->ntimes; k++) {
		double want = a->times[k], slack = 1e-9 * (1 + fabs(t[in->nt - 1]));
		size_t best = 0;
		if (want < t[0] - slack || want > t[in->nt - 1] + slack)
			tool_die(SHCAP_EINVAL, shcap_h5_name(f), "--profile: t = %g is outside the "
			         "run's states (t = %g to %g)", want, t[0], t[in->nt - 1]);
		for (size_t i = 1; i < in->nt; i++)
			if (fabs(t[i] - want) < fabs(t[best] - want))
				best = i;
		s[k] = best;
	}
	free(t);
	return s;
}

/* Profiles of the chosen states, of each body: npts points each, computed before any
 * output; state k's body b at (k nbody + b) npts 5. */
static double *profiles(shcap_h5 *f, const struct shcap_export_input *in, const size_t *s,
                        size_t ns, size_t npts, double *tk)
{
	const size_t nb = (size_t)in->nbody, nc = 3 * in->mesh->ncoef;
	double *buf = malloc(ns * nb * npts * 5 * sizeof *buf), *x = malloc(nb * nc * sizeof *x);
	int st;

	if (!buf || !x)
		tool_die(SHCAP_ENOMEM, NULL, "out of memory");
	for (size_t k = 0; k < ns; k++) {
		/* a state of several bodies read as one of nb ncoef coefficients a row */
		if ((st = shcap_state_read(f, nb * in->mesh->ncoef, s[k], &tk[k], x, NULL, NULL)))
			tool_die(st, shcap_h5_name(f), NULL);
		for (size_t b = 0; b < nb; b++) {
			double *p = buf + (k * nb + b) * npts * 5;
			if ((st = shcap_export_profile(in->mesh->p, x + b * nc, npts, p, p + npts,
			                               p + 2 * npts)) && nb == 1)
				tool_die(st, shcap_h5_name(f), "state %zu (t = %g): %s", s[k], tk[k],
				         shcap_errmsg());
			else if (st)
				tool_die(st, shcap_h5_name(f), "state %zu (t = %g), body %zu: %s", s[k],
				         tk[k], b + 1, shcap_errmsg());
		}
	}
	free(x);
	return buf;
}

/* One block per state (and body), blocks separated by two blank lines (gnuplot's
 * index); several bodies get a column body (1..N) after state. */
static void print_profiles(const double *buf, const size_t *s, const double *tk, size_t ns,
                           size_t nb, size_t npts)
{
	puts(nb > 1 ? "t\tstate\tbody\tphi\ttheta\tx\ty\tz" : "t\tstate\tphi\ttheta\tx\ty\tz");
	for (size_t kb = 0; kb < ns * nb; kb++) {
		const double *th = buf + kb * npts * 5, *ph = th + npts, *xyz = th + 2 * npts;
		size_t k = kb / nb;
		if (kb)
			fputs("\n\n", stdout);
		for (size_t i = 0; i <= npts; i++) {
			size_t j = i % npts; /* the first point again closes the curve */
			printf("%.12g\t%zu\t", tk[k], s[k]);
			if (nb > 1)
				printf("%zu\t", kb % nb + 1);
			printf("%.12g\t%.12g\t%.12g\t%.12g\t%.3g\n", i == npts ? 2 * M_PI : ph[j],
			       th[j], xyz[3 * j], xyz[3 * j + 1], xyz[3 * j + 2]);
		}
	}
}

static void write_export(shcap_h5 *f, const struct shcap_export_input *in,
                         const struct args *a, int argc, char **argv)
{
	struct shcap_export_report rep;
	shcap_h5 *g = tool_create(a->fields);
	char *text = NULL;
	size_t len = 0;
	FILE *mem = open_memstream(&text, &len);
	int st;

	if (!mem)
		tool_die(SHCAP_ENOMEM, NULL, "out of memory");
	st = shcap_export_write(f, in, (size_t)a->every, g, base_name(a->fields), mem, &rep);
	if (fclose(mem) != 0 && !st)
		st = shcap_error(SHCAP_ENOMEM, "out of memory for the XDMF text");
	if (!st)
		st = shcap_h5_stamp(g, f, argc, argv);
	if (st)
		tool_die(st, shcap_h5_name(g), NULL);
	tool_commit(g);
	/* the XDMF file appears last, when what it names is in place */
	if ((st = shcap_export_commit_text(a->xmf, text, len))) {
		unlink(a->fields);
		tool_die(st, a->xmf, NULL);
	}
	free(text);
	if (in->nbody > 1)
		tool_note("%s: %zu of %zu states of %d bodies, t = %g to %g, in %s", a->xmf,
		          rep.exported, in->nt, in->nbody, rep.t_first, rep.t_last, a->fields);
	else
		tool_note("%s: %zu of %zu states, t = %g to %g, in %s", a->xmf, rep.exported, in->nt,
		          rep.t_first, rep.t_last, a->fields);
}

int main(int argc, char **argv)
{
	struct args a = { 0 };
	struct shcap_export_input in;
	size_t *states = NULL, npts = 0;
	double *prof = NULL, *tk = NULL;
	shcap_h5 *f;
	int st;

	tool_init(argv[0], usage);
	parse(argc, argv, &a);
	f = tool_open(a.in);
	/* neither output may be the input, nor their temporary files: the run is only read
	 * (the data file is checked again by tool_create) */
	if (a.xmf) {
		tool_check_output(a.xmf);
		tool_check_output(a.fields);
	}
	if ((st = shcap_export_input_read(f, &in)))
		tool_die(st, shcap_h5_name(f), NULL);
	if (a.ntimes) {
		npts = 16 * (size_t)(in.mesh->p + 1);
		if (!(tk = malloc(a.ntimes * sizeof *tk)))
			tool_die(SHCAP_ENOMEM, NULL, "out of memory");
		states = profile_states(f, &in, &a);
		prof = profiles(f, &in, states, a.ntimes, npts, tk);
	}
	if (a.xmf)
		write_export(f, &in, &a, argc, argv);
	if (a.ntimes)
		print_profiles(prof, states, tk, a.ntimes, (size_t)in.nbody, npts);
	shcap_h5_close(f);
	shcap_export_input_free(&in);
	free(a.times), free(a.xmf), free(a.fields);
	free(states), free(prof), free(tk);
	return 0;
}
