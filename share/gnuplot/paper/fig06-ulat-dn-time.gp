# Fig 6: top, U_lat (solid, left axis) and Delta N (dashed, right axis) against t/T;
# bottom, D-hat; Ca = 0.075, 0.12, 0.6, Omega = 5/3, H = 2.  Table: series.tsv.
width = 1200; height = 640
load style
f = dir . "/series.tsv"
set multiplot layout 2, 3
set key top left
do for [c in "0.075 0.12 0.6"] {
    set title "Ca " . c
    set xlabel "t/T"
    set ylabel "U_lat/(a γ̇max)"
    set y2label "ΔN"
    set ytics nomirror; set y2tics
    plot f index "[ca" . c . "_om1.6667_h2]" u 2:8 w l ls 1 t "U_lat", \
         f index "[ca" . c . "_om1.6667_h2]" u 2:10 axes x1y2 w l ls 2 t "ΔN"
}
unset y2label; unset y2tics; set ytics mirror
do for [c in "0.075 0.12 0.6"] {
    set title "Ca " . c
    set ylabel "D̂"
    plot f index "[ca" . c . "_om1.6667_h2]" u 2:11 w l ls 3 t "D̂"
}
unset multiplot
