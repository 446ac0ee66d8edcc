# skog-log: inspects LCM logs (docs/skog-log.md). $(BUILD)/bin/skog-log.
# Included by the top-level Makefile, after tools/telemetry/build.mk, whose
# tests read logs back with this reader and so have their rules here.
#
#   $(SL_CORE_OBJ)   everything but main.c: the bounded log reader, the
#                    type registry and decoder, the commands
#   tests/unit/test_skog_log*.c       linked with the core and the types
#   tests/fuzz/fuzz_skog_log_*.c      the core and the types, compiled by clang

ifndef SKOG_LOG_MK
SKOG_LOG_MK := 1

include lcmtypes/build.mk

SL_DIR      := tools/skog-log
SL_BUILD    := $(BUILD)/tools/skog-log
SL_CORE_SRC := $(filter-out $(SL_DIR)/main.c,$(sort $(wildcard $(SL_DIR)/*.c)))
SL_CORE_OBJ := $(patsubst $(SL_DIR)/%.c,$(SL_BUILD)/%.o,$(SL_CORE_SRC))
SL_HDR      := $(wildcard $(SL_DIR)/*.h) lcmtypes/skog_lcmtypes.h $(LCMTYPES_STAMP)
SKOG_LOG    := $(BUILD)/bin/skog-log

BINS += $(SKOG_LOG)
INSTALL_BIN += $(SKOG_LOG)

$(SL_BUILD)/%.o: $(SL_DIR)/%.c $(SL_HDR) $(TOOLS_SHARED_HDR)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -I$(SL_DIR) $(TOOLS_SHARED_INC) $(LCMTYPES_INC) $(CFLAGS_ALL) -c $< -o $@

$(SKOG_LOG): $(SL_BUILD)/main.o $(SL_CORE_OBJ) $(TOOLS_SHARED_A) $(LCMTYPES_A)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $(SL_BUILD)/main.o $(SL_CORE_OBJ) $(TOOLS_SHARED_A) $(LCMTYPES_A) $(LCM_LIBS) -lm

# Unit tests of the reader and decoder (they encode with lcm-gen's C).
$(BUILD)/tests/test_skog_log%: tests/unit/test_skog_log%.c tests/unit/test_util.h $(SL_CORE_OBJ) \
                               $(LCMTYPES_A)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -I$(SL_DIR) $(LCMTYPES_INC) $(CFLAGS_ALL) $< -o $@ $(LDFLAGS_ALL) \
	  $(SL_CORE_OBJ) $(LCMTYPES_A) $(LCM_LIBS) -lcmocka -lm

# The fuzz targets (tests/fuzz/fuzz_skog_log.h: info, stats, plot, csv, decode): the
# core and the types compiled by clang. This rule wins over the generic
# one, which links libskog alone.
$(BUILD)/fuzz/fuzz_skog_log_%: tests/fuzz/fuzz_skog_log_%.c tests/fuzz/fuzz_skog_log.h $(SL_CORE_SRC) $(SL_HDR) \
                               $(LCMTYPES_STAMP) scripts/fuzz-run.sh
	@mkdir -p $(@D)
	$(CLANG) -std=c11 $(CPPFLAGS) -I$(SL_DIR) $(LCMTYPES_INC) $(FUZZ_FLAGS) -Wno-cast-function-type \
	  -DFUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION -fsanitize=fuzzer $< $(SL_CORE_SRC) $(LCMTYPES_GEN_C) -o $@ $(LCM_LIBS) -lm
	printf 'exec sh %s %s\n' $(abspath scripts/fuzz-run.sh) $(abspath $@) > $@.sh

# tools/telemetry's unit tests and bench: the module, the demo machine,
# this reader (to read back what was written) and libskog. These rules win over
# the generic ones, which link libskog alone.
TEL_TEST_DEPS := $(TEL_DEMO_OBJ) $(SKOG_TELEMETRY_A) $(TOOLS_SHARED_A) $(SL_CORE_OBJ) $(LCMTYPES_A) $(LIB_A)
TEL_TEST_LIBS := $(TEL_DEMO_OBJ) $(SL_CORE_OBJ) $(SKOG_TELEMETRY_LIBS) $(TOOLS_SHARED_A) $(LIB_A) $(LIB_LIBS) -lpthread

$(BUILD)/tests/test_telemetry%: tests/unit/test_telemetry%.c tests/unit/test_util.h $(TEL_TEST_DEPS)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Ilib/src -I$(SL_DIR) $(SKOG_TELEMETRY_INC) $(CFLAGS_ALL) $< -o $@ \
	  $(LDFLAGS_ALL) $(TEL_TEST_LIBS) -lcmocka

$(BUILD)/bench/bench_telemetry: tests/bench/bench_telemetry.c $(TEL_TEST_DEPS)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -I$(SL_DIR) $(SKOG_TELEMETRY_INC) $(CFLAGS_ALL) $< -o $@ \
	  $(LDFLAGS_ALL) $(TEL_TEST_LIBS)

endif
