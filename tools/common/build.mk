# Shared by skog-rig and skog-fit (docs/skog-rig.md, docs/skog-fit.md): the
# measured-table parser, the rig grounds, the static press, gnuplot PNGs,
# and skog-sim's outfile.c (temp + rename), compiled here as it is.
# Included by the top-level Makefile; paths are from the top.

RIG_COMMON_BUILD := $(BUILD)/tools/common
RIG_COMMON_SRC   := $(sort $(wildcard tools/common/*.c))
RIG_COMMON_OBJ   := $(patsubst tools/common/%.c,$(RIG_COMMON_BUILD)/%.o,$(RIG_COMMON_SRC)) \
                    $(RIG_COMMON_BUILD)/outfile.o
RIG_COMMON_HDR   := $(wildcard tools/common/*.h) tools/skog-sim/outfile.h $(LIB_HDR)

$(RIG_COMMON_BUILD)/%.o: tools/common/%.c $(RIG_COMMON_HDR)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS_ALL) -c $< -o $@

$(RIG_COMMON_BUILD)/outfile.o: tools/skog-sim/outfile.c tools/skog-sim/outfile.h
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS_ALL) -c $< -o $@
