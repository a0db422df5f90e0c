# CLI cases of trajopt: output streams, options, Ipopt kept off stdout, and
# bad input (file and line named, exit 1, nothing on stdout).
V=data/vehicles/quad1.vehicle
A=data/missions/approach.mission
D=data/missions/departure.mission

# --- output ---
trajopt -q "$V" -m "$A" > "$T/a.ecsv" 2> "$T/a.err"
t_ok "the approach is a valid waypoints/1 stream" rec check -s waypoints/1 "$T/a.ecsv"
t_true "every 0.5 s and at t_f, four rotors each: 32 waypoints x 4 rows" \
    "test \$(rec select -c wp --header=none $T/a.ecsv | wc -l) = 128"
t_true "the last waypoint is t_f" \
    "rec select -c t_s --header=none $T/a.ecsv | tail -1 | grep -q '^15\.46'"
t_true "-q: nothing on stderr" "test ! -s $T/a.err"
t_sh "--at: the given times, in order" \
    "trajopt -q --at 2.5,13 $V -m $A | rec select -c t_s --where rotor=rear_left --header=none | tr '\n' ' ' | grep -qx '2.5 13 '"
t_sh "--nodes: N + 1 waypoints" \
    "test \$(trajopt -q --nodes -N 100 $V -m $A | rec select -c wp --where rotor=front_left --header=none | wc -l) = 101"
t_sh "-N 40 fails the forward check (0.017): the mesh is doubled to N = 80" \
    "trajopt --nodes -N 40 $V -m $A 2> $T/ref.err | rec select -c wp --where rotor=front_left --header=none | wc -l | grep -qx 81 && grep -q 'refining the mesh to N = 80' $T/ref.err"
t_sh "--dt 1: 18 waypoints of the departure (t_f = 17.07 s)" \
    "test \$(trajopt -q --dt 1 $V -m $D | rec select -c wp --where rotor=front_left --header=none | wc -l) = 19"
t_sh "--states: a valid states/1 stream" "trajopt -q --states $V -m $D | rec check -s states/1 -"
t_sh "the history names the command" "trajopt -q --at 1 $V -m $A | grep -q \"history\" && trajopt -q --at 1 $V -m $A | grep -q 'trajopt 0.1.0: trajopt -q --at 1'"
t_sh "--header=none: rows only" "trajopt -q --at 1 --header=none $V -m $A | head -1 | grep -q '^0,1,'"
t_sh "-v: Ipopt's iterations on stderr, the stream intact" \
    "trajopt -v --at 1 $V -m $A 2> $T/v.err | rec check -s waypoints/1 - && grep -q 'ipopt iteration 5' $T/v.err"
t_sh "-vv: Ipopt's own log goes to stderr, never to stdout" \
    "trajopt -vv --at 1 $V -m $A 2> $T/vv.err | rec check -s waypoints/1 - && grep -q 'EXIT: Optimal Solution Found' $T/vv.err"
mkdir -p "$T/cwd" && printf 'max_iter 2\n' > "$T/cwd/ipopt.opt"
t_sh "an ipopt.opt in the working directory is ignored" \
    "cd $T/cwd && $ROOT/$BUILD/bin/trajopt -q --at 1 $ROOT/$V -m $ROOT/$A | $ROOT/$BUILD/bin/rec check -s waypoints/1 -"
t_sh "the same input gives the same bytes" \
    "trajopt -q $V -m $A > $T/a2.ecsv && cmp -s $T/a.ecsv $T/a2.ecsv"

# --- bad input: file and line, exit 1, no records ---
sed 's/^mass_kg = 455/mass_lb = 1003/' $V > "$T/unit.vehicle"
t_fail "a vehicle key in the wrong unit" 1 "unit.vehicle:[0-9]+: key 'mass_lb': wrong unit; vehicle/1 wants 'mass_kg'" trajopt "$T/unit.vehicle" -m "$A"
grep -v '^mass_kg' $V > "$T/missing.vehicle"
t_fail "a vehicle without its mass" 1 "missing.vehicle: missing required key 'mass_kg'" trajopt "$T/missing.vehicle" -m "$A"
grep -v '^altitude_m' $A > "$T/missing.mission"
t_fail "a mission without its altitude" 1 "missing.mission: missing required key 'altitude_m'" trajopt "$V" -m "$T/missing.mission"
sed 's/^cruise_speed_mps = 36/cruise_speed_mps = 36kt/' $A > "$T/kt.mission"
t_fail "a speed with a unit glued on" 1 "kt.mission:[0-9]+: key 'cruise_speed_mps': value 1 '36kt': not a number" trajopt "$V" -m "$T/kt.mission"
sed 's/^manoeuvre = approach/manoeuvre = landing/' $A > "$T/man.mission"
t_fail "an unknown manoeuvre" 1 "man.mission:[0-9]+: manoeuvre: 'landing' is not approach or departure" trajopt "$V" -m "$T/man.mission"
sed 's/^cost = time/cost = mix/' $A > "$T/mix.mission"
t_fail "cost = mix without its weight" 1 "mix.mission:[0-9]+: cost: cost = mix needs energy_weight_pJ" trajopt "$V" -m "$T/mix.mission"
sed -e 's/^cruise_speed_mps = 36/cruise_speed_mps = 70/' -e 's/^u_max_mps = 40/u_max_mps = 80/' $A > "$T/fast.mission"
t_fail "a cruise speed beyond the power available" 1 "fast.mission: cruise trim at 70 m/s needs 1[0-9][0-9.]* kW, beyond the power available \(100 kW\)" trajopt "$V" -m "$T/fast.mission"
sed 's/^cruise_speed_mps = 36/cruise_speed_mps = 45/' $A > "$T/bound.mission"
t_fail "a cruise speed beyond the velocity bound" 1 "bound.mission:[0-9]+: cruise_speed_mps: 45 m/s is beyond the velocity bound u_max_mps = 40" trajopt "$V" -m "$T/bound.mission"
sed 's/^t_max_s = 60/t_max_s = 5/' $A > "$T/short.mission"
t_fail "no manoeuvre within t_max_s: Ipopt's failure, exit 1" 1 "short.mission: Ipopt failed: .*infeasible" trajopt "$V" -m "$T/short.mission"
t_fail "a vehicle file that is not there" 1 "nosuch.vehicle" trajopt "$T/nosuch.vehicle" -m "$A"
sed 's/^hub_y_m = .*/hub_y_m = -2.1 inf -2.1 2.1/' "$V" > "$T/hubinf.vehicle"
t_fail "a hub at y = inf: the file, line and rotor named (trajopt)" 1 "hubinf.vehicle:[0-9]+: key 'hub_y_m': value 2, inf, is outside \[-1000, 1000\]" trajopt "$T/hubinf.vehicle" -m "$A"
t_fail "a hub at y = inf: bemt refuses the vehicle too" 1 "hubinf.vehicle:[0-9]+: key 'hub_y_m': value 2, inf" bemt --polars tests/data/naca4412.csv "$T/hubinf.vehicle" tests/data/waypoints.ecsv
sed 's/^hub_z_m = .*/hub_z_m = -1.73 -1.73 -2.40 -2400/' "$V" > "$T/hubfar.vehicle"
t_fail "a hub 2.4 km away" 1 "hubfar.vehicle:[0-9]+: key 'hub_z_m': value 4, -2400, is outside \[-1000, 1000\]" trajopt "$T/hubfar.vehicle" -m "$A"
t_fail "--at outside the manoeuvre" 1 "--at: 99 s is outside the manoeuvre \[0, 15.46" trajopt --at 99 "$V" -m "$A"
t_fail "--check-tol too tight for the mesh" 1 "forward integration of the controls departs .* give more intervals" trajopt --check-tol 1e-9 --refine 0 -N 20 "$V" -m "$A"

# --- usage errors: exit 2 ---
t_fail "no mission" 2 "need a mission file \(-m FILE\)" trajopt "$V"
t_fail "two operands" 2 "one vehicle file, not 2 operands" trajopt "$V" "$A"
t_fail "--at with a word" 2 "--at: 'x' is not a time" trajopt --at 2,x "$V" -m "$A"
t_fail "--dt with --nodes" 2 "--dt, --at and --nodes exclude each other" trajopt --dt 1 --nodes "$V" -m "$A"
t_fail "-N 1" 2 "intervals" trajopt -N 1 "$V" -m "$A"

# --- the flight-path angle through hover ---
for m in approach departure; do
    trajopt -q --dt 0.01 "$V" -m "data/missions/$m.mission" |
        rec select -c t_s,V_mps,gamma_deg,alpha_disk_deg -w rotor=front_left --header=none > "$T/g_$m.csv"
    t_true "$m every 0.01 s: gamma and alpha_disk never jump by more than 1 deg, |gamma| < 5 deg" \
        "awk -F, 'NR > 1 { d = \$3 - g; e = \$4 - a; if (d > 1 || d < -1 || e > 1 || e < -1) bad = 1 }
                  { if (\$3 > 5 || \$3 < -5) bad = 1; g = \$3; a = \$4 } END { exit bad }' $T/g_$m.csv"
    t_true "$m: below 0.1 m/s |alpha_disk| <= the 15 deg pitch limit" \
        "awk -F, '\$2 < 0.1 && (\$4 > 15 + 1e-9 || \$4 < -15 - 1e-9) { bad = 1 } END { exit bad }' $T/g_$m.csv"
done
t_sh "the approach's hover end (t = 15.4 s, V = 6e-6 m/s): gamma 0, alpha_disk = pitch, not 179.8 and -179.8 deg" \
    "trajopt -q --at 15.4 $V -m $A | rec select -c gamma_deg,alpha_disk_deg,pitch_deg -w rotor=front_left --header=none | awk -F, '{ exit !(\$1 > -0.01 && \$1 < 0.01 && \$2 - \$3 < 0.01 && \$3 - \$2 < 0.01) }'"

# --- a rotor map (rotormap/1): the momentum model sampled on a grid ---
rho=$(trajopt -q --at 0 "$V" -m "$A" | rec select -c rho_kgpm3 --header=none | head -1)
awk -f tests/trajopt/momentum_map.awk -v rho="$rho" > "$T/map.ecsv"
M=$T/map.ecsv
t_ok "the synthetic map is a valid rotormap/1 stream" rec check -s rotormap/1 "$M"
trajopt -q --rotor-map "$M" "$V" -m "$A" > "$T/am.ecsv" 2> "$T/am.err"
t_ok "--rotor-map: a valid waypoints/1 stream" rec check -s waypoints/1 "$T/am.ecsv"
t_true "--rotor-map: the same 32 waypoints and t_f (15.46 s) as without" \
    "test \$(rec select -c t_s --header=none $T/am.ecsv | wc -l) = 128 && rec select -c t_s --header=none $T/am.ecsv | tail -1 | grep -q '^15\.46'"
rec select -c power_W,collective_deg --header=none "$T/a.ecsv" > "$T/p0.csv"
rec select -c power_W,collective_deg --header=none "$T/am.ecsv" > "$T/p1.csv"
t_true "--rotor-map: every row's power within 50 W (0.3 % of hover), collective within 0.01 deg of the momentum model" \
    "paste -d, $T/p0.csv $T/p1.csv | awk -F, '{ d = \$1 - \$3; c = \$2 - \$4; if (d > 50 || d < -50 || c > 0.01 || c < -0.01) bad = 1 } END { exit bad }'"
sed '/^blade_file/d' "$V" > "$T/keyed.vehicle"
echo "rotor_map = map.ecsv" >> "$T/keyed.vehicle"
t_sh "the vehicle key rotor_map (relative to the vehicle file) flies as --rotor-map" \
    "trajopt -q --header=none $T/keyed.vehicle -m $A > $T/ak.csv && trajopt -q --header=none --rotor-map $M $V -m $A | cmp -s - $T/ak.csv"
sed 's/^rotor_map = .*/rotor_map = nosuch.ecsv/' "$T/keyed.vehicle" > "$T/nokey.vehicle"
t_fail "the vehicle key naming a missing map: the resolved path" 1 "trajopt: $T/nosuch.ecsv: No such file" trajopt "$T/nokey.vehicle" -m "$A"
t_sh "--rotor-map overrides the vehicle's key" \
    "trajopt -q --at 1 --rotor-map $M $T/nokey.vehicle -m $A | rec check -s waypoints/1 -"
awk -f tests/trajopt/momentum_map.awk -v rho="$rho" -v nw=5 -v wmin=-2 -v wmax=2 > "$T/narrow.ecsv"
t_sh "a solution beyond the map's grid is named on stderr (w up to 8.4 m/s, the map's to 2)" \
    "trajopt --at 1 --rotor-map $T/narrow.ecsv $V -m $A 2>&1 >/dev/null | grep -q 'leaves the map.s grid .* extrapolated'"
t_sh "-q: and silenced" "trajopt -q --at 1 --rotor-map $T/narrow.ecsv $V -m $A 2>&1 >/dev/null | wc -c | grep -qx 0"

# --- bad maps: file and line, exit 1 ---
H=$(grep -v '^# end: ' "$M" | grep -c '^#')    # header lines (not the end line); the names row is H + 1, data from H + 2
D=$((H + 2))
bad() { # name, then a tests/bin/recawk program over the map (D its first data line)
    recawk -v D="$D" "$2" "$M" > "$T/$1.ecsv"
}
bad nocol '/^#/ { if ($0 !~ /name: power_W/) print; next } { $c("power_W") = "\001"; s = $0; sub(/,\001/, "", s); print s }'
t_fail "a map without power_W" 1 "trajopt: $T/nocol.ecsv:$((H + 0)): missing required column 'power_W'" trajopt --rotor-map "$T/nocol.ecsv" "$V" -m "$A"
bad text 'NR == D + 99 { $c("power_W") = "12kW" } { print }'
t_fail "a non-numeric power" 1 "trajopt: $T/text.ecsv:$((D + 99)): column 12 'power_W': not a number: '12kW'" trajopt --rotor-map "$T/text.ecsv" "$V" -m "$A"
bad omega 'NR == D + 5 { $c("omega_radps") = 75 } { print }'
t_fail "a map at another rotor speed" 1 "trajopt: $T/omega.ecsv:$((D + 5)): omega_radps 75 is not the vehicle's 70 rad/s" trajopt --rotor-map "$T/omega.ecsv" "$V" -m "$A"
bad radius 'NR == D + 6 { $c("R_m") = 2 } { print }'
t_fail "a map of another radius" 1 "trajopt: $T/radius.ecsv:$((D + 6)): R_m 2 is not the vehicle's 1.92 m" trajopt --rotor-map "$T/radius.ecsv" "$V" -m "$A"
bad blades 'NR == D + 7 { $c("blades") = 4 } { print }'
t_fail "a map of a four-bladed rotor" 1 "trajopt: $T/blades.ecsv:$((D + 7)): blades 4 is not the vehicle's 3" trajopt --rotor-map "$T/blades.ecsv" "$V" -m "$A"
bad rho 'NR == D + 8 { $c("rho_kgpm3") = 1.225 } { print }'
t_fail "a map of sea-level air" 1 "trajopt: $T/rho.ecsv:$((D + 8)): rho_kgpm3 1.225 is not the air trajopt flies in, 1.20165148 kg/m3 \(ISA \+0 K at the mission's 200 m\)" trajopt --rotor-map "$T/rho.ecsv" "$V" -m "$A"
bad uneven 'ROW && v("w_mps") == "10" { $c("w_mps") = 11.5 } { print }'
t_fail "an uneven w grid (10 moved to 11.5)" 1 "trajopt: $T/uneven.ecsv:$((D + 252)): w_mps 11.5 is off the evenly spaced grid of w_mps \(from -10 in steps of 1.66667\)" trajopt --rotor-map "$T/uneven.ecsv" "$V" -m "$A"
bad missing 'NR != D + 200 { print }'
t_fail "a missing grid point" 1 "trajopt: $T/missing.ecsv:$((D + 4366)): the map ends without the grid point \(u_mps, w_mps, ct\) = \(0, 5, 0.0064\): 4367 rows for a grid of 16 x 13 x 21" trajopt --rotor-map "$T/missing.ecsv" "$V" -m "$A"
bad twice 'NR == D + 200 { print prev; next } { prev = $0; print }'
t_fail "a grid point twice" 1 "trajopt: $T/twice.ecsv:$((D + 200)): the grid point .* appears twice \(also on line $((D + 199))\)" trajopt --rotor-map "$T/twice.ecsv" "$V" -m "$A"
bad negu 'NR == D + 300 { $c("u_mps") = -1 } { print }'
t_fail "a negative u" 1 "trajopt: $T/negu.ecsv:$((D + 300)): u_mps -1 is negative" trajopt --rotor-map "$T/negu.ecsv" "$V" -m "$A"
bad shifted 'ROW { $c("u_mps") = sprintf("%.17g", v("u_mps") + 1) } { print }'
t_fail "a u grid from 1 m/s (not 0 or half a step)" 1 "trajopt: $T/shifted.ecsv:$D: the u_mps grid starts at 1 m/s, step 2.66667: it must start at 0 or at half a step" trajopt --rotor-map "$T/shifted.ecsv" "$V" -m "$A"
bad flat 'ROW && v("ct") != "0.002" && v("ct") != "0.0024000000000000002" && v("ct") != "0.0028" { next } { print }'
t_fail "three values of ct" 1 "trajopt: $T/flat.ecsv:$D: ct takes 3 values: a map needs at least 4" trajopt --rotor-map "$T/flat.ecsv" "$V" -m "$A"
t_fail "a mission file given as the map" 1 "trajopt: $A:[0-9]+: missing required column 'u_mps' \(rotormap/1\)" trajopt --rotor-map "$A" "$V" -m "$A"
