# The steady passes: the relative position r = x_c(2) - x_c(1) of the pairs, r_y
# against r_x, one curve per Ca; left unbounded, right at the height h1, the offset dy.
# Called by the Makefile with files0 and files2, the moments tables (shcap-moments
# --tsv, columns 2 body, 40 relative_x, 41 relative_y), dy, h1, out and style.
width = 1000; height = 440
load style
set multiplot layout 1, 2
set xlabel "r_x / a"
set ylabel "r_y / a"
set key bottom right
set xrange [*:*]
lab(f) = (s = f[strstrt(f, "duo_ca") + 6:], "Ca = " . s[1:strstrt(s, "_") - 1])
set title sprintf("unbounded, offset %g", dy)
# (body 1's rows only, so that the lines join: every state has one row per body)
b1(f) = "< awk -F'\t' '$2 == 1' " . f
plot for [f in files0] b1(f) u 40:41 w l lw 1.5 t lab(f), dy w l ls 9 t "r_y(0)"
set title sprintf("H = %s, offset %g", h1, dy)
plot for [f in files2] b1(f) u 40:41 w l lw 1.5 t lab(f), dy w l ls 9 t "r_y(0)"
unset multiplot
