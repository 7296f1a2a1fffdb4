# Fig 3: lateral migration against t/T of (a) the centre of mass, (b) the surface
# centroid, the cases of Fig 2; dotted: the shear cos(Omega t), scaled.  Table: series.tsv.
width = 1000; height = 420
load style
f = dir . "/series.tsv"
set multiplot layout 1, 2
set xlabel "t/T"
set key below horizontal
s = 0.02
set ylabel "h_lat/a"
set title "(a) centre of mass"
plot f index "[ca0.15_om1_h2]" u 2:5 w l ls 1 t "Ca 0.15, Ω 1", \
     f index "[ca0.3_om1_h2]"  u 2:5 w l ls 2 t "Ca 0.3, Ω 1", \
     f index "[ca0.3_om2_h2]"  u 2:5 w l ls 3 t "Ca 0.3, Ω 2", \
     f index "[ca0.15_om1_h2]" u 2:(s * $3) w l ls 9 t sprintf("%g cos Ωt", s)
set ylabel "ĥ_lat/a"
set title "(b) surface centroid"
plot f index "[ca0.15_om1_h2]" u 2:7 w l ls 1 t "Ca 0.15, Ω 1", \
     f index "[ca0.3_om1_h2]"  u 2:7 w l ls 2 t "Ca 0.3, Ω 1", \
     f index "[ca0.3_om2_h2]"  u 2:7 w l ls 3 t "Ca 0.3, Ω 2", \
     f index "[ca0.15_om1_h2]" u 2:(s * $3) w l ls 9 t sprintf("%g cos Ωt", s)
unset multiplot
