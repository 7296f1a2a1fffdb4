/* The fuzz target's entry shared by libFuzzer (fuzz-read.c) and the replay of the
 * regression inputs in `make check` (fuzz-replay.c). */
#ifndef SHCAP_FUZZ_H
#define SHCAP_FUZZ_H

#include <stddef.h>
#include <stdint.h>

/* Turn HDF5's and GSL's error printing off; call once. */
void fuzz_init(void);
/* Read the file image data[size] with every shcap reader; 0 when the file was taken
 * as a mesh with a scene, else the status of the first reader that refused it. */
int fuzz_read_image(const uint8_t *data, size_t size);
/* The message of that first refusal ("" when the file was taken). */
const char *fuzz_message(void);

#endif
