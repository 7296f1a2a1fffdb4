# Fig 14: phase lag of the deformation behind the shear against Ca, Omega = 5/3,
# H = 1.5, 2, 3, with the paper's asymptote 0.25.  Table: cases.tsv.
load style
f = dir . "/cases.tsv"
set logscale x
set xlabel "Ca"
set ylabel "phase lag φ = (t_maxD − t_maxS)/T"
set key top left
set yrange [0:0.3]
sel(h) = (near(column(C_OM), 1.6667) && near(column(C_H), h)) ? column(C_CA) : NaN
plot f u (sel(1.5)):C_LAG w lp ls 1 t "H = 1.5", \
     f u (sel(2)):C_LAG w lp ls 2 t "H = 2", \
     f u (sel(3)):C_LAG w lp ls 3 t "H = 3", \
     0.25 w l ls 9 t "0.25"
