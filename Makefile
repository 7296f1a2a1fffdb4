# shcap: spectral boundary-integral simulation of a capsule near a wall in oscillating shear.
# Plain make: `make` builds, `make check` tests, `make demo` runs the default job.
include config.mk

# Where objects and tools go: the sanitizer and fuzzing builds use their own pair
# (make BUILD=build-asan BIN=bin-asan ...), so they never mix with the normal build.
BUILD     = build
BIN       = bin

LIB_SRC   = $(wildcard lib/*.c)
LIB_OBJ   = $(LIB_SRC:lib/%.c=$(BUILD)/lib/%.o)
LIB_HDR   = $(wildcard lib/*.h)
PUB_HDR   = $(filter-out %-internal.h,$(LIB_HDR))
TOOL_SRC  = $(wildcard cmd/shcap-*.c)
TOOLS     = $(TOOL_SRC:cmd/%.c=$(BIN)/%)
TOOL_OBJ  = $(BUILD)/cmd/tool.o
UNIT_SRC  = $(wildcard tests/unit/t-*.c)
UNIT      = $(UNIT_SRC:tests/unit/%.c=$(BUILD)/tests/%)
# Replays tests/fuzz/regress/ (inputs the fuzzer found) through the fuzz target's readers.
REPLAY    = $(BUILD)/tests/fuzz-replay
# Makes hostile files from good ones for the shell tests (SHCAP_TESTBIN).
CRAFT     = $(BUILD)/tests/craft
BENCH_SRC = $(wildcard tests/bench/*.c)
BENCH     = $(BENCH_SRC:tests/bench/%.c=$(BUILD)/bench/%)
MAN1      = $(wildcard man/man1/*.1)
MAN3      = $(wildcard man/man3/*.3)
MAN5      = $(wildcard man/man5/*.5)

.PHONY: all deps check test bench demo install uninstall clean lint-man unit \
        check-asan check-valgrind fuzz fuzz-build mutants
# Objects of the tools are intermediate to make; keep them so nothing rebuilds twice.
.SECONDARY:

all: $(BUILD)/libshcap.a $(TOOLS)

# Install missing -dev packages (Debian/Ubuntu) or say which are missing, then build.
deps:
	@sh share/install-deps.sh

$(BUILD)/libshcap.a: $(LIB_OBJ)
	$(AR) rcs $@ $(LIB_OBJ)

$(BUILD)/lib/%.o: lib/%.c $(LIB_HDR) config.mk
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

$(BUILD)/cmd/%.o: cmd/%.c cmd/tool.h $(LIB_HDR) config.mk
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

$(BIN)/%: $(BUILD)/cmd/%.o $(TOOL_OBJ) $(BUILD)/libshcap.a
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(TOOL_OBJ) $(BUILD)/libshcap.a $(LDLIBS)

$(BUILD)/tests/%: tests/unit/%.c tests/unit/tap.h tests/unit/surface.h tests/unit/scratch.h tests/unit/meshes.h $(BUILD)/libshcap.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Itests/unit $(CFLAGS) $(LDFLAGS) -o $@ $< $(BUILD)/libshcap.a $(LDLIBS)

$(REPLAY): tests/fuzz/fuzz-replay.c tests/fuzz/fuzz-read.c tests/fuzz/fuzz.h \
           tests/unit/tap.h $(BUILD)/libshcap.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Itests/unit -Itests/fuzz -DFUZZ_REPLAY \
	  -DFUZZ_REGRESS_DIR=\"$(CURDIR)/tests/fuzz/regress\" $(CFLAGS) $(LDFLAGS) -o $@ \
	  tests/fuzz/fuzz-replay.c tests/fuzz/fuzz-read.c $(BUILD)/libshcap.a $(LDLIBS)

$(CRAFT): tests/fuzz/craft.c $(BUILD)/libshcap.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(LDFLAGS) -o $@ tests/fuzz/craft.c $(BUILD)/libshcap.a $(LDLIBS)

$(BUILD)/bench/%: tests/bench/%.c tests/bench/bench.h tests/unit/surface.h $(BUILD)/libshcap.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Itests/unit $(CFLAGS) $(LDFLAGS) -o $@ $< $(BUILD)/libshcap.a $(LDLIBS)

# `make check` is the one test command: set-up, build, every test through prove.
check:
	@$(MAKE) -s deps
	@$(MAKE) all unit
	SHCAP_BIN=$(CURDIR)/$(BIN) SHCAP_TESTBIN=$(CURDIR)/$(BUILD)/tests \
	  prove -j2 $(UNIT) $(REPLAY) tests/t*.sh

unit: $(UNIT) $(REPLAY) $(CRAFT)

test: check

bench:
	@$(MAKE) -s deps
	@$(MAKE) all $(BENCH)
	@for b in $(BENCH); do $$b || exit 1; done

demo:
	@$(MAKE) -s deps
	@$(MAKE) all
	@sh share/demo.sh

# mutants: every small defect of tests/mutants.tsv (a file, a literal in it, its
# replacement, the tests that must catch it, the claim it breaks) put into a scratch
# copy of the tree in turn; each must make one of its tests fail (tests/mutants.sh).
# MUTANTS=name,name runs those alone. Not part of make check: it rebuilds and reruns
# tests once per mutant.
MUTANTS =

mutants:
	@$(MAKE) -s deps
	@$(MAKE) all unit
	@sh tests/mutants.sh $(MUTANTS)

# ---- hostile input: sanitizers, valgrind, fuzzing (none of them part of make check) ----
# check-asan: everything rebuilt in build-asan/ and bin-asan/ with AddressSanitizer and
# UndefinedBehaviorSanitizer, then the unit tests, the fuzz regressions and the shell
# tests against those binaries. Any report (leaks included) fails the test it is in.
SANITIZE = -fsanitize=address,undefined,float-cast-overflow -fno-omit-frame-pointer \
           -fno-sanitize-recover=all
SAN_ENV  = ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1 \
           UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

check-asan:
	@$(MAKE) -s deps
	@$(MAKE) BUILD=build-asan BIN=bin-asan CFLAGS='$(CFLAGS) $(SANITIZE)' \
	  LDFLAGS='$(LDFLAGS) $(SANITIZE)' all unit
	$(SAN_ENV) SHCAP_BIN=$(CURDIR)/bin-asan SHCAP_TESTBIN=$(CURDIR)/build-asan/tests prove -j2 \
	  $(UNIT:$(BUILD)/%=build-asan/%) $(REPLAY:$(BUILD)/%=build-asan/%) tests/t*.sh

# check-valgrind: the unit tests and the fuzz regressions under memcheck
# (tests/fuzz/valgrind.sh), no leak and no error allowed: each report fails its test.
# VALGRIND_SKIP names the tests left out: t-dynamics steps the capsule for a minute
# natively (hours under valgrind) through the same code that t-stokes, t-membrane and
# t-sphereop run; `make check-valgrind VALGRIND_SKIP=` runs it too.
VALGRIND_SKIP = t-dynamics

check-valgrind:
	@$(MAKE) -s deps
	@command -v valgrind >/dev/null 2>&1 || sh tests/fuzz/need.sh valgrind valgrind
	@$(MAKE) all unit
	OMP_NUM_THREADS=2 prove -j2 --exec 'sh tests/fuzz/valgrind.sh' \
	  $(filter-out $(VALGRIND_SKIP:%=$(BUILD)/tests/%),$(UNIT)) $(REPLAY)

# check-slurm: the studies' `make slurm` array job against a real single-node Slurm
# (tests/slurm/run-slurm-test.sh): installs slurm-wlm and munge if missing, starts
# munged, slurmctld and slurmd in a scratch directory, runs a 4-case study there with
# sbatch and compares it with plain make, then stops them. Root only (else skipped).
.PHONY: check-slurm
check-slurm:
	@$(MAKE) -s deps
	@$(MAKE) all
	SHCAP_BIN=$(CURDIR)/$(BIN) prove -v tests/slurm/run-slurm-test.sh

# fuzz: libFuzzer (clang) on the readers of shcap files, tests/fuzz/fuzz-read.c, for
# FUZZ_SECONDS in FUZZ_JOBS processes, from seeds written by the tools
# (tests/fuzz/mkcorpus.sh), the regression inputs and what earlier runs kept
# (build-fuzz/corpus). HDF5 1.10 itself crashes on some damaged files; so that those do
# not stop the search, the run goes on past every crash and tests/fuzz/triage.sh sorts
# the findings afterwards: faults in shcap's code fail `make fuzz` (minimise them with
# build-fuzz/fuzz-read -minimize_crash=1 FILE, add them to tests/fuzz/regress/, where
# make check replays them; name them *.todo.* while their fix is pending, and the
# triage counts faults at the same place as known); faults inside libhdf5 are listed
# and kept in build-fuzz/findings/hdf5/.
FUZZ_SECONDS = 60
FUZZ_JOBS    = 2
FUZZ_CC      = clang
FUZZ_CFLAGS  = -O1 -g -std=c11 -Wall -Wextra -Wno-unknown-pragmas -fno-omit-frame-pointer \
               -fsanitize=address,undefined -fno-sanitize-recover=all
# a malloc that the allocator cannot serve returns NULL, as glibc's does, instead of
# ASan stopping the process (HDF5 asks for sizes it decoded from the damaged file)
FUZZ_ENV     = ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
               UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
               LSAN_OPTIONS=suppressions=$(CURDIR)/tests/fuzz/lsan.supp
FUZZ_ARGS    = -timeout=20 -rss_limit_mb=2048 -dict=tests/fuzz/shcap.dict

fuzz-build:
	@$(MAKE) -s deps
	@command -v $(FUZZ_CC) >/dev/null 2>&1 || sh tests/fuzz/need.sh $(FUZZ_CC) clang
	@sh tests/fuzz/need.sh --fuzzer $(FUZZ_CC) libclang-rt-14-dev
	@$(MAKE) BUILD=build-fuzz BIN=bin-fuzz CC=$(FUZZ_CC) OPENMP= \
	  CFLAGS='$(FUZZ_CFLAGS) -fsanitize=fuzzer-no-link' LDFLAGS='$(FUZZ_CFLAGS)' \
	  build-fuzz/fuzz-read

fuzz: fuzz-build all
	rm -rf build-fuzz/seeds build-fuzz/findings
	sh tests/fuzz/mkcorpus.sh $(CURDIR)/$(BIN) build-fuzz/seeds
	@mkdir -p build-fuzz/corpus build-fuzz/findings
	$(FUZZ_ENV) build-fuzz/fuzz-read $(FUZZ_ARGS) -fork=$(FUZZ_JOBS) -ignore_crashes=1 \
	  -ignore_ooms=1 -ignore_timeouts=1 -max_total_time=$(FUZZ_SECONDS) \
	  -artifact_prefix=build-fuzz/findings/ build-fuzz/corpus build-fuzz/seeds \
	  tests/fuzz/regress 2>build-fuzz/fuzz.log || true
	@grep -q 'INFO: fuzzed for' build-fuzz/fuzz.log || { tail -20 build-fuzz/fuzz.log; exit 1; }
	@grep -E '^#[0-9]+: cov' build-fuzz/fuzz.log | tail -1
	$(FUZZ_ENV) sh tests/fuzz/triage.sh build-fuzz/fuzz-read build-fuzz/findings

$(BUILD)/fuzz-read: tests/fuzz/fuzz-read.c tests/fuzz/fuzz.h $(BUILD)/libshcap.a
	$(CC) $(CPPFLAGS) -Itests/fuzz $(CFLAGS) -fsanitize=fuzzer -o $@ tests/fuzz/fuzz-read.c \
	  $(BUILD)/libshcap.a $(LDLIBS)

# The HDF5 flavour and the flags a build would use, one "NAME = value" a line
# (tests/t0520-hdf5-flavour.sh checks them against crafted .pc files).
.PHONY: print-flags
print-flags:
	@echo 'HDF5_PC = $(HDF5_PC)'
	@echo 'CPPFLAGS = $(CPPFLAGS)'
	@echo 'CFLAGS = $(CFLAGS)'
	@echo 'LDFLAGS = $(LDFLAGS)'
	@echo 'LDLIBS = $(LDLIBS)'

lint-man:
	mandoc -Tlint -W warning $(MAN1) $(MAN3) $(MAN5)

# ---- installing and the release tarball ----
# Installing copies the built tree and writes nothing into it (shcap.pc is generated
# straight into its destination), so it can run beside a build of the same tree.
# Headers go to INCDIR/shcap (#include <shcap/sht.h>); man pages to MANDIR/man1 and
# man3 and man5, where man(1) and mandb(8) look; the gnuplot scripts to DATADIR/gnuplot;
# the Python reader of shcap files (share/python) to DATADIR/python, executable, so
# that PREFIX/share/shcap/python/shcap_files.py runs as it is or is imported from there.
.PHONY: dist distcheck
GNUPLOT   = $(wildcard share/gnuplot/*.gp)
PYTHON    = $(wildcard share/python/*.py)
PC_SED    = -e 's|@PREFIX@|$(PREFIX)|g' -e 's|@LIBDIR@|$(LIBDIR)|g' \
            -e 's|@INCDIR@|$(INCDIR)|g' -e 's|@DATADIR@|$(DATADIR)|g' \
            -e 's|@VERSION@|$(VERSION)|g' -e 's|@HDF5_PC@|$(HDF5_PC)|g' \
            -e 's|@HDF5_HL@|$(HDF5_HL)|g' -e 's|@SUNDIALS_LIBS@|$(SUNDIALS_LIBS)|g'

install: all
	mkdir -p $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR)/pkgconfig $(DESTDIR)$(INCDIR)/shcap \
	  $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man3 $(DESTDIR)$(MANDIR)/man5 \
	  $(DESTDIR)$(DATADIR)/gnuplot $(DESTDIR)$(DATADIR)/python
	cp -f $(TOOLS) $(DESTDIR)$(BINDIR)/
	cp -f $(BUILD)/libshcap.a $(DESTDIR)$(LIBDIR)/
	cp -f $(PUB_HDR) $(DESTDIR)$(INCDIR)/shcap/
	cp -f $(MAN1) $(DESTDIR)$(MANDIR)/man1/
	cp -f $(MAN3) $(DESTDIR)$(MANDIR)/man3/
	cp -f $(MAN5) $(DESTDIR)$(MANDIR)/man5/
	cp -f $(GNUPLOT) $(DESTDIR)$(DATADIR)/gnuplot/
	cp -f $(PYTHON) $(DESTDIR)$(DATADIR)/python/
	chmod 755 $(PYTHON:share/python/%=$(DESTDIR)$(DATADIR)/python/%)
	sed $(PC_SED) share/shcap.pc.in > $(DESTDIR)$(LIBDIR)/pkgconfig/shcap.pc

uninstall:
	rm -f $(TOOLS:$(BIN)/%=$(DESTDIR)$(BINDIR)/%) $(DESTDIR)$(LIBDIR)/libshcap.a \
	  $(DESTDIR)$(LIBDIR)/pkgconfig/shcap.pc
	rm -rf $(DESTDIR)$(INCDIR)/shcap
	rm -f $(MAN1:man/%=$(DESTDIR)$(MANDIR)/%) $(MAN3:man/%=$(DESTDIR)$(MANDIR)/%) \
	  $(MAN5:man/%=$(DESTDIR)$(MANDIR)/%)
	rm -f $(GNUPLOT:share/gnuplot/%=$(DESTDIR)$(DATADIR)/gnuplot/%)
	rm -f $(PYTHON:share/python/%=$(DESTDIR)$(DATADIR)/python/%)
	-rmdir $(DESTDIR)$(DATADIR)/gnuplot $(DESTDIR)$(DATADIR)/python $(DESTDIR)$(DATADIR) 2>/dev/null

# The release tarball: the files of the commit HEAD (git archive), so that it is
# exactly a commit; changes not committed are left out, with a warning.
DIST      = shcap-$(VERSION)

dist:
	@git rev-parse --verify -q HEAD >/dev/null || \
	  { echo "make dist: needs the git repository: it archives the commit HEAD" >&2; exit 1; }
	@n=$$(git status --porcelain | wc -l); [ "$$n" -eq 0 ] || \
	  echo "make dist: warning: $$n changed or untracked files are not in $(DIST).tar.gz," \
	    "which holds HEAD" >&2
	git archive --format=tar.gz --prefix=$(DIST)/ -o $(DIST).tar.gz.partial HEAD
	mv $(DIST).tar.gz.partial $(DIST).tar.gz

# Unpack the tarball in a scratch directory; there it must pass `make check` and
# install and uninstall cleanly. Slow (the whole test suite): not part of `make check`.
distcheck: dist
	@tmp=$$(mktemp -d "$${TMPDIR:-/tmp}/shcap-distcheck.XXXXXX") || exit 1; \
	trap 'rm -rf "$$tmp"' EXIT INT TERM; \
	gzip -dc $(DIST).tar.gz | (cd "$$tmp" && tar xf -) && \
	cd "$$tmp/$(DIST)" && $(MAKE) check && \
	$(MAKE) install DESTDIR="$$tmp/stage" && $(MAKE) uninstall DESTDIR="$$tmp/stage" && \
	left=$$(find "$$tmp/stage" ! -type d) && [ -z "$$left" ] || \
	  { echo "make distcheck: failed$${left:+; left installed: $$left}" >&2; exit 1; }; \
	echo "$(DIST).tar.gz: builds, passes make check, installs and uninstalls"

clean:
	rm -rf build bin build-asan bin-asan build-fuzz
