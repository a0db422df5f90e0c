#!/bin/sh
# bench/trajopt.sh: the cost of trajopt's solve and how it grows with the mesh.
#
# The seed's approach (quad1, approach.mission) is solved with N = 50, 100,
# 200 and 400 collocation intervals, the mesh held (--refine 0, and a check
# tolerance loose enough for N = 50), pinned to one core, five runs each; the
# median wall time of the whole program (load, solve, forward check, output)
# is printed with Ipopt's iterations, the time per iteration and both ratios
# to N = 100 measured in the same session.  The departure at N = 100 is run
# too, and the approach at N = 100 with a rotor map (--rotor-map: a synthetic
# 16 x 13 x 21 rotormap/1 of the momentum model, tests/trajopt/momentum_map.awk,
# until bemt --map writes the real one; its load and fit are in the time).
# Target: the approach with N = 100 in under 0.5 s, with and without the map.
. bench/lib.sh
V=data/vehicles/quad1.vehicle

run() { # mission N [options]: prints "median_wall_s iterations t_f"
    m=$1 n=$2
    shift 2
    : > "$TMP/t.txt"
    for i in 1 2 3 4 5; do
        s=$(date +%s.%N)
        taskset -c 0 "$BUILD/bin/trajopt" -N "$n" --refine 0 --check-tol 0.05 "$@" "$V" -m "$m" \
            > /dev/null 2> "$TMP/err.txt"
        e=$(date +%s.%N)
        echo "$s $e" | awk '{printf "%.4f\n", $2 - $1}' >> "$TMP/t.txt"
    done
    it=$(sed -n 's/.*after \([0-9]*\) iterations.*/\1/p' "$TMP/err.txt")
    tf=$(sed -n 's/.*t_f = \([0-9.]*\) s.*/\1/p' "$TMP/err.txt")
    echo "$(median < "$TMP/t.txt") $it $tf"
}

echo "trajopt: approach of quad1, Ipopt + MUMPS, one core, median of 5 runs (wall, whole program)"
printf '  %5s %9s %6s %10s %11s %8s %8s\n' N "time s" iter "ms/iter" "t_f s" "x N=100" "iter x"
base=$(run data/missions/approach.mission 100)
for N in 50 100 200 400; do
    if [ "$N" = 100 ]; then r=$base; else r=$(run data/missions/approach.mission "$N"); fi
    echo "$N $r $base" | awk '{printf "  %5d %9.3f %6d %10.2f %11.4f %8.2f %8.2f\n",
        $1, $2, $3, 1000 * $2 / $3, $4, $2 / $5, ($2 / $3) / ($5 / $6)}'
done
d=$(run data/missions/departure.mission 100)
echo "$d" | awk '{printf "  departure N = 100: %.3f s, %d iterations, t_f = %.4f s\n", $1, $2, $3}'
rho=$("$BUILD/bin/trajopt" -q --at 0 "$V" -m data/missions/approach.mission |
      "$BUILD/bin/rec" select -c rho_kgpm3 --header=none | head -1)
awk -f tests/trajopt/momentum_map.awk -v rho="$rho" > "$TMP/map.ecsv"
mp=$(run data/missions/approach.mission 100 --rotor-map "$TMP/map.ecsv")
echo "$mp $base" | awk '{printf "  approach N = 100 with a 16 x 13 x 21 rotor map: %.3f s, %d iterations, t_f = %.4f s (x %.2f)\n", $1, $2, $3, $1 / $4}'
echo "$base" | awk '{ if ($1 < 0.5) print "  target approach N = 100 < 0.5 s: met"; else print "  target approach N = 100 < 0.5 s: NOT met" }'
echo "$mp" | awk '{ if ($1 < 0.5) print "  target approach N = 100 with the map < 0.5 s: met"; else print "  target approach N = 100 with the map < 0.5 s: NOT met" }'
echo "  (x N=100: time over the N = 100 time; iter x: time per iteration over N = 100's)"
