# The paper's findings (Section III.C) on the case study, run by the demo's
# own driver (tools/case_study.sh) at a reduced resolution: receivers 20 m
# apart (1 900), beams every 2 degrees, BPF 1, the bundled polar.  Regions
# are the paper's boxes on the ground and roofs, energy means: "beneath"
# X = [-500, -250], Y = [-100, 100] (where the paper sees Case 3 fall), the
# building area X = [-500, -100], Y = [-100, 100], and "far" X = [200, 400],
# Y = [-100, 100] (where it sees Case 3 rise by 10 dB).
# (the rotor map on a coarse grid, into the test's own cache)
OUT="$T/out" SPACING=20 DTHETA=2 FLIGHT=0 POLARS=tests/data/naca4412.csv MAPS="$T/maps" \
    MAP_GRID="--map-u 0:45:6 --map-w -14:14:8 --map-ct 0:0.021:8" \
    sh tools/case_study.sh > "$T/log" 2>&1
t_true "the case-study driver runs (reduced resolution)" "test -s $T/out/cases.txt && test -s $T/out/fig6_case4.png"
t_true "the driver flies trajopt with bemt's rotor map, built once into the cache" \
    "grep -q 'rotor map $T/maps/quad1-' $T/log && test \$(ls $T/maps | wc -l) = 1 && grep -q 'rotor-map' $T/out/approach.ecsv"
region() { # case x0 x1 y0 y1 -> energy mean dB over ground and roofs
    rec select -c rx_m,ry_m,spl_dB --header=none "$T/out/ground_case$1.ecsv" | awk -F, \
        -v x0=$2 -v x1=$3 -v y0=$4 -v y1=$5 '$1 >= x0 && $1 <= x1 && $2 >= y0 && $2 <= y1 && $3 != "-inf" {e += 10 ^ ($3 / 10); n++}
        END {printf "%.2f", n ? 10 * log(e / n) / log(10) : -999}'
}
for c in 1 2 3 4; do
    echo "$c $(region $c -500 -250 -100 100) $(region $c -500 -100 -100 100) $(region $c 200 400 -100 100)"
done > "$T/regions"
awk 'NR > 2 {print $1, $7}' "$T/out/cases.txt" > "$T/max"
sed 's/^/# case, beneath [-500,-250], building area, far [200,400] (dB): /' "$T/regions"
# v CASE COLUMN: a region's level (2 beneath, 3 building area, 4 far)
v() { awk -v c=$1 -v k=$2 '$1 == c {print $k}' "$T/regions"; }
echo "# Case 3 - Case 2: beneath $(echo "$(v 3 2) $(v 2 2)" | awk '{print $1 - $2}'), far $(echo "$(v 3 4) $(v 2 4)" | awk '{print $1 - $2}'); Case 1 - Case 2: building area $(echo "$(v 1 3) $(v 2 3)" | awk '{print $1 - $2}'), far $(echo "$(v 1 4) $(v 2 4)" | awk '{print $1 - $2}')"
t_true "pitch down (Case 3) raises the far region against Case 2 (paper: about +10 dB; here > 4 dB)" \
    "awk '\$1 == 3 {a = \$4} \$1 == 2 {b = \$4} END {exit !(a > b + 4)}' $T/regions"
t_true "pitch down (Case 3) lowers the region the paper calls beneath, X -500..-250 (> 2 dB)" \
    "awk '\$1 == 3 {a = \$2} \$1 == 2 {b = \$2} END {exit !(a < b - 2)}' $T/regions"
t_true "levels rise with speed, nose down: Case 4's maximum is > 10 dB above Case 3's" \
    "awk '\$1 == 4 {a = \$2} \$1 == 3 {b = \$2} END {exit !(a > b + 10)}' $T/max"
t_true "levels rise with speed, nose up: Case 1 is louder than Case 2 far away (> 2 dB)" \
    "awk '\$1 == 1 {a = \$4} \$1 == 2 {b = \$4} END {exit !(a > b + 2)}' $T/regions"
# shielding: Case 2 over the scene without its buildings, the ground
# receivers of the block area (x -560..-100) compared one by one
grep -v '^box_m' "$T/out/work/vertiport_20.scene" > "$T/flat.scene"
beamtrace -q -s "$T/flat.scene" --temperature 22 --dtheta 2 "$T/out/sphere_case2.ecsv" > "$T/flat.ecsv"
rec select -c rx_m,ry_m,surface,spl_dB --header=none "$T/out/ground_case2.ecsv" | awk -F, '$3 == "ground" {print $1 ":" $2 "," $4}' | sort > "$T/with"
rec select -c rx_m,ry_m,spl_dB --header=none "$T/flat.ecsv" | awk -F, '{print $1 ":" $2 "," $3}' | sort > "$T/without"
join -t, "$T/with" "$T/without" | awk -F'[,:]' '$1 >= -560 && $1 <= -100 {print $3 - $4}' | sort -g \
    | awk '{v[NR] = $1} END {printf "%d %.2f\n", NR, v[int((NR + 1) / 2)]}' > "$T/shield"
echo "# shielding, Case 2: ground receivers among the blocks, with - without the buildings: $(cat "$T/shield") [receivers, median dB]"
t_true "receivers behind buildings are shielded: the median street receiver among the blocks loses > 6 dB" \
    "awk '{exit !(\$1 > 100 && \$2 < -6)}' $T/shield"
