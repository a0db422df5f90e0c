#!/bin/sh
# bench/bemt.sh: bemt on the seed's approach (quad1, its STL blade, 40
# stations, 36 azimuths, K = 2), one core, median of 5 runs of the whole
# program.  With cached polars: the whole approach, a single waypoint (4
# rotors), and the cost of one more waypoint (their difference over the
# waypoint count, so the start-up drops out); the --steady run (one azimuth)
# is the baseline of the same session.  Then the first run with XFOIL, an
# empty cache, XFOIL on all cores.  Targets: < 5 ms a waypoint, < 0.2 s for
# the approach with cached polars.
. bench/lib.sh
V=data/vehicles/quad1.vehicle
"$BUILD/bin/trajopt" -q "$V" -m data/missions/approach.mission > "$TMP/approach.ecsv"
"$BUILD/bin/trajopt" -q --at 2.5 "$V" -m data/missions/approach.mission > "$TMP/one.ecsv"
nwp=$(grep -cv '^#' "$TMP/approach.ecsv" | awk '{print ($1 - 1) / 4}')
cache=$TMP/polars
rm -rf "$cache"
first=$(seconds "$BUILD/bin/bemt" --cache "$cache" "$V" "$TMP/approach.ecsv")
runs=$(ls "$cache" | wc -l)
run5() { : > "$TMP/t.txt"; for i in 1 2 3 4 5; do seconds taskset -c 0 "$@" >> "$TMP/t.txt"; done; median < "$TMP/t.txt"; }
full=$(run5 "$BUILD/bin/bemt" -q --cache "$cache" "$V" "$TMP/approach.ecsv")
one=$(run5 "$BUILD/bin/bemt" -q --cache "$cache" "$V" "$TMP/one.ecsv")
steady=$(run5 "$BUILD/bin/bemt" -q --steady --cache "$cache" "$V" "$TMP/approach.ecsv")
echo "bemt: approach of quad1, $nwp waypoints x 4 rotors, 40 stations, 36 azimuths, K = 2 (median of 5, one core)"
echo "$full $one $steady $nwp" | awk '{
    per = ($1 - $2) / ($4 - 1)
    printf "  %-52s %8.3f s\n", "whole approach, cached polars", $1
    printf "  %-52s %8.3f s\n", "one waypoint (start-up, blade slicing, polars)", $2
    printf "  %-52s %8.2f ms\n", "each further waypoint", 1000 * per
    printf "  %-52s %8.3f s  (ratio %.1f)\n", "baseline: --steady (one azimuth), whole approach", $3, $1 / $3
    printf "  target < 5 ms a waypoint: %s; < 0.2 s the approach: %s\n", per < 0.005 ? "met" : "NOT met", $1 < 0.2 ? "met" : "NOT met"
}'
echo "$first $runs" | awk '{printf "  first run, empty cache: %.2f s, %d XFOIL polars, XFOIL on all cores\n", $1, $2}'
