# summary.awk: results/summary.md of the stability study from stability.tsv: counts of
# outcomes, where each method finishes, what it costs, why the others stopped.  With
# cases of a viscosity ratio lambda != 1 (column lambda; a table without it is all
# lambda = 1) also the outcomes and the integral equation's GMRES iterations by lambda;
# with cases of bending or of the red cell (columns bending and shape; a table without
# them is all KB = 0 and spheres), the outcomes by bending modulus and shape.
BEGIN { FS = "\t"; split("imex4 imex3 imex2 rkf45 rkck rk8pd", ML, " "); SLOW = 60 }
NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
{
    n++
    m = $c["method"]; a = $c["ca"] + 0; w = $c["omega"]; h = $c["height"]; p = $c["p"]; o = $c["outcome"]
    lam = ("lambda" in c) ? $c["lambda"] : 1; if (lam + 0 != 1) anylam = 1
    kb = ("bending" in c) ? $c["bending"] : 0; if (kb + 0 != 0) anybend = 1
    shp = ("shape" in c) ? $c["shape"] : "sphere"; if (shp != "sphere") anybend = 1
    kbs[kb] = 1; shs[shp] = 1
    kk = m SUBSEP p SUBSEP shp SUBSEP kb; nb_[kk]++
    if (o == "finished") { fb[kk]++; if ($c["elapsed"] + 0 > tb[kk]) tb[kk] = $c["elapsed"] + 0; if ($c["rhs_evals"] + 0 > vb[kk]) vb[kk] = $c["rhs_evals"] + 0
        if ($c["volume_drift"] + 0 > db[kk]) db[kk] = $c["volume_drift"] + 0 }
    else { if (!((kk, o) in obn)) ob[kk] = ob[kk] " " o; obn[kk, o]++ }
    meth[m] = 1; cas[a] = 1; oms[w] = 1; hs[h] = 1; ps[p] = 1; lams[lam] = 1
    cnt[m, o]++; tot[m]++; all[o]++
    key = m SUBSEP p SUBSEP a
    nk[key]++; if (o == "finished") fk[key]++
    el = $c["elapsed"] + 0; if (o == "finished" && el > tk[key]) tk[key] = el
    ev = $c["rhs_evals"] + 0; if (o == "finished" && ev > vk[key]) vk[key] = ev
    if (o == "finished") {
        d = $c["volume_drift"] + 0; if (d > dk[key]) dk[key] = d
        te = $c["top_energy"] + 0; if (te > ek[key]) ek[key] = te
        if (d > dmax) { dmax = d; dmaxc = $c["case"] }
    }
    hm = $c["h_min"]; if (o == "finished" && (!(key in hk) || hm + 0 < hk[key])) hk[key] = hm + 0
    kh = m SUBSEP p SUBSEP h; nh[kh]++; if (o == "finished") fh[kh]++
    kw = m SUBSEP p SUBSEP w; nw[kw]++; if (o == "finished") fw[kw]++
    kl = m SUBSEP p SUBSEP lam; nl[kl]++
    if (o == "finished") { fl_[kl]++; if (el > tl[kl]) tl[kl] = el }
    sv = ("solves" in c) ? $c["solves"] + 0 : 0; it = ("iterations" in c) ? $c["iterations"] + 0 : 0
    im = ("iterations_max" in c) ? $c["iterations_max"] + 0 : 0
    sl[kl] += sv; il[kl] += it; if (im > iml[kl]) iml[kl] = im
    row[n] = sprintf("| %s | %s | %s | %s | %s | %s | %s | %.1f | %s | %s | %.2g |", lam, $c["ca"], m, o, $c["steps"], $c["rhs_evals"],
        (sv ? sprintf("%d", sv) : "–"), el, (sv ? sprintf("%.2f", it / sv) : "–"), (sv ? im : "–"), $c["volume_drift"] + 0)
    rowb[n] = sprintf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %.1f | %.3g | %.2g |", shp, kb, h, $c["ca"], m, o,
        (o == "finished" ? "–" : $c["reason"]), $c["steps"], $c["rhs_evals"], el, $c["t_reached"] + 0, $c["volume_drift"] + 0)
    if ($c["nan_values"] + 0 > 0) { nanc++; nanl = nanl "\n- " $c["case"] }
    if (o != "finished") fl[key] = fl[key] sprintf("%s H %s Ω %s%s%s%s", (fl[key] == "" ? "" : ","), h, w, (lam + 0 != 1 ? " λ " lam : ""),
        (kb + 0 != 0 ? " KB " kb : ""), (shp != "sphere" ? " " shp : "")) " " (o == "stopped" ? "stopped" : o)
    if (o != "finished") { bad[++nb] = sprintf("| %s | %s | %s | %s | %s |", m, p, $c["ca"], w, h)
        badl[nb] = lam; badk[nb] = kb; bads[nb] = shp; badt[nb] = sprintf(" %s | %s | %.1f |", o, $c["reason"], el) }
}
function cell(f, t) { return (f + 0) "/" t }
function numsort(a, k,    i, j, t) { for (i = 2; i <= k; i++) for (j = i; j > 1 && a[j] + 0 < a[j - 1] + 0; j--) { t = a[j]; a[j] = a[j - 1]; a[j - 1] = t } }
END {
    # the axes a cell of the tables below runs over
    axes = "Ω" (anylam ? ", H and λ" : " and H")
    if (anybend) axes = "Ω, H" (anylam ? ", λ" : "") ", KB and shape"
    print "# Stability of shcap-step on stiff and extreme scenes"
    print ""
    printf "%d cases (Ca × Ω × H × p × method%s%s; one period of oscillating shear, t = 4 in steady shear),", n, (anylam ? " × λ" : ""), (anybend ? " × KB × shape" : "")
    print " each run under timeout(1), one thread.  Outcomes:"
    printf "%d finished, %d stopped on a detected instability, %d timed out, %d other errors, %d interrupted;",
        all["finished"], all["stopped"], all["timeout"], all["error"], all["interrupted"]
    printf " stored states with NaN or Inf: %d files.", nanc
    if (dmaxc != "") printf "  Largest volume drift of a finished run: %.2g (%s).", dmax, dmaxc
    print "\n"
    print "## Finished runs by capillary number"
    print ""
    printf "Each cell: finished/cases over %s, then the longest wall time (s) and the most velocity evaluations among the finished ones.\n", axes
    print ""
    nc = 0; for (a in cas) ca[++nc] = a + 0
    for (i = 2; i <= nc; i++) for (j = i; j > 1 && ca[j] < ca[j - 1]; j--) { t = ca[j]; ca[j] = ca[j - 1]; ca[j - 1] = t }
    np = 0; for (p in ps) pp[++np] = p + 0
    for (i = 2; i <= np; i++) for (j = i; j > 1 && pp[j] < pp[j - 1]; j--) { t = pp[j]; pp[j] = pp[j - 1]; pp[j - 1] = t }
    printf "| method | p |"; for (i = 1; i <= nc; i++) printf " Ca %s |", ca[i]; print ""
    printf "| --- | --- |"; for (i = 1; i <= nc; i++) printf " --- |"; print ""
    for (k = 1; k <= 6; k++) { m = ML[k]; if (!(m in meth)) continue
        for (q = 1; q <= np; q++) { p = pp[q]
            line = sprintf("| %s | %s |", m, p); any = 0
            for (i = 1; i <= nc; i++) { key = m SUBSEP p SUBSEP ca[i]
                if (!(key in nk)) { line = line " – |"; continue }
                any = 1; line = line sprintf(" %s, %.0f s, %d ev |", cell(fk[key], nk[key]), tk[key], vk[key]) }
            if (any) print line } }
    print ""
    print "## Finished runs by wall distance and by frequency"
    print ""
    nh_ = 0; for (h in hs) hh[++nh_] = h
    for (i = 2; i <= nh_; i++) for (j = i; j > 1 && (hh[j] == "inf" ? 1e9 : hh[j] + 0) < (hh[j - 1] == "inf" ? 1e9 : hh[j - 1] + 0); j--) { t = hh[j]; hh[j] = hh[j - 1]; hh[j - 1] = t }
    nw_ = 0; for (w in oms) ww[++nw_] = w + 0
    for (i = 2; i <= nw_; i++) for (j = i; j > 1 && ww[j] < ww[j - 1]; j--) { t = ww[j]; ww[j] = ww[j - 1]; ww[j - 1] = t }
    printf "| method | p |"; for (i = 1; i <= nh_; i++) printf " H %s |", hh[i]
    for (i = 1; i <= nw_; i++) printf " Ω %s |", ww[i]; print ""
    printf "| --- | --- |"; for (i = 1; i <= nh_ + nw_; i++) printf " --- |"; print ""
    for (k = 1; k <= 6; k++) { m = ML[k]; if (!(m in meth)) continue
        for (q = 1; q <= np; q++) { p = pp[q]; line = sprintf("| %s | %s |", m, p); any = 0
            for (i = 1; i <= nh_; i++) { kh = m SUBSEP p SUBSEP hh[i]; if (kh in nh) any = 1
                line = line " " ((kh in nh) ? cell(fh[kh], nh[kh]) : "–") " |" }
            for (i = 1; i <= nw_; i++) { kw = m SUBSEP p SUBSEP ww[i]
                line = line " " ((kw in nw) ? cell(fw[kw], nw[kw]) : "–") " |" }
            if (any) print line } }
    print ""
    if (anylam) {
        print "## Finished runs by viscosity ratio"
        print ""
        print "λ = μ_inside/μ_outside (shcap-step --lambda).  Each cell: finished/cases, the longest wall time (s) of the finished ones, and the GMRES iterations of the double-layer integral equation: the mean per solve and the largest (λ = 1 solves none)."
        print ""
        nl_ = 0; for (l in lams) ll[++nl_] = l; numsort(ll, nl_)
        printf "| method | p |"; for (i = 1; i <= nl_; i++) printf " λ %s |", ll[i]; print ""
        printf "| --- | --- |"; for (i = 1; i <= nl_; i++) printf " --- |"; print ""
        for (k = 1; k <= 6; k++) { m = ML[k]; if (!(m in meth)) continue
            for (q = 1; q <= np; q++) { p = pp[q]; line = sprintf("| %s | %s |", m, p); any = 0
                for (i = 1; i <= nl_; i++) { kl = m SUBSEP p SUBSEP ll[i]
                    if (!(kl in nl)) { line = line " – |"; continue }
                    any = 1; line = line sprintf(" %s, %.0f s", cell(fl_[kl], nl[kl]), tl[kl])
                    line = line (sl[kl] ? sprintf(", %.2f it (max %d)", il[kl] / sl[kl], iml[kl]) : "") " |" }
                if (any) print line } }
        print ""
        print "## Every case by viscosity ratio"
        print ""
        print "| λ | Ca | method | outcome | steps | evaluations | solves | wall (s) | iterations/solve | largest | volume drift |"
        print "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
        for (i = 1; i <= n; i++) print row[i]
        print ""
    }
    if (anybend) {
        print "## Finished runs by bending modulus and shape"
        print ""
        print "KB: shcap-step --bending (units Gs a²; 0: none); shape: the sphere, or rbc, the Evans–Fung red cell (shcap-mesh --shape rbc --reference initial: stress-free, lying flat).  Each cell: finished/cases over Ca, Ω, H" (anylam ? " and λ" : "") ", the longest wall time (s), the most velocity evaluations and the largest volume drift of the finished ones, then the outcomes of the others."
        print ""
        nk_ = 0; for (k in kbs) kl_[++nk_] = k; numsort(kl_, nk_)
        ns_ = 0; if ("sphere" in shs) sl_[++ns_] = "sphere"
        for (sh in shs) if (sh != "sphere") sl_[++ns_] = sh
        printf "| method | p | shape |"; for (i = 1; i <= nk_; i++) printf " KB %s |", kl_[i]; print ""
        printf "| --- | --- | --- |"; for (i = 1; i <= nk_; i++) printf " --- |"; print ""
        for (k = 1; k <= 6; k++) { m = ML[k]; if (!(m in meth)) continue
            for (q = 1; q <= np; q++) { p = pp[q]
                for (j = 1; j <= ns_; j++) { line = sprintf("| %s | %s | %s |", m, p, sl_[j]); any = 0
                    for (i = 1; i <= nk_; i++) { kk = m SUBSEP p SUBSEP sl_[j] SUBSEP kl_[i]
                        if (!(kk in nb_)) { line = line " – |"; continue }
                        any = 1; line = line " " cell(fb[kk], nb_[kk])
                        if (fb[kk]) line = line sprintf(", %.0f s, %d ev, drift ≤ %.1g", tb[kk], vb[kk], db[kk])
                        if (ob[kk] != "") { nob = split(substr(ob[kk], 2), obl, " ")
                            for (u = 1; u <= nob; u++) line = line sprintf("%s %d %s", (u == 1 ? ";" : ","), obn[kk, obl[u]], obl[u]) }
                        line = line " |" }
                    if (any) print line } } }
        print ""
        print "## Every case by bending modulus and shape"
        print ""
        print "| shape | KB | H | Ca | method | outcome | reason | steps | evaluations | wall (s) | t reached | volume drift |"
        print "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
        for (i = 1; i <= n; i++) print rowb[i]
        print ""
    }
    print "## Where each method is usable"
    print ""
    for (k = 1; k <= 6; k++) { m = ML[k]; if (!(m in meth)) continue
        for (q = 1; q <= np; q++) { p = pp[q]; ok = ""; slow = ""; no = ""; seen = 0
            for (i = 1; i <= nc; i++) { key = m SUBSEP p SUBSEP ca[i]; if (!(key in nk)) continue; seen = 1
                if (fk[key] + 0 < nk[key]) no = no sprintf(" %s (%d of %d fail:%s; the others up to %.0f s, %d evaluations)", ca[i], nk[key] - fk[key], nk[key], fl[key], tk[key], vk[key])
                else if (tk[key] > SLOW) slow = slow sprintf(" %s (up to %.0f s, %d evaluations)", ca[i], tk[key], vk[key])
                else ok = ok " " ca[i] }
            if (!seen) continue
            # only the clauses that have capillary numbers in them
            txt = ""
            if (ok != "") txt = txt sprintf("; finishes every case (all %s) within %d s at Ca%s", axes, SLOW, ok)
            if (slow != "") txt = txt sprintf("; finishes every case but slowly at Ca%s", slow)
            if (no != "") txt = txt sprintf("; not every case at Ca%s", no)
            printf "- **%s, p = %s**: %s.\n", m, p, substr(txt, 3) } }
    print ""
    if (nb) {
        print "## Runs that did not finish"
        print ""
        print "| method | p | Ca | Ω | H |" (anylam ? " λ |" : "") (anybend ? " KB | shape |" : "") " outcome | reason | wall (s) |"
        print "| --- | --- | --- | --- | --- |" (anylam ? " --- |" : "") (anybend ? " --- | --- |" : "") " --- | --- | --- |"
        for (i = 1; i <= nb; i++) print bad[i] (anylam ? " " badl[i] " |" : "") (anybend ? " " badk[i] " | " bads[i] " |" : "") badt[i]
        print ""
    }
    if (nanc) { print "## Files with NaN or Inf in /state (a bug)"; print nanl; print "" }
}
