# quad1's second blade, data/blades/quad1_tw10.blade (total linear twist
# -10 deg, chosen for hover; the seed's blade has -41.5 deg): its hover figure
# of merit by bemt --totals --trim, against the seed's and against its
# neighbours in twist, and its STL lofted by bemt-genblade and read by bemt.
# The NACA 4412 polars of the tests stand in for XFOIL's (the FMs agree with
# XFOIL's cached polars within 0.001).  Sourced by tests/run with tests/lib.sh.
V1=data/vehicles/quad1.vehicle
V2=data/vehicles/quad1_tw10.vehicle
B2=data/blades/quad1_tw10.blade
P=tests/data/naca4412.csv

# quad1's hover C_T: the weight shared by the four rotors, 455 kg g / 4 /
# (rho pi Omega^2 R^4), at the hover waypoint's air (ISA 200 m): 0.004438
trajopt -q --at 15.46 "$V1" -m data/missions/approach.mission > "$T/hov_traj.ecsv"
awk -F, 'BEGIN {OFS = ","} /^#/ {print; next}
    !n++ {for (i = 1; i <= NF; i++) c[$i] = i; print; next}
    {$c["ct"] = 455 * 9.80665 / 4 / ($c["rho_kgpm3"] * 3.141592653589793 * $c["omega_radps"]^2 * $c["R_m"]^4); print}' \
    "$T/hov_traj.ecsv" > "$T/hov.ecsv"
t_true "quad1's hover C_T is 0.004438 (C_T / sigma 0.031)" \
    "rec select -c ct --header=none $T/hov.ecsv | awk '{if (\$1 < 0.004437 || \$1 > 0.004439) bad = 1} END {exit bad || NR != 4}'"

# fm FILE VEHICLE [STREAM]: the hover FM of the first rotor row
fm() {
    bemt -q --polars "$P" --totals --trim "$2" "${3:-$T/hov.ecsv}" |
        rec select -c fm --header=none | head -1 > "$1"
}
fm "$T/fm2" "$V2"
fm "$T/fm1" "$V1"
# bemt finds 0.616 for -10 deg and at most 0.616 for any linear twist of this
# rotor (profile power caps it; the blade table says why): 0.60 leaves the margin
t_true "the new blade's hover FM is above 0.60" "awk '{exit !(\$1 > 0.60 && \$1 < 0.64)}' $T/fm2"
t_true "the seed blade's hover FM is about 0.41" "awk '{exit !(\$1 > 0.38 && \$1 < 0.44)}' $T/fm1"
t_true "the new blade's hover FM beats the seed's by more than 0.15" \
    "test -s $T/fm1 && paste $T/fm2 $T/fm1 | awk '{exit !(\$1 > \$2 + 0.15)}'"
t_true "with trajopt's hover split too (front and rear rotors)" \
    "bemt -q --polars $P --totals --trim $V2 $T/hov_traj.ecsv | rec select -c rotor,fm --header=none | awk -F, '\$2 <= 0.57 {bad = 1} END {exit bad || NR != 4}'"

# -10 deg is the optimum of the linear twist: -5 and -15 deg give less
for s in 0.5 1.5; do
    recawk -v s=$s 'ROW {$c("twist_deg") = sprintf("%.4f", v("twist_deg") * s)} {print}' \
        "$B2" > "$T/tw$s.blade"
    sed "s|^blade_file = .*|blade_file = $T/tw$s.blade|" "$V2" > "$T/tw$s.vehicle"
    fm "$T/fm_tw$s" "$T/tw$s.vehicle"
done
t_true "twists of -5 and -15 deg give a lower hover FM than -10 deg" \
    "test -s $T/fm_tw0.5 && test -s $T/fm_tw1.5 && paste $T/fm2 $T/fm_tw0.5 $T/fm_tw1.5 | awk '{exit !(\$1 > \$2 && \$1 > \$3)}'"

# the STL: lofted from the table as the build does, read by bemt
t_ok "bemt-genblade lofts the new blade" bemt-genblade "$B2" "$T/tw10.stl"
t_same "the build's data/blades/quad1_tw10.stl is that loft" data/blades/quad1_tw10.stl "$T/tw10.stl"
sed "s|^blade_file = .*|blade_file = $T/tw10.stl|" "$V2" > "$T/stl.vehicle"
fm "$T/fm_stl" "$T/stl.vehicle"
sed "s|^blade_file = .*|blade_file = $ROOT/$B2|" "$V2" > "$T/table.vehicle"
fm "$T/fm_tab" "$T/table.vehicle"
t_true "bemt reads the STL: its FM is the table's within 0.3 %" \
    "test -s $T/fm_stl && test -s $T/fm_tab && paste $T/fm_stl $T/fm_tab | awk '{d = \$1 / \$2 - 1; if (d < 0) d = -d; exit !(d < 0.003)}'"
t_true "the vehicle file's twist_deg is the blade's" \
    "grep -qx 'twist_deg = -10' $V2 && grep -q '^1.9200,0.2915,-2.5000,' $B2"

# the approach's upflow (t = 2.5 s, 32.5 m/s, alpha_disk +14.9 deg, trimmed):
# the seed blade's tip pushes down hard, the new blade's only a little
trajopt -q --at 2.5 "$V1" -m data/missions/approach.mission > "$T/a25.ecsv"
# tipload VEHICLE: the steady fx of front_left's outermost station, N/m
tipload() {
    bemt -q --polars "$P" --trim "$1" "$T/a25.ecsv" |
        rec select -c fx_re_Npm -w rotor=front_left -w k=0 -w station=39 --header=none
}
tipload "$V1" > "$T/tip1"
tipload "$V2" > "$T/tip2"
t_true "approach t = 2.5 s: the seed blade's tip load is below -1000 N/m" "awk '{exit !(\$1 < -1000)}' $T/tip1"
t_true "approach t = 2.5 s: the new blade's tip load is above -500 N/m" "awk '{exit !(\$1 > -500)}' $T/tip2"
