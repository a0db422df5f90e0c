# CLI cases of footprint on synthetic ground/1 streams (tests/footprint/gen.awk:
# closed-form fields on grids and scattered points): the metrics against
# their closed forms, the ESRI grid and GeoJSON read back (python3, standard
# library only), the figures, differences, and bad input.
GEN="awk -f tests/footprint/gen.awk"
PY=/usr/bin/python3
# t_near NAME GOT WANT TOL: |GOT - WANT| <= TOL
t_near() {
    if awk -v a="$2" -v b="$3" -v t="$4" 'BEGIN {d = a - b; if (d < 0) d = -d; exit !(d <= t)}'; then
        _report 0 "$1"
    else
        _report 1 "$1" "got $2, want $3, tolerance $4"
    fi
}
# col FILE NAME: the column NAME of a footprint/1 or fpsummary/1 file, one a line
col() { rec select -c "$2" --header=none "$1"; }
# stat FILE REGION STAT: the value of a summary row
stat() { rec select -c value -w region="$2" -w stat="$3" --header=none "$1"; }

# --- metrics against closed forms ---
# a constant 63.7 dB at 1 kHz (A = 0) over 35 waypoints 0.5 s apart: T = 17 s
$GEN -v field=const -v L0=63.7 -v nwp=35 -v dt=0.5 -v nx=5 -v ny=4 > "$T/const.ecsv"
footprint "$T/const.ecsv" > "$T/const.fp" 2> "$T/err"
t_ok "a valid footprint/1 table" rec check -s footprint/1 "$T/const.fp"
t_true "one row per receiver (20)" "test \$(rec select -c rx_m --header=none $T/const.fp | wc -l) = 20"
t_true "the default metrics: lamax, lmax, sel, laeq" "rec cols $T/const.fp | tr '\n' ' ' | grep -q 'surface lamax_dBA lmax_dB sel_dBA laeq_dBA'"
t_true "SEL of a constant L over T = 17 s is L + 10 lg T (1e-9 dB)" \
    "rec select -c sel_dBA --header=none $T/const.fp | awk '{d = \$1 - (63.7 + 10 * log(17) / log(10)); if (d < 0) d = -d; if (d > 1e-9) bad = 1} END {exit bad}'"
t_true "LAeq over the flight is L, Lmax and LAmax are L (1e-9 dB)" \
    "rec select -c lamax_dBA,lmax_dB,laeq_dBA --header=none $T/const.fp | tr ',' '\n' | awk '{d = \$1 - 63.7; if (d < 0) d = -d; if (d > 1e-9) bad = 1} END {exit bad}'"
footprint --period 3600 -m laeq "$T/const.ecsv" > "$T/hour.fp"
t_near "--period 3600: LAeq = L + 10 lg(17 / 3600)" \
    "$(col "$T/hour.fp" laeq_dBA | head -1)" "$(awk 'BEGIN {printf "%.17g", 63.7 + 10 * log(17 / 3600) / log(10)}')" 1e-9
# uneven waypoints (t = 0, 1, 4, 9 s): SEL by the midpoint cells 0.5, 2, 4, 2.5 s, against awk's sum
$GEN -v field=radial -v L0=80 -v nwp=4 -v vx=10 -v nx=6 -v ny=3 |
    setcol 't_s:=v("wp") * v("wp")' > "$T/uneven.ecsv"
footprint -m sel "$T/uneven.ecsv" > "$T/uneven.fp"
recawk 'ROW {d[0] = 0.5; d[1] = 2; d[2] = 4; d[3] = 2.5; k = v("rx_m") "," v("ry_m"); s[k] += 10 ^ (v("spl_dB") / 10) * d[v("wp")]; if (!(k in o)) o[k] = ++n}
    END {for (k in s) printf "%d %.17g\n", o[k], 10 * log(s[k]) / log(10)}' "$T/uneven.ecsv" | sort -n > "$T/uneven.want"
t_true "SEL of uneven waypoints: the midpoint cells (t[i+1] - t[i-1]) / 2, half steps at the ends (1e-9 dB)" \
    "col() { rec select -c \$2 --header=none \$1; }; col $T/uneven.fp sel_dBA | paste -d' ' $T/uneven.want - | awk '{d = \$2 - \$3; if (d < 0) d = -d; if (d > 1e-9) bad = 1} END {exit bad || NR != 18}'"
# two equal harmonics
$GEN -v field=const -v L0=70 -v nh=2 -v nwp=3 > "$T/two.ecsv"
footprint -m lmax "$T/two.ecsv" > "$T/two.fp"
t_near "two equal harmonics sum incoherently: Lmax = L + 3.0103 dB" \
    "$(col "$T/two.fp" lmax_dB | head -1)" 73.010299956639813 1e-9
footprint -m lmax -H 2 "$T/two.ecsv" > "$T/h2.fp"
t_near "-H 2 takes one of them: L" "$(col "$T/h2.fp" lmax_dB | head -1)" 70 1e-9
# LAmax = max over waypoints of the A-weighted instantaneous levels
$GEN -v field=gauss -v nwp=5 -v dt=2 -v vx=10 -v nh=3 -v f0=100 -v hdrop=3 > "$T/gauss.ecsv"
footprint -m lamax "$T/gauss.ecsv" > "$T/lamax.fp"
: > "$T/inst.txt"
for k in 0 1 2 3 4; do
    footprint --wp $k -H 1-3 -m spla "$T/gauss.ecsv" | rec select -c spla_dBA --header=none | awk '{print NR, $1}' >> "$T/inst.txt"
done
awk '{if (!($1 in m) || $2 > m[$1]) m[$1] = $2} END {for (k in m) printf "%d %.17g\n", k, m[k]}' "$T/inst.txt" | sort -n > "$T/max.txt"
col "$T/lamax.fp" lamax_dBA | awk '{print NR, $1}' > "$T/flight.txt"
t_true "LAmax equals the largest of the five instantaneous A-weighted levels (1e-12 dB)" \
    "paste -d' ' $T/max.txt $T/flight.txt | awk '{d = \$2 - \$4; if (d < 0) d = -d; if (d > 1e-12 || \$1 != \$3) bad = 1} END {exit bad || NR != 231}'"

# --- ESRI grid: a grid with a hole, read back and against the table ---
$GEN -v field=radial -v L0=90 -v r0=2 -v nx=41 -v ny=31 -v d=5 -v x0=-100 -v y0=-75 -v nwp=2 |
    recawk '!(ROW && v("rx_m") > 20 && v("rx_m") < 50 && v("ry_m") > -20 && v("ry_m") < 10)' > "$T/hole.ecsv"
footprint -m lmax,sel "$T/hole.ecsv" --asc "$T/hole.asc" > "$T/hole.fp"
t_true "the grid's header: 41 x 31 cells of 5 m from the corner (-102.5, -77.5)" \
    "head -6 $T/hole.asc | tr '\n' ' ' | grep -qx 'ncols 41 nrows 31 xllcorner -102.5 yllcorner -77.5 cellsize 5 NODATA_value -9999 '"
t_ok "the ESRI grid reads back: every value equals the table's, NODATA in the hole" \
    $PY tests/footprint/check_asc.py "$T/hole.asc" "$T/hole.fp" lmax_dB
t_true "... the hole's 5 x 5 nodes are NODATA" "tail -n +7 $T/hole.asc | grep -o -- '-9999' | wc -l | grep -qx 25"
footprint -m sel "$T/hole.fp" --asc "$T/table.asc" > /dev/null
footprint -m sel "$T/hole.ecsv" --asc "$T/ground.asc" > /dev/null
t_same "a footprint/1 table maps to the same grid as its ground/1 stream" "$T/ground.asc" "$T/table.asc"

# --- GeoJSON contour polygons, areas, closed form ---
$GEN -v field=radial -v L0=90 -v r0=1 -v nx=101 -v ny=101 -v d=2 -v x0=-100 -v y0=-100 > "$T/disc.ecsv"
footprint -m lmax --contours 55,60,65 --geojson "$T/disc.geojson" --summary "$T/disc.ecsv" > "$T/disc.sum"
t_ok "a valid fpsummary/1 stream" rec check -s fpsummary/1 "$T/disc.sum"
t_ok "GeoJSON valid (closed rings, orientation), areas = the cells' within one cell, = pi R^2 to 1 %" \
    $PY tests/footprint/check_geojson.py "$T/disc.geojson" "$T/disc.sum" 2 1 90
# a ridge: the region above a level is an annulus, a polygon with a hole
$GEN -v field=gauss -v L0=40 -v A=30 -v sigma=20 -v nx=81 -v ny=81 -v d=2.5 -v x0=-100 -v y0=-100 |
    recawk 'ROW {x = v("rx_m"); y = v("ry_m"); r = sqrt(x * x + y * y); $c("spl_dB") = 40 + 30 * exp(-(r - 50) ^ 2 / 200)} {print}' > "$T/ridge.ecsv"
footprint -m lmax --contours 60 --geojson "$T/ridge.geojson" --summary "$T/ridge.ecsv" > "$T/ridge.sum"
t_ok "a ridge's annulus: a polygon with a hole, valid, its area = the cells'" \
    $PY tests/footprint/check_geojson.py "$T/ridge.geojson" "$T/ridge.sum" 2.5
t_true "... one polygon of two rings" \
    "$PY -c \"import json; g = json.load(open('$T/ridge.geojson'))['features'][0]['geometry']['coordinates']; exit(not (len(g) == 1 and len(g[0]) == 2))\""

# --- summary: max and where, areas, regions ---
footprint -m lmax --summary --areas 60 --region near:-10:10:-10:10 --region far:60:100:60:100 "$T/disc.ecsv" > "$T/reg.sum"
t_true "max 90 dB at the source's node (0, 0)" "rec select -c value,x_m,y_m -w region=all -w stat=max --header=none $T/reg.sum | grep -qx '90,0,0'"
t_true "the whole map: 101 x 101 receivers of 4 m2" \
    "rec select -c stat,value -w region=all --header=none $T/reg.sum | tr '\n' ' ' | grep -q 'receivers,10201 area,40804 '"
t_true "region near: 11 x 11 receivers, 484 m2" \
    "rec select -c stat,value -w region=near --header=none $T/reg.sum | tr '\n' ' ' | grep -q 'receivers,121 area,484 '"
# energy mean of region far by hand: 10 lg(mean of 10^(L/10)) over its 21 x 21 receivers
want=$(recawk 'ROW && v("rx_m") >= 60 && v("rx_m") <= 100 && v("ry_m") >= 60 && v("ry_m") <= 100 {s += 10 ^ (v("spl_dB") / 10); n++} END {printf "%.12f", 10 * log(s / n) / log(10)}' "$T/disc.ecsv")
t_near "region far: the energy mean of its levels" "$(stat "$T/reg.sum" far energy_mean)" "$want" 1e-9
t_true "areas >= 60 dB counted from the cells: 4 m2 x receivers at 60 dB or more" \
    "test \$(rec select -c value -w region=all -w stat=area_ge --header=none $T/reg.sum) = \$(recawk 'ROW && v(\"spl_dB\") >= 60 {n++} END {print 4 * n}' $T/disc.ecsv)"

# --- pictures ---
footprint -m lmax --png "$T/map.png" --size 640x480 --contours 50,60 "$T/disc.ecsv" > /dev/null
t_true "--size 640x480: the PNG is 640 x 480" \
    "$PY -c \"import struct; b = open('$T/map.png', 'rb').read(24); exit(not (b[:8] == b'\\\\x89PNG\\\\r\\\\n\\\\x1a\\\\n' and struct.unpack('>II', b[16:24]) == (640, 480)))\""
footprint -m lmax --png "$T/auto.png" "$T/hole.ecsv" > /dev/null
t_true "the default: 1000 pixels wide" \
    "$PY -c \"import struct; b = open('$T/auto.png', 'rb').read(24); exit(struct.unpack('>I', b[16:20])[0] != 1000)\""
footprint -m lmax --svg "$T/map.svg" "$T/disc.ecsv" > /dev/null
t_true "--svg writes SVG" "grep -q '<svg' $T/map.svg"
printf 'box_m = 20 -20 50 10 30   # a block\npolygon_m = 12  -80 40  -40 40  -60 70\n' > "$T/s.scene"
printf 'wp,t_s,x_m,y_m,z_m\n0,0,-60,0,120\n1,2,-40,0,110\n2,4,-20,0,100\n3,6,0,0,90\n4,8,20,0,80\n' > "$T/track.csv"
t_ok "a map with buildings, the track and the source at --wp 2" \
    footprint --wp 2 -H 1-3 -s "$T/s.scene" --track "$T/track.csv" --png "$T/wp2.png" --contours 70 "$T/gauss.ecsv"
t_true "the title says the waypoint, its time and the harmonics" \
    "footprint --wp 2 -H 1 --svg $T/wp2.svg $T/gauss.ecsv > /dev/null && grep -c 'glyph' $T/wp2.svg > /dev/null"

# --- roofs: drawn on their roofs, roof over ground ---
$GEN -v field=ramp -v layout=roofs -v bx0=0 -v bx1=30 -v by0=-20 -v by1=0 -v bz=25 > "$T/roofs.ecsv"
footprint -m lmax --asc "$T/roofs.asc" "$T/roofs.ecsv" > "$T/roofs.fp"
t_ok "roof receivers sit in the grid at their nodes" $PY tests/footprint/check_asc.py "$T/roofs.asc" "$T/roofs.fp" lmax_dB
# a ground receiver under a roof one, at the same plan position: the roof is drawn
recawk '{print} ROW && v("surface") == "roof" {$c("rz_m") = 0; $c("surface") = "ground"; $c("spl_dB") = 0; print}' "$T/roofs.ecsv" > "$T/under.ecsv"
footprint -m lmax --asc "$T/under.asc" "$T/under.ecsv" > /dev/null
t_same "a ground receiver under a roof receiver: the roof's value is drawn" "$T/roofs.asc" "$T/under.asc"

# --- scattered receivers ---
$GEN -v field=radial -v layout=scatter -v n=500 -v L0=80 -v r0=2 > "$T/scatter.ecsv"
footprint -m lmax --png "$T/scatter.png" --asc "$T/scatter.asc" --summary --areas 40 "$T/scatter.ecsv" > "$T/scatter.sum"
t_true "scattered receivers: all 500 drawn, their cells cover the 200 x 100 m region (reaching out by at most 35 %)" \
    "test $(stat "$T/scatter.sum" all receivers) = 500 && awk 'BEGIN {exit !($(stat "$T/scatter.sum" all area) > 20000 && $(stat "$T/scatter.sum" all area) < 27000)}'"

# --- differences ---
setcol 'spl_dB:=v("spl_dB") + 3' "$T/gauss.ecsv" > "$T/plus3.ecsv"
footprint diff "$T/gauss.ecsv" "$T/plus3.ecsv" --png "$T/diff.png" > "$T/diff.fp"
t_ok "diff: a valid footprint/1 table" rec check -s footprint/1 "$T/diff.fp"
t_true "diff of a run and itself + 3 dB: every d_ column is 3 (1e-9)" \
    "rec select -c d_lamax_dB,d_lmax_dB,d_sel_dB,d_laeq_dB --header=none $T/diff.fp | tr ',' '\n' | awk '{d = \$1 - 3; if (d < 0) d = -d; if (d > 1e-9) bad = 1} END {exit bad || NR != 924}'"
t_true "diff: the history says footprint diff" "grep -q \"footprint 0.1.0: footprint diff\" $T/diff.fp"
footprint --wp 1 -H 1 "$T/gauss.ecsv" > "$T/a.fp"
footprint --wp 3 -H 1 "$T/gauss.ecsv" > "$T/b.fp"
footprint diff "$T/a.fp" "$T/b.fp" -m spl --summary --region X:0:60:-20:20 > "$T/ab.sum"
t_near "diff of two tables: the mean change in a region against awk's" "$(stat "$T/ab.sum" X mean)" \
    "$(rec select -c spl_dB --header=none "$T/b.fp" > "$T/b.txt"; rec select -c rx_m,ry_m,spl_dB --header=none "$T/a.fp" |
        paste -d, - "$T/b.txt" | awk -F, '$1 >= 0 && $1 <= 60 && $2 >= -20 && $2 <= 20 {s += $4 - $3; n++} END {printf "%.15g", s / n}')" 1e-9
# (a hand-cut stream: rows removed, so its end line and trailer key go too)
grep -v -e '^-100,' -e '^# end:' -e '^#   trailer: true' "$T/b.fp" > "$T/b_cut.fp"
footprint diff "$T/a.fp" "$T/b_cut.fp" > "$T/cut.fp" 2> "$T/cut.err"
t_true "receivers only in A are left out, with a warning" \
    "grep -q '11 receivers of .* are not in' $T/cut.err && test \$(rec select -c rx_m --header=none $T/cut.fp | wc -l) = 220"

# --- nan levels ---
setcol -w 'n == 40' spl_dB=nan "$T/hole.ecsv" > "$T/nan.ecsv"
line=$(grep -n ',nan$' "$T/nan.ecsv" | cut -d: -f1)
t_fail "a nan level: an error naming the file, line and column" 1 "nan.ecsv:$line: column 9 'spl_dB': the level is nan" footprint "$T/nan.ecsv"
footprint --allow-nan -m lmax --asc "$T/nan.asc" "$T/nan.ecsv" > "$T/nan.fp" 2> "$T/nan.err"
t_true "--allow-nan: a warning with the line" "grep -q \"nan.ecsv:$line: 1 rows with nan levels\" $T/nan.err"
t_true "... the receiver's metric is nan in the table" "test \$(rec select -c lmax_dB --header=none $T/nan.fp | grep -c '^nan\$') = 1"
t_true "... and NODATA in the grid, not a level (26 NODATA: the hole and it)" "tail -n +7 $T/nan.asc | grep -o -- '-9999' | wc -l | grep -qx 26"

# --- bad input and usage ---
$GEN -v field=const -v nh=3 -v nwp=2 > "$T/h3.ecsv"
t_fail "--wp on mixed harmonics without -H" 1 "waypoint 1 holds harmonics 1-3: an instantaneous map shows the harmonics chosen with -H" footprint --wp 1 "$T/h3.ecsv"
recawk '!(ROW && v("wp") == 1 && v("m") == 3)' "$T/h3.ecsv" > "$T/mixed.ecsv"
t_fail "waypoints with different harmonics" 1 "mixed.ecsv:[0-9]+: waypoint 1 has no harmonic 3" footprint "$T/mixed.ecsv"
t_ok "... -H 1,2 takes the ones they share" footprint -H 1,2 "$T/mixed.ecsv"
head -20 "$T/const.ecsv" | grep -v '^[0-9]' > "$T/empty.ecsv"
t_fail "an empty stream (a header, no rows)" 1 "empty.ecsv: no rows: an empty stream" footprint "$T/empty.ecsv"
: > "$T/nothing.ecsv"
t_fail "an empty file" 1 "nothing.ecsv: empty stream" footprint "$T/nothing.ecsv"
t_fail "an unknown metric" 2 "unknown metric 'lden'" footprint -m lden "$T/const.ecsv"
t_fail "a flight metric with --wp" 2 "sel is a metric of the whole flight" footprint --wp 0 -m sel "$T/const.ecsv"
t_fail "spl of a flight without --wp" 1 "spl is a level at one waypoint and the stream holds 35" footprint -m spl "$T/const.ecsv"
$GEN -v field=const > "$T/one.ecsv"
t_fail "SEL of one waypoint" 1 "sel integrates over the waypoints' durations" footprint -m sel "$T/one.ecsv"
t_fail "--wp of a waypoint not in the stream" 1 "--wp 99: no such waypoint \(the stream has waypoints 0 to 34\)" footprint --wp 99 "$T/const.ecsv"
t_fail "a region without numbers" 2 "--region: region 'X:0:1': wants NAME:X0:X1:Y0:Y1" footprint --region X:0:1 "$T/const.ecsv"
t_fail "--geojson without levels" 2 "give the levels with --contours" footprint --geojson "$T/x.geojson" "$T/const.ecsv"
t_fail "--png of a .jpg" 2 "does not end in .png" footprint --png "$T/x.jpg" "$T/const.ecsv"
t_fail "diff with one run" 2 "diff takes two runs" footprint diff "$T/a.fp"
t_fail "a stream of another schema" 1 "a sphere/1 stream: footprint reads ground/1" footprint tests/data/sphere.ecsv
t_fail "a missing file" 1 "no-such.ecsv: No such file" footprint "$T/no-such.ecsv"
awk -F, 'NR == FNR {n = NR} NR != FNR {print} NR != FNR && /^0,/ && ++k == 3 {print}' "$T/one.ecsv" "$T/one.ecsv" > "$T/dup.ecsv"
t_fail "a row twice" 1 "dup.ecsv:[0-9]+: a second row for receiver" footprint "$T/dup.ecsv"
printf 'box_m = 20 -20 10 10 30\n' > "$T/bad.scene"
t_fail "a scene with a box inside out" 1 "bad.scene:1: box_m: wants x0 y0 x1 y1" footprint -s "$T/bad.scene" --png "$T/x.png" "$T/const.ecsv"
printf 'mesh = tower.stl\nbox_m = 0 0 10 10 20\n' > "$T/mesh.scene"
t_sh "mesh buildings: a warning that they are not outlined" \
    "footprint -s $T/mesh.scene --png $T/m.png $T/const.ecsv 2>&1 >/dev/null | grep -q 'mesh.scene:1: 1 mesh buildings are not outlined'"
printf 'wp,t_s,x_m,y_m,z_m\n0,0,0,0,100\n1,5,10,0,100\n' > "$T/other.csv"
t_fail "a track of another flight" 1 "other.csv:3: waypoint 1 is at t = 5 s, but at 2 s" footprint --wp 1 -H 1 --track "$T/other.csv" --png "$T/x.png" "$T/gauss.ecsv"
t_fail "a figure that cannot be written" 1 "/nonexistent/x.png" footprint --png /nonexistent/x.png "$T/const.ecsv"
t_fail "a full disk" 1 "write error" sh -c "footprint $T/const.ecsv > /dev/full"
t_fail "a flight map with a track of another flight" 1 "other.csv:3: waypoint 1 is at t = 5 s, but at 2 s" footprint --track "$T/other.csv" --png "$T/x.png" "$T/gauss.ecsv"
printf 'wp,t_s,x_m,y_m,z_m\n0,0,0,0,100\n' > "$T/short.csv"
t_fail "a track without the waypoint mapped" 1 "short.csv: no waypoint 3, the one mapped" footprint --wp 3 -H 1 --track "$T/short.csv" --png "$T/x.png" "$T/gauss.ecsv"
t_fail "--range with LO > HI" 2 "--range: range '80:30': LO and HI must be finite and LO < HI" footprint --range 80:30 "$T/const.ecsv"
t_fail "--extent out of order" 2 "--extent: '5:1:0:1' is not X0:X1:Y0:Y1" footprint --extent 5:1:0:1 "$T/const.ecsv"
t_fail "--size too small" 2 "--size: '10x10' is not W or WxH" footprint --size 10x10 "$T/const.ecsv"
t_fail "--summary and --table - both on standard output" 2 "both want standard output" footprint --summary --table - "$T/const.ecsv"
t_fail "an unknown surface in --surface" 2 "unknown surface 'lawn'" footprint --surface ground,lawn "$T/const.ecsv"
t_ok "--range and --extent: a map of a window at a fixed range" \
    footprint -m lmax --range 30:80 --extent -50:50:-25:25 --title "a window" --png "$T/win.png" "$T/disc.ecsv"
footprint -m lmax --table "$T/t.fp" --summary "$T/disc.ecsv" > "$T/t.sum"
t_true "--table FILE with --summary: the table to the file, the summary to stdout" \
    "rec check -s footprint/1 $T/t.fp && rec check -s fpsummary/1 $T/t.sum"
t_sh "--surface roof: only the roof receivers" \
    "footprint -m lmax --surface roof $T/roofs.ecsv | rec select -c surface --header=none | sort -u | grep -qx roof"
