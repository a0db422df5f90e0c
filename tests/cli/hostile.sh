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

# a binary STL cut 3 % short, and one whose header counts 0xFFFFFFFF
# triangles: errors naming the file, not warnings
stl=data/blades/quad1.stl
head -c $(($(wc -c < $stl) * 97 / 100)) $stl > "$T/short.stl"
python3 -c "import struct, sys; sys.stdout.buffer.write(b'\0' * 80 + struct.pack('<I', 0xFFFFFFFF) + b'\0' * 150)" > "$T/count.stl"
for s in short count; do
    sed "s|^blade_file.*|blade_file = $T/$s.stl|" data/vehicles/quad1.vehicle > "$T/$s.vehicle"
done
t_fail "bemt on a binary STL 3 % short" 1 "short\\.stl: truncated or corrupt binary STL: its header counts [0-9]+ triangles" \
    bemt --polars tests/data/naca4412.csv "$T/short.vehicle" "$T/wp.ecsv"
t_fail "bemt on an STL of 0xFFFFFFFF triangles" 1 "count\\.stl: truncated or corrupt binary STL: its header counts 4294967295 triangles" \
    bemt --polars tests/data/naca4412.csv "$T/count.vehicle" "$T/wp.ecsv"
