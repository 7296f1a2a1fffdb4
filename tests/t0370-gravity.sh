#!/bin/sh
# shcap-step --gravity GX,GY,GZ: a density difference (lib/capsule.c, the hydrostatic
# part of the traction jump). G = 0 computes nothing: the states are bit-identical to a
# run without the option and /run@terms names no gravity; /scene@gravity records G (a
# vector of 3, units 1), a file without it (older) reads as 0; a capsule without flow
# and without a wall settles at the rigid sphere's Stokes velocity (2/9)|G| (units
# Gs/mu), shcap-moments' velocity saying so; a settling run killed and resumed gives the
# states of the uninterrupted run bit for bit; malformed vectors, NaN, |G| beyond 100,
# a resume with another G and a damaged /scene@gravity are refused. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0370
HDF5_USE_FILE_LOCKING=FALSE
export HDF5_USE_FILE_LOCKING

"$mesh" -q -p 6 -o s.h5 || { echo "Bail out! shcap-mesh failed"; exit 1; }

# ---- G = 0 is today's scene, bit for bit ----
"$step" -q --threads 1 --ca 0.2 --t-end 0.3 --dt-out 0.1 -o a.h5 s.h5 &&
	"$step" -q --threads 1 --ca 0.2 --t-end 0.3 --dt-out 0.1 --gravity 0,0,0 -o b.h5 s.h5 ||
	echo "Bail out! the shear runs failed"
check "--gravity 0,0,0: /state bit-identical to a run without the option (h5diff, exact)" \
	h5diff a.h5 b.h5 /state /state
if [ "$(attr b.h5 /run/terms)" = "single-layer blake-image neo-hookean" ] &&
   [ "$(attr b.h5 /run/rhs_evals)" = "$(attr a.h5 /run/rhs_evals)" ]; then
	ok "--gravity 0,0,0: terms 'single-layer blake-image neo-hookean', the same evaluations"
else nok "--gravity 0,0,0: no gravity term" "$(attr b.h5 /run/terms)"; fi
u="$(attr a.h5 /scene/gravity) $(attr a.h5 /scene/gravity_units)"
if [ "$u" = "0, 0, 0 1" ]; then ok "/scene@gravity: 0, 0, 0 (units 1) without the option"
else nok "/scene@gravity: 0, 0, 0 (units 1)" "$u"; fi
craft=$TESTBIN/craft
if [ -x "$craft" ] && "$craft" attr-delete a.h5 old.h5 /scene gravity &&
   "$moments" -q --tsv a.h5 > a.tsv && "$moments" -q --tsv old.h5 > o.tsv && cmp -s a.tsv o.tsv
then ok "a run without /scene@gravity (older files) reads as G = 0"
else nok "a run without /scene@gravity reads as G = 0" "$(diff a.tsv o.tsv 2>&1 | head -3)"; fi

# ---- bad input ----
usage_error shcap-step "--gravity" --ca 0.2 --gravity 0,-1 s.h5
usage_error shcap-step "--gravity" --ca 0.2 --gravity 0,-1,0,0 s.h5
usage_error shcap-step "--gravity" --ca 0.2 --gravity 0,,-1 s.h5
usage_error shcap-step "--gravity" --ca 0.2 --gravity 'a,b,c' s.h5
usage_error shcap-step "--gravity" --ca 0.2 --gravity 0,nan,0 s.h5
usage_error shcap-step "--gravity" --ca 0.2 --gravity 0,-inf,0 s.h5
usage_error shcap-step "--gravity" --ca 0.2 --gravity '0,-1,0 ' s.h5
usage_error shcap-step "beyond 100" --ca 0.2 --gravity 80,-80,0 s.h5
if [ -x "$craft" ] && "$craft" attr a.h5 bad.h5 /scene gravity 1 &&
   exits_with 1 "gravity" "$moments" -q -o m.h5 bad.h5; then
	ok "a /scene@gravity of one value instead of three: shcap-moments exit 1 naming it"
else nok "a damaged /scene@gravity: exit 1" "$(cat log)"; fi

# ---- settling without flow and without a wall: (2/9) |G| ----
"$step" -q --threads 1 --flow none --no-wall --gravity 0,-0.05,0 --t-end 8 --dt-out 1 \
	-o c.h5 s.h5 2>err.txt || nok "a settling run" "$(cat err.txt)"
u="$(attr c.h5 /scene/gravity) $(attr c.h5 /run/terms)"
if [ "$u" = "0, -0.05, 0 single-layer neo-hookean gravity" ]; then
	ok "--gravity 0,-0.05,0: recorded, term 'gravity'"
else nok "--gravity 0,-0.05,0: recorded and named" "$u"; fi
"$moments" -q --tsv c.h5 > c.tsv
# measured 0.011111431 against 0.011111111 (3e-5 rel, the capsule's O(G^2) deformation)
if near "$(tsv_col c.tsv velocity_y 8)" -0.0111111111 3e-6; then
	report 0 "shcap-moments: the capsule settles at -(2/9) 0.05 = -0.011111 Gs/mu at t = 7 (to 3e-6)"
else report 1 "shcap-moments: the capsule settles at (2/9) |G|"; fi
if near "$(tsv_col c.tsv velocity_x 8)" 0 1e-12 && near "$(tsv_col c.tsv velocity_z 8)" 0 1e-12
then ok "and only along G (x, z velocities below 1e-12)"
else nok "only along G" "$(cat log)"; fi

# ---- a settling run killed and resumed: bit for bit ----
SCENE="--threads 1 --ca 0.15 --gravity 0,-0.1,0 --t-end 2 --dt-out 0.1"
"$mesh" -q -p 8 -o m8.h5
"$step" -q $SCENE -o full.h5 m8.h5 || nok "the uninterrupted settling run"
"$step" -q $SCENE -o r.h5 m8.h5 2>/dev/null & pid=$!
wait_states r.h5 3
kill -KILL $pid 2>/dev/null; wait $pid 2>/dev/null; pid=
k=$(states r.h5.partial)
if [ "$k" -ge 3 ] && [ "$k" -lt 21 ] && "$step" -q $SCENE --resume -o r.h5 2>err.txt &&
   h5diff full.h5 r.h5 /state /state >diff.txt 2>&1; then
	ok "a settling run killed after $k states and resumed: /state bit-identical to the uninterrupted run"
else nok "a settling run killed and resumed: bit-identical" "states $k" "$(cat err.txt diff.txt | head -5)"; fi
cp full.h5 d.h5.partial
if exits_with 2 "gravity 0,-0.1,0 (given 0,-0.2,0)" "$step" -q --threads 1 --ca 0.15 \
	--gravity 0,-0.2,0 --t-end 2 --dt-out 0.1 --resume -o d.h5; then
	ok "--resume of a settling run with another --gravity: refused, exit 2, naming gravity"
else nok "--resume with another --gravity: refused, exit 2" "$(cat log)"; fi
if exits_with 2 "gravity 0,-0.1,0 (given 0,0,0)" "$step" -q --threads 1 --ca 0.15 \
	--t-end 2 --dt-out 0.1 --resume -o d.h5; then
	ok "--resume of a settling run without --gravity: refused, exit 2"
else nok "--resume without --gravity: refused, exit 2" "$(cat log)"; fi
echo "1..$n"
[ "$failed" -eq 0 ]
