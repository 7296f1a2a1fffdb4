# dhat.gp: the deformation index D^(t) and the shear rate gamma(t)/gamma_max, from the
# table of `shcap-moments --tsv` (shcap-moments(1)), columns named in its header line.
#   shcap-moments --tsv run.h5 > moments.tsv
#   gnuplot -c dhat.gp moments.tsv [dhat.png]
# D^ = (L'max - L'min)/(L'max + L'min), dimensionless; times in 1/gamma_max.
if (ARGC < 1) { print "usage: gnuplot -c dhat.gp MOMENTS.tsv [OUT.png]"; exit status 2 }
in = ARG1
out = ARGC >= 2 ? ARG2 : (strlen(in) > 4 && in[strlen(in)-3:] eq ".tsv" ? in[1:strlen(in)-4] : in) . "-dhat.png"
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
	set terminal pngcairo size 720,420 font ",11"
} else {
	set terminal png size 720,420
}
set output out
set encoding utf8
set datafile separator "\t"
set xlabel "t γ̇_{max}"
set ylabel "deformation index D̂"
set y2label "shear rate γ̇(t) / γ̇_{max}"
set y2range [-1.1:1.1]
set y2tics -1, 0.5, 1
set ytics nomirror
set yrange [0:*]
set grid
set key outside bottom center horizontal
set title "Deformation and shear rate"
# several bodies (a column body, a line per state and body, shcap-moments(1)): a curve
# each, every N-th line from body b's first
N = int(system(sprintf("awk -F '\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == \"body\") c = i } NR > 1 && c && $c > n { n = $c } END { print n + 0 }' '%s'", in)))
if (N == 0) {
plot in using "t":"d_hat" with lines lw 2 title "D̂(t)", \
     in using "t":"gamma" axes x1y2 with lines lw 1 dt 2 lc rgb "#808080" title "γ̇(t) / γ̇_{max}"
} else {
plot for [b = 1:N] in every N::(b - 1) using "t":"d_hat" with lines lw 2 lc b \
         title sprintf("D̂(t), body %d", b), \
     in every N using "t":"gamma" axes x1y2 with lines lw 1 dt 2 lc rgb "#808080" \
         title "γ̇(t) / γ̇_{max}"
}
