# The error estimate of every run of the convergence study (shcap-step --estimate)
# against its true error (its difference from its scene's reference): one point per
# run and quantity, log-log, with the lines true = estimate, true = 2 x estimate (the
# most the estimate may understate) and true = estimate/30.  Table: estimate.tsv.
width = 820; height = 680
load style
f = dir . "/estimate.tsv"
set logscale xy
set format x "1e%T"; set format y "1e%T"
set xlabel "estimated error (relative; shape: a)"
set ylabel "true error (against the reference)"
set key top left font ",9" noenhanced
set size square
set xrange [1e-9:1]; set yrange [1e-9:1]
plot x title "true = estimate" lc rgb "#444444" dt 1, \
     2 * x title "true = 2 x estimate" lc rgb "#c0392b" dt 2, \
     x / 30 title "true = estimate/30" lc rgb "#444444" dt 3, \
     f every ::1 u (strcol(5) eq "d_hat_peak" ? $7 : 1/0):6 w p ls 1 title "D̂_peak", \
     f every ::1 u (strcol(5) eq "phase_lag" ? $7 : 1/0):6 w p ls 2 title "phase lag", \
     f every ::1 u (strcol(5) eq "u_lat_mean" ? $7 : 1/0):6 w p ls 3 title "mean U_lat", \
     f every ::1 u (strcol(5) eq "shape" ? $7 : 1/0):6 w p ls 4 title "final shape (a)", \
     f every ::1 u (strcol(5) eq "dN_mean" ? $7 : 1/0):6 w p ls 5 title "mean ΔN"
