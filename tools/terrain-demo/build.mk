# The terrain demo: $(BUILD)/bin/skog-terrain-demo; `make run-terrain-demo`
# runs it, saving its grid under $(BUILD).
# Included by the top-level Makefile; paths are from the top.

TERRAIN_DEMO := $(BUILD)/bin/skog-terrain-demo
BINS += $(TERRAIN_DEMO)
INSTALL_BIN += $(TERRAIN_DEMO)

$(TERRAIN_DEMO): tools/terrain-demo/terrain_demo.c $(LIB_HDR) $(TOOLS_SHARED_HDR) $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(TOOLS_SHARED_INC) $(CFLAGS_ALL) $< -o $@ $(LDFLAGS_ALL) $(LIB_A) $(LIB_LIBS)

.PHONY: run-terrain-demo
run-terrain-demo: $(TERRAIN_DEMO)
	@echo "== terrain demo"
	@$(TERRAIN_DEMO) --seed 1 --save $(BUILD)/terrain-demo.grid
