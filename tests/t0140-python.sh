#!/bin/sh
# t0140-python: share/python/shcap_files.py, the README's "From Python", where python3
# has h5py and numpy (python3-h5py; the whole file is a TAP skip otherwise). The mesh it
# builds with h5py's own types (variable-length UTF-8 strings) is the mesh of shcap-mesh
# (coefficients and grids within 2e-14: 3e-15 is reached, the round-off of analysing the
# grid values in C), which shcap-step accepts and steps as it steps shcap-mesh's (states
# within 2e-13 after two outputs: 2e-14 is reached); its reading of a run and its moments
# gives the shapes and units of shcap(5) and the values of shcap-moments --tsv; its plot
# is a PNG where matplotlib is installed. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
script=$top/share/python/shcap_files.py

# pyenv and virtualenvs put a python3 without Debian's modules first in PATH
py=
for c in ${PYTHON:-} python3 /usr/bin/python3; do
	if command -v "$c" >/dev/null 2>&1 && "$c" -c 'import h5py, numpy' 2>/dev/null; then
		py=$c
		break
	fi
done
if [ -z "$py" ]; then
	echo "1..0 # SKIP no python3 with h5py and numpy (Debian: python3-h5py)"
	exit 0
fi
scratch t0140
PATH=$BIN:$PATH
echo "# $py: h5py $("$py" -c 'import h5py; print(h5py.__version__)')"

run() { shcap-step -q --threads 1 --ca 0.2 --omega 1.6667 --t-end 0.2 --dt-out 0.1 -o "$2" "$1"; }
# same_mesh DESCRIPTION A B: one test: the datasets of /mesh in A and B within 2e-14
same_mesh() {
	: >log
	for d in position reference cos_theta weights cos_theta_fine weights_fine; do
		h5diff -d 2e-14 "$2" "$3" "/mesh/$d" >>log 2>&1 || echo "differ: /mesh/$d" >>log
	done
	grep -q "^differ" log
	report $((!$?)) "$1"
}

"$py" "$script" mesh -p 6 pm.h5 2>log && shcap-mesh -q -p 6 -o sm.h5 &&
	h5dump -a /mesh/shape pm.h5 | grep -q "STRSIZE H5T_VARIABLE" &&
	h5dump -a /mesh/shape pm.h5 | grep -q CSET_UTF8
report $? "mesh -p 6: written with h5py's own types (shape a variable-length UTF-8 string)"
same_mesh "mesh -p 6 is shcap-mesh -p 6 (every /mesh dataset within 2e-14)" pm.h5 sm.h5
"$py" "$script" mesh -p 8 -u 3 --height 2.5 --axes 1.3,1,0.8 pe.h5 2>log &&
	shcap-mesh -q -p 8 -u 3 --height 2.5 --shape ellipsoid:1.3,1,0.8 -o se.h5
report $? "mesh -p 8 -u 3 --height 2.5 --axes 1.3,1,0.8 and the same from shcap-mesh"
same_mesh "the ellipsoid is shcap-mesh's (every /mesh dataset within 2e-14)" pe.h5 se.h5

run pm.h5 pr.h5 2>log
report $? "shcap-step accepts the mesh built in Python and steps it (t = 0 to 0.2)"
run sm.h5 sr.h5 2>log && h5diff -d 2e-13 sr.h5 pr.h5 /state/x >log 2>&1
report $? "its states are those of shcap-mesh's mesh (/state/x within 2e-13)"
: >log
test "$(states pr.h5)" = 3 && test "$(attr pr.h5 /state/complete)" = 1
report $? "the run is complete: 3 states"

shcap-moments -q -o pmom.h5 pr.h5 && shcap-moments -q --tsv pr.h5 >pmom.tsv &&
	"$py" "$script" show pr.h5 pmom.h5 >show.txt 2>log
report $? "show reads the run and its moments"
val() { sed -n "s/^$1 //p" show.txt; }
cp show.txt log
test "$(val x_shape)" = "3 3 49" && test "$(val t_shape)" = 3 && test "$(val bodies)" = 1 &&
	test "$(val centroid_shape)" = "3 3" && test "$(val stresslet_shape)" = "3 3 3"
report $? "shapes as h5py gives them: /state/x (nt, 3, (p+1)^2), centroid (nt, 3), stresslet (nt, 3, 3)"
test "$(val x_units)" = a && test "$(val t_units)" = 1/gamma_max && test "$(val law)" = neo-hookean &&
	test "$(val ca)" = "0.2 1" && test "$(val d_hat_units)" = 1
report $? "units and strings as str: x in a, t in 1/gamma_max, law neo-hookean, ca 0.2 units 1"
near "$(val d_hat_last)" "$(tsv_col pmom.tsv d_hat 3)" 1e-11 &&
	near "$(val centroid_y_last)" "$(tsv_col pmom.tsv centroid_y 3)" 1e-11
report $? "D^ and centroid y at the last time are shcap-moments --tsv's (to its 12 digits)"
near "$(val mean_y_last)" 2 1e-3
report $? "c_00 of y / sqrt(4 pi) is the centre height, about 2 (coefficient order n*n + n + m)"

# the bodies of a mesh: one body of an older file, and several
"$py" "$script" bodies sm.h5 >b1.txt 2>log && cp b1.txt log &&
	[ "$(cut -d' ' -f1-8 b1.txt)" = "1 0 2 0 1 sphere z sphere" ]
report $? "bodies of a one-body file: body 1 at (0, 2, 0), sphere, axis z (no /mesh@bodies)"
printf '%s\n' "0 2 0 1 sphere" "3.5 2.5 0.5 1 ellipsoid:1.2,0.9,1 x spheroid:1,1" \
	"-3.5 1.5 0.5 1.1 rbc - initial" > table.txt
shcap-mesh -q -p 6 --bodies table.txt -o b3.h5 && "$py" "$script" bodies b3.h5 >b3.txt 2>log
report $? "bodies of a mesh of three"
cp b3.txt log
# the means of a sphere, an ellipsoid and an rbc, symmetric about their centres, are
# the centres: to the 12 digits printed
[ "$(cut -d' ' -f1-8 b3.txt)" = "1 0 2 0 1 sphere z sphere
2 3.5 2.5 0.5 1 ellipsoid:1.2,0.9,1 x spheroid:1,1
3 -3.5 1.5 0.5 1.1 rbc y initial" ] && awk '{ for (k = 0; k < 3; k++) {
		d = $(9 + k) - $(2 + k); if (d > 1e-12 || d < -1e-12) exit 1 } }' b3.txt
report $? "three bodies: centres, radii, shape, axis and reference words body by body; rows 3b..3b+2 of /mesh/position are body b's (their means the centres)"

if "$py" -c 'import matplotlib' 2>/dev/null; then
	"$py" "$script" plot pmom.h5 dhat.png 2>log && [ "$(head -c 4 dhat.png | tail -c 3)" = PNG ]
	report $? "plot: D^(t) as a PNG (matplotlib)"
else
	skip "no matplotlib (python3-matplotlib)"
fi

echo "1..$n"
[ "$failed" -eq 0 ]
