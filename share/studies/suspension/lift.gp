# Each capsule's mean lift velocity in the suspension (with its --estimate bar) against
# its starting height, and the single capsule's U_lat(H) (the paper study's quick
# results at Ca 0.15, Omega 5/3, p 8).  Tables: bodies.tsv (2 bodies, 5 h0, 6 u_lat,
# 7 u_lat_err), single (by-height.tsv: 2 ca, 3 omega, 4 height, 5 wall, 6 p, 11 u_lat_mean).
load style
# an error bar that is not there (nan: the run had no complete estimate) draws as 0
err(k) = strcol(k) eq "nan" ? 0 : column(k)
# (not "missing": a row whose bar is nan still has its point)
unset datafile missing
set xlabel "starting height h0 / a"
set ylabel "mean U_lat / (a γ̇max)"
set key top right
one(x) = (abs(column(2) - 0.15) < 1e-9 && abs(column(3) - 1.6667) < 1e-9 && column(5) == 1 && column(6) == 8) ? x : NaN
plot tsv u ($2 == 8 ? $5 : NaN):6:(err(7)) w yerrorbars ls 1 t "N = 8 (three seeds)", \
     tsv u ($2 == 16 ? $5 : NaN):6:(err(7)) w yerrorbars ls 2 t "N = 16", \
     tsv u ($2 == 32 ? $5 : NaN):6:(err(7)) w yerrorbars ls 4 t "N = 32", \
     single u (one($4)):11 w lp ls 3 t "one capsule (paper study)", 0 w l ls 9 notitle
