# skog-sweep (docs/skog-sweep.md): a Python 3 program, standard library
# only, so "building" it is copying: $(BUILD)/bin/skog-sweep, and its
# package in $(BUILD)/lib/skog-sweep/skog_sweep, where the launcher looks
# (../lib/skog-sweep beside itself). It runs the skog-sim beside it.
# Included by the top-level Makefile; paths are from the top.

SKOG_SWEEP     := $(BUILD)/bin/skog-sweep
SKOG_SWEEP_PY  := $(sort $(wildcard tools/skog-sweep/skog_sweep/*.py))
SKOG_SWEEP_LIB := $(patsubst tools/skog-sweep/%,$(BUILD)/lib/skog-sweep/%,$(SKOG_SWEEP_PY))

BINS += $(SKOG_SWEEP)

# make install: the launcher into bin, its package where it looks
# (../lib/skog-sweep beside itself).
INSTALL_BIN     += $(SKOG_SWEEP)
INSTALL_TARGETS += install-skog-sweep
UNINSTALL_FILES += $(LIBDIR)/skog-sweep

.PHONY: install-skog-sweep
install-skog-sweep: $(SKOG_SWEEP_LIB)
	install -d $(DESTDIR)$(LIBDIR)/skog-sweep/skog_sweep
	install -m 644 $(SKOG_SWEEP_LIB) $(DESTDIR)$(LIBDIR)/skog-sweep/skog_sweep/

$(BUILD)/lib/skog-sweep/skog_sweep/%.py: tools/skog-sweep/skog_sweep/%.py
	@mkdir -p $(@D)
	cp $< $@

$(SKOG_SWEEP): tools/skog-sweep/skog-sweep $(SKOG_SWEEP_LIB)
	@mkdir -p $(@D)
	cp $< $@
	chmod 755 $@
