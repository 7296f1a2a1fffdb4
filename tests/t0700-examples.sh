#!/bin/sh
# Every command example of README.md, share/studies/README.md and the manual pages runs,
# and prints what the text says it prints; every Makefile fragment of a manual page is
# part of the example study share/studies/example/Makefile, which runs (through the
# README's sweep recipe). tests/examples.awk says what counts as an example and how one
# is marked. TAP on stdout.
#
# Each document's examples run in order in a scratch directory of their own, which links
# the source tree's files (so `share/...` and `make install` work as from the top of the
# tree, and nothing is written into it), with HOME a scratch directory too, the tools of
# SHCAP_BIN first on the PATH and one OpenMP thread. A command must succeed (one followed
# by `echo $?` may fail: that line then checks its status). Where the text quotes an
# output, the command's standard output (or standard error, for the README's "#2>"
# lines) must match it line for line, word for word: a
# quoted number matches a printed one that agrees with it to within one unit of its last
# quoted digit (the text quotes rounded numbers).
#
# Cost. As written, the examples take about 7 minutes of CPU (one thread; 550 s measured
# before the dense operator's speed-up took the README's red cell from 270 s to 150 s;
# p = 12 and 16). So that
# make check stays fast, a degree `-p N` above SHCAP_EXAMPLE_P (default 6) is lowered to
# it (and the block's shcap-step commands after it get the looser bounds
# --max-volume-drift 0.1 --max-top-energy 0.01, which a red cell needs at p = 6):
# the commands, options, files and pipes are the same, and a quoted output is then
# compared in form only (the same lines, the same words, a number where the text has a
# number), since its numbers are those of the written degree. A block that needs no such
# rewrite is compared in value. SHCAP_EXAMPLES=written runs every example as written and
# compares every output in value (what to run after changing an example or the numerics).
# Other rewrites: `paraview FILE` becomes `test -s FILE`; without gnuplot, its commands
# are not run (said in the test's description).
set -u
top=$(cd "$(dirname "$0")/.." && pwd)
. "$top/tests/lib.sh"
scratch t0700
# SHCAP_EXAMPLES_KEEP=1 keeps the scratch directory (for a failing example: its commands,
# outputs and the documents' working directories)
[ -n "${SHCAP_EXAMPLES_KEEP:-}" ] && trap - EXIT && echo "# scratch directory kept: $T"
unset MAKEFLAGS MAKELEVEL MFLAGS

# SHCAP_EXAMPLES_DOCS: the documents to run (paths from the top), all by default
docs=${SHCAP_EXAMPLES_DOCS:-README.md share/studies/README.md man/man1/*.1 man/man3/*.3 man/man5/*.5}
if [ "${SHCAP_EXAMPLES:-}" = written ]; then p=; else p=${SHCAP_EXAMPLE_P:-6}; fi
if command -v gnuplot >/dev/null 2>&1; then gp=1; else gp=0; fi

# make install is an example (README, shcap(3)); like t0510 it must not build
if ! make -s -q -C "$top" all >/dev/null 2>&1; then
	nok "the tree is built and up to date (make -q all): the examples install, they do not build"
	echo "1..$n"
	exit 1
fi

mkdir -p "$T/home" "$T/ex"
HOME=$T/home OMP_NUM_THREADS=1 PATH=$BIN:$PATH
export HOME OMP_NUM_THREADS PATH

# a working directory that looks like the top of the source tree
farm() {
	mkdir -p "$1"
	for f in Makefile config.mk cmd lib man share tests build; do ln -s "$top/$f" "$1/$f"; done
	ln -s "$BIN" "$1/bin"
}

# $1 holds the lines of $2 in a row (a Makefile fragment in the example study)?
contains() {
	awk 'FILENAME == ARGV[1] { frag[++nf] = $0; next }
	     { line[++nl] = $0 }
	     END { for (i = 1; i + nf - 1 <= nl; i++) {
	             for (j = 1; j <= nf && line[i + j - 1] == frag[j]; j++) ;
	             if (j > nf) exit 0 }
	           exit 1 }' "$1" "$2"
}

# compare GOT WANT MODE: MODE value or form (see the head of this file); diagnostic in log
compare() {
	awk -v mode="$3" '
	function isnum(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
	# one unit of the last digit of the quoted number w (0 for an integer)
	function unit(w,   m, e, d) {
		m = w; e = 0
		if (m ~ /[eE]/) { e = m; sub(/.*[eE]/, "", e); sub(/[eE].*/, "", m) }
		if (m !~ /\./) return e == 0 ? 0 : 10 ^ e
		d = m; sub(/.*\./, "", d)
		return 10 ^ (e - length(d))
	}
	function bad(msg) { printf "line %d: %s\n  got:  %s\n  want: %s\n", i, msg, g[i], w[i]; err = 1 }
	FILENAME == ARGV[1] { g[++ng] = $0; next }
	{ w[++nw] = $0 }
	END {
		if (ng != nw) { printf "%d lines, want %d\n", ng, nw; err = 1 }
		for (i = 1; i <= nw && i <= ng; i++) {
			n1 = split(g[i], a); n2 = split(w[i], b)
			if (n1 != n2) { bad(n1 " words, want " n2); continue }
			for (k = 1; k <= n2; k++) {
				if (isnum(b[k])) {
					if (!isnum(a[k])) { bad("word " k " is not a number"); break }
					d = a[k] - b[k]; if (d < 0) d = -d
					if (mode == "value" && d > unit(b[k]) * (1 + 1e-9)) { bad("word " k " differs"); break }
				} else if (a[k] != b[k]) { bad("word " k " differs"); break }
			}
		}
		exit err
	}' "$1" "$2" >log 2>&1
}

# ---- take the documents apart ----
cd "$top" || exit 1
i=0
for d in $docs; do
	[ -f "$d" ] || continue
	i=$((i + 1))
	mkdir -p "$T/ex/$i"
	echo "$d" > "$T/ex/$i.doc"
	awk -v out="$T/ex/$i" -v p="$p" -v gnuplot=$gp -f "$top/tests/examples.awk" "$d" ||
		nok "$d: examples extracted" "awk failed"
done
cd "$T" || exit 1

# ---- run them, one document at a time ----
for e in "$T"/ex/*.doc; do
	x=${e%.doc}
	d=$(cat "$e")
	w=$T/w/$(echo "$d" | tr / _)
	farm "$w"
	# one script per document, so that what a command sets (PATH) holds for the next
	s=$x/run.sh
	echo 'st=0' > "$s"
	for b in "$x"/[0-9]*; do
		[ -d "$b" ] || continue
		set -- $(sed 1q "$b/info")
		case $2 in
		file)
			echo "mkdir -p \"\$(dirname '$(cat "$b/name")')\"; cp '$b/body' '$(cat "$b/name")'" >> "$s" ;;
		run)
			k=1
			while [ -f "$b/cmd.$k" ]; do
				echo "(exit \$st); . '$b/cmd.$k' < /dev/null > '$b/out.$k' 2> '$b/err.$k'; st=\$?; echo \$st > '$b/st.$k'" >> "$s"
				k=$((k + 1))
			done ;;
		esac
	done
	(cd "$w" && sh "$s") > /dev/null 2>&1

	for b in "$x"/[0-9]*; do
		[ -d "$b" ] || continue
		info=$(sed 1q "$b/info")
		set -- $info
		where=$1 kind=$2
		case $kind in
		skip)
			shift 2
			skip "$where: $*" ;;
		file)
			ok "$where: file $(cat "$b/name") written for the examples after it" ;;
		make)
			if contains "$b/body" "$top/share/studies/example/Makefile"; then
				ok "$where: Makefile fragment is part of share/studies/example/Makefile"
			else nok "$where: Makefile fragment is part of share/studies/example/Makefile" \
				"$(cat "$b/body")"; fi ;;
		run)
			mode=value
			[ -n "$p" ] && [ -f "$b/rewritten" ] && mode=form
			k=1 fail= notes=
			while [ -f "$b/cmd.$k" ]; do
				c=$(cat "$b/cmd.$k")
				case $c in ": not run"*) notes=" (gnuplot not installed: its commands not run)" ;; esac
				st=$(cat "$b/st.$k" 2>/dev/null || echo "not run")
				next_echo=
				[ -f "$b/cmd.$((k + 1))" ] && [ "$(cat "$b/cmd.$((k + 1))")" = 'echo $?' ] && next_echo=1
				if [ "$st" != 0 ] && [ -z "$next_echo" ]; then
					fail="$fail
\$ $c
exit status $st; standard error:
$(tail -n 5 "$b/err.$k")"
				elif [ -f "$b/want.$k" ] && ! compare "$b/out.$k" "$b/want.$k" $mode; then
					fail="$fail
\$ $c
output ($mode):
$(cat log)"
				elif [ -f "$b/want2.$k" ] && ! compare "$b/err.$k" "$b/want2.$k" $mode; then
					fail="$fail
\$ $c
standard error ($mode):
$(cat log)"
				fi
				k=$((k + 1))
			done
			desc="$where: $((k - 1)) commands run"
			[ $mode = form ] && desc="$desc (at -p ${p} or less; output compared in form)"
			if [ -z "$fail" ]; then ok "$desc$notes"
			else nok "$desc$notes" "$fail"; fi ;;
		esac
	done
done

echo "1..$n"
[ "$failed" -eq 0 ]
