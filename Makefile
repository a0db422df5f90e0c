# vtolnoise: eVTOL noise footprints as a Unix toolchain.  See README.md.
#
#   make            build everything into build/ (installs missing Debian packages)
#   make check      build and run all tests
#   make asan       the same tests under AddressSanitizer and UBSan (build-asan/)
#   make bench      benchmarks (bench/)
#   make demo       the paper's case study (out/)
#   make format     lay out the C files as .clang-format says (make check checks it)
#   make install    PREFIX=/usr/local DESTDIR=
#   make fuzz       every libFuzzer target (tests/fuzz) for FUZZ_TIME seconds each (clang)
#
# A stage is a top-level folder <stage>/ with <stage>/<stage>.c holding main;
# it may add <stage>/stage.mk (extra libraries: <stage>_LDLIBS, <stage>_CFLAGS,
# set with = so that pkg-config runs after tools/deps.sh has installed them)
# and <stage>/deps.txt (Debian packages).  Its tests are tests/<stage>/test_*.c
# (linked with the stage's objects but its main) and tests/<stage>/*.sh.
# The utility rec(1) is built the same way from rec/; tools/ holds the build
# and case-study scripts.

VERSION := 0.1.0
PREFIX ?= /usr/local
DESTDIR ?=
BUILD ?= build
CC ?= cc
OPTFLAGS ?= -O2 -g
WARNFLAGS := -Wall -Wextra -Wshadow -Wno-unused-parameter
ifeq ($(WERROR),1)
WARNFLAGS += -Werror
endif
SANFLAGS ?=
CFLAGS := -std=c11 $(OPTFLAGS) $(WARNFLAGS) $(SANFLAGS) $(EXTRA_CFLAGS)
CPPFLAGS := -D_GNU_SOURCE -DVTOL_VERSION='"$(VERSION)"' -Ilib
LDFLAGS := $(SANFLAGS) $(EXTRA_LDFLAGS)
LDLIBS := -lcsv -lm -lpthread

STAGES := $(patsubst %/,%,$(dir $(wildcard */stage.mk)))
STAGES += $(filter-out $(STAGES),$(foreach d,trajopt bemt hanson sphere beamtrace footprint,$(if $(wildcard $(d)/$(d).c),$(d))))

DEPLISTS := tools/deps.txt $(wildcard */deps.txt)
DEPSTAMP := $(BUILD)/.deps

LIB_SRCS := $(wildcard lib/*.c)
# lib/plot.c draws with cairo; a program that uses it links lib_LDLIBS.
lib_CFLAGS = $(shell pkg-config --cflags cairo fontconfig 2>/dev/null)
lib_LDLIBS = $(shell pkg-config --libs cairo fontconfig 2>/dev/null)
LIB_OBJS := $(patsubst %.c,$(BUILD)/%.o,$(LIB_SRCS)) $(BUILD)/gen/schema_table.o
LIBA := $(BUILD)/libvtol.a
SCHEMAS := $(sort $(wildcard schemas/*.schema))

# A stage folder whose main is not written yet builds its tests only.
BINS := $(addprefix $(BUILD)/bin/,$(foreach s,$(STAGES),$(if $(wildcard $(s)/$(s).c),$(s))))

LIB_TESTS := $(patsubst tests/lib/%.c,$(BUILD)/tests/lib/%,$(wildcard tests/lib/test_*.c))
FUZZ_REPLAY := $(BUILD)/tests/fuzz/replay_rec
MAN_PAGES := $(wildcard man/man1/*.1 man/man5/*.5 man/man7/*.7)

all: $(BINS)

$(DEPSTAMP): $(DEPLISTS) tools/deps.sh
	@sh tools/deps.sh $@ $(DEPLISTS)

$(BUILD)/gen/schema_table.c: $(SCHEMAS) tools/schemagen.awk | $(DEPSTAMP)
	@mkdir -p $(dir $@)
	awk -f tools/schemagen.awk $(SCHEMAS) > $@.tmp && mv $@.tmp $@

$(BUILD)/%.o: %.c | $(DEPSTAMP)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) $($(firstword $(subst /, ,$*))_CFLAGS) -MMD -MP -c -o $@ $<

$(BUILD)/gen/%.o: $(BUILD)/gen/%.c
	$(CC) $(CPPFLAGS) $(CFLAGS) -c -o $@ $<

$(LIBA): $(LIB_OBJS)
	@rm -f $@
	ar rcs $@ $^

# Stages and their unit tests.
-include $(wildcard */stage.mk)
define stage_rules
$(1)_OBJS := $$(patsubst %.c,$(BUILD)/%.o,$$(wildcard $(1)/*.c))
$(1)_CORE := $$(filter-out $(BUILD)/$(1)/$(1).o,$$($(1)_OBJS))
$(1)_TESTS := $$(patsubst tests/$(1)/%.c,$(BUILD)/tests/$(1)/%,$$(wildcard tests/$(1)/test_*.c))
$(BUILD)/bin/$(1): $$($(1)_OBJS) $(LIBA)
	@mkdir -p $$(dir $$@)
	$$(CC) $$(LDFLAGS) $$($(1)_CFLAGS) -o $$@ $$^ $$($(1)_LDLIBS) $$(LDLIBS)
$(BUILD)/tests/$(1)/%: tests/$(1)/%.c $$($(1)_CORE) $(LIBA) | $(DEPSTAMP)
	@mkdir -p $$(dir $$@)
	$$(CC) $$(CPPFLAGS) -I$(1) -Itests $$(CFLAGS) $$($(1)_CFLAGS) -o $$@ $$< $$($(1)_CORE) $(LIBA) $$(LDFLAGS) $$($(1)_LDLIBS) $$(LDLIBS)
STAGE_TESTS += $$($(1)_TESTS)
endef
$(foreach s,$(STAGES),$(eval $(call stage_rules,$(s))))

$(BUILD)/tests/lib/%: tests/lib/%.c $(LIBA) | $(DEPSTAMP)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) -Itests $(CFLAGS) $(lib_CFLAGS) -o $@ $< $(LIBA) $(LDFLAGS) $(lib_LDLIBS) $(LDLIBS)

$(FUZZ_REPLAY): tests/fuzz/replay.c tests/fuzz/fuzz_rec.c $(LIBA)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -o $@ tests/fuzz/replay.c tests/fuzz/fuzz_rec.c $(LIBA) $(LDFLAGS) $(LDLIBS)

TEST_BINS = $(LIB_TESTS) $(STAGE_TESTS) $(FUZZ_REPLAY) $(BUILD)/bench/gen_loads

$(BUILD)/bench/gen_loads: bench/gen_loads.c $(LIBA)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -o $@ $< $(LIBA) $(LDFLAGS) $(LDLIBS)
$(BUILD)/bench/read_bench: bench/read_bench.c $(LIBA)
	@mkdir -p $(dir $@)
	$(CC) $(CPPFLAGS) $(CFLAGS) -o $@ $< $(LIBA) $(LDFLAGS) $(LDLIBS)

check: all $(TEST_BINS)
	@BUILD=$(BUILD) sh tests/run

asan:
	T_FAIL_TIMEOUT=60 $(MAKE) check BUILD=build-asan OPTFLAGS='-O1 -g -fno-omit-frame-pointer' \
	    SANFLAGS='-fsanitize=address,undefined -fno-sanitize-recover=undefined'

bench: all $(BUILD)/bench/gen_loads $(BUILD)/bench/read_bench
	@BUILD=$(BUILD) sh bench/run

# lays out every C file as .clang-format says (tests/cli/style.sh checks it)
FORMAT_DIRS := lib rec trajopt bemt hanson bpm sphere beamtrace footprint bench tests
format: | $(DEPSTAMP)
	find $(FORMAT_DIRS) -name '*.[ch]' | xargs clang-format -i

demo: all
	@BUILD=$(BUILD) sh tools/demo.sh

# a sweep over pitch limits x cruise speeds (tools/sweep.mk): PITCH="5 10 15"
# SPEED="20 30 40", VEHICLE= MISSION= SCENE= AREAS=30,40,50,60 OUTDIR=out/sweep
sweep: all
	@$(MAKE) --no-print-directory -f tools/sweep.mk -j$$(nproc) BUILD=$(BUILD)

# the fuzz targets: their corpus replays (make check) and make fuzz
include tests/fuzz/fuzz.mk

install: all
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/vtolnoise/schemas
	install -m 755 $(BINS) $(DESTDIR)$(PREFIX)/bin/
	install -m 644 $(SCHEMAS) $(DESTDIR)$(PREFIX)/share/vtolnoise/schemas/
	for s in 1 5 7; do \
	    install -d $(DESTDIR)$(PREFIX)/share/man/man$$s; \
	    for f in man/man$$s/*.$$s; do [ -f "$$f" ] && install -m 644 $$f $(DESTDIR)$(PREFIX)/share/man/man$$s/; done; \
	done; true

clean:
	rm -rf build build-asan

.PHONY: all check asan bench demo sweep fuzz install clean format
.DELETE_ON_ERROR:

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
