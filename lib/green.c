/* External definitions of the inline kernels of green.h (C99 6.7.4): a call that the
 * compiler does not inline, or a pointer to one of them, resolves here. */
#include "green.h"

extern void shcap_green_stokeslet(const double r[3], double G[9]);
extern void shcap_green_blake_image(const double x[3], const double y[3], double S[9]);
extern void shcap_green_blake(const double x[3], const double y[3], double S[9]);
extern void shcap_green_stokeslet_pressure(const double r[3], double P[3]);
extern void shcap_green_stresslet(const double r[3], double T[27]);
extern void shcap_green_blake_pressure_image(const double x[3], const double y[3],
                                             double P[3]);
extern void shcap_green_blake_pressure(const double x[3], const double y[3], double P[3]);
extern void shcap_green_blake_stress_image(const double x[3], const double y[3],
                                           double T[27]);
extern void shcap_green_blake_stress(const double x[3], const double y[3], double T[27]);
extern void shcap_green_double_layer(const double r[3], const double n[3], double D[9]);
extern void shcap_green_blake_double_layer_image(const double x0[3], const double x[3],
                                                 const double n[3], double D[9]);
extern void shcap_green_blake_double_layer(const double x0[3], const double x[3],
                                           const double n[3], double D[9]);
