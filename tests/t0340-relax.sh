#!/bin/sh
# Relaxation without flow (shcap-step --flow none): an ellipsoidal capsule around its
# reference sphere, above the wall, relaxes: D falls at every output, the volume is kept,
# /scene says flow none with Ca 1 and Omega 0, and every time and velocity of /scene,
# /state, /run and /moments is in units mu*a/Gs and Gs/mu (Delta N in Gs/a); the shear
# rate of /moments is 0. --ca, --omega, --periods and an unknown flow are usage errors;
# shcap-lag refuses the moments (no shear to lag behind); a resume must keep the flow;
# a run of the paper's scene is unchanged (its /scene@flow is shear, and a file without
# the attribute, as written before it existed, reads as shear); a drop's files name
# sigma as the unit of tension. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0340

"$mesh" -q -p 6 --shape ellipsoid:1.1,0.95,0.957 -o e.h5 || { echo "Bail out! shcap-mesh failed"; exit 1; }
check "shcap-step --flow none --t-end 2 --dt-out 0.5 (an ellipsoid relaxing above the wall)" \
	"$step" -q --threads 1 --flow none --t-end 2 --dt-out 0.5 -o r.h5 e.h5
check "shcap-moments of the relaxation" "$moments" -q -o m.h5 r.h5

if [ "$(attr r.h5 /scene/flow)" = none ] && [ "$(attr r.h5 /scene/ca)" = 1 ] &&
   [ "$(attr r.h5 /scene/omega)" = 0 ]; then
	ok "/scene: flow none, ca 1, omega 0"
else nok "/scene: flow none, ca 1, omega 0" "flow '$(attr r.h5 /scene/flow)' ca $(attr r.h5 /scene/ca)"; fi
u="$(attr r.h5 /scene/t_end_units) $(attr r.h5 /scene/dt_out_units) $(attr r.h5 /state/t/units)"
u="$u $(attr r.h5 /state/u/units) $(attr r.h5 /run/t_reached_units) $(attr m.h5 /moments/t/units)"
u="$u $(attr m.h5 /moments/velocity/units) $(attr m.h5 /moments/dN/units)"
if [ "$u" = "mu*a/Gs mu*a/Gs mu*a/Gs Gs/mu mu*a/Gs mu*a/Gs Gs/mu Gs/a" ]; then
	ok "units: times mu*a/Gs, velocities Gs/mu, Delta N Gs/a"
else nok "units: times mu*a/Gs, velocities Gs/mu, Delta N Gs/a" "$u"; fi

"$moments" -q --tsv r.h5 > m.tsv 2>err.txt || nok "shcap-moments --tsv" "$(cat err.txt)"
# columns t, gamma, volume and d_taylor by name
awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	{ g = $c["gamma"]; v = $c["volume"]; d = $c["d_taylor"]
	  if (g != 0) bad = bad " gamma " g
	  if (NR == 2) v0 = v; else if (v / v0 - 1 > 1e-5 || v / v0 - 1 < -1e-5) bad = bad " volume " v
	  if (NR > 2 && !(d < dp)) bad = bad " D " d " after " dp
	  dp = d; n++ }
	END { if (n != 5) bad = bad " " n " states"; if (bad != "") { print bad; exit 1 } }' m.tsv > log
report $? "5 states: shear rate 0, D falls at every output, volume kept to 1e-5"

usage_error shcap-step "--flow none has no shear" --flow none --ca 0.1 e.h5
usage_error shcap-step "--flow none has no shear" --flow none --omega 1 e.h5
usage_error shcap-step "--flow none has no shear" --flow none --periods 2 e.h5
usage_error shcap-step "--flow: expected shear or none, got 'stokes'" --flow stokes --ca 0.1 e.h5
usage_error shcap-step "--ca is required" --flow shear e.h5

if exits_with 1 "shcap-lag: m.h5: /scene@flow is 'none': a run without shear" "$lag" -q m.h5; then
	ok "shcap-lag refuses the moments of a relaxation: exit 1, '$(cat log)'"
else nok "shcap-lag refuses the moments of a relaxation (exit 1)" "$(cat log)"; fi

# a resume keeps the flow: the relaxation cut short, resumed in shear, is refused
cp r.h5 s.h5.partial
if exits_with 2 "flow none (given shear)" "$step" -q --threads 1 --ca 1 --t-end 2 --dt-out 0.5 \
	--resume -o s.h5; then
	ok "--resume of a relaxation in shear: refused, exit 2, naming the flow"
else nok "--resume of a relaxation in shear: refused, exit 2" "$(cat log)"; fi

# the paper's scene is still shear; a file without /scene@flow (older) reads as shear
"$mesh" -q -p 6 -o s.h5 && "$step" -q --threads 1 --ca 0.2 --t-end 0.2 -o p.h5 s.h5 ||
	echo "Bail out! the shear run failed"
if [ "$(attr p.h5 /scene/flow)" = shear ] && [ "$(attr p.h5 /state/t/units)" = 1/gamma_max ]; then
	ok "a shear run: /scene@flow shear, times in 1/gamma_max"
else nok "a shear run: /scene@flow shear, times in 1/gamma_max" "$(attr p.h5 /scene/flow)"; fi
craft=$TESTBIN/craft
if [ -x "$craft" ] && "$craft" attr-delete p.h5 old.h5 /scene flow &&
   "$moments" -q --tsv p.h5 > a.tsv && "$moments" -q --tsv old.h5 > b.tsv && cmp -s a.tsv b.tsv; then
	ok "a run without /scene@flow (older files) reads as shear: the same moments"
else nok "a run without /scene@flow reads as shear" "$(diff a.tsv b.tsv 2>&1 | head -3)"; fi

# a drop (--law tension): tensions in units of sigma wherever a unit names them
"$step" -q --threads 1 --ca 0.1 --law tension --t-end 0.2 -o d.h5 s.h5 2>err.txt &&
	"$moments" -q -o dm.h5 d.h5 && "$export_" -q -o d.xmf d.h5 ||
	nok "a drop: shcap-step --law tension, moments, export" "$(cat err.txt)"
u="$(attr d.h5 /run/terms); $(attr dm.h5 /moments/stresslet/units)"
u="$u $(attr d.fields.h5 /surface/000000/tension/units) $(attr d.fields.h5 /surface/000000/load/units)"
if [ "$u" = "single-layer blake-image tension; sigma*a^2 sigma sigma/a" ]; then
	ok "a drop: terms '... tension', stresslet in sigma*a^2, tension sigma, load sigma/a"
else nok "a drop: terms and units in sigma" "$u"; fi

echo "1..$n"
