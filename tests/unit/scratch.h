/* Scratch files for the unit tests that write shcap files (t-moments, t-lag).
 * Header-only. */
#ifndef SHCAP_TEST_SCRATCH_H
#define SHCAP_TEST_SCRATCH_H

#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

/* A new empty file under $TMPDIR (or /tmp) named after the test and what: malloc'ed
 * path, NULL on failure. The caller removes the file and frees the path. */
static char *scratch_name(const char *test, const char *what)
{
	const char *dir = getenv("TMPDIR");
	char *path = malloc(4096);
	int fd;

	if (!path)
		return NULL;
	snprintf(path, 4096, "%s/%s-%s-XXXXXX", dir && *dir ? dir : "/tmp", test, what);
	if ((fd = mkstemp(path)) < 0) {
		free(path);
		return NULL;
	}
	close(fd);
	return path;
}

#endif
