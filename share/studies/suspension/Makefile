# A small suspension above the wall (issue 22), with shcap.  GNU make.
#
#   make -j2         the quick set below (p = 8), then the tables, figures and REPORT.md
#   make runs        only the runs;  make report  only the tables, figures and report
#   make SET=full    the full set (N = 8, 16, 32, four seeds, p = 8 and a p = 12 check;
#                    a cluster's: make SET=full slurm, ../README.md "On a cluster")
#
# N neo-Hookean capsules (lambda = 1) placed at random (shcap-mesh --random, GSL's
# MT19937 with the seed S) with their centres in the box |x|, |z| <= L, 1.5 <= y <= 3.5,
# L = 4 sqrt(N/8) (the same number of capsules per wall area for every N: 8 on 64 a^2),
# every surface at least 0.3 a from the others and from the wall, in the paper's
# oscillating shear (Ca = 0.15, Omega = 5/3, tol 1e-4, imex4, --estimate); a case is
#
#     sus_bodiesN_seedS_caCA_omOM_pP_nT     N bodies, seed S, T periods (the first skipped)
#
# What the report compares (susp.awk): each capsule's mean lift velocity over the
# periods after the first (shcap-lag's line per body, u_lat_mean with its error bar)
# against the single capsule's U_lat(H) at its starting height, from the paper study's
# quick results (share/studies/paper/results-quick/by-height.tsv: the same p, tol,
# periods and window); the spread of the heights over time; and the suspension's
# stresslet and normal stress difference (shcap-moments' totals).
# Runs go to out/run/NAME.h5 (not in git); the tables, figures and REPORT.md to
# results-$(SET)/.

HERE := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
include $(HERE)/../study.mk

SET      ?= quick
ESTIMATE ?= 1
TOL      ?= 1e-4
CA       ?= 0.15
OM       ?= 1.6667
MIN_GAP  ?= 0.3
ifeq ($(SET),full)
P        ?= 8
PER      ?= 10
CASES    ?= $(foreach n,8 16 32,$(foreach s,1 2 3 4,sus_bodies$(n)_seed$(s)_ca$(CA)_om$(OM)_p$(P)_n$(PER))) \
            $(foreach s,1 2,sus_bodies8_seed$(s)_ca$(CA)_om$(OM)_p12_n$(PER))
else
# Three periods (two after the transient) for N = 8, two for N = 16: what fits the
# 30 minutes of make -j2 on the 2-core machine (one period of 16 capsules at p = 8 is
# 160 s of CPU, doc/PERFORMANCE.md, and --estimate adds a quarter).
P        ?= 8
PER      ?= 3
PER16    ?= 2
CASES    ?= $(foreach s,1 2 3,sus_bodies8_seed$(s)_ca$(CA)_om$(OM)_p$(P)_n$(PER)) sus_bodies16_seed1_ca$(CA)_om$(OM)_p$(P)_n$(PER16)
endif
RESULTS  ?= results-$(SET)
# The single capsule's U_lat(H): the paper study's table (its quick set: p = 8, tol
# 1e-4, 4 periods, the first skipped, as here).
SINGLE   ?= $(HERE)/../paper/results-quick/by-height.tsv

comma := ,
sus_mesh = $(shell awk -v n=$(call kv,bodies,$(1)) 'BEGIN { l = 4 * sqrt(n / 8); printf "%g,%g,1.5,3.5,%g,%g", -l, l, -l, l }')
sus_step = --ca $(call kv,ca,$(1)) --omega $(call kv,om,$(1)) --periods $(call kv,n,$(1)) \
  --tol $(TOL) --method imex4 $(if $(filter 1,$(ESTIMATE)),--estimate)

.PHONY: all runs report tables figures clean distclean list FORCE
all:
	@$(MAKE) --no-print-directory -k runs || echo "some runs did not finish: see $(RESULTS)/failed.tsv" >&2
	@$(MAKE) --no-print-directory report
runs: $(CASES:%=$(OUT)/lag/%.tsv)
list:
	@for c in $(CASES); do echo $$c; done
SLURM_TARGETS = $(CASES:%=$(OUT)/lag/%.tsv)
SLURM_VARS    = SET=$(SET)
SLURM_DIR     = $(OUT)/slurm-$(SET)

# A run: as the pair study's (its messages to out/log/NAME.log, its CPU seconds, the
# shell's `times`, to out/log/NAME.cpu; a .partial of an interrupted run resumed).
$(OUT)/run/sus_%.h5: | $(TOOLS)
	@mkdir -p $(@D) $(OUT)/log
	@if [ -f $@.partial ]; then \
	  st=$$($(H5ATTRS) $@.partial /run | $(AWK) -F'\t' '$$1 == "status" { print $$2 }'); \
	  case "$$st" in complete|running|"") ;; *) echo "sus_$*: stopped before, $$st (remove $@.partial to run it again)" >&2; exit 1;; esac; \
	  echo "resume sus_$*"; \
	  $(STEP) --resume --threads $(THREADS) $(call sus_step,sus_$*) -o $@ < /dev/null 2>> $(OUT)/log/sus_$*.log \
	    || { cat $(OUT)/log/sus_$*.log >&2; exit 1; }; \
	else echo "run sus_$*"; \
	  $(MESH) -q -p $(call kv,p,sus_$*) --random $(call kv,bodies,sus_$*) --region $(call sus_mesh,sus_$*) \
	    --seed $(call kv,seed,sus_$*) --min-gap $(MIN_GAP) | \
	    $(STEP) --threads $(THREADS) $(call sus_step,sus_$*) -o $@ - 2> $(OUT)/log/sus_$*.log \
	    || { cat $(OUT)/log/sus_$*.log >&2; exit 1; }; \
	fi; times > $(OUT)/log/sus_$*.times; $(AWK) 'NR == 2 { print cpu($$1) + cpu($$2) } \
	  function cpu(s,  m) { m = s; sub(/m.*/, "", m); sub(/^[0-9]*m/, "", s); sub(/s$$/, "", s); return 60 * m + s }' \
	  $(OUT)/log/sus_$*.times > $(OUT)/log/sus_$*.cpu

# shcap-lag's line per body, the first period skipped.
$(OUT)/lag/%.tsv: $(OUT)/mom/%.h5
	@mkdir -p $(@D)
	@$(LAG) -q --skip-periods 1 $< > $@.tmp
	@mv $@.tmp $@

tables: $(RESULTS)/cases.tsv $(RESULTS)/bodies.tsv $(RESULTS)/failed.tsv
$(RESULTS)/failed.tsv: FORCE
	$(call failures,$(CASES),$@)
$(RESULTS)/bodies.tsv: $(RESULTS)/cases.tsv ;
$(RESULTS)/cases.tsv: $(wildcard $(CASES:%=$(OUT)/lag/%.tsv)) $(HERE)/analyse.sh \
  $(HERE)/susp.awk $(SINGLE)
	@sh $(HERE)/analyse.sh $(OUT) $(RESULTS) $(SINGLE) $(CASES)
	@echo "wrote $(RESULTS)/cases.tsv $(RESULTS)/bodies.tsv"

FIGS = $(addprefix $(RESULTS)/,lift-height.png spread-time.png stress-time.png)
figures: $(FIGS)
$(RESULTS)/lift-height.png: $(RESULTS)/bodies.tsv $(HERE)/lift.gp | check-gnuplot
	@$(GNUPLOT) -e "tsv='$<'; single='$(SINGLE)'; out='$@'; style='$(GPDIR)/shcap.gp'" $(HERE)/lift.gp
	@echo "wrote $@"
$(RESULTS)/stress-time.png: $(RESULTS)/spread-time.png ;
$(RESULTS)/spread-time.png: $(RESULTS)/cases.tsv $(HERE)/series.gp | check-gnuplot
	@$(GNUPLOT) -e "out='$(RESULTS)/spread-time.png'; dir='$(RESULTS)/series'; cases='$(shell for c in $(CASES); do [ -f $(RESULTS)/series/$$c.tsv ] && printf '%s ' $$c; done)'; \
	  out1='$(RESULTS)/spread-time.png'; out2='$(RESULTS)/stress-time.png'; style='$(GPDIR)/shcap.gp'" $(HERE)/series.gp
	@echo "wrote $(RESULTS)/spread-time.png $(RESULTS)/stress-time.png"

report: tables figures $(RESULTS)/REPORT.md
$(RESULTS)/REPORT.md: $(RESULTS)/cases.tsv $(RESULTS)/bodies.tsv $(RESULTS)/failed.tsv $(HERE)/report.sh
	@sh $(HERE)/report.sh $(RESULTS) "p = $(P), tol $(TOL), imex4, --estimate, Ca = $(CA), Ω = $(OM)" > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

clean:
	rm -rf $(RESULTS)/*.tmp
distclean:
	rm -rf $(OUT)
FORCE:
