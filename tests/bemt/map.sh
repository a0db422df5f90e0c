# bemt --map: the rotor map (rotormap/1) that trajopt flies with.  Each grid
# point is the trimmed BEMT of the same rotor and polars as the loads, so it
# must equal `bemt --totals` run on a waypoint with that flow and thrust;
# the grid, the threads, and bad input.
V=data/vehicles/quad1.vehicle
M=data/missions/approach.mission
P=tests/data/naca4412.csv
G="--map-u 0:30:3 --map-w -6:6:3 --map-ct 0.002:0.008:4"
bemt --polars "$P" --map $G "$V" "$M" > "$T/map.ecsv" 2> "$T/map.err"
t_ok "--map writes a valid rotormap/1 stream" rec check -s rotormap/1 "$T/map.ecsv"
t_true "3 x 3 x 4 grid points, ct fastest" \
    "rec select -c u_mps,w_mps,ct --header=none $T/map.ecsv | tr '\n' ' ' | grep -q '^0,-6,0.002 0,-6,0.004 0,-6,0.006 0,-6,0.008 0,0,0.002 .* 30,6,0.008 \$'"
t_true "V and alpha_disk beside u and w; rho and c of ISA at the mission's 200 m; Omega, R and blades of the vehicle" \
    "rec select -c u_mps,w_mps,V_mps,alpha_disk_deg,rho_kgpm3,c_mps,omega_radps,R_m,blades --header=none $T/map.ecsv | awk -F, '{v = sqrt(\$1 * \$1 + \$2 * \$2); a = (v > 0 ? atan2(\$2, \$1) * 45 / atan2(1, 1) : 0); if ((\$3 - v) ^ 2 > 1e-18 || (\$4 - a) ^ 2 > 1e-18 || (\$5 - 1.2016514844862909) ^ 2 > 1e-24 || (\$6 - 339.5237981349761) ^ 2 > 1e-18 || \$7 != 70 || \$8 != 1.92 || \$9 != 3) bad = 1} END {exit bad || NR != 36}'"
t_true "every point trimmed: thrust = ct rho pi Omega^2 R^4 within 1e-9; cp = power / (rho pi Omega^3 R^5); power = torque Omega" \
    "rec select -c ct,rho_kgpm3,omega_radps,R_m,thrust_N,power_W,torque_Nm,cp --header=none $T/map.ecsv | awk -F, '{k = \$2 * 3.14159265358979 * \$3 * \$3 * \$4 ^ 4; d = \$5 / (\$1 * k) - 1; e = \$8 / (\$6 / (k * \$3 * \$4)) - 1; f = \$6 / (\$7 * \$3) - 1; if (d * d > 1e-18 || e * e > 1e-18 || f * f > 1e-18) bad = 1} END {exit bad}'"

# the same points as waypoints through bemt --totals (trimmed by default)
trajopt -q --at 0 "$V" -m "$M" | rec select -w rotor=front_left > "$T/wp1.ecsv"
rec select -c u_mps,w_mps,ct --header=none "$T/map.ecsv" > "$T/pts.csv"
awk -F, -v pts="$T/pts.csv" 'BEGIN {OFS = ","; while ((getline l < pts) > 0) p[n++] = l}
    /^# end: / {next}
    /^#/ {print; next}
    !names {for (i = 1; i <= NF; i++) c[$i] = i; names = 1; print; next}
    {for (k = 0; k < n; k++) {split(p[k], q, ","); $c["wp"] = k; $c["V_mps"] = sqrt(q[1] * q[1] + q[2] * q[2]);
        $c["alpha_disk_deg"] = ($c["V_mps"] > 0 ? atan2(q[2], q[1]) * 45 / atan2(1, 1) : 0); $c["ct"] = q[3]; print; rows++}}
    END {print "# end: " rows + 0 " rows"}' \
    "$T/wp1.ecsv" > "$T/wpgrid.ecsv"
bemt -q --polars "$P" --totals "$V" "$T/wpgrid.ecsv" > "$T/direct.ecsv"
rec select -c power_bemt_W,collective_bemt_deg,torque_Nm --header=none "$T/direct.ecsv" > "$T/direct.csv"
rec select -c power_W,collective_deg,torque_Nm --header=none "$T/map.ecsv" > "$T/mapped.csv"
# (the two trims start from different collectives, trajopt's and the point
# below's, and stop within 5e-10 of the thrust; at 30 m/s they end up to
# 1.2e-5 deg apart, 3e-6 in power: the thrust is not smooth at that level)
t_true "each map point equals bemt --totals at that V, alpha_disk and ct (power within 1e-5, collective 1e-4 deg)" \
    "test \$(wc -l < $T/direct.csv) = 36 && paste -d, $T/direct.csv $T/mapped.csv | awk -F, '{d = \$1 / \$4 - 1; if (d * d > 1e-10 || (\$2 - \$5) ^ 2 > 1e-8) bad = 1} END {exit bad}'"
t_sh "the map does not depend on the number of threads" \
    "OMP_NUM_THREADS=1 bemt --polars $P --map $G $V $M 2>/dev/null | cmp -s - $T/map.ecsv"
# (not so edgewise: quad1's -41.5 deg blade at 30 m/s needs less power for
# ct 0.006 than for 0.002, whose collective puts the outer blade at negative lift)
t_true "in hover the power rises with the thrust" \
    "rec select -c power_W -w u_mps=0 -w w_mps=0 --header=none $T/map.ecsv | awk '{if (NR > 1 && \$1 <= p) bad = 1; p = \$1} END {exit bad || NR != 4}'"
t_true "hover (u = w = 0, ct 0.004): the figure of merit ct^1.5 / (sqrt 2 cp) of quad1's blade, 0.3 to 0.5" \
    "rec select -c u_mps,w_mps,ct,cp --header=none $T/map.ecsv | awk -F, '\$1 == 0 && \$2 == 0 && \$3 == 0.004 {fm = \$3 ^ 1.5 / sqrt(2) / \$4; n++} END {exit !(n == 1 && fm > 0.3 && fm < 0.5)}'"
bemt --polars "$P" -v --map "$V" "$M" 2>&1 > /dev/null | grep 'map:' > "$T/grid.txt"
t_true "the default grid from the mission: u every 3 m/s to 45, w every 2 m/s to +-14, ct every 0.001 to 0.021" \
    "grep -q 'map: 16 x 15 x 22 points: u 0..45 m/s, w -14..14 m/s, ct 0..0.021' $T/grid.txt"

# In axial descent BEMT's thrust can jump with the collective (the inflow's
# solution changes branch): a point there keeps the nearer side, and says so.
bemt --polars "$P" --map --map-u 0:0:1 --map-w 8:14:4 --map-ct 0.002:0.012:6 "$V" "$M" \
    > "$T/jump.ecsv" 2> "$T/jump.err"
t_true "a trim that ends on a jump of the thrust is a warning naming the point, not a silent value" \
    "rec check -s rotormap/1 $T/jump.ecsv && grep -Eq 'warning: --map: [1-9][0-9]* of 24 points end off their thrust.*at u = 0 m/s, w = 1[024] m/s' $T/jump.err"

# --- bad input ---
t_fail "--map without a mission" 2 "needs a vehicle file and a mission file" bemt --polars "$P" --map "$V"
t_fail "--map with --totals" 2 "no --totals" bemt --polars "$P" --map --totals "$V" "$M"
t_fail "--map-u not LO:HI:N" 2 "map-u: .*expected LO:HI:N" bemt --polars "$P" --map --map-u 0:30 "$V" "$M"
t_fail "--map-ct with HI below LO" 2 "map-ct: .*HI > LO" bemt --polars "$P" --map --map-ct 0.01:0.001:4 "$V" "$M"
t_fail "--map-u below 0" 1 "the edgewise speed u is >= 0" bemt --polars "$P" --map --map-u -3:30:3 "$V" "$M"
t_fail "a grid point no collective can trim: named" 1 "--map: no trim at u = 0 m/s, w = 0 m/s .*ct = 0.08" \
    bemt --polars "$P" --map --map-u 0:0:1 --map-w 0:0:1 --map-ct 0.01:0.08:2 "$V" "$M"
sed 's/^altitude_m.*/altitude_m = 90000/' "$M" > "$T/high.mission"
t_fail "a mission whose altitude ISA does not cover: file and line" 1 "high.mission:[0-9]+: key 'altitude_m': 90000 is outside \[0, 11000\]" \
    bemt --polars "$P" --map "$V" "$T/high.mission"
t_fail "a mission file that is not one" 1 "wp1.ecsv:[0-9]+" bemt --polars "$P" --map "$V" "$T/wp1.ecsv"
