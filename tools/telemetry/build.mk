# Skog telemetry: the publishing module a simulator links, and two small
# tools of its own (docs/telemetry.md). Included by the top-level Makefile;
# paths are from the top.
#
#   $(SKOG_TELEMETRY_A)   libskog_telemetry.a (tools/telemetry/skog_telemetry.h)
#   $(TEL_DEMO)           skog-telemetry-demo: steps 8 default tyres on a
#                         stony grid and publishes, without skog-sim
#   $(TEL_LISTEN)         skog-telemetry-listen: a live subscriber for tests
#
# A part that publishes (skog-sim) compiles with $(SKOG_TELEMETRY_INC) and
# links $(SKOG_TELEMETRY_LIBS). The top-level Makefile reads this file with
# the shared tools code, before any program's; the tests that read what it
# wrote with skog-log's reader have their rules in tools/skog-log/build.mk.

ifndef SKOG_TELEMETRY_MK
SKOG_TELEMETRY_MK := 1

include lcmtypes/build.mk

TEL_DIR   := tools/telemetry
TEL_BUILD := $(BUILD)/tools/telemetry
TEL_HDR   := $(wildcard $(TEL_DIR)/*.h) $(LCMTYPES_STAMP) $(LIB_HDR) $(TOOLS_SHARED_HDR)

SKOG_TELEMETRY_A    := $(TEL_BUILD)/libskog_telemetry.a
SKOG_TELEMETRY_INC  := -I$(TEL_DIR) $(LCMTYPES_INC)
SKOG_TELEMETRY_LIBS := $(SKOG_TELEMETRY_A) $(LCMTYPES_A) $(LCM_LIBS) -lpthread -lm

TEL_DEMO   := $(BUILD)/bin/skog-telemetry-demo
TEL_LISTEN := $(BUILD)/bin/skog-telemetry-listen
TEL_DEMO_OBJ := $(TEL_BUILD)/demo_machine.o

BINS += $(SKOG_TELEMETRY_A) $(TEL_DEMO) $(TEL_LISTEN)

# make install: the module (skog-telemetry.pc) and its two programs.
INSTALL_BIN     += $(TEL_DEMO) $(TEL_LISTEN)
INSTALL_LIB     += $(SKOG_TELEMETRY_A)
INSTALL_HEADERS += $(TEL_DIR)/skog_telemetry.h
INSTALL_PC      += $(TEL_DIR)/skog-telemetry.pc.in

$(TEL_BUILD)/%.o: $(TEL_DIR)/%.c $(TEL_HDR)
	@mkdir -p $(@D)
	$(CC) $(CPPFLAGS) $(SKOG_TELEMETRY_INC) $(TOOLS_SHARED_INC) $(CFLAGS_ALL) -fPIC -c $< -o $@

# The installed module holds the one shared object it uses (tool_error.o),
# so that a host links it alone.
$(SKOG_TELEMETRY_A): $(TEL_BUILD)/skog_telemetry.o $(TEL_BUILD)/log_writer.o $(TEL_BUILD)/tcpq_probe.o \
                     $(TOOLS_SHARED_BUILD)/tool_error.o
	@rm -f $@
	ar rcs $@ $^

$(TEL_DEMO): $(TEL_BUILD)/telemetry_demo.o $(TEL_DEMO_OBJ) $(SKOG_TELEMETRY_A) $(TOOLS_SHARED_A) $(LCMTYPES_A) $(LIB_A)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $(filter %.o,$^) $(SKOG_TELEMETRY_LIBS) $(TOOLS_SHARED_A) $(LIB_A) $(LIB_LIBS)

$(TEL_LISTEN): $(TEL_BUILD)/telemetry_listen.o $(TOOLS_SHARED_A) $(LCMTYPES_A)
	@mkdir -p $(@D)
	$(CC) $(LDFLAGS_ALL) -o $@ $< $(TOOLS_SHARED_A) $(LCMTYPES_A) $(LCM_LIBS) -lm


endif
