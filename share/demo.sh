#!/bin/sh
# make demo: the paper's central scene (Ca = 0.15, Omega = 5/3, H = 2, 5 periods) through
# all four tools, at p = 12 (about a minute on 2 cores). Files go to ./demo/.
set -eu
bin=${SHCAP_BIN:-bin}
out=${SHCAP_DEMO_DIR:-demo}
mkdir -p "$out"
echo "demo: Ca = 0.15, Omega = 5/3, H = 2, p = 12, 5 periods" >&2
"$bin/shcap-mesh" -p 12 --height 2 -o "$out/mesh.h5"
"$bin/shcap-step" --ca 0.15 --omega 1.6666666666666667 --periods 5 -o "$out/run.h5" \
	"$out/mesh.h5"
"$bin/shcap-moments" -o "$out/moments.h5" "$out/run.h5"
"$bin/shcap-moments" --tsv "$out/run.h5" > "$out/moments.tsv"
"$bin/shcap-lag" -o "$out/lag.h5" "$out/moments.h5" | tee "$out/lag.tsv"
cat >&2 <<MSG
demo: done. Files in $out/:
  mesh.h5      initial mesh (shcap-mesh)
  run.h5       states every T/40 (shcap-step)
  moments.h5   centroids, velocities, stresslet, dN, deformation (shcap-moments)
  moments.tsv  the same as a table, for gnuplot or awk
  lag.tsv      peak deformation, phase lag, mean migration (shcap-lag; also lag.h5)
MSG
