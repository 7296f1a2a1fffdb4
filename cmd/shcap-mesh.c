/* shcap-mesh: build the initial capsule surfaces and write group /mesh (shcap-mesh(1)). */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "h5io.h"
#include "mesh.h"
#include "place.h"
#include "status.h"
#include "tool.h"

static const char usage[] =
	"usage: shcap-mesh [-hqV] [-p degree] [-u factor] [--height H] [--radius R]\n"
	"                  [--shape sphere|ellipsoid:A,B,C|rbc] [--axis x|y|z]\n"
	"                  [--reference sphere|initial|spheroid:A,C] [-o file]\n"
	"                  [--at X,Y,Z] [--bodies file] [--random N]\n"
	"                  [--region X0,X1,Y0,Y1,Z0,Z1] [--seed S] [--min-gap G]\n";

static const char help[] =
	"Build the initial capsule mesh (group /mesh, see shcap(5)) and write it to a new\n"
	"shcap file, or to standard output.\n"
	"\n"
	"  -p, --degree=DEGREE      spherical-harmonic degree p, 1 to 128 (default 16)\n"
	"  -u, --upsample=FACTOR    fine grid of degree u*p for products, 1 to 8 (default 2)\n"
	"      --height=H           centre at (0, H, 0), units a (default 2)\n"
	"      --radius=R           radius of the reference sphere, units a (default 1);\n"
	"                           an rbc has the volume of the sphere of radius R\n"
	"      --shape=SHAPE        initial shape: sphere (of radius R, the default),\n"
	"                           ellipsoid:A,B,C (semi-axes along x, y, z, units a) or\n"
	"                           rbc (Evans-Fung biconcave red cell, needs p >= 5)\n"
	"      --axis=AXIS          parameter pole and symmetry axis of the rbc and the\n"
	"                           reference spheroid (default y for an rbc, else z)\n"
	"      --reference=REF      stress-free shape: sphere (default), initial, or\n"
	"                           spheroid:A,C (semi-axis A across the axis, C along it)\n"
	"      --at=X,Y,Z           one body centred at (X, Y, Z), units a, as the options\n"
	"                           above describe it; repeat for several bodies\n"
	"      --bodies=FILE        bodies from a table, one a line:\n"
	"                           x y z radius shape [axis [reference]] ('-': the default)\n"
	"      --random=N           N bodies as the options describe them, at random in the\n"
	"      --region=X0,X1,Y0,Y1,Z0,Z1  box of their centres (units a), every surface\n"
	"      --min-gap=G          at least G from the wall and the others (default 0)\n"
	"      --seed=S             seed of the generator (GSL's MT19937, default 1)\n"
	"  -o, --output=FILE        write FILE (default -, standard output)\n"
	"  -q, --quiet              do not print the summary line\n"
	"  -h, --help               print this help and exit\n"
	"  -V, --version            print the version and exit\n";

enum {
	OPT_HEIGHT = 256, OPT_RADIUS, OPT_SHAPE, OPT_AXIS, OPT_REFERENCE, OPT_AT, OPT_BODIES,
	OPT_RANDOM, OPT_REGION, OPT_SEED, OPT_MIN_GAP
};

static const struct option longopts[] = {
	{ "degree", required_argument, NULL, 'p' },
	{ "upsample", required_argument, NULL, 'u' },
	{ "height", required_argument, NULL, OPT_HEIGHT },
	{ "radius", required_argument, NULL, OPT_RADIUS },
	{ "shape", required_argument, NULL, OPT_SHAPE },
	{ "axis", required_argument, NULL, OPT_AXIS },
	{ "reference", required_argument, NULL, OPT_REFERENCE },
	{ "at", required_argument, NULL, OPT_AT },
	{ "bodies", required_argument, NULL, OPT_BODIES },
	{ "random", required_argument, NULL, OPT_RANDOM },
	{ "region", required_argument, NULL, OPT_REGION },
	{ "seed", required_argument, NULL, OPT_SEED },
	{ "min-gap", required_argument, NULL, OPT_MIN_GAP },
	{ "output", required_argument, NULL, 'o' },
	{ "quiet", no_argument, NULL, 'q' },
	{ "help", no_argument, NULL, 'h' },
	{ "version", no_argument, NULL, 'V' },
	{ NULL, 0, NULL, 0 }
};

/* What the command line asks for. */
struct opts {
	struct shcap_mesh_spec spec;
	const char *out, *table;
	double *at;          /* 3 nat centres of --at */
	int nat, nrandom, height, region, seed, min_gap;
	double box[6], gap;
	unsigned long s;
};

/* n finite numbers separated by commas: the whole of arg, else a usage error. */
static void parse_list(const char *opt, const char *arg, int n, double *v)
{
	const char *p = arg;
	char *e;
	int i;

	for (i = 0; i < n; i++, p = e + 1) {
		errno = 0;
		v[i] = strtod(p, &e);
		if (e == p || errno || !isfinite(v[i]) || *e != (i < n - 1 ? ',' : 0))
			tool_usage("%s: expected %d numbers separated by commas, got '%s'", opt, n,
			           arg);
	}
}

static void add_at(struct opts *o, const char *arg)
{
	double *a;

	if (o->nat == SHCAP_MESH_BODIES_MAX)
		tool_usage("--at: more than %d bodies", SHCAP_MESH_BODIES_MAX);
	if (!(a = realloc(o->at, 3 * (size_t)(o->nat + 1) * sizeof *a)))
		tool_die(SHCAP_ENOMEM, NULL, "no memory for %d bodies", o->nat + 1);
	o->at = a;
	parse_list("--at", arg, 3, a + 3 * o->nat++);
}

static void parse_seed(const char *arg, unsigned long *s)
{
	char *e;

	errno = 0;
	*s = strtoul(arg, &e, 10);
	/* MT19937 takes 32 bits of its seed */
	if (e == arg || *e || errno || arg[0] == '-' || *s > 4294967295UL)
		tool_usage("--seed: expected an integer from 0 to 4294967295, got '%s'", arg);
}

static void parse_spec(int c, const char *arg, struct shcap_mesh_spec *spec)
{
	switch (c) {
	case OPT_SHAPE:
		if (shcap_mesh_parse_shape(arg, spec))
			tool_usage("--shape: %s", shcap_errmsg());
		break;
	case OPT_AXIS:
		if (shcap_mesh_parse_axis(arg, spec))
			tool_usage("--axis: %s", shcap_errmsg());
		break;
	default:
		if (shcap_mesh_parse_reference(arg, spec))
			tool_usage("--reference: %s", shcap_errmsg());
	}
}

/* The placement options go together only as the usage says. */
static void check_placement(const struct opts *o)
{
	int ways = (o->nat > 0) + (o->table != NULL) + (o->nrandom > 0);

	if (ways > 1)
		tool_usage("--at, --bodies and --random exclude one another");
	if (ways && o->height)
		tool_usage("--height and %s exclude each other: the centres give the heights",
		           o->nat ? "--at" : o->table ? "--bodies" : "--random");
	if (!o->nrandom && (o->region || o->seed || o->min_gap))
		tool_usage("%s needs --random", o->region ? "--region" : o->seed ? "--seed" :
		           "--min-gap");
	if (o->nrandom && !o->region)
		tool_usage("--random needs --region");
	if (!ways && shcap_mesh_check(&o->spec))
		tool_usage("%s", shcap_errmsg());
}

static void parse(int argc, char **argv, struct opts *o)
{
	struct shcap_mesh_spec *spec = &o->spec;
	int c;

	while ((c = getopt_long(argc, argv, ":p:u:o:qhV", longopts, NULL)) != -1) {
		switch (c) {
		case 'p': tool_parse_int("-p", optarg, 1, SHCAP_MESH_PMAX, &spec->p); break;
		case 'u': tool_parse_int("-u", optarg, 1, SHCAP_MESH_UMAX, &spec->u); break;
		case OPT_HEIGHT:
			tool_parse_double("--height", optarg, 0, 1e6, &spec->height);
			o->height = 1;
			break;
		case OPT_RADIUS: tool_parse_double("--radius", optarg, 0, 1e6, &spec->radius); break;
		case OPT_SHAPE: case OPT_AXIS: case OPT_REFERENCE: parse_spec(c, optarg, spec); break;
		case OPT_AT: add_at(o, optarg); break;
		case OPT_BODIES: o->table = optarg; break;
		case OPT_RANDOM:
			tool_parse_int("--random", optarg, 1, SHCAP_MESH_BODIES_MAX, &o->nrandom);
			break;
		case OPT_REGION: parse_list("--region", optarg, 6, o->box), o->region = 1; break;
		case OPT_SEED: parse_seed(optarg, &o->s), o->seed = 1; break;
		case OPT_MIN_GAP:
			tool_parse_double("--min-gap", optarg, 0, 1e6, &o->gap);
			o->min_gap = 1;
			break;
		case 'o': o->out = optarg; break;
		case 'q': tool_quiet = 1; break;
		case 'h': tool_help(help);
		case 'V': tool_version();
		default: tool_getopt_error(c, argv);
		}
	}
	if (optind < argc)
		tool_usage("unexpected argument '%s'", argv[optind]);
	check_placement(o);
}

/* The bodies of the table o->table: *n of them into spec and centre (malloc'ed). */
static void read_table(const struct opts *o, int *n, struct shcap_mesh_spec **spec,
                       double **centre)
{
	FILE *f = fopen(o->table, "r");
	char *line = NULL, where[1100];
	size_t size = 0;
	long lineno = 0;
	int used;

	if (!f)
		tool_die(SHCAP_EIO, o->table, "cannot open: %s", strerror(errno));
	*n = 0, *spec = NULL, *centre = NULL;
	while (getline(&line, &size, f) != -1) {
		struct shcap_mesh_spec s;
		double c[3];
		snprintf(where, sizeof where, "%s:%ld", o->table, ++lineno);
		if (shcap_place_parse_line(line, &o->spec, &s, c, &used))
			tool_refuse(where, NULL);
		if (!used)
			continue;
		if (*n == SHCAP_MESH_BODIES_MAX)
			tool_refuse(where, "more than %d bodies", SHCAP_MESH_BODIES_MAX);
		*spec = realloc(*spec, (*n + 1) * sizeof **spec);
		*centre = realloc(*centre, 3 * (size_t)(*n + 1) * sizeof **centre);
		if (!*spec || !*centre)
			tool_die(SHCAP_ENOMEM, o->table, "no memory for %d bodies", *n + 1);
		(*spec)[*n] = s;
		memcpy(*centre + 3 * *n, c, sizeof c);
		++*n;
	}
	if (ferror(f))
		tool_die(SHCAP_EIO, o->table, "cannot read: %s", strerror(errno));
	fclose(f);
	free(line);
	if (!*n)
		tool_refuse(o->table, "no bodies in the table");
}

/* The mesh the options describe. */
static shcap_mesh *build(struct opts *o)
{
	struct shcap_mesh_spec *spec;
	double *centre = NULL;
	shcap_mesh *m;
	int n = 1, b, st;

	if (o->table) {
		read_table(o, &n, &spec, &centre);
	} else {
		n = o->nat ? o->nat : o->nrandom ? o->nrandom : 1;
		spec = malloc(n * sizeof *spec);
		centre = o->nat ? o->at : malloc(3 * (size_t)n * sizeof *centre);
		if (!spec || !centre)
			tool_die(SHCAP_ENOMEM, NULL, "no memory for %d bodies", n);
		for (b = 0; b < n; b++)
			spec[b] = o->spec;
		if (!o->nat && !o->nrandom)
			centre[0] = centre[2] = 0, centre[1] = o->spec.height;
		if (o->nrandom &&
		    shcap_place_random(n, &o->spec, o->box, o->s, o->gap, centre))
			tool_refuse(NULL, NULL);
	}
	if ((st = shcap_mesh_build_bodies(n, spec, centre, &m)))
		st == SHCAP_EINVAL ? tool_refuse(NULL, NULL) : tool_die(st, NULL, NULL);
	free(spec);
	free(centre);
	o->at = NULL;
	return m;
}

static const char *const shape_name[] = { "sphere", "ellipsoid", "rbc" };

/* The summary line: as it always was for one body; for several the closest pair and
 * the lowest point. */
static void note(const shcap_mesh *m, const char *out)
{
	const char *where = out[0] == '-' && !out[1] ? "standard output" : out;
	double g, w, low = INFINITY;
	int pair[2], b;

	if (m->nbody == 1) {
		tool_note("%s: %s mesh of degree %d, fine degree %d, centre height %g, axis %c",
		          where, shape_name[m->shape], m->p, m->q, m->height, "xyz"[m->axis]);
		return;
	}
	if (tool_quiet || shcap_mesh_closest(m->p, m->nbody, m->x0, &g, pair))
		return;
	for (b = 0; b < m->nbody; b++)
		if (!shcap_mesh_wall_gap(m->p, m->x0 + 3 * b * m->ncoef, &w))
			low = fmin(low, w);
	tool_note("%s: %d bodies of degree %d, fine degree %d; closest bodies %d and %d "
	          "(gap %.4g a), lowest point %.4g a above the wall", where, m->nbody, m->p,
	          m->q, pair[0] + 1, pair[1] + 1, g, low);
}

int main(int argc, char **argv)
{
	struct opts o = { .out = "-", .s = 1 };
	shcap_mesh *m;
	shcap_h5 *f;
	int st;

	tool_init(argv[0], usage);
	shcap_mesh_spec_default(&o.spec);
	parse(argc, argv, &o);
	m = build(&o);
	f = tool_create(o.out);
	if ((st = shcap_mesh_write(m, f)) || (st = shcap_h5_stamp(f, NULL, argc, argv)))
		tool_die(st, shcap_h5_name(f), NULL);
	tool_commit(f);
	note(m, o.out);
	shcap_mesh_free(m);
	return 0;
}
