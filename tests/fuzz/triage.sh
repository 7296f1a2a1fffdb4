#!/bin/sh
# Sort what a fuzzing run found (make fuzz): each crash-, leak-, oom- or timeout- file
# in DIR is run again, alone, through the fuzz target, and judged by the first frame of
# its report that lies in libhdf5 or in shcap's sources (ASan, UBSan, LeakSanitizer,
# libFuzzer's out-of-memory and timeout reports all print one):
#   shcap   the fault is in shcap's code (lib/, cmd/, tests/fuzz/): a bug to fix, and
#           the input (minimised) goes to tests/fuzz/regress/, with its line in
#           tests/fuzz/regress/EXPECT (README there). Exit status 1.
#   hdf5    the fault is inside libhdf5 itself (HDF5 1.10 does not check every size
#           it decodes from a damaged file); shcap cannot reach it. Moved to DIR/hdf5/
#           with its report, listed, and not counted as a failure.
#   known   the fault is in shcap's code at the very place where an input of
#           tests/fuzz/regress named *.todo.* (a bug whose fix is pending) faults:
#           moved to DIR/known/, not counted as a failure.
#   flaky   the input runs clean alone (the fault needed the state an earlier input
#           left in the process, usually inside HDF5): moved to DIR/flaky/.
# usage: triage.sh FUZZER DIR   (the environment carries the sanitizer options)
set -u
fuzzer=$1
dir=$2
mkdir -p "$dir/hdf5" "$dir/flaky" "$dir/known"
nshcap=0 nhdf5=0 nflaky=0 nknown=0
# the first frame of a report in libhdf5 or in shcap's sources: the frames above it
# are the sanitizers' interceptors and the C library, called by that code
first_frame() {
	grep -E '^ +#[0-9]+ 0x' "$1" | grep -E 'libhdf5|/(lib|cmd|tests)/[^ ]*\.c:' | head -1 |
		sed -E 's/^ *#[0-9]+ 0x[0-9a-f]+ (in )?//; s/ *\(BuildId.*//'
}
known=
for f in "$(dirname "$0")"/regress/*.todo.*; do
	[ -f "$f" ] || continue
	"$fuzzer" "$f" >"$dir/known/$(basename "$f").txt" 2>&1 &&
		continue
	known="$known$(first_frame "$dir/known/$(basename "$f").txt")
"
done
for f in "$dir"/crash-* "$dir"/leak-* "$dir"/oom-* "$dir"/timeout-* "$dir"/slow-unit-*; do
	[ -f "$f" ] || continue
	case $f in *.txt) continue ;; esac
	rep=$f.txt
	"$fuzzer" -timeout=20 -rss_limit_mb=2048 "$f" >"$rep" 2>&1
	rc=$?
	frame=$(first_frame "$rep")
	kind=$(grep -m1 -o -E 'ERROR: [A-Za-z]+: [A-Za-z-]+|runtime error: .{0,60}|ALARM|left open' "$rep")
	if [ $rc -eq 0 ]; then
		class=flaky
	else
		case $frame in
		*libhdf5*) class=hdf5 ;;
		*) class=shcap ;;
		esac
		if [ $class = shcap ] && [ -n "$frame" ] && printf '%s' "$known" | grep -qxF "$frame"; then
			class=known
		fi
	fi
	where=$(printf '%s' "$frame" | cut -c1-90)
	echo "fuzz: $class: $(basename "$f"): ${kind:-no report}: ${where:-?}" >&2
	case $class in
	shcap) nshcap=$((nshcap + 1)) ;;
	hdf5) nhdf5=$((nhdf5 + 1)); mv "$f" "$rep" "$dir/hdf5/" ;;
	flaky) nflaky=$((nflaky + 1)); mv "$f" "$rep" "$dir/flaky/" ;;
	known) nknown=$((nknown + 1)); mv "$f" "$rep" "$dir/known/" ;;
	esac
done
echo "fuzz: $nshcap new in shcap's code, $nknown known (tests/fuzz/regress/*.todo.*)," \
	"$nhdf5 inside HDF5 ($dir/hdf5), $nflaky not reproducible alone ($dir/flaky)" >&2
[ $nshcap -eq 0 ]
