# Skog: top-level build.
#
#   make demo      set-up, build, and the main job
#   make test      set-up, build, and every test (also under ASan + UBSan)
#   make deps      install the Debian packages that are missing
#   make all       libskog (static and shared), tools, test programs
#   make bench     speed figures, each beside its baseline
#   make fuzz      longer libFuzzer runs of every parser (FUZZ_SECONDS)
#   make checkabi  compare the ABI with the committed baseline (abi/)
#   make install   PREFIX=/usr/local DESTDIR=
#   make clean
#
# Parts add themselves by a build.mk in their folder (tools/*/, plugins/*/,
# tests/*/), so that a new tool or test needs no edit here.

PREFIX  ?= /usr/local
BINDIR  ?= $(PREFIX)/bin
LIBDIR  ?= $(PREFIX)/lib
INCDIR  ?= $(PREFIX)/include
DATADIR ?= $(PREFIX)/share
SKOG_DATADIR ?= $(DATADIR)/skog
JAVADIR ?= $(DATADIR)/java
PYTHONDIR ?= $(SKOG_DATADIR)/python
PKGCONFIGDIR ?= $(LIBDIR)/pkgconfig
DESTDIR ?=
BUILD   ?= build
SAN     ?=
CC      ?= cc
CXX     ?= c++
CLANG   ?= clang
FUZZ_SECONDS ?= 300

VERSION_H := lib/include/skog/version.h
version_field = $(shell sed -n 's/^\#define SKOG_VERSION_$(1) \([0-9][0-9]*\).*/\1/p' $(VERSION_H))
MAJOR   := $(call version_field,MAJOR)
MINOR   := $(call version_field,MINOR)
PATCH   := $(call version_field,PATCH)
VERSION := $(MAJOR).$(MINOR).$(PATCH)
SONAME  := libskog.so.$(MAJOR)

ifeq ($(SAN),1)
SANFLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer
endif

OPT        ?= -O2
WARN       := -Wall -Wextra -Werror
CPPFLAGS   += -Ilib/include -D_POSIX_C_SOURCE=200809L
CFLAGS_ALL := -std=c11 $(OPT) -g $(WARN) $(SANFLAGS)
CXXFLAGS_ALL := -std=c++17 $(OPT) -g $(WARN) $(SANFLAGS)
LDFLAGS_ALL := $(SANFLAGS)

CCD_CFLAGS := $(shell pkg-config --cflags ccd 2>/dev/null)
CCD_LIBS   := $(or $(shell pkg-config --libs ccd 2>/dev/null),-lccd)
LIB_LIBS   := $(CCD_LIBS) -lm

LIB_SRC := $(sort $(wildcard lib/src/*.c lib/src/text/*.c))
LIB_OBJ := $(patsubst lib/src/%.c,$(BUILD)/lib/%.o,$(LIB_SRC))
LIB_HDR := $(wildcard lib/include/skog/*.h) $(wildcard lib/src/*.h lib/src/text/*.h)
LIB_A   := $(BUILD)/lib/libskog.a
LIB_SO  := $(BUILD)/lib/libskog.so.$(VERSION)
# The TeimOrbit text module (lib/src/text/tir_text.h), for the tools that
# read the same grammar: its objects go into tools/shared's archive.
LIB_TEXT_OBJ := $(BUILD)/lib/text/tir_text.o $(BUILD)/lib/error_report.o
LIB_TEXT_INC := -Ilib/src/text

# What parts add: programs to build, unit tests, shell tests, benches.
BINS        :=
TEST_PROGS  := $(patsubst tests/unit/%.c,$(BUILD)/tests/%,$(sort $(wildcard tests/unit/test_*.c)))
TEST_SCRIPTS := $(sort $(wildcard tests/sh/test_*.sh))
BENCH_PROGS := $(patsubst tests/bench/%.c,$(BUILD)/bench/%,$(sort $(wildcard tests/bench/bench_*.c)))
FUZZ_SRC    := $(sort $(wildcard tests/fuzz/fuzz_*.c))
FUZZ_PROGS  := $(patsubst tests/fuzz/%.c,$(BUILD)/fuzz/%,$(FUZZ_SRC))
RESULTS     := $(BUILD)/test-results

# What parts install (make install; each build.mk adds its own):
#   INSTALL_BIN      programs, into $(BINDIR)
#   INSTALL_LIB      libraries and plug-ins, into $(LIBDIR)
#   INSTALL_HEADERS  headers, into $(INCDIR)/skog
#   INSTALL_PC       pkg-config templates (NAME.pc.in), into $(PKGCONFIGDIR)
#   INSTALL_DATA     DIR:FILE pairs, FILE into $(SKOG_DATADIR)/DIR
#   INSTALL_TARGETS  phony rules of a part's own, for anything else (each
#                    makes the folders it writes), and UNINSTALL_FILES
#                    what they install outside the folders above
INSTALL_BIN     :=
INSTALL_LIB     :=
INSTALL_HEADERS := $(wildcard lib/include/skog/*.h)
INSTALL_PC      := skog.pc.in
INSTALL_DATA    := $(foreach f,$(wildcard tyres/*.tir),tyres:$(f)) \
                   $(foreach f,$(wildcard tyres/measured/*.csv tyres/measured/README.md),tyres/measured:$(f)) \
                   $(foreach f,$(wildcard machines/*.machine),machines:$(f)) \
                   $(foreach f,$(wildcard soils/*.soil),soils:$(f)) \
                   $(foreach f,$(wildcard docs/examples/*.c),examples:$(f))
INSTALL_TARGETS :=
UNINSTALL_FILES :=

.PHONY: all lib deps test check unit san-unit sh-tests fuzz-smoke fuzz demo bench \
        checkabi abi-baseline install uninstall clean
.DEFAULT_GOAL := all

# Before the rules that list TEST_PROGS, BENCH_PROGS and BINS: the parts'
# additions must be in those lists when the prerequisites are read. The
# layers in order, each using only those before it: the library, the code
# the tools share (tools/shared, tools/rig-common, the LCM types and the
# telemetry module), then the programs, which use only what came before.
TOOLS_LAYERED := tools/shared/build.mk tools/rig-common/build.mk lcmtypes/build.mk tools/telemetry/build.mk
-include python/build.mk $(TOOLS_LAYERED) \
  $(sort $(filter-out $(TOOLS_LAYERED),$(wildcard tools/*/build.mk)) $(wildcard plugins/*/build.mk))

all: lib $(TEST_PROGS) $(BENCH_PROGS) bins
lib: $(LIB_A) $(BUILD)/lib/$(SONAME) $(BUILD)/lib/libskog.so

.PHONY: bins
bins: $(BINS)

deps:
	@sh scripts/deps.sh
	@sh python/pyenv.sh $(PYENV) python/requirements.txt

# --- the library -----------------------------------------------------------

$(BUILD)/lib/%.o: lib/src/%.c $(LIB_HDR)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CCD_CFLAGS) $(CFLAGS_ALL) -fPIC -fvisibility=hidden -c $< -o $@

$(LIB_A): $(LIB_OBJ)
	@rm -f $@
	ar rcs $@ $^

$(LIB_SO): $(LIB_OBJ) lib/libskog.map
	$(CC) -shared $(LDFLAGS_ALL) -Wl,-soname,$(SONAME) -Wl,--version-script=lib/libskog.map \
	  -Wl,--no-undefined -o $@ $(LIB_OBJ) $(LIB_LIBS)

$(BUILD)/lib/$(SONAME): $(LIB_SO)
	ln -sf $(notdir $<) $@
$(BUILD)/lib/libskog.so: $(BUILD)/lib/$(SONAME)
	ln -sf $(notdir $<) $@

# --- tests -------------------------------------------------------------------

TEST_LIBS := $(LIB_A) -lcmocka $(LIB_LIBS) -lpthread

$(BUILD)/tests/%: tests/unit/%.c $(wildcard tests/unit/*.h) $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Ilib/src $(CFLAGS_ALL) $< -o $@ $(LDFLAGS_ALL) $(TEST_LIBS)

$(BUILD)/bench/%: tests/bench/%.c $(wildcard tests/bench/*.h) $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Ilib/src $(CFLAGS_ALL) $< -o $@ $(LDFLAGS_ALL) $(LIB_A) $(LIB_LIBS) -lpthread

# make test: set-up first, then a fresh make that sees what deps installed.
test: deps
	@$(MAKE) --no-print-directory check

# Each stage's programs are built on every processor first (the build was
# half of make test on one), then its tests run one after another.
JOBS ?= $(shell nproc 2>/dev/null || echo 1)

check:
	@rm -f $(RESULTS)
	@$(MAKE) --no-print-directory -j$(JOBS) all
	@$(MAKE) --no-print-directory unit
	@$(MAKE) --no-print-directory -j$(JOBS) BUILD=$(BUILD)/san SAN=1 all
	@$(MAKE) --no-print-directory BUILD=$(BUILD)/san SAN=1 RESULTS=$(abspath $(RESULTS)) san-unit
	@$(MAKE) --no-print-directory sh-tests
	@$(MAKE) --no-print-directory RESULTS=$(abspath $(RESULTS)) python-tests
	@$(MAKE) --no-print-directory -j$(JOBS) $(FUZZ_PROGS)
	@$(MAKE) --no-print-directory fuzz-smoke
	@sh scripts/summary.sh $(RESULTS)

unit: all
	@echo "== unit tests"
	@mkdir -p $(BUILD)
	@sh scripts/run-tests.sh unit $(RESULTS) $(TEST_PROGS) || true

san-unit: all
	@echo "== unit tests under AddressSanitizer and UBSan"
	@mkdir -p $(BUILD)
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  sh scripts/run-tests.sh asan+ubsan $(RESULTS) $(TEST_PROGS) || true

sh-tests: all
	@echo "== command-line, ABI and install tests"
	@BUILD=$(abspath $(BUILD)) sh scripts/run-tests.sh shell $(RESULTS) $(TEST_SCRIPTS) || true

# --- fuzzing (clang's libFuzzer with ASan and UBSan) -------------------------

FUZZ_FLAGS := -g -O1 -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
FUZZ_LIB_OBJ := $(patsubst lib/src/%.c,$(BUILD)/fuzz/lib/%.o,$(LIB_SRC))
.SECONDARY: $(FUZZ_LIB_OBJ)

$(BUILD)/fuzz/lib/%.o: lib/src/%.c $(LIB_HDR)
	@mkdir -p $(@D)
	$(CLANG) -std=c11 $(CPPFLAGS) $(CCD_CFLAGS) $(FUZZ_FLAGS) -Wall -Wextra -c $< -o $@

# The tools' shared code, for the targets that fuzz a tool's parser.
FUZZ_TOOLS_OBJ := $(patsubst tools/shared/%.c,$(BUILD)/fuzz/tools-shared/%.o,$(TOOLS_SHARED_SRC))
.SECONDARY: $(FUZZ_TOOLS_OBJ)

$(BUILD)/fuzz/tools-shared/%.o: tools/shared/%.c $(TOOLS_SHARED_HDR)
	@mkdir -p $(@D)
	$(CLANG) -std=c11 $(CPPFLAGS) $(LIB_TEXT_INC) $(FUZZ_FLAGS) -Wall -Wextra -c $< -o $@

# A target, and a one-line runner beside it so that run-tests.sh can count
# it as a test.
# -MMD: a target that #includes a tool's sources is rebuilt when they change.
$(BUILD)/fuzz/%: tests/fuzz/%.c $(FUZZ_LIB_OBJ) $(FUZZ_TOOLS_OBJ) scripts/fuzz-run.sh
	$(CLANG) -std=c11 $(CPPFLAGS) -Ilib/src $(LIB_TEXT_INC) $(TOOLS_SHARED_INC) $(FUZZ_FLAGS) -fsanitize=fuzzer -MMD -MP -MF $@.d $< \
	  $(FUZZ_TOOLS_OBJ) $(FUZZ_LIB_OBJ) -o $@ $(LIB_LIBS)
	printf 'exec sh %s %s\n' $(abspath scripts/fuzz-run.sh) $(abspath $@) > $@.sh

-include $(addsuffix .d,$(FUZZ_PROGS))

# Each target over its seed corpus for a short run: a test of the parsers
# that make test runs; make fuzz runs them longer.
fuzz-smoke: $(FUZZ_PROGS)
	@echo "== fuzz targets, short runs"
	@FUZZ_SECONDS=$${FUZZ_SMOKE_SECONDS:-5} \
	  sh scripts/run-tests.sh fuzz $(RESULTS) $(addsuffix .sh,$(FUZZ_PROGS)) || true

fuzz: $(FUZZ_PROGS)
	@for f in $(FUZZ_PROGS); do echo "== $$(basename $$f), $(FUZZ_SECONDS) s"; \
	  FUZZ_SECONDS=$(FUZZ_SECONDS) sh $$f.sh >$$f.fuzz.log 2>&1 || { tail -n 40 $$f.fuzz.log; exit 1; }; done
	@sh scripts/fuzz-summary.sh $(FUZZ_PROGS)

# --- demo and bench ----------------------------------------------------------

demo: deps
	@$(MAKE) --no-print-directory all
	@$(MAKE) --no-print-directory run-demo

# The main job: the forwarder over track 5 (tools/skog-sim/build.mk).
.PHONY: run-demo
run-demo: run-forwarder-demo run-soil-demo

bench: all
	@for b in $(BENCH_PROGS); do echo "== $$(basename $$b)"; $$b || exit 1; done

# --- ABI ---------------------------------------------------------------------

ABI_BASELINE := abi/libskog.abi
ABIDIFF := abidiff --no-added-syms --headers-dir1 lib/include/skog --headers-dir2 lib/include/skog

checkabi: $(LIB_SO)
	@$(ABIDIFF) $(ABI_BASELINE) $(LIB_SO) && echo "checkabi: no ABI change against $(ABI_BASELINE)"

abi-baseline: $(LIB_SO)
	abidw --headers-dir lib/include/skog --no-corpus-path --out-file $(ABI_BASELINE) $(LIB_SO)

# --- install -----------------------------------------------------------------
# Every path in the .pc files is ${prefix}-relative, so that
# pkg-config --define-prefix relocates an installed tree.

pc_rel = $(patsubst $(PREFIX)%,$${prefix}%,$(1))
PC_SED := -e 's|@PREFIX@|$(PREFIX)|' -e 's|@LIBDIR@|$(call pc_rel,$(LIBDIR))|' \
          -e 's|@INCDIR@|$(call pc_rel,$(INCDIR))|' -e 's|@DATADIR@|$(call pc_rel,$(SKOG_DATADIR))|' \
          -e 's|@JAVADIR@|$(call pc_rel,$(JAVADIR))|' -e 's|@PYTHONDIR@|$(call pc_rel,$(PYTHONDIR))|' \
          -e 's|@VERSION@|$(VERSION)|'

install: lib $(INSTALL_BIN) $(INSTALL_LIB) $(INSTALL_HEADERS) $(INSTALL_PC) \
         $(foreach d,$(INSTALL_DATA),$(word 2,$(subst :, ,$(d)))) $(INSTALL_TARGETS)
	install -d $(DESTDIR)$(BINDIR) $(DESTDIR)$(LIBDIR) $(DESTDIR)$(INCDIR)/skog $(DESTDIR)$(PKGCONFIGDIR)
	install -m 644 $(INSTALL_HEADERS) $(DESTDIR)$(INCDIR)/skog/
	install -m 644 $(LIB_A) $(DESTDIR)$(LIBDIR)/
	install -m 755 $(LIB_SO) $(DESTDIR)$(LIBDIR)/
	ln -sf libskog.so.$(VERSION) $(DESTDIR)$(LIBDIR)/$(SONAME)
	ln -sf $(SONAME) $(DESTDIR)$(LIBDIR)/libskog.so
	$(if $(INSTALL_LIB),install -m 644 $(filter %.a,$(INSTALL_LIB)) $(DESTDIR)$(LIBDIR)/)
	$(if $(filter %.so,$(INSTALL_LIB)),install -m 755 $(filter %.so,$(INSTALL_LIB)) $(DESTDIR)$(LIBDIR)/)
	$(if $(INSTALL_BIN),install -m 755 $(INSTALL_BIN) $(DESTDIR)$(BINDIR)/)
	for p in $(INSTALL_PC); do \
	  sed $(PC_SED) $$p > $(DESTDIR)$(PKGCONFIGDIR)/$$(basename $$p .in) || exit 1; done
	for d in $(INSTALL_DATA); do \
	  install -d $(DESTDIR)$(SKOG_DATADIR)/$${d%%:*} && \
	  install -m 644 $${d#*:} $(DESTDIR)$(SKOG_DATADIR)/$${d%%:*}/ || exit 1; done

uninstall:
	rm -rf $(DESTDIR)$(INCDIR)/skog $(DESTDIR)$(SKOG_DATADIR)
	rm -f $(DESTDIR)$(LIBDIR)/libskog.* $(addprefix $(DESTDIR)$(LIBDIR)/,$(notdir $(INSTALL_LIB)))
	rm -f $(addprefix $(DESTDIR)$(BINDIR)/,$(notdir $(INSTALL_BIN)))
	rm -f $(addprefix $(DESTDIR)$(PKGCONFIGDIR)/,$(basename $(notdir $(INSTALL_PC))))
	rm -rf $(addprefix $(DESTDIR),$(UNINSTALL_FILES))

clean:
	rm -rf $(BUILD)
