#!/bin/sh
# t0355-lambda-tools: a viscosity contrast end to end through the tools (issue 23):
#     shcap-mesh -p 6 | shcap-step --no-wall --law tension --lambda L --ca CA | shcap-moments --tsv
# a drop in unbounded steady shear to t = 1 (tol 1e-7), lambda 5 and 0.2, Ca 0.01 and
# 0.005, against the small-deformation theory (as tests/unit/t-drop.c does through the
# library): Taylor's (1932) D/Ca -> (19 lambda + 16)/(16 lambda + 16) and stresslet
# S_xy/Ca -> (2 pi/3)(2 + 5 lambda)/(1 + lambda), each extrapolated to Ca -> 0 from the
# two Ca (Richardson: the next terms are Ca^2); the normal stress differences of
# Schowalter, Chaffey & Brenner (1968), N1/(phi mu gamma) = (S_xx - S_yy)/(Ca V) =
# Ca (19 lambda + 16)^2/(40 (lambda + 1)^2) and N2 = (S_yy - S_zz)/(Ca V) =
# -Ca (19 lambda + 16)(29 lambda^2 + 61 lambda + 50)/(280 (lambda + 1)^3), at lambda 5
# extrapolated as D, at lambda 0.2 at Ca 0.01 (at 0.005 the step tolerance shows in
# them: 1.2e-3); the drop moves with the flow at its centre, U_x = 2; the volume is kept.
# Measured (relative): lambda 5: D 1.3e-6, S_xy 1.0e-6, N1 2.8e-4, N2 3.1e-4 (at Ca 0.01
# alone 3.2e-3 and 3.6e-3); lambda 0.2: D 3.9e-9, S_xy 1.5e-7, N1 3.5e-4, N2 3.2e-4;
# volume 3.1e-9, U_x 2 to all digits printed. Tolerances 3 to 5 times those. So a wrong
# operator anywhere between --lambda and the moments (the integral equation, its
# deflation, the double layer of the stresslet) fails here. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0355
PATH=$BIN:$PATH
# one thread a run: prove -j2 keeps both cores busy (the states do not depend on it)
OMP_NUM_THREADS=1
export OMP_NUM_THREADS

# drop L CA: the pipeline, its table in dL-CA.tsv and its moments file in dL-CA.h5
drop() {
	shcap-mesh -q -p 6 | shcap-step -q --no-wall --law tension --lambda "$1" --ca "$2" \
		--t-end 1 --dt-out 1 --tol 1e-7 | shcap-moments -q --tsv -o "d$1-$2.h5" > "d$1-$2.tsv"
}

# theory L TOL_D TOL_S TOL_N EXTRAPOLATE_N: the tests of one lambda
theory() {
	l=$1
	if drop "$l" 0.01 2>log && drop "$l" 0.005 2>>log; then
		ok "lambda $l: shcap-mesh | shcap-step --lambda $l --law tension | shcap-moments, Ca 0.01 and 0.005"
	else
		nok "lambda $l: the pipeline runs at Ca 0.01 and 0.005" "$(cat log)"
		return
	fi
	s=$(attr "d$l-0.01.h5" /run/solves) sl=$(attr "d$l-0.01.h5" /scene/lambda)
	awk -v s="${s:-0}" -v l="$sl" -v w="$l" 'BEGIN { exit !(s > 0 && l == w) }'
	report $? "lambda $l: /scene@lambda $sl, the integral equation solved ($s solves)"
	# both tables' last rows side by side (t = 1), by column name
	paste "d$l-0.01.tsv" "d$l-0.005.tsv" | awk -F '\t' -v l="$l" -v td="$2" -v ts="$3" \
		-v tn="$4" -v xn="$5" '
		NR == 1 { for (i = 1; i <= NF / 2; i++) c[$i] = i; h = NF / 2; next }
		{ last = $0 }
		END {
			split(last, v, "\t")
			pi = atan2(0, -1); V = 4 * pi / 3; a = 0.01; b = 0.005
			if (v[c["t"]] != 1 || v[c["t"] + h] != 1) { print "no state at t = 1"; exit 1 }
			D = (4 * v[c["d_taylor"] + h] / b - v[c["d_taylor"]] / a) / 3
			S = (4 * v[c["stresslet_xy"] + h] / b - v[c["stresslet_xy"]] / a) / 3
			n1a = (v[c["stresslet_xx"]] - v[c["stresslet_yy"]]) / (a * a * V)
			n2a = (v[c["stresslet_yy"]] - v[c["stresslet_zz"]]) / (a * a * V)
			n1b = (v[c["stresslet_xx"] + h] - v[c["stresslet_yy"] + h]) / (b * b * V)
			n2b = (v[c["stresslet_yy"] + h] - v[c["stresslet_zz"] + h]) / (b * b * V)
			N1 = xn ? (4 * n1b - n1a) / 3 : n1a; N2 = xn ? (4 * n2b - n2a) / 3 : n2a
			wd = (19 * l + 16) / (16 * l + 16); ws = 2 * pi / 3 * (2 + 5 * l) / (1 + l)
			w1 = (19 * l + 16) ^ 2 / (40 * (l + 1) ^ 2)
			w2 = -(19 * l + 16) * (29 * l * l + 61 * l + 50) / (280 * (l + 1) ^ 3)
			printf "D %.10g %.10g %.3g %g\n", D, wd, D / wd - 1, td
			printf "S_xy %.10g %.10g %.3g %g\n", S, ws, S / ws - 1, ts
			printf "N1 %.10g %.10g %.3g %g\n", N1, w1, N1 / w1 - 1, tn
			printf "N2 %.10g %.10g %.3g %g\n", N2, w2, N2 / w2 - 1, tn
			printf "U_x %.12g %.12g %.3g %g\n", v[c["velocity_x"]], 2, v[c["velocity_x"]] / 2 - 1, 1e-10
			printf "volume %.12g %.12g %.3g %g\n", v[c["volume"]], V, v[c["volume"]] / V - 1, 1e-8
		}' > theory.txt
	if [ $? -ne 0 ]; then
		nok "lambda $l: the moments at t = 1" "$(cat theory.txt)"
		return
	fi
	x="at Ca 0.01"
	[ "$5" = 1 ] && x="Richardson from Ca 0.01, 0.005"
	while read -r q got want rel tol; do
		case $q in
		D) what="D/Ca -> (19 lambda + 16)/(16 lambda + 16) (Taylor 1932; Richardson)" ;;
		S_xy) what="S_xy/Ca -> (2 pi/3)(2 + 5 lambda)/(1 + lambda) with the double layer (Taylor 1932; Richardson)" ;;
		N1) what="N1/(phi mu gamma Ca) -> (19 lambda + 16)^2/(40 (lambda + 1)^2) (Schowalter et al. 1968; $x)" ;;
		N2) what="N2/(phi mu gamma Ca) -> -(19 lambda + 16)(29 lambda^2 + 61 lambda + 50)/(280 (lambda + 1)^3) ($x)" ;;
		U_x) what="U_x = 2, the flow at the centre (Ca 0.01)" ;;
		volume) what="volume kept (Ca 0.01)" ;;
		esac
		awk -v r="$rel" -v t="$tol" 'BEGIN { r = r < 0 ? -r : r; exit !(r == r + 0 && r <= t) }'
		report $? "lambda $l: $what: $got against $want, rel $rel (tol $tol)"
	done < theory.txt
}

theory 5 5e-6 5e-6 1e-3 1
theory 0.2 2e-8 6e-7 1e-3 0

echo "1..$n"
[ "$failed" -eq 0 ]
