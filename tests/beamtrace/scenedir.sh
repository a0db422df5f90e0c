# Files named inside a scene resolve relative to the scene file's own
# directory, wherever the run happens (issue 14): a scene in a subdirectory
# names a terrain grid and a mesh by relative paths (one of them through
# ..), and beamtrace -s and footprint -s run from another directory with a
# relative and with an absolute path to the scene read the same scene.
# Absolute paths inside a scene stay absolute.
mkdir -p "$T/proj/scenes/site" "$T/proj/terrain" "$T/elsewhere/deep"
printf 'ncols 4\nnrows 4\nxllcenter -150\nyllcenter -150\ncellsize 100\n6 4 2 0\n6 4 2 0\n6 4 2 0\n6 4 2 0\n' > "$T/proj/terrain/hill.asc"
mkdir -p "$T/proj/scenes/site/meshes"
# a closed 20 m cube, 30 m tall, its foot below the terrain
printf 'v 10 10 -5\nv 30 10 -5\nv 30 30 -5\nv 10 30 -5\nv 10 10 30\nv 30 10 30\nv 30 30 30\nv 10 30 30\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n' > "$T/proj/scenes/site/meshes/block.obj"
cat > "$T/proj/scenes/site/s.scene" <<'SCENE'
name = relative
ground_dem = ../../terrain/hill.asc
mesh = meshes/block.obj
box_m = -60 -60 -40 -40 25
receiver_spacing_m = 25
receiver_region_m = -100 100 -100 100
SCENE
sed "s|^ground_dem = .*|ground_dem = $T/proj/terrain/hill.asc|; s|^mesh = .*|mesh = $T/proj/scenes/site/meshes/block.obj|" \
    "$T/proj/scenes/site/s.scene" > "$T/elsewhere/abs.scene"
awk 'BEGIN {print "lat_deg,lon_deg,spl_dB"; for (la = -90; la <= 90; la += 10) for (lo = 0; lo < 360; lo += 10) print la "," lo ",80"}' > "$T/omni.csv"
sphere import --radius 10 --frequency 200 --position 0,0,120 "$T/omni.csv" > "$T/omni.ecsv"
levels() { rec select -c rx_m,ry_m,rz_m,surface,spl_dB --header=none "$1"; }
beamtrace -q -s "$T/proj/scenes/site/s.scene" --temperature 20 --dtheta 6 "$T/omni.ecsv" > "$T/root.ecsv"
levels "$T/root.ecsv" > "$T/root.txt"
t_true "the scene from the repository root: receivers on the mesh's roof and on the sloping terrain" \
    "awk -F, '\$4 == \"roof\" && \$3 > 29 {r = 1} \$4 == \"ground\" && \$1 < -90 && \$3 > 4 {g = 1} END {exit !(r && g)}' $T/root.txt"
(cd "$T/elsewhere/deep" && beamtrace -q -s ../../proj/scenes/site/s.scene --temperature 20 --dtheta 6 ../../omni.ecsv) > "$T/rel.ecsv" 2> "$T/rel.err"
levels "$T/rel.ecsv" > "$T/rel.txt" 2>/dev/null
t_true "beamtrace from another directory, relative path to the scene: the same levels" "test -s $T/rel.txt && cmp -s $T/root.txt $T/rel.txt"
(cd "$T/elsewhere/deep" && beamtrace -q -s "$T/proj/scenes/site/s.scene" --temperature 20 --dtheta 6 ../../omni.ecsv) > "$T/absp.ecsv" 2>/dev/null
levels "$T/absp.ecsv" > "$T/absp.txt" 2>/dev/null
t_true "beamtrace from another directory, absolute path to the scene: the same levels" "test -s $T/absp.txt && cmp -s $T/root.txt $T/absp.txt"
(cd "$T/proj/scenes" && beamtrace -q -s "$T/elsewhere/abs.scene" --temperature 20 --dtheta 6 ../../omni.ecsv) > "$T/inabs.ecsv" 2>/dev/null
levels "$T/inabs.ecsv" > "$T/inabs.txt" 2>/dev/null
t_true "absolute paths inside a scene stay absolute: the same levels" "test -s $T/inabs.txt && cmp -s $T/root.txt $T/inabs.txt"
t_sh "footprint -s from another directory with the relative scene path: a map and a table" \
    "cd $T/elsewhere/deep && footprint -q -s ../../proj/scenes/site/s.scene --metric lmax --png map.png ../../rel.ecsv > fp.ecsv && test -s map.png && rec check -s footprint/1 fp.ecsv"
t_sh "footprint -s from another directory: the same table as from the root" \
    "footprint -q -s $T/proj/scenes/site/s.scene --metric lmax $T/root.ecsv | grep -v '^#' > $T/fp_root && (cd $T/elsewhere && footprint -q -s ../proj/scenes/site/s.scene --metric lmax ../root.ecsv) | grep -v '^#' | cmp -s - $T/fp_root"
mv "$T/proj/terrain/hill.asc" "$T/proj/terrain/gone.asc"
(cd "$T/elsewhere/deep" && beamtrace -s ../../proj/scenes/site/s.scene --dtheta 6 ../../omni.ecsv) > "$T/o" 2> "$T/e"
t_true "a missing grid: exit 1 naming the scene's line and the path beside the scene" \
    "grep -Eq 's\.scene:2: ground_dem: \.\./\.\./proj/scenes/site/\.\./\.\./terrain/hill\.asc: No such file' $T/e"
