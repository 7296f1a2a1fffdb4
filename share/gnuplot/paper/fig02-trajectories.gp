# Fig 2: trajectories in the shear plane of (a) the centre of mass, (b) the surface
# centroid; H = 2; (Ca, Omega) = (0.15, 1), (0.3, 1), (0.3, 2).  Table: series.tsv.
width = 1000; height = 420
load style
f = dir . "/series.tsv"
set multiplot layout 1, 2
set key below horizontal
set xlabel "x/a"
set ylabel "h_lat/a  (centre of mass)"
set title "(a) centre of mass"
plot f index "[ca0.15_om1_h2]" u 4:5 w l ls 1 t "Ca 0.15, Ω 1", \
     f index "[ca0.3_om1_h2]"  u 4:5 w l ls 2 t "Ca 0.3, Ω 1", \
     f index "[ca0.3_om2_h2]"  u 4:5 w l ls 3 t "Ca 0.3, Ω 2"
set ylabel "ĥ_lat/a  (surface centroid)"
set title "(b) surface centroid"
plot f index "[ca0.15_om1_h2]" u 6:7 w l ls 1 t "Ca 0.15, Ω 1", \
     f index "[ca0.3_om1_h2]"  u 6:7 w l ls 2 t "Ca 0.3, Ω 1", \
     f index "[ca0.3_om2_h2]"  u 6:7 w l ls 3 t "Ca 0.3, Ω 2"
unset multiplot
