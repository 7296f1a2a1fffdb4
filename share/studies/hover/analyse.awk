# The hovering height h* of every (Ca, Omega, B > 0) of results/hover.tsv (awk -F'\t'),
# by two routes, each from the mean heights and velocities of the runs started at the
# heights H of the study:
#   route 1 (gravity in the solver): the zero of the mean velocity u_mean(h) of the runs
#     with B, linear between the two heights that bracket its change of sign;
#   route 2 (no gravity): the zero of U_lat(h) - (2/9)(B/Ca)/beta(h), U_lat the mean
#     velocity of the B = 0 runs, beta Brenner's wall factor at their mean heights
#     (column settle_rigid of the B runs is that speed at their own heights, so it is
#     computed here again at the B = 0 runs' heights).
# Error bar of a zero: the mean of the two velocity bars over the slope between them
# (the solver's error, shcap-step --estimate); beside it the interpolation's, the
# distance to the zero of the quadratic through the bracket and its next point.
# Columns: ca omega B B/Ca h1 h1_err h1_interp h2 h2_err h2_interp (nan where no change of
# sign in range).
function sinh(x) { return (exp(x) - exp(-x)) / 2 }
function brenner(h,    al, s, n, t, sh, sa) {
	al = log(h + sqrt(h * h - 1)); s = 0
	for (n = 1; n < 400; n++) {
		sh = sinh((n + 0.5) * al); sa = (2 * n + 1) * sinh(al)
		t = n * (n + 1) / ((2 * n - 1) * (2 * n + 3)) * \
		    ((2 * sinh((2 * n + 1) * al) + (2 * n + 1) * sinh(2 * al)) / (4 * sh * sh - sa * sa) - 1)
		s += t
		if (t < 1e-15 * s) break
	}
	return 4 / 3 * sinh(al) * s
}
# the quadratic through points a, a+1, a+2 at x
function quad(a, x,    r, i, j, l) {
	r = 0
	for (i = a; i <= a + 2; i++) {
		l = Y[i]
		for (j = a; j <= a + 2; j++)
			if (j != i)
				l *= (x - X[j]) / (X[i] - X[j])
		r += l
	}
	return r
}
# the zero of y over the m points (x, y, e) of arrays X, Y, E sorted by x: sets Z, ZE
# and ZI (the interpolation's uncertainty, nan with fewer than 3 points)
function zero(m,    i, s, a, lo, hi, mid, k) {
	Z = ZE = ZI = "nan"
	for (i = 1; i < m; i++)
		if (Y[i] * Y[i + 1] <= 0 && Y[i] != Y[i + 1]) {
			s = (Y[i + 1] - Y[i]) / (X[i + 1] - X[i])
			Z = X[i] - Y[i] / s
			ZE = (E[i] + E[i + 1]) / 2 / (s < 0 ? -s : s)
			if (m < 3)
				return
			a = i + 2 <= m ? i : i - 1 # the bracket and the point after it (before, at the end)
			lo = X[i]; hi = X[i + 1]
			for (k = 0; k < 60; k++) {
				mid = (lo + hi) / 2
				if (quad(a, lo) * quad(a, mid) <= 0) hi = mid; else lo = mid
			}
			ZI = mid - Z
			ZI = ZI < 0 ? -ZI : ZI
			return
		}
}
function fmt(v, f) { return v == "nan" ? v : sprintf(f, v) }
function sortpts(m,    i, j, t) {
	for (i = 2; i <= m; i++)
		for (j = i; j > 1 && X[j - 1] > X[j]; j--) {
			t = X[j]; X[j] = X[j - 1]; X[j - 1] = t
			t = Y[j]; Y[j] = Y[j - 1]; Y[j - 1] = t
			t = E[j]; E[j] = E[j - 1]; E[j - 1] = t
		}
}
NR == 1 { next }
{
	k = $2 SUBSEP $3 SUBSEP $5
	n[k]++; hh[k, n[k]] = $6; uu[k, n[k]] = $7; ee[k, n[k]] = $8 == "nan" ? 0 : $8
	if ($5 > 0 && !(k in seen)) { seen[k] = 1; order[++ng] = k }
}
END {
	printf "ca\tomega\tB\tB_over_ca\th1\th1_err\th1_interp\th2\th2_err\th2_interp\n"
	for (g = 1; g <= ng; g++) {
		k = order[g]; split(k, p, SUBSEP); k0 = p[1] SUBSEP p[2] SUBSEP 0
		for (i = 1; i <= n[k]; i++) { X[i] = hh[k, i]; Y[i] = uu[k, i]; E[i] = ee[k, i] }
		sortpts(n[k]); zero(n[k]); z1 = Z; z1e = ZE; z1i = ZI
		for (i = 1; i <= n[k0]; i++) {
			X[i] = hh[k0, i]; E[i] = ee[k0, i]
			Y[i] = uu[k0, i] - 2 / 9 * p[3] / p[1] / brenner(hh[k0, i])
		}
		sortpts(n[k0]); zero(n[k0]); z2 = Z; z2e = ZE; z2i = ZI
		printf "%g\t%g\t%g\t%.4g\t%s\t%s\t%s\t%s\t%s\t%s\n", p[1], p[2], p[3], p[3] / p[1],
		       fmt(z1, "%.4f"), fmt(z1e, "%.2g"), fmt(z1i, "%.2g"),
		       fmt(z2, "%.4f"), fmt(z2e, "%.2g"), fmt(z2i, "%.2g")
	}
}
