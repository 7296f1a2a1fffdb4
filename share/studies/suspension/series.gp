# The suspension over time: the spread (standard deviation) of the capsules' heights,
# and the suspension's normal stress difference dN_total, one curve per case.  Called
# with dir (results/series), cases (the names), out1, out2, style.  Columns of a series
# table: 1 t, 3 y_sd, 6 dN_total.
load style
set xlabel "t γ̇max"
set key top left
lab(c) = (s = c[strstrt(c, "bodies") + 6:], t = c[strstrt(c, "seed") + 4:], \
          "N = " . s[1:strstrt(s, "_") - 1] . ", seed " . t[1:strstrt(t, "_") - 1])
set ylabel "spread of heights, sd(y_c) / a"
plot for [c in cases] dir . "/" . c . ".tsv" u 1:3 w l lw 1.5 t lab(c)
set output out2
set ylabel "ΔN of the suspension (dN_total)"
plot for [c in cases] dir . "/" . c . ".tsv" u 1:6 w l lw 1.5 t lab(c)
