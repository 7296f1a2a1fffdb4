#!/bin/sh
# analyse.sh OUT RESULTS TE_ONE NPER CASE... (NPER: the periods of a case whose name has none): the pair study's tables RESULTS/steady.tsv
# and RESULTS/oscillating.tsv, one line per pair case (duo_...) whose moments table
# OUT/tsv/CASE.tsv is there (pair.awk says what each column is).  Near the wall each
# pair is read with the tables of its two lone capsules (one_..., the heights of body 1
# and 2, the same Ca, Omega, p, tol, vd and st keys and lambda; the steady ones run to TE_ONE), which are
# nan when missing.
set -eu
[ $# -ge 4 ] || { echo "usage: analyse.sh OUT RESULTS TE_ONE NPER CASE..." >&2; exit 2; }
out=$1 res=$2 te=$3 nper=$4
shift 4
here=$(dirname "$0")
mkdir -p "$res"
printf 'case\tca\th\tdy0\tx\tt_star\tdy_sym\tdy_sym_err\tshift\tshift_err\tdy_end\trx_end\tdy_end_err\tgap_min\tdy1\tdy2\tdy_err\tlone1\tlone2\tnet1\tnet2\n' > "$res/steady.tsv.tmp"
printf 'case\tca\tomega\th\tdy0\tx\tamplitude\texcursion\tdrift_x\tdrift_y\tdrift_err\tgap_min\tdrift1\tdrift2\tlone1\tlone2\tnet_drift_y\tnet1\tnet2\n' > "$res/oscillating.tsv.tmp"
# the value of KEY in the case name NAME
kv() { echo "$2" | tr _ '\n' | sed -n "s/^$1\([0-9.inf]*\)\$/\1/p" | head -n 1; }
for c in "$@"; do
	[ -f "$out/tsv/$c.tsv" ] || continue
	ca=$(kv ca "$c") om=$(kv om "$c") h=$(kv h "$c") dy=$(kv dy "$c") p=$(kv p "$c") n=$(kv n "$c")
	n=${n:-$nper}
	lam=$(echo "$c" | sed -n 's/.*\(_lam[0-9.]*\)$/\1/p')
	tk=$(echo "$c" | sed -n 's/.*\(_tol[0-9.e-]*\).*/\1/p')$(echo "$c" | sed -n 's/.*\(_vd[0-9.]*\).*/\1/p')$(echo "$c" | sed -n 's/.*\(_st[0-9.]*\).*/\1/p')
	l1=/dev/null l2=/dev/null
	if [ "$h" != inf ]; then
		lo=$(awk -v h="$h" -v d="$dy" 'BEGIN { printf "%g", h - d / 2 }')
		hi=$(awk -v h="$h" -v d="$dy" 'BEGIN { printf "%g", h + d / 2 }')
		if [ "$om" = 0 ]; then tail=te$te; else tail=n$n; fi
		f1=$out/tsv/one_ca${ca}_om${om}_h${lo}_p${p}_$tail$tk$lam.tsv
		f2=$out/tsv/one_ca${ca}_om${om}_h${hi}_p${p}_$tail$tk$lam.tsv
		[ -f "$f1" ] && l1=$f1
		[ -f "$f2" ] && l2=$f2
	fi
	if [ "$om" = 0 ]; then t=steady; else t=oscillating; fi
	awk -F'\t' -v name="$c" -v nper="$n" -f "$here/pair.awk" "$out/tsv/$c.tsv" "$l1" "$l2" \
		>> "$res/$t.tsv.tmp" || echo "analyse.sh: $c: left out" >&2
done
# sorted by lambda (in the name), height, offset, amplitude, Ca
for t in steady oscillating; do
	{ head -n 1 "$res/$t.tsv.tmp"; tail -n +2 "$res/$t.tsv.tmp" | sort -t "$(printf '\t')" -k4,4g -k5,5g -k3,3g -k2,2g; } > "$res/$t.tsv.tmp2"
	mv "$res/$t.tsv.tmp2" "$res/$t.tsv"
	rm -f "$res/$t.tsv.tmp"
done
