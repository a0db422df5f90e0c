# CLI cases of sphere: real spheres from hanson, sums, differences, weighting,
# statistics against closed forms, resampling, pictures, exports, bad input.
V=data/vehicles/quad1.vehicle
trajopt -q --at 2.5,13 "$V" -m data/missions/approach.mission \
    | bemt -q --polars tests/data/naca4412.csv "$V" > "$T/loads.ecsv"
hanson -q -H 1,2 --grid 15 "$T/loads.ecsv" > "$T/s.ecsv"
hanson -q -H 1,2 --grid 15 --per-rotor "$T/loads.ecsv" > "$T/r.ecsv"
hanson -q -H 1 --grid 30 "$T/loads.ecsv" > "$T/s30.ecsv"
hanson -q -H 1 --grid 15 "$T/loads.ecsv" > "$T/h1.ecsv"

# t_within NAME FILE1 COL1 FILE2 COL2 D TOL: |COL2 - COL1 - D| <= TOL on every row
t_within() {
    rec select -c "$3" --header=none "$2" > "$T/md1"
    rec select -c "$5" --header=none "$4" > "$T/md2"
    _m=$(paste -d, "$T/md1" "$T/md2" | awk -F, -v w="$6" 'BEGIN {m = -1} {d = $2 - $1 - w; if (d < 0) d = -d; if (d > m) m = d} END {if (NR == 0) m = 1e9; printf "%.3g", m}')
    t_true "$1 (off by $_m at most)" "awk 'BEGIN {exit !($_m >= 0 && $_m <= $7)}'"
}

t_ok "select: a valid sphere/1 stream" sh -c "sphere select '$T/s.ecsv' > '$T/sel.ecsv' && rec check -s sphere/1 '$T/sel.ecsv'"
t_true "select: hanson's rows come back byte for byte" \
    "grep -v '^#' '$T/s.ecsv' > '$T/a' && grep -v '^#' '$T/sel.ecsv' > '$T/b' && cmp -s '$T/a' '$T/b'"
t_true "select -H 2 --wp 1: 13 x 24 rows" \
    "test \$(sphere select -H 2 --wp 1 --header=none '$T/s.ecsv' | wc -l) = 312"
t_true "the history says how the stream was made" "grep -q \"sphere 0.1.0: sphere select\" '$T/sel.ecsv'"

# sums and differences
sphere sum "$T/s.ecsv" "$T/s.ecsv" > "$T/sum.ecsv"
t_within "sum of a sphere and itself: +3.0103 dB everywhere (to 1e-9)" "$T/s.ecsv" spl_dB "$T/sum.ecsv" spl_dB 3.010299956639812 1e-9
sphere sum --coherent --source front_left "$T/r.ecsv" "$T/r.ecsv" > "$T/coh.ecsv"
rec select -w source=front_left "$T/r.ecsv" > "$T/fl.ecsv"
t_within "coherent sum of a rotor and itself: +6.0206 dB everywhere (to 1e-9)" "$T/fl.ecsv" spl_dB "$T/coh.ecsv" spl_dB 6.020599913279624 1e-9
t_true "the coherent sum has its phasor and its name" \
    "rec select -c source,p_re_Pa --header=none '$T/coh.ecsv' | head -1 | grep -q '^coherent,'"
sphere sum "$T/r.ecsv" > "$T/rsum.ecsv"
t_within "the incoherent sum of the four rotors is hanson's all (to 1e-9 dB)" "$T/s.ecsv" spl_dB "$T/rsum.ecsv" spl_dB 0 1e-9
sphere diff "$T/s.ecsv" "$T/s.ecsv" > "$T/d.ecsv"
t_true "diff of a sphere and itself: 0 dB everywhere" \
    "test \"\$(rec select -c delta_dB --header=none '$T/d.ecsv' | sort -u)\" = 0"
sphere diff --wp 0 "$T/s.ecsv" "$T/sum.ecsv" > "$T/d3.ecsv"
t_true "diff of a sphere and the sum of two of it: -3.0103 dB" \
    "rec select -c delta_dB --header=none '$T/d3.ecsv' | awk '{d = \$1 + 3.010299956639812; if (d < 0) d = -d; if (d > 1e-9) bad = 1} END {exit bad}'"

# a table of 80 dB at 10 m on a 10 deg grid, imported; its sound power
awk 'BEGIN {print "lat_deg,lon_deg,spl_dB"; for (i = -90; i <= 90; i += 10) for (j = 0; j < 360; j += 10) print i "," j ",80"}' > "$T/omni.csv"
t_ok "import a (lat, lon, level) table" sh -c "sphere import --radius 10 --frequency 1000 --wp 3 --speed 12 '$T/omni.csv' > '$T/omni.ecsv' && rec check -s sphere/1 '$T/omni.ecsv'"
t_true "import: the options give the metadata" \
    "rec select -c wp,V_mps,radius_m,source,m,f_Hz --header=none '$T/omni.ecsv' | sort -u | grep -qx '3,12,10,all,1,1000'"
sphere stats "$T/omni.ecsv" > "$T/omni_stats.ecsv"
t_true "sound power of an omnidirectional 80 dB at 10 m: 80 + 10 lg(4 pi 100) + 10 lg(400 / rho c) (to 1e-9)" \
    "rec select -c lw_dB,di_dB --header=none '$T/omni_stats.ecsv' | awk -F, '{rho = 101325 / (287.05287 * 293.15); c = sqrt(1.4 * 287.05 * 293.15); w = 80 + 10 * log(4 * 3.14159265358979 * 100) / log(10) + 10 * log(400 / (rho * c)) / log(10); d = \$1 - w; if (d < 0) d = -d; exit !(d < 1e-9 && \$2 * \$2 < 1e-18)}'"
sphere stats --temperature 0 "$T/omni.ecsv" > "$T/omni_stats0.ecsv"
t_true "stats: the air is stated" "grep -q 'T = 273.15 K' '$T/omni_stats0.ecsv'"
t_within "stats at 0 C: rho c = p / sqrt(R T) 3.6 % larger, Lw 5 lg(293.15/273.15) = 0.1534 dB lower" "$T/omni_stats.ecsv" lw_dB "$T/omni_stats0.ecsv" lw_dB -0.153442 1e-5
sphere resample --radius 1100 "$T/omni.ecsv" | sphere resample --radius 100 > "$T/omni100.ecsv" 2>/dev/null
sphere resample --radius 100 "$T/omni.ecsv" > "$T/r100.ecsv"
sphere resample --radius 1100 "$T/r100.ecsv" > "$T/r1100.ecsv"
t_within "resample 100 m -> 1100 m at 1 kHz: -20 lg 11 - 4.978 dB (ISO 9613-1 over 1 km, to 0.005)" "$T/r100.ecsv" spl_dB "$T/r1100.ecsv" spl_dB -25.80674 0.005
t_true "resample states the air in the history" "grep -q 'still air: T = 293.15 K, rh = 70 %, p = 101325 Pa' '$T/r1100.ecsv'"
t_true "resample --step 30 --rotate 90 --heading 45: a 7 x 12 grid, heading 45" \
    "test \$(sphere resample --step 30 --rotate 90 --heading 45 '$T/s.ecsv' | recawk 'ROW && v(\"heading_deg\") == 45' | wc -l) = 336"
t_true "rotating by 90 moves the level at lon 0 to lon 90" \
    "a=\$(rec select -w wp=0 -w m=1 -w lat_deg=0 -w lon_deg=0 -c spl_dB --header=none '$T/s.ecsv'); b=\$(sphere resample --rotate 90 '$T/s.ecsv' | rec select -w wp=0 -w m=1 -w lat_deg=0 -w lon_deg=90 -c spl_dB --header=none); test \"\$a\" = \"\$b\""

# weighting and overall levels
t_true "weight: spla_dBA = spl_dB at 1 kHz (A(1 kHz) = 0)" \
    "sphere weight '$T/omni.ecsv' | rec select -c spl_dB,spla_dBA --header=none | awk -F, '{d = \$1 - \$2; if (d < 0) d = -d; if (d > 1e-9) bad = 1} END {exit bad}'"
t_true "weight: at 33.42 Hz (m = 1) spla_dBA - spl_dB = A = -38.3 dB (IEC -39.4 at 31.5 Hz, -34.6 at 40 Hz)" \
    "sphere weight -H 1 --wp 0 '$T/s.ecsv' | rec select -c spl_dB,spla_dBA --header=none | awk -F, '{d = \$2 - \$1; if (d < -38.4 || d > -38.1) bad = 1} END {exit bad}'"
sphere oaspl "$T/s.ecsv" > "$T/oa.ecsv"
t_true "oaspl: one m = 0, f = 0 sphere a waypoint" \
    "test \"\$(rec select -c wp,m,f_Hz --header=none '$T/oa.ecsv' | sort -u | tr '\n' ' ')\" = '0,0,0 1,0,0 '"
t_true "oaspl: the energy sum of harmonics 1 and 2" \
    "a=\$(rec select -w wp=0 -w lat_deg=-45 -w lon_deg=30 -c spl_dB --header=none '$T/s.ecsv' | awk '{s += exp(\$1 / 10 * log(10))} END {printf \"%.9f\", 10 * log(s) / log(10)}'); b=\$(rec select -w wp=0 -w lat_deg=-45 -w lon_deg=30 -c spl_dB --header=none '$T/oa.ecsv' | awk '{printf \"%.9f\", \$1}'); test \"\$a\" = \"\$b\""
t_true "spectrum at two directions: one row per direction, waypoint and harmonic" \
    "test \$(sphere spectrum --dir 0,0 --dir -90,0 --header=none '$T/s.ecsv' | wc -l) = 8"
rec select -w wp=1 -w m=2 -w lat_deg=-30 -w lon_deg=45 "$T/s.ecsv" > "$T/at.ecsv"
sphere spectrum --dir -30,45 --wp 1 -H 2 "$T/s.ecsv" > "$T/spec.ecsv"
t_within "spectrum at a grid direction gives its level (to 1e-12)" "$T/at.ecsv" spl_dB "$T/spec.ecsv" spl_dB 0 1e-12
t_true "stats: regions F and R and one of our own" \
    "sphere stats --region down=-90:-60/0:360 '$T/s.ecsv' | rec select -c F_dB,R_dB,down_dB --header=none | wc -l | grep -qx 4"

# pictures (pixel statistics in test_render)
t_ok "png: a picture of one sphere" sphere png -o "$T/one.png" --wp 0 -H 1 --range 40:80 "$T/s.ecsv"
t_true "it is a PNG of 900 x 500 or so" \
    "od -An -tx1 -N24 '$T/one.png' | tr -d ' \n' | grep -q '^89504e470d0a1a0a0000000d49484452000003'"
t_ok "--png FILE, --grid of every sphere, as SVG" sphere --png "$T/all.svg" --grid --title "approach" "$T/s.ecsv"
t_true "the SVG is written" "grep -q '<svg' '$T/all.svg'"
t_ok "sum --png draws the sum" sphere sum --wp 0 "$T/s30.ecsv" "$T/s30.ecsv" --png "$T/sum.png"
t_ok "diff --png draws the difference" sphere diff --wp 0 "$T/s.ecsv" "$T/sum.ecsv" --png "$T/diff.png" -H 1

# exports
sphere export --format noisemodelling --wp 0 -H 1 "$T/s.ecsv" > "$T/nm.csv" 2>"$T/nm.err"
t_true "export noisemodelling: DIR_ID,THETA,PHI,HZ63 and a row per direction" \
    "head -1 '$T/nm.csv' | grep -qx 'DIR_ID,THETA,PHI,HZ63' && test \$(wc -l < '$T/nm.csv') = 313"
t_true "it warns that 33 Hz is counted in the 63 Hz band" "grep -q '63 Hz band' '$T/nm.err'"
t_true "export hemisphere: comment lines, then wp,t_s,... and 37 x 37 rows a waypoint" \
    "sphere export --format hemisphere '$T/s.ecsv' > '$T/h.csv' && grep -q '^# theta_deg' '$T/h.csv' && test \$(grep -v '^#' '$T/h.csv' | wc -l) = 2739"

# --- bad input ---
t_fail "sum: spheres of different grids" 1 "s30.ecsv:[0-9]+: source 'all', harmonic 1: grid 30 x 30 deg .*sphere resample" sphere sum "$T/h1.ecsv" "$T/s30.ecsv"
t_fail "sum: different harmonics" 1 "h1.ecsv:[0-9]+: waypoint 0, source 'all' has no harmonic 2" sphere sum "$T/s.ecsv" "$T/h1.ecsv"
t_fail "sum --coherent without phases" 1 "s.ecsv:[0-9]+: .*no phase" sphere sum --coherent "$T/s.ecsv"
t_fail "an unknown source" 1 "s.ecsv:[0-9]+: waypoint 0 has no source 'nope' \(it has all\)" sphere select --source nope "$T/s.ecsv"
rec select -w wp=99 "$T/s.ecsv" > "$T/empty.ecsv"
t_fail "an empty stream" 1 "empty.ecsv:[0-9]+: no sphere rows" sphere stats "$T/empty.ecsv"
t_fail "a stream of another schema" 1 "loads.ecsv:[0-9]+: wrong schema" sphere select "$T/loads.ecsv"
awk '{print} END {print $0}' "$T/omni.csv" > "$T/dup.csv"
t_fail "import: a direction given twice" 1 "dup.csv:686: .*direction \(lat 90, lon 350\) given twice \(first at line 685\)" sphere import --radius 10 --frequency 1000 "$T/dup.csv"
grep -v '^-90,' "$T/omni.csv" > "$T/hemi.csv"
t_fail "import: a table that misses the pole" 1 "hemi.csv:2: .*the latitudes run from -80 to 90" sphere import --radius 10 --frequency 1000 "$T/hemi.csv"
t_ok "import --fill: what the table lacks gets the level given" sphere import --radius 10 --frequency 1000 --fill=-inf "$T/hemi.csv"
t_fail "diff needs two spheres" 2 "diff: two spheres" sphere diff "$T/s.ecsv"
t_fail "an unknown command" 2 "unknown command 'frobnicate'" sphere frobnicate "$T/s.ecsv"
t_fail "no command" 2 "a command" sphere
t_fail "an option of another command" 2 "--coherent is not an option of 'sphere stats'" sphere stats --coherent "$T/s.ecsv"
t_fail "png without its file" 2 "png: the picture's file" sphere png "$T/s.ecsv"
t_fail "png of several spheres without --grid" 1 "a second sphere .* --grid" sphere png -o "$T/x.png" "$T/s.ecsv"
t_fail "a range upside down" 2 "LO < HI" sphere png -o "$T/x.png" --range 80:40 "$T/s.ecsv"
t_fail "a picture of another kind" 1 "x.jpg: a figure is written as .png or .svg" sphere png -o "$T/x.jpg" --wp 0 -H 1 "$T/s.ecsv"
t_fail "import without radius and frequency" 2 "import: --radius and --frequency" sphere import "$T/omni.csv"
t_fail "resample with nothing to do" 2 "resample: --radius, --step" sphere resample "$T/s.ecsv"
t_fail "an overall level has no frequency to absorb at" 1 "oa.ecsv:[0-9]+: .*no frequency" sphere resample --radius 100 "$T/oa.ecsv"
t_fail "a step that does not divide 180" 2 "--step: 7 does not divide 180" sphere resample --step 7 "$T/s.ecsv"
awk 'BEGIN {print "lat_deg,lon_deg,spl_dB"; for (i = -90; i <= 90; i += 7) for (j = 0; j < 360; j += 10) print i "," j ",80"}' > "$T/seven.csv"
t_fail "a latitude step of 7 deg (-90 .. 85) is not a sphere/1 grid" 1 "seven.csv:2: .*the latitude step 7 does not divide 180" sphere import --radius 10 --frequency 1000 "$T/seven.csv"
t_fail "writing to a full disk" 1 "write error" sh -c "sphere select '$T/s.ecsv' > /dev/full"
t_true "numbers do not follow the locale" \
    "LC_ALL=de_DE.UTF-8 sphere stats '$T/s.ecsv' | cmp -s - '$T/stats_c.ecsv' || { sphere stats '$T/s.ecsv' > '$T/stats_c.ecsv'; LC_ALL=de_DE.UTF-8 sphere stats '$T/s.ecsv' | cmp -s - '$T/stats_c.ecsv'; }"
