/* Thread counts of the handles that keep per-thread scratch (threads-internal.h). */
#ifdef _OPENMP
#include <omp.h>
#endif

#include "threads-internal.h"

int shcap_threads_scratch(void)
{
	int n = 1;

#ifdef _OPENMP
	n = omp_get_max_threads();
	if (omp_get_num_procs() > n)
		n = omp_get_num_procs();
#endif
	return n > SHCAP_THREADS_MAX ? SHCAP_THREADS_MAX : n;
}

int shcap_threads_team(int nthr)
{
	int n = 1;

#ifdef _OPENMP
	n = omp_get_max_threads();
#endif
	return n < nthr ? n : nthr;
}
