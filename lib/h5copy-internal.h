/* Copying HDF5 objects between files (h5copy.c), for h5io.c. Not installed. */
#ifndef SHCAP_H5COPY_INTERNAL_H
#define SHCAP_H5COPY_INTERNAL_H

#include <hdf5.h>

/* Copy object path (group or dataset, with everything under it and all attributes)
 * from file src to the same path in file dst, which must not have it yet; lcpl is the
 * link creation property list for the top object (intermediate groups). */
int shcap_h5_copy_object(hid_t src, const char *path, hid_t dst, hid_t lcpl);

#endif
