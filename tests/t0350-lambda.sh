#!/bin/sh
# t0350-lambda: the viscosity contrast's integral equation (bie.h) across its whole
# range, lambda = 0.01, 0.1, 10, 100 and 1000 (1 has no equation, nor records one), in
# the paper's scene (H 2, Omega 5/3, Ca 0.15, neo-Hookean, p 8) for a short run, t = 0.5
# (D up to 0.2): the equation is nearly singular as lambda -> 0 (the volume mode,
# 2 lambda/(1 + lambda)) and as lambda -> infinity (the rigid motions, 2/(1 + lambda)),
# and the Wielandt deflation keeps GMRES's iterations bounded at both ends.
# /run@iterations_max stays at most 8 and /run@iterations per /run@solves at most 6:
# measured 6 and 4.4 to 4.9 at every lambda (GMRES to 0.1 --tol, --tol 1e-5); with the
# deflation taken out of the operator and of the solution (lib/bie.c, a scratch copy)
# 10 and 7.5 at lambda 0.01, 7 and 6.3 at 0.1, 9 and 6.6 at 10, 11 and 8.9 at 100, 13
# and 11 at 1000. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0350
PATH=$BIN:$PATH
# one thread a run: prove -j2 already keeps both cores busy, and spinning OpenMP threads
# on a loaded machine only cost time (the states do not depend on it)
OMP_NUM_THREADS=1
export OMP_NUM_THREADS

shcap-mesh -q -p 8 --height 2 -o m8.h5
report $? "the paper's capsule at H 2, p 8"
for l in 0.01 0.1 10 100 1000; do
	if shcap-step -q --ca 0.15 --omega 1.6666666666666667 --lambda "$l" --t-end 0.5 \
		--dt-out 0.5 -o "l$l.h5" m8.h5 2>log; then
		s=$(attr "l$l.h5" /run/solves) i=$(attr "l$l.h5" /run/iterations)
		most=$(attr "l$l.h5" /run/iterations_max)
		awk -v s="$s" -v i="$i" -v m="$most" 'BEGIN {
			printf "%d solves, %d GMRES iterations, %.2f a solve, at most %d\n", s, i, i / s, m
			exit !(s > 0 && m >= 1 && m <= 8 && i / s <= 6) }' >log
		report $? "lambda $l, t = 0.5: GMRES at most 8 iterations a solve, 6 on average"
		echo "# lambda $l: $(cat log)"
	else
		report 1 "lambda $l: shcap-step runs the paper's scene to t = 0.5"
	fi
done

# lambda 1: no equation to solve, none recorded
shcap-step -q --ca 0.15 --omega 1.6666666666666667 --t-end 0.5 --dt-out 0.5 -o l1.h5 m8.h5 2>log &&
	! h5dump -a /run/solves l1.h5 >/dev/null 2>&1 && ! attr l1.h5 /run/terms | grep -q double-layer
report $? "lambda 1: no integral equation, no /run@solves, no double layer in /run@terms"

echo "1..$n"
[ "$failed" -eq 0 ]
