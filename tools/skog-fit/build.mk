# skog-fit: fits K1, K2, K_INTERRADIAL, CONTACT_HALF_WIDTH and
# SUPERELLIPSE_N to measured tables by Levenberg-Marquardt on Eigen
# (docs/skog-fit.md). $(BUILD)/bin/skog-fit; C++17, the model through
# libskog, tools/rig-common and tools/shared.

SKOG_FIT       := $(BUILD)/bin/skog-fit
SKOG_FIT_BUILD := $(BUILD)/tools/skog-fit
SKOG_FIT_SRC   := $(sort $(wildcard tools/skog-fit/*.cpp))
SKOG_FIT_OBJ   := $(patsubst tools/skog-fit/%.cpp,$(SKOG_FIT_BUILD)/%.o,$(SKOG_FIT_SRC))
SKOG_FIT_HDR   := $(wildcard tools/skog-fit/*.hpp) $(RIG_COMMON_HDR)
# Eigen's headers as system headers: their own warnings are not ours.
SKOG_FIT_EIGEN := $(patsubst -I%,-isystem %,$(or $(shell pkg-config --cflags eigen3 2>/dev/null),-I/usr/include/eigen3))

$(SKOG_FIT_BUILD)/%.o: tools/skog-fit/%.cpp $(SKOG_FIT_HDR)
	@mkdir -p $(@D)
	$(CXX) $(CPPFLAGS) $(RIG_COMMON_INC) $(SKOG_FIT_EIGEN) $(CXXFLAGS_ALL) -c $< -o $@

$(SKOG_FIT): $(SKOG_FIT_OBJ) $(RIG_COMMON_OBJ) $(TOOLS_SHARED_A) $(LIB_A)
	@mkdir -p $(@D)
	$(CXX) $(LDFLAGS_ALL) -o $@ $(SKOG_FIT_OBJ) $(RIG_COMMON_OBJ) $(TOOLS_SHARED_A) $(LIB_A) $(LIB_LIBS)

BINS += $(SKOG_FIT)
INSTALL_BIN += $(SKOG_FIT)
