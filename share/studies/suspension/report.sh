#!/bin/sh
# report.sh RESULTS SETTINGS: REPORT.md of the suspension study on standard output, from
# RESULTS/{cases,bodies,failed}.tsv.  Every number is read from those tables, with its
# error bar (shcap-step --estimate) where it has one.
set -eu
R=$1; SETTINGS=$2
C=$R/cases.tsv; B=$R/bodies.tsv; F=$R/failed.tsv
H='
function known(e) { return e != "" && e !~ /nan/ }
function fl10(y,    q) { q = log(y) / log(10) + 1e-9; return int(q) - (q < int(q)) }
function pm(x, e,    d) {
	if (x == "" || x ~ /nan/) return "–"
	if (!known(e) || e + 0 == 0) return sprintf("%.4g", x)
	d = 1 - fl10(e + 0); if (d < 0) d = 0; if (d > 8) d = 8
	return sprintf("%." d "f ± %." d "f", x, e)
}
function g(x, f) { return x == "" || x ~ /nan/ ? "–" : sprintf(f, x) }
'
cat <<EOF
# A small suspension above the wall in the paper's oscillating shear (issue 22)

Written by \`share/studies/suspension/report.sh\` from the tables beside it; the runs
are \`make -C share/studies/suspension\` (Makefile: the case table).  N neo-Hookean
capsules (λ = 1), initially spherical and unstressed, placed at random by
\`shcap-mesh --random N --seed S\` (GSL's MT19937) with their centres in |x|, |z| ≤ L,
1.5 ≤ y ≤ 3.5, L = 4√(N/8) (8 capsules per 64 a² of wall for every N), every surface at
least 0.3 a from the others and from the wall; free space above the wall, not
periodic.  Settings: $SETTINGS; the first period is skipped as transient, the means
are over the periods after it.

## The lift of a crowd against one capsule's

Each capsule's mean lift velocity (shcap-lag's u_lat_mean per body, with its
\`--estimate\` bar) against the single capsule's U_lat(H) from its starting height (the
paper study's quick results, \`share/studies/paper/results-quick/by-height.tsv\`, the
same p, tolerance, periods and window, interpolated between H = 1.5, 2, 3 as a power
law, extended beyond by the end segments' laws).  "ratio" is the mean over the
capsules of U_lat/U_lat,single, with its spread (sd) and its standard error over the
capsules; "bar" is the capsules' mean \`--estimate\` bar of U_lat; "ratio of the means"
the capsules' mean lift over the single capsule's mean at their heights.

| N | seed | ratio (mean) | sd | s.e. | mean U_lat | bar | single U_lat at their heights | ratio of the means | mean h₀ |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
EOF
awk -F'\t' "$H"'NR > 1 { printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", $2, $3, g($4, "%.3f"), g($5, "%.2f"), g($6, "%.2f"),
	g($7, "%.5f"), g($8, "%.1e"), g($9, "%.5f"), ($9 ~ /nan/ || $9 == 0) ? "–" : sprintf("%.3f", $7 / $9), g($10, "%.2f") }' "$C"
awk -F'\t' 'NR > 1 && $9 !~ /nan/ { n++; s += $9; q += $9 * $9; if ($9 < 0) neg++ }
END { if (n) printf "\nOver all %d capsules: U_lat/U_lat,single = %.3f on average (sd %.2f); %d of them move towards the wall (U_lat < 0).\n", n, s / n, sqrt((q - s * s / n) / (n > 1 ? n - 1 : 1)), neg }' "$B"
cat <<EOF

## The spread of the heights: the start of a cell-free layer?

The standard deviation of the capsules' heights at the start, after the first period
and at the end, and its growth per period over the window; the mean height gained.

| N | seed | sd(y) at t = 0 | at t = T | at the end | growth per period | mean h₀ |
| --- | --- | --- | --- | --- | --- | --- |
EOF
awk -F'\t' "$H"'NR > 1 { printf "| %s | %s | %s | %s | %s | %s | %s |\n", $2, $3, g($11, "%.4f"), g($12, "%.4f"), g($13, "%.4f"), g($14, "%+.2e"), g($10, "%.2f") }' "$C"
cat <<EOF

## The suspension's stress

The means over the window of the suspension's normal stress difference dN_total
(shcap-moments: (S_xx − 2S_yy + S_zz)/(Ca ΣV) of the bodies' summed stresslet, with the
mean of its \`--estimate\` bar), against the single capsule's dN_mean at the capsules'
starting heights (the paper study's table); and the shear stresslet per capsule S_xy
(units Gs a²).

| N | seed | dN_total | single capsule's dN at their heights | S_xy per capsule |
| --- | --- | --- | --- | --- |
EOF
awk -F'\t' "$H"'NR > 1 { printf "| %s | %s | %s | %s | %s |\n", $2, $3, pm($15, $16), g($17, "%.4f"), pm($18, $19) }' "$C"
cat <<EOF

![each capsule's lift against its starting height, and one capsule's](lift-height.png)

![the spread of the heights over time](spread-time.png)

![the suspension's dN over time](stress-time.png)

## Cost

CPU seconds of each run (mesh and solver, the shell's \`times\`; one thread each,
\`make -j2\`), measured while the 2-core machine was shared with other jobs (timings
noisy; the CPU seconds are the run's own).

| case | CPU s |
| --- | --- |
EOF
awk -F'\t' 'NR > 1 { printf "| %s | %s |\n", $1, $21; s += $21 } END { printf "| all | %.0f |\n", s }' "$C"
if [ -s "$F" ]; then
	printf '\n**Runs that did not finish** (left out of the tables above):\n\n| case | status |\n| --- | --- |\n'
	awk -F'\t' '{ printf "| %s | %s |\n", $1, $2 }' "$F"
fi
