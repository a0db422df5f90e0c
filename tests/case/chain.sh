# One consistent chain by default: what a user who types the README gets.
# The README's first pipeline, run as written up to bemt, gives loads whose
# thrust is trajopt's; so does bemt's default in both manoeuvres, with the
# XFOIL polars the pipeline uses.
awk '/^```/ {n++; next} n == 1' README.md > "$T/pipeline"
t_true "the README's first block is the pipeline trajopt | bemt | hanson | beamtrace | footprint" \
    "grep -q '^trajopt ' $T/pipeline && grep -q '| bemt ' $T/pipeline && grep -q '| footprint ' $T/pipeline"
# its lines up to bemt's, the last continuation dropped
awk '{print} /\| bemt / {exit}' "$T/pipeline" | sed '$ s/ *\\$//' > "$T/first"
sh "$T/first" > "$T/loads.ecsv" 2> "$T/first.err"
t_ok "the README's trajopt | bemt runs as written and writes loads/1" rec check -s loads/1 "$T/loads.ecsv"
# thrust of a rotor row: B sum over stations of fx(k = 0) dr, against ct rho pi Omega^2 R^4
rec select -c wp,rotor,dr_m,fx_re_Npm,blades,ct,rho_kgpm3,omega_radps,R_m -w k=0 --header=none "$T/loads.ecsv" |
    awk -F, '{k = $1 "," $2; T[k] += $5 * $3 * $4; want[k] = $6 * $7 * 3.14159265358979 * $8 * $8 * $9 ^ 4}
        END {for (k in T) {d = T[k] / want[k] - 1; if (d < 0) d = -d; if (d > worst) worst = d; n++}
             printf "%d %.6g\n", n, worst}' > "$T/worst"
echo "# the README's pipeline: rotor rows, worst relative thrust error: $(cat "$T/worst")"
t_true "the README's pipeline: every waypoint's and rotor's thrust is trajopt's within 1 % (trimmed, not 2.2 times it)" \
    "awk '{exit !(\$1 == 128 && \$2 <= 0.01)}' $T/worst"
for man in approach departure; do
    trajopt -q data/vehicles/quad1.vehicle -m data/missions/$man.mission > "$T/$man.ecsv"
    bemt -q --totals data/vehicles/quad1.vehicle "$T/$man.ecsv" > "$T/$man.tot"
    t_true "$man: bemt's default thrust equals trajopt's within 1 % at every waypoint and rotor" \
        "rec select -c ct,ct_bemt --header=none $T/$man.tot | awk -F, '{d = \$2 / \$1 - 1; if (d < 0) d = -d; if (d > 0.01) bad = 1; n++} END {exit bad || n < 100}'"
done

# trajopt flies with bemt's rotor map: its power and collective at every
# waypoint are those of bemt --totals (trimmed) within 3 % and 0.3 deg
# (measured with the default grid: 0.086 % and 0.001 deg in the approach,
# 0.28 % and 0.024 deg in the departure).  Under ASan a coarser grid (384
# points; measured 0.71 % and 0.041 deg) keeps the time down.
GRID=
case $BUILD in *asan*) GRID="--map-u 0:45:6 --map-w -14:14:8 --map-ct 0:0.021:8" ;; esac
bemt -q --map $GRID data/vehicles/quad1.vehicle data/missions/approach.mission > "$T/quad1.map"
t_ok "bemt --map of quad1 for the approach's air" rec check -s rotormap/1 "$T/quad1.map"
for man in approach departure; do
    trajopt -q --rotor-map "$T/quad1.map" data/vehicles/quad1.vehicle -m data/missions/$man.mission > "$T/$man.map.ecsv"
    bemt -q --totals data/vehicles/quad1.vehicle "$T/$man.map.ecsv" > "$T/$man.map.tot"
    rec select -c power_W,power_bemt_W,collective_deg,collective_bemt_deg --header=none "$T/$man.map.tot" \
        | awk -F, '{d = $1 / $2 - 1; if (d < 0) d = -d; if (d > p) p = d; c = $3 - $4; if (c < 0) c = -c; if (c > a) a = c; n++}
                   END {printf "%d %.6g %.6g\n", n, p, a}' > "$T/$man.agree"
    echo "# $man with the map against bemt --totals: rows, worst relative power, worst collective (deg): $(cat "$T/$man.agree")"
    t_true "$man with the rotor map: trajopt's power within 3 % and collective within 0.3 deg of bemt --totals at every waypoint and rotor" \
        "awk '{exit !(\$1 > 100 && \$2 <= 0.03 && \$3 <= 0.3)}' $T/$man.agree"
done
sed 's/^cost .*/cost = energy/' data/missions/approach.mission > "$T/energy.mission"
for mis in data/missions/approach.mission "$T/energy.mission"; do
    trajopt -N 6 --refine 0 --check-tol 1 --check-derivatives "$T/deriv.txt" --rotor-map "$T/quad1.map" \
        data/vehicles/quad1.vehicle -m "$mis" > /dev/null 2> "$T/deriv.err"
    t_true "Ipopt's derivative checker (second order) with the map, $(basename "$mis"): no entry flagged" \
        "grep -q 'derivative checker (second order, relative tolerance 1e-4, at the start point): 0 entries flagged' $T/deriv.err && grep -q 'Starting derivative checker for second derivatives' $T/deriv.txt"
done
