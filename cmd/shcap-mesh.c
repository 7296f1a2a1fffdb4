/* shcap-mesh: build the initial capsule surface and write group /mesh (shcap-mesh(1)). */
#include <getopt.h>
#include <stdio.h>

#include "h5io.h"
#include "mesh.h"
#include "status.h"
#include "tool.h"

static const char usage[] =
	"usage: shcap-mesh [-hqV] [-p degree] [-u factor] [--height H] [--radius R]\n"
	"                  [--shape sphere|ellipsoid:A,B,C|rbc] [--axis x|y|z]\n"
	"                  [--reference sphere|initial|spheroid:A,C] [-o file]\n";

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
	"  -o, --output=FILE        write FILE (default -, standard output)\n"
	"  -q, --quiet              do not print the summary line\n"
	"  -h, --help               print this help and exit\n"
	"  -V, --version            print the version and exit\n";

enum { OPT_HEIGHT = 256, OPT_RADIUS, OPT_SHAPE, OPT_AXIS, OPT_REFERENCE };

static const struct option longopts[] = {
	{ "degree", required_argument, NULL, 'p' },
	{ "upsample", required_argument, NULL, 'u' },
	{ "height", required_argument, NULL, OPT_HEIGHT },
	{ "radius", required_argument, NULL, OPT_RADIUS },
	{ "shape", required_argument, NULL, OPT_SHAPE },
	{ "axis", required_argument, NULL, OPT_AXIS },
	{ "reference", required_argument, NULL, OPT_REFERENCE },
	{ "output", required_argument, NULL, 'o' },
	{ "quiet", no_argument, NULL, 'q' },
	{ "help", no_argument, NULL, 'h' },
	{ "version", no_argument, NULL, 'V' },
	{ NULL, 0, NULL, 0 }
};

static void parse(int argc, char **argv, struct shcap_mesh_spec *spec, const char **out)
{
	int c;

	while ((c = getopt_long(argc, argv, ":p:u:o:qhV", longopts, NULL)) != -1) {
		switch (c) {
		case 'p': tool_parse_int("-p", optarg, 1, SHCAP_MESH_PMAX, &spec->p); break;
		case 'u': tool_parse_int("-u", optarg, 1, SHCAP_MESH_UMAX, &spec->u); break;
		case OPT_HEIGHT: tool_parse_double("--height", optarg, 0, 1e6, &spec->height); break;
		case OPT_RADIUS: tool_parse_double("--radius", optarg, 0, 1e6, &spec->radius); break;
		case OPT_SHAPE:
			if (shcap_mesh_parse_shape(optarg, spec))
				tool_usage("--shape: %s", shcap_errmsg());
			break;
		case OPT_AXIS:
			if (shcap_mesh_parse_axis(optarg, spec))
				tool_usage("--axis: %s", shcap_errmsg());
			break;
		case OPT_REFERENCE:
			if (shcap_mesh_parse_reference(optarg, spec))
				tool_usage("--reference: %s", shcap_errmsg());
			break;
		case 'o': *out = optarg; break;
		case 'q': tool_quiet = 1; break;
		case 'h': tool_help(help);
		case 'V': tool_version();
		default: tool_getopt_error(c, argv);
		}
	}
	if (optind < argc)
		tool_usage("unexpected argument '%s'", argv[optind]);
	if (shcap_mesh_check(spec))
		tool_usage("%s", shcap_errmsg());
}

static const char *const shape_name[] = { "sphere", "ellipsoid", "rbc" };

int main(int argc, char **argv)
{
	struct shcap_mesh_spec spec;
	const char *out = "-";
	shcap_mesh *m;
	shcap_h5 *f;
	int st;

	tool_init(argv[0], usage);
	shcap_mesh_spec_default(&spec);
	parse(argc, argv, &spec, &out);
	if ((st = shcap_mesh_build(&spec, &m)))
		tool_die(st, NULL, NULL);
	f = tool_create(out);
	if ((st = shcap_mesh_write(m, f)) || (st = shcap_h5_stamp(f, NULL, argc, argv)))
		tool_die(st, shcap_h5_name(f), NULL);
	tool_commit(f);
	tool_note("%s: %s mesh of degree %d, fine degree %d, centre height %g, axis %c",
	          out[0] == '-' && !out[1] ? "standard output" : out, shape_name[m->shape],
	          m->p, m->q, m->height, "xyz"[m->axis]);
	shcap_mesh_free(m);
	return 0;
}
