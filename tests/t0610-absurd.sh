#!/bin/sh
# Absurd parameters are refused before any work starts: each tool, given a value that
# is out of range, not a number, infinite, or that makes no physical sense (a capsule
# through the wall, a tolerance of 0 or 1, no time between outputs), exits 2 with one
# line "TOOL: reason" naming the option and the value, then its usage; within 2 s; with
# nothing on standard output and neither OUT nor OUT.partial written; and without even
# opening its input, which is a FIFO nobody writes to (opening it would hang). Files
# whose parameters are absurd (a mesh through the wall, a scene with Ca = NaN, moments
# with Omega < 0), made by tests/fuzz/craft, are refused with exit 1, a message naming
# the file, and no output, before any computing. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0610

now_ms() { date +%s%3N; }

mkfifo never || { echo "Bail out! cannot make a FIFO"; exit 1; }
"$BIN/shcap-mesh" -q -p 6 -o m.h5 || { echo "Bail out! shcap-mesh failed"; exit 1; }

# absurd TOOL WORD ARGS...: exit 2 within 2 s, first stderr line "TOOL: ..." containing
# WORD, the usage next, nothing on stdout, no out.h5 or out.h5.partial, input untouched
absurd() {
	tool=$1 word=$2; shift 2
	rm -f out.h5 out.h5.partial
	t0=$(now_ms)
	timeout 10 "$BIN/$tool" "$@" >stdout.txt 2>stderr.txt
	rc=$?
	ms=$(( $(now_ms) - t0 ))
	l1=$(sed -n 1p stderr.txt); l2=$(sed -n 2p stderr.txt)
	case $l1 in "$tool: "*"$word"*) good=1 ;; *) good=0 ;; esac
	case $l2 in "usage: $tool "*) ;; *) good=0 ;; esac
	if [ $rc -eq 2 ] && [ $good -eq 1 ] && [ ! -s stdout.txt ] && [ $ms -lt 2000 ] &&
	   [ ! -e out.h5 ] && [ ! -e out.h5.partial ]; then
		ok "$tool $*: exit 2 in $ms ms, '$l1'"
	else
		nok "$tool $*: exit 2 at once, naming '$word', nothing written" \
			"exit $rc after $ms ms (124: it opened the input FIFO and waited)" \
			"$(cat stderr.txt)" "$(ls out.h5* 2>/dev/null)"
	fi
}

step() { w=$1; shift; absurd shcap-step "$w" -o out.h5 "$@" never; }
r="expected a number from"

# ---- shcap-step: the issue's list, then the same kinds for every number ----
step "--ca: $r 1e-06 to 1000, got '0'" --ca 0
step "--ca: $r 1e-06 to 1000, got '-1'" --ca -1
step "--ca: $r 1e-06 to 1000, got 'nan'" --ca nan
step "--ca: $r 1e-06 to 1000, got 'inf'" --ca inf
step "--ca: $r 1e-06 to 1000, got '-inf'" --ca -inf
step "--ca: $r 1e-06 to 1000, got '1e-300'" --ca 1e-300
step "--omega: $r 0 to 1000, got 'inf'" --ca 0.1 --omega inf
step "--omega: $r 0 to 1000, got '-1'" --ca 0.1 --omega -1
step "--omega: $r 0 to 1000, got 'nan'" --ca 0.1 --omega nan
step "--tol: $r 1e-14 to 0.1, got '0'" --ca 0.1 --tol 0
step "--tol: $r 1e-14 to 0.1, got '1'" --ca 0.1 --tol 1
step "--tol: $r 1e-14 to 0.1, got 'nan'" --ca 0.1 --tol nan
step "--quad-tol: $r 0 to 0.1, got '-1e-5'" --ca 0.1 --quad-tol -1e-5
step "--quad-tol: $r 0 to 0.1, got '0.5'" --ca 0.1 --quad-tol 0.5
step "--quad-tol: $r 0 to 0.1, got 'nan'" --ca 0.1 --quad-tol nan
step "--dt-out: $r 1e-09 to 1e+07, got '0'" --ca 0.1 --dt-out 0
step "--dt-out: $r 1e-09 to 1e+07, got 'inf'" --ca 0.1 --dt-out inf
step "--t-end: $r 1e-09 to 1e+07, got 'inf'" --ca 0.1 --t-end inf
step "--t-end: $r 1e-09 to 1e+07, got '-1'" --ca 0.1 --t-end -1
step "--periods: $r 1e-06 to 1e+06, got 'nan'" --ca 0.1 --omega 1 --periods nan
step "--threads: expected an integer from 1 to 1024, got '0'" --ca 0.1 --threads 0
step "--threads: expected an integer from 1 to 1024, got '-4'" --ca 0.1 --threads -4
step "--threads: expected an integer from 1 to 1024, got '99999999999999999999'" \
	--ca 0.1 --threads 99999999999999999999
step "--skalak-c: $r -0.499 to 10000, got 'inf'" --ca 0.1 --law skalak --skalak-c inf
step "--max-volume-drift: $r 1e-14 to 1, got '0'" --ca 0.1 --max-volume-drift 0
step "--max-top-energy: $r 1e-16 to 1, got 'nan'" --ca 0.1 --max-top-energy nan
# each number in range, the run they make absurd: a tiny Omega stretches the default
# five periods past any --t-end, a tiny --dt-out asks for more states than a disk holds
step "5 periods at --omega 1e-300 end at t = 3.14159e+301, beyond 1e+07" \
	--ca 0.1 --omega 1e-300
step "--omega: $r 0 to 1000, got '1e-310'" --ca 0.1 --omega 1e-310
step "2 periods at --omega 1e-06 end at t = 1.25664e+07, beyond 1e+07" \
	--ca 0.1 --omega 1e-6 --periods 2
step "--dt-out 1e-09 up to t = 1e+07 would store 1e+16 states, more than 1e+06" \
	--ca 0.1 --t-end 1e7 --dt-out 1e-9
step "would store 4e+07 states" --ca 0.1 --omega 1000 --periods 1e6
step "--resume needs -o FILE" --ca 0.1 --resume -o -

# ---- shcap-mesh ----
mesh() { w=$1; shift; absurd shcap-mesh "$w" -o out.h5 "$@"; }
mesh "-p: expected an integer from 1 to 128, got '1000'" -p 1000
mesh "-p: expected an integer from 1 to 128, got '0'" -p 0
mesh "-p: expected an integer from 1 to 128, got '-1'" -p -1
mesh "fine degree 8 x 128 = 1024 exceeds 512" -p 128 -u 8
mesh "the capsule cuts the wall y = 0: its lowest point is at y = -0.5" --height 0.5
mesh "the capsule cuts the wall y = 0: its lowest point is at y = 0" --height 1
mesh "the capsule cuts the wall y = 0: its lowest point is at y = -1" --height 0
mesh "its lowest point is at y = -0.5" --shape ellipsoid:1,2.5,1 --height 2
mesh "its lowest point is at y = -1" --radius 3 --height 2
mesh "--height: $r 0 to 1e+06, got 'inf'" --height inf
mesh "--height: $r 0 to 1e+06, got 'nan'" --height nan
mesh "--radius: $r 0 to 1e+06, got '-1'" --radius -1
mesh "radius 0 is not positive" --radius 0
mesh "--shape: expected sphere or ellipsoid:A,B,C with A, B, C > 0, got 'ellipsoid:1,nan,1'" \
	--shape ellipsoid:1,nan,1
mesh "got 'ellipsoid:1,inf,1'" --shape ellipsoid:1,inf,1
mesh "got 'ellipsoid:0,1,1'" --shape ellipsoid:0,1,1

# ---- shcap-moments: its options are choices, not numbers ----
absurd shcap-moments "--tsv and -o - would both write to standard output" --tsv -o - never
absurd shcap-moments "unexpected argument 'never'" -o out.h5 never never
absurd shcap-moments "unknown or ambiguous option --ca" --ca 0.1 -o out.h5 never
absurd shcap-moments "option -o needs an argument" never -o

# ---- shcap-lag ----
lag() { w=$1; shift; absurd shcap-lag "$w" "$@" never; }
ri="expected an integer from 0 to 1000000"
lag "--skip-periods: $ri, got '-1'" --skip-periods -1
lag "--skip-periods: $ri, got '1e9'" --skip-periods 1e9
lag "--skip-periods: $ri, got '1000001'" --skip-periods 1000001
lag "--skip-periods: $ri, got 'nan'" --skip-periods nan
lag "--skip-periods: $ri, got '1.5'" --skip-periods 1.5
lag "--tolerance: $r 1e-12 to 1, got '0'" --auto --tolerance 0
lag "--tolerance: $r 1e-12 to 1, got '-0.1'" --auto --tolerance -0.1
lag "--tolerance: $r 1e-12 to 1, got 'nan'" --auto --tolerance nan
lag "--tolerance: $r 1e-12 to 1, got 'inf'" --auto --tolerance inf
lag "--tolerance: $r 1e-12 to 1, got '2'" --auto --tolerance 2
lag "--skip-periods and --auto exclude each other" --auto --skip-periods 2
lag "--tolerance applies to --auto only" --tolerance 0.1
lag "-o -: the table goes to standard output; name a file" -o -

# ---- absurd files: refused at once by the reader, exit 1, naming the file ----
# file TOOL DESC WANT ARGS...: exit 1 within 2 s, one stderr line starting with WANT,
# no out.h5, no out.h5.partial
file() {
	tool=$1 desc=$2 want=$3; shift 3
	rm -f out.h5 out.h5.partial
	t0=$(now_ms)
	timeout 20 "$BIN/$tool" "$@" >stdout.txt 2>stderr.txt
	rc=$?
	ms=$(( $(now_ms) - t0 ))
	l1=$(sed -n 1p stderr.txt)
	case $l1 in "$want"*) good=1 ;; *) good=0 ;; esac
	if [ $rc -eq 1 ] && [ $good -eq 1 ] && [ "$(wc -l < stderr.txt)" -eq 1 ] &&
	   [ $ms -lt 2000 ] && [ ! -e out.h5 ] && [ ! -e out.h5.partial ]; then
		ok "$desc: exit 1 in $ms ms, '$l1', nothing written"
	else
		nok "$desc: exit 1 at once, '$want...', nothing written" "exit $rc after $ms ms" \
			"$(cat stderr.txt)" "$(ls out.h5* 2>/dev/null)"
	fi
}

craft=$TESTBIN/craft
if [ -x "$craft" ]; then
	"$craft" wall m.h5 wall05.h5 0.5 && "$craft" wall m.h5 wall1.h5 1.0 &&
	"$craft" wall-surface m.h5 surf.h5 0.8 ||
		echo "Bail out! tests/fuzz/craft could not write the meshes"
	file shcap-step "a mesh file at height 0.5 (through the wall)" \
		"shcap-step: wall05.h5: /mesh: the capsule cuts the wall y = 0: its lowest point is at y = -0.5" \
		-q --ca 0.1 -o out.h5 wall05.h5
	file shcap-step "a mesh file at height 1 (touching the wall)" \
		"shcap-step: wall1.h5: /mesh: the capsule cuts the wall y = 0" \
		-q --ca 0.1 -o out.h5 wall1.h5
	file shcap-step "a mesh file at height 1 read from standard input" \
		"shcap-step: standard input: /mesh: the capsule cuts the wall" \
		-q --ca 0.1 -o out.h5 - < wall1.h5
	file shcap-step "a mesh whose surface (not its height attribute) is at 0.8" \
		"shcap-step: surf.h5: /mesh/position: the capsule cuts the wall y = 0: a grid point is at y = -0.1" \
		-q --ca 0.1 -o out.h5 surf.h5
	file shcap-moments "shcap-moments of a mesh through the wall" \
		"shcap-moments: wall05.h5: /mesh: the capsule cuts the wall" -q -o out.h5 wall05.h5
	"$BIN/shcap-step" -q --threads 1 --ca 0.2 --t-end 0.2 -o run.h5 m.h5 &&
	"$BIN/shcap-moments" -q -o mom.h5 run.h5 || echo "Bail out! the run for the scene files failed"
	"$craft" attr run.h5 ca-nan.h5 /scene ca nan && "$craft" attr run.h5 ca-0.h5 /scene ca 0 &&
	"$craft" attr run.h5 om-inf.h5 /scene omega inf &&
	"$craft" attr mom.h5 mom-om.h5 /moments omega -1 ||
		echo "Bail out! tests/fuzz/craft could not write the scene files"
	file shcap-moments "a run whose /scene has Ca = NaN" "shcap-moments: ca-nan.h5: /scene@ca = nan is outside [1e-06, 1000] (shcap-step --ca)" \
		-q -o out.h5 ca-nan.h5
	file shcap-moments "a run whose /scene has Ca = 0" "shcap-moments: ca-0.h5: /scene@ca = 0 is outside [1e-06, 1000]" \
		-q -o out.h5 ca-0.h5
	file shcap-moments "a run whose /scene has Omega = inf" "shcap-moments: om-inf.h5: /scene@omega = inf is outside [0, 1000]" \
		-q -o out.h5 om-inf.h5
	file shcap-lag "moments whose /moments@omega is -1" "shcap-lag: mom-om.h5: " \
		-q -o out.h5 mom-om.h5
else
	nok "$craft is there (make unit builds it): no mesh files through the wall, no scene files out of range"
fi

# ---- every attribute of /scene: out of range, of the wrong kind, missing ----
# Each is refused by the one reader (lib/scene.c) in every tool that reads a run: exit
# 1, one line naming the file and the attribute, nothing written. scene_bad FILE ATTR
# checks shcap-moments and shcap-export on FILE.
scene_bad() {
	for tool in shcap-moments shcap-export; do
		rm -f out.h5 out.h5.partial out.xmf out.fields.h5 stderr.txt
		if [ $tool = shcap-moments ]; then timeout 20 "$BIN/$tool" -q -o out.h5 "$1" 2>stderr.txt
		else timeout 20 "$BIN/$tool" -q -o out.xmf "$1" 2>stderr.txt; fi
		rc=$?
		l1=$(sed -n 1p stderr.txt)
		# the attribute named as such ("/scene@ca =", "attribute ca of", "no attribute
		# ca"), not just its letters somewhere ("ca" is in "cannot")
		case $l1 in "$tool: $1: "*) good=1 ;; *) good=0 ;; esac
		printf '%s\n' "$l1" | grep -Eq "(@| attribute )$2( |:|$)" || good=0
		if [ $rc -eq 1 ] && [ $good -eq 1 ] && [ "$(wc -l < stderr.txt)" -eq 1 ] &&
		   [ ! -e out.h5 ] && [ ! -e out.xmf ] && [ ! -e out.fields.h5 ]; then
			ok "$tool, /scene@$2 $3: exit 1, '$l1'"
		else nok "$tool, /scene@$2 $3: exit 1, the file and the attribute named" \
			"exit $rc" "$(cat stderr.txt)"; fi
	done
}
if [ -x "$craft" ] && [ -e run.h5 ]; then
	# ATTR KIND BELOW ABOVE: the reals just outside their ranges (shcap-step's options)
	while read -r a kind lo hi; do
		nan=nan; [ $kind = attr-int ] && nan= # an integer cannot be nan
		for v in $lo $hi $nan; do
			"$craft" $kind run.h5 s.h5 /scene "$a" "$v" || echo "Bail out! craft $a $v"
			scene_bad s.h5 "$a" "= $v (out of range)"
		done
		"$craft" attr-string run.h5 s.h5 /scene "$a" 1 || echo "Bail out! craft $a string"
		scene_bad s.h5 "$a" "a string"
		"$craft" attr-delete run.h5 s.h5 /scene "$a" || echo "Bail out! craft delete $a"
		scene_bad s.h5 "$a" "missing"
	done <<-EOF
	ca attr 9e-7 1001
	omega attr -1e-9 1001
	skalak_c attr -1 10001
	height attr -0.5 2e6
	t_end attr 0 2e7
	dt_out attr 0 2e7
	tol attr 0 0.2
	max_volume_drift attr 0 2
	max_top_energy attr 0 2
	min_step attr 0 2
	wall attr-int -1 2
	EOF
	# quad_tol may be missing (files of 0.1.0 integrate at the fine degree)
	for v in -1e-9 0.2 nan; do
		"$craft" attr run.h5 s.h5 /scene quad_tol "$v" && scene_bad s.h5 quad_tol "= $v"
	done
	"$craft" attr-string run.h5 s.h5 /scene quad_tol 1e-5 && scene_bad s.h5 quad_tol "a string"
	"$craft" attr run.h5 s.h5 /scene wall 0.5 && scene_bad s.h5 wall "0.5 (not an integer)"
	for a in law method; do
		"$craft" attr-string run.h5 s.h5 /scene $a imex5 && scene_bad s.h5 $a "'imex5' (unknown)"
		"$craft" attr run.h5 s.h5 /scene $a 1 && scene_bad s.h5 $a "a number"
		"$craft" attr-delete run.h5 s.h5 /scene $a && scene_bad s.h5 $a "missing"
	done
	# flow may be missing (files before relaxation runs were in shear), not unknown; and
	# without flow Ca is 1
	"$craft" attr-string run.h5 s.h5 /scene flow stokes && scene_bad s.h5 flow "'stokes' (unknown)"
	"$craft" attr run.h5 s.h5 /scene flow 1 && scene_bad s.h5 flow "a number"
	"$craft" attr-string run.h5 s.h5 /scene flow none && scene_bad s.h5 flow "none with Ca 0.2"
	# the crash of issue 10: Skalak with C = -1 made shcap-moments exit 139
	"$craft" attr-string run.h5 sk.h5 /scene law skalak &&
	"$craft" attr sk.h5 s.h5 /scene skalak_c -1 && scene_bad s.h5 skalak_c "-1 with law skalak"
else
	nok "crafted /scene attributes: no $craft or no run.h5 (both are made above)"
fi

echo "1..$n"
