# CLI cases of empty input (issue 15, "headers are written to stdout before
# a 'no rows' error"): a stream with a header and no rows, or an empty file,
# is an error of every stage that needs rows: exit 1, a message naming the
# file, and nothing at all on standard output (no header: lib/rec writes it
# with the first row) nor in a named output file.
V=data/vehicles/quad1.vehicle
A=data/missions/approach.mission
P=tests/data/naca4412.csv
trajopt -q --at 2.5 "$V" -m "$A" > "$T/wp.ecsv"
bemt -q --polars "$P" "$V" "$T/wp.ecsv" > "$T/loads.ecsv"
hanson -q -H 1 --grid 15 "$T/loads.ecsv" > "$T/sph.ecsv"
cp tests/data/fp_ground.ecsv "$T/ground.ecsv"
# the header (and names row) of a stream with its trailer, no rows
header_only() {
    awk '/^#/ && !/^# end:/ {print; next} !n++ {print} END {print "# end: 0 rows"}' "$1"
}
for f in wp loads sph ground; do header_only "$T/$f.ecsv" > "$T/$f.0.ecsv"; done
: > "$T/empty.ecsv"

# t_norows NAME REGEX CMD...: exit 1, stderr matches REGEX, stdout empty
t_norows() {
    _n=$1; _re=$2; shift 2
    "$@" > "$_out" 2> "$_err"
    _s=$?
    if [ $_s != 1 ]; then
        _report 1 "$_n" "exit $_s, expected 1"
    elif ! grep -Eq -- "$_re" "$_err"; then
        _report 1 "$_n" "stderr does not match /$_re/"
    elif [ -s "$_out" ]; then
        _report 1 "$_n" "stdout is not empty: $(head -c 80 "$_out")"
    else
        _report 0 "$_n"
    fi
}

t_ok "the header-only streams are well-formed (rec check)" \
    sh -c "for f in wp loads sph ground; do rec check $T/\$f.0.ecsv > /dev/null || exit 1; done"

# bemt
t_norows "bemt: waypoints without rows" "wp\\.0\\.ecsv: no waypoints" bemt -q --polars "$P" "$V" "$T/wp.0.ecsv"
t_norows "bemt --totals: waypoints without rows" "wp\\.0\\.ecsv: no waypoints" bemt -q --totals --polars "$P" "$V" "$T/wp.0.ecsv"
t_norows "bemt: waypoints without rows on stdin" "<stdin>: no waypoints" sh -c "bemt -q --polars $P $V < $T/wp.0.ecsv"
t_norows "bemt: an empty waypoints file" "empty\\.ecsv: empty stream" bemt -q --polars "$P" "$V" "$T/empty.ecsv"
header_only "$P" > "$T/polar.0.csv"
t_norows "bemt: --polars without rows" "polar\\.0\\.csv: no polar rows" bemt -q --polars "$T/polar.0.csv" "$V" "$T/wp.ecsv"

# hanson
t_norows "hanson: loads without rows" "loads\\.0\\.ecsv: no loads" hanson -q "$T/loads.0.ecsv"
t_norows "hanson --observers: loads without rows" "loads\\.0\\.ecsv: no loads" hanson -q --observers tests/data/observers.csv "$T/loads.0.ecsv"
t_norows "hanson: loads without rows on stdin" "<stdin>: no loads" sh -c "hanson -q < $T/loads.0.ecsv"
t_norows "hanson: an empty loads file" "empty\\.ecsv: empty stream" hanson -q "$T/empty.ecsv"
printf 'x_m,y_m,z_m\n' > "$T/obs.0.csv"
t_norows "hanson: --observers without rows" "obs\\.0\\.csv: no observers" hanson -q --observers "$T/obs.0.csv" "$T/loads.ecsv"

# sphere
for c in "select" "stats" "oaspl" "sum" "weight" "spectrum --dir -90,0" "resample --step 30" \
    "export --format noisemodelling" "export --format hemisphere" "diff $T/sph.ecsv"; do
    t_norows "sphere ${c%% $T/*}: a sphere without rows" "sph\\.0\\.ecsv:[0-9]+: no sphere rows" \
        sphere $c "$T/sph.0.ecsv"
done
t_norows "sphere png: a sphere without rows, no picture" "no sphere rows" sphere png -o "$T/s.png" "$T/sph.0.ecsv"
t_true "sphere png: no picture file" "test ! -e $T/s.png"
t_norows "sphere stats: an empty file" "empty\\.ecsv: empty stream" sphere stats "$T/empty.ecsv"

# beamtrace
t_norows "beamtrace: a sphere without rows" "sph\\.0\\.ecsv: no sphere" beamtrace --receivers tests/data/scene_points.csv "$T/sph.0.ecsv"
t_norows "beamtrace: an empty sphere file" "empty\\.ecsv: empty stream" beamtrace --receivers tests/data/scene_points.csv "$T/empty.ecsv"

# footprint
t_norows "footprint: ground without rows" "ground\\.0\\.ecsv: no rows" footprint "$T/ground.0.ecsv"
t_norows "footprint --summary: ground without rows" "ground\\.0\\.ecsv: no rows" footprint --summary "$T/ground.0.ecsv"
t_norows "footprint --table --png: ground without rows" "ground\\.0\\.ecsv: no rows" footprint --table "$T/f.ecsv" --png "$T/f.png" "$T/ground.0.ecsv"
t_true "footprint --table --png: no files" "test ! -e $T/f.ecsv && test ! -e $T/f.png"
t_norows "footprint diff: B without rows" "ground\\.0\\.ecsv: no rows" footprint diff "$T/ground.ecsv" "$T/ground.0.ecsv"
t_norows "footprint diff: A without rows" "ground\\.0\\.ecsv: no rows" footprint diff "$T/ground.0.ecsv" "$T/ground.ecsv"
t_norows "footprint: an empty file" "empty\\.ecsv: empty stream" footprint "$T/empty.ecsv"
t_norows "footprint --track: a track without rows" "wp\\.0\\.ecsv: no waypoints" footprint --track "$T/wp.0.ecsv" "$T/ground.ecsv"

# trajopt reads no stream but its rotor map
awk -f tests/trajopt/momentum_map.awk -v rho=1.2 > "$T/map.ecsv" 2> /dev/null
if [ -s "$T/map.ecsv" ]; then
    header_only "$T/map.ecsv" > "$T/map.0.ecsv"
    t_norows "trajopt --rotor-map without rows" "map\\.0\\.ecsv: the map has no rows" trajopt -q --at 2.5 --rotor-map "$T/map.0.ecsv" "$V" -m "$A"
fi
t_norows "trajopt: an empty mission file" "empty\\.ecsv: missing required key" trajopt -q "$V" -m "$T/empty.ecsv"
