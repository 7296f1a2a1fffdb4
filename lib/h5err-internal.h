/* Errors of the HDF5 layer: shcap's message with HDF5's own innermost description.
 * Shared by h5io.c and h5copy.c; not installed. */
#ifndef SHCAP_H5ERR_INTERNAL_H
#define SHCAP_H5ERR_INTERNAL_H

/* Record the message fmt followed by the innermost HDF5 error description (or the
 * failed system call a file driver reported); returns status. */
int shcap_h5_error(int status, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

#endif
