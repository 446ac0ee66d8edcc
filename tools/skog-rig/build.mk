# skog-rig: the static, dynamic and contact-area tyre tests (SUNDIALS KINSOL
# and CVODE), docs/skog-rig.md. $(BUILD)/bin/skog-rig, and two cmocka tests
# that need SUNDIALS and so have their own rules here:
#   test_rig_equilibrium  KINSOL against bisection on the same curve
#   test_rig_dynamic      the CVODE rig settles to the static deflection
# Included by the top-level Makefile (after tools/shared and tools/rig-common).

SKOG_RIG       := $(BUILD)/bin/skog-rig
SKOG_RIG_BUILD := $(BUILD)/tools/skog-rig
SKOG_RIG_SRC   := $(sort $(wildcard tools/skog-rig/*.c))
SKOG_RIG_OBJ   := $(patsubst tools/skog-rig/%.c,$(SKOG_RIG_BUILD)/%.o,$(SKOG_RIG_SRC))
SKOG_RIG_CORE  := $(SKOG_RIG_BUILD)/rig_kinsol.o $(SKOG_RIG_BUILD)/rig_dynamic.o
SKOG_RIG_HDR   := $(wildcard tools/skog-rig/*.h) $(RIG_COMMON_HDR)
SKOG_RIG_CFLAGS := $(RIG_COMMON_INC) -Itools/skog-rig
# SUNDIALS ships no .pc files.
SUNDIALS_LIBS  := -lsundials_cvode -lsundials_kinsol -lsundials_nvecserial \
                  -lsundials_sunmatrixdense -lsundials_sunlinsoldense
SKOG_RIG_LIBS  := $(TOOLS_SHARED_A) $(LIB_A) $(SUNDIALS_LIBS) $(LIB_LIBS)

$(SKOG_RIG_BUILD)/%.o: tools/skog-rig/%.c $(SKOG_RIG_HDR)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(SKOG_RIG_CFLAGS) $(CFLAGS_ALL) -c $< -o $@

$(SKOG_RIG): $(SKOG_RIG_OBJ) $(RIG_COMMON_OBJ) $(TOOLS_SHARED_A) $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $(SKOG_RIG_OBJ) $(RIG_COMMON_OBJ) $(SKOG_RIG_LIBS)

# The unit tests link the rig's core and the shared objects; these rules win
# over the generic test rule.
$(BUILD)/tests/test_rig_equilibrium $(BUILD)/tests/test_rig_dynamic: $(BUILD)/tests/%: \
    tests/unit/%.c tests/unit/test_util.h $(SKOG_RIG_CORE) $(RIG_COMMON_OBJ) $(TOOLS_SHARED_A) $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(SKOG_RIG_CFLAGS) -Ilib/src -DRIG_TYRE_DIR='"$(abspath tyres)"' $(CFLAGS_ALL) \
	  $< $(SKOG_RIG_CORE) $(RIG_COMMON_OBJ) \
	  -o $@ $(LDFLAGS_ALL) $(SKOG_RIG_LIBS) -lcmocka

BINS += $(SKOG_RIG)
INSTALL_BIN += $(SKOG_RIG)
