# Shared by skog-rig and skog-fit (docs/skog-rig.md, docs/skog-fit.md): the
# measured-table parser, the rig grounds, the static press, gnuplot PNGs;
# and by every tool that writes files: outset.c, a run's outputs published
# together or not at all ($(OUTSET_OBJ), with -I$(OUTSET_DIR)); and
# tool_util.h (pi, splitmix64), header-only, for any tool (-I$(TOOL_UTIL_DIR)).
# Included by the top-level Makefile; paths are from the top.

RIG_COMMON_BUILD := $(BUILD)/tools/common
RIG_COMMON_SRC   := $(sort $(wildcard tools/common/*.c))
RIG_COMMON_OBJ   := $(patsubst tools/common/%.c,$(RIG_COMMON_BUILD)/%.o,$(RIG_COMMON_SRC))
RIG_COMMON_HDR   := $(wildcard tools/common/*.h) $(LIB_HDR)
OUTSET_DIR       := tools/common
OUTSET_OBJ       := $(RIG_COMMON_BUILD)/outset.o
TOOL_UTIL_DIR    := tools/common
TOOL_UTIL_HDR    := tools/common/tool_util.h

$(RIG_COMMON_BUILD)/%.o: tools/common/%.c $(RIG_COMMON_HDR)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS_ALL) -c $< -o $@
