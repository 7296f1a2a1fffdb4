/* Single-layer Stokes velocity at the grid nodes (DESIGN §2, §5). API: stokes.h.
 *
 * Free-space part, rotation method (Graham & Sloan). For the target x0 with parameter
 * label (θ0, φ0), the rotated grid, nodes (θ'_j, φ'_k): the q+1 Gauss-Legendre rings of
 * degree q times N' equispaced φ', maps to the parameter-sphere points
 * (Θ_jk, Φ_jk + φ0), with (Θ_jk, Φ_jk) fixed per target latitude θ0 (rotation by θ0
 * about the y axis, then by φ0 about the z axis), and
 *     u(x0) = 1/(8π) Σ_jk W_j G0(x0 − x(y_jk)) · fdS(y_jk),
 *     W_j = w_j^GL (2π/N') Σ_{n≤q} P_n(cos θ'_j) · 2 sin(θ'_j/2)
 * (the weights of DESIGN §5 times |x̂0 − ŷ|, which F carries), N' = 2q+2 as on the
 * degree-q grid: the same angular spacing in θ' and φ'. (N' = q+2 would integrate a
 * band-limited F exactly, at half the cost, and does as well on a nearly spherical
 * capsule, but F is not band-limited: its φ' content grows with the anisotropy of the
 * surface metric, and on the ellipsoid 1.2 : 1 : 0.8 of t-stokes.c the error of a
 * normal load rose from 2e-13 to 5e-8 at p = 8, q = 16.) Sharing, per target latitude
 * and ring j:
 *   - Θ is even in φ' and Φ odd: nodes k and N'−k share the Legendre sums
 *     a_m(Θ) = Σ_n c_nm P̄_n^m(cos Θ) (cos part) and b_m (sin part) of all six fields
 *     (fdS: degree q, x: degree p);
 *   - the mirror latitude π − θ0 sees node k + N'/2 at (π − Θ, −Φ), where the same sums
 *     split into even and odd n − m give a_m(−cos Θ) = E − O (a_m(cos Θ) = E + O);
 *   - all 2p+2 targets of the latitude (φ0 = 2π l/(2p+2)) at once: with
 *     α_m = a_m cos mΦ + b_m sin mΦ, β_m = b_m cos mΦ − a_m sin mΦ the value at target l is
 *     Σ_m α_m cos(m φ0_l) + β_m sin(m φ0_l), a real DFT of length 2p+2 after folding m
 *     modulo 2p+2; evaluated directly with its two symmetries (l ↔ −l, l ↔ P − l), about
 *     P² multiply-adds for P = p+1 (2p+2 = 2·17 at p = 16 has no fast factorisation: a
 *     batched FFTW c2r of length 34 measured 94 ns, this sum about 50 ns per lane).
 * So the Legendre sums cost O(q^2) per unique node, (p+1)/2 latitude pairs x
 * (q+1)(q+2) unique nodes: O(p q^4) = O(p^5) in all; the Legendre functions come from
 * their three-term recurrence on the fly (a table of them would take
 * (p/2)(q+1)(q+2)(q+1)(q+2)/2 doubles, 45 MB at p = 16 and 310 MB at p = 24, and reading
 * it is slower than recomputing it).
 *
 * Work: a unit is one latitude pair times a chunk of blocks of BL unique rotated nodes
 * (lanes, vectorised); it accumulates lane-wise partial sums for its 2 (2p+2) targets,
 * reduced in a fixed order at the end, so the result is the same for any thread count.
 * Memory: the tables are O(p q^2) (geometry) and O(q^2); the scratch per thread
 * O(q^2 + p^2) (80 KB at p = 16); with a wall the transform tables of the image grids
 * dominate (q, 2q, 4q: 21 MB at p = 16, 70 MB at p = 24).
 *
 * Image part (wall): plain quadrature over the nodes of the degree-d grid, loads and
 * positions resampled from their coefficients, d = q, 2q or 4q. The image kernel of a
 * target is singular at its mirror point, 2 h_min or more from the surface, and the
 * grid quadrature error decays like exp(−c h_min d / (π R)) (node spacing π R / d, R the
 * largest distance of a node from the mean position): d is the smallest of q, 2q, 4q
 * with h_min d / (π R) >= IMAGE_XI, so the image part keeps about the accuracy of the
 * free-space part down to h_min ≈ 0.6 π R / q (t-stokes.c measures it). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif
#if defined(__SSE2__)
#include <immintrin.h>
#endif

#include "green.h"
#include "sht.h"
#include "status.h"
#include "threads-internal.h"
#include "stokes.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef M_SQRT2
#define M_SQRT2 1.41421356237309504880
#endif

/* Lanes: one generic vector (GCC, Clang) vd of NB doubles as wide as the vector
 * registers the build targets (wider ones are split through memory by the compiler),
 * BV of them per block of rotated nodes, so that the inner loops keep their
 * accumulators in registers. */
#if defined(__AVX512F__)
enum { NB = 8 };
#elif defined(__AVX__)
enum { NB = 4 };
#else
enum { NB = 2 };
#endif
enum { BV = 2, BL = BV * NB }; /* vd and lanes per block */
/* Loop over the BV vectors of a block, unrolled so that arrays indexed by v stay in
 * registers (GCC keeps them in memory otherwise). */
#define FOR_V(v) _Pragma("GCC unroll 4") for (int v = 0; v < BV; v++)
enum { CHUNK = 32 / BL };      /* blocks per work unit: 32 rotated nodes */
enum { NI = 8 };               /* lanes of the image sums */
/* Fields on the rotated grids: for the single layer fdS x, y, z (degree q), position x,
 * y, z (degree p); for the double layer n dS x, y, z (degree q), position, density u x,
 * y, z (degree p). Twice as many cos and sin Legendre sums. */
enum { NF = 6, NF_DL = 9, NF_MAX = NF_DL };
enum { NF_FIXED = 6 }; /* double layer: the fields n dS and position, fixed per surface */

/* Image quadrature degree: the smallest d of q, 2q, 4q with h_min d / (π R) >= IMAGE_XI
 * (4q if none). Measured (t-stokes.c prints it): the degree-d error is about 1e-10
 * (p = 8) and 1e-11 (p = 16) relative at h_min d/(π R) = 2.5, and grows tenfold per 0.3
 * below that. */
#define IMAGE_XI 2.5
enum { IMAGE_LEVELS = 3 }; /* q, 2q, 4q */

typedef double vd __attribute__((vector_size(NB * sizeof(double))));
typedef long long vl __attribute__((vector_size(NB * sizeof(double)))); /* masks */

struct scratch {              /* in vd; the innermost index is always v < BV */
	vd *Pb;               /* (q+1)(q+2)/2: P̄_n^m of a block, (n, m) at moff[m] + n − m */
	vd *Ta, *Tb;          /* 4 families x nf x (P+1): folded α, β */
	vd *CS;               /* 2 x (P+1): cos and sin parts of one transform */
	vd *V;                /* 4 x nf x nt: field values at the rotated nodes */
	vd *acc;              /* 2 sides x nt x 3: lane partial sums */
};

struct shcap_stokes {
	int p, q, wall;
	int nt, P, L;         /* targets per latitude 2p+2, P = p+1, L = P/2 */
	int npair, nblk, nchunk, nunit;
	size_t np_p, np_q;
	shcap_sht *sp, *sq;   /* degree p, q */
	shcap_sht *si[IMAGE_LEVELS]; /* image grids q (= sq), 2q, 4q (wall only) */
	int img_max;          /* finest image degree */
	vd *geo;              /* npair x nblk x 6 x BV: cos Θ, sin Θ, cos Φ, sin Φ, W1, W2 */
	double *ra, *rab;     /* recurrence coefficients a, a b of (n, m) at moff[m] + n − m */
	double *fmm;          /* q+1: sqrt((2m+1)/(2m)) */
	int *moff;            /* q+1: offset of order m in the packed coefficients */
	int *fr;              /* q+1: folded index of order m */
	double *fs;           /* q+1: sign of β after folding */
	double *cosT, *sinT;  /* (L+1) x (P+1): cos, sin (π r l / P) */
	/* per call */
	double *fcoef;        /* 3 x (q+1)^2 */
	double *x0;           /* 3 x np_p: target positions */
	double *cf;           /* packed coefficients, moff[q]+1 x 2 nf */
	double *part;         /* nunit x 2 x nt x 3 */
	double *cpad;         /* (img_max+1)^2: coefficients resized to the image grid */
	double *ximg, *gimg;  /* 3 x img_ld: image-grid positions and weighted loads */
	size_t img_ld;        /* npoints(img_max) rounded up to NI */
	double *uimg;         /* 3 x np_p */
	int img_force, img_deg;
	int nf;               /* fields of this call: NF (single layer) or NF_DL */
	int nthr, nf_scr;     /* threads, and the fields the scratch holds */
	struct scratch *scr;
	void *scr_mem;
	struct dlayer *dl;    /* double layer: allocated by its first _prepare */
};

/* The surface of the double layer (shcap_stokes_double_layer_prepare) and its scratch. */
struct dlayer {
	double *ncoef;        /* 3 x (q+1)^2: n dS coefficients */
	double *x;            /* 3 x (p+1)^2: the position */
	double *u0;           /* 3 x np_p: the density at the targets */
	double *nimg, *uimg;  /* 3 x img_ld: n dS x area weight, density on the image grid */
	double *wimg;         /* 3 x np_p: image part */
	int img_deg;
	int subtract;         /* integrate u − u(x0) (the rigid-motion identity adds −u(x0)) */
	/* the values of n dS and of the position (fields 0..5) at the rotated nodes of every
	 * block and family, which do not change between the _apply calls of one _prepare:
	 * stored by the first _apply, read by the others, which sum and transform the
	 * density alone (npair x nblk x 4 x NF_FIXED x nt x BV vd) */
	vd *fixed;
	int have_fixed;
};

static inline size_t lidx(int n, int m) { return (size_t)n * (n + 1) / 2 + m; }

/* Azimuths N' of the rotated grids (even: the mirror latitude uses node k + N'/2). */
static inline int rot_nlon(int q) { return 2 * q + 2; }

static void *xalloc(size_t n, int *fail)
{
	void *ptr = n ? aligned_alloc(64, (n * sizeof(double) + 63) / 64 * 64) : NULL;

	if (n && !ptr)
		*fail = 1;
	return ptr;
}

void shcap_stokes_free(shcap_stokes *s)
{
	if (!s)
		return;
	shcap_sht_free(s->sp);
	shcap_sht_free(s->sq);
	for (int i = 1; i < IMAGE_LEVELS; i++)
		shcap_sht_free(s->si[i]);
	free(s->geo);
	free(s->ra);
	free(s->rab);
	free(s->fmm);
	free(s->moff);
	free(s->fr);
	free(s->fs);
	free(s->cosT);
	free(s->sinT);
	free(s->fcoef);
	free(s->x0);
	free(s->cf);
	free(s->part);
	free(s->cpad);
	free(s->ximg);
	free(s->gimg);
	free(s->uimg);
	free(s->scr);
	free(s->scr_mem);
	if (s->dl) {
		free(s->dl->ncoef);
		free(s->dl->x);
		free(s->dl->u0);
		free(s->dl->nimg);
		free(s->dl->uimg);
		free(s->dl->wimg);
		free(s->dl->fixed);
		free(s->dl);
	}
	free(s);
}

/* Rotated-grid geometry of every latitude pair, in blocks of BL lanes. */
static void build_geometry(shcap_stokes *s)
{
	const int q = s->q, nrot = rot_nlon(q), nu = nrot / 2 + 1;
	const double *ct0 = shcap_sht_cos_theta(s->sp), *st0 = shcap_sht_sin_theta(s->sp);
	const double *ct = shcap_sht_cos_theta(s->sq), *st = shcap_sht_sin_theta(s->sq);
	const double *wgl = shcap_sht_weights(s->sq);
	const int nnode = (q + 1) * nu;

	for (int ip = 0; ip < s->npair; ip++)
		for (int node = 0; node < s->nblk * BL; node++) {
			/* padding lanes repeat node 0 with zero weight: finite, no contribution */
			int valid = node < nnode, nd = valid ? node : 0;
			int j = nd / nu, u = nd % nu;
			double cphi, sphi, W, Pn, Pm, sum;
			double *g = (double *)(s->geo + ((size_t)ip * s->nblk + node / BL) * 6 * BV) +
			            node % BL;

			if (2 * u == nrot)
				cphi = -1, sphi = 0;
			else if (u == 0)
				cphi = 1, sphi = 0;
			else
				cphi = cos(2 * M_PI * u / nrot), sphi = sin(2 * M_PI * u / nrot);
			/* unit vector of rotated node (θ'_j, φ'_u) after the rotation by θ0 */
			double yx = st[j] * cphi * ct0[ip] + ct[j] * st0[ip];
			double yy = st[j] * sphi;
			double yz = -st[j] * cphi * st0[ip] + ct[j] * ct0[ip];
			double sT = hypot(yx, yy);

			g[0] = yz;
			g[1 * BL] = sT;
			g[2 * BL] = sT > 0 ? yx / sT : 1;
			g[3 * BL] = sT > 0 ? yy / sT : 0;
			/* W_j: Gauss weight x Σ_n P_n(cos θ'_j) x |x̂0 − ŷ| = 2 sin(θ'/2) */
			Pm = 1, Pn = ct[j], sum = 1 + ct[j];
			for (int n = 1; n < q; n++) {
				double t = ((2 * n + 1) * ct[j] * Pn - n * Pm) / (n + 1);
				Pm = Pn, Pn = t, sum += t;
			}
			W = wgl[j] * 2 * M_PI / nrot * sum * st[j] / sqrt(0.5 * (1 + ct[j]));
			g[4 * BL] = valid ? W : 0;
			g[5 * BL] = valid && u != 0 && 2 * u != nrot ? W : 0;
		}
}

static void build_tables(shcap_stokes *s)
{
	const int q = s->q, P = s->P, nt = s->nt;
	int m, n, l, r;

	s->fmm[0] = 1;
	s->moff[0] = 0;
	for (m = 1; m <= q; m++) {
		s->fmm[m] = sqrt((2.0 * m + 1) / (2.0 * m));
		s->moff[m] = s->moff[m - 1] + (q - m + 2);
	}
	/* P̄_n^m = a x P̄_{n-1}^m − a b P̄_{n-2}^m, a = sqrt((4n²−1)/(n²−m²)),
	 * b = sqrt(((n−1)²−m²)/(4(n−1)²−1)); b = 0 for n = m+1 */
	for (m = 0; m <= q; m++) {
		s->ra[s->moff[m]] = s->rab[s->moff[m]] = 0;
		for (n = m + 1; n <= q; n++) {
			double n2 = (double)n * n, m2 = (double)m * m, n1 = (double)(n - 1) * (n - 1);
			double a = sqrt((4 * n2 - 1) / (n2 - m2));
			s->ra[s->moff[m] + n - m] = a;
			s->rab[s->moff[m] + n - m] = a * sqrt((n1 - m2) / (4 * n1 - 1));
		}
	}
	for (m = 0; m <= q; m++) {
		r = m % nt;
		s->fr[m] = r <= P ? r : nt - r;
		s->fs[m] = r <= P ? 1 : -1;
	}
	for (l = 0; l <= s->L; l++)
		for (r = 0; r <= P; r++) {
			int k = (r * l) % (2 * P);
			s->cosT[l * (P + 1) + r] = cos(M_PI * k / P);
			/* exact zeros: the sine terms of r = 0 and r = P (and l = 0) vanish */
			s->sinT[l * (P + 1) + r] = k % P ? sin(M_PI * k / P) : 0;
		}
}

/* Scratch of every thread for calls of nf fields per rotated node (replaces any). */
static int alloc_scratch(shcap_stokes *s, int nf)
{
	const size_t P1 = s->P + 1, nt = s->nt;
	const size_t per = BV * ((lidx(s->q, s->q) + 1) + 2 * 4 * nf * P1 + 2 * P1 + 4 * nf * nt + 2 * nt * 3);
	int fail = 0;
	vd *mem;

	free(s->scr);
	free(s->scr_mem);
	s->scr = calloc(s->nthr, sizeof *s->scr);
	s->scr_mem = mem = xalloc(per * NB * s->nthr, &fail);
	s->nf_scr = nf;
	if (!s->scr || fail)
		return shcap_error(SHCAP_ENOMEM, "no memory for Stokes scratch");
	for (int t = 0; t < s->nthr; t++) {
		struct scratch *w = &s->scr[t];
		vd *m = mem + per * t;
		w->Pb = m, m += BV * (lidx(s->q, s->q) + 1);
		w->Ta = m, m += BV * 4 * nf * P1;
		w->Tb = m, m += BV * 4 * nf * P1;
		w->CS = m, m += BV * 2 * P1;
		w->V = m, m += BV * 4 * nf * nt;
		w->acc = m;
	}
	return 0;
}

shcap_stokes *shcap_stokes_alloc(int p, int q, int wall)
{
	shcap_stokes *s;
	int fail = 0;

	if (p < 1 || q < p || q > SHCAP_SHT_PMAX) {
		shcap_error(SHCAP_EINVAL, "Stokes degrees p = %d, q = %d: need 1 <= p <= q <= %d",
		            p, q, SHCAP_SHT_PMAX);
		return NULL;
	}
	s = calloc(1, sizeof *s);
	if (!s) {
		shcap_error(SHCAP_ENOMEM, "no memory for Stokes tables");
		return NULL;
	}
	s->nthr = shcap_threads_scratch();
	s->p = p, s->q = q, s->wall = wall != 0;
	s->nt = 2 * p + 2, s->P = p + 1, s->L = s->P / 2;
	s->npair = p / 2 + 1;
	s->nblk = ((q + 1) * (rot_nlon(q) / 2 + 1) + BL - 1) / BL;
	s->nchunk = (s->nblk + CHUNK - 1) / CHUNK;
	s->nunit = s->npair * s->nchunk;
	if (!(s->sp = shcap_sht_alloc(p)) || !(s->sq = shcap_sht_alloc(q))) {
		shcap_stokes_free(s);
		return NULL;
	}
	s->si[0] = s->sq;
	s->img_max = q;
	for (int i = 1; s->wall && i < IMAGE_LEVELS && 2 * s->img_max <= SHCAP_SHT_PMAX; i++) {
		if (!(s->si[i] = shcap_sht_alloc(2 * s->img_max))) {
			shcap_stokes_free(s);
			return NULL;
		}
		s->img_max *= 2;
	}
	s->np_p = shcap_sht_npoints(s->sp);
	s->np_q = shcap_sht_npoints(s->sq);
	s->geo = xalloc((size_t)s->npair * s->nblk * 6 * BL, &fail);
	/* xalloc's 64-byte alignment is what vd (NB doubles) needs */
	s->ra = xalloc(lidx(q, q) + 1, &fail);
	s->rab = xalloc(lidx(q, q) + 1, &fail);
	s->fmm = xalloc(q + 1, &fail);
	s->moff = malloc((q + 1) * sizeof *s->moff);
	s->fr = malloc((q + 1) * sizeof *s->fr);
	s->fs = xalloc(q + 1, &fail);
	s->cosT = xalloc((size_t)(s->L + 1) * (s->P + 1), &fail);
	s->sinT = xalloc((size_t)(s->L + 1) * (s->P + 1), &fail);
	s->fcoef = xalloc(3 * shcap_sht_ncoef(q), &fail);
	s->x0 = xalloc(3 * s->np_p, &fail);
	s->cf = xalloc((lidx(q, q) + 1) * 2 * NF_MAX, &fail);
	s->part = xalloc((size_t)s->nunit * 2 * s->nt * 3, &fail);
	s->uimg = xalloc(3 * s->np_p, &fail);
	if (s->wall) {
		size_t n = shcap_sht_npoints(s->si[0]);
		for (int i = 1; i < IMAGE_LEVELS; i++)
			if (s->si[i])
				n = shcap_sht_npoints(s->si[i]);
		s->img_ld = (n + NI - 1) / NI * NI;
		s->cpad = xalloc(shcap_sht_ncoef(s->img_max), &fail);
		s->ximg = xalloc(3 * s->img_ld, &fail);
		s->gimg = xalloc(3 * s->img_ld, &fail);
	}
	if (fail || !s->moff || !s->fr) {
		shcap_stokes_free(s);
		shcap_error(SHCAP_ENOMEM, "no memory for Stokes tables (p = %d, q = %d)", p, q);
		return NULL;
	}
	build_geometry(s);
	build_tables(s);
	if (alloc_scratch(s, NF)) {
		shcap_stokes_free(s);
		return NULL;
	}
	return s;
}

int shcap_stokes_image_degree(const shcap_stokes *s) { return s->wall ? s->img_deg : 0; }

double shcap_stokes_image_degree_wanted(double hmin, double R)
{
	return IMAGE_XI * M_PI * R / hmin;
}

/* The image grid of degree deg (q, 2q, 4q), or NULL. */
static shcap_sht *image_grid(const shcap_stokes *s, int deg)
{
	for (int i = 0, d = s->q; i < IMAGE_LEVELS; i++, d *= 2)
		if (d == deg)
			return s->si[i];
	return NULL;
}

int shcap_stokes_set_image_degree(shcap_stokes *s, int degree)
{
	if (degree != 0 && !(s->wall && image_grid(s, degree)))
		return shcap_error(SHCAP_EINVAL, "image degree %d: not 0 or one of q, 2q, .. %d",
		                   degree, s->img_max);
	s->img_force = degree;
	return 0;
}

/* 1/sqrt of the lanes. sqrt() does not vectorise under -fmath-errno (the default); the
 * vector instructions give the same correctly rounded results. */
static inline void rsqrt_v(vd *r2)
{
#if defined(__AVX512F__)
	*r2 = (vd)_mm512_div_pd(_mm512_set1_pd(1.0), _mm512_sqrt_pd((__m512d)*r2));
#elif defined(__AVX__)
	*r2 = (vd)_mm256_div_pd(_mm256_set1_pd(1.0), _mm256_sqrt_pd((__m256d)*r2));
#elif defined(__SSE2__)
	*r2 = (vd)_mm_div_pd(_mm_set1_pd(1.0), _mm_sqrt_pd((__m128d)*r2));
#else
	for (int b = 0; b < NB; b++)
		(*r2)[b] = 1 / sqrt((*r2)[b]);
#endif
}

/* A scalar in every lane (a macro: vd arguments and results change the ABI, -Wpsabi). */
#define splat(a) ((vd){ 0 } + (a))

/* Six Legendre sums over every other degree: out[c] = Σ_{k = k0, k0+2, ..<= k1}
 * cf[k nc + c] Pb[k] for the BV vectors of a block; accumulators in registers. */
static inline void sums6(const vd *restrict Pb, const double *restrict cf, int nc, int k0,
                         int k1, vd out[6][BV])
{
	vd a[6][BV];

	for (int c = 0; c < 6; c++)
		FOR_V(v)
			a[c][v] = splat(0);
	for (int k = k0; k <= k1; k += 2) {
		const double *restrict c = cf + (size_t)k * nc;
#pragma GCC unroll 6
		for (int i = 0; i < 6; i++)
			FOR_V(v)
				a[i][v] += c[i] * Pb[k * BV + v];
	}
	for (int c = 0; c < 6; c++)
		FOR_V(v)
			out[c][v] = a[c][v];
}

/* Legendre sums of all orders for the lanes of one block, folded into the transform
 * inputs Ta, Tb (families x nf x (P+1)) of the families F0 (latitude, +Φ), F1
 * (latitude, −Φ), F2 (mirror, −Φ), F3 (mirror, +Φ). Per order m: E, O = Σ_n c_nm
 * P̄_n^m(cos Θ) over even and odd n − m for the 2 nf cos/sin components (fdS or n dS up
 * to n = q; the position and the density up to n = p); a_m = E ± O on the latitude and
 * its mirror; then phase (α, β) and fold modulo nt. */
static void block_sums(const shcap_stokes *s, struct scratch *w, const vd *restrict g,
                       int nfam, int density_only)
{
	const int p = s->p, P1 = s->P + 1, nf = s->nf, nc = 2 * nf;
	/* the density alone (the double layer's fields 6..8, degree p): the table and the
	 * orders up to p, the same operations for what they compute */
	const int q = density_only ? p : s->q, f0 = density_only ? NF_FIXED : 0;
	const size_t fam = (size_t)nf * P1 * BV;
	vd *restrict Pb = w->Pb, *restrict Ta = w->Ta, *restrict Tb = w->Tb;

	vd x[BV], cp[BV], sp[BV], cm[BV], sm[BV];

	/* the table of P̄_n^m for the block: seeds P̄_m^m (sqrt(2) of the real basis for
	 * m > 0, sht.h), then the recurrence in n for all m at once, whose chains are
	 * independent (a chain of one m alone is latency-bound) */
	FOR_V(v) {
		vd pmm = splat(0.5 / sqrt(M_PI)); /* P̄_0^0 = 1/sqrt(4π) */
		x[v] = g[v], cp[v] = g[2 * BV + v], sp[v] = g[3 * BV + v];
		Pb[v] = pmm;
		for (int m = 1; m <= q; m++) {
			pmm *= s->fmm[m] * g[BV + v];
			/* flush what would become subnormal (slow) for Θ near a pole */
			pmm = (vd)((vl)pmm & (vl)(pmm > 1e-290));
			Pb[s->moff[m] * BV + v] = M_SQRT2 * pmm;
		}
	}
	for (int m = 0; m < q; m++)
		FOR_V(v) {
			const size_t i = (size_t)s->moff[m] + 1;
			Pb[i * BV + v] = s->ra[i] * x[v] * Pb[(i - 1) * BV + v];
		}
	for (int k = 2; k <= q; k++)
		for (int m = 0; m <= q - k; m++) {
			const size_t i = (size_t)s->moff[m] + k;
			const double a = s->ra[i], ab = s->rab[i];
			FOR_V(v)
				Pb[i * BV + v] = a * x[v] * Pb[(i - 1) * BV + v] - ab * Pb[(i - 2) * BV + v];
		}
	FOR_V(v)
		cm[v] = splat(1), sm[v] = splat(0);
	for (int m = 0; m <= q; m++) {
		const double *restrict cf = s->cf + (size_t)s->moff[m] * nc;
		const vd *restrict Pm = Pb + (size_t)s->moff[m] * BV;
		const int nfield = m <= p ? nf : 3, r = s->fr[m];
		const double sg = s->fs[m];
		vd E[2 * NF_MAX][BV], O[2 * NF_MAX][BV];

		if (m > 0)
			FOR_V(v) {
				vd c = cm[v] * cp[v] - sm[v] * sp[v];
				sm[v] = sm[v] * cp[v] + cm[v] * sp[v];
				cm[v] = c;
			}
		if (!density_only) {
			sums6(Pm, cf, nc, 0, q - m, E);
			sums6(Pm, cf, nc, 1, q - m, O);
		}
		for (int g = density_only ? 2 * NF_FIXED : 6; m <= p && g < nc; g += 6) {
			sums6(Pm, cf + g, nc, 0, p - m, E + g);
			sums6(Pm, cf + g, nc, 1, p - m, O + g);
		}
		for (int f = f0; f < nfield; f++)
			FOR_V(v) {
				vd *ta = Ta + ((size_t)f * P1 + r) * BV + v, *tb = Tb + ((size_t)f * P1 + r) * BV + v;
				vd A = E[2 * f][v] + O[2 * f][v], B = E[2 * f + 1][v] + O[2 * f + 1][v];
				vd Ac = A * cm[v], As = A * sm[v], Bc = B * cm[v], Bs = B * sm[v];
				ta[0] += Ac + Bs;
				tb[0] += sg * (Bc - As);
				ta[fam] += Ac - Bs;
				tb[fam] += sg * (Bc + As);
				if (nfam == 4) {
					A = E[2 * f][v] - O[2 * f][v], B = E[2 * f + 1][v] - O[2 * f + 1][v];
					Ac = A * cm[v], As = A * sm[v], Bc = B * cm[v], Bs = B * sm[v];
					ta[2 * fam] += Ac - Bs;
					tb[2 * fam] += sg * (Bc + As);
					ta[3 * fam] += Ac + Bs;
					tb[3 * fam] += sg * (Bc - As);
				}
			}
	}
}

/* Values at all nt targets of the latitude: g_l = Σ_r Ta_r cos(π r l/P) + Tb_r sin(...),
 * r = 0..rmax (<= P), from the symmetries g_{nt−l} = C_l − S_l and r-parity for
 * l ↔ P − l. Even and odd r in one loop: eight independent sums (latency). */
static void transform(const shcap_stokes *s, vd *restrict C, const vd *restrict Ta,
                      const vd *restrict Tb, int rmax, vd *restrict V)
{
	const int P = s->P, P1 = P + 1, nt = s->nt;
	vd *restrict S = C + P1 * BV;

	for (int l = 0; l <= s->L; l++) {
		const double *restrict ct = s->cosT + (size_t)l * P1, *restrict st = s->sinT + (size_t)l * P1;
		vd ce[BV], co[BV], se[BV], so[BV];
		int r;
		FOR_V(v)
			ce[v] = co[v] = se[v] = so[v] = splat(0);
		for (r = 0; r < rmax; r += 2)
			FOR_V(v) {
				ce[v] += ct[r] * Ta[r * BV + v];
				co[v] += ct[r + 1] * Ta[(r + 1) * BV + v];
				se[v] += st[r] * Tb[r * BV + v];
				so[v] += st[r + 1] * Tb[(r + 1) * BV + v];
			}
		if (r == rmax)
			FOR_V(v) {
				ce[v] += ct[r] * Ta[r * BV + v];
				se[v] += st[r] * Tb[r * BV + v];
			}
		FOR_V(v) {
			C[(P - l) * BV + v] = ce[v] - co[v];
			S[(P - l) * BV + v] = so[v] - se[v];
			C[l * BV + v] = ce[v] + co[v];
			S[l * BV + v] = se[v] + so[v];
		}
	}
	FOR_V(v) {
		V[v] = C[v];
		V[P * BV + v] = C[P * BV + v];
	}
	for (int l = 1; l < P; l++)
		FOR_V(v) {
			V[l * BV + v] = C[l * BV + v] + S[l * BV + v];
			V[(nt - l) * BV + v] = C[l * BV + v] - S[l * BV + v];
		}
}

/* Stokeslet sums of one block for the targets of latitude lat: V holds the two
 * families of that side (2 x NF x nt); acc (nt x 3) += W G0(x0 − x) · fdS, with
 * G0·f = f/r + r (r·f)/r³. W: the lane weights of the two families (2 x BV). */
static void kernel_block(const shcap_stokes *s, vd *restrict acc, const vd *restrict V,
                         int lat, const vd *restrict W)
{
	const int nt = s->nt;
	const size_t fs = (size_t)nt * BV;
	const double *X0 = s->x0 + (size_t)lat * nt;

	for (int l = 0; l < nt; l++) {
		const vd x0 = splat(X0[l]), y0 = splat(X0[s->np_p + l]),
		         z0 = splat(X0[2 * s->np_p + l]);
		FOR_V(v) {
			vd ax = acc[(3 * l) * BV + v], ay = acc[(3 * l + 1) * BV + v],
			   az = acc[(3 * l + 2) * BV + v];
			for (int F = 0; F < 2; F++) {
				const vd *vv = V + F * NF * fs + l * BV + v;
				vd rx = x0 - vv[3 * fs], ry = y0 - vv[4 * fs], rz = z0 - vv[5 * fs];
				vd fx = vv[0], fy = vv[fs], fz = vv[2 * fs];
				vd ir = rx * rx + ry * ry + rz * rz;
				rsqrt_v(&ir);
				vd i1 = W[F * BV + v] * ir;
				vd d = i1 * ir * ir * (rx * fx + ry * fy + rz * fz);
				ax += i1 * fx + d * rx;
				ay += i1 * fy + d * ry;
				az += i1 * fz + d * rz;
			}
			acc[(3 * l) * BV + v] = ax, acc[(3 * l + 1) * BV + v] = ay;
			acc[(3 * l + 2) * BV + v] = az;
		}
	}
}

/* Double-layer sums of one block for the targets of latitude lat, as kernel_block: V
 * holds n dS, the position and the density u of the two families (2 x NF_DL x nt); acc
 * += W D0(x0 − x; n dS) · (u − u0), D0 = 6 (r·n) r r/|r|⁵ (green.h), u0 the density at
 * the target when the rigid-motion identity is subtracted, else 0. */
static void dlayer_block(const shcap_stokes *s, vd *restrict acc, const vd *restrict V,
                         int lat, const vd *restrict W)
{
	const int nt = s->nt, sub = s->dl->subtract;
	const size_t fs = (size_t)nt * BV, np = s->np_p;
	const double *X0 = s->x0 + (size_t)lat * nt, *U0 = s->dl->u0 + (size_t)lat * nt;

	for (int l = 0; l < nt; l++) {
		const vd x0 = splat(X0[l]), y0 = splat(X0[np + l]), z0 = splat(X0[2 * np + l]);
		const vd u0 = splat(sub ? U0[l] : 0), v0 = splat(sub ? U0[np + l] : 0),
		         w0 = splat(sub ? U0[2 * np + l] : 0);
		FOR_V(v) {
			vd ax = acc[(3 * l) * BV + v], ay = acc[(3 * l + 1) * BV + v],
			   az = acc[(3 * l + 2) * BV + v];
			for (int F = 0; F < 2; F++) {
				const vd *vv = V + F * NF_DL * fs + l * BV + v;
				vd rx = x0 - vv[3 * fs], ry = y0 - vv[4 * fs], rz = z0 - vv[5 * fs];
				vd rn = rx * vv[0] + ry * vv[fs] + rz * vv[2 * fs];
				vd ru = rx * (vv[6 * fs] - u0) + ry * (vv[7 * fs] - v0) +
				        rz * (vv[8 * fs] - w0);
				vd ir = rx * rx + ry * ry + rz * rz;
				rsqrt_v(&ir);
				vd i2 = ir * ir;
				vd c = 6 * W[F * BV + v] * ir * i2 * i2 * rn * ru;
				ax += c * rx;
				ay += c * ry;
				az += c * rz;
			}
			acc[(3 * l) * BV + v] = ax, acc[(3 * l + 1) * BV + v] = ay;
			acc[(3 * l + 2) * BV + v] = az;
		}
	}
}

static void run_unit(const shcap_stokes *s, struct scratch *w, int unit)
{
	const int ip = unit / s->nchunk, ch = unit % s->nchunk, nt = s->nt;
	const int P1 = s->P + 1, mirror = s->p - ip, nfam = mirror != ip ? 4 : 2;
	const int b0 = ch * CHUNK, b1 = b0 + CHUNK < s->nblk ? b0 + CHUNK : s->nblk;
	const int nf = s->nf;
	const size_t nT = (size_t)nfam * nf * P1 * BV;
	double *part = s->part + (size_t)unit * 2 * nt * 3;

	for (int i = 0; i < 2 * nt * 3 * BV; i++)
		w->acc[i] = splat(0);
	for (int blk = b0; blk < b1; blk++) {
		const vd *g = s->geo + ((size_t)ip * s->nblk + blk) * 6 * BV;
		/* double layer: the fixed fields of this block, stored or to store */
		vd *fixed = nf == NF_DL ? s->dl->fixed + ((size_t)ip * s->nblk + blk) *
		                                          4 * NF_FIXED * nt * BV : NULL;
		const int reuse = fixed && s->dl->have_fixed;
		const size_t row = (size_t)nt * BV; /* one field of one family in V */

		for (size_t i = 0; i < nT; i++)
			w->Ta[i] = w->Tb[i] = splat(0);
		block_sums(s, w, g, nfam, reuse);
		/* the position (fields 3..5) has orders m <= p only: Ta_P = 0 */
		for (int i = 0; i < nfam * nf; i++)
			if (!reuse || i % nf >= NF_FIXED)
				transform(s, w->CS, w->Ta + (size_t)i * P1 * BV,
				          w->Tb + (size_t)i * P1 * BV, i % nf < 3 ? s->P : s->p,
				          w->V + (size_t)i * row);
		/* the double layer's fixed fields to its store, or back from it (copied: the
		 * kernel reads V faster than the store, measured 53 against 68 ms a column
		 * of the p = 12 red cell's operator) */
		for (int F = 0; fixed && F < nfam; F++) {
			vd *V = w->V + (size_t)F * nf * row, *C = fixed + (size_t)F * NF_FIXED * row;
			if (reuse)
				memcpy(V, C, NF_FIXED * row * sizeof *V);
			else
				memcpy(C, V, NF_FIXED * row * sizeof *V);
		}
		if (nf == NF_DL) {
			dlayer_block(s, w->acc, w->V, ip, g + 4 * BV);
			if (nfam == 4)
				dlayer_block(s, w->acc + 3 * nt * BV, w->V + 2 * nf * nt * BV, mirror,
				             g + 4 * BV);
			continue;
		}
		kernel_block(s, w->acc, w->V, ip, g + 4 * BV);
		if (nfam == 4)
			kernel_block(s, w->acc + 3 * nt * BV, w->V + 2 * NF * nt * BV, mirror, g + 4 * BV);
	}
	/* lane sums in a fixed order */
	for (int i = 0; i < 2 * nt * 3; i++) {
		double sum = 0;
		FOR_V(v)
			for (int b = 0; b < NB; b++)
				sum += w->acc[i * BV + v][b];
		part[i] = sum;
	}
}

/* Pack the coefficients by order for the Legendre sums: for each m and n >= m, the
 * cos and sin coefficients of fq x, y, z (fdS or n dS, degree q), then of the position
 * x, y, z and (s->nf = NF_DL) of the density u x, y, z (degree p, 0 for n > p). */
static void pack_coefficients(shcap_stokes *s, const double *fq, const double *x_coef,
                              const double *u_coef)
{
	const int p = s->p, q = s->q, nc = 2 * s->nf;
	const size_t ncp = shcap_sht_ncoef(p), ncq = shcap_sht_ncoef(q);

	for (int m = 0; m <= q; m++)
		for (int n = m; n <= q; n++) {
			double *c = s->cf + ((size_t)s->moff[m] + n - m) * nc;
			int ic = n * n + n + m, is = n * n + n - m;
			for (int d = 0; d < 3; d++) {
				c[2 * d] = fq[d * ncq + ic];
				c[2 * d + 1] = m ? fq[d * ncq + is] : 0;
				c[6 + 2 * d] = n <= p ? x_coef[d * ncp + ic] : 0;
				c[6 + 2 * d + 1] = n <= p && m ? x_coef[d * ncp + is] : 0;
				if (s->nf == NF_DL) {
					c[12 + 2 * d] = n <= p ? u_coef[d * ncp + ic] : 0;
					c[12 + 2 * d + 1] = n <= p && m ? u_coef[d * ncp + is] : 0;
				}
			}
		}
}

/* u = Σ_i image(x0, X_i) · G_i over npad nodes (X, G: 3 x ld), in NI fixed lanes. */
static void image_target(const double x0[3], const double *restrict X,
                         const double *restrict G, size_t npad, size_t ld, double u[3])
{
	double a0[NI] = { 0 }, a1[NI] = { 0 }, a2[NI] = { 0 };

	for (size_t i = 0; i < npad; i += NI) {
		const double *restrict xa = X + i, *restrict xb = xa + ld, *restrict xc = xb + ld;
		const double *restrict ga = G + i, *restrict gb = ga + ld, *restrict gc = gb + ld;
		for (int b = 0; b < NI; b++) {
			const double y[3] = { xa[b], xb[b], xc[b] };
			const double f0 = ga[b], f1 = gb[b], f2 = gc[b];
			double S[9];
			shcap_green_blake_image(x0, y, S);
			a0[b] += S[0] * f0 + S[1] * f1 + S[2] * f2;
			a1[b] += S[3] * f0 + S[4] * f1 + S[5] * f2;
			a2[b] += S[6] * f0 + S[7] * f1 + S[8] * f2;
		}
	}
	u[0] = u[1] = u[2] = 0;
	for (int b = 0; b < NI; b++)
		u[0] += a0[b], u[1] += a1[b], u[2] += a2[b];
}

/* Image part on the degree-deg grid (q, 2q, 4q): positions and area-weighted loads
 * at its nodes (padded to a multiple of NI with zero loads), then per target a plain
 * sum in NI fixed lanes. Written so that the compiler can vectorise the inline Blake
 * kernel over the lanes (GCC does when sqrt need not set errno, -fno-math-errno; not
 * under an omp simd pragma, whose private arrays defeat it). */
static size_t image_npad(const shcap_stokes *s, int deg)
{
	return (shcap_sht_npoints(image_grid(s, deg)) + NI - 1) / NI * NI;
}

/* G (3 x img_ld) <- a field of degree q (coefficients coef; grid: its values on the
 * degree-q grid) on the image grid of degree deg times the area weights, padded with
 * zeros (and the positions s->ximg with node 0) up to a multiple of NI. */
static void image_load(shcap_stokes *s, int deg, const double *coef, const double *grid,
                       double *G)
{
	shcap_sht *sh = image_grid(s, deg);
	const size_t nn = shcap_sht_npoints(sh), ld = s->img_ld, npad = image_npad(s, deg);
	const int nlon = shcap_sht_nlon(sh), nlat = shcap_sht_nlat(sh);
	double *X = s->ximg;

	for (int d = 0; d < 3; d++) {
		if (deg != s->q) {
			shcap_sht_resize(s->q, coef + d * shcap_sht_ncoef(s->q), deg, s->cpad);
			shcap_sht_synthesise(sh, s->cpad, G + d * ld);
		} else {
			memcpy(G + d * ld, grid + d * nn, nn * sizeof *G);
		}
		for (int j = 0; j < nlat; j++) {
			double aw = shcap_sht_area_weight(sh, j);
			for (int k = 0; k < nlon; k++)
				G[d * ld + (size_t)j * nlon + k] *= aw;
		}
		for (size_t i = nn; i < npad; i++) /* padding: node 0, no load */
			X[d * ld + i] = X[d * ld], G[d * ld + i] = 0;
	}
}

static void image_part(shcap_stokes *s, int deg, const double *fdS)
{
	const size_t np = s->np_p, ld = s->img_ld, npad = image_npad(s, deg);
	const double *X = s->ximg, *G = s->gimg;

	image_load(s, deg, s->fcoef, fdS, s->gimg);
#pragma omp parallel for schedule(static) num_threads(shcap_threads_team(s->nthr))
	for (size_t t = 0; t < np; t++) {
		const double x0[3] = { s->x0[t], s->x0[np + t], s->x0[2 * np + t] };
		double u3[3];
		image_target(x0, X, G, npad, ld, u3);
		s->uimg[t] = u3[0];
		s->uimg[np + t] = u3[1];
		s->uimg[2 * np + t] = u3[2];
	}
}

/* Positions on the degree-q grid, lowest height and size; the image degree by the rule. */
static int image_setup(shcap_stokes *s, const double *x_coef, int *deg)
{
	const int q = s->q;
	const size_t nn = s->np_q, ncp = shcap_sht_ncoef(s->p);
	double hmin = INFINITY, R = 0, c[3];

	for (int d = 0; d < 3; d++) {
		shcap_sht_resize(s->p, x_coef + d * ncp, q, s->cpad);
		shcap_sht_synthesise(s->sq, s->cpad, s->ximg + d * s->img_ld);
		c[d] = x_coef[d * ncp] * 0.5 / sqrt(M_PI); /* mean over the parameter sphere */
	}
	for (size_t i = 0; i < nn; i++) {
		const double *X = s->ximg + i;
		double dx = X[0] - c[0], dy = X[s->img_ld] - c[1], dz = X[2 * s->img_ld] - c[2];
		hmin = fmin(hmin, X[s->img_ld]);
		R = fmax(R, sqrt(dx * dx + dy * dy + dz * dz));
	}
	if (!(hmin > 0))
		return shcap_error(SHCAP_EINVAL, "surface not above the wall (lowest node at y = %g)",
		                   hmin);
	*deg = q;
	while (*deg < s->img_max && *deg < shcap_stokes_image_degree_wanted(hmin, R))
		*deg *= 2;
	if (s->img_force)
		*deg = s->img_force;
	if (*deg != q)
		for (int d = 0; d < 3; d++) {
			shcap_sht_resize(s->p, x_coef + d * ncp, *deg, s->cpad);
			shcap_sht_synthesise(image_grid(s, *deg), s->cpad, s->ximg + d * s->img_ld);
		}
	return 0;
}

/* Every work unit on the threads, for the fields packed in s->cf. */
static void run_units(shcap_stokes *s)
{
#pragma omp parallel num_threads(shcap_threads_team(s->nthr))
	{
		int tid = 0;
#ifdef _OPENMP
		tid = omp_get_thread_num();
#endif
		struct scratch *w = &s->scr[tid];
#pragma omp for schedule(dynamic, 1)
		for (int unit = 0; unit < s->nunit; unit++)
			run_unit(s, w, unit);
	}
}

/* out (3 x np_p) = the units' partial sums, added in a fixed order, divided by div. */
static void reduce_units(const shcap_stokes *s, double div, double *out)
{
	const int nt = s->nt, p = s->p;
	const size_t np = s->np_p;

	for (int ip = 0; ip < s->npair; ip++)
		for (int sd = 0; sd < (p - ip != ip ? 2 : 1); sd++) {
			int lat = sd ? p - ip : ip;
			for (int l = 0; l < nt; l++)
				for (int d = 0; d < 3; d++) {
					double sum = 0;
					for (int ch = 0; ch < s->nchunk; ch++)
						sum += s->part[(((size_t)(ip * s->nchunk + ch) * 2 + sd) * nt + l) * 3 + d];
					out[d * np + lat * nt + l] = sum / div;
				}
		}
}

int shcap_stokes_velocity(shcap_stokes *s, const double *x_coef, const double *fdS,
                          double *u)
{
	const int p = s->p;
	const size_t np = s->np_p, ncp = shcap_sht_ncoef(p), ncq = shcap_sht_ncoef(s->q);
	int deg = 0, st;

	for (int d = 0; d < 3; d++) {
		shcap_sht_analyse(s->sq, fdS + d * s->np_q, s->fcoef + d * ncq);
		shcap_sht_synthesise(s->sp, x_coef + d * ncp, s->x0 + d * np);
	}
	if (s->wall && (st = image_setup(s, x_coef, &deg)))
		return st;
	s->nf = NF;
	pack_coefficients(s, s->fcoef, x_coef, NULL);
	run_units(s);
	reduce_units(s, 8 * M_PI, u);

	s->img_deg = deg;
	if (s->wall) {
		image_part(s, deg, fdS);
		for (size_t i = 0; i < 3 * np; i++)
			u[i] += s->uimg[i] / (8 * M_PI);
	}
	for (size_t i = 0; i < 3 * np; i++)
		if (!isfinite(u[i]))
			return shcap_error(SHCAP_ENUMERIC, "non-finite velocity at node %zu",
			                   i % np);
	return 0;
}

/* The double layer's buffers and the scratch for NF_DL fields, on first use. */
static int dlayer_alloc(shcap_stokes *s)
{
	struct dlayer *dl;
	int fail = 0;

	if (s->dl)
		return 0;
	if (!(dl = s->dl = calloc(1, sizeof *dl)))
		return shcap_error(SHCAP_ENOMEM, "no memory for the double layer");
	dl->ncoef = xalloc(3 * shcap_sht_ncoef(s->q), &fail);
	dl->x = xalloc(3 * shcap_sht_ncoef(s->p), &fail);
	dl->u0 = xalloc(3 * s->np_p, &fail);
	dl->wimg = xalloc(3 * s->np_p, &fail);
	dl->fixed = xalloc((size_t)s->npair * s->nblk * 4 * NF_FIXED * s->nt * BL, &fail);
	if (s->wall) {
		dl->nimg = xalloc(3 * s->img_ld, &fail);
		dl->uimg = xalloc(3 * s->img_ld, &fail);
	}
	dl->subtract = 1;
	if (fail)
		return shcap_error(SHCAP_ENOMEM, "no memory for the double layer");
	return alloc_scratch(s, NF_DL);
}

int shcap_stokes_double_layer_prepare(shcap_stokes *s, const double *x_coef, const double *ndS)
{
	const size_t np = s->np_p, ncp = shcap_sht_ncoef(s->p), ncq = shcap_sht_ncoef(s->q);
	int st, deg = 0;

	if ((st = dlayer_alloc(s)))
		return st;
	s->dl->have_fixed = 0;
	memcpy(s->dl->x, x_coef, 3 * ncp * sizeof *x_coef);
	for (int d = 0; d < 3; d++) {
		shcap_sht_analyse(s->sq, ndS + d * s->np_q, s->dl->ncoef + d * ncq);
		shcap_sht_synthesise(s->sp, x_coef + d * ncp, s->x0 + d * np);
	}
	if (!s->wall)
		return 0;
	if ((st = image_setup(s, x_coef, &deg)))
		return st;
	s->dl->img_deg = deg;
	image_load(s, deg, s->dl->ncoef, ndS, s->dl->nimg);
	return 0;
}

/* w = Σ_i D^img(x0, X_i; N_i) · (U_i − u0) over npad image-grid nodes (X, N, U: 3 x ld;
 * N = n dS x area weight), in NI fixed lanes, as image_target. */
static void image_target_dl(const double x0[3], const double u0[3], const double *restrict X,
                            const double *restrict N, const double *restrict U, size_t npad,
                            size_t ld, double w[3])
{
	double a0[NI] = { 0 }, a1[NI] = { 0 }, a2[NI] = { 0 };

	for (size_t i = 0; i < npad; i += NI)
		for (int b = 0; b < NI; b++) {
			const size_t k = i + b;
			const double y[3] = { X[k], X[ld + k], X[2 * ld + k] };
			const double n[3] = { N[k], N[ld + k], N[2 * ld + k] };
			const double u[3] = { U[k] - u0[0], U[ld + k] - u0[1], U[2 * ld + k] - u0[2] };
			double D[9];
			shcap_green_blake_double_layer_image(x0, y, n, D);
			a0[b] += D[0] * u[0] + D[1] * u[1] + D[2] * u[2];
			a1[b] += D[3] * u[0] + D[4] * u[1] + D[5] * u[2];
			a2[b] += D[6] * u[0] + D[7] * u[1] + D[8] * u[2];
		}
	w[0] = w[1] = w[2] = 0;
	for (int b = 0; b < NI; b++)
		w[0] += a0[b], w[1] += a1[b], w[2] += a2[b];
}

/* Image part of the double layer into dl->wimg (3 x np_p), unscaled: the density of
 * degree p on the image grid of the prepared surface, then per target a plain sum. The
 * image kernel integrates to zero over S (Blake's and the free-space identity are both
 * −4π), so subtracting u(x0) changes the integrand only, not the integral. */
static void image_dlayer(shcap_stokes *s, const double *u_coef)
{
	struct dlayer *dl = s->dl;
	const int deg = dl->img_deg;
	shcap_sht *sh = image_grid(s, deg);
	const size_t np = s->np_p, ld = s->img_ld, nn = shcap_sht_npoints(sh);
	const size_t npad = image_npad(s, deg), ncp = shcap_sht_ncoef(s->p);

	for (int d = 0; d < 3; d++) {
		shcap_sht_resize(s->p, u_coef + d * ncp, deg, s->cpad);
		shcap_sht_synthesise(sh, s->cpad, dl->uimg + d * ld);
		for (size_t i = nn; i < npad; i++)
			dl->uimg[d * ld + i] = 0;
	}
#pragma omp parallel for schedule(static) num_threads(shcap_threads_team(s->nthr))
	for (size_t t = 0; t < np; t++) {
		const double x0[3] = { s->x0[t], s->x0[np + t], s->x0[2 * np + t] };
		const double u0[3] = { dl->u0[t], dl->u0[np + t], dl->u0[2 * np + t] };
		const double zero[3] = { 0, 0, 0 };
		double w3[3];
		image_target_dl(x0, dl->subtract ? u0 : zero, s->ximg, dl->nimg, dl->uimg, npad, ld, w3);
		dl->wimg[t] = w3[0];
		dl->wimg[np + t] = w3[1];
		dl->wimg[2 * np + t] = w3[2];
	}
}

int shcap_stokes_double_layer_apply(shcap_stokes *s, const double *u_coef, double *w)
{
	struct dlayer *dl = s->dl;
	const size_t np = s->np_p, ncp = shcap_sht_ncoef(s->p);

	if (!dl)
		return shcap_error(SHCAP_EINVAL, "double layer applied before it was prepared");
	for (int d = 0; d < 3; d++)
		shcap_sht_synthesise(s->sp, u_coef + d * ncp, dl->u0 + d * np);
	s->nf = NF_DL;
	pack_coefficients(s, dl->ncoef, dl->x, u_coef);
	run_units(s);
	dl->have_fixed = 1;
	reduce_units(s, 4 * M_PI, w);
	if (s->wall) {
		image_dlayer(s, u_coef);
		for (size_t i = 0; i < 3 * np; i++)
			w[i] += dl->wimg[i] / (4 * M_PI);
	}
	/* the rigid-motion identity: PV ∫ D·u(x0) dS = −4π u(x0) */
	if (dl->subtract)
		for (size_t i = 0; i < 3 * np; i++)
			w[i] -= dl->u0[i];
	for (size_t i = 0; i < 3 * np; i++)
		if (!isfinite(w[i]))
			return shcap_error(SHCAP_ENUMERIC, "non-finite double layer at node %zu", i % np);
	return 0;
}

int shcap_stokes_double_layer_subtract(shcap_stokes *s, int on)
{
	int st = dlayer_alloc(s);

	if (!st)
		s->dl->subtract = on != 0;
	return st;
}
