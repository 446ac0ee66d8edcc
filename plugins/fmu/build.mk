# The tyre as an FMI 3.0 co-simulation FMU: $(BUILD)/fmu/skog_tyre.fmu
# (docs/hosts.md). The binary carries its own copy of libskog (the static
# library, hidden: only fmi3* is exported) and links the system libccd; the
# FMI headers are PyPI fmpy's (fmpy/c-code, in the build's venv), the
# model description is written by fmu_describe from the same variable
# table the binary uses. Included by the top-level Makefile; paths are from
# the top.
#
# Other parts may use: SKOG_FMU (the .fmu file).

SKOG_FMU       := $(BUILD)/fmu/skog_tyre.fmu
SKOG_FMU_TREE  := $(BUILD)/fmu/skog_tyre
SKOG_FMU_BUILD := $(BUILD)/plugins/fmu
SKOG_FMU_SRC   := plugins/fmu/fmu_access.c plugins/fmu/fmu_lifecycle.c plugins/fmu/fmu_log.c \
                  plugins/fmu/fmu_refuse.c plugins/fmu/fmu_variables.c
SKOG_FMU_OBJ   := $(patsubst plugins/fmu/%.c,$(SKOG_FMU_BUILD)/%.o,$(SKOG_FMU_SRC))
SKOG_FMU_SO    := $(SKOG_FMU_BUILD)/skog_tyre.so
SKOG_FMU_DESCRIBE := $(SKOG_FMU_BUILD)/fmu_describe
# The headers' folder, asked of the venv's fmpy when a rule runs.
SKOG_FMU_INC    = -I$(shell $(PYENV_PY) -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')
SKOG_FMU_RESOURCES := tyres/forestry_600_55_26.5_100kPa.tir tyres/forestry_600_55_26.5_200kPa.tir \
                      tyres/forestry_600_55_26.5_300kPa.tir

BINS += $(SKOG_FMU)
INSTALL_DATA += fmu:$(SKOG_FMU)
PYTHON_TESTS += plugins/fmu/tests

$(SKOG_FMU_BUILD)/%.o: plugins/fmu/%.c plugins/fmu/fmu_instance.h $(LIB_HDR) | $(PYENV_STAMP)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(SKOG_FMU_INC) -Iplugins/fmu $(CFLAGS_ALL) -fPIC -c $< -o $@

$(SKOG_FMU_SO): $(SKOG_FMU_OBJ) plugins/fmu/skog_tyre.map $(LIB_A)
	$(CC) -shared $(LDFLAGS_ALL) -Wl,--version-script=plugins/fmu/skog_tyre.map -Wl,--no-undefined \
	  -o $@ $(SKOG_FMU_OBJ) $(LIB_A) $(LIB_LIBS)

$(SKOG_FMU_DESCRIBE): plugins/fmu/fmu_describe.c $(SKOG_FMU_BUILD)/fmu_variables.o $(LIB_A)
	$(CC) $(CPPFLAGS) $(SKOG_FMU_INC) -Iplugins/fmu $(CFLAGS_ALL) $< $(SKOG_FMU_BUILD)/fmu_variables.o \
	  -o $@ $(LDFLAGS_ALL) $(LIB_A) $(LIB_LIBS)

# The archive: modelDescription.xml, binaries/x86_64-linux/, resources/
# (the shipped tyre files, so that tyreFile may name them bare). Zipped by
# the venv's Python (no zip tool needed); built in a scratch tree, renamed
# when whole.
$(SKOG_FMU): $(SKOG_FMU_SO) $(SKOG_FMU_DESCRIBE) $(SKOG_FMU_RESOURCES)
	rm -rf $(SKOG_FMU_TREE) && mkdir -p $(SKOG_FMU_TREE)/binaries/x86_64-linux $(SKOG_FMU_TREE)/resources
	$(SKOG_FMU_DESCRIBE) > $(SKOG_FMU_TREE)/modelDescription.xml
	cp $(SKOG_FMU_SO) $(SKOG_FMU_TREE)/binaries/x86_64-linux/skog_tyre.so
	cp $(SKOG_FMU_RESOURCES) $(SKOG_FMU_TREE)/resources/
	cd $(SKOG_FMU_TREE) && $(abspath $(PYENV_PY)) -m zipfile -c $(abspath $@).tmp \
	  modelDescription.xml binaries resources
	mv $@.tmp $@
