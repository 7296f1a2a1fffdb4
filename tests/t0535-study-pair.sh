#!/bin/sh
# t0535-study-pair: the pair and suspension studies' analysis and report (share/studies/
# pair, share/studies/suspension; issue 22) on tiny cases run through their Makefiles
# (p = 6, short): not the studies themselves.  Checked against the tools' own output:
# - a steady pass's offsets (r_y at the end, and at the mirror point r_x = +X, linear
#   between outputs) equal the difference of the two bodies' centres of mass in
#   shcap-moments --tsv (to 1e-9 a: the same numbers, printed to 6 digits);
# - near the wall the lone capsule's displacement is its own centre's from its table,
#   and the pair's share is the difference;
# - an oscillating pair's drift per period equals shcap-lag's pair_drift_y;
# - a suspension's lift per body is shcap-lag's u_lat_mean, the single capsule's
#   U_lat(h0) the power law through a table made for the test (exact), the spread of
#   the heights at t = 0 the standard deviation of the starting heights;
# - the reports hold their tables' rows, and the cost tables a CPU time per run.
# TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0535
unset MAKEFLAGS MAKELEVEL MFLAGS
MAKE=${MAKE_CMD:-make}
S=$top/share/studies
TOOLS="SHCAP_BIN=$BIN"

# ---- the pair study ----
pcases="duo_ca0.3_om0_hinf_dy1_x3_p6 duo_ca0.3_om0_h3_dy1_x3_p6 one_ca0.3_om0_h2.5_p6_te10 one_ca0.3_om0_h3.5_p6_te10 duo_ca0.3_om1_hinf_dy1.5_x3_p6_n2 duo_ca0.3_om0_hinf_dy1_x3_p6_st1.05"
# X = 3 and DYS = 1: the steady passes end at t = 2X/DY + 4 = 10, the lone runs too (st1.05:
# the pair inflated by 5 %)
if $MAKE -s -C "$S/pair" $TOOLS OUT="$T/pout" RESULTS="$T/pres" X=3 DYS=1 NPER=2 CASES="$pcases" runs tables \
	>make.out 2>&1; then ok "pair: make runs tables on six tiny cases"
else nok "pair: make runs tables on six tiny cases" "$(tail -n 20 make.out)"; fi
st=$T/pres/steady.tsv os=$T/pres/oscillating.tsv
check "pair: steady.tsv has the three passes, oscillating.tsv the oscillating pair" \
	sh -c "[ \$(wc -l < '$st') -eq 4 ] && [ \$(wc -l < '$os') -eq 2 ]"
# the prestressed pair (key st1.05): inflated spheres, volume 4 pi 1.05^3 / 3
v=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next } { print $h["volume"]; exit }' "$T/pout/tsv/duo_ca0.3_om0_hinf_dy1_x3_p6_st1.05.tsv")
near "$v" "$(awk 'BEGIN { printf "%.12g", 4 * atan2(0, -1) * 1.05 ^ 3 / 3 }')" 1e-9
report $? "pair: the key st1.05 inflates both capsules by 5 % (their initial volume)"

# a column of the row CASE of a table, by the header's name
col() { awk -F'\t' -v k="$3" -v c="$2" 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next } $1 == c { print $h[k] }' "$1"; }
# the two bodies' centres from shcap-moments' table: r_x, r_y at the end, and r_y where
# r_x first reaches X (linear between outputs)
mtsv=$T/pout/tsv/duo_ca0.3_om0_hinf_dy1_x3_p6.tsv
awk -F'\t' -v X=3 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
	$h["body"] == 1 { n++; t[n] = $h["t"]; x1[n] = $h["centroid_x"]; y1[n] = $h["centroid_y"] }
	$h["body"] == 2 { m++; x2[m] = $h["centroid_x"]; y2[m] = $h["centroid_y"] }
	END {
		for (i = 2; i <= n; i++) if (x2[i] - x1[i] >= X) break
		a = x2[i - 1] - x1[i - 1]; b = x2[i] - x1[i]; f = (X - a) / (b - a)
		ts = t[i - 1] + f * (t[i] - t[i - 1]); ry = (y2[i - 1] - y1[i - 1]) + (ts - t[i - 1]) / (t[i] - t[i - 1]) * ((y2[i] - y1[i]) - (y2[i - 1] - y1[i - 1]))
		printf "%.10g %.10g %.10g\n", y2[n] - y1[n], ry, ry - (y2[1] - y1[1])
	}' "$mtsv" > centres.txt
read -r want_end want_sym want_shift < centres.txt
c=duo_ca0.3_om0_hinf_dy1_x3_p6
near "$(col "$st" $c dy_end)" "$want_end" 1e-6
report $? "pair: r_y at the end is centroid_y(2) - centroid_y(1) of shcap-moments"
near "$(col "$st" $c dy_sym)" "$want_sym" 1e-6
report $? "pair: r_y at r_x = +X is the centres' offset there (interpolated)"
near "$(col "$st" $c shift)" "$want_shift" 1e-6
report $? "pair: the shift is that offset less the initial one"
awk -v s="$want_shift" 'BEGIN { exit !(s > 0.05) }'
report $? "pair: two deformable capsules (Ca 0.3) come out of the pass further apart (shift $want_shift > 0.05)"

# near the wall: the lone capsule's own displacement at t*
c=duo_ca0.3_om0_h3_dy1_x3_p6
ts=$(col "$st" $c t_star)
lone=$(awk -F'\t' -v ts="$ts" 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
	{ n++; t[n] = $h["t"]; y[n] = $h["centroid_y"] }
	END { for (i = 2; i <= n; i++) if (t[i] >= ts) break
	      printf "%.10g\n", y[i - 1] + (ts - t[i - 1]) / (t[i] - t[i - 1]) * (y[i] - y[i - 1]) - y[1] }' \
	"$T/pout/tsv/one_ca0.3_om0_h2.5_p6_te10.tsv")
near "$(col "$st" $c lone1)" "$lone" 1e-6
report $? "pair: the lone capsule's displacement at t* is its centre's (from its shcap-moments table)"
near "$(col "$st" $c net1)" "$(awk -v a="$(col "$st" $c dy1)" -v b="$lone" 'BEGIN { printf "%.10g", a - b }')" 2e-6
report $? "pair: the pair's share of body 1's displacement is its own less the lone capsule's"

# oscillating: the drift per period is shcap-lag's
c=duo_ca0.3_om1_hinf_dy1.5_x3_p6_n2
"$lag" -q --skip-periods 1 "$T/pout/mom/$c.h5" > lag.tsv 2>log
want=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next } NR == 2 { print $h["pair_drift_y"] }' lag.tsv)
near "$(col "$os" $c drift_y)" "$want" 1e-6
report $? "pair: the oscillating drift of r_y per period is shcap-lag's pair_drift_y ($want)"
check "pair: its error bar is there (--estimate)" sh -c "awk -v e='$(col "$os" $c drift_err)' 'BEGIN { exit !(e > 0 && e < 0.1) }'"

# the report: its tables' rows
sh "$S/pair/report.sh" "$T/pres" "p = 6" 6 12 > report.md 2>log
report $? "pair: report.sh writes the report"
check "pair: the report has the steady rows (unbounded and H = 3)" \
	sh -c "grep -q '^| 0.3 | 1 | unbounded | 1 | ' report.md && grep -q '^| 0.3 | 1 | H = 3 | 1 | ' report.md && grep -q '^| 0.3 | 1.05 | unbounded | 1 | ' report.md"
check "pair: the report has the oscillating row and its threshold line" \
	sh -c "grep -q '^| 0.3 | 1 | unbounded | 1.5 | 1 | 1.5 | ' report.md && grep -q '^- Ca 0.3, unbounded, Δy₀ = 1.5, inflation 1: ' report.md"
check "pair: the cost table has a CPU time for each of the six runs" \
	sh -c "[ \$(awk -F'\t' 'NR > 1 && \$6 > 0' '$T/pres/cost.tsv' | wc -l) -eq 6 ] && grep -q '^6 runs, ' report.md"

# ---- the suspension study ----
# a single capsule's table made for the test: U_lat = 0.01 (2/h)^2, dN = 0.5 (2/h)
printf 'case\tca\tomega\theight\twall\tp\ttol\tmethod\td_hat_peak\tphase_lag\tu_lat_mean\tdN_mean\n' > single.tsv
for h in 3 1.5 2; do
	awk -v h=$h 'BEGIN { printf "x\t0.15\t1.6667\t%s\t1\t6\t1e-4\timex4\t0\t0\t%.17g\t%.17g\n", h, 0.01 * (2 / h) ^ 2, 0.5 * 2 / h }' >> single.tsv
done
sc=sus_bodies3_seed1_ca0.15_om1.6667_p6_n2
if $MAKE -s -C "$S/suspension" $TOOLS OUT="$T/sout" RESULTS="$T/sres" SINGLE="$T/single.tsv" CASES="$sc" runs tables \
	>make.out 2>&1; then ok "suspension: make runs tables on three capsules at p = 6"
else nok "suspension: make runs tables on three capsules at p = 6" "$(tail -n 20 make.out)"; fi
bt=$T/sres/bodies.tsv
"$lag" -q --skip-periods 1 "$T/sout/mom/$sc.h5" > slag.tsv 2>log
good=0
for b in 1 2 3; do
	row=$(awk -F'\t' -v b=$b '$4 == b' "$bt")
	u=$(echo "$row" | cut -f 6) h0=$(echo "$row" | cut -f 5) us=$(echo "$row" | cut -f 8) r=$(echo "$row" | cut -f 9)
	want=$(awk -F'\t' -v b=$b 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next } $1 == b { print $h["u_lat_mean"] }' slag.tsv)
	near "$u" "$want" 1e-8 || { good=1; cp log log.$b; }
	awk -v us="$us" -v h="$h0" -v u="$u" -v r="$r" 'BEGIN { w = 0.01 * (2 / h) ^ 2
		exit !((us - w) ^ 2 <= (2e-5 * w) ^ 2 && (r - u / w) ^ 2 <= (1e-3 * u / w) ^ 2) }' || good=1
done
report $good "suspension: each body's lift is shcap-lag's, the single capsule's the power law at h0, their ratio"
sd0=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) h[$i] = i; next }
	$h["t"] == 0 { n++; s += $h["centroid_y"]; q += $h["centroid_y"] ^ 2 }
	END { printf "%.10g", sqrt((q - s * s / n) / (n - 1)) }' "$T/sout/tsv/$sc.tsv")
near "$(col "$T/sres/cases.tsv" $sc sd0)" "$sd0" 1e-4
report $? "suspension: the spread of the heights at t = 0 is that of the starting heights ($sd0)"
check "suspension: the series table has one line per output" \
	sh -c "[ \$(wc -l < '$T/sres/series/$sc.tsv') -eq \$(awk -F'\t' 'NR > 1 && \$2 == 1' '$T/sout/tsv/$sc.tsv' | wc -l | awk '{ print \$1 + 1 }') ]"
sh "$S/suspension/report.sh" "$T/sres" "p = 6" > sreport.md 2>log
report $? "suspension: report.sh writes the report"
check "suspension: the report has the case's rows in its three tables" \
	sh -c "[ \$(grep -c '^| 3 | 1 | ' sreport.md) -eq 3 ] && grep -q '^| $sc | ' sreport.md"

# the figures, where gnuplot is there
if command -v gnuplot >/dev/null 2>&1; then
	$MAKE -s -C "$S/pair" $TOOLS OUT="$T/pout" RESULTS="$T/pres" X=3 DYS=1 NPER=2 P=6 CASES="$pcases" CAS=0.3 HS="inf 3" CAS_OSC=0.3 DYS_OSC=1.5 HS_OSC="inf 3" figures >make.out 2>&1 &&
	$MAKE -s -C "$S/suspension" $TOOLS OUT="$T/sout" RESULTS="$T/sres" SINGLE="$T/single.tsv" CASES="$sc" figures >>make.out 2>&1 &&
	[ -s "$T/pres/pass-trajectories.png" ] && [ -s "$T/pres/drift-amplitude.png" ] && [ -s "$T/sres/lift-height.png" ] &&
	[ -s "$T/sres/spread-time.png" ]
	rc=$?; [ $rc -eq 0 ] || cp make.out log
	report $rc "the figures of both studies are drawn"
else
	skip "no gnuplot: the figures"
fi

echo "1..$n"
[ "$failed" -eq 0 ]
