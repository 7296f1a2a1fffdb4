# row.awk: one row of convergence.tsv.  Files, in order: the reference's shcap-lag line,
# its final coefficients (lastx.sh), the case's shcap-lag line, its final coefficients,
# its /run attributes (h5attrs.sh), and from its /estimate (empty files without one)
# the companion's final coefficients, the moved state's, and the last space factor.
# -v name=CASE -v ref=REFERENCE.
# Errors: relative for D_peak, phase lag and mean U_lat; for the shape, the RMS
# distance between the material points of the case and of the reference at the final
# time over the parameter sphere, sqrt(sum |c - c_ref|^2 / 4 pi), units a (the
# reference's coefficients above the case's degree count in full).
# Estimates: the shcap-lag line's *_err columns over the reference's value; for the
# shape F |x - x_pc| + |x(moved) - x| in the same distance (estimate.h).  The mean
# normal stress difference's error and estimate come last (columns 23, 24), after the
# reference's name, so the older columns keep their numbers; then the estimate's
# companion's wall time (column 25), which column 5, the run's own, leaves out.
BEGIN { FS = OFS = "\t"; OFMT = CONVFMT = "%.6g" }
FILENAME != cur { cur = FILENAME; for (i = 1; i < ARGC; i++) if (ARGV[i] == FILENAME) f = i }
f == 1 { rd = $4; rl = $5; ru = $6; rn = $7 }
f == 2 { rx[++nr] = $1 }
f == 3 { d = $4; l = $5; u = $6; dn = $7
         if (NF >= 12) { ed_e = $9; el_e = $10; eu_e = $11; en_e = $12; has_est = 1 } }
f == 4 { x[++nx] = $1 }
f == 5 { run[$1] = $2 }
f == 6 { xs[++ns] = $1 }
f == 7 { xt[++nt] = $1 }
f == 8 { F = $1 }
function abs(a) { return a < 0 ? -a : a }
function rel(a, b) { return b == 0 ? "nan" : abs(a - b) / abs(b) }
function div(a, b) { return b == 0 || a == "nan" ? "nan" : a / abs(b) }
# sqrt(sum |a - b|^2 / 4 pi) over the coefficients of a (degree pa), b of degree pb
# zero-padded or cut to pa's
function dist(a, na, b, nb,    k, i, e, s, ca, cb, pi4) {
    ca = na / 3; cb = nb / 3; s = 0
    for (k = 0; k < 3; k++)
        for (i = 1; i <= ca; i++) { e = a[k * ca + i] - (i <= cb ? b[k * cb + i] : 0); s += e * e }
    return sqrt(s / (16 * atan2(1, 1)))
}
END {
    nc = nx / 3; p = sqrt(nc) - 1
    es = dist(rx, nr, x, nx)
    ed = rel(d, rd); el = rel(l, rl); eu = rel(u, ru)
    m = ed; if (el > m) m = el; if (eu > m) m = eu; if (es > m) m = es
    split(name, w, "_"); tol = w[5]; sub(/^tol/, "", tol); meth = w[6]; sub(/^m/, "", meth)
    # the run's own time: /run@wall_seconds holds the estimate's companion too
    ec = ("estimate_seconds" in run) ? run["estimate_seconds"] : 0
    run["wall_seconds"] -= ec
    if (has_est && ns > 0 && nt > 0) {
        qd = div(ed_e, rd); ql = div(el_e, rl); qu = div(eu_e, ru); qn = div(en_e, rn)
        qs = F * dist(x, nx, xs, ns) + dist(xt, nt, x, nx)
        qm = qd; if (ql > qm) qm = ql; if (qu > qm) qm = qu; if (qs > qm) qm = qs
    } else qd = ql = qu = qs = qm = qn = "nan"
    print name, p, tol, meth, run["wall_seconds"], run["steps"], run["rejected"], run["rhs_evals"], \
        d, l, u, ed, el, eu, es, m, qd, ql, qu, qs, qm, ref, rel(dn, rn), qn, ec
}
