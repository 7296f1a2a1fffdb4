# Fig 5: mean migration velocity against Ca, Omega = 5/3, H = 1.5, 2, 3.  Table: cases.tsv.
load style
f = dir . "/cases.tsv"
set logscale x
set xlabel "Ca"
set ylabel "mean U_lat/(a γ̇max)"
set key top right
sel(h) = (near(column(C_OM), 1.6667) && near(column(C_H), h)) ? column(C_CA) : NaN
plot f u (sel(1.5)):C_ULAT w lp ls 1 t "H = 1.5", \
     f u (sel(2)):C_ULAT w lp ls 2 t "H = 2", \
     f u (sel(3)):C_ULAT w lp ls 3 t "H = 3"
