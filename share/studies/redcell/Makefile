# Bending and the red cell (issue 12), with shcap.  GNU make.
#
#   make            every run below, then the tables, figures and export of results/
#   make -j2 ...    two runs at a time, one thread each (THREADS=1)
#   make wrinkle    only the near-wall wrinkling case with bending
#   make redcell    only the red cell and the spheres it is compared with
#
# Two questions, two sets of cases (names say what a run holds, as in ../study.mk):
#
#   wr_caCA_pP_u3_kbKB_teT   the near-wall case of doc/VALIDATION.md where the bending-free
#       membrane wrinkles (Omega = 5/3, H = 1.2, Ca = 0.005 and 0.01), now with KB =
#       0.01: does it converge in p?  Fine degree 3p (shcap-mesh -u 3: the bending load
#       converges in it), quadrature on the fine degree (--quad-tol 0, as doc/VALIDATION.md's
#       bending-free runs), imex4, tol 1e-5, outputs every 0.1 so that t = 1 (the
#       time of doc/VALIDATION.md) is one; one period (te3.8) at p = 8 and 12, t = 1 at p = 16.
#   rbc_caCA_lamL_pP_nN      the Evans-Fung red cell (stress-free biconcave reference,
#       lying flat on the wall) with KB = 0.01, Skalak C = 1, in the paper's shear
#       (Omega = 5/3, H = 2), against sph_caCA_lamL_pP_nN, the sphere with the same
#       membrane (lambda = 1 and 5); p = 12 and 16, tol 1e-4 (the paper study's quick
#       set), N = 3 periods, the first skipped by shcap-lag. The red cell's dense operator
#       is measured once for each p and lambda (out/op/rbc_lamL_pP.h5, shcap-step
#       --operator) and read by the runs of every Ca.
#
# Runs go to out/run/NAME.h5 (not in git); the small results to results/.

HERE := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
# the goals besides all, results and figures that make figures: gnuplot is looked for
# before their runs (study.mk)
FIGURE_GOALS = wrinkle redcell
include $(HERE)/../study.mk

EXPORT   = $(SHCAP_BIN)/shcap-export
RESULTS ?= results
OM       = 1.6667
KB       = 0.01
LAW      = --law skalak --skalak-c 1

WR_CA   ?= 0.005 0.01
WR_P    ?= 8 12 16
WR_TE   ?= 3.8
WRINKLE  = $(foreach a,$(WR_CA),$(foreach p,$(WR_P),wr_ca$(a)_p$(p)_u3_kb$(KB)_te$(WR_TE)))

RBC_CA  ?= 0.05 0.15 0.6
# p = 12 and 16: the red cell's bending load leaks volume through the quadrature of the
# single layer, 20 times less at 16 than at 12 (REPORT.md); the figures show p = 16.
RBC_PS  ?= 12 16
RBC_P   ?= $(lastword $(RBC_PS))
NPER    ?= 3
SKIP    ?= 1
TOL_RBC ?= 1e-4
RBC      = $(foreach p,$(RBC_PS),$(foreach a,$(RBC_CA),rbc_ca$(a)_lam5_p$(p)_n$(NPER)))
SPHERES  = $(foreach p,$(RBC_PS),$(foreach a,$(RBC_CA),$(foreach l,1 5,sph_ca$(a)_lam$(l)_p$(p)_n$(NPER))))
CASES    = $(WRINKLE) $(RBC) $(SPHERES)

.PHONY: all wrinkle redcell runs tables figures export clean distclean list FORCE
all:
	@$(MAKE) --no-print-directory -k runs || echo "some runs did not finish: see $(RESULTS)/failed.tsv" >&2
	@$(MAKE) --no-print-directory tables figures export
runs: $(WRINKLE:%=$(OUT)/mom/%.h5) $(RBC:%=$(OUT)/lag/%.tsv) $(SPHERES:%=$(OUT)/lag/%.tsv)
# (The tables read whichever runs exist, so they are made after the runs.)
wrinkle:
	@$(MAKE) --no-print-directory -k $(WRINKLE:%=$(OUT)/mom/%.h5)
	@$(MAKE) --no-print-directory $(RESULTS)/wrinkle.tsv $(RESULTS)/wrinkle-dhat.png
redcell:
	@$(MAKE) --no-print-directory -k $(RBC:%=$(OUT)/lag/%.tsv) $(SPHERES:%=$(OUT)/lag/%.tsv)
	@$(MAKE) --no-print-directory $(RESULTS)/redcell.tsv $(RESULTS)/profile-rbc.png \
	  $(RESULTS)/dhat-rbc.png export
list:
	@for c in $(CASES); do echo $$c; done

# $(call run,NAME,MESH OPTIONS,STEP OPTIONS): one run, as study.mk does it (a partial
# file left by an interruption is resumed; one left by an instability is not re-run).
define run
@mkdir -p $(OUT)/run $(OUT)/log
@if [ -f $(OUT)/run/$(1).h5.partial ]; then \
  st=$$($(H5ATTRS) $(OUT)/run/$(1).h5.partial /run | $(AWK) -F'\t' '$$1 == "status" { print $$2 }'); \
  case "$$st" in "numerical instability"*) echo "$(1): stopped before, $$st" >&2; exit 1;; esac; \
  echo "resume $(1)"; \
  $(STEP) --resume --threads $(THREADS) $(3) -o $(OUT)/run/$(1).h5 < /dev/null 2>> $(OUT)/log/$(1).log \
    || { cat $(OUT)/log/$(1).log >&2; exit 1; }; \
else \
  echo "run $(1)"; \
  $(MESH) -q $(2) | $(STEP) --threads $(THREADS) $(3) -o $(OUT)/run/$(1).h5 - 2> $(OUT)/log/$(1).log \
    || { cat $(OUT)/log/$(1).log >&2; exit 1; }; \
fi
endef

# (More specific than study.mk's $(OUT)/run/%.h5, so GNU make takes these.)
$(OUT)/run/wr_%.h5: | $(TOOLS)
	$(call run,wr_$*,-p $(call kv,p,$*) -u 3 --height 1.2,--ca $(call kv,ca,$*) --omega $(OM) \
	  --t-end $(call kv,te,$*) --dt-out 0.1 --tol 1e-5 --method imex4 --quad-tol 0 --bending $(call kv,kb,$*))
rbc_scene = --ca $(call kv,ca,$(1)) --omega $(OM) --tol $(TOL_RBC) --method imex4 $(LAW) \
  --lambda $(call kv,lam,$(1)) --bending $(KB)
rbc_step = $(call rbc_scene,$(1)) --periods $(call kv,n,$(1))
rbc_mesh = -p $(call kv,p,$(1)) --height 2 --shape rbc --reference initial
# The dense operator of the red cell's reference (shcap-step(1), --operator): measured
# once for each p and lambda, by a run of one step, and read by each Ca's run (scaled to
# its Ca), which then starts at once instead of spending a third of a period's time on it.
rbc_op = $(OUT)/op/rbc_lam$(call kv,lam,$(1))_p$(call kv,p,$(1)).h5
$(OUT)/op/rbc_%.h5: | $(TOOLS)
	@mkdir -p $(@D) $(OUT)/log
	@echo "operator rbc_$*"
	@$(MESH) -q $(call rbc_mesh,$*) | $(STEP) -q --threads $(THREADS) --t-end 1e-3 \
	  $(call rbc_scene,ca0.15_$*) --operator $@ -o $(@D)/rbc_$*.run.h5 - \
	  2> $(OUT)/log/op-rbc_$*.log || { cat $(OUT)/log/op-rbc_$*.log >&2; exit 1; }
	@rm -f $(@D)/rbc_$*.run.h5
$(foreach c,$(RBC),$(eval $(OUT)/run/$(c).h5: | $(call rbc_op,$(c))))
$(OUT)/run/rbc_%.h5: | $(TOOLS)
	$(call run,rbc_$*,$(call rbc_mesh,$*),$(call rbc_step,$*) --operator $(call rbc_op,$*))
$(OUT)/run/sph_%.h5: | $(TOOLS)
	$(call run,sph_$*,-p $(call kv,p,$*) --height 2,$(call rbc_step,$*))

# One line per red-cell or sphere run: its name, the shcap-lag line, the /run record and
# the drifts of volume and area over the run (from the moments table).
$(OUT)/lag/%.tsv: $(OUT)/mom/%.h5
	@mkdir -p $(@D)
	@{ printf '%s\t' $*; $(LAG) -q --skip-periods $(SKIP) --no-header $< | tr -d '\n'; \
	  $(H5ATTRS) $(OUT)/run/$*.h5 /run | $(AWK) -F'\t' '{ v[$$1] = $$2 } \
	    END { printf "\t%s\t%s\t%s\t%s\t%s", v["wall_seconds"], v["steps"], v["rhs_evals"], \
	          v["operator_evals"], v["operator_seconds"] }'; \
	  $(AWK) -F'\t' 'NR == 2 { v0 = $$3; a0 = $$4 } NR > 1 { v = $$3; a = $$4 } \
	    END { printf "\t%.3g\t%.3g\n", v / v0 - 1, a / a0 - 1 }' $(OUT)/tsv/$*.tsv; } > $@.tmp
	@mv $@.tmp $@

TABLES = $(RESULTS)/redcell.tsv $(RESULTS)/wrinkle.tsv $(RESULTS)/failed.tsv
tables: $(TABLES)

$(RESULTS)/failed.tsv: FORCE
	$(call failures,$(CASES),$@)

$(RESULTS)/redcell.tsv: $(wildcard $(RBC:%=$(OUT)/lag/%.tsv) $(SPHERES:%=$(OUT)/lag/%.tsv))
	@mkdir -p $(@D)
	@{ printf 'case\tca\tomega\theight\td_hat_peak\tphase_lag\tu_lat_mean\tdN_mean\tperiods_used\twall_seconds\tsteps\trhs_evals\toperator_evals\toperator_seconds\tvolume_drift\tarea_drift\n'; \
	  cat $^ /dev/null; } > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

# The wrinkling runs: volume drift at t = 1 and at the end, D_hat at t = 0.5, 0.8, 1 and
# its largest, the energy of the top degrees at t = 0.8 (spectrum.sh), the /run record.
$(RESULTS)/wrinkle.tsv: $(wildcard $(WRINKLE:%=$(OUT)/mom/%.h5)) $(HERE)/wrinkle.sh $(HERE)/spectrum.sh
	@mkdir -p $(@D)
	@sh $(HERE)/wrinkle.sh $(OUT) $(WRINKLE) > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

# D_hat(t) of the wrinkling runs against p, for each Ca.
$(RESULTS)/wrinkle-dhat.png: $(HERE)/wrinkle-dhat.gp $(wildcard $(WRINKLE:%=$(OUT)/mom/%.h5)) | check-gnuplot
	@mkdir -p $(@D)
	@$(GNUPLOT) -e "dir='$(OUT)/tsv'; out='$@'; style='$(GPDIR)/shcap.gp'" $<
	@echo "wrote $@"

# The red cell's section with the shear plane at the start and the quarter periods of
# its last period (section.sh: shcap-export --profile cannot follow a cell whose pole is
# on y, see REPORT.md), beside the sphere's; D_hat(t) of both.
LASTP    = $(shell echo "2 * 3.14159265358979 / $(OM)" | bc -l)
prof_t   = 0 $(foreach k,0 1 2 3,$(shell echo "($(NPER) - 1 + $(k) / 4) * $(LASTP)" | bc -l))
$(OUT)/prof/%.tsv: $(OUT)/run/%.h5 $(HERE)/section.sh
	@mkdir -p $(@D)
	@sh $(HERE)/section.sh $(EXPORT) $< "$(prof_t)" > $@.tmp
	@mv $@.tmp $@
FIG_CA   = 0.15
$(RESULTS)/profile-rbc.png: $(OUT)/prof/rbc_ca$(FIG_CA)_lam5_p$(RBC_P)_n$(NPER).tsv | check-gnuplot
	@mkdir -p $(@D)
	@$(GNUPLOT) -c $(GPDIR)/profile.gp $< $@ > /dev/null
	@echo "wrote $@"
$(RESULTS)/dhat-rbc.png: $(HERE)/dhat-rbc.gp $(wildcard $(RBC:%=$(OUT)/mom/%.h5) $(SPHERES:%=$(OUT)/mom/%.h5)) | check-gnuplot
	@mkdir -p $(@D)
	@$(GNUPLOT) -e "dir='$(OUT)/tsv'; out='$@'; style='$(GPDIR)/shcap.gp'; p='$(RBC_P)'; n='$(NPER)'" $<
	@echo "wrote $@"
figures: $(RESULTS)/wrinkle-dhat.png $(RESULTS)/profile-rbc.png $(RESULTS)/dhat-rbc.png

# A small ParaView export of the red cell at Ca = 0.15: its rest shape and its final
# state (states 0 and 40 NPER, the last; shcap-export --every).  git ignores *.h5 and
# *.xmf: the committed copy was added with git add -f.
export: $(RESULTS)/export/rbc-ca$(FIG_CA).xmf
$(RESULTS)/export/rbc-ca$(FIG_CA).xmf: $(OUT)/run/rbc_ca$(FIG_CA)_lam5_p$(RBC_P)_n$(NPER).h5
	@mkdir -p $(@D)
	$(EXPORT) -q --every $$((40 * $(NPER))) -o $@ $<

clean:
	rm -rf $(RESULTS)/*.png $(RESULTS)/*.tsv
distclean: clean
	rm -rf $(OUT)
