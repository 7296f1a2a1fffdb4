#!/bin/sh
# t0410-lag: shcap-lag on synthetic /moments with known answers (D^ = A + B cos^2 with
# D^_peak 0.25 and lag 0.13, drift 3e-3, mean dN 1.5, 40 outputs per period), steady
# shear, a too short run, bad input and usage; the issue's pipeline; its man page.
# TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0410
PATH=$BIN:$PATH

header='ca	omega	height	d_hat_peak	phase_lag	u_lat_mean	dN_mean	periods_used'

if [ -x "$TESTBIN/t-lag" ] && "$TESTBIN/t-lag" --write-moments osc.h5 1.6666666666666667 2>log &&
	"$TESTBIN/t-lag" --write-moments steady.h5 0 2>log; then
	shcap-lag osc.h5 >osc.tsv 2>note
	report $? "oscillating series: exit 0"
	test "$(head -n 1 osc.tsv)" = "$header" && test "$(awk 'END { print NR }' osc.tsv)" -eq 2
	report $? "prints the header and one line"
	near "$(tsv_col osc.tsv d_hat_peak)" 0.25 1e-6
	report $? "D^_peak = A + B = 0.25 to 1e-6"
	near "$(tsv_col osc.tsv phase_lag)" 0.13 1e-6
	report $? "phase lag = 0.13 to 1e-6"
	near "$(tsv_col osc.tsv u_lat_mean)" 0.003 1e-12
	report $? "mean migration = drift 3e-3 of a linear-plus-periodic height"
	near "$(tsv_col osc.tsv dN_mean)" 1.5 1e-12
	report $? "mean dN over whole periods = 1.5"
	test "$(tsv_col osc.tsv periods_used)" = 5 && grep -q "1 period (given)" note
	report $? "default: skip 1 period, 5 whole periods used, said on stderr"
	near "$(tsv_col osc.tsv ca)" 0.15 0 && near "$(tsv_col osc.tsv height)" 2 0
	report $? "ca and height from /scene"
	shcap-lag -q --skip-periods 3 osc.h5 >s3.tsv && test "$(tsv_col s3.tsv periods_used)" = 3
	report $? "--skip-periods 3: 3 periods used"
	shcap-lag --auto osc.h5 >auto.tsv 2>note && test "$(tsv_col auto.tsv periods_used)" = 6 &&
		grep -q "0 periods (detected)" note
	report $? "--auto: no transient in a periodic series, 6 periods, said on stderr"
	shcap-lag -q --no-header osc.h5 >nh.tsv && test "$(awk 'END { print NR }' nh.tsv)" -eq 1 &&
		test "$(cut -f 8 nh.tsv)" = 5
	report $? "--no-header: the line alone"
	shcap-lag -q -o lag.h5 osc.h5 >/dev/null &&
		h5dump -a /lag/phase_lag -a /lag/periods_used -a /lag/transient lag.h5 >log 2>&1 &&
		h5ls lag.h5/lag/peak_t lag.h5/moments/d_hat >>log 2>&1
	report $? "-o: /lag attributes, the peaks used, /moments carried"
	test "$(h5ls lag.h5/lag/peak_t | sed 's/.*{\([0-9]*\)}.*/\1/')" = 10
	report $? "-o: 10 peaks (two per period) in /lag/peak_t"

	shcap-lag steady.h5 >steady.tsv 2>note
	report $? "steady shear: exit 0"
	test "$(tsv_col steady.tsv phase_lag)" = nan && grep -q "phase lag undefined" note
	report $? "steady shear: phase lag nan, said on stderr"
	near "$(tsv_col steady.tsv d_hat_peak)" 0.299995460007024 1e-11 &&
		near "$(tsv_col steady.tsv u_lat_mean)" 0.01 1e-12
	report $? "steady shear: final D^ and migration over the final half"
	test "$(tsv_col steady.tsv periods_used)" = 0
	report $? "steady shear: 0 periods"

	exits_with 1 "too short" shcap-lag --skip-periods 6 osc.h5
	report $? "nothing left after the transient: 'run too short', exit 1"
	exits_with 1 "too short" shcap-lag -o x.h5 --skip-periods 6 osc.h5 && ! [ -e x.h5 ] &&
		! [ -e x.h5.partial ]
	report $? "run too short with -o: no output file left"
	exits_with 1 "too short: it ends at t = [0-9.]*, before the transient of 10 periods ends" \
		shcap-lag --skip-periods 10 osc.h5 && ! grep -q -- "-[0-9]" log
	report $? "a run that ends before the transient does: 'too short', said so, no negative count of periods"
	# --deformation: the peaks of another series of /moments (d_rest = 0.02 + 0.1 cos^2
	# with its peak 0.12 at lag 0.21), the columns and /lag named after it
	shcap-lag -q --deformation d_rest -o rest.h5 osc.h5 >rest.tsv &&
		test "$(head -n 1 rest.tsv)" = "$(printf '%s
' "$header" | sed 's/d_hat_peak/d_rest_peak/')"
	report $? "--deformation d_rest: exit 0, the column d_rest_peak"
	near "$(tsv_col rest.tsv d_rest_peak)" 0.12 1e-6 && near "$(tsv_col rest.tsv phase_lag)" 0.21 1e-6
	report $? "--deformation d_rest: its peak 0.12 and lag 0.21 to 1e-6 (not D^'s 0.25, 0.13)"
	near "$(attr rest.h5 /lag/d_rest_peak)" 0.12 1e-6 && h5ls rest.h5/lag | grep -q "^peak_d_rest " &&
		! h5dump -A -g /lag rest.h5 | grep -q '"d_hat_peak"'
	report $? "--deformation d_rest -o: /lag@d_rest_peak and peak_d_rest, no d_hat_peak"
	shcap-lag -q --deformation d_hat osc.h5 | cmp -s - osc.tsv
	report $? "--deformation d_hat: the default's line"
	exits_with 1 "no /moments/d_taylor" shcap-lag --deformation d_taylor osc.h5
	report $? "--deformation d_taylor on moments without it: exit 1, naming the dataset"
	exits_with 2 "deformation 'd_res': one of d_hat d_rest d_taylor" shcap-lag --deformation d_res osc.h5
	report $? "--deformation d_res: exit 2, the choices listed"
else
	report 1 "synthetic moments: helper $TESTBIN/t-lag"
fi

# --- bad input ---
shcap-mesh -q -p 4 -o mesh.h5
exits_with 1 "no group /moments" shcap-lag mesh.h5
report $? "a mesh file (no /moments): exit 1"
exits_with 1 "shcap-lag: nosuch.h5:" shcap-lag nosuch.h5
report $? "missing file: exit 1 naming it"
shcap-moments -q -o mom0.h5 mesh.h5
exits_with 1 "omega" shcap-lag mom0.h5
report $? "moments of a mesh (one state, no scene): exit 1, no omega"

# --- usage ---
exits_with 2 "exclude" shcap-lag --auto --skip-periods 1 mesh.h5
report $? "--auto with --skip-periods: exit 2"
exits_with 2 "tolerance" shcap-lag --tolerance 0.1 mesh.h5
report $? "--tolerance without --auto: exit 2"
exits_with 2 "skip-periods" shcap-lag --skip-periods -1 mesh.h5 &&
	exits_with 2 "skip-periods" shcap-lag --skip-periods 1.5 mesh.h5
report $? "--skip-periods -1 and 1.5: exit 2"
exits_with 2 "standard output" shcap-lag -o - mesh.h5
report $? "-o -: exit 2"

# --- the issue's pipeline (shcap-step is this project's own tool: missing or failing,
# the test fails) ---
shcap-mesh -q -p 8 | shcap-step -q --ca 0.15 --omega 1.6667 --periods 2 |
	shcap-moments -q | shcap-lag -q >pipe.tsv 2>log
report $? "shcap-mesh -p 8 | shcap-step ... --periods 2 | shcap-moments | shcap-lag"
test "$(head -n 1 pipe.tsv)" = "$header" &&
	awk -F '\t' 'NR == 2 { for (i = 1; i <= NF; i++) if ($i != $i + 0) exit 1; ok = 1 }
		END { exit !(ok && NR == 2) }' pipe.tsv
report $? "pipeline: one header and one line of finite numbers"

if command -v mandoc >/dev/null 2>&1; then
	mandoc_clean "$MAN/man1/shcap-lag.1" "shcap-lag.1: mandoc -Tlint -W warning clean"
	synopsis_lists shcap-lag --skip-periods --auto --tolerance --deformation --no-header "-o file"
else
	skip "mandoc not installed: shcap-lag.1 not linted"
	skip "mandoc not installed: the SYNOPSIS of shcap-lag.1 not read"
fi

# -V; --help against the manual's SYNOPSIS (compared without white space)
help_and_version shcap-lag
long_options_in_man shcap-lag

echo "1..$n"
[ "$failed" -eq 0 ]
