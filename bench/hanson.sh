#!/bin/sh
# bench/hanson.sh: hanson at one waypoint of the seed's approach (t = 2.5 s:
# quad1, 4 rotors, 40 stations, bemt's default K = 17 load harmonics; the
# targets were set at K = 2, and a -K 2 run is the baseline) on the
# default 5 degree sphere (2664 directions), median of 7 runs of the whole
# program: m = 1..10 and BPF 1 only on both cores; m = 1..10 on one core
# (the baseline of the same session: the parallel speed-up); and a 90 degree
# sphere (15 directions: start-up, reading, writing) whose time is taken
# off to give the time per direction x rotor x station x harmonic.
# Targets: < 0.5 s for m = 1..10, < 0.05 s for BPF 1.
. bench/lib.sh
V=data/vehicles/quad1.vehicle
"$BUILD/bin/trajopt" -q --at 2.5 "$V" -m data/missions/approach.mission \
    | "$BUILD/bin/bemt" -q --polars tests/data/naca4412.csv "$V" > "$TMP/hanson_loads.ecsv"
K=$("$BUILD/bin/rec" select -c k --header=none "$TMP/hanson_loads.ecsv" | sort -n | tail -1)
run7() { : > "$TMP/t.txt"; for i in 1 2 3 4 5 6 7; do seconds "$@" >> "$TMP/t.txt"; done; median < "$TMP/t.txt"; }
L=$TMP/hanson_loads.ecsv
all=$(run7 "$BUILD/bin/hanson" -q "$L")
bpf=$(run7 "$BUILD/bin/hanson" -q -H 1 "$L")
one=$(run7 env OMP_NUM_THREADS=1 "$BUILD/bin/hanson" -q "$L")
base=$(run7 "$BUILD/bin/hanson" -q --grid 90 "$L")
"$BUILD/bin/trajopt" -q --at 2.5 "$V" -m data/missions/approach.mission \
    | "$BUILD/bin/bemt" -q -K 2 --polars tests/data/naca4412.csv "$V" > "$TMP/hanson_loads_k2.ecsv"
k2=$(run7 "$BUILD/bin/hanson" -q "$TMP/hanson_loads_k2.ecsv")
echo "hanson: one waypoint, 4 rotors, 40 stations, K = $K, 5 degree sphere (2664 directions), median of 7"
echo "$all $bpf $one $base $k2" | awk '{
    n = 2664 * 4 * 40 * 10
    printf "  %-52s %8.3f s\n", "m = 1..10, 2 threads", $1
    printf "  %-52s %8.3f s\n", "m = 1 (BPF), 2 threads", $2
    printf "  %-52s %8.3f s  (speed-up %.2f)\n", "baseline: m = 1..10, 1 thread", $3, $3 / $1
    printf "  %-52s %8.3f s\n", "start-up, read, write (90 degree sphere, m = 1..10)", $4
    printf "  %-52s %8.1f ns (one core: %.1f ns)\n", "per direction x rotor x station x harmonic", 1e9 * ($1 - $4) / n, 1e9 * ($3 - $4) / n
    printf "  %-52s %8.3f s  (ratio %.2f)\n", "baseline: m = 1..10, 2 threads, loads with K = 2", $5, $1 / $5
    printf "  target (set at K = 2) < 0.5 s for m = 1..10: %s at K = 2, %s at the default; < 0.05 s for BPF 1: %s\n", $5 < 0.5 ? "met" : "NOT met", $1 < 0.5 ? "met" : "NOT met", $2 < 0.05 ? "met" : "NOT met"
}'
