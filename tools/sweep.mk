# sweep.mk: a sweep of one vehicle's mission over pitch limits x cruise
# speeds (`make sweep`), each run independent, so `make -j` runs them in
# parallel; a run is tools/sweep_run.sh, which GNU Parallel
# (tools/sweep_parallel.sh) and a Slurm job array (tools/sweep.slurm) run
# through this file too.
#
#   make sweep                          3 x 3 runs of the case study, all cores
#   make sweep PITCH="5 15" SPEED=30    other values
#   make sweep VEHICLE=my/hexa.vehicle MISSION=my/steep.mission \
#       SCENE=my/city.scene AREAS=45,55,65
#   make -f /path/to/vtolnoise/tools/sweep.mk -j8 OUTDIR=/scratch/sweep ...
#                                       from any folder
#
# Variables (on the command line or in the environment):
#   VEHICLE  vehicle file      (default: the case study's data/vehicles/quad1.vehicle)
#   MISSION  mission file      (data/missions/approach.mission); the sweep
#            sets its pitch_max_deg and cruise_speed_mps
#   SCENE    scene file        (data/scenes/vertiport.scene)
#   AREAS    LAmax thresholds in dBA, one area column each (30,40,50,60)
#   PITCH    pitch limits, degrees (5 10 15)
#   SPEED    cruise speeds, m/s    (20 30 40)
#   OUTDIR   where sweeps go   (out/sweep)
#   NAME     the sweep's folder in OUTDIR (<vehicle>-<mission>-<scene>, the
#            three files' names without their suffix: quad1-approach-vertiport)
#   ROTORMAP the rotor map trajopt flies with: auto (default) builds one per
#            sweep with bemt --map from VEHICLE and MISSION into
#            OUTDIR/NAME/rotormap.ecsv (its grid covers the mission's
#            u_max_mps and pitch_max_deg, which the sweep does not change);
#            none: trajopt's momentum model; or a rotormap/1 file
#   SWEEP_MAP_GRID bemt --map's grid options for auto (bemt's own grid)
#   BUILD    the build folder, relative to the tree or absolute (build)
#   POLARS, SWEEP_SPACING, SWEEP_DTHETA, SWEEP_H, SWEEP_GRID, SWEEP_DT, SWEEP_CHECK_TOL:
#            see tools/sweep_run.sh
# Files are relative to the folder make runs in (or absolute); files that
# they name themselves (the vehicle's blade_file, the scene's ground_dem and
# mesh) are relative to them, wherever make runs.
#
# Result, in OUTDIR/NAME: sweep.csv (one row a run: t_f, the area above each
# of AREAS, the maxima of LAmax and SEL), sweep.png when rec has its plot
# command, and each run's p<PITCH>_v<SPEED>.row and folder p<PITCH>_v<SPEED>/.
# Sweeps of other vehicles, missions or scenes go to other folders and never
# share a file; two files of one name (a/quad1.vehicle, b/quad1.vehicle)
# would, so give them another NAME or OUTDIR.  A run is done again when its
# vehicle, mission, scene or settings (sweep.conf: AREAS, SWEEP_*, POLARS,
# ROTORMAP and the files' paths) change; after editing a file they name (a
# blade, a polar), use make -B.
ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST)))..)
VEHICLE ?= $(ROOT)/data/vehicles/quad1.vehicle
MISSION ?= $(ROOT)/data/missions/approach.mission
SCENE ?= $(ROOT)/data/scenes/vertiport.scene
AREAS ?= 30,40,50,60
PITCH ?= 5 10 15
SPEED ?= 20 30 40
OUTDIR ?= out/sweep
stem = $(basename $(notdir $(1)))
NAME ?= $(call stem,$(VEHICLE))-$(call stem,$(MISSION))-$(call stem,$(SCENE))
BUILD ?= build
ROTORMAP ?= auto
SWEEP_MAP_GRID ?=
export VEHICLE MISSION SCENE AREAS BUILD POLARS
export SWEEP_SPACING SWEEP_DTHETA SWEEP_H SWEEP_GRID SWEEP_DT SWEEP_CHECK_TOL

DIR := $(OUTDIR)/$(NAME)
# the map file a run uses ("" for none) and what it is made of
MAPFILE := $(if $(filter auto,$(ROTORMAP)),$(DIR)/rotormap.ecsv,$(if $(filter none,$(ROTORMAP)),,$(ROTORMAP)))
RUN := sh $(ROOT)/tools/sweep_run.sh
RUNS := $(foreach p,$(PITCH),$(foreach v,$(SPEED),$(DIR)/p$(p)_v$(v).row))
comma := ,
space := $(subst ,, )
AREA_LIST := $(subst $(comma), ,$(AREAS))
BIN := $(if $(filter /%,$(BUILD)),$(BUILD),$(ROOT)/$(BUILD))/bin

all: $(DIR)/sweep.csv $(DIR)/sweep.png

# The settings a run depends on besides its files, in DIR/sweep.conf: written
# as make reads this file, and only when they changed, so that a changed
# setting runs the sweep again (and make -n, or make after GNU Parallel or
# Slurm, finds the runs done when they are).
CONF = areas=$(AREAS) rotormap=$(if $(filter auto none,$(ROTORMAP)),$(ROTORMAP),$(abspath $(ROTORMAP))) \
    map_grid=$(subst $(space),_,$(strip $(SWEEP_MAP_GRID))) polars=$(abspath $(POLARS)) \
    spacing=$(SWEEP_SPACING) dtheta=$(SWEEP_DTHETA) harmonics=$(SWEEP_H) grid=$(SWEEP_GRID) dt=$(SWEEP_DT) \
    check_tol=$(SWEEP_CHECK_TOL) vehicle=$(abspath $(VEHICLE)) mission=$(abspath $(MISSION)) \
    scene=$(abspath $(SCENE))
# keep_conf FILE, WORDS: writes the words to FILE, one a line, if they changed
keep_conf = $(shell f='$(1)'; mkdir -p '$(DIR)' && \
    printf '%s\n' $(2) > "$$f.$$$$" && { cmp -s "$$f.$$$$" "$$f" && rm -f "$$f.$$$$" || \
    mv "$$f.$$$$" "$$f"; } || echo "cannot write $$f")
CONF_ERROR := $(call keep_conf,$(DIR)/sweep.conf,$(CONF))
# what the rotor map is made of besides its files: the polars and its grid
MAP_CONF = polars=$(abspath $(POLARS)) map_grid=$(subst $(space),_,$(strip $(SWEEP_MAP_GRID)))
CONF_ERROR += $(if $(filter auto,$(ROTORMAP)),$(call keep_conf,$(DIR)/map.conf,$(MAP_CONF)))
CONF_ERROR := $(strip $(CONF_ERROR))
ifneq ($(CONF_ERROR),)
$(error $(CONF_ERROR))
endif

# the sweep's own rotor map (ROTORMAP=auto), from the polars the runs use
POLARFLAG = $(if $(POLARS),$(if $(wildcard $(POLARS)/.),--cache $(POLARS),--polars $(POLARS)))
$(DIR)/rotormap.ecsv: $(VEHICLE) $(MISSION) $(BIN)/bemt $(DIR)/map.conf
	$(BIN)/bemt -q $(POLARFLAG) --map $(SWEEP_MAP_GRID) $(VEHICLE) $(MISSION) > $@.tmp && \
	    mv $@.tmp $@ || { rm -f $@.tmp; exit 1; }
map: $(MAPFILE)

# p<PITCH>_v<SPEED>.row: one run
$(DIR)/%.row: $(ROOT)/tools/sweep_run.sh $(VEHICLE) $(MISSION) $(SCENE) $(MAPFILE) $(DIR)/sweep.conf
	ROTORMAP='$(MAPFILE)' $(RUN) $(patsubst p%,%,$(word 1,$(subst _, ,$*))) \
	    $(patsubst v%,%,$(word 2,$(subst _, ,$*))) $(DIR) > $@.tmp && mv $@.tmp $@ || \
	    { rm -f $@.tmp; exit 1; }

# the table: every row must have the header's columns (the AREAS it was run with)
$(DIR)/sweep.csv: $(RUNS)
	@{ $(RUN) --header && cat $(RUNS); } | awk -F, -v f=$@ 'NR == 1 {n = NF} NF != n {printf "%s:%d: %d columns where the header has %d (a run of other AREAS?)\n", f, NR, NF, n > "/dev/stderr"; exit 1} {print}' > $@.tmp && mv $@.tmp $@
	@cat $@

# the first two areas and the LAmax maximum against the cruise speed
PLOT_AREAS := $(subst $(space),$(comma),$(foreach a,$(wordlist 1,2,$(AREA_LIST)),area_$(a)dBA_m2))
PLOT_LABEL := area above $(subst $(space),$(comma)$(space),$(wordlist 1,2,$(AREA_LIST))) dBA (m2)
$(DIR)/sweep.png: $(DIR)/sweep.csv
	@if $(BIN)/rec --help 2>&1 | grep -q plot; then \
	    $(BIN)/rec plot -x cruise_speed_mps -y $(PLOT_AREAS) -y lamax_max_dBA \
	        --by pitch_max_deg --ylabel "$(PLOT_LABEL)" \
	        --ylabel "max LAmax (dBA)" --xlabel "cruise speed (m/s)" --size 900x600 --markers \
	        --title "$(NAME) sweep: whole-flight LAmax by pitch limit" -o $@ $< && echo "sweep: $@"; \
	else echo "sweep: rec has no plot command; no $@"; fi

# for GNU Parallel and Slurm: the runs' targets, one a line, in make's order
runs:
	@printf '%s\n' $(RUNS)

.PHONY: all runs map
.DELETE_ON_ERROR:
