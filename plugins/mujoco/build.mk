# The MuJoCo plug-in skog.tyre: $(BUILD)/lib/mujoco_plugin/libskog_mujoco.so
# (a folder of its own, for mj_loadAllPluginLibraries), linking the shared
# libskog beside it (rpath $ORIGIN/..) and MuJoCo's libmujoco.so.4.1.0, which
# the host has loaded. MuJoCo's headers and library are PyPI mujoco-core's,
# in the build's venv (python/build.mk); Debian's libmujoco predates plug-ins.
# Included by the top-level Makefile; paths are from the top.
#
# Other parts may use: SKOG_MUJOCO_SO, SKOG_MUJOCO_DIR (the plug-in's
# folder), MUJOCO_DIR (the venv's mujoco package folder: include/, the
# library), MUJOCO_CFLAGS, MUJOCO_LIBS (for hosts; with an rpath to it).

MUJOCO_LIBNAME  := libmujoco.so.4.1.0
MUJOCO_DIR       = $(shell $(PYENV_PY) -c 'import os, importlib.util as u; print(os.path.dirname(u.find_spec("mujoco").origin))')
MUJOCO_CFLAGS    = -I$(MUJOCO_DIR)/include
MUJOCO_LIBS      = -L$(MUJOCO_DIR) -l:$(MUJOCO_LIBNAME) -Wl,-rpath,$(MUJOCO_DIR)

SKOG_MUJOCO_DIR   := $(BUILD)/lib/mujoco_plugin
SKOG_MUJOCO_SO    := $(SKOG_MUJOCO_DIR)/libskog_mujoco.so
SKOG_MUJOCO_SRC   := plugins/mujoco/mj_config.c plugins/mujoco/mj_plugin.c plugins/mujoco/mj_wheel.c
SKOG_MUJOCO_OBJ   := $(patsubst plugins/mujoco/%.c,$(BUILD)/plugins/mujoco/%.o,$(SKOG_MUJOCO_SRC))
SKOG_MUJOCO_HDR   := plugins/mujoco/skog_mujoco.h plugins/mujoco/mj_wheel.h
SKOG_MUJOCO_HOST  := $(BUILD)/plugins/mujoco/example_host

BINS += $(SKOG_MUJOCO_SO) $(SKOG_MUJOCO_HOST)

$(BUILD)/plugins/mujoco/%.o: plugins/mujoco/%.c $(SKOG_MUJOCO_HDR) $(LIB_HDR) | $(PYENV_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Iplugins/mujoco $(MUJOCO_CFLAGS) $(CFLAGS_ALL) -fPIC -fvisibility=hidden \
	  -c $< -o $@

$(SKOG_MUJOCO_SO): $(SKOG_MUJOCO_OBJ) plugins/mujoco/skog_mujoco.map $(BUILD)/lib/libskog.so
	@mkdir -p $(@D)
	$(CC) -shared $(LDFLAGS_ALL) -Wl,-soname,libskog_mujoco.so \
	  -Wl,--version-script=plugins/mujoco/skog_mujoco.map -Wl,--no-undefined \
	  -Wl,-rpath,'$$ORIGIN/..' -o $@ $(SKOG_MUJOCO_OBJ) -L$(BUILD)/lib -lskog \
	  -L$(MUJOCO_DIR) -l:$(MUJOCO_LIBNAME) -lm

# The example host links MuJoCo only; the plug-in brings libskog.
$(SKOG_MUJOCO_HOST): plugins/mujoco/example_host.c plugins/mujoco/skog_mujoco.h $(SKOG_MUJOCO_SO)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Iplugins/mujoco $(MUJOCO_CFLAGS) $(CFLAGS_ALL) $< -o $@ $(LDFLAGS_ALL) \
	  $(MUJOCO_LIBS) -lm

# The plug-in's unit test (cmocka) loads it as a host does; it also calls
# libskog directly to check the plug-in's numbers. Wins over the pattern rule.
$(BUILD)/tests/test_mujoco_plugin: tests/unit/test_mujoco_plugin.c tests/unit/test_util.h \
                                   plugins/mujoco/skog_mujoco.h $(LIB_HDR) $(SKOG_MUJOCO_SO)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Iplugins/mujoco $(MUJOCO_CFLAGS) $(CFLAGS_ALL) \
	  -DSKOG_MJ_TEST_PLUGIN='"$(abspath $(SKOG_MUJOCO_SO))"' -DSKOG_MJ_TEST_TOP='"$(abspath .)"' \
	  $< -o $@ $(LDFLAGS_ALL) -L$(BUILD)/lib -lskog $(MUJOCO_LIBS) -lcmocka -lm \
	  -Wl,-rpath,'$(abspath $(BUILD))/lib'

# skog-mjsim: the forwarder of a machine file in MuJoCo (plugins/mujoco/forwarder),
# reading the machine with skog-sim's parser (machine.c, machine_bodies.c).
SKOG_MJSIM     := $(BUILD)/bin/skog-mjsim
SKOG_MJSIM_SRC := plugins/mujoco/forwarder/main.c plugins/mujoco/forwarder/fw_model.c
SKOG_MJSIM_OBJ := $(patsubst plugins/mujoco/forwarder/%.c,$(BUILD)/plugins/mujoco/forwarder/%.o,$(SKOG_MJSIM_SRC))
SKOG_MJSIM_MC  := $(BUILD)/tools/skog-sim/machine.o $(BUILD)/tools/skog-sim/machine_bodies.o
BINS += $(SKOG_MJSIM)

$(BUILD)/plugins/mujoco/forwarder/%.o: plugins/mujoco/forwarder/%.c plugins/mujoco/forwarder/fw_model.h \
                                       tools/skog-sim/machine.h plugins/mujoco/skog_mujoco.h | $(PYENV_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) -Iplugins/mujoco -Iplugins/mujoco/forwarder -Itools/skog-sim $(MUJOCO_CFLAGS) \
	  $(CFLAGS_ALL) -c $< -o $@

$(SKOG_MJSIM): $(SKOG_MJSIM_OBJ) $(SKOG_MJSIM_MC) $(TOOLS_SHARED_A) $(BUILD)/lib/libskog.so
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $(SKOG_MJSIM_OBJ) $(SKOG_MJSIM_MC) $(TOOLS_SHARED_A) -L$(BUILD)/lib -lskog $(MUJOCO_LIBS) -lm \
	  -Wl,-rpath,'$$ORIGIN/../lib'

# make install (the rules of the top-level Makefile): the plug-in in a
# folder of its own, $(LIBDIR)/mujoco_plugin, for mj_loadAllPluginLibraries
# (its rpath $ORIGIN/.. finds the installed libskog), and its header.
# skog-mjsim is not installed: it finds libmujoco in the build's venv.
INSTALL_HEADERS += plugins/mujoco/skog_mujoco.h
INSTALL_TARGETS += install-mujoco-plugin
UNINSTALL_FILES += $(LIBDIR)/mujoco_plugin

.PHONY: install-mujoco-plugin
install-mujoco-plugin: $(SKOG_MUJOCO_SO)
	install -d $(DESTDIR)$(LIBDIR)/mujoco_plugin
	install -m 755 $(SKOG_MUJOCO_SO) $(DESTDIR)$(LIBDIR)/mujoco_plugin/
