/* The states of a run, group /state of shcap(5): one row per output time in each of
 * /state/t, /state/x, /state/u (3 x ncoef position and velocity coefficients) and
 * /state/h (the step proposed next), streamed by shcap-step and flushed one by one so
 * that a killed run keeps what it computed; /state/t is appended last, so its length
 * counts the complete states. */
#ifndef SHCAP_STATE_H
#define SHCAP_STATE_H

#include <stddef.h>

#include "h5io.h"

/* Create the empty series for ncoef coefficients, in the units of scene (scene.h), and
 * /state@complete = 0. */
struct shcap_scene;
int shcap_state_create(shcap_h5 *f, size_t ncoef, const struct shcap_scene *scene);
/* Append the state at time t (x, u: 3 x ncoef; h the next step) and flush the file. */
int shcap_state_append(shcap_h5 *f, size_t ncoef, double t, const double *x,
                       const double *u, double h);
/* Number of stored states, and state i: time, positions and velocities (3 x ncoef each;
 * u may be NULL), and the proposed next step h (may be NULL). */
int shcap_state_count(shcap_h5 *f, size_t *n);
int shcap_state_read(shcap_h5 *f, size_t ncoef, size_t i, double *t, double *x, double *u,
                     double *h);
/* The time of the last complete state; SHCAP_EFORMAT when there is none. */
int shcap_state_last_time(shcap_h5 *f, double *t);
/* 0 when dataset path (/state/x or /state/u) holds nt states of 3 x ncoef, else
 * SHCAP_EFORMAT naming it and the shape expected. */
int shcap_state_check(shcap_h5 *f, const char *path, size_t nt, size_t ncoef);
/* Cut every series of a partial file to the shortest (a kill between the appends of
 * one state, or damage); n the states left. SHCAP_EFORMAT when none is left. */
int shcap_state_realign(shcap_h5 *f, size_t *n);

/* The same for the states of any group G laid out as /state (G/t, G/x and, when with_uh
 * or u is given, G/u and G/h): the companions of an error estimate (shcap(5) /estimate).
 * _append_in with u NULL appends x and t only; _read_in reads u and h only when given. */
#define SHCAP_STATE_PATHMAX 96
int shcap_state_create_in(shcap_h5 *f, const char *g, size_t ncoef,
                          const struct shcap_scene *scene, int with_uh);
int shcap_state_append_in(shcap_h5 *f, const char *g, size_t ncoef, double t,
                          const double *x, const double *u, double h);
int shcap_state_count_in(shcap_h5 *f, const char *g, size_t *n);
int shcap_state_read_in(shcap_h5 *f, const char *g, size_t ncoef, size_t i, double *t,
                        double *x, double *u, double *h);
int shcap_state_realign_in(shcap_h5 *f, const char *g, size_t *n);
/* Several bodies (shcap(5)): /state/x and /state/u of nbody bodies hold rows of
 * [3 nbody][ncoef], body after body; _append_in and _read_in take ncoef = nbody times the
 * coefficients of a component (a row of 3 nbody ncoef doubles). */
int shcap_state_create_bodies_in(shcap_h5 *f, const char *g, int nbody, size_t ncoef,
                                 const struct shcap_scene *scene, int with_uh);
int shcap_state_check_bodies(shcap_h5 *f, const char *path, size_t nt, int nbody,
                             size_t ncoef);
/* For several bodies, /state/gap [nt] (a), the smallest gap between two surfaces at each
 * output, and /state/gap_pair [nt][2], the two bodies (numbered from 1): created with
 * the state, appended before each state (its /state/t last), cut with it. */
int shcap_state_create_gap(shcap_h5 *f);
int shcap_state_append_gap(shcap_h5 *f, double gap, const int pair[2]);

/* Cut every series of group g to its first n states. */
int shcap_state_truncate_in(shcap_h5 *f, const char *g, size_t n);

#endif
