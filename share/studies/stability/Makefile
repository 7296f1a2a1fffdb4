# Stability of shcap-step on stiff and extreme scenes: every case either reaches its
# final time with a bounded volume drift, or stops with the reason it detected (exit
# status 3, /run@status), and never writes NaN or hangs (each case runs under
# timeout(1); a timeout is recorded as such).  GNU make.
#
#   make                 the representative subset: p = 8, imex4 and rkf45, every
#                        Ca x Omega x H, one period (steady shear: t = 4)
#   make p16             a sample at p = 16 (results-p16/)
#   make lambda          the viscosity ratio lambda = 0.1, 1, 5, 100 at the paper's H and
#                        Omega, stiff and large Ca (results-lambda/)
#   make bending         the bending modulus KB = 0, 1e-3, 1e-2 and the shape, sphere or
#                        red cell, at the paper's Omega, near the wall and at the paper's H,
#                        stiff to large Ca (results-bending/)
#   make rbc-by-p        the red cells of that axis with imex4 at p = 8 and 12
#                        (results-rbc-p12/by-p.md)
#   make GRID=full       the whole grid: p = 8, 16, 24 and every method (1728 cases;
#                        meant for a cluster: make GRID=full slurm)
#   make -j2 ...         two cases at a time, one thread each
#
# One record per case, out/rec/NAME.tsv, made even when the run stops or times out;
# results/stability.tsv gathers them and results/summary.md says where each method
# is usable.

HERE := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
# the goals besides all, results and figures that make figures: gnuplot is looked for
# before their runs (study.mk)
FIGURE_GOALS = lambda bending
include $(HERE)/../study.mk

GRID    ?= subset
RESULTS ?= results$(if $(filter full,$(GRID)),-full)
TOL     ?= 1e-5
NPER    ?= 1
TE      ?= 4

CA_S  = 0.005 0.01 0.03 0.15 0.6 1.2
OM_S  = 0 0.5 1.6667 10
H_S   = 1.2 1.5 3 inf
# The viscosity ratio inside/outside (shcap-step --lambda; 1 is the paper's fluids and
# adds no key to the case names).
LAM_S = 1
# The bending modulus (shcap-step --bending; 0, none, adds no key) and the initial shape
# (sphere, no key; rbc: the red cell, study.mk's sh key).
KB_S  = 0
SH_S  = sphere
# TIMEOUT: seconds of wall time a case may take before timeout(1) stops it.
ifeq ($(GRID),full)
TIMEOUT  ?= 3600
P_S      ?= 8 16 24
METHOD_S ?= imex4 imex3 imex2 rkf45 rkck rk8pd
else
TIMEOUT  ?= 300
P_S      ?= 8
METHOD_S ?= imex4 rkf45
endif

# TIMEOUT_BEND_EXPLICIT: the timeout of an explicit method with bending (the bending
# load's stiffness grows like KB p^3/Ca, which an explicit step must resolve), when a
# study wants it shorter than TIMEOUT.
TIMEOUT_BEND_EXPLICIT ?= $(TIMEOUT)
EXPLICIT = rkf45 rkck rk8pd
timeout_of = $(if $(and $(call kv,kb,$(1)),$(filter $(EXPLICIT),$(call kv,m,$(1)))),$(TIMEOUT_BEND_EXPLICIT),$(TIMEOUT))

# EXCLUDE: make patterns (one %) of case names left out of the grid.
EXCLUDE ?=
CASES = $(filter-out $(EXCLUDE),$(foreach s,$(SH_S),$(foreach k,$(KB_S),$(foreach l,$(LAM_S),$(foreach p,$(P_S),\
          $(foreach m,$(METHOD_S),$(foreach h,$(H_S),$(foreach w,$(OM_S),\
          $(foreach a,$(CA_S),$(call case,$(a),$(w),$(h),$(p),$(TOL),$(m),$(NPER),$(TE),$(l),$(k),$(s)))))))))))
RECS  = $(CASES:%=$(OUT)/rec/%.tsv)
SLURM_TARGETS = $(RECS)
SLURM_VARS    = GRID=$(GRID) TIMEOUT=$(TIMEOUT)
SLURM_DIR     = $(OUT)/slurm-$(GRID)
SLURM_TIME    = $(shell echo $$(( ($(TIMEOUT) + 120) / 60 )))

.PHONY: all p16 lambda bending rbc-by-p records refresh tables figures report clean distclean list
# A sample at p = 16 (12 cases, about 20 min with -j2): the extreme capillary numbers
# near the wall and unbounded, at the paper's frequency; into results-p16/.
p16:
	@$(MAKE) --no-print-directory -k P_S=16 CA_S="0.005 0.15 1.2" OM_S=1.6667 H_S="1.2 inf" \
	  TIMEOUT=600 RESULTS=results-p16 SNIPPET_CMD="make -C share/studies/stability p16" all
# The viscosity ratio (20 cases, measured in results-lambda/summary.md): lambda = 0.1,
# 1, 5, 100 at the paper's H = 2 and Omega = 5/3, the stiff Ca = 0.005, the paper's 0.15
# and the large 1.2, imex4 and rkf45; not rkf45 at Ca = 0.005, whose stiffness took it
# 10 800 evaluations (30 s on an idle core; 20x imex4) at lambda = 1, each 3x dearer at
# lambda != 1: on a shared machine it would end in the timeout, a record of the load.
LAMBDA_EXCLUDE = $(call case,0.005,1.6667,2,8,$(TOL),rkf45,$(NPER),$(TE))%
lambda:
	@$(MAKE) --no-print-directory -k LAM_S="0.1 1 5 100" CA_S="0.005 0.15 1.2" OM_S=1.6667 H_S=2 \
	  EXCLUDE="$(LAMBDA_EXCLUDE)" RESULTS=results-lambda SNIPPET_CMD="make -C share/studies/stability lambda" all
# Bending and the red cell (issue 12): KB = 0, 1e-3, 1e-2, the sphere and the red cell
# (shcap-mesh --shape rbc --reference initial: the Evans-Fung disk lying flat on the
# wall, its lowest point 0.33 R0 = 0.45 a below its centre, so H = 1.2 leaves a gap of
# 0.75 a against the sphere's 0.2 a), at the paper's Omega = 5/3, near the wall
# (H = 1.2), at the paper's H = 2 and unbounded, Ca = 0.005, 0.15, 1.2, imex4 and rkf45,
# with the study's neo-Hookean law, so that only the shape changes along its axis
# (share/studies/redcell has the Skalak red cell; at p = 8 the red cell's volume drift
# over a period is the same with Skalak C = 1, 1.3e-2 against 1.27e-2 at Ca = 0.15).
# An explicit method with bending must resolve the bending stiffness, KB p^3/Ca: its
# cases get TIMEOUT_BEND_EXPLICIT = 60 s, so that where it is hopeless the record says
# so (a timeout is the finding) without burning 300 s a case.  What it found:
# results-bending/summary.md and the stability section of doc/VALIDATION.md.
BEND_VARS = KB_S="0 1e-3 1e-2" SH_S="sphere rbc" CA_S="0.005 0.15 1.2" OM_S=1.6667 H_S="1.2 2 inf" \
  TIMEOUT_BEND_EXPLICIT=60 EXCLUDE="$(BEND_EXCLUDE)" RESULTS=results-bending
# Not rkf45 at Ca = 0.005 on the bending-free sphere at H = 1.2: results/ has it (10 856
# evaluations, 227 s of a 300 s timeout), the dearest case of the grid.
BEND_EXCLUDE ?= $(call case,0.005,1.6667,1.2,8,$(TOL),rkf45,$(NPER),$(TE))
bending:
	@$(MAKE) --no-print-directory -k $(BEND_VARS) SNIPPET_CMD="make -C share/studies/stability bending" all
# rbc-by-p: the red cells of the bending axis with imex4 at p = 8 and p = 12 (issue 24:
# which p each needs), a timeout no case reaches so that a loaded machine cannot cut one
# short; results-rbc-p8/, results-rbc-p12/ and results-rbc-p12/by-p.md.
RBCP_VARS = KB_S="0 1e-3 1e-2" SH_S=rbc CA_S="0.005 0.15 1.2" OM_S=1.6667 H_S="1.2 2 inf" \
  METHOD_S=imex4 TIMEOUT=3600
rbc-by-p:
	@$(MAKE) --no-print-directory -k $(RBCP_VARS) P_S=8 RESULTS=results-rbc-p8 records tables
	@$(MAKE) --no-print-directory -k $(RBCP_VARS) P_S=12 RESULTS=results-rbc-p12 records tables
	@sh $(HERE)/rbc-by-p.sh results-rbc-p8/stability.tsv results-rbc-p12/stability.tsv \
	  > results-rbc-p12/by-p.md
	@echo "wrote results-rbc-p12/by-p.md"
SNIPPET_CMD ?= make -C share/studies/stability$(if $(filter full,$(GRID)), GRID=full)
# (records first: study.mk's bare .SECONDARY makes every record a secondary file, which
# make does not remake for stability.tsv when the table is newer than the records it
# has, so a case added to an assembled grid would be left out.)
all: records tables figures report
records: $(RECS)
tables: $(RESULTS)/stability.tsv
figures: $(RESULTS)/cost-vs-ca.png $(if $(filter-out 1,$(LAM_S)),$(RESULTS)/cost-vs-lambda.png) \
  $(if $(filter-out 0,$(KB_S))$(filter-out sphere,$(SH_S)),$(RESULTS)/cost-vs-bending.png)
report: $(RESULTS)/summary.md $(RESULTS)/README-snippet.md
list:
	@for c in $(CASES); do echo $$c; done

# A case: its own mesh file, the solver under timeout, then the record.  The recipe
# succeeds whatever the solver did, so that make goes on and the record says it.
$(OUT)/rec/%.tsv: | $(TOOLS)
	@mkdir -p $(@D) $(OUT)/run $(OUT)/log
	@rm -f $(OUT)/run/$*.h5 $(OUT)/run/$*.h5.partial
	@echo "case $*"
	@$(MESH) -q $(call mesh_args,$*) -o $(OUT)/run/$*.mesh.h5
	@s=$$(date +%s.%N); \
	timeout -k 30 $(call timeout_of,$*) $(STEP) --threads $(THREADS) $(call step_args,$*) \
	  -o $(OUT)/run/$*.h5 $(OUT)/run/$*.mesh.h5 2> $(OUT)/log/$*.log; rc=$$?; \
	e=$$(date +%s.%N); rm -f $(OUT)/run/$*.mesh.h5; \
	sh $(HERE)/record.sh $* $$rc $$(echo "$$e - $$s" | bc) $(OUT)/run/$*.h5 $(call timeout_of,$*) > $@.tmp && mv $@.tmp $@

# Re-read every existing record's files (after a change to record.sh) without running
# the cases again: the exit status and the elapsed time come from the old record (the
# timeout is timeout_of's, in the shell).
refresh:
	@for r in $(wildcard $(RECS)); do n=$$(basename $$r .tsv); \
	  set -- $$(cut -f 8,16 $$r); \
	  to=$(TIMEOUT); case $$n in *_kb*) case $$n in $(subst $(sp),|,$(EXPLICIT:%=*_m%_*))) to=$(TIMEOUT_BEND_EXPLICIT);; esac;; esac; \
	  sh $(HERE)/record.sh $$n $$1 $$2 $(OUT)/run/$$n.h5 $$to > $$r.tmp && mv $$r.tmp $$r; done

$(RESULTS)/stability.tsv: $(RECS)
	@mkdir -p $(@D)
	@{ sh $(HERE)/record.sh --header; cat $(RECS); } > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

$(RESULTS)/summary.md: $(RESULTS)/stability.tsv $(HERE)/summary.awk
	@$(AWK) -f $(HERE)/summary.awk $< > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

# The part of summary.md for doc/VALIDATION.md: the counts, the table by bending
# and shape when there is one, and where each method is usable.
$(RESULTS)/README-snippet.md: $(RESULTS)/summary.md
	@{ echo '## Stability on stiff and extreme scenes'; echo; \
	  echo '`$(SNIPPET_CMD)` ($(words $(CASES)) cases: $(if $(filter full,$(GRID)),the full grid,p = $(P_S), $(METHOD_S))):'; \
	  sed -n '3,4p' $<; sed -n '/^## Finished runs by bending/,/^## Every case by bending/p' $< | sed '1d;$$d'; \
	  sed -n '/^## Where each/,/^## Runs that/p' $< | sed '1d;$$d'; \
	  echo 'Details and every case: `share/studies/stability/$(RESULTS)/summary.md`, `stability.tsv`.'; } > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

$(RESULTS)/cost-vs-ca.png: $(RESULTS)/stability.tsv $(GPDIR)/stability/cost-vs-ca.gp $(GPDIR)/shcap.gp | check-gnuplot
	@$(GNUPLOT) -e "dir='$(RESULTS)'; out='$@'; style='$(GPDIR)/shcap.gp'; methods='$(METHOD_S)'" $(GPDIR)/stability/cost-vs-ca.gp
	@echo "wrote $@"

$(RESULTS)/cost-vs-lambda.png: $(RESULTS)/stability.tsv $(GPDIR)/stability/cost-vs-lambda.gp $(GPDIR)/shcap.gp | check-gnuplot
	@$(GNUPLOT) -e "dir='$(RESULTS)'; out='$@'; style='$(GPDIR)/shcap.gp'; methods='$(METHOD_S)'; cas='$(CA_S)'" $(GPDIR)/stability/cost-vs-lambda.gp
	@echo "wrote $@"

$(RESULTS)/cost-vs-bending.png: $(RESULTS)/stability.tsv $(GPDIR)/stability/cost-vs-bending.gp $(GPDIR)/shcap.gp | check-gnuplot
	@$(GNUPLOT) -e "dir='$(RESULTS)'; out='$@'; style='$(GPDIR)/shcap.gp'; methods='$(METHOD_S)'; kbs='$(KB_S)'; shapes='$(SH_S)'" $(GPDIR)/stability/cost-vs-bending.gp
	@echo "wrote $@"

clean:
	rm -rf $(RESULTS)
distclean: clean
	rm -rf $(OUT)
