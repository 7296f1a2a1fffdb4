/* shcap-lag: peak deformation, phase lag and period means of a run's /moments
 * (shcap-lag(1)). */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "h5io.h"
#include "lag.h"
#include "status.h"
#include "tool.h"

static const char usage[] =
	"usage: shcap-lag [-hqV] [--skip-periods N | --auto [--tolerance TOL]]\n"
	"                 [--deformation d_hat|d_rest|d_taylor] [--no-header] [-o file] [file]\n";

static const char help[] =
	"Analyse the /moments of a run (from shcap-moments): peak deformation index, phase\n"
	"lag behind the shear, mean migration velocity and mean normal stress difference\n"
	"over whole periods after the transient. Prints one tab-separated line\n"
	"    ca omega height d_hat_peak phase_lag u_lat_mean dN_mean periods_used\n"
	"after a header line (see shcap-lag(1)); a run of shcap-step --estimate adds\n"
	"    d_hat_peak_err phase_lag_err u_lat_mean_err dN_mean_err\n"
	"the estimated absolute errors. Several bodies: one line per body, a first column\n"
	"body (1..N), and for a pair pair_drift_x pair_drift_y pair_drift_z last, the\n"
	"net change of their relative position per period.\n"
	"\n"
	"      --skip-periods=N     periods taken as transient (default 1)\n"
	"      --auto               detect the transient: it ends with the first period\n"
	"                           whose peak D^ is within TOL of the next period's\n"
	"      --tolerance=TOL      relative tolerance of --auto (default 0.01)\n"
	"      --deformation=NAME   the peaks of this measure of shcap-moments: d_hat (default),\n"
	"                           d_rest (from the rest shape: for a particle not spherical\n"
	"                           at rest, such as a red cell), d_taylor; names the columns\n"
	"                           NAME_peak and NAME_peak_err\n"
	"      --no-header          print the line without the header\n"
	"  -o, --output=FILE        also write FILE with group /lag and the input's groups\n"
	"  -q, --quiet              do not say which transient was used\n"
	"  -h, --help               print this help and exit\n"
	"  -V, --version            print the version and exit\n"
	"\n"
	"FILE is the output of shcap-moments (default -, standard input).\n";

enum { OPT_SKIP = 256, OPT_AUTO, OPT_TOL, OPT_NOHEADER, OPT_DEFORMATION };

static const struct option longopts[] = {
	{ "skip-periods", required_argument, NULL, OPT_SKIP },
	{ "auto", no_argument, NULL, OPT_AUTO },
	{ "tolerance", required_argument, NULL, OPT_TOL },
	{ "no-header", no_argument, NULL, OPT_NOHEADER },
	{ "deformation", required_argument, NULL, OPT_DEFORMATION },
	{ "output", required_argument, NULL, 'o' },
	{ "quiet", no_argument, NULL, 'q' },
	{ "help", no_argument, NULL, 'h' },
	{ "version", no_argument, NULL, 'V' },
	{ NULL, 0, NULL, 0 }
};

struct opts {
	struct shcap_lag_params par;
	int header, skip_given, tol_given;
	const char *in, *out, *measure;
};

static void parse(int argc, char **argv, struct opts *o)
{
	int c;

	while ((c = getopt_long(argc, argv, ":o:qhV", longopts, NULL)) != -1) {
		switch (c) {
		case OPT_SKIP:
			tool_parse_int("--skip-periods", optarg, 0, 1000000, &o->par.skip_periods);
			o->skip_given = 1;
			break;
		case OPT_AUTO: o->par.auto_skip = 1; break;
		case OPT_TOL:
			tool_parse_double("--tolerance", optarg, 1e-12, 1, &o->par.tol);
			o->tol_given = 1;
			break;
		case OPT_NOHEADER: o->header = 0; break;
		case OPT_DEFORMATION: o->measure = optarg; break;
		case 'o': o->out = optarg; break;
		case 'q': tool_quiet = 1; break;
		case 'h': tool_help(help);
		case 'V': tool_version();
		default: tool_getopt_error(c, argv);
		}
	}
	if (optind + 1 < argc)
		tool_usage("unexpected argument '%s'", argv[optind + 1]);
	if (optind < argc)
		o->in = argv[optind];
	if (o->skip_given && o->par.auto_skip)
		tool_usage("--skip-periods and --auto exclude each other");
	if (o->tol_given && !o->par.auto_skip)
		tool_usage("--tolerance applies to --auto only");
	if (!shcap_lag_measure_known(o->measure))
		tool_usage("--deformation '%s': one of %s", o->measure, SHCAP_LAG_MEASURES);
	if (o->out && !strcmp(o->out, "-"))
		tool_usage("-o -: the table goes to standard output; name a file");
}

static void print_num(const char *sep, double v)
{
	if (isnan(v))
		printf("%snan", sep);
	else
		printf("%s%.12g", sep, v);
}

/* err: the estimated errors, NULL without an estimate. */
static void write_output(const struct opts *o, shcap_h5 *f, const struct shcap_lag_input *in,
                         const struct shcap_lag_result *r, const struct shcap_lag_error *err,
                         int argc, char **argv)
{
	shcap_h5 *g = tool_create(o->out);
	int st;

	if ((st = shcap_lag_write(f, in, &o->par, r, g)) ||
	    (err && (st = shcap_lag_write_error(err, g))) ||
	    (st = shcap_h5_stamp(g, f, argc, argv)))
		tool_die(st, shcap_h5_name(g), NULL);
	tool_commit(g);
}

/* body: 0 for one body (today's line), else the body's number, a first column; pair:
 * the pair's drift, last columns (NULL: none). */
static void print_line(int header, int body, const struct shcap_lag_input *in,
                       const struct shcap_lag_result *r, const struct shcap_lag_error *err,
                       const struct shcap_lag_pair *pair)
{
	const char *m = in->measure;

	if (header && err)
		printf("%sca\tomega\theight\t%s_peak\tphase_lag\tu_lat_mean\tdN_mean\tperiods_used"
		       "\t%s_peak_err\tphase_lag_err\tu_lat_mean_err\tdN_mean_err%s\n",
		       body ? "body\t" : "", m, m,
		       pair ? "\tpair_drift_x\tpair_drift_y\tpair_drift_z" : "");
	else if (header)
		printf("%sca\tomega\theight\t%s_peak\tphase_lag\tu_lat_mean\tdN_mean\tperiods_used"
		       "%s\n", body ? "body\t" : "", m,
		       pair ? "\tpair_drift_x\tpair_drift_y\tpair_drift_z" : "");
	if (body)
		printf("%d\t", body);
	print_num("", in->ca);
	print_num("\t", in->omega);
	print_num("\t", in->height);
	print_num("\t", r->d_hat_peak);
	print_num("\t", r->phase_lag);
	print_num("\t", r->u_lat_mean);
	print_num("\t", r->dN_mean);
	printf("\t%d", r->periods);
	if (err) {
		print_num("\t", err->d_hat_peak);
		print_num("\t", err->phase_lag);
		print_num("\t", err->u_lat_mean);
		print_num("\t", err->dN_mean);
	}
	for (int c = 0; pair && c < 3; c++)
		print_num("\t", pair->drift[c]);
	putchar('\n');
}

static void note_transient(const char *who, double omega, const struct shcap_lag_result *r)
{
	if (omega == 0)
		tool_note("%ssteady shear: D^ at t = %g, means over t = %g to %g; phase lag undefined",
		          who, r->t_end, r->t_start, r->t_end);
	else
		tool_note("%stransient: %d period%s (%s); %d whole period%s from t = %g, %d peaks",
		          who, r->skip_periods, r->skip_periods == 1 ? "" : "s",
		          r->auto_skip ? "detected" : "given", r->periods, r->periods == 1 ? "" : "s",
		          r->t_start, r->n_peaks);
}

/* Several bodies: each analysed as one, a line each; a pair's drift. */
static void lag_bodies(const struct opts *o, shcap_h5 *f, const struct shcap_lag_input *in,
                       int argc, char **argv)
{
	const int nb = in->nbody;
	struct shcap_lag_result *r = calloc((size_t)nb, sizeof *r);
	struct shcap_lag_error *err = calloc((size_t)nb, sizeof *err);
	struct shcap_lag_pair pair;
	int st, has_pair = nb == 2 && in->relative;

	if (!r || !err)
		tool_die(SHCAP_ENOMEM, NULL, "out of memory for %d bodies", nb);
	for (int b = 0; b < nb; b++) {
		struct shcap_lag_input one;
		shcap_lag_body(in, b, &one);
		if ((st = shcap_lag_analyse(&one.series, &o->par, &r[b])))
			tool_die(st, shcap_h5_name(f), "body %d: %s", b + 1, shcap_errmsg());
		if (in->has_estimate && (st = shcap_lag_estimate(&one, &o->par, &r[b], &err[b])))
			fprintf(stderr, "%s: %s: body %d: error estimate: %s; the errors are nan\n",
			        tool_name, shcap_h5_name(f), b + 1, shcap_errmsg());
	}
	if (has_pair && (st = shcap_lag_pair(in, r, &pair)))
		tool_die(st, shcap_h5_name(f), NULL);
	if (o->out) {
		shcap_h5 *g = tool_create(o->out);
		if ((st = shcap_lag_write_bodies(f, in, &o->par, r, in->has_estimate ? err : NULL,
		                                 has_pair ? &pair : NULL, g)) ||
		    (st = shcap_h5_stamp(g, f, argc, argv)))
			tool_die(st, shcap_h5_name(g), NULL);
		tool_commit(g);
	}
	for (int b = 0; b < nb; b++) {
		struct shcap_lag_input one;
		char who[32];
		shcap_lag_body(in, b, &one);
		print_line(o->header && b == 0, b + 1, &one, &r[b], in->has_estimate ? &err[b] : NULL,
		           has_pair ? &pair : NULL);
		snprintf(who, sizeof who, "body %d: ", b + 1);
		note_transient(who, in->omega, &r[b]);
	}
	free(r), free(err);
}

int main(int argc, char **argv)
{
	struct opts o = { { 0, 0, 1, SHCAP_LAG_TOL }, 1, 0, 0, "-", NULL, "d_hat" };
	struct shcap_lag_input in;
	struct shcap_lag_result r;
	struct shcap_lag_error err;
	shcap_h5 *f;
	int st;

	tool_init(argv[0], usage);
	parse(argc, argv, &o);
	f = tool_open(o.in);
	if (o.out) /* before the work: an output that is the input is refused at once */
		tool_check_output(o.out);
	if ((st = shcap_lag_read_measure(f, o.measure, &in)))
		tool_die(st, shcap_h5_name(f), NULL);
	o.par.omega = in.omega;
	if (in.nbody > 1) {
		lag_bodies(&o, f, &in, argc, argv);
		shcap_h5_close(f);
		shcap_lag_input_free(&in);
		return 0;
	}
	if ((st = shcap_lag_analyse(&in.series, &o.par, &r)))
		tool_die(st, shcap_h5_name(f), NULL);
	/* a companion that cannot be analysed leaves the errors nan, the results stand */
	if (in.has_estimate && (st = shcap_lag_estimate(&in, &o.par, &r, &err)))
		fprintf(stderr, "%s: %s: error estimate: %s; the errors are nan\n", tool_name,
		        shcap_h5_name(f), shcap_errmsg());
	if (o.out)
		write_output(&o, f, &in, &r, in.has_estimate ? &err : NULL, argc, argv);
	print_line(o.header, 0, &in, &r, in.has_estimate ? &err : NULL, NULL);
	note_transient("", in.omega, &r);
	shcap_h5_close(f);
	shcap_lag_input_free(&in);
	return 0;
}
