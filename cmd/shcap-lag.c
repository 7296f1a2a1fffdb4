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
	"usage: shcap-lag [-hqV] [--skip-periods N | --auto [--tolerance TOL]] [--no-header]\n"
	"                 [-o file] [file]\n";

static const char help[] =
	"Analyse the /moments of a run (from shcap-moments): peak deformation index, phase\n"
	"lag behind the shear, mean migration velocity and mean normal stress difference\n"
	"over whole periods after the transient. Prints one tab-separated line\n"
	"    ca omega height d_hat_peak phase_lag u_lat_mean dN_mean periods_used\n"
	"after a header line (see shcap-lag(1)).\n"
	"\n"
	"      --skip-periods=N     periods taken as transient (default 1)\n"
	"      --auto               detect the transient: it ends with the first period\n"
	"                           whose peak D^ is within TOL of the next period's\n"
	"      --tolerance=TOL      relative tolerance of --auto (default 0.01)\n"
	"      --no-header          print the line without the header\n"
	"  -o, --output=FILE        also write FILE with group /lag and the input's groups\n"
	"  -q, --quiet              do not say which transient was used\n"
	"  -h, --help               print this help and exit\n"
	"  -V, --version            print the version and exit\n"
	"\n"
	"FILE is the output of shcap-moments (default -, standard input).\n";

enum { OPT_SKIP = 256, OPT_AUTO, OPT_TOL, OPT_NOHEADER };

static const struct option longopts[] = {
	{ "skip-periods", required_argument, NULL, OPT_SKIP },
	{ "auto", no_argument, NULL, OPT_AUTO },
	{ "tolerance", required_argument, NULL, OPT_TOL },
	{ "no-header", no_argument, NULL, OPT_NOHEADER },
	{ "output", required_argument, NULL, 'o' },
	{ "quiet", no_argument, NULL, 'q' },
	{ "help", no_argument, NULL, 'h' },
	{ "version", no_argument, NULL, 'V' },
	{ NULL, 0, NULL, 0 }
};

struct opts {
	struct shcap_lag_params par;
	int header, skip_given, tol_given;
	const char *in, *out;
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
	if (o->out && !strcmp(o->out, "-"))
		tool_usage("-o -: the table goes to standard output; name a file");
}

/* The first of the attributes obj@name found, else NaN. */
static double attr_or_nan(shcap_h5 *f, const char *obj1, const char *obj2, const char *name)
{
	const char *objs[2] = { obj1, obj2 };
	double v;

	for (int i = 0; i < 2; i++)
		if (objs[i] && shcap_h5_has(f, objs[i]) && shcap_h5_has_attr(f, objs[i], name) &&
		    !shcap_h5_get_double(f, objs[i], name, &v))
			return v;
	return NAN;
}

struct series {
	size_t n;
	double *t, *d_hat, *h, *dN, *centroid;
	double ca, omega, height;
};

static double *read_1d(shcap_h5 *f, const char *path, size_t n, int optional)
{
	size_t dims[SHCAP_H5_MAXRANK];
	int rank, st;
	double *v;

	if (optional && !shcap_h5_has(f, path))
		return NULL;
	if ((st = shcap_h5_shape(f, path, &rank, dims)))
		tool_die(st, shcap_h5_name(f), NULL);
	if (rank != 1 || dims[0] != n)
		tool_die(SHCAP_EFORMAT, shcap_h5_name(f), "dataset %s has the wrong shape, "
		         "expected %zu", path, n);
	v = malloc(n * sizeof *v);
	if (!v)
		tool_die(SHCAP_ENOMEM, NULL, "out of memory");
	if ((st = shcap_h5_read_doubles(f, path, 1, dims, v)))
		tool_die(st, shcap_h5_name(f), NULL);
	return v;
}

static void read_series(shcap_h5 *f, struct series *s)
{
	const char *file = shcap_h5_name(f);
	size_t dims[SHCAP_H5_MAXRANK];
	int rank, st;

	if (!shcap_h5_has(f, "/moments"))
		tool_die(SHCAP_EFORMAT, file, "no group /moments (run shcap-moments first)");
	s->omega = attr_or_nan(f, "/moments", "/scene", "omega");
	s->ca = attr_or_nan(f, "/moments", "/scene", "ca");
	s->height = attr_or_nan(f, "/scene", "/mesh", "height");
	if (isnan(s->omega))
		tool_die(SHCAP_EFORMAT, file, "no attribute omega in /moments or /scene: not the "
		         "moments of a run");
	if ((st = shcap_h5_shape(f, "/moments/t", &rank, dims)))
		tool_die(st, file, NULL);
	if (rank != 1 || dims[0] < 2)
		tool_die(SHCAP_EFORMAT, file, "/moments/t: need a series of 2 or more times");
	s->n = dims[0];
	s->t = read_1d(f, "/moments/t", s->n, 0);
	s->d_hat = read_1d(f, "/moments/d_hat", s->n, 0);
	s->dN = read_1d(f, "/moments/dN", s->n, 1);
	if (shcap_h5_has(f, "/moments/centroid")) {
		size_t want[2] = { s->n, 3 };
		s->centroid = malloc(3 * s->n * sizeof(double));
		s->h = malloc(s->n * sizeof(double));
		if (!s->centroid || !s->h)
			tool_die(SHCAP_ENOMEM, NULL, "out of memory");
		if ((st = shcap_h5_read_doubles(f, "/moments/centroid", 2, want, s->centroid)))
			tool_die(st, file, NULL);
		for (size_t i = 0; i < s->n; i++)
			s->h[i] = s->centroid[3 * i + 1];
	}
}

static void print_num(const char *sep, double v)
{
	if (isnan(v))
		printf("%snan", sep);
	else
		printf("%s%.12g", sep, v);
}

static void write_output(const struct opts *o, shcap_h5 *src, const struct series *s,
                         const struct shcap_lag_result *r, int argc, char **argv)
{
	static const char *groups[] = { "/mesh", "/scene", "/run", "/moments" };
	shcap_h5 *g = tool_create(o->out);
	const char *L = "/lag";
	int st = 0;

	for (size_t i = 0; i < sizeof groups / sizeof groups[0] && !st; i++)
		if (shcap_h5_has(src, groups[i]))
			st = shcap_h5_copy(src, groups[i], g);
	if (!st) st = shcap_h5_mkgroup(g, L);
	if (!st) st = shcap_h5_set_double(g, L, "ca", s->ca, "1");
	if (!st) st = shcap_h5_set_double(g, L, "omega", s->omega, "1");
	if (!st) st = shcap_h5_set_double(g, L, "height", s->height, "a");
	if (!st) st = shcap_h5_set_double(g, L, "d_hat_peak", r->d_hat_peak, "1");
	if (!st) st = shcap_h5_set_double(g, L, "d_hat_max", r->d_hat_max, "1");
	if (!st) st = shcap_h5_set_double(g, L, "phase_lag", r->phase_lag, "1");
	if (!st) st = shcap_h5_set_double(g, L, "u_lat_mean", r->u_lat_mean, "a*gamma_max");
	if (!st) st = shcap_h5_set_double(g, L, "dN_mean", r->dN_mean, "1");
	if (!st) st = shcap_h5_set_int(g, L, "periods_used", r->periods, NULL);
	if (!st) st = shcap_h5_set_int(g, L, "skip_periods", r->skip_periods, NULL);
	if (!st) st = shcap_h5_set_string(g, L, "transient", r->auto_skip ? "auto" : "given");
	if (!st && r->auto_skip)
		st = shcap_h5_set_double(g, L, "tolerance", o->par.tol, "1");
	if (!st) st = shcap_h5_set_int(g, L, "n_peaks", r->n_peaks, NULL);
	if (!st) st = shcap_h5_set_double(g, L, "period", r->period, "1/gamma_max");
	if (!st) st = shcap_h5_set_double(g, L, "t_start", r->t_start, "1/gamma_max");
	if (!st) st = shcap_h5_set_double(g, L, "t_end", r->t_end, "1/gamma_max");
	if (!st && r->periods > 0) {
		/* the peaks used, one per half period that has one */
		struct shcap_lag_series ls = { s->n, s->t, s->d_hat, s->h, s->dN };
		size_t nh = 2 * (size_t)r->periods, k = 0;
		double *tp = malloc(5 * nh * sizeof *tp), *vp = tp + nh, *lag = vp + nh;
		double *ot = lag + nh, *ov = ot + nh;
		if (!tp)
			tool_die(SHCAP_ENOMEM, NULL, "out of memory");
		st = shcap_lag_peaks(&ls, s->omega, r->t_start, (int)nh, tp, vp);
		for (size_t j = 0; j < nh && !st; j++)
			if (!isnan(vp[j])) {
				ot[k] = tp[j];
				ov[k] = vp[j];
				lag[k++] = (tp[j] - (r->t_start + 0.5 * j * r->period)) / r->period;
			}
		if (!st) st = shcap_h5_write_doubles(g, "/lag/peak_t", 1, &k, ot, "1/gamma_max");
		if (!st) st = shcap_h5_write_doubles(g, "/lag/peak_d_hat", 1, &k, ov, "1");
		if (!st) st = shcap_h5_write_doubles(g, "/lag/peak_lag", 1, &k, lag, "1");
		free(tp);
	}
	if (!st)
		st = shcap_h5_stamp(g, src, argc, argv);
	if (st)
		tool_die(st, shcap_h5_name(g), NULL);
	tool_commit(g);
}

int main(int argc, char **argv)
{
	struct opts o = { { 0, 0, 1, SHCAP_LAG_TOL }, 1, 0, 0, "-", NULL };
	struct series s = { 0 };
	struct shcap_lag_result r;
	shcap_h5 *f;
	int st;

	tool_init(argv[0], usage);
	parse(argc, argv, &o);
	f = tool_open(o.in);
	read_series(f, &s);
	{
		struct shcap_lag_series ls = { s.n, s.t, s.d_hat, s.h, s.dN };
		o.par.omega = s.omega;
		if ((st = shcap_lag_analyse(&ls, &o.par, &r)))
			tool_die(st, shcap_h5_name(f), NULL);
	}
	if (o.out)
		write_output(&o, f, &s, &r, argc, argv);
	if (o.header)
		printf("ca\tomega\theight\td_hat_peak\tphase_lag\tu_lat_mean\tdN_mean\tperiods_used\n");
	print_num("", s.ca);
	print_num("\t", s.omega);
	print_num("\t", s.height);
	print_num("\t", r.d_hat_peak);
	print_num("\t", r.phase_lag);
	print_num("\t", r.u_lat_mean);
	print_num("\t", r.dN_mean);
	printf("\t%d\n", r.periods);
	if (s.omega == 0)
		tool_note("steady shear: D^ at t = %g, means over t = %g to %g; phase lag undefined",
		          r.t_end, r.t_start, r.t_end);
	else
		tool_note("transient: %d period%s (%s); %d whole period%s from t = %g, %d peaks",
		          r.skip_periods, r.skip_periods == 1 ? "" : "s",
		          r.auto_skip ? "detected" : "given", r.periods, r.periods == 1 ? "" : "s",
		          r.t_start, r.n_peaks);
	shcap_h5_close(f);
	free(s.t), free(s.d_hat), free(s.h), free(s.dN), free(s.centroid);
	return 0;
}
