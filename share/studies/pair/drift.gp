# Oscillating shear: the pair's net relative wall-normal displacement per period against
# the strain amplitude 1/Omega, with its bar; left unbounded (drift_y), right at the
# height h1 less the lone capsules' lift (net_drift_y); one curve per Ca and offset (cas,
# dys: the Makefile's CAS_OSC and DYS_OSC; dashed the prestressed pairs, pcas = PRE_CAS_OSC).  Table: oscillating.tsv (2 ca, 4 h, 5 dy0,
# 7 amplitude, 10 drift_y, 11 drift_err, 17 net_drift_y); only the cases of degree p.
width = 1000; height = 440
load style
# an error bar that is not there (nan: the run had no complete estimate) draws as 0
err(k) = strcol(k) eq "nan" ? 0 : column(k)
# (not "missing": a row whose bar is nan still has its point)
unset datafile missing
set multiplot layout 1, 2
set logscale x
set xrange [0.3:12]
set yrange [*:*]
set xlabel "strain amplitude 1/Ω"
set ylabel "drift of r_y per period (a)"
set key below
isp(s) = strstrt(s . "_", "_p" . p . "_") > 0
pr(s) = strstrt(s, "_st") > 0
sel(c, h, d) = (isp(strcol(1)) && !pr(strcol(1)) && abs(column(2) - c) < 1e-9 && strcol(4) eq h && abs(column(5) - d) < 1e-9) ? column(7) : NaN
selp(c, d) = (isp(strcol(1)) && pr(strcol(1)) && abs(column(2) - c) < 1e-9 && abs(column(5) - d) < 1e-9) ? column(7) : NaN
set title "unbounded"
ii = 0
plot for [c in cas] for [d in dys] tsv u (sel(c + 0, "inf", d + 0)):10:(err(11)) w yerrorbars lw 1.5 lc (ii = ii + 1) t "Ca " . c . ", offset " . d, \
     for [c in pcas] for [d in dys] tsv u (selp(c + 0, d + 0)):10:(err(11)) w yerrorbars lw 1.5 lc (ii = ii + 1) t "Ca " . c . ", offset " . d . ", inflated", \
     0 w l ls 9 notitle
set title "H = " . h1 . ", less the lone capsules' lift"
ii = 0
plot for [c in cas] for [d in dys] tsv u (sel(c + 0, h1, d + 0)):17:(err(11)) w yerrorbars lw 1.5 lc (ii = ii + 1) t "Ca " . c . ", offset " . d, \
     0 w l ls 9 notitle
unset multiplot
