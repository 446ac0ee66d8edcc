# The rig code skog-rig and skog-fit share (docs/skog-rig.md,
# docs/skog-fit.md): the measured-table parser, the rig grounds, the static
# press, gnuplot PNGs of the rig's curves. Built on tools/shared (read
# before this file by the top-level Makefile). Paths are from the top.

RIG_COMMON_DIR   := tools/rig-common
RIG_COMMON_BUILD := $(BUILD)/tools/rig-common
RIG_COMMON_SRC   := $(sort $(wildcard $(RIG_COMMON_DIR)/*.c))
RIG_COMMON_OBJ   := $(patsubst $(RIG_COMMON_DIR)/%.c,$(RIG_COMMON_BUILD)/%.o,$(RIG_COMMON_SRC))
RIG_COMMON_HDR   := $(wildcard $(RIG_COMMON_DIR)/*.h) $(TOOLS_SHARED_HDR)
RIG_COMMON_INC   := -I$(RIG_COMMON_DIR) $(TOOLS_SHARED_INC) $(LIB_TEXT_INC)

$(RIG_COMMON_BUILD)/%.o: $(RIG_COMMON_DIR)/%.c $(RIG_COMMON_HDR)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(RIG_COMMON_INC) $(CFLAGS_ALL) -c $< -o $@

# The table parser's unit test includes rig_table.c whole (as its fuzz
# target does); this rule wins over the generic one, which links libskog
# alone.
$(BUILD)/tests/test_rig_table: tests/unit/test_rig_table.c tests/unit/test_util.h $(RIG_COMMON_HDR) \
                               $(RIG_COMMON_DIR)/rig_table.c $(TOOLS_SHARED_A) $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(RIG_COMMON_INC) $(CFLAGS_ALL) $< -o $@ $(LDFLAGS_ALL) $(TOOLS_SHARED_A) $(TEST_LIBS)
