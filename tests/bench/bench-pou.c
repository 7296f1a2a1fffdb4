/* Benchmark: partition of unity (lib/pou, Zhao et al. 2010) against the Graham-Sloan
 * rotation (lib/stokes) at equal error, free space. For p = 8, 12, 16 on a deformed
 * capsule (ellipsoid 1.3 : 0.8 : 1/1.04 with a smooth perturbation) under a smooth load:
 * the error max |u − u_ref| / max |u_ref| (u_ref: Graham-Sloan at q = 4p) and the time
 * per call, 1 thread and all threads, of
 *   - Graham-Sloan at q = p, 1.25p, 1.5p, 2p, 2.5p, 3p;
 *   - PoU at the settings (q, nr x nth, patch radius ρ) on the error-time front of a
 *     scan (q = p..6p, ρ = 0.4..π, nr = 4..28, nth = nr..2 nr; large patches won: the
 *     far part needs q ρ large), and at the default of Zhao et al.'s code
 *     (ρ = π/sqrt(q+1), nr = 2 round(sqrt(q+1)), nth = 2 nr) on q = 2p.
 * The load is sampled on the degree-q grid of each run, as a solver would hand it over,
 * so both methods carry the error of the load's representation at their q.
 * Times are the best of repeated calls in several interleaved rounds (the machine may be
 * shared). Then, per p and error level 1e-4, 1e-6, 1e-8: the fastest run of each method
 * that reaches it, and the time of each at exactly that error (log-log interpolation
 * along its error-time front, since the discrete settings overshoot a level by
 * different factors), which decides which is faster. No assertions. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <omp.h>

#include "pou.h"
#include "sht.h"
#include "status.h"
#include "stokes.h"
#include "bench.h"
#include "surface.h" /* tests/unit: the test surfaces, and tap.h with them */

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

enum { ROUNDS = 5, MAXRUN = 20 };
#define TIE 1.15    /* speed-ups below this are within the timing noise seen here */
#define BUDGET 0.05 /* seconds of calls per timing and round */

struct run {
	int pou, q, nr, nth;
	double rho;
	const char *note;
	double err, t[2];   /* best seconds per call: 1 thread, all threads */
	void *h;            /* shcap_stokes or shcap_pou */
	double *xc, *fdS;
};

static void shape(double th, double ph, const void *par, double X[3])
{
	double r = 1 + 0.1 * sin(th) * sin(th) * cos(2 * ph) + 0.08 * cos(th) * sin(th) * sin(ph) +
	           0.05 * cos(3 * th);
	(void)par;
	X[0] = 1.3 * r * sin(th) * cos(ph);
	X[1] = 0.8 * r * sin(th) * sin(ph);
	X[2] = r * cos(th) / 1.04;
}

/* Smooth, with normal and tangential parts. */
static void load(const double x[3], const double n[3], const void *par, double f[3])
{
	const double y = x[1];
	(void)par;
	f[0] = 0.3 * x[2] + (1 + 0.5 * y) * n[0] + 0.2 * sin(x[0]);
	f[1] = 0.2 * x[0] + (1 + 0.5 * y) * n[1];
	f[2] = -0.1 + (1 + 0.5 * y) * n[2] + 0.3 * x[0] * y;
}

/* Position coefficients (degree p) and the load f dS/dΩ on the degree-q grid, from the
 * normal and area element of the coefficients (DESIGN §3). */
static void make_surface(int p, int q, double **xc_out, double **fdS_out)
{
	struct surf S;

	surf_init(&S, p, q, shape, NULL);
	if (!S.sp || !S.sq || !S.xc || !S.xp || !S.fdS) {
		fprintf(stderr, "bench-pou: no memory\n");
		exit(1);
	}
	surf_load(&S, load, NULL);
	*xc_out = S.xc, *fdS_out = S.fdS;
	S.xc = S.fdS = NULL;
	surf_free(&S);
}

static int call(const struct run *r, double *u)
{
	return r->pou ? shcap_pou_velocity(r->h, r->xc, r->fdS, u)
	              : shcap_stokes_velocity(r->h, r->xc, r->fdS, u);
}

/* Best wall time of calls totalling at least BUDGET seconds (and at least 2). */
static double best_time(const struct run *r, double *u)
{
	double best = INFINITY, t0 = bench_now();

	for (int n = 0; n < 2 || bench_now() - t0 < BUDGET; n++) {
		double t = bench_now();
		if (call(r, u)) {
			fprintf(stderr, "bench-pou: %s\n", shcap_errmsg());
			exit(1);
		}
		t = bench_now() - t;
		best = t < best ? t : best;
	}
	return best;
}

static const char *patch_text(const struct run *r, char *buf, size_t len)
{
	if (r->pou)
		snprintf(buf, len, "%2dx%-2d  %.2f", r->nr, r->nth, r->rho);
	else
		snprintf(buf, len, "%s", "-");
	return buf;
}

/* The fastest run of method pou reaching err <= e (thread mode th), or NULL. */
static const struct run *fastest(const struct run *runs, int n, int pou, double e, int th)
{
	const struct run *best = NULL;

	for (int i = 0; i < n; i++)
		if (runs[i].pou == pou && runs[i].err <= e && (!best || runs[i].t[th] < best->t[th]))
			best = &runs[i];
	return best;
}

/* Seconds per call of method pou at error exactly e (thread mode th): log-log
 * interpolation between the fastest run reaching e and the run with the smallest error
 * of those that are faster but miss e (both on the method's error-time front); the
 * fastest run's time if no faster run exists; −1 if no run reaches e. */
static double time_at(const struct run *runs, int n, int pou, double e, int th)
{
	const struct run *a = fastest(runs, n, pou, e, th), *b = NULL;
	double x;

	if (!a)
		return -1;
	for (int i = 0; i < n; i++)
		if (runs[i].pou == pou && runs[i].err > e && runs[i].t[th] < a->t[th] &&
		    (!b || runs[i].err < b->err))
			b = &runs[i];
	if (!b)
		return a->t[th];
	x = (log(e) - log(a->err)) / (log(b->err) - log(a->err));
	return exp(log(a->t[th]) + x * (log(b->t[th]) - log(a->t[th])));
}

/* PoU settings per p (q, nr, nth, ρ; ρ = 0 stands for π; q = 0 ends a list): the
 * error-time front of the scan, about two per decade of error. */
struct setting { int q, nr, nth; double rho; };
enum { NSET = 10 };
static const struct setting pou_set[3][NSET] = {
	{ { 10, 12, 15, 3.0 }, { 12, 12, 18, 3.0 }, { 14, 14, 21, 3.0 }, { 16, 14, 21, 3.0 },
	  { 16, 18, 22, 3.0 }, { 24, 20, 30, 0 }, { 24, 24, 36, 0 }, { 28, 24, 30, 0 } },
	{ { 12, 8, 16, 2.0 }, { 12, 12, 15, 2.5 }, { 12, 12, 18, 0 }, { 15, 14, 21, 3.0 },
	  { 18, 18, 22, 3.0 }, { 24, 20, 25, 0 }, { 24, 24, 30, 0 }, { 36, 24, 36, 3.0 } },
	{ { 16, 8, 16, 1.5 }, { 16, 10, 15, 1.5 }, { 16, 12, 18, 2.5 }, { 16, 14, 21, 3.0 },
	  { 20, 18, 22, 3.0 }, { 24, 22, 27, 3.0 }, { 28, 24, 30, 0 }, { 32, 28, 35, 0 } },
};

int main(void)
{
	const int ps[3] = { 8, 12, 16 }, nthr = omp_get_num_procs();
	const double levels[3] = { 1e-4, 1e-6, 1e-8 };
	const double gs_factor[6] = { 1, 1.25, 1.5, 2, 2.5, 3 };
	int verdict[3][3]; /* [p][level]: 1 GS, 2 PoU, 0 neither */
	double ratio[3][3];

	printf("# bench-pou: single-layer velocity, free space, deformed capsule; error against\n"
	       "# Graham-Sloan at q = 4p; seconds per call, best of %d rounds (1 thread, %d)\n",
	       ROUNDS, nthr);
	printf("#  p  method  q    patch       error      1 thr [ms]  %d thr [ms]\n", nthr);
	for (int ip = 0; ip < 3; ip++) {
		const int p = ps[ip];
		struct run runs[MAXRUN];
		int n = 0;
		double *uref, *u, scale = 0, *xr, *fr;
		const size_t np = 3 * (size_t)(p + 1) * (2 * p + 2);

		uref = malloc(np * sizeof *uref);
		u = malloc(np * sizeof *u);
		make_surface(p, 4 * p, &xr, &fr);
		{
			shcap_stokes *st = shcap_stokes_alloc(p, 4 * p, 0);
			if (!st || shcap_stokes_velocity(st, xr, fr, uref)) {
				fprintf(stderr, "bench-pou: %s\n", shcap_errmsg());
				return 1;
			}
			shcap_stokes_free(st);
		}
		free(xr), free(fr);
		for (size_t i = 0; i < np; i++)
			scale = fmax(scale, fabs(uref[i]));

		for (int k = 0; k < 6; k++)
			runs[n++] = (struct run){ .pou = 0, .q = (int)lround(p * gs_factor[k]) };
		for (int k = 0; k < NSET && pou_set[ip][k].q; k++) {
			const struct setting *c = &pou_set[ip][k];
			runs[n++] = (struct run){ .pou = 1, .q = c->q, .nr = c->nr, .nth = c->nth,
			                          .rho = c->rho > 0 ? c->rho : M_PI };
		}
		{
			const int q = 2 * p, nr = 2 * (int)lround(sqrt(q + 1.0));
			runs[n++] = (struct run){ .pou = 1, .q = q, .nr = nr, .nth = 2 * nr,
			                          .rho = M_PI / sqrt(q + 1.0), .note = "Zhao et al. default" };
		}
		omp_set_num_threads(nthr);
		for (int i = 0; i < n; i++) {
			struct run *r = &runs[i];
			double e = 0;
			make_surface(p, r->q, &r->xc, &r->fdS);
			r->h = r->pou ? (void *)shcap_pou_alloc(p, r->q, r->nr, r->nth, r->rho)
			              : (void *)shcap_stokes_alloc(p, r->q, 0);
			if (!r->h || call(r, u)) {
				fprintf(stderr, "bench-pou: %s\n", shcap_errmsg());
				return 1;
			}
			for (size_t k = 0; k < np; k++)
				e = fmax(e, fabs(u[k] - uref[k]));
			r->err = e / scale;
			r->t[0] = r->t[1] = INFINITY;
		}
		for (int round = 0; round < ROUNDS; round++)
			for (int i = 0; i < n; i++)
				for (int th = 0; th < 2; th++) {
					double t;
					omp_set_num_threads(th ? nthr : 1);
					t = best_time(&runs[i], u);
					runs[i].t[th] = fmin(runs[i].t[th], t);
				}
		for (int i = 0; i < n; i++) {
			char buf[64];
			const struct run *r = &runs[i];
			printf("  %2d  %-6s  %3d  %-10s  %.2e   %9.3f   %9.3f%s%s\n", p, r->pou ? "PoU" : "GS",
			       r->q, patch_text(r, buf, sizeof buf), r->err, 1e3 * r->t[0], 1e3 * r->t[1],
			       r->note ? "  " : "", r->note ? r->note : "");
		}
		for (int l = 0; l < 3; l++)
			for (int th = 0; th < 2; th++) {
				const struct run *g = fastest(runs, n, 0, levels[l], th);
				const struct run *z = fastest(runs, n, 1, levels[l], th);
				const double tg = time_at(runs, n, 0, levels[l], th);
				const double tz = time_at(runs, n, 1, levels[l], th);
				char buf[64];
				printf("# p=%-2d %.0e %d thr: fastest reaching it ", p, levels[l],
				       th ? nthr : 1);
				if (g)
					printf("GS q=%d %.3f ms", g->q, 1e3 * g->t[th]);
				else
					printf("GS none");
				if (z)
					printf(", PoU q=%d %s %.3f ms", z->q, patch_text(z, buf, sizeof buf),
					       1e3 * z->t[th]);
				else
					printf(", PoU none");
				if (g && z)
					printf("; at equal error GS %.3f, PoU %.3f ms: %s %.2fx\n", 1e3 * tg,
					       1e3 * tz, tg <= tz ? "GS" : "PoU", fmax(tg, tz) / fmin(tg, tz));
				else
					printf("\n");
				if (th == 0) {
					verdict[ip][l] = !g && !z ? 0 : !z || (g && tg <= tz) ? 1 : 2;
					ratio[ip][l] = g && z ? fmax(tg, tz) / fmin(tg, tz) : 0;
				}
			}
		for (int i = 0; i < n; i++) {
			if (runs[i].pou)
				shcap_pou_free(runs[i].h);
			else
				shcap_stokes_free(runs[i].h);
			free(runs[i].xc), free(runs[i].fdS);
		}
		free(uref), free(u);
	}
	printf("conclusion (1 thread, times interpolated to equal error; faster method, "
	       "speed-up; tie below %.2fx):", TIE);
	for (int ip = 0; ip < 3; ip++)
		for (int l = 0; l < 3; l++) {
			printf("%s", l ? ", " : ip ? "; " : " ");
			if (verdict[ip][l] == 0)
				printf("p=%d %.0e neither", ps[ip], levels[l]);
			else if (ratio[ip][l] == 0)
				printf("p=%d %.0e %s only", ps[ip], levels[l], verdict[ip][l] == 1 ? "GS" : "PoU");
			else
				printf("p=%d %.0e %s %.2fx%s", ps[ip], levels[l],
				       verdict[ip][l] == 1 ? "GS" : "PoU", ratio[ip][l],
				       ratio[ip][l] < TIE ? " (tie)" : "");
		}
	printf("\n");
	return 0;
}
