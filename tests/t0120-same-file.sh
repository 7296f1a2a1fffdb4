#!/bin/sh
# No tool writes over what it reads: for shcap-step, shcap-moments, shcap-lag and
# shcap-export (shcap-mesh reads nothing), an output that is the input file under the
# same name, through a symlink or a hard link, or whose temporary file OUT.partial is
# the input (by name or link), or an output that is the regular file redirected to
# standard input, is a usage error: exit 2, one line "TOOL: OUT: ... input ..." then
# the usage, and not one file of the directory is created, removed or changed (the
# input's checksum the same). Controls: a distinct output, and a stale OUT.partial that
# is not an input, are written as usual. TAP on stdout.
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0120

# snapshot: every name in the directory with its checksum (a symlink: its target), so
# that a file created, removed, truncated or replaced changes it
snapshot() {
	for _f in $(ls -A | sort); do
		if [ -L "$_f" ]; then printf '%s -> %s\n' "$_f" "$(readlink "$_f")"
		else printf '%s %s\n' "$_f" "$(cksum < "$_f")"; fi
	done
}

# refused DESCRIPTION TOOL ARGS...: (in the current directory) TOOL ARGS... exits 2,
# its first stderr line is "TOOL: ..." naming the input, the second the usage, nothing
# on stdout, and the directory is as it was
refused() {
	_d=$1 _t=$2
	shift 2
	_before=$(snapshot)
	"$BIN/$_t" "$@" >stdout.txt 2>stderr.txt
	_rc=$?
	mv stdout.txt stderr.txt ..
	_after=$(snapshot)
	_l1=$(sed -n 1p ../stderr.txt) _l2=$(sed -n 2p ../stderr.txt)
	case $_l1 in "$_t: "*" is the input file: "*|"$_t: "*" is the same file as "*) _good=1 ;;
	*) _good=0 ;; esac
	case $_l2 in "usage: $_t "*) ;; *) _good=0 ;; esac
	if [ $_rc -eq 2 ] && [ $_good -eq 1 ] && [ ! -s ../stdout.txt ] &&
	   [ "$_before" = "$_after" ]; then
		ok "$_t $*: $_d: exit 2, '$_l1', nothing changed"
	else
		nok "$_t $*: $_d: exit 2, a line naming the input, nothing changed" "exit $_rc" \
			"$(head -c 600 ../stderr.txt)" "before:" "$_before" "after:" "$_after"
	fi
}

# case NAME: a fresh directory NAME holding the input file in.h5 (a copy of $src)
case_dir() {
	mkdir "$1" && cd "$1" && cp "../$src" in.h5
}

"$mesh" -q -p 4 -o mesh.h5 || { nok "shcap-mesh -p 4 writes the mesh"; echo "1..$n"; exit 1; }
"$step" -q --threads 1 --ca 0.2 --omega 1.6667 --t-end 0.2 --dt-out 0.1 -o run.h5 mesh.h5 2>log
report $? "a short run to read: p 4, Ca 0.2, t = 0 to 0.2"
"$TESTBIN/t-lag" --write-moments osc.h5 1.6666666666666667 >log 2>&1
report $? "t-lag --write-moments: a /moments series that shcap-lag accepts"

# each_way TOOL OUTOPT ARGS...: the ways of naming the input as the output, for a tool
# whose output is "OUTOPT OUT" (the input last)
each_way() {
	_tool=$1
	shift
	case_dir "$_tool-same" &&
		refused "output = input, same name" "$_tool" "$@" -o in.h5 in.h5
	cd "$T" && case_dir "$_tool-dot" &&
		refused "output = input, another spelling" "$_tool" "$@" -o ./in.h5 "$PWD/in.h5"
	cd "$T" && case_dir "$_tool-symlink-in" && ln -s in.h5 link.h5 &&
		refused "input a symlink to the output" "$_tool" "$@" -o in.h5 link.h5
	cd "$T" && case_dir "$_tool-symlink-out" && ln -s in.h5 link.h5 &&
		refused "output a symlink to the input" "$_tool" "$@" -o link.h5 in.h5
	cd "$T" && case_dir "$_tool-hardlink" && ln in.h5 hard.h5 &&
		refused "output a hard link to the input" "$_tool" "$@" -o hard.h5 in.h5
	cd "$T" && case_dir "$_tool-partial" && mv in.h5 out.h5.partial &&
		refused "input = the output's temporary file" "$_tool" "$@" -o out.h5 out.h5.partial
	cd "$T" && case_dir "$_tool-partial-link" && ln -s in.h5 out.h5.partial &&
		refused "the output's temporary file a symlink to the input" "$_tool" "$@" \
		-o out.h5 in.h5
	cd "$T" && case_dir "$_tool-stdin" &&
		refused "output = the file on standard input" "$_tool" "$@" -o in.h5 - <in.h5
	cd "$T" || exit 1
}

src=mesh.h5 each_way shcap-step -q --threads 1 --ca 0.2 --t-end 0.1
src=run.h5 each_way shcap-moments -q
src=osc.h5 each_way shcap-lag -q

# shcap-export: -o X.xmf writes X.xmf and X.fields.h5, each through X...partial
src=run.h5
case_dir export-fields && cp in.h5 x.fields.h5 &&
	refused "the data file X.fields.h5 is the input" shcap-export -q -o x.xmf x.fields.h5
cd "$T" && case_dir export-xmf && cp in.h5 x.xmf &&
	refused "the XDMF file is the input" shcap-export -q -o x.xmf x.xmf
cd "$T" && case_dir export-symlink && ln -s in.h5 x.fields.h5 &&
	refused "the data file a symlink to the input" shcap-export -q -o x.xmf in.h5
cd "$T" && case_dir export-hardlink && ln in.h5 x.fields.h5 &&
	refused "the data file a hard link to the input" shcap-export -q -o x.xmf in.h5
cd "$T" && case_dir export-fields-partial && mv in.h5 x.fields.h5.partial &&
	refused "input = the data file's temporary file" shcap-export -q -o x.xmf \
	x.fields.h5.partial
cd "$T" && case_dir export-xmf-partial && mv in.h5 x.xmf.partial &&
	refused "input = the XDMF file's temporary file" shcap-export -q -o x.xmf x.xmf.partial
cd "$T" && case_dir export-partial-link && ln -s in.h5 x.fields.h5.partial &&
	refused "the data file's temporary file a symlink to the input" shcap-export -q \
	-o x.xmf in.h5
cd "$T" && case_dir export-stdin && cp in.h5 x.fields.h5 &&
	refused "the data file = the file on standard input" shcap-export -q -o x.xmf - \
	<x.fields.h5
cd "$T" || exit 1

# controls: a distinct output is written, a stale partial that is no input is replaced,
# a piped input (not a regular file) is no reason to refuse
mkdir control && cd control || exit 1
cp ../run.h5 in.h5
printf 'stale\n' > out.h5.partial
check "a distinct output over a stale out.h5.partial (no input): written, exit 0" \
	"$moments" -q -o out.h5 in.h5
check "... and the partial is gone, the output has /moments" \
	sh -c '[ ! -e out.h5.partial ] && h5ls out.h5/moments/d_hat'
check "a piped standard input: written, exit 0" sh -c "cat in.h5 | '$moments' -q -o piped.h5 -"
check "an output named like the input in another directory: written, exit 0" \
	sh -c "mkdir sub && '$moments' -q -o sub/in.h5 in.h5 && h5ls sub/in.h5/moments/d_hat"
cmp -s in.h5 ../run.h5
report $? "the input of the controls is unchanged"

echo "1..$n"
