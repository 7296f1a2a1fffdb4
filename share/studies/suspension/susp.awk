# One suspension case (awk -F'\t' -v name=CASE -v cpu=SECONDS -f susp.awk SINGLE LAG TSV):
# SINGLE the paper study's by-height.tsv (the single capsule's u_lat_mean and dN_mean
# against its starting height), LAG shcap-lag's lines of the run (one per body, the
# first period skipped), TSV shcap-moments --tsv of the run (long format, one row per
# state and body).  Prints three kinds of lines, told apart by their first field:
#
#   B  case bodies seed body h0 u_lat u_lat_err u_single ratio dN dN_err d_hat_peak
#      one per capsule: its starting height h0, its mean lift velocity over the window
#      (shcap-lag's u_lat_mean and its --estimate bar), the single capsule's U_lat(h0)
#      at the same Ca and Omega (log-log interpolation of the paper's heights, their end
#      segments' power laws beyond them) and their ratio; its dN_mean and D^_peak
#   S  case t y_mean y_sd y_min y_max dN_total S_xy S_yy
#      one per output: the bodies' mean height and its standard deviation, lowest and
#      highest, and the suspension's dN_total and stresslet_total per capsule (xy, yy)
#   C  case bodies seed ratio_mean ratio_sd ratio_sem u_lat_mean u_lat_err_mean
#      u_single_mean h0_mean sd0 sd_a sd_end sd_rate dN_total dN_total_err dN_single
#      S_xy S_xy_err S_xy_single cpu_seconds
#      the case: the mean, standard deviation and standard error (over the bodies) of
#      the ratio; the bodies' mean lift and mean error bar and the single capsule's at
#      their heights; the height spread at the start, at the window's start (one
#      period) and end, and its growth per period over the window; the means over the
#      window [T, end) of dN_total (with the mean of its error bar) against the single
#      capsule's dN_mean at the bodies' heights, and of S_xy per capsule (likewise, the
#      single capsule's from the paper's tables has no S_xy: nan).
function abs(x) { return x < 0 ? -x : x }
# x in format f, or nan
function g(x, f) { return x == "nan" || x == "" ? "nan" : sprintf(f, x) }
function val(k,    w, i, n) {
	n = split(name, w, "_")
	for (i = 2; i <= n; i++)
		if (index(w[i], k) == 1 && substr(w[i], length(k) + 1) ~ /^[0-9.]+$/)
			return substr(w[i], length(k) + 1) + 0
	return ""
}
# the single capsule's quantity q (1: u_lat, 2: dN) at height h: log-log between the
# tabulated heights, the nearest segment's power law beyond them
function single(q, h,    i, j) {
	if (ns < 2) return "nan"
	for (i = 1; i < ns - 1 && SH[i + 1] < h; i++) ;
	j = i + 1
	if (q == 1) return exp(log(SU[i]) + (log(SU[j]) - log(SU[i])) * (log(h) - log(SH[i])) / (log(SH[j]) - log(SH[i])))
	return exp(log(SD[i]) + (log(SD[j]) - log(SD[i])) * (log(h) - log(SH[i])) / (log(SH[j]) - log(SH[i])))
}
function sd(s, s2, n,    v) { v = n > 1 ? (s2 - s * s / n) / (n - 1) : 0; return v > 0 ? sqrt(v) : 0 }
BEGIN { p = val("p"); N = val("bodies"); seed = val("seed"); ca = val("ca"); om = val("om"); T = 2 * 3.14159265358979324 / om }
FNR == 1 { file++; delete c; for (i = 1; i <= NF; i++) c[$i] = i; next }
file == 1 {
	# the single capsule at this Ca and Omega above the wall, by height
	if ($c["ca"] + 0 == ca && $c["omega"] + 0 == om && $c["height"] != "inf" && $c["wall"] + 0 == 1 && $c["p"] + 0 == p) {
		ns++; SH[ns] = $c["height"] + 0; SU[ns] = $c["u_lat_mean"] + 0; SD[ns] = $c["dN_mean"] + 0
	}
	next
}
file == 2 {
	b = $c["body"] + 0; nb++
	H0[b] = $c["height"] + 0; U[b] = $c["u_lat_mean"] + 0
	UE[b] = ("u_lat_mean_err" in c) ? abs($c["u_lat_mean_err"]) : "nan"
	DN[b] = $c["dN_mean"]; DNE[b] = ("dN_mean_err" in c) ? $c["dN_mean_err"] : "nan"; DP[b] = $c["d_hat_peak"]
	next
}
file == 3 {
	t = $c["t"] + 0
	if (t != tlast || !nt) { nt++; tt[nt] = t; tlast = t }
	y = $c["centroid_y"] + 0
	n[nt]++; ys[nt] += y; yq[nt] += y * y
	if (n[nt] == 1 || y < ymin[nt]) ymin[nt] = y
	if (n[nt] == 1 || y > ymax[nt]) ymax[nt] = y
	if (n[nt] == 1) {
		dnt[nt] = $c["dN_total"]; sxy[nt] = $c["stresslet_total_xy"] / N; syy[nt] = $c["stresslet_total_yy"] / N
		dnte[nt] = ("dN_total_err" in c) ? abs($c["dN_total_err"]) : "nan"
		sxye[nt] = ("stresslet_total_xy_err" in c) ? abs($c["stresslet_total_xy_err"]) / N : "nan"
	}
}
END {
	# the single capsule's heights in ascending order
	for (i = 2; i <= ns; i++)
		for (j = i; j > 1 && SH[j - 1] > SH[j]; j--) {
			t = SH[j]; SH[j] = SH[j - 1]; SH[j - 1] = t
			t = SU[j]; SU[j] = SU[j - 1]; SU[j - 1] = t
			t = SD[j]; SD[j] = SD[j - 1]; SD[j - 1] = t
		}
	# per body: the ratio to the single capsule
	for (b = 1; b <= nb; b++) {
		us = single(1, H0[b]); ds = single(2, H0[b])
		r = us == "nan" ? "nan" : U[b] / us
		printf "B\t%s\t%d\t%d\t%d\t%.6g\t%.9g\t%s\t%s\t%s\t%.6g\t%s\t%.5g\n", name, N, seed, b, H0[b], U[b],
		       g(UE[b], "%.3g"), g(us, "%.9g"), g(r, "%.6g"), DN[b], g(DNE[b], "%.3g"), DP[b]
		if (r != "nan") { rs += r; rq += r * r; nr++ }
		um += U[b]; if (UE[b] != "nan") ue += UE[b]; usm += us; hm += H0[b]; dsm += ds
	}
	for (k = 1; k <= nt; k++) {
		sdk[k] = sd(ys[k], yq[k], n[k])
		printf "S\t%s\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\t%.6g\n", name, tt[k], ys[k] / n[k], sdk[k],
		       ymin[k], ymax[k], dnt[k], sxy[k], syy[k]
		if (tt[k] >= T - 1e-9 && k < nt) {
			nw++; dm += dnt[k]; sm += sxy[k]
			if (dnte[k] != "nan") de += dnte[k]; if (sxye[k] != "nan") se += sxye[k]
		}
	}
	# the spread at one period (the window's start) and at the end
	for (ka = 1; ka < nt && tt[ka] < T - 1e-9; ka++) ;
	P = (tt[nt] - tt[ka]) / T
	printf "C\t%s\t%d\t%d\t%s\t%s\t%s\t%.6g\t%.3g\t%s\t%.4g\t%.5g\t%.5g\t%.5g\t%s\t%s\t%s\t%s\t%s\t%s\tnan\t%s\n",
	       name, N, seed, g(nr ? rs / nr : "nan", "%.4g"), g(sd(rs, rq, nr), "%.3g"),
	       g(nr > 1 ? sd(rs, rq, nr) / sqrt(nr) : "nan", "%.3g"),
	       um / nb, ue / nb, g(ns > 1 ? usm / nb : "nan", "%.6g"), hm / nb, sdk[1], sdk[ka], sdk[nt],
	       g(P > 0 ? (sdk[nt] - sdk[ka]) / P : "nan", "%.3g"),
	       g(nw ? dm / nw : "nan", "%.5g"), g(nw ? de / nw : "nan", "%.3g"), g(ns > 1 ? dsm / nb : "nan", "%.5g"),
	       g(nw ? sm / nw : "nan", "%.5g"), g(nw ? se / nw : "nan", "%.3g"), cpu
}
