#!/bin/sh
# mkcorpus.sh: makes the seed corpora tests/fuzz/corpus_<name>/ of the fuzz
# targets (not the record reader's) from the fixtures of tests/data and
# data/, with the stages of $BUILD/bin (default build/).  Run from the
# repository root after a build:  sh tests/fuzz/mkcorpus.sh
# The streams are kept small (one waypoint, few stations, coarse spheres):
# the replay in `make check` runs every file.  The first byte of a stage's
# seed picks its options (see tests/fuzz/fuzz_<stage>.c).
set -eu
LC_ALL=C
export LC_ALL
BUILD=${BUILD:-build}
PATH=$(pwd)/$BUILD/bin:$PATH
D=tests/data
F=tests/fuzz
# (scratch under the build folder, named relative to the repository root, so
# that the history lines of the seeds name no path of this machine)
T=$BUILD/mkcorpus
rm -rf "$T"
mkdir -p "$T"
trap 'rm -rf "$T"' EXIT INT TERM

fresh() { rm -rf "$F/corpus_$1"; mkdir -p "$F/corpus_$1"; }
names() { grep -v '^#' "$1"; }            # the stream with a names-only header
rows() {                                  # rows SCHEMA STREAM: its rows, the required columns
    rec select --header=none -c "$(rec schema "$1" | awk '$1 == "column" && $5 == "yes" {
        printf "%s%s", n++ ? "," : "", $2}')" "$2"
}
seed() {                                  # seed NAME FILE BYTE STREAM
    { printf "\\$(printf %03o "$3")"; cat "$4"; } > "$F/corpus_$1/$2"
}

# --- key files, STL, grid: the files themselves ---
fresh vehicle
cp data/vehicles/quad1.vehicle data/vehicles/quad1_tw10.vehicle $D/test.vehicle "$F/corpus_vehicle/"
{ cat $D/test.vehicle; printf 'hub_radius_m = 0.3\ncp_max = 0.004\nblade_file = blade.csv\nblade_scale = 0.001\nrotor_map = map.ecsv\n'; } \
    > "$F/corpus_vehicle/optional.vehicle"
printf 'name = two\nmass_kg = 100\nIyy_kgm2 = 50\ndrag_area_m2 = 0.1\nrotors = f r\nhub_x_m = 1 -1\nhub_y_m = 0 0\nhub_z_m = -0.5 -0.5\nspin = 1 -1\nR_m = 0.8\nblades = 2\nsolidity = 0.05\ntwist_deg = -8\nlift_slope_prad = 6\ncd0 = 0.01\nomega_radps = 120\nk_induced = 1.1\nct_max = 0.015\npower_available_W = 2e4\n' \
    > "$F/corpus_vehicle/two.vehicle"

fresh mission
cp data/missions/approach.mission data/missions/departure.mission "$F/corpus_mission/"
printf 'manoeuvre = departure\naltitude_m = 120\ncruise_speed_mps = 30\nx_start_m = 50\ncost = mix\nenergy_weight_pJ = 1e-6\nrate_weight = 2\nnodes = 40\ndt_s = 0.25\ntemperature_offset_K = -5\nt_max_s = 90\n' \
    > "$F/corpus_mission/mix.mission"
printf 'manoeuvre = approach # a comment\naltitude_m = 50\ncruise_speed_mps = 20\nx_end_m = -10\nu_max_mps = 30\nq_max_degps = 20\npitch_max_deg = 20\nct_rate_max_ps = 1e-3\ncost = energy\n' \
    > "$F/corpus_mission/energy.mission"

fresh scene
cp data/scenes/vertiport.scene $D/scene_town.scene $D/fp.scene "$F/corpus_scene/"
printf 'name = "mesh and materials"\nground_z_m = -2\nground_material = miki 20000\nbuilding_material = db 300000\nmesh = tet.stl 2 rigid\nmesh = scene_tower.obj\nbox_m = 0 0 10 10 5\nreceiver_spacing_m = 20\nreceiver_region_m = -50 150 -50 150\nreceiver_height_m = 1.2\nreceiver_surfaces = ground roof facade\ndomain_m = -100 300 -100 300 -10 200\n' \
    > "$F/corpus_scene/mesh.scene"
printf 'ground_dem = scene_town.asc\npolygon_m = 8 -20 -20 20 -20 0 25\nreceiver_spacing_m = 30\nreceiver_region_m = -100 100 -80 80\nreceiver_surfaces = facade\n' \
    > "$F/corpus_scene/dem.scene"

fresh stl
# a tetrahedron: binary (84 + 4 x 50 bytes), ASCII, and ASCII with two solids, CRLF, exponents
tet_ascii() {
    printf 'solid tet\n'
    for f in "0 0 0 0 1 0 1 0 0" "0 0 0 1 0 0 0 0 1" "1 0 0 0 1 0 0 0 1" "0 0 0 0 0 1 0 1 0"; do
        set -- $f
        printf ' facet normal 0 0 0\n  outer loop\n   vertex %s %s %s\n   vertex %s %s %s\n   vertex %s %s %s\n  endloop\n endfacet\n' "$@"
    done
    printf 'endsolid tet\n'
}
tet_ascii > "$F/corpus_stl/tet.ascii.stl"
{ tet_ascii; tet_ascii | sed 's/vertex 1 /vertex 1e1 /; s/tet/second/'; } | sed 's/$/\r/' > "$F/corpus_stl/two.crlf.stl"
awk 'BEGIN {
    n = split("0 0 0 0 1 0 1 0 0 0 0 0 1 0 0 0 0 1 1 0 0 0 1 0 0 0 1 0 0 0 0 0 1 0 1 0", v, " ")
    printf "binary tetrahedron"; for (i = 18; i < 80; i++) printf "%c", 32
    printf "%c%c%c%c", 4, 0, 0, 0
    for (t = 0; t < 4; t++) {
        for (i = 0; i < 12; i++) printf "%c", 0      # the normal
        for (k = 1; k <= 9; k++) {                   # 1.0f is 00 00 80 3f
            if (v[9 * t + k] == 1) printf "%c%c%c%c", 0, 0, 128, 63
            else printf "%c%c%c%c", 0, 0, 0, 0
        }
        printf "%c%c", 0, 0
    }
}' > "$F/corpus_stl/tet.bin.stl"

fresh dem
cp $D/scene_town.asc "$F/corpus_dem/"
printf 'ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 10\n1 2\n3 4\n' > "$F/corpus_dem/2x2.asc"
printf 'NCOLS 3\r\nNROWS 2\r\nXLLCENTER -5.5\r\nYLLCENTER 1e1\r\nCELLSIZE 2.5\r\nNODATA_value -9999\r\n0.5 -1 2e0\r\n3 4 5\r\n' > "$F/corpus_dem/crlf.asc"

# --- stage streams: one byte of options, then the stream ---
trajopt -q --at 2.5 $D/test.vehicle -m data/missions/approach.mission > "$T/wp.ecsv"
trajopt -q --at 15.3 $D/test.vehicle -m data/missions/approach.mission > "$T/hover.ecsv"
trajopt -q --at 2.5 $D/test.vehicle -m data/missions/departure.mission > "$T/dep.ecsv"
names "$T/wp.ecsv" > "$T/wp.csv"
fresh bemt
seed bemt wp.ecsv 0 "$T/wp.ecsv"
seed bemt wp.totals 1 "$T/wp.ecsv"
seed bemt wp.steady 2 "$T/wp.ecsv"
seed bemt wp.notrim 7 "$T/wp.ecsv"
seed bemt hover.ecsv 4 "$T/hover.ecsv"
seed bemt dep.ecsv 5 "$T/dep.ecsv"
seed bemt wp.csv 0 "$T/wp.csv"
seed bemt synthetic.ecsv 0 $D/waypoints.ecsv
rows waypoints/1 "$T/wp.ecsv" > "$T/wp.rows"
rows waypoints/1 "$T/hover.ecsv" > "$T/hover.rows"
seed bemt wp.rows 8 "$T/wp.rows"
seed bemt wp.rows.totals 9 "$T/wp.rows"
seed bemt hover.rows.notrim 15 "$T/hover.rows"

cp $D/test.vehicle "$T/v.vehicle"
cp $D/blade.csv "$T/"
echo 'blade_file = blade.csv' >> "$T/v.vehicle"
bemt -q --polars $D/naca4412.csv -n4 --azimuths=4 -K1 "$T/v.vehicle" "$T/wp.ecsv" > "$T/loads.ecsv"
bemt -q --polars $D/naca4412.csv -n4 --azimuths=4 --steady "$T/v.vehicle" "$T/hover.ecsv" > "$T/hover.loads.ecsv"
rec select -w rotor=fl "$T/loads.ecsv" > "$T/fl.loads.ecsv"
names "$T/loads.ecsv" > "$T/loads.csv"
fresh hanson
seed hanson loads.ecsv 0 "$T/loads.ecsv"
seed hanson loads.per-rotor.parts 13 "$T/loads.ecsv"
seed hanson loads.observers 17 "$T/loads.ecsv"
seed hanson loads.shapes 35 "$T/loads.ecsv"
seed hanson fl.ecsv 1 "$T/fl.loads.ecsv"
seed hanson hover.ecsv 2 "$T/hover.loads.ecsv"
seed hanson loads.csv 3 "$T/loads.csv"
rows loads/1 "$T/fl.loads.ecsv" > "$T/fl.loads.rows"
rows loads/1 "$T/hover.loads.ecsv" > "$T/hover.loads.rows"
seed hanson fl.rows 64 "$T/fl.loads.rows"
seed hanson fl.rows.per-rotor.parts 77 "$T/fl.loads.rows"
seed hanson hover.rows.observers 81 "$T/hover.loads.rows"

hanson -q -H1 --grid=45 "$T/loads.ecsv" > "$T/s.ecsv"
hanson -q -H1 --grid=45 --per-rotor "$T/fl.loads.ecsv" > "$T/fl.s.ecsv"
names "$T/s.ecsv" > "$T/s.csv"
fresh beamtrace
seed beamtrace free.ecsv 0 "$T/s.ecsv"
seed beamtrace town.ecsv 1 "$T/s.ecsv"
seed beamtrace town.rx.incoherent 6 "$T/s.ecsv"
seed beamtrace fp.ecsv 3 "$T/s.ecsv"
seed beamtrace free.atmosphere 8 "$T/s.ecsv"
seed beamtrace town.reflection 17 "$T/s.ecsv"
seed beamtrace fl.per-rotor 1 "$T/fl.s.ecsv"
seed beamtrace free.csv 0 "$T/s.csv"
rows sphere/1 "$T/s.ecsv" > "$T/s.rows"
seed beamtrace free.rows 32 "$T/s.rows"
seed beamtrace town.rows 33 "$T/s.rows"
seed beamtrace fp.rows.incoherent 39 "$T/s.rows"

for c in "$F"/corpus_*; do
    [ "$c" = "$F/corpus_rec" ] && continue
    echo "$c: $(ls "$c" | wc -l) files, $(cat "$c"/* | wc -c) bytes"
done
