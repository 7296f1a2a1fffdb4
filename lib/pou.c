/* Single-layer Stokes velocity by the partition of unity of Zhao, Isfahani, Olson &
 * Freund (J. Comput. Phys. 229, 2010). API and the method in brief: pou.h.
 *
 * Mask: η(t) = exp(2 e^{−1/t} / (t − 1)) for 0 < t < 1, η = 1 for t <= 0, 0 for t >= 1
 * (Zhao et al.), t = θ'/ρ, θ' the geodesic distance on the parameter sphere between the
 * target's label x̂0 and the source label ŷ. All derivatives of η vanish at t = 0 and
 * t = 1, so (1 − η) G0 is smooth on the sphere (far part) and η G0 is smooth inside the
 * patch, but η is not analytic there: the errors fall faster than any power of the
 * resolution, not geometrically in the strict sense. Measured (uniform load on the unit
 * sphere, p = 8, near part converged), the far part's error is exp(−2.4 sqrt(q ρ)) within
 * 10% in the exponent for q ρ = 8..128: q ρ ≈ 15, 33, 60 for 1e-4, 1e-6, 1e-8. So the
 * far grid must be fine or the patch large; on the capsule of tests/bench/bench-pou.c
 * the fastest settings at every error had ρ = 1.5..π (a patch covering most of the
 * sphere) and nth = 1.25..1.5 nr, e.g. p = 16: q = 16, 10 x 15, ρ = 1.5 for 4e-5;
 * q = 16, 14 x 21, ρ = 3 for 9e-7; q = 28, 24 x 30, ρ = π for 3e-9.
 *
 * Far part: for each target, Σ_i w_i (1 − η_i) G0(x0 − x_i) · fdS_i over all nodes i of
 * the degree-q grid (w_i the area weights), fdS_i the input values. The mask factors
 * differ from 1 only at the nodes inside the patch (all but a few when ρ is near π):
 * per target a list of them (index, 1 − η), written into a per-thread array of ones
 * before the sum and reset after.
 * A node at the target itself has 1 − η = 0 exactly; TINY added to the squared
 * distances makes it contribute 0, not 0 x inf.
 *
 * Near part: the patch of target (θ0, φ0) is the polar grid
 *     ŷ = cos r x̂0 + sin r (cos α e_θ + sin α e_φ),
 *     r_a = ρ (1 + z_a)/2 (z_a Gauss-Legendre nodes, a < nr), α_b = 2π b / nth,
 * weights W_a = (ρ/2) w_a^GL sin r_a η(r_a/ρ) (2π/nth), sum Σ_ab W_a G0(x0 − x(ŷ)) · fdS(ŷ)
 * with x and fdS evaluated from their coefficients (degree p and q). Sharing:
 *   - the patches of the 2p+2 targets of one latitude are the patch of φ0 = 0 turned
 *     about the z axis: with the Legendre sums A_m(Θ), B_m(Θ) (cos and sin parts) of a
 *     patch point (Θ, Φ) the values at the targets l are
 *     Σ_m α_m cos(m φ0_l) + β_m sin(m φ0_l), α_m = A_m cos mΦ + B_m sin mΦ,
 *     β_m = B_m cos mΦ − A_m sin mΦ, a real DFT of length 2p+2 after folding m modulo
 *     2p+2, evaluated directly with the symmetry l <-> 2p+2 − l;
 *   - the points at α and −α of the target at φ0 = 0 are (Θ, Φ) and (Θ, −Φ): the same
 *     Legendre sums, α_m and β_m with the sign of sin mΦ changed;
 *   - the mirror latitude π − θ0 takes the mirror image of the patch, (π − Θ, ±Φ): the
 *     same Legendre sums split into even and odd n − m (P̄_n^m(−x) = (−1)^(n−m) P̄_n^m(x)).
 * So the Legendre sums are shared by four families of points (latitude or mirror, ±α)
 * and the tables hold only the points of 0 <= α_b <= π.
 * A latitude pair costs O(nr nth (q^2 + p^2)) per field, O(p^3 nr nth) in all, and the
 * far part O(p^2 q^2); the tables of P̄_n^m at the patch points of every latitude pair are
 * built at _alloc ((p/2+1) (q+1)(q+2)/2 nr (nth/2+1) doubles), and the mask lists
 * (12 bytes per target and degree-q node closer than ρ).
 *
 * Work: a unit of the near part is one latitude pair times a chunk of CH patch points;
 * it leaves its partial sums for the 2 (2p+2) targets of the pair, reduced in a fixed
 * order at the end; the far part is one target per iteration. So the result does not
 * depend on the number of threads. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "pou.h"
#include "sht.h"
#include "status.h"
#include "threads-internal.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#ifndef M_SQRT2
#define M_SQRT2 1.41421356237309504880
#endif

enum { NI = 8 };          /* lanes of the kernel sums (vectorised by the compiler) */
enum { CH = 32 };         /* patch points per near-part work unit, a multiple of NI */
enum { NF = 6 };          /* fields at the patch points: fdS x, y, z; position x, y, z */
enum { NC = 2 * NF };     /* their cos and sin coefficients */
enum { NRMAX = 1024 };    /* largest nr and nth */
#define TINY 1e-200       /* added to the squared distances of the kernel sums */

struct scratch {
	double *E, *O;        /* NC x CH: Legendre sums over even and odd n − m */
	double *cm, *sm;      /* CH: cos mΦ, sin mΦ */
	double *af, *bf;      /* 4 families x NF x (P+1) x CH: folded α, β */
	double *V;            /* NF x nt x CH: fields at the points of one family */
	double *mult;         /* npad_q: far-part mask factors, 1 outside the patch */
};

struct shcap_pou {
	int p, q, nr, nth;
	double rho;
	int nt, P;            /* targets per latitude 2p+2, P = p+1 */
	int npair, nb, M, Mpad, nchunk, nunit; /* nb angles b <= nth/2 per ring, M = nr nb */
	size_t np_p, np_q, npad_q, nlm;
	shcap_sht *sp, *sq;
	/* far part */
	size_t *loff;         /* np_p + 1: start of each target's list of masked nodes */
	int *lidx;            /* masked node indices */
	double *lmul;         /* 1 − η at them */
	double *aw;           /* q+1: area weight of a node per latitude of the degree-q grid */
	/* near part */
	int *moff;            /* q+1: offset of order m in the (m, n) packing */
	int *fr;              /* q+1: folded index of order m */
	double *fs;           /* q+1: sign of β after folding */
	double *leg;          /* npair x nlm x Mpad: P̄_n^m(cos Θ) (sqrt 2 for m > 0) */
	double *cphi, *sphi;  /* npair x Mpad: cos Φ, sin Φ of the points α_b (φ0 = 0) */
	double *W;            /* 2 x Mpad: weights of α_b and of −α_b (0 if the same point,
	                       * 0 on the padding) */
	double *ct, *st;      /* (P+1) x (P+1): cos, sin (π r l / P) */
	/* per call */
	double *fcoef;        /* 3 x (q+1)^2 */
	double *cf;           /* nlm x NC: packed coefficients */
	double *cpad;         /* (q+1)^2 */
	double *x0;           /* 3 x np_p: targets */
	double *xq, *gq;      /* 3 x npad_q: degree-q nodes and area-weighted loads */
	double *part;         /* nunit x 2 x nt x 3: near-part partial sums */
	double *ufar;         /* 3 x np_p */
	int nthr;
	struct scratch *scr;
	double *scr_mem;
};

static double *dalloc(size_t n, int *fail)
{
	double *ptr = malloc((n ? n : 1) * sizeof *ptr);

	if (!ptr)
		*fail = 1;
	return ptr;
}

void shcap_pou_free(shcap_pou *s)
{
	if (!s)
		return;
	shcap_sht_free(s->sp);
	shcap_sht_free(s->sq);
	free(s->loff);
	free(s->lidx);
	free(s->lmul);
	free(s->aw);
	free(s->moff);
	free(s->fr);
	free(s->fs);
	free(s->leg);
	free(s->cphi);
	free(s->sphi);
	free(s->W);
	free(s->ct);
	free(s->st);
	free(s->fcoef);
	free(s->cf);
	free(s->cpad);
	free(s->x0);
	free(s->xq);
	free(s->gq);
	free(s->part);
	free(s->ufar);
	free(s->scr);
	free(s->scr_mem);
	free(s);
}

/* The mask η(t) and 1 − η(t) (accurate near t = 0). */
static double mask_arg(double t) { return 2 * exp(-1 / t) / (t - 1); }

static double mask(double t)
{
	return t <= 0 ? 1 : t >= 1 ? 0 : exp(mask_arg(t));
}

static double mask_c(double t)
{
	return t <= 0 ? 0 : t >= 1 ? 1 : -expm1(mask_arg(t));
}

/* Unit vector of the label (θ, φ). */
static void label(double ct, double st, double phi, double y[3])
{
	y[0] = st * cos(phi), y[1] = st * sin(phi), y[2] = ct;
}

/* Far part: per target, the degree-q nodes inside its patch and 1 − η there. */
static int build_far(shcap_pou *s)
{
	const int nlon_p = shcap_sht_nlon(s->sp), nlon_q = shcap_sht_nlon(s->sq);
	const double *ctp = shcap_sht_cos_theta(s->sp), *stp = shcap_sht_sin_theta(s->sp);
	const double *ctq = shcap_sht_cos_theta(s->sq), *stq = shcap_sht_sin_theta(s->sq);
	size_t n = 0, cap = 0;

	for (int j = 0; j <= s->q; j++)
		s->aw[j] = shcap_sht_area_weight(s->sq, j);
	/* two passes: count, then fill */
	for (int pass = 0; pass < 2; pass++) {
		n = 0;
		for (size_t t = 0; t < s->np_p; t++) {
			double y0[3];
			label(ctp[t / nlon_p], stp[t / nlon_p], shcap_sht_phi(s->sp, (int)(t % nlon_p)), y0);
			if (pass)
				s->loff[t] = n;
			for (size_t i = 0; i < s->np_q; i++) {
				double y[3], c[3], th;
				label(ctq[i / nlon_q], stq[i / nlon_q], shcap_sht_phi(s->sq, (int)(i % nlon_q)), y);
				c[0] = y0[1] * y[2] - y0[2] * y[1];
				c[1] = y0[2] * y[0] - y0[0] * y[2];
				c[2] = y0[0] * y[1] - y0[1] * y[0];
				th = atan2(sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]),
				           y0[0] * y[0] + y0[1] * y[1] + y0[2] * y[2]);
				if (th >= s->rho)
					continue;
				if (pass) {
					s->lidx[n] = (int)i;
					s->lmul[n] = mask_c(th / s->rho);
				}
				n++;
			}
		}
		if (!pass) {
			cap = n;
			s->lidx = malloc((cap ? cap : 1) * sizeof *s->lidx);
			s->lmul = malloc((cap ? cap : 1) * sizeof *s->lmul);
			if (!s->lidx || !s->lmul)
				return shcap_error(SHCAP_ENOMEM, "no memory for the mask lists");
		}
	}
	s->loff[s->np_p] = n;
	return 0;
}

/* Near part: patch weights, and per latitude pair the labels (Θ, Φ) of the patch points
 * of the target at φ0 = 0 and the table of P̄_n^m(cos Θ). */
static int build_near(shcap_pou *s)
{
	const int q = s->q, Mpad = s->Mpad;
	const double *ct0 = shcap_sht_cos_theta(s->sp), *st0 = shcap_sht_sin_theta(s->sp);
	double z[NRMAX], wgl[NRMAX], *pmm = malloc((q + 1) * sizeof *pmm);

	if (!pmm)
		return shcap_error(SHCAP_ENOMEM, "no memory for the PoU tables");

	shcap_sht_gauss_legendre(s->nr, z, wgl, NULL);
	for (int pt = 0; pt < Mpad; pt++) {
		int a = pt < s->M ? pt / s->nb : 0, b = pt % s->nb;
		double r = s->rho * (1 + z[a]) / 2;
		double w = s->rho / 2 * wgl[a] * sin(r) * mask(r / s->rho) * (2 * M_PI / s->nth);
		s->W[pt] = pt < s->M ? w : 0;
		/* −α_b is another point unless α_b = 0 or π */
		s->W[Mpad + pt] = pt < s->M && b > 0 && 2 * b != s->nth ? w : 0;
	}
	for (int m = 0; m <= q; m++) {
		int r = m % s->nt;
		s->moff[m] = m ? s->moff[m - 1] + (q - m + 2) : 0;
		s->fr[m] = r <= s->P ? r : s->nt - r;
		s->fs[m] = r <= s->P ? 1 : -1;
	}
	for (int ip = 0; ip < s->npair; ip++)
		for (int pt = 0; pt < Mpad; pt++) {
			/* padding repeats point 0 (with weight 0) */
			int a = pt < s->M ? pt / s->nb : 0, b = pt < s->M ? pt % s->nb : 0;
			double r = s->rho * (1 + z[a]) / 2, al = 2 * M_PI * b / s->nth;
			double sr = sin(r), cr = cos(r), ca = cos(al), sa = sin(al);
			/* cos r x̂0 + sin r (cos α e_θ + sin α e_φ) at x̂0 = (sin θ0, 0, cos θ0) */
			double yx = sr * ca * ct0[ip] + cr * st0[ip];
			double yy = sr * sa;
			double yz = -sr * ca * st0[ip] + cr * ct0[ip];
			double sT = hypot(yx, yy), x = yz;
			double *leg = s->leg + (size_t)ip * s->nlm * Mpad + pt;

			s->cphi[(size_t)ip * Mpad + pt] = sT > 0 ? yx / sT : 1;
			s->sphi[(size_t)ip * Mpad + pt] = sT > 0 ? yy / sT : 0;
			/* P̄_m^m = sqrt((2m+1)/(2m)) sin Θ P̄_{m-1}^{m-1}, P̄_0^0 = 1/sqrt(4π);
			 * P̄_n^m = a (x P̄_{n-1}^m − b P̄_{n-2}^m), a = sqrt((4n²−1)/(n²−m²)),
			 * b = sqrt(((n−1)²−m²)/(4(n−1)²−1)); sqrt 2 for m > 0 (sht.h) */
			pmm[0] = 0.5 / sqrt(M_PI);
			for (int m = 1; m <= q; m++)
				pmm[m] = pmm[m - 1] * sqrt((2.0 * m + 1) / (2.0 * m)) * sT;
			for (int m = 0; m <= q; m++) {
				double p2 = 0, p1 = pmm[m], f = m ? M_SQRT2 : 1;
				for (int n = m; n <= q; n++) {
					double v;
					if (n > m) {
						double n2 = (double)n * n, m2 = (double)m * m;
						double n1 = (double)(n - 1) * (n - 1);
						double an = sqrt((4 * n2 - 1) / (n2 - m2));
						double bn = n > m + 1 ? sqrt((n1 - m2) / (4 * n1 - 1)) : 0;
						double pn = an * (x * p1 - bn * p2);
						p2 = p1, p1 = pn;
					}
					v = f * p1;
					/* no subnormals in the table: they are slow to multiply */
					leg[(size_t)(s->moff[m] + n - m) * Mpad] = fabs(v) > 1e-280 ? v : 0;
				}
			}
		}
	free(pmm);
	for (int l = 0; l <= s->P; l++)
		for (int r = 0; r <= s->P; r++) {
			int k = (r * l) % (2 * s->P);
			s->ct[l * (s->P + 1) + r] = cos(M_PI * k / s->P);
			s->st[l * (s->P + 1) + r] = k % s->P ? sin(M_PI * k / s->P) : 0;
		}
	return 0;
}

static int alloc_scratch(shcap_pou *s)
{
	const size_t P1 = s->P + 1;
	const size_t per = 2 * NC * CH + 2 * CH + 2 * 4 * NF * P1 * CH +
	                   (size_t)NF * s->nt * CH + s->npad_q;
	double *m;

	s->scr = calloc(s->nthr, sizeof *s->scr);
	s->scr_mem = m = malloc(per * s->nthr * sizeof *m);
	if (!s->scr || !m)
		return shcap_error(SHCAP_ENOMEM, "no memory for the PoU scratch");
	for (int t = 0; t < s->nthr; t++) {
		struct scratch *w = &s->scr[t];
		w->E = m, m += NC * CH;
		w->O = m, m += NC * CH;
		w->cm = m, m += CH;
		w->sm = m, m += CH;
		w->af = m, m += 4 * NF * P1 * CH;
		w->bf = m, m += 4 * NF * P1 * CH;
		w->V = m, m += (size_t)NF * s->nt * CH;
		w->mult = m, m += s->npad_q;
		for (size_t i = 0; i < s->npad_q; i++)
			w->mult[i] = 1;
	}
	return 0;
}

shcap_pou *shcap_pou_alloc(int p, int q, int nr, int nth, double patch_radius)
{
	shcap_pou *s;
	int fail = 0;

	if (p < 1 || q < p || q > SHCAP_SHT_PMAX) {
		shcap_error(SHCAP_EINVAL, "PoU degrees p = %d, q = %d: need 1 <= p <= q <= %d", p,
		            q, SHCAP_SHT_PMAX);
		return NULL;
	}
	if (nr < 1 || nr > NRMAX || nth < 1 || nth > NRMAX) {
		shcap_error(SHCAP_EINVAL, "PoU patch of %d x %d points: need 1..%d each", nr, nth,
		            NRMAX);
		return NULL;
	}
	if (!(patch_radius > 0 && patch_radius <= M_PI)) {
		shcap_error(SHCAP_EINVAL, "PoU patch radius %g: need 0 < radius <= pi",
		            patch_radius);
		return NULL;
	}
	s = calloc(1, sizeof *s);
	if (!s) {
		shcap_error(SHCAP_ENOMEM, "no memory for PoU tables");
		return NULL;
	}
	s->nthr = shcap_threads_scratch();
	s->p = p, s->q = q, s->nr = nr, s->nth = nth, s->rho = patch_radius;
	s->nt = 2 * p + 2, s->P = p + 1;
	s->npair = p / 2 + 1;
	s->nb = nth / 2 + 1;
	s->M = nr * s->nb;
	s->nchunk = (s->M + CH - 1) / CH;
	s->Mpad = s->nchunk * CH;
	s->nunit = s->npair * s->nchunk;
	s->nlm = (size_t)(q + 1) * (q + 2) / 2;
	if (!(s->sp = shcap_sht_alloc(p)) || !(s->sq = shcap_sht_alloc(q))) {
		shcap_pou_free(s);
		return NULL;
	}
	s->np_p = shcap_sht_npoints(s->sp);
	s->np_q = shcap_sht_npoints(s->sq);
	s->npad_q = (s->np_q + NI - 1) / NI * NI;
	s->loff = malloc((s->np_p + 1) * sizeof *s->loff);
	s->aw = dalloc(q + 1, &fail);
	s->moff = malloc((q + 1) * sizeof *s->moff);
	s->fr = malloc((q + 1) * sizeof *s->fr);
	s->fs = dalloc(q + 1, &fail);
	s->leg = dalloc((size_t)s->npair * s->nlm * s->Mpad, &fail);
	s->cphi = dalloc((size_t)s->npair * s->Mpad, &fail);
	s->sphi = dalloc((size_t)s->npair * s->Mpad, &fail);
	s->W = dalloc(2 * (size_t)s->Mpad, &fail);
	s->ct = dalloc((size_t)(s->P + 1) * (s->P + 1), &fail);
	s->st = dalloc((size_t)(s->P + 1) * (s->P + 1), &fail);
	s->fcoef = dalloc(3 * shcap_sht_ncoef(q), &fail);
	s->cf = dalloc(s->nlm * NC, &fail);
	s->cpad = dalloc(shcap_sht_ncoef(q), &fail);
	s->x0 = dalloc(3 * s->np_p, &fail);
	s->xq = dalloc(3 * s->npad_q, &fail);
	s->gq = dalloc(3 * s->npad_q, &fail);
	s->part = dalloc((size_t)s->nunit * 2 * s->nt * 3, &fail);
	s->ufar = dalloc(3 * s->np_p, &fail);
	if (fail || !s->loff || !s->moff || !s->fr) {
		shcap_pou_free(s);
		shcap_error(SHCAP_ENOMEM, "no memory for PoU tables (p = %d, q = %d, %d x %d)", p,
		            q, nr, nth);
		return NULL;
	}
	if (build_near(s) || build_far(s) || alloc_scratch(s)) {
		shcap_pou_free(s);
		return NULL;
	}
	return s;
}

/* u = Σ_i W_i G0(x0 − X_i) · F_i over n nodes (a multiple of NI; X, F: 3 x ld),
 * G0·F = F/r + r (r·F)/r³, in NI fixed lanes. W may be NULL (all 1). */
static void kernel_sum(const double x0[3], const double *restrict X,
                       const double *restrict F, const double *restrict W, size_t n,
                       size_t ld, double u[3])
{
	double a0[NI] = { 0 }, a1[NI] = { 0 }, a2[NI] = { 0 };

	for (size_t i = 0; i < n; i += NI) {
		const double *restrict xa = X + i, *restrict xb = xa + ld, *restrict xc = xb + ld;
		const double *restrict fa = F + i, *restrict fb = fa + ld, *restrict fc = fb + ld;
		const double *restrict wi = W + i;
		for (int b = 0; b < NI; b++) {
			const double rx = x0[0] - xa[b], ry = x0[1] - xb[b], rz = x0[2] - xc[b];
			/* + TINY changes no positive squared distance of doubles ~1 */
			const double ir = 1 / sqrt(rx * rx + ry * ry + rz * rz + TINY), i1 = wi[b] * ir;
			const double d = i1 * ir * ir * (rx * fa[b] + ry * fb[b] + rz * fc[b]);
			a0[b] += i1 * fa[b] + d * rx;
			a1[b] += i1 * fb[b] + d * ry;
			a2[b] += i1 * fc[b] + d * rz;
		}
	}
	u[0] = u[1] = u[2] = 0;
	for (int b = 0; b < NI; b++)
		u[0] += a0[b], u[1] += a1[b], u[2] += a2[b];
}

/* Far part of target t: the mask factors of its patch nodes into mult, the sum, reset. */
static void far_target(const shcap_pou *s, struct scratch *w, size_t t)
{
	const size_t np = s->np_p;
	const double x0[3] = { s->x0[t], s->x0[np + t], s->x0[2 * np + t] };
	double u3[3];

	for (size_t k = s->loff[t]; k < s->loff[t + 1]; k++)
		w->mult[s->lidx[k]] = s->lmul[k];
	kernel_sum(x0, s->xq, s->gq, w->mult, s->npad_q, s->npad_q, u3);
	for (size_t k = s->loff[t]; k < s->loff[t + 1]; k++)
		w->mult[s->lidx[k]] = 1;
	s->ufar[t] = u3[0], s->ufar[np + t] = u3[1], s->ufar[2 * np + t] = u3[2];
}

/* Six Legendre sums over every other degree for the CH points of a unit:
 * out[i CH + pt] = Σ_{k = k0, k0+2, .. <= k1} c[k NC + i] P[k Mpad + pt], i < 6, in blocks
 * of LB points whose accumulators the compiler keeps in registers (when unrolled). */
enum { LB = 16 };
static void sums6(const double *restrict P, size_t Mpad, const double *restrict c, int k0,
                  int k1, double *restrict out)
{
	for (int i = 0; i < 6; i++)
		for (int pb = 0; pb < CH; pb += LB) {
			double a[LB] = { 0 };
			for (int k = k0; k <= k1; k += 2) {
				const double ck = c[(size_t)k * NC + i], *restrict Pk = P + k * Mpad + pb;
#pragma GCC unroll 16
				for (int b = 0; b < LB; b++)
					a[b] += ck * Pk[b];
			}
			for (int b = 0; b < LB; b++)
				out[i * CH + pb + b] = a[b];
		}
}

/* Legendre sums of order m over the CH points of a unit: E (even n − m) and O (odd),
 * NC x CH; the position's (components 6..11) only for m <= p, up to n = p. */
static void legendre_sums(const shcap_pou *s, const double *restrict leg, int m,
                          double *restrict E, double *restrict O)
{
	const int p = s->p, q = s->q;
	const size_t Mpad = s->Mpad;
	const double *P = leg + (size_t)s->moff[m] * Mpad, *c = s->cf + (size_t)s->moff[m] * NC;

	sums6(P, Mpad, c, 0, q - m, E);
	sums6(P, Mpad, c, 1, q - m, O);
	if (m <= p) {
		sums6(P, Mpad, c + 6, 0, p - m, E + 6 * CH);
		sums6(P, Mpad, c + 6, 1, p - m, O + 6 * CH);
	}
}

/* Values of one field at the patch points of the nt targets of a latitude:
 * V_l = C_l + S_l, V_{nt−l} = C_l − S_l with C_l = Σ_r a_r cos(π r l/P),
 * S_l = Σ_r b_r sin(π r l/P), r <= P; even and odd r apart give l and P − l at once
 * (C_{P−l} = C^e_l − C^o_l, S_{P−l} = S^o_l − S^e_l). a, b: (P+1) x CH; V: nt x CH. */
static void transform(const shcap_pou *s, const double *restrict a, const double *restrict b,
                      double *restrict V)
{
	const int P = s->P, P1 = P + 1, nt = s->nt;

	for (int l = 0; 2 * l <= P; l++) {
		const double *restrict ct = s->ct + (size_t)l * P1, *restrict st = s->st + (size_t)l * P1;
		const int k = P - l;
		double *restrict Vk = V + (size_t)k * CH, *restrict Vkm = V + (size_t)(nt - k) * CH;
		double *restrict Vl = V + (size_t)l * CH, *restrict Vlm = V + (size_t)(nt - l) * CH;
		for (int pb = 0; pb < CH; pb += 4) {
			/* accumulators in registers (unrolled) */
			double ce[4] = { 0 }, co[4] = { 0 }, se[4] = { 0 }, so[4] = { 0 };
			for (int r = 0; r <= P; r += 2) {
				const double *restrict ar = a + (size_t)r * CH + pb, *restrict br = b + (size_t)r * CH + pb;
#pragma GCC unroll 4
				for (int i = 0; i < 4; i++)
					ce[i] += ct[r] * ar[i], se[i] += st[r] * br[i];
			}
			for (int r = 1; r <= P; r += 2) {
				const double *restrict ar = a + (size_t)r * CH + pb, *restrict br = b + (size_t)r * CH + pb;
#pragma GCC unroll 4
				for (int i = 0; i < 4; i++)
					co[i] += ct[r] * ar[i], so[i] += st[r] * br[i];
			}
			/* P − l first: for l = P/2 the two coincide (C^o = 0 up to rounding) */
			for (int i = 0; i < 4; i++) {
				Vk[pb + i] = ce[i] - co[i] + so[i] - se[i];
				if (k > 0 && k < P)
					Vkm[pb + i] = ce[i] - co[i] - so[i] + se[i];
				Vl[pb + i] = ce[i] + co[i] + se[i] + so[i];
				if (l > 0)
					Vlm[pb + i] = ce[i] + co[i] - se[i] - so[i];
			}
		}
	}
}

/* Near part of one unit: Legendre sums at its CH points, folded α, β of the four
 * families F = 2 side + (sign < 0) (side 0 the latitude ip, 1 its mirror; sign of α),
 * transform to the nt targets, kernel sums into the unit's partial sums. */
static void near_unit(const shcap_pou *s, struct scratch *w, int unit)
{
	const int ip = unit / s->nchunk, ch = unit % s->nchunk;
	const int p = s->p, q = s->q, P1 = s->P + 1, nt = s->nt;
	const int mirror = p - ip, nside = mirror != ip ? 2 : 1, nfam = 2 * nside;
	const size_t pt0 = (size_t)ch * CH, Mpad = s->Mpad;
	const size_t fam_sz = (size_t)NF * P1 * CH, fsz = (size_t)nt * CH;
	const double *leg = s->leg + (size_t)ip * s->nlm * Mpad + pt0;
	const double *restrict cph = s->cphi + (size_t)ip * Mpad + pt0;
	const double *restrict sph = s->sphi + (size_t)ip * Mpad + pt0;
	double *restrict E = w->E, *restrict O = w->O, *restrict cm = w->cm, *restrict sm = w->sm;
	double *part = s->part + (size_t)unit * 2 * nt * 3;

	memset(w->af, 0, nfam * fam_sz * sizeof *w->af);
	memset(w->bf, 0, nfam * fam_sz * sizeof *w->bf);
	for (int pt = 0; pt < CH; pt++)
		cm[pt] = 1, sm[pt] = 0;
	for (int m = 0; m <= q; m++) {
		const int nfield = m <= p ? NF : NF / 2, r = s->fr[m];
		const double sg = s->fs[m];

		if (m > 0)
			for (int pt = 0; pt < CH; pt++) {
				double c = cm[pt] * cph[pt] - sm[pt] * sph[pt];
				sm[pt] = sm[pt] * cph[pt] + cm[pt] * sph[pt];
				cm[pt] = c;
			}
		legendre_sums(s, leg, m, E, O);
		for (int f = 0; f < nfield; f++) {
			const double *restrict Ea = E + 2 * f * CH, *restrict Eb = Ea + CH;
			const double *restrict Oa = O + 2 * f * CH, *restrict Ob = Oa + CH;
			for (int sd = 0; sd < nside; sd++) {
				const size_t off = ((size_t)f * P1 + r) * CH;
				double *restrict ap = w->af + 2 * sd * fam_sz + off, *restrict am = ap + fam_sz;
				double *restrict bp = w->bf + 2 * sd * fam_sz + off, *restrict bm = bp + fam_sz;
				const double o = sd ? -1 : 1;
				for (int pt = 0; pt < CH; pt++) {
					const double A = Ea[pt] + o * Oa[pt], B = Eb[pt] + o * Ob[pt];
					const double Ac = A * cm[pt], As = A * sm[pt];
					const double Bc = B * cm[pt], Bs = B * sm[pt];
					ap[pt] += Ac + Bs;        /* +Φ */
					bp[pt] += sg * (Bc - As);
					am[pt] += Ac - Bs;        /* −Φ */
					bm[pt] += sg * (Bc + As);
				}
			}
		}
	}
	for (int sd = 0; sd < nside; sd++) {
		const int lat = sd ? mirror : ip;
		const double *X0 = s->x0 + (size_t)lat * nt;
		double *acc = part + (size_t)sd * nt * 3;

		for (int i = 0; i < nt * 3; i++)
			acc[i] = 0;
		for (int sign = 0; sign < 2; sign++) {
			const int F = 2 * sd + sign;
			for (int f = 0; f < NF; f++)
				transform(s, w->af + F * fam_sz + (size_t)f * P1 * CH,
				          w->bf + F * fam_sz + (size_t)f * P1 * CH, w->V + f * fsz);
			for (int l = 0; l < nt; l++) {
				const double x0[3] = { X0[l], X0[s->np_p + l], X0[2 * s->np_p + l] };
				double u3[3];
				/* field f of target l at V + f fsz + l CH: loads f < 3, positions */
				kernel_sum(x0, w->V + 3 * fsz + l * CH, w->V + l * CH,
				           s->W + sign * Mpad + pt0, CH, fsz, u3);
				for (int d = 0; d < 3; d++)
					acc[3 * l + d] += u3[d];
			}
		}
	}
}

/* Coefficients packed by order: for each m and n >= m, the cos and sin coefficients of
 * fdS x, y, z, then of the position x, y, z (0 for n > p). */
static void pack_coefficients(shcap_pou *s, const double *x_coef)
{
	const int p = s->p, q = s->q;
	const size_t ncp = shcap_sht_ncoef(p), ncq = shcap_sht_ncoef(q);

	for (int m = 0; m <= q; m++)
		for (int n = m; n <= q; n++) {
			double *c = s->cf + ((size_t)s->moff[m] + n - m) * NC;
			int ic = n * n + n + m, is = n * n + n - m;
			for (int d = 0; d < 3; d++) {
				c[2 * d] = s->fcoef[d * ncq + ic];
				c[2 * d + 1] = m ? s->fcoef[d * ncq + is] : 0;
				c[6 + 2 * d] = n <= p ? x_coef[d * ncp + ic] : 0;
				c[6 + 2 * d + 1] = n <= p && m ? x_coef[d * ncp + is] : 0;
			}
		}
}

int shcap_pou_velocity(shcap_pou *s, const double *x_coef, const double *fdS, double *u)
{
	const int p = s->p, q = s->q, nt = s->nt, nlon_q = shcap_sht_nlon(s->sq);
	const size_t np = s->np_p, nq = s->np_q, ld = s->npad_q;
	const size_t ncp = shcap_sht_ncoef(p), ncq = shcap_sht_ncoef(q);

	for (int d = 0; d < 3; d++) {
		shcap_sht_analyse(s->sq, fdS + d * nq, s->fcoef + d * ncq);
		shcap_sht_synthesise(s->sp, x_coef + d * ncp, s->x0 + d * np);
		shcap_sht_resize(p, x_coef + d * ncp, q, s->cpad);
		shcap_sht_synthesise(s->sq, s->cpad, s->xq + d * ld);
		for (size_t i = 0; i < nq; i++)
			s->gq[d * ld + i] = s->aw[i / nlon_q] * fdS[d * nq + i];
		for (size_t i = nq; i < ld; i++) /* padding: node 0, no load */
			s->xq[d * ld + i] = s->xq[d * ld], s->gq[d * ld + i] = 0;
	}
	pack_coefficients(s, x_coef);

#pragma omp parallel num_threads(shcap_threads_team(s->nthr))
	{
		int tid = 0;
#ifdef _OPENMP
		tid = omp_get_thread_num();
#endif
		struct scratch *w = &s->scr[tid];
#pragma omp for schedule(dynamic, 1) nowait
		for (int unit = 0; unit < s->nunit; unit++)
			near_unit(s, w, unit);
#pragma omp for schedule(dynamic, 4)
		for (size_t t = 0; t < np; t++)
			far_target(s, w, t);
	}

	for (int ip = 0; ip < s->npair; ip++)
		for (int sd = 0; sd < (p - ip != ip ? 2 : 1); sd++) {
			const int lat = sd ? p - ip : ip;
			for (int l = 0; l < nt; l++)
				for (int d = 0; d < 3; d++) {
					const size_t t = (size_t)lat * nt + l;
					double sum = s->ufar[d * np + t];
					for (int ch = 0; ch < s->nchunk; ch++)
						sum += s->part[(((size_t)(ip * s->nchunk + ch) * 2 + sd) * nt + l) * 3 + d];
					u[d * np + t] = sum / (8 * M_PI);
				}
		}
	for (size_t i = 0; i < 3 * np; i++)
		if (!isfinite(u[i]))
			return shcap_error(SHCAP_ENUMERIC, "non-finite velocity at node %zu", i % np);
	return 0;
}
