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
they count different samples).  Differences are full against quick.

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
BEGIN { load(Q, q); load(F, f) }
{
	first = 1
	for (i = 1; i <= n[F]; i++) {
		k = order[F, i]
		if (k !~ $2 || !(k in q)) continue
		d = "–"
		if (num(q[k]) && num(f[k]) && q[k] != 0) {
			r = (f[k] / q[k] - 1) * 100; d = sprintf((r < 10 && r > -10) ? "%+.1f %%" : "%+.0f %%", r)
			total++; if (r <= 5 && r >= -5) close5++
		} else if (q[k] != f[k]) d = "differs"
		printf "| %s | %s | %s | %s | %s |\n", first ? $1 : "", k, show(q[k]), show(f[k]), d
		first = 0
	}
}
END {
	printf "\n%d of the %d numbers in both studies agree within 5 %%.\n", close5, total
}'
