#!/bin/sh
# criterion.sh [OUT]: issue 24's criterion for the red cell with bending, run and tabled.
# The Evans-Fung cell (shcap-mesh --shape rbc --reference initial, fine degree 2p,
# neo-Hookean) with KB = 0.01 in the paper's scene (Omega = 5/3, H = 2), five periods,
# imex4 at the default tolerance, for lambda 1 and 5 and Ca 0.01, 0.05, 0.15: p = 12 with
# --estimate against p = 16. Prints the markdown table of doc/VALIDATION.md ("Bending"):
# the volume drift at both degrees, and for the peaks and phase lag of d_rest
# (shcap-lag --deformation d_rest), the migration and the peaks of D^, the p = 12 value
# with its bar against p = 16's, "in" when p = 16's lies within the bar.
# Runs go to OUT (default out/criterion), two at a time, one thread each; finished runs
# are kept, so a second call only tables. Measured on the 2-core machine (loaded): CPU
# per run 40-61 s at p 12, lambda 1; 190-290 s at lambda 5; at p 16 120-160 s and
# 530-580 s: about 45 min on two cores.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
bin=${SHCAP_BIN:-$here/../../../bin}
# one run, in the current directory: criterion.sh --run LAMBDA P CA
if [ "${1:-}" = --run ]; then
	n=l$2-p$3-ca$4 est=
	[ -e $n.h5 ] && exit 0
	[ $3 = 12 ] && est=--estimate
	"$bin/shcap-step" -q --threads 1 --lambda $2 --ca $4 --bending 0.01 --omega 1.6667 \
		--periods 5 $est -o $n.h5 rbc$3.h5 2> $n.log || { cat $n.log >&2; exit 1; }
	exec "$bin/shcap-moments" -q -o $n.mom.h5 $n.h5
fi
out=${1:-out/criterion}
mkdir -p "$out"
cd "$out"
for p in 12 16; do
	[ -e rbc$p.h5 ] || "$bin/shcap-mesh" -q -p $p --shape rbc --reference initial -o rbc$p.h5
done
for l in 1 5; do for p in 12 16; do for ca in 0.01 0.05 0.15; do echo "$l $p $ca"; done; done; done |
	SHCAP_BIN=$bin xargs -P 2 -L 1 sh "$here/criterion.sh" --run
# one line of shcap-lag: file measure -> peak lag u_lat peak_err lag_err u_lat_err
lag() { "$bin/shcap-lag" -q --deformation $2 --no-header $1.mom.h5 | awk -F'\t' '{ print $4, $5, $6, $9, $10, $11 }'; }
drift() { "$bin/shcap-moments" -q --tsv $1.h5 | awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	NR == 2 { v0 = $c["volume"] } { v = $c["volume"] } END { printf "%.1e", v / v0 - 1 }'; }
cmpv() { awk -v a=$1 -v b=$2 -v e=$3 'BEGIN { d = a - b; if (d < 0) d = -d
	printf "%.4g ± %.1e vs %.4g (%s)", a, e, b, d <= e ? "in" : sprintf("out, %.1f bars", d / e) }'; }
echo "| λ | Ca | drift p12, p16 | d_rest peak | d_rest lag | U_lat | D̂ peak |"
echo "| --- | --- | --- | --- | --- | --- | --- |"
for l in 1 5; do for ca in 0.01 0.05 0.15; do
	a=l$l-p12-ca$ca b=l$l-p16-ca$ca
	set -- $(lag $a d_rest) $(lag $b d_rest)
	rp=$(cmpv $1 $7 $4) rl=$(cmpv $2 $8 $5) ru=$(cmpv $3 $9 $6)
	set -- $(lag $a d_hat) $(lag $b d_hat)
	echo "| $l | $ca | $(drift $a), $(drift $b) | $rp | $rl | $ru | $(cmpv $1 $7 $4) |"
done; done
