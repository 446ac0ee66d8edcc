# skog-track: test grids (flat, slope, one stone, a stony track) made by the
# library, for skog-sim's demo, tests and bench. $(BUILD)/bin/skog-track.
# Included by the top-level Makefile; paths are from the top.

SKOG_TRACK := $(BUILD)/bin/skog-track
BINS += $(SKOG_TRACK)
INSTALL_BIN += $(SKOG_TRACK)

SKOG_TRACK_SRC := tools/skog-track/skog_track.c tools/skog-track/stone_index.c

$(SKOG_TRACK): $(SKOG_TRACK_SRC) tools/skog-track/stone_index.h $(LIB_HDR) $(TOOLS_SHARED_HDR) $(TOOLS_SHARED_A) $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(TOOLS_SHARED_INC) $(CFLAGS_ALL) $(SKOG_TRACK_SRC) -o $@ $(LDFLAGS_ALL) $(TOOLS_SHARED_A) $(LIB_A) $(LIB_LIBS)

# make bench runs every program in BENCH_PROGS: this one is a shell script.
SKOG_TRACK_BENCH := $(BUILD)/bench/bench_skog_track
$(SKOG_TRACK_BENCH): tests/bench/bench_skog_track.sh $(SKOG_TRACK)
	@mkdir -p $(@D)
	printf '#!/bin/sh\nexec sh %s %s\n' $(abspath tests/bench/bench_skog_track.sh) $(abspath $(BUILD)) > $@
	chmod +x $@
BINS += $(SKOG_TRACK_BENCH)
BENCH_PROGS += $(SKOG_TRACK_BENCH)
