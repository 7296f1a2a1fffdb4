# Error against run time for the paper's central scene (Ca = 0.15, Omega = 5/3, H = 2,
# three periods, the first skipped): D_peak, phase lag, mean U_lat and the final shape
# of each run against a reference run at p = 20, tol 1e-8.  GNU make.
#
#   make              every run of the design below, the table, the figure, the advice
#   make -j2 space    one group only: space, time, front (see below)
#   make slurm        a Slurm job array of the runs
#
# The design (every case is an imex4 run unless said):
#   space  p = 6, 8, 10, 12, 16 at tol 1e-8: the error of the surface degree alone;
#   time   p = 12, each method over the tolerances it reaches in a sensible time:
#          imex4 and rk8pd 1e-3..1e-8, imex3, rkf45, rkck 1e-3..1e-7, imex2 1e-3..1e-6;
#   front  imex4 at p = 6, 8, 10 over 1e-3..1e-7 and p = 16 over 1e-4..1e-6: the
#          cheapest pairs (p, tol), where the advice for 1e-2, 1e-3, 1e-4 comes from.
# Spatial and temporal errors add; the design measures each alone at p = 12 and their
# sum along the front, without the 6 x 6 x 6 grid.  Wall time is /run@wall_seconds of
# one thread; the evaluations (/run@rhs_evals) are the machine-independent cost.

HERE := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
include $(HERE)/../study.mk

RESULTS ?= results
CA   = 0.15
OM   = 1.6667
H    = 2
NPER = 3
SKIP = 1
REF_P   ?= 20
REF_TOL ?= 1e-8
# Every run estimates its own error (shcap-step --estimate), checked against the
# reference's difference: results/estimate.tsv, estimate-vs-true.png.
ESTIMATE ?= 1

# $(call c,P,TOL,METHOD)
c    = $(call case,$(CA),$(OM),$(H),$(1),$(2),$(3),$(NPER),)
REF  = $(call c,$(REF_P),$(REF_TOL),imex4)
tols = $(wordlist $(1),$(2),1e-3 1e-4 1e-5 1e-6 1e-7 1e-8)

SPACE = $(foreach p,6 8 10 12 16,$(call c,$(p),1e-8,imex4))
TIME  = $(foreach t,$(call tols,1,6),$(call c,12,$(t),imex4) $(call c,12,$(t),rk8pd)) \
        $(foreach t,$(call tols,1,5),$(call c,12,$(t),imex3) $(call c,12,$(t),rkf45) $(call c,12,$(t),rkck)) \
        $(foreach t,$(call tols,1,4),$(call c,12,$(t),imex2))
FRONT = $(foreach p,6 8 10,$(foreach t,$(call tols,1,5),$(call c,$(p),$(t),imex4))) \
        $(foreach t,$(call tols,2,4),$(call c,16,$(t),imex4))
CENTRAL = $(sort $(SPACE) $(TIME) $(FRONT))
# Scenes off the central one, for the estimate's validation only (not in the
# recommendations): Ca 0.03 and 0.6, H 1.5 and lambda = 5 (SCENE CA:H:LAMBDA), imex4 at
# p 8, 12, 16, tol 1e-5 and p 12, tol 1e-3, each against its own reference at p 20,
# tol 1e-7 (lambda 5, three times dearer: p 16 is its reference and not a case).
OFF_SCENES = 0.03:2:1 0.6:2:1 0.15:1.5:1 0.15:2:5
OFF_TOL    = 1e-7
sc   = $(word $(2),$(subst :, ,$(1)))
oc   = $(call case,$(call sc,$(1),1),$(OM),$(call sc,$(1),2),$(2),$(3),imex4,$(NPER),,$(call sc,$(1),3))
oref_p = $(if $(filter 1,$(call sc,$(1),3)),$(REF_P),16)
OFF_REFS  = $(foreach s,$(OFF_SCENES),$(call oc,$(s),$(call oref_p,$(s)),$(OFF_TOL)))
OFF_CASES = $(foreach s,$(OFF_SCENES),$(call oc,$(s),12,1e-3) \
              $(foreach p,$(filter-out $(call oref_p,$(s)),8 12 16),$(call oc,$(s),$(p),1e-5)))
# The reference of a case: the central REF, or its scene's.
refof = $(if $(filter $(1),$(CENTRAL)),$(REF),$(call case,$(call kv,ca,$(1)),$(OM),$(call kv,h,$(1)),$(if $(call kv,lam,$(1)),16,$(REF_P)),$(OFF_TOL),imex4,$(NPER),,$(or $(call kv,lam,$(1)),1)))
CASES = $(CENTRAL) $(OFF_CASES)
ROWS  = $(CASES:%=$(OUT)/row/%.tsv)
SLURM_TARGETS = $(OUT)/run/$(REF).h5 $(OFF_REFS:%=$(OUT)/run/%.h5) $(CASES:%=$(OUT)/mom/%.h5)


.PHONY: rows cases all results space time front runs tables figures report clean distclean list FORCE
# Every case (going on past failures), then the table of those that finished; the
# others are listed with their reason in results/failed.tsv.
all:
	@$(MAKE) --no-print-directory -k rows || echo "some runs did not finish: see $(RESULTS)/failed.tsv" >&2
	@$(MAKE) --no-print-directory results
results: tables figures report
rows: $(ROWS)
space: $(SPACE:%=$(OUT)/row/%.tsv)
time:  $(TIME:%=$(OUT)/row/%.tsv)
front: $(FRONT:%=$(OUT)/row/%.tsv)
runs:  $(OUT)/run/$(REF).h5 $(OFF_REFS:%=$(OUT)/run/%.h5) $(CASES:%=$(OUT)/run/%.h5)
# The cases without the reference, cheapest degrees first.
cases: $(foreach p,6 8 10 12 16,$(filter %.h5,$(foreach c,$(CASES),$(if $(filter p$(p),$(subst _, ,$(c))),$(OUT)/mom/$(c).h5))))
tables: $(RESULTS)/convergence.tsv $(RESULTS)/bench.tsv $(RESULTS)/recommended.tsv $(RESULTS)/failed.tsv \
        $(if $(filter 1,$(ESTIMATE)),$(RESULTS)/estimate.tsv)
figures: $(RESULTS)/error-vs-time.png $(RESULTS)/error-vs-evals.png \
         $(if $(filter 1,$(ESTIMATE)),$(RESULTS)/estimate-vs-true.png)
report: $(RESULTS)/README-snippet.md
list:
	@for c in $(REF) $(OFF_REFS) $(CASES); do echo $$c; done

# A reference: its shcap-lag line and its final coefficients.
$(OUT)/ref/%/lag.tsv: $(OUT)/mom/%.h5
	@mkdir -p $(@D)
	$(LAG) -q --skip-periods $(SKIP) --no-header $< > $@.tmp
	@mv $@.tmp $@
$(OUT)/ref/%/x.txt: $(OUT)/run/%.h5
	@mkdir -p $(@D)
	sh $(STUDIES)/lastx.sh $< > $@.tmp
	@mv $@.tmp $@

# One row per case: what it cost, its errors against its reference and, with an
# estimate, the estimated errors (the final shape's from the companion's and the
# moved state's final coefficients, lastx.sh).
.SECONDEXPANSION:
$(OUT)/row/%.tsv: $(OUT)/mom/%.h5 $(OUT)/ref/$$(call refof,$$*)/lag.tsv $(OUT)/ref/$$(call refof,$$*)/x.txt $(HERE)/row.awk
	@mkdir -p $(@D)
	@$(LAG) -q --skip-periods $(SKIP) --no-header $< > $@.lag
	@sh $(STUDIES)/lastx.sh $(OUT)/run/$*.h5 > $@.x
	@$(H5ATTRS) $(OUT)/run/$*.h5 /run > $@.run
	@if [ "$(ESTIMATE)" = 1 ]; then $(H5ATTRS) $(OUT)/run/$*.h5 /estimate | sed 's/^/estimate_/' >> $@.run; fi
	@if [ "$(ESTIMATE)" = 1 ]; then \
	  sh $(STUDIES)/lastx.sh $(OUT)/run/$*.h5 /estimate/space/x > $@.xs && \
	  sh $(STUDIES)/lastx.sh $(OUT)/run/$*.h5 /estimate/time/x > $@.xt && \
	  sh $(STUDIES)/lastx.sh $(OUT)/run/$*.h5 /estimate/space_factor > $@.f; \
	else : > $@.xs; : > $@.xt; : > $@.f; fi
	@$(AWK) -v name=$* -v ref=$(call refof,$*) -f $(HERE)/row.awk $(OUT)/ref/$(call refof,$*)/lag.tsv \
	  $(OUT)/ref/$(call refof,$*)/x.txt $@.lag $@.x $@.run $@.xs $@.xt $@.f > $@.tmp
	@rm -f $@.lag $@.x $@.run $@.xs $@.xt $@.f
	@mv $@.tmp $@

$(RESULTS)/failed.tsv: FORCE
	$(call failures,$(CASES),$@)

$(RESULTS)/convergence.tsv: $(wildcard $(ROWS))
	@mkdir -p $(@D)
	@{ printf 'case\tp\ttol\tmethod\twall_seconds\tsteps\trejected\trhs_evals\td_hat_peak\tphase_lag\tu_lat_mean\terr_d_hat_peak\terr_phase_lag\terr_u_lat_mean\terr_shape\terr_max\test_d_hat_peak\test_phase_lag\test_u_lat_mean\test_shape\test_max\treference\terr_dN_mean\test_dN_mean\testimate_seconds\n'; \
	  cat $(wildcard $(CENTRAL:%=$(OUT)/row/%.tsv)) /dev/null | sort -t "$$(printf '\t')" -k4,4 -k2,2n -k3,3gr; } > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

# The time of one velocity evaluation at each degree, measured on short runs (rkf45,
# no set-up evaluations), the least of three: a cost per evaluation less disturbed by
# other jobs than the single long runs.
BENCH_P = 6 8 10 12 16
$(RESULTS)/bench.tsv: | $(TOOLS)
	@mkdir -p $(@D) $(OUT)/bench
	@printf 'p\tseconds_per_eval\trhs_evals\n' > $@.tmp
	@for p in $(BENCH_P); do best=; \
	  $(MESH) -q -p $$p --height $(H) -o $(OUT)/bench/m$$p.h5; \
	  for k in 1 2 3; do \
	    $(STEP) -q --threads $(THREADS) --ca $(CA) --omega $(OM) --t-end 0.3 --tol 1e-6 --method rkf45 \
	      -o $(OUT)/bench/r$$p.h5 $(OUT)/bench/m$$p.h5 || exit 1; \
	    r=$$($(H5ATTRS) $(OUT)/bench/r$$p.h5 /run | $(AWK) -F'\t' '{ v[$$1] = $$2 } END { printf "%.6g\t%d", v["wall_seconds"] / v["rhs_evals"], v["rhs_evals"] }'); \
	    rm -f $(OUT)/bench/r$$p.h5; \
	    best=$$(printf '%s\n%s\n' "$$best" "$$r" | sort -g | $(AWK) 'NF { print; exit }'); \
	  done; printf '%s\t%s\n' $$p "$$best" >> $@.tmp; done
	@mv $@.tmp $@
	@echo "wrote $@"

$(RESULTS)/recommended.tsv: $(RESULTS)/convergence.tsv $(RESULTS)/bench.tsv $(HERE)/recommend.awk
	@$(AWK) -f $(HERE)/recommend.awk $(RESULTS)/bench.tsv $< > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

# The estimate against the true error, every case of every scene (estimate.awk).
$(RESULTS)/estimate.tsv: $(wildcard $(ROWS)) $(HERE)/estimate.awk
	@mkdir -p $(@D)
	@cat $(wildcard $(ROWS)) /dev/null | sort | $(AWK) -f $(HERE)/estimate.awk > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"
$(RESULTS)/estimate-vs-true.png: $(RESULTS)/estimate.tsv $(GPDIR)/convergence/estimate-vs-true.gp $(GPDIR)/shcap.gp | check-gnuplot
	@$(GNUPLOT) -e "dir='$(RESULTS)'; out='$@'; style='$(GPDIR)/shcap.gp'" $(GPDIR)/convergence/estimate-vs-true.gp
	@echo "wrote $@"

$(RESULTS)/series.tsv: $(RESULTS)/convergence.tsv
	@$(AWK) -F'\t' -v OFS='\t' 'NR > 1 { k = $$4 " p=" $$2; if (!(k in s)) { s[k] = ++n; key[n] = k } \
	  line[k] = line[k] $$0 "\n" } END { for (i = 1; i <= n; i++) printf "%s\n%s\n\n", key[i], line[key[i]] }' \
	  $< > $@.tmp
	@mv $@.tmp $@

# The same errors against wall time (x column 5) and against evaluations (column 8).
$(RESULTS)/error-vs-time.png $(RESULTS)/error-vs-evals.png: $(RESULTS)/error-vs-%.png: \
    $(RESULTS)/series.tsv $(GPDIR)/convergence/error-vs-time.gp $(GPDIR)/shcap.gp | check-gnuplot
	@$(GNUPLOT) -e "dir='$(RESULTS)'; out='$@'; style='$(GPDIR)/shcap.gp'; x='$*'" $(GPDIR)/convergence/error-vs-time.gp
	@echo "wrote $@"

$(RESULTS)/README-snippet.md: $(RESULTS)/convergence.tsv $(RESULTS)/recommended.tsv $(RESULTS)/failed.tsv \
    $(if $(filter 1,$(ESTIMATE)),$(RESULTS)/estimate.tsv) $(HERE)/snippet.sh
	@sh $(HERE)/snippet.sh $(RESULTS) "$(REF)" > $@.tmp
	@mv $@.tmp $@
	@echo "wrote $@"

clean:
	rm -rf $(RESULTS)
distclean: clean
	rm -rf $(OUT)
