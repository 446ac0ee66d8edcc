# The ODE force plug-in: $(BUILD)/lib/libskog_ode.so, beside the libskog.so
# it links (rpath $ORIGIN), and the example host that embeds it.
# Included by the top-level Makefile; paths are from the top.
#
# Other parts may use: SKOG_ODE_SO (the plug-in), ODE_PLUGIN_CFLAGS and
# ODE_PLUGIN_LIBS (what pkg-config says for ODE), SKOG_ODE_INC (-I for
# skog_ode.h).

ODE_PLUGIN_CFLAGS := $(shell pkg-config --cflags ode 2>/dev/null)
ODE_PLUGIN_LIBS   := $(or $(shell pkg-config --libs ode 2>/dev/null),-lode)
SKOG_ODE_INC      := -Iplugins/ode

SKOG_ODE_SO   := $(BUILD)/lib/libskog_ode.so
SKOG_ODE_SRC  := plugins/ode/ode_entry.c plugins/ode/ode_error.c plugins/ode/ode_instance.c \
                 plugins/ode/ode_step.c plugins/ode/ode_threads.c
SKOG_ODE_OBJ  := $(patsubst plugins/ode/%.c,$(BUILD)/plugins/ode/%.o,$(SKOG_ODE_SRC))
SKOG_ODE_HDR  := plugins/ode/skog_ode.h plugins/ode/skog_ode_heightfield.h plugins/ode/ode_instance.h
SKOG_ODE_HOST := $(BUILD)/plugins/ode/example_host

BINS += $(SKOG_ODE_SO) $(SKOG_ODE_HOST)

# make install: the plug-in beside libskog (its rpath is $ORIGIN), its
# header, skog-ode.pc, and the example host's source.
INSTALL_LIB     += $(SKOG_ODE_SO)
INSTALL_HEADERS += plugins/ode/skog_ode.h plugins/ode/skog_ode_heightfield.h
INSTALL_PC      += plugins/ode/skog-ode.pc.in
INSTALL_DATA    += examples:plugins/ode/example_host.c

$(BUILD)/plugins/ode/%.o: plugins/ode/%.c $(SKOG_ODE_HDR) $(LIB_HDR)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(SKOG_ODE_INC) $(ODE_PLUGIN_CFLAGS) $(CFLAGS_ALL) -fPIC -fvisibility=hidden \
	  -c $< -o $@

# The shared libskog and libode, never a static copy; only the entry symbol
# is exported (the version script hides everything else).
$(SKOG_ODE_SO): $(SKOG_ODE_OBJ) plugins/ode/skog_ode.map $(BUILD)/lib/libskog.so
	$(CC) -shared $(LDFLAGS_ALL) -Wl,-soname,libskog_ode.so \
	  -Wl,--version-script=plugins/ode/skog_ode.map -Wl,--no-undefined -Wl,-rpath,'$$ORIGIN' \
	  -o $@ $(SKOG_ODE_OBJ) -L$(BUILD)/lib -lskog $(ODE_PLUGIN_LIBS) -lpthread -lm

# The host links libskog itself (shared: the same copy as the plug-in's) and
# loads the plug-in with dlopen.
$(SKOG_ODE_HOST): plugins/ode/example_host.c plugins/ode/skog_ode.h $(LIB_HDR) $(SKOG_ODE_SO)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(SKOG_ODE_INC) $(ODE_PLUGIN_CFLAGS) $(CFLAGS_ALL) $< -o $@ $(LDFLAGS_ALL) \
	  -L$(BUILD)/lib -lskog $(ODE_PLUGIN_LIBS) -ldl -lm -Wl,-rpath,'$$ORIGIN/../../lib'

# The plug-in's unit test needs ODE, libdl and the shared libskog, which the
# generic test rule does not link; this rule wins over the pattern rule.
# tests/unit/test_ode_plugin.c is already in TEST_PROGS by the glob.
$(BUILD)/tests/test_ode_plugin: tests/unit/test_ode_plugin.c tests/unit/test_util.h \
                                plugins/ode/skog_ode.h $(LIB_HDR) $(SKOG_ODE_SO)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(SKOG_ODE_INC) $(ODE_PLUGIN_CFLAGS) $(CFLAGS_ALL) \
	  -DSKOG_ODE_TEST_PLUGIN='"$(abspath $(SKOG_ODE_SO))"' $< -o $@ $(LDFLAGS_ALL) \
	  -L$(BUILD)/lib -lskog $(ODE_PLUGIN_LIBS) -lcmocka -ldl -lm -Wl,-rpath,'$(abspath $(BUILD))/lib'
