/* Plumbing shared by the shcap tools: messages, exit status, option numbers, opening,
 * creating and committing files. Interface: tool.h. */
#include <errno.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>
#include <hdf5.h>

#include "status.h"
#include "tool.h"

#ifndef SHCAP_VERSION
#define SHCAP_VERSION "unknown"
#endif

const char *tool_name = "shcap";
int tool_quiet;

static const char *usage_text = "";
static shcap_h5 *output;             /* being written, not yet committed */
static char output_tmp[4096];        /* its temporary name, for the signal handler */

static void on_exit_check(void)
{
	/* An output still uncommitted here is not aborted: the tool may have closed it
	 * itself (shcap_h5_close_keep); HDF5's own exit handler closes what is left, as
	 * OUT.partial, never as OUT. */
	if (fflush(stdout) != 0 || ferror(stdout)) {
		fprintf(stderr, "%s: standard output: write error: %s\n", tool_name,
		        strerror(errno));
		_exit(TOOL_EXIT_FAIL);
	}
	/* EBADF: stdout was closed by the caller and nothing was written to it */
	if (fclose(stdout) != 0 && errno != EBADF) {
		fprintf(stderr, "%s: standard output: write error: %s\n", tool_name,
		        strerror(errno));
		_exit(TOOL_EXIT_FAIL);
	}
}

static void on_signal(int sig)
{
	if (output_tmp[0])
		unlink(output_tmp); /* async-signal-safe */
	signal(sig, SIG_DFL);
	raise(sig);
}

void tool_init(const char *argv0, const char *usage)
{
	static const int sigs[] = { SIGINT, SIGTERM, SIGHUP };
	const char *slash = argv0 ? strrchr(argv0, '/') : NULL;
	struct sigaction sa;
	size_t i;

	if (argv0 && *argv0)
		tool_name = slash ? slash + 1 : argv0;
	usage_text = usage;
	gsl_set_error_handler_off();
	H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
	atexit(on_exit_check);
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	for (i = 0; i < sizeof sigs / sizeof sigs[0]; i++)
		sigaction(sigs[i], &sa, NULL);
}

_Noreturn void tool_help(const char *text)
{
	fputs(usage_text, stdout);
	if (text && *text) {
		putchar('\n');
		fputs(text, stdout);
	}
	exit(TOOL_EXIT_OK);
}

_Noreturn void tool_version(void)
{
	printf("%s (shcap) %s\n", tool_name, SHCAP_VERSION);
	exit(TOOL_EXIT_OK);
}

_Noreturn void tool_usage(const char *fmt, ...)
{
	va_list ap;

	fprintf(stderr, "%s: ", tool_name);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	fputs(usage_text, stderr);
	exit(TOOL_EXIT_USAGE);
}

_Noreturn void tool_getopt_error(int c, char **argv)
{
	const char *arg = optind > 0 ? argv[optind - 1] : "?";
	int n = (int)strcspn(arg, "=");

	/* glibc: optopt is 0 for an unknown long option; a long option lacking its
	 * argument is the last word read; a short one is named by optopt (it may sit in a
	 * cluster such as -qx, where the last word read is not it) */
	if (c == '?' && optopt != 0 && arg[0] == '-' && arg[1] == '-' && arg[n] == '=')
		tool_usage("option %.*s takes no argument", n, arg);
	if (c == '?' && optopt == 0)
		tool_usage("unknown or ambiguous option %.*s", n, arg);
	if (c == '?')
		tool_usage("unknown option -%c", optopt);
	if (arg[0] == '-' && arg[1] == '-')
		tool_usage("option %.*s needs an argument", n, arg);
	tool_usage("option -%c needs an argument", optopt);
}

int tool_exit_status(int status)
{
	switch (status) {
	case SHCAP_OK:        return TOOL_EXIT_OK;
	case SHCAP_EUNSTABLE: return TOOL_EXIT_UNSTABLE;
	case SHCAP_EINTR:     return TOOL_EXIT_INTERRUPTED;
	}
	return TOOL_EXIT_FAIL;
}

/* 1 when HDF5 holds a file open for writing other than fid (a partial file reopened
 * by shcap-step --resume, which its exit handler must still close and flush). */
static int other_writers(hid_t fid)
{
	ssize_t n = H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_FILE), i, m;
	hid_t *ids;
	unsigned intent;
	int found = 0;

	if (n <= 0)
		return 0;
	if (!(ids = malloc(n * sizeof *ids)))
		return 1;
	m = H5Fget_obj_ids(H5F_OBJ_ALL, H5F_OBJ_FILE, (size_t)n, ids);
	for (i = 0; i < m && !found; i++)
		if (ids[i] != fid && H5Fget_intent(ids[i], &intent) >= 0 && (intent & H5F_ACC_RDWR))
			found = 1;
	free(ids);
	return found;
}

/* Leave after a fatal error. HDF5 1.10 crashes (SIGSEGV) in its exit-time teardown
 * once a flush or close of a file has failed, as it does on a full disk; the output has
 * been discarded and inputs are read-only, so when no other file is open for writing
 * the process leaves without that teardown (_exit), after flushing stdio. */
static int closing_failed; /* set by tool_commit, tool_keep: a close just failed */

static _Noreturn void die_exit(int code, int keep_hdf5)
{
	if (keep_hdf5 && !closing_failed)
		exit(code);
	fflush(stdout);
	fflush(stderr);
	_exit(code);
}

/* Abort the output being written, if any, removing its temporary file. */
static void discard_output(void)
{
	if (output) {
		output_tmp[0] = 0;
		shcap_h5_abort(output);
		output = NULL;
	}
}

static _Noreturn void vdie(int code, const char *file, const char *fmt, va_list ap)
{
	int writers;

	fprintf(stderr, "%s: ", tool_name);
	if (file)
		fprintf(stderr, "%s: ", file);
	vfprintf(stderr, fmt, ap);
	fputc('\n', stderr);
	writers = !closing_failed && other_writers(output ? shcap_h5_id(output) : -1);
	discard_output();
	die_exit(code, writers);
}

/* vdie's format for the library's message */
static _Noreturn void die_fmt(int code, const char *file, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	vdie(code, file, fmt, ap);
}

_Noreturn void tool_die(int status, const char *file, const char *fmt, ...)
{
	int code = status ? tool_exit_status(status) : TOOL_EXIT_FAIL;
	va_list ap;

	if (!fmt)
		die_fmt(code, file, "%s", *shcap_errmsg() ? shcap_errmsg() : shcap_strerror(status));
	va_start(ap, fmt);
	vdie(code, file, fmt, ap);
}

_Noreturn void tool_refuse(const char *file, const char *fmt, ...)
{
	va_list ap;

	if (!fmt)
		die_fmt(TOOL_EXIT_USAGE, file, "%s", shcap_errmsg());
	va_start(ap, fmt);
	vdie(TOOL_EXIT_USAGE, file, fmt, ap);
}

void tool_note(const char *fmt, ...)
{
	va_list ap;

	if (tool_quiet)
		return;
	fprintf(stderr, "%s: ", tool_name);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
}

void tool_parse_double(const char *opt, const char *arg, double min, double max,
                       double *out)
{
	char *end;
	double v;

	errno = 0;
	v = strtod(arg, &end);
	/* !(v >= min) also rejects nan */
	if (end == arg || *end || errno == ERANGE || !(v >= min && v <= max))
		tool_usage("%s: expected a number from %g to %g, got '%s'", opt, min, max, arg);
	*out = v;
}

void tool_parse_int(const char *opt, const char *arg, int min, int max, int *out)
{
	char *end;
	long v;

	errno = 0;
	v = strtol(arg, &end, 10);
	if (end == arg || *end || errno == ERANGE || v < min || v > max)
		tool_usage("%s: expected an integer from %d to %d, got '%s'", opt, min, max, arg);
	*out = (int)v;
}

static const char *in_name(const char *path)
{
	return strcmp(path, "-") ? path : "standard input";
}

static const char *out_name(const char *path)
{
	return strcmp(path, "-") ? path : "standard output";
}

/* The files opened through tool_open, by device and inode (a name can be a symlink or
 * a hard link), so that no output replaces or truncates one of them. */
struct input {
	dev_t dev;
	ino_t ino;
	char *name; /* as given ("-": standard input) */
};
static struct input *inputs;
static size_t ninputs;

/* Remember the file behind path ("-": standard input, when it is a regular file that
 * was redirected, as in "< run.h5"); one that cannot be stat'ed is not remembered (it
 * was opened, so that is a race with its removal and there is nothing to protect). */
static void remember_input(const char *path)
{
	struct stat sb;
	struct input *n;
	int ok = strcmp(path, "-") ? stat(path, &sb) == 0 : fstat(STDIN_FILENO, &sb) == 0;

	if (!ok || !S_ISREG(sb.st_mode))
		return;
	if (!(n = realloc(inputs, (ninputs + 1) * sizeof *n)))
		tool_die(SHCAP_ENOMEM, NULL, "out of memory");
	inputs = n;
	if (!(inputs[ninputs].name = strdup(path)))
		tool_die(SHCAP_ENOMEM, NULL, "out of memory");
	inputs[ninputs].dev = sb.st_dev;
	inputs[ninputs].ino = sb.st_ino;
	ninputs++;
}

/* The input that the file path is, or NULL (also when path does not exist). */
static const char *input_at(const char *path)
{
	struct stat sb;

	if (stat(path, &sb) != 0)
		return NULL;
	for (size_t i = 0; i < ninputs; i++)
		if (inputs[i].dev == sb.st_dev && inputs[i].ino == sb.st_ino)
			return inputs[i].name;
	return NULL;
}

/* Refuse out, whose file (or, when tmp, whose temporary file) is the input in (a path,
 * or "-"): a usage error, after discarding an output already being written, as
 * tool_die does. Replacing a name of the input (out itself) loses the input under that
 * name; the temporary file is opened with O_TRUNC, which empties the input itself. */
static _Noreturn void refuse_output(const char *out, int tmp, const char *in)
{
	const char *harm = tmp ? "writing would truncate the input" : "the output would replace it";
	char name[4096], what[4200];

	snprintf(name, sizeof name, "%s%s", out, tmp ? SHCAP_H5_SUFFIX : "");
	if (tmp)
		snprintf(what, sizeof what, "its temporary file %s is ", name);
	else
		snprintf(what, sizeof what, "is ");
	discard_output();
	if (!strcmp(in, name))
		tool_usage("%s: %sthe input file: %s; nothing written", out, what, harm);
	tool_usage("%s: %sthe same file as %s%s: %s; nothing written", out, what,
	           strcmp(in, "-") ? "the input " : "", in_name(in), harm);
}

void tool_check_output(const char *path)
{
	size_t n = strlen(path) + sizeof SHCAP_H5_SUFFIX;
	const char *in;
	char *tmp;

	if (!strcmp(path, "-") || !ninputs)
		return;
	if ((in = input_at(path)))
		refuse_output(path, 0, in);
	if (!(tmp = malloc(n)))
		tool_die(SHCAP_ENOMEM, NULL, "out of memory");
	snprintf(tmp, n, "%s%s", path, SHCAP_H5_SUFFIX);
	in = input_at(tmp);
	free(tmp);
	if (in)
		refuse_output(path, 1, in);
}

shcap_h5 *tool_open(const char *path)
{
	shcap_h5 *f;
	int st = shcap_h5_open(path, &f);

	if (st)
		tool_die(st, in_name(path), NULL);
	remember_input(path);
	return f;
}

shcap_h5 *tool_create(const char *path)
{
	shcap_h5 *f;
	const char *tmp;
	int st;

	tool_check_output(path);
	if ((st = shcap_h5_create(path, &f)))
		tool_die(st, out_name(path), NULL);
	output = f;
	tmp = shcap_h5_tmpname(f);
	if (tmp && strlen(tmp) < sizeof output_tmp)
		memcpy(output_tmp, tmp, strlen(tmp) + 1);
	return f;
}

void tool_keep(shcap_h5 *f)
{
	char name[4096];
	int st;

	snprintf(name, sizeof name, "%s", shcap_h5_name(f));
	if (f == output) {
		output = NULL;
		output_tmp[0] = 0;
	}
	if ((st = shcap_h5_close_keep(f))) {
		closing_failed = 1;
		tool_die(st, name, NULL);
	}
}

void tool_commit(shcap_h5 *f)
{
	char name[4096];
	int st;

	snprintf(name, sizeof name, "%s", shcap_h5_name(f));
	if (f == output) {
		output = NULL;
		output_tmp[0] = 0;
	}
	if ((st = shcap_h5_commit(f))) {
		closing_failed = 1;
		tool_die(st, name, NULL);
	}
}
