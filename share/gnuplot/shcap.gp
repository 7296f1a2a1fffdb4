# shcap.gp: the look of the shcap study figures (gnuplot 5).  Loaded by each figure
# script, which is called as
#   gnuplot -e "dir='RESULTS'; out='RESULTS/fig.png'; style='share/gnuplot/shcap.gp'" fig.gp
# Small PNGs: cairo when gnuplot has it, plain png otherwise.
if (!exists("width"))  width = 800
if (!exists("height")) height = 560
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
    set terminal pngcairo size width, height font "sans,10" linewidth 1.5 noenhanced
} else {
    set terminal png size width, height noenhanced
}
set output out
set datafile separator "\t"
set datafile missing "nan"
set key top left box opaque samplen 2 spacing 1.1
set grid lc rgb "#dddddd"
set style line 1 lc rgb "#1f4e9c" pt 7  ps 0.9 dt 1
set style line 2 lc rgb "#c0392b" pt 5  ps 0.9 dt 2
set style line 3 lc rgb "#27864a" pt 9  ps 1.1 dt 4
set style line 4 lc rgb "#8e44ad" pt 13 ps 1.1 dt 5
set style line 5 lc rgb "#d68910" pt 11 ps 1.0 dt 1
set style line 9 lc rgb "#888888" dt 3 lw 1
# Columns of cases.tsv.
C_CA = 2; C_OM = 3; C_H = 4; C_WALL = 5; C_DPK = 9; C_LAG = 10; C_ULAT = 11; C_DN = 12
# $3 == value with a tolerance, for floating columns written as text.
near(a, b) = abs(a - b) <= 1e-6 * (abs(b) + 1e-12)
