#!/bin/sh
# snippet.sh RESULTS REF: a README section (markdown) from RESULTS/convergence.tsv and
# RESULTS/recommended.tsv: the recommended settings and the numbers behind them.
set -eu
R=$1; REF=$2
T=$R/convergence.tsv; A=$R/recommended.tsv
n=$(($(wc -l < "$T") - 1))
cat <<EOF2
## Accuracy against run time

\`make -C share/studies/convergence\` runs the paper's central scene (Ca = 0.15,
Ω = 5/3, H = 2, three periods, the first skipped) $n times over the degree p, the
tolerance and the method, and compares each run with a reference at p = 20,
tol 1e-8 (\`$REF\`): the relative errors of D̂_peak, the phase lag and the mean
migration velocity, and the RMS distance (units a) between the final surface and
the reference's.  Times are one thread of this 2-core machine
(\`/run@wall_seconds\`); the evaluations of the velocity are the machine-independent cost.

![error against wall time](share/studies/convergence/results/error-vs-time.png)

(The same against evaluations: \`share/studies/convergence/results/error-vs-evals.png\`.)

Cheapest settings that keep all four errors within the accuracy.  The machine was
shared with other jobs while the study ran (load 2-8 on 2 cores), so single wall
times are noisy; the first line of each accuracy ranks by the evaluations times the
time of one evaluation at that degree (\`bench.tsv\`: the least of three short runs),
the second by the measured wall time:

| accuracy | p | --tol | --method | evaluations | cost (s) | wall time (s) | largest error | ranked by |
| --- | --- | --- | --- | --- | --- | --- | --- | --- |
EOF2
awk -F'\t' 'NR > 1 && $1 !~ /^#/ { if ($2 == "–") printf "| %s | none of the runs | | | | | | | |\n", $1
    else printf "| %s | %s | %s | %s | %s | %.1f | %.1f | %.2g | %s |\n", $1, $2, $3, $4, $6, $10, $5, $7, $9 }' "$A"
awk -F'\t' 'NR > 1 && $1 !~ /^#/ && $9 ~ /^evaluations/ && $2 != "–" { s = s sprintf("%sfor %s", (s == "" ? "" : "; "), $1) \
    ; s = s sprintf(" `-p %s --tol %s --method %s`", $2, $3, $4) } END { if (s != "") printf "\nIn short: %s.\n", s }' "$A"
awk -F'\t' 'NR > 1 && ($3 == "1e-3" || $3 == "1e-4") { k = $2 " " $4; e[k, $3] = $8 }
    END { for (x in e) { split(x, y, SUBSEP); if (y[2] == "1e-3" && e[y[1], "1e-4"] == e[x]) { n++ } }
          if (n) printf "With the default 40 outputs a period, --tol 1e-3 and 1e-4 give the same steps in %d of the (p, method) pairs: the output interval, not the tolerance, sets the step there.\n", n }' "$T"
printf '\nTime of one velocity evaluation (one thread, this machine):'
awk -F'\t' '$1 == "#" { printf " %s %.1f ms;", $2, 1000 * $4 }' "$A" | sed 's/;$/./'; echo
cat <<EOF2

The runs along the imex4 front (all errors, as fractions):

| p | --tol | wall (s) | evaluations | D̂_peak | phase lag | mean U_lat | shape (a) |
| --- | --- | --- | --- | --- | --- | --- | --- |
EOF2
awk -F'\t' 'NR > 1 && $4 == "imex4" { printf "| %s | %s | %.1f | %s | %.1e | %.1e | %.1e | %.1e |\n", $2, $3, $5, $8, $12, $13, $14, $15 }' "$T" | sort -t'|' -k2,2n -k3,3gr
cat <<EOF2

At p = 12 the methods compare as follows (largest of the four errors, and evaluations):

EOF2
awk -F'\t' 'NR > 1 && $2 == 12 { m[$4] = 1; t[$3] = 1; v[$3, $4] = sprintf("%.1e (%s)", $16, $8) }
    END { split("imex4 imex3 imex2 rkf45 rkck rk8pd", all, " ")
          for (i = 1; i <= 6; i++) if (all[i] in m) mm[++nm] = all[i]
          printf "| --tol |"; for (i = 1; i <= nm; i++) printf " %s |", mm[i]; printf "\n"
          printf "| --- |"; for (i = 1; i <= nm; i++) printf " --- |"; printf "\n"
          split("1e-3 1e-4 1e-5 1e-6 1e-7 1e-8", ts, " ")
          for (j = 1; j <= 6; j++) { if (!(ts[j] in t)) continue; printf "| %s |", ts[j]
              for (i = 1; i <= nm; i++) printf " %s |", ((ts[j], mm[i]) in v) ? v[ts[j], mm[i]] : "–"; printf "\n" } }' "$T"
F=$R/failed.tsv
if [ -s "$F" ]; then
    printf '\nRuns of the design that did not finish (left out above):\n\n'
    awk -F'\t' '{ n = split($1, w, "_"); printf "- p = %s, %s, --method %s: %s\n", substr(w[4], 2), w[5], substr(w[6], 2), $2 }' "$F"
fi
E=$R/estimate.tsv
if [ -s "$E" ] && [ "$(wc -l < "$E")" -gt 1 ]; then
    cat <<EOF2

### Error estimates against the true errors

Every run above, and runs of four scenes off the central one (Ca = 0.03, Ca = 0.6,
H = 1.5, λ = 5; p = 8, 12, 16 at tol 1e-5 and p = 12 at tol 1e-3, each against its
own reference at p = 20, tol 1e-7; λ = 5 against p = 16), was made with
\`shcap-step --estimate\`.  Each point of
\`share/studies/convergence/results/estimate-vs-true.png\` is one run and one quantity
(D̂_peak, phase lag, mean U_lat, final shape, mean ΔN): the error the run estimated for
itself against its difference from the reference (\`results/estimate.tsv\`; ratio =
estimate/true, so below 1/2 the estimate understates by more than 2x).

![estimate against true error](share/studies/convergence/results/estimate-vs-true.png)

| scene | runs × quantities | ratio min | median | max | understated > 2x | overstated > 30x |
| --- | --- | --- | --- | --- | --- | --- |
EOF2
    awk -F'\t' 'NR > 1 { k = $1; n[k]++; r[k, n[k]] = $8; if (!(k in seen)) { seen[k] = 1; o[++no] = k }
        N++; R[N] = $8 }
        function stats(k, a, m,    i, j, t, lo, hi, u, v) {
            for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (a[i] > a[j]) { t = a[i]; a[i] = a[j]; a[j] = t }
            for (i = 1; i <= m; i++) { if (a[i] < 0.5) u++; if (a[i] > 30) v++ }
            printf "| %s | %d | %.2g | %.2g | %.2g | %d | %d |\n", k, m, a[1], a[int((m + 1) / 2)], a[m], u, v }
        END { for (i = 1; i <= no; i++) { delete b; for (j = 1; j <= n[o[i]]; j++) b[j] = r[o[i], j]; stats(o[i], b, n[o[i]]) }
              stats("all", R, N) }' "$E"
fi
