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
    awk -F, -v col="$2" -v val="$3" -v where="$4" -v out="$T/$1.line" 'BEGIN {OFS = ","}
        /^#/ {print; next}
        !names {names = 1; for (i = 1; i <= NF; i++) c[$i] = i; print; next}
        where == "all" || $(c["rotor"]) "," $(c["station"]) "," $(c["k"]) == where {
            $(c[col]) = val; if (!done) {print NR > out; done = 1}}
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

# --- spin is -1 or +1 ---
bad spin0 spin 0 all "rotor 'front_left': column spin = 0: must be -1 or \\+1"
bad spin7 spin 7 all "rotor 'front_left': column spin = 7: must be -1 or \\+1"
bad blades0 blades 0 all "rotor 'front_left': column blades = 0: outside \\[1, 100\\]"

# --- -H lists no harmonic twice ---
t_fail "-H 1,1" 2 "-H: harmonic 1 is listed twice" hanson -H 1,1 "$T/loads.ecsv"
t_fail "-H 1-3,2" 2 "-H: harmonic 2 is listed twice" hanson -H 1-3,2 "$T/loads.ecsv"

# --- every value finite and in its physical range ---
bad chordinf chord_m inf front_left,5,0 "rotor 'front_left', station 5: column chord_m = inf m: outside \\(0, R = 1.92 m\\]"
bad chordbig chord_m 2 front_left,5,0 "rotor 'front_left', station 5: column chord_m = 2 m: outside \\(0, R"
bad drinf dr_m inf front_left,5,0 "rotor 'front_left', station 5: column dr_m = inf m: outside \\(0, R = 1.92 m\\]"
bad drzero dr_m 0 rear_left,0,0 "rotor 'rear_left', station 0: column dr_m = 0 m: outside"
bad rinf r_m inf front_left,39,0 "rotor 'front_left', station 39: column r_m = inf m: r must be inside \\(0, R = 1.92 m\\)"
bad tcinf tc inf front_left,2,0 "rotor 'front_left', station 2: column tc = inf: outside \\[0, 1\\]"
bad fxinf fx_re_Npm inf front_left,2,3 "rotor 'front_left', station 2: column fx_re_Npm = inf N/m: outside"
bad fphihuge fphi_im_Npm -1e300 front_left,2,3 "rotor 'front_left', station 2: column fphi_im_Npm = -1e\\+300 N/m: outside"
bad hubyinf hub_y_m inf all "rotor 'front_left': column hub_y_m = inf m: outside \\[-1000, 1000\\]"
bad hubxfar hub_x_m 1e6 all "rotor 'front_left': column hub_x_m = 1000000 m: outside \\[-1000, 1000\\]"
bad hubzinf hub_z_m -inf all "rotor 'front_left': column hub_z_m = -inf m: outside"
bad Rinf R_m inf all "rotor 'front_left': column R_m = inf m: outside"
bad omegainf omega_radps inf all "rotor 'front_left': column omega_radps = inf rad/s: outside"
bad gammainf gamma_deg inf all "waypoint 0: column gamma_deg = inf deg: outside \\[-90, 90\\]"
bad pitchinf pitch_deg -inf all "waypoint 0: column pitch_deg = -inf deg: outside"
bad headinf heading_deg inf all "waypoint 0: column heading_deg = inf deg: outside"
bad xfar x_m 1e300 all "waypoint 0: column x_m = 1e\\+300 m: outside \\[-1e\\+06, 1e\\+06\\]"
bad tinf t_s inf all "waypoint 0: column t_s = inf s: outside"
bad chuge c_mps 1e300 all "waypoint 0: column c_mps = 1e\\+300 m/s: outside \\[100, 1000\\]"
bad clow c_mps 10 all "waypoint 0: column c_mps = 10 m/s: outside \\[100, 1000\\]"
bad rhohuge rho_kgpm3 1e300 all "waypoint 0: column rho_kgpm3 = 1e\\+300 kg/m3: outside \\[0.01, 10\\]"
bad rhozero rho_kgpm3 0 all "waypoint 0: column rho_kgpm3 = 0 kg/m3: outside"
bad Vinf V_mps inf all "waypoint 0: column V_mps = inf m/s: outside"
bad Vsonic V_mps 339.6 all "waypoint 0: column V_mps = 339.6 m/s: must be below c_mps"

# the loads themselves pass, and no level is nan
hanson -q -H 1 --grid 45 "$T/loads.ecsv" > "$T/ok.ecsv"
t_true "the unedited loads: a sphere without nan" \
    "rec check -s sphere/1 $T/ok.ecsv && ! grep -v '^#' $T/ok.ecsv | grep -q nan"
