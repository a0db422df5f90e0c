# CLI cases of the rec tool and the record format: errors, round trips,
# column order, chunked input, locale.  Sourced by tests/run with tests/lib.sh.
D=tests/data
B=tests/cli/bad

# --- every error names the file, the line and the column, exit 1 ---
t_fail "missing required column" 1 "bad/missing_column.ecsv:18: missing required column 'spl_dB'" rec check $B/missing_column.ecsv
t_fail "wrong unit" 1 "bad/wrong_unit.ecsv:9: column 'rx_m' has unit 'ft', ground/1 wants 'm'" rec check $B/wrong_unit.ecsv
t_fail "unparsable number" 1 "bad/bad_number.ecsv:21: column 5 'rx_m': not a number: '-9.5.1'" rec check $B/bad_number.ecsv
t_fail "not an integer" 1 "bad/bad_int.ecsv:22: column 3 'm': not an integer: '1.5'" rec check $B/bad_int.ecsv
t_fail "wrong field count" 1 "bad/field_count.ecsv:22: 11 fields, expected 10" rec check $B/field_count.ecsv
t_fail "unterminated quote" 1 "bad/unterminated_quote.ecsv:22: field 10 'note': unterminated quoted field" rec check $B/unterminated_quote.ecsv
t_fail "stray quote" 1 "bad/stray_quote.ecsv:20: field 8 'surface': malformed field" rec check $B/stray_quote.ecsv
t_fail "wrong schema" 1 "wrong_schema.ecsv:16: wrong schema: the stream is 'sphere/1', expected 'ground/1'" rec check -s ground/1 $B/wrong_schema.ecsv
t_fail "names row differs from the header" 1 "names_mismatch.ecsv:19: column 5 is named 'x_m' here but 'rx_m'" rec check $B/names_mismatch.ecsv
t_fail "nan where the schema forbids it" 1 "nan_not_allowed.ecsv:22: column 5 'rx_m': nan is not allowed" rec check $B/nan_not_allowed.ecsv
t_fail "empty stream" 1 "empty.ecsv: empty stream" rec check $B/empty.ecsv
t_fail "header cut short" 1 "truncated_header.ecsv:8: the stream ends inside its header" rec check $B/truncated_header.ecsv
t_fail "duplicate column" 1 "duplicate_column.ecsv:19: column 'wp' appears twice" rec check $B/duplicate_column.ecsv
t_fail "no delimiter line" 1 "no_delimiter.ecsv:18: ECSV header must declare delimiter" rec check $B/no_delimiter.ecsv
t_fail "malformed column entry" 1 "bad_yaml.ecsv:6: malformed column entry" rec check $B/bad_yaml.ecsv
t_fail "wrong datatype" 1 "wrong_datatype.ecsv:7: column 'm' is float64, ground/1 wants int64" rec check $B/wrong_datatype.ecsv
t_fail "plain CSV missing a column" 1 "plain_missing_column.csv:1: missing required column 'rz_m'" rec check -s ground/1 $B/plain_missing_column.csv
t_fail "plain CSV without -s" 1 "no meta.schema in the stream; say which with -s" rec check $B/plain_missing_column.csv
t_fail "missing file" 1 "rec: nosuch.ecsv: No such file or directory" rec check nosuch.ecsv
t_fail "unknown schema" 1 "unknown schema 'nope/1'" rec check -s nope/1 $D/ground.ecsv
# a filter streams: the rows before the bad one are out already, the exit status says it failed
t_sh "bad stream on stdin: exit 1, named" "rec cat < $B/bad_number.ecsv > /dev/null 2> $T/stdin.err; test \$? = 1 && grep -q \"<stdin>:21: column 5 'rx_m'\" $T/stdin.err"
# a bad record stops the stream: nothing after it, and no success
t_sh "cat stops at the bad record and fails" "rec cat $B/bad_number.ecsv > $T/part.ecsv; test \$? = 1 && ! grep -q '^1,3,' $T/part.ecsv"

# --- usage errors exit 2 ---
t_fail "no command" 2 "no command" rec
t_fail "unknown command" 2 "unknown command 'frobnicate'" rec frobnicate
t_fail "unknown option" 2 "unknown option --nope" rec --nope info
t_fail "bad --header" 2 "header: expected full, names or none" rec --header=some cat $D/ground.ecsv
t_fail "select option with cat" 2 "-c, -w and -n go with select" rec cat -c wp $D/ground.ecsv
t_fail "bad --where" 2 "is not COLUMN OP VALUE" rec select -w wp $D/ground.ecsv
t_ok "--help exits 0" rec --help
t_sh "--version prints the version" "rec --version | grep -q '^rec [0-9]'"
t_fail "write error is reported" 1 "write error" sh -c "rec cat $D/ground.ecsv > /dev/full"

# --- the compiled-in schemas are the files of schemas/ ---
for f in schemas/*.schema; do
    name=$(awk '$1 == "schema" {print $2}' "$f")
    # the file without comments, blank lines and column alignment
    awk '!/^[ \t]*#/ && NF {$1 = $1; print}' "$f" > "$T/want.schema"
    rec schema "$name" | awk '{$1 = $1; print}' > "$T/got.schema"
    t_same "schema $name: code and $f agree" "$T/want.schema" "$T/got.schema"
done

# --- round trip: read + write is byte-identical (but for the added history line) ---
strip_last_history() { awk '/^#   - .rec [0-9.]*: rec cat/ {next} {print}' "$1"; }
for f in $D/*.ecsv tests/cli/ground.ecsv; do
    rec cat "$f" > "$T/rt.ecsv"
    strip_last_history "$T/rt.ecsv" > "$T/rt2.ecsv"
    t_same "round trip of $f" "$f" "$T/rt2.ecsv"
done
for s in waypoints/1 loads/1 sphere/1 ground/1 footprint/1; do
    "$ROOT/$BUILD/bench/gen_loads" "$s" 3000 42 > "$T/big.ecsv"
    rec cat "$T/big.ecsv" | strip_last_history /dev/stdin > "$T/big2.ecsv"
    t_same "round trip of a generated $s stream, 3000 rows" "$T/big.ecsv" "$T/big2.ecsv"
done
t_sh "history grows by the command line" "rec cat $D/ground.ecsv | grep -q \"^#   - 'rec 0.1.0: rec cat $D/ground.ecsv'\$\""
t_sh "history keeps the earlier lines" "rec cat tests/cli/ground.ecsv | grep -q \"beamtrace 0.1.0: beamtrace -s vertiport.scene\""

# --- 1-byte chunked input through a pipe gives the same stream ---
"$ROOT/$BUILD/bench/gen_loads" loads/1 200 3 > "$T/l.ecsv"
rec cat "$T/l.ecsv" > "$T/whole.ecsv"
dd if="$T/l.ecsv" bs=1 2>/dev/null | rec cat > "$T/chunked.ecsv"
sed -i "s#rec cat'\$#rec cat $T/l.ecsv'#" "$T/chunked.ecsv"
t_same "1-byte pipe writes read like the whole file" "$T/whole.ecsv" "$T/chunked.ecsv"

# --- columns in another order: binding is by name ---
cols=$(rec cols $D/ground.ecsv | tr '\n' ',' | sed 's/,$//')
rcols=$(rec cols $D/ground.ecsv | tac | tr '\n' ',' | sed 's/,$//')
rec select -c "$rcols" $D/ground.ecsv > "$T/rev.ecsv"
t_ok "reordered stream still checks as ground/1" rec check "$T/rev.ecsv"
rec select -c "$cols" "$T/rev.ecsv" --header=none > "$T/back.csv"
rec cat $D/ground.ecsv --header=none > "$T/orig.csv"
t_same "reordered and back gives the same rows" "$T/orig.csv" "$T/back.csv"

# --- the locale does not change anything ---
if locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
    LC_ALL=de_DE.UTF-8 rec cat $D/loads.ecsv > "$T/de.ecsv"
    LC_ALL=C rec cat $D/loads.ecsv > "$T/c.ecsv"
    t_same "LC_ALL=de_DE.UTF-8 gives the same output" "$T/c.ecsv" "$T/de.ecsv"
    LC_ALL=de_DE.UTF-8 rec select -w 'fx_re_Npm>0.5' $D/loads.ecsv > "$T/de2.ecsv"
    LC_ALL=C rec select -w 'fx_re_Npm>0.5' $D/loads.ecsv > "$T/c2.ecsv"
    t_same "LC_ALL=de_DE.UTF-8: numeric select is the same" "$T/c2.ecsv" "$T/de2.ecsv"
else
    echo "not ok - the de_DE.UTF-8 locale is missing (tools/deps.sh generates it)"
fi

# --- header modes ---
t_sh "--header=names writes the names row only" "rec cat --header=names $D/ground.ecsv | head -1 | grep -q '^wp,t_s,m,f_Hz'"
t_sh "--header=none writes rows only" "test \$(rec cat --header=none $D/ground.ecsv | wc -l) = 10"
t_sh "a names-only stream reads back as plain CSV" "rec cat --header=names tests/cli/ground.ecsv | rec check -s ground/1"

# --- select ---
t_sh "select rows by a string" "test \$(rec select -w surface=roof --header=none tests/cli/ground.ecsv | wc -l) = 2"
t_sh "select rows by a number" "test \$(rec select -w 'rx_m>=-95' --header=none tests/cli/ground.ecsv | wc -l) = 2"
t_sh "select with -n" "test \$(rec select -n 1 --header=none tests/cli/ground.ecsv | wc -l) = 1"
t_sh "quoted fields keep their text" "rec select -c note --header=none tests/cli/ground.ecsv | grep -qx '\"with, comma\"'"
t_sh "dropping a required column drops the schema claim" "! rec select -c rx_m,ry_m tests/cli/ground.ecsv | grep -q 'schema: ground/1'"
t_sh "info lists the columns with units" "rec info tests/cli/ground.ecsv | grep -q 'rx_m  *m  *float64'"
t_sh "info flags a column outside the schema" "rec info tests/cli/ground.ecsv | grep -q 'note.*not in schema'"

# --- key files (vehicle, mission, scene) against their schema ---
t_sh "a vehicle file checks by its suffix" "rec check $D/test.vehicle | grep -q 'vehicle/1: ok'"
t_fail "key with the wrong unit" 1 "wrong_unit.vehicle:3: key 'mass_lb': wrong unit; vehicle/1 wants 'mass_kg'" rec check $B/wrong_unit.vehicle
t_fail "missing required key" 1 "missing_key.vehicle: missing required key 'R_m'" rec check $B/missing_key.vehicle
t_fail "key value not a number" 1 "bad_number.vehicle:16: key 'cd0': value 1 '0.0.11': not a number" rec check $B/bad_number.vehicle
t_fail "key value not an integer" 1 "bad_int.vehicle:12: key 'blades': value 1 '3.5': not an integer" rec check $B/bad_int.vehicle
t_fail "key with too many values" 1 "wrong_count.vehicle:11: key 'R_m' takes 1 value, not 2" rec check $B/wrong_count.vehicle
t_fail "unknown key" 1 "unknown_key.vehicle:5: unknown key 'wingspan_m'" rec check $B/unknown_key.vehicle
t_fail "key set twice" 1 "repeated_key.vehicle:12: key 'R_m' is set again \(first on line 11\)" rec check $B/repeated_key.vehicle
t_fail "unterminated quoted value" 1 "unterminated.vehicle:2: unterminated quoted value" rec check $B/unterminated.vehicle
t_fail "line without =" 1 "no_equals.vehicle:4: expected 'key = value'" rec check $B/no_equals.vehicle
t_fail "key file against a stream schema" 1 "rec:" rec check -s vehicle/1
t_fail "a column named twice in -c" 2 "'wp' is named twice" rec select -c wp,wp,t_s $D/ground.ecsv
printf 'a,b\n1,nan\n2,5\n3,7\n' > "$T/nan.csv"
t_sh "nan matches no ordered condition" "test \$(rec select -w 'b>=5' --header=none $T/nan.csv | wc -l) = 2"
t_sh "nan matches = nan only" "test \"\$(rec select -w b=nan --header=none $T/nan.csv)\" = '1,nan' && test \$(rec select -w b=5 --header=none $T/nan.csv | wc -l) = 1"
t_sh "nan is != a number" "test \$(rec select -w 'b!=5' --header=none $T/nan.csv | wc -l) = 2"

# --- golden outputs ---
G=tests/cli/golden
t_out "golden: rec info" $G/info_ground.txt rec info tests/cli/ground.ecsv
t_out "golden: rec cols" $G/cols_ground.txt rec cols tests/cli/ground.ecsv
t_out "golden: rec schema ground/1" $G/schema_ground.txt rec schema ground/1
rec select -c rx_m,spl_dB,note -w surface=roof tests/cli/ground.ecsv | grep -v "rec select" > "$T/sel.ecsv"
t_same "golden: rec select" $G/select_ground.ecsv "$T/sel.ecsv"
# a UTF-8 byte order mark (as spreadsheets write CSV) before the first line is
# not part of the first column's name, in plain CSV and in ECSV
printf '\357\273\277x_m,y_m,z_m\n1,2,3\n' > "$T/bom.csv"
t_ok "a plain CSV file with a UTF-8 byte order mark reads (its first column is x_m)" rec check -s points/1 "$T/bom.csv"
{ printf '\357\273\277'; cat tests/data/waypoints.ecsv; } > "$T/bom.ecsv"
t_true "an ECSV stream with a byte order mark reads as without it" \
    "rec select -c wp,t_s --header=none $T/bom.ecsv | cmp -s - \$(rec select -c wp,t_s --header=none tests/data/waypoints.ecsv > $T/nobom.txt; echo $T/nobom.txt)"
printf 'x_m,y\357\273\277_m,z_m\n1,2,3\n' > "$T/bommid.csv"
t_fail "a byte order mark inside a name is not skipped" 1 "bommid.csv" rec check -s points/1 "$T/bommid.csv"
