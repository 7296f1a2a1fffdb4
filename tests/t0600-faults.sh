#!/bin/sh
# Faults around the tools, and what they leave: a full disk (a 200 KiB tmpfs, and
# /dev/full for standard output), an output directory that cannot be written (a
# read-only mount, a parent that is a regular file, a directory as the output name),
# inputs cut short, fed through a FIFO, written by a writer killed in a pipe, deleted,
# replaced or still being written while read, and shcap-step killed with SIGKILL during
# its very first output and right after it, or resumed from a partial file whose series
# have different lengths (tests/t0310-step-resume.sh covers kills in the middle of a run).
# Each time: exit 1 (or the run completes), one message "TOOL: FILE: cause" naming the
# file and the cause, never a crash; nothing under the output name unless it is whole,
# an earlier result there left as it was, no OUT.partial left behind by a tool that
# failed (a run's partial stays only where --resume can use it); a resumed run ends
# with the states of an uninterrupted one, bit for bit. Needs root for the mounts
# (skipped otherwise). TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
# at exit: the background run (pid) killed, the tmpfs mounts under T unmounted, T removed
mounts=
at_exit() { for m in $mounts; do umount "$m" 2>/dev/null; done; }
scratch t0600

# rows FILE DATASET: the number of rows of /state/DATASET
rows() { h5ls "$1/state/$2" 2>/dev/null | sed -n 's/.*{\([0-9]*\)\/Inf.*/\1/p'; }

# fails DESC WANT CMD...: CMD exits 1 (not killed by a signal) with exactly one stderr
# line, which starts with WANT; the caller checks what was left
fails() {
	desc=$1 want=$2; shift 2
	"$@" >stdout.txt 2>stderr.txt
	rc=$?
	l1=$(sed -n 1p stderr.txt)
	case $l1 in "$want"*) good=1 ;; *) good=0 ;; esac
	if [ $rc -eq 1 ] && [ $good -eq 1 ] && [ "$(wc -l < stderr.txt)" -eq 1 ]; then
		ok "$desc: exit 1, '$l1'"
		return 0
	fi
	nok "$desc: exit 1, one line '$want...'" "exit $rc" "$(cat stderr.txt)"
	return 1
}
# none DESC FILE...: none of the files exists
none() {
	desc=$1; shift
	left=
	for f in "$@"; do [ -e "$f" ] && left="$left $f"; done
	if [ -z "$left" ]; then ok "$desc: nothing left ($*)"
	else nok "$desc: nothing left" "left:$left"; fi
}

SCENE="--threads 1 --ca 0.15 --t-end 0.6 --dt-out 0.1"
"$mesh" -q -p 8 -o m.h5 && "$mesh" -q -p 128 -o big.h5 &&
"$step" -q $SCENE -o full.h5 m.h5 && "$moments" -q -o mom.h5 full.h5 ||
	{ echo "Bail out! the good files could not be made"; exit 1; }

# ---- a full disk ----
# fill DIR KIB: fill the file system at DIR until KIB KiB are left free
fill() { head -c $(( ($(df -k "$1" | awk 'NR == 2 { print $4 }') - $2) * 1024 )) /dev/zero > "$1/filler"; }
nospace() {
	if grep -q "No space left on device" stderr.txt; then ok "... and it says 'No space left on device'"
	else nok "... and it says 'No space left on device'" "$(cat stderr.txt)"; fi
}
if mkdir small && mount -t tmpfs -o size=200k tmpfs small 2>/dev/null; then
	mounts="$T/small"
	fill small 48
	fails "shcap-step on a disk with 48 KiB free (full after a few states)" \
		"shcap-step: small/run.h5: " "$step" -q $SCENE --t-end 3 -o small/run.h5 m.h5
	nospace
	none "shcap-step, disk full" small/run.h5 small/run.h5.partial
	rm -f small/filler
	fails "shcap-mesh -p 128 (600 KiB) into 200 KiB" \
		"shcap-mesh: small/big.h5: cannot write dataset /mesh/position (HDF5: file write failed: No space left on device)" \
		"$mesh" -q -p 128 -o small/big.h5
	none "shcap-mesh, disk full" small/big.h5 small/big.h5.partial
	# the disk fills while shcap_h5_copy carries /mesh from the input to the output (HDF5
	# 1.10.8's own H5Ocopy crashed here, so lib/h5copy.c copies through memory)
	fails "a pipe into a full disk: shcap-mesh -p 128 | shcap-moments -o small/mom.h5" \
		"shcap-moments: small/mom.h5: " sh -c "'$mesh' -q -p 128 | '$moments' -q -o small/mom.h5"
	nospace
	none "shcap-moments, disk full" small/mom.h5 small/mom.h5.partial
	rm -f small/*
	# an earlier good result survives a later run that cannot be written
	cp full.h5 small/run.h5 && cp mom.h5 small/mom.h5 && fill small 8
	fails "shcap-step over an earlier small/run.h5, 8 KiB free" "shcap-step: small/run.h5: " \
		"$step" -q $SCENE --ca 0.3 -o small/run.h5 m.h5
	fails "shcap-moments over an earlier small/mom.h5, 8 KiB free" "shcap-moments: small/mom.h5: " \
		"$moments" -q -o small/mom.h5 full.h5
	none "no partial file left on the full disk" small/run.h5.partial small/mom.h5.partial
	if cmp -s full.h5 small/run.h5 && cmp -s mom.h5 small/mom.h5; then
		ok "the earlier small/run.h5 and small/mom.h5 are untouched, byte for byte"
	else nok "the earlier small/run.h5 and small/mom.h5 are untouched"; fi
else
	for i in 1 2 3 4 5 6 7 8 9 10 11 12 13; do skip "cannot mount a small tmpfs (not root?)"; done
fi
if [ -w /dev/full ]; then
	fails "shcap-mesh -o - > /dev/full" \
		"shcap-mesh: standard output: write error: No space left on device" \
		sh -c "'$mesh' -q -o - > /dev/full"
	fails "shcap-step -o - > /dev/full (after the whole run)" \
		"shcap-step: standard output: write error: No space left on device" \
		sh -c "'$step' -q $SCENE -o - m.h5 > /dev/full"
	fails "shcap-moments --tsv > /dev/full" \
		"shcap-moments: standard output: write error: No space left on device" \
		sh -c "'$moments' -q --tsv full.h5 > /dev/full"
	fails "shcap-lag > /dev/full" "shcap-lag: standard output: write error: No space left on device" \
		sh -c "'$lag' -q mom.h5 > /dev/full"
else
	for i in 1 2 3 4; do skip "no /dev/full"; done
fi

# ---- an output that cannot be written ----
if mkdir ro && mount -t tmpfs -o ro,size=64k tmpfs ro 2>/dev/null; then
	mounts="$mounts $T/ro"
	fails "an output on a read-only file system" \
		"shcap-mesh: ro/m.h5: cannot create ro/m.h5.partial: Read-only file system" \
		"$mesh" -q -o ro/m.h5
	fails "shcap-step's output on a read-only file system" \
		"shcap-step: ro/run.h5: cannot create ro/run.h5.partial: Read-only file system" \
		"$step" -q $SCENE -o ro/run.h5 m.h5
else
	skip "cannot mount a read-only tmpfs (not root?)"; skip "cannot mount a read-only tmpfs"
fi
echo "a regular file" > afile
fails "an output whose parent is a regular file" \
	"shcap-step: afile/run.h5: cannot create afile/run.h5.partial: Not a directory" \
	"$step" -q $SCENE -o afile/run.h5 m.h5
fails "shcap-lag -o into a regular file's 'directory'" \
	"shcap-lag: afile/lag.h5: cannot create afile/lag.h5.partial: Not a directory" \
	"$lag" -q -o afile/lag.h5 mom.h5
mkdir adir
fails "an output name that is a directory" "shcap-moments: adir: cannot write: Is a directory" \
	"$moments" -q -o adir full.h5
none "nothing written beside the directory" adir.partial

# ---- inputs cut short, fed oddly, or changing while read ----
head -c $(($(stat -c %s full.h5) / 2)) full.h5 > half.h5
fails "a run truncated to half its size between shcap-step and shcap-moments" \
	"shcap-moments: half.h5: cannot read HDF5 file (HDF5: truncated file: eof = " \
	"$moments" -q -o out.h5 half.h5
none "shcap-moments of a truncated input" out.h5 out.h5.partial
fails "the same run cut short in a pipe (head -c) into shcap-moments" \
	"shcap-moments: standard input: " sh -c "head -c 30000 full.h5 | '$moments' -q -o out.h5"
none "shcap-moments of a pipe cut short" out.h5 out.h5.partial
fails "shcap-step killed (SIGKILL) in a pipe before it wrote: shcap-step | shcap-moments" \
	"shcap-moments: standard input: not an HDF5 file (empty)" \
	sh -c "{ '$step' -q $SCENE --t-end 100 -o - m.h5 & p=\$!; sleep 0.3; kill -KILL \$p; } | '$moments' -q -o out.h5"
none "shcap-moments after its writer was killed" out.h5 out.h5.partial
mkfifo fifo
{ cat m.h5 > fifo 2>/dev/null & } 2>/dev/null
fails "a FIFO named as the input file" \
	"shcap-step: fifo: not a regular file (read a pipe as -)" "$step" -q $SCENE -o out.h5 fifo
none "shcap-step of a FIFO" out.h5 out.h5.partial
cat fifo >/dev/null 2>&1 & # let the writer go if it is still there
cp full.h5 gone.h5
"$moments" -q -o gone-mom.h5 gone.h5 2>err.txt & p=$!
rm gone.h5
wait $p; rc=$?
if { [ $rc -eq 0 ] && h5diff mom.h5 gone-mom.h5 /moments /moments >/dev/null 2>&1; } ||
   { [ $rc -eq 1 ] && grep -q "^shcap-moments: gone.h5: cannot open: No such file or directory$" err.txt &&
     [ ! -e gone-mom.h5 ]; }; then
	ok "an input deleted as shcap-moments starts: the whole result or 'cannot open' (exit $rc)"
else nok "an input deleted as shcap-moments starts: the whole result or 'cannot open'" \
	"exit $rc" "$(cat err.txt)"; fi
# a tool's output replaces its file by rename: a reader of the old file goes on reading
# it, whole; so does one that opens the new one
"$step" -q $SCENE --ca 0.3 -o other.h5 m.h5 && "$moments" -q -o other-mom.h5 other.h5
cp full.h5 moving.h5
"$moments" -q -o moving-mom.h5 moving.h5 2>err.txt & p=$!
mv other.h5 moving.h5
wait $p; rc=$?
if [ $rc -eq 0 ] && { h5diff mom.h5 moving-mom.h5 /moments /moments >/dev/null 2>&1 ||
                      h5diff other-mom.h5 moving-mom.h5 /moments /moments >/dev/null 2>&1; }; then
	ok "an input replaced (renamed over) while read: the moments of the old run or the new, whole"
else nok "an input replaced while read: the moments of one run, whole" "exit $rc" "$(cat err.txt)"; fi
# a run's partial file, still held by the running shcap-step, is not read half-written
"$step" -q --threads 1 --ca 0.15 --t-end 3 --dt-out 0.1 -o busy.h5 m.h5 2>/dev/null & pid=$!
i=0; while [ ! -s busy.h5.partial ] && [ $i -lt 200 ]; do sleep 0.02; i=$((i + 1)); done
sleep 0.3
fails "shcap-moments of the partial file a running shcap-step is writing" \
	"shcap-moments: busy.h5.partial: cannot read HDF5 file (HDF5: unable to lock file: Resource temporarily unavailable)" \
	"$moments" -q -o out.h5 busy.h5.partial
kill -KILL $pid 2>/dev/null; wait $pid 2>/dev/null; pid=
none "shcap-moments of a busy partial" out.h5 out.h5.partial

# ---- shcap-step killed during its very first output, and right after it ----
export HDF5_USE_FILE_LOCKING=FALSE # to count the states of a partial its writer holds
# p = 16: the implicit method's set-up (3p evaluations, over a second) comes between
# the creation of the partial file and its first state, so the kill lands there
"$mesh" -q -p 16 -o m16.h5
"$step" -q $SCENE -o first.h5 m16.h5 2>/dev/null & pid=$!
i=0; while [ ! -e first.h5.partial ] && [ $i -lt 500 ]; do sleep 0.01; i=$((i + 1)); done
sleep 0.1
k=$(states first.h5.partial)
kill -KILL $pid; wait $pid 2>/dev/null; pid=
if [ -f first.h5.partial ] && [ ! -e first.h5 ] && [ "$k" -eq 0 ]; then
	ok "SIGKILL 0.1 s into the run, before its first state: first.h5.partial, no first.h5"
else nok "SIGKILL before the first state: first.h5.partial, no first.h5" "$k states"; fi
cp first.h5.partial first.copy 2>/dev/null
fails "--resume of a partial killed before its first state" \
	"shcap-step: first.h5: first.h5.partial: " "$step" -q $SCENE --resume -o first.h5
if cmp -s first.copy first.h5.partial && [ ! -e first.h5 ]; then
	ok "... leaves that partial as it was and writes no first.h5"
else nok "... leaves that partial as it was and writes no first.h5"; fi
if "$step" -q $SCENE -o first.h5 m.h5 && [ ! -e first.h5.partial ] &&
   h5diff full.h5 first.h5 /state /state >/dev/null 2>&1; then
	ok "a new run over it replaces the partial and gives the uninterrupted run's states"
else nok "a new run over it replaces the partial and gives the uninterrupted run's states"; fi

"$step" -q $SCENE -o one.h5 m.h5 2>/dev/null & pid=$!
i=0; while [ "$(states one.h5.partial)" -lt 1 ] && [ $i -lt 1000 ]; do sleep 0.01; i=$((i + 1)); done
kill -KILL $pid; wait $pid 2>/dev/null; pid=
k=$(states one.h5.partial)
if [ "$k" -ge 1 ] && [ "$k" -lt 7 ] && [ ! -e one.h5 ]; then
	ok "SIGKILL just after the first output: $k state(s) in one.h5.partial, no one.h5"
else nok "SIGKILL just after the first output: 1 state kept, no one.h5" "$k states"; fi
if "$step" -q $SCENE --resume -o one.h5 2>err.txt && [ ! -e one.h5.partial ] &&
   h5diff full.h5 one.h5 /state /state >/dev/null 2>&1; then
	ok "--resume from it: /state identical to the uninterrupted run's (h5diff, exact)"
else nok "--resume from it: /state identical to the uninterrupted run's" "$(cat err.txt)"; fi

# ---- resuming a partial whose series have different lengths ----
# a run stopped by a detected instability keeps its states in OUT.partial (t0320); the
# resume may use other bounds. craft makes /state/x, u, h a row longer than /state/t (a
# kill between the appends of one state) or /state/x, u a row shorter (damage)
craft=$TESTBIN/craft
SCENE6="--threads 1 --ca 0.2 --t-end 0.6 --dt-out 0.1"
"$mesh" -q -p 6 -o m6.h5 && "$step" -q $SCENE6 -o full6.h5 m6.h5 ||
	echo "Bail out! the p = 6 run failed"
if [ -x "$craft" ]; then
	for how in extra short; do
		rm -f $how.h5 $how.h5.partial
		"$step" -q $SCENE6 --max-top-energy 1e-6 -o $how.h5 m6.h5 2>/dev/null
		k=$(states $how.h5.partial)
		"$craft" series $how.h5 $how 2>err.txt
		lens="t $(rows $how.h5.partial t), x $(rows $how.h5.partial x), u $(rows $how.h5.partial u), h $(rows $how.h5.partial h)"
		if [ "$k" -ge 2 ] && [ "$(rows $how.h5.partial t)" != "$(rows $how.h5.partial x)" ]; then
			ok "a partial of $k states made uneven ($how): $lens"
		else nok "a partial of k >= 2 states made uneven ($how)" "$k states; $lens" "$(cat err.txt)"; fi
		if "$step" -q $SCENE6 --resume -o $how.h5 2>err.txt && [ ! -e $how.h5.partial ] &&
		   h5diff full6.h5 $how.h5 /state /state >/dev/null 2>&1 &&
		   [ "$(attr $how.h5 /scene/max_top_energy)" = 0.001 ]; then
			ok "--resume of it with the default bound: /state identical to the uninterrupted run's (h5diff, exact), /scene@max_top_energy 0.001"
		else nok "--resume of the uneven partial ($how): /state identical to the uninterrupted run's" \
			"$(cat err.txt)"; fi
		l=$(rows $how.h5 t)
		if [ "$(rows $how.h5 x)" = "$l" ] && [ "$(rows $how.h5 u)" = "$l" ] &&
		   [ "$(rows $how.h5 h)" = "$l" ] && [ "$l" = 7 ]; then
			ok "... all four series hold the same 7 rows"
		else nok "... all four series hold the same 7 rows" "t $l x $(rows $how.h5 x) u $(rows $how.h5 u) h $(rows $how.h5 h)"; fi
	done
else
	nok "$craft is there (make unit builds it): the uneven partials cannot be made"
fi

# a damaged partial (cut in half) is refused, and left for the user to look at
"$step" -q $SCENE6 --max-top-energy 1e-6 -o cut.h5 m6.h5 2>/dev/null
head -c $(($(stat -c %s cut.h5.partial) / 2)) cut.h5.partial > cut.tmp && mv cut.tmp cut.h5.partial
cp cut.h5.partial cut.copy
fails "--resume of a partial cut in half" \
	"shcap-step: cut.h5: cut.h5.partial: cannot reopen HDF5 file (damaged?) (HDF5: truncated file: eof = " \
	"$step" -q $SCENE6 --resume -o cut.h5
if cmp -s cut.copy cut.h5.partial && [ ! -e cut.h5 ]; then ok "... which stays as it was, and no cut.h5"
else nok "... which stays as it was, and no cut.h5"; fi

echo "1..$n"
