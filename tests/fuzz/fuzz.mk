# tests/fuzz/fuzz.mk: the fuzz targets tests/fuzz/fuzz_<name>.c (included by
# the Makefile).
#
# `make check` builds each target with tests/fuzz/replay.c (the compiler and
# flags of the build) and tests/run replays its corpus tests/fuzz/corpus_<name>/.
# `make fuzz` builds each with libFuzzer, ASan and UBSan (clang, into
# $(BUILD)/fuzz/) and runs them one after the other:
#
#   make fuzz [FUZZ_TIME=60] [FUZZ_TARGETS='stl scene'] [FUZZ_FLAGS='-fork=1 -ignore_crashes=1']
#
# each for FUZZ_TIME seconds, from its corpus; new inputs go to
# $(BUILD)/fuzz/corpus_<name>/, findings (libFuzzer's crash-, timeout-, oom-
# files) to $(BUILD)/fuzz/findings/, the logs to $(BUILD)/fuzz-logs/<name>.log.
# An input a target spends more than FUZZ_TIMEOUT seconds on is a hang
# (a stage's child: FUZZ_STAGE_TIMEOUT, 10 s).  Fails if a target found
# something.

FUZZ_TIME ?= 60
FUZZ_TIMEOUT ?= 15
FUZZ_FLAGS ?=
FUZZ_CC ?= clang
FUZZ_NAMES := $(patsubst tests/fuzz/fuzz_%.c,%,$(wildcard tests/fuzz/fuzz_*.c))
FUZZ_TARGETS ?= $(FUZZ_NAMES)

# What a target links besides lib/: the stage folder it draws on (for its
# headers, flags and libraries) and the sources there; a stage's main
# (<stage>/<stage>.c) is built with main renamed <stage>_main.
fuzz_DIR_scene := beamtrace
fuzz_SRCS_scene := $(wildcard beamtrace/scene*.c) beamtrace/material.c
fuzz_DIR_dem := beamtrace
fuzz_SRCS_dem := $(fuzz_SRCS_scene)
fuzz_DIR_bemt := bemt
fuzz_SRCS_bemt := $(wildcard bemt/*.c)
fuzz_DIR_hanson := hanson
fuzz_SRCS_hanson := $(wildcard hanson/*.c)
fuzz_DIR_beamtrace := beamtrace
fuzz_SRCS_beamtrace := $(wildcard beamtrace/*.c)

FUZZ_ROOT_DEF := -DFUZZ_ROOT='"$(CURDIR)"'
fuzz_main = $(filter $(1)/$(1).c,$(fuzz_SRCS_$(2)))

# The replays (the record reader's, replay_rec, is the Makefile's).
define fuzz_replay_rules
fuzz_ROBJS_$(1) := $$(patsubst %.c,$(BUILD)/%.o,$$(filter-out $$(call fuzz_main,$(fuzz_DIR_$(1)),$(1)),$$(fuzz_SRCS_$(1)))) \
    $$(if $$(call fuzz_main,$(fuzz_DIR_$(1)),$(1)),$(BUILD)/tests/fuzz/$(fuzz_DIR_$(1))_main.o)
$(BUILD)/tests/fuzz/replay_$(1): tests/fuzz/replay.c tests/fuzz/fuzz.c tests/fuzz/fuzz.h tests/fuzz/fuzz_$(1).c $$(fuzz_ROBJS_$(1)) $(LIBA) | $(DEPSTAMP)
	@mkdir -p $$(dir $$@)
	$$(CC) $$(CPPFLAGS) $(FUZZ_ROOT_DEF) $(if $(fuzz_DIR_$(1)),-I$(fuzz_DIR_$(1))) $$(CFLAGS) $$($(fuzz_DIR_$(1))_CFLAGS) -o $$@ \
	    tests/fuzz/replay.c tests/fuzz/fuzz.c tests/fuzz/fuzz_$(1).c $$(fuzz_ROBJS_$(1)) $(LIBA) $$(LDFLAGS) $$($(fuzz_DIR_$(1))_LDLIBS) $$(LDLIBS)
FUZZ_REPLAYS += $(BUILD)/tests/fuzz/replay_$(1)
ifneq ($$(call fuzz_main,$(fuzz_DIR_$(1)),$(1)),)
$(BUILD)/tests/fuzz/$(fuzz_DIR_$(1))_main.o: $(fuzz_DIR_$(1))/$(fuzz_DIR_$(1)).c | $(DEPSTAMP)
	@mkdir -p $$(dir $$@)
	$$(CC) $$(CPPFLAGS) $$(CFLAGS) $$($(fuzz_DIR_$(1))_CFLAGS) -Dmain=$(fuzz_DIR_$(1))_main -MMD -MP -c -o $$@ $$<
endif
endef
$(foreach n,$(filter-out rec,$(FUZZ_NAMES)),$(eval $(call fuzz_replay_rules,$(n))))

check: $(FUZZ_REPLAYS)

# The libFuzzer builds: every object again, with clang and the sanitizers.
FUZZ_DEPSTAMP := $(BUILD)/.deps-fuzz
FUZZ_CFLAGS := -std=c11 -g -O1 -fno-omit-frame-pointer $(WARNFLAGS) -DFUZZ_LIBFUZZER \
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
FUZZ_LDFLAGS := -fsanitize=fuzzer,address,undefined -Wl,--wrap=exit,--wrap=_exit
FUZZ_OBJ := $(BUILD)/fuzz/obj
FUZZ_LIB_OBJS := $(patsubst %.c,$(FUZZ_OBJ)/%.o,$(LIB_SRCS)) $(FUZZ_OBJ)/gen/schema_table.o

$(FUZZ_DEPSTAMP): tests/fuzz/deps.txt tools/deps.sh | $(DEPSTAMP)
	@sh tools/deps.sh $@ tests/fuzz/deps.txt

$(FUZZ_OBJ)/gen/%.o: $(BUILD)/gen/%.c | $(FUZZ_DEPSTAMP)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(CPPFLAGS) $(FUZZ_CFLAGS) -c -o $@ $<
$(FUZZ_OBJ)/%.main.o: %.c | $(FUZZ_DEPSTAMP)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(CPPFLAGS) $(FUZZ_CFLAGS) $($(firstword $(subst /, ,$*))_CFLAGS) -Dmain=$(notdir $*)_main -c -o $@ $<
$(FUZZ_OBJ)/%.o: %.c | $(FUZZ_DEPSTAMP)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(CPPFLAGS) $(FUZZ_CFLAGS) $($(firstword $(subst /, ,$*))_CFLAGS) -MMD -MP -c -o $@ $<

define fuzz_target_rules
fuzz_FOBJS_$(1) := $$(patsubst %.c,$(FUZZ_OBJ)/%.o,$$(filter-out $$(call fuzz_main,$(fuzz_DIR_$(1)),$(1)),$$(fuzz_SRCS_$(1)))) \
    $$(patsubst %.c,$(FUZZ_OBJ)/%.main.o,$$(call fuzz_main,$(fuzz_DIR_$(1)),$(1)))
$(BUILD)/fuzz/fuzz_$(1): tests/fuzz/fuzz_$(1).c tests/fuzz/fuzz.c tests/fuzz/fuzz.h $$(fuzz_FOBJS_$(1)) $(FUZZ_LIB_OBJS)
	@mkdir -p $$(dir $$@)
	$(FUZZ_CC) $$(CPPFLAGS) $(FUZZ_ROOT_DEF) $(if $(fuzz_DIR_$(1)),-I$(fuzz_DIR_$(1))) $(FUZZ_CFLAGS) $$($(fuzz_DIR_$(1))_CFLAGS) -o $$@ \
	    tests/fuzz/fuzz_$(1).c tests/fuzz/fuzz.c $$(fuzz_FOBJS_$(1)) $(FUZZ_LIB_OBJS) $(FUZZ_LDFLAGS) \
	    $$($(fuzz_DIR_$(1))_LDLIBS) $$(lib_LDLIBS) $$(LDLIBS)
endef
$(foreach n,$(FUZZ_NAMES),$(eval $(call fuzz_target_rules,$(n))))

fuzz: $(addprefix $(BUILD)/fuzz/fuzz_,$(FUZZ_TARGETS))
	@mkdir -p $(BUILD)/fuzz/findings $(BUILD)/fuzz-logs
	@st=0; for n in $(FUZZ_TARGETS); do \
	    c=tests/fuzz/corpus_$$n; \
	    mkdir -p $(BUILD)/fuzz/corpus_$$n; \
	    log=$(BUILD)/fuzz-logs/$$n.log; \
	    echo "fuzz: $$n for $(FUZZ_TIME) s, log in $$log"; \
	    $(BUILD)/fuzz/fuzz_$$n -max_total_time=$(FUZZ_TIME) -timeout=$(FUZZ_TIMEOUT) \
	        -print_final_stats=1 -artifact_prefix=$(BUILD)/fuzz/findings/$$n- $(FUZZ_FLAGS) \
	        $(BUILD)/fuzz/corpus_$$n $$c > $$log 2>&1 || st=1; \
	    { grep -E '^#[0-9]+' $$log | tail -n 1; \
	      grep -E '^stat::(number_of_executed_units|average_exec_per_sec)|ERROR:|==fuzz== finding|Test unit written|^INFO: exiting' $$log; } | sed 's/^/    /'; \
	done; exit $$st
