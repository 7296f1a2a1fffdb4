# Fig 12: peak deformation against Ca, Omega = 5/3, H = 1.5, 2, 3, with the unbounded
# small-Ca law D = (25/12) Ca and the paper's plateau 0.3.  Table: cases.tsv.
load style
f = dir . "/cases.tsv"
set logscale xy
set xlabel "Ca"
set ylabel "D̂_peak"
set key top left
set xrange [0.02:2]
set yrange [0.04:0.5]
sel(h) = (near(column(C_OM), 1.6667) && near(column(C_H), h)) ? column(C_CA) : NaN
plot f u (sel(1.5)):C_DPK w lp ls 1 t "H = 1.5", \
     f u (sel(2)):C_DPK w lp ls 2 t "H = 2", \
     f u (sel(3)):C_DPK w lp ls 3 t "H = 3", \
     25. / 12 * x w l ls 9 t "(25/12) Ca", 0.3 w l ls 9 dt 2 t "0.3"
