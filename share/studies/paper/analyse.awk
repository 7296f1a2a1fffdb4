# analyse.awk: the numbers the paper states, measured on cases.tsv (one line per run,
# columns named in its header).  -v what=caopt prints ca-opt.tsv (the optimal capillary
# number of every (Omega, H) with at least 4 capillary numbers); -v what=summary prints
# summary.tsv, "key<TAB>value" lines that report.sh turns into REPORT.md.  Nothing here
# knows the paper's values: they are compared in report.sh.
#
# Error bars: a run made with shcap-step --estimate has the estimated absolute error of
# each result in cases.tsv (d_hat_peak_err ... dN_mean_err; nan, or no such column,
# without).  A number taken from one run gets its run's error, key KEY_err; a derived
# number gets the largest change of it when each of its inputs moves by its error
# (worst case: Ca_opt over the 8 sign combinations of the three U_lat errors; a fitted
# slope linearised, the absolute contributions summed).  "nan" when an input has none.
BEGIN { FS = OFS = "\t"; OFMT = CONVFMT = "%.6g" }
NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
{
    n++
    ca[n] = $c["ca"] + 0; om[n] = $c["omega"] + 0; wall[n] = $c["wall"] + 0
    h[n] = wall[n] ? $c["height"] + 0 : "inf"
    dpk[n] = $c["d_hat_peak"] + 0; lag[n] = $c["phase_lag"]
    ul[n] = $c["u_lat_mean"] + 0; dn[n] = $c["dN_mean"] + 0
    dpke[n] = col("d_hat_peak_err"); lage[n] = col("phase_lag_err")
    ule[n] = col("u_lat_mean_err"); dne[n] = col("dN_mean_err")
}
# The value of a column by name, "nan" when the table has no such column (a table made
# before the error estimate) or the field is empty.
function col(name) { return (name in c) && $c[name] != "" ? $c[name] : "nan" }
# Whether an error is known: a number, not nan.
function known(e) { return e != "" && e !~ /nan/ }
# A sum of errors, nan as soon as one is unknown.
function esum(a, b) { return known(a) && known(b) ? a + b : "nan" }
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
# neighbours; sets copt_status to interior or edge, ymax and ymax_err (from e, the errors
# of y), and copt_err: how far the optimum moves, at most, when the three values move by
# their errors (each sign; "inf" when some such move leaves the parabola without a
# maximum, nan without errors or at an edge).  The parabola's own error, that of
# interpolating between the sampled Ca, is not in it.
function optimum(k, y, e,    i, m, x1, x2, x3, co, cs, s) {
    m = 1
    for (i = 2; i <= k; i++) if (y[idx[i]] > y[idx[m]]) m = i
    ymax = y[idx[m]]; ymax_err = e[idx[m]]; copt_err = "nan"
    if (m == 1 || m == k) { copt_status = (m == 1) ? "edge-low" : "edge-high"; return ca[idx[m]] }
    copt_status = "interior"
    x1 = log(ca[idx[m - 1]]); x2 = log(ca[idx[m]]); x3 = log(ca[idx[m + 1]])
    co = vertex(x1, x2, x3, y[idx[m - 1]], y[idx[m]], y[idx[m + 1]])
    if (co == "") return ca[idx[m]]
    if (known(e[idx[m - 1]]) && known(e[idx[m]]) && known(e[idx[m + 1]])) {
        copt_err = 0
        for (s = 0; s < 8; s++) {
            cs = vertex(x1, x2, x3, y[idx[m - 1]] + sgn(s, 0) * e[idx[m - 1]],
                        y[idx[m]] + sgn(s, 1) * e[idx[m]], y[idx[m + 1]] + sgn(s, 2) * e[idx[m + 1]])
            if (cs == "") { copt_err = "inf"; break }
            if ((cs - co) ^ 2 > copt_err ^ 2) copt_err = (cs > co) ? cs - co : co - cs
        }
    }
    return co
}
# Bit b of s as a sign, -1 or +1.
function sgn(s, b) { return int(s / 2 ^ b) % 2 ? 1 : -1 }
# The vertex Ca = exp(x) of the parabola through (x1, y1), (x2, y2), (x3, y3); "" when it
# has no maximum.
function vertex(x1, x2, x3, y1, y2, y3,    d, a1, a2) {
    d = (x1 - x2) * (x1 - x3) * (x2 - x3)
    a2 = (x3 * (y2 - y1) + x2 * (y1 - y3) + x1 * (y3 - y2)) / d
    a1 = (x3 * x3 * (y1 - y2) + x2 * x2 * (y3 - y1) + x1 * x1 * (y2 - y3)) / d
    return a2 >= 0 ? "" : exp(-a1 / (2 * a2))
}
# The error of the wall exponent at Omega w (xm, sxx: the mean and the spread of the
# X = ln(a/H) fitted): the slope is sum_i u_i Y_i, u_i = (X_i - xm)/sxx, Y_i = ln d_i,
# d_i = D_i - D_inf, so it moves by at most sum_i |u_i| e_i/d_i + e_inf |sum_i u_i/d_i|.
function exponent_err(w, xm, sxx,    i, d, u, s1, s2) {
    if (!known(dinfe[w])) return "nan"
    s1 = s2 = 0
    for (i = 1; i <= n; i++) if (near(ca[i], 0.3) && wall[i] && near(om[i], w + 0)) {
        d = dpk[i] - dinf[w]; if (d <= 0) continue
        if (!known(dpke[i])) return "nan"
        u = (log(1 / h[i]) - xm) / sxx
        s1 += (u < 0 ? -u : u) * dpke[i] / d; s2 += u / d
    }
    return s1 + dinfe[w] * (s2 < 0 ? -s2 : s2)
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
        print "omega", "inv_omega", "height", "ca_opt", "two_ca_opt_omega", "u_lat_max", "n_ca", "where",
            "ca_opt_err", "two_ca_opt_omega_err", "u_lat_max_err"
        for (j = 1; j <= g; j++) {
            if (gw[j] == 0) continue
            k = select(gw[j], gh[j]); if (k < 4) continue
            co = optimum(k, ul, ule)
            print gw[j], 1 / gw[j], gh[j], co, 2 * co * gw[j], ymax, k, copt_status,
                copt_err, known(copt_err) ? 2 * copt_err * gw[j] : copt_err, ymax_err
        }
        exit
    }
    print "key", "value"
    for (j = 1; j <= g; j++) {
        w = gw[j]; hh = gh[j]; k = select(w, hh); tag = "om" w "_h" hh
        if (w == 0 || k < 4) continue
        # Optimal Ca of U_lat and of Delta N, and their correlation over Ca.
        co = optimum(k, ul, ule); print "caopt_" tag, co; print "caopt_where_" tag, copt_status
        print "caopt_" tag "_err", copt_err
        print "two_caopt_omega_" tag, 2 * co * w; print "ulat_max_" tag, ymax
        print "two_caopt_omega_" tag "_err", known(copt_err) ? 2 * copt_err * w : copt_err
        print "ulat_max_" tag "_err", ymax_err
        cd = optimum(k, dn, dne); print "caopt_dn_" tag, cd; print "caopt_dn_where_" tag, copt_status
        print "caopt_dn_" tag "_err", copt_err
        print "corr_ulat_dn_" tag, pearson(k, ul, dn)
        # D_peak against Ca: slope through the origin for Ca <= 0.1, its worst
        # relative residual; the plateau: D_peak at Ca >= 0.6.
        s1 = s2 = 0; m = 0; se = 0
        for (i = 1; i <= k; i++) if (ca[idx[i]] <= 0.1 + 1e-9) {
            s1 += ca[idx[i]] * dpk[idx[i]]; s2 += ca[idx[i]] ^ 2; m++
            se = known(se) && known(dpke[idx[i]]) ? se + ca[idx[i]] * dpke[idx[i]] : "nan" }
        if (m >= 2) {
            sl = s1 / s2; r = 0
            print "dpeak_slope_low_" tag "_err", known(se) ? se / s2 : se
            for (i = 1; i <= k; i++) if (ca[idx[i]] <= 0.1 + 1e-9) {
                e = dpk[idx[i]] / (sl * ca[idx[i]]) - 1; if (e < 0) e = -e; if (e > r) r = e }
            print "dpeak_slope_low_" tag, sl; print "dpeak_lin_resid_" tag, r; print "dpeak_n_low_" tag, m
            print "dpeak_ratio_min_" tag, dpk[idx[1]] / ca[idx[1]]
        }
        m = 0; s1 = 0; lo = ""; hi = ""
        for (i = 1; i <= k; i++) if (ca[idx[i]] >= 0.6 - 1e-9) {
            m++; s1 += dpk[idx[i]]; if (lo == "") { lo = dpk[idx[i]]; clo = ca[idx[i]]; loe = dpke[idx[i]] }
            hi = dpk[idx[i]]; chi = ca[idx[i]]; hie = dpke[idx[i]] }
        if (m >= 1) {
            print "dpeak_plateau_mean_" tag, s1 / m; print "dpeak_at_" clo "_" tag, lo
            print "dpeak_plateau_lo_ca_" tag, clo; print "dpeak_plateau_hi_ca_" tag, chi
            print "dpeak_plateau_lo_" tag, lo; print "dpeak_plateau_hi_" tag, hi
            print "dpeak_plateau_lo_" tag "_err", loe; print "dpeak_plateau_hi_" tag "_err", hie
        }
        # Phase lag: its largest value over Ca and the value at the largest Ca.
        lm = -1
        for (i = 1; i <= k; i++) if (lag[idx[i]] != "nan" && lag[idx[i]] + 0 > lm) {
            lm = lag[idx[i]] + 0; lmc = ca[idx[i]]; lme = lage[idx[i]] }
        print "lag_max_" tag, lm; print "lag_max_ca_" tag, lmc; print "lag_max_" tag "_err", lme
        print "lag_at_max_ca_" tag, lag[idx[k]]; print "max_ca_" tag, ca[idx[k]]
        print "lag_at_max_ca_" tag "_err", lage[idx[k]]
        print "lag_at_min_ca_" tag, lag[idx[1]]; print "min_ca_" tag, ca[idx[1]]
        print "lag_at_min_ca_" tag "_err", lage[idx[1]]
        # How many steps up in Ca raise the lag by more than the two runs' errors.
        up = 0; ue = 0
        for (i = 2; i <= k; i++) {
            e = esum(lage[idx[i]], lage[idx[i - 1]])
            if (!known(e)) { ue = "nan"; break }
            if (lag[idx[i]] - lag[idx[i - 1]] > e) ue++
        }
        print "lag_steps_" tag, k - 1; print "lag_rises_beyond_err_" tag, ue
    }
    # Wall: at Ca = 0.3, for each Omega with an unbounded run and >= 3 heights, the
    # exponent k of D_peak(H) - D_peak(inf) ~ (a/H)^k (least squares in logs), and the
    # straight line D_peak = A + B (a/H)^3 (its intercept against D_peak(inf), its r).
    for (i = 1; i <= n; i++) if (near(ca[i], 0.3) && !wall[i] && om[i] > 0) { dinf[om[i]] = dpk[i]; dinfe[om[i]] = dpke[i] }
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
        if (q >= 2) print "wall_exponent_om" w "_err", exponent_err(w, sx / q, sxx - sx * sx / q)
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
        dec = 0; dd = 0; list = ""; be = 0
        for (i = 1; i <= k; i++) {
            list = list (i > 1 ? " " : "") om[ws[i]] ":" sprintf("%.3g", ul[ws[i]])
            if (i > 1) { if (ul[ws[i]] < ul[ws[i - 1]]) dec++; if (dpk[ws[i]] < dpk[ws[i - 1]]) dd++
                e = esum(ule[ws[i]], ule[ws[i - 1]])
                be = known(be) && known(e) ? be + (ul[ws[i - 1]] - ul[ws[i]] > e) : "nan" }
        }
        print "omega_pairs_h" hh, k - 1; print "omega_ulat_decreasing_h" hh, dec
        print "omega_ulat_decreasing_beyond_err_h" hh, be
        print "omega_dpeak_decreasing_h" hh, dd; print "omega_ulat_list_h" hh, list
        print "omega_ulat_first_h" hh, ul[ws[1]]; print "omega_ulat_last_h" hh, ul[ws[k]]
        print "omega_first_h" hh, om[ws[1]]; print "omega_last_h" hh, om[ws[k]]
    }
    # U_lat against H at Omega = 5/3, for each Ca run at H = 1.5, 2 and 3.
    tot = 0; dec = 0; be = 0
    for (i = 1; i <= n; i++) if (near(om[i], 1.6667) && near(h[i], 1.5)) {
        for (l = 1; l <= n; l++) if (near(om[l], 1.6667) && near(ca[l], ca[i]) && near(h[l], 2))
            for (q = 1; q <= n; q++) if (near(om[q], 1.6667) && near(ca[q], ca[i]) && near(h[q], 3)) {
                tot++; if (ul[i] > ul[l] && ul[l] > ul[q]) dec++; else fails = fails (fails == "" ? "" : " ") ca[i]
                e = esum(ule[i], ule[l]); e3 = esum(ule[l], ule[q])
                be = known(be) && known(e) && known(e3) ? be + (ul[i] - ul[l] > e && ul[l] - ul[q] > e3) : "nan"
                r15 += ul[l] / ul[i]; r3 += ul[q] / ul[l]
            }
    }
    print "height_cases", tot; print "height_decreasing", dec; print "height_decreasing_beyond_err", be
    print "height_fails", (fails == "" ? "none" : fails)
    if (tot) { print "height_ratio_2_over_1.5", r15 / tot; print "height_ratio_3_over_2", r3 / tot }
}
