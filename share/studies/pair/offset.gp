# The net cross-stream displacement of a steady pass, shift = r_y(t*) - r_y(0) at the
# mirror point r_x = +X, against Ca, with its --estimate bar; one curve per height and
# offset (hs, dys: the Makefile's HS and DYS), and dashed the prestressed pairs (key st).  Table: steady.tsv (2 ca, 3 h, 4 dy0,
# 9 shift, 10 shift_err); only the cases of degree p.
load style
# an error bar that is not there (nan: the run had no complete estimate) draws as 0
err(k) = strcol(k) eq "nan" ? 0 : column(k)
# (not "missing": a row whose bar is nan still has its point)
unset datafile missing
set logscale x
set xrange [0.01:1]
set xlabel "Ca"
set ylabel "shift = r_y(t*) - r_y(0)   (a)"
set key below
isp(s) = strstrt(s . "_", "_p" . p . "_") > 0
# unstressed (pre 0) or prestressed (pre 1: the name's key st) cases
pr(s) = strstrt(s, "_st") > 0
sel(h, d) = (isp(strcol(1)) && !pr(strcol(1)) && strcol(3) eq h && abs(column(4) - d) < 1e-9) ? column(2) : NaN
selp(d) = (isp(strcol(1)) && pr(strcol(1)) && abs(column(4) - d) < 1e-9) ? column(2) : NaN
hn(h) = h eq "inf" ? "unbounded" : "H = " . h
ii = 0
plot for [h in hs] for [d in dys] tsv u (sel(h, d + 0)):9:(err(10)) w yerrorbars lw 1.5 lc (ii = ii + 1) t hn(h) . ", offset " . d, \
     for [d in dys] tsv u (selp(d + 0)):9:(err(10)) w yerrorbars lw 1.5 lc (ii = ii + 1) t "unbounded, offset " . d . ", inflated", \
     0 w l ls 9 t "rigid spheres"
