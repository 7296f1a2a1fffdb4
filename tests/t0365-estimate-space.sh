#!/bin/sh
# t0365-estimate-space: the space part of shcap-step --estimate against a true spatial
# error (issue 23). Two scenes to t = 1 at p 8 with --estimate, each against the same
# scene at p 16 (its error is far below p 8's: the reference): the paper's scene (Ca
# 0.15, Omega 5/3, H 2) and one off it (steady shear, Ca 0.6, H 1.5). The tolerance
# 1e-7 keeps the step errors, and so the time part of the estimate, below the spatial
# ones, so the estimate of most quantities below is its space part. At t = 1
# every quantity's estimate (shcap-moments' NAME_err) must be at least half its true
# error |Q_8 - Q_16| (the README: no bar understated by more than 2x) and at most 300
# times it. Measured (OMP 1): paper scene 2.9 (d_hat) .. 49 (stresslet_xx); the other
# 1.3 (l_max) .. 74 (d_taylor); 300 is about 4x the largest. The space part 100x too
# small (lib/run.c, a scratch copy) fails most of them (ratios down to 0.013; the few
# that pass, e.g. stresslet_xx, are held by their time part). TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0365
PATH=$BIN:$PATH
# one thread a run: prove -j2 keeps both cores busy (the states do not depend on it)
OMP_NUM_THREADS=1
export OMP_NUM_THREADS

# the quantities whose error at t = 1 is spatial (well above the step tolerance's)
QS="d_hat l_max l_min d_taylor inclination centroid_y u_lat stresslet_xx stresslet_xy stresslet_yy dN"

# scene NAME HEIGHT STEP-OPTIONS...: one scene at p 8 with --estimate and at p 16, the
# ratios estimate/true at t = 1 in NAME.txt, one "quantity est true ratio" a line
scene() {
	_name=$1 _h=$2
	shift 2
	if shcap-mesh -q -p 8 --height "$_h" -o "$_name-m8.h5" &&
	   shcap-mesh -q -p 16 --height "$_h" -o "$_name-m16.h5" &&
	   shcap-step -q --t-end 1 --dt-out 0.25 --tol 1e-7 "$@" --estimate -o "$_name-8.h5" \
		"$_name-m8.h5" 2>log &&
	   shcap-step -q --t-end 1 --dt-out 0.25 --tol 1e-7 "$@" -o "$_name-16.h5" \
		"$_name-m16.h5" 2>log &&
	   shcap-moments -q --tsv "$_name-8.h5" > "$_name-8.tsv" 2>log &&
	   shcap-moments -q --tsv "$_name-16.h5" > "$_name-16.tsv" 2>log; then
		ok "$_name: p 8 with --estimate and p 16 to t = 1, measured"
	else
		nok "$_name: p 8 with --estimate and p 16 to t = 1, measured" "$(cat log)"
		return
	fi
	# the last rows (t = 1) of both tables, by column name
	awk -F '\t' -v qs="$QS" '
		FNR == 1 { for (i = 1; i <= NF; i++) c[FILENAME, $i] = i; next }
		{ last[FILENAME] = $0 }
		END {
			split(last[ARGV[1]], r, "\t"); split(last[ARGV[2]], e, "\t")
			if (r[c[ARGV[1], "t"]] != 1 || e[c[ARGV[2], "t"]] != 1) { print "no row at t = 1"; exit 1 }
			nq = split(qs, q, " ")
			for (k = 1; k <= nq; k++) {
				i = c[ARGV[2], q[k]]; j = c[ARGV[2], q[k] "_err"]; l = c[ARGV[1], q[k]]
				if (!i || !j || !l) { print "no column " q[k]; exit 1 }
				tr = e[i] - r[l]; tr = tr < 0 ? -tr : tr
				printf "%s %.3g %.3g %.3g\n", q[k], e[j], tr, (tr > 0 ? e[j] / tr : 0)
			}
		}' "$_name-16.tsv" "$_name-8.tsv" > "$_name.txt"
	if [ $? -ne 0 ]; then
		nok "$_name: the quantities at t = 1" "$(cat "$_name.txt")"
		return
	fi
	while read -r q est tr r; do
		awk -v e="$est" -v t="$tr" 'BEGIN { exit !(t > 0 && e >= 0.5 * t && e <= 300 * t) }'
		report $? "$_name, $q at t = 1: estimate $est, true error $tr (p 8 - p 16): ratio $r in 0.5 .. 300"
	done < "$_name.txt"
}

scene paper 2 --ca 0.15 --omega 1.6666666666666667
scene steady-near 1.5 --ca 0.6

echo "1..$n"
[ "$failed" -eq 0 ]
