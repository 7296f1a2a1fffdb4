#!/bin/sh
# compare.sh QUICK FULL: the numbers behind each of the paper's statements in the quick
# study (QUICK/summary.tsv, p = 8) against the full one (FULL/summary.tsv, p = 12), as a
# markdown section on standard output, so a reader sees which conclusions depend on the
# resolution. The two sets differ in more than the degree (tolerance, periods, the Ca
# and Omega sampled), and the section says so; nothing is fitted.
set -eu
Q=$1/summary.tsv F=$2/summary.tsv
[ -f "$Q" ] && [ -f "$F" ] || { echo "compare.sh: need $Q and $F" >&2; exit 1; }

# statement TAB regular expression of its keys in summary.tsv
statements() {
	cat <<-'EOF'
	Ca_opt ≈ 0.1 at Ω = 5/3	^caopt_om1\.6667_h
	2 Ca_opt Ω ≈ 0.5	^two_caopt_omega_om
	D̂_peak linear in Ca for Ca < 0.1 (slope; worst deviation)	^dpeak_(slope_low|lin_resid)_om1\.6667_
	D̂_peak levels off near 0.3 for Ca > 0.6	^dpeak_plateau_(lo|hi)_om1\.6667_
	φ rises with Ca to ≈ 0.25	^lag_max_om1\.6667_
	D̂_peak ∝ (a/h_ini)³ (exponent)	^wall_exponent_om
	mean U_lat decreases with Ω (at the lowest and the highest Ω, H = 1.5, 2, 3)	^omega_ulat_(first|last)_h(1\.5|2|3)$
	mean U_lat decreases with H	^height_ratio
	mean ΔN follows mean U_lat (correlation; Ca_opt of ΔN)	^(corr_ulat_dn|caopt_dn)_om1\.6667_
	EOF
}

cat <<EOF
## Quick against full: which conclusions depend on the resolution

Each number behind the statements above, from the quick study (p = 8, tol 1e-4, 4
periods, 1 skipped) and the full one (p = 12, tol 1e-5, 6 periods, 2 skipped).  The full
study also samples more Ca and Ω, so an optimum or a fit may move with the sampling as
well as with the resolution (counts such as "steps in Ω that decrease" are left out:
they count different samples).  Differences are full against quick.  A quick number from
runs with an error estimate carries its error bar (the discretisation's, see above): the
full study, ten times or more as accurate, then shows whether the bar holds the quick
number's distance from a better one, unless the sampling or the window moves it too
(mean U_lat: 6 periods with 2 skipped against 4 with 1, the capsule slowing as it
moves away from the wall).

| statement | number | quick | full | difference |
| --- | --- | --- | --- | --- |
EOF
statements | awk -F'\t' -v Q="$Q" -v F="$F" '
function load(file, a,   line, f) { n[file] = 0
	while ((getline line < file) > 0) { split(line, f, "\t"); a[f[1]] = f[2]; order[file, ++n[file]] = f[1] }
	close(file)
}
function num(x) { return x ~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/ }
function show(x) { return num(x) ? sprintf("%.3g", x) : x }
# x ± e, e to 2 significant digits (x alone without e).
function pm(x, e,    d) {
	if (!num(x) || !num(e) || e <= 0) return show(x)
	d = 1 - int(log(e) / log(10) + 100 + 1e-9) + 100; if (d < 0) d = 0
	return sprintf("%." d "f ± %." d "f", x, e)
}
BEGIN { load(Q, q); load(F, f) }
{
	first = 1
	for (i = 1; i <= n[F]; i++) {
		k = order[F, i]
		if (k !~ $2 || k ~ /_err$/ || !(k in q)) continue
		d = "–"
		if (num(q[k]) && num(f[k]) && q[k] != 0) {
			r = (f[k] / q[k] - 1) * 100; d = sprintf((r < 10 && r > -10) ? "%+.1f %%" : "%+.0f %%", r)
			total++; if (r <= 5 && r >= -5) close5++
			e = q[k "_err"]
			if (num(e) && e > 0) { withe++; dd = f[k] - q[k]; if (dd <= e && dd >= -e) within++; else d = d ", outside" }
		} else if (q[k] != f[k]) d = "differs"
		printf "| %s | %s | %s | %s | %s |\n", first ? $1 : "", k, pm(q[k], q[k "_err"]), show(f[k]), d
		first = 0
	}
}
END {
	printf "\n%d of the %d numbers in both studies agree within 5 %%.", close5, total
	if (withe) printf "  Of the %d quick numbers with an error bar, the full number lies within it for %d (\"outside\" marks the others).", withe, within
	printf "\n"
}'

# Run by run: the cases in both studies (the same Ca, Omega and H), each result's
# distance full - quick against the quick run's error bar.
[ -f "$1/cases.tsv" ] && [ -f "$2/cases.tsv" ] && awk -F'\t' '
FNR == 1 { for (i = 1; i <= NF; i++) c[FILENAME, $i] = i; next }
function col(name) { return (FILENAME, name) in c ? $c[FILENAME, name] : "nan" }
function known(x) { return x != "" && x !~ /nan/ }
{ key = $2 SUBSEP $3 SUBSEP $4
  for (q = 1; q <= 4; q++) { x = col(name[q]); e = col(name[q] "_err")
      if (FILENAME == ARGV[1]) { qx[key, q] = x; qe[key, q] = e } else if ((key, q) in qx) {
          if (!known(x) || !known(qx[key, q]) || !known(qe[key, q]) || qe[key, q] <= 0) continue
          sr = (x - qx[key, q]) / qe[key, q]; r = sr < 0 ? -sr : sr
          n[q]++; v[q, n[q]] = r; if (r <= 1) in1[q]++
          if (r > big[q]) { big[q] = r; bigs[q] = sr; bigc[q] = $1 } } } }
BEGIN { split("d_hat_peak phase_lag u_lat_mean dN_mean", name, " ")
        split("D̂_peak|φ|mean U_lat|mean ΔN", label, "|") }
END {
  for (q = 1; q <= 4; q++) if (n[q]) any = 1
  if (!any) exit
  print "\nRun by run (the cases of both studies with the same Ca, Ω and H): the distance"
  print "|full − quick| in units of the quick run'"'"'s error bar.  The windows differ (see above), so"
  print "every result may move with more than the discretisation: near the wall the capsule"
  print "moves away and deforms less, and at high Ω the transient lasts more periods; the"
  print "clean check of the bars, in the same window, is share/studies/convergence'"'"'s.\n"
  print "| result | runs | within the bar | median distance / bar | largest (full − quick, in bars) |"
  print "| --- | --- | --- | --- | --- |"
  for (q = 1; q <= 4; q++) { if (!n[q]) continue
      for (i = 2; i <= n[q]; i++) for (j = i; j > 1 && v[q, j] < v[q, j - 1]; j--) { t = v[q, j]; v[q, j] = v[q, j - 1]; v[q, j - 1] = t }
      cn = bigc[q]; sub(/_p[0-9]+_tol.*/, "", cn)
      printf "| %s | %d | %d | %.2g | %+.2g (%s) |\n", label[q], n[q], in1[q], v[q, int((n[q] + 1) / 2)], bigs[q], cn } }' \
  "$1/cases.tsv" "$2/cases.tsv" || true
