#!/bin/sh
# lastx.sh FILE: the position coefficients of the last stored state of an shcap run
# (/state/x[nt-1], component-major: all x, then y, then z), one number a line at full
# precision.  Used by the convergence study for the error of the final shape.
[ $# -eq 1 ] || { echo "usage: lastx.sh FILE" >&2; exit 2; }
dims=$(h5dump -H -d /state/x "$1" | sed -n 's/.*DATASPACE *SIMPLE { ( \([0-9]*\), \([0-9]*\), \([0-9]*\) ).*/\1 \2 \3/p')
set -- "$1" $dims
[ $# -eq 4 ] || { echo "lastx.sh: $1: no /state/x" >&2; exit 1; }
h5dump -y -w 0 -m %.17g -d /state/x -s "$(($2 - 1)),0,0" -c "1,$3,$4" "$1" |
awk '/^ *DATA {/ { on = 1; next } on && /^ *}/ { exit } on { n = split($0, v, ","); for (i = 1; i <= n; i++) { gsub(/ /, "", v[i]); if (v[i] != "") print v[i] } }'
