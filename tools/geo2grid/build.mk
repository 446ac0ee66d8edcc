# geo2grid: survey data to terrain grids (docs/geo2grid.md).
#
#   $(BUILD)/bin/geo2grid              the tool
#   $(BUILD)/tests/test_geo2grid_core  its unit tests (cmocka; in TEST_PROGS)
#   $(BUILD)/tests/test_geo2grid_bound surfaces that stay with the data
#   $(BUILD)/tests/test_geo2grid_crg   OpenCRG, text and binary
#   $(BUILD)/tests/test_geo2grid_tiles tile by tile against the whole survey
#   $(BUILD)/geo2grid/g2g_synth        surveys of analytic stone fields, and
#                                      grid errors against them (tests, bench)
#   $(BUILD)/tracks/track*.grid        the report's P10 tracks (tracks/*.job)
#   $(BUILD)/bench/bench_geo2grid      make bench: points per second and
#                                      memory beside gdal_grid
#
# The readers are plain C so that tests/fuzz/fuzz_geo2grid_*.c can include
# them; the gradient fit is C++ (Eigen); Qhull triangulates.

G2G_DIR     := tools/geo2grid
# its tests, their helpers (stone_field.c, g2g_synth.c) and data: one home
G2G_TESTS_DIR := tests/geo2grid
G2G_BUILD   := $(BUILD)/geo2grid
G2G_C_SRC   := $(filter-out $(G2G_DIR)/main.c,$(sort $(wildcard $(G2G_DIR)/*.c)))
G2G_CXX_SRC := $(sort $(wildcard $(G2G_DIR)/*.cpp))
G2G_OBJ     := $(patsubst $(G2G_DIR)/%.c,$(G2G_BUILD)/%.o,$(G2G_C_SRC)) \
               $(patsubst $(G2G_DIR)/%.cpp,$(G2G_BUILD)/%.o,$(G2G_CXX_SRC))
G2G_HDR     := $(wildcard $(G2G_DIR)/*.h) $(TOOLS_SHARED_HDR)
G2G_BIN     := $(BUILD)/bin/geo2grid
G2G_TEST    := $(BUILD)/tests/test_geo2grid_core
G2G_TEST_BOUND := $(BUILD)/tests/test_geo2grid_bound
G2G_TEST_CRG := $(BUILD)/tests/test_geo2grid_crg
G2G_TEST_TILES := $(BUILD)/tests/test_geo2grid_tiles
G2G_SYNTH   := $(G2G_BUILD)/g2g_synth
# Eigen's headers as system headers: their own warnings are not ours.
G2G_EIGEN   := $(patsubst -I%,-isystem %,$(or $(shell pkg-config --cflags eigen3 2>/dev/null),-I/usr/include/eigen3))
# GDAL (Debian libgdal-dev) for raster inputs and --geotiff.
G2G_GDAL_CFLAGS := $(or $(shell pkg-config --cflags gdal 2>/dev/null),-I/usr/include/gdal)
G2G_GDAL_LIBS   := $(or $(shell pkg-config --libs gdal 2>/dev/null),-lgdal)
G2G_LIBS    := $(TOOLS_SHARED_A) $(LIB_A) -lqhull_r $(G2G_GDAL_LIBS) $(LIB_LIBS) -lpthread

$(G2G_BUILD)/%.o: $(G2G_DIR)/%.c $(G2G_HDR) $(LIB_HDR)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(TOOLS_SHARED_INC) $(G2G_GDAL_CFLAGS) $(CFLAGS_ALL) -c $< -o $@

$(G2G_BUILD)/%.o: $(G2G_DIR)/%.cpp $(G2G_HDR)
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(G2G_EIGEN) $(CXXFLAGS_ALL) -c $< -o $@

$(G2G_BUILD)/tests/%.o: $(G2G_TESTS_DIR)/%.c $(wildcard $(G2G_TESTS_DIR)/*.h) $(G2G_HDR) $(LIB_HDR)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -I$(G2G_DIR) -Itests/unit $(CFLAGS_ALL) -c $< -o $@

$(G2G_BIN): $(G2G_BUILD)/main.o $(G2G_OBJ) $(TOOLS_SHARED_A) $(LIB_A)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS_ALL) -o $@ $(G2G_BUILD)/main.o $(G2G_OBJ) $(G2G_LIBS)

$(G2G_TEST): $(G2G_BUILD)/tests/test_geo2grid_core.o $(G2G_BUILD)/tests/stone_field.o $(G2G_OBJ) $(TOOLS_SHARED_A) $(LIB_A)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS_ALL) -o $@ $(filter %.o,$^) $(G2G_LIBS) -lcmocka

$(G2G_TEST_BOUND): $(G2G_BUILD)/tests/test_geo2grid_bound.o $(G2G_BUILD)/tests/stone_field.o $(G2G_OBJ) $(TOOLS_SHARED_A) $(LIB_A)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS_ALL) -o $@ $(filter %.o,$^) $(G2G_LIBS) -lcmocka

$(G2G_TEST_TILES): $(G2G_BUILD)/tests/test_geo2grid_tiles.o $(G2G_BUILD)/tests/stone_field.o $(G2G_OBJ) $(TOOLS_SHARED_A) $(LIB_A)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS_ALL) -o $@ $(filter %.o,$^) $(G2G_LIBS) -lcmocka

$(G2G_TEST_CRG): $(G2G_BUILD)/tests/test_geo2grid_crg.o $(G2G_OBJ) $(TOOLS_SHARED_A) $(LIB_A)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS_ALL) -o $@ $(filter %.o,$^) $(G2G_LIBS) -lcmocka

$(G2G_SYNTH): $(G2G_BUILD)/tests/g2g_synth.o $(G2G_BUILD)/tests/stone_field.o $(G2G_OBJ) $(TOOLS_SHARED_A) $(LIB_A)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS_ALL) -o $@ $(filter %.o,$^) $(G2G_LIBS)

# The report's tracks, converted by the tool just built (tracks/README.md).
G2G_TRACK_JOBS  := $(sort $(wildcard tracks/track*.job))
G2G_TRACK_GRIDS := $(patsubst tracks/%.job,$(BUILD)/tracks/%.grid,$(G2G_TRACK_JOBS))

$(BUILD)/tracks/%.grid: tracks/%.job tracks/codes.txt $(G2G_BIN)
	@mkdir -p $(@D)
	$(G2G_BIN) --quiet --friction-table tracks/codes.txt $$(cat tracks/$*.options 2>/dev/null) \
	  $< -o $@

.PHONY: tracks
tracks: $(G2G_TRACK_GRIDS)

# make bench runs every program in BENCH_PROGS: this one is a shell script.
G2G_BENCH := $(BUILD)/bench/bench_geo2grid
$(G2G_BENCH): tests/bench/bench_geo2grid.sh $(G2G_BIN) $(G2G_SYNTH)
	@mkdir -p $(@D)
	printf '#!/bin/sh\nexec sh %s %s\n' $(abspath tests/bench/bench_geo2grid.sh) $(abspath $(BUILD)) > $@
	chmod +x $@

BINS        += $(G2G_BIN) $(G2G_TEST) $(G2G_TEST_BOUND) $(G2G_TEST_CRG) $(G2G_TEST_TILES) $(G2G_SYNTH) $(G2G_TRACK_GRIDS) $(G2G_BENCH)
TEST_PROGS  += $(G2G_TEST) $(G2G_TEST_BOUND) $(G2G_TEST_CRG) $(G2G_TEST_TILES)

# make install: the tool, and the tracks (grids and the surveys they are
# made from) into $(SKOG_DATADIR)/tracks.
INSTALL_BIN  += $(G2G_BIN)
INSTALL_DATA += $(foreach f,$(G2G_TRACK_GRIDS) $(wildcard tracks/*.job tracks/*.are tracks/*.options) \
                  tracks/codes.txt tracks/README.md,tracks:$(f))
BENCH_PROGS += $(G2G_BENCH)

# The fuzz targets (tests/fuzz/fuzz_geo2grid_*.c) include the readers'
# sources; the top-level rule's -MMD rebuilds them when those change. The
# raster reader's target links GDAL.
$(BUILD)/fuzz/fuzz_geo2grid_gdal: CPPFLAGS += $(G2G_GDAL_CFLAGS)
$(BUILD)/fuzz/fuzz_geo2grid_gdal: LIB_LIBS += $(G2G_GDAL_LIBS)
