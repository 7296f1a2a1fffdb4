#!/bin/sh
# t0405-moments-bodies: shcap-moments, shcap-lag and shcap-export on a run of two bodies,
# made without the stepper: tests/fuzz/craft pair turns a one-body run into a run of two
# in which body 2 is body 1 translated by D = (3, 0.5, 0) (positions shifted in the
# degree-0 coefficients, velocities equal, the estimate's companions too). So every
# per-body moment of body 2 is body 1's, but the centroids (shifted by D) and the slip
# (gamma D_y more); the total stresslet is twice one body's; the relative position is D;
# shcap-lag's lines agree; swapping the bodies swaps the rows; the export holds both.
# And the one-body run's outputs are the pair's body-1 rows without the new columns.
# TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0405
PATH=$BIN:$PATH
craft=$TESTBIN/craft

# one body, two periods of the paper's scene at p 6 with its error estimate (7 s CPU)
shcap-mesh -q -p 6 -o m.h5 &&
	shcap-step -q --threads 1 --ca 0.15 --omega 1.6667 --periods 2 --estimate -o r.h5 m.h5 2>log
report $? "a one-body run with an estimate (p 6, two periods)"
if ! [ -x "$craft" ] || ! "$craft" pair r.h5 p.h5 3,0.5,0 2>log ||
   ! "$craft" pair r.h5 ps.h5 3,0.5,0 swap 2>>log || ! "$craft" pair r.h5 pg.h5 3,0.5,0 0.75 2>>log
then
	report 1 "craft pair: the run as two bodies, body 2 translated by (3, 0.5, 0)"
	echo "1..$n"
	exit 1
fi
ok "craft pair: the run as two bodies, body 2 translated by (3, 0.5, 0) (and swapped, and with a gap)"
nt=$(states r.h5)

# --- shcap-moments --tsv: long format ---
shcap-moments -q --tsv p.h5 >p.tsv 2>log && shcap-moments -q --tsv ps.h5 >ps.tsv 2>>log &&
	shcap-moments -q --tsv pg.h5 >pg.tsv 2>>log && shcap-moments -q --tsv r.h5 >r.tsv 2>>log
report $? "shcap-moments --tsv of the pair, the swapped pair, the pair with a gap and the one body"
head -n 1 p.tsv | awk -F '\t' '{ exit !($1 == "t" && $2 == "body" && $3 == "gamma") }' &&
	awk -F '\t' -v nt="$nt" 'NR > 1 { if ($2 != (NR % 2 ? 2 : 1)) bad = 1 }
		END { exit !(NR == 1 + 2 * nt && !bad) }' p.tsv
report $? "--tsv of two bodies: columns t, body, gamma, ...; a row per state and body, bodies 1 and 2 in turn"

# Body 2 against body 1, column by column. The table prints 12 significant digits: the
# largest relative deviation measured is 2.2e-12 (surface_centroid_x, values near 3), so
# 1e-11. The inclination of the initial sphere is the angle of round-off (0.05 apart):
# skipped at t = 0, with its error.
cat >same.awk <<'EOF'
BEGIN { FS = "\t"; split(off, d, ",") }
NR == 1 { for (i = 1; i <= NF; i++) name[i] = $i; nf = NF; next }
$2 == 1 { for (i = 1; i <= nf; i++) a[i] = $i; next }
$2 == 2 { for (i = 3; i <= nf; i++) {
		k = name[i]
		if (k ~ /total|relative|gap/ || ($1 == 0 && k ~ /^inclination/)) continue
		w = a[i]
		if (k ~ /^(surface_)?centroid_x$/) w += d[1]
		if (k ~ /^(surface_)?centroid_y$/) w += d[2]
		if (k ~ /^(surface_)?centroid_z$/) w += d[3]
		if (k == "u_slip") w += $3 * d[2]
		e = $i - w; if (e < 0) e = -e; s = w < 0 ? -w : w; if (s < 1) s = 1
		if (!(e / s <= worst)) { worst = e / s; wn = k; wt = $1 }
		n++ } }
END { printf "%d values, largest relative deviation %g (%s, t = %s)\n", n, worst, wn, wt
      exit !(n > 0 && worst < 1e-11) }
EOF
awk -v off=3,0.5,0 -f same.awk p.tsv >log
report $? "body 2 = body 1 in every moment and error but the centroids (+ D) and u_slip (+ gamma D_y) ($(cat log))"
awk -v off=0,0,0 -f same.awk p.tsv >log
test $? -ne 0
report $? "the comparison fails without the offset (so it can fail)"

# the totals: equal bodies, so twice one body's stresslet and volume, and its dN (12
# digits of stresslets up to 1.2: 1e-11 measured, 1e-10); the relative position D to
# round-off (4e-16 measured, 1e-12: the centroids differ by the shift alone)
awk -F '\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	$2 == 1 { split("xx xy xz yy yz zz", k, " ")
		for (j = 1; j <= 6; j++) {
			e = $c["stresslet_total_" k[j]] - 2 * $c["stresslet_" k[j]]; if (e < 0) e = -e
			s = $c["stresslet_" k[j]]; if (s < 0) s = -s; if (s > big) big = s
			if (e > m) m = e }
		e = $c["volume_total"] - 2 * $c["volume"]; if (e < 0) e = -e; if (e > m) m = e
		e = $c["dN_total"] - $c["dN"]; if (e < 0) e = -e; if (e > m) m = e
		r = $c["relative_x"] - 3; if (r < 0) r = -r; if (r > rm) rm = r
		r = $c["relative_y"] - 0.5; if (r < 0) r = -r; if (r > rm) rm = r
		r = $c["relative_z"]; if (r < 0) r = -r; if (r > rm) rm = r
		if ($c["gap"] != "nan" || $c["gap_pair_1"] != "nan") gap = 1 }
	END { printf "totals off by %g (stresslets up to %g), relative position off by %g\n", m, big, rm
	      exit !(m < 1e-10 && big > 1e-3 && rm < 1e-12 && !gap) }' p.tsv >log
report $? "stresslet_total = 2 S, volume_total = 2 V, dN_total = dN, relative = D; no gap in a run without one ($(cat log))"
awk -F '\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	{ if ($c["gap"] != 0.75 || $c["gap_pair_1"] != 1 || $c["gap_pair_2"] != 2) bad = 1 }
	END { exit bad }' pg.tsv
report $? "/state/gap and its pair (0.75, bodies 1 and 2) in the columns gap, gap_pair_1, gap_pair_2"

# a real pair run of shcap-step (p 4, two spheres 2.6 apart, 0.3 s): its /state/gap and
# /state/gap_pair (doubles, as lib/state streams them) are the table's gap columns
shcap-mesh -q -p 4 -o m4.h5 && "$craft" pair m4.h5 m4p.h5 2.6,0,0 2>log &&
	shcap-step -q --threads 1 --ca 0.15 --t-end 0.5 --dt-out 0.25 -o rp.h5 m4p.h5 2>>log &&
	shcap-moments -q --tsv rp.h5 >rp.tsv 2>>log
report $? "a pair run of shcap-step (two spheres 2.6 apart, p 4): shcap-moments --tsv"
h5dump -m %.17g -y -w 0 -d /state/gap rp.h5 | sed -n '/DATA {/,/}/p' | tr -s ', ' '\n\n' |
	grep '^[0-9]' >gap.txt
awk -F '\t' 'NR == FNR { g[FNR - 1] = $1; n = FNR; next }
	FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
	{ k = int((FNR - 2) / 2); e = $c["gap"] - g[k]; if (e < 0) e = -e; if (e > m) m = e
	  if ($c["gap_pair_1"] != 1 || $c["gap_pair_2"] != 2) bad = 1; rows++ }
	END { printf "%d gaps, %d rows, largest difference %g\n", n, rows, m
	      exit !(n == 3 && rows == 6 && m < 1e-11 && !bad) }' gap.txt rp.tsv >log
report $? "the gap columns are the run's /state/gap (12 digits) and pair (1, 2) on both bodies' rows ($(cat log))"

# the gnuplot scripts draw a curve per body from the long table (every N-th line): each
# body's trajectory is its own rows' (gnuplot's table of the plot against the columns)
if command -v gnuplot >/dev/null 2>&1; then
	gnuplot -c "$top/share/gnuplot/trajectory.gp" rp.tsv traj.png 2>log &&
		gnuplot -c "$top/share/gnuplot/dhat.gp" rp.tsv dhat.png 2>>log && [ -s traj.png ] &&
		[ -s dhat.png ] &&
		gnuplot -e "set datafile separator '\t'; set table 'tab.txt';
			plot for [b = 1:2] 'rp.tsv' every 2::(b - 1) using 'centroid_x':'centroid_y'" 2>>log &&
		awk -F '\t' 'NR == FNR { if (FNR > 1) w[n++] = sprintf("%.4g %.4g", $6, $7); next }
			/^ *[-0-9]/ { split($0, v, " "); g[m++] = sprintf("%.4g %.4g", v[1], v[2]) }
			END { for (k = 0; k < n; k++) { j = k % 2 * (n / 2) + int(k / 2)
			      if (w[k] != g[j]) { print "row", k, w[k], "plotted", g[j]; exit 1 } }
			      exit !(n == m && n == 6) }' rp.tsv tab.txt >>log
	report $? "trajectory.gp and dhat.gp draw the long table; every 2::(b-1) picks body b's rows"
else
	skip "gnuplot not installed: the scripts not run on two bodies"
fi

# swapping the bodies swaps the rows: each row of the swapped pair is the pair's row of
# the other body, the relative position negated, all else to the digit
awk -F '\t' 'NR == FNR { if (FNR > 1) row[$1, $2] = $0; else h = $0; next }
	FNR == 1 { nf = split(h, c, "\t"); for (i = 1; i <= nf; i++) if (c[i] ~ /^relative_[xyz]$/) rel[i] = 1
		   next }
	{ split(row[$1, 3 - $2], o, "\t")
	  for (i = 3; i <= NF; i++) if ($i != (i in rel ? (o[i] == 0 ? o[i] : -o[i]) : o[i])) {
		printf "t = %s body %s column %s: %s, the pair %s\n", $1, $2, c[i], $i, o[i]; exit 1 }
	  n++ }
	END { exit !(n > 0) }' p.tsv ps.tsv >log
report $? "swapping the bodies swaps the rows (relative negated)"

# one body: its table is the pair's body-1 rows without body and the suspension's columns
awk -F '\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i != "body" && $i !~ /total|relative|gap/) keep[++k] = i }
	NR == 1 || $2 == 1 { s = $keep[1]; for (j = 2; j <= k; j++) s = s "\t" $keep[j]; print s }' p.tsv >p1.tsv
cmp -s r.tsv p1.tsv
report $? "one body: its --tsv is the pair's body-1 rows without body and the totals, byte for byte"
head -n 1 r.tsv | awk -F '\t' '{ exit !($1 == "t" && $2 == "gamma") }' &&
	! grep -q total r.tsv
report $? "one body: no body column, no totals"

# --- /moments of two bodies ---
shcap-moments -q -o pm.h5 p.h5 2>log && shcap-moments -q -o rm.h5 r.h5 2>>log
report $? "shcap-moments -o of the pair and of the one body"
test "$(attr pm.h5 /moments/bodies)" = 2 && ! h5dump -a /moments/bodies rm.h5 >/dev/null 2>&1
report $? "/moments@bodies = 2 for the pair; no such attribute for one body"
h5ls pm.h5/moments | tr -s ' ' >ls.txt
grep -q "^d_hat Dataset {$nt, 2}" ls.txt && grep -q "^centroid Dataset {$nt, 2, 3}" ls.txt &&
	grep -q "^stresslet Dataset {$nt, 2, 3, 3}" ls.txt && grep -q "^t Dataset {$nt}" ls.txt &&
	grep -q "^stresslet_total Dataset {$nt, 3, 3}" ls.txt && grep -q "^relative Dataset {$nt, 3}" ls.txt &&
	grep -q "^d_hat_err Dataset {$nt, 2}" ls.txt && h5ls pm.h5/moments/estimate/space/d_hat | grep -q "{$nt, 2}"
report $? "/moments: per-body [nt][2]..., t [nt], totals [nt]..., errors and companions per body" "$(cat ls.txt)"

# --- shcap-lag: a line per body ---
shcap-lag -q --skip-periods 1 -o pl.h5 pm.h5 >pl.tsv 2>log &&
	shcap-moments -q ps.h5 | shcap-lag -q --skip-periods 1 >psl.tsv 2>>log &&
	shcap-lag -q --skip-periods 1 rm.h5 >rl.tsv 2>>log
report $? "shcap-lag of the pair, of the swapped pair (in a pipe) and of the one body"
awk -F '\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i
		exit !($1 == "body" && $2 == "ca" && $(NF - 2) == "pair_drift_x") }' pl.tsv &&
	test "$(wc -l <pl.tsv)" -eq 3
report $? "two bodies: a header beginning body, ca, ending pair_drift_x, _y, _z; a line per body"
# the bodies' results agree but the height (2 and 2.5): to 6e-13 relative measured (the
# last digit of u_lat_mean_err, a difference of heights 0.5 apart), checked at 5e-12
awk -F '\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[i] = $i; next }
	NR == 2 { for (i = 1; i <= NF; i++) a[i] = $i; next }
	{ for (i = 2; i <= NF; i++) {
		if (c[i] == "height") { if (!(a[i] == 2 && $i == 2.5)) bad = bad " height"; continue }
		e = $i - a[i]; if (e < 0) e = -e; s = a[i] < 0 ? -a[i] : a[i]
		if (e > 5e-12 * s + 1e-15) bad = bad " " c[i] } }
	END { print "differ:" bad; exit bad != "" }' pl.tsv >log
report $? "shcap-lag: the two bodies' lines agree but their heights (2, 2.5)"
awk -F '\t' 'NR > 1 { for (i = NF - 2; i <= NF; i++) { e = $i < 0 ? -$i : $i; if (e > m) m = e } }
	END { printf "largest drift %g\n", m; exit !(m < 1e-14) }' pl.tsv >log
report $? "a pair translated rigidly together: no relative drift per period (round-off of positions near 3, 4e-16 measured: 1e-14) ($(cat log))"
awk -F '\t' 'NR == FNR { l[FNR] = $0; next }
	FNR > 1 { split(l[5 - FNR], o, "\t")
		  for (i = 2; i <= NF; i++) if ($i != (i > NF - 3 ? -o[i] : o[i])) exit 1 }' pl.tsv psl.tsv &&
	test "$(cut -f 4 psl.tsv | tr '\n' ' ')" = "height 2.5 2 "
report $? "shcap-lag: swapping the bodies swaps the lines (the drift negated)"
cut -f 2- pl.tsv | sed -n 2p | cut -f 1-12 >pl1.txt
sed -n 2p rl.tsv >rl1.txt
cmp -s pl1.txt rl1.txt
report $? "one body: shcap-lag's line is body 1's of the pair (without body and the drift)"
test "$(attr pl.h5 /lag/bodies)" = 2 && test "$(attr pl.h5 /lag/body_2/height)" = 2.5 &&
	h5ls pl.h5/lag/body_1/peak_t >/dev/null && test -n "$(attr pl.h5 /lag/body_1/d_hat_peak_err)" &&
	h5dump -a /lag/pair_drift pl.h5 >/dev/null
report $? "/lag@bodies, /lag/body_B with the one-body attributes, peaks and errors, /lag@pair_drift"

# --- shcap-export: every body in the XDMF ---
shcap-export -q --every 20 -o pe.xmf p.h5 2>log
report $? "shcap-export of the pair"
if command -v python3 >/dev/null 2>&1; then
	cat >check.py <<'EOF'
import os, re, subprocess, sys
import xml.etree.ElementTree as ET
xmf = sys.argv[1]
def say(good, what, detail=""):
    print(("PASS " if good else "FAIL ") + what + ("" if good else ": " + str(detail)[:300]))
def dump(path, h5):
    out = subprocess.run(["h5dump", "-m", "%.17g", "-y", "-w", "0", "-d", path, h5],
                         capture_output=True, text=True, check=True).stdout
    body = out.split("DATA {", 1)[1].split("}", 1)[0]
    return [float(v) for v in re.split(r"[,\s]+", body.strip()) if v]
root = ET.parse(xmf).getroot()
grids = {g.get("Name"): g for g in root.find("Domain").findall("Grid")}
say(set(grids) == {"body 1", "body 2", "wall", "shear"},
    "the Domain holds the temporal collections body 1, body 2, wall and shear", sorted(grids))
sets = subprocess.run(["h5ls", "-r", "pe.fields.h5"], capture_output=True, text=True).stdout
have = {l.split()[0]: l.split("{")[1].split("}")[0].replace(" ", "") for l in sets.splitlines()
        if "Dataset" in l}
bad = []
for item in root.iter("DataItem"):
    f, path = item.text.strip().split(":", 1)
    if f != "pe.fields.h5" or have.get(path) != item.get("Dimensions").replace(" ", ","):
        bad.append(item.text.strip())
say(not bad, "every HDF5 reference of the XDMF exists with its shape", bad[:3])
n = [len(grids[b].findall("Grid")) for b in ("body 1", "body 2")]
say(n == [5, 5], "each body: the 5 exported states", n)
one = dump("/surface/000080/body_1/position", "pe.fields.h5")
two = dump("/surface/000080/body_2/position", "pe.fields.h5")
d = max(abs(b - a - (3, 0.5, 0)[i % 3]) for i, (a, b) in enumerate(zip(one, two)))
say(len(one) == len(two) > 0 and d < 1e-12,
    "state 80: body 2's surface is body 1's moved by D (1e-12; %g)" % d)
EOF
	python3 check.py pe.xmf >py.out 2>py.err || nok "the XDMF checker ran" "$(head -c 600 py.err)"
	while IFS= read -r line; do
		case $line in
		PASS*) ok "export: ${line#PASS }" ;;
		FAIL*) nok "export: ${line#FAIL }" ;;
		esac
	done <py.out
else
	skip "python3 not installed: the XDMF of two bodies is not checked"
fi
shcap-export -q --every 20 -o re.xmf r.h5 2>log && grep -q 'Grid Name="capsule"' re.xmf &&
	! grep -q body re.xmf && h5ls re.fields.h5/surface/000080/position >/dev/null
report $? "one body: the collection capsule, /surface/STATE/position as before"
shcap-export --profile 0 p.h5 >prof.tsv 2>log &&
	awk -F '\t' 'NR == 1 { exit !($3 == "body" && $4 == "phi") }' prof.tsv &&
	awk -F '\t' 'NR > 1 && NF { if ($3 == 1) x1[$4] = $6; else if ($3 == 2) x2[$4] = $6 }
		END { for (k in x1) { e = x2[k] - x1[k] - 3; if (e < 0) e = -e; if (e > m) m = e; n++ }
		      printf "%d points, largest deviation %g\n", n, m; exit !(n > 10 && m < 5e-11) }' prof.tsv >log
report $? "--profile of two bodies: a column body; body 2's section is body 1's moved by 3 in x (12 digits of values up to 4: 5e-12 measured, 5e-11) ($(cat log))"

echo "1..$n"
[ "$failed" -eq 0 ]
