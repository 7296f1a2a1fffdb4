/* Plumbing shared by the shcap tools (not the library: this prints and exits).
 *
 * Messages go to stderr as "TOOL: FILE: what is wrong" or "TOOL: what is wrong".
 * Exit status, the same for every tool (documented in shcap(5) and each tool's page):
 *   0 success, 1 runtime or data error, 2 usage error (an output that is an input
 *   included), 3 run stopped by a detected instability, 4 run interrupted (what was
 *   written stays valid). */
#ifndef SHCAP_TOOL_H
#define SHCAP_TOOL_H

#include "h5io.h"

enum {
	TOOL_EXIT_OK = 0,
	TOOL_EXIT_FAIL = 1,
	TOOL_EXIT_USAGE = 2,
	TOOL_EXIT_UNSTABLE = 3,
	TOOL_EXIT_INTERRUPTED = 4
};

extern const char *tool_name; /* basename of argv[0] */
extern int tool_quiet;        /* set by the tool's -q: tool_note() stays silent */

/* Call first. usage: the synopsis lines ("usage: TOOL [-hqV] ...\n"), printed after a
 * usage error and by tool_help(). Turns HDF5 and GSL error printing off, checks stdout
 * at exit (a failed write gives exit 1), and on SIGINT, SIGTERM or SIGHUP removes the
 * temporary file of the output from tool_create (a tool that must keep it, such as a
 * resumable run, installs its own handlers for all three after this). */
void tool_init(const char *argv0, const char *usage);

/* --help: the usage, then text, on stdout; exit 0. */
_Noreturn void tool_help(const char *text);
/* --version: "TOOL (shcap) VERSION" on stdout; exit 0. */
_Noreturn void tool_version(void);
/* Usage error: "TOOL: reason" and the usage on stderr; exit 2. */
_Noreturn void tool_usage(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* getopt_long returned c = '?' or ':' (optstring must start with ':'): say which option
 * was unknown or lacks its argument, as a usage error. */
_Noreturn void tool_getopt_error(int c, char **argv);
/* Fatal error: "TOOL: FILE: message" (FILE may be NULL; fmt NULL means shcap_errmsg(),
 * or the status text when that is empty); aborts the output being written; exits with
 * tool_exit_status(status). */
_Noreturn void tool_die(int status, const char *file, const char *fmt, ...)
	__attribute__((format(printf, 3, 4)));
/* Usage error about a file (options that contradict it): "TOOL: FILE: message" (fmt NULL
 * means shcap_errmsg()), without the usage text; aborts the output; exits 2. */
_Noreturn void tool_refuse(const char *file, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* Exit status for a library status: 3 for SHCAP_EUNSTABLE, 4 for SHCAP_EINTR, else 1. */
int tool_exit_status(int status);
/* An informative line "TOOL: ..." on stderr unless tool_quiet. */
void tool_note(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

/* Option arguments: the whole of arg must be a number in [min, max], else a usage error
 * "TOOL: OPT: expected an integer from MIN to MAX, got 'ARG'". */
void tool_parse_double(const char *opt, const char *arg, double min, double max,
                       double *out);
void tool_parse_int(const char *opt, const char *arg, int min, int max, int *out);

/* Open an input ("-": standard input) or die. The file is remembered (device and inode;
 * standard input when it is a regular file) so that no output can replace it: open the
 * inputs before creating the outputs. */
shcap_h5 *tool_open(const char *path);
/* Usage error (exit 2, nothing written) when path or its temporary file path.partial is
 * a file opened by tool_open, under any name (a symlink, a hard link): writing would
 * replace or truncate the input. "-" and a path that does not exist pass. tool_create
 * calls it; a tool writing a file by other means calls it first. */
void tool_check_output(const char *path);
/* Create the output ("-": standard output) after tool_check_output, or die; it is
 * aborted if the tool dies. */
shcap_h5 *tool_create(const char *path);
/* Commit the output created by tool_create or die (leaving no file). */
void tool_commit(shcap_h5 *f);
/* Close the output keeping OUT.partial for a later --resume (a stopped run), or die. */
void tool_keep(shcap_h5 *f);

#endif
