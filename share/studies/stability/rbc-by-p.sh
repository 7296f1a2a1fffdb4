#!/bin/sh
# rbc-by-p.sh P8.tsv P12.tsv: the red cells of the bending axis (make rbc-by-p) at p = 8
# and p = 12 side by side, as markdown: each case's outcome and its volume drift over the
# period (or where it stopped), and the count of runs that stopped at each degree.
awk -F'\t' 'FNR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
FILENAME == ARGV[2] { k = $c["case"]; sub(/_p12_/, "_p8_", k); o12[k] = $c["outcome"]; d12[k] = $c["volume_drift"]; next }
{ k = $c["case"]; n++; key[n] = k; o[k] = $c["outcome"]; d[k] = $c["volume_drift"]; t[k] = $c["t_reached"]
  kb[k] = $c["bending"]; ca[k] = $c["ca"]; h[k] = $c["height"] }
END {
	print "| KB | Ca | H | p = 8 | p = 12 |"
	print "| --- | --- | --- | --- | --- |"
	for (i = 1; i <= n; i++) {
		k = key[i]
		s8 = o[k] == "finished" ? sprintf("finished, %.1e", d[k]) : sprintf("%s at t = %.3g", o[k], t[k])
		s12 = !(k in o12) ? "not run" : o12[k] == "finished" ? sprintf("finished, %.1e", d12[k]) : o12[k]
		printf "| %s | %s | %s | %s | %s |\n", kb[k], ca[k], h[k], s8, s12
		s8n += o[k] != "finished"; s12n += (k in o12) && o12[k] != "finished"
	}
	printf "\nStopped: %d of %d at p = 8, %d at p = 12.\n", s8n, n, s12n
}' "$1" "$2"
