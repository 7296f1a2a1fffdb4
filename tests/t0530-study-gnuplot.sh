#!/bin/sh
# t0530-study-gnuplot: a study whose goal makes figures looks for gnuplot when make
# starts, before any case runs (share/studies/study.mk, issue 23; it used to run the
# paper's 77 quick cases and then stop on "gnuplot not found"): with GNUPLOT naming a
# program that is not there, `make quick` (paper), `make all` (convergence, stability)
# and `make redcell` stop at once with exit 2, say why, and create no output directory;
# `make tables` of the same study needs no gnuplot; with a gnuplot there, quick goes on
# (make -n: nothing is run). TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0530
# a make run from prove under `make check` must not join the parent's job server
unset MAKEFLAGS MAKELEVEL MFLAGS
MAKE=${MAKE_CMD:-make}
S=$top/share/studies

for sg in paper:quick convergence:all stability:all redcell:redcell; do
	s=${sg%%:*} g=${sg#*:}
	$MAKE -C "$S/$s" OUT="$T/out-$s" RESULTS="$T/res-$s" GNUPLOT="$T/no-gnuplot" "$g" \
		>out.txt 2>log
	rc=$?
	if [ $rc -eq 2 ] && grep -q "GNUPLOT=$T/no-gnuplot not found: the figures need it; no case was run" log &&
	   [ ! -e "$T/out-$s" ] && [ ! -e "$T/res-$s" ]; then
		ok "$s: make $g without gnuplot stops at once (exit 2, nothing run)"
	else
		nok "$s: make $g without gnuplot stops at once (exit 2, nothing run)" "exit $rc" "$(cat log)"
	fi
done

# tables need no gnuplot (-n: what it would do)
$MAKE -n -C "$S/paper" OUT="$T/out" RESULTS="$T/res" GNUPLOT="$T/no-gnuplot" tables >out.txt 2>log
report $? "paper: make -n tables without gnuplot goes on"

# a gnuplot that is there: quick goes on (-n: its cases listed, none run)
printf '#!/bin/sh\nexit 0\n' > gp && chmod +x gp
$MAKE -n -C "$S/paper" OUT="$T/out" RESULTS="$T/res" GNUPLOT="$T/gp" quick >out.txt 2>log &&
	grep -q 'shcap-step' out.txt && [ ! -e "$T/out/run" ]
report $? "paper: with a gnuplot, make -n quick lists its runs"

echo "1..$n"
[ "$failed" -eq 0 ]
