# CLI cases of hanson: the sphere from bemt's loads, options, bad input.
V=data/vehicles/quad1.vehicle
trajopt -q --at 2.5,15.46 "$V" -m data/missions/approach.mission \
    | bemt -q --polars tests/data/naca4412.csv "$V" > "$T/loads.ecsv"

hanson -q -H 1,2 --grid 30 "$T/loads.ecsv" > "$T/s.ecsv"
t_ok "a valid sphere/1 stream" rec check -s sphere/1 "$T/s.ecsv"
t_true "2 waypoints x 2 harmonics x 7 x 12 directions, source all" \
    "test \$(rec select -c source --header=none $T/s.ecsv | grep -c '^all\$') = 336"
t_true "radius 24 R = 46.08 m" "rec select -c radius_m --header=none $T/s.ecsv | sort -u | grep -qx 46.08"
t_true "f_Hz = m B Omega / (2 pi): 33.42 and 66.85 Hz" \
    "rec select -c m,f_Hz --header=none $T/s.ecsv | sort -u | awk -F, '{printf \"%d %.2f \", \$1, \$2}' | grep -q '1 33.42 2 66.85'"
hanson -q -H 1 --grid 30 --per-rotor "$T/loads.ecsv" > "$T/r.ecsv"
t_true "--per-rotor: four sources with their complex amplitudes" \
    "rec select -c source,p_re_Pa --header=none $T/r.ecsv | cut -d, -f1 | sort -u | wc -l | grep -qx 4"
t_true "--per-rotor: the rotors' energies add up to all's" \
    "rec select -c wp,lat_deg,lon_deg,p_rms_Pa -w m=1 --header=none $T/r.ecsv | awk -F, '{k = \$1 \",\" \$2 \",\" \$3; s[k] += \$4 * \$4} END {for (k in s) printf \"%s,%.17g\\n\", k, sqrt(s[k])}' | sort > $T/sum.txt && rec select -c wp,lat_deg,lon_deg,p_rms_Pa -w m=1 --header=none $T/s.ecsv | sort > $T/all.txt && paste -d, $T/sum.txt $T/all.txt | awk -F, '{d = \$4 / \$8 - 1; if (d < 0) d = -d; if (d > 1e-9) bad = 1} END {exit bad}'"
t_true "hover (wp 1): the BPF level is the same at every longitude of a latitude within 3 dB" \
    "rec select -c lat_deg,spl_dB -w wp=1 -w m=1 -w lat_deg=-30 --header=none $T/s.ecsv | awk -F, 'NR == 1 {lo = hi = \$2} {if (\$2 < lo) lo = \$2; if (\$2 > hi) hi = \$2} END {exit !(hi - lo < 3)}'"

# --- bad input ---
rec select -c wp,t_s,rotor "$T/loads.ecsv" > "$T/cols.ecsv" 2>/dev/null
t_fail "a stream without the load columns" 1 "cols.ecsv:[0-9]+: (wrong schema|missing required column)" hanson "$T/cols.ecsv"
setcol -w 'v("station") == 5 && v("k") == 0' chord_m=-0.1 "$T/loads.ecsv" > "$T/chord.ecsv"
t_fail "a negative chord" 1 "chord.ecsv:142: column 28 'chord_m': outside \(0, R_m\] \(R_m = 1.92\): '-0.1'" hanson -H 1 --grid 45 "$T/chord.ecsv"
recawk '!(ROW && v("station") == 3 && v("k") == 0)' "$T/loads.ecsv" > "$T/nok0.ecsv"
t_fail "a harmonic without its k = 0 row" 1 "nok0.ecsv:[0-9]+: rotor 'front_left', station (3|4): " hanson -H 1 --grid 45 "$T/nok0.ecsv"
setcol c_mps=100 "$T/loads.ecsv" > "$T/mach.ecsv"
t_fail "Mach >= 1 at the tip" 1 "tip Mach number .* >= 1" hanson -H 1 --grid 45 "$T/mach.ecsv"
setcol -w 'v("station") == 7 && v("k") == 0' r_m=0.1 "$T/loads.ecsv" > "$T/order.ecsv"
t_fail "stations out of radial order" 1 "order.ecsv:[0-9]+: rotor 'front_left', station 7: column r_m = 0.1 m: r must increase" hanson -H 1 --grid 45 "$T/order.ecsv"
t_fail "-H 0" 2 "harmonic 0 is not in" hanson -H 0 "$T/loads.ecsv"

# --- --observers and --parts ---
# the sphere's direction lat -30, lon 60 (and lat 60, lon 330) as observers
awk 'BEGIN {pi = atan2(0, -1); R = 46.08; print "x_m,y_m,z_m"
    n = split("-30 60 60 330", a, " ")
    for (i = 1; i < n; i += 2) { la = a[i] * pi / 180; lo = a[i + 1] * pi / 180
        printf "%.17g,%.17g,%.17g\n", R * cos(la) * cos(lo), R * cos(la) * sin(lo), R * sin(la) } }' > "$T/obs.csv"
hanson -q -H 1,2 --observers "$T/obs.csv" "$T/loads.ecsv" > "$T/o.ecsv"
t_ok "--observers: a valid sphere/1 stream" rec check -s sphere/1 "$T/o.ecsv"
t_true "--observers: 2 waypoints x 2 harmonics x 2 observers" \
    "test \$(grep -cv '^#' $T/o.ecsv) = 9"
t_true "--observers: radius_m, lat_deg and lon_deg of the points (46.08 m; -30, 60; 60, 330)" \
    "rec select -c radius_m,lat_deg,lon_deg --header=none $T/o.ecsv | sort -u | awk -F, '{printf \"%.6f %.6f %.6f \", \$1, \$2, \$3}' | grep -q '46.080000 -30.000000 60.000000 46.080000 60.000000 330.000000'"
t_true "--observers: the levels of the sphere at the same directions, to 1e-9" \
    "rec select -c wp,m,lat_deg,lon_deg,p_rms_Pa --header=none $T/o.ecsv | awk -F, '{printf \"%d,%d,%.0f,%.0f,%s\\n\", \$1, \$2, \$3, \$4, \$5}' | sort > $T/o.txt && rec select -c wp,m,lat_deg,lon_deg,p_rms_Pa --header=none $T/s.ecsv | grep -E '^[01],[12],(-30,60|60,330),' | sort > $T/s.txt && paste -d, $T/o.txt $T/s.txt | awk -F, 'NF == 10 {n++; d = \$5 / \$10 - 1; if (d < 0) d = -d; if (d > 1e-9) bad = 1} END {exit bad || n != 8}'"
printf 'x_m,y_m,z_m\n10,0,0\n0,0,0\n' > "$T/cg.csv"
t_fail "--observers: a point at the centre of gravity" 1 "cg.csv:3: an observer at the centre of gravity" hanson -H 1 --observers "$T/cg.csv" "$T/loads.ecsv"
printf 'x_m,y_m\n10,0\n' > "$T/noz.csv"
t_fail "--observers: a table without z_m" 1 "noz.csv.*z_m" hanson -H 1 --observers "$T/noz.csv" "$T/loads.ecsv"
printf 'x_m,y_m,z_m\n10,0,abc\n' > "$T/bad.csv"
t_fail "--observers: a bad number names line and column" 1 "bad.csv:2.*z_m" hanson -H 1 --observers "$T/bad.csv" "$T/loads.ecsv"
hanson -q -H 1 --grid 30 --per-rotor --parts "$T/loads.ecsv" > "$T/p.ecsv"
t_ok "--parts: a valid sphere/1 stream" rec check -s sphere/1 "$T/p.ecsv"
# |p_V - p_L| <= p <= p_V + p_L everywhere; in hover (wp 1, steady loads at
# M = 0) thickness and loading are in quadrature: p^2 = p_V^2 + p_L^2
t_true "--parts: the total lies between the difference and the sum of the parts" \
    "rec select -c p_rms_Pa,spl_thickness_dB,spl_loading_dB --header=none $T/p.ecsv | awk -F, '{v = 2e-5 * 10 ^ (\$2 / 20); l = 2e-5 * 10 ^ (\$3 / 20); d = v - l; if (d < 0) d = -d; if (\$1 < d * (1 - 1e-9) || \$1 > (v + l) * (1 + 1e-9)) bad = 1} END {exit bad}'"
t_true "--parts: in hover thickness and loading add in quadrature, to 1e-9" \
    "rec select -c p_rms_Pa,spl_thickness_dB,spl_loading_dB -w wp=1 --header=none $T/p.ecsv | awk -F, '{v = 2e-5 * 10 ^ (\$2 / 20); l = 2e-5 * 10 ^ (\$3 / 20); d = (\$1 * \$1) / (v * v + l * l) - 1; if (d < 0) d = -d; if (d > 1e-9) bad = 1; n++} END {exit bad || !n}'"
t_true "--parts: forward flight (wp 0): the complex sum differs from the quadrature sum somewhere by > 1 dB" \
    "rec select -c p_rms_Pa,spl_thickness_dB,spl_loading_dB -w wp=0 --header=none $T/p.ecsv | awk -F, '{v = 2e-5 * 10 ^ (\$2 / 20); l = 2e-5 * 10 ^ (\$3 / 20); d = 10 * log((\$1 * \$1) / (v * v + l * l)) / log(10); if (d < 0) d = -d; if (d > 1) big = 1} END {exit !big}'"

# --- chordwise shapes ---
hanson -q -H 1,2 --grid 45 "$T/loads.ecsv" > "$T/d.ecsv"
printf 'x_c,f\n0,1\n1,1\n' > "$T/flat.csv"
hanson -q -H 1,2 --grid 45 --loading-shape "$T/flat.csv" --thickness-shape parabolic "$T/loads.ecsv" > "$T/u.ecsv"
t_true "a uniform loading table = the default shapes within 1e-4 dB" \
    "rec select -c spl_dB --header=none $T/d.ecsv > $T/d.txt && rec select -c spl_dB --header=none $T/u.ecsv | paste -d, $T/d.txt - | awk -F, '{d = \$1 - \$2; if (d < 0) d = -d; if (d > 1e-4) bad = 1; n++} END {exit bad || n != 160}'"
hanson -q -H 1,2 --grid 45 --thickness-shape naca --loading-shape flatplate "$T/loads.ecsv" > "$T/n.ecsv"
t_true "naca thickness and flat-plate loading change BPF 2 by less than 3 dB (a compact rotor: k of order 1)" \
    "rec select -c spl_dB --header=none $T/d.ecsv > $T/d.txt && rec select -c spl_dB --header=none $T/n.ecsv | paste -d, $T/d.txt - | awk -F, '{d = \$1 - \$2; if (d < 0) d = -d; if (d > 3) bad = 1; if (d > 1e-3) moved = 1} END {exit bad || !moved}'"
printf 'x_c,f\n0,1\n0.6,1\n0.5,1\n' > "$T/badshape.csv"
t_fail "a shape table out of order names file and line" 1 "badshape.csv:4: x_c must increase" hanson -H 1 --grid 45 --loading-shape "$T/badshape.csv" "$T/loads.ecsv"
t_fail "a missing shape file" 1 "nosuch.csv" hanson -H 1 --grid 45 --thickness-shape "$T/nosuch.csv" "$T/loads.ecsv"
t_fail "--grid 7: a step that does not divide 180 degrees" 2 "must divide 180" hanson --grid 7 "$T/loads.ecsv"
t_true "on the axis of the hovering rotors (lat -90, 90) the sphere may be silent: -inf, not a clamped number" \
    "rec select -c spl_dB --header=none $T/s.ecsv | grep -v -- '-inf' | awk '{if (\$1 < -100) bad = 1} END {exit bad}'"
