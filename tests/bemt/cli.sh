# CLI cases of bemt: the stream it writes from trajopt's, the totals, trim,
# and bad input (file and line named, exit 1, nothing on stdout).
V=data/vehicles/quad1.vehicle
P=tests/data/naca4412.csv
trajopt -q --at 0,2.5,13,15.46 "$V" -m data/missions/approach.mission > "$T/wp.ecsv"

# --- output ---
bemt --polars "$P" "$V" "$T/wp.ecsv" > "$T/loads.ecsv" 2> "$T/loads.err"
t_ok "loads/1 from trajopt's waypoints" rec check -s loads/1 "$T/loads.ecsv"
t_true "4 waypoints x 4 rotors x 40 stations x (K + 1 = 18: every harmonic 36 azimuths resolve) rows" \
    "test \$(rec select -c k --header=none $T/loads.ecsv | wc -l) = 11520"
t_true "the waypoint columns pass through" \
    "rec select -c wp,rotor,ct,collective_deg -w station=0 -w k=0 --header=none $T/loads.ecsv | head -1 | grep -q '^0,front_left,0.0047876'"
t_true "k = 0 rows carry aoa, cl, cd, re, mach; k >= 1 rows nan" \
    "rec select -c k,cl -w station=20 -w rotor=rear_left --header=none $T/loads.ecsv | head -3 | tr '\n' ' ' | grep -Eq '^0,[0-9.]+ 1,nan 2,nan '"
t_true "hover (wp 3): no load harmonics" \
    "rec select -c fx_re_Npm,fx_im_Npm -w wp=3 -w k=1 --header=none $T/loads.ecsv | sort -u | tr '\n' ' ' | grep -qx '0,0 '"
t_sh "--steady: k = 0 only, 640 rows" \
    "bemt -q --steady --polars $P $V $T/wp.ecsv | rec select -c k --header=none | sort -u | tr '\n' ' ' | grep -qx '0 '"
t_sh "-K 4 --azimuths 12: five harmonics" \
    "bemt -q -K 4 --azimuths 12 --polars $P $V $T/wp.ecsv | rec select -c k --header=none | sort -u | wc -l | grep -qx 5"
t_sh "the same input gives the same bytes" \
    "bemt --polars $P $V $T/wp.ecsv 2> /dev/null | cmp -s - $T/loads.ecsv"
t_true "the trim is reported" "grep -q '16 rotor rows trimmed to trajopt.s ct; the collective moved by up to' $T/loads.err"
bemt -q --polars "$P" --totals "$V" "$T/wp.ecsv" > "$T/tot.ecsv"
t_true "by default BEMT's ct meets trajopt's to 1e-9 at every waypoint (trimmed)" \
    "rec select -c wp,ct,ct_bemt --header=none $T/tot.ecsv | awk -F, '{d = \$3 / \$2 - 1; if (d < 0) d = -d; if (d > 1e-9) bad = 1} END {exit bad || NR != 16}'"
t_sh "--trim is the default: the same bytes but the history" \
    "bemt -q --polars $P --totals --trim $V $T/wp.ecsv | grep -v '^# *- .bemt' | cmp -s - \$(grep -v '^# *- .bemt' $T/tot.ecsv > $T/tot.nohist; echo $T/tot.nohist)"
t_sh "the default trim moves trajopt's collective: the loads' thrust is trajopt's, not 2.2 times it" \
    "rec select -c wp,rotor,station,k,dr_m,fx_re_Npm,blades,ct,rho_kgpm3,omega_radps,R_m -w k=0 --header=none $T/loads.ecsv | awk -F, '{T[\$1\",\"\$2] += \$7 * \$5 * \$6; want[\$1\",\"\$2] = \$8 * \$9 * 3.14159265358979 * \$10 * \$10 * \$11 ^ 4} END {for (k in T) {d = T[k] / want[k] - 1; if (d < 0) d = -d; if (d > 1e-6) bad = 1; n++}; exit bad || n != 16}'"
bemt --polars "$P" --totals --no-trim "$V" "$T/wp.ecsv" > "$T/notrim.ecsv" 2> "$T/notrim.err"
t_true "--no-trim: the incoming collective is kept" \
    "rec select -c collective_deg,collective_bemt_deg --header=none $T/notrim.ecsv | awk -F, '{d = \$1 - \$2; if (d < 0) d = -d; if (d > 1e-9) bad = 1} END {exit bad}'"
t_true "--no-trim: the mismatch with trajopt's thrust is reported (the seed's collective: over twice the thrust)" \
    "grep -Eq 'at trajopt.s collective .--no-trim.; BEMT.s thrust against trajopt.s ct: largest mismatch \\+1[0-9][0-9]\\.[0-9]+ %' $T/notrim.err"
bemt -v --polars "$P" --totals "$V" "$T/wp.ecsv" 2> "$T/v.err" > /dev/null
t_true "-v: a line per rotor row with the thrust as asked and both collectives, no percentage" \
    "test \$(grep -c 'thrust [0-9.]* N as asked; collective -*[0-9.]* deg (trajopt.s -*[0-9.]* deg), power' $T/v.err) = 16 && ! grep -q '%' $T/v.err"
t_ok "--totals: a valid totals/1 stream" rec check -s totals/1 "$T/tot.ecsv"
t_true "--trim: BEMT's ct meets trajopt's to 1e-9 at every waypoint" \
    "rec select -c wp,ct,ct_bemt --header=none $T/tot.ecsv | awk -F, '{d = \$3 / \$2 - 1; if (d < 0) d = -d; if (d > 1e-9) bad = 1} END {exit bad}'"
# quad1's rotor is lightly loaded (C_T / sigma = 0.03): profile power dominates
t_true "--totals: a figure of merit in hover only (0.3 to 0.5 for quad1)" \
    "rec select -c wp,fm --header=none $T/tot.ecsv | awk -F, '\$1 == 3 && !(\$2 > 0.3 && \$2 < 0.5) {bad = 1} \$1 != 3 && \$2 != \"nan\" {bad = 1} END {exit bad}'"
sed "s|^blade_file = .*|blade_file = $ROOT/data/blades/quad1.blade|" "$V" > "$T/table.vehicle"
bemt -q --polars "$P" --totals "$T/table.vehicle" "$T/wp.ecsv" | rec select -c thrust_N --header=none > "$T/tab.txt"
bemt -q --polars "$P" --totals "$V" "$T/wp.ecsv" | rec select -c thrust_N --header=none > "$T/stl.txt"
# (0.14 % at most: the cylinder cuts against the table's planar sections)
t_true "the blade/1 table and its STL give the same thrust within 0.5 %" \
    "test -s $T/tab.txt && paste -d, $T/tab.txt $T/stl.txt | awk -F, '{d = \$1 / \$2 - 1; if (d < 0) d = -d; if (d > 0.005) bad = 1} END {exit bad}'"
t_true "mirrored rotors (spin +1 and -1 side by side) carry the same thrust to 1e-8" \
    "paste -d, - - < $T/stl.txt | awk -F, '{d = \$1 / \$2 - 1; if (d < 0) d = -d; if (d > 1e-8) bad = 1} END {exit bad}'"

# --- bad input ---
sed 's/front_left/nose_left/' "$T/wp.ecsv" > "$T/badrotor.ecsv"
t_fail "a rotor the vehicle file lacks" 1 "badrotor.ecsv:[0-9]+: rotor 'nose_left' is not in" bemt --polars "$P" "$V" "$T/badrotor.ecsv"
setcol omega_radps=0 "$T/wp.ecsv" > "$T/omega0.ecsv"
t_fail "Omega = 0" 1 "omega0.ecsv:[0-9]+: column 20 'omega_radps': outside \(0, 1e4\]: '0'" bemt --polars "$P" "$V" "$T/omega0.ecsv"
setcol V_mps=nan "$T/wp.ecsv" > "$T/nan.ecsv"
t_fail "a nan speed" 1 "nan.ecsv:[0-9]+: column 9 'V_mps': nan is not allowed" bemt --polars "$P" "$V" "$T/nan.ecsv"
rec select -c wp,t_s,rotor "$T/wp.ecsv" > "$T/cols.ecsv" 2>/dev/null
t_fail "a stream without the waypoint columns" 1 "cols.ecsv:[0-9]+: (wrong schema|missing required column)" bemt --polars "$P" "$V" "$T/cols.ecsv"
setcol R_m=2.5 "$T/wp.ecsv" > "$T/radius.ecsv"
t_fail "a rotor radius that disagrees with the vehicle file" 1 "radius.ecsv:[0-9]+: rotor 'front_left' has R = 2.5 m" bemt --polars "$P" "$V" "$T/radius.ecsv"
grep -v '^blade_file' "$V" > "$T/noblade.vehicle"
t_fail "a vehicle without a blade" 1 "noblade.vehicle: no blade_file" bemt --polars "$P" "$T/noblade.vehicle" "$T/wp.ecsv"
printf 'solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n' > "$T/bad.stl"
sed "s|^blade_file = .*|blade_file = $T/bad.stl|" "$V" > "$T/badstl.vehicle"
t_fail "a malformed STL blade" 1 "bad.stl:4" bemt --polars "$P" "$T/badstl.vehicle" "$T/wp.ecsv"
printf 're,alpha_deg,cl,cd\n1e5,0,0.4,x\n' > "$T/badpolar.csv"
t_fail "a bad polar table" 1 "badpolar.csv:2" bemt --polars "$T/badpolar.csv" "$V" "$T/wp.ecsv"
t_fail "an empty stream" 1 "empty stream|no waypoints" sh -c "bemt --polars $P $V < /dev/null"
t_fail "-K too large for the azimuths" 2 "harmonics need more than" bemt -K 20 --polars "$P" "$V" "$T/wp.ecsv"
setcol -w '!set && v("rotor") == "rear_left"' ct=0.08 "$T/wp.ecsv" > "$T/ctbig.ecsv"
t_fail "a thrust beyond the rotor's capability: the waypoint, rotor and line named" 1 \
    "ctbig.ecsv:[0-9]+: wp 0, rotor 'rear_left': ct 0.08 .* cannot be trimmed at V 36 m/s.*beyond the rotor's capability, or stalled" \
    bemt --polars "$P" "$V" "$T/ctbig.ecsv"
t_fail "no vehicle" 2 "need a vehicle file" bemt
