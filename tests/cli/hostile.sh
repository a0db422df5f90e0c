# Hostile bytes and unfinished streams at the record reader and writer: a
# NUL byte is refused where it stands (never written back), and a stage that
# fails before its first row leaves its output empty, not a header that a
# later stage would take for a stream of no rows.
printf 'x_m,name\n2,a\000b\n1,ab\n' > "$T/nul.csv"
t_fail "a NUL byte inside a field: rec cat" 1 "nul\\.csv:2: character 4 is a NUL byte" rec cat "$T/nul.csv"
printf '# %%ECSV 1.0\n# ---\n# delimiter: %s\n# datatype:\n# - {name: x\000_m, datatype: float64}\nx_m\n1\n' "','" > "$T/nulhead.ecsv"
t_fail "a NUL byte in a header: rec check" 1 "nulhead\\.ecsv:5: character 13 is a NUL byte" rec check "$T/nulhead.ecsv"
printf '# a vehicle\nname = a\000b\n' > "$T/nul.vehicle"
t_fail "a NUL byte in a key file: trajopt" 1 "nul\\.vehicle:2: a NUL byte" trajopt "$T/nul.vehicle" -m data/missions/approach.mission

# a stage that fails at its first row: nothing on stdout, so the next stage
# fails on an empty stream rather than reading a header and no rows
trajopt -q --at 2.5 data/vehicles/quad1.vehicle -m data/missions/approach.mission > "$T/wp.ecsv"
awk -F, 'BEGIN {OFS = ","} /^#/ {print; next} !n {n = 1; for (i = 1; i <= NF; i++) c[$i] = i; print; next}
    {$(c["collective_deg"]) = 1e300; print}' "$T/wp.ecsv" > "$T/coll.ecsv"
t_fail "bemt on a collective of 1e300 deg: exit 1, empty stdout" 1 "coll\\.ecsv:[0-9]+: column [0-9]+ 'collective_deg': outside \\[-90, 90\\]: '1e\\+?300'" \
    bemt --polars tests/data/naca4412.csv data/vehicles/quad1.vehicle "$T/coll.ecsv"
t_fail "... | hanson: the empty stream refused" 1 "hanson: <stdin>: empty stream \\(no header\\)" \
    sh -c "bemt -q --polars tests/data/naca4412.csv data/vehicles/quad1.vehicle $T/coll.ecsv | hanson -q -H 1 --grid 45"
