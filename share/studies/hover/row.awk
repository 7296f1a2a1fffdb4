# One case's line from its shcap-moments --tsv table (awk -F'\t' -v name=CASE -v secs=S):
# the parameters from the name (sd_caCA_omOM_hH_gB_pP), then over the window (t >= one
# period at Omega > 0, t >= 4 in steady shear) the mean height h_mean = <x_c,y>, the mean
# wall-normal velocity u_mean = <U_y> (the lift less the settling), the mean of their
# error bars (shcap-step --estimate; NaN without), the settling speed of a rigid sphere at
# h_mean, (2/9)(B/Ca)/beta(h_mean) (Brenner 1961), and the run's wall time.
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
function sinh(x) { return (exp(x) - exp(-x)) / 2 }
BEGIN {
	k = split(name, w, "_")
	for (i = 2; i <= k; i++) {
		if (w[i] ~ /^ca/) ca = substr(w[i], 3) + 0
		else if (w[i] ~ /^om/) om = substr(w[i], 3) + 0
		else if (w[i] ~ /^h/) h0 = substr(w[i], 2) + 0
		else if (w[i] ~ /^g/) B = substr(w[i], 2) + 0
	}
	t0 = om > 0 ? 2 * 3.14159265358979 / om : 4
}
NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
$c["t"] >= t0 - 1e-9 {
	n++; hs += $c["centroid_y"]; us += $c["u_lat"]
	if ("u_lat_err" in c) { ue += $c["u_lat_err"]; he += $c["centroid_y_err"] } else { ue = he = "nan" }
}
END {
	if (!n) exit 1
	hm = hs / n
	printf "%s\t%g\t%g\t%g\t%g\t%.6g\t%.6g\t%.3g\t%.3g\t%.6g\t%s\n", name, ca, om, h0, B, hm, us / n,
	       ue == "nan" ? "nan" : ue / n, he == "nan" ? "nan" : he / n,
	       2 / 9 * B / ca / brenner(hm), secs
}
