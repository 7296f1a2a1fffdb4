/* Replays inputs through the fuzz target's readers (fuzz-read.c) without libFuzzer:
 * each file of the directories or files given (default: the regression inputs in
 * tests/fuzz/regress, FUZZ_REGRESS_DIR) must be read without a crash, a sanitizer
 * report or a leak (in `make check-asan`, `make check-valgrind`), each in a child
 * process of its own. An input that a fuzzing run found crashing goes into regress/
 * with a name that says what it broke (README). TAP on stdout: one test a file, with
 * the status the readers returned. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fuzz.h"
#include "status.h"
#include "tap.h"

#ifndef FUZZ_REGRESS_DIR
#define FUZZ_REGRESS_DIR "tests/fuzz/regress"
#endif

static int by_name(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

/* An input whose name holds ".todo." is a known bug whose fix is pending (README): its
 * failure is reported as TODO, so that make check stays green until it is fixed. */
static const char *todo(const char *path)
{
	const char *base = strrchr(path, '/');

	return strstr(base ? base : path, ".todo.") ? " # TODO fix pending: tests/fuzz/regress/README"
	                                            : "";
}

/* Each input runs in a child process: a crash, a sanitizer's abort or a leak report
 * (LeakSanitizer and valgrind check at the child's exit) fails that input alone. */
static void replay_file(const char *path)
{
	FILE *fp = fopen(path, "rb");
	unsigned char *buf = NULL;
	char msg[600] = "";
	long len;
	int fd[2], st, status;
	ssize_t r, k = 0;
	pid_t pid;

	if (!fp || fseek(fp, 0, SEEK_END) || (len = ftell(fp)) < 0 || fseek(fp, 0, SEEK_SET) ||
	    !(buf = malloc(len ? len : 1)) || fread(buf, 1, len, fp) != (size_t)len) {
		ok(0, "%s: cannot be read", path);
		if (fp)
			fclose(fp);
		free(buf);
		return;
	}
	fclose(fp);
	fflush(stdout);
	if (pipe(fd) || (pid = fork()) < 0) {
		ok(0, "%s: cannot start a child process", path);
		free(buf);
		return;
	}
	if (pid == 0) {
		close(fd[0]);
		st = fuzz_read_image(buf, len);
		snprintf(msg, sizeof msg, "%s%s%s", st ? shcap_strerror(st) : "taken",
		         st ? ": " : "", fuzz_message());
		if (write(fd[1], msg, strlen(msg)) < 0)
			_exit(3);
		free(buf);
		exit(0); /* through the exit handlers: the leak checks run here */
	}
	close(fd[1]);
	while (k < (ssize_t)sizeof msg - 1 && (r = read(fd[0], msg + k, sizeof msg - 1 - k)) > 0)
		k += r;
	msg[k] = 0;
	close(fd[0]);
	free(buf);
	if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
		const char *how = WIFSIGNALED(status) ? "killed by signal" : "exit status";
		int code = WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status);
		if (*todo(path)) /* a known failure does not fail the run */
			printf("not ok %d - %s (%ld bytes): %s %d%s\n", ++tap_count, path, len, how,
			       code, todo(path));
		else
			ok(0, "%s (%ld bytes): %s %d", path, len, how, code);
	} else
		ok(1, "%s (%ld bytes) read without a crash: %s", path, len, msg);
}

static void replay(const char *path)
{
	struct stat sb;
	struct dirent *e;
	char **names = NULL;
	size_t n = 0, cap = 0, i;
	DIR *d;

	if (stat(path, &sb) || !S_ISDIR(sb.st_mode)) {
		replay_file(path);
		return;
	}
	if (!(d = opendir(path))) {
		ok(0, "%s: cannot open the directory", path);
		return;
	}
	while ((e = readdir(d))) {
		char *p;
		if (e->d_name[0] == '.' || !strcmp(e->d_name, "README"))
			continue;
		if (n == cap) {
			char **nn = realloc(names, (cap = cap ? 2 * cap : 16) * sizeof *names);
			if (!nn)
				break;
			names = nn;
		}
		if (!(p = malloc(strlen(path) + strlen(e->d_name) + 2)))
			break;
		sprintf(p, "%s/%s", path, e->d_name);
		names[n++] = p;
	}
	closedir(d);
	qsort(names, n, sizeof *names, by_name);
	for (i = 0; i < n; i++) {
		replay_file(names[i]);
		free(names[i]);
	}
	free(names);
}

int main(int argc, char **argv)
{
	const char *dir = getenv("FUZZ_REGRESS_DIR");

	fuzz_init();
	if (argc < 2)
		replay(dir && *dir ? dir : FUZZ_REGRESS_DIR);
	for (int i = 1; i < argc; i++)
		replay(argv[i]);
	return done_testing();
}
