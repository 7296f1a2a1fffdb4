# One pair case's line from shcap-moments --tsv tables (awk -F'\t'): the pair's table
# first, then, near the wall, the tables of the two lone capsules started at the heights
# of body 1 and body 2 (or /dev/null each).  Variables: name (the case, whose keys give
# Ca, Omega, H, the offset DY and the separation X), nper (the oscillating run's periods;
# the first is skipped).  The relative position r = x_c(2) - x_c(1) is the table's
# relative_x, relative_y (the centres of mass, shcap-moments(1)); its error bar the
# columns relative_*_err of --estimate.
#
# Steady shear (Omega = 0): t* is where r_x first reaches +X (linear between outputs),
# the mirror image of the start r_x = -X: two rigid spheres have r_y(t*) = r_y(0) by
# fore-aft symmetry.  Columns:
#   case ca h dy0 x t_star dy_sym dy_sym_err shift shift_err dy_end rx_end dy_end_err
#   gap_min dy1 dy2 dy_err lone1 lone2 net1 net2
# shift = dy_sym - dy0, the net cross-stream displacement of the pass; dy_end at the
# end of the run (r_x = rx_end); dy1, dy2 the wall-normal displacements of the two
# bodies' centres at t*, lone1, lone2 those of the lone capsules from the same heights
# over the same time (nan unbounded), net1 = dy1 - lone1, net2 = dy2 - lone2 the pair's
# share of them; dy_err the larger error bar of the two bodies' heights at t*.
#
# Oscillating shear: the window is [T, nper T], T = 2 pi/Omega; per period over it
#   case ca omega h dy0 x amplitude excursion drift_x drift_y drift_err gap_min
#   drift1 drift2 lone1 lone2 net_drift_y net1 net2
# amplitude = 1/Omega (the strain), excursion = dy0/Omega (the relative streamwise
# displacement a rigid pair would undergo each quarter period without interaction),
# drift_x, drift_y = (r(nper T) - r(T))/(nper - 1) (shcap-lag's pair_drift), drift_err
# the sum of the two ends' error bars of r_y over the periods, drift1, drift2 the bodies'
# wall-normal drift per period, lone1, lone2 the lone capsules', net_drift_y =
# drift_y - (lone2 - lone1) and net1, net2 = drift1 - lone1, drift2 - lone2 (nan
# unbounded).
function val(k,    w, i, n) {
	n = split(name, w, "_")
	for (i = 2; i <= n; i++)
		if (index(w[i], k) == 1 && substr(w[i], length(k) + 1) ~ /^[0-9.inf]+$/)
			return substr(w[i], length(k) + 1)
	return ""
}
function abs(x) { return x < 0 ? -x : x }
function fmt(x) { return x == "nan" ? x : sprintf("%.9g", x) }
function lin(t0, t1, v0, v1, t) { return t1 == t0 ? v1 : v0 + (v1 - v0) * (t - t0) / (t1 - t0) }
BEGIN {
	ca = val("ca"); om = val("om") + 0; h = val("h"); dy0n = val("dy") + 0; X = val("x") + 0
	pi = 3.14159265358979324
	if (om > 0) { T = 2 * pi / om; ta = T; tb = nper * T }
}
FNR == 1 { file++; delete c; for (i = 1; i <= NF; i++) c[$i] = i; next }
file == 1 {
	t = $c["t"] + 0; b = $c["body"] + 0
	if (b == 1) {
		nr++; tt[nr] = t; rx[nr] = $c["relative_x"]; ry[nr] = $c["relative_y"]
		ery[nr] = ("relative_y_err" in c) ? abs($c["relative_y_err"]) : "nan"
		y1[nr] = $c["centroid_y"]; e1[nr] = ("centroid_y_err" in c) ? abs($c["centroid_y_err"]) : "nan"
		if (nr == 1 || $c["gap"] + 0 < gmin) gmin = $c["gap"] + 0
	} else if (b == 2) {
		n2++; y2[n2] = $c["centroid_y"]; e2[n2] = ("centroid_y_err" in c) ? abs($c["centroid_y_err"]) : "nan"
	}
	next
}
file == 2 || file == 3 {
	k = file - 1; nl[k]++; lt[k, nl[k]] = $c["t"] + 0; ly[k, nl[k]] = $c["centroid_y"]
}
# the lone capsule k's height at time t (linear between outputs), nan without its table
function lone(k, t,    i) {
	if (!nl[k]) return "nan"
	for (i = 2; i <= nl[k]; i++)
		if (lt[k, i] >= t - 1e-9)
			return lin(lt[k, i - 1], lt[k, i], ly[k, i - 1], ly[k, i], t)
	return "nan"
}
# the row of the pair's table at time t (outputs at exact times: the nearest)
function row(t,    i, best, d) {
	best = 1
	for (i = 1; i <= nr; i++) { d = abs(tt[i] - t); if (d < abs(tt[best] - t)) best = i }
	return best
}
function m(a, b) { return a == "nan" || b == "nan" ? "nan" : (a > b ? a : b) }
END {
	if (nr < 2 || n2 != nr) { print name ": no pair table (or the bodies' rows differ)" > "/dev/stderr"; exit 1 }
	dy0 = ry[1]
	if (om == 0) {
		for (i = 2; i <= nr; i++) if (rx[i] >= X) break
		if (i > nr) { print name ": r_x never reaches +" X " (the run is too short)" > "/dev/stderr"; exit 1 }
		ts = lin(rx[i - 1], rx[i], tt[i - 1], tt[i], X)
		dys = lin(tt[i - 1], tt[i], ry[i - 1], ry[i], ts)
		es = ery[i] == "nan" ? "nan" : m(ery[i - 1], ery[i])
		d1 = lin(tt[i - 1], tt[i], y1[i - 1], y1[i], ts) - y1[1]
		d2 = lin(tt[i - 1], tt[i], y2[i - 1], y2[i], ts) - y2[1]
		eb = e1[i] == "nan" ? "nan" : m(m(e1[i - 1], e1[i]), m(e2[i - 1], e2[i]))
		l1 = lone(1, ts); l2 = lone(2, ts)
		if (l1 != "nan") l1 -= lone(1, 0); if (l2 != "nan") l2 -= lone(2, 0)
		printf "%s\t%g\t%s\t%s\t%g\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", name, ca, h,
		       fmt(dy0), X, fmt(ts), fmt(dys), fmt(es), fmt(dys - dy0), fmt(es), fmt(ry[nr]), fmt(rx[nr]), fmt(ery[nr]),
		       fmt(gmin), fmt(d1), fmt(d2), fmt(eb), fmt(l1), fmt(l2),
		       l1 == "nan" ? "nan" : fmt(d1 - l1), l2 == "nan" ? "nan" : fmt(d2 - l2)
	} else {
		P = nper - 1
		if (P < 1 || tt[nr] < tb - 1e-6 * T) { print name ": fewer than 2 periods" > "/dev/stderr"; exit 1 }
		a = row(ta); b = row(tb)
		dx = (rx[b] - rx[a]) / P; dyd = (ry[b] - ry[a]) / P
		ed = ery[a] == "nan" ? "nan" : (ery[a] + ery[b]) / P
		d1 = (y1[b] - y1[a]) / P; d2 = (y2[b] - y2[a]) / P
		l1 = lone(1, tb); l2 = lone(2, tb)
		if (l1 != "nan") l1 = (l1 - lone(1, ta)) / P; if (l2 != "nan") l2 = (l2 - lone(2, ta)) / P
		printf "%s\t%g\t%g\t%s\t%s\t%g\t%.6g\t%.6g\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", name, ca, om, h,
		       fmt(dy0), X, 1 / om, dy0 / om, fmt(dx), fmt(dyd), fmt(ed), fmt(gmin), fmt(d1), fmt(d2), fmt(l1), fmt(l2),
		       l1 == "nan" ? "nan" : fmt(dyd - (l2 - l1)), l1 == "nan" ? "nan" : fmt(d1 - l1),
		       l2 == "nan" ? "nan" : fmt(d2 - l2)
	}
}
