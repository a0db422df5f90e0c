# The load harmonics bemt writes by default, and what they do to hanson's
# tones on the paper's four cases (A, B: approach at 2.5 and 13 s; C, D:
# departure at 2.5 and 15 s).  Straight above and below a rotor, tone m
# radiates only through load harmonic k = m B, so truncating the loads at
# K = 2 (the old default) leaves false quiet cones; bemt now writes every
# harmonic its azimuth grid resolves, K = azimuths/2 - 1 = 17.
V=data/vehicles/quad1.vehicle
P=tests/data/naca4412.csv
# (rows appended by hand: the stream no longer declares its '# end' line)
trajopt -q --at 2.5,13 "$V" -m data/missions/approach.mission \
    | sed '/^# end: /d; /^#   trailer: true$/d' > "$T/abcd.ecsv"
trajopt -q --at 2.5,15 "$V" -m data/missions/departure.mission \
    | recawk 'ROW {$c("wp") += 2; print}' >> "$T/abcd.ecsv"
t_true "the four cases in one waypoints/1 stream, 16 rotor rows" "rec check -s waypoints/1 $T/abcd.ecsv && test \$(rec select -c wp --header=none $T/abcd.ecsv | wc -l) = 16"
bemt -q --polars "$P" "$V" "$T/abcd.ecsv" > "$T/l36.ecsv"
t_true "by default k = 0..17 at every station of every rotor" \
    "test \"\$(rec select -c k --header=none $T/l36.ecsv | sort -un | tr '\n' ' ')\" = '0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 ' && test \$(rec select -c k --header=none $T/l36.ecsv | wc -l) = \$((16 * 40 * 18))"
hanson -H 1-3 "$T/l36.ecsv" > "$T/h36.ecsv"
bemt -q --polars "$P" -K 17 "$V" "$T/abcd.ecsv" | hanson -H 1-3 > "$T/h17.ecsv"
t_sh "the defaults give hanson's sphere of a K = 17 run (within 0.5 dB at every direction: equal)" \
    "paste -d, \$(rec select -c spl_dB --header=none $T/h36.ecsv > $T/a; echo $T/a) \$(rec select -c spl_dB --header=none $T/h17.ecsv > $T/b; echo $T/b) | awk -F, '{d = \$1 - \$2; if (d * d > 0.25) bad = 1} END {exit bad || NR != 4 * 3 * 2664}'"
bemt -q --polars "$P" -K 2 "$V" "$T/abcd.ecsv" | hanson -H 1 > "$T/h2.ecsv"
rec select -c wp,spl_dB -w m=1 --header=none "$T/h36.ecsv" > "$T/m1.csv"
rec select -c spl_dB --header=none "$T/h2.ecsv" > "$T/k2.csv"
# (measured: 19.0, 5.0, 12.6 and 3.6 dB, near the rotors' axes, lat 65-80)
t_true "K = 2 misses the BPF by more than 3 dB near the axes in each of the four cases" \
    "paste -d, $T/m1.csv $T/k2.csv | awk -F, '{d = \$2 - \$3; if (d < 0) d = -d; if (d > mx[\$1]) mx[\$1] = d} END {for (w = 0; w < 4; w++) if (!(mx[w] > 3)) bad = 1; exit bad}'"
# Convergence in the azimuths: 72 of them (K = 32) against the default 36.
# The BPF is converged everywhere (measured 0.038 dB at worst), harmonic 2
# within 0.63 dB; harmonic 3 moves by up to 2.4 dB, 40 dB and more below the
# BPF (bemt's load harmonics decay only as about k^-2 beyond k = 6: their
# tones above m = 2 depend on the azimuth grid, see bemt(1)).
bemt -q --polars "$P" --azimuths 72 "$V" "$T/abcd.ecsv" | hanson -H 1-2 > "$T/h72.ecsv"
rec select -c wp,m,spl_dB --header=none "$T/h36.ecsv" | awk -F, '$2 <= 2' > "$T/h36.csv"
rec select -c spl_dB --header=none "$T/h72.ecsv" > "$T/h72.csv"
t_true "36 against 72 azimuths: the BPF within 0.1 dB and harmonic 2 within 1 dB at every direction of the four cases" \
    "paste -d, $T/h36.csv $T/h72.csv | awk -F, '{d = \$3 - \$4; if (d < 0) d = -d; if (d > (\$2 == 1 ? 0.1 : 1)) bad = 1} END {exit bad || NR != 4 * 2 * 2664}'"
