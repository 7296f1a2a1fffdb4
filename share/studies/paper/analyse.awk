# analyse.awk: the numbers the paper states, measured on cases.tsv (one line per run,
# columns named in its header).  -v what=caopt prints ca-opt.tsv (the optimal capillary
# number of every (Omega, H) with at least 4 capillary numbers); -v what=summary prints
# summary.tsv, "key<TAB>value" lines that report.sh turns into REPORT.md.  Nothing here
# knows the paper's values: they are compared in report.sh.
BEGIN { FS = OFS = "\t"; OFMT = CONVFMT = "%.6g" }
NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
{
    n++
    ca[n] = $c["ca"] + 0; om[n] = $c["omega"] + 0; wall[n] = $c["wall"] + 0
    h[n] = wall[n] ? $c["height"] + 0 : "inf"
    dpk[n] = $c["d_hat_peak"] + 0; lag[n] = $c["phase_lag"]
    ul[n] = $c["u_lat_mean"] + 0; dn[n] = $c["dN_mean"] + 0
}
function near(a, b) { return (a - b) ^ 2 <= (1e-6 * (b < 0 ? -b : b) + 1e-12) ^ 2 }
# Indices of the cases with Omega w and height hh (any Ca), sorted by Ca, into idx[1..k].
function select(w, hh,    i, j, k, t) {
    k = 0
    for (i = 1; i <= n; i++)
        if (near(om[i], w) && h[i] "" == hh "") idx[++k] = i
    for (i = 2; i <= k; i++)
        for (j = i; j > 1 && ca[idx[j]] < ca[idx[j - 1]]; j--) { t = idx[j]; idx[j] = idx[j - 1]; idx[j - 1] = t }
    return k
}
# The maximum of y over ln(Ca) by the parabola through the sampled maximum and its
# neighbours; sets copt_status to interior or edge.
function optimum(k, y,    i, m, x1, x2, x3, y1, y2, y3, d) {
    m = 1
    for (i = 2; i <= k; i++) if (y[idx[i]] > y[idx[m]]) m = i
    ymax = y[idx[m]]
    if (m == 1 || m == k) { copt_status = (m == 1) ? "edge-low" : "edge-high"; return ca[idx[m]] }
    copt_status = "interior"
    x1 = log(ca[idx[m - 1]]); x2 = log(ca[idx[m]]); x3 = log(ca[idx[m + 1]])
    y1 = y[idx[m - 1]]; y2 = y[idx[m]]; y3 = y[idx[m + 1]]
    d = (x1 - x2) * (x1 - x3) * (x2 - x3)
    a2 = (x3 * (y2 - y1) + x2 * (y1 - y3) + x1 * (y3 - y2)) / d
    a1 = (x3 * x3 * (y1 - y2) + x2 * x2 * (y3 - y1) + x1 * x1 * (y2 - y3)) / d
    if (a2 >= 0) return ca[idx[m]]
    return exp(-a1 / (2 * a2))
}
function pearson(k, x, y,    i, sx, sy, sxx, syy, sxy, mx, my) {
    for (i = 1; i <= k; i++) { sx += x[idx[i]]; sy += y[idx[i]] }
    mx = sx / k; my = sy / k
    for (i = 1; i <= k; i++) {
        sxx += (x[idx[i]] - mx) ^ 2; syy += (y[idx[i]] - my) ^ 2
        sxy += (x[idx[i]] - mx) * (y[idx[i]] - my)
    }
    return (sxx > 0 && syy > 0) ? sxy / sqrt(sxx * syy) : "nan"
}
END {
    # The (Omega, H) groups, in order of Omega then H.
    for (i = 1; i <= n; i++) if (!((om[i], h[i]) in seen)) { seen[om[i], h[i]] = 1; g++; gw[g] = om[i]; gh[g] = h[i] }
    if (what == "caopt") {
        print "omega", "inv_omega", "height", "ca_opt", "two_ca_opt_omega", "u_lat_max", "n_ca", "where"
        for (j = 1; j <= g; j++) {
            if (gw[j] == 0) continue
            k = select(gw[j], gh[j]); if (k < 4) continue
            co = optimum(k, ul)
            print gw[j], 1 / gw[j], gh[j], co, 2 * co * gw[j], ymax, k, copt_status
        }
        exit
    }
    print "key", "value"
    for (j = 1; j <= g; j++) {
        w = gw[j]; hh = gh[j]; k = select(w, hh); tag = "om" w "_h" hh
        if (w == 0 || k < 4) continue
        # Optimal Ca of U_lat and of Delta N, and their correlation over Ca.
        co = optimum(k, ul); print "caopt_" tag, co; print "caopt_where_" tag, copt_status
        print "two_caopt_omega_" tag, 2 * co * w; print "ulat_max_" tag, ymax
        cd = optimum(k, dn); print "caopt_dn_" tag, cd; print "caopt_dn_where_" tag, copt_status
        print "corr_ulat_dn_" tag, pearson(k, ul, dn)
        # D_peak against Ca: slope through the origin for Ca <= 0.1, its worst
        # relative residual; the plateau: D_peak at Ca >= 0.6.
        s1 = s2 = 0; m = 0
        for (i = 1; i <= k; i++) if (ca[idx[i]] <= 0.1 + 1e-9) { s1 += ca[idx[i]] * dpk[idx[i]]; s2 += ca[idx[i]] ^ 2; m++ }
        if (m >= 2) {
            sl = s1 / s2; r = 0
            for (i = 1; i <= k; i++) if (ca[idx[i]] <= 0.1 + 1e-9) {
                e = dpk[idx[i]] / (sl * ca[idx[i]]) - 1; if (e < 0) e = -e; if (e > r) r = e }
            print "dpeak_slope_low_" tag, sl; print "dpeak_lin_resid_" tag, r; print "dpeak_n_low_" tag, m
            print "dpeak_ratio_min_" tag, dpk[idx[1]] / ca[idx[1]]
        }
        m = 0; s1 = 0; lo = ""; hi = ""
        for (i = 1; i <= k; i++) if (ca[idx[i]] >= 0.6 - 1e-9) {
            m++; s1 += dpk[idx[i]]; if (lo == "") { lo = dpk[idx[i]]; clo = ca[idx[i]] } hi = dpk[idx[i]]; chi = ca[idx[i]] }
        if (m >= 1) {
            print "dpeak_plateau_mean_" tag, s1 / m; print "dpeak_at_" clo "_" tag, lo
            print "dpeak_plateau_lo_ca_" tag, clo; print "dpeak_plateau_hi_ca_" tag, chi
            print "dpeak_plateau_lo_" tag, lo; print "dpeak_plateau_hi_" tag, hi
        }
        # Phase lag: its largest value over Ca and the value at the largest Ca.
        lm = -1
        for (i = 1; i <= k; i++) if (lag[idx[i]] != "nan" && lag[idx[i]] + 0 > lm) { lm = lag[idx[i]] + 0; lmc = ca[idx[i]] }
        print "lag_max_" tag, lm; print "lag_max_ca_" tag, lmc
        print "lag_at_max_ca_" tag, lag[idx[k]]; print "max_ca_" tag, ca[idx[k]]
        print "lag_at_min_ca_" tag, lag[idx[1]]; print "min_ca_" tag, ca[idx[1]]
    }
    # Wall: at Ca = 0.3, for each Omega with an unbounded run and >= 3 heights, the
    # exponent k of D_peak(H) - D_peak(inf) ~ (a/H)^k (least squares in logs), and the
    # straight line D_peak = A + B (a/H)^3 (its intercept against D_peak(inf), its r).
    for (i = 1; i <= n; i++) if (near(ca[i], 0.3) && !wall[i] && om[i] > 0) dinf[om[i]] = dpk[i]
    for (w in dinf) {
        sx = sy = sxx = sxy = syy = 0; m = 0; bad = 0
        lx = ly = lxx = lxy = lyy = 0
        for (i = 1; i <= n; i++) if (near(ca[i], 0.3) && wall[i] && near(om[i], w + 0)) {
            d = dpk[i] - dinf[w]; x = 1 / h[i] ^ 3
            lx += x; ly += dpk[i]; lxx += x * x; lxy += x * dpk[i]; lyy += dpk[i] ^ 2; m++
            if (d <= 0) { bad++; continue }
            X = log(1 / h[i]); Y = log(d); sx += X; sy += Y; sxx += X * X; sxy += X * Y; mm++
        }
        if (m < 3) continue
        q = m - bad
        print "wall_n_om" w, m
        print "dpeak_inf_om" w, dinf[w]
        if (q >= 2) print "wall_exponent_om" w, (q * sxy - sx * sy) / (q * sxx - sx * sx)
        else print "wall_exponent_om" w, "nan"
        print "wall_nonpositive_om" w, bad
        B = (m * lxy - lx * ly) / (m * lxx - lx * lx); A = (ly - B * lx) / m
        r = (m * lxy - lx * ly) / sqrt((m * lxx - lx * lx) * (m * lyy - ly * ly))
        print "wall_lin3_A_om" w, A; print "wall_lin3_B_om" w, B; print "wall_lin3_r_om" w, r
        sx = sy = sxx = sxy = 0; mm = 0
    }
    # U_lat against Omega at Ca = 0.3 for each H: how many neighbouring pairs decrease.
    for (j = 1; j <= g; j++) hs[gh[j]] = 1
    for (hh in hs) {
        k = 0
        for (i = 1; i <= n; i++) if (near(ca[i], 0.3) && h[i] "" == hh "") ws[++k] = i
        for (i = 2; i <= k; i++) for (l = i; l > 1 && om[ws[l]] < om[ws[l - 1]]; l--) { t = ws[l]; ws[l] = ws[l - 1]; ws[l - 1] = t }
        if (k < 3) continue
        dec = 0; dd = 0; list = ""
        for (i = 1; i <= k; i++) {
            list = list (i > 1 ? " " : "") om[ws[i]] ":" sprintf("%.3g", ul[ws[i]])
            if (i > 1) { if (ul[ws[i]] < ul[ws[i - 1]]) dec++; if (dpk[ws[i]] < dpk[ws[i - 1]]) dd++ }
        }
        print "omega_pairs_h" hh, k - 1; print "omega_ulat_decreasing_h" hh, dec
        print "omega_dpeak_decreasing_h" hh, dd; print "omega_ulat_list_h" hh, list
        print "omega_ulat_first_h" hh, ul[ws[1]]; print "omega_ulat_last_h" hh, ul[ws[k]]
        print "omega_first_h" hh, om[ws[1]]; print "omega_last_h" hh, om[ws[k]]
    }
    # U_lat against H at Omega = 5/3, for each Ca run at H = 1.5, 2 and 3.
    tot = 0; dec = 0
    for (i = 1; i <= n; i++) if (near(om[i], 1.6667) && near(h[i], 1.5)) {
        for (l = 1; l <= n; l++) if (near(om[l], 1.6667) && near(ca[l], ca[i]) && near(h[l], 2))
            for (q = 1; q <= n; q++) if (near(om[q], 1.6667) && near(ca[q], ca[i]) && near(h[q], 3)) {
                tot++; if (ul[i] > ul[l] && ul[l] > ul[q]) dec++; else fails = fails (fails == "" ? "" : " ") ca[i]
                r15 += ul[l] / ul[i]; r3 += ul[q] / ul[l]
            }
    }
    print "height_cases", tot; print "height_decreasing", dec; print "height_fails", (fails == "" ? "none" : fails)
    if (tot) { print "height_ratio_2_over_1.5", r15 / tot; print "height_ratio_3_over_2", r3 / tot }
}
