/* How many OpenMP threads a handle keeps scratch for, and how many a call of it uses:
 * shared by stokes.c and pou.c, whose results do not depend on either count. Not part of
 * the installed interface. Without OpenMP both are 1. */
#ifndef SHCAP_THREADS_INTERNAL_H
#define SHCAP_THREADS_INTERNAL_H

#define SHCAP_THREADS_MAX 256  /* scratch is kept for at most this many threads */

/* At _alloc: max(omp_get_max_threads(), omp_get_num_procs()), at most
 * SHCAP_THREADS_MAX, so that a caller who raises the thread count after allocating a
 * handle (up to the processors) still finds scratch for every thread. */
int shcap_threads_scratch(void);
/* For one call of a handle with scratch for nthr threads: as many as OpenMP would use
 * now, at most nthr. */
int shcap_threads_team(int nthr);

#endif
