# CLI cases of bounded work (issue 15): hanson and trajopt estimate their
# work from their inputs and options before they start, and refuse what is
# above the limit at once (exit 1, the estimate, the option that raises the
# limit, nothing on stdout); --max-work=N sets the limit.
V=data/vehicles/quad1.vehicle
A=data/missions/approach.mission
P=tests/data/naca4412.csv
trajopt -q --at 2.5 "$V" -m "$A" > "$T/wp.ecsv"
bemt -q --polars "$P" "$V" "$T/wp.ecsv" > "$T/loads.ecsv"

# t_quick NAME REGEX CMD...: exit 1 within a second, stderr matches REGEX,
# stdout empty
t_quick() {
    _n=$1; _re=$2; shift 2
    _t0=$(date +%s.%N)
    "$@" > "$_out" 2> "$_err"
    _s=$?
    _dt=$(echo "$_t0 $(date +%s.%N)" | awk '{printf "%.2f", $2 - $1}')
    if [ $_s != 1 ]; then
        _report 1 "$_n" "exit $_s, expected 1"
    elif ! grep -Eq -- "$_re" "$_err"; then
        _report 1 "$_n" "stderr does not match /$_re/"
    elif [ -s "$_out" ]; then
        _report 1 "$_n" "stdout is not empty"
    elif [ "$(echo "$_dt" | awk '{print ($1 < 1)}')" != 1 ]; then
        _report 1 "$_n" "took $_dt s"
    else
        _report 0 "$_n"
    fi
}

# hanson: directions x harmonics x rotor stations, weighted (kernel terms)
t_quick "hanson --grid 0.1: refused at once" \
    "loads\\.ecsv:[0-9]+: waypoint 0: 6483600 directions \\(--grid 0\\.1\\) x 10 harmonics x 160 stations of 4 rotors: about [0-9.e+]+ kernel terms, above the limit of 5e\\+09; --max-work=N raises it" \
    hanson -q --grid 0.1 "$T/loads.ecsv"
t_quick "hanson --grid 0.1 -H 1: refused too" "6483600 directions .* x 1 harmonics .*above the limit" \
    hanson -q -H 1 --grid 0.1 "$T/loads.ecsv"
t_quick "hanson --grid 1 at m = 1..10: above the limit" "65160 directions \\(--grid 1\\) x 10 harmonics" \
    hanson -q --grid 1 "$T/loads.ecsv"
t_quick "hanson --max-work=N lowers the limit" "about [0-9.e+]+ kernel terms, above the limit of 1e\\+03;" \
    hanson -q -H 1 --grid 30 --max-work 1000 "$T/loads.ecsv"
t_quick "hanson --observers: the observers counted" "waypoint 0: 3 observers x 2 harmonics x 160 stations of 4 rotors: about" \
    hanson -q -H 1,2 --observers tests/data/observers.csv --max-work 10 "$T/loads.ecsv"
t_ok "hanson --max-work=N raises the limit" hanson -q -H 1 --grid 30 --max-work 1e12 "$T/loads.ecsv"
t_ok "hanson: the default sphere at m = 1 is within the limit" hanson -q -H 1 "$T/loads.ecsv"
t_fail "hanson --max-work 0: a usage error" 2 "--max-work" hanson --max-work 0 "$T/loads.ecsv"
t_fail "hanson --max-work abc: a usage error" 2 "--max-work" hanson --max-work abc "$T/loads.ecsv"
t_true "hanson --help lists --max-work" "hanson --help | grep -q -- '--max-work=N'"

# trajopt: the collocation's size (Ipopt's KKT matrix)
sed 's/^nodes = .*/nodes = 5000/' "$A" > "$T/n5000.mission"
t_true "the mission with 5000 nodes is a mission/1 file" "grep -qx 'nodes = 5000' $T/n5000.mission"
t_quick "trajopt: a mission of 5000 nodes refused at once" \
    "n5000\\.mission: nodes = 5000 intervals: 10001 collocation points x 12 variables; Ipopt: 125012 variables, 115005 constraints, [0-9]+ \\+ [0-9]+ nonzeros: about 1\\.54e\\+06 KKT nonzeros, above the limit of 5e\\+05; --max-work=N raises it" \
    trajopt -q "$V" -m "$T/n5000.mission"
t_quick "trajopt -N 3000: refused at once" "-N 3000 intervals: .*above the limit of 5e\\+05" \
    trajopt -q -N 3000 "$V" -m "$A"
t_fail "trajopt: a refinement above the limit is refused" 1 \
    "the forward check is off by [0-9.e-]+ state scales with N = 40; refining the mesh to N = 80: about 2\\.47e\\+04 KKT nonzeros, above the limit of 2e\\+04; --max-work=N raises it" \
    trajopt -q -N 40 --max-work 2e4 "$V" -m "$A"
t_sh "trajopt: within --max-work the mesh is refined (N = 40 to 80)" \
    "trajopt -N 40 --max-work 3e4 --nodes $V -m $A 2> $T/ref.err | rec select -c wp -w rotor=front_left --header=none | wc -l | grep -qx 81"
t_ok "trajopt: the missions' N = 100 is within the limit" trajopt -q --at 2.5 "$V" -m "$A"
t_fail "trajopt --max-work -1: a usage error" 2 "--max-work" trajopt --max-work -1 "$V" -m "$A"
t_true "trajopt --help lists --max-work" "trajopt --help | grep -q -- '--max-work=N'"
