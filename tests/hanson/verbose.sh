# hanson -v: progress on standard error, a line per waypoint (its work, the
# waypoints done, the share of the input and the time left), a bar on a
# terminal; never anything on standard output, and -q silences it.
V=data/vehicles/quad1.vehicle
trajopt -q --at 2.5,9,15.46 "$V" -m data/missions/approach.mission \
    | bemt -q --polars tests/data/naca4412.csv "$V" > "$T/loads.ecsv"

hanson -H 1,2 --grid 30 "$T/loads.ecsv" > "$T/plain.ecsv" 2> "$T/plain.err"
hanson -v -H 1,2 --grid 30 "$T/loads.ecsv" > "$T/verbose.ecsv" 2> "$T/verbose.err"
t_true "without -v: nothing on standard error" "test ! -s $T/plain.err"
t_true "-v: one progress line per waypoint on standard error (3 waypoints)" \
    "test \$(grep -c '^hanson: waypoint [0-9]* (t = [0-9.]* s): 4 rotors, 84 directions, [0-9.]* s; [123] waypoints\\{0,1\\} done' $T/verbose.err) = 3"
t_true "-v on a file: the share of the input and the time left, done at the end" \
    "grep -q '1 waypoint done, [0-9]* % of the input, [0-9.]* s in all, about [0-9]* s left\$' $T/verbose.err &&
     tail -1 $T/verbose.err | grep -q '3 waypoints done, 100 % of the input, [0-9.]* s in all, done\$'"
t_true "-v: stdout is byte-identical but for the command line in meta.history" \
    "diff $T/plain.ecsv $T/verbose.ecsv | grep '^[<>]' > $T/diff.txt;
     test \$(wc -l < $T/diff.txt) = 2 && grep -q \"^> .*- 'hanson .*: hanson -v -H 1,2\" $T/diff.txt"
hanson -H 1,2 --grid 30 --header=none "$T/loads.ecsv" > "$T/plain.csv" 2>/dev/null
hanson -v -H 1,2 --grid 30 --header=none "$T/loads.ecsv" > "$T/verbose.csv" 2>/dev/null
t_same "-v: the records are byte-identical" "$T/plain.csv" "$T/verbose.csv"
hanson -v -H 1 --grid 30 < "$T/loads.ecsv" 2> "$T/stdin.err" > /dev/null
t_true "-v on standard input from a file: the time left too" \
    "tail -1 $T/stdin.err | grep -q '100 % of the input.*done\$'"
cat "$T/loads.ecsv" | hanson -v -H 1 --grid 30 2> "$T/pipe.err" > /dev/null
t_true "-v on a pipe: a line per waypoint, the time left said to be unknown" \
    "test \$(grep -c 'waypoints\\{0,1\\} done, [0-9.]* s in all, time left unknown (the input is not a file)\$' $T/pipe.err) = 3"
hanson -v -q -H 1 --grid 30 "$T/loads.ecsv" > /dev/null 2> "$T/quiet.err"
t_true "-v -q: silent" "test ! -s $T/quiet.err"
# on a terminal (script(1) gives hanson one): the bar redraws itself with \r
# and erases itself before the waypoint's line; still nothing on stdout
if command -v script > /dev/null 2>&1 &&
    script -qec "hanson -v -H 1-3 --grid 10 $T/loads.ecsv > $T/tty.ecsv" "$T/typescript" > /dev/null 2>&1; then
    t_true "-v on a terminal: a bar over the directions, erased before each waypoint's line" \
        "grep -q 'hanson: waypoint 0 \\[#* *\\] [0-9]*/684 directions' $T/typescript &&
         test \$(grep -c \"\$(printf '\\033')\\[Khanson: waypoint [0-9] (t = \" $T/typescript) = 3"
    hanson -H 1-3 --grid 10 "$T/loads.ecsv" | grep -v '^#' > "$T/a.csv"
    grep -v '^#' "$T/tty.ecsv" > "$T/b.csv"
    t_same "-v on a terminal: the records on stdout are the same" "$T/a.csv" "$T/b.csv"
fi
