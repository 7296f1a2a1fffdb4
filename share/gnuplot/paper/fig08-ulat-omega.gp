# Fig 8: mean migration velocity against Omega, Ca = 0.3, H = 1.5, 2, 3 (Omega = 0:
# steady shear, mean over the second half of the run).  Table: by-omega.tsv.
load style
set offsets graph 0.03, graph 0.03, 0, 0
f = dir . "/by-omega.tsv"
set xlabel "Ω = ω/γ̇max"
set ylabel "mean U_lat/(a γ̇max)"
set key top right
sel(h) = (near(column(C_CA), 0.3) && near(column(C_H), h)) ? column(C_OM) : NaN
plot f u (sel(1.5)):C_ULAT w lp ls 1 t "H = 1.5", \
     f u (sel(2)):C_ULAT w lp ls 2 t "H = 2", \
     f u (sel(3)):C_ULAT w lp ls 3 t "H = 3"
