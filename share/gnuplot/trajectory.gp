# trajectory.gp: the paths of the centre of mass (volume centroid) and of the surface
# centroid in the shear plane x-y, from the table of `shcap-moments --tsv`
# (shcap-moments(1)), columns named in its header line.
#   shcap-moments --tsv run.h5 > moments.tsv
#   gnuplot -c trajectory.gp moments.tsv [trajectory.png]
# Lengths in a; the wall is y = 0.
if (ARGC < 1) { print "usage: gnuplot -c trajectory.gp MOMENTS.tsv [OUT.png]"; exit status 2 }
in = ARG1
out = ARGC >= 2 ? ARG2 : (strlen(in) > 4 && in[strlen(in)-3:] eq ".tsv" ? in[1:strlen(in)-4] : in) . "-trajectory.png"
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
	set terminal pngcairo size 720,420 font ",11"
} else {
	set terminal png size 720,420
}
set output out
set encoding utf8
set datafile separator "\t"
set xlabel "x / a   (flow →)"
set ylabel "y / a   (height above the wall)"
set grid
set key outside bottom center horizontal
set title "Trajectory in the shear plane"
# several bodies (a column body, a line per state and body, shcap-moments(1)): a path
# each, every N-th line from body b's first
N = int(system(sprintf("awk -F '\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == \"body\") c = i } NR > 1 && c && $c > n { n = $c } END { print n + 0 }' '%s'", in)))
if (N == 0) {
plot in using "centroid_x":"centroid_y" with lines lw 2 title "centre of mass x_c", \
     in using "surface_centroid_x":"surface_centroid_y" with lines lw 1 dt 2 title "surface centroid"
} else {
plot for [b = 1:N] in every N::(b - 1) using "centroid_x":"centroid_y" with lines lw 2 lc b \
         title sprintf("body %d: centre of mass", b), \
     for [b = 1:N] in every N::(b - 1) using "surface_centroid_x":"surface_centroid_y" \
         with lines lw 1 dt 2 lc b title sprintf("body %d: surface centroid", b)
}
