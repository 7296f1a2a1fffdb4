# Fig 9: (a) mean migration velocity against Ca for Omega = 0.5, 5/3, 3 at H = 2;
# (b, the paper's inset) Ca_opt against 1/Omega with the paper's 2 Ca_opt Omega = 0.5.
# Tables: cases.tsv, ca-opt.tsv.
width = 1000; height = 420
load style
f = dir . "/cases.tsv"
g = dir . "/ca-opt.tsv"
set multiplot layout 1, 2
set title "(a) H = 2"
set logscale x
set xlabel "Ca"
set ylabel "mean U_lat/(a γ̇max)"
set key top left
sel(w) = (near(column(C_OM), w) && near(column(C_H), 2)) ? column(C_CA) : NaN
plot f u (sel(0.5)):C_ULAT w lp ls 1 t "Ω = 0.5", \
     f u (sel(1.6667)):C_ULAT w lp ls 2 t "Ω = 5/3", \
     f u (sel(3)):C_ULAT w lp ls 3 t "Ω = 3"
unset logscale x
set title "(b) optimal capillary number"
set xlabel "1/Ω"; set ylabel "Ca_opt"
set xrange [0:2.2]; set yrange [0:0.6]
plot g u ($3 == 2 ? $2 : NaN):4 w p ls 2 ps 1.3 t "shcap, H = 2", \
     g u ($3 != 2 ? $2 : NaN):4 w p ls 1 ps 1.0 t "shcap, H = 1.5, 3", \
     0.25 * x w l ls 9 t "2 Ca_opt Ω = 0.5 (paper)"
unset multiplot
