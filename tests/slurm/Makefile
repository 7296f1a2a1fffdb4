# A tiny study for tests/slurm/run-slurm-test.sh: four cases of a second or less each
# (p = 4, steady shear to t = 0.2, four capillary numbers), run through
# share/studies/study.mk like the real studies.  GNU make.  Run it from a scratch
# directory, so that out/ is made there:
#
#   cd SCRATCH && make -f .../tests/slurm/Makefile          the four runs, locally
#   cd SCRATCH && make -f .../tests/slurm/Makefile slurm    out/slurm/run.sbatch
HERE := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
include $(HERE)/../../share/studies/study.mk

CASES = $(foreach a,0.05 0.1 0.2 0.4,$(call case,$(a),0,2,4,1e-4,imex4,,0.2))
RUNS  = $(CASES:%=$(OUT)/run/%.h5)
SLURM_TARGETS = $(RUNS)
SLURM_TIME    = 00:05:00

.PHONY: all list
all: $(RUNS)
list:
	@for c in $(CASES); do echo $$c; done
