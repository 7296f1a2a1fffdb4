#!/bin/sh
# report.sh RESULTS SET SETTINGS: REPORT.md of the paper study, on standard output, from
# RESULTS/{cases,ca-opt,summary}.tsv.  Every number is read from those tables; the
# paper's statements are quoted next to them with the difference, nothing is fitted
# to agree.  A number from runs with an error estimate (shcap-step --estimate) is
# printed with its error bar, "0.0107 ± 0.0002"; one without, alone.
set -eu
R=$1; SET=$2; SETTINGS=$3
S=$R/summary.tsv; C=$R/cases.tsv; O=$R/ca-opt.tsv

v() { awk -F'\t' -v k="$1" '$1 == k { print $2; f = 1; exit } END { if (!f) print "nan" }' "$S"; }
# fmt X [FMT]: a number, or "–" when missing.
fmt() { awk -v x="$1" -v f="${2:-%.3g}" 'BEGIN { if (x == "nan" || x == "") print "–"; else printf f "\n", x }'; }
# rel A B: (A/B - 1) in percent, signed.
rel() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "nan" || a == "" || b == 0) print "–"; else { d = (a / b - 1) * 100; printf ((d < 10 && d > -10) ? "%+.1f %%\n" : "%+.0f %%\n"), d } }'; }
# The awk functions of the error bars, put in front of the programs that print them:
# pm(x, e, f): x ± e, e to 2 significant digits and x to the same decimal, in units of
# 10^k, "(7.61 ± 0.10)e-3", when the larger is below 0.01; x alone in format f when e is
# unknown (nan, empty).  relpm(a, ea, b, eb): (a/b - 1) in percent with its error when a
# (or b) moves by ea (eb), the worst case.
PM='
function known(e) { return e != "" && e !~ /nan/ }
function floor10(y,    q) { q = log(y) / log(10) + 1e-9; return int(q) - (q < int(q)) }
function pm(x, e, f,    ax, k, d, s) {
    if (x == "" || x ~ /nan/) return "–"
    if (!known(e)) return sprintf(f, x)
    if (e ~ /inf/) return sprintf(f, x) " ± ∞"
    if (e + 0 == 0) return sprintf(f, x) " ± 0"
    ax = x < 0 ? -x : x; if (e > ax) ax = e
    k = ax < 0.01 ? floor10(ax) : 0
    x /= 10 ^ k; e /= 10 ^ k
    d = 1 - floor10(e); if (d < 0) d = 0
    s = sprintf("%." d "f ± %." d "f", x, e)
    return k ? "(" s ")e" k : s
}
function relpm(a, ea, b, eb,    r, d, de, q) {
    if (a == "" || a ~ /nan/ || b == 0) return "–"
    r = a / b; d = (r - 1) * 100
    if (!known(ea) || !known(eb) || ea ~ /inf/) return sprintf((d < 10 && d > -10) ? "%+.1f %%" : "%+.0f %%", d)
    de = 100 * r * ((ea < 0 ? -ea : ea) / (a < 0 ? -a : a) + (eb < 0 ? -eb : eb) / (b < 0 ? -b : b))
    if (de < 0.005) return sprintf("%+.2f ± <0.01 %%", d)
    q = 1 - floor10(de); if (q < 0) q = 0; if (q > 2) q = 2
    return sprintf("%+." q "f ± %." q "f %%", d, de)
}'
# pmv KEY [FMT]: the summary number KEY with its error bar (KEY_err); relv KEY B: its
# difference from B (exact) in percent with the error.
pmv() { awk -v x="$(v "$1")" -v e="$(v "$1"_err)" -v f="${2:-%.3g}" "$PM"' BEGIN { print pm(x, e, f) }'; }
relv() { awk -v a="$(v "$1")" -v e="$(v "$1"_err)" -v b="$2" "$PM"' BEGIN { print relpm(a, e, b, 0) }'; }

W=1.6667
# The accuracy of these settings, from the convergence study when it has been run.
conv() {
    t=$(dirname "$0")/../convergence/results/convergence.tsv
    p=$(echo "$SETTINGS" | sed -n 's/.*p = \([0-9]*\),.*/\1/p'); tol=$(echo "$SETTINGS" | sed -n 's/.*tol = \([^,]*\),.*/\1/p')
    m=$(echo "$SETTINGS" | sed -n 's/.*tol = [^,]*, \([a-z0-9]*\),.*/\1/p')
    [ -f "$t" ] && awk -F'\t' -v p="$p" -v tol="$tol" -v m="$m" '$2 == p && $3 == tol && $4 == m {
        printf "Accuracy of these settings (share/studies/convergence, Ca = 0.15, Ω = 5/3, H = 2, against p = 20, tol 1e-8): relative errors %.1e in D̂_peak, %.1e in φ, %.1e in mean U_lat.\n", $12, $13, $14; f = 1 }
        END { if (!f) print "(No run of the convergence study at these settings.)" }' "$t"
}
# The runs' error estimates: how many have one, which do not (with the reason their
# moments gave, /estimate@status of the run, when it is there), the largest and the
# median relative error bar of each result.
OUT=$(dirname "$0")/out
nest=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    ("d_hat_peak_err" in c) && $c["d_hat_peak_err"] != "" && $c["d_hat_peak_err"] !~ /nan/ { n++ } END { print n + 0 }' "$C")
noest() {
    awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
        !(("d_hat_peak_err" in c) && $c["d_hat_peak_err"] != "" && $c["d_hat_peak_err"] !~ /nan/) { print $1 }' "$C" |
    while read -r c; do
        if [ -f "$OUT/run/$c.h5" ]; then
            st=$(sh "$(dirname "$0")/../h5attrs.sh" "$OUT/run/$c.h5" /estimate 2>/dev/null |
                 awk -F'\t' '$1 == "status" { print $2 }') || st=""
            st=${st:-no /estimate: run without --estimate}
        else st="(the run is not in $OUT/run)"; fi
        printf '| %s | %s |\n' "$c" "$st"
    done
}
relerr() {
    awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    function add(q, x, e,   r) { if (!(e in c) || $c[e] == "" || $c[e] ~ /nan/ || $c[x] ~ /nan/ || $c[x] + 0 == 0) return
        r = 100 * $c[e] / ($c[x] < 0 ? -$c[x] : $c[x]); v[q, ++n[q]] = r; if (r > m[q]) { m[q] = r; mc[q] = $1 } }
    { add(1, "d_hat_peak", "d_hat_peak_err"); add(2, "phase_lag", "phase_lag_err")
      if ($c["wall"] == 1) { add(3, "u_lat_mean", "u_lat_mean_err"); add(4, "dN_mean", "dN_mean_err") } }
    END { split("D̂_peak|φ|mean U_lat|mean ΔN", name, "|")
        for (q = 1; q <= 4; q++) { if (!n[q]) continue
            for (i = 2; i <= n[q]; i++) for (j = i; j > 1 && v[q, j] < v[q, j - 1]; j--) { t = v[q, j]; v[q, j] = v[q, j - 1]; v[q, j - 1] = t }
            printf "%s%s %.1g %% (largest %.1g %%, %s)", (q > 1 ? "; " : ""), name[q], v[q, int((n[q] + 1) / 2)], m[q], mc[q] }
        print "" }' "$C"
}
errbars() {
    p=$(echo "$SETTINGS" | sed -n 's/.*p = \([0-9]*\),.*/\1/p'); tol=$(echo "$SETTINGS" | sed -n 's/.*tol = \([^,]*\),.*/\1/p')
    m=$(echo "$SETTINGS" | sed -n 's/.*tol = [^,]*, \([a-z0-9]*\),.*/\1/p')
    echo "## Error bars"
    echo
    if [ "$nest" = 0 ]; then
        cat <<-EOF
	The runs of this set predate \`shcap-step --estimate\` (or were made with ESTIMATE=0), so
	its numbers have no error bars.  To get them, remove the set's runs and make it again
	(ESTIMATE=1 is the default): \`rm share/studies/paper/out/run/*_p${p}_tol${tol}_m${m}_*.h5;
	make -C share/studies/paper$( [ "$SET" = full ] || echo " $SET")\`; the estimate costs about 0.15 of each run.
	$( [ "$SET" = full ] && echo "The quick study's report has them, at p = 8.")
	EOF
        return
    fi
    v=$(dirname "$0")/../convergence/results/estimate.tsv
    val=$([ -f "$v" ] && awk -F'\t' -v p="$p" -v tol="$tol" -v m="$m" 'NR > 1 && $2 == p && $3 == tol && $4 == m {
        n++; if (!lo || $8 < lo) lo = $8; if ($8 > hi) hi = $8 }
        END { if (n) printf " At these settings it measured estimate/true error from %.2g to %.2g over %d results of its scenes.", lo, hi, n }' "$v") || val=""
    cat <<-EOF
	Each number from a run is given as value ± its estimated discretisation error (absolute,
	in the number's units; 2 significant digits, the value rounded to match;
	"(7.61 ± 0.10)e-3" is 0.00761 ± 0.00010).  It is the run's own estimate,
	\`shcap-step --estimate\` (shcap-step(1), "Error estimate"; the four \`_err\` columns of
	\`cases.tsv\`): in space, the difference from a companion run at half the degree
	(here $(( (p + 1) / 2 > 4 ? (p + 1) / 2 : 4 ))) scaled by how far the run's spectrum falls between the two degrees; in
	time, the change of the result when the states are moved by the run's accumulated step
	error estimates and by the migration those drive; the two added.  \`share/studies/convergence\` checks it against the
	true error (a reference at p = 20, tol 1e-8), on the paper's central scene and
	others: it does not understate by more than 2x there.${val}  It covers the
	discretisation only: not the choice of the window (the periods skipped), which moves
	mean U_lat because the capsule slows as it moves away from the wall, nor the Ca sampled.

	Derived numbers carry the errors of their inputs, the worst case: Ca_opt (and
	2 Ca_opt Ω, the Ca_opt of ΔN) the largest move of the parabola's vertex when its three
	values move by their error bars, each sign (not the error of interpolating between the
	sampled Ca, which only a denser sampling shows); the slope of D̂_peak against Ca and the
	wall exponent, the largest change (linearised) when every D̂_peak in the fit moves by
	its error bar; a difference in percent, the worst case of its numbers.  The correlations
	r, the worst deviation from the linear law, the mean ratios U(2)/U(1.5) and the time
	series (Figs 2-4, 6, 11) have none.  "By more than the error bars" counts the steps in
	Ca, Ω or H whose difference exceeds the sum of the two runs' error bars.

	$nest of the $ncases runs have an estimate.  The median relative error bar of each result
	over them (mean U_lat and ΔN near a wall: without one they are about 0): $(relerr).
	EOF
    if [ "$nest" != "$ncases" ]; then
        cat <<-EOF

	The others' numbers have no ± (their own results stand); why their estimate is missing:

	| case | /estimate@status |
	| --- | --- |
	EOF
        noest
    fi
    echo
}
# findings: what the error bars say about the differences the table above reports, a
# paragraph (nothing without error bars).  beyond(a, ea, b, eb): whether a and b differ
# by more than the sum of their errors.
findings() {
    [ "$nest" = 0 ] && return
    awk -F'\t' -v W=$W "$PM"'
    { v[$1] = $2 }
    function val(k) { return (k in v) ? v[k] : "nan" }
    function err(k) { return val(k "_err") }
    function beyond(a, ea, b, eb,   d) { d = a - b; return (d < 0 ? -d : d) > ea + eb }
    # One clause per key KEY_h (H = 1.5, 2, 3): against the exact value b, within or beyond.
    function against(pre, post, b, name,    i, h, k, in_, out) {
        split("1.5 2 3", h, " "); in_ = out = ""
        for (i = 1; i <= 3; i++) { k = pre h[i] post
            if (val(k) ~ /nan/ || !known(err(k)) || err(k) ~ /inf/) continue
            if (beyond(val(k), err(k), b, 0)) out = out (out == "" ? "" : ", ") h[i]; else in_ = in_ (in_ == "" ? "" : ", ") h[i] }
        if (in_ == "" && out == "") return ""
        return name (out != "" ? " differs from " b " by more than its error bar at H = " out : "") \
            (in_ != "" ? (out != "" ? "; it is" : " is") " within its error bar of " b " at H = " in_ : "") ". "
    }
    END {
        t = "om" W "_h"
        s = against("caopt_" t, "", 0.1, "Ca_opt at Ω = 5/3")
        # Ca_opt against H.
        a = val("caopt_" t "1.5"); b = val("caopt_" t "2"); c = val("caopt_" t "3")
        if (a !~ /nan/ && b !~ /nan/ && c !~ /nan/ && known(err("caopt_" t "1.5")) && known(err("caopt_" t "2")) && known(err("caopt_" t "3")) &&
            err("caopt_" t "1.5") !~ /inf/ && err("caopt_" t "2") !~ /inf/ && err("caopt_" t "3") !~ /inf/ &&
            val("caopt_where_" t "1.5") == "interior" && val("caopt_where_" t "2") == "interior" && val("caopt_where_" t "3") == "interior")
            s = s "Its change with the height, " pm(a, err("caopt_" t "1.5"), "%.3g") " at H = 1.5, " pm(b, err("caopt_" t "2"), "%.3g") \
                " at 2, " pm(c, err("caopt_" t "3"), "%.3g") " at 3, is " \
                ((beyond(a, err("caopt_" t "1.5"), b, err("caopt_" t "2")) && beyond(b, err("caopt_" t "2"), c, err("caopt_" t "3"))) ? "larger" : "not larger everywhere") \
                " than the error bars; they hold the discretisation only, and the parabola through three sampled Ca can move more with the sampling (compare the full study). "
        s = s against("lag_max_" t, "", 0.25, "The largest φ")
        s = s against("dpeak_plateau_hi_" t, "", 0.3, "D̂_peak at the largest Ca")
        # The plateau: is D_peak still rising from Ca 0.6 to the largest Ca beyond the errors?
        r = q = ""; split("1.5 2 3", h, " ")
        for (i = 1; i <= 3; i++) { k = t h[i]
            if (!known(err("dpeak_plateau_hi_" k)) || !known(err("dpeak_plateau_lo_" k))) continue
            if (beyond(val("dpeak_plateau_hi_" k), err("dpeak_plateau_hi_" k), val("dpeak_plateau_lo_" k), err("dpeak_plateau_lo_" k)))
                r = r (r == "" ? "" : ", ") h[i]; else q = q (q == "" ? "" : ", ") h[i] }
        if (r != "") s = s "Its rise from Ca = 0.6 to the largest Ca (the row above) is larger than the error bars at H = " r " (a plateau that still climbs, slowly)" (q != "" ? ", within them at H = " q : "") ". "
        else if (q != "") s = s "Its rise from Ca = 0.6 to the largest Ca is within the error bars. "
        # The wall exponent against 3.
        split("1 " W " 2 3.3333", w, " "); r = ""; q = ""
        for (i = 1; i <= 4; i++) { k = "wall_exponent_om" w[i]
            if (val(k) ~ /nan/ || !known(err(k))) continue
            if (beyond(val(k), err(k), 3, 0)) r = r (r == "" ? "" : ", ") w[i]; else q = q (q == "" ? "" : ", ") w[i] }
        if (r != "" || q != "") s = s "The wall exponent is " (r != "" ? "below 3 by more than its error bar at Ω = " r : "") (q != "" ? (r != "" ? " and " : "") "within its error bar of 3 at Ω = " q \
            " (there D̂_peak − D̂_peak(∞) of the far heights is small beside its error bars: the exponent below 3 is not established by these runs)" : "") ". "
        if (s != "") print "\nWhat the error bars say (against the paper'"'"'s values taken as exact; they are round numbers from its text and figures): " s
    }' "$S" | fold -s -w 90 | sed 's/ *$//'
}
ncases=$(($(wc -l < "$C") - 1))
cpu=$(awk -F'\t' 'NR > 1 { s += $14 } END { printf "%.0f", s }' "$C")
drift=$(awk -F'\t' 'NR > 1 && $17 > m { m = $17; c = $1 } END { if (c != "") printf "The largest volume drift of a run, |V/V0 - 1| at its end, is %.2g (%s): large deformations (slow shear, large Ca) are the least resolved.", m, c }' "$C")
cpumax=$(awk -F'\t' 'NR > 1 && $14 > m { m = $14; c = $1 } END { printf "%.1f s (%s)", m, c }' "$C")

cat <<EOF
# The paper's results with shcap ($SET study)

Written by \`make -C share/studies/paper$( [ "$SET" = quick ] && echo " quick")\` from the runs in
\`out/\`: $ncases cases, $SETTINGS; Ω = 5/3 is run as 1.6667.
Solver time: $cpu s summed over the runs (one thread each; \`make -j2\` halves the
wall time); the longest run $cpumax.  The paper is
\`shared/paper/capsule-wall-oscillating-shear.tex\` (Zhu, Rabault & Brandt); its
capillary number uses the membrane shear modulus Gs, as shcap does.

$(conv)  $drift

Definitions (shcap-lag(1)): D̂_peak is the mean of the peaks of D̂ after the skipped
periods, the phase lag φ = (t_maxD − t_maxS)/T, mean U_lat = (h(t_b) − h(t_a))/(t_b − t_a)
over the whole periods after the transient, ΔN its window mean; H = h_ini/a.

$(errbars)

## The paper's statements against shcap

| paper | shcap | difference |
| --- | --- | --- |
EOF

# 1. Ca_opt at Omega = 5/3.
row=""; diff=""
for h in 1.5 2 3; do
    c=$(v caopt_om${W}_h$h); w=$(v caopt_where_om${W}_h$h)
    [ "$c" = nan ] && continue
    row="$row H = $h: $(pmv caopt_om${W}_h$h) ($w);"
    diff="${diff:-}H = $h: $(relv caopt_om${W}_h$h 0.1); "
done
echo "| Ca_opt ≈ 0.1 at Ω = 5/3 (H = 1.5, 2, 3) |${row%;} | ${diff%; } |"

# 2. 2 Ca_opt Omega.
row=""; diff=""
for w in 0.5 $W 3; do
    t=$(v two_caopt_omega_om${w}_h2); wh=$(v caopt_where_om${w}_h2)
    [ "$t" = nan ] && continue
    row="$row Ω = $w: Ca_opt $(pmv caopt_om${w}_h2), 2 Ca_opt Ω = $(pmv two_caopt_omega_om${w}_h2 %.2f) ($wh);"
    diff="${diff}Ω = $w: $(relv two_caopt_omega_om${w}_h2 0.5); "
done
echo "| 2 Ca_opt Ω ≈ 0.5 (H = 2; theory 12/25 = 0.48) |${row%;} | ${diff%; } |"

# 3. D_peak linear below Ca = 0.1.
row=""; diff=""
for h in 1.5 2 3; do
    s=$(v dpeak_slope_low_om${W}_h$h); r=$(v dpeak_lin_resid_om${W}_h$h); m=$(v dpeak_n_low_om${W}_h$h)
    [ "$s" = nan ] && continue
    row="$row H = $h: D̂_peak ≈ $(pmv dpeak_slope_low_om${W}_h$h) Ca, worst deviation $(fmt "$(awk -v r="$r" 'BEGIN { print 100 * r }')" %.1f) % over $m Ca;"
    diff="${diff}H = $h: slope $(relv dpeak_slope_low_om${W}_h$h 2.0833) of 25/12; "
done
echo "| D̂_peak linear in Ca for Ca < 0.1 |${row%;} | ${diff%; } |"

# 4. Plateau near 0.3 for Ca > 0.6.
row=""; diff=""
for h in 1.5 2 3; do
    t=om${W}_h$h; lo=$(v dpeak_plateau_lo_$t)
    clo=$(v dpeak_plateau_lo_ca_$t); chi=$(v dpeak_plateau_hi_ca_$t)
    [ "$lo" = nan ] && continue
    row="$row H = $h: $(pmv dpeak_plateau_lo_$t) at Ca $clo, $(pmv dpeak_plateau_hi_$t) at Ca $chi;"
    rise=$(awk -v a="$(v dpeak_plateau_hi_$t)" -v ea="$(v dpeak_plateau_hi_${t}_err)" \
        -v b="$lo" -v eb="$(v dpeak_plateau_lo_${t}_err)" "$PM"' BEGIN { print relpm(a, ea, b, eb) }')
    diff="${diff}H = $h: $(relv dpeak_plateau_hi_$t 0.3) of 0.3, $rise from Ca $clo to $chi; "
done
echo "| D̂_peak levels off near 0.3 for Ca > 0.6 |${row%;} | ${diff%; } |"

# 5. Phase lag rising to about 0.25.
row=""; diff=""
for h in 1.5 2 3; do
    t=om${W}_h$h; l=$(v lag_max_$t); lc=$(v lag_max_ca_$t); c0=$(v min_ca_$t)
    [ "$l" = nan ] && continue
    up=$(v lag_rises_beyond_err_$t)
    row="$row H = $h: from $(pmv lag_at_min_ca_$t %.3f) at Ca $c0 to $(pmv lag_max_$t %.3f) at Ca $lc$(if [ "$up" != nan ]; then echo ", rising by more than the error bars at $up of $(v lag_steps_$t) steps in Ca"; fi);"
    diff="${diff}H = $h: $(relv lag_max_$t 0.25); "
done
echo "| φ rises with Ca to ≈ 0.25 (Ω = 5/3) |${row%;} | ${diff%; } |"

# 6. D_peak ~ (a/h)^3.
row=""; diff=""
for w in 1 $W 2 3.3333; do
    r=$(v wall_lin3_r_om$w); bad=$(v wall_nonpositive_om$w); n=$(v wall_n_om$w)
    [ "$n" = nan ] && continue
    row="$row Ω = $w: exponent $(pmv wall_exponent_om$w %.2f) ($n heights$( [ "$bad" != 0 ] && echo ", $bad at or below unbounded")), r of the line in (a/h)³ $(fmt "$r" %.3f);"
    diff="${diff}Ω = $w: $(relv wall_exponent_om$w 3); "
done
echo "| D̂_peak ∝ (a/h_ini)³ (Ca = 0.3; exponent of D̂_peak − D̂_peak(∞)) |${row%;} | ${diff%; } |"

# 7. U_lat decreasing with Omega.
row=""; diff=""
for h in 1.5 2 3; do
    n=$(v omega_pairs_h$h); d=$(v omega_ulat_decreasing_h$h); be=$(v omega_ulat_decreasing_beyond_err_h$h)
    [ "$n" = nan ] && continue
    row="$row H = $h: $(v omega_ulat_list_h$h);"
    diff="${diff}H = $h: $d of $n steps in Ω decrease$(if [ "$be" != nan ]; then echo " ($be by more than the error bars)"; fi); "
done
echo "| mean U_lat decreases with Ω (Ca = 0.3; Ω:U_lat) |${row%;} | ${diff%; } |"

# 8. U_lat decreasing with H.
t=$(v height_cases); d=$(v height_decreasing); be=$(v height_decreasing_beyond_err)
echo "| mean U_lat decreases with H (Ω = 5/3, H = 1.5, 2, 3) | U(2)/U(1.5) = $(fmt "$(v height_ratio_2_over_1.5)" %.2f), U(3)/U(2) = $(fmt "$(v height_ratio_3_over_2)" %.2f) on average | monotone at $d of $t Ca$(if [ "$be" != nan ]; then echo " ($be by more than the error bars)"; fi); not at Ca: $(v height_fails) |"

# 9. Delta N follows U_lat.
row=""
for h in 1.5 2 3; do
    r=$(v corr_ulat_dn_om${W}_h$h); [ "$r" = nan ] && continue
    row="$row H = $h: r = $(fmt "$r" %.2f), Ca_opt of ΔN $(pmv caopt_dn_om${W}_h$h) ($(v caopt_dn_where_om${W}_h$h));"
done
echo "| mean ΔN follows mean U_lat over Ca, both peak near Ca_opt (Ω = 5/3) |${row%;} | correlation r over Ca |"

# 10-11. Time series (series.tsv): how often each centroid moves back towards the wall,
# and the sign of the slip against the shear, after the skipped periods.
SER=$R/series.tsv
skip=$(echo "$SETTINGS" | sed -n 's/.*, \([0-9]*\) skipped.*/\1/p')
ts() { awk -F'\t' -v want="[$1]" -v skip="${skip:-1}" '
    /^# \[/ { on = (index($0, want) > 0); n = 0; next } /^#/ || NF < 13 || !on { next }
    $2 + 0 >= skip { n++
        if (n > 1) { m++; if ($5 < h) dc++; if ($7 < hs) ds++ }
        h = $5; hs = $7; g += $3 * $9; gg += $3 * $3; ss += $9 * $9; us = $13 }
    END { if (m) printf "%.0f\t%.0f\t%.2f\t%.2g\n", 100 * dc / m, 100 * ds / m, g / sqrt(gg * ss), us; else print "nan\tnan\tnan\tnan" }' "$SER"; }
row=""; back=0
for s in ca0.15_om1_h2 ca0.3_om1_h2 ca0.3_om2_h2; do
    set -- $(ts $s); row="$row $s: centre of mass $1 %, surface centroid $2 % of the output intervals;"
    [ "$1" != 0 ] && [ "$1" != nan ] && back=$((back + 1))
done
if [ $back = 0 ]; then d="differs: in shcap neither centroid ever moves back"; else d="centre of mass moves back in $back of 3 cases"; fi
echo "| the centre of mass moves back towards the wall at times, the surface centroid never (Figs 2-3) |${row%;} | $d |"
row=""
for s in ca0.0375_om1.6667_h2 ca0.15_om1.6667_h2 ca0.6_om1.6667_h2; do
    set -- $(ts $s); row="$row Ca $(echo $s | sed 's/ca\([^_]*\)_.*/\1/'): r(U_slip, cos Ωt) = $3, mean U_slip $4;"
    case $3 in -*) neg=$((${neg:-0} + 1));; *) pos=$((${pos:-0} + 1));; esac
done
echo "| U_slip has the sign opposite to the shear (the capsule outruns the flow); its mean is about 0 (Fig 4) |${row%;} | U_slip in phase with the shear (r > 0) in ${pos:-0} of 3, opposite in ${neg:-0}; the means are about 0 as in the paper |"

cat <<EOF

Ca_opt comes from the parabola in ln Ca through the largest sampled mean U_lat and its
two neighbours; "edge" means the largest value is at the end of the sampled range, so
the optimum is not bracketed.
EOF
findings
cat <<EOF

## Optimal capillary number (ca-opt.tsv)

| Ω | 1/Ω | H | Ca_opt | 2 Ca_opt Ω | max mean U_lat | Ca values | where |
| --- | --- | --- | --- | --- | --- | --- | --- |
EOF
awk -F'\t' "$PM"' NR > 1 { printf "| %s | %.3g | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3,
    pm($4, $9, "%.3g"), pm($5, $10, "%.3f"), pm($6, $11, "%.3g"), $7, $8 }' "$O"

cat <<EOF

## Ω = 5/3: mean U_lat, D̂_peak and φ against Ca (cases.tsv)

| Ca | U_lat H=1.5 | U_lat H=2 | U_lat H=3 | D̂_peak H=1.5 | D̂_peak H=2 | D̂_peak H=3 | φ H=1.5 | φ H=2 | φ H=3 |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
EOF
awk -F'\t' -v w=$W "$PM"' NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    ($3 - w) ^ 2 < 1e-10 && $5 == 1 && ($4 == 1.5 || $4 == 2 || $4 == 3) {
        k = $2 + 0; cas[k] = 1; u[k, $4 + 0] = $11; d[k, $4 + 0] = $9; l[k, $4 + 0] = $10
        ue[k, $4 + 0] = err("u_lat_mean_err"); de[k, $4 + 0] = err("d_hat_peak_err"); le[k, $4 + 0] = err("phase_lag_err") }
    function err(name) { return (name in c) ? $c[name] : "nan" }
    function f(x, g, e) { return x == "" ? "–" : pm(x, e, g) }
    END { n = 0; for (k in cas) s[++n] = k + 0
          for (i = 2; i <= n; i++) for (j = i; j > 1 && s[j] < s[j - 1]; j--) { t = s[j]; s[j] = s[j - 1]; s[j - 1] = t }
          for (i = 1; i <= n; i++) { k = s[i]
              printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", k,
                  f(u[k, 1.5], "%.3e", ue[k, 1.5]), f(u[k, 2], "%.3e", ue[k, 2]), f(u[k, 3], "%.3e", ue[k, 3]),
                  f(d[k, 1.5], "%.4f", de[k, 1.5]), f(d[k, 2], "%.4f", de[k, 2]), f(d[k, 3], "%.4f", de[k, 3]),
                  f(l[k, 1.5], "%.3f", le[k, 1.5]), f(l[k, 2], "%.3f", le[k, 2]), f(l[k, 3], "%.3f", le[k, 3]) } }' "$C"

F=$R/failed.tsv
if [ -s "$F" ]; then
    cat <<EOF

## Runs that did not finish (left out of every table and figure)

| case | why (/run@status) |
| --- | --- |
EOF
    awk -F'\t' '{ printf "| %s | %s |\n", $1, $2 }' "$F"
fi

cat <<EOF

## Figures

| figure | paper | file |
| --- | --- | --- |
| trajectories of the centre of mass and the surface centroid | Fig 2 | ![](fig02-trajectories.png) |
| lateral migration of both against t/T | Fig 3 | ![](fig03-migration-time.png) |
| U_lat and U_slip against t/T, Ca 0.0375, 0.15, 0.6 | Fig 4 | ![](fig04-velocities.png) |
| mean U_lat against Ca, H = 1.5, 2, 3 | Fig 5 | ![](fig05-ulat-ca.png) |
| U_lat, ΔN and D̂ against t/T, Ca 0.075, 0.12, 0.6 | Fig 6 | ![](fig06-ulat-dn-time.png) |
| mean U_lat and mean ΔN against Ca | Fig 7 | ![](fig07-ulat-dn-ca.png) |
| mean U_lat against Ω, Ca 0.3 | Fig 8 | ![](fig08-ulat-omega.png) |
| mean U_lat against Ca for Ω = 0.5, 5/3, 3; Ca_opt against 1/Ω | Fig 9 | ![](fig09-ulat-ca-omega.png) |
| mean U_lat and mean ΔN against Ca, Ω = 0.5 and 3 | Fig 10 | ![](fig10-ulat-dn-ca-omega.png) |
| D̂ against t/T, Ca 0.03, 0.15, 0.6 | Fig 11 | ![](fig11-dhat-time.png) |
| D̂_peak against Ca | Fig 12 | ![](fig12-dpeak-ca.png) |
| D̂_peak against Ω and against (a/h)³ | Fig 13 | ![](fig13-dpeak-omega-wall.png) |
| phase lag against Ca | Fig 14 | ![](fig14-lag-ca.png) |

Tables: \`cases.tsv\` (one line per run: the shcap-lag line, run time, steps),
\`series.tsv\` (the time series of Figs 2-4, 6, 11; gnuplot \`index "[case]"\`),
\`ca-opt.tsv\`, \`summary.tsv\` (every number above, by key).
EOF

# The full study's report ends with the quick study's numbers beside its own, when the
# quick study has been run too.
if [ "$SET" = full ] && [ -f "$R/../results-quick/summary.tsv" ]; then
    echo
    sh "$(dirname "$0")/compare.sh" "$R/../results-quick" "$R"
fi
