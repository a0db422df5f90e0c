# CLI cases of a full disk (issue 15): a stage whose output cannot be written
# exits 1 with a message naming it, and leaves no truncated file under the
# name it was given; a file already there is left as it was (lib/afile: a
# temporary beside it, renamed when whole).  The full disk is /dev/full
# (ENOSPC) for standard output and for a named file that links to it
# (written in place), a file size limit (ulimit -f, EFBIG on the temporary
# that would be renamed) and, where a tmpfs can be mounted (unshare -m as
# root), a small tmpfs filled up.
V=data/vehicles/quad1.vehicle
A=data/missions/approach.mission
P=tests/data/naca4412.csv
G=tests/data/fp_ground.ecsv
Q=data/blades/quad1.blade
trajopt -q --at 2.5 "$V" -m "$A" > "$T/wp.ecsv"
bemt -q --polars "$P" "$V" "$T/wp.ecsv" > "$T/loads.ecsv"
hanson -q -H 1 --grid 15 "$T/loads.ecsv" > "$T/sph.ecsv"

# standard output on a full disk
full_stdout() { # NAME CMD...: CMD > /dev/full exits 1 with the write error
    _n=$1; shift
    "$@" > /dev/full 2> "$T/stdout.err"
    _s=$?
    if [ $_s = 1 ] && grep -q 'write error: No space left on device' "$T/stdout.err"; then
        echo "ok - $_n > /dev/full: exit 1, 'No space left on device'"
    else
        echo "not ok - $_n > /dev/full: exit $_s: $(head -2 "$T/stdout.err")"
    fi
}
full_stdout trajopt trajopt -q --at 2.5 "$V" -m "$A"
full_stdout bemt bemt -q --polars "$P" "$V" "$T/wp.ecsv"
full_stdout hanson hanson -q -H 1 --grid 15 "$T/loads.ecsv"
full_stdout "sphere stats" sphere stats "$T/sph.ecsv"
full_stdout beamtrace beamtrace --receivers tests/data/scene_points.csv "$T/sph.ecsv"
full_stdout footprint footprint "$G"
full_stdout "rec cat" rec cat "$G"

# The named outputs: a writer is "OPTION-ending CMD..." with @ for the file.
writers() {
    cat <<EOF
.ecsv footprint --table @ $G
.png footprint --png @ $G
.svg footprint --svg @ $G
.asc footprint --asc @ $G
.json footprint --geojson @ --contours 20,30,40,50,60,70,80 $G
.png sphere png -o @ $T/sph.ecsv
.svg rec plot -x t_s -y V_mps -o @ $T/wp.ecsv
.stl bemt-genblade $Q @
EOF
}
run_writer() { # FILE ARGS... (@ replaced by FILE), under the shell's limits
    _f=$1; shift
    _args=
    for _a in "$@"; do [ "$_a" = @ ] && _a=$_f; _args="$_args $_a"; done
    # shellcheck disable=SC2086
    $_args
}

# a named file that links to /dev/full: written in place, the error reported,
# the link kept (and /dev/full not replaced)
# the name of a case: the command with FILE for @ and without $T
name() { echo "$1" | sed "s|@|FILE|; s|$T/||g"; }

writers | while read -r ext cmd; do
    n=$(name "$cmd")
    rm -f "$T/full$ext"
    ln -s /dev/full "$T/full$ext"
    # shellcheck disable=SC2086
    run_writer "$T/full$ext" $cmd > "$T/link.out" 2> "$T/link.err"
    s=$?
    if [ $s = 1 ] && grep -q "full$ext: write error: No space left on device" "$T/link.err" &&
        [ -L "$T/full$ext" ] && [ -c /dev/full ]; then
        echo "ok - $n, the file a link to /dev/full: exit 1, the message, the link kept"
    else
        echo "not ok - $n, the file a link to /dev/full: exit $s: $(head -2 "$T/link.err")"
    fi
done

# a disk that fills while the file is written (a size limit of 1 kB): exit
# 1, the old file as it was, no temporary left beside it, and a new file
# never created
mkdir -p "$T/lim"
writers | while read -r ext cmd; do
    n=$(name "$cmd")
    rm -f "$T/lim"/* "$T/lim"/.[!.]*
    echo "the old file" > "$T/lim/out$ext"
    # shellcheck disable=SC2086
    (trap '' XFSZ; ulimit -f 2; run_writer "$T/lim/out$ext" $cmd) > "$T/lim.out" 2> "$T/lim.err"
    s=$?
    left=$(ls -A "$T/lim" | tr '\n' ' ')
    if [ $s = 1 ] && grep -q "out$ext: write error: File too large" "$T/lim.err" &&
        [ "$(cat "$T/lim/out$ext")" = "the old file" ] && [ "$left" = "out$ext " ]; then
        echo "ok - $n on a disk that fills: exit 1, the message, the old file as it was"
    else
        echo "not ok - $n on a disk that fills: exit $s, files: $left: $(head -2 "$T/lim.err")"
    fi
    rm -f "$T/lim/out$ext"
    # shellcheck disable=SC2086
    (trap '' XFSZ; ulimit -f 2; run_writer "$T/lim/new$ext" $cmd) > "$T/lim.out" 2> "$T/lim.err"
    s=$?
    left=$(ls -A "$T/lim" | tr '\n' ' ')
    if [ $s = 1 ] && [ -z "$left" ]; then
        echo "ok - $n on a disk that fills: no new file"
    else
        echo "not ok - $n on a disk that fills, a new file: exit $s, files: $left"
    fi
done
# the same writers succeed without the limit (the limit was what failed)
writers | while read -r ext cmd; do
    n=$(name "$cmd")
    # shellcheck disable=SC2086
    if run_writer "$T/lim/ok$ext" $cmd > /dev/null 2> "$T/ok.err" && [ -s "$T/lim/ok$ext" ] &&
        [ "$(ls -A "$T/lim" | grep -c '^\.')" = 0 ]; then
        echo "ok - $n writes the file, no temporary left"
    else
        echo "not ok - $n writes the file: $(head -2 "$T/ok.err")"
    fi
done

# a real full disk: a 64 kB tmpfs, filled up, in a mount namespace of its own
mkdir -p "$T/mnt"
if unshare -m sh -c "mount -t tmpfs -o size=64k tmpfs '$T/mnt'" 2> /dev/null; then
    t_sh "a full tmpfs: footprint --table, --png and bemt-genblade exit 1, the old files as they were, no temporary" "
        unshare -m sh -c '
            mount -t tmpfs -o size=64k tmpfs $T/mnt || exit 9
            for f in t.ecsv f.png b.stl; do echo old > $T/mnt/\$f; done
            dd if=/dev/zero of=$T/mnt/fill bs=1k count=1000 2> /dev/null
            footprint --table $T/mnt/t.ecsv $G 2> $T/tmpfs1.err; a=\$?
            footprint --png $T/mnt/f.png $G 2> $T/tmpfs2.err; b=\$?
            bemt-genblade $Q $T/mnt/b.stl 2> $T/tmpfs3.err; c=\$?
            test \$a = 1 && test \$b = 1 && test \$c = 1 || exit 1
            grep -q \"t.ecsv: .*No space left on device\" $T/tmpfs1.err || exit 2
            grep -q \"f.png: .*No space left on device\" $T/tmpfs2.err || exit 3
            grep -q \"b.stl: .*No space left on device\" $T/tmpfs3.err || exit 4
            for f in t.ecsv f.png b.stl; do test \"\$(cat $T/mnt/\$f)\" = old || exit 5; done
            test \"\$(ls -A $T/mnt | tr \"\\n\" \" \")\" = \"b.stl f.png fill t.ecsv \" || exit 6'"
else
    echo "ok - a full tmpfs (skipped: no tmpfs can be mounted here)"
fi
