#!/bin/sh
# h5attrs.sh FILE GROUP: the scalar attributes of GROUP in the HDF5 FILE, one
# "name<TAB>value" line each, numbers at full precision, strings unquoted.
# Used by the studies to read /run (status, steps, wall_seconds, ...) and /scene.
[ $# -eq 2 ] || { echo "usage: h5attrs.sh FILE GROUP" >&2; exit 2; }
h5dump -w 0 -m %.17g -A -g "$2" "$1" | awk '
/^ *ATTRIBUTE "/ { name = $0; sub(/^ *ATTRIBUTE "/, "", name); sub(/".*/, "", name); next }
name != "" && /^ *\(0\): / {
    v = $0; sub(/^ *\(0\): /, "", v)
    if (v ~ /^"/) { sub(/^"/, "", v); sub(/"$/, "", v) }
    print name "\t" v; name = ""
}'
