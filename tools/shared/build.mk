# The code every tool shares, one small static library (libskog_tools.a):
#   tool_error.h    filling a skog_error
#   tool_gnuplot.h  running gnuplot on a script
#   tool_number.h   numbers from the command line and from files, whatever
#                   the locale
#   tool_progress.h a progress bar on a terminal (geo2grid, skog-fit)
#   tool_util.h     pi and splitmix64 (header-only)
#   outset.h        a run's outputs published together or not at all
# It depends on libskog's public headers and on the library's private text
# module (lib/src/text: the number grammar of every file, whatever the
# locale), whose objects the archive holds; programs depend on it, never
# the other way (the top-level Makefile reads this file before any tool's).
# Paths are from the top.

TOOLS_SHARED_DIR   := tools/shared
TOOLS_SHARED_BUILD := $(BUILD)/tools/shared
TOOLS_SHARED_SRC   := $(sort $(wildcard $(TOOLS_SHARED_DIR)/*.c))
TOOLS_SHARED_OBJ   := $(patsubst $(TOOLS_SHARED_DIR)/%.c,$(TOOLS_SHARED_BUILD)/%.o,$(TOOLS_SHARED_SRC))
TOOLS_SHARED_HDR   := $(wildcard $(TOOLS_SHARED_DIR)/*.h) $(wildcard lib/include/skog/*.h lib/src/text/*.h)
TOOLS_SHARED_INC   := -I$(TOOLS_SHARED_DIR)
TOOLS_SHARED_A     := $(TOOLS_SHARED_BUILD)/libskog_tools.a

# -fPIC: the telemetry module (an installed library) takes tool_error.o in.
$(TOOLS_SHARED_BUILD)/%.o: $(TOOLS_SHARED_DIR)/%.c $(TOOLS_SHARED_HDR)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(LIB_TEXT_INC) $(CFLAGS_ALL) -fPIC -c $< -o $@

$(TOOLS_SHARED_A): $(TOOLS_SHARED_OBJ) $(LIB_TEXT_OBJ)
	@rm -f $@
	ar rcs $@ $^
