# Scene files that beamtrace -s refuses: exit 1 before any input is read,
# with the file and line in the message (the scene is read first, so the
# input here is /dev/null).  tests/beamtrace/test_scene.c checks every
# message in detail; these check that the stage stops cleanly on them.
put() { printf "$2" > "$T/$1"; }
bad_scene() { # name, regex, scene text
    put s.scene "$3"
    t_fail "beamtrace -s: $1" 1 "$2" beamtrace -s "$T/s.scene" /dev/null
}
bad_scene "an unknown key" "s\.scene:2: unknown key 'grund_z_m'" 'name = x\ngrund_z_m = 1\n'
bad_scene "a bad material" "s\.scene:1: ground_material: unknown material 'turf'" 'ground_material = turf\n'
bad_scene "a self-intersecting footprint" "s\.scene:1: polygon_m: self-intersecting footprint" \
    'polygon_m = 10  0 0  10 10  10 0  0 10\n'
bad_scene "a missing mesh" "s\.scene:1: mesh: .*nothere\.stl: No such file" 'mesh = nothere.stl\n'
put open.obj 'v 0 0 0\nv 9 0 0\nv 0 9 9\nf 1 2 3\n'
bad_scene "an open mesh" "s\.scene:1: mesh: .*open\.obj: an open mesh" 'mesh = open.obj\n'
put hdr.asc 'ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 5\nnodata -1\n1 2 3\n4 5 6\n'
bad_scene "a bad grid header" "s\.scene:1: ground_dem: .*hdr\.asc:6: unknown header key 'nodata'" 'ground_dem = hdr.asc\n'
put nod.asc 'ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 5\nNODATA_value -1\n1 2 3\n-1 5 6\n'
bad_scene "a grid with NODATA" "nod\.asc:8: row 2, column 1: NODATA" 'ground_dem = nod.asc\n'
put slope.asc 'ncols 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 50\n0 10 20\n0 10 20\n'
bad_scene "a building below the ground" "s\.scene:2: box_m: a building below the ground" \
    'ground_dem = slope.asc\nbox_m = 20 20 60 30 5\n'
put r.csv 'x_m,y_m,z_m\n40,40,2\n5,5,3\n'
put s.scene 'box_m = 0 0 10 10 8\n'
t_fail "beamtrace --receivers: a receiver inside a building" 1 "r\.csv:3: the receiver \(5, 5, 3\) is inside the building of .*s\.scene:1" \
    beamtrace -s "$T/s.scene" --receivers "$T/r.csv" /dev/null
