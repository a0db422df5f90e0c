#!/bin/sh
# bench/checks.sh: what the input checks cost (value ranges of every field,
# NUL bytes, rows that agree, bounded work): each stage's benchmark command run
# by this build and by BASE, a build of a commit before the checks, turn about,
# on the same inputs, one core, median of 7; the ratio is this build's time over
# BASE's.  Without BASE it says how to set it and stops.
#   git worktree add /tmp/base 373d3b3 && make -C /tmp/base all build/bench/read_bench
#   BASE=/tmp/base/build sh bench/checks.sh
. bench/lib.sh
if [ -z "${BASE:-}" ]; then
    echo "checks: set BASE to the build folder of a commit before the checks (bench/checks.sh says how)"
    exit 0
fi
V=data/vehicles/quad1.vehicle
M=data/missions/approach.mission
B=$BUILD/bin
"$B/trajopt" -q --at 2.5 "$V" -m "$M" > "$TMP/ck_wp.ecsv"
"$B/bemt" -q --polars tests/data/naca4412.csv "$V" "$TMP/ck_wp.ecsv" > "$TMP/ck_loads.ecsv"
"$B/hanson" -q -H 1 "$TMP/ck_loads.ecsv" > "$TMP/ck_s1.ecsv"
"$B/beamtrace" -q -s data/scenes/vertiport.scene "$TMP/ck_s1.ecsv" > "$TMP/ck_ground.ecsv"
[ -s "$TMP/ck_big.ecsv" ] || "$BUILD/bench/gen_loads" loads/1 400000 1 > "$TMP/ck_big.ecsv"

# pair LABEL CMD...: CMD with @ for the bin folder, run turn about
pair() {
    lab=$1; shift
    : > "$TMP/ck_new.txt"; : > "$TMP/ck_old.txt"
    for i in 1 2 3 4 5 6 7; do
        # shellcheck disable=SC2046
        seconds taskset -c 0 env OMP_NUM_THREADS=1 $(echo "$@" | sed "s|@|$B|g") >> "$TMP/ck_new.txt"
        seconds taskset -c 0 env OMP_NUM_THREADS=1 $(echo "$@" | sed "s|@|$BASE/bin|g") >> "$TMP/ck_old.txt"
    done
    n=$(median < "$TMP/ck_new.txt"); o=$(median < "$TMP/ck_old.txt")
    echo "$lab $n $o" | awk '{n = NF; lab = $1; for (i = 2; i <= n - 2; i++) lab = lab " " $i
        printf "  %-50s %8.3f s  base %8.3f s  ratio %.3f\n", lab, $(n - 1), $n, $(n - 1) / $n}'
}
echo "checks: this build against $BASE, one core, median of 7 runs taken turn about"
: > "$TMP/ck_rn.txt"; : > "$TMP/ck_ro.txt"
for i in 1 2 3 4 5 6 7; do
    taskset -c 0 "$BUILD/bench/read_bench" "$TMP/ck_big.ecsv" | sed 's/.*MBps=\([0-9.]*\).*/\1/' >> "$TMP/ck_rn.txt"
    taskset -c 0 "$BASE/bench/read_bench" "$TMP/ck_big.ecsv" | sed 's/.*MBps=\([0-9.]*\).*/\1/' >> "$TMP/ck_ro.txt"
done
echo "$(median < "$TMP/ck_rn.txt") $(median < "$TMP/ck_ro.txt")" |
    awk '{printf "  %-50s %8.1f MB/s base %6.1f MB/s ratio %.3f (time)\n", "record reader, loads/1, 230 MB", $1, $2, $2 / $1}'
pair "trajopt: the approach, N = 100" @/trajopt -q --refine 0 "$V" -m "$M"
pair "bemt: one waypoint, trimmed, K = 17" @/bemt -q --polars tests/data/naca4412.csv "$V" "$TMP/ck_wp.ecsv"
pair "hanson: one waypoint, m = 1..10, 5 deg sphere" @/hanson -q "$TMP/ck_loads.ecsv"
pair "beamtrace: vertiport scene, BPF" @/beamtrace -q -s data/scenes/vertiport.scene "$TMP/ck_s1.ecsv"
pair "footprint: the vertiport's ground levels" @/footprint "$TMP/ck_ground.ecsv"
pair "sphere: stats of one sphere" @/sphere stats "$TMP/ck_s1.ecsv"
