/* The HDF5 layer's error messages (h5err-internal.h). */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <hdf5.h>

#include "h5err-internal.h"
#include "status.h"

/* The innermost description, on one line; but a file driver's report of a failed
 * system call anywhere on the stack wins (after a full disk the innermost entry can be
 * an aftermath such as "slist already enabled?"). The drivers' text ("file write
 * failed: time = <date, with a newline>, filename = ..., errno = 28, error message =
 * ..., buf = ...") is cut down to what failed and why: "file write failed: No space
 * left on device". data: char[160], of which the first byte says whether an errno
 * report was taken. */
static herr_t innermost(unsigned n, const H5E_error2_t *e, void *data)
{
	char *d = data, *c;
	const char *p;
	int err;

	if (!e->desc || d[0] == 'E')
		return 0;
	if ((p = strstr(e->desc, "errno = ")) && sscanf(p, "errno = %d", &err) == 1 && err > 0)
		snprintf(d, 160, "E%.*s: %s", (int)strcspn(e->desc, ":,"), e->desc, strerror(err));
	else if (n == 0)
		snprintf(d, 160, "-%s", e->desc);
	for (c = d; *c; c++)
		if (*c == '\n' || *c == '\t')
			*c = ' ';
	return 0;
}

/* Record fmt, followed by the innermost HDF5 error description when there is one: it
 * is often the useful part ("truncated file: eof = 1000, ... stored_eof = 5000"). */
int shcap_h5_error(int status, const char *fmt, ...)
{
	char msg[320], detail[160] = "";
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, innermost, detail);
	if (detail[0])
		return shcap_error(status, "%s (HDF5: %s)", msg, detail + 1);
	return shcap_error(status, "%s", msg);
}
