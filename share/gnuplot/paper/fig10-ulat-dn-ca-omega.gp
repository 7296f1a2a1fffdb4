# Fig 10: mean U_lat (left) and mean Delta N (right) against Ca at H = 2 for
# Omega = 0.5 and 3.  Table: cases.tsv.
width = 1000; height = 420
load style
f = dir . "/cases.tsv"
set multiplot layout 1, 2
set logscale x
set xlabel "Ca"
set ylabel "mean U_lat/(a γ̇max)"
set y2label "mean ΔN"
set ytics nomirror; set y2tics
set key top right
sel(w) = (near(column(C_OM), w) && near(column(C_H), 2)) ? column(C_CA) : NaN
do for [w in "0.5 3"] {
    set title "Ω = " . w . ", H = 2"
    plot f u (sel(w + 0)):C_ULAT w lp ls 1 t "U_lat", \
         f u (sel(w + 0)):C_DN axes x1y2 w lp ls 2 t "ΔN"
}
unset multiplot
