# recommend.awk: from convergence.tsv, for each accuracy 1e-2, 1e-3, 1e-4 the cheapest
# run whose four errors are all within it, by two measures of cost: the measured wall
# time, and the evaluations times the time of one evaluation at the run's degree from
# bench.tsv (the first file), which filters out the noise of a shared machine.
BEGIN { FS = OFS = "\t"; split("1e-2 1e-3 1e-4", acc, " ") }
FNR == 1 { f++ }
f == 1 { if (FNR > 1) bench[$1] = $2; next }
FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
{ n++; for (i = 1; i <= NF; i++) v[n, i] = $i
  p = $c["p"]; k[p]++; spe[p, k[p]] = $c["wall_seconds"] / $c["rhs_evals"] }
function median(p,    i, j, t, m) {
    m = k[p]; for (i = 1; i <= m; i++) s[i] = spe[p, i]
    for (i = 2; i <= m; i++) for (j = i; j > 1 && s[j] < s[j - 1]; j--) { t = s[j]; s[j] = s[j - 1]; s[j - 1] = t }
    return (m % 2) ? s[(m + 1) / 2] : (s[m / 2] + s[m / 2 + 1]) / 2
}
END {
    for (p in k) med[p] = (p in bench) ? bench[p] : median(p)
    print "accuracy", "p", "tol", "method", "wall_seconds", "rhs_evals", "err_max", "case", "by", "cost_seconds", "seconds_per_eval"
    for (a = 1; a <= 3; a++) {
        e = acc[a] + 0; bt = be = 0
        for (i = 1; i <= n; i++) {
            if (v[i, c["err_max"]] == "nan" || v[i, c["err_max"]] + 0 > e) continue
            cost[i] = v[i, c["rhs_evals"]] * med[v[i, c["p"]]]
            if (!bt || v[i, c["wall_seconds"]] + 0 < v[bt, c["wall_seconds"]] + 0) bt = i
            if (!be || cost[i] < cost[be]) be = i
        }
        if (!bt) { print acc[a], "–", "–", "–", "–", "–", "–", "none of the runs", "–", "–", "–"; continue }
        for (j = 1; j <= 2; j++) {
            i = (j == 1) ? be : bt
            print acc[a], v[i, c["p"]], v[i, c["tol"]], v[i, c["method"]], v[i, c["wall_seconds"]], \
                v[i, c["rhs_evals"]], v[i, c["err_max"]], v[i, c["case"]], \
                (j == 1 ? "evaluations x time per evaluation" : "measured wall time"), \
                cost[i], med[v[i, c["p"]]]
        }
    }
    # The time of one evaluation at each degree, for the record.
    for (p = 1; p <= 64; p++) if (p in med) print "#", "p=" p, (p in bench) ? "bench" : "median of the runs", med[p]
}
