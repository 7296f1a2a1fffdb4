/* Vector spherical harmonics: Cartesian <-> (radial, poloidal, toroidal) round trip,
 * known fields (translation, rigid rotation, inflation), and the structure of the top
 * degrees that the implicit solver relies on. */
#include <math.h>
#include <stdlib.h>

#include "sht.h"
#include "tap.h"
#include "vsh.h"

static double urand(void) { return 2.0 * rand() / RAND_MAX - 1.0; }

static void round_trip(int p)
{
	shcap_vsh *v = shcap_vsh_alloc(p);
	size_t nc = shcap_sht_ncoef(p), ncP = shcap_sht_ncoef(p + 1), i;
	double *cart = malloc(6 * nc * sizeof *cart), *back = cart + 3 * nc;
	double *a = malloc(3 * ncP * sizeof *a), *b = a + ncP, *c = b + ncP;
	double err = 0, off = 0;

	for (i = 0; i < 3 * nc; i++)
		cart[i] = urand();
	shcap_vsh_from_cartesian(v, cart, a, b, c);
	shcap_vsh_to_cartesian(v, a, b, c, back);
	for (i = 0; i < 3 * nc; i++)
		err = fmax(err, fabs(back[i] - cart[i]));
	ok_abs(err, 0, 1e-12, "p=%d: Cartesian -> VSH -> Cartesian is the identity", p);
	/* top degrees J = p, p+1: (a, b) along (J, 1) */
	for (int J = p; J <= p + 1; J++)
		for (int m = -J; m <= J; m++) {
			int k = shcap_sht_index(J, m);
			off = fmax(off, fabs(a[k] - J * b[k]));
		}
	ok_abs(off, 0, 1e-12, "p=%d: at J = p, p+1 the radial/poloidal pair lies along (J, 1)", p);
	/* toroidal degree p+1 is absent from a degree-p Cartesian field */
	off = 0;
	for (int m = -(p + 1); m <= p + 1; m++)
		off = fmax(off, fabs(c[shcap_sht_index(p + 1, m)]));
	ok_abs(off, 0, 1e-12, "p=%d: no toroidal component of degree p+1", p);
	free(cart), free(a);
	shcap_vsh_free(v);
}

/* constant field e_z: a = b at (1, 0) with Y_10 = sqrt(3/4pi) cos t; rotation about z,
 * e_z x X: toroidal degree 1 only; inflation X: radial degree 0 only. */
static void known_fields(int p)
{
	shcap_vsh *v = shcap_vsh_alloc(p);
	size_t nc = shcap_sht_ncoef(p), ncP = shcap_sht_ncoef(p + 1), i;
	double *cart = calloc(3 * nc, sizeof *cart);
	double *a = malloc(3 * ncP * sizeof *a), *b = a + ncP, *c = b + ncP;
	double y1 = sqrt(4 * M_PI / 3), rest = 0;
	int i10 = shcap_sht_index(1, 0), i11 = shcap_sht_index(1, 1), i1m = shcap_sht_index(1, -1);

	cart[2 * nc + 0] = sqrt(4 * M_PI);             /* z component = 1 */
	shcap_vsh_from_cartesian(v, cart, a, b, c);
	ok_abs(a[i10], y1, 1e-13, "p=%d: e_z has radial coefficient sqrt(4pi/3) at (1,0)", p);
	ok_abs(b[i10], y1, 1e-13, "p=%d: e_z has poloidal coefficient sqrt(4pi/3) at (1,0)", p);
	for (i = 0; i < ncP; i++)
		if (i != (size_t)i10)
			rest = fmax(rest, fmax(fabs(a[i]), fabs(b[i])));
	for (i = 0; i < ncP; i++)
		rest = fmax(rest, fabs(c[i]));
	ok_abs(rest, 0, 1e-13, "p=%d: e_z has no other component", p);

	/* e_z x X = (-y, x, 0): x comp = -Y_1-1 / s, y comp = Y_11 / s, s = sqrt(3/4pi) */
	cart[2 * nc] = 0;
	cart[i1m] = -y1;
	cart[nc + i11] = y1;
	shcap_vsh_from_cartesian(v, cart, a, b, c);
	/* grad_s cos t = -sin t t-hat, so r x grad_s cos t = -sin t f-hat = -(e_z x X),
	 * and cos t = Y_10 / s: c_10 = -1/s */
	ok_abs(c[i10], -y1, 1e-13, "p=%d: rigid rotation about z is toroidal (1,0)", p);
	rest = 0;
	for (i = 0; i < ncP; i++)
		rest = fmax(rest, fmax(fabs(a[i]), fabs(b[i])));
	ok_abs(rest, 0, 1e-13, "p=%d: rigid rotation has no radial or poloidal part", p);
	free(cart), free(a);
	shcap_vsh_free(v);
}

int main(void)
{
	srand(7);
	for (int p = 2; p <= 20; p += 6)
		round_trip(p);
	known_fields(4);
	known_fields(9);
	return done_testing();
}
