# Sweeps (tools/sweep.mk): make -j and GNU Parallel give the same table; a
# sweep of another vehicle, mission and scene, given by relative paths from
# another working directory, with other AREAS; the settings' checks.  All at
# a tiny resolution: receivers 100 m apart, beams 4 degrees apart, BPF 1-2
# on a 15 degree sphere, waypoints 3 s apart.
export SWEEP_SPACING=100 SWEEP_DTHETA=4 SWEEP_H=1-2 SWEEP_GRID=15 SWEEP_DT=3 POLARS=$ROOT/tests/data/naca4412.csv
export SWEEP_MAP_GRID="--map-u 0:45:6 --map-w -14:14:8 --map-ct 0:0.021:8"
q=quad1-approach-vertiport
make -s --no-print-directory -f tools/sweep.mk -j2 PITCH="10 15" SPEED=30 OUTDIR="$T/make" \
    "$T/make/$q/sweep.csv" > "$T/make.log" 2>&1
t_true "make -j: the sweep table has a row for each run, in OUTDIR/<vehicle>-<mission>-<scene>" \
    "test \$(grep -c . $T/make/$q/sweep.csv) = 3"
t_true "make -j: the header's area columns are the default AREAS 30,40,50,60" \
    "head -1 $T/make/$q/sweep.csv | grep -qx 'pitch_max_deg,cruise_speed_mps,t_f_s,area_30dBA_m2,area_40dBA_m2,area_50dBA_m2,area_60dBA_m2,lamax_max_dBA,sel_max_dBA'"
t_true "make -j: the sweep's rotor map built once (ROTORMAP=auto), and every run's trajopt flew with it" \
    "rec check -s rotormap/1 $T/make/$q/rotormap.ecsv && test \$(grep -l -- '--rotor-map $T/make/$q/rotormap.ecsv' $T/make/$q/p1*/waypoints.ecsv | wc -l) = 2"
t_true "make -j: pitch limits 10 and 15 at 30 m/s, the larger limit the quicker approach" \
    "awk -F, 'NR == 2 {a = \$3} NR == 3 {b = \$3} END {exit !(NR == 3 && b < a)}' $T/make/$q/sweep.csv"
sh tools/sweep_parallel.sh OUTDIR="$T/par" PITCH="10 15" SPEED=30 -j2 > "$T/par.log" 2>&1
t_same "GNU Parallel (settings as arguments) gives the same sweep table as make -j" \
    "$T/make/$q/sweep.csv" "$T/par/$q/sweep.csv"
t_true "after GNU Parallel (or a Slurm array) make finds every run done" \
    "make -n --no-print-directory -f tools/sweep.mk PITCH='10 15' SPEED=30 OUTDIR=$T/par $T/par/$q/sweep.csv | grep -q 'is up to date'"
t_true "and a run removed is run again" \
    "rm $T/par/$q/p15_v30.row && make -n --no-print-directory -f tools/sweep.mk PITCH='10 15' SPEED=30 OUTDIR=$T/par $T/par/$q/sweep.csv | grep -q 'sweep_run.sh 15'"
t_true "a changed setting (SWEEP_H) runs every run again, but keeps the map" \
    "make -n --no-print-directory -f tools/sweep.mk PITCH='10 15' SPEED=30 OUTDIR=$T/make SWEEP_H=1 $T/make/$q/sweep.csv > $T/n.txt; grep -c 'sweep_run.sh 1[05]' $T/n.txt | grep -qx 2 && ! grep -q -- '--map' $T/n.txt"
t_true "the Slurm array's task 1 is the run p15_v30, in make's order" \
    "SLURM_ARRAY_TASK_ID=1 SWEEP_ROOT=$ROOT sh tools/sweep.slurm OUTDIR=$T/par PITCH='10 15' SPEED=30 &&
     cmp $T/par/$q/p15_v30.row $T/make/$q/p15_v30.row"

# Another vehicle (quad1 at 400 kg, its blade beside it as blades/light.stl,
# flown with the momentum model: ROTORMAP=none),
# mission (the approach, renamed) and scene (a town on a DEM, with a mesh,
# both named relative to the scene), run from a folder where none of the
# relative names inside those files would resolve.
o=$T/other
mkdir -p "$o/v/blades" "$o/m" "$o/s" "$o/work"
sed -e 's/^mass_kg = .*/mass_kg = 400/' -e 's|^blade_file = .*|blade_file = blades/light.stl|' \
    -e '/^rotor_map *=/d' data/vehicles/quad1.vehicle > "$o/v/light.vehicle"
cp data/blades/quad1.stl "$o/v/blades/light.stl"
cp data/missions/approach.mission "$o/m/steep.mission"
cp tests/data/scene_town.scene tests/data/scene_town.asc tests/data/scene_tower.obj "$o/s/"
(cd "$o/work" && make -s --no-print-directory -f "$ROOT/tools/sweep.mk" -j2 PITCH=15 SPEED=30 \
    VEHICLE=../v/light.vehicle MISSION=../m/steep.mission SCENE=../s/scene_town.scene \
    AREAS=25,35.5,45 OUTDIR=out ROTORMAP=none) > "$T/other.log" 2>&1
l=$o/work/out/light-steep-scene_town
t_true "another vehicle, mission and scene from another folder: a table in OUTDIR/light-steep-scene_town" \
    "test \$(grep -c . $l/sweep.csv) = 2"
t_true "its area columns follow AREAS=25,35.5,45" \
    "head -1 $l/sweep.csv | grep -qx 'pitch_max_deg,cruise_speed_mps,t_f_s,area_25dBA_m2,area_35.5dBA_m2,area_45dBA_m2,lamax_max_dBA,sel_max_dBA' &&
     awk -F, 'NR == 2 {exit !(NF == 8 && \$1 == 15 && \$2 == 30)}' $l/sweep.csv"
t_true "the lighter vehicle flew: its hover thrust coefficient is 400/455 of quad1's (1e-3)" \
    "a=\$(rec select -c ct --header=none $l/p15_v30/waypoints.ecsv | tail -1) &&
     b=\$(rec select -c ct --header=none $T/make/$q/p15_v30/waypoints.ecsv | tail -1) &&
     awk -v a=\$a -v b=\$b 'BEGIN {d = a / b / (400 / 455) - 1; exit !(d < 1e-3 && d > -1e-3)}'"
t_true "the scene's DEM and mesh were found from the run's copy of the scene" \
    "grep -q '^ground_dem = $o/s/scene_town.asc' $l/p15_v30/scene && grep -q '^mesh = $o/s/scene_tower.obj 1 rigid' $l/p15_v30/scene"
t_true "the quad1 sweep's files are untouched by the other sweep" \
    "test ! -e $T/make/light-steep-scene_town && cmp $T/make/$q/sweep.csv $T/par/$q/sweep.csv"

# --- the settings' checks ---
t_fail "AREAS that are not a list of levels: a usage error" 2 "AREAS='30,,40': not a comma-separated list" \
    env AREAS=30,,40 sh tools/sweep_run.sh 10 30 "$T/bad"
t_fail "a wrong number of arguments: a usage error" 2 "expected 3 arguments, got 2" \
    sh tools/sweep_run.sh 10 30
grep -v '^pitch_max_deg' data/missions/approach.mission > "$T/nopitch.mission"
t_fail "a mission without pitch_max_deg: the file named" 1 "nopitch.mission:1: no pitch_max_deg line" \
    env MISSION="$T/nopitch.mission" sh tools/sweep_run.sh 10 30 "$T/bad"
t_fail "a missing vehicle: the file named" 1 "nothere.vehicle: no such file" \
    env VEHICLE="$T/nothere.vehicle" sh tools/sweep_run.sh 10 30 "$T/bad"
t_fail "GNU Parallel: an unknown setting is a usage error" 2 "PICTH: not a setting of the sweep" \
    sh tools/sweep_parallel.sh PICTH=5
t_true "sweep_run.sh --header follows AREAS" \
    "AREAS=50,65 sh tools/sweep_run.sh --header | grep -qx 'pitch_max_deg,cruise_speed_mps,t_f_s,area_50dBA_m2,area_65dBA_m2,lamax_max_dBA,sel_max_dBA'"
