# row.awk: one row of convergence.tsv.  Files, in order: the reference's shcap-lag line,
# its final coefficients (lastx.sh), the case's shcap-lag line, its final coefficients,
# its /run attributes (h5attrs.sh).  -v name=CASE.
# Errors: relative for D_peak, phase lag and mean U_lat; for the shape, the RMS
# distance between the material points of the case and of the reference at the final
# time over the parameter sphere, sqrt(sum |c - c_ref|^2 / 4 pi), units a (the
# reference's coefficients above the case's degree count in full).
BEGIN { FS = OFS = "\t"; OFMT = CONVFMT = "%.6g" }
FNR == 1 { f++ }
f == 1 { rd = $4; rl = $5; ru = $6 }
f == 2 { rx[++nr] = $1 }
f == 3 { d = $4; l = $5; u = $6 }
f == 4 { x[++nx] = $1 }
f == 5 { run[$1] = $2 }
function rel(a, b) { return b == 0 ? "nan" : ((a - b) < 0 ? b - a : a - b) / (b < 0 ? -b : b) }
END {
    nc = nx / 3; ncr = nr / 3; p = sqrt(nc) - 1
    s = 0
    for (k = 0; k < 3; k++)
        for (i = 1; i <= ncr; i++) {
            e = rx[k * ncr + i] - (i <= nc ? x[k * nc + i] : 0); s += e * e
        }
    es = sqrt(s / (16 * atan2(1, 1)))
    ed = rel(d, rd); el = rel(l, rl); eu = rel(u, ru)
    m = ed; if (el > m) m = el; if (eu > m) m = eu; if (es > m) m = es
    split(name, w, "_"); tol = w[5]; sub(/^tol/, "", tol); meth = w[6]; sub(/^m/, "", meth)
    print name, p, tol, meth, run["wall_seconds"], run["steps"], run["rejected"], run["rhs_evals"], \
        d, l, u, ed, el, eu, es, m
}
