# Error against wall time (x = 'time') or velocity evaluations (x = 'evals') of the
# convergence study: four panels (D_peak, phase lag, mean U_lat, final shape), one
# line per (method, p) over the tolerances.  Table: series.tsv (blocks of
# convergence.tsv rows, the first line of each its title).
width = 1100; height = 820
load style
f = dir . "/series.tsv"
stats f u 0 nooutput
nb = STATS_blocks
set multiplot layout 2, 2
set logscale xy
set format y "1e%T"
if (!exists("x")) x = "time"
xc = (x eq "evals") ? 8 : 5
set xlabel (x eq "evals") ? "velocity evaluations (/run@rhs_evals)" : "wall time (s, one thread, /run@wall_seconds)"
set key top right font ",8" spacing 0.9 noenhanced
set title "D̂_peak"
set ylabel "relative error"
plot for [i = 0:nb - 1] f index i u xc:12 w lp ls (i % 5 + 1) lc (i + 1) pt (i + 4) title columnheader(1)
unset key
set title "phase lag"
plot for [i = 0:nb - 1] f index i u xc:13 w lp ls (i % 5 + 1) lc (i + 1) pt (i + 4) title columnheader(1)
set title "mean U_lat"
plot for [i = 0:nb - 1] f index i u xc:14 w lp ls (i % 5 + 1) lc (i + 1) pt (i + 4) title columnheader(1)
set title "final shape"
set ylabel "RMS position error (a)"
plot for [i = 0:nb - 1] f index i u xc:15 w lp ls (i % 5 + 1) lc (i + 1) pt (i + 4) title columnheader(1)
unset multiplot
