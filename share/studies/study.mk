# study.mk: what the studies under share/studies/ share (GNU make); a study of your own
# can include it from any directory (share/studies/README.md, "Writing your own study").
#
# A study's Makefile sets HERE (its own directory) and the list of its cases, then
# includes this file.  A case is named by its parameters, key and value joined, the
# pairs joined by '_':
#
#     ca0.15_om1.6667_h2_p8_tol1e-5_mimex4_n4
#
#     ca  capillary number            om  frequency Omega (0: steady shear)
#     h   initial height (inf: --no-wall)  p   degree of the mesh
#     tol --tol of shcap-step         m   --method of shcap-step
#     n   periods (oscillating shear) te  final time (steady shear, om0)
#     lam --lambda of shcap-step, the viscosity ratio inside/outside (optional;
#         absent: lambda = 1, so a name without it is the paper's fluid pairing)
#     kb  --bending of shcap-step, the bending modulus (optional; absent: 0, none)
#     sh  the initial shape (optional; absent: the sphere; rbc: shcap-mesh --shape rbc
#         --reference initial, the Evans-Fung red cell lying flat, stress-free)
#
# The optional keys come last, in this order, each only when it is not its default,
# so a name made before a key existed is still the name of the same run:
#
#     ca0.15_om1.6667_h2_p8_tol1e-5_mrkf45_n1_kb0.01_shrbc
#
# so one pattern rule runs any case, `make out/run/NAME.h5` runs one by hand, and the
# name says what a file holds.  Every run is `shcap-mesh | shcap-step` into
# out/run/NAME.h5; the solver writes NAME.h5.partial and renames it at the end, so a
# failed or interrupted run is never taken as up to date.

.DEFAULT_GOAL := all
STUDIES   := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
TOP       := $(abspath $(STUDIES)/../..)

# The tools: the repository's bin/ unless told otherwise (make SHCAP_BIN=/usr/local/bin).
SHCAP_BIN ?= $(TOP)/bin
MESH      = $(SHCAP_BIN)/shcap-mesh
STEP      = $(SHCAP_BIN)/shcap-step
MOMENTS   = $(SHCAP_BIN)/shcap-moments
LAG       = $(SHCAP_BIN)/shcap-lag
TOOLS     = $(MESH) $(STEP) $(MOMENTS) $(LAG)

# One OpenMP thread per run: `make -j N` then runs N cases at once, one per core.
THREADS   ?= 1
OUT       ?= out
GNUPLOT   ?= gnuplot
GPDIR     := $(TOP)/share/gnuplot
AWK       ?= awk
# Slurm: `make slurm` writes $(OUT)/slurm/cases.list and $(OUT)/slurm/run.sbatch.
SLURM_TIME      ?= 04:00:00
SLURM_PARTITION ?=
SLURM_EXTRA     ?=

# $(call kv,KEY,NAME): the value of KEY in a case name.
kv        = $(patsubst $(1)%,%,$(filter $(1)%,$(subst _, ,$(2))))
# Options of shcap-mesh and shcap-step for a case name; ESTIMATE=1 adds --estimate to
# every run (the convergence study validates the estimate).
mesh_args = -p $(call kv,p,$(1)) --height $(if $(filter inf,$(call kv,h,$(1))),2,$(call kv,h,$(1))) \
  $(call shape_args,$(call kv,sh,$(1)))
# The mesh options of a shape key (only rbc so far: a shape whose options hold ',' or
# ':' would not survive a case name).
shape_args = $(if $(1),$(if $(filter rbc,$(1)),--shape rbc --reference initial,$(error unknown shape key sh$(1))))
step_args = --ca $(call kv,ca,$(1)) \
  $(if $(filter 0,$(call kv,om,$(1))),--t-end $(call kv,te,$(1)),--omega $(call kv,om,$(1)) --periods $(call kv,n,$(1))) \
  --tol $(call kv,tol,$(1)) --method $(call kv,m,$(1)) $(if $(filter inf,$(call kv,h,$(1))),--no-wall) \
  $(if $(call kv,lam,$(1)),--lambda $(call kv,lam,$(1))) $(if $(call kv,kb,$(1)),--bending $(call kv,kb,$(1))) \
  $(if $(filter 1,$(ESTIMATE)),--estimate)
# $(call case,CA,OMEGA,H,P,TOL,METHOD,PERIODS,TEND[,LAMBDA[,KB[,SHAPE]]]): a case name
# (TEND only for OMEGA 0).  The optional ones add their key only off their default, so
# the name is that of the same run before the key existed: LAMBDA empty or 1 (no lam),
# KB empty or 0 (no kb), SHAPE empty or sphere (no sh).
# (No key is the start of another: kv picks a key's pair by that prefix.)
case      = ca$(1)_om$(2)_h$(3)_p$(4)_tol$(5)_m$(6)_$(if $(filter 0,$(2)),te$(8),n$(7))$(if $(filter-out 1,$(9)),_lam$(9))$(if $(filter-out 0,$(10)),_kb$(10))$(if $(filter-out sphere,$(11)),_sh$(11))

.SUFFIXES:
.DELETE_ON_ERROR:
# Keep every run and every analysis: they are the expensive part and the record.
.SECONDARY:

# The tools are order-only prerequisites: a rebuilt tool does not make a finished run
# out of date (delete the run, or out/, to redo it with the new tool).
$(TOOLS):
	@if [ "$(SHCAP_BIN)" = "$(TOP)/bin" ]; then \
	  echo "$@ missing: building the tools (make -C $(TOP) all)"; $(MAKE) -C $(TOP) all; \
	else echo "$@ missing: install shcap there, or give SHCAP_BIN=DIR with the tools" >&2; exit 1; fi

# A run: mesh straight into the solver; its messages go to out/log/NAME.log and are
# shown when it fails.  A NAME.h5.partial left by an interrupted or killed run (a
# Slurm time limit, ^C) is continued with --resume, which gives the same states bit
# for bit (with a viscosity contrast, to the integral equation's tolerance); one left by a detected instability (exit status 3) is not run again, so a
# deterministic failure costs nothing the next time: remove it to retry.
$(OUT)/run/%.h5: | $(TOOLS)
	@mkdir -p $(@D) $(OUT)/log
	@if [ -f $@.partial ]; then \
	  st=$$($(H5ATTRS) $@.partial /run | $(AWK) -F'\t' '$$1 == "status" { print $$2 }'); \
	  case "$$st" in "numerical instability"*) \
	    echo "$*: stopped before, $$st (remove $@.partial to run it again)" >&2; exit 1;; esac; \
	  echo "resume $*"; \
	  $(STEP) --resume --threads $(THREADS) $(call step_args,$*) -o $@ < /dev/null 2>> $(OUT)/log/$*.log; \
	  rc=$$?; [ $$rc = 0 ] && exit 0; \
	  if [ $$rc != 1 ]; then cat $(OUT)/log/$*.log >&2; exit 1; fi; \
	  echo "$*: cannot resume (see $(OUT)/log/$*.log), running it afresh" >&2; \
	  rm -f $@.partial; \
	  $(MESH) -q $(call mesh_args,$*) | \
	      $(STEP) --threads $(THREADS) $(call step_args,$*) -o $@ - 2> $(OUT)/log/$*.log \
	      || { cat $(OUT)/log/$*.log >&2; exit 1; }; \
	else \
	  echo "run $*"; \
	  $(MESH) -q $(call mesh_args,$*) | \
	    $(STEP) --threads $(THREADS) $(call step_args,$*) -o $@ - 2> $(OUT)/log/$*.log \
	    || { cat $(OUT)/log/$*.log >&2; exit 1; }; \
	fi

# $(call failures,CASES,FILE): FILE lists "case<TAB>status" for each case whose run
# is missing or did not finish (from NAME.h5.partial); rewritten only when it changes,
# so that what depends on it is not remade for nothing.
define failures
@mkdir -p $(dir $(2))
@for c in $(1); do [ -f $(OUT)/run/$$c.h5 ] && continue; \
	  if [ -f $(OUT)/run/$$c.h5.partial ]; then \
	    st=$$($(H5ATTRS) $(OUT)/run/$$c.h5.partial /run | $(AWK) -F'\t' '$$1 == "status" { print $$2 }'); \
	  else st="not run"; fi; printf '%s\t%s\n' $$c "$${st:-running}"; done > $(2).tmp
@if cmp -s $(2).tmp $(2); then rm -f $(2).tmp; else mv $(2).tmp $(2); fi
endef

# Moments: the file (for shcap-lag) and the table (for plots) from one reading.
$(OUT)/mom/%.h5: $(OUT)/run/%.h5
	@mkdir -p $(@D) $(OUT)/tsv
	$(MOMENTS) -q --tsv -o $@ $< > $(OUT)/tsv/$*.tsv.tmp
	@mv $(OUT)/tsv/$*.tsv.tmp $(OUT)/tsv/$*.tsv
$(OUT)/tsv/%.tsv: $(OUT)/mom/%.h5 ;

# The scalar attributes of a group, as name<TAB>value lines (full precision).
H5ATTRS   = sh $(STUDIES)/h5attrs.sh

# The figures need gnuplot, so a goal that makes them (FIGURE_GOALS; a study adds its
# own before including this file) looks for it when make starts, before any case runs:
# the default gnuplot is installed if missing as `make deps` installs the rest
# (share/install-deps.sh gnuplot: apt-get as root or with sudo), and where it cannot be
# (or GNUPLOT names a program that is not there) make stops at once, having run nothing.
# `make tables report` and the single runs need no gnuplot. check-gnuplot below stays
# for a figure made on its own.
FIGURE_GOALS += all results figures
ifneq ($(filter $(FIGURE_GOALS),$(or $(MAKECMDGOALS),$(.DEFAULT_GOAL))),)
ifeq ($(shell command -v $(GNUPLOT) >/dev/null 2>&1 && echo yes),)
ifneq ($(GNUPLOT),gnuplot)
$(error GNUPLOT=$(GNUPLOT) not found: the figures need it; no case was run (make tables report need no gnuplot))
endif
ifeq ($(shell sh $(TOP)/share/install-deps.sh gnuplot >&2 && echo yes),)
$(error gnuplot not found: the figures need it; no case was run. Debian/Ubuntu: apt-get install -y gnuplot-nox (or make GNUPLOT=/path/to/gnuplot; make tables report need no gnuplot))
endif
endif
endif

check-gnuplot:
	@command -v $(GNUPLOT) >/dev/null 2>&1 || { \
	  echo "gnuplot not found: the figures need it." >&2; \
	  echo "  Debian/Ubuntu: apt-get install -y gnuplot-nox   (or: make GNUPLOT=/path/to/gnuplot)" >&2; \
	  echo "  The tables and the report do not: make tables report" >&2; exit 1; }

# `make slurm`: one array task per line of cases.list; each task runs plain make on
# its case's final target, so the commands are those of the local rules, and a later
# plain `make` here finds every case up to date and only assembles tables and figures.
SLURM_DIR ?= $(OUT)/slurm
# (The list is written by make itself, $(file), so that no command line holds the
# thousands of targets of a large grid.)
empty :=
sp    := $(empty) $(empty)
define nl


endef
slurm:
	@$(shell mkdir -p $(SLURM_DIR)/log)$(file >$(SLURM_DIR)/cases.list.tmp,$(subst $(sp),$(nl),$(strip $(SLURM_TARGETS))))
	@mv $(SLURM_DIR)/cases.list.tmp $(SLURM_DIR)/cases.list
	@n=$$(wc -l < $(SLURM_DIR)/cases.list); \
	{ echo '#!/bin/sh'; \
	  echo '# Written by `make slurm` in $(CURDIR): one shcap case per array task.'; \
	  echo '#SBATCH --job-name=shcap-$(notdir $(CURDIR))'; \
	  echo "#SBATCH --array=1-$$n"; \
	  echo '#SBATCH --ntasks=1'; \
	  echo '#SBATCH --cpus-per-task=$(THREADS)'; \
	  echo '#SBATCH --time=$(SLURM_TIME)'; \
	  echo '#SBATCH --output=$(CURDIR)/$(SLURM_DIR)/log/%A_%a.log'; \
	  $(if $(SLURM_PARTITION),echo '#SBATCH --partition=$(SLURM_PARTITION)';) \
	  $(if $(SLURM_EXTRA),echo '#SBATCH $(SLURM_EXTRA)';) \
	  echo 'set -e'; \
	  echo 'cd $(CURDIR)'; \
	  echo 'for t in $(notdir $(TOOLS)); do test -x $(SHCAP_BIN)/$$t || { echo "$(SHCAP_BIN)/$$t missing: build the tools before submitting" >&2; exit 1; }; done'; \
	  echo 'target=$$(sed -n "$${SLURM_ARRAY_TASK_ID}p" $(SLURM_DIR)/cases.list)'; \
	  echo 'test -n "$$target" || { echo "no case on line $$SLURM_ARRAY_TASK_ID" >&2; exit 1; }'; \
	  echo 'echo "task $$SLURM_ARRAY_TASK_ID: $$target on $$(hostname)"'; \
	  echo 'exec $(MAKE) --no-print-directory -f $(firstword $(MAKEFILE_LIST)) \'; \
	  echo '  SHCAP_BIN=$(SHCAP_BIN) THREADS=$${SLURM_CPUS_PER_TASK:-$(THREADS)} $(SLURM_VARS) "$$target"'; \
	} > $(SLURM_DIR)/run.sbatch
	@echo "wrote $(SLURM_DIR)/run.sbatch ($$(wc -l < $(SLURM_DIR)/cases.list) tasks) and $(SLURM_DIR)/cases.list"
	@echo "submit: sbatch $(SLURM_DIR)/run.sbatch   then, when all tasks are done: make $(SLURM_VARS)"

.PHONY: check-gnuplot slurm
