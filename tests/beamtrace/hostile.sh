# Well-formed but absurd input (issue 15): beamtrace refuses it before it
# traces (exit 1, the file, the line and the column named, no records on
# stdout, within 10 s) instead of running for minutes or writing -inf.
# Bounded work (--max-work), geometry far outside the domain, a sphere whose
# source moves within a waypoint, receivers where no beam goes, a building
# given twice.
D=tests/data
VP=data/scenes/vertiport.scene
awk 'BEGIN {print "lat_deg,lon_deg,spl_dB"; for (la = -90; la <= 90; la += 10) for (lo = 0; lo < 360; lo += 10) print la "," lo ",80"}' > "$T/omni.csv"
sphere import --radius 10 --frequency 100 --position -186,0,200 "$T/omni.csv" > "$T/s.ecsv"
first=$(grep -vn '^#' "$T/s.ecsv" | sed -n 2p | cut -d: -f1)
printf 'x_m,y_m,z_m\n-186,0,100\n-186,0,0\n' > "$T/rx.csv"
cp $D/scene_town.asc $D/scene_tower.obj "$T/"
town() { # NAME LINES...: $T/NAME.scene, the town of tests/data and the lines after it
    _n=$1; shift
    { cat $D/scene_town.scene; for l in "$@"; do echo "$l"; done; } > "$T/$_n.scene"
}
# bad NAME REGEX CMD...: exit 1 within 10 s, stderr matches REGEX, no records
bad() {
    _n=$1 _re=$2; shift 2
    t_fail "$_n" 1 "$_re" timeout 10 "$@"
}
limit="about [0-9.e+]+ ray steps, above the limit of 2e\\+07; --max-work=N raises it"

# --- bounded work: estimated before the beams are made ---
bad "--dtheta 0.1 over the case study's scene" \
    "s\\.ecsv:$first: waypoint 0: 4\\.13e\\+06 beams at 0\\.1 deg \\(--dtheta\\) x [0-9.]+ steps of 40 m \\(--step\\).*: $limit" \
    beamtrace -s $VP --dtheta 0.1 "$T/s.ecsv"
bad "--step 0.01 over the town" \
    "s\\.ecsv:$first: waypoint 0: .* beams at 2 deg \\(the automatic spacing; --dtheta sets it\\) x [0-9.e+]+ steps of 0\\.01 m \\(--step\\).*: $limit" \
    beamtrace -s $D/scene_town.scene --step 0.01 "$T/s.ecsv"
t_fail "--max-work lowers the limit" 1 "s\\.ecsv:$first: waypoint 0: .*about [0-9.e+]+ ray steps, above the limit of 100; --max-work=N raises it" \
    beamtrace --max-work=100 --receivers "$T/rx.csv" "$T/s.ecsv"
t_ok "--max-work raises it" beamtrace --max-work=1e9 --receivers "$T/rx.csv" --dtheta 4 "$T/s.ecsv"
t_fail "--max-work 0: a usage error" 2 "max-work" beamtrace --max-work=0 --receivers "$T/rx.csv" "$T/s.ecsv"
printf 'ncols 100000\nnrows 400\nxllcorner 0\nyllcorner 0\ncellsize 1\n1 2 3\n' > "$T/huge.asc"
printf 'ground_dem = huge.asc\n' > "$T/huge.scene"
bad "a terrain grid of 100000 x 400 cells: refused from its header" \
    "huge\\.scene:1: ground_dem: .*huge\\.asc:1: 100000 x 400 terrain cells \\(a cell counts as a ray step\\): about 4e\\+07 ray steps, above the limit" \
    beamtrace -s "$T/huge.scene" "$T/s.ecsv"
sed 's/^cellsize .*/cellsize 1e-6/' $D/scene_town.asc > "$T/tiny.asc"
town tiny
sed -i 's/^ground_dem = .*/ground_dem = tiny.asc/' "$T/tiny.scene"
bad "a terrain grid of 1e-6 m cells" "tiny\\.scene:3: ground_dem: .*tiny\\.asc:5: cellsize 1e-06 m: below 0\\.01 m" \
    beamtrace -s "$T/tiny.scene" "$T/s.ecsv"

# --- geometry far outside the domain ---
sed 's/^xllcenter .*/xllcenter 1e300/' $D/scene_town.asc > "$T/far.asc"
town fardem
sed -i 's/^ground_dem = .*/ground_dem = far.asc/' "$T/fardem.scene"
bad "a terrain grid whose corner is 1e300 m away" \
    "fardem\\.scene:3: ground_dem: .*far\\.asc:3: xllcenter 1e\\+300: the grid's x runs from 1e\\+300" \
    beamtrace -s "$T/fardem.scene" "$T/s.ecsv"
town farpoly 'polygon_m = 10  100 0  1000000 0  100 20'
bad "a polygon corner a million metres out" \
    "farpoly\\.scene:14: polygon_m: x from 100 to 1e\\+06 m: the scene spans 1e\\+06 m along x with it, 300 m without" \
    beamtrace -s "$T/farpoly.scene" "$T/s.ecsv"
town farbox 'domain_m = -200 200 -200 200 -10 300' 'box_m = 999000 0 999010 10 10'
bad "a box a million metres outside domain_m" \
    "farbox\\.scene:15: box_m: x runs from 999000 to 999010 m, 9\\.99e\\+05 m outside the domain \\(domain_m on line 14" \
    beamtrace -s "$T/farbox.scene" "$T/s.ecsv"
town farmesh 'mesh = scene_tower.obj 2e5'
bad "a mesh scaled beyond 1e6 m" "farmesh\\.scene:14: mesh: [xyz] runs from .* beyond \\+-1e\\+06 m" \
    beamtrace -s "$T/farmesh.scene" "$T/s.ecsv"
town farrx
sed -i 's/^receiver_region_m = .*/receiver_region_m = 999000 999100 0 100/' "$T/farrx.scene"
bad "a receiver region far from everything" \
    "farrx\\.scene:11: receiver_region_m: x from 999000 to 999100 m: the scene spans 9\\.99e\\+05 m along x with it" \
    beamtrace -s "$T/farrx.scene" "$T/s.ecsv"
setcol x_m=-1e300 "$T/s.ecsv" > "$T/src300.ecsv"
bad "a sphere centred at x = -1e300" "src300\\.ecsv:$first: .*x_m.*(outside|-1e\\+300)" \
    beamtrace -s $D/scene_town.scene "$T/src300.ecsv"
setcol x_m=-900000 "$T/s.ecsv" > "$T/src9.ecsv"
bad "a sphere centred 900 km from the town" \
    "src9\\.ecsv:$first: waypoint 0: column x_m = -900000 m: the source lies 9e\\+05 m outside the scene's domain" \
    beamtrace -s $D/scene_town.scene "$T/src9.ecsv"
bad "a sphere centred 900 km from the receivers (free space)" \
    "src9\\.ecsv:$first: waypoint 0: column x_m = -900000 m: the source lies 9e\\+05 m outside the receivers' box" \
    beamtrace --receivers "$T/rx.csv" "$T/src9.ecsv"

# --- one source position a waypoint ---
moved() { # NAME COLUMN VALUE: $T/NAME.ecsv, the sphere with COLUMN = VALUE on its 40th row
    recawk -v col="$2" -v val="$3" 'ROW && ++r == 40 {$c(col) = val} {print}' "$T/s.ecsv" > "$T/$1.ecsv"
}
row40=$(grep -vn '^#' "$T/s.ecsv" | sed -n 41p | cut -d: -f1)
moved movedz z_m 201
bad "a row whose source z_m differs" \
    "movedz\\.ecsv:$row40: waypoint 0: column z_m = 201 here, 200 on the first row of the waypoint \\(line $first\\)" \
    beamtrace --receivers "$T/rx.csv" "$T/movedz.ecsv"
moved movedx x_m -186.000001
bad "a row whose source x_m differs by a micrometre" \
    "movedx\\.ecsv:$row40: waypoint 0: column x_m = -186\\.000001 here, -186 on the first row" \
    beamtrace --receivers "$T/rx.csv" "$T/movedx.ecsv"
moved movedV V_mps 5
bad "a row whose V_mps differs" "movedV\\.ecsv:$row40: waypoint 0: column V_mps = 5 here, 0 on the first row" \
    beamtrace --receivers "$T/rx.csv" "$T/movedV.ecsv"

# --- receivers where no beam goes ---
printf 'x_m,y_m,z_m\n300,0,20\n800,0,20\n' > "$T/out.csv"
bad "a receiver outside domain_m" \
    "out\\.csv:3: the receiver \\(800, 0, 20\\) lies outside the domain \\(domain_m on .*vertiport\\.scene:67" \
    beamtrace -s $VP --receivers "$T/out.csv" "$T/s.ecsv"
town smalldom 'domain_m = -120 200 -200 200 -10 300'
bad "a receiver grid reaching outside domain_m" \
    "smalldom\\.scene:11: the receiver \\(-140, -90, [0-9.]+\\) on the ground lies outside the domain \\(domain_m on .*smalldom\\.scene:14" \
    beamtrace -s "$T/smalldom.scene" "$T/s.ecsv"
printf 'x_m,y_m,z_m\n-186,0,100\n-186,0,200\n' > "$T/at.csv"
bad "a receiver at the source" \
    "at\\.csv:3: the receiver \\(-186, 0, 200\\) is 0 m from the source of waypoint 0 \\(.*s\\.ecsv:$first\\), inside the sphere of 1 m the beams start on" \
    beamtrace --receivers "$T/at.csv" "$T/s.ecsv"
printf 'x_m,y_m,z_m\n-186,0,100\n-186.3,0.2,199.8\n' > "$T/near.csv"
bad "a receiver 0.4 m from the source" "near\\.csv:3: the receiver .* is 0\\.412 m from the source of waypoint 0" \
    beamtrace --receivers "$T/near.csv" "$T/s.ecsv"

# --- a building given twice ---
town twice 'box_m = -30 20 -10 45 9'
bad "a box given twice" "twice\\.scene:14: box_m: the same building as box_m on line 7 \\(given twice" \
    beamtrace -s "$T/twice.scene" "$T/s.ecsv"
town twicepoly 'polygon_m = 9  -10 20 -10 45 -30 45 -30 20'
bad "a polygon that repeats a box" "twicepoly\\.scene:14: polygon_m: the same building as box_m on line 7" \
    beamtrace -s "$T/twicepoly.scene" "$T/s.ecsv"
town twicemesh 'mesh = scene_tower.obj 1 rigid'
bad "a mesh given twice" "twicemesh\\.scene:14: mesh: the same building as mesh on line 9" \
    beamtrace -s "$T/twicemesh.scene" "$T/s.ecsv"

# the inputs themselves pass, every level finite
beamtrace -q -s $D/scene_town.scene --dtheta 4 "$T/s.ecsv" > "$T/g.ecsv"
t_true "the town and the sphere pass: every level finite" \
    "test \$(grep -cv '^#' $T/g.ecsv) -gt 500 && ! rec select -c spl_dB --header=none $T/g.ecsv | grep -q inf"

# --- receiver grids of more than 1e7 points, counted before they are made ---
printf 'receiver_spacing_m = 0.01\nreceiver_region_m = -500 500 -500 500\n' > "$T/fine.scene"
bad "a receiver grid of 1e10 points" \
    "fine\\.scene:1: receiver_spacing_m: 100001 x 100001 grid points over receiver_region_m, more than 1e\\+07" \
    beamtrace -s "$T/fine.scene" "$T/s.ecsv"
printf 'box_m = -5e4 -5e4 5e4 5e4 1e4\nreceiver_spacing_m = 2\nreceiver_region_m = -5e4 5e4 -5e4 -4.999e4\nreceiver_surfaces = facade\n' > "$T/wall.scene"
bad "facade receivers of a 100 km box: about 1e9, refused" \
    "wall\\.scene:3: receiver_spacing_m: about [0-9.e+]+ receivers on the ground, roofs and facades, more than 1e\\+07" \
    beamtrace -s "$T/wall.scene" "$T/s.ecsv"

# --- the rows of a waypoint come together (lib/wpgroup) ---
n=$(grep -vc '^#' "$T/s.ecsv")
{ sed '/^# end: /d; /^#   trailer: true$/d' "$T/s.ecsv"
  recawk 'ROW {$c("wp") = 1; print}' "$T/s.ecsv"
  grep -v '^#' "$T/s.ecsv" | tail -n +2; } > "$T/again.ecsv"
again=$(($(grep -c "^#" "$T/s.ecsv") - 2 + 2 * n))   # the header without its end lines, the names, two waypoints
t_sh "a waypoint that comes again after another: refused at its row, the waypoints before it written" \
    "beamtrace --receivers $T/rx.csv $T/again.ecsv > $T/again.out 2> $T/again.err; test \$? = 1 &&
     grep -q \"again.ecsv:$again: waypoint 0 again, after waypoint 1: the rows of a waypoint come together (its first rows at line $((first - 1)))\" $T/again.err &&
     test \"\$(rec select -c wp --header=none $T/again.out 2>/dev/null | sort -u | tr '\n' ' ')\" = '0 1 '"
