#!/bin/sh
# wrinkle.sh OUT CASE...: the table of the near-wall wrinkling runs with bending, one
# line per finished case (OUT/tsv/CASE.tsv from shcap-moments --tsv, OUT/run/CASE.h5):
# the volume drift |V/V0 - 1| at t = 1 (the time of doc/VALIDATION.md's table) and at the end, D_hat at
# t = 0.5 and 1 and its largest, the spectrum at t = 0.8 (doc/VALIDATION.md's time of largest
# deformation: the energy of degrees 8 and 12, and of the top degree p), the /run
# record, and the largest difference of D_hat(t) over the run from the run of the
# highest degree at the same Ca (outputs every 0.1, so the times coincide).
set -eu
[ $# -ge 2 ] || { echo "usage: wrinkle.sh OUT CASE..." >&2; exit 2; }
out=$1; shift
dir=$(dirname "$0")
kv() { echo "$2" | tr '_' '\n' | sed -n "s/^$1//p" | head -n 1; }
printf 'case\tca\tp\tsteps\trhs_evals\twall_seconds\tdrift_t1\tdrift_end\td_hat_t0.5\td_hat_t1\td_hat_max\tE8_t0.8\tE12_t0.8\tEp_t0.8\ttop_energy\tdhat_maxdiff\tref\n'
for c in "$@"; do
	[ -f "$out/tsv/$c.tsv" ] || continue
	ca=$(kv ca "$c"); p=$(kv p "$c")
	# the reference: the finished case of the same Ca with the highest p
	ref=$(for d in "$@"; do [ -f "$out/tsv/$d.tsv" ] && [ "$(kv ca "$d")" = "$ca" ] && echo "$(kv p "$d") $d"; done | sort -n | tail -n 1 | cut -d' ' -f2)
	spec=$(sh "$dir/spectrum.sh" "$out/run/$c.h5" 8 | awk -v p="$p" '$1 == 8 { e8 = $2 } $1 == 12 { e12 = $2 } $1 == p { ep = $2 } END { printf "%s\t%s\t%s", e8, (e12 == "" ? "-" : e12), ep }')
	run=$(sh "$dir/../h5attrs.sh" "$out/run/$c.h5" /run | awk -F'\t' '{ v[$1] = $2 } END { printf "%s\t%s\t%.1f\t%s", v["steps"], v["rhs_evals"], v["wall_seconds"], v["top_energy"] }')
	awk -F'\t' -v OFS='\t' -v c="$c" -v ca="$ca" -v p="$p" -v spec="$spec" -v run="$run" -v ref="$ref" '
	FNR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
	NR == FNR { t = $1 + 0; r[sprintf("%.6f", t)] = $(col["d_hat"]); next }
	{ t = $1 + 0; v = $(col["volume"]); d = $(col["d_hat"])
	  if (FNR == 2) v0 = v
	  dv = v / v0 - 1; dv = dv < 0 ? -dv : dv
	  if (sprintf("%.6f", t) == "1.000000") { d1 = dv; dh1 = d }
	  if (sprintf("%.6f", t) == "0.500000") dh05 = d
	  if (d > dmax) dmax = d
	  k = sprintf("%.6f", t); if (k in r) { e = d - r[k]; e = e < 0 ? -e : e; if (e > diff) diff = e }
	  dend = dv }
	END { split(run, R, "\t")
	      printf "%s\t%s\t%s\t%s\t%s\t%s\t%.2e\t%.2e\t%.5f\t%.5f\t%.5f\t%s\t%.2e\t%.1e\t%s\n", c, ca, p, R[1], R[2], R[3], \
	             d1, dend, dh05, dh1, dmax, spec, R[4], diff, ref }' "$out/tsv/$ref.tsv" "$out/tsv/$c.tsv"
done
