# The hovering height: mean wall-normal velocity against mean height, for each Ca and
# Omega of results/hover.tsv (columns: case ca omega h0 B h_mean u_mean u_err ...).
# Points with error bars: the runs with gravity (net velocity, route 1 is where they
# cross zero) and without (the lift U_lat); lines: the lift less a rigid sphere's
# settling (2/9)(B/Ca)/beta(h) (Brenner 1961), route 2, from the B = 0 points.
# Last panel: the centre's height h(t) of the long runs (long: their shcap-moments --tsv
# tables), with h* of both routes for their scene from bal (results/balance.tsv).
#   gnuplot -e "tsv='results/hover.tsv'; bal='results/balance.tsv'; long='...'; out='results/hover.png'; style='.../shcap.gp'" hover.gp
width = 1200; height = 900
load style
set multiplot layout 2, 2
set xlabel "mean height h / a"
set ylabel "mean U_y / (a gamma_max)"
set key bottom left box opaque
set xzeroaxis ls 9
bt(n, al) = n * (n + 1.0) / ((2 * n - 1.0) * (2 * n + 3.0)) * \
  ((2 * sinh((2 * n + 1) * al) + (2 * n + 1) * sinh(2 * al)) / \
   (4 * sinh((n + 0.5) * al)**2 - ((2 * n + 1) * sinh(al))**2) - 1)
beta(h) = 4.0 / 3 * sinh(acosh(h)) * sum [n = 1:60] bt(n, acosh(h))
settle(h, B, ca) = 2.0 / 9 * B / ca / beta(h)
sel(ca, om, B, col) = (near($2, ca) && near($3, om) && near($5, B)) ? column(col) : NaN
do for [panel = 1:3] {
    ca = panel == 3 ? 0.3 : 0.15
    om = panel == 2 ? 0 : 1.6667
    Bs = panel == 3 ? "0.02" : "0.005 0.01 0.02"
    nb = words(Bs)
    if (panel == 1) { set key top right; set yrange [-0.016:0.024] }
    if (panel == 2) { set key top right; set yrange [*:*] }
    if (panel == 3) { set key bottom left; set yrange [*:*] }
    set title sprintf("Ca = %g, %s", ca, om > 0 ? "Omega = 5/3" : "steady shear")
    plot for [i = 0:nb] tsv u (sel(ca, om, i == 0 ? 0 : real(word(Bs, i)), 6)):(sel(ca, om, i == 0 ? 0 : real(word(Bs, i)), 7)):8 \
           with yerrorlines ls (i + 1) title (i == 0 ? "B = 0 (lift)" : sprintf("B = %s", word(Bs, i))), \
         for [i = 1:nb] tsv u (sel(ca, om, 0, 6)):(sel(ca, om, 0, 7) - settle(sel(ca, om, 0, 6), real(word(Bs, i)), ca)) \
           with lines ls (i + 1) lw 1 dt 3 title sprintf("lift - rigid settling, B = %s", word(Bs, i))
}
set title "Ca = 0.15, Omega = 5/3, B = 0.02: the centre's height"
set xlabel "t gamma_max"
set ylabel "x_c,y / a"
h1 = real(system(sprintf("awk -F'\t' '$1 == 0.15 && $2 > 1 && $3 == 0.02 { print $5 }' %s", bal)))
h2 = real(system(sprintf("awk -F'\t' '$1 == 0.15 && $2 > 1 && $3 == 0.02 { print $8 }' %s", bal)))
set key top right
set yrange [1:3.6]
plot for [k = 1:words(long)] word(long, k) using "t":"centroid_y" with lines ls 1 dt k title sprintf("from h = %s", \
       substr(word(long, k), strstrt(word(long, k), "_h") + 2, strstrt(word(long, k), "_g") - 1)), \
     h1 with lines ls 2 title sprintf("h* route 1 (gravity) %.3f", h1), \
     h2 with lines ls 3 title sprintf("h* route 2 (lift = rigid settling) %.3f", h2)
unset multiplot
