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
t_fail "--at outside the manoeuvre" 1 "--at: 99 s is outside the manoeuvre \[0, 15.46" trajopt --at 99 "$V" -m "$A"
t_fail "--check-tol too tight for the mesh" 1 "forward integration of the controls departs .* give more intervals" trajopt --check-tol 1e-9 --refine 0 -N 20 "$V" -m "$A"

# --- usage errors: exit 2 ---
t_fail "no mission" 2 "need a mission file \(-m FILE\)" trajopt "$V"
t_fail "two operands" 2 "one vehicle file, not 2 operands" trajopt "$V" "$A"
t_fail "--at with a word" 2 "--at: 'x' is not a time" trajopt --at 2,x "$V" -m "$A"
t_fail "--dt with --nodes" 2 "--dt, --at and --nodes exclude each other" trajopt --dt 1 --nodes "$V" -m "$A"
t_fail "-N 1" 2 "intervals" trajopt -N 1 "$V" -m "$A"
