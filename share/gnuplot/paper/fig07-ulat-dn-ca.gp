# Fig 7: mean U_lat (solid, left) and mean Delta N (dashed, right) against Ca,
# Omega = 5/3, for H = 1.5, 2, 3.  Table: cases.tsv.
width = 1200; height = 420
load style
f = dir . "/cases.tsv"
set multiplot layout 1, 3
set logscale x
set xlabel "Ca"
set ylabel "mean U_lat/(a γ̇max)"
set y2label "mean ΔN"
set ytics nomirror; set y2tics
set key top right
sel(h) = (near(column(C_OM), 1.6667) && near(column(C_H), h)) ? column(C_CA) : NaN
do for [h in "1.5 2 3"] {
    set title "H = " . h
    plot f u (sel(h + 0)):C_ULAT w lp ls 1 t "U_lat", \
         f u (sel(h + 0)):C_DN axes x1y2 w lp ls 2 t "ΔN"
}
unset multiplot
