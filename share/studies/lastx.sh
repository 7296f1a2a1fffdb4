#!/bin/sh
# lastx.sh FILE [DATASET]: the last row of a time series of an shcap run, one number a
# line at full precision: by default the position coefficients of the last stored state
# (/state/x[nt-1], component-major: all x, then y, then z); a series of rank 1 (such
# as /estimate/space_factor) gives its last value.  Used by the convergence study for
# the error of the final shape and its estimate.
[ $# -eq 1 ] || [ $# -eq 2 ] || { echo "usage: lastx.sh FILE [DATASET]" >&2; exit 2; }
d=${2:-/state/x}
space=$(h5dump -H -d "$d" "$1" 2>/dev/null | sed -n 's/.*DATASPACE *SIMPLE { ( \([0-9, ]*\) ).*/\1/p' | tr -d ' ')
case $space in
*,*,*) n=${space%%,*}; rest=${space#*,}; start="$((n - 1)),0,0"; count="1,$rest" ;;
*,*)   echo "lastx.sh: $1: $d is of rank 2" >&2; exit 1 ;;
[0-9]*) start=$((space - 1)); count=1 ;;
*)     echo "lastx.sh: $1: no $d" >&2; exit 1 ;;
esac
h5dump -y -w 0 -m %.17g -d "$d" -s "$start" -c "$count" "$1" |
awk '/^ *DATA {/ { on = 1; next } on && /^ *}/ { exit } on { n = split($0, v, ","); for (i = 1; i <= n; i++) { gsub(/ /, "", v[i]); if (v[i] != "") print v[i] } }'
