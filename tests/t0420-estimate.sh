#!/bin/sh
# t0420-estimate: the error estimate through shcap-moments and shcap-lag (issue 14). A run
# built by hand with a complete /estimate (t-estimate-files --write-run) gets
# /moments/NAME_err and /moments/estimate, its --tsv table NAME_err columns after the
# others; an incomplete one is
# said on stderr and not written; shcap-lag adds its err columns only with an estimate,
# with the known shifts of synthetic companions, nan for a companion that cannot be
# analysed; shcap-step --estimate | shcap-moments | shcap-lag end to end. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0420
PATH=$BIN:$PATH

header='ca	omega	height	d_hat_peak	phase_lag	u_lat_mean	dN_mean	periods_used'
errcols='d_hat_peak_err	phase_lag_err	u_lat_mean_err	dN_mean_err'
helper=$TESTBIN/t-estimate-files

# --- shcap-moments on runs built by hand (steady shear, 4 states, companions at degree 4) ---
if [ -x "$helper" ] && "$helper" --write-run run.h5 2>log &&
	"$helper" --write-run inc.h5 incomplete 2>log; then
	shcap-moments -q -o mom.h5 run.h5 2>log
	report $? "a run with a complete estimate: exit 0"
	check "/moments/NAME_err, /moments/estimate/space, time and space_factor written" \
		sh -c 'h5ls mom.h5/moments/centroid_err && h5ls mom.h5/moments/dN_err &&
		       h5ls mom.h5/moments/estimate/space/d_hat &&
		       h5ls mom.h5/moments/estimate/time/d_hat &&
		       h5ls mom.h5/moments/estimate/space_factor'
	test "$(attr mom.h5 /moments/centroid_err/units)" = a &&
		attr mom.h5 /moments/centroid_err/definition | grep -q 'F |Q - Q_pc| + |Q(x+G) - Q|' &&
		test "$(attr mom.h5 /moments/estimate/space_degree)" = 4
	report $? "centroid_err in a with its definition; /moments/estimate@space_degree 4"
	h5ls mom.h5/estimate/time/x >/dev/null 2>&1 && ! h5ls mom.h5/state >/dev/null 2>&1
	report $? "/estimate carried along like /run, /state dropped"
	# --tsv: the columns of a run without an estimate in their places, then NAME_err
	shcap-moments -q --tsv run.h5 >est.tsv && shcap-moments -q --tsv inc.h5 >inc.tsv 2>note &&
		! grep -q _err inc.tsv && nf=$(awk -F '\t' 'NR == 1 { print NF }' inc.tsv) &&
		cut -f 1-"$nf" est.tsv | cmp -s - inc.tsv &&
		head -n 1 est.tsv | cut -f $((nf + 1))- | tr '\t' '\n' > errnames &&
		head -n 1 inc.tsv | tr '\t' '\n' | grep -v '^t$' | grep -v '^gamma$' | sed 's/$/_err/' |
		cmp -s - errnames
	report $? "--tsv: without an estimate no err columns; with one the same columns, then NAME_err of each but t, gamma"
	# the table's errors are the file's (%.12g against %.17g)
	h5dump -A 0 -y -w 0 -m '%.17g' -d /moments/centroid_err mom.h5 | sed -n '/DATA {/,/}/p' |
		tr ',' '\n' | grep '[0-9]' | awk 'NR % 3 == 2' > cy.txt
	h5dump -A 0 -y -w 0 -m '%.17g' -d /moments/d_hat_err mom.h5 | sed -n '/DATA {/,/}/p' |
		tr ',' '\n' | grep '[0-9]' > dh.txt
	awk -F '\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
		{ print $c["centroid_y_err"], $c["d_hat_err"] }' est.tsv | paste - cy.txt dh.txt |
		awk '{ n++; for (k = 1; k <= 2; k++) { a = $k; b = $(k + 2); d = a - b
		       if (d < 0) d = -d; if (!(d <= 1e-11 * (b < 0 ? -b : b) + 1e-300)) bad++ } }
		     END { exit !(n == 4 && !bad) }'
	report $? "--tsv: centroid_y_err and d_hat_err at the 4 states are /moments/NAME_err"

	shcap-moments -q -o incm.h5 inc.h5 2>note
	report $? "an incomplete estimate: exit 0"
	grep -q "/estimate is not complete (the space companion stopped at t = 1): no error estimate" note &&
		! h5ls incm.h5/moments/estimate >/dev/null 2>&1 &&
		! h5ls incm.h5/moments/d_hat_err >/dev/null 2>&1 && h5ls incm.h5/moments/d_hat >/dev/null 2>&1
	report $? "an incomplete estimate: said on stderr even with -q, no estimate written, the moments are"

	shcap-lag -q mom.h5 >lag.tsv && test "$(head -n 1 lag.tsv)" = "$header	$errcols" &&
		test "$(tsv_col lag.tsv phase_lag_err)" = nan &&
		awk -F '\t' 'NR == 2 { exit !($9 > 0 && $11 > 0 && $12 > 0) }' lag.tsv
	report $? "shcap-lag of those moments: the err columns, positive; phase_lag_err nan (steady)"
	shcap-lag -q incm.h5 >lagi.tsv && test "$(head -n 1 lagi.tsv)" = "$header" &&
		test "$(awk -F '\t' 'END { print NF }' lagi.tsv)" -eq 8
	report $? "shcap-lag without an estimate: the header and line unchanged"
else
	report 1 "runs with an estimate: helper $helper"
fi

# --- shcap-lag on synthetic series: the space companion D^ + 1e-3, height + 2e-4 t,
# dN + 0.05; the time companion delayed by 0.01 T, D^ + 5e-4, height + 3e-5 t, dN + 0.02;
# the largest space factor of the window [T, 6T] 0.3 (0.9 in the transient) ---
if [ -x "$helper" ] && "$helper" --write-lag-moments lm.h5 2>log &&
	"$helper" --write-lag-moments broken.h5 broken 2>log; then
	shcap-lag -q -o lag.h5 lm.h5 >lm.tsv
	report $? "synthetic companions: exit 0"
	test "$(head -n 1 lm.tsv)" = "$header	$errcols"
	report $? "the header gains $errcols after periods_used"
	near "$(tsv_col lm.tsv u_lat_mean_err)" 9e-05 1e-15 &&
		near "$(tsv_col lm.tsv dN_mean_err)" 0.035 1e-11
	report $? "u_lat_mean_err = 0.3 x 2e-4 + 3e-5 and dN_mean_err = 0.3 x 0.05 + 0.02, exactly"
	# D^_peak and the lag of a series each to 6e-9 and 6e-8 at 40 outputs a period (t-lag)
	near "$(tsv_col lm.tsv d_hat_peak_err)" 8e-4 5e-8 && near "$(tsv_col lm.tsv phase_lag_err)" 0.01 5e-7
	report $? "d_hat_peak_err = 0.3 x 1e-3 + 5e-4, phase_lag_err = the delay 0.01"
	near "$(attr lag.h5 /lag/space_factor)" 0.3 0 && near "$(attr lag.h5 /lag/u_lat_mean_err)" 9e-05 1e-15 &&
		test "$(attr lag.h5 /lag/u_lat_mean_err_units)" = "a*gamma_max"
	report $? "-o: /lag@space_factor 0.3 (the window's largest), @u_lat_mean_err with its units"
	shcap-lag -q --no-header lm.h5 >nh.tsv && test "$(awk -F '\t' '{ print NF }' nh.tsv)" -eq 12
	report $? "--no-header: the line of 12 columns alone"

	shcap-lag -q broken.h5 >b.tsv 2>note
	report $? "a space companion that cannot be analysed: exit 0"
	test "$(cut -f 9-12 b.tsv | sed -n 2p)" = "nan	nan	nan	nan" &&
		near "$(tsv_col b.tsv u_lat_mean)" 0.003 1e-12 &&
		grep -q "error estimate: the space companion: sample 100 .* not finite; the errors are nan" note
	report $? "... its errors nan, said why on stderr even with -q; the run's results stand"
else
	report 1 "synthetic companions: helper $helper"
fi

# --- end to end (shcap-step is this project's own tool: without --estimate the test fails) ---
# one thread: the test's time does not hang on a second core being free
shcap-mesh -q -p 8 | shcap-step -q --threads 1 --estimate --ca 0.15 --omega 1.6667 --periods 1 \
	-o run8.h5 2>log
report $? "shcap-mesh -p 8 | shcap-step --estimate ... --periods 1"
shcap-moments -q -o mom8.h5 run8.h5 2>log && h5ls mom8.h5/moments/d_hat_err >/dev/null 2>&1 &&
	h5ls mom8.h5/moments/estimate/space/d_hat >/dev/null 2>&1
report $? "shcap-moments of it: /moments/d_hat_err and the companions' moments"
shcap-lag -q --skip-periods 0 mom8.h5 >e2e.tsv 2>log && test "$(head -n 1 e2e.tsv)" = "$header	$errcols" &&
	awk -F '\t' 'NR == 2 { for (i = 1; i <= NF; i++) if ($i != $i + 0) exit 1
		ok = $9 > 0 && $9 < $4 && $11 > 0 && $12 > 0 }
		END { exit !(ok && NR == 2) }' e2e.tsv
report $? "shcap-lag of it: finite errors, positive, d_hat_peak_err below d_hat_peak"

echo "1..$n"
[ "$failed" -eq 0 ]
