/* The dense linearised operator about a non-spherical reference shape (denseop.c), for
 * sphereop.c: measured at the reference in its own frame, L = d(dx/dt)/dx, N x N with
 * N = 3 (p+1)², in real Schur form for the solves. Not installed. */
#ifndef SHCAP_DENSEOP_INTERNAL_H
#define SHCAP_DENSEOP_INTERNAL_H

#include <stddef.h>

#include "capsule.h"

typedef struct shcap_denseop shcap_denseop;

/* Measure L for degree p, fine degree q, about ref (3 x (p+1)²) in the scene (its wall,
 * if any, taken as it is: the caller removes it): the elastic motion of a capsule, the
 * integral equation of lambda != 1 solved to 1e-11, the single layer on the fine degree;
 * the N columns on the OpenMP threads, a capsule each, N + (threads) evaluations, the
 * same L for any thread count. NULL with shcap_errmsg() on failure. */
shcap_denseop *shcap_denseop_alloc(int p, int q, const double *ref,
                                   const struct shcap_scene *scene);
void shcap_denseop_free(shcap_denseop *d);
/* vec <- (I − h L)^-1 vec. */
void shcap_denseop_solve(shcap_denseop *d, double h, double *vec);
/* out <- L in (no aliasing). */
void shcap_denseop_apply(const shcap_denseop *d, const double *in, double *out);
double shcap_denseop_max_rate(const shcap_denseop *d);
/* Evaluations the measurement took, and the memory the operator holds. */
long shcap_denseop_evals(const shcap_denseop *d);
/* The threads the measurement used. */
int shcap_denseop_threads(const shcap_denseop *d);
size_t shcap_denseop_bytes(const shcap_denseop *d);

/* For a file: N, and L, Z, T one after the other (3 N² doubles, row-major). */
size_t shcap_denseop_size(const shcap_denseop *d);
const double *shcap_denseop_data(const shcap_denseop *d);
/* The operator of stored L, Z, T (3 N² doubles, copied) times scale (another Ca:
 * L ∝ 1/Ca), its largest rate (times |scale|) and its measurement's evaluations. */
shcap_denseop *shcap_denseop_from(size_t n, const double *LZT, double scale, double max_rate,
                                  long evals);

#endif
