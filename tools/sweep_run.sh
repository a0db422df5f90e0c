#!/bin/sh
# sweep_run.sh PITCH_DEG SPEED_MPS DIR: one run of a sweep (tools/sweep.mk).
# The mission with its pitch limit and cruise speed changed, flown by the
# vehicle through the whole pipeline to the whole-flight LAmax over the
# scene; prints one row:
#   pitch_max_deg,cruise_speed_mps,t_f_s,area_<A>dBA_m2 (one for each A of
#   AREAS),lamax_max_dBA,sel_max_dBA
# and keeps its files in DIR/p<PITCH>_v<SPEED>/.
# sweep_run.sh --header prints the table's first line: the names of those
# columns for AREAS.
#
# Settings (environment; every path relative to the working directory or
# absolute, the vehicle's and scene's own files relative to them):
#   VEHICLE   vehicle file (the case study's data/vehicles/quad1.vehicle)
#   MISSION   mission file, with pitch_max_deg and cruise_speed_mps lines
#             (data/missions/approach.mission)
#   SCENE     scene file (data/scenes/vertiport.scene)
#   AREAS     LAmax thresholds of the area columns, dBA (30,40,50,60)
#   ROTORMAP  a rotormap/1 file for trajopt --rotor-map (none: trajopt's own
#             rotor model)
#   SWEEP_SPACING receivers, m (20; "scene": the scene's own spacing)
#   SWEEP_DTHETA beams, degrees (2)     SWEEP_H harmonics (1-8)
#   SWEEP_GRID the noise sphere's step, degrees (5)
#   SWEEP_DT waypoint spacing, s (1)    POLARS polar cache folder or file
#   SWEEP_CHECK_TOL trajopt's forward-integration check (0.01: the 5 degree,
#   40 m/s approach departs by 0.008 state scales even at N = 400)
#   BUILD     the build folder, relative to the tree (build) or absolute
# (tonal noise alone, A-weighted: the BPF of quad1 is 33 Hz, where A is
# -39 dB, so whole-flight LAmax rarely reaches 60 dBA; the lower thresholds
# show the differences).  The run reads nothing else and writes only under
# DIR/p<PITCH>_v<SPEED>/, so runs are independent: make -j (sweep.mk), GNU
# Parallel (sweep_parallel.sh) and Slurm (sweep.slurm) run them side by side.
set -eu
prog=sweep_run.sh
root=$(cd "$(dirname "$0")/.." && pwd)
VEHICLE=${VEHICLE:-$root/data/vehicles/quad1.vehicle}
MISSION=${MISSION:-$root/data/missions/approach.mission}
SCENE=${SCENE:-$root/data/scenes/vertiport.scene}
AREAS=${AREAS:-30,40,50,60}
ROTORMAP=${ROTORMAP:-}
SWEEP_SPACING=${SWEEP_SPACING:-20}
SWEEP_DTHETA=${SWEEP_DTHETA:-2}
SWEEP_H=${SWEEP_H:-1-8}
SWEEP_GRID=${SWEEP_GRID:-5}
SWEEP_DT=${SWEEP_DT:-1}
SWEEP_CHECK_TOL=${SWEEP_CHECK_TOL:-0.01}
BUILD=${BUILD:-build}
case $BUILD in /*) ;; *) BUILD=$root/$BUILD ;; esac
PATH=$BUILD/bin:$PATH

usage() {
    echo "$prog: $1" >&2
    echo "usage: sh tools/sweep_run.sh PITCH_DEG SPEED_MPS DIR, or --header" >&2
    exit 2
}
number() { # is $1 a decimal number?
    case $1 in '' | *[!0-9.+-]* | *.*.* | ?*[+-]* | [+-] | . | [+-].) return 1 ;; esac
}
for a in $(echo "$AREAS" | tr ',' ' '); do
    number "$a" || usage "AREAS='$AREAS': not a comma-separated list of levels in dBA"
done
case $AREAS in '' | ,* | *, | *,,*) usage "AREAS='$AREAS': not a comma-separated list of levels in dBA" ;; esac

if [ "$#" = 1 ] && [ "$1" = --header ]; then
    echo "pitch_max_deg,cruise_speed_mps,t_f_s,$(echo "$AREAS" | sed -e 's/\([^,]*\)/area_\1dBA_m2/g'),lamax_max_dBA,sel_max_dBA"
    exit 0
fi
[ "$#" = 3 ] || usage "expected 3 arguments, got $#"
p=$1 v=$2 dir=$3
number "$p" || usage "PITCH_DEG '$p' is not a number"
number "$v" || usage "SPEED_MPS '$v' is not a number"
for f in "$VEHICLE" "$MISSION" "$SCENE" ${ROTORMAP:+"$ROTORMAP"}; do
    [ -f "$f" ] || { echo "$prog: $f: no such file" >&2; exit 1; }
done
for k in pitch_max_deg cruise_speed_mps; do
    grep -q "^[ 	]*${k}[ 	]*=" "$MISSION" ||
        { echo "$prog: $MISSION:1: no $k line: the sweep sets it" >&2; exit 1; }
done

d=$dir/p${p}_v$v
mkdir -p "$d"
if [ -n "${POLARS:-}" ] && [ -f "$POLARS" ]; then
    pflag=--polars polars=$POLARS
else
    pflag=--cache polars=${POLARS:-${XDG_CACHE_HOME:-$HOME/.cache}/vtolnoise/polars}
fi
sed -e "s/^\([ 	]*pitch_max_deg[ 	]*=\)[^#]*/\1 $p /" \
    -e "s/^\([ 	]*cruise_speed_mps[ 	]*=\)[^#]*/\1 $v /" "$MISSION" > "$d/mission"
# The scene with the sweep's receiver spacing, copied into the run's folder:
# the files it names (ground_dem, mesh) relative to itself are made absolute,
# so that the copy finds them wherever the run happens.
scene=$SCENE
if [ "$SWEEP_SPACING" != scene ]; then
    sdir=$(cd "$(dirname "$SCENE")" && pwd)
    awk -v sp="$SWEEP_SPACING" -v dir="$sdir" '
        /^[ \t]*receiver_spacing_m[ \t]*=/ { print "receiver_spacing_m = " sp; next }
        /^[ \t]*(ground_dem|mesh)[ \t]*=/ {
            i = index($0, "="); key = substr($0, 1, i); val = substr($0, i + 1)
            sub(/^[ \t]*/, "", val)
            q = substr(val, 1, 1) == "\"" ? "\"" : ""
            if (q != "") val = substr(val, 2)
            if (substr(val, 1, 1) != "/") val = dir "/" val
            print key " " q val; next }
        { print }' "$SCENE" > "$d/scene"
    scene=$d/scene
fi
trajopt -q --dt "$SWEEP_DT" --check-tol "$SWEEP_CHECK_TOL" ${ROTORMAP:+--rotor-map "$ROTORMAP"} \
    "$VEHICLE" -m "$d/mission" > "$d/waypoints.ecsv"
# bemt with its defaults (it trims the collective to trajopt's thrust)
bemt -q "$pflag" "$polars" "$VEHICLE" "$d/waypoints.ecsv" | hanson -q -H "$SWEEP_H" --grid "$SWEEP_GRID" \
    | beamtrace -q -s "$scene" --temperature 22 --dtheta "$SWEEP_DTHETA" > "$d/ground.ecsv"
footprint -q -m lamax,sel --summary --areas "$AREAS" "$d/ground.ecsv" > "$d/summary.ecsv"
footprint -q -m lamax,sel "$d/ground.ecsv" > "$d/footprint.ecsv"
tf=$(rec select -c t_s --header=none "$d/waypoints.ecsv" | tail -1)
# the area above each threshold, in the order of AREAS
area=$(rec select -c threshold_dB,value --header=none -w stat=area_ge -w metric=lamax_dBA \
    -w region=all "$d/summary.ecsv" | awk -F, -v areas="$AREAS" -v f="$d/summary.ecsv" '
    { a[$1 + 0] = $2 }
    END { n = split(areas, t, ",")
          for (i = 1; i <= n; i++) {
              if (!((t[i] + 0) in a)) { printf "%s: no area above %s dBA\n", f, t[i] > "/dev/stderr"; exit 1 }
              printf "%s%s", (i > 1 ? "," : ""), a[t[i] + 0] } }')
rec select -c lamax_dBA,sel_dBA --header=none "$d/footprint.ecsv" | awk -F, -v p="$p" -v v="$v" \
    -v tf="$tf" -v area="$area" '$1 != "nan" && (!n++ || $1 > a) {a = $1} $2 != "nan" && (!m++ || $2 > s) {s = $2}
    END {printf "%s,%s,%s,%s,%.3f,%.3f\n", p, v, tf, area, a, s}'
