#!/bin/sh
# t0360-estimate: shcap-step --estimate (estimate.h, issue 14) in the paper's scene at
# p 8 (Ca 0.15, Omega 5/3, H 2) to t = 1: the run's own states are those of a run
# without the estimate, bit for bit; /estimate holds a complete companion at degree 4
# that is the run of the same scene from a degree-4 mesh (to 1e-9: the two meshes
# analyse the sphere on different grids), the moved states start at the run's initial
# state and drift from it by the accumulated step errors (measured 2.83e-5 a at the
# last output; the window 1e-5 .. 1e-4 holds it within 3.5x, and a sum a quarter of
# its size falls out of it), and a space factor in (0, 1] at every output; --estimate
# needs p >= 6 (exit 2, no output); a companion stopped by the volume bound moves two degrees up; an
# interrupted run resumes its estimate: /state and the companion bit for
# bit, the moved states to round-off (they are stored as x + G and G is recovered by a
# subtraction); imex2's migration time error at tol 1e-3, which the migration drift
# brings into the estimate, is within 2x below and 30x above it; a partial run is resumed with --estimate exactly when it has one
# (exit 2 otherwise, the partial's states untouched). TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0360
PATH=$BIN:$PATH
OMP_NUM_THREADS=1
export OMP_NUM_THREADS
# to look into OUT.partial while the run holds it open
HDF5_USE_FILE_LOCKING=FALSE
export HDF5_USE_FILE_LOCKING

SCENE="-q --ca 0.15 --omega 1.6666666666666667 --t-end 1 --dt-out 0.1"
check "shcap-mesh -p 8 and -p 4" sh -c 'shcap-mesh -q -p 8 -o m8.h5 && shcap-mesh -q -p 4 -o m4.h5'
check "the scene without the estimate" shcap-step $SCENE -o plain.h5 m8.h5
check "the scene with --estimate" shcap-step $SCENE --estimate -o est.h5 m8.h5
check "its /state is the plain run's, bit for bit (h5diff)" h5diff plain.h5 est.h5 /state /state
if ! h5ls plain.h5/estimate >/dev/null 2>&1; then ok "without --estimate: no /estimate"
else nok "without --estimate: no /estimate"; fi

c=$(attr est.h5 /estimate/complete) s=$(attr est.h5 /estimate/status)
d=$(attr est.h5 /estimate/space_degree) k=$(attr est.h5 /estimate/steps)
if [ "$c" = 1 ] && [ "$s" = complete ] && [ "$d" = 4 ] && [ "${k:-0}" -gt 0 ]; then
	ok "/estimate: complete, space_degree 4, $k companion steps"
else nok "/estimate: complete, space_degree 4" "complete '$c' status '$s' degree '$d' steps '$k'"; fi
h5ls -r est.h5/estimate | tr -s ' ' > got.txt
if grep -q '^/space/x Dataset {11/Inf, 3, 25}' got.txt && grep -q '^/time/x Dataset {11/Inf, 3, 81}' got.txt &&
   grep -q '^/space_factor Dataset {11/Inf}' got.txt; then
	ok "the companion's 11 states at degree 4 (25 coefficients), the moved ones at 8, 11 factors"
else nok "the companion's and the moved states' shapes" "$(cat got.txt)"; fi

# the companion is the scene run at degree 4 (no top-degree limit: --max-top-energy 1)
check "the scene from the degree-4 mesh" shcap-step $SCENE --max-top-energy 1 -o c4.h5 m4.h5
check "the companion is that run, to 1e-9 (h5diff -d)" h5diff -d 1e-9 c4.h5 est.h5 /state/x /estimate/space/x
# row 0 of the moved states is the initial state; the last differs by the step errors
h5dump -A 0 -y -w 0 -m '%.17g' -d '/state/x' est.h5 | sed -n '/DATA {/,/}/p' | tr ',' '\n' | grep '[0-9]' > x.txt
h5dump -A 0 -y -w 0 -m '%.17g' -d '/estimate/time/x' est.h5 | sed -n '/DATA {/,/}/p' | tr ',' '\n' | grep '[0-9]' > xg.txt
paste x.txt xg.txt | awk -v nc=243 '{ d = $2 - $1; d = d < 0 ? -d : d; r = int((NR - 1) / nc)
	if (r == 0 && d > m0) m0 = d; if (r == 10 && d > m1) m1 = d }
	END { printf "row 0: %.3g, last row: %.3g\n", m0, m1; exit !(NR == 11 * nc && m0 == 0 && m1 > 1e-5 && m1 < 1e-4) }' > log
report $? "moved states: row 0 the initial state, the last $(cat log)"
h5dump -A 0 -y -w 0 -d /estimate/space_factor est.h5 | sed -n '/DATA {/,/}/p' | tr ',' '\n' | grep '[0-9]' |
	awk '{ n++; if (!($1 > 0 && $1 <= 1)) bad++ } END { exit !(n == 11 && !bad) }'
report $? "space factors: 11, each in (0, 1]"

# a companion that stops (here on a volume bound its degree cannot keep, 1e-5) moves
# two degrees up, records why, and its space factors follow it
check "the scene with --estimate and --max-volume-drift 1e-5" \
	shcap-step $SCENE --estimate --max-volume-drift 1e-5 -o up.h5 m8.h5
d=$(attr up.h5 /estimate/space_degree) c=$(attr up.h5 /estimate/complete) w=$(attr up.h5 /estimate/moved_up)
case $w in *"volume drift"*) w=1 ;; *) w=0 ;; esac
if [ "$d" = 6 ] && [ "$c" = 1 ] && [ $w = 1 ]; then
	ok "the companion moved up to degree 6 (the volume bound stopped degree 4), complete"
else nok "the companion moved up to degree 6, complete" "degree '$d' complete '$c' $(attr up.h5 /estimate/moved_up)"; fi
check "shcap-mesh -p 6" shcap-mesh -q -p 6 -o m6.h5
check "the scene from the degree-6 mesh" shcap-step $SCENE --max-top-energy 1 --max-volume-drift 1e-5 -o c6.h5 m6.h5
check "the moved-up companion is that run, to 1e-9 (h5diff -d)" h5diff -d 1e-9 c6.h5 up.h5 /state/x /estimate/space/x
if ! h5diff -q est.h5 up.h5 /estimate/space_factor /estimate/space_factor >/dev/null 2>&1 &&
   [ "$(h5ls up.h5/estimate/space_factor | sed -n 's/.*{\([0-9]*\)\/Inf}.*/\1/p')" = 11 ]; then
	ok "its 11 space factors rewritten for degree 6"
else nok "its 11 space factors rewritten for degree 6"; fi

# the migration the shape's time error drives (the drift at x + G): imex2 at tol 1e-3 over
# two periods, its translation's time error (the y coefficient of degree 0, from t = 0
# to the last output) against the same run at imex4, tol 1e-6 (whose own error there
# is 7.7e-6, 0.4 % of the difference). Measured: true/estimate 0.61, estimate 1.6x the
# true; without the drift the estimate was 1/8 of the true error. Bound: the issue's 2x
# either way below, 30x above. The true error itself, 1.84e-3 a (382 steps), is the
# error control's: at most 3x that. (The step's error measured 30x too small, stepper.c
# in a scratch copy, stops this run on the volume bound at t = 6.5; accepting steps 30x
# above --tol changes nothing that matters, 377 steps and 2.12e-3, as the step
# proposal already aims at --tol.)
TWO="-q --threads 1 --ca 0.15 --omega 1.6666666666666667 --t-end 7.54 --dt-out 0.1"
check "imex2 --tol 1e-3 --estimate, two periods" shcap-step $TWO --method imex2 --tol 1e-3 --estimate -o i2.h5 m8.h5
check "imex4 --tol 1e-6, two periods" shcap-step $TWO --method imex4 --tol 1e-6 -o i4.h5 m8.h5
y0() { h5dump -A 0 -y -w 0 -m '%.17g' -d "$2" -s "$3,1,0" -c 1,1,1 "$1" | sed -n '/DATA {/,/}/p' | tr ',' '\n' | grep '[0-9]'; }
last=$(($(states i2.h5) - 1))
echo "$(y0 i2.h5 /state/x 0) $(y0 i2.h5 /state/x $last) $(y0 i2.h5 /estimate/time/x 0)" \
     "$(y0 i2.h5 /estimate/time/x $last) $(y0 i4.h5 /state/x 0) $(y0 i4.h5 /state/x $last)" |
	awk '{ tr = ($2 - $1) - ($6 - $5); es = ($4 - $3) - ($2 - $1); tr = tr < 0 ? -tr : tr
	       es = es < 0 ? -es : es; printf "true %.3g, estimate %.3g", tr, es
	       exit !(NF == 6 && tr > 0 && tr <= 2 * es && es <= 30 * tr && tr <= 5.5e-3) }' > log
report $? "imex2's migration time error within the estimate's bounds, and at most 5.5e-3 a (measured 1.84e-3): $(cat log)"

# degree below 6: refused before any work
check "shcap-mesh -p 5" shcap-mesh -q -p 5 -o m5.h5
if exits_with 2 "needs a mesh of degree p >= 6" shcap-step $SCENE --estimate -o low.h5 m5.h5 &&
   [ ! -e low.h5 ] && [ ! -e low.h5.partial ]; then ok "--estimate at p 5: exit 2, no output"
else nok "--estimate at p 5: exit 2, no output" "$(cat log)"; fi

# ---- interrupted and resumed ----
LONG="-q --threads 1 --ca 0.15 --omega 1.6666666666666667 --t-end 3 --dt-out 0.1"
check "the uninterrupted run with --estimate to t = 3" shcap-step $LONG --estimate -o full.h5 m8.h5
shcap-step $LONG --estimate -o k.h5 m8.h5 2>k.err & pid=$!
i=0
while [ "$(states k.h5.partial)" -lt 5 ] && [ $i -lt 400 ]; do sleep 0.05; i=$((i + 1)); done
kill -KILL $pid 2>/dev/null; wait $pid 2>/dev/null
if [ -f k.h5.partial ] && [ ! -e k.h5 ]; then
	ok "SIGKILL after $(states k.h5.partial) states: k.h5.partial left"
	cp k.h5.partial keep.h5
	if exits_with 2 "resume it with --estimate" shcap-step $LONG --resume -o k.h5 &&
	   h5diff keep.h5 k.h5.partial /state /state >/dev/null 2>&1 &&
	   h5diff keep.h5 k.h5.partial /estimate /estimate >/dev/null 2>&1; then ok "--resume without --estimate: exit 2, the partial untouched"
	else nok "--resume without --estimate: exit 2, the partial untouched" "$(cat log)"; fi
	check "--resume --estimate completes it" shcap-step $LONG --estimate --resume -o k.h5
	check "resumed /state identical to the uninterrupted run (h5diff, exact)" h5diff full.h5 k.h5 /state /state
	check "resumed companion identical (h5diff, exact)" h5diff full.h5 k.h5 /estimate/space /estimate/space
	check "resumed moved states equal to round-off (h5diff -d 1e-13)" \
		h5diff -d 1e-13 full.h5 k.h5 /estimate/time /estimate/time
	check "resumed space factors identical" h5diff full.h5 k.h5 /estimate/space_factor /estimate/space_factor
else
	nok "SIGKILL: the run left its partial file" "$(cat k.err)"
fi
shcap-step $LONG -o n.h5 m8.h5 2>n.err & pid=$!
i=0
while [ "$(states n.h5.partial)" -lt 3 ] && [ $i -lt 400 ]; do sleep 0.05; i=$((i + 1)); done
kill -KILL $pid 2>/dev/null; wait $pid 2>/dev/null
cp n.h5.partial keep.h5 2>/dev/null
if exits_with 2 "the run has no estimate" shcap-step $LONG --estimate --resume -o n.h5 &&
   h5diff keep.h5 n.h5.partial /state /state >/dev/null 2>&1 &&
   ! h5ls n.h5.partial/estimate >/dev/null 2>&1; then ok "--resume --estimate of a run without one: exit 2, the partial untouched"
else nok "--resume --estimate of a run without one: exit 2, the partial untouched" "$(cat log)"; fi

echo "1..$n"
[ "$failed" -eq 0 ]
