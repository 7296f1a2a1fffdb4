#!/bin/sh
# Seed corpus of the fuzz target: real files written by the tools, small (p = 2 to 4) so
# that a mutation still reaches the readers behind the HDF5 layer. One file of each kind
# a reader meets: meshes (sphere, ellipsoid with its own reference), a finished run, a
# run stopped by an instability (its OUT.partial, /state@complete 0), the moments of an
# oscillating run, the output of shcap-lag, and the mesh again in HDF5's latest file
# format (other superblock and group layouts) when h5repack is there.
# usage: mkcorpus.sh BINDIR OUTDIR
set -eu
bin=$1
out=$2
mkdir -p "$out"
tmp=$(mktemp -d "${TMPDIR:-/tmp}/shcap-corpus.XXXXXX")
trap 'rm -rf "$tmp"' EXIT INT TERM
export OMP_NUM_THREADS=1 SOURCE_DATE_EPOCH=0

"$bin/shcap-mesh" -q -p 2 -u 1 -o "$out/mesh-p2.h5"
"$bin/shcap-mesh" -q -p 4 -o "$out/mesh-p4.h5"
"$bin/shcap-mesh" -q -p 3 --shape ellipsoid:1.2,0.9,0.9 --reference initial --height 3 \
	-o "$out/mesh-ellipsoid.h5"
"$bin/shcap-step" -q --ca 0.2 --t-end 0.2 --dt-out 0.1 -o "$out/run-p2.h5" "$out/mesh-p2.h5"
# an instability stops the run: the partial file it keeps is what --resume reads
"$bin/shcap-step" -q --ca 0.2 --t-end 0.3 --dt-out 0.1 --max-volume-drift 1e-12 \
	-o "$tmp/drift.h5" "$out/mesh-p2.h5" 2>/dev/null || true
[ -f "$tmp/drift.h5.partial" ] && cp "$tmp/drift.h5.partial" "$out/run-partial.h5"
# three periods at 10 outputs each: enough for shcap-lag (one transient, two averaged)
"$bin/shcap-step" -q --ca 0.3 --omega 2 --periods 3 --dt-out 0.3141592653589793 --max-top-energy 0.5 \
	-o "$tmp/osc.h5" "$out/mesh-p4.h5"
"$bin/shcap-moments" -q -o "$out/moments.h5" "$tmp/osc.h5"
"$bin/shcap-lag" -q -o "$out/lag.h5" "$out/moments.h5" >/dev/null
if command -v h5repack >/dev/null 2>&1; then
	h5repack -L "$out/mesh-p2.h5" "$out/mesh-p2-latest.h5" 2>/dev/null ||
		rm -f "$out/mesh-p2-latest.h5"
fi
ls -l "$out" | sed 1d | awk '{ s += $5 } END { printf "mkcorpus: %d files, %d bytes\n", NR, s }' >&2
