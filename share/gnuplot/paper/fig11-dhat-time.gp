# Fig 11: deformation index D-hat against t/T, Ca = 0.03, 0.15, 0.6, Omega = 5/3, H = 2;
# dotted: |cos(Omega t)|-scaled shear.  Table: series.tsv.
load style
f = dir . "/series.tsv"
set xlabel "t/T"
set ylabel "D̂"
set key top right
plot f index "[ca0.03_om1.6667_h2]" u 2:11 w l ls 1 t "Ca 0.03", \
     f index "[ca0.15_om1.6667_h2]" u 2:11 w l ls 3 t "Ca 0.15", \
     f index "[ca0.6_om1.6667_h2]"  u 2:11 w l ls 2 t "Ca 0.6", \
     f index "[ca0.15_om1.6667_h2]" u 2:(0.15 + 0.1 * $3) w l ls 9 t "0.15 + 0.1 cos Ωt"
