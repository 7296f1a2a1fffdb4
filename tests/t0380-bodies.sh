#!/bin/sh
# shcap-step with several bodies (lib/bodies.c): a pair runs through the paper's scene,
# /state holds both bodies ([nt][6][ncoef] at p 6) and the smallest gap of each output;
# one body placed with --at is today's run bit for bit; a pair driven together stops at
# --contact-gap with exit 3, naming the pair, its states kept and none closer than the
# gap; a pair run killed and resumed is the uninterrupted run bit for bit; --estimate;
# the ingredients compose with two bodies (drops, no wall, no flow, bending, gravity,
# red cells); with lambda != 1 the coupled equation (capsules, drops, red cells with
# bending, no wall), its sweeps recorded. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0380
HDF5_USE_FILE_LOCKING=FALSE
export HDF5_USE_FILE_LOCKING

"$mesh" -q -p 6 --at -2,2,0 --at 2,2,0 -o pair.h5 &&
	"$mesh" -q -p 6 -o one.h5 && "$mesh" -q -p 6 --at 0,2,0 -o at.h5 ||
	{ echo "Bail out! shcap-mesh failed"; exit 1; }
PAPER="--threads 1 --ca 0.15 --omega 1.6667 --t-end 0.6 --dt-out 0.2"

# ---- a pair in the paper's scene ----
if "$step" -q $PAPER -o run.h5 pair.h5 2>err.txt; then ok "a pair 4 a apart runs (p 6)"
else nok "a pair 4 a apart runs" "$(cat err.txt)"; fi
shape=$(h5ls run.h5/state/x | sed -n 's/.*{\([0-9]*\/Inf, [0-9]*, [0-9]*\)}.*/\1/p')
if [ "$shape" = "4/Inf, 6, 49" ]; then ok "/state/x holds both bodies: [4][6][49]"
else nok "/state/x of two bodies" "$shape"; fi
gaps=$(h5dump -d /state/gap run.h5 | sed -n 's/^ *(0): //p')
first=${gaps%%,*}
if [ "$(attr run.h5 /run/terms)" = "single-layer blake-image neo-hookean pair-interaction" ] &&
   [ "$(attr run.h5 /run/bodies)" = 2 ] && near "$first" 2 1e-12; then
	ok "terms name the pair interaction, /run@bodies 2, the initial gap 2 a exactly"
else nok "the pair run's record" "$(attr run.h5 /run/terms)" "$gaps" "$(cat log 2>/dev/null)"; fi
if [ "$(h5dump -d /state/gap_pair run.h5 | sed -n 's/^ *(0,0): //p')" = "1, 2," ]; then
	ok "/state/gap_pair names bodies 1 and 2"
else nok "/state/gap_pair" "$(h5dump -d /state/gap_pair run.h5 | head -20)"; fi

# ---- one body placed with --at is today's run ----
"$step" -q $PAPER -o a.h5 at.h5 && "$step" -q $PAPER -o b.h5 one.h5 ||
	nok "one-body runs"
check "one body at --at 0,2,0: /state bit-identical to the default mesh's run" \
	h5diff a.h5 b.h5 /state /state
if ! h5ls a.h5/state/gap >/dev/null 2>&1 && [ "$(attr a.h5 /run/terms)" = \
   "single-layer blake-image neo-hookean" ]; then ok "one body: no gap dataset, no pair term"
else nok "one body: no gap dataset, no pair term" "$(attr a.h5 /run/terms)"; fi

# ---- contact: the upper capsule overtakes the lower one ----
"$mesh" -q -p 6 --at -1.3,3,0 --at 1.3,1.8,0 -o close.h5 || nok "the close pair's mesh"
if exits_with 3 "contact: bodies 1 and 2" "$step" -q --threads 1 --ca 0.1 --t-end 4 \
	--dt-out 0.1 --contact-gap 0.3 -o c.h5 close.h5; then
	ok "a pair driven together stops at --contact-gap 0.3 with exit 3, naming the pair"
else nok "a contact stops with exit 3" "$(cat log)"; fi
k=$(states c.h5.partial)
low=$(h5dump -d /state/gap c.h5.partial 2>/dev/null |
	awk '/DATA [{]/ { d = 1; next } d && /[}]/ { exit } d' | sed 's/([0-9]*)://' |
	tr ',' '\n' | awk 'NF { if (m == "" || $1 < m) m = $1 } END { print m }')
if [ "$k" -ge 2 ] && [ -n "$low" ] && awk -v g="$low" 'BEGIN { exit !(g >= 0.3) }' &&
   grep -q "states up to" log; then
	ok "its $k states are kept in c.h5.partial, the closest at gap $low >= 0.3"
else nok "the states before the contact kept" "states $k, gap $low" "$(cat log)"; fi

# ---- killed and resumed: bit for bit ----
SCENE="--threads 1 --ca 0.15 --t-end 1.5 --dt-out 0.1"
"$step" -q $SCENE -o full.h5 pair.h5 || nok "the uninterrupted pair run"
"$step" -q $SCENE -o r.h5 pair.h5 2>/dev/null & pid=$!
wait_states r.h5 3
kill -KILL $pid 2>/dev/null; wait $pid 2>/dev/null; pid=
k=$(states r.h5.partial)
if [ "$k" -ge 3 ] && [ "$k" -lt 16 ] && "$step" -q $SCENE --resume -o r.h5 2>err.txt &&
   h5diff full.h5 r.h5 /state /state >diff.txt 2>&1; then
	ok "a pair run killed after $k states and resumed: /state bit-identical"
else nok "a pair run killed and resumed" "states $k" "$(cat err.txt diff.txt | head -5)"; fi

# ---- the error estimate ----
if "$step" -q --threads 1 --ca 0.15 --t-end 0.4 --dt-out 0.2 --estimate -o e.h5 pair.h5 \
	2>err.txt && [ "$(attr e.h5 /estimate/complete)" = 1 ] &&
   [ "$(h5ls e.h5/estimate/space/x | sed -n 's/.*{[0-9]*\/Inf, \([0-9]*\), .*/\1/p')" = 6 ]
then ok "--estimate with two bodies: complete, its companion holds both"
else nok "--estimate with two bodies" "$(cat err.txt)" "$(h5ls -r e.h5 | head)"; fi

# ---- every ingredient with two bodies ----
"$mesh" -q -p 6 --shape rbc --at -2.2,2,0 --at 2.2,2,0 -o rbc.h5 || nok "the red cells' mesh"
compose() { # DESCRIPTION TERMS MESH OPTIONS...
	_d=$1 _terms=$2 _m=$3
	shift 3
	if "$step" -q --threads 1 --t-end 0.2 --dt-out 0.1 "$@" -o x.h5 "$_m" 2>err.txt &&
	   [ "$(attr x.h5 /run/terms)" = "$_terms" ]; then ok "two bodies: $_d"
	else nok "two bodies: $_d" "$(cat err.txt)" "$(attr x.h5 /run/terms)"; fi
}
compose "drops" "single-layer blake-image tension pair-interaction" pair.h5 \
	--ca 0.1 --law tension
compose "no wall" "single-layer neo-hookean pair-interaction" pair.h5 --ca 0.1 --no-wall
compose "no flow, settling" "single-layer blake-image neo-hookean gravity pair-interaction" \
	pair.h5 --flow none --gravity 0,-0.1,0
compose "bending" "single-layer blake-image neo-hookean helfrich pair-interaction" pair.h5 \
	--ca 0.1 --bending 0.01
compose "red cells, Skalak" "single-layer blake-image skalak pair-interaction" rbc.h5 \
	--ca 0.1 --law skalak
# ---- a viscosity contrast: the coupled equation of both bodies ----
compose "capsules, lambda 5" \
	"single-layer double-layer blake-image neo-hookean pair-interaction pair-double-layer" \
	pair.h5 --ca 0.1 --lambda 5
if [ "$(attr x.h5 /run/sweeps)" -ge "$(attr x.h5 /run/rhs_evals)" ] &&
   [ "$(attr x.h5 /run/solves)" -ge "$(( 2 * $(attr x.h5 /run/sweeps) ))" ]; then
	ok "lambda 5: /run@sweeps $(attr x.h5 /run/sweeps) for $(attr x.h5 /run/rhs_evals) \
evaluations (at most $(attr x.h5 /run/sweeps_max) in one), a solve per body a sweep"
else nok "lambda 5: /run@sweeps" "$(attr x.h5 /run/sweeps)" "$(attr x.h5 /run/solves)"; fi
compose "drops, lambda 0.2" \
	"single-layer double-layer blake-image tension pair-interaction pair-double-layer" \
	pair.h5 --ca 0.1 --law tension --lambda 0.2
compose "red cells, Skalak, bending, lambda 5" "single-layer double-layer blake-image \
skalak helfrich pair-interaction pair-double-layer" rbc.h5 --ca 0.1 --law skalak \
	--bending 0.01 --lambda 5
compose "no wall, lambda 5" \
	"single-layer double-layer neo-hookean pair-interaction pair-double-layer" pair.h5 \
	--ca 0.1 --no-wall --lambda 5
echo "1..$n"
[ "$failed" -eq 0 ]
