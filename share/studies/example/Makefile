# A sweep over the capillary number in the paper's scene (Omega = 5/3, H = 2): one run
# per Ca, its moments, its shcap-lag line, and lag.tsv, the table of them all. Plain
# GNU make and the shcap tools on the PATH; copy this directory anywhere.
#
#     make                          # CA = 0.05 0.15 0.6 at p = 8, 3 periods, 1 skipped
#     make -j2 CA='0.1 0.2' P=12    # two runs at a time, one thread each
#     make ESTIMATE=--estimate      # every result with its error bar (_err columns)
#     make xmf                      # the runs for ParaView (run-CA.xmf)
#
# The tools write each file under a temporary name and rename it when it is complete,
# and the rules below do the same for what the shell writes, so make never takes a
# half-written file as up to date. The Makefile examples of the manual pages are taken
# from this file (tests/t0700-examples.sh checks that they still are, and runs it).

CA       = 0.05 0.15 0.6
OMEGA    = 1.6667
HEIGHT   = 2
P        = 8
PERIODS  = 3
SKIP     = 1
ESTIMATE =

all: lag.tsv
xmf: $(CA:%=run-%.xmf)

mesh.h5:
	shcap-mesh -q -p $(P) --height $(HEIGHT) -o $@

run-%.h5: mesh.h5
	shcap-step -q --threads 1 --ca $* --omega $(OMEGA) \
	    --periods $(PERIODS) $(ESTIMATE) -o $@ mesh.h5

moments-%.h5: run-%.h5
	shcap-moments -q -o $@ run-$*.h5

lag-%.tsv: moments-%.h5
	shcap-lag -q --skip-periods $(SKIP) moments-$*.h5 > $@.tmp
	mv $@.tmp $@

lag.tsv: $(CA:%=lag-%.tsv)
	sed -n 1p lag-$(firstword $(CA)).tsv > $@.tmp
	for f in $(CA:%=lag-%.tsv); do sed 1d $$f; done >> $@.tmp
	mv $@.tmp $@

%.xmf: %.h5
	shcap-export -q -o $@ $<

clean:
	rm -f mesh.h5 run-*.h5 moments-*.h5 lag-*.tsv lag.tsv run-*.xmf run-*.fields.h5

# Keep the runs and moments, which make would otherwise delete as intermediate files.
.SECONDARY:
.PHONY: all xmf clean
