/* shcap-moments: measured quantities of every stored state of a run, group /moments
 * (shcap-moments(1)). */
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "h5io.h"
#include "moments.h"
#include "status.h"
#include "tool.h"

static const char usage[] =
	"usage: shcap-moments [-hqV] [--tsv] [--keep-state] [-o file] [file]\n";

static const char help[] =
	"Measure every stored state of a run (or the initial state of a mesh file): volume,\n"
	"area, centroids, velocity, stresslet, normal stress difference, deformation index\n"
	"and Taylor parameter. Writes group /moments, with /mesh, /scene and /run, to a new\n"
	"shcap file (see shcap-moments(1) and shcap(5)). A run of shcap-step --estimate\n"
	"also gets the estimated absolute error NAME_err of each quantity. A run of several\n"
	"bodies is measured body by body, with the suspension's totals (shcap-moments(1)).\n"
	"\n"
	"      --tsv                print a table with a header line on standard output;\n"
	"                           no shcap file is written unless -o is given; with an\n"
	"                           estimate, NAME_err columns follow the others;\n"
	"                           several bodies: a line per state and body, a\n"
	"                           column body (1..N) after t, the totals after\n"
	"                           the body's columns\n"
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

/* The moments of the run src; res also holds, after its nt entries, those of the
 * companions of est (nt each) when est->complete. */
static void write_output(const char *out, shcap_h5 *f,
                         const struct shcap_moments_source *src,
                         const struct shcap_moments_estimate *est,
                         const struct shcap_moments *res, int keep, int argc, char **argv)
{
	shcap_h5 *g = tool_create(out);
	int st;

	const size_t n = src->nt * src->nbody;
	if ((st = shcap_moments_write(f, src, res, keep, g)) ||
	    (est->complete && (st = shcap_moments_estimate_write(src, est, res, res + n,
	                                                         res + 2 * n, g))) ||
	    (st = shcap_h5_stamp(g, f, argc, argv)))
		tool_die(st, shcap_h5_name(g), NULL);
	tool_commit(g);
}

/* The companions of the estimate into res_space and res_time; a companion that cannot
 * be measured (a degenerate surface) leaves the run's moments without an estimate. */
static void measure_estimate(shcap_h5 *f, struct shcap_moments_estimate *est,
                             struct shcap_moments *res_space, struct shcap_moments *res_time)
{
	int st;

	if (est->present && !est->complete)
		fprintf(stderr, "%s: %s: /estimate is not complete (%s): no error estimate "
		        "written\n", tool_name, shcap_h5_name(f), est->status ? est->status : "?");
	if (!est->complete)
		return;
	if ((st = shcap_moments_measure(f, &est->space, res_space)) ||
	    (st = shcap_moments_measure(f, &est->time, res_time))) {
		if (st != SHCAP_ENUMERIC)
			tool_die(st, shcap_h5_name(f), NULL);
		fprintf(stderr, "%s: %s: %s: no error estimate written\n", tool_name,
		        shcap_h5_name(f), shcap_errmsg());
		est->complete = 0;
	}
}

/* ", of 2 bodies" for several, "" for one (today's line). */
static const char *bodies_note(const struct shcap_moments_source *src)
{
	static char s[32];

	if (src->nbody == 1)
		return "";
	snprintf(s, sizeof s, " of %d bodies", src->nbody);
	return s;
}

static const char *const xyz[] = { "x", "y", "z" };
static const int sym[6][2] = { { 0, 0 }, { 0, 1 }, { 0, 2 }, { 1, 1 }, { 1, 2 }, { 2, 2 } };

/* The columns of q, NAME or NAME_x... (the stresslet NAME_xx, xy, xz, yy, yz, zz; the
 * gap's pair NAME_1, NAME_2), each with suffix. */
static void print_names(const struct shcap_moments_quantity *q, const char *suffix,
                        const char **sep)
{
	for (int c = 0; c < (q->ncomp == 9 ? 6 : q->ncomp); c++, *sep = "\t") {
		printf("%s%s", *sep, q->name);
		if (q->ncomp == 2)
			printf("_%d", c + 1);
		else if (q->ncomp == 3)
			printf("_%s", xyz[c]);
		else if (q->ncomp == 9)
			printf("_%s%s", xyz[sym[c][0]], xyz[sym[c][1]]);
		printf("%s", suffix);
	}
}

/* The values v[ncomp] of q in those columns, nan for all when !ok. */
static void print_values(const struct shcap_moments_quantity *q, const double *v, int ok,
                         const char **sep)
{
	for (int c = 0; c < (q->ncomp == 9 ? 6 : q->ncomp); c++, *sep = "\t") {
		double val = q->ncomp == 9 ? v[3 * sym[c][0] + sym[c][1]] : v[c];
		if (ok)
			printf("%s%.12g", *sep, val);
		else
			printf("%snan", *sep);
	}
}

/* One column per component, then with a complete estimate the errors NAME_err of every
 * quantity but t and gamma after all of them (so that the columns without an estimate
 * keep their places). A quantity that cannot be computed is nan, its error too. */
static void print_tsv(const struct shcap_moments_source *src,
                      const struct shcap_moments_estimate *est, const struct shcap_moments *res)
{
	const struct shcap_moments *rs = res + src->nt, *rt = res + 2 * src->nt;
	const char *sep = "";
	size_t i, j;

	for (j = 0; j < shcap_moments_nquantities; j++)
		print_names(&shcap_moments_quantities[j], "", &sep);
	for (j = 0; j < shcap_moments_nquantities && est->complete; j++)
		if (shcap_moments_has_error(&shcap_moments_quantities[j]))
			print_names(&shcap_moments_quantities[j], "_err", &sep);
	putchar('\n');
	for (i = 0; i < src->nt; i++) {
		sep = "";
		for (j = 0; j < shcap_moments_nquantities; j++) {
			const struct shcap_moments_quantity *q = &shcap_moments_quantities[j];
			print_values(q, (const double *)((const char *)&res[i] + q->offset),
			             shcap_moments_available(src, q), &sep);
		}
		for (j = 0; j < shcap_moments_nquantities && est->complete; j++) {
			const struct shcap_moments_quantity *q = &shcap_moments_quantities[j];
			double err[9];
			if (!shcap_moments_has_error(q))
				continue;
			shcap_moments_error(q, est->factor[i], &res[i], &rs[i], &rt[i], err);
			print_values(q, err, shcap_moments_available(src, q), &sep);
		}
		putchar('\n');
	}
}

/* Several bodies, long format: t, body (1..N), the columns of one body, the suspension's
 * totals (the same on every row of a state), then with a complete estimate the errors of
 * the body's quantities and of the totals. One row per state and body. */
static void print_tsv_bodies(const struct shcap_moments_source *src,
                             const struct shcap_moments_estimate *est,
                             const struct shcap_moments *res)
{
	const size_t nb = (size_t)src->nbody, n = src->nt * nb;
	const struct shcap_moments *rs = res + n, *rt = res + 2 * n;
	const struct shcap_moments_quantity *Q = shcap_moments_quantities;
	const struct shcap_moments_quantity *T = shcap_moments_total_quantities;
	const char *sep = "";
	size_t i, b, j;

	print_names(&Q[0], "", &sep);
	printf("\tbody");
	for (j = 1; j < shcap_moments_nquantities; j++)
		print_names(&Q[j], "", &sep);
	for (j = 0; j < shcap_moments_total_nquantities; j++)
		print_names(&T[j], "", &sep);
	for (j = 0; j < shcap_moments_nquantities && est->complete; j++)
		if (shcap_moments_has_error(&Q[j]))
			print_names(&Q[j], "_err", &sep);
	for (j = 0; j < shcap_moments_total_nquantities && est->complete; j++)
		if (shcap_moments_total_has_error(&T[j]))
			print_names(&T[j], "_err", &sep);
	putchar('\n');
	for (i = 0; i < src->nt; i++) {
		struct shcap_moments_total tot, tots, tott;
		shcap_moments_total(src, res, i, &tot);
		if (est->complete) {
			shcap_moments_total(src, rs, i, &tots);
			shcap_moments_total(src, rt, i, &tott);
		}
		for (b = 0; b < nb; b++) {
			const struct shcap_moments *r = &res[i * nb + b];
			sep = "";
			print_values(&Q[0], &r->t, 1, &sep);
			printf("\t%zu", b + 1);
			for (j = 1; j < shcap_moments_nquantities; j++)
				print_values(&Q[j], (const double *)((const char *)r + Q[j].offset),
				             shcap_moments_available(src, &Q[j]), &sep);
			for (j = 0; j < shcap_moments_total_nquantities; j++)
				print_values(&T[j], (const double *)((const char *)&tot + T[j].offset),
				             shcap_moments_total_available(src, &T[j]), &sep);
			for (j = 0; j < shcap_moments_nquantities && est->complete; j++) {
				double err[9];
				if (!shcap_moments_has_error(&Q[j]))
					continue;
				shcap_moments_error(&Q[j], est->factor[i], r, &rs[i * nb + b],
				                    &rt[i * nb + b], err);
				print_values(&Q[j], err, shcap_moments_available(src, &Q[j]), &sep);
			}
			for (j = 0; j < shcap_moments_total_nquantities && est->complete; j++) {
				double err[9];
				if (!shcap_moments_total_has_error(&T[j]))
					continue;
				shcap_moments_total_error(&T[j], est->factor[i], &tot, &tots, &tott, err);
				print_values(&T[j], err, shcap_moments_total_available(src, &T[j]), &sep);
			}
			putchar('\n');
		}
	}
}

int main(int argc, char **argv)
{
	const char *out = NULL, *inpath = "-";
	int tsv = 0, keep = 0, st;
	struct shcap_moments_source src;
	struct shcap_moments_estimate est;
	struct shcap_moments *res;
	size_t nres;
	shcap_h5 *f;

	tool_init(argv[0], usage);
	parse(argc, argv, &tsv, &keep, &out, &inpath);
	f = tool_open(inpath);
	if (out) /* before the work: an output that is the input is refused at once */
		tool_check_output(out);
	if ((st = shcap_moments_source_read(f, &src)))
		tool_die(st, shcap_h5_name(f), NULL);
	if ((st = shcap_moments_estimate_read(f, &src, &est)))
		tool_die(st, shcap_h5_name(f), NULL);
	/* the run's moments, then the companions' when there is an estimate */
	nres = src.nt * src.nbody;
	if (!(res = calloc(est.complete ? 3 * nres : nres, sizeof *res)))
		tool_die(SHCAP_ENOMEM, NULL, "out of memory for %zu states", src.nt);
	if ((st = shcap_moments_measure(f, &src, res)))
		tool_die(st, shcap_h5_name(f), NULL);
	measure_estimate(f, &est, res + nres, res + 2 * nres);
	if (out)
		write_output(out, f, &src, &est, res, keep, argc, argv);
	if (tsv && src.nbody == 1)
		print_tsv(&src, &est, res);
	else if (tsv)
		print_tsv_bodies(&src, &est, res);
	tool_note("%s: %zu state%s%s, t = %g to %g%s%s%s", shcap_h5_name(f), src.nt,
	          src.nt == 1 ? "" : "s", bodies_note(&src), res[0].t, res[nres - 1].t,
	          src.has_u ? "" : "; no velocity",
	          !src.has_scene ? "; no scene, so no stresslet"
	          : src.par.scene.lambda != 1 && !src.has_u ? ", so no stresslet (lambda != 1)" : "",
	          est.complete ? "; with the error estimate" : "");
	shcap_h5_close(f);
	shcap_moments_estimate_free(&est);
	shcap_moments_source_free(&src);
	free(res);
	return 0;
}
