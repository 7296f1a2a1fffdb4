#!/bin/sh
# shcap-step interrupted and resumed (p = 8, Ca = 0.15, steady shear to t = 3, a state
# every 0.1): SIGTERM, SIGINT and SIGHUP stop the run with exit 4, no OUT, and an
# OUT.partial whose states are those of an uninterrupted run and whose /run@status says
# 'interrupted'; --resume with the same options completes it to /state identical, bit for
# bit, to the uninterrupted run, and removes OUT.partial; so does a run killed with
# SIGKILL; --resume refuses other parameters and a missing partial, leaving the partial
# untouched (exit 2), and an end before the last stored state; a resumed run may end at
# another t_end. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
# the background run (pid) is killed at exit
scratch t0310
# to look into OUT.partial while the run holds it open
HDF5_USE_FILE_LOCKING=FALSE
export HDF5_USE_FILE_LOCKING

SCENE="--threads 1 --ca 0.15 --t-end 3 --dt-out 0.1"
# start OUT: the scene in the background, into OUT(.partial); sets pid
start() { "$step" -q $SCENE -o "$1" m.h5 2>"$1.err" & pid=$!; }
# resume OUT WHAT: one test: --resume of the scene into OUT exits 0, leaves OUT and no
# OUT.partial
resume() {
	"$step" -q $SCENE --resume -o "$1" 2>err.txt
	rc=$?
	if [ $rc -eq 0 ] && [ -f "$1" ] && [ ! -e "$1.partial" ]; then
		ok "$2: exit 0, $1 there, $1.partial gone"
	else nok "$2: exit 0, $1 there, $1.partial gone" "exit $rc" "$(cat err.txt)"; fi
}
# first K rows of /state/x and /state/t of a file, as text
rows() {
	h5dump -A 0 -y -w 0 -m '%.17g' -d "/state/t[0;;$2]" -d "/state/x[0,0,0;;$2,3,81]" "$1" |
		sed -n '/DATA {/,/}/p'
}

check "shcap-mesh -p 8 -o m.h5" "$mesh" -q -p 8 -o m.h5
t0=$(date +%s)
check "the uninterrupted run: shcap-step $SCENE -o full.h5 m.h5" \
	"$step" -q $SCENE -o full.h5 m.h5
t1=$(date +%s)
echo "# the uninterrupted run took about $((t1 - t0)) s"
nfull=$(states full.h5)
if [ "$nfull" -eq 31 ]; then ok "full.h5 holds 31 states (t = 0, 0.1, ..., 3)"
else nok "full.h5 holds 31 states (t = 0, 0.1, ..., 3)" "it holds $nfull"; fi

# ---- SIGTERM, then --resume ----
start a.h5
if wait_states a.h5 2; then
	kill -TERM $pid; wait $pid; rc=$?; pid=
	k=$(states a.h5.partial); s=$(attr a.h5.partial /run/status)
	if [ $rc -eq 4 ] && [ ! -e a.h5 ] && [ -f a.h5.partial ] && [ "$k" -ge 2 ] &&
	   [ "$k" -lt "$nfull" ]; then
		ok "SIGTERM after $k states: exit 4, no a.h5, a.h5.partial kept"
	else nok "SIGTERM: exit 4, no a.h5, a.h5.partial kept" "exit $rc, $k states" "$(cat a.h5.err)"; fi
	case $s in interrupted*) ok "/run@status of the partial says '$s'" ;;
	*) nok "/run@status of the partial says interrupted" "got '$s'" ;; esac
	if [ "$(attr a.h5.partial /state/complete)" = 0 ]; then ok "/state@complete of the partial is 0"
	else nok "/state@complete of the partial is 0"; fi
	if grep -q "^shcap-step: a.h5: interrupted at t = " a.h5.err &&
	   grep -q "kept in a.h5.partial (continue with --resume)" a.h5.err; then
		ok "stderr says interrupted and how to continue"
	else nok "stderr says interrupted and how to continue" "$(cat a.h5.err)"; fi
	rows a.h5.partial "$k" > p.txt; rows full.h5 "$k" > f.txt
	if [ -s p.txt ] && cmp -s p.txt f.txt; then
		ok "the $k states kept are those of the uninterrupted run, bit for bit"
	else nok "the $k states kept are those of the uninterrupted run, bit for bit"; fi
	resume a.h5 "--resume"
	check "resumed /state/t identical to the uninterrupted run (h5diff, exact)" \
		h5diff full.h5 a.h5 /state/t /state/t
	check "resumed /state/x identical to the uninterrupted run (h5diff, exact)" \
		h5diff full.h5 a.h5 /state/x /state/x
	check "all of /state, and /scene, identical (h5diff, exact)" \
		sh -c 'h5diff full.h5 a.h5 /state /state && h5diff full.h5 a.h5 /scene /scene'
	if [ "$(attr a.h5 /run/status)" = complete ] && [ "$(attr a.h5 /state/complete)" = 1 ]; then
		ok "resumed: /run@status 'complete', /state@complete 1"
	else nok "resumed: /run@status 'complete', /state@complete 1"; fi
	h5dump -a /history a.h5 | sed -n '/(0):/,/"$/p' > hist.txt
	if [ "$(grep -c 'Z shcap-' hist.txt)" -eq 3 ] &&
	   grep -q "Z shcap-step -q $SCENE --resume -o a.h5\"" hist.txt; then
		ok "history: mesh, run, and the --resume line"
	else nok "history: mesh, run, and the --resume line" "$(cat hist.txt)"; fi
else
	kill -KILL $pid 2>/dev/null; wait $pid; pid=
	nok "SIGTERM: the run stored 2 states within the time bound" "$(cat a.h5.err)"
fi

# ---- SIGKILL in the middle, then --resume ----
start k.h5
if wait_states k.h5 10; then
	kill -KILL $pid; wait $pid 2>/dev/null; pid=
	k=$(states k.h5.partial)
	if [ ! -e k.h5 ] && [ -f k.h5.partial ] && [ "$k" -ge 10 ]; then
		ok "SIGKILL after $k states: no k.h5, k.h5.partial left"
	else nok "SIGKILL: no k.h5, k.h5.partial left" "$k states"; fi
	resume k.h5 "--resume after SIGKILL"
	check "after SIGKILL and --resume, /state identical to the uninterrupted run (h5diff, exact)" \
		h5diff full.h5 k.h5 /state /state
else
	kill -KILL $pid 2>/dev/null; wait $pid; pid=
	nok "SIGKILL: the run stored 10 states within the time bound" "$(cat k.h5.err)"
fi

# ---- SIGINT and SIGHUP stop it the same way ----
for sig in INT HUP; do
	start $sig.h5
	if wait_states $sig.h5 2; then
		kill -$sig $pid; wait $pid; rc=$?; pid=
		s=$(attr $sig.h5.partial /run/status)
		case $rc:$s in
		4:interrupted*) [ ! -e $sig.h5 ] && ok "SIG$sig: exit 4, partial kept, status '$s'" ||
			nok "SIG$sig: no $sig.h5" ;;
		*) nok "SIG$sig: exit 4, partial kept, status interrupted" "exit $rc, '$s'" "$(cat $sig.h5.err)" ;;
		esac
	else
		kill -KILL $pid 2>/dev/null; wait $pid; pid=
		nok "SIG$sig: the run stored 2 states within the time bound"
	fi
done

# ---- what --resume refuses, and a different t_end ----
cp INT.h5.partial keep.partial
"$step" -q --threads 1 --ca 0.2 --t-end 3 --dt-out 0.1 --resume -o INT.h5 2>err.txt
rc=$?
if [ $rc -eq 2 ] && grep -q '^shcap-step: INT.h5: --resume: the parameters differ from the run.s /scene: ca 0.15 (given 0.2)$' err.txt &&
   [ "$(wc -l < err.txt)" -eq 1 ] && [ ! -e INT.h5 ] &&
   h5diff keep.partial INT.h5.partial /state /state >/dev/null 2>&1 &&
   h5diff keep.partial INT.h5.partial /scene /scene >/dev/null 2>&1; then
	ok "--resume with another Ca: exit 2, '$(cat err.txt)', states kept"
else nok "--resume with another Ca: exit 2, parameters differ, states kept" "exit $rc" "$(cat err.txt)"; fi
"$step" -q --threads 1 --ca 0.15 --t-end 3 --dt-out 0.1 --quad-tol 0 --resume -o INT.h5 2>err.txt
rc=$?
if [ $rc -eq 2 ] && grep -q '^shcap-step: INT.h5: --resume: .*: quad_tol 1e-05 (given 0)$' err.txt &&
   [ ! -e INT.h5 ] && h5diff keep.partial INT.h5.partial /state /state >/dev/null 2>&1; then
	ok "--resume with another --quad-tol: exit 2, the run's quad_tol named, states kept"
else nok "--resume with another --quad-tol: exit 2, states kept" "exit $rc" "$(cat err.txt)"; fi
hist() { h5dump -a /history "$1" | sed -n '/(0):/,/"$/p'; }
hist keep.partial > h1.txt; hist INT.h5.partial > h2.txt
if cmp -s h1.txt h2.txt; then ok "the refused --resume leaves the partial's history alone"
else nok "the refused --resume leaves the partial's history alone" \
	"$(diff h1.txt h2.txt | grep '^>' | head -3)"; fi
"$step" -q $SCENE --resume -o none.h5 2>err.txt
rc=$?
if [ $rc -eq 1 ] && grep -q '^shcap-step: none.h5: none.h5.partial: cannot open: No such file' err.txt &&
   [ ! -e none.h5 ] && [ ! -e none.h5.partial ]; then
	ok "--resume without a partial: exit 1, '$(cat err.txt)'"
else nok "--resume without a partial: exit 1, cannot open" "exit $rc" "$(cat err.txt)"; fi
"$step" -q --threads 1 --ca 0.15 --t-end 0.5 --dt-out 0.1 --resume -o INT.h5 2>err.txt
rc=$?
if [ $rc -eq 0 ] && [ "$(states INT.h5)" -eq 6 ] && [ "$(attr INT.h5 /scene/t_end)" = 0.5 ] &&
   [ "$(rows INT.h5 6)" = "$(rows full.h5 6)" ]; then
	ok "--resume --t-end 0.5: ends at 0.5 with the uninterrupted run's 6 states; /scene@t_end 0.5"
else nok "--resume --t-end 0.5: ends at 0.5 with the uninterrupted run's states" "exit $rc" "$(cat err.txt)"; fi

# ---- a shorter --t-end than the states stored: refused, nothing changed ----
# A partial holding 13 states (t = 0 .. 1.2): a complete run to 1.2 put back as a partial.
S13="--threads 1 --ca 0.15 --dt-out 0.1"
if "$step" -q $S13 --t-end 1.2 -o s13.h5 m.h5 2>err.txt && [ "$(states s13.h5)" -eq 13 ]; then
	cp s13.h5 S.h5.partial && cp s13.h5 keep13.h5
	"$step" -q $S13 --t-end 0.3 --resume -o S.h5 2>err.txt
	rc=$?
	if [ $rc -eq 2 ] && [ "$(wc -l < err.txt)" -eq 1 ] &&
	   grep -q '^shcap-step: S.h5: --resume: --t-end 0.3 is before the last stored state, t = 1.2' err.txt &&
	   [ ! -e S.h5 ] && cmp -s keep13.h5 S.h5.partial; then
		ok "--resume --t-end 0.3 of 13 states to t = 1.2: exit 2, '$(cat err.txt)', partial unchanged"
	else nok "--resume --t-end 0.3 of 13 states to t = 1.2: exit 2, partial unchanged" \
		"exit $rc" "$(cat err.txt)" "$(cmp keep13.h5 S.h5.partial 2>&1)"; fi
	"$step" -q $S13 --t-end 1.1999 --resume -o S.h5 2>err.txt
	rc=$?
	if [ $rc -eq 2 ] && [ ! -e S.h5 ] && cmp -s keep13.h5 S.h5.partial; then
		ok "--resume --t-end 1.1999, just before the last state: exit 2, partial unchanged"
	else nok "--resume --t-end 1.1999: exit 2, partial unchanged" "exit $rc" "$(cat err.txt)"; fi
	"$step" -q $S13 --t-end 1.2 --resume -o S.h5 2>err.txt
	rc=$?
	if [ $rc -eq 0 ] && [ "$(states S.h5)" -eq 13 ] && [ "$(attr S.h5 /run/t_reached)" = 1.2 ] &&
	   [ "$(attr S.h5 /scene/t_end)" = 1.2 ] && [ "$(attr S.h5 /state/complete)" = 1 ]; then
		ok "--resume --t-end 1.2, the last state's time: exit 0, 13 states, complete at 1.2"
	else nok "--resume --t-end 1.2: exit 0, 13 states, complete" "exit $rc" "$(cat err.txt)"; fi
else nok "a complete run of 13 states to t = 1.2" "$(cat err.txt)"; fi

echo "# the whole script took about $(( $(date +%s) - t0 )) s"
echo "1..$n"
