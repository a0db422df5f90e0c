# bemt: GSL (Brent roots); XFOIL runs as a separate program.
bemt_CFLAGS = $(shell pkg-config --cflags gsl 2>/dev/null) -fopenmp
bemt_LDLIBS = $(shell pkg-config --libs gsl 2>/dev/null) -fopenmp

# XFOIL's floating-point traps off in batch mode (docs/physics.md §3.4): a no-op
# _gfortran_set_fpe loaded with LD_PRELOAD, next to the programs.
BEMT_SHIM := $(BUILD)/lib/vtolnoise/xfoil_nofpe.so
$(BEMT_SHIM): bemt/shim/nofpe.c | $(DEPSTAMP)
	@mkdir -p $(dir $@)
	$(CC) -shared -fPIC -O2 -o $@ $<

# The case-study blades: generated from their tables by bemt-genblade (the
# seed's quad1 and quad1_tw10, twisted for hover).
$(BUILD)/bin/bemt-genblade: $(BUILD)/bemt/tools/genblade.o $(BUILD)/bemt/bladetab.o $(BUILD)/bemt/naca.o \
    $(BUILD)/bemt/loft.o $(LIBA)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) -o $@ $^ $(LDLIBS)
data/blades/quad1.stl data/blades/quad1_tw10.stl: data/blades/%.stl: data/blades/%.blade $(BUILD)/bin/bemt-genblade
	$(BUILD)/bin/bemt-genblade $< $@

all: $(BEMT_SHIM)
all: data/blades/quad1.stl data/blades/quad1_tw10.stl

# The shim goes where bemt looks for it: ../lib/vtolnoise beside its bin/.
install: install-bemt
install-bemt: $(BEMT_SHIM)
	install -d $(DESTDIR)$(PREFIX)/lib/vtolnoise
	install -m 644 $(BEMT_SHIM) $(DESTDIR)$(PREFIX)/lib/vtolnoise/
.PHONY: install-bemt
