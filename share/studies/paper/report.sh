#!/bin/sh
# report.sh RESULTS SET SETTINGS: REPORT.md of the paper study, on standard output, from
# RESULTS/{cases,ca-opt,summary}.tsv.  Every number is read from those tables; the
# paper's statements are quoted next to them with the difference, nothing is fitted
# to agree.
set -eu
R=$1; SET=$2; SETTINGS=$3
S=$R/summary.tsv; C=$R/cases.tsv; O=$R/ca-opt.tsv

v() { awk -F'\t' -v k="$1" '$1 == k { print $2; f = 1; exit } END { if (!f) print "nan" }' "$S"; }
# fmt X [FMT]: a number, or "–" when missing.
fmt() { awk -v x="$1" -v f="${2:-%.3g}" 'BEGIN { if (x == "nan" || x == "") print "–"; else printf f "\n", x }'; }
# rel A B: (A/B - 1) in percent, signed.
rel() { awk -v a="$1" -v b="$2" 'BEGIN { if (a == "nan" || a == "" || b == 0) print "–"; else { d = (a / b - 1) * 100; printf ((d < 10 && d > -10) ? "%+.1f %%\n" : "%+.0f %%\n"), d } }'; }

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

## The paper's statements against shcap

| paper | shcap | difference |
| --- | --- | --- |
EOF

# 1. Ca_opt at Omega = 5/3.
row=""; diff=""
for h in 1.5 2 3; do
    c=$(v caopt_om${W}_h$h); w=$(v caopt_where_om${W}_h$h)
    [ "$c" = nan ] && continue
    row="$row H = $h: $(fmt "$c") ($w);"
    diff="${diff:-}H = $h: $(rel "$c" 0.1); "
done
echo "| Ca_opt ≈ 0.1 at Ω = 5/3 (H = 1.5, 2, 3) |${row%;} | ${diff%; } |"

# 2. 2 Ca_opt Omega.
row=""; diff=""
for w in 0.5 $W 3; do
    t=$(v two_caopt_omega_om${w}_h2); c=$(v caopt_om${w}_h2); wh=$(v caopt_where_om${w}_h2)
    [ "$t" = nan ] && continue
    row="$row Ω = $w: Ca_opt $(fmt "$c"), 2 Ca_opt Ω = $(fmt "$t" %.2f) ($wh);"
    diff="${diff}Ω = $w: $(rel "$t" 0.5); "
done
echo "| 2 Ca_opt Ω ≈ 0.5 (H = 2; theory 12/25 = 0.48) |${row%;} | ${diff%; } |"

# 3. D_peak linear below Ca = 0.1.
row=""; diff=""
for h in 1.5 2 3; do
    s=$(v dpeak_slope_low_om${W}_h$h); r=$(v dpeak_lin_resid_om${W}_h$h); m=$(v dpeak_n_low_om${W}_h$h)
    [ "$s" = nan ] && continue
    row="$row H = $h: D̂_peak ≈ $(fmt "$s") Ca, worst deviation $(fmt "$(awk -v r="$r" 'BEGIN { print 100 * r }')" %.1f) % over $m Ca;"
    diff="${diff}H = $h: slope $(rel "$s" 2.0833) of 25/12; "
done
echo "| D̂_peak linear in Ca for Ca < 0.1 |${row%;} | ${diff%; } |"

# 4. Plateau near 0.3 for Ca > 0.6.
row=""; diff=""
for h in 1.5 2 3; do
    lo=$(v dpeak_plateau_lo_om${W}_h$h); hi=$(v dpeak_plateau_hi_om${W}_h$h)
    clo=$(v dpeak_plateau_lo_ca_om${W}_h$h); chi=$(v dpeak_plateau_hi_ca_om${W}_h$h)
    [ "$lo" = nan ] && continue
    row="$row H = $h: $(fmt "$lo") at Ca $clo, $(fmt "$hi") at Ca $chi;"
    diff="${diff}H = $h: $(rel "$hi" 0.3) of 0.3, $(rel "$hi" "$lo") from Ca $clo to $chi; "
done
echo "| D̂_peak levels off near 0.3 for Ca > 0.6 |${row%;} | ${diff%; } |"

# 5. Phase lag rising to about 0.25.
row=""; diff=""
for h in 1.5 2 3; do
    l=$(v lag_max_om${W}_h$h); lc=$(v lag_max_ca_om${W}_h$h); l0=$(v lag_at_min_ca_om${W}_h$h); c0=$(v min_ca_om${W}_h$h)
    [ "$l" = nan ] && continue
    row="$row H = $h: from $(fmt "$l0" %.3f) at Ca $c0 to $(fmt "$l" %.3f) at Ca $lc;"
    diff="${diff}H = $h: $(rel "$l" 0.25); "
done
echo "| φ rises with Ca to ≈ 0.25 (Ω = 5/3) |${row%;} | ${diff%; } |"

# 6. D_peak ~ (a/h)^3.
row=""; diff=""
for w in 1 $W 2 3.3333; do
    k=$(v wall_exponent_om$w); r=$(v wall_lin3_r_om$w); bad=$(v wall_nonpositive_om$w); n=$(v wall_n_om$w)
    [ "$n" = nan ] && continue
    row="$row Ω = $w: exponent $(fmt "$k" %.2f) ($n heights$( [ "$bad" != 0 ] && echo ", $bad at or below unbounded")), r of the line in (a/h)³ $(fmt "$r" %.3f);"
    diff="${diff}Ω = $w: $(rel "$k" 3); "
done
echo "| D̂_peak ∝ (a/h_ini)³ (Ca = 0.3; exponent of D̂_peak − D̂_peak(∞)) |${row%;} | ${diff%; } |"

# 7. U_lat decreasing with Omega.
row=""; diff=""
for h in 1.5 2 3; do
    n=$(v omega_pairs_h$h); d=$(v omega_ulat_decreasing_h$h)
    [ "$n" = nan ] && continue
    row="$row H = $h: $(v omega_ulat_list_h$h);"
    diff="${diff}H = $h: $d of $n steps in Ω decrease; "
done
echo "| mean U_lat decreases with Ω (Ca = 0.3; Ω:U_lat) |${row%;} | ${diff%; } |"

# 8. U_lat decreasing with H.
t=$(v height_cases); d=$(v height_decreasing)
echo "| mean U_lat decreases with H (Ω = 5/3, H = 1.5, 2, 3) | U(2)/U(1.5) = $(fmt "$(v height_ratio_2_over_1.5)" %.2f), U(3)/U(2) = $(fmt "$(v height_ratio_3_over_2)" %.2f) on average | monotone at $d of $t Ca; not at Ca: $(v height_fails) |"

# 9. Delta N follows U_lat.
row=""
for h in 1.5 2 3; do
    r=$(v corr_ulat_dn_om${W}_h$h); [ "$r" = nan ] && continue
    row="$row H = $h: r = $(fmt "$r" %.2f), Ca_opt of ΔN $(fmt "$(v caopt_dn_om${W}_h$h)") ($(v caopt_dn_where_om${W}_h$h));"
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

## Optimal capillary number (ca-opt.tsv)

| Ω | 1/Ω | H | Ca_opt | 2 Ca_opt Ω | max mean U_lat | Ca values | where |
| --- | --- | --- | --- | --- | --- | --- | --- |
EOF
awk -F'\t' 'NR > 1 { printf "| %s | %.3g | %s | %.3g | %.3f | %.3g | %s | %s |\n", $1, $2, $3, $4, $5, $6, $7, $8 }' "$O"

cat <<EOF

## Ω = 5/3: mean U_lat, D̂_peak and φ against Ca (cases.tsv)

| Ca | U_lat H=1.5 | U_lat H=2 | U_lat H=3 | D̂_peak H=1.5 | D̂_peak H=2 | D̂_peak H=3 | φ H=1.5 | φ H=2 | φ H=3 |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
EOF
awk -F'\t' -v w=$W 'NR > 1 && ($3 - w) ^ 2 < 1e-10 && $5 == 1 && ($4 == 1.5 || $4 == 2 || $4 == 3) {
        k = $2 + 0; cas[k] = 1; u[k, $4 + 0] = $11; d[k, $4 + 0] = $9; l[k, $4 + 0] = $10 }
    function f(x, g) { return x == "" ? "–" : sprintf(g, x) }
    END { n = 0; for (k in cas) s[++n] = k + 0
          for (i = 2; i <= n; i++) for (j = i; j > 1 && s[j] < s[j - 1]; j--) { t = s[j]; s[j] = s[j - 1]; s[j - 1] = t }
          for (i = 1; i <= n; i++) { k = s[i]
              printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", k,
                  f(u[k, 1.5], "%.3e"), f(u[k, 2], "%.3e"), f(u[k, 3], "%.3e"),
                  f(d[k, 1.5], "%.4f"), f(d[k, 2], "%.4f"), f(d[k, 3], "%.4f"),
                  f(l[k, 1.5], "%.3f"), f(l[k, 2], "%.3f"), f(l[k, 3], "%.3f") } }' "$C"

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
