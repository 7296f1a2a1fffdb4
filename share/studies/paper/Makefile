# The study of share/paper (Zhu, Rabault & Brandt): a capsule near a wall in oscillating
# shear, Figs 2-14, with shcap.  GNU make.
#
#   make            the full study (p, tol from share/studies/convergence), into results-full/
#   make quick      a reduced study (p = 8, 4 periods, 77 cases), into results-quick/:
#                   measured 7 min with -j2 on the 2-core machine (570 s of solver
#                   time, the error estimate's included)
#   make -j2 ...    two runs at a time, one thread each (THREADS=1)
#   make slurm      a Slurm job array of the runs (SET=quick for the reduced study)
#   make lambda     new physics beyond the paper (which has lambda = 1): the viscosity
#                   ratio lambda = 0.2, 1, 5 at Omega = 5/3, H = 2 over Ca (SET=lambda,
#                   27 runs at p = 8, tol 1e-4, and 12 at p = 12 or tol 1e-5 that measure
#                   their accuracy), into results-lambda/ with LAMBDA.md
#
# Runs go to out/run/NAME.h5, NAME the case's parameters (../study.mk); nothing up to
# date is re-run.  Tables, figures and REPORT.md go to results-$(SET)/.

HERE := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
# the goals besides all, results and figures that make figures: gnuplot is looked for
# before their runs (study.mk)
FIGURE_GOALS = quick lambda
include $(HERE)/../study.mk

SET    ?= full
METHOD ?= imex4
OM53    = 1.6667
# Every run estimates its own discretisation error (shcap-step --estimate, validated in
# share/studies/convergence): the report gives each number its error bar.  A run made
# before, without it, is still up to date (the name does not say): its numbers have none
# until it is removed and run again.  ESTIMATE=0 runs without (the estimate costs 0.2 to
# 0.3 of a run: its companion and the migration drift).
ESTIMATE ?= 1

ifeq ($(SET),lambda)
# The viscosity ratio: the quick study's settings, p = 8 and tol 1e-4 (share/studies/
# convergence, at Ca = 0.15 and lambda = 1: relative errors 1.4e-3 in D_peak, 4e-3 in the
# phase lag, 4e-4 in the mean migration), four periods, the first skipped.  (p = 12 took
# 60 s a run at lambda = 5 on an idle core, 300 s on the shared machine: too slow for 27.)
P      ?= 8
TOL    ?= 1e-4
NPER   ?= 4
SKIP   ?= 1
TE     ?= 15
LAM_S  ?= 0.2 1 5
CA_LAM ?= 0.03 0.05 0.075 0.1 0.15 0.2 0.3 0.6 1.2
# The accuracy at lambda != 1, measured (the convergence study ran at lambda = 1): Ca =
# 0.15 (the convergence study's) and 0.6 (large deformation) again at p = 12, and at
# tol 1e-5 (the integral equation is solved to 0.1 tol, so this also tightens the GMRES
# solves), at every lambda.
LAM_CHECK_P   ?= 12
LAM_CHECK_TOL ?= 1e-5
LAM_CHECK_CA  ?= 0.15 0.6
else ifeq ($(SET),quick)
# p = 8 and tol 1e-4 (share/studies/convergence, at Ca = 0.15): relative errors 1.4e-3
# in D_peak, 4e-3 in the phase lag, 4e-4 in the mean migration; the steps are then set
# by the 40 outputs a period, not by the tolerance.  Four periods, the first skipped.
P      ?= 8
TOL    ?= 1e-4
NPER   ?= 4
SKIP   ?= 1
TE     ?= 15
CA_OM53   ?= 0.03 0.05 0.075 0.1 0.12 0.15 0.2 0.3 0.6 1.2
CA_EXTRA  ?= 0.0375
# At p = 8 the slow shear Omega = 0.5 stretches the capsule so far (D_peak 0.55 at
# Ca = 0.75) that the volume drifts by 0.9 % in 4 periods, and past the solver's 1 %
# bound for Ca >= 0.9: the sweep stops at 0.75, which still brackets Ca_opt.
CA_OM05   ?= 0.1 0.2 0.3 0.45 0.6 0.75
CA_OM3    ?= 0.03 0.05 0.075 0.1 0.15 0.2 0.3 0.6
OM_SWEEP  ?= 0 0.5 1 1.6667 2 3 3.3333 5
H_WALL    ?= 1.5 2 2.5 3 4 inf
else
# The full study: p = 12, tol 1e-5 (share/studies/convergence: relative errors 1.6e-4
# in D_peak, 6e-4 in the phase lag, 5e-4 in the mean migration, below what a plot
# resolves); six periods, two skipped.  116 runs with --estimate: 63 min with -j2 on the
# 2-core machine while it was shared with other work (7 400 s of solver time).
P      ?= 12
TOL    ?= 1e-5
NPER   ?= 6
SKIP   ?= 2
TE     ?= 20
CA_OM53   ?= 0.01 0.02 0.03 0.05 0.075 0.1 0.12 0.15 0.2 0.3 0.45 0.6 0.9 1.2
CA_EXTRA  ?= 0.0375
# p = 12 keeps the volume drift of Omega = 0.5 at Ca = 0.9 to 0.3 % in 4 periods.
CA_OM05   ?= 0.05 0.1 0.15 0.2 0.3 0.45 0.6 0.75 0.9 1.2
CA_OM3    ?= 0.02 0.03 0.05 0.075 0.1 0.12 0.15 0.2 0.3 0.6 1.2
OM_SWEEP  ?= 0 0.25 0.5 1 1.3333 1.6667 2 2.5 3 3.3333 4 5
H_WALL    ?= 1.25 1.5 2 2.5 3 4 6 inf
endif
RESULTS ?= results-$(SET)
H3       = 1.5 2 3
OM_WALL  = 1 1.6667 2 3.3333

# $(call c,CA,OMEGA,H[,LAMBDA]): a case of this set.
c = $(call case,$(1),$(2),$(3),$(P),$(TOL),$(METHOD),$(NPER),$(TE),$(4))

CASES_CA  = $(foreach h,$(H3),$(foreach a,$(CA_OM53),$(call c,$(a),$(OM53),$(h)))) \
            $(foreach a,$(CA_EXTRA),$(call c,$(a),$(OM53),2))
CASES_OMC = $(foreach a,$(CA_OM05),$(call c,$(a),0.5,2)) $(foreach a,$(CA_OM3),$(call c,$(a),3,2))
CASES_OM  = $(foreach h,$(H3),$(foreach w,$(OM_SWEEP),$(call c,0.3,$(w),$(h))))
CASES_H   = $(foreach w,$(OM_WALL),$(foreach h,$(H_WALL),$(call c,0.3,$(w),$(h))))
# Time series of Figs 2-4, 6 and 11: label = case.
SERIES    = ca0.15_om1_h2 ca0.3_om1_h2 ca0.3_om2_h2 \
            ca0.0375_om1.6667_h2 ca0.15_om1.6667_h2 ca0.6_om1.6667_h2 \
            ca0.075_om1.6667_h2 ca0.12_om1.6667_h2 ca0.03_om1.6667_h2
series_case = $(call c,$(call kv,ca,$(1)),$(call kv,om,$(1)),$(call kv,h,$(1)))
CASES_TS  = $(foreach s,$(SERIES),$(call series_case,$(s)))
ifeq ($(SET),lambda)
CASES_LAM = $(foreach l,$(LAM_S),$(foreach a,$(CA_LAM),$(call c,$(a),$(OM53),2,$(l))))
CASES_LAM_CHECK = \
  $(foreach l,$(LAM_S),$(foreach a,$(LAM_CHECK_CA),$(call case,$(a),$(OM53),2,$(P),$(LAM_CHECK_TOL),$(METHOD),$(NPER),$(TE),$(l)))) \
  $(foreach l,$(LAM_S),$(foreach a,$(LAM_CHECK_CA),$(call case,$(a),$(OM53),2,$(LAM_CHECK_P),$(TOL),$(METHOD),$(NPER),$(TE),$(l))))
CASES     = $(CASES_LAM) $(CASES_LAM_CHECK)
else
CASES     = $(sort $(CASES_CA) $(CASES_OMC) $(CASES_OM) $(CASES_H) $(CASES_TS))
endif

RUNS      = $(CASES:%=$(OUT)/run/%.h5)
LAGDIR    = $(OUT)/lag-skip$(SKIP)
LAGS      = $(CASES:%=$(LAGDIR)/%.tsv)
ifeq ($(SET),lambda)
TABLES    = $(addprefix $(RESULTS)/,lambda.tsv failed.tsv)
FIGS      = $(addprefix $(RESULTS)/,lambda-dpeak-ca.png lambda-lag-ca.png lambda-ulat-ca.png \
            lambda-dn-ca.png)
REPORT_MD = $(RESULTS)/LAMBDA.md
else
TABLES    = $(addprefix $(RESULTS)/,cases.tsv by-omega.tsv by-height.tsv series.tsv ca-opt.tsv \
            summary.tsv failed.tsv)
FIGS      = $(addprefix $(RESULTS)/,fig02-trajectories.png fig03-migration-time.png \
            fig04-velocities.png fig05-ulat-ca.png fig06-ulat-dn-time.png \
            fig07-ulat-dn-ca.png fig08-ulat-omega.png fig09-ulat-ca-omega.png \
            fig10-ulat-dn-ca-omega.png fig11-dhat-time.png fig12-dpeak-ca.png \
            fig13-dpeak-omega-wall.png fig14-lag-ca.png)
REPORT_MD = $(RESULTS)/REPORT.md
endif
SLURM_TARGETS = $(LAGS)
SLURM_VARS    = SET=$(SET)
SLURM_DIR     = $(OUT)/slurm-$(SET)

.PHONY: all results quick lambda runs lags tables figures report clean distclean list FORCE
# Every case (going on past failures), then what can be made from the cases that
# finished; the report lists those that did not (results-$(SET)/failed.tsv).
all:
	@$(MAKE) --no-print-directory -k lags || echo "some runs did not finish: see $(RESULTS)/failed.tsv" >&2
	@$(MAKE) --no-print-directory results
results: tables figures report

quick:
	@$(MAKE) --no-print-directory SET=quick all
lambda:
	@$(MAKE) --no-print-directory SET=lambda all

runs: $(RUNS)
lags: $(LAGS)
tables: $(TABLES)
figures: $(FIGS)
report: $(REPORT_MD)
list:
	@for c in $(CASES); do echo $$c; done

# One line per case: its name, the shcap-lag line's results, how the run went (the
# integral equation's solves and GMRES iterations: 0 at lambda = 1), and last the four
# estimated errors of the results (shcap-lag puts them after periods_used; here they go
# at the end so that no column moves), nan for a run without an estimate.
$(LAGDIR)/%.tsv: $(OUT)/mom/%.h5
	@mkdir -p $(@D)
	@lag=$$($(LAG) -q --skip-periods $(SKIP) --no-header $<) || exit 1; \
	  $(H5ATTRS) $(OUT)/run/$*.h5 /run | $(AWK) -F'\t' -v name=$* -v lag="$$lag" '{ v[$$1] = $$2 } \
	  END { n = split(lag, l, "\t"); printf "%s", name; for (i = 1; i <= 8; i++) printf "\t%s", l[i]; \
	    printf "\t%s\t%s\t%s\t%s\t%d\t%d\t%d", v["wall_seconds"], v["steps"], v["rhs_evals"], v["volume_drift"], \
	      v["solves"], v["iterations"], v["iterations_max"]; \
	    for (i = 9; i <= 12; i++) printf "\t%s", (n >= 12 ? l[i] : "nan"); printf "\n" }' > $@.tmp
	@mv $@.tmp $@

# cases.tsv: every case of the set (the errors last); series.tsv: the time series of the figures.
$(RESULTS)/failed.tsv: FORCE
	$(call failures,$(CASES),$@)

$(RESULTS)/cases.tsv: $(wildcard $(LAGS))
	@mkdir -p $(@D)
	@{ printf 'case\tca\tomega\theight\twall\tp\ttol\tmethod\td_hat_peak\tphase_lag\tu_lat_mean\tdN_mean\tperiods_used\twall_seconds\tsteps\trhs_evals\tvolume_drift\td_hat_peak_err\tphase_lag_err\tu_lat_mean_err\tdN_mean_err\n'; \
	  cat $(wildcard $(LAGS)) /dev/null | $(AWK) -F'\t' -v OFS='\t' '{ w = ($$1 ~ /_hinf_/) ? 0 : 1; \
	    h = w ? $$4 : "inf"; print $$1, $$2, $$3, h, w, "$(P)", "$(TOL)", "$(METHOD)", \
	    $$5, $$6, $$7, $$8, $$9, $$10, $$11, $$12, $$13, $$17, $$18, $$19, $$20 }' | sort -t "$$(printf '\t')" -k3,3g -k4,4g -k2,2g; } > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

# cases.tsv sorted so that a curve over Omega (Ca and H fixed) or over the height (Ca and
# Omega fixed; unbounded first) is one run of consecutive lines, for gnuplot.
TAB := $(shell printf '\t')
$(RESULTS)/by-omega.tsv: $(RESULTS)/cases.tsv
	@{ head -n 1 $<; tail -n +2 $< | sort -t '$(TAB)' -k2,2g -k4,4g -k3,3g; } > $@.tmp
	@mv $@.tmp $@
$(RESULTS)/by-height.tsv: $(RESULTS)/cases.tsv
	@{ head -n 1 $<; tail -n +2 $< | sort -t '$(TAB)' -k2,2g -k3,3g -k5,5g -k4,4gr; } > $@.tmp
	@mv $@.tmp $@

$(RESULTS)/series.tsv: $(wildcard $(CASES_TS:%=$(OUT)/mom/%.h5)) $(HERE)/series.awk
	@mkdir -p $(@D)
	@for s in $(SERIES); do \
	  c=$$(echo $$s | sed 's/$$/_p$(P)_tol$(TOL)_m$(METHOD)_n$(NPER)/'); \
	  [ -f $(OUT)/tsv/$$c.tsv ] || continue; \
	  $(AWK) -v label=$$s -v skip=$(SKIP) -f $(HERE)/series.awk $(OUT)/tsv/$$c.tsv; \
	done > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

# lambda.tsv: the lambda set, a line per case with its lambda (the name's lam key, 1
# without it), sorted by p, tol, lambda and Ca.
$(RESULTS)/lambda.tsv: $(wildcard $(LAGS))
	@mkdir -p $(@D)
	@{ printf 'case\tlambda\tca\tomega\theight\tp\ttol\tmethod\td_hat_peak\tphase_lag\tu_lat_mean\tdN_mean\tperiods_used\twall_seconds\tsteps\trhs_evals\tvolume_drift\tsolves\titerations\titerations_max\td_hat_peak_err\tphase_lag_err\tu_lat_mean_err\tdN_mean_err\n'; \
	  cat $(wildcard $(LAGS)) /dev/null | $(AWK) -F'\t' -v OFS='\t' '{ l = 1; p = ""; tol = ""; m = ""; \
	    nw = split($$1, w, "_"); for (i = 1; i <= nw; i++) { \
	      if (w[i] ~ /^lam/) l = substr(w[i], 4); else if (w[i] ~ /^tol/) tol = substr(w[i], 4); \
	      else if (w[i] ~ /^p/) p = substr(w[i], 2); else if (w[i] ~ /^m/) m = substr(w[i], 2) } \
	    print $$1, l, $$2, $$3, $$4, p, tol, m, $$5, $$6, $$7, $$8, $$9, $$10, $$11, $$12, $$13, $$14, $$15, $$16, $$17, $$18, $$19, $$20 }' | \
	  sort -t "$$(printf '\t')" -k6,6g -k7,7g -k2,2g -k3,3g; } > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

$(RESULTS)/LAMBDA.md: $(TABLES) $(HERE)/lambda-report.sh
	@sh $(HERE)/lambda-report.sh $(RESULTS) $(P) $(TOL) $(METHOD) $(NPER) $(SKIP) $(LAM_CHECK_P) $(LAM_CHECK_TOL) > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

$(RESULTS)/ca-opt.tsv: $(RESULTS)/cases.tsv $(HERE)/analyse.awk
	@$(AWK) -v what=caopt -f $(HERE)/analyse.awk $< > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

$(RESULTS)/summary.tsv: $(RESULTS)/cases.tsv $(HERE)/analyse.awk
	@$(AWK) -v what=summary -f $(HERE)/analyse.awk $< > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

$(RESULTS)/%.png: $(GPDIR)/paper/%.gp $(GPDIR)/shcap.gp $(TABLES) | check-gnuplot
	@$(GNUPLOT) -e "dir='$(RESULTS)'; out='$@'; style='$(GPDIR)/shcap.gp'; p='$(P)'; tol='$(TOL)'; lams='$(LAM_S)'" $<
	@echo "wrote $@"

$(RESULTS)/REPORT.md: $(TABLES) $(HERE)/report.sh $(HERE)/analyse.awk $(HERE)/compare.sh
	@sh $(HERE)/report.sh $(RESULTS) "$(SET)" "p = $(P), tol = $(TOL), $(METHOD), $(NPER) periods, $(SKIP) skipped" > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

clean:
	rm -rf $(RESULTS)
distclean: clean
	rm -rf $(OUT)
