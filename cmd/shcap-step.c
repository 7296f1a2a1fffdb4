/* shcap-step: step a capsule through its scene and write its history (shcap-step(1)). */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "estimate.h"
#include "h5io.h"
#include "membrane.h"
#include "mesh.h"
#include "run.h"
#include "params.h"
#include "status.h"
#include "stepper.h"
#include "tool.h"

static const char usage[] =
	"usage: shcap-step [-hqV] [--ca CA] [--omega W] [--flow shear|none] [--no-wall]\n"
	"                  [--law neo-hookean|skalak|tension] [--skalak-c C] [--lambda L]\n"
	"                  [--bending KB [--spontaneous-curvature C0]] [--gravity GX,GY,GZ]\n"
	"                  [--t-end T | --periods N] [--dt-out DT] [--tol TOL]\n"
	"                  [--method NAME] [--quad-tol E] [--threads N]\n"
	"                  [--max-volume-drift E] [--max-top-energy E] [--estimate]\n"
	"                  [--operator FILE] [--contact-gap G] [--resume]\n"
	"                  [-o file] [file]\n";

static const char help[] =
	"Step the capsule of a mesh file (or standard input) through an oscillating shear\n"
	"flow gamma(t) = cos(W t) above a plane wall at y = 0 and write its states.\n"
	"Units: length a, time 1/gamma_max, tension Gs; Ca = mu gamma_max a / Gs.\n"
	"With --flow none the capsule relaxes without flow, time in units mu a / Gs.\n"
	"\n"
	"      --ca=CA              capillary number, > 0 (required in shear)\n"
	"      --omega=W            shear frequency omega/gamma_max, >= 0 (default 0: steady)\n"
	"      --flow=FLOW          shear (default) or none: relaxation, no --ca, --omega\n"
	"      --no-wall            unbounded flow: no wall, no image terms\n"
	"      --law=LAW            neo-hookean (default), skalak, or tension (a drop: Ca =\n"
	"                           mu gamma_max a / sigma, tension unit sigma)\n"
	"      --skalak-c=C         Skalak area-dilation parameter (default 1)\n"
	"      --lambda=L           viscosity ratio inside/outside, 0.01..1000 (default 1;\n"
	"                           other values solve an integral equation: 3 to 9x slower)\n"
	"      --bending=KB         Helfrich bending modulus, units Gs a^2 (sigma a^2 for a\n"
	"                           drop), 0..1000 (default 0: no bending term)\n"
	"      --spontaneous-curvature=C0\n"
	"                           spontaneous curvature, units 1/a, -100..100 (default 0;\n"
	"                           a sphere of radius R is bending-free at C0 = 2/R)\n"
	"      --gravity=GX,GY,GZ   density difference as a vector Bond number G = (rho_in -\n"
	"                           rho_out) g a^2/Gs (/sigma for a drop), |G| <= 100; onto\n"
	"                           the wall: 0,-B,0 (default 0,0,0: no settling)\n"
	"      --t-end=T            final time (default 10 in steady shear)\n"
	"      --periods=N          final time N 2 pi / W (default 5 when W > 0)\n"
	"      --dt-out=DT          output interval (default T/40, or 0.1 in steady shear)\n"
	"      --tol=TOL            absolute error per step, units a (default 1e-5)\n"
	"      --method=NAME        imex4 (default), imex3, imex2, rkf45, rkck or rk8pd\n"
	"      --quad-tol=E         integrate on the lowest quadrature degree that keeps all\n"
	"                           but E of the load (default 1e-5; 0: the fine degree)\n"
	"      --threads=N          OpenMP threads (default: OMP_NUM_THREADS or all cores)\n"
	"      --max-volume-drift=E stop when |V/V0 - 1| > E (default 1e-2)\n"
	"      --max-top-energy=E   stop when the top two degrees hold more than E of the\n"
	"                           shape's energy (default 1e-3)\n"
	"      --estimate           also estimate the run's error in space and time (a\n"
	"                           companion at degree max(4, p/2), about 1.2x the cost;\n"
	"                           shcap-moments and shcap-lag report the errors)\n"
	"      --operator=FILE      the implicit methods' dense operator of a reference\n"
	"                           that is not a sphere: read from FILE when it holds this\n"
	"                           mesh's and scene's (any Ca), else measured and written\n"
	"                           there; a file of another mesh or scene is refused\n"
	"      --contact-gap=G      several bodies: stop (exit 3) when two surfaces come\n"
	"                           closer than G, units a (default 1e-3)\n"
	"      --resume             continue the unfinished run in FILE.partial (needs -o)\n"
	"  -o, --output=FILE        write FILE (default -, standard output)\n"
	"  -q, --quiet              no progress display\n"
	"  -h, --help               print this help and exit\n"
	"  -V, --version            print the version and exit\n";

enum {
	OPT_CA = 256, OPT_OMEGA, OPT_FLOW, OPT_NO_WALL, OPT_LAW, OPT_SKALAK_C, OPT_LAMBDA,
	OPT_T_END, OPT_PERIODS, OPT_DT_OUT, OPT_TOL, OPT_METHOD, OPT_THREADS, OPT_RESUME,
	OPT_DRIFT, OPT_TOP, OPT_QUAD_TOL, OPT_BENDING, OPT_C0, OPT_ESTIMATE, OPT_OPERATOR,
	OPT_GRAVITY, OPT_CONTACT_GAP
};

static const struct option longopts[] = {
	{ "ca", required_argument, NULL, OPT_CA },
	{ "omega", required_argument, NULL, OPT_OMEGA },
	{ "no-wall", no_argument, NULL, OPT_NO_WALL },
	{ "law", required_argument, NULL, OPT_LAW },
	{ "flow", required_argument, NULL, OPT_FLOW },
	{ "skalak-c", required_argument, NULL, OPT_SKALAK_C },
	{ "lambda", required_argument, NULL, OPT_LAMBDA },
	{ "bending", required_argument, NULL, OPT_BENDING },
	{ "spontaneous-curvature", required_argument, NULL, OPT_C0 },
	{ "gravity", required_argument, NULL, OPT_GRAVITY },
	{ "t-end", required_argument, NULL, OPT_T_END },
	{ "periods", required_argument, NULL, OPT_PERIODS },
	{ "dt-out", required_argument, NULL, OPT_DT_OUT },
	{ "tol", required_argument, NULL, OPT_TOL },
	{ "method", required_argument, NULL, OPT_METHOD },
	{ "quad-tol", required_argument, NULL, OPT_QUAD_TOL },
	{ "threads", required_argument, NULL, OPT_THREADS },
	{ "max-volume-drift", required_argument, NULL, OPT_DRIFT },
	{ "max-top-energy", required_argument, NULL, OPT_TOP },
	{ "estimate", no_argument, NULL, OPT_ESTIMATE },
	{ "operator", required_argument, NULL, OPT_OPERATOR },
	{ "contact-gap", required_argument, NULL, OPT_CONTACT_GAP },
	{ "resume", no_argument, NULL, OPT_RESUME },
	{ "output", required_argument, NULL, 'o' },
	{ "quiet", no_argument, NULL, 'q' },
	{ "help", no_argument, NULL, 'h' },
	{ "version", no_argument, NULL, 'V' },
	{ NULL, 0, NULL, 0 }
};

struct options {
	struct shcap_run_params par;
	double periods;
	int threads, resume;
	const char *in, *out;
};

static void parse_choice(int c, struct options *o)
{
	if (c == OPT_FLOW) {
		if (!strcmp(optarg, "shear"))
			o->par.scene.flow = SHCAP_FLOW_SHEAR;
		else if (!strcmp(optarg, "none"))
			o->par.scene.flow = SHCAP_FLOW_NONE;
		else
			tool_usage("--flow: expected shear or none, got '%s'", optarg);
	} else if (c == OPT_LAW) {
		if (!strcmp(optarg, "neo-hookean"))
			o->par.scene.law = SHCAP_LAW_NEOHOOKEAN;
		else if (!strcmp(optarg, "skalak"))
			o->par.scene.law = SHCAP_LAW_SKALAK;
		else if (!strcmp(optarg, "tension"))
			o->par.scene.law = SHCAP_LAW_TENSION;
		else
			tool_usage("--law: expected neo-hookean, skalak or tension, got '%s'", optarg);
	} else if ((o->par.method = shcap_stepper_method_parse(optarg)) < 0) {
		tool_usage("--method: expected imex4, imex3, imex2, rkf45, rkck or rk8pd, "
		           "got '%s'", optarg);
	}
}

/* Derived defaults and consistency, before any work starts. */
static void finish_options(struct options *o)
{
	struct shcap_run_params *p = &o->par;
	double T = p->scene.omega > 0 ? 2 * M_PI / p->scene.omega : 0;

	if (p->scene.flow == SHCAP_FLOW_NONE) {
		/* relaxation: the velocity scale is Gs/mu, so Ca is 1 and time is in mu a/Gs */
		if (p->scene.ca > 0 || p->scene.omega > 0 || o->periods > 0)
			tool_usage("--flow none has no shear: no --ca, --omega or --periods (time "
			           "is in units mu a/Gs)");
		p->scene.ca = 1;
	}
	if (!(p->scene.ca > 0))
		tool_usage("--ca is required");
	if (p->scene.c0 != 0 && !(p->scene.kb > 0))
		tool_usage("--spontaneous-curvature needs a bending modulus (--bending KB > 0)");
	if (o->periods > 0 && T == 0)
		tool_usage("--periods needs an oscillating shear (--omega > 0)");
	if (o->periods > 0 && p->t_end > 0)
		tool_usage("--t-end and --periods are exclusive");
	if (o->periods > 0)
		p->t_end = o->periods * T;
	if (!(p->t_end > 0))
		p->t_end = T > 0 ? 5 * T : 10;
	if (!(p->dt_out > 0))
		p->dt_out = T > 0 ? T / 40 : 0.1;
	/* derived from a tiny --omega, the end and the outputs escape their options' ranges */
	if (!(p->t_end <= SHCAP_PARAMS_T_END_MAX))
		tool_usage("%g periods at --omega %g end at t = %g, beyond %g (the largest "
		           "--t-end)", o->periods > 0 ? o->periods : 5, p->scene.omega, p->t_end,
		           SHCAP_PARAMS_T_END_MAX);
	if (!(p->t_end / p->dt_out <= SHCAP_PARAMS_OUTPUTS_MAX))
		tool_usage("--dt-out %g up to t = %g would store %.3g states, more than %g "
		           "(give a larger --dt-out)", p->dt_out, p->t_end, p->t_end / p->dt_out,
		           SHCAP_PARAMS_OUTPUTS_MAX);
	if (o->resume && (!o->out || !strcmp(o->out, "-")))
		tool_usage("--resume needs -o FILE (it continues FILE.partial)");
	if (!o->out)
		o->out = "-";
}

/* A number of /scene: within its attribute's range (scene.h), the same the reader holds
 * a file to. */
static void scene_number(const char *name, double *out)
{
	const struct shcap_params_attr *a = shcap_params_attr(name);

	tool_parse_double(a->option, optarg, a->min, a->max, out);
}

/* --gravity GX,GY,GZ: three numbers separated by commas, each whole, of a length within
 * /scene@gravity's range (params.h). */
static void parse_gravity(double *g)
{
	const struct shcap_params_attr *a = shcap_params_attr("gravity");
	const char *s = optarg;
	char *end;
	double len;

	for (int k = 0; k < 3; k++) {
		errno = 0;
		g[k] = strtod(s, &end);
		if (end == s || errno == ERANGE || !isfinite(g[k]) || *end != (k < 2 ? ',' : 0))
			tool_usage("--gravity: expected three finite numbers GX,GY,GZ, got '%s'",
			           optarg);
		s = end + 1;
	}
	len = sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
	if (!(len <= a->max))
		tool_usage("--gravity: |G| = %g is beyond %g, got '%s'", len, a->max, optarg);
}

static void parse(int argc, char **argv, struct options *o)
{
	struct shcap_run_params *p = &o->par;
	int c;

	while ((c = getopt_long(argc, argv, ":o:qhV", longopts, NULL)) != -1) {
		switch (c) {
		case OPT_CA: scene_number("ca", &p->scene.ca); break;
		case OPT_OMEGA: scene_number("omega", &p->scene.omega); break;
		case OPT_NO_WALL: p->scene.wall = 0; break;
		case OPT_LAW: case OPT_METHOD: case OPT_FLOW: parse_choice(c, o); break;
		case OPT_SKALAK_C: scene_number("skalak_c", &p->scene.skalak_c); break;
		case OPT_LAMBDA: scene_number("lambda", &p->scene.lambda); break;
		case OPT_BENDING: scene_number("bending", &p->scene.kb); break;
		case OPT_C0: scene_number("spontaneous_curvature", &p->scene.c0); break;
		case OPT_GRAVITY: parse_gravity(p->scene.gravity); break;
		case OPT_T_END: scene_number("t_end", &p->t_end); break;
		case OPT_PERIODS: tool_parse_double("--periods", optarg, 1e-6, 1e6, &o->periods); break;
		case OPT_DT_OUT: scene_number("dt_out", &p->dt_out); break;
		case OPT_TOL: scene_number("tol", &p->tol); break;
		case OPT_QUAD_TOL: scene_number("quad_tol", &p->quad_tol); break;
		case OPT_CONTACT_GAP: scene_number("contact_gap", &p->contact_gap); break;
		case OPT_THREADS: tool_parse_int("--threads", optarg, 1, 1024, &o->threads); break;
		case OPT_DRIFT: scene_number("max_volume_drift", &p->limits.max_volume_drift); break;
		case OPT_TOP: scene_number("max_top_energy", &p->limits.max_top_energy); break;
		case OPT_ESTIMATE: p->estimate = 1; break;
		case OPT_OPERATOR: p->operator_path = optarg; break;
		case OPT_RESUME: o->resume = 1; break;
		case 'o': o->out = optarg; break;
		case 'q': tool_quiet = 1; break;
		case 'h': tool_help(help);
		case 'V': tool_version();
		default: tool_getopt_error(c, argv);
		}
	}
	if (optind + 1 < argc)
		tool_usage("unexpected argument '%s'", argv[optind + 1]);
	o->in = optind < argc ? argv[optind] : "-";
	finish_options(o);
}

static volatile sig_atomic_t stop_requested;

static void on_stop(int sig)
{
	(void)sig;
	stop_requested = 1;
}

/* SIGINT/SIGTERM/SIGHUP stop after the current step: the partial file stays for --resume. */
static void catch_stop_signals(void)
{
	struct sigaction sa;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_stop;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGHUP, &sa, NULL);
}

struct progress { double t_end, t0_wall; int shown; };

static void show_progress(void *ctx, double t, const struct shcap_stepper_stats *s)
{
	struct progress *pr = ctx;
	struct timespec ts;
	double wall, rate;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	wall = ts.tv_sec + 1e-9 * ts.tv_nsec;
	if (pr->t0_wall == 0)
		pr->t0_wall = wall;
	rate = wall > pr->t0_wall ? t / (wall - pr->t0_wall) : 0;
	fprintf(stderr, "\r%s: t = %.4g / %.4g, %ld steps, %.3g time units/s, %.0f s left   ",
	        tool_name, t, pr->t_end, s->steps, rate, rate > 0 ? (pr->t_end - t) / rate : 0);
	pr->shown = 1;
}

/* Open the input and the output: a new run copies /mesh along; a resumed run reopens
 * OUT.partial, which holds its own mesh. The mesh gives the scene its height. */
static shcap_h5 *open_files(struct options *o, int argc, char **argv, shcap_mesh **mesh)
{
	shcap_h5 *in = NULL, *out;
	int st;

	if (o->resume) {
		if ((st = shcap_h5_reopen_partial(o->out, &out)))
			tool_die(st, o->out, NULL);
	} else {
		in = tool_open(o->in);
		out = tool_create(o->out);
	}
	if ((st = shcap_mesh_read(in ? in : out, mesh)))
		tool_die(st, in ? shcap_h5_name(in) : o->out, NULL);
	o->par.height = (*mesh)->height;
	if (o->par.estimate && shcap_estimate_degree((*mesh)->p) < 0)
		tool_refuse(in ? shcap_h5_name(in) : o->out, "--estimate needs a mesh of degree p "
		            ">= %d (its companion is at max(4, p/2)); this one has p = %d",
		            SHCAP_ESTIMATE_PMIN, (*mesh)->p);
	if ((st = shcap_params_check(&o->par)))
		tool_die(SHCAP_EFORMAT, in ? shcap_h5_name(in) : o->out, NULL);
	/* refuse a mismatched resume before the history records it: options that contradict
	 * the run are a usage error */
	if (!in && (st = shcap_run_check_resume(out, &o->par)))
		st == SHCAP_EINVAL ? tool_refuse(o->out, NULL) : tool_die(st, o->out, NULL);
	if (in && (st = shcap_h5_copy(in, "/mesh", out)))
		tool_die(st, shcap_h5_name(out), NULL);
	if ((st = shcap_h5_stamp(out, in, argc, argv)))
		tool_die(st, shcap_h5_name(out), NULL);
	shcap_h5_close(in);
	return out;
}

int main(int argc, char **argv)
{
	struct options o = { 0 };
	struct progress pr = { 0 };
	struct shcap_run_report rep;
	shcap_mesh *mesh;
	shcap_h5 *out;
	int st;

	tool_init(argv[0], usage);
	shcap_params_defaults(&o.par);
	parse(argc, argv, &o);
#ifdef _OPENMP
	if (o.threads > 0)
		omp_set_num_threads(o.threads);
#endif
	out = open_files(&o, argc, argv, &mesh);
	catch_stop_signals();
	pr.t_end = o.par.t_end;
	st = shcap_run_execute(out, mesh, &o.par, o.resume, &stop_requested,
	                       !tool_quiet && isatty(2) ? show_progress : NULL, &pr, &rep);
	if (pr.shown)
		fputc('\n', stderr);
	shcap_mesh_free(mesh);
	if (st == SHCAP_EUNSTABLE || st == SHCAP_EINTR) {
		const char *keep = shcap_h5_tmpname(out);
		fprintf(stderr, "%s: %s: %s\n", tool_name, o.out, shcap_errmsg());
		if (!keep) /* standard output: nothing to keep */
			return tool_exit_status(st);
		int fst = shcap_h5_flush(out);
		if (fst)
			tool_die(fst, keep, NULL);
		fprintf(stderr, "%s: %s: the %zu states up to t = %.6g are kept in %s%s\n",
		        tool_name, o.out, rep.outputs, rep.t, keep,
		        st == SHCAP_EINTR ? " (continue with --resume)" : "");
		tool_keep(out);
		return tool_exit_status(st);
	}
	/* a refused or unreadable operator file: its name, not the output's */
	if (st && o.par.operator_path &&
	    !strncmp(shcap_errmsg(), o.par.operator_path, strlen(o.par.operator_path)) &&
	    !strncmp(shcap_errmsg() + strlen(o.par.operator_path), ": ", 2))
		tool_die(st, o.par.operator_path, "%s",
		         shcap_errmsg() + strlen(o.par.operator_path) + 2);
	if (st)
		tool_die(st, o.out, NULL);
	tool_commit(out);
	if (o.par.estimate && strcmp(rep.estimate_status, "complete"))
		fprintf(stderr, "%s: %s: warning: no error estimate: %s\n", tool_name, o.out,
		        rep.estimate_status);
	else if (o.par.estimate)
		tool_note("%s: error estimate: companion %ld steps, %ld evaluations, %.1f s",
		          o.out, rep.estimate_steps, rep.estimate_evals, rep.estimate_seconds);
	tool_note("%s: t = %g reached in %ld steps (%ld rejected), %ld evaluations, %.1f s; "
	          "terms: %s", o.out, rep.t, rep.stats.steps, rep.stats.rejected,
	          rep.stats.rhs_evals, rep.wall_seconds, rep.terms);
	return 0;
}
