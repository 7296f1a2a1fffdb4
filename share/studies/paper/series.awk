# series.awk: one time-series block of the paper's figures from a `shcap-moments --tsv`
# table.  -v label=ca0.15_om1_h2 (the case, whose Omega and H it reads), -v skip=N
# (periods taken as transient).  Output: a comment line "# [label]" (gnuplot: index
# "[label]"), a header, one line per state, two blank lines.  The window means of
# U_lat and U_slip over the whole periods after the transient are added as constant
# columns (trapezoid rule), for the horizontal lines of Fig 4.
BEGIN {
    FS = OFS = "\t"; OFMT = CONVFMT = "%.6g"
    om = label; sub(/.*_om/, "", om); sub(/_.*/, "", om); om += 0
    h0 = label; sub(/.*_h/, "", h0); sub(/_.*/, "", h0); h0 += 0
    T = 2 * atan2(0, -1) / om
}
NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
{
    n++
    # (numbers, printed with 6 digits: the table stays small)
    t[n] = $col["t"] + 0; g[n] = $col["gamma"] + 0
    xc[n] = $col["centroid_x"] + 0; hc[n] = $col["centroid_y"] - h0
    xs[n] = $col["surface_centroid_x"] + 0; hs[n] = $col["surface_centroid_y"] - h0
    ul[n] = $col["u_lat"] + 0; us[n] = $col["u_slip"] + 0; dn[n] = $col["dN"] + 0; dh[n] = $col["d_hat"] + 0
}
END {
    ta = skip * T; tb = ta + int((t[n] - ta) / T + 1e-6) * T
    for (i = 2; i <= n; i++)
        if (t[i - 1] >= ta - 1e-9 && t[i] <= tb + 1e-9) {
            dt = t[i] - t[i - 1]; w += dt
            sl += dt * (ul[i] + ul[i - 1]) / 2; ss += dt * (us[i] + us[i - 1]) / 2
        }
    mul = w > 0 ? sl / w : "nan"; mus = w > 0 ? ss / w : "nan"
    print "# [" label "]"
    print "# t", "t_over_T", "gamma", "x_c", "h_lat", "x_s", "h_lat_s", "u_lat", "u_slip", "dN", "d_hat", "u_lat_mean", "u_slip_mean"
    for (i = 1; i <= n; i++)
        print t[i], t[i] / T, g[i], xc[i], hc[i], xs[i], hs[i], ul[i], us[i], dn[i], dh[i], mul, mus
    print ""; print ""
}
