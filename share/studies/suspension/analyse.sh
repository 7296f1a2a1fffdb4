#!/bin/sh
# analyse.sh OUT RESULTS SINGLE CASE...: the suspension study's tables from the cases
# whose shcap-lag lines OUT/lag/CASE.tsv are there: RESULTS/bodies.tsv (one line per
# capsule), RESULTS/cases.tsv (one per case) and RESULTS/series/CASE.tsv (the heights'
# spread and the suspension's stress over time), by susp.awk (which says what each
# column is) with SINGLE, the paper study's by-height.tsv, for the single capsule.
set -eu
[ $# -ge 3 ] || { echo "usage: analyse.sh OUT RESULTS SINGLE CASE..." >&2; exit 2; }
out=$1 res=$2 single=$3
shift 3
here=$(dirname "$0")
mkdir -p "$res/series"
printf 'case\tbodies\tseed\tbody\th0\tu_lat\tu_lat_err\tu_single\tratio\tdN\tdN_err\td_hat_peak\n' > "$res/bodies.tsv.tmp"
printf 'case\tbodies\tseed\tratio_mean\tratio_sd\tratio_sem\tu_lat_mean\tu_lat_err_mean\tu_single_mean\th0_mean\tsd0\tsd_a\tsd_end\tsd_rate\tdN_total\tdN_total_err\tdN_single\tS_xy\tS_xy_err\tS_xy_single\tcpu_seconds\n' > "$res/cases.tsv.tmp"
for c in "$@"; do
	[ -f "$out/lag/$c.tsv" ] && [ -f "$out/tsv/$c.tsv" ] || continue
	cpu=$(cat "$out/log/$c.cpu" 2>/dev/null || echo nan)
	awk -F'\t' -v name="$c" -v cpu="$cpu" -f "$here/susp.awk" "$single" "$out/lag/$c.tsv" "$out/tsv/$c.tsv" > "$res/$c.lines.tmp" ||
		{ echo "analyse.sh: $c: left out" >&2; rm -f "$res/$c.lines.tmp"; continue; }
	sed -n 's/^B	//p' "$res/$c.lines.tmp" >> "$res/bodies.tsv.tmp"
	sed -n 's/^C	//p' "$res/$c.lines.tmp" >> "$res/cases.tsv.tmp"
	{ printf 't\ty_mean\ty_sd\ty_min\ty_max\tdN_total\tS_xy\tS_yy\n'; sed -n 's/^S	[^	]*	//p' "$res/$c.lines.tmp"; } > "$res/series/$c.tsv"
	rm -f "$res/$c.lines.tmp"
done
mv "$res/bodies.tsv.tmp" "$res/bodies.tsv"
mv "$res/cases.tsv.tmp" "$res/cases.tsv"
