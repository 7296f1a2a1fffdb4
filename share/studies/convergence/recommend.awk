# recommend.awk: from convergence.tsv, for each accuracy 1e-2, 1e-3, 1e-4 the cheapest
# run (least wall time; evaluations break ties) whose four errors are all within it,
# and the cheapest by evaluations, which does not depend on the machine.
BEGIN { FS = OFS = "\t"; split("1e-2 1e-3 1e-4", acc, " ") }
NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
{ n++; for (i = 1; i <= NF; i++) v[n, i] = $i }
END {
    print "accuracy", "p", "tol", "method", "wall_seconds", "rhs_evals", "err_max", "case", "by"
    for (a = 1; a <= 3; a++) {
        e = acc[a] + 0; bt = be = 0
        for (i = 1; i <= n; i++) {
            if (v[i, c["err_max"]] == "nan" || v[i, c["err_max"]] + 0 > e) continue
            if (!bt || v[i, c["wall_seconds"]] + 0 < v[bt, c["wall_seconds"]] + 0) bt = i
            if (!be || v[i, c["rhs_evals"]] + 0 < v[be, c["rhs_evals"]] + 0) be = i
        }
        if (!bt) { print acc[a], "–", "–", "–", "–", "–", "–", "none of the runs", "–"; continue }
        for (j = 1; j <= 2; j++) {
            i = (j == 1) ? bt : be
            print acc[a], v[i, c["p"]], v[i, c["tol"]], v[i, c["method"]], v[i, c["wall_seconds"]], \
                v[i, c["rhs_evals"]], v[i, c["err_max"]], v[i, c["case"]], (j == 1 ? "wall time" : "evaluations")
        }
    }
}
