#!/bin/sh
# record.sh NAME RC ELAPSED FILE TIMEOUT: one line of stability.tsv for the case NAME
# whose shcap-step exited with RC (timeout(1)'s 124/137 for a timeout) after ELAPSED
# seconds, writing FILE (or, when it stopped, FILE.partial).  record.sh --header: the
# header line.  The columns after status came later (lambda: the name's lam key, 1
# without it; the integral-equation solves of lambda != 1 and their GMRES iterations,
# total and largest, 0 for lambda = 1; bending: the name's kb key, 0 without it; shape:
# its sh key, sphere without it), so the older columns keep their numbers.
set -u
H='case	ca	omega	height	p	method	tol	rc	outcome	reason	steps	rejected	rhs_evals	h_min	wall_seconds	elapsed	volume_drift	top_energy	t_reached	t_end	nan_values	file	status	lambda	solves	iterations	iterations_max	bending	shape'
[ "${1:-}" = --header ] && { echo "$H"; exit 0; }
[ $# -eq 5 ] || { echo "usage: record.sh NAME RC ELAPSED FILE TIMEOUT | --header" >&2; exit 2; }
name=$1; rc=$2; el=$3; f=$4; to=$5
dir=$(dirname "$0")
if [ -f "$f" ]; then file=$f; elif [ -f "$f.partial" ]; then file=$f.partial; else file=; fi
if [ -n "$file" ]; then
    run=$(sh "$dir/../h5attrs.sh" "$file" /run)
    scene=$(sh "$dir/../h5attrs.sh" "$file" /scene)
    # NaN or Inf anywhere in the stored states (a valid file has none).
    # (the header lines name the file, which may contain "inf": only data lines count)
    nan=$(h5dump -d /state/x -d /state/u -d /state/t "$file" 2>/dev/null |
          grep -v -e '^HDF5 ' -e 'DATASET ' | grep -ciE 'nan|inf')
else
    run=; scene=; nan=0
fi
printf '%s\n%s\n' "$run" "$scene" | awk -F'\t' -v OFS='\t' -v name="$name" -v rc="$rc" \
    -v el="$el" -v to="$to" -v nan="$nan" -v file="${file:-none}" '
{ if (!($1 in v)) v[$1] = $2 }
END {
    n = split(name, w, "_")
    for (i = 1; i <= n; i++) {
        val = w[i]; sub(/^(ca|om|h|p|tol|m|n|te|lam|kb|sh)/, "", val); key = substr(w[i], 1, length(w[i]) - length(val)); p[key] = val
    }
    st = ("status" in v) ? v["status"] : "no file"
    gsub(/\t/, " ", st)
    if (rc == 0) out = "finished"
    else if (rc == 124 || rc == 137 || (rc == 4 && el + 0 >= to - 1)) out = "timeout"
    else if (rc == 3) out = "stopped"
    else if (rc == 4) out = "interrupted"
    else out = "error"
    reason = "-"
    if (out == "stopped" || out == "error") {
        reason = st
        if (match(reason, /unstable at t = [^ ]* \(/)) { reason = substr(reason, RSTART + RLENGTH); sub(/\).*/, "", reason) }
        else if (match(reason, /unstable at t = [^ ]*: /)) reason = substr(reason, RSTART + RLENGTH)
        else if (match(reason, /: /)) reason = substr(reason, RSTART + RLENGTH)
    }
    if (out == "timeout") reason = "no end within " to " s"
    te = ("t_end" in v) ? v["t_end"] : "nan"
    lam = ("lam" in p) ? p["lam"] : 1
    kb = ("kb" in p) ? p["kb"] : 0
    shape = ("sh" in p) ? p["sh"] : "sphere"
    print name, p["ca"], p["om"], p["h"], p["p"], p["m"], p["tol"], rc, out, reason, \
        v["steps"], v["rejected"], v["rhs_evals"], v["h_min"], v["wall_seconds"], el, \
        v["volume_drift"], v["top_energy"], v["t_reached"], te, nan + 0, file, st, \
        lam, v["solves"] + 0, v["iterations"] + 0, v["iterations_max"] + 0, kb, shape
}'
