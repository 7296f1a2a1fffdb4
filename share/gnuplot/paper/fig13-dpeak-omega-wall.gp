# Fig 13: (a) peak deformation against Omega, Ca = 0.3, H = 1.5, 2, 3; (b) against
# (a/h)^3 for Omega = 1, 5/3, 2, 10/3 (unbounded flow at 0).  Tables: by-omega.tsv,
# by-height.tsv (cases.tsv sorted).
width = 1000; height = 420
load style
set offsets graph 0.03, graph 0.03, 0, 0
f = dir . "/by-omega.tsv"
g = dir . "/by-height.tsv"
set multiplot layout 1, 2
set xlabel "Ω = ω/γ̇max"
set ylabel "D̂_peak"
set key top right
set title "(a) Ca = 0.3"
sel(h) = (near(column(C_CA), 0.3) && near(column(C_H), h) && column(C_OM) > 0) ? column(C_OM) : NaN
plot f u (sel(1.5)):C_DPK w lp ls 1 t "H = 1.5", \
     f u (sel(2)):C_DPK w lp ls 2 t "H = 2", \
     f u (sel(3)):C_DPK w lp ls 3 t "H = 3"
set title "(b) Ca = 0.3"
set xlabel "(a/h_ini)^3"
set key top left
set yrange [0.1:0.46]
x3(w) = (near(column(C_CA), 0.3) && near(column(C_OM), w)) ? (column(C_WALL) == 0 ? 0 : column(C_H) ** -3) : NaN
plot g u (x3(1)):C_DPK w lp ls 1 t "Ω = 1", \
     g u (x3(1.6667)):C_DPK w lp ls 2 t "Ω = 5/3", \
     g u (x3(2)):C_DPK w lp ls 3 t "Ω = 2", \
     g u (x3(3.3333)):C_DPK w lp ls 4 t "Ω = 10/3"
unset multiplot
