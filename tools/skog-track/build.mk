# skog-track: test grids (flat, slope, one stone, a stony track) made by the
# library, for skog-sim's demo, tests and bench. $(BUILD)/bin/skog-track.
# Included by the top-level Makefile; paths are from the top.

SKOG_TRACK := $(BUILD)/bin/skog-track
BINS += $(SKOG_TRACK)
INSTALL_BIN += $(SKOG_TRACK)

$(SKOG_TRACK): tools/skog-track/skog_track.c $(LIB_HDR) $(TOOL_UTIL_HDR) $(LIB_A) $(OUTSET_OBJ)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -I$(OUTSET_DIR) $(CFLAGS_ALL) $< -o $@ $(LDFLAGS_ALL) $(OUTSET_OBJ) $(LIB_A) $(LIB_LIBS)
