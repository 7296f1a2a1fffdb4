#!/bin/sh
# Stiff and extreme cases from the stability study (share/studies/stability/
# regression-cases.txt), kept from regressing: small Ca near the wall with the implicit
# method takes steps set by accuracy (far fewer than the explicit stiffness limit
# 2.8 Ca/p allows); small Ca with an explicit pair is slow but correct; large Ca near
# the wall at p = 8 stops on the detected volume drift (exit 3) with the finite states
# before it kept, never NaN; an explicit step landing within rounding of an
# output time is not a sliver step that trips the smallest-step check. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0330

# no_nonfinite FILE: /state/x holds no NaN or Inf
no_nonfinite() { [ "$(h5dump -d /state/x "$1" 2>/dev/null | grep -ci 'nan\|inf')" -eq 0 ]; }
lt() { awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 < b + 0) }'; }

# the meshes: a failing shcap-mesh is a failure (of this project's own tool), not a skip
"$mesh" -q -p 8 --height 1.5 -o m15.h5 && "$mesh" -q -p 8 --height 3 -o m3.h5 &&
	"$mesh" -q -p 8 --height 1.2 -o m12.h5 || { echo "Bail out! shcap-mesh failed"; exit 1; }

# A. Ca = 0.005 at H = 1.5, imex4, one period: the explicit limit would need > 2000 steps
"$step" -q --threads 1 --ca 0.005 --omega 1.6667 --periods 1 -o a.h5 m15.h5 2>err.txt
rc=$?; steps=$(attr a.h5 /run/steps); drift=$(attr a.h5 /run/volume_drift)
if [ $rc -eq 0 ] && [ "$(attr a.h5 /run/status)" = complete ] && lt "$steps" 400; then
	ok "Ca 0.005, H 1.5, imex4: one period in $steps steps (explicit limit: > 2000)"
else nok "Ca 0.005, H 1.5, imex4: completes in < 400 steps" "exit $rc, $steps steps" "$(cat err.txt)"; fi
if lt "${drift:-1}" 1e-5 && no_nonfinite a.h5; then ok "Ca 0.005: volume drift $drift < 1e-5, finite states"
else nok "Ca 0.005: volume drift < 1e-5, finite states" "drift $drift"; fi

# B. Ca = 0.005 with rkf45: stiffness-bound steps, still correct
"$step" -q --threads 1 --ca 0.005 --t-end 0.2 --method rkf45 -o b.h5 m3.h5 2>err.txt
rc=$?; steps=$(attr b.h5 /run/steps)
if [ $rc -eq 0 ] && lt 40 "$steps" && lt "$(attr b.h5 /run/volume_drift)" 1e-5 && no_nonfinite b.h5; then
	ok "Ca 0.005, rkf45: completes, $steps steps to t = 0.2 (the stiffness limit sets them)"
else nok "Ca 0.005, rkf45: completes with bounded drift" "exit $rc, $steps steps" "$(cat err.txt)"; fi

# C. Ca = 1.2 at H = 1.2, p = 8 (steady shear to t = 4): the volume drift grows until it
# passes its bound 1e-2 in the step after t = 3.2 (stability study: "volume drift at
# H = 1.2: Ca 1.2 steady"; regression-cases.txt C): exit 3, no c.h5, the 33 finite
# states to t = 3.2 kept. Should a better near-wall quadrature let it finish, this
# test fails on purpose: then require exit 0 with the drift below its bound instead.
"$step" -q --threads 1 --ca 1.2 --t-end 4 -o c.h5 m12.h5 2>err.txt
rc=$?; s=$(attr c.h5.partial /run/status); k=$(states c.h5.partial)
case $s in "numerical instability: unstable at t = 3.3 (volume drift past its bound)"*) good=1 ;;
	*) good=0 ;; esac
if [ $rc -eq 3 ] && [ $good -eq 1 ] && [ ! -e c.h5 ] && [ "$k" = 33 ] &&
   [ "$(attr c.h5.partial /run/t_reached)" = 3.2 ] &&
   [ "$(attr c.h5.partial /state/complete)" = 0 ] && no_nonfinite c.h5.partial; then
	ok "Ca 1.2, H 1.2: stops on the volume drift at t = 3.3 (exit 3), the 33 finite states to t = 3.2 kept"
else nok "Ca 1.2, H 1.2: stops on the volume drift at t = 3.3 (exit 3), 33 finite states kept" \
	"exit $rc, $k states, status '$s'" "$(cat err.txt)" "$(ls c.h5* 2>/dev/null)"; fi
if [ "$(wc -l < err.txt)" -eq 2 ] &&
   grep -q '^shcap-step: c.h5: unstable at t = 3.3 (volume drift past its bound): volume drift 0.01' err.txt &&
   grep -q '^shcap-step: c.h5: the 33 states up to t = 3.2 are kept in c.h5.partial$' err.txt; then
	ok "Ca 1.2, H 1.2: stderr names the drift and the 33 states kept"
else nok "Ca 1.2, H 1.2: stderr names the drift and the 33 states kept" "$(cat err.txt)"; fi

# E. an explicit step ending within rounding of an output time (was: a 5.6e-17 sliver
# step and a false instability)
"$mesh" -q -p 12 | "$step" -q --threads 1 --ca 0.15 --omega 1.6667 --t-end 1 --tol 1e-3 \
	--method rkck -o e.h5 - 2>err.txt
rc=$?
if [ $rc -eq 0 ] && lt 1e-9 "$(attr e.h5 /run/h_min)"; then
	ok "rkck at tol 1e-3: no sliver step at an output time (h_min $(attr e.h5 /run/h_min))"
else nok "rkck at tol 1e-3: completes without a sliver step" "exit $rc" "$(cat err.txt)"; fi
echo "1..$n"
