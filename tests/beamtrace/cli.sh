# CLI cases of beamtrace: the footprint of hanson's sphere over the small
# town of tests/data, free-field receivers, options, bad input.
V=data/vehicles/quad1.vehicle
D=tests/data
trajopt -q --at 2.5,15.46 "$V" -m data/missions/approach.mission \
    | bemt -q --polars $D/naca4412.csv "$V" | hanson -q -H 1,2 --grid 10 > "$T/s.ecsv"

beamtrace -q -s $D/scene_town.scene --dtheta 4 "$T/s.ecsv" > "$T/g.ecsv"
t_ok "a valid ground/1 stream over the town" rec check -s ground/1 "$T/g.ecsv"
n=$(grep -cv '^#' "$T/g.ecsv")
t_true "2 waypoints x 2 harmonics x 590 receivers (ground, roofs, facades)" "test $n = 2361"
t_true "waypoint 0: every receiver on every surface hears the first harmonic (40 to 80 dB)" \
    "rec select -c m,surface,spl_dB -w wp=0 -w m=1 --header=none $T/g.ecsv | awk -F, '{s[\$2] = 1; if (!(\$3 > 40 && \$3 < 80)) bad = 1} END {exit bad || !s[\"ground\"] || !s[\"roof\"] || !s[\"facade\"]}'"
OMP_NUM_THREADS=1 beamtrace -q -s $D/scene_town.scene --dtheta 4 "$T/s.ecsv" > "$T/g1.ecsv"
OMP_NUM_THREADS=2 beamtrace -q -s $D/scene_town.scene --dtheta 4 "$T/s.ecsv" > "$T/g2.ecsv"
t_same "1 and 2 threads: the same output, byte for byte" "$T/g1.ecsv" "$T/g2.ecsv"

beamtrace -q -s $D/scene_town.scene --dtheta 2 "$T/s.ecsv" > "$T/g2deg.ecsv"
t_true "convergence: halving --dtheta (4 -> 2 deg) moves the town's first harmonic by under 0.5 dB (median over receivers)" \
    "rec select -c m,spl_dB --header=none $T/g.ecsv > $T/g4.txt && rec select -c spl_dB --header=none $T/g2deg.ecsv | paste -d, $T/g4.txt - | awk -F, '\$1 == 1 {d = \$2 - \$3; print d < 0 ? -d : d}' | sort -g | awk '{v[NR] = \$1} END {exit !(NR == 1180 && v[int((NR + 1) / 2)] < 0.5)}'"

# free field at explicit receivers: spherical spreading from the sphere
printf 'x_m,y_m,z_m\n-186,0,100\n-186,0,0\n' > "$T/rx.csv"
beamtrace -q --receivers "$T/rx.csv" --temperature 22 "$T/s.ecsv" > "$T/f.ecsv"
t_true "free field: the receiver 200 m below reads 6.0 dB less than the one 100 m below" \
    "rec select -c wp,m,rz_m,spl_dB -w wp=0 -w m=1 --header=none $T/f.ecsv | awk -F, '{L[\$3] = \$4} END {d = L[100] - L[0]; exit !(d > 5.9 && d < 6.2)}'"
t_true "free receivers are marked free" "rec select -c surface --header=none $T/f.ecsv | sort -u | grep -qx free"
beamtrace -q --incoherent --receivers "$T/rx.csv" "$T/s.ecsv" > "$T/i.ecsv"
t_true "--incoherent: no phasor (nan)" "rec select -c p_re_Pa --header=none $T/i.ecsv | sort -u | grep -qx nan"
beamtrace -q -a $D/atmosphere.csv --receivers "$T/rx.csv" "$T/s.ecsv" > "$T/a.ecsv"
t_ok "an atmosphere profile (-a)" rec check -s ground/1 "$T/a.ecsv"
t_sh "-v reports beams and receivers on stderr" \
    "beamtrace -v --dtheta 6 --receivers $T/rx.csv $T/s.ecsv 2>&1 >/dev/null | grep -q 'beams, .* receivers hit'"

# --- bad input ---
recawk '!(ROW && v("lat_deg") == -40 && v("lon_deg") == 120)' "$T/s.ecsv" > "$T/hole.ecsv"
t_fail "a sphere with a hole" 1 "hole.ecsv:[0-9]+: waypoint 0, source 'all', harmonic 1: the sphere has a hole at lat -40, lon 120" \
    beamtrace --receivers "$T/rx.csv" "$T/hole.ecsv"
printf 'z_m,T_K,wind_x_mps,wind_y_mps,rh_pct\n0,295,0,0,70\n100,294,1,0,70\n' > "$T/low.csv"
t_fail "an atmosphere that does not cover the source height" 1 "waypoint 0: the source at z = 199.99.* m is outside the atmosphere profile \(0 to 100 m\)" \
    beamtrace -a "$T/low.csv" --receivers "$T/rx.csv" "$T/s.ecsv"
printf 'z_m,T_K,wind_x_mps,wind_y_mps,rh_pct\n0,295,0,0,70\n100,-3,1,0,70\n' > "$T/cold.csv"
t_fail "an atmosphere row with a negative temperature" 1 "cold.csv:3: column 2 'T_K': outside \(0, 1000\]: '-3'" \
    beamtrace -a "$T/cold.csv" --receivers "$T/rx.csv" "$T/s.ecsv"
printf 'x_m,y_m,z_m\n-65,-25,5\n' > "$T/inside.csv"
t_fail "a receiver inside a building" 1 "inside.csv:2: .*inside" \
    beamtrace -s $D/scene_town.scene --receivers "$T/inside.csv" "$T/s.ecsv"
printf 'x_m,y_m,z_m\n1,2,x\n' > "$T/badrx.csv"
t_fail "a receiver table with a bad number" 1 "badrx.csv:2" beamtrace --receivers "$T/badrx.csv" "$T/s.ecsv"
rec select -c wp,t_s,x_m "$T/s.ecsv" > "$T/cols.ecsv" 2>/dev/null
t_fail "a stream without the sphere's columns" 1 "cols.ecsv:[0-9]+: (wrong schema|missing required column)" \
    beamtrace --receivers "$T/rx.csv" "$T/cols.ecsv"
t_fail "no receivers at all" 2 "no receivers" beamtrace "$T/s.ecsv"
t_fail "--dtheta 0" 2 "dtheta" beamtrace --dtheta 0 --receivers "$T/rx.csv" "$T/s.ecsv"
t_fail "--temperature with -a" 2 "not with -a" beamtrace -a $D/atmosphere.csv --temperature 20 --receivers "$T/rx.csv" "$T/s.ecsv"
t_fail "a missing scene file" 1 "nosuch.scene" beamtrace -s "$T/nosuch.scene" "$T/s.ecsv"
printf 'x_m,y_m,z_m\n' > "$T/rx0.csv"
t_fail "a --receivers file with a header and no rows: a data error naming it, not a usage error" 1 "rx0.csv: no receivers: the file has no rows" \
    beamtrace --temperature 20 --receivers "$T/rx0.csv" "$T/s.ecsv"
