# shcap: spectral boundary-integral simulation of a capsule near a wall in oscillating shear.
# Plain make: `make` builds, `make check` tests, `make demo` runs the default job.
include config.mk

LIB_SRC   = $(wildcard lib/*.c)
LIB_OBJ   = $(LIB_SRC:lib/%.c=build/lib/%.o)
LIB_HDR   = $(wildcard lib/*.h)
TOOL_SRC  = $(wildcard cmd/shcap-*.c)
TOOLS     = $(TOOL_SRC:cmd/%.c=bin/%)
TOOL_OBJ  = build/cmd/tool.o
UNIT_SRC  = $(wildcard tests/unit/t-*.c)
UNIT      = $(UNIT_SRC:tests/unit/%.c=build/tests/%)
BENCH_SRC = $(wildcard tests/bench/*.c)
BENCH     = $(BENCH_SRC:tests/bench/%.c=build/bench/%)
MAN1      = $(wildcard man/man1/*.1)
MAN5      = $(wildcard man/man5/*.5)

.PHONY: all deps check test bench demo install uninstall clean lint-man unit
# Objects of the tools are intermediate to make; keep them so nothing rebuilds twice.
.SECONDARY:

all: build/libshcap.a $(TOOLS)

# Install missing -dev packages (Debian/Ubuntu) or say which are missing, then build.
deps:
	@sh share/install-deps.sh

build/libshcap.a: $(LIB_OBJ)
	$(AR) rcs $@ $(LIB_OBJ)

build/lib/%.o: lib/%.c $(LIB_HDR) config.mk
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

build/cmd/%.o: cmd/%.c cmd/tool.h $(LIB_HDR) config.mk
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

bin/%: build/cmd/%.o $(TOOL_OBJ) build/libshcap.a
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS) -o $@ $< $(TOOL_OBJ) build/libshcap.a $(LDLIBS)

build/tests/%: tests/unit/%.c tests/unit/tap.h build/libshcap.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Itests/unit $(CFLAGS) $(LDFLAGS) -o $@ $< build/libshcap.a $(LDLIBS)

build/bench/%: tests/bench/%.c build/libshcap.a
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS) $(LDFLAGS) -o $@ $< build/libshcap.a $(LDLIBS)

# `make check` is the one test command: set-up, build, every test through prove.
check:
	@$(MAKE) -s deps
	@$(MAKE) all unit
	SHCAP_BIN=$(CURDIR)/bin prove -j2 $(UNIT) tests/t*.sh

unit: $(UNIT)

test: check

bench:
	@$(MAKE) -s deps
	@$(MAKE) all $(BENCH)
	@for b in $(BENCH); do $$b || exit 1; done

demo:
	@$(MAKE) -s deps
	@$(MAKE) all
	@sh share/demo.sh

lint-man:
	mandoc -Tlint -W warning $(MAN1) $(MAN5)

install: all
	mkdir -p $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR) $(DESTDIR)$(INCDIR)/shcap \
	  $(DESTDIR)$(MANDIR)/man1 $(DESTDIR)$(MANDIR)/man5
	cp $(TOOLS) $(DESTDIR)$(BINDIR)/
	cp build/libshcap.a $(DESTDIR)$(LIBDIR)/
	cp $(LIB_HDR) $(DESTDIR)$(INCDIR)/shcap/
	cp $(MAN1) $(DESTDIR)$(MANDIR)/man1/
	cp $(MAN5) $(DESTDIR)$(MANDIR)/man5/

uninstall:
	rm -f $(TOOLS:bin/%=$(DESTDIR)$(BINDIR)/%) $(DESTDIR)$(LIBDIR)/libshcap.a
	rm -rf $(DESTDIR)$(INCDIR)/shcap
	rm -f $(MAN1:man/%=$(DESTDIR)$(MANDIR)/%) $(MAN5:man/%=$(DESTDIR)$(MANDIR)/%)

clean:
	rm -rf build bin
