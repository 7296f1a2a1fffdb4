# examples.awk: the command examples of README.md (markdown) or of a manual page (mdoc),
# taken apart for tests/t0700-examples.sh. POSIX awk.
#
#   awk -v out=DIR -v p=P -v gnuplot=0|1 -f tests/examples.awk FILE
#
# What an example is:
#   README.md  every block indented by four spaces after a blank line (blank lines
#              inside it included, as markdown has it): shell commands,
#              one a line (continued while a line ends in | or \, or a single quote is
#              open); a line beginning "#>" is the expected standard output of the
#              command before it, word for word, and "#2>" its standard error (the tools'
#              summary lines); other lines beginning "#" are comments.
#   mdoc       every .Bd -literal block holding a line that begins "$ ": those lines are
#              the commands (continued as above), the other lines their expected output;
#              mdoc escapes (\e, \-, \(aq, \&) are undone. A block holding a line that
#              begins with a tab is a Makefile fragment (kind "make"), to be found in the
#              example study; other literal blocks (formulas, sample messages) are not
#              examples.
# A marker on the line before a block changes what it is:
#   <!-- example: not run (REASON) -->      or   .\" example: not run (REASON)
#   <!-- example: written only (REASON) --> or   .\" example: written only (REASON)
#   <!-- example: file NAME -->             or   .\" example: file NAME
# the block is not run (the test says why), is run only as written (p empty: too slow
# for make check), or is the content of file NAME, written in the working directory
# for the examples after it.
#
# Rewrites, so that the examples stay cheap and headless (t0700-examples.sh states them):
# with p set, a degree "-p N" above p becomes "-p p" (the block is then marked
# rewritten: its output is compared in form, not in value), and from there on in the
# block shcap-step gets --max-volume-drift 0.1 --max-top-energy 0.01 (a red cell at
# p = 6 leaks volume past the default 1 % in a few time units); "paraview FILE" becomes
# "test -s FILE"; with gnuplot=0, a gnuplot command becomes ":" (not run).
#
# Output, one directory per block under DIR, numbered in order (DIR/001, ...):
#   info       "SOURCE:LINE KIND" (KIND run, skip, file or make) and, for skip, the reason
#   name       for a file block, the file name
#   body       the block's lines as written (de-escaped), for file and make blocks
#   cmd.K      command K (its lines joined by newlines), for run blocks
#   want.K     the expected output of command K, when the text quotes one
#   want2.K    the expected standard error of command K, when the text quotes one
#   rewritten  present when a rewrite changed a command of the block
function flush_cmd() {
	if (cmd == "") return
	ncmd++
	c = cmd
	if (p != "" && rewrite_degree()) rewritten = 1
	# a lowered degree may not hold a red cell within the default bounds
	if (rewritten) gsub(/shcap-step /, "shcap-step --max-volume-drift 0.1 --max-top-energy 0.01 ", c)
	if (c ~ /^paraview /) { sub(/^paraview /, "test -s ", c); }
	if (gnuplot == "0" && c ~ /^gnuplot /) c = ": not run, no gnuplot: " c
	printf "%s\n", c > (dir "/cmd." ncmd)
	close(dir "/cmd." ncmd)
	cmd = ""
}
# lower every "-p N" with N > p in c; returns 1 when one was lowered
function rewrite_degree(   s, r, changed, m) {
	s = c; r = ""; changed = 0
	while (match(s, /(^|[ \t])-p [0-9]+/)) {
		m = substr(s, RSTART, RLENGTH)
		n = m; sub(/.*-p /, "", n)
		if (n + 0 > p + 0) { sub(/-p [0-9]+$/, "-p " p, m); changed = 1 }
		r = r substr(s, 1, RSTART - 1) m
		s = substr(s, RSTART + RLENGTH)
	}
	c = r s
	return changed
}
function quotes_open(s,   t) {
	t = s
	return gsub(/'/, "", t) % 2
}
# a command goes on after its last line s when s ends in | or \, or a quote of the
# command so far (all) is open
function continued(s, all) {
	return s ~ /[|\\][ \t]*$/ || quotes_open(all)
}
function start_block(kind, line) {
	nblock++
	dir = sprintf("%s/%03d", out, nblock)
	system("mkdir -p '" dir "'")
	ncmd = 0; cmd = ""; rewritten = 0; bkind = kind
	printf "%s:%d %s%s\n", FILENAME, line, kind, (kind == "skip" ? " " reason : "") > (dir "/info")
	close(dir "/info")
	if (kind == "file") { printf "%s\n", fname > (dir "/name"); close(dir "/name") }
}
function end_block() {
	flush_cmd()
	if (rewritten) { printf "" > (dir "/rewritten"); close(dir "/rewritten") }
	if (bkind == "file" || bkind == "make") close(dir "/body")
	if (ncmd > 0) close(dir "/want." ncmd)
	inblock = 0; marker = ""; pending = 0
}
# a line of a run block: a command, its continuation, or expected output
function run_line(s, is_cmd, is_out) {
	if (cmd != "") {
		cmd = cmd "\n" s
		if (!continued(s, cmd)) flush_cmd()
		return
	}
	if (is_cmd) {
		cmd = s
		if (!continued(s, cmd)) flush_cmd()
	} else if (is_out && ncmd > 0) {
		printf "%s\n", s > (dir "/want." ncmd)
	}
}
function marker_kind(m) {
	reason = ""; fname = ""
	if (m ~ /^not run/) { reason = m; return "skip" }
	if (m ~ /^written only/) { reason = m; return p == "" ? "run" : "skip" }
	if (m ~ /^file /) { fname = m; sub(/^file /, "", fname); return "file" }
	return "run"
}
function demdoc(s) {
	gsub(/\\e/, "\\", s); gsub(/\\-/, "-", s); gsub(/\\\(aq/, "'", s); gsub(/\\&/, "", s)
	return s
}
BEGIN { mdoc = 0; inblock = 0; nblock = 0; marker = ""; blank = 1; pending = 0 }
FNR == 1 { mdoc = (FILENAME !~ /\.md$/) }

# ---- markdown ----
# (a blank line inside a block belongs to it when the block goes on after it)
!mdoc && inblock && /^[ \t]*$/ { pending++; next }
!mdoc && inblock && !/^    / { end_block() }
!mdoc && !inblock && /^    / && (blank || marker != "") {
	kind = marker_kind(marker)
	start_block(kind, FNR); inblock = 1
}
!mdoc && inblock {
	s = substr($0, 5)
	for (; pending > 0; pending--) if (bkind == "file") print "" > (dir "/body")
	if (bkind == "file") { print s > (dir "/body"); next }
	if (bkind == "skip") next
	if (cmd == "" && s ~ /^#>/) { o = s; sub(/^#> ?/, "", o); run_line(o, 0, 1); next }
	if (cmd == "" && s ~ /^#2>/) {
		o = s; sub(/^#2> ?/, "", o)
		if (ncmd > 0) printf "%s\n", o > (dir "/want2." ncmd)
		next
	}
	if (cmd == "" && s ~ /^#/) next
	run_line(s, 1, 0); next
}
!mdoc {
	if ($0 ~ /^<!-- example: .* -->$/) {
		marker = $0; sub(/^<!-- example: /, "", marker); sub(/ -->$/, "", marker)
	} else if ($0 !~ /^[ \t]*$/) marker = ""
	blank = ($0 ~ /^[ \t]*$/)
	next
}

# ---- mdoc ----
/^\.\\" example: / { marker = $0; sub(/^\.\\" example: /, "", marker); next }
/^\.Bd -literal/ { inlit = 1; nlit = 0; litline = FNR; next }
inlit && /^\.Ed/ {
	inlit = 0
	hascmd = 0; hastab = 0
	for (i = 1; i <= nlit; i++) {
		if (lit[i] ~ /^\$ /) hascmd = 1
		if (lit[i] ~ /^\t/) hastab = 1
	}
	kind = marker_kind(marker)
	if (kind == "run" && !hascmd) kind = hastab ? "make" : ""
	if (kind != "") {
		start_block(kind, litline)
		for (i = 1; i <= nlit; i++) {
			s = lit[i]
			if (kind == "file" || kind == "make") print s > (dir "/body")
			else if (kind == "run") {
				if (cmd == "" && s ~ /^\$ /) run_line(substr(s, 3), 1, 0)
				else run_line(s, 0, 1)
			}
		}
		end_block()
	}
	marker = ""
	next
}
inlit { lit[++nlit] = demdoc($0); next }
/^\.Sh|^\.Ss|^\.Pp/ { marker = "" }
END { if (inblock) end_block() }
