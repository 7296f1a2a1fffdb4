# profile.gp: the capsule's section with the shear plane z = 0 at chosen times, with
# the wall y = 0, from the table of `shcap-export --profile T1,T2,...` (shcap-export(1)).
#   shcap-export --profile 0,7.54,8.48,9.42 run.h5 > profile.tsv
#   gnuplot -c profile.gp profile.tsv [profile.png]
# Columns used: t (1), x (5), y (6); one block per time, blocks split by two blank lines.
# Units: lengths a (the radius of the stress-free sphere), times 1/gamma_max.
if (ARGC < 1) { print "usage: gnuplot -c profile.gp PROFILE.tsv [OUT.png]"; exit status 2 }
in = ARG1
out = ARGC >= 2 ? ARG2 : (strlen(in) > 4 && in[strlen(in)-3:] eq ".tsv" ? in[1:strlen(in)-4] : in) . ".png"
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
	set terminal pngcairo size 760,380 font ",11"
} else {
	set terminal png size 760,380
}
set output out
set encoding utf8
set datafile separator "\t"
stats in using 5:6 nooutput
nb = STATS_blocks
ymax = STATS_max_y
xmin = STATS_min_x
xmax = STATS_max_x
array T[nb]
do for [i = 0:nb-1] {
	stats in index i using 1 nooutput
	T[i+1] = STATS_min
}
set size ratio -1
set xlabel "x / a   (flow →)"
set ylabel "y / a"
set title "Capsule profile in the shear plane z = 0"
set key outside right top
set grid
pad = 0.25 * (xmax - xmin)
set xrange [xmin - pad : xmax + pad]
set yrange [0 : ymax + 0.5]
set arrow 1 from graph 0, first 0 to graph 1, first 0 nohead lw 3 lc rgb "#444444"
set label 1 "wall y = 0" at graph 0.015, first 0.15
plot for [i = 0:nb-1] in index i using 5:6 with lines lw 2 title sprintf("t γ̇_{max} = %.4g", T[i+1])
