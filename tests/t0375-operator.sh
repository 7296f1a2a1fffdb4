#!/bin/sh
# t0370-operator: shcap-step --operator FILE, the dense operator of a reference that is
# not a sphere kept for the runs of a study: measured and written by the first run, read
# by the next (the same states, bit for bit), scaled to another Ca (the states of a run
# that measures its own to round-off), taken for the same shape elsewhere (another
# height), refused for another reference, fine degree, lambda or a file that is not
# one (exit 1 naming the file, no output); a sphere reference ignores it. p = 6 red
# cell, t = 0.2. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0370

# the largest |difference| of /state/x of two runs (awk over h5dump's numbers); nothing
# when either cannot be read
xdiff() {
	[ -f "$1" ] && [ -f "$2" ] || return
	for _f in "$1" "$2"; do
		h5dump -d /state/x -y -w 0 -m %.17g "$_f" | sed -n '/DATA {/,/^ *}/p' |
			tr ',' '\n' | grep -E '^ *-?[0-9]' >"$_f.x"
	done
	paste "$1.x" "$2.x" | awk '{ d = $1 - $2; if (d < 0) d = -d; if (d > m) m = d } END { print m + 0 }'
}

"$mesh" -q -p 6 --height 2 --shape rbc --reference initial -o rbc.h5 &&
	"$mesh" -q -p 6 --height 3 --shape rbc --reference initial -o rbc3.h5 &&
	"$mesh" -q -p 6 --height 2 --shape rbc --reference spheroid:1.3,0.6 -o sph.h5 &&
	"$mesh" -q -p 6 -u 3 --height 2 --shape rbc --reference initial -o rbcu3.h5 &&
	"$mesh" -q -p 6 --height 2 -o ball.h5 || { echo "Bail out! shcap-mesh failed"; exit 1; }
S="-q --threads 2 --omega 1.6667 --t-end 0.2 --law skalak --bending 0.01"

"$step" $S --ca 0.15 --operator op.h5 -o r1.h5 rbc.h5 2>log &&
	[ -f op.h5 ] && [ "$(attr r1.h5 /run/operator_loaded)" = 0 ] &&
	[ "$(attr r1.h5 /run/operator_evals)" -ge 148 ]
report $? "no file yet: the run measures the operator (3(p+1)^2 + 1 evaluations) and writes it"
"$step" $S --ca 0.15 -o r0.h5 rbc.h5 2>log &&
	"$step" $S --ca 0.15 --operator op.h5 -o r2.h5 rbc.h5 2>>log &&
	[ "$(attr r2.h5 /run/operator_loaded)" = 1 ] && [ "$(attr r2.h5 /run/operator_evals)" = 0 ] &&
	h5diff r0.h5 r2.h5 /state/x >>log && h5diff r1.h5 r2.h5 /state/x >>log
report $? "the next run reads it (no evaluations): the states of a run that measures its own, bit for bit"

# L is proportional to 1/Ca: scaled, measured 3.4e-14 from a run measuring at Ca 0.3
"$step" $S --ca 0.3 --operator op.h5 -o r3.h5 rbc.h5 2>log &&
	"$step" $S --ca 0.3 -o r4.h5 rbc.h5 2>>log && [ "$(attr r3.h5 /run/operator_loaded)" = 1 ]
st=$? d=$(xdiff r3.h5 r4.h5)
[ $st -eq 0 ] && near "$d" 0 1e-12
report $? "another Ca: the operator scaled, the states within 1e-12 of a run measuring its own ($d)"
# a translated shape: measured 2.3e-14
"$step" $S --ca 0.15 --operator op.h5 -o r5.h5 rbc3.h5 2>log &&
	"$step" $S --ca 0.15 -o r6.h5 rbc3.h5 2>>log && [ "$(attr r5.h5 /run/operator_loaded)" = 1 ]
st=$? d=$(xdiff r5.h5 r6.h5)
[ $st -eq 0 ] && near "$d" 0 1e-12
report $? "the same cell at height 3: read, the states within 1e-12 of its own operator's ($d)"

exits_with 1 "op.h5: the operator of another reference shape" "$step" $S --ca 0.15 --operator op.h5 -o x1.h5 sph.h5 &&
	! [ -e x1.h5 ]
report $? "another reference (a spheroid): exit 1 naming the file and why, no output"
exits_with 1 "op.h5: the operator of another mesh" "$step" $S --ca 0.15 --operator op.h5 -o x2.h5 rbcu3.h5 &&
	! [ -e x2.h5 ]
report $? "another fine degree (-u 3): refused"
exits_with 1 "op.h5: the operator of another scene (lambda" "$step" $S --ca 0.15 --lambda 2 --operator op.h5 -o x3.h5 rbc.h5
report $? "another viscosity ratio: refused"
echo "not an operator" >junk.h5
exits_with 1 "junk.h5" "$step" $S --ca 0.15 --operator junk.h5 -o x4.h5 rbc.h5
report $? "a file that is not HDF5: refused, naming it"
"$step" $S --ca 0.15 --operator ball-op.h5 -o b.h5 ball.h5 2>log && ! [ -e ball-op.h5 ]
report $? "a sphere reference: its operator needs no file, none is written"
"$step" --help | grep -q -- "--operator=FILE"
report $? "--help names --operator"
echo "1..$n"
