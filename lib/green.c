/* External definitions of the inline kernels of green.h (C99 6.7.4): a call that the
 * compiler does not inline, or a pointer to one of them, resolves here. */
#include "green.h"

extern void shcap_green_stokeslet(const double r[3], double G[9]);
extern void shcap_green_blake_image(const double x[3], const double y[3], double S[9]);
extern void shcap_green_blake(const double x[3], const double y[3], double S[9]);
