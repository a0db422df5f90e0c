# tests/bin/recawk and setcol, the shell cases' way to edit a stream by
# column name: the column found wherever it stands, the header and trailer
# kept, a missing name an error.
G=tests/cli/ground.ecsv
setcol -w 'v("rx_m") == -95' spl_dB=12.5 "$G" > "$T/set.ecsv"
t_ok "setcol keeps a valid stream" rec check -s ground/1 "$T/set.ecsv"
t_true "... the row chosen gets the value, the others keep theirs" \
    "test \"\$(rec select -c rx_m,spl_dB --header=none $T/set.ecsv | tr '\n' ' ')\" = \"\$(rec select -c rx_m,spl_dB --header=none $G | sed 's/^-95,.*/-95,12.5/' | tr '\n' ' ')\""
rec select -c spl_dB,surface,rx_m,wp,t_s,m,f_Hz,ry_m,rz_m "$G" > "$T/moved.ecsv"
setcol -w 'v("rx_m") == -95' spl_dB=12.5 "$T/moved.ecsv" | rec select -c rx_m,spl_dB --header=none > "$T/moved.txt"
rec select -c rx_m,spl_dB --header=none "$T/set.ecsv" > "$T/set.txt"
t_same "the same edit of a stream with its columns moved" "$T/set.txt" "$T/moved.txt"
t_true "NAME:=EXPR sets a computed value at full precision" \
    "setcol 'spl_dB:=1 / 3' $G | rec select -c spl_dB --header=none | sort -u | grep -qx 0.33333333333333331"
t_true "n counts the data rows" "test \$(setcol -w 'n == 2' surface=x $G | rec select -c surface -w surface=x --header=none | wc -l) = 1"
t_true "recawk: ROW is 1 on the data rows only" \
    "test \$(recawk 'ROW {n++} END {print n}' $G) = \$(rec select -c wp --header=none $G | wc -l)"
t_sh "a column the stream lacks: exit 2, the file and line named" \
    "setcol nope=1 $G > /dev/null 2> $T/e; test \$? = 2 && grep -Eq 'recawk: .*ground.ecsv:[0-9]+: no column \"nope\"' $T/e"
