#!/bin/sh
# t0130-encodings: files whose attributes another HDF5 writer stored in its own encoding
# are read as shcap's own. tests/fuzz/craft rewrites every attribute of a mesh, a run and
# a moments file in place (no Python needed): strings fixed-length NULLPAD filling their
# size (h5py's np.bytes_), SPACEPAD of 16 bytes or filling theirs (Fortran), fixed
# UTF-8, variable-length UTF-8 (h5py's str), one-element arrays; integers as floats, as
# h5py's bool, as narrow big-endian types. Then shcap-step steps the mesh, shcap-moments and shcap-export read the run and
# shcap-lag the moments, and each writes what it writes from the original file: the same
# datasets (h5diff, exactly: the same numbers go through the same code) and the same
# history, in which the input's lines survive whole. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0130
PATH=$BIN:$PATH
craft=$TESTBIN/craft
# fixed dates: the histories of two files made alike are then equal byte for byte
SOURCE_DATE_EPOCH=0
export SOURCE_DATE_EPOCH
encodings="nullpad spacepad utf8 vlen array int-float bool narrow"

if ! [ -x "$craft" ]; then
	for e in $encodings; do skip "no $craft (make unit builds it)"; done
	echo "1..$n"
	exit 0
fi

# The originals and what each tool makes of them, in ref/: a mesh (p 4), a short run of
# it (two outputs) for shcap-moments and shcap-export, and the moments of a run of whole
# periods for shcap-lag (p 6, two periods at Omega 1.6667; p 4 turns unstable).
step_mesh() {
	shcap-step -q --threads 1 --ca 0.2 --omega 1.6667 --t-end 0.2 --dt-out 0.1 -o step.h5 m.h5
}
mkdir ref && cd ref || exit 1
shcap-mesh -q -p 4 -o m.h5 && cp m.h5 m.orig.h5 &&
	shcap-step -q --threads 1 --ca 0.2 --omega 1.6667 --t-end 0.2 --dt-out 0.1 -o r.h5 m.h5 &&
	shcap-mesh -q -p 6 -o m6.h5 &&
	shcap-step -q --threads 1 --ca 0.2 --omega 1.6667 --periods 2 -o long.h5 m6.h5 &&
	shcap-moments -q -o long-mom.h5 long.h5 &&
	step_mesh && shcap-moments -q -o mom.h5 r.h5 && shcap-export -q r.h5 &&
	shcap-lag -q -o lag.h5 long-mom.h5 >lag.tsv 2>../log
report $? "the originals: a mesh, a run, its moments, its export, the lag of a longer run"
cd .. || exit 1

# same TOOL DESCRIPTION FILE TEXT OBJECT...: one test: TOOL (run in $e, its stderr in
# $e/TOOL.err) wrote FILE, which has the same OBJECTs as ref/FILE (h5diff) and the same
# history; and the file TEXT ("-": none) it also wrote is ref/TEXT
same() {
	_t=$1 _d=$2 _f=$3 _x=$4
	shift 4
	: >diff.txt
	if ! [ -f "$e/$_f" ]; then
		nok "$_d" "$(cat "$e/$_t.err")"
		return
	fi
	for _o in "$@"; do
		h5diff "ref/$_f" "$e/$_f" "$_o" >>diff.txt 2>&1 || echo "differ: $_o" >>diff.txt
	done
	[ "$_x" = - ] || cmp "ref/$_x" "$e/$_x" >>diff.txt 2>&1 || echo "differ: $_x" >>diff.txt
	(cd ref && h5dump -a /history "$_f") >hist.ref 2>&1
	(cd "$e" && h5dump -a /history "$_f") >hist.got 2>&1
	cmp -s hist.ref hist.got || { echo "history:"; cat hist.got; } >>diff.txt
	if ! grep -q "^differ\|^history" diff.txt; then ok "$_d"
	else nok "$_d" "$(head -c 1200 diff.txt)"; fi
}

# what craft made: a sample attribute in each encoding (h5dump's description of it)
looks() {
	case $1 in
	nullpad)   h5dump -a /scene/law r.h5 | grep -q NULLPAD && h5dump -a /scene/law r.h5 |
	           grep -q "STRSIZE 11;" ;;
	spacepad)  h5dump -a /scene/law r.h5 | grep -q SPACEPAD && h5dump -a /scene/law r.h5 |
	           grep -q "STRSIZE 16;" ;;
	utf8)      h5dump -a /scene/law r.h5 | grep -q CSET_UTF8 ;;
	vlen)      h5dump -a /scene/law r.h5 | grep -q "STRSIZE H5T_VARIABLE" ;;
	array)     h5dump -a /scene/ca r.h5 | grep -q "SIMPLE { ( 1 ) / ( 1 ) }" &&
	           h5dump -a /scene/law r.h5 | grep -q "SIMPLE { ( 1 ) / ( 1 ) }" ;;
	int-float) h5dump -a /mesh/degree m.h5 | grep -q H5T_IEEE_F64LE ;;
	bool)      h5dump -a /scene/wall r.h5 | grep -q H5T_ENUM ;;
	narrow)    h5dump -a /mesh/degree m.h5 | grep -q H5T_STD_I32BE &&
	           h5dump -a /scene/ca r.h5 | grep -q H5T_IEEE_F64BE ;;
	esac
}

for e in $encodings; do
	mkdir "$e" && cp ref/m.orig.h5 "$e/m.h5" && cp ref/r.h5 ref/long-mom.h5 "$e/" || exit 1
	cd "$e" || exit 1
	"$craft" encode m.h5 "$e" && "$craft" encode r.h5 "$e" &&
		"$craft" encode long-mom.h5 "$e" && looks "$e"
	report $? "$e: craft rewrote every attribute of the mesh, the run and the moments"
	step_mesh 2>shcap-step.err
	shcap-moments -q -o mom.h5 r.h5 2>shcap-moments.err
	shcap-export -q r.h5 2>shcap-export.err
	shcap-lag -q -o lag.h5 long-mom.h5 >lag.tsv 2>shcap-lag.err
	cd .. || exit 1
	same shcap-step "$e: shcap-step steps the mesh: the same states and history" \
		step.h5 - /state
	same shcap-moments "$e: shcap-moments of the run: the same /moments and history" \
		mom.h5 - /moments
	same shcap-export "$e: shcap-export of the run: the same XDMF, fields and history" \
		r.fields.h5 r.xmf /surface /shear /wall
	same shcap-lag "$e: shcap-lag of the moments: the same table, /lag and history" \
		lag.h5 lag.tsv /lag
done

echo "1..$n"
[ "$failed" -eq 0 ]
