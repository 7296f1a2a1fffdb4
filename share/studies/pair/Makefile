# Two capsules passing each other (issue 22), with shcap.  GNU make.
#
#   make -j2         the quick set below (p = 8), then the tables, figures and REPORT.md
#   make runs        only the runs;  make report  only the tables, figures and report
#   make SET=full    the full set (p = 12, more Ca, offsets and amplitudes; a cluster's)
#   make slurm       a Slurm array of the runs of SET (../README.md, "On a cluster")
#
# Two identical neo-Hookean capsules (lambda = 1) in the shear plane z = 0, body 1 the
# lower one on the right, body 2 the upper one on the left, about the mid-height H (inf:
# --no-wall, the pair about y = 5):
#
#     body 1 at ( X/2, H - DY/2, 0),   body 2 at (-X/2, H + DY/2, 0)
#
# so the relative position r = x_c(2) - x_c(1) starts at (-X, DY, 0) and the shear
# carries body 2 over body 1.  A case is
#
#     duo_caCA_omOM_hH_dyDY_xX_pP[_nN][_tolE][_vdV][_stS][_lamL]   a pair (stS: inflated by S)
#     one_caCA_omOM_hH_pP_(teT|nN)[_tolE][_vdV][_lamL]        one capsule alone at height H, the
#                                                  wall's own lift without the pair
#
# 1. Steady shear (om0): the pass, run to t = 2X/DY + 4 (X = 5), long enough for r_x to
#    reach +X; pair.awk takes the offset r_y where r_x = +X, the mirror image of the
#    start, where two rigid spheres have exactly their initial offset again (fore-aft
#    symmetry of Stokes flow), and each body's wall-normal displacement there, less that
#    of a capsule alone from the same height over the same time (the one_ runs).
# 2. Oscillating shear (the paper's cos(Omega t), strain amplitude 1/Omega; X = 3): the
#    pair's net relative displacement per period over the periods after the first
#    (shcap-lag's pair_drift, with its error bar from the ends of the window), and near
#    the wall the same less the lone capsules' drift.  Near-rigid capsules (Ca 0.02) must
#    come back (Stokes reversibility: the configuration is a function of the strain).
# Every run has --estimate (ESTIMATE=1): the error bars.  Runs go to out/run/NAME.h5
# (not in git); the tables, figures and REPORT.md to results-$(SET)/.
#
# A viscosity ratio is one more axis: LAMS (default 1) adds _lamL to the names off 1 and
# --lambda L to the runs; shcap-step refuses several bodies at lambda != 1 for now, so
# the quick and full sets leave it at 1.

HERE := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
include $(HERE)/../study.mk

SET      ?= quick
ESTIMATE ?= 1
TOL      ?= 1e-4
LAMS     ?= 1
# The pass: initial streamwise separation X (steady), X_OSC (oscillating).
X        ?= 5
X_OSC    ?= 3
ifeq ($(SET),full)
P        ?= 12
TOL      := 1e-5
CAS      ?= 0.02 0.05 0.1 0.15 0.2 0.3 0.6
DYS      ?= 0.25 0.5 0.75 1 1.5
HS       ?= inf 1.5 2 3 4
CAS_OSC  ?= 0.02 0.05 0.15 0.3
OMS      ?= 1.6667 1 0.6667 0.5 0.3333 0.25 0.1667
HS_OSC   ?= inf 2 3
DYS_OSC  ?= 0.5 1 1.5
NPER     ?= 4
# the degree check: the same cases again at p = 16
P_CHECK  ?= 16
CHECKS   ?= duo_ca0.15_om0_hinf_dy0.5_x5_p12 duo_ca0.15_om0_h2_dy0.5_x5_p12 duo_ca0.15_om0.3333_hinf_dy1.5_x3_p12_n4
LONGER   ?=
else
P        ?= 8
CAS      ?= 0.02 0.05 0.15 0.3
DYS      ?= 0.5 1.5
HS       ?= inf 2
CAS_OSC  ?= 0.05 0.15
# At p = 8 the stiffer pairs (Ca 0.02 and 0.05) lose 1 % of their volume as they
# collide, and shcap-step's default bound stops them: at a tighter --tol (1e-5) and
# --quad-tol (1e-7) alike (measured: 0.84 % against 0.93 % at t = 6, Ca 0.05, offset
# 1.5), so it is the resolution of p = 8 near the closest approach, not the stepping or
# the pair quadrature.  These Ca run with the bound at VD (the name's key vd), and the
# report gives every run's volume drift beside its result.  The near-rigid pairs run
# in steady shear only (at tol 1e-5 they cost three times as much), without their lone
# capsules.
LOOSE    ?= $(RIGID) 0.05
VD       ?= 0.03
NO_ONE   ?= $(RIGID)
# That loss is the compression wrinkling of an unstressed capsule at small Ca in shear
# (a lone capsule at Ca 0.05, H = 2.25, steady shear, loses 3 % by t = 10 at p = 8),
# the instability Lac et al. avoided by prestressing their capsules with an inflation:
# the same pairs inflated by 5 % (shcap-mesh --shape ellipsoid:S,S,S over the unit
# reference sphere; the name's key st) keep their volume (Ca 0.05, offset 1.5: 3.2e-4
# over the pass; the lone capsule 4.0e-4 by t = 10, top degrees 2e-9 against 1e-4).
# Unbounded, as Lac et al.: steady over PRE_CAS, oscillating over PRE_CAS_OSC, PRE_OMS.
PRE      ?= 1.05
PRE_CAS  ?= 0.02 0.05 0.15 0.3
PRE_CAS_OSC ?= 0.02 0.15
PRE_OMS  ?= 0.3333 0.1667
OMS      ?= 1.6667 0.6667 0.3333 0.1667
HS_OSC   ?= inf 2
DYS_OSC  ?= 1.5
NPER     ?= 2
P_CHECK  ?= 12
CHECKS   ?= duo_ca0.15_om0_hinf_dy0.5_x5_p8 duo_ca0.15_om0.3333_hinf_dy1.5_x3_p8_n2 \
            duo_ca0.02_om0_hinf_dy1.5_x5_p8_tol1e-5_st1.05
# Is the drift per period a transient?  A few oscillating pairs over four periods (the
# drift then over the last three).
LONGER   ?= duo_ca0.15_om1.6667_hinf_dy1.5_x3_p8_n4 duo_ca0.15_om0.3333_hinf_dy1.5_x3_p8_n4_st1.05 \
            duo_ca0.02_om0.3333_hinf_dy1.5_x3_p8_n4_tol1e-5_st1.05
endif
RESULTS  ?= results-$(SET)

# The rigid limit, RIGID (Ca = 0.02: D = 25 Ca/12 = 0.04 in steady shear), runs at
# tol 1e-5 (the name's key tol): at 1e-4 its volume drifts past shcap-step's 1 % bound
# within t = 6 during the close pass (measured, steady and oscillating; Ca = 0.005 does
# so at either tolerance at p = 8, within t = 2.7 at 1e-4 and 0.4 % by t = 4 at 1e-5).
# Near-rigid capsules come closer than deformable ones: at offset 1 (X = 3, Omega = 1/3)
# they reach a gap of 0.12 a and the volume drifts 1 % at p = 8 (0.2 % and then contact
# at p = 12), so the quick set's offsets are 0.5 and 1.5 (steady) and 1.5 (oscillating).
RIGID    ?= 0.02
TOL_RIGID ?= 1e-5
# the name's keys of a Ca: tol for the rigid limit (tolp without vd: the prestressed
# ones need no looser bound); lambda, only off 1
tolp     = $(if $(filter $(RIGID),$(1)),$(if $(filter-out $(TOL),$(TOL_RIGID)),_tol$(TOL_RIGID)))
tolk     = $(if $(filter $(RIGID),$(1)),$(if $(filter-out $(TOL),$(TOL_RIGID)),_tol$(TOL_RIGID)))$(if $(filter $(LOOSE),$(1)),_vd$(VD))
lam      = $(if $(filter-out 1,$(1)),_lam$(1))
# $(call te,DY): the end of a steady pass, 2X/DY + 4
te       = $(shell awk 'BEGIN { printf "%g", 2 * $(X) / $(1) + 4 }')
# the steady lone runs last as long as the longest pass (the smallest offset)
TE_ONE   = $(call te,$(firstword $(sort $(DYS))))
# the two bodies' heights of a pair about H, offset DY
h_lo     = $(shell awk 'BEGIN { printf "%g", $(1) - $(2) / 2 }')
h_hi     = $(shell awk 'BEGIN { printf "%g", $(1) + $(2) / 2 }')

PAIRS_S  = $(foreach l,$(LAMS),$(foreach h,$(HS),$(foreach d,$(DYS),$(foreach c,$(CAS),\
             duo_ca$(c)_om0_h$(h)_dy$(d)_x$(X)_p$(P)$(call tolk,$(c))$(call lam,$(l))))))
ONES_S   = $(sort $(foreach l,$(LAMS),$(foreach h,$(filter-out inf,$(HS)),$(foreach d,$(DYS),$(foreach c,$(filter-out $(NO_ONE),$(CAS)),\
             one_ca$(c)_om0_h$(call h_lo,$(h),$(d))_p$(P)_te$(TE_ONE)$(call tolk,$(c))$(call lam,$(l)) \
             one_ca$(c)_om0_h$(call h_hi,$(h),$(d))_p$(P)_te$(TE_ONE)$(call tolk,$(c))$(call lam,$(l)))))))
PAIRS_O  = $(foreach l,$(LAMS),$(foreach h,$(HS_OSC),$(foreach d,$(DYS_OSC),$(foreach w,$(OMS),$(foreach c,$(CAS_OSC),\
             duo_ca$(c)_om$(w)_h$(h)_dy$(d)_x$(X_OSC)_p$(P)_n$(NPER)$(call tolk,$(c))$(call lam,$(l)))))))
ONES_O   = $(sort $(foreach l,$(LAMS),$(foreach h,$(filter-out inf,$(HS_OSC)),$(foreach d,$(DYS_OSC),$(foreach w,$(OMS),$(foreach c,$(filter-out $(NO_ONE),$(CAS_OSC)),\
             one_ca$(c)_om$(w)_h$(call h_lo,$(h),$(d))_p$(P)_n$(NPER)$(call tolk,$(c))$(call lam,$(l)) \
             one_ca$(c)_om$(w)_h$(call h_hi,$(h),$(d))_p$(P)_n$(NPER)$(call tolk,$(c))$(call lam,$(l))))))))
PAIRS_P  = $(if $(PRE),$(foreach d,$(DYS),$(foreach c,$(PRE_CAS),duo_ca$(c)_om0_hinf_dy$(d)_x$(X)_p$(P)$(call tolp,$(c))_st$(PRE))) \
           $(foreach d,$(DYS_OSC),$(foreach w,$(PRE_OMS),$(foreach c,$(PRE_CAS_OSC),\
             duo_ca$(c)_om$(w)_hinf_dy$(d)_x$(X_OSC)_p$(P)_n$(NPER)$(call tolp,$(c))_st$(PRE)))))
# the degree check: a few pairs again at P_CHECK (their name's p says which)
# (CHECKS are names at p = P; their twins at P_CHECK replace the name's p)
PAIRS_C  = $(CHECKS) $(foreach c,$(CHECKS),$(patsubst %_,%,$(subst _p$(P)_,_p$(P_CHECK)_,$(c)_))) $(LONGER)
# (in this order: the pairs, their lone capsules, then the degree check)
CASES    = $(PAIRS_S) $(PAIRS_O) $(ONES_S) $(ONES_O) $(PAIRS_P) $(filter-out $(PAIRS_S) $(PAIRS_O) $(PAIRS_P),$(PAIRS_C))

comma := ,
# shcap-mesh of a case: a pair by two --at, a lone capsule by its height
duo_mesh = $(shell awk -v h=$(call kv,h,$(1)) -v d=$(call kv,dy,$(1)) -v x=$(call kv,x,$(1)) 'BEGIN { \
             if (h == "inf") h = 5; \
             printf "--at %g,%g,0 --at %g,%g,0", x / 2, h - d / 2, -x / 2, h + d / 2 }')
mesh_of  = -p $(call kv,p,$(1)) $(if $(filter duo,$(firstword $(subst _, ,$(1)))),$(call duo_mesh,$(1)),--height $(call kv,h,$(1))) \
  $(if $(call kv,st,$(1)),--shape ellipsoid:$(call kv,st,$(1))$(comma)$(call kv,st,$(1))$(comma)$(call kv,st,$(1)))
# shcap-step of a case
step_of  = --ca $(call kv,ca,$(1)) \
  $(if $(filter 0,$(call kv,om,$(1))),--t-end $(or $(call kv,te,$(1)),$(call te,$(call kv,dy,$(1)))) --dt-out 0.25,\
    --omega $(call kv,om,$(1)) --periods $(call kv,n,$(1))) \
  --tol $(or $(call kv,tol,$(1)),$(TOL)) --method imex4 $(if $(filter inf,$(call kv,h,$(1))),--no-wall) \
  $(if $(call kv,vd,$(1)),--max-volume-drift $(call kv,vd,$(1))) \
  $(if $(call kv,lam,$(1)),--lambda $(call kv,lam,$(1))) $(if $(filter 1,$(ESTIMATE)),--estimate)

.PHONY: all runs report tables figures clean distclean list FORCE
all:
	@$(MAKE) --no-print-directory -k runs || echo "some runs did not finish: see $(RESULTS)/failed.tsv" >&2
	@$(MAKE) --no-print-directory report
runs: $(CASES:%=$(OUT)/tsv/%.tsv)
list:
	@for c in $(CASES); do echo $$c; done
SLURM_TARGETS = $(CASES:%=$(OUT)/tsv/%.tsv)
SLURM_VARS    = SET=$(SET)
SLURM_DIR     = $(OUT)/slurm-$(SET)

# A run (more specific than study.mk's $(OUT)/run/%.h5, so GNU make takes these): the
# mesh straight into the solver, its messages to out/log/NAME.log, and the CPU seconds
# of mesh and solver together (the shell's `times`, not in a pipe: there it would be a subshell's) to out/log/NAME.cpu.  A .partial
# left by an interrupted run is resumed; one stopped by an instability or a contact
# (exit 3) is not run again (remove it to retry).
define run_rule
$(OUT)/run/$(1)_%.h5: | $(TOOLS)
	@mkdir -p $$(@D) $(OUT)/log
	@if [ -f $$@.partial ]; then \
	  st=$$$$($(H5ATTRS) $$@.partial /run | $(AWK) -F'\t' '$$$$1 == "status" { print $$$$2 }'); \
	  case "$$$$st" in complete|running|"") ;; *) echo "$(1)_$$*: stopped before, $$$$st (remove $$@.partial to run it again)" >&2; exit 1;; esac; \
	  echo "resume $(1)_$$*"; \
	  $(STEP) --resume --threads $(THREADS) $$(call step_of,$(1)_$$*) -o $$@ < /dev/null 2>> $(OUT)/log/$(1)_$$*.log \
	    || { cat $(OUT)/log/$(1)_$$*.log >&2; exit 1; }; \
	else echo "run $(1)_$$*"; \
	  $(MESH) -q $$(call mesh_of,$(1)_$$*) | \
	    $(STEP) --threads $(THREADS) $$(call step_of,$(1)_$$*) -o $$@ - 2> $(OUT)/log/$(1)_$$*.log \
	    || { cat $(OUT)/log/$(1)_$$*.log >&2; exit 1; }; \
	fi; times > $(OUT)/log/$(1)_$$*.times; $(AWK) 'NR == 2 { print cpu($$$$1) + cpu($$$$2) } \
	  function cpu(s,  m) { m = s; sub(/m.*/, "", m); sub(/^[0-9]*m/, "", s); sub(/s$$$$/, "", s); return 60 * m + s }' \
	  $(OUT)/log/$(1)_$$*.times > $(OUT)/log/$(1)_$$*.cpu
endef
$(eval $(call run_rule,duo))
$(eval $(call run_rule,one))

# The tables: one line per steady pass, per oscillating pair, and the runs' costs.
ONE_TSV = $(OUT)/tsv/one_$(1)_om$(2)_h$(3)_p$(4)_$(5).tsv
tables: $(RESULTS)/steady.tsv $(RESULTS)/oscillating.tsv $(RESULTS)/cost.tsv $(RESULTS)/failed.tsv
$(RESULTS)/failed.tsv: FORCE
	$(call failures,$(CASES),$@)
# (every case's line is made by analyse.sh from the moments tables that are there)
$(RESULTS)/oscillating.tsv: $(RESULTS)/steady.tsv ;
$(RESULTS)/steady.tsv: $(wildcard $(CASES:%=$(OUT)/tsv/%.tsv)) \
  $(HERE)/analyse.sh $(HERE)/pair.awk
	@mkdir -p $(@D)
	@sh $(HERE)/analyse.sh $(OUT) $(RESULTS) $(TE_ONE) $(NPER) $(filter duo_%,$(CASES))
	@echo "wrote $(RESULTS)/steady.tsv $(RESULTS)/oscillating.tsv"
$(RESULTS)/cost.tsv: $(wildcard $(CASES:%=$(OUT)/tsv/%.tsv))
	@mkdir -p $(@D)
	@{ printf 'case\tbodies\tsteps\trhs_evals\twall_seconds\tcpu_seconds\tgap_min\tvolume_drift\n'; \
	  for c in $(CASES); do [ -f $(OUT)/run/$$c.h5 ] || continue; \
	    $(H5ATTRS) $(OUT)/run/$$c.h5 /run | $(AWK) -F'\t' -v c=$$c -v cpu=$$(cat $(OUT)/log/$$c.cpu 2>/dev/null || echo nan) \
	      '{ a[$$1] = $$2 } END { printf "%s\t%s\t%s\t%s\t%.1f\t%s\t%s\t%.2e\n", c, ("bodies" in a) ? a["bodies"] : 1, \
	        a["steps"], a["rhs_evals"], a["wall_seconds"], cpu, ("gap_min" in a) ? a["gap_min"] : "nan", a["volume_drift"] }'; \
	  done; } > $@.tmp
	@mv $@.tmp $@

FIGS = $(addprefix $(RESULTS)/,pass-trajectories.png offset-ca.png drift-amplitude.png)
# the passes drawn: the smallest offset, unbounded and at the lowest height
DY1  = $(firstword $(sort $(DYS)))
H1   = $(firstword $(sort $(filter-out inf,$(HS))))
figures: $(FIGS)
$(RESULTS)/pass-trajectories.png: $(RESULTS)/steady.tsv $(HERE)/pass.gp | check-gnuplot
	@$(GNUPLOT) -e "files0='$(wildcard $(foreach c,$(CAS),$(OUT)/tsv/duo_ca$(c)_om0_hinf_dy$(DY1)_x$(X)_p$(P)$(call tolk,$(c)).tsv))'; \
	  files2='$(wildcard $(foreach c,$(CAS),$(OUT)/tsv/duo_ca$(c)_om0_h$(H1)_dy$(DY1)_x$(X)_p$(P)$(call tolk,$(c)).tsv))'; \
	  dy=$(DY1); h1='$(H1)'; out='$@'; style='$(GPDIR)/shcap.gp'" $(HERE)/pass.gp
	@echo "wrote $@"
$(RESULTS)/offset-ca.png: $(RESULTS)/steady.tsv $(HERE)/offset.gp | check-gnuplot
	@$(GNUPLOT) -e "tsv='$<'; p='$(P)'; hs='$(HS)'; dys='$(DYS)'; out='$@'; style='$(GPDIR)/shcap.gp'" $(HERE)/offset.gp
	@echo "wrote $@"
$(RESULTS)/drift-amplitude.png: $(RESULTS)/oscillating.tsv $(HERE)/drift.gp | check-gnuplot
	@$(GNUPLOT) -e "tsv='$<'; p='$(P)'; cas='$(CAS_OSC)'; pcas='$(if $(PRE),$(PRE_CAS_OSC))'; dys='$(DYS_OSC)'; h1='$(firstword $(sort $(filter-out inf,$(HS_OSC))))'; \
	  out='$@'; style='$(GPDIR)/shcap.gp'" $(HERE)/drift.gp
	@echo "wrote $@"

report: tables figures $(RESULTS)/REPORT.md
$(RESULTS)/REPORT.md: $(RESULTS)/steady.tsv $(RESULTS)/oscillating.tsv $(RESULTS)/cost.tsv \
  $(RESULTS)/failed.tsv $(HERE)/report.sh
	@sh $(HERE)/report.sh $(RESULTS) "p = $(P), tol $(TOL), imex4, --estimate" $(P) $(P_CHECK) > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

clean:
	rm -rf $(RESULTS)/*.tmp
distclean:
	rm -rf $(OUT)
FORCE:
