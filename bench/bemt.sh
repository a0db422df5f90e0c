#!/bin/sh
# bench/bemt.sh: bemt on the seed's approach (quad1, its STL blade, 40
# stations, 36 azimuths), cached polars, medians of 5 runs of the whole
# program.  The default (every rotor row trimmed, K = 17) on one core and on
# both, the cost of one more waypoint, and as baselines of the same session
# the old default (--no-trim -K 2) and --steady; then the rotor map of the
# approach mission (bemt --map, 16 x 15 x 22 trimmed points, both cores,
# median of 3) and the first run with an empty cache (XFOIL on all cores).
# Targets: the map under 30 s; the rows in parallel.
. bench/lib.sh
V=data/vehicles/quad1.vehicle
M=data/missions/approach.mission
"$BUILD/bin/trajopt" -q "$V" -m "$M" > "$TMP/approach.ecsv"
"$BUILD/bin/trajopt" -q --at 2.5 "$V" -m "$M" > "$TMP/one.ecsv"
nwp=$(grep -cv '^#' "$TMP/approach.ecsv" | awk '{print ($1 - 1) / 4}')
cache=$TMP/polars
rm -rf "$cache"
first=$(seconds "$BUILD/bin/bemt" --cache "$cache" "$V" "$TMP/approach.ecsv")
runs=$(ls "$cache" | wc -l)
runn() { n=$1; shift; : > "$TMP/t.txt"; i=0; while [ $i -lt "$n" ]; do seconds "$@" >> "$TMP/t.txt"; i=$((i + 1)); done; median < "$TMP/t.txt"; }
one_core=$(runn 5 taskset -c 0 "$BUILD/bin/bemt" -q --cache "$cache" "$V" "$TMP/approach.ecsv")
two=$(runn 5 "$BUILD/bin/bemt" -q --cache "$cache" "$V" "$TMP/approach.ecsv")
one=$(runn 5 taskset -c 0 "$BUILD/bin/bemt" -q --cache "$cache" "$V" "$TMP/one.ecsv")
old=$(runn 5 taskset -c 0 "$BUILD/bin/bemt" -q --no-trim -K 2 --cache "$cache" "$V" "$TMP/approach.ecsv")
steady=$(runn 5 taskset -c 0 "$BUILD/bin/bemt" -q --no-trim --steady --cache "$cache" "$V" "$TMP/approach.ecsv")
map=$(runn 3 "$BUILD/bin/bemt" -q --cache "$cache" --map "$V" "$M")
echo "bemt: approach of quad1, $nwp waypoints x 4 rotors, 40 stations, 36 azimuths (medians of 5)"
echo "$one_core $two $one $old $steady $nwp $map" | awk '{
    per = ($1 - $3) / ($6 - 1)
    printf "  %-60s %8.3f s\n", "default (trimmed, K = 17), whole approach, one core", $1
    printf "  %-60s %8.3f s  (x%.2f)\n", "the same on both cores", $2, $1 / $2
    printf "  %-60s %8.2f ms\n", "each further waypoint (4 rotor trims), one core", 1000 * per
    printf "  %-60s %8.3f s  (ratio %.1f)\n", "baseline: the old default --no-trim -K 2, one core", $4, $1 / $4
    printf "  %-60s %8.3f s\n", "baseline: --no-trim --steady (one azimuth), one core", $5
    printf "  %-60s %8.2f s  (target < 30 s: %s)\n", "rotor map, 5280 trimmed points, both cores (median of 3)", $7, $7 < 30 ? "met" : "NOT met"
}'
echo "$first $runs" | awk '{printf "  first run, empty cache: %.2f s, %d XFOIL polars, XFOIL on all cores\n", $1, $2}'
