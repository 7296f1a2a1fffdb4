/* Status codes and the per-thread error message of every library function: the library
 * records a detail with shcap_error() and never prints; tools print it. Interface:
 * status.h. */
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "status.h"

static _Thread_local char errmsg[512];

/* Formatted aside first: a caller may pass the last message itself as an argument
 * ("unstable at t = 2.5: %s", shcap_errmsg()), which must not be overwritten while it is
 * read. */
int shcap_error(int status, const char *fmt, ...)
{
	char msg[sizeof errmsg];
	va_list ap;

	va_start(ap, fmt);
	vsnprintf(msg, sizeof msg, fmt, ap);
	va_end(ap);
	memcpy(errmsg, msg, sizeof msg);
	return status;
}

const char *shcap_errmsg(void)
{
	return errmsg;
}

const char *shcap_strerror(int status)
{
	switch (status) {
	case SHCAP_OK:        return "success";
	case SHCAP_EINVAL:    return "invalid argument";
	case SHCAP_ENOMEM:    return "out of memory";
	case SHCAP_EIO:       return "input/output error";
	case SHCAP_EFORMAT:   return "not a valid shcap file";
	case SHCAP_ENUMERIC:  return "numerical failure";
	case SHCAP_EUNSTABLE: return "numerical instability";
	case SHCAP_EINTR:     return "interrupted";
	}
	return "unknown status";
}
