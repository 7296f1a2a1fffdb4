#!/bin/sh
# Mutation testing (make mutants; not part of make check): every line of
# tests/mutants.tsv is a small defect put into a scratch copy of the tree, one at a
# time, and the tests that guard the claim it breaks must fail on it.
#
#   sh tests/mutants.sh [NAME,NAME...]      (make mutants [MUTANTS=NAME,NAME...])
#
# tests/mutants.tsv: tab-separated, one mutant a line, '#' starts a comment line:
#   name  file  literal  replacement  tests  claim
# literal must occur exactly once in file (else the mutant is STALE: the code moved
# under it); replacement takes its place. tests: space-separated build/tests/t-NAME
# unit tests, tests/tNNNN-*.sh shell tests, or all (every test of make check).
#
# Each mutant gets a copy of the source tree with its built objects (build/, bin/,
# their time stamps kept) under ${TMPDIR:-/tmp}, so make rebuilds only the mutated
# file's object, the library and the programs the named tests need. The tests run one
# by one (prove), in the order given, and the first that fails catches the mutant: the
# rest are not run. A test that runs out of MUTANT_TIMEOUT seconds (default 900) counts
# as failing. Prints one line a mutant (caught by TEST, SURVIVED, STALE, BUILD FAILED)
# and a summary; exits 1 unless every mutant chosen was caught, 2 on a usage error.
# The tree must be built first (make all unit; make mutants does it).
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
list=${MUTANTS_LIST:-$top/tests/mutants.tsv}
timeout=${MUTANT_TIMEOUT:-900}
want=${1:-}
MAKE=${MAKE:-make}

[ -r "$list" ] || { echo "mutants.sh: $list: cannot read" >&2; exit 2; }
[ -f "$top/build/libshcap.a" ] ||
	{ echo "mutants.sh: $top/build: not built (run make all unit first)" >&2; exit 2; }
command -v prove >/dev/null 2>&1 || { echo "mutants.sh: prove not found (perl)" >&2; exit 2; }

# names asked for must all be in the list
tab=$(printf '\t')
if [ -n "$want" ]; then
	for w in $(echo "$want" | tr ',' ' '); do
		grep -v '^#' "$list" | cut -f1 | grep -qx -- "$w" ||
			{ echo "mutants.sh: no mutant named '$w' in $list" >&2; exit 2; }
	done
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/shcap-mutants.XXXXXX") || exit 2
trap 'rm -rf "$work"' EXIT
trap 'exit 1' INT TERM

# the source tree and its build, once (not the other builds, the studies' runs, the
# demo's files); every mutant copies it (cp -p keeps the times)
mkdir "$work/base"
(cd "$top" && tar cf - --exclude=./.git --exclude='./build-*' --exclude='./bin-*' \
	--exclude='./shcap-*.tar.gz' --exclude='./share/studies/*/out' --exclude=./demo .) |
	(cd "$work/base" && tar xpf -) ||
	{ echo "mutants.sh: cannot copy the tree into $work" >&2; exit 2; }

caught=0 survived=0 stale=0 broken=0 total=0 t_start=$(date +%s)
# one line of the list: runs the mutant, prints its line, counts it
one() {
	name=$1 file=$2 lit=$3 rep=$4 tests=$5 claim=$6
	total=$((total + 1))
	t0=$(date +%s)
	d=$work/m
	rm -rf "$d"
	cp -Rp "$work/base" "$d"
	if [ ! -f "$d/$file" ]; then
		echo "$name: STALE: $file does not exist"
		stale=$((stale + 1))
		return
	fi
	k=$(LIT=$lit perl -0777 -ne '$c = () = /\Q$ENV{LIT}\E/g; print $c' "$d/$file")
	if [ "$k" != 1 ]; then
		echo "$name: STALE: '$lit' occurs $k times in $file (must be once)"
		stale=$((stale + 1))
		return
	fi
	LIT=$lit REP=$rep perl -0777 -pi -e 's/\Q$ENV{LIT}\E/$ENV{REP}/' "$d/$file"
	touch "$d/$file"
	# what the tests need built: the tools, the unit tests named, and the unit
	# programs a shell test runs from $TESTBIN
	targets="all"
	[ "$tests" = all ] && targets="all unit"
	for t in $tests; do
		case $t in
		build/tests/*) targets="$targets $t" ;;
		tests/*.sh)
			for u in $(grep -o 'TESTBIN/[A-Za-z0-9_-]*' "$d/$t" | sed 's|TESTBIN/||' | sort -u); do
				targets="$targets build/tests/$u"
			done ;;
		esac
	done
	if ! (cd "$d" && $MAKE -s $targets) >"$work/build.log" 2>&1; then
		echo "$name: BUILD FAILED ($file): $(grep -m1 -i 'error' "$work/build.log")"
		broken=$((broken + 1))
		return
	fi
	[ "$tests" = all ] &&
		tests=$(cd "$d" && ls build/tests/t-* build/tests/fuzz-replay tests/t*.sh)
	by=""
	for t in $tests; do
		[ -e "$d/$t" ] || { by="$t (missing)"; break; }
		(cd "$d" && SHCAP_BIN=$d/bin SHCAP_TESTBIN=$d/build/tests \
		 timeout "$timeout" prove -v "$t") >"$work/test.log" 2>&1
		rc=$?
		[ $rc -eq 124 ] && { by="$t (timed out after $timeout s)"; break; }
		[ $rc -ne 0 ] && { by=$t; break; }
	done
	s=$(($(date +%s) - t0))
	if [ -n "$by" ]; then
		why=$(grep -m1 '^not ok' "$work/test.log" | awk '{ print (length > 160 ? substr($0, 1, 157) "..." : $0) }')
		echo "$name: caught by $by (${s} s)${why:+: $why}"
		caught=$((caught + 1))
	else
		echo "$name: SURVIVED: $tests passed (${s} s); breaks: $claim"
		survived=$((survived + 1))
	fi
}

# read the list from a file descriptor of its own: the tests must not read it
while IFS="$tab" read -r name file lit rep tests claim <&3; do
	case $name in '#'* | '') continue ;; esac
	if [ -n "$want" ]; then
		case ",$want," in *",$name,"*) ;; *) continue ;; esac
	fi
	if [ -z "$tests" ] || [ -z "$lit" ]; then
		echo "$name: STALE: a line needs name, file, literal, replacement, tests, claim"
		stale=$((stale + 1)) total=$((total + 1))
		continue
	fi
	one "$name" "$file" "$lit" "$rep" "$tests" "${claim:-}"
done 3<"$list"

# the processor time of the builds and tests (times: the children's line, "XmYs XmYs")
# (into a file: in a pipeline times would run in a subshell, which has no children)
times >"$work/times"
cpu=$(sed -n 2p "$work/times" | awk '{ s = 0; for (i = 1; i <= 2; i++) { split($i, a, "m")
	s += 60 * a[1] + a[2] } printf "%.0f", s }')
echo "mutants: $total, caught $caught, survived $survived, stale $stale," \
	"build failed $broken ($(($(date +%s) - t_start)) s, $cpu s of processor time)"
[ "$total" -gt 0 ] && [ "$caught" -eq "$total" ]
