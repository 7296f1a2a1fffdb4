#!/bin/sh
# t0400-moments: shcap-moments on analytic meshes (volume, centroid, D^, Taylor D), on a
# constructed run translating rigidly (velocity, zero stresslet, /state dropped or kept),
# on runs crafted to a viscosity ratio 5 (the stresslet's double layer), on the far-field
# lift of real runs at lambda 1 and 5 (shcap-step --lambda 5), in a pipe, on bad input and
# bad usage; its man page. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0400
PATH=$BIN:$PATH

# --- analytic meshes (the quantities need no scene) ---
shcap-mesh -q -p 8 --height 3 -o sphere.h5
shcap-moments -q --tsv sphere.h5 >sphere.tsv
near "$(tsv_col sphere.tsv volume)" 4.18879020478639 1e-10
report $? "sphere: volume = 4π/3 to 1e-10"
near "$(tsv_col sphere.tsv area)" 12.5663706143592 1e-10
report $? "sphere: area = 4π to 1e-10"
near "$(tsv_col sphere.tsv centroid_y)" 3 1e-10
report $? "sphere at height 3: centre of mass y = 3"
near "$(tsv_col sphere.tsv surface_centroid_y)" 3 1e-10
report $? "sphere at height 3: surface centroid y = 3"
near "$(tsv_col sphere.tsv d_hat)" 0 1e-10
report $? "sphere: D^ = 0"
test "$(tsv_col sphere.tsv velocity_x)" = nan && test "$(tsv_col sphere.tsv dN)" = nan
report $? "mesh file: no velocity and no scene, so velocity and dN are nan in the table"

shcap-mesh -q -p 8 --height 7.5 | shcap-moments -q --tsv >moved.tsv
near "$(tsv_col moved.tsv centroid_y)" 7.5 1e-10 && near "$(tsv_col moved.tsv centroid_x)" 0 1e-10
report $? "translated sphere (height 7.5): centroid (0, 7.5, 0)"

shcap-mesh -q -p 8 --shape ellipsoid:1.3,1,0.8 | shcap-moments -q --tsv >ell.tsv
near "$(tsv_col ell.tsv volume)" 4.35634181297784 1e-10
report $? "ellipsoid 1.3,1,0.8: volume = 4π ABC/3"
near "$(tsv_col ell.tsv d_hat)" 0.238095238095238 1e-10
report $? "ellipsoid: D^ = (A - C)/(A + C), L'min on the pole"
near "$(tsv_col ell.tsv d_taylor)" 0.130434782608696 1e-10
report $? "ellipsoid: Taylor D = (A - B)/(A + B) in the shear plane"
near "$(tsv_col ell.tsv area)" 13.3029576129659 1e-6
report $? "ellipsoid: area within 1e-6 at fine degree 16"

# --- the deformation from the rest shape: d_rest, stretch_max, stretch_min ---
# the ellipsoid above rests as the unit sphere (its reference): an affine deformation of
# it, so d_rest is D^ and the stretches are the semi-axes
near "$(tsv_col ell.tsv d_rest)" 0.238095238095238 1e-10
report $? "ellipsoid on a sphere reference: d_rest = D^ = (A - C)/(A + C)"
near "$(tsv_col ell.tsv stretch_max)" 1.3 1e-10 && near "$(tsv_col ell.tsv stretch_min)" 0.8 1e-10
report $? "and its largest and smallest stretches are A and C"
shcap-mesh -q -p 8 --shape rbc --reference initial | shcap-moments -q --tsv >rbc.tsv
near "$(tsv_col rbc.tsv d_rest)" 0 1e-10 &&
	awk -F '\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "d_hat") c = i }
	    NR == 2 { exit !($c > 0.8) }' rbc.tsv
report $? "red cell at rest (reference initial): D^ > 0.8 (the disc's shape), d_rest = 0"
shcap-mesh -q -p 8 --shape rbc | shcap-moments -q --tsv >rbcs.tsv
awk -F '\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i }
    NR == 2 { exit !($c["d_rest"] > 0.2 && $c["stretch_max"] > 1.2 && $c["stretch_min"] < 0.8) }' rbcs.tsv
report $? "red cell on the sphere (pre-stressed): d_rest, stretches measure the way from the sphere"
head -n 1 sphere.tsv | awk -F '\t' '{ exit !($(NF - 2) == "d_rest" && $(NF - 1) == "stretch_max" &&
	$NF == "stretch_min" && $(NF - 3) == "inclination") }'
report $? "--tsv: d_rest, stretch_max, stretch_min are the last columns, after inclination"

# --- file output ---
shcap-mesh -q -p 6 -o m6.h5
shcap-moments -q -o mom.h5 m6.h5
check "writes /moments/d_hat with /mesh carried along" \
	sh -c 'h5ls mom.h5/moments/d_hat && h5ls mom.h5/mesh/position'
check "dataset units and definition attributes" \
	sh -c 'h5dump -a /moments/volume/units mom.h5 | grep -q "a^3" &&
	       h5dump -a /moments/d_hat/definition mom.h5 | grep -q "L.max"'
check "history names shcap-mesh and shcap-moments" \
	sh -c 'h5dump -a /history mom.h5 | grep -q shcap-mesh &&
	       h5dump -a /history mom.h5 | grep -q shcap-moments'
shcap-mesh -q -p 6 | shcap-moments -q | shcap-moments -q --tsv >/dev/null 2>log
report $? "pipe: shcap-mesh | shcap-moments | shcap-moments --tsv"

# --- a run translating rigidly: x = x0 + U0 t, u = U0 = (0.1, 0.02, -0.03) ---
if [ -x "$TESTBIN/t-moments" ] && "$TESTBIN/t-moments" --write-run m6.h5 run.h5 2>log; then
	shcap-moments -q --tsv -o runm.h5 run.h5 >run.tsv
	report $? "constructed run: --tsv -o writes both"
	test "$(awk 'END { print NR }' run.tsv)" -eq 6
	report $? "constructed run: header and 5 rows"
	near "$(tsv_col run.tsv velocity_x 5)" 0.1 1e-12 && near "$(tsv_col run.tsv velocity_y 5)" 0.02 1e-12 &&
		near "$(tsv_col run.tsv velocity_z 5)" -0.03 1e-12
	report $? "rigid translation: velocity = U0"
	near "$(tsv_col run.tsv centroid_y 5)" 2.04 1e-12
	report $? "rigid translation: centroid y = 2 + 0.02 t at t = 2"
	near "$(tsv_col run.tsv u_slip 5)" 1.94 1e-12
	report $? "u_slip = gamma h - U_x = 2.04 - 0.1"
	near "$(tsv_col run.tsv stresslet_yy 3)" 0 1e-12 && near "$(tsv_col run.tsv dN 3)" 0 1e-12
	report $? "unstrained sphere: zero stresslet and dN"
	! h5ls runm.h5/state >/dev/null 2>&1 && h5ls runm.h5/scene >/dev/null 2>&1
	report $? "/state dropped, /scene carried"
	shcap-moments -q --keep-state -o keep.h5 run.h5
	h5ls keep.h5/state/x >/dev/null 2>&1
	report $? "--keep-state keeps /state"
else
	report 1 "constructed run: helper $TESTBIN/t-moments"
fi

# --- viscosity contrast: the stresslet's double layer -Ca (1 - lambda) W, W = int (u n + n u) dS.
# The helper's run is stretched, so it carries a load, and moves with u = U0 + E x,
# E = [0.2 0.1 0; 0.1 -0.3 0.05; 0 0.05 0.1] (t-moments.c, STRAIN), Ca 0.15: by the
# divergence theorem W = 2 V E, so crafted to lambda 5 its stresslet exceeds lambda 1's by
# 8 Ca V E and dN by 8 (E_xx - 2 E_yy + E_zz) = 7.2, whatever the load ---
if "$TESTBIN/t-moments" --write-strain-run m6.h5 strain1.h5 2>log &&
	"$TESTBIN/craft" attr strain1.h5 strain5.h5 /scene lambda 5 2>log; then
	shcap-moments -q --tsv -o s1.h5 strain1.h5 >s1.tsv && shcap-moments -q --tsv -o s5.h5 strain5.h5 >s5.tsv
	report $? "runs with a straining velocity at lambda 1 and (crafted) 5: measured"
	# the table prints 12 significant digits of values up to ~10: achieved 6e-12, a few
	# units of the last digit
	awk -F '\t' 'NR == FNR { for (i = 1; i <= NF; i++) a[FNR, i] = $i; next }
		FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
		{ v = a[FNR, c["volume"]]; split("xx 0.2 xy 0.1 xz 0 yy -0.3 yz 0.05 zz 0.1", e, " ")
		  for (k = 1; k < 12; k += 2) {
			j = c["stresslet_" e[k]]; d = $j - a[FNR, j] - 8 * 0.15 * v * e[k + 1]
			if (d < 0) d = -d; if (d > m) m = d }
		  j = c["dN"]; d = $j - a[FNR, j] - 7.2; if (d < 0) d = -d; if (d > m) m = d
		  j = c["stresslet_yy"]; s = a[FNR, j]; if (s < 0) s = -s; if (s > big) big = s }
		END { printf "largest deviation %g, |S_yy| at lambda 1 up to %g\n", m, big
		      exit !(FNR == 6 && m < 3e-11 && big > 1e-3) }' s1.tsv s5.tsv >log
	report $? "lambda 5 - lambda 1: stresslet + 8 Ca V E, dN + 7.2 in every state ($(cat log))"
	test "$(attr s5.h5 /moments/lambda)" = 5 && test "$(attr s1.h5 /moments/lambda)" = 1 &&
		test "$(attr s5.h5 /moments/stresslet_terms)" = "load-dipole double-layer" &&
		test "$(attr s1.h5 /moments/stresslet_terms)" = "load-dipole" &&
		attr s5.h5 /moments/stresslet/definition | grep -q "(1 - lambda) W"
	report $? "/moments@lambda and @stresslet_terms record the double layer; the definition names it"
	h5diff s1.h5 s5.h5 /moments/d_hat && h5diff s1.h5 s5.h5 /moments/velocity
	report $? "lambda changes the stresslet alone: d_hat and velocity identical (h5diff)"
else
	report 1 "runs with a straining velocity: helper $TESTBIN/t-moments and craft"
fi

# --- DESIGN §7 cross-check: far from the wall (H = 5, steady shear, Ca 0.15, p = 6)
# u_lat follows the stresslet, -(9/64π)(a/h)² S_yy/Ca, within 15%; shcap-step is this
# project's own tool: missing or failing, the pipeline test fails ---
shcap-mesh -q -p 6 --height 5 | shcap-step -q --ca 0.15 --t-end 10 -o far.h5 2>log &&
	shcap-moments -q --tsv far.h5 >far.tsv 2>log
report $? "steady shear at H = 5: shcap-mesh | shcap-step | shcap-moments --tsv"
u=$(tsv_col far.tsv u_lat 101) h=$(tsv_col far.tsv centroid_y 101) syy=$(tsv_col far.tsv stresslet_yy 101)
awk -v u="$u" -v h="$h" -v s="$syy" 'BEGIN { f = -9 / (64 * atan2(0, -1)) * s / (h * h) / 0.15
	printf "u_lat %g, stresslet formula %g, ratio %g\n", u, f, u / f
	exit !(u / f > 0.85 && u / f < 1.15) }' >log
report $? "H = 5, t = 10: u_lat / stresslet formula within 15% ($(cat log))"
# --- the same at lambda 5, a real run of shcap-step --lambda 5 (p 5, t = 2: 2.4 s CPU):
# the formula holds with the full stresslet, double layer included. Measured u_lat /
# formula 0.928 at t = 2 (0.929 at p 6, and 0.929 to 0.932 from t = 2 to 10 at p 6); the
# load's dipole alone (the run crafted to lambda 1, whose stresslet leaves the double
# layer out) gives 0.34 (0.36 at t = 10), so the band of 15% needs the double layer ---
shcap-mesh -q -p 5 --height 5 |
	shcap-step -q --ca 0.15 --lambda 5 --t-end 2 --dt-out 0.5 -o far5.h5 2>log &&
	shcap-moments -q --tsv far5.h5 >far5.tsv 2>log
report $? "steady shear at H = 5, lambda 5: shcap-mesh | shcap-step --lambda 5 | shcap-moments --tsv"
u=$(tsv_col far5.tsv u_lat 5) h=$(tsv_col far5.tsv centroid_y 5) syy=$(tsv_col far5.tsv stresslet_yy 5)
awk -v u="$u" -v h="$h" -v s="$syy" 'BEGIN { f = -9 / (64 * atan2(0, -1)) * s / (h * h) / 0.15
	printf "u_lat %g, stresslet formula %g, ratio %g\n", u, f, u / f
	exit !(u / f > 0.85 && u / f < 1.15) }' >log
report $? "H = 5, lambda 5, t = 2: u_lat / stresslet formula within 15% ($(cat log))"
"$TESTBIN/craft" attr far5.h5 far5as1.h5 /scene lambda 1 2>log &&
	shcap-moments -q --tsv far5as1.h5 >far5as1.tsv 2>log
report $? "the lambda 5 run crafted to lambda 1 (the load's dipole alone): measured"
s1=$(tsv_col far5as1.tsv stresslet_yy 5)
awk -v u="$u" -v h="$h" -v s="$s1" 'BEGIN { f = -9 / (64 * atan2(0, -1)) * s / (h * h) / 0.15
	printf "u_lat %g, formula with the dipole alone %g, ratio %g\n", u, f, u / f
	exit !(u / f < 0.85 || u / f > 1.15) }' >log
report $? "lambda 5: the load's dipole alone misses the lift by more than 15% ($(cat log))"
# dN follows the full stresslet
awk -F '\t' 'NR == FNR { if (FNR == 6) for (i = 1; i <= NF; i++) a[i] = $i; next }
	FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	FNR == 6 { sxx = $c["stresslet_xx"]; syy = $c["stresslet_yy"]; szz = $c["stresslet_zz"]
		f = (sxx - 2 * syy + szz) / (0.15 * $c["volume"]); dl = syy - a[c["stresslet_yy"]]
		printf "dN %.12g, (S_xx - 2 S_yy + S_zz)/(Ca V) %.12g, S_yy - S_yy(dipole) %g\n", $c["dN"], f, dl
		d = $c["dN"] - f; if (d < 0) d = -d; if (dl < 0) dl = -dl
		ok = d < 1e-10 * (f < 0 ? -f : f) && dl > 1e-3 * (syy < 0 ? -syy : syy) }
	END { exit !ok }' far5as1.tsv far5.tsv >log
report $? "lambda 5: dN = (S_xx - 2 S_yy + S_zz)/(Ca V) of the stresslet with its double layer ($(cat log))"
test "$(attr far5.h5 /scene/lambda)" = 5 && attr far5.h5 /run/terms | grep -q double-layer
report $? "the run records lambda 5 and names the double layer in /run@terms"

# --- bad input: exit 1, "shcap-moments: FILE: ...", no output file ---
exits_with 1 "shcap-moments: nosuch.h5:" shcap-moments -o x.h5 nosuch.h5 && ! [ -e x.h5 ]
report $? "missing input: exit 1 naming the file, no output"
echo "not hdf5" >text.h5
exits_with 1 "shcap-moments: text.h5:" shcap-moments -o x.h5 text.h5 && ! [ -e x.h5 ]
report $? "not an HDF5 file: exit 1"
h5mkgrp -p empty.h5 /other 2>/dev/null
exits_with 1 "/mesh" shcap-moments -o x.h5 empty.h5 && ! [ -e x.h5 ] && ! [ -e x.h5.partial ]
report $? "HDF5 without /mesh: exit 1 naming /mesh"
head -c 3000 m6.h5 >trunc.h5
exits_with 1 "shcap-moments: trunc.h5:" shcap-moments -o x.h5 trunc.h5
report $? "truncated file: exit 1"

# --- a /scene whose membrane law cannot be set up (issue 10: law skalak, skalak_c = -1
# crashed shcap-moments with exit 139): exit 1 naming the input, no output ---
shcap-mesh -q -p 4 | shcap-step -q --ca 0.1 --law skalak --skalak-c 1 --t-end 0.2 -o sk.h5 &&
	"$TESTBIN/craft" attr sk.h5 skneg.h5 /scene skalak_c -1 2>log
report $? "a Skalak run crafted with /scene@skalak_c = -1"
exits_with 1 "^shcap-moments: skneg.h5: .*[Ss]kalak" shcap-moments -o x.h5 skneg.h5 &&
	! [ -e x.h5 ] && ! [ -e x.h5.partial ]
report $? "skalak_c = -1: exit 1, the message names the input and the Skalak C, no output"
exits_with 1 "^shcap-moments: skneg.h5: .*[Ss]kalak" shcap-moments --tsv skneg.h5
report $? "skalak_c = -1 with --tsv: exit 1, nothing on standard output"

# --- usage ---
exits_with 2 "standard output" shcap-moments --tsv -o - m6.h5
report $? "--tsv with -o -: usage error (exit 2)"
exits_with 2 "unknown" shcap-moments --bogus m6.h5
report $? "unknown option: exit 2"
exits_with 2 "unexpected argument" shcap-moments m6.h5 m6.h5
report $? "two inputs: exit 2"
shcap-moments --help >log 2>&1 && grep -q -- "--keep-state" log && grep -q -- "--tsv" log
report $? "--help prints the options, exit 0"

# --- manual ---
if command -v mandoc >/dev/null 2>&1; then
	mandoc_clean "$MAN/man1/shcap-moments.1" "shcap-moments.1: mandoc -Tlint -W warning clean"
	synopsis_lists shcap-moments --tsv --keep-state "-o file"
else
	skip "mandoc not installed: shcap-moments.1 not linted"
	skip "mandoc not installed: the SYNOPSIS of shcap-moments.1 not read"
fi

# -V; --help against the manual's SYNOPSIS (compared without white space)
help_and_version shcap-moments
long_options_in_man shcap-moments

echo "1..$n"
[ "$failed" -eq 0 ]
