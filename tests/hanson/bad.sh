# Well-formed but absurd loads, and rows that disagree: hanson refuses them
# where it reads them (exit 1, the file, the line and the column named, no
# records on stdout) instead of writing p_rms_Pa = nan or ignoring a row.
V=data/vehicles/quad1.vehicle
trajopt -q --at 2.5 "$V" -m data/missions/approach.mission \
    | bemt -q --polars tests/data/naca4412.csv "$V" > "$T/loads.ecsv"

# edit NAME COLUMN VALUE WHERE: $T/NAME.ecsv, the loads with COLUMN = VALUE
# on every row (WHERE "all") or on the row of WHERE = "rotor,station,k";
# $T/NAME.line gets the line of the first row changed.
edit() {
    recawk -v col="$2" -v val="$3" -v where="$4" -v out="$T/$1.line" \
        'ROW && (where == "all" || v("rotor") "," v("station") "," v("k") == where) {
            $c(col) = val; if (!done) {print NR > out; done = 1}}
        {print}' "$T/loads.ecsv" > "$T/$1.ecsv"
}
# bad NAME COLUMN VALUE WHERE REGEX: hanson on the edited loads fails with
# "NAME.ecsv:LINE: " REGEX (LINE the first row changed)
bad() {
    edit "$1" "$2" "$3" "$4"
    t_fail "$2 = $3 ($4)" 1 "$1\\.ecsv:$(cat "$T/$1.line"): $5" hanson -H 1 --grid 45 "$T/$1.ecsv"
}
first=$(grep -vn '^#' "$T/loads.ecsv" | sed -n 2p | cut -d: -f1)

# --- a rotor's constants and the waypoint's columns on every row ---
bad blades7 blades 7 front_left,3,0 \
    "rotor 'front_left': column blades = 7 here, 3 on the first row of the rotor in its waypoint \\(line $first\\)"
bad omega50 omega_radps 50 front_left,12,4 "rotor 'front_left': column omega_radps = 50 here, 70 on the first row"
bad spinflip spin -1 front_left,39,17 "rotor 'front_left': column spin = -1 here, 1 on the first row"
bad radius R_m 1.93 rear_right,0,1 "rotor 'rear_right': column R_m = 1.93 here, 1.92 on the first row"
bad hubx hub_x_m 2.4 front_right,20,0 "rotor 'front_right': column hub_x_m = 2.4 here, 2.39 on the first row"
bad hubz hub_z_m -2.4000001 rear_left,5,5 "rotor 'rear_left': column hub_z_m = -2.4000001 here, -2.4 on the first row of the rotor in its waypoint \\(line [0-9]+\\)"
bad gamma gamma_deg 1 rear_left,7,2 "waypoint 0: column gamma_deg = 1 here, 0.0037259729596572774 on the first row of the waypoint \\(line $first\\)"
bad sound c_mps 340 front_right,0,0 "waypoint 0: column c_mps = 340 here, 339.52383003833745 on the first row of the waypoint"
bad time t_s 2.6 rear_right,39,17 "waypoint 0: column t_s = 2.6 here, 2.5 on the first row"
bad strip chord_m 0.3 front_left,5,3 "rotor 'front_left', station 5: column chord_m = 0.3 here, [0-9.e-]+ on the first row of the station \\(k = 0\\)"
grep -v '^#' "$T/loads.ecsv" | sed -n 4p > "$T/row.txt"
awk -v dup="$(grep -vn '^#' "$T/loads.ecsv" | sed -n 4p | cut -d: -f1)" -v row="$(cat "$T/row.txt")" \
    '{print} NR == dup {print row}' "$T/loads.ecsv" > "$T/repeat.ecsv"
t_fail "a harmonic row twice" 1 "repeat\\.ecsv:$(($(grep -vn '^#' "$T/loads.ecsv" | sed -n 4p | cut -d: -f1) + 1)): rotor 'front_left', station 0: harmonic k = 2 repeats" \
    hanson -H 1 --grid 45 "$T/repeat.ecsv"

# --- spin is -1 or +1 (the schema's ranges: column number, name, range, value) ---
bad spin0 spin 0 all "column 19 'spin': outside \\{-1, 1\\}: '0'"
bad spin7 spin 7 all "column 19 'spin': outside \\{-1, 1\\}: '7'"
bad blades0 blades 0 all "column 14 'blades': outside \\[1, 32\\]: '0'"

# --- -H lists no harmonic twice ---
t_fail "-H 1,1" 2 "-H: harmonic 1 is listed twice" hanson -H 1,1 "$T/loads.ecsv"
t_fail "-H 1-3,2" 2 "-H: harmonic 2 is listed twice" hanson -H 1-3,2 "$T/loads.ecsv"

# --- every value finite and in its physical range (schema ranges) ---
bad chordinf chord_m inf front_left,5,0 "column [0-9]+ 'chord_m': outside \\(0, R_m\\] \\(R_m = 1.92\\): 'inf'"
bad chordbig chord_m 2 front_left,5,0 "column [0-9]+ 'chord_m': outside .*: '2'"
bad drinf dr_m inf front_left,5,0 "column [0-9]+ 'dr_m': outside .*: 'inf'"
bad drzero dr_m 0 rear_left,0,0 "column [0-9]+ 'dr_m': outside .*: '0'"
bad rinf r_m inf front_left,39,0 "column [0-9]+ 'r_m': outside .*: 'inf'"
bad tcinf tc inf front_left,2,0 "column [0-9]+ 'tc': outside .*: 'inf'"
bad fxinf fx_re_Npm inf front_left,2,3 "column [0-9]+ 'fx_re_Npm': outside .*: 'inf'"
bad fphihuge fphi_im_Npm -1e300 front_left,2,3 "column [0-9]+ 'fphi_im_Npm': outside .*: '-1e300'"
bad hubyinf hub_y_m inf all "column [0-9]+ 'hub_y_m': outside .*: 'inf'"
bad hubxfar hub_x_m 1e6 all "column [0-9]+ 'hub_x_m': outside .*: '1e6'"
bad hubzinf hub_z_m -inf all "column [0-9]+ 'hub_z_m': outside .*: '-inf'"
bad Rinf R_m inf all "column [0-9]+ 'R_m': outside .*: 'inf'"
bad omegainf omega_radps inf all "column [0-9]+ 'omega_radps': outside .*: 'inf'"
bad gammainf gamma_deg inf all "column [0-9]+ 'gamma_deg': outside .*: 'inf'"
bad pitchinf pitch_deg -inf all "column [0-9]+ 'pitch_deg': outside .*: '-inf'"
bad headinf heading_deg inf all "column [0-9]+ 'heading_deg': outside .*: 'inf'"
bad xfar x_m 1e300 all "column [0-9]+ 'x_m': outside \\[-1e6, 1e6\\]: '1e300'"
bad tinf t_s inf all "column [0-9]+ 't_s': outside .*: 'inf'"
bad chuge c_mps 1e300 all "column [0-9]+ 'c_mps': outside .*: '1e300'"
bad clow c_mps 90 all "column [0-9]+ 'c_mps': outside \\[100, 1000\\]: '90'"
bad rhohuge rho_kgpm3 1e300 all "column [0-9]+ 'rho_kgpm3': outside .*: '1e300'"
bad rhozero rho_kgpm3 0 all "column [0-9]+ 'rho_kgpm3': outside .*: '0'"
bad Vinf V_mps inf all "column [0-9]+ 'V_mps': outside .*: 'inf'"
bad Vsonic V_mps 339.6 all "column [0-9]+ 'V_mps': outside \\[0, c_mps\\) \\(c_mps = 339.524\\): '339\\.6'"

# the loads themselves pass, and no level is nan
hanson -q -H 1 --grid 45 "$T/loads.ecsv" > "$T/ok.ecsv"
t_true "the unedited loads: a sphere without nan" \
    "rec check -s sphere/1 $T/ok.ecsv && ! grep -v '^#' $T/ok.ecsv | grep -q nan"

# --- a waypoint built from part of its rows, in a stream whose end line is
# right: the next waypoint is checked against the first one's rotors,
# stations and harmonics, and hanson stops without its end line, so the
# last stage of the pipeline fails too ---
trajopt -q --at 2.5,5 "$V" -m data/missions/approach.mission \
    | bemt -q --polars tests/data/naca4412.csv "$V" > "$T/two.ecsv"
n=$(recawk 'ROW && !(v("wp") == 0 && k++ >= 1) {r++} END {print r}' "$T/two.ecsv")
recawk -v n="$n" '/^# end: / {print "# end: " n " rows"; next} ROW && v("wp") == 0 && k++ >= 1 {next} {print}' \
    "$T/two.ecsv" > "$T/onerow.ecsv"
t_true "the cut stream's end line is right (rec check passes)" "rec check $T/onerow.ecsv"
t_fail "a waypoint of one row: refused at the next waypoint" 1 \
    "onerow\\.ecsv:[0-9]+: waypoint 1, rotor 'front_left': 40 stations and [0-9]+ harmonics, 1 and 0 in waypoint 0 \\(line [0-9]+\\)" \
    sh -c "hanson -q -H 1 --grid 45 $T/onerow.ecsv | rec check"
t_fail "... and the pipeline's last stage fails" 1 "rec: <stdin>:[0-9]+: the stream ends without its '# end: N rows' line" \
    sh -c "hanson -q -H 1 --grid 45 $T/onerow.ecsv | rec check"
recawk '!(ROW && v("wp") == 1 && v("rotor") == "rear_right")' "$T/two.ecsv" | grep -v '^# end: ' > "$T/norr.ecsv"
printf '# end: %s rows\n' "$(grep -vc '^#' "$T/norr.ecsv" | awk '{print $1 - 1}')" >> "$T/norr.ecsv"
t_fail "a waypoint without one of the first waypoint's rotors" 1 \
    "norr\\.ecsv:[0-9]+: waypoint 1 lacks rotor 'rear_right', which waypoint 0 \\(line [0-9]+\\) has" \
    sh -c "hanson -q -H 1 --grid 45 $T/norr.ecsv | rec check"
