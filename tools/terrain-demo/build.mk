# The terrain demo: $(BUILD)/bin/skog-terrain-demo, and `make run-demo`
# (what `make demo` calls after building) runs it, saving its grid under
# $(BUILD). Other demos can join with `run-demo: run-their-demo`.
# Included by the top-level Makefile; paths are from the top.

TERRAIN_DEMO := $(BUILD)/bin/skog-terrain-demo
BINS += $(TERRAIN_DEMO)

$(TERRAIN_DEMO): tools/terrain-demo/terrain_demo.c $(LIB_HDR) $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(CFLAGS_ALL) $< -o $@ $(LDFLAGS_ALL) $(LIB_A) $(LIB_LIBS)

.PHONY: run-demo run-terrain-demo
run-demo: run-terrain-demo
run-terrain-demo: $(TERRAIN_DEMO)
	@echo "== terrain demo"
	@$(TERRAIN_DEMO) --seed 1 --save $(BUILD)/terrain-demo.grid
