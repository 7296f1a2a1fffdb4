/* Reading and writing shcap files (HDF5); the layout itself is documented in shcap(5).
 *
 * A file is opened through an opaque handle. Readers: shcap_h5_open() of a path, or of
 * "-" for standard input (read whole into memory, opened as a read-only file image).
 * Writers: shcap_h5_create() of a final name OUT writes to the temporary "OUT.partial" in
 * the same directory (so the rename is atomic); shcap_h5_commit() closes it, syncs it
 * and renames it onto OUT; shcap_h5_abort() (or shcap_h5_close() of an uncommitted
 * writer) removes it. A failed or interrupted write therefore never leaves a file under
 * OUT, and the temporary name is predictable: a long run streams into OUT.partial,
 * flushing at each output time, and shcap_h5_reopen_partial() continues it. Writing "-"
 * builds the file in memory and commit writes its image to file descriptor 1.
 *
 * Every function returns 0 or an SHCAP_* status with shcap_errmsg() set to a message
 * that does not repeat the file name (the tool prefixes it): "not an HDF5 file",
 * "no group /mesh", "dataset /mesh/position has shape 3x81, expected 3x289".
 * HDF5's automatic error printing is switched off by open/create/reopen; the library
 * never prints. Object paths are absolute ("/mesh/position"); "/" is the root group.
 * Numeric attributes that carry a physical dimension are accompanied by a string
 * attribute NAME_units; datasets carry a string attribute "units".
 * HDF5 here is serial: use a file (indeed the whole module) from one thread at a time. */
#ifndef SHCAP_H5IO_H
#define SHCAP_H5IO_H

#include <stddef.h>

#include <hdf5.h>

typedef struct shcap_h5 shcap_h5;

/* Unit strings of shcap(5): lengths a, times 1/gamma_max, tensions Gs. */
#define SHCAP_U_NONE      "1"
#define SHCAP_U_LENGTH    "a"
#define SHCAP_U_AREA      "a^2"
#define SHCAP_U_VOLUME    "a^3"
#define SHCAP_U_TIME      "1/gamma_max"
#define SHCAP_U_RATE      "gamma_max"
#define SHCAP_U_VELOCITY  "a*gamma_max"
#define SHCAP_U_TENSION   "Gs"
#define SHCAP_U_LOAD      "Gs/a"
#define SHCAP_U_STRESSLET "Gs*a^2"
#define SHCAP_U_SECONDS   "s"

#define SHCAP_H5_MAXRANK 8     /* largest dataset rank the helpers handle */
#define SHCAP_H5_SUFFIX ".partial" /* appended to OUT to name its temporary file */

/* Open a path, or "-" (standard input), read-only. */
int shcap_h5_open(const char *path, shcap_h5 **out);
/* Create a new file to be committed as path ("-": standard output). Truncates a
 * leftover path.partial. */
int shcap_h5_create(const char *path, shcap_h5 **out);
/* Reopen an existing path.partial read-write, to continue a streamed run (not "-"). */
int shcap_h5_reopen_partial(const char *path, shcap_h5 **out);
/* Commit a writer: flush, close, sync and rename onto the final name (or write the
 * image to standard output). Frees the handle in every case; on failure nothing is
 * left under the final name. */
int shcap_h5_commit(shcap_h5 *f);
/* Discard a writer and remove its temporary file; NULL-safe. A file from
 * shcap_h5_reopen_partial() is only closed: it holds the states of an earlier run. */
void shcap_h5_abort(shcap_h5 *f);
/* Close a writer keeping path.partial as it stands, for shcap_h5_reopen_partial() (a run
 * stopped by a signal or an instability). Frees f; NULL-safe. Standard output cannot be
 * kept: it is aborted, with SHCAP_EINVAL. */
int shcap_h5_close_keep(shcap_h5 *f);
/* Close a reader; an uncommitted writer is aborted. NULL-safe. */
void shcap_h5_close(shcap_h5 *f);
/* Flush a writer to its temporary file (a streamed run calls this at each output). */
int shcap_h5_flush(shcap_h5 *f);

hid_t shcap_h5_id(const shcap_h5 *f);          /* the HDF5 file id, owned by f */
/* For messages: the path, "standard input" or "standard output". */
const char *shcap_h5_name(const shcap_h5 *f);
/* The temporary file of a writer ("OUT.partial"), NULL for readers and "-". */
const char *shcap_h5_tmpname(const shcap_h5 *f);

/* 1 when object path exists (group or dataset), 0 otherwise. */
int shcap_h5_has(shcap_h5 *f, const char *path);
/* Create group path and any missing parents; an existing group is fine. */
int shcap_h5_mkgroup(shcap_h5 *f, const char *path);
/* Remove the group or dataset at path (nothing when there is none), of a writer. */
int shcap_h5_remove(shcap_h5 *f, const char *path);
/* Copy object path (a group with all it holds) from src to the same path in dst,
 * replacing what dst had there. */
int shcap_h5_copy(shcap_h5 *src, const char *path, shcap_h5 *dst);

/* Dataset of doubles, rank 0..SHCAP_H5_MAXRANK, dims[rank] (C order, last fastest), with
 * string attribute "units" when units is not NULL. Replaces an existing dataset;
 * creates missing parent groups. */
int shcap_h5_write_doubles(shcap_h5 *f, const char *path, int rank, const size_t *dims,
                           const double *data, const char *units);
/* Read a floating-point dataset of exactly rank and dims into data (prod(dims)). */
int shcap_h5_read_doubles(shcap_h5 *f, const char *path, int rank, const size_t *dims,
                          double *data);
/* Rank and dims (room for SHCAP_H5_MAXRANK) of dataset path. */
int shcap_h5_shape(shcap_h5 *f, const char *path, int *rank, size_t *dims);

/* Scalar attributes on object path ("/" = root). Setting replaces; NAME_units is
 * written when units is not NULL (use "1" for dimensionless parameters). */
int shcap_h5_set_double(shcap_h5 *f, const char *obj, const char *name, double v,
                        const char *units);
int shcap_h5_set_int(shcap_h5 *f, const char *obj, const char *name, long v,
                     const char *units);
int shcap_h5_set_string(shcap_h5 *f, const char *obj, const char *name, const char *s);
/* Getting takes a value in any encoding another HDF5 writer (h5py, a Fortran code) may
 * have used, scalar or an array of one element: a number of any integer type up to 64
 * bits or any floating type, of any size and byte order; a string of fixed length
 * with any padding (NULLTERM, NULLPAD, SPACEPAD; the padding is dropped) or of variable
 * length, ASCII or UTF-8 (its bytes as stored). It fails with SHCAP_EFORMAT when the
 * attribute is missing, holds more or fewer than one element, or is not of the kind
 * asked for: get_int takes a floating value only when it is an integer exactly, and no
 * value outside the range of a long. */
int shcap_h5_get_double(shcap_h5 *f, const char *obj, const char *name, double *v);
int shcap_h5_get_int(shcap_h5 *f, const char *obj, const char *name, long *v);
/* *s is malloc'ed, the caller frees it. */
int shcap_h5_get_string(shcap_h5 *f, const char *obj, const char *name, char **s);
/* The string held by dataset path (one element, any encoding as above); *s malloc'ed. */
int shcap_h5_read_string(shcap_h5 *f, const char *path, char **s);
/* A vector attribute: n doubles, a one-dimensional array of n (NAME_units as above).
 * Getting takes n numbers of any integer or floating type, in an array of any shape
 * with n elements; SHCAP_EFORMAT when it is missing, has another count or is not
 * numeric. */
int shcap_h5_set_vector(shcap_h5 *f, const char *obj, const char *name, size_t n,
                        const double *v, const char *units);
int shcap_h5_get_vector(shcap_h5 *f, const char *obj, const char *name, size_t n,
                        double *v);
/* 1 when object obj has attribute name, 0 otherwise. */
int shcap_h5_has_attr(shcap_h5 *f, const char *obj, const char *name);

/* Time series: datasets of doubles [n][row dims...] growing along an unlimited first
 * dimension, one row per output time (/state/t is rank 0 rows, /state/x [3][ncoef]).
 * Create with n = 0 (row rank 0..SHCAP_H5_MAXRANK-1, rowdims may be NULL for rank 0). */
int shcap_h5_series_create(shcap_h5 *f, const char *path, int rowrank,
                           const size_t *rowdims, const char *units);
/* Append one row of rowlen doubles (checked against the dataset's row size). */
int shcap_h5_series_append(shcap_h5 *f, const char *path, const double *row,
                           size_t rowlen);
/* Number of rows n. */
int shcap_h5_series_length(shcap_h5 *f, const char *path, size_t *n);
/* Read row i (0 <= i < n) of rowlen doubles. */
int shcap_h5_series_read_row(shcap_h5 *f, const char *path, size_t i, double *row,
                             size_t rowlen);
/* Shrink to n rows (n <= current length): realigns series after an interrupted run. */
int shcap_h5_series_truncate(shcap_h5 *f, const char *path, size_t n);

/* Provenance: set root attribute shcap_version to SHCAP_VERSION and append the line
 * "DATE TOOL ARG..." (UTC, ISO 8601; SOURCE_DATE_EPOCH honoured; arguments quoted for
 * the shell) to the root string attribute history, lines separated by newlines. The
 * earlier lines are f's own history when it has one (a reopened partial file), else
 * those of from (the input file; may be NULL). */
int shcap_h5_stamp(shcap_h5 *f, shcap_h5 *from, int argc, char **argv);

#endif
