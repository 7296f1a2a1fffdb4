/* Status codes shared by every shcap library function.
 * A function returns 0 on success or one of these; shcap_errmsg() then gives the detail
 * (per thread), for a tool to print after its own name and the file concerned. */
#ifndef SHCAP_STATUS_H
#define SHCAP_STATUS_H

enum shcap_status {
	SHCAP_OK = 0,
	SHCAP_EINVAL,   /* an argument out of range */
	SHCAP_ENOMEM,   /* allocation failed */
	SHCAP_EIO,      /* a file could not be read or written */
	SHCAP_EFORMAT,  /* a file is not an shcap file of the expected kind or shape */
	SHCAP_ENUMERIC, /* a numerical routine failed or produced a non-finite value */
	SHCAP_EUNSTABLE,/* the dynamics became unstable (detected, reported, not written) */
	SHCAP_EINTR     /* interrupted on request (signal); what was written stays valid */
};

/* Record status and a printf-style detail for shcap_errmsg(); returns status. */
int shcap_error(int status, const char *fmt, ...)
	__attribute__((format(printf, 2, 3)));
/* The detail of the last error recorded in this thread ("" if none). */
const char *shcap_errmsg(void);
/* A fixed text for a status code. */
const char *shcap_strerror(int status);

#endif
