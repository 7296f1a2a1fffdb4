# estimate.awk: the estimate against the true error, one line per case and quantity,
# from the rows of every case (central and off-centre scenes) that has an estimate:
#   scene p tol method quantity true estimate ratio case
# ratio = estimate / true (above 1: the estimate is larger).  A true error below the
# reference's own resolution (1e-9 relative, 1e-10 a) is left out: it measures the
# reference, not the case.
BEGIN { FS = OFS = "\t"; OFMT = CONVFMT = "%.4g"
        print "scene", "p", "tol", "method", "quantity", "true", "estimate", "ratio", "case"
        split("d_hat_peak phase_lag u_lat_mean shape dN_mean", q, " ") }
$17 != "nan" && $17 != "" {
    scene = $1; sub(/_p[0-9]+_tol.*_m[a-z0-9]+_n[0-9]+/, "", scene)
    for (k = 1; k <= 5; k++) {
        t = k < 5 ? $(11 + k) : $23; e = k < 5 ? $(16 + k) : $24
        if (t == "nan" || e == "nan" || t + 0 < (k == 4 ? 1e-10 : 1e-9)) continue
        print scene, $2, $3, $4, q[k], t, e, (t > 0 ? e / t : "inf"), $1
    }
}
