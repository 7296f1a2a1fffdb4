#!/bin/sh
# t0540-mutants: the list of make mutants stays usable between its runs (issue 23). Every
# line of tests/mutants.tsv has its six fields, its literal occurs exactly once in its
# file (else the mutant is stale: the code moved under it) and the tests it names exist
# (tests/tNNNN-*.sh, build/tests/t-NAME from tests/unit/t-NAME.c, or all); and
# tests/mutants.sh refuses an unknown name (exit 2) and reports a stale line as STALE
# (exit 1) without building anything. Running the mutants themselves is make mutants,
# not part of make check. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0540
tab=$(printf '\t')
list=$top/tests/mutants.tsv

k=0
while IFS="$tab" read -r name file lit rep tests claim <&3; do
	case $name in '#'* | '') continue ;; esac
	k=$((k + 1))
	why=""
	[ -n "$claim" ] || why="fewer than six fields"
	if [ -z "$why" ] && [ ! -f "$top/$file" ]; then why="$file does not exist"; fi
	if [ -z "$why" ]; then
		c=$(LIT=$lit perl -0777 -ne '$c = () = /\Q$ENV{LIT}\E/g; print $c' "$top/$file")
		[ "$c" = 1 ] || why="the literal occurs $c times in $file"
	fi
	for t in $tests; do
		[ -n "$why" ] && break
		case $t in
		all) ;;
		build/tests/t-*) [ -f "$top/tests/unit/${t#build/tests/}.c" ] || why="no tests/unit/${t#build/tests/}.c" ;;
		tests/t*.sh) [ -f "$top/$t" ] || why="no $t" ;;
		*) why="$t is not a test" ;;
		esac
	done
	if [ "$rep" = "$lit" ]; then why="the replacement is the literal"; fi
	if [ -z "$why" ]; then ok "mutant $name: $file, literal once, tests exist"
	else nok "mutant $name: $why"; fi
done 3<"$list"
[ "$k" -gt 0 ]
report $? "tests/mutants.tsv lists $k mutants"

# the runner on lists of its own: an unknown name, a stale literal (nothing is built)
MUTANTS_LIST=$list sh "$top/tests/mutants.sh" no-such-mutant >out 2>log
rc=$?
[ $rc -eq 2 ] && grep -q "no mutant named 'no-such-mutant'" log
report $? "mutants.sh no-such-mutant: exit 2, said why (exit $rc)"
printf 'gone\tlib/estimate.c\tno such text in the file\tx\tbuild/tests/t-estimate\ta claim\n' >stale.tsv
MUTANTS_LIST=$T/stale.tsv TMPDIR=$T sh "$top/tests/mutants.sh" >out 2>log
rc=$?
[ $rc -eq 1 ] && grep -q "^gone: STALE: 'no such text in the file' occurs 0 times in lib/estimate.c" out &&
	grep -q "^mutants: 1, caught 0, survived 0, stale 1" out && [ -z "$(ls -d "$T"/shcap-mutants.* 2>/dev/null)" ]
report $? "a stale mutant: STALE, exit 1 (exit $rc), its scratch tree removed"

echo "1..$n"
[ "$failed" -eq 0 ]
