# CLI cases of the end of a stream (vtolnoise-records(5), "The end of a
# stream"): every stage ends its stream with "# end: N rows", and a stream cut
# short fails at the last stage of a pipeline, without set -o pipefail.
V=data/vehicles/quad1.vehicle
A=data/missions/approach.mission
P=tests/data/naca4412.csv
trajopt -q --at 2.5,13 "$V" -m "$A" > "$T/wp.ecsv"
bemt -q --polars "$P" "$V" "$T/wp.ecsv" > "$T/loads.ecsv"
hanson -q -H 1 --grid 15 "$T/loads.ecsv" > "$T/sph.ecsv"
sphere stats "$T/sph.ecsv" > "$T/stats.ecsv"
footprint tests/data/fp_ground.ecsv > "$T/fp.ecsv"
for f in wp loads sph stats fp; do
    n=$(rec check "$T/$f.ecsv" | sed 's/.*: \([0-9]*\) rows ok/\1/')
    t_true "$f.ecsv: meta.trailer: true and '# end: $n rows' last" \
        "grep -qx '#   trailer: true' $T/$f.ecsv && test \"\$(tail -1 $T/$f.ecsv)\" = '# end: $n rows'"
done
t_true "--header=none: no trailer (plain CSV for awk)" "! trajopt -q --at 2.5 --header=none $V -m $A | grep -q '^#'"
t_true "--header=names: no trailer" "! rec cat --header=names $T/wp.ecsv | grep -q '^#'"

# rec's own commands keep it right
t_true "rec select -n 3 ends with '# end: 3 rows'" "test \"\$(rec select -n 3 $T/loads.ecsv | tail -1)\" = '# end: 3 rows' && rec select -n 3 $T/loads.ecsv | rec check"
t_true "rec select -w counts the rows it keeps" "test \"\$(rec select -w rotor=front_left $T/wp.ecsv | tail -1)\" = '# end: 2 rows'"
t_true "rec cat keeps one trailer" "test \$(rec cat $T/wp.ecsv | grep -c '^# end: ') = 1"

# a stream cut short is refused
head -c -300 "$T/loads.ecsv" > "$T/cut.ecsv"
t_fail "rec check of a truncated stream" 1 "cut\\.ecsv:[0-9]+: (the stream ends without its '# end: N rows' line|[0-9]+ fields, expected)" rec check "$T/cut.ecsv"
grep -v '^# end: ' "$T/loads.ecsv" > "$T/noend.ecsv"
t_fail "rec check: rows whole, end line missing" 1 "noend\\.ecsv:[0-9]+: the stream ends without its '# end: N rows' line: the stage that wrote it did not finish" rec check "$T/noend.ecsv"
sed '$ s/^# end: \([0-9]*\) rows$/# end: 1\1 rows/' "$T/loads.ecsv" > "$T/long.ecsv"
t_fail "rec check: the end line says more rows" 1 "long\\.ecsv:[0-9]+: the stream's end line says [0-9]+ rows but has [0-9]+" rec check "$T/long.ecsv"
t_fail "rec check: a garbled end line" 1 "garbled end line" sh -c "sed '\$ s/rows/rws/' $T/loads.ecsv | rec check"
t_ok "a stream without meta.trailer (another tool's) reads as it is" sh -c "sed '/^# end: /d; /^#   trailer: true\$/d' $T/loads.ecsv | rec check"

# pipelines whose first stage did not finish fail at their last stage (no pipefail)
t_fail "head -c -300 wp | bemt | hanson | rec check: exit 1" 1 "rec: <stdin>(:[0-9]+: the stream ends without its '# end: N rows' line|: empty stream \\(no header\\))" \
    sh -c "head -c -300 $T/wp.ecsv | bemt -q --polars $P $V | hanson -q -H 1 --grid 15 | rec check"
t_fail "a truncated loads file through hanson | sphere stats: exit 1" 1 "the stream ends without|fields, expected" \
    sh -c "hanson -q -H 1 --grid 15 $T/cut.ecsv | sphere stats"
# bemt killed with SIGKILL midway, writing to a pipe: the reader passes the
# first 20000 bytes on, kills bemt (blocked on the full pipe, or still
# solving), then passes what is left
t_fail "bemt killed midway (kill -9) | hanson | rec check: exit 1" 1 "rec: <stdin>(:[0-9]+: the stream ends without its '# end: N rows' line|: empty stream \\(no header\\))" \
    sh -c "{ bemt -q --polars $P $V $T/wp.ecsv & echo \$! > $T/bemt.pid; wait; } |
        { dd bs=20000 count=1 iflag=fullblock 2>/dev/null; kill -9 \$(cat $T/bemt.pid); cat; } |
        hanson -q -H 1 --grid 15 | rec check"
# trajopt's stream cut 300 bytes before its end at a pipe, and trajopt killed
cut=$(($(wc -c < "$T/wp.ecsv") - 300))
t_fail "trajopt cut and killed (kill -9) | bemt | rec check: exit 1" 1 "rec: <stdin>(:[0-9]+: the stream ends without its '# end: N rows' line|: empty stream \\(no header\\))" \
    sh -c "{ trajopt -q --at 2.5,13 $V -m $A & echo \$! > $T/traj.pid; wait; } |
        { dd bs=$cut count=1 iflag=fullblock 2>/dev/null; kill -9 \$(cat $T/traj.pid) 2>/dev/null; } |
        bemt -q --polars $P $V | rec check"
