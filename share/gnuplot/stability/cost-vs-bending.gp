# Stability study, bending and shape: wall time of each case against Ca, one panel per
# shape (sphere, red cell), one colour per bending modulus KB, one symbol per method
# (filled: finished, open: stopped, a cross for a timeout); all Omega and H of the grid.
# Table: stability.tsv (columns: 2 ca, 6 method, 9 outcome, 16 elapsed, 28 bending,
# 29 shape).
width = 1100
load style
f = dir . "/stability.tsv"
set datafile columnheaders
# methods, kbs and shapes: the study's, from the Makefile (KB compared as the text of the
# name's key: gnuplot does not read "1e-3" as a number).
if (!exists("methods")) methods = "imex4 rkf45"
if (!exists("kbs")) kbs = "0 1e-3 1e-2"
if (!exists("shapes")) shapes = "sphere rbc"
M = methods; nm = words(M); K = kbs; nk = words(K); S = shapes; ns = words(S)
pf(m) = word("7 5 9 11 13 15", m) + 0
po(m) = pf(m) - 1
# KB side by side at each Ca, methods apart within
jit(k, m) = 1 + 0.07 * (k - (nk + 1) / 2.) + 0.025 * (m - (nm + 1) / 2.)
sel(s, k, m, o) = (strcol(29) eq word(S, s) && strcol(28) eq word(K, k) && \
                   strcol(6) eq word(M, m) && strcol(9) eq o) ? column(2) * jit(k, m) : NaN
set logscale xy
set xrange [0.003:2]
# the same scale in both panels; timeouts reach 300 s
set yrange [0.3:600]
set xlabel "Ca"
set ylabel "wall time (s, one thread)"
set key top right font ",8"
set multiplot layout 1, ns
do for [s = 1:ns] {
    set title word(S, s)
    plot for [k = 1:nk] for [m = 1:nm] f u (sel(s, k, m, "finished")):16 w p lc k pt (pf(m)) ps 0.9 \
           t word(M, m) . " KB " . word(K, k), \
         for [k = 1:nk] for [m = 1:nm] f u (sel(s, k, m, "stopped")):16 w p lc k pt (po(m)) ps 1.1 notitle, \
         for [k = 1:nk] for [m = 1:nm] f u (sel(s, k, m, "timeout")):16 w p lc k pt 2 ps 1.2 notitle, \
         NaN w p lc rgb "#555555" pt 6 t "open: stopped", NaN w p lc rgb "#555555" pt 2 t "cross: timeout"
}
unset multiplot
