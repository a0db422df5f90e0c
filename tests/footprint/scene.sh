# CLI cases of footprint's scenes: the boxes and polygons beamtrace refuses,
# footprint refuses too, with the same message (both read them through
# lib/shapes); the ones it takes, footprint draws.
printf 'box_m = 0 0 10 10 5\n' > "$T/ok.scene"
awk -f tests/footprint/gen.awk -v field=const -v L0=60 -v nwp=2 -v dt=1 -v nx=3 -v ny=3 > "$T/g.ecsv"
# one bad shape a scene: NAME TEXT
for c in "bowtie:polygon_m = 10  0 0  10 10  10 0  0 10" \
         "fold:polygon_m = 10  0 0  10 0  5 0  5 5" \
         "twice:polygon_m = 10  0 0  10 0  10 10  10 0" \
         "line:polygon_m = 10  0 0  1 1  2 2" \
         "inside-out:box_m = 20 -20 10 10 30" \
         "flat:box_m = 0 0 10 10 0" \
         "low:polygon_m = -1  0 0  10 0  10 10"; do
    name=${c%%:*}
    printf '%s\n' "${c#*:}" > "$T/$name.scene"
    footprint -s "$T/$name.scene" --png "$T/x.png" "$T/g.ecsv" > /dev/null 2> "$T/fp.err"
    fs=$?
    beamtrace -q -s "$T/$name.scene" --dtheta 30 tests/data/sphere.ecsv > /dev/null 2> "$T/bt.err"
    sed 's/^footprint: //' "$T/fp.err" > "$T/fp.msg"
    sed 's/^beamtrace: //' "$T/bt.err" > "$T/bt.msg"
    t_true "$name: footprint refuses it (exit 1)" "test $fs = 1 && grep -q '$name.scene:1: ' '$T/fp.msg'"
    t_same "$name: with beamtrace's message" "$T/bt.msg" "$T/fp.msg"
done
t_ok "a good box is drawn" footprint -s "$T/ok.scene" --png "$T/ok.png" "$T/g.ecsv"
