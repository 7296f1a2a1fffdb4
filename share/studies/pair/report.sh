#!/bin/sh
# report.sh RESULTS SETTINGS P P_CHECK: REPORT.md of the pair study on standard output,
# from RESULTS/{steady,oscillating,cost,failed}.tsv.  Every number is read from those
# tables, with its error bar (shcap-step --estimate) as "0.643 ± 0.013".
set -eu
R=$1; SETTINGS=$2; P=$3; PC=$4
S=$R/steady.tsv; O=$R/oscillating.tsv; C=$R/cost.tsv; F=$R/failed.tsv
# the awk helpers: pm(x, e) "x ± e" (e to 2 digits, x to the same decimal); isp(name, p)
# the case is of degree p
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
function isp(s, p) { return index(s "_", "_p" p "_") > 0 }
function hname(h) { return h == "inf" ? "unbounded" : "H = " h }
function abs(x) { return x < 0 ? -x : x }
# the inflation S of a prestressed case (name key st), 1 for an unstressed one
function st(c,    m) { return match(c, /_st[0-9.]+/) ? substr(c, RSTART + 3, RLENGTH - 3) : 1 }
'
cat <<EOF
# Two capsules passing each other: steady and oscillating shear (issue 22)

Written by \`share/studies/pair/report.sh\` from the tables beside it; the runs are
\`make -C share/studies/pair\` (Makefile: the case table).  Two identical neo-Hookean
capsules (λ = 1, no bending), initially spherical and unstressed, centres in the shear
plane z = 0: body 1 at (X/2, H − Δy₀/2), body 2 at (−X/2, H + Δy₀/2), so the relative
position r = x_c(2) − x_c(1) starts at (−X, Δy₀) and the shear carries body 2 over body
1; unbounded (\`--no-wall\`) or about the mid-height H above the wall.  Settings:
$SETTINGS (the near-rigid Ca = 0.02 at tol 1e-5; the stiffer Ca = 0.02 and 0.05 with the
volume bound at 3 % instead of 1 %, a name's key vd: the Makefile says why).  Ca = μγ̇a/Gs, Gs
the membrane's shear modulus (shcap's, and the paper's).

## 1. Steady shear: the net displacement of a pass

X = 5.  t\* is where r_x first reaches +X, the mirror image of the start: two rigid
spheres there have r_y = Δy₀ again exactly (the fore-aft symmetry of Stokes flow), so
**shift = r_y(t\*) − Δy₀** is the pass's irreversible cross-stream (wall-normal, y)
displacement.  r_y(end) is the offset at the end of the run (r_x = rx_end), still
relaxing.  Near the wall each body's displacement at t\* is given less that of a
capsule alone from the same height over the same time (the wall's own lift): "pair's
share, body 1 / body 2".

| Ca | inflation | height | Δy₀ | shift | r_y(end) (r_x) | smallest gap | pair's share, body 1 / body 2 | volume drift |
| --- | --- | --- | --- | --- | --- | --- | --- | --- |
EOF
awk -F'\t' -v p="$P" "$H"'FNR == 1 { f++ } f == 1 { vd[$1] = $8; next } FNR > 1 && isp($1, p) {
	printf "| %s | %s | %s | %s | %s | %s (%s) | %s | %s | %s |\n", $2, st($1), hname($3), $4, pm($9, $10), g($11, "%.4f"), g($12, "%.1f"),
	       g($14, "%.3f"), ($20 ~ /nan/) ? "–" : sprintf("%+.4f / %+.4f", $20, $21) (known($17) ? sprintf(" ± %.1g", $17) : ""), ($1 in vd) ? vd[$1] : "–"
}' "$C" "$S"
cat <<EOF

**The rigid limit** (near-rigid capsules, Ca = 0.02: D = 25Ca/12 ≈ 0.04), against the
exact 0 of rigid spheres:

EOF
awk -F'\t' -v p="$P" "$H"'NR > 1 && isp($1, p) && $2 == 0.02 {
	printf "- %s, Δy₀ = %s, inflation %s: shift %s\n", hname($3), $4, st($1), pm($9, $10); n++
}
END { if (!n) print "- no near-rigid pass finished at this degree (the runs that stopped, and why, are listed at the end)." }' "$S"
awk -F'\t' -v p="$P" "$H"'NR > 1 && isp($1, p) { k = $3 SUBSEP $4 SUBSEP st($1); s[k, $2] = $9; e[k, $2] = $10; if (!(k in seen)) { seen[k] = 1; o[++n] = k } }
END {
	for (i = 1; i <= n; i++) {
		split(o[i], w, SUBSEP)
		if ((o[i], 0.02) in s && (o[i], 0.15) in s && s[o[i], 0.15] != 0)
			printf "- %s, Δy₀ = %s, inflation %s: the near-rigid shift is %.1f %% of that at Ca = 0.15\n", hname(w[1]), w[2], w[3],
			       100 * s[o[i], 0.02] / s[o[i], 0.15]
	}
}' "$S"
cat <<EOF

**Degree check** (the same passes at p = $P and p = $PC; the difference against the sum
of their bars):

| case (p = $P) | shift at p = $P | shift at p = $PC | difference | within the bars? |
| --- | --- | --- | --- | --- |
EOF
awk -F'\t' -v p="$P" -v pc="$PC" "$H"'NR > 1 { v[$1] = $9; e[$1] = $10 }
END {
	for (c in v) if (isp(c, p)) {
		d = c; sub("_p" p, "_p" pc, d)
		if (!(d in v)) continue
		diff = v[d] - v[c]; b = e[c] + e[d]
		printf "| %s | %s | %s | %+.2g | %s |\n", c, pm(v[c], e[c]), pm(v[d], e[d]), diff,
		       known(e[c]) && known(e[d]) ? (abs(diff) <= b ? "yes" : sprintf("no: %.1f times the bars", abs(diff) / b)) : "–"
	}
}' "$S"
cat <<EOF

**Lac, Morel & Barthès-Biesel (2007, J. Fluid Mech. 573, 149–169)**, the published
unbounded result: what this machine could find of it (the \`search\` tool's stored
pages; no other network) is their abstract and later papers' summaries: two identical
initially spherical neo-Hookean capsules, λ = 1, creeping flow, centres in one shear
plane (ΔX₃ = 0), the membranes *slightly prestressed by an inflation* (to avoid the
compression buckling of an unstressed capsule), boundary elements with bicubic
B-splines; the crossing leaves an *irreversible trajectory shift* that depends on the
flow strength and the initial separation, in qualitative agreement with drops.  Their
initial separations, their inflation ratio and their tabulated final offsets were not
in what could be found, so no number of theirs is compared here.  Ca: the
Barthès-Biesel group writes Ca = μγ̇a/Gs with Gs the surface shear modulus, shcap's
convention (to be checked against the paper itself: some capsule papers use Es = 3Gs).
What is compared instead is exact: the rigid-sphere limit (shift → 0, above), and the
sign and growth with Ca that they describe (the capsules move apart, more the softer).

## 2. Oscillating shear: irreversibility

γ̇ = cos Ωt, strain amplitude 1/Ω; X = 3, so a pair without interaction would move
relatively by Δy₀ sin(Ωt)/Ω and collide when Δy₀/Ω approaches X.  **drift** is the net
change of r_y per period over the periods after the first (shcap-lag's pair_drift;
its bar the sum of r_y's bars at the window's ends over the periods); near the wall
**net** is the drift less the difference of two lone capsules' lift from the bodies'
heights.  A rigid pair comes back exactly every period: its configuration is a
function of the strain alone, which returns to zero (Stokes reversibility).

| Ca | inflation | height | Δy₀ | 1/Ω | excursion Δy₀/Ω | drift of r_x | drift of r_y | net (wall) | smallest gap | volume drift |
| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |
EOF
awk -F'\t' -v p="$P" "$H"'FNR == 1 { f++ } f == 1 { vd[$1] = $8; next } FNR > 1 && isp($1, p) {
	printf "| %s | %s | %s | %s | %.3g | %.3g | %s | %s | %s | %s | %s |\n", $2, st($1), hname($4), $5, $7, $8, g($9, "%+.4f"),
	       pm($10, $11), g($17, "%+.4f"), g($12, "%.3f"), ($1 in vd) ? vd[$1] : "–"
}' "$C" "$O"
cat <<EOF

**Threshold amplitude.**  Per Ca, height and offset: the largest amplitude whose drift
of r_y is within its bar of zero (the collision undone) and the smallest above it that
is not:

EOF
awk -F'\t' -v p="$P" "$H"'NR > 1 && isp($1, p) {
	k = $2 SUBSEP $4 SUBSEP $5 SUBSEP st($1); n[k]++; A[k, n[k]] = $7; D[k, n[k]] = ($17 !~ /nan/) ? $17 : $10; E[k, n[k]] = $11
	if (!(k in seen)) { seen[k] = 1; o[++m] = k }
}
END {
	for (i = 1; i <= m; i++) {
		k = o[i]; split(k, w, SUBSEP)
		# sort by amplitude
		for (a = 2; a <= n[k]; a++) for (b = a; b > 1 && A[k, b - 1] > A[k, b]; b--) {
			t = A[k, b]; A[k, b] = A[k, b - 1]; A[k, b - 1] = t
			t = D[k, b]; D[k, b] = D[k, b - 1]; D[k, b - 1] = t
			t = E[k, b]; E[k, b] = E[k, b - 1]; E[k, b - 1] = t
		}
		lo = "–"; hi = "–"
		for (a = 1; a <= n[k]; a++) {
			rev = known(E[k, a]) ? abs(D[k, a]) <= E[k, a] : 0
			if (rev && hi == "–") lo = A[k, a]
			if (!rev && hi == "–") hi = A[k, a]
		}
		printf "- Ca %s, %s, Δy₀ = %s, inflation %s: reversible up to 1/Ω = %s, not from %s (drift per period by amplitude:", w[1], hname(w[2]), w[3], w[4], g(lo, "%.3g"), g(hi, "%.3g")
		for (a = 1; a <= n[k]; a++) printf " %.3g: %s;", A[k, a], pm(D[k, a], E[k, a])
		printf ")\n"
	}
}' "$O"
cat <<EOF

![the steady passes](pass-trajectories.png)

![shift against Ca](offset-ca.png)

![drift per period against the strain amplitude](drift-amplitude.png)

## Cost

CPU seconds of each run (mesh and solver, the shell's \`times\`; one thread), its steps
and evaluations, measured on the 2-core machine while other jobs shared it (timings
noisy: the CPU seconds are the run's own).

EOF
awk -F'\t' 'NR > 1 { n++; c += $6; w += $5; if ($1 ~ /^duo/) { np++; cp += $6 } else { nl++; cl += $6 }
	if ($6 + 0 > mx) { mx = $6; mc = $1 } }
END { printf "%d runs, %.0f CPU s in all (%.0f wall s summed): %d pairs %.0f s (%.1f s each on average), %d lone capsules %.0f s; the longest %s, %.0f s.\n\n", n, c, w, np, cp, np ? cp / np : 0, nl, cl, mc, mx }' "$C"
printf '| case | bodies | steps | evaluations | CPU s | wall s | volume drift |\n| --- | --- | --- | --- | --- | --- | --- |\n'
awk -F'\t' 'NR > 1 { printf "| %s | %s | %s | %s | %s | %s | %s |\n", $1, $2, $3, $4, $6, $5, $8 }' "$C"
if [ -s "$F" ]; then
	printf '\n**Runs that did not finish** (left out of the tables above):\n\n| case | status |\n| --- | --- |\n'
	awk -F'\t' '{ printf "| %s | %s |\n", $1, $2 }' "$F"
fi
