# Absurd waypoint values bemt refuses where it reads them: exit 1, the file,
# the line and the column named, no records on stdout.  Each case sets one
# column of the third record of trajopt's waypoints (the first two pass).
V=data/vehicles/quad1.vehicle
P=tests/data/naca4412.csv
trajopt -q --at 0,2.5 "$V" -m data/missions/approach.mission > "$T/wp.ecsv"
# the line of the third record (the names row is the first line without '#')
L=$(grep -vn '^#' "$T/wp.ecsv" | sed -n 4p | cut -d: -f1)

# bad_case NAME COLUMN VALUE RANGE: column COLUMN = VALUE on line L, refused
# by the schema's range RANGE (a regex) with the column's number and name
bad_case() {
    recawk -v col="$2" -v val="$3" -v line="$L" 'ROW && NR == line {$c(col) = val} {print}' \
        "$T/wp.ecsv" > "$T/$1.ecsv"
    t_fail "$2 = $3" 1 "$1\\.ecsv:$L: column [0-9]+ '$2': outside $4: '$3'" \
        bemt --polars "$P" "$V" "$T/$1.ecsv"
}

bad_case coll_huge collective_deg 1e300 "\\[-90, 90\\]"
bad_case coll_20 collective_deg 1e20 "\\[-90, 90\\]"
bad_case coll_neg collective_deg -90.5 "\\[-90, 90\\]"
bad_case coll_inf collective_deg inf "\\[-90, 90\\]"
bad_case alpha alpha_disk_deg 180.01 "\\[-180, 180\\]"
bad_case alpha_huge alpha_disk_deg -1e300 "\\[-180, 180\\]"
bad_case speed V_mps 400 "\\[0, c_mps\\) \\(c_mps = [0-9.]+\\)"
bad_case speed_neg V_mps -1e300 "\\[0, c_mps\\) \\(c_mps = [0-9.]+\\)"
bad_case ct ct 1.5 "\\[0, 1\\]"
bad_case ct_neg ct -0.01 "\\[0, 1\\]"
bad_case rho rho_kgpm3 1e300 "\\(0, 5\\]"
bad_case c c_mps 1e300 "\\[100, 1000\\]"
bad_case omega omega_radps 1e6 "\\(0, 1e4\\]"
bad_case omega_inf omega_radps inf "\\(0, 1e4\\]"
bad_case spin0 spin 0 "\\{-1, 1\\}"
bad_case spin7 spin 7 "\\{-1, 1\\}"

# the bounds themselves are accepted: 90 deg of collective runs to its end
# (whether or not the trim converges there, nothing is read out of range)
awk -F, -v line="$L" 'BEGIN {OFS = ","} /^#/ {print; next}
    !names {names = 1; for (i = 1; i <= NF; i++) c[$i] = i; print; next}
    NR == line {$(c["collective_deg"]) = 90} {print}' "$T/wp.ecsv" > "$T/coll90.ecsv"
t_sh "collective_deg = 90 (the bound): no range error and no crash (exit 0 or 1)" \
    "bemt -q --polars $P $V $T/coll90.ecsv >/dev/null 2>$T/coll90.err; s=\$?; test \$s -le 1 && ! grep -q \"'collective_deg': outside\" $T/coll90.err"
