# Helpers shared by the shell tests (tests/t*.sh, tests/slurm/*.sh): TAP output, a
# scratch directory, reading HDF5 files through h5dump and h5ls, and the checks many
# tools share (usage errors, --help against the manual). POSIX sh. A test sets top (the
# source tree) and sources it:
#
#   top=$(cd "$(dirname "$0")/.." && pwd)
#   . "$top/tests/lib.sh"
#
# Variables a test may use: BIN (the tools: $SHCAP_BIN or top/bin), mesh, step, moments,
# lag and export_ (the tools' paths under BIN), TESTBIN (the unit test programs and
# craft: $SHCAP_TESTBIN or top/build/tests), MAN (top/man), n (tests so far), failed (not
# ok so far), T (the scratch directory, after scratch), pid (see scratch). The helpers'
# own variables begin with _; the files they write are named below.
: "${top:?set top to the source tree before sourcing tests/lib.sh}"
# shellcheck disable=SC2034 # for the tests that source this
{
	BIN=${SHCAP_BIN:-$top/bin}
	mesh=$BIN/shcap-mesh step=$BIN/shcap-step moments=$BIN/shcap-moments lag=$BIN/shcap-lag
	export_=$BIN/shcap-export
	TESTBIN=${SHCAP_TESTBIN:-$top/build/tests}
	MAN=$top/man
}

# ---- TAP ----
n=0 failed=0
# ok DESCRIPTION
ok() { n=$((n + 1)); printf 'ok %d - %s\n' "$n" "$1"; }
# nok DESCRIPTION [DIAGNOSTIC...]: not ok, then each line of each DIAGNOSTIC as a comment
# "#   line", cut down to printable ASCII (so that no output of a tool reads as TAP)
nok() {
	n=$((n + 1)) failed=$((failed + 1))
	printf 'not ok %d - %s\n' "$n" "$1"
	shift
	for _l in "$@"; do printf '%s\n' "$_l" | tr -cd '\11\12\40-\176' | sed 's/^/#   /'; done
}
# skip REASON: a test skipped
skip() { n=$((n + 1)); printf 'ok %d # skip %s\n' "$n" "$1"; }
# check DESCRIPTION COMMAND...: passes when COMMAND succeeds; its output (in check.out)
# is the diagnostic
check() {
	_d=$1
	shift
	if "$@" >check.out 2>&1; then ok "$_d"
	else nok "$_d" "$(head -c 900 check.out)"; fi
}
# report STATUS DESCRIPTION: ok when STATUS is 0, else not ok with the file log as its
# diagnostic (near and exits_with write their findings there); returns 0
report() {
	if [ "$1" -eq 0 ]; then ok "$2"
	elif [ -s log ]; then nok "$2" "$(cat log)"
	else nok "$2"; fi
	return 0
}

# ---- the scratch directory ----
# scratch NAME: make the scratch directory T (NAME.XXXXXX under $TMPDIR or /tmp) and go
# there. At exit it is removed, also after INT or TERM (which end the test with status 1);
# first the process pid, when set, is killed (set it to a background job's id, and clear
# it once waited for), then at_exit runs: a test that needs more done (unmounts)
# redefines it.
pid=
at_exit() { :; }
scratch_cleanup() {
	[ -n "$pid" ] && kill -KILL "$pid" 2>/dev/null
	at_exit
	chmod -R u+w "$T" 2>/dev/null
	rm -rf "$T"
}
scratch() {
	T=$(mktemp -d "${TMPDIR:-/tmp}/$1.XXXXXX") || exit 1
	trap scratch_cleanup EXIT
	trap 'exit 1' INT TERM
	cd "$T" || exit 1
}

# ---- numbers and tables ----
# near GOT WANT TOL: |GOT - WANT| <= TOL (false on nan or empty); says what it compared in log
near() {
	echo "got $1 want $2 tol $3" >log
	awk -v g="$1" -v w="$2" -v t="$3" 'BEGIN { if (g == "" || g != g + 0) exit 1
		d = g - w; if (d < 0) d = -d; exit !(d <= t) }'
}
# tsv_col FILE NAME [ROW]: column NAME of data row ROW (default 1) of a TSV with a header
tsv_col() {
	awk -F '\t' -v name="$2" -v row="${3:-1}" '
		NR == 1 { for (i = 1; i <= NF; i++) if ($i == name) c = i; next }
		NR - 1 == row && c { print $c }' "$1"
}
# exits_with CODE PATTERN COMMAND...: COMMAND exits with CODE, says PATTERN on stderr (kept
# in log) and writes nothing on stdout (kept in out)
exits_with() {
	_code=$1 _pat=$2
	shift 2
	"$@" >out 2>log
	_st=$?
	[ "$_st" -eq "$_code" ] && grep -q -- "$_pat" log && ! [ -s out ]
}

# ---- HDF5 ----
# attr FILE /OBJ/NAME: a scalar attribute's value (strings without their quotes)
attr() { h5dump -a "$2" "$1" 2>/dev/null | sed -n 's/^ *(0): //p' | sed 's/^"\(.*\)"$/\1/'; }
# states FILE: the number of complete states of a run (/state/t is written last), 0 if
# it cannot be read
states() {
	h5ls "$1/state/t" 2>/dev/null | sed -n 's/.*{\([0-9]*\)\/Inf}.*/\1/p' | grep . || echo 0
}

# wait_states FILE K: poll until FILE.partial holds at least K states (at most ~30 s),
# for a run in the background that a test kills
wait_states() {
	_i=0
	while [ "$(states "$1.partial")" -lt "$2" ] && [ $_i -lt 600 ]; do
		sleep 0.05; _i=$((_i + 1))
	done
	[ "$(states "$1.partial")" -ge "$2" ]
}

# h5ls_is FILE DESCRIPTION: one test: h5ls -r FILE, runs of spaces squeezed, is exactly
# standard input (kept in want.txt; the listing in got.txt)
h5ls_is() {
	cat > want.txt
	h5ls -r "$1" | tr -s ' ' > got.txt
	if cmp -s want.txt got.txt; then ok "$2"
	else nok "$2" "$(cat got.txt)"; fi
}

# ---- what every tool does alike ----
# usage_error TOOL WORD ARGS...: one test: $BIN/TOOL -o out.h5 ARGS... (standard input
# empty, so nothing is read) exits 2, the first stderr line "TOOL: ..." contains WORD and
# the second is the usage, nothing on stdout, neither out.h5 nor out.h5.partial;
# stdout.txt and stderr.txt are left
usage_error() {
	_tool=$1 _word=$2
	shift 2
	rm -f out.h5 out.h5.partial
	"$BIN/$_tool" -o out.h5 "$@" </dev/null >stdout.txt 2>stderr.txt
	_rc=$?
	_l1=$(sed -n 1p stderr.txt) _l2=$(sed -n 2p stderr.txt)
	case $_l1 in "$_tool: "*"$_word"*) _good=1 ;; *) _good=0 ;; esac
	case $_l2 in "usage: $_tool "*) ;; *) _good=0 ;; esac
	if [ $_rc -eq 2 ] && [ $_good -eq 1 ] && [ ! -s stdout.txt ] &&
	   [ ! -e out.h5 ] && [ ! -e out.h5.partial ]; then
		ok "usage error $*: exit 2, '$_l1'"
	else
		nok "usage error $*: exit 2, one line naming '$_word'" "exit $_rc" "$(cat stderr.txt)"
	fi
}
# help_and_version TOOL: three tests: $BIN/TOOL -V prints its version; --help succeeds
# with nothing on stderr; its usage equals the SYNOPSIS of TOOL(1), compared without
# white space. Leaves the help in help.txt and the page as text in man.txt.
help_and_version() {
	if "$BIN/$1" -V | grep -q "^$1 (shcap) [0-9]"; then ok "-V prints the version"
	else nok "-V prints the version"; fi
	if "$BIN/$1" --help > help.txt 2>err.txt && [ ! -s err.txt ]; then
		ok "--help succeeds, on stdout only"
	else nok "--help succeeds, on stdout only"; fi
	mandoc -Tascii "$MAN/man1/$1.1" | col -b > man.txt
	_hs=$(sed '/^$/q' help.txt | sed 's/^usage: //' | tr -d ' \t\n')
	_ms=$(sed -n '/^SYNOPSIS/,/^DESCRIPTION/p' man.txt | sed '1d;$d' | tr -d ' \t\n')
	if [ -n "$_hs" ] && [ "$_hs" = "$_ms" ]; then ok "--help usage equals the SYNOPSIS of $1(1)"
	else nok "--help usage equals the SYNOPSIS of $1(1)" "help: $_hs" "man:  $_ms"; fi
}
# long_options_in_man TOOL: after help_and_version TOOL, one test: every long option
# that --help names appears in TOOL(1)
long_options_in_man() {
	_missing=""
	for _o in $(grep -o -- '--[a-z][a-z-]*' help.txt | sort -u); do
		grep -q -- "$_o" man.txt || _missing="$_missing $_o"
	done
	if [ -z "$_missing" ]; then ok "every long option of --help is in $1(1)"
	else nok "every long option of --help is in $1(1)" "missing:$_missing"; fi
}
# mandoc_clean PAGE DESCRIPTION: one test: mandoc -Tlint -W warning finds nothing in PAGE
mandoc_clean() {
	_out=$(mandoc -Tlint -W warning "$1" 2>&1)
	if [ $? -eq 0 ] && [ -z "$_out" ]; then ok "$2"
	else nok "$2" "$_out"; fi
}
# synopsis_lists TOOL OPTION...: one test: the SYNOPSIS of TOOL(1) names every OPTION
synopsis_lists() {
	_page=$1
	shift
	mandoc -Tascii "$MAN/man1/$_page.1" | sed 's/.\x08//g' |
		sed -n '/^SYNOPSIS/,/^DESCRIPTION/p' >synopsis
	_missing=""
	for _o in "$@"; do
		grep -q -- "$_o" synopsis || _missing="$_missing $_o"
	done
	if [ -z "$_missing" ]; then ok "$_page.1: SYNOPSIS lists the options of --help"
	else nok "$_page.1: SYNOPSIS lists the options of --help" "SYNOPSIS lacks:$_missing"; fi
}
