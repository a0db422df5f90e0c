#!/bin/sh
# bench/beamtrace.sh: beamtrace on hanson's noise sphere of quad1 at 2.5 s
# into the approach (5 deg sphere grid), median of 5 runs of the whole
# program on both cores:
#   - flat rigid ground with 10 201 ground receivers (10 m over 1 km x 1 km),
#     at 5, 2 and 1 deg beam spacing (how time grows with beams), one
#     harmonic, and two harmonics at 2 deg (the cost of a harmonic);
#   - 40 401 receivers (5 m) at 2 deg (how time grows with receivers);
#   - one core at 2 deg (the parallel speed-up);
#   - a case-study-like town: a 130 m tower carrying the vertiport at
#     (0, 0, 130) among six high-rise blocks, ground and roof receivers at
#     5 m over 1200 m x 600 m (about 29 000), rigid, 3 reflections, 2 deg;
#   - the case study's scene (data/scenes/vertiport.scene, 29 161 receivers)
#     with the default launch spacing in quiescent air at 22 C (2 deg: the
#     automatic spacing of beamtrace/spacing.h costs nothing there) and in
#     the refracting profile tests/data/atmosphere.csv (finer beams).
# Beams per second and receiver updates per second come from -v.
. bench/lib.sh
V=data/vehicles/quad1.vehicle
B=$BUILD/bin
"$B/trajopt" -q --at 2.5 "$V" -m data/missions/approach.mission \
    | "$B/bemt" -q --polars tests/data/naca4412.csv "$V" > "$TMP/bt_loads.ecsv"
"$B/hanson" -q -H 1 "$TMP/bt_loads.ecsv" > "$TMP/bt_s1.ecsv"
"$B/hanson" -q -H 1-2 "$TMP/bt_loads.ecsv" > "$TMP/bt_s2.ecsv"
flat() { # spacing -> scene file
    printf 'ground_z_m = 0\nground_material = rigid\nreceiver_spacing_m = %s\nreceiver_region_m = -500 500 -500 500\nreceiver_surfaces = ground\n' "$1" > "$TMP/bt_flat$1.scene"
}
flat 10
flat 5
cat > "$TMP/bt_town.scene" <<'EOF'
# a case-study-like town: the vertiport tower and six blocks
ground_z_m = 0
ground_material = rigid
building_material = rigid
box_m = -15 -15 15 15 130
box_m = 60 -120 110 -60 80
box_m = 60 60 110 120 95
box_m = -140 50 -90 110 60
box_m = -150 -110 -100 -60 70
box_m = 500 -80 560 -20 45
box_m = -400 100 -340 160 55
receiver_spacing_m = 5
receiver_region_m = -300 900 -300 300
receiver_surfaces = ground roof
EOF
run5() { # median wall seconds of 5 runs of a command
    : > "$TMP/bt_t.txt"
    for i in 1 2 3 4 5; do seconds "$@" >> "$TMP/bt_t.txt"; done
    median < "$TMP/bt_t.txt"
}
counts() { # beams and receiver updates of one -v run: "beams updates receivers"
    "$@" -v 2>&1 >/dev/null | sed -n 's/.*: \([0-9]*\) beams, .* of \([0-9]*\) receivers hit, \([0-9]*\) receiver updates.*/\1 \3 \2/p'
}
line() { # label, then the command
    lab=$1; shift
    t=$(run5 "$@")
    c=$(counts "$@")
    echo "$lab $t $c" | awk '{
        n = NF; lab = $1; for (i = 2; i <= n - 4; i++) lab = lab " " $i
        t = $(n - 3); b = $(n - 2); u = $(n - 1); r = $n
        printf "  %-44s %7.3f s  %6d beams %9.0f beams/s  %6d rx  %8.2e updates/s\n", lab, t, b, b / t, r, u / t
    }'
}
echo "beamtrace: quad1's sphere at 2.5 s of the approach (5 deg grid), median of 5 runs, 2 cores"
line "flat ground, 10201 rx, 5 deg, 1 harmonic" "$B/beamtrace" -s "$TMP/bt_flat10.scene" --dtheta 5 "$TMP/bt_s1.ecsv"
line "flat ground, 10201 rx, 2 deg, 1 harmonic" "$B/beamtrace" -s "$TMP/bt_flat10.scene" --dtheta 2 "$TMP/bt_s1.ecsv"
line "flat ground, 10201 rx, 1 deg, 1 harmonic" "$B/beamtrace" -s "$TMP/bt_flat10.scene" --dtheta 1 "$TMP/bt_s1.ecsv"
line "flat ground, 10201 rx, 2 deg, 2 harmonics" "$B/beamtrace" -s "$TMP/bt_flat10.scene" --dtheta 2 "$TMP/bt_s2.ecsv"
line "flat ground, 40401 rx, 2 deg, 1 harmonic" "$B/beamtrace" -s "$TMP/bt_flat5.scene" --dtheta 2 "$TMP/bt_s1.ecsv"
line "one core: flat, 10201 rx, 2 deg, 1 harmonic" taskset -c 0 "$B/beamtrace" -s "$TMP/bt_flat10.scene" --dtheta 2 "$TMP/bt_s1.ecsv"
line "town (case-study-like), 3 reflections, 2 deg" "$B/beamtrace" -s "$TMP/bt_town.scene" --dtheta 2 "$TMP/bt_s1.ecsv"
line "town, 3 reflections, 1 deg" "$B/beamtrace" -s "$TMP/bt_town.scene" --dtheta 1 "$TMP/bt_s1.ecsv"
line "vertiport scene, default spacing, 22 C" "$B/beamtrace" -s data/scenes/vertiport.scene --temperature 22 "$TMP/bt_s1.ecsv"
line "vertiport scene, default spacing, profile" "$B/beamtrace" -s data/scenes/vertiport.scene -a tests/data/atmosphere.csv "$TMP/bt_s1.ecsv"
echo "  (one waypoint: each time is a waypoint x harmonic; the 2-harmonic run less the 1-harmonic one is the cost of a further harmonic)"
