# skog-sim, the forwarder simulator: $(BUILD)/bin/skog-sim, its unit test
# (tests/unit/test_forwarder.c, which needs ODE and libdl), and
# `make run-forwarder-demo`, the main job: the Valmet 840 over track 5 at
# 100 kPa without and with payload, plots and summaries in $(BUILD)/demo/.
# Included by the top-level Makefile; paths are from the top.
#
# skog-sim links the shared libskog (the same copy the ODE plug-in uses:
# terrain and tyre parameter objects cross between them) and loads the
# plug-in with dlopen, so it builds whether or not the plug-in does.

# LCM telemetry (--lcm) through tools/telemetry, when it is there (the
# top-level Makefile reads it before the programs).
ifdef SKOG_TELEMETRY_MK
SKOG_SIM_TEL_CFLAGS := -DSKOG_SIM_TELEMETRY=1 $(SKOG_TELEMETRY_INC)
SKOG_SIM_TEL_LIBS   := $(SKOG_TELEMETRY_LIBS)
SKOG_SIM_TEL_DEPS   := $(SKOG_TELEMETRY_A) $(LCMTYPES_A)
endif

SKOG_SIM          := $(BUILD)/bin/skog-sim
# skog-track (tools/skog-track/build.mk builds it) makes the demo's and the
# bench's stony track when track 5 is not there
SKOG_SIM_TRACK_TOOL := $(BUILD)/bin/skog-track
SKOG_SIM_SRC      := $(sort $(wildcard tools/skog-sim/*.c))
SKOG_SIM_OBJ      := $(patsubst tools/skog-sim/%.c,$(BUILD)/tools/skog-sim/%.o,$(SKOG_SIM_SRC))
SKOG_SIM_CORE_OBJ := $(filter-out $(BUILD)/tools/skog-sim/main.o,$(SKOG_SIM_OBJ))
SKOG_SIM_HDR      := $(wildcard tools/skog-sim/*.h) plugins/ode/skog_ode.h plugins/ode/skog_ode_heightfield.h \
                     $(TOOLS_SHARED_HDR) $(LIB_HDR)
SKOG_SIM_ODE_LIBS := $(or $(ODE_PLUGIN_LIBS),$(shell pkg-config --libs ode 2>/dev/null),-lode)
SKOG_SIM_CFLAGS   := -Itools/skog-sim $(TOOLS_SHARED_INC) $(LIB_TEXT_INC) -Iplugins/ode $(shell pkg-config --cflags ode 2>/dev/null) \
                     $(SKOG_SIM_TEL_CFLAGS)
SKOG_SIM_LIBS     := $(SKOG_SIM_TEL_LIBS) $(TOOLS_SHARED_A) -L$(BUILD)/lib -lskog $(SKOG_SIM_ODE_LIBS) -ldl -lm
# The plug-in skog-sim finds beside itself (../lib), when it is built.
SKOG_SIM_PLUGIN   := $(or $(SKOG_ODE_SO),$(BUILD)/lib/libskog_ode.so)

BINS += $(SKOG_SIM)
INSTALL_BIN += $(SKOG_SIM)

$(BUILD)/tools/skog-sim/%.o: tools/skog-sim/%.c $(SKOG_SIM_HDR)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(SKOG_SIM_CFLAGS) $(CFLAGS_ALL) -c $< -o $@

$(SKOG_SIM): $(SKOG_SIM_OBJ) $(BUILD)/lib/libskog.so $(TOOLS_SHARED_A) $(SKOG_SIM_TEL_DEPS)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $(SKOG_SIM_OBJ) $(SKOG_SIM_LIBS) -Wl,-rpath,'$$ORIGIN/../lib'

# The unit test links skog-sim's core (all but main.c) and finds the
# plug-in by its absolute path; this rule wins over the generic test rule.
$(BUILD)/tests/test_forwarder: tests/unit/test_forwarder.c tests/unit/test_util.h $(SKOG_SIM_CORE_OBJ) \
                               $(BUILD)/lib/libskog.so $(TOOLS_SHARED_A) $(SKOG_SIM_TEL_DEPS)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(SKOG_SIM_CFLAGS) $(CFLAGS_ALL) \
	  -DFORWARDER_PLUGIN='"$(abspath $(SKOG_SIM_PLUGIN))"' -DFORWARDER_TOP='"$(abspath .)"' \
	  $< $(SKOG_SIM_CORE_OBJ) -o $@ $(LDFLAGS_ALL) $(SKOG_SIM_LIBS) -lcmocka \
	  -Wl,-rpath,'$(abspath $(BUILD))/lib'

# --- the main job: the forwarder over track 5 ------------------------------
# Track 5 as geo2grid makes it from the survey when that rule exists (or the
# grid is already there); else a stony track made by the library
# (skog-track: 25 m x 5 m at 2 cm, 40 paraboloid stones 0.1-0.4 m high).
FORWARDER_DEMO_DIR := $(BUILD)/demo
ifneq ($(filter $(BUILD)/tracks/track5.grid,$(G2G_TRACK_GRIDS))$(wildcard $(BUILD)/tracks/track5.grid),)
FORWARDER_TRACK := $(BUILD)/tracks/track5.grid
else
FORWARDER_TRACK := $(FORWARDER_DEMO_DIR)/stony-track.grid
endif
FORWARDER_PAYLOAD ?= 12000
FORWARDER_SPEED   ?= 1.0
# the tyres on as many threads as the machine has cores (the results are
# bit-identical to one thread; only the wall time changes)
FORWARDER_THREADS ?= $(shell nproc 2>/dev/null || echo 1)
# --follow-line: a driver keeps the machine on the track's line, as the
# report's drivers did; held straight, it drifts off the 4.5 m wide track
FORWARDER_RUN = $(SKOG_SIM) --machine machines/valmet840.machine --track $(FORWARDER_TRACK) \
                --speed $(FORWARDER_SPEED) --follow-line --threads $(FORWARDER_THREADS) --quiet

$(FORWARDER_DEMO_DIR)/stony-track.grid: $(SKOG_SIM_TRACK_TOOL)
	@mkdir -p $(@D)
	$(SKOG_SIM_TRACK_TOOL) stones --length 25 --width 5 --cell 0.02 --count 40 --hmin 0.1 --hmax 0.4 --seed 5 -o $@

.PHONY: run-forwarder-demo
run-forwarder-demo: $(SKOG_SIM) $(SKOG_SIM_PLUGIN) $(FORWARDER_TRACK)
	@echo "== forwarder demo: Valmet 840 on $(FORWARDER_TRACK), 100 kPa, no payload and $(FORWARDER_PAYLOAD) kg"
	@mkdir -p $(FORWARDER_DEMO_DIR)
	$(FORWARDER_RUN) --payload 0 --csv $(FORWARDER_DEMO_DIR)/forwarder-no-payload.csv \
	  --summary $(FORWARDER_DEMO_DIR)/forwarder-no-payload.txt --plot $(FORWARDER_DEMO_DIR)/forwarder-no-payload
	$(FORWARDER_RUN) --payload $(FORWARDER_PAYLOAD) --csv $(FORWARDER_DEMO_DIR)/forwarder-payload.csv \
	  --summary $(FORWARDER_DEMO_DIR)/forwarder-payload.txt --plot $(FORWARDER_DEMO_DIR)/forwarder-payload
	@cat $(FORWARDER_DEMO_DIR)/forwarder-no-payload.txt $(FORWARDER_DEMO_DIR)/forwarder-payload.txt \
	  > $(FORWARDER_DEMO_DIR)/forwarder-summary.txt
	@sed -n '/^payload_kg/p;/^wheel/,/^mean_pressure/p;/^angle/,/^$$/p;/^real_time/p' \
	  $(FORWARDER_DEMO_DIR)/forwarder-summary.txt
	@echo "plots and summaries: $(FORWARDER_DEMO_DIR)/forwarder-*"

# The bench (make bench runs every $(BUILD)/bench/bench_*): links the core
# like the unit test; the track is track 5 when it is there at run time,
# else the bench makes the stony demo track with skog-track.
$(BUILD)/bench/bench_forwarder: tests/bench/bench_forwarder.c $(SKOG_SIM_CORE_OBJ) $(BUILD)/lib/libskog.so $(TOOLS_SHARED_A) \
                                $(SKOG_SIM_TRACK_TOOL) $(SKOG_SIM_TEL_DEPS)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(SKOG_SIM_CFLAGS) $(CFLAGS_ALL) \
	  -DFORWARDER_PLUGIN='"$(abspath $(SKOG_SIM_PLUGIN))"' -DFORWARDER_TOP='"$(abspath .)"' \
	  -DFORWARDER_BENCH_TRACK='"$(abspath $(BUILD))/tracks/track5.grid"' -Ilib/src \
	  -DFORWARDER_SKOG_TRACK='"$(abspath $(SKOG_SIM_TRACK_TOOL))"' \
	  $< $(SKOG_SIM_CORE_OBJ) -o $@ $(LDFLAGS_ALL) $(SKOG_SIM_LIBS) -Wl,-rpath,'$(abspath $(BUILD))/lib'

# --- soft ground (issue 12): the laden forwarder at 100 and 300 kPa on the
# same soft ground (the assumed forest soil over track 5), and the rut
# along the track under the last wheel of each side for both ------------------
SOIL_DEMO_SOIL := soils/forest_till_assumed.soil
SOIL_DEMO_300  := --tyre-set INFLATION_PRESSURE=300000 --tyre-set K1=39700 --tyre-set K2=294000 \
                  --tyre-set K_INTERRADIAL=29800 --tyre-set C_RADIAL=240
# The two runs side by side, one thread each: on two cores that ends
# sooner than each after the other on two threads (7.2 s against 11.0 s
# measured), and two threads each side by side would share the cores with
# the workers' spin-waits (8.5 s).
SOIL_DEMO_RUN   = $(FORWARDER_RUN) --threads 1 --payload $(FORWARDER_PAYLOAD) --distance 15 --soil $(SOIL_DEMO_SOIL)
.PHONY: run-soil-demo
run-soil-demo: $(SKOG_SIM) $(SKOG_SIM_PLUGIN) $(FORWARDER_TRACK)
	@echo "== soft ground: Valmet 840 with $(FORWARDER_PAYLOAD) kg on $(SOIL_DEMO_SOIL) over $(FORWARDER_TRACK), 100 and 300 kPa"
	@mkdir -p $(FORWARDER_DEMO_DIR)
	$(SOIL_DEMO_RUN) --summary $(FORWARDER_DEMO_DIR)/soil-100kPa.txt --rut $(FORWARDER_DEMO_DIR)/soil-100kPa.grid & \
	$(SOIL_DEMO_RUN) $(SOIL_DEMO_300) --summary $(FORWARDER_DEMO_DIR)/soil-300kPa.txt \
	  --rut $(FORWARDER_DEMO_DIR)/soil-300kPa.grid & wait
	@for p in 100 300; do echo "-- $$p kPa"; sed -n '/^soil /,/^soil_nodes/p' $(FORWARDER_DEMO_DIR)/soil-$${p}kPa.txt; done
	@cd $(FORWARDER_DEMO_DIR) && gnuplot -e "set terminal pngcairo size 1000,450 noenhanced; set output 'soil-rut-along-track.png'; \
	  set datafile separator ','; set xlabel 'x along the track (m)'; set ylabel 'rut depth (m)'; \
	  set title 'Rut under the last wheel of each side, $(FORWARDER_PAYLOAD) kg on $(notdir $(SOIL_DEMO_SOIL))'; \
	  plot 'soil-100kPa-profile.csv' using (strcol(1) eq 'rl2' ? \$$2 : 1/0):4 with lines title '100 kPa, left', \
	       'soil-100kPa-profile.csv' using (strcol(1) eq 'rr2' ? \$$2 : 1/0):4 with lines title '100 kPa, right', \
	       'soil-300kPa-profile.csv' using (strcol(1) eq 'rl2' ? \$$2 : 1/0):4 with lines title '300 kPa, left', \
	       'soil-300kPa-profile.csv' using (strcol(1) eq 'rr2' ? \$$2 : 1/0):4 with lines title '300 kPa, right'"
	@echo "soft ground: $(FORWARDER_DEMO_DIR)/soil-*kPa.txt, soil-*kPa.png (rut depth), soil-rut-along-track.png"
