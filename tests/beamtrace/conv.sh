# Converged beams by default (issue 14; beamtrace/spacing.h): in a
# refracting atmosphere the default launch spacing is within 0.5 dB of a
# launch 4 times finer.  An omnidirectional 80 dB at 10 m, 100 Hz source
# 150 m up, receivers 2 m up in free air (as measured in the issue) at 2 km
# and over rigid ground at 1 km; a 0.034 K/m temperature
# inversion and a 0.02 1/s wind shear along +x (downwind +x, upwind -x).
# At 2 deg, the old default, the 2 km receivers read 2.7 to 3 dB low.
# The fine runs use a sphere that is silent away from the receivers'
# directions (beams without sound end at once): the same levels as the
# omnidirectional sphere where it is loud (checked at 2 deg).
# Upwind at 2 km lies 260 m before the lowest ray's turning point (the edge
# of the refractive shadow), where the beams converge only slowly: there the
# default is within 1 dB of 4x finer.
awk 'function tp(u, u0, u1) { if (u <= u0) return 1; if (u >= u1) return 0; return cos((u - u0) / (u1 - u0) * 1.5707963)^2 }
BEGIN {print "lat_deg,lon_deg,spl_dB"; for (la = -90; la <= 90; la += 5) for (lo = 0; lo < 360; lo += 5) {
    d = lo; if (360 - lo < d) d = 360 - lo; if (lo - 180 < d && 180 - lo < d) d = lo > 180 ? lo - 180 : 180 - lo
    a = (la < 0 ? tp(-la, 20, 40) : tp(la, 15, 35)) * tp(d, 5, 20)
    print la "," lo "," (a > 0 ? 80 + 20 * log(a) / log(10) : "-inf")}}' > "$T/cone.csv"
awk 'BEGIN {print "lat_deg,lon_deg,spl_dB"; for (la = -90; la <= 90; la += 5) for (lo = 0; lo < 360; lo += 5) print la "," lo ",80"}' > "$T/omni.csv"
sphere import --radius 10 --frequency 100 --position 0,0,150 "$T/cone.csv" > "$T/cone.ecsv"
sphere import --radius 10 --frequency 100 --position 0,0,150 "$T/omni.csv" > "$T/omni.ecsv"
awk 'BEGIN {print "z_m,T_K,wind_x_mps,wind_y_mps,rh_pct"; for (z = 0; z <= 1000; z += 100) printf "%d,%.4f,0,0,70\n", z, 293.15 + 0.034 * z}' > "$T/inv.csv"
awk 'BEGIN {print "z_m,T_K,wind_x_mps,wind_y_mps,rh_pct"; for (z = 0; z <= 1000; z += 100) printf "%d,293.15,%.4f,0,70\n", z, 0.02 * z}' > "$T/shear.csv"
printf 'ground_z_m = 0\nground_material = rigid\n' > "$T/rigid.scene"
line() { # file, x of the line: receivers at y = -50, 0, 50, 2 m up
    printf 'x_m,y_m,z_m\n%s,-50,2\n%s,0,2\n%s,50,2\n' "$2" "$2" "$2" > "$T/$1"
}
printf 'x_m,y_m,z_m\n2000,-50,2\n2000,0,2\n2000,50,2\n-2000,-50,2\n-2000,0,2\n-2000,50,2\n' > "$T/l2k.csv"
printf 'x_m,y_m,z_m\n1000,-50,2\n1000,0,2\n1000,50,2\n-1000,-50,2\n-1000,0,2\n-1000,50,2\n' > "$T/l1k.csv"
# conv NAME FILE OPTIONS...: the default against --dtheta (its spacing / 4)
# at the receivers of FILE; writes $T/m: max |dL| of the +x receivers, of
# the -x receivers, then default/fine dB of each
conv() {
    _name=$1 _rx=$2; shift 2
    _d=$(beamtrace -v "$@" --receivers "$T/$_rx" "$T/cone.ecsv" 2>&1 >"$T/def.ecsv" \
        | sed -n 's/.*launch spacing \([0-9.]*\) deg (refraction.*/\1/p')
    _f=$(echo "$_d" | awk '{print $1 / 4}')
    # the reference (16 times the beams, 2e7 ray steps) is at the default
    # --max-work: raised
    beamtrace -q --max-work=1e8 "$@" --receivers "$T/$_rx" --dtheta "$_f" "$T/cone.ecsv" > "$T/fine.ecsv"
    rec select -c spl_dB --header=none "$T/def.ecsv" > "$T/a"
    rec select -c spl_dB --header=none "$T/fine.ecsv" | paste -d' ' "$T/a" - \
        | awk '{d = $1 - $2; if (d < 0) d = -d; k = NR <= 3 ? 1 : 2; if (d > m[k]) m[k] = d; s = s sprintf(" %.2f/%.2f", $1, $2)}
               END {printf "%.3f %.3f%s\n", m[1], m[2], s}' > "$T/m"
    echo "# $_name: default $_d deg against $_f deg, max |dL| (+x, -x) and default/fine dB: $(cat "$T/m")"
    echo "$_d" > "$T/d"
}
# conv_ok NAME COLUMN TOL: column 1 (+x) or 2 (-x) of $T/m below TOL
conv_ok() {
    t_true "$1: the default ($(cat "$T/d") deg) within $3 dB of 4x finer at every receiver" \
        "test -s $T/d && awk '{exit !(\$$2 < $3)}' $T/m"
}
conv "inversion, free air, 2 km" l2k.csv -a "$T/inv.csv"
cp "$T/def.ecsv" "$T/def_inv.ecsv"
conv_ok "inversion, free air, 2 km (+x)" 1 0.5
conv_ok "inversion, free air, 2 km (-x)" 2 0.5
# under ASan the same code runs on the first case only (the fine launches
# take minutes there)
case $BUILD in *asan*) ;; *)
conv "wind shear, free air, 2 km" l2k.csv -a "$T/shear.csv"
conv_ok "wind shear, free air, 2 km downwind" 1 0.5
conv_ok "wind shear, free air, 2 km upwind (near the shadow's edge)" 2 1.0
conv "wind shear, rigid ground, 1 km" l1k.csv -s "$T/rigid.scene" -a "$T/shear.csv"
conv_ok "wind shear, rigid ground, 1 km downwind" 1 0.5
conv_ok "wind shear, rigid ground, 1 km upwind" 2 0.5
;; esac
# the old default at 2 km is 2.7 dB low, and the silent sphere is the omnidirectional one there
beamtrace -q -a "$T/inv.csv" --receivers "$T/l2k.csv" --dtheta 2 "$T/omni.ecsv" | rec select -c spl_dB --header=none > "$T/o2"
beamtrace -q -a "$T/inv.csv" --receivers "$T/l2k.csv" --dtheta 2 "$T/cone.ecsv" | rec select -c spl_dB --header=none > "$T/c2"
rec select -c spl_dB --header=none "$T/def_inv.ecsv" > "$T/cd"
t_true "the silent-sided sphere equals the omnidirectional one at the receivers (within 0.1 dB at 2 deg, whose windows reach 4 times as far as the default's)" \
    "paste -d' ' $T/o2 $T/c2 | awk '{d = \$1 - \$2; if (d < 0) d = -d; if (d > 0.1) bad = 1} END {exit bad || NR != 6}'"
t_true "inversion at 2 km: the default reads more than 2 dB above the old 2 deg default" \
    "paste -d' ' $T/cd $T/o2 | awk '{if (\$1 - \$2 < 2) bad = 1} END {exit bad || NR != 6}'"
t_sh "-v says the spacing and why (straight rays in uniform air: 2 deg)" \
    "beamtrace -v --temperature 20 --receivers $T/l1k.csv --dtheta 6 $T/cone.ecsv 2>&1 >/dev/null | grep -q 'launch spacing 6 deg (--dtheta)' && beamtrace -v --temperature 20 --receivers $T/l1k.csv $T/cone.ecsv 2>&1 >/dev/null | grep -q 'launch spacing 2 deg (straight rays'"
OMP_NUM_THREADS=1 beamtrace -q -a "$T/shear.csv" --receivers "$T/l1k.csv" "$T/cone.ecsv" > "$T/t1.ecsv"
OMP_NUM_THREADS=2 beamtrace -q -a "$T/shear.csv" --receivers "$T/l1k.csv" "$T/cone.ecsv" > "$T/t2.ecsv"
t_same "the automatic spacing: 1 and 2 threads byte for byte" "$T/t1.ecsv" "$T/t2.ecsv"
