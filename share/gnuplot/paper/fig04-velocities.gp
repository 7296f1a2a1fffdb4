# Fig 4: (a) U_lat, (b) U_slip against t/T, Ca = 0.0375, 0.15, 0.6, Omega = 5/3, H = 2;
# horizontal lines: their means over the periods after the transient.  Table: series.tsv.
width = 1000; height = 420
load style
f = dir . "/series.tsv"
set multiplot layout 1, 2
set xlabel "t/T"
set key top right
set ylabel "U_lat/(a γ̇max)"
set title "(a) migration velocity"
plot f index "[ca0.0375_om1.6667_h2]" u 2:8 w l ls 1 t "Ca 0.0375", \
     f index "[ca0.15_om1.6667_h2]"   u 2:8 w l ls 2 t "Ca 0.15", \
     f index "[ca0.6_om1.6667_h2]"    u 2:8 w l ls 3 t "Ca 0.6", \
     f index "[ca0.0375_om1.6667_h2]" u 2:12 w l ls 1 lw 3 dt 1 not, \
     f index "[ca0.15_om1.6667_h2]"   u 2:12 w l ls 2 lw 3 dt 1 not, \
     f index "[ca0.6_om1.6667_h2]"    u 2:12 w l ls 3 lw 3 dt 1 not, \
     f index "[ca0.15_om1.6667_h2]"   u 2:(0.02 * $3) w l ls 9 t "0.02 cos Ωt"
set ylabel "U_slip/(a γ̇max)"
set title "(b) slip velocity"
plot f index "[ca0.0375_om1.6667_h2]" u 2:9 w l ls 1 t "Ca 0.0375", \
     f index "[ca0.15_om1.6667_h2]"   u 2:9 w l ls 2 t "Ca 0.15", \
     f index "[ca0.6_om1.6667_h2]"    u 2:9 w l ls 3 t "Ca 0.6", \
     f index "[ca0.0375_om1.6667_h2]" u 2:13 w l ls 1 lw 3 dt 1 not, \
     f index "[ca0.15_om1.6667_h2]"   u 2:13 w l ls 2 lw 3 dt 1 not, \
     f index "[ca0.6_om1.6667_h2]"    u 2:13 w l ls 3 lw 3 dt 1 not, \
     f index "[ca0.15_om1.6667_h2]"   u 2:(0.1 * $3) w l ls 9 t "0.1 cos Ωt"
unset multiplot
