#!/bin/sh
# shcap-mesh places several bodies: --at (repeated), --bodies FILE (a table) and
# --random N (random sequential addition, reproducible from its seed, every gap at
# least --min-gap) write /mesh of N bodies in the layout of shcap(5); one body is
# written exactly as before several bodies existed (compared with files from that
# shcap-mesh, tests/data/mesh-main-*.h5); overlapping bodies, bodies cutting the wall,
# bad tables and contradictory options are refused with their exit status and a
# message naming the pair, body or line. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0105

# values NAME FILE: the numbers of dataset /mesh/NAME, one a line, in full precision
values() { h5dump -m %.17g -d "/mesh/$1" "$2" | sed -n '/DATA {/,/}/p' |
	sed -n 's/^ *([0-9,]*): *\([-+0-9.eE]*\),*$/\1/p'; }
# same_mesh A B DESC: /mesh of A and B agree in every attribute and dataset (h5diff)
# and hold the same objects and attributes (h5dump of the headers)
same_mesh() {
	h5dump -H -A -g /mesh "$1" | sed 1d > a.txt
	h5dump -H -A -g /mesh "$2" | sed 1d > b.txt
	if h5diff "$1" "$2" /mesh /mesh >diff.txt 2>&1 && cmp -s a.txt b.txt; then ok "$3"
	else nok "$3" "$(cat diff.txt)" "$(diff a.txt b.txt | head -20)"; fi
}

# ---- one body: the layout of files written before several bodies existed ----
"$mesh" -q -p 4 -o one.h5
same_mesh "$top/tests/data/mesh-main-sphere.h5" one.h5 \
	"one sphere: /mesh as the earlier shcap-mesh wrote it (attributes, datasets, values)"
"$mesh" -q -p 6 --shape rbc --axis x --reference spheroid:1.1,0.7 --height 1.8 \
	--radius 1.1 -o rbc.h5
same_mesh "$top/tests/data/mesh-main-rbc.h5" rbc.h5 \
	"one rbc on axis x with a spheroid reference: /mesh as the earlier shcap-mesh wrote it"
"$mesh" -q -p 4 --at 0,2,0 -o at.h5
same_mesh "$top/tests/data/mesh-main-sphere.h5" at.h5 "--at 0,2,0: the same file as --height 2"
"$mesh" -q -p 4 --height 2.5 -o h.h5
if h5diff -q one.h5 h.h5 /mesh /mesh >/dev/null 2>&1; then
	nok "the comparison can fail: --height 2.5 differs"
else ok "the comparison can fail: --height 2.5 differs"; fi

# ---- --at ----
check "--at twice: two spheres" "$mesh" -q -p 6 --at -1.5,2,0 --at 1.5,2.5,0.5 -o two.h5
h5ls_is two.h5 "two bodies: /mesh/position and reference [6][49], centre [2][3], body_radius [2]" <<'EOF'
/ Group
/mesh Group
/mesh/body_radius Dataset {2}
/mesh/centre Dataset {2, 3}
/mesh/cos_theta Dataset {7}
/mesh/cos_theta_fine Dataset {13}
/mesh/position Dataset {6, 49}
/mesh/reference Dataset {6, 49}
/mesh/weights Dataset {7}
/mesh/weights_fine Dataset {13}
EOF
[ "$(attr two.h5 /mesh/bodies)" = 2 ] && [ "$(attr two.h5 /mesh/shape)" = "sphere sphere" ] &&
	[ "$(attr two.h5 /mesh/axis)" = "z z" ] && [ "$(attr two.h5 /mesh/height)" = 2 ] &&
	[ "$(attr two.h5 /mesh/reference_shape)" = "sphere sphere" ]
report $? "two bodies: /mesh@bodies 2, shape, axis, reference_shape one word each, height body 1's"
[ "$(values centre two.h5 | tr '\n' ' ')" = "-1.5 2 0 1.5 2.5 0.5 " ]
report $? "two bodies: /mesh/centre holds the --at centres"
# row 3 (body 2's x) coefficient of Y_00 is its centre's x times sqrt(4 pi)
got=$(values position two.h5 | sed -n "$((3 * 49 + 1))p")
near "$got" "$(awk 'BEGIN { printf "%.17g", 1.5 * sqrt(4 * atan2(0, -1)) }')" 1e-14
report $? "two bodies: row 3 of /mesh/position is body 2's x (mean 1.5)"
check "--at with --shape rbc --axis z: the options apply to every body" \
	"$mesh" -q -p 6 --shape rbc --axis z --at 0,2,0 --at 3,2,0 -o rbc2.h5
[ "$(attr rbc2.h5 /mesh/shape)" = "rbc rbc" ] && [ "$(attr rbc2.h5 /mesh/axis)" = "z z" ]
report $? "two rbcs: 'rbc rbc', 'z z'"

# ---- refusals: exit 2, one line naming the pair or body, no output ----
# refused WHAT PATTERN ARGS...: exit 2, the first stderr line has PATTERN, no out.h5
refused() {
	_what=$1 _pat=$2
	shift 2
	rm -f out.h5
	"$mesh" -o out.h5 "$@" >stdout.txt 2>stderr.txt
	_rc=$?
	if [ $_rc -eq 2 ] && sed -n 1p stderr.txt | grep -q -- "$_pat" && [ ! -e out.h5 ] &&
	   [ ! -e out.h5.partial ] && [ ! -s stdout.txt ]; then
		ok "$_what: exit 2, '$(sed -n 1p stderr.txt)'"
	else nok "$_what: exit 2, '$_pat'" "exit $_rc" "$(cat stderr.txt)"; fi
}
refused "overlapping spheres" "^shcap-mesh: bodies 1 and 2 overlap (gap -0.25 a)$" \
	-p 6 --at 0,2,0 --at 1.75,2,0
refused "overlapping pair among three, numbered from 1" \
	"^shcap-mesh: bodies 2 and 3 overlap (gap -0.5 a)$" -p 6 --at 0,2,0 --at 5,2,0 --at 5,2,1.5
refused "touching spheres" "bodies 1 and 2 touch (gap 0 a)" -p 6 --at 0,2,0 --at 0,2,2
refused "overlapping ellipsoids (a gap on the surfaces)" "bodies 1 and 2 overlap (gap -0.1" \
	-p 8 --shape ellipsoid:1.2,0.8,1 --at 0,2,0 --at 2.3,2,0
refused "a body cutting the wall" "^shcap-mesh: body 2: the capsule cuts the wall y = 0" \
	-p 6 --at 0,2,0 --at 3,0.5,0
refused "a body touching the wall" "body 1: the capsule cuts the wall" -p 6 --at 0,1,0 --at 3,2,0
usage_error shcap-mesh "--height and --at exclude each other" --at 0,2,0 --height 3
usage_error shcap-mesh "--at: expected 3 numbers separated by commas, got '1,2'" --at 1,2
usage_error shcap-mesh "--at: expected 3 numbers" --at 1,2,3,4
usage_error shcap-mesh "--at: expected 3 numbers" --at 1,nan,3
usage_error shcap-mesh "--at, --bodies and --random exclude one another" --at 0,2,0 \
	--random 3 --region 0,1,2,3,0,1
usage_error shcap-mesh "--region needs --random" --region 0,1,2,3,0,1
usage_error shcap-mesh "--seed needs --random" --seed 3
usage_error shcap-mesh "--random needs --region" --random 3
usage_error shcap-mesh "--region: expected 6 numbers" --random 3 --region 0,1,2,3
usage_error shcap-mesh "--seed: expected an integer from 0 to 4294967295" --random 3 \
	--region 0,1,2,3,0,1 --seed -1
usage_error shcap-mesh "--min-gap: expected a number" --random 3 --region 0,1,2,3,0,1 \
	--min-gap -1

# ---- --bodies FILE ----
cat > table.txt <<'EOF'
# x    y    z    radius  shape                  axis  reference
0      2    0    1       sphere
3.5    2.5  0    1       ellipsoid:1.2,0.9,1    x     spheroid:1,1

-3.5   1.5  0.5  1.1     rbc                    -     initial   # lying flat
0      2    4    0.8     sphere                 -     -
EOF
check "--bodies table.txt: four bodies" "$mesh" -q -p 8 --bodies table.txt -o table.h5
[ "$(attr table.h5 /mesh/bodies)" = 4 ] &&
	[ "$(attr table.h5 /mesh/shape)" = "sphere ellipsoid:1.2,0.9,1 rbc sphere" ] &&
	[ "$(attr table.h5 /mesh/axis)" = "z x y z" ] &&
	[ "$(attr table.h5 /mesh/reference_shape)" = "sphere spheroid:1,1 initial sphere" ] &&
	[ "$(values body_radius table.h5 | tr '\n' ' ')" = "1 1 1.1000000000000001 0.80000000000000004 " ] &&
	[ "$(values centre table.h5 | sed -n 7,9p | tr '\n' ' ')" = "-3.5 1.5 0.5 " ]
report $? "the table's bodies: shapes, axes ('-': the rbc's y), references, radii, centres"
check "--bodies with --reference initial: '-' takes the option's reference" \
	"$mesh" -q -p 8 --reference initial --bodies table.txt -o table2.h5
[ "$(attr table2.h5 /mesh/reference_shape)" = "initial spheroid:1,1 initial initial" ]
report $? "'-' and a missing reference: the --reference given"
# table_refused WANT LINE...: a table of these lines is refused: exit 2, WANT
table_refused() {
	_want=$1
	shift
	printf '%s\n' "$@" > bad.txt
	refused "table $(printf '%s|' "$@")" "$_want" -p 6 --bodies bad.txt
}
table_refused "^shcap-mesh: bad.txt:2: expected x y z radius shape \[axis \[reference\]\], got 4 fields$" \
	"0 2 0 1 sphere" "4 2 0 1"
table_refused "bad.txt:1: expected x y z radius shape \[axis \[reference\]\], got 8 fields" \
	"0 2 0 1 sphere z sphere extra"
table_refused "bad.txt:3: centre y: expected a number, got 'two'" "# c" "" "0 two 0 1 sphere"
table_refused "bad.txt:1: radius: expected a positive number, got '-1'" "0 2 0 -1 sphere"
table_refused "bad.txt:2: shape: expected sphere or ellipsoid" "0 2 0 1 sphere" "3 2 0 1 cube"
table_refused "bad.txt:1: axis: expected x, y or z, got 'w'" "0 2 0 1 sphere w"
table_refused "bad.txt:1: reference: expected sphere or initial" "0 2 0 1 sphere z round"
table_refused "bodies 1 and 2 overlap (gap -1 a)" "0 2 0 1 sphere" "1 2 0 1 sphere"
table_refused "^shcap-mesh: bad.txt: no bodies in the table$" "# nothing" ""
if "$mesh" -q --bodies missing.txt -o out.h5 2>stderr.txt; then rc=0; else rc=$?; fi
[ $rc -eq 1 ] && grep -q "^shcap-mesh: missing.txt: cannot open: No such file" stderr.txt
report $? "a missing table: exit 1, 'missing.txt: cannot open'"

# ---- --random ----
random() { "$mesh" -q -p 4 --random 5 --region -5,5,1.5,4,-5,5 --min-gap 0.2 "$@"; }
check "--random 5 --seed 7" random --seed 7 -o r7.h5
check "--random 5 --seed 7 again" random --seed 7 -o r7b.h5
check "--random 5 --seed 8" random --seed 8 -o r8.h5
[ "$(values centre r7.h5)" = "$(values centre r7b.h5)" ]
report $? "the same seed: the same centres"
[ "$(values centre r7.h5)" != "$(values centre r8.h5)" ]
report $? "another seed: other centres"
# GSL's MT19937 seeded with 7: its first three deviates U give x = -5 + 10 U1,
# y = 1.5 + 2.5 U2, z = -5 + 10 U3 (computed with gsl_rng directly); the first body
# always fits
[ "$(values centre r7.h5 | sed -n 1,3p | tr '\n' ' ')" = \
  "-4.2369170882739127 2.0683476873673499 2.7991879568435252 " ]
report $? "seed 7: body 1 at GSL MT19937's first deviates, to the last digit (portable)"
# every gap of the unit spheres >= 0.2: |ci - cj| - 2 and y - 1
values centre r7.h5 | awk -v g=0.2 '{ c[NR - 1] = $1 } END { n = NR / 3; low = 1e9
	for (i = 0; i < n; i++) { if (c[3 * i + 1] - 1 < low) low = c[3 * i + 1] - 1
		for (j = 0; j < i; j++) { d = 0
			for (k = 0; k < 3; k++) d += (c[3 * i + k] - c[3 * j + k]) ^ 2
			if (sqrt(d) - 2 < low) low = sqrt(d) - 2 } }
	print "smallest gap " low > "log"; exit !(n == 5 && low >= g) }'
report $? "--min-gap 0.2: every pair and the wall at least 0.2 a apart"
check "--random 6 rbcs with --min-gap 0.1 (gaps on the surfaces)" "$mesh" -q -p 8 \
	--shape rbc --random 6 --region -4,4,1,2,-4,4 --min-gap 0.1 --seed 2 -o rr.h5
refused "--random that cannot fit" "cannot place body [0-9]* of 50 in the region with every gap >= 0.2 a: 10000 tries failed" \
	-p 4 --random 50 --region -2,2,1.5,3,-2,2 --min-gap 0.2
# ---- hostile files of two bodies (tests/fuzz/craft): any reader refuses them, exit 1 ----
craft=$TESTBIN/craft
# hostile DESC WANT FILE: shcap-step on FILE exits 1, its first stderr line has WANT
hostile() {
	rm -f out.h5
	"$step" -q --ca 0.1 --t-end 0.1 -o out.h5 "$3" >stdout.txt 2>stderr.txt
	_rc=$?
	if [ $_rc -eq 1 ] && sed -n 1p stderr.txt | grep -q -- "$2" && [ ! -e out.h5 ]; then
		ok "$1: exit 1, '$(sed -n 1p stderr.txt)'"
	else nok "$1: exit 1, '$2'" "exit $_rc" "$(cat stderr.txt)"; fi
}
if [ -x "$craft" ]; then
	"$craft" attr-int two.h5 b0.h5 /mesh bodies 0 &&
	"$craft" attr-int two.h5 b3.h5 /mesh bodies 3 &&
	"$craft" attr-delete two.h5 bnone.h5 /mesh bodies &&
	"$craft" attr-string two.h5 words.h5 /mesh shape "sphere" &&
	"$craft" attr-string two.h5 axis.h5 /mesh axis "z q" &&
	"$craft" attr two.h5 height.h5 /mesh height 2.5 ||
		echo "Bail out! tests/fuzz/craft could not write the meshes of two bodies"
	hostile "/mesh@bodies 0" "b0.h5: /mesh attribute bodies = 0 outside 1..1024" b0.h5
	hostile "/mesh@bodies 3 for two" "b3.h5: dataset /mesh/centre has shape 2x3, expected 3x3" b3.h5
	hostile "/mesh@bodies removed from two" "dataset /mesh/centre has shape 2x3, expected 1x3" bnone.h5
	hostile "one shape for two bodies" "/mesh attribute shape has 1 words, expected 2" words.h5
	hostile "a bad axis of body 2" "/mesh attribute axis, body 2: expected x, y or z, got 'q'" axis.h5
	hostile "/mesh@height not body 1's" "/mesh radius 1 and height 2.5 are not body 1's" height.h5
else
	skip "no $craft (make unit builds it)"
fi

printf '1..%d\n' "$n"
[ "$failed" -eq 0 ]
