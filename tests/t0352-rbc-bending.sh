#!/bin/sh
# A red cell with physiological bending keeps its volume at p = 12 (issue 24): the
# Evans-Fung cell (shcap-mesh --shape rbc --reference initial) with KB = 0.01 in the
# paper's scene (Omega 5/3, H 2) at Ca 0.01, one period through shcap-step. The volume
# drift is the net flux of the single layer, which the exact one does not have; with the
# bending load aliased (before the load was filtered to degree p, lib/capsule.c) the run
# stopped on the volume bound at t = 0.85 (4.4e-2 a period with the bound lifted).
# Without bending, a red cell with --bending 0 is the run without the option, bit for
# bit. About 15 s of CPU. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0352

"$mesh" -q -p 12 --shape rbc --reference initial -o rbc.h5 ||
	{ echo "Bail out! shcap-mesh failed"; exit 1; }

# ---- one period with bending at Ca 0.01 ----
if "$step" -q --threads 1 --ca 0.01 --bending 0.01 --omega 1.6667 --periods 1 \
	-o b.h5 rbc.h5 2>err.txt; then
	ok "red cell, p 12, KB 0.01, Ca 0.01: one period of the paper's scene completes"
else nok "red cell, p 12, KB 0.01, Ca 0.01: one period completes" "$(cat err.txt)"; fi
drift=$("$moments" -q --tsv b.h5 | awk -F'\t' '
	NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	NR == 2 { v0 = $c["volume"] } { v = $c["volume"]; t = $c["t"] }
	END { if (v0 > 0) printf "%.3g %.4g\n", v / v0 - 1, t }')
# measured -9.2e-5 over the period (t = 3.77); 3e-4
set -- $drift
if [ $# -eq 2 ] && awk -v d="$1" -v t="$2" 'BEGIN { exit !(d < 3e-4 && d > -3e-4 && t > 3.76) }'
then ok "its volume drifts $1 over the period, within 3e-4"
else nok "its volume drifts within 3e-4 over the period" "drift and last time: $drift"; fi

# ---- without bending: the option at 0 changes nothing ----
"$step" -q --threads 1 --ca 0.15 --omega 1.6667 --t-end 0.2 --dt-out 0.1 -o a.h5 rbc.h5 &&
	"$step" -q --threads 1 --ca 0.15 --omega 1.6667 --t-end 0.2 --dt-out 0.1 --bending 0 \
	-o z.h5 rbc.h5 || echo "Bail out! the red cell without bending failed"
check "red cell, --bending 0: /state bit-identical to a run without the option" \
	h5diff a.h5 z.h5 /state /state
[ "$(attr z.h5 /run/terms)" = "single-layer blake-image neo-hookean" ] &&
	ok "red cell, --bending 0: terms name no helfrich" ||
	nok "red cell, --bending 0: terms name no helfrich" "$(attr z.h5 /run/terms)"

echo "1..$n"
