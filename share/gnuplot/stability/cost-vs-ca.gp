# Stability study: wall time of each case against Ca, one colour per method, filled
# when the run finished, open when it stopped, a cross for a timeout; all Omega and H
# of the grid.  Table: stability.tsv (columns: 2 ca, 6 method, 9 outcome, 16 elapsed).
load style
f = dir . "/stability.tsv"
set logscale xy
set xlabel "Ca"
set ylabel "wall time (s, one thread)"
set key top right font ",8"
set datafile columnheaders
# methods: the methods of the study, from the Makefile (all six by default).
if (!exists("methods")) methods = "imex4 imex3 imex2 rkf45 rkck rk8pd"
M = methods; nm = words(M)
jit(m) = 1 + 0.08 * (m - (nm + 1) / 2.)
sel(m, o) = (strcol(6) eq word(M, m) && strcol(9) eq o) ? column(2) * jit(m) : NaN
plot for [m = 1:nm] f u (sel(m, "finished")):16 w p lc m pt 7 ps 0.7 t word(M, m) . " finished", \
     for [m = 1:nm] f u (sel(m, "stopped")):16 w p lc m pt 6 ps 1.0 t word(M, m) . " stopped", \
     for [m = 1:nm] f u (sel(m, "timeout")):16 w p lc m pt 2 ps 1.2 t word(M, m) . " timeout"
