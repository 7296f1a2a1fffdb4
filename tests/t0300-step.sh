#!/bin/sh
# shcap-step on short scenes at p = 6: the file has the layout of shcap(5) and says it is
# complete; output times are k dt exactly and t_end last; the initial state is the mesh
# and its velocity the background shear; a pipe, a file and 1 or 2 threads give the same
# states bit for bit; all six methods agree to 1e-4 a; unbounded shear carries the centre
# with the flow (1e-12), a wall slows it and pushes it away; --periods, --no-wall and
# --law skalak are recorded in /scene; history gains the command line; --help agrees with
# the SYNOPSIS of shcap-step(1). TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0300

# nums FILE DATASET[SUBSET]: the values, one a line, to 17 digits
nums() {
	h5dump -A 0 -y -w 0 -m '%.17g' -d "$2" "$1" 2>/dev/null | sed -n '/DATA {/,/}/p' |
		sed '1d;$d' | tr ', ' '\n\n' | grep -v '^$'
}
# maxdiff A B: largest |a - b| of two files of numbers, line by line ("inf" if lengths differ)
maxdiff() {
	if [ "$(wc -l < "$1")" -ne "$(wc -l < "$2")" ] || [ ! -s "$1" ]; then echo inf; return; fi
	paste "$1" "$2" | awk '{ d = $1 - $2; if (d < 0) d = -d; if (d > m) m = d }
		END { printf "%.3g\n", m + 0 }'
}
# le X Y: X <= Y as numbers
le() { awk -v x="$1" -v y="$2" 'BEGIN { exit !(x != "inf" && x + 0 <= y + 0) }'; }
run() { "$step" -q --threads 1 "$@"; }

check "shcap-mesh -p 6 -o m.h5" "$mesh" -q -p 6 -o m.h5

# ---- a short run: layout, status, times ----
check "shcap-step --ca 0.2 --t-end 0.7 --dt-out 0.1 -o r.h5 m.h5 succeeds" \
	run --ca 0.2 --t-end 0.7 --dt-out 0.1 -o r.h5 m.h5
check "r.h5 is there and r.h5.partial is not" test -f r.h5 -a ! -e r.h5.partial
h5ls_is r.h5 "h5ls -r shows /mesh, /scene, /state/{t,x,u,h}, /run (8 states)" <<'EOF'
/ Group
/mesh Group
/mesh/cos_theta Dataset {7}
/mesh/cos_theta_fine Dataset {13}
/mesh/position Dataset {3, 49}
/mesh/reference Dataset {3, 49}
/mesh/weights Dataset {7}
/mesh/weights_fine Dataset {13}
/run Group
/scene Group
/state Group
/state/h Dataset {8/Inf}
/state/t Dataset {8/Inf}
/state/u Dataset {8/Inf, 3, 49}
/state/x Dataset {8/Inf, 3, 49}
EOF
s=$(attr r.h5 /run/status); c=$(attr r.h5 /state/complete)
if [ "$s" = complete ] && [ "$c" = 1 ]; then ok "/run@status is 'complete' and /state@complete is 1"
else nok "/run@status is 'complete' and /state@complete is 1" "status '$s' complete '$c'"; fi
nums r.h5 /state/t > got.txt
awk 'BEGIN { for (k = 0; k <= 7; k++) { t = k * 0.1; if (t > 0.7) t = 0.7; printf "%.17g\n", t } }' > want.txt
if cmp -s want.txt got.txt; then ok "/state/t is k*0.1 (k = 0..6) and 0.7, to the last bit"
else nok "/state/t is k*0.1 (k = 0..6) and 0.7, to the last bit" "$(tr '\n' ' ' < got.txt)"; fi
"$step" -q --threads 1 --ca 0.2 --t-end 0.25 --dt-out 0.1 -o r25.h5 m.h5
if [ "$(nums r25.h5 /state/t | tr '\n' ' ')" = "0 0.10000000000000001 0.20000000000000001 0.25 " ]
then ok "--t-end 0.25 --dt-out 0.1: times 0, 0.1, 0.2, 0.25 (a shorter last interval)"
else nok "--t-end 0.25 --dt-out 0.1: times 0, 0.1, 0.2, 0.25" "$(nums r25.h5 /state/t | tr '\n' ' ')"; fi
# 3 * 0.3 rounds to 0.8999999999999999 < 0.9: the run must not end in a step of one ulp
if "$step" -q --threads 1 --ca 0.2 --t-end 0.9 --dt-out 0.3 -o r9.h5 m.h5 2>err.txt &&
   [ "$(nums r9.h5 /state/t | wc -l)" -eq 4 ]; then
	ok "--t-end 0.9 --dt-out 0.3: 4 states, no spurious last step of one ulp"
else nok "--t-end 0.9 --dt-out 0.3: 4 states, no spurious last step of one ulp" \
	"$(head -c 300 err.txt)"; fi
if h5dump -g /state r.h5 | grep -qi 'nan\|inf[^o]'; then nok "no non-finite value in /state"
else ok "no non-finite value in /state"; fi
nums r.h5 /mesh/position > a.txt; nums r.h5 '/state/x[0,0,0;;1,3,49]' > b.txt
d=$(maxdiff a.txt b.txt)
if [ "$d" = 0 ]; then ok "/state/x at t = 0 is /mesh/position exactly"
else nok "/state/x at t = 0 is /mesh/position exactly" "max difference $d"; fi
# stress-free at t = 0: no load, so u = gamma(0) y e_x: u_x = y coefficients, u_y = u_z = 0
nums r.h5 '/state/x[0,1,0;;1,1,49]' > y.txt
nums r.h5 '/state/u[0,0,0;;1,1,49]' > ux.txt
nums r.h5 '/state/u[0,1,0;;1,2,49]' > uyz.txt
awk '{ print 0 }' uyz.txt > zero.txt
d1=$(maxdiff y.txt ux.txt); d2=$(maxdiff zero.txt uyz.txt)
if le "$d1" 1e-12 && le "$d2" 1e-12; then
	ok "/state/u at t = 0 is the background shear y e_x (stress-free start; $d1, $d2 <= 1e-12)"
else nok "/state/u at t = 0 is the background shear y e_x" "u_x - y: $d1, u_y, u_z: $d2"; fi

# ---- the records: /scene values, units, documentation ----
bad=""
for kv in ca=0.2 omega=0 wall=1 law=neo-hookean skalak_c=1 height=2 t_end=0.7 dt_out=0.1 \
	tol=1e-05 quad_tol=1e-05 method=imex4 max_volume_drift=0.01 max_top_energy=0.001 min_step=1e-09 \
	ca_units=1 height_units=a t_end_units=1/gamma_max tol_units=a; do
	v=$(attr r.h5 "/scene/${kv%%=*}")
	[ "$v" = "${kv#*=}" ] || bad="$bad ${kv%%=*}='$v'"
done
if [ -z "$bad" ]; then ok "/scene records the parameters and defaults with their units"
else nok "/scene records the parameters and defaults with their units" "wrong:$bad"; fi
bad=""
for kv in t=1/gamma_max x=a u=a*gamma_max h=1/gamma_max; do
	v=$(attr r.h5 "/state/${kv%%=*}/units")
	[ "$v" = "${kv#*=}" ] || bad="$bad ${kv%%=*}='$v'"
done
if [ -z "$bad" ]; then ok "/state datasets carry the units strings of shcap(5)"
else nok "/state datasets carry the units strings of shcap(5)" "wrong:$bad"; fi
for g in scene run state; do
	attrs=$(h5dump -A -g /$g r.h5 | sed -n 's/^   ATTRIBUTE "\([a-z_]*\)".*/\1/p' |
		sed 's/_units$//' | sort -u)
	[ "$g" = state ] && attrs="$attrs t x u h"
	sec=$(sed -n "/^\.Ss Group \/$g /,/^\.S[sh] /p" "$MAN/man5/shcap.5")
	missing=""
	for a in $attrs; do
		echo "$sec" | grep -Eq "^\.(It )?(Va|Pa) .*\<$a\>" || missing="$missing $a"
	done
	if [ -n "$attrs" ] && [ -z "$missing" ]; then
		ok "shcap(5) section /$g documents all $(echo $attrs | wc -w) names written"
	else nok "shcap(5) section /$g documents every name written" "undocumented:$missing"; fi
done
bad=""
for a in steps rejected rhs_evals threads; do
	v=$(attr r.h5 /run/$a)
	case $v in ''|*[!0-9]*) bad="$bad $a='$v'" ;; esac
done
[ "$(attr r.h5 /run/threads)" = 1 ] || bad="$bad threads!=1"
[ "$(attr r.h5 /run/wall_seconds_units)" = s ] || bad="$bad wall_seconds_units"
[ "$(attr r.h5 /run/t_reached)" = 0.7 ] || bad="$bad t_reached"
if [ -z "$bad" ]; then ok "/run: integer counts, threads 1, t_reached 0.7, wall_seconds in s"
else nok "/run: integer counts, threads 1, t_reached 0.7, wall_seconds in s" "wrong:$bad"; fi
qd=$(attr r.h5 /run/quad_degrees)
sum=$(echo "$qd" | tr ' ' '\n' | awk -F: 'NF != 2 || $1 <= last { bad = 1 } { last = $1; s += $2 }
	END { print bad ? "bad" : s }')
if [ "$sum" = $(($(attr r.h5 /run/rhs_evals) + 1)) ]; then
	ok "/run@quad_degrees '$qd': ascending degree:count pairs, one per evaluation"
else nok "/run@quad_degrees: ascending degree:count pairs, one per evaluation" \
	"quad_degrees '$qd' sum '$sum' rhs_evals $(attr r.h5 /run/rhs_evals)"; fi
h5dump -a /history r.h5 | sed -n '/(0):/,/"$/p' > hist.txt
if [ "$(grep -c 'Z shcap-' hist.txt)" -eq 2 ] && grep -q 'Z shcap-mesh -q -p 6 -o m.h5$' hist.txt &&
   grep -q 'Z shcap-step -q --threads 1 --ca 0.2 --t-end 0.7 --dt-out 0.1 -o r.h5 m.h5"' hist.txt
then ok "history: the mesh's line, then the shcap-step command line"
else nok "history: the mesh's line, then the shcap-step command line" "$(cat hist.txt)"; fi

# ---- pipes, files, threads: the same states ----
if "$mesh" -q -p 6 | "$step" -q --threads 1 --ca 0.2 --t-end 0.2 > p.h5 2>err.txt &&
   [ "$(nums p.h5 /state/t | wc -l)" -eq 3 ]; then
	ok "shcap-mesh -p 6 | shcap-step --ca 0.2 --t-end 0.2 > p.h5: 3 states"
else nok "shcap-mesh -p 6 | shcap-step --ca 0.2 --t-end 0.2 > p.h5" "$(cat err.txt)"; fi
run --ca 0.2 --t-end 0.2 -o f.h5 - < m.h5
check "the pipe gives the same /state as a file run from standard input (h5diff, exact)" \
	h5diff p.h5 f.h5 /state /state
"$step" -q --threads 2 --ca 0.2 --t-end 0.2 -o f2.h5 m.h5
check "--threads 1 and --threads 2 give identical /state (h5diff, exact)" \
	h5diff f.h5 f2.h5 /state /state
if [ "$(attr f2.h5 /run/threads)" = 2 ]; then ok "/run@threads records 2"
else nok "/run@threads records 2" "got '$(attr f2.h5 /run/threads)'"; fi

# ---- every method, and what the physics says about the centre ----
for m in imex4 imex3 imex2 rkf45 rkck rk8pd; do
	check "--method $m runs" run --ca 0.2 --t-end 0.5 --dt-out 0.25 --method $m -o $m.h5 m.h5
done
nums imex4.h5 '/state/x[2,0,0;;1,3,49]' > a.txt
for m in imex3 imex2 rkf45 rkck rk8pd; do
	nums $m.h5 '/state/x[2,0,0;;1,3,49]' > b.txt
	d=$(maxdiff a.txt b.txt)
	if le "$d" 1e-4 && [ "$(attr $m.h5 /scene/method)" = $m ]; then
		ok "$m agrees with imex4 at t = 0.5 to $d <= 1e-4 a (tol 1e-5 a a step)"
	else nok "$m agrees with imex4 at t = 0.5 to 1e-4 a" "max difference $d"; fi
done
run --ca 0.21 --t-end 0.5 --dt-out 0.25 -o ca21.h5 m.h5
nums ca21.h5 '/state/x[2,0,0;;1,3,49]' > b.txt
d=$(maxdiff a.txt b.txt)
if le 1e-3 "$d"; then ok "the comparison can fail: Ca 0.21 differs from Ca 0.2 by $d > 1e-3"
else nok "the comparison can fail: Ca 0.21 differs from Ca 0.2 by > 1e-3" "only $d"; fi

check "--no-wall runs" run --ca 0.2 --t-end 0.5 --dt-out 0.25 --no-wall -o nw.h5 m.h5
# c_00 = sqrt(4 pi) x (mean over the parameter sphere), the centre of a centrally
# symmetric shape; unbounded shear carries it with the flow: (H t, H, 0), H = 2, t = 0.5
cx=$(nums nw.h5 '/state/x[2,0,0;;1,1,1]'); cy=$(nums nw.h5 '/state/x[2,1,0;;1,1,1]')
if awk -v x="$cx" -v y="$cy" 'BEGIN { s = sqrt(16 * atan2(1, 1)); dx = x / s - 1; dy = y / s - 2
	exit !(dx < 1e-12 && dx > -1e-12 && dy < 1e-12 && dy > -1e-12) }' &&
   [ "$(attr nw.h5 /scene/wall)" = 0 ]; then
	ok "--no-wall: the centre moves with the shear, (1, 2, 0) at t = 0.5 to 1e-12; /scene@wall 0"
else nok "--no-wall: the centre moves with the shear to 1e-12" "c00: x $cx, y $cy"; fi
cx=$(nums imex4.h5 '/state/x[2,0,0;;1,1,1]'); cy=$(nums imex4.h5 '/state/x[2,1,0;;1,1,1]')
if awk -v x="$cx" -v y="$cy" 'BEGIN { s = sqrt(16 * atan2(1, 1))
	exit !(x / s < 1 - 1e-3 && y / s > 2 + 1e-5) }'; then
	ok "wall at H = 2: the capsule lags the shear (x_c < 1) and moves away (y_c > 2)"
else nok "wall at H = 2: the capsule lags the shear and moves away" "c00: x $cx, y $cy"; fi

check "--law skalak --skalak-c 2 runs" \
	run --ca 0.2 --t-end 0.5 --dt-out 0.25 --law skalak --skalak-c 2 -o sk.h5 m.h5
nums sk.h5 '/state/x[2,0,0;;1,3,49]' > b.txt
d=$(maxdiff a.txt b.txt)
if [ "$(attr sk.h5 /scene/law)" = skalak ] && [ "$(attr sk.h5 /scene/skalak_c)" = 2 ] &&
   le 1e-4 "$d"; then
	ok "skalak: /scene records law and C = 2, and the shape differs from neo-Hookean ($d)"
else nok "skalak: /scene records law and C, shape differs from neo-Hookean" "difference $d"; fi

# --periods: t_end = N 2 pi / W, outputs every T/40 by default
check "--omega 2 --periods 0.25 runs" run --ca 0.2 --omega 2 --periods 0.25 -o per.h5 m.h5
awk 'BEGIN { T = 2 * (4 * atan2(1, 1)) / 2; te = 0.25 * T; dt = T / 40
	for (k = 0; k <= 10; k++) { t = k * dt; if (t > te) t = te; printf "%.17g\n", t } }' > want.txt
nums per.h5 /state/t > got.txt
te=$(h5dump -A 0 -m '%.17g' -a /scene/t_end per.h5 | sed -n 's/^ *(0): //p')
if cmp -s want.txt got.txt && [ "$te" = "$(sed -n '$p' want.txt)" ]; then
	ok "--periods 0.25 at W = 2: t_end = pi/4, 11 states every T/40"
else nok "--periods 0.25 at W = 2: t_end = pi/4, 11 states every T/40" "t_end $te" \
	"$(tr '\n' ' ' < got.txt)"; fi

# ---- messages ----
"$step" --threads 1 --ca 0.2 --t-end 0.2 -o v.h5 m.h5 2>err.txt
if [ "$(wc -l < err.txt)" -eq 1 ] &&
   grep -q '^shcap-step: v.h5: t = 0.2 reached in [0-9]* steps ([0-9]* rejected), [0-9]* evaluations' err.txt
then ok "not a terminal: one summary line on stderr, no progress"
else nok "not a terminal: one summary line on stderr, no progress" "$(cat err.txt)"; fi
# the terms evaluated: in the summary line and in /run@terms, only what the scene uses
if grep -q 'evaluations, [0-9.]* s; terms: single-layer blake-image neo-hookean$' err.txt &&
   [ "$(attr v.h5 /run/terms)" = "single-layer blake-image neo-hookean" ]; then
	ok "the paper's scene: terms 'single-layer blake-image neo-hookean' (summary, /run@terms)"
else nok "the paper's scene: terms single-layer blake-image neo-hookean" "$(cat err.txt)" \
	"/run@terms '$(attr v.h5 /run/terms)'"; fi
"$step" --threads 1 --ca 0.2 --t-end 0.1 --no-wall --law skalak -o nw.h5 m.h5 2>err.txt
if grep -q '; terms: single-layer skalak$' err.txt &&
   [ "$(attr nw.h5 /run/terms)" = "single-layer skalak" ]; then
	ok "--no-wall --law skalak: terms 'single-layer skalak', no image term"
else nok "--no-wall --law skalak: terms 'single-layer skalak'" "$(cat err.txt)" \
	"/run@terms '$(attr nw.h5 /run/terms)'"; fi
"$step" -q --threads 1 --ca 0.2 --t-end 0.2 -o v.h5 m.h5 2>err.txt
if [ ! -s err.txt ]; then ok "-q: nothing on stderr"; else nok "-q: nothing on stderr" "$(cat err.txt)"; fi
if command -v script >/dev/null 2>&1 &&
   script -qec "'$step' --threads 1 --ca 0.2 --t-end 0.2 -o tty.h5 m.h5" /dev/null > tty.txt 2>&1; then
	if grep -q "$(printf '\r')shcap-step: t = 0.2 / 0.2, [0-9]* steps, .* s left" tty.txt &&
	   [ -f tty.h5 ]; then ok "on a terminal: a progress line rewritten after a carriage return"
	else nok "on a terminal: a progress line rewritten after a carriage return" "$(od -c tty.txt | head -5)"; fi
else skip "no script(1) for a terminal"; fi

# ---- -V, --help against the manual (help.txt, man.txt) ----
help_and_version shcap-step
long_options_in_man shcap-step
missing=""
for o in $(grep -o -- '--[a-z][a-z-]*' help.txt | sort -u); do
	sed -n '/^OPTIONS/,/^DATASETS/p' man.txt | grep -- '^     -' | grep -q -- "$o\>" ||
		missing="$missing $o"
done
if [ -z "$missing" ]; then ok "every long option of --help has its entry in OPTIONS of shcap-step(1)"
else nok "every long option of --help has its entry in OPTIONS of shcap-step(1)" "missing:$missing"; fi
missing=""
for o in $(sed -n '/^OPTIONS/,/^DATASETS/p' man.txt | grep -- '^     -' |
	grep -o -- '--[a-z][a-z-]*' | sort -u); do
	grep -q -- "$o" help.txt || missing="$missing $o"
done
if [ -z "$missing" ]; then ok "every option of shcap-step(1) is in --help"
else nok "every option of shcap-step(1) is in --help" "missing:$missing"; fi

echo "1..$n"
