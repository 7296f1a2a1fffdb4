/* Replays inputs through the fuzz target's readers (fuzz-read.c) without libFuzzer:
 * each file of the directories or files given (default: the regression inputs in
 * tests/fuzz/regress, FUZZ_REGRESS_DIR) must be read without a crash, a sanitizer
 * report or a leak (in `make check-asan`, `make check-valgrind`), each in a child
 * process of its own, and must be refused or accepted as the file EXPECT beside it
 * says (format in tests/fuzz/regress/README): a directory without EXPECT, a file it
 * does not list, an entry for a file that is not there, a file refused that should be
 * accepted or the other way round, or refused without the text EXPECT gives, each
 * fails. A file named alone whose directory has no EXPECT (a finding of `make fuzz`)
 * is only checked for crashes. An input that a fuzzing run found crashing goes into
 * regress/ with a name that says what it broke (README). TAP on stdout: one test a
 * file, with what the readers refused. */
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

#define MSG_MAX 1100 /* longer than fuzz_message() ever is */

/* One line of EXPECT: NAME refused TEXT, or NAME accepted. */
struct expect {
	char *name, *text; /* text: what the refusals must contain ("" when accepted) */
	int refused;       /* 1 refused, 0 accepted */
	int seen;          /* the file was replayed */
};

struct manifest {
	struct expect *e;
	size_t n;
	int present; /* the directory has an EXPECT file */
};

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

/* Fail path's test with why, or report it as TODO for a *.todo.* input. */
static void fail(const char *path, long len, const char *why, const char *got)
{
	if (*todo(path)) /* a known failure does not fail the run */
		printf("not ok %d - %s (%ld bytes): %s%s\n", ++tap_count, path, len, why, todo(path));
	else
		ok(0, "%s (%ld bytes): %s", path, len, why);
	if (got)
		printf("#   the readers said: %s\n", *got ? got : "(nothing: taken)");
}

/* The next word of *s (which then points past it and the blanks after it). */
static char *word(char **s)
{
	char *w = *s + strspn(*s, " \t");

	*s = w + strcspn(w, " \t");
	if (**s)
		*(*s)++ = 0;
	*s += strspn(*s, " \t");
	return w;
}

/* Read dir/EXPECT into m (m->present 0 when there is none); a line that is not
 * "NAME refused TEXT" or "NAME accepted" fails a test of its own. */
static void manifest_read(const char *dir, struct manifest *m)
{
	char path[4096], line[1024], copy[1024];
	size_t cap = 0;
	int lineno = 0;
	FILE *fp;

	memset(m, 0, sizeof *m);
	snprintf(path, sizeof path, "%s/EXPECT", dir);
	if (!(fp = fopen(path, "r")))
		return;
	m->present = 1;
	while (fgets(line, sizeof line, fp)) {
		char *rest = line, *name, *verdict, *end;
		lineno++;
		line[strcspn(line, "\n")] = 0;
		for (end = line + strlen(line); end > line && (end[-1] == ' ' || end[-1] == '\t');)
			*--end = 0;
		snprintf(copy, sizeof copy, "%s", line);
		name = word(&rest);
		if (!*name || *name == '#')
			continue;
		verdict = word(&rest);
		if (!(!strcmp(verdict, "refused") && *rest) && !(!strcmp(verdict, "accepted") && !*rest)) {
			ok(0, "%s line %d: expected 'NAME refused TEXT' or 'NAME accepted', got '%s'",
			   path, lineno, copy);
			continue;
		}
		if (m->n == cap) {
			struct expect *ne = realloc(m->e, (cap = cap ? 2 * cap : 32) * sizeof *ne);
			if (!ne)
				break;
			m->e = ne;
		}
		m->e[m->n++] = (struct expect){ strdup(name), strdup(rest), *verdict == 'r', 0 };
	}
	fclose(fp);
}

static struct expect *manifest_find(struct manifest *m, const char *name)
{
	for (size_t i = 0; i < m->n; i++)
		if (!strcmp(m->e[i].name, name))
			return &m->e[i];
	return NULL;
}

/* One test: each entry of EXPECT names a file that was replayed. */
static void manifest_check_entries(const char *dir, const struct manifest *m)
{
	size_t stale = 0;

	for (size_t i = 0; i < m->n; i++)
		if (!m->e[i].seen) {
			printf("#   %s/EXPECT lists %s, which is not there\n", dir, m->e[i].name);
			stale++;
		}
	ok(stale == 0, "%s/EXPECT: every entry names an input of the directory (%zu entries)",
	   dir, m->n);
}

static void manifest_free(struct manifest *m)
{
	for (size_t i = 0; i < m->n; i++)
		free(m->e[i].name), free(m->e[i].text);
	free(m->e);
}

/* Run the readers on buf[len] in a child process: a crash, a sanitizer's abort or a
 * leak report (LeakSanitizer and valgrind check at the child's exit) fails that input
 * alone. On return, msg holds the refusals ("" when taken) and *status how the child
 * ended (0: it exited normally with 0). Returns -1 when the child cannot be started. */
static int run_readers(const unsigned char *buf, long len, char *msg, int *status)
{
	int fd[2];
	ssize_t r, k = 0;
	pid_t pid;

	fflush(stdout);
	if (pipe(fd) || (pid = fork()) < 0)
		return -1;
	if (pid == 0) {
		const char *m;
		close(fd[0]);
		fuzz_read_image(buf, len);
		m = fuzz_message();
		if (write(fd[1], m, strlen(m)) < 0)
			_exit(3);
		exit(0); /* through the exit handlers: the leak checks run here */
	}
	close(fd[1]);
	while (k < MSG_MAX - 1 && (r = read(fd[0], msg + k, MSG_MAX - 1 - k)) > 0)
		k += r;
	msg[k] = 0;
	close(fd[0]);
	if (waitpid(pid, status, 0) < 0)
		*status = -1;
	return 0;
}

/* One test: path runs without a crash and, with an expectation e, is refused (saying
 * e->text) or accepted as e says; without one, it fails when listed is 1 (its directory
 * has an EXPECT, which must list it). */
static void replay_file(const char *path, const struct expect *e, int listed)
{
	FILE *fp = fopen(path, "rb");
	unsigned char *buf = NULL;
	char msg[MSG_MAX], why[MSG_MAX + 100];
	long len = 0;
	int status;

	if (!fp || fseek(fp, 0, SEEK_END) || (len = ftell(fp)) < 0 || fseek(fp, 0, SEEK_SET) ||
	    !(buf = malloc(len ? len : 1)) || fread(buf, 1, len, fp) != (size_t)len) {
		ok(0, "%s: cannot be read", path);
		if (fp)
			fclose(fp);
		free(buf);
		return;
	}
	fclose(fp);
	if (run_readers(buf, len, msg, &status)) {
		ok(0, "%s: cannot start a child process", path);
		free(buf);
		return;
	}
	free(buf);
	if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
		snprintf(why, sizeof why, "%s %d",
		         status != -1 && WIFSIGNALED(status) ? "killed by signal" : "exit status",
		         status == -1 ? -1 : WIFSIGNALED(status) ? WTERMSIG(status)
		                                                 : WEXITSTATUS(status));
		fail(path, len, why, NULL);
	} else if (!e && listed)
		fail(path, len, "not listed in EXPECT beside it (tests/fuzz/regress/README)", msg);
	else if (!e)
		ok(1, "%s (%ld bytes) read without a crash (no EXPECT beside it): %s", path, len,
		   *msg ? msg : "taken");
	else if (e->refused && !*msg)
		fail(path, len, "accepted, but EXPECT says refused", msg);
	else if (!e->refused && *msg)
		fail(path, len, "refused, but EXPECT says accepted", msg);
	else if (e->refused && !strstr(msg, e->text)) {
		snprintf(why, sizeof why, "refused, but not with '%s' as EXPECT says", e->text);
		fail(path, len, why, msg);
	} else if (e->refused)
		ok(1, "%s (%ld bytes) refused with '%s', no crash", path, len, e->text);
	else
		ok(1, "%s (%ld bytes) accepted by every reader, no crash", path, len);
}

/* Replay one file named alone, against the EXPECT of its directory when there is one. */
static void replay_named_file(const char *path)
{
	const char *slash = strrchr(path, '/');
	char dir[4096];
	struct manifest m;
	struct expect *e;

	snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - path) : 1, slash ? path : ".");
	manifest_read(dir, &m);
	e = manifest_find(&m, slash ? slash + 1 : path);
	replay_file(path, e, m.present);
	manifest_free(&m);
}

static void replay(const char *path)
{
	struct stat sb;
	struct dirent *d;
	struct manifest m;
	char **names = NULL;
	size_t n = 0, cap = 0, i;
	DIR *dp;

	if (stat(path, &sb) || !S_ISDIR(sb.st_mode)) {
		replay_named_file(path);
		return;
	}
	if (!(dp = opendir(path))) {
		ok(0, "%s: cannot open the directory", path);
		return;
	}
	while ((d = readdir(dp))) {
		if (d->d_name[0] == '.' || !strcmp(d->d_name, "README") || !strcmp(d->d_name, "EXPECT"))
			continue;
		if (n == cap) {
			char **nn = realloc(names, (cap = cap ? 2 * cap : 16) * sizeof *names);
			if (!nn)
				break;
			names = nn;
		}
		if (!(names[n] = strdup(d->d_name)))
			break;
		n++;
	}
	closedir(dp);
	qsort(names, n, sizeof *names, by_name);
	manifest_read(path, &m);
	ok(m.present, "%s/EXPECT says how each input must be read", path);
	for (i = 0; i < n; i++) {
		char *p = malloc(strlen(path) + strlen(names[i]) + 2);
		struct expect *e = manifest_find(&m, names[i]);
		if (e)
			e->seen = 1;
		if (p) {
			sprintf(p, "%s/%s", path, names[i]);
			replay_file(p, e, m.present);
		}
		free(p);
		free(names[i]);
	}
	free(names);
	if (m.present)
		manifest_check_entries(path, &m);
	manifest_free(&m);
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
