# The hovering height (issue 21), with shcap.  GNU make.
#
#   make -j2        the quick set below (p = 8), then the table, figure and REPORT.md
#   make runs       only the runs;  make report  only the table, figure and report
#   make P=12       the same cases at p = 12 (into out/ beside the p = 8 ones)
#
# A capsule denser than its fluid in the paper's shear, gravity towards the wall
# (shcap-step --gravity 0,-B,0), is lifted by the wall and settles: where the two
# balance it hovers.  A case is
#
#   sd_caCA_omOM_hH_gB_pP     Ca, Omega (0: steady shear), initial height H, Bond
#                             number B, degree p
#
# run for 4 periods at Omega = 5/3 (the first skipped) or to t = 16 in steady shear
# (t < 4 skipped), tol 1e-4, imex4, with --estimate (ESTIMATE=1) for the error bars.
# The mean wall-normal velocity over the window, against the mean height, gives two
# routes to the hovering height h*:
#   1. with gravity: where the mean velocity of the B > 0 runs changes sign;
#   2. without: where the lift U_lat(h) of the B = 0 runs equals the settling speed of
#      a rigid sphere near the wall, (2/9) (B/Ca) / beta(h), beta Brenner's (1961)
#      wall factor (analyse.awk), the balance the issue proposes.
# Runs go to out/run/NAME.h5 (not in git); the table, figure and report to results/.

HERE := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
include $(HERE)/../study.mk

RESULTS ?= results
P       ?= 8
TOL     ?= 1e-4
ESTIMATE ?= 1
OM      = 1.6667
# the starting heights: 1.25 too for the central scene (Ca 0.15, Omega 5/3)
HS      ?= 1.5 2 3
HS0     ?= 1.25 $(HS)
# steady shear lifts harder: its balance lies further out
HSS     ?= $(HS) 4 6
# Ca 0.15 in oscillating and steady shear; Ca 0.3 in oscillating shear at B/Ca = 0.067,
# as Ca 0.15's B = 0.01, to see whether h* depends on B/Ca alone
G15     ?= 0 0.005 0.01 0.02
G30     ?= 0 0.02
CASES   = $(foreach h,$(HS0),$(foreach g,$(G15),sd_ca0.15_om$(OM)_h$(h)_g$(g)_p$(P))) \
          $(foreach h,$(HSS),$(foreach g,$(G15),sd_ca0.15_om0_h$(h)_g$(g)_p$(P))) \
          $(foreach h,$(HS),$(foreach g,$(G30),sd_ca0.3_om$(OM)_h$(h)_g$(g)_p$(P)))
# Does it get there?  Long runs (NLONG periods) of the central scene at B = 0.02 from
# below and from above the hovering height, their h(t) in the figure; one more from
# nearer above, for longer.
NLONG   ?= 20
LONG    = $(foreach h,1.25 3,sd_ca0.15_om$(OM)_h$(h)_g0.02_p$(P)_n$(NLONG)) \
          sd_ca0.15_om$(OM)_h2_g0.02_p$(P)_n30

comma  := ,
sd_step = --ca $(call kv,ca,$(1)) \
  $(if $(filter 0,$(call kv,om,$(1))),--t-end 16,--omega $(call kv,om,$(1)) \
  --periods $(or $(call kv,n,$(1)),4)) \
  --tol $(TOL) --method imex4 $(if $(filter-out 0,$(call kv,g,$(1))),--gravity 0$(comma)-$(call kv,g,$(1))$(comma)0) \
  $(if $(filter 1,$(ESTIMATE)),--estimate)

.PHONY: all runs long report tables figures clean distclean list FORCE
all:
	@$(MAKE) --no-print-directory -k runs || echo "some runs did not finish: see $(RESULTS)/failed.tsv" >&2
	@$(MAKE) --no-print-directory report
runs: $(CASES:%=$(OUT)/row/%.tsv) long
long: $(LONG:%=$(OUT)/tsv/%.tsv)
list:
	@for c in $(CASES) $(LONG); do echo $$c; done
SLURM_TARGETS = $(CASES:%=$(OUT)/row/%.tsv) $(LONG:%=$(OUT)/tsv/%.tsv)

# (More specific than study.mk's $(OUT)/run/%.h5, so GNU make takes it.)
$(OUT)/run/sd_%.h5: | $(TOOLS)
	@mkdir -p $(@D) $(OUT)/log
	@if [ -f $@.partial ]; then echo "resume sd_$*"; \
	  $(STEP) --resume --threads $(THREADS) $(call sd_step,$*) -o $@ < /dev/null 2>> $(OUT)/log/sd_$*.log \
	    || { cat $(OUT)/log/sd_$*.log >&2; exit 1; }; \
	else echo "run sd_$*"; \
	  $(MESH) -q -p $(call kv,p,$*) --height $(call kv,h,$*) | \
	    $(STEP) --threads $(THREADS) $(call sd_step,$*) -o $@ - 2> $(OUT)/log/sd_$*.log \
	    || { cat $(OUT)/log/sd_$*.log >&2; exit 1; }; \
	fi

# One line per case: its parameters and the window's means (row.awk), and the run's time.
$(OUT)/row/%.tsv: $(OUT)/mom/%.h5 $(HERE)/row.awk
	@mkdir -p $(@D)
	@$(AWK) -F'\t' -v name=$* -v secs=$$($(H5ATTRS) $(OUT)/run/$*.h5 /run | \
	  $(AWK) -F'\t' '$$1 == "wall_seconds" { print $$2 }') -f $(HERE)/row.awk $(OUT)/tsv/$*.tsv > $@.tmp
	@mv $@.tmp $@

tables: $(RESULTS)/hover.tsv $(RESULTS)/balance.tsv $(RESULTS)/failed.tsv
$(RESULTS)/failed.tsv: FORCE
	$(call failures,$(CASES),$@)
$(RESULTS)/hover.tsv: $(wildcard $(CASES:%=$(OUT)/row/%.tsv))
	@mkdir -p $(@D)
	@{ printf 'case\tca\tomega\th0\tB\th_mean\tu_mean\tu_err\th_err\tsettle_rigid\twall_seconds\n'; \
	  cat $^ /dev/null | sort -t'	' -k2,2g -k3,3gr -k5,5g -k4,4g; } > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"
$(RESULTS)/balance.tsv: $(RESULTS)/hover.tsv $(HERE)/analyse.awk
	@$(AWK) -F'\t' -f $(HERE)/analyse.awk $< > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

figures: $(RESULTS)/hover.png
$(RESULTS)/hover.png: $(RESULTS)/hover.tsv $(RESULTS)/balance.tsv $(HERE)/hover.gp \
  $(wildcard $(LONG:%=$(OUT)/tsv/%.tsv)) | check-gnuplot
	@$(GNUPLOT) -e "tsv='$<'; bal='$(RESULTS)/balance.tsv'; out='$@'; style='$(GPDIR)/shcap.gp'; \
	  long='$(wildcard $(LONG:%=$(OUT)/tsv/%.tsv))'" $(HERE)/hover.gp
	@echo "wrote $@"

report: tables figures

clean:
	rm -rf $(OUT)/row
distclean:
	rm -rf $(OUT)
FORCE:
