#!/bin/sh
# case_study.sh: the paper's case study (Yunus, Varriale and Snellen, AIAA
# 2024-3335, Section III) from the bundled data, into $OUT (default out/).
# Run by `make demo`; the findings tests (tests/case/) run it at a reduced
# resolution through the same variables:
#   OUT        output folder (out)
#   SPACING    receiver spacing on the scene's surfaces, m (5: 29 000 receivers)
#   DTHETA     beam spacing of the four cases, degrees (1)
#   FLIGHT     0 to skip the whole-flight maps (1)
#   FLIGHT_H   harmonics of the whole-flight maps (1-8)
#   FLIGHT_DT  waypoint spacing of the whole-flight maps, s (1)
#   FLIGHT_SPACING, FLIGHT_DTHETA   their receivers and beams (10 m, 2 degrees)
#   POLARS     XFOIL polar cache (~/.cache/vtolnoise/polars), or a polar file
#   TEMPERATURE_C  the quiescent air (22)
#   VEHICLE    the vehicle file (data/vehicles/quad1.vehicle; quad1_tw10 has the
#              blade twisted for hover)
#   ROTORMAP   1 (default): trajopt flies with the rotor map of bemt --map,
#              built once per vehicle, blade, mission air and bemt, and cached
#              beside the polars (MAPS, ~/.cache/vtolnoise/maps); 0: trajopt's
#              momentum model
#   MAP_GRID   bemt --map's grid options (default: bemt's own grid)
# Prints where each file is and how long each stage took.
set -eu
BUILD=${BUILD:-build}
PATH=$(pwd)/$BUILD/bin:$PATH
OUT=${OUT:-out}
SPACING=${SPACING:-5}
DTHETA=${DTHETA:-1}
FLIGHT=${FLIGHT:-1}
FLIGHT_H=${FLIGHT_H:-1-8}
FLIGHT_DT=${FLIGHT_DT:-1}
FLIGHT_SPACING=${FLIGHT_SPACING:-10}
FLIGHT_DTHETA=${FLIGHT_DTHETA:-2}
TEMPERATURE_C=${TEMPERATURE_C:-22}
V=${VEHICLE:-data/vehicles/quad1.vehicle}
ROTORMAP=${ROTORMAP:-1}
MAP_GRID=${MAP_GRID:-}
MISSIONS=data/missions
mkdir -p "$OUT"
W=$OUT/work
mkdir -p "$W"
if [ -n "${POLARS:-}" ] && [ -f "$POLARS" ]; then
    PFLAG="--polars $POLARS"
else
    PFLAG="--cache ${POLARS:-${XDG_CACHE_HOME:-$HOME/.cache}/vtolnoise/polars}"
fi

# the scene at a receiver spacing (the file names no other file)
scene_at() { # spacing -> path
    sed "s/^receiver_spacing_m = .*/receiver_spacing_m = $1/" data/scenes/vertiport.scene > "$W/vertiport_$1.scene"
    echo "$W/vertiport_$1.scene"
}
S=$(scene_at "$SPACING")

# stage timing: run STAGE CMD... adds CMD's wall time to STAGE's total
: > "$W/times"
now() { date +%s.%N; }
run() {
    _st=$1; shift
    _t0=$(now)
    "$@"
    _t1=$(now)
    echo "$_st $_t0 $_t1" >> "$W/times"
}
files=""
made() { files="$files $*"; }

echo "case study: $V, receivers every $SPACING m, beams every $DTHETA degrees, $TEMPERATURE_C C" >&2

# --- the rotor map trajopt flies with (both missions fly at the same
# altitude, so the approach's air serves both; trajopt checks it) ---
TFLAG=""
if [ "$ROTORMAP" = 1 ]; then
    blade=$(sed -n 's/^blade_file *= *\([^ #]*\).*/\1/p' "$V" | head -1)
    case $blade in /*) ;; *) blade=$(dirname "$V")/$blade ;; esac
    polar_key=$PFLAG
    case $PFLAG in --polars*) polar_key=$(cat "$POLARS") ;; esac
    key=$( { cat "$V" "$blade" "$MISSIONS/approach.mission" "$(command -v bemt)"; echo "$polar_key $MAP_GRID"; } \
        | sha256sum | cut -c1-16)
    MAPS=${MAPS:-${XDG_CACHE_HOME:-$HOME/.cache}/vtolnoise/maps}
    mkdir -p "$MAPS"
    MAPFILE=$MAPS/$(basename "$V" .vehicle)-$key.ecsv
    if [ ! -s "$MAPFILE" ]; then
        run bemt bemt -q $PFLAG --map $MAP_GRID "$V" "$MISSIONS/approach.mission" > "$MAPFILE.tmp"
        mv "$MAPFILE.tmp" "$MAPFILE"
    fi
    echo "case study: rotor map $MAPFILE" >&2
    TFLAG="--rotor-map $MAPFILE"
fi

# --- trajectories (Fig. 3) ---
for man in approach departure; do
    run trajopt trajopt -q $TFLAG "$V" -m "$MISSIONS/$man.mission" > "$OUT/$man.ecsv"
    made "$OUT/$man.ecsv"
    if rec --help 2>&1 | grep -q "plot"; then
        run plots rec plot -x t_s -y V_mps -y pitch_deg,alpha_disk_deg -y ct -y power_W -y x_m --by rotor \
            --title "$man: quad1, minimum time (Fig. 3)" -o "$OUT/fig3_$man.png" "$OUT/$man.ecsv"
        made "$OUT/fig3_$man.png"
    fi
done

# --- the four cases (Table 4): A, B of the approach, C, D of the departure ---
run trajopt trajopt -q $TFLAG --at 2.5,13 "$V" -m "$MISSIONS/approach.mission" > "$W/wp_AB.ecsv"
run trajopt trajopt -q $TFLAG --at 2.5,15 "$V" -m "$MISSIONS/departure.mission" > "$W/wp_CD.ecsv"
for p in AB CD; do
    run bemt bemt -q $PFLAG "$V" "$W/wp_$p.ecsv" > "$W/loads_$p.ecsv"
    run hanson hanson -q -H 1 "$W/loads_$p.ecsv" > "$W/sphere_$p.ecsv"
done
# case n: its waypoint's sphere, ground levels and map
case_of() { # case -> "pair wp"
    case $1 in 1) echo "AB 0" ;; 2) echo "AB 1" ;; 3) echo "CD 0" ;; 4) echo "CD 1" ;; esac
}
for c in 1 2 3 4; do
    set -- $(case_of $c)
    rec select -w wp=$2 "$W/sphere_$1.ecsv" > "$OUT/sphere_case$c.ecsv"
    rec select -w wp=$2 "$W/wp_$1.ecsv" > "$W/wp_case$c.ecsv"
    run beamtrace beamtrace -q -s "$S" --temperature "$TEMPERATURE_C" --dtheta "$DTHETA" \
        "$OUT/sphere_case$c.ecsv" > "$OUT/ground_case$c.ecsv"
    made "$OUT/sphere_case$c.ecsv" "$OUT/ground_case$c.ecsv"
done
# one colour range for the spheres (Fig. 5) and one for the maps (Fig. 6)
rng() { # column files... -> lo:hi, the max rounded up to 5 dB and 50 dB below
    for f in "$@"; do rec select -c "$col" --header=none "$f"; done | grep -v inf \
        | awk 'NR == 1 || $1 > m {m = $1} END {hi = 5 * int(m / 5 + 1); printf "%d:%d\n", hi - 50, hi}'
}
col=spl_dB
SR=$(rng "$OUT"/sphere_case[1-4].ecsv)
GR=$(rng "$OUT"/ground_case[1-4].ecsv)
for c in 1 2 3 4; do
    run sphere sphere png -o "$OUT/fig5_case$c.png" --range "$SR" "$OUT/sphere_case$c.ecsv"
    run footprint footprint -q --wp "$(rec select -c wp --header=none "$OUT/ground_case$c.ecsv" | head -1)" \
        -H 1 -s "$S" --track "$W/wp_case$c.ecsv" --range "$GR" --contours 40,50,60 \
        --title "Case $c: BPF 1 on the ground (Fig. 6)" --png "$OUT/fig6_case$c.png" \
        --table "$W/fp_case$c.ecsv" "$OUT/ground_case$c.ecsv"
    made "$OUT/fig5_case$c.png" "$OUT/fig6_case$c.png"
done
# one stream of the four spheres, the case number as the waypoint: the first
# header, then every file's rows, and one end line counting them all
awk 'FNR == 1 {names = 0; k++} /^# end: / {next} /^#/ {if (k == 1) print; next}
     !names++ {if (k == 1) print; next} {sub(/^[^,]*/, k); print; rows++}
     END {print "# end: " rows + 0 " rows"}' \
    "$OUT"/sphere_case[1-4].ecsv > "$W/spheres.ecsv"
run sphere sphere png --grid -o "$OUT/fig5.png" --range "$SR" "$W/spheres.ecsv"
made "$OUT/fig5.png"
# differences: Case 1 - Case 2 and Case 3 - Case 2
for c in 1 3; do
    run footprint footprint diff -q -s "$S" --range -20:20 --title "Case $c - Case 2, BPF 1" \
        --png "$OUT/fig6_diff_case${c}_case2.png" "$W/fp_case2.ecsv" "$W/fp_case$c.ecsv" \
        > "$W/diff_case${c}.ecsv"
    made "$OUT/fig6_diff_case${c}_case2.png"
done

# --- out/cases.txt ---
{
    printf '# the four cases at BPF 1 (m = 1); levels in dB re 20 uPa on the ground and roofs\n'
    printf '# beneath: |x - x_source| <= 50, |y| <= 50; far: the open region x 200..400, |y| <= 100\n'
    printf '%-5s %7s %9s %8s %8s %8s %8s %8s %10s %9s %8s\n' case V_mps alpha_deg x_m y_m z_m \
        max_dB max_x_m max_y_m beneath far
    for c in 1 2 3 4; do
        set -- $(rec select -c V_mps,alpha_disk_deg,x_m,y_m,z_m --header=none "$W/wp_case$c.ecsv" | head -1 | tr ',' ' ')
        rec select -c rx_m,ry_m,spl_dB --header=none "$OUT/ground_case$c.ecsv" | awk -F, -v c=$c \
            -v V="$1" -v a="$2" -v xs="$3" -v ys="$4" -v zs="$5" '
            function db(e, n) { return n ? 10 * log(e / n) / log(10) : -999 }
            $3 != "-inf" {
                if (!n++ || $3 > mx) {mx = $3; mxx = $1; mxy = $2}
                dx = $1 - xs; if (dx < 0) dx = -dx; ay = $2 < 0 ? -$2 : $2
                if (dx <= 50 && ay <= 50) {eb += 10 ^ ($3 / 10); nb++}
                if ($1 >= 200 && $1 <= 400 && ay <= 100) {ef += 10 ^ ($3 / 10); nf++}
            }
            END {printf "%-5d %7.2f %9.2f %8.1f %8.1f %8.1f %8.1f %8.0f %10.0f %9.1f %8.1f\n",
                 c, V, a, xs, ys, zs, mx, mxx, mxy, db(eb, nb), db(ef, nf)}'
    done
} > "$OUT/cases.txt"
made "$OUT/cases.txt"

# --- whole-flight LAmax and SEL maps ---
if [ "$FLIGHT" = 1 ]; then
    FS=$(scene_at "$FLIGHT_SPACING")
    for man in approach departure; do
        run trajopt trajopt -q $TFLAG --dt "$FLIGHT_DT" "$V" -m "$MISSIONS/$man.mission" > "$W/flight_$man.ecsv"
        run bemt bemt -q $PFLAG "$V" "$W/flight_$man.ecsv" > "$W/flight_loads_$man.ecsv"
        run hanson hanson -q -H "$FLIGHT_H" "$W/flight_loads_$man.ecsv" > "$W/flight_sphere_$man.ecsv"
        run beamtrace beamtrace -q -s "$FS" --temperature "$TEMPERATURE_C" --dtheta "$FLIGHT_DTHETA" \
            "$W/flight_sphere_$man.ecsv" > "$W/flight_ground_$man.ecsv"
        for m in lamax sel; do
            run footprint footprint -q -m $m -s "$FS" --track "$W/flight_$man.ecsv" --contours 50,60,70 \
                --title "$man: whole-flight $(case $m in lamax) echo LAmax ;; *) echo SEL ;; esac), harmonics $FLIGHT_H" \
                --png "$OUT/${man}_$m.png" --asc "$OUT/${man}_$m.asc" \
                --table "$OUT/${man}_footprint.ecsv" "$W/flight_ground_$man.ecsv"
            made "$OUT/${man}_$m.png" "$OUT/${man}_$m.asc"
        done
        made "$OUT/${man}_footprint.ecsv"
    done
fi

# --- report ---
echo "case study: files" >&2
for f in $files; do echo "  $f" >&2; done
echo "case study: time per stage (wall)" >&2
awk '{t[$1] += $3 - $2; tot += $3 - $2; if (!($1 in o)) o[$1] = ++n} END {
    for (s in o) k[o[s]] = s
    for (i = 1; i <= n; i++) printf "  %-10s %7.2f s\n", k[i], t[k[i]]
    printf "  %-10s %7.2f s\n", "total", tot}' "$W/times" >&2
cat "$OUT/cases.txt" >&2
