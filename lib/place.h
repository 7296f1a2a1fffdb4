/* Placing several bodies (shcap-mesh(1) --bodies, --random): a table of bodies read
 * line by line, and random sequential addition of non-overlapping bodies in a region. */
#ifndef SHCAP_PLACE_H
#define SHCAP_PLACE_H

#include "mesh.h"

/* Tries per body of shcap_place_random before it gives up. */
#define SHCAP_PLACE_TRIES 10000

/* One line of a table of bodies: "x y z radius shape [axis [reference]]", fields
 * separated by blanks, '#' starting a comment; '-' (or nothing) for axis or reference
 * keeps def's. On success *used is 1 and spec (def with the line's radius, shape, axis
 * and reference) and centre[3] (units a) hold the body; a blank or comment line gives
 * *used = 0. SHCAP_EINVAL saying what is wrong with the line. */
int shcap_place_parse_line(const char *line, const struct shcap_mesh_spec *def,
                           struct shcap_mesh_spec *spec, double *centre, int *used);

/* n bodies, each as spec describes it (its height not used), centred at random in the
 * box region[6] = x0, x1, y0, y1, z0, z1 (units a, x0 <= x1, ...), so that every
 * surface is at least min_gap (>= 0) from the wall and from every other: random
 * sequential addition, each body tried at most SHCAP_PLACE_TRIES times, at centres
 * drawn as x0 + (x1 - x0) U, then y, then z, with U the uniform deviates of GSL's
 * MT19937 generator seeded with seed (gsl_rng_mt19937, gsl_rng_set), so that a seed
 * gives the same bodies everywhere. Gaps: exact for spheres; otherwise by
 * shcap_mesh_gap when the bounding spheres are nearer than min_gap. centre: 3 n.
 * SHCAP_EINVAL when a body cannot be placed (naming it, numbered from 1). */
int shcap_place_random(int n, const struct shcap_mesh_spec *spec, const double *region,
                       unsigned long seed, double min_gap, double *centre);

#endif
