# Uniform wind along x at M = 0.3, free field (docs/physics.md §5.9): the
# convected Green's function |G| = 1 / (4 pi R_M), R_M = sqrt(x^2 + beta^2
# (y^2 + z^2)), is homogeneous of degree -1 along every ray from the source,
# so the level falls by 20 lg 2 from 200 m to 400 m in every direction, up,
# down and across the wind, as in still air; and the sphere, which holds the
# levels of the frame moving with the source, is carried out unchanged: the
# levels in wind equal those in still air (within 0.05 dB: the paths through
# the air, and so the absorption, differ by +-M).  Omnidirectional 80 dB at
# 10 m, 100 Hz, source at 500 m.
awk 'BEGIN {print "lat_deg,lon_deg,spl_dB"; for (la = -90; la <= 90; la += 5) for (lo = 0; lo < 360; lo += 5) print la "," lo ",80"}' > "$T/omni.csv"
sphere import --radius 10 --frequency 100 --position 0,0,500 "$T/omni.csv" > "$T/omni.ecsv"
for M in 0 0.3; do
    W=$(echo "$M" | awk '{printf "%.4f", $1 * 343.2}')
    printf 'z_m,T_K,wind_x_mps,wind_y_mps,rh_pct\n0,293.15,%s,0,70\n1000,293.15,%s,0,70\n' "$W" "$W" > "$T/p$M.csv"
done
printf 'x_m,y_m,z_m\n200,0,500\n-200,0,500\n0,200,500\n120,-160,500\n0,0,300\n400,0,500\n-400,0,500\n0,400,500\n240,-320,500\n0,0,100\n' > "$T/rx.csv"
beamtrace -q -a "$T/p0.csv" --receivers "$T/rx.csv" --dtheta 1 "$T/omni.ecsv" > "$T/still.ecsv"
beamtrace -q -a "$T/p0.3.csv" --receivers "$T/rx.csv" --dtheta 1 "$T/omni.ecsv" > "$T/wind.ecsv"
rec select -c spl_dB --header=none "$T/still.ecsv" > "$T/s"
rec select -c spl_dB --header=none "$T/wind.ecsv" > "$T/w"
t_true "M = 0.3 wind: each receiver within 0.05 dB of still air (downwind, upwind, across, below)" \
    "paste -d, $T/s $T/w | awk -F, '{d = \$1 - \$2; if (d < 0) d = -d; if (d > 0.05) bad = 1; n++} END {exit bad || n != 10}'"
t_true "M = 0.3 wind: 200 m -> 400 m falls as in still air within 0.02 dB (6.02 dB and absorption, the beams within 0.1 dB), in all five directions" \
    "paste -d, $T/s $T/w | awk -F, '{s[NR] = \$1; w[NR] = \$2} END {for (i = 1; i <= 5; i++) {d = (w[i] - w[i + 5]) - (s[i] - s[i + 5]); if (d < 0) d = -d; if (d > 0.02 || s[i] - s[i + 5] < 5.92 || s[i] - s[i + 5] > 6.12) bad = 1}; exit bad}'"
