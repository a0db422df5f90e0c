# Absurd waypoint values bemt refuses where it reads them: exit 1, the file,
# the line and the column named, no records on stdout.  Each case sets one
# column of the third record of trajopt's waypoints (the first two pass).
V=data/vehicles/quad1.vehicle
P=tests/data/naca4412.csv
trajopt -q --at 0,2.5 "$V" -m data/missions/approach.mission > "$T/wp.ecsv"
# the line of the third record (the names row is the first line without '#')
L=$(grep -vn '^#' "$T/wp.ecsv" | sed -n 4p | cut -d: -f1)

# bad_case NAME COLUMN VALUE REGEX: column COLUMN = VALUE on line L
bad_case() {
    awk -F, -v col="$2" -v val="$3" -v line="$L" 'BEGIN {OFS = ","}
        /^#/ {print; next}
        !names {names = 1; for (i = 1; i <= NF; i++) c[$i] = i; print; next}
        NR == line {$(c[col]) = val} {print}' "$T/wp.ecsv" > "$T/$1.ecsv"
    t_fail "$2 = $3" 1 "$1\\.ecsv:$L: rotor '[a-z_]+': column $4" \
        bemt --polars "$P" "$V" "$T/$1.ecsv"
}

bad_case coll_huge collective_deg 1e300 "collective_deg = 1e\\+300 deg: outside \\[-90, 90\\]"
bad_case coll_20 collective_deg 1e20 "collective_deg = 1e\\+20 deg: outside \\[-90, 90\\]"
bad_case coll_neg collective_deg -90.5 "collective_deg = -90.5 deg: outside"
bad_case coll_inf collective_deg inf "collective_deg = inf deg: outside"
bad_case alpha alpha_disk_deg 180.01 "alpha_disk_deg = 180.01 deg: outside \\[-180, 180\\]"
bad_case alpha_huge alpha_disk_deg -1e300 "alpha_disk_deg = -1e\\+300 deg: outside"
bad_case speed V_mps 400 "V_mps = 400 m/s: \\|V\\| must be below the speed of sound"
bad_case speed_neg V_mps -1e300 "V_mps = -1e\\+300 m/s: \\|V\\| must be below"
bad_case ct ct 1.5 "ct = 1.5 : outside \\[0, 1\\]"
bad_case ct_neg ct -0.01 "ct = -0.01 : outside"
bad_case rho rho_kgpm3 1e300 "rho_kgpm3 = 1e\\+300 kg/m3: outside \\[0.01, 10\\]"
bad_case c c_mps 1e300 "c_mps = 1e\\+300 m/s: outside \\[100, 1000\\]"
bad_case omega omega_radps 1e6 "omega_radps = 1e\\+06 rad/s: omega must be positive, with a tip speed"
bad_case omega_inf omega_radps inf "omega_radps = inf rad/s"
bad_case spin0 spin 0 "spin = 0: must be -1 or \\+1"
bad_case spin7 spin 7 "spin = 7: must be -1 or \\+1"

# the bounds themselves are accepted: 90 deg of collective runs to its end
# (whether or not the trim converges there, nothing is read out of range)
awk -F, -v line="$L" 'BEGIN {OFS = ","} /^#/ {print; next}
    !names {names = 1; for (i = 1; i <= NF; i++) c[$i] = i; print; next}
    NR == line {$(c["collective_deg"]) = 90} {print}' "$T/wp.ecsv" > "$T/coll90.ecsv"
t_sh "collective_deg = 90 (the bound): no range error and no crash (exit 0 or 1)" \
    "bemt -q --polars $P $V $T/coll90.ecsv >/dev/null 2>$T/coll90.err; s=\$?; test \$s -le 1 && ! grep -q 'column collective_deg' $T/coll90.err"
