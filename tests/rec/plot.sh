# CLI cases of `rec plot`: figures from trajopt's streams and small tables,
# the axis titles and ranges it reports with -v, and its errors (each names
# the file, line or column, and leaves no figure behind).  The pixels of the
# figures are checked by tests/lib/test_recplot.c.  Sourced by tests/run with
# tests/lib.sh.
B=tests/cli/bad
trajopt -q data/vehicles/quad1.vehicle -m data/missions/approach.mission > "$T/wp.ecsv"
trajopt -q --states data/vehicles/quad1.vehicle -m data/missions/approach.mission > "$T/st.ecsv"

# --- figures ---
t_ok "the case study's Fig. 3 from waypoints/1: five panels" rec plot -x t_s -y V_mps -y pitch_deg,alpha_disk_deg -y ct --by rotor -y power_W -y z_m --title Approach -o "$T/fig3.png" "$T/wp.ecsv"
t_true "a .png figure is a PNG file (its 8 signature bytes)" "test $(head -c 8 "$T/fig3.png" | od -An -tx1 | tr -d ' \n') = 89504e470d0a1a0a"
t_sh "the same from states/1 as SVG" "rec plot -x t_s -y V_mps -y pitch_deg -y ct_front,ct_rear -y power_W -y h_m -o $T/fig3.svg $T/st.ecsv && head -1 $T/fig3.svg | grep -q '^<?xml' && grep -q '<svg .*width=\"800pt\" height=\"1000pt\"' $T/fig3.svg"
t_sh "the stream on standard input, options after the command" "trajopt -q data/vehicles/quad1.vehicle -m data/missions/approach.mission | rec plot -o $T/stdin.png -y V_mps -x t_s && test -s $T/stdin.png"
t_sh "a .PNG in capitals is a PNG" "rec plot -x t_s -y V_mps -o $T/caps.PNG $T/wp.ecsv && test -s $T/caps.PNG"
printf 'grid_deg,dtheta_deg,laeq_dBA\n7,0.5,61.2\n7,1,61.0\n7,2,60.1\n5,0.5,61.5\n5,1,61.4\n5,2,60.8\n3,0.5,61.6\n3,1,nan\n3,2,61.3\n' > "$T/sweep.csv"
t_sh "a sweep: a metric against a parameter, a line per value of another" "rec plot -x dtheta_deg -y laeq_dBA --by grid_deg --markers -o $T/sweep.png $T/sweep.csv && test -s $T/sweep.png"

# --- what -v reports: axis titles from the names and units, ranges, lines ---
rec plot -v -x t_s -y V_mps -y pitch_deg,alpha_disk_deg -y ct,omega_radps --by rotor -y rho_kgpm3 -o "$T/v.png" "$T/wp.ecsv" 2> "$T/v.txt"
t_sh "x title: the name without its unit's suffix, and the unit; 0 to 15.5 s on [0, 16]" "grep -qx \"rec: x: 't (s)' on \\[0, 16\\]\" $T/v.txt"
t_sh "y title 'V (m/s)'; 0 to 36 m/s on [0, 40]; the speed, the same for every rotor, is one line" "grep -qx \"rec: panel 1: 'V (m/s)' on \\[0, 40\\], 1 line: V\" $T/v.txt"
t_sh "two columns of one unit: 'pitch, alpha_disk (deg)' and a line each" "grep -qx \"rec: panel 2: 'pitch, alpha_disk (deg)' on \\[-5, 20\\], 2 lines: pitch; alpha_disk\" $T/v.txt"
t_sh "--by rotor splits ct into four lines; omega, the same for every rotor, stays one" "grep -q \"rec: panel 3: 'ct, omega (rad/s)' on .*, 5 lines: ct, rotor=front_left; ct, rotor=front_right; ct, rotor=rear_left; ct, rotor=rear_right; omega\$\" $T/v.txt"
t_sh "a quantity varying by 2e-6 gets ticks 1e-6 apart (six decimals)" "grep -qx \"rec: panel 4: 'rho (kg/m3)' on \\[1.20165, 1.201653\\], 1 line: rho\" $T/v.txt"
rec plot -v -x dtheta_deg -y laeq_dBA --by grid_deg -o "$T/s.png" "$T/sweep.csv" 2> "$T/s.txt"
t_sh "a plain CSV table has no units: the names are the titles" "grep -qx \"rec: x: 'dtheta_deg' on \\[0.4, 2\\]\" $T/s.txt"
t_sh "--by groups in the order they appear" "grep -q \"3 lines: grid_deg=7; grid_deg=5; grid_deg=3\$\" $T/s.txt"
printf '# %%ECSV 1.0\n# ---\n# delimiter: \047,\047\n# datatype:\n# - {name: t_s, unit: s, datatype: float64}\n# - {name: laeq_dBA, unit: dB, datatype: float64}\n# - {name: torque_Nm, unit: N*m, datatype: float64}\n# - {name: rate_ps, unit: 1/s, datatype: float64}\n# - {name: rh_pct, unit: "%%", datatype: float64}\nt_s,laeq_dBA,torque_Nm,rate_ps,rh_pct\n0,60,1,2,50\n1,61,2,3,55\n' > "$T/units.ecsv"
rec plot -v -x t_s -y laeq_dBA -y torque_Nm -y rate_ps -y rh_pct -o "$T/u.png" "$T/units.ecsv" 2> "$T/u.txt"
t_sh "a suffix that does not spell the unit stays: 'laeq_dBA (dB)'" "grep -q \"panel 1: 'laeq_dBA (dB)'\" $T/u.txt"
t_sh "N*m is spelled Nm, 1/s ps, % pct" "grep -q \"panel 2: 'torque (N\\*m)'\" $T/u.txt && grep -q \"panel 3: 'rate (1/s)'\" $T/u.txt && grep -q \"panel 4: 'rh (%)'\" $T/u.txt"
rec plot -v -x t_s -y V_mps -y ct --ylabel speed --xlabel time -o "$T/l.png" "$T/wp.ecsv" 2> "$T/l.txt"
t_sh "--xlabel and --ylabel replace the titles, --ylabel panel by panel" "grep -q \"x: 'time'\" $T/l.txt && grep -q \"panel 1: 'speed'\" $T/l.txt && grep -q \"panel 2: 'ct'\" $T/l.txt"
t_sh "options change the picture: --title" "rec plot -x t_s -y V_mps -o $T/a.png $T/wp.ecsv && rec plot -x t_s -y V_mps --title T -o $T/b.png $T/wp.ecsv && ! cmp -s $T/a.png $T/b.png"
t_sh "the same command draws the same PNG" "rec plot -x t_s -y V_mps -o $T/c.png $T/wp.ecsv && cmp -s $T/a.png $T/c.png"

# --- data errors: exit 1, the file, line or column named, no figure ---
nofig() { # NAME REGEX ARGS...: exit 1, the message, and $T/no.png not written
    _name=$1; _re=$2; shift 2
    rm -f "$T/no.png"
    t_fail "$_name" 1 "$_re" rec plot -o "$T/no.png" "$@"
    t_true "$_name: no figure left" "test ! -e $T/no.png"
}
nofig "unknown -y column" "wp.ecsv: -y: no column 'nope'" -x t_s -y V_mps,nope "$T/wp.ecsv"
nofig "unknown -x column" "wp.ecsv: -x: no column 'time'" -x time -y V_mps "$T/wp.ecsv"
nofig "unknown --by column" "wp.ecsv: --by: no column 'rotors'" -x t_s -y ct --by rotors "$T/wp.ecsv"
nofig "a string column for -y" "wp.ecsv:17: column 'rotor' is string, expected a number \(-y\)" -x t_s -y rotor "$T/wp.ecsv"
nofig "a string column for -x" "wp.ecsv:17: column 'rotor' is string, expected a number \(-x\)" -x rotor -y ct "$T/wp.ecsv"
printf 'a,b\n1,2\n2,fast\n' > "$T/text.csv"
nofig "a word in a numeric column of a table" "text.csv:3: column 2 'b': not a number: 'fast'" -x a -y b "$T/text.csv"
nofig "a bad record after good ones" "bad_number.ecsv:21: column 5 'rx_m': not a number: '-9.5.1'" -x wp -y rx_m $B/bad_number.ecsv
rec select -n 0 "$T/wp.ecsv" > "$T/norows.ecsv"
nofig "a stream without records" "norows.ecsv: no records to plot" -x t_s -y V_mps "$T/norows.ecsv"
nofig "an empty file" "empty.ecsv: empty stream" -x t_s -y V_mps $B/empty.ecsv
printf 'a,b\n1,nan\n2,nan\n' > "$T/nan.csv"
nofig "a panel with no finite value" "nan.csv: -y b: no finite value to plot" -x a -y b "$T/nan.csv"
awk 'BEGIN {print "k,v"; for (i = 0; i < 40; i++) print i "," i}' > "$T/many.csv"
nofig "--by with more than 32 values" "many.csv:34: --by k: more than 32 values \('32' is one more\)" -x v -y v --by k "$T/many.csv"
t_fail "a figure that is not .png or .svg" 1 "fig.pdf: a figure is written as .png or .svg" rec plot -x t_s -y V_mps -o "$T/fig.pdf" "$T/wp.ecsv"
t_true "and no file" "test ! -e $T/fig.pdf"
t_fail "a figure in a missing folder" 1 "nosuch/f.png: No such file or directory" rec plot -x t_s -y V_mps -o "$T/nosuch/f.png" "$T/wp.ecsv"
echo old > "$T/keep.png"
t_fail "a data error" 1 "no column 'nope'" rec plot -x t_s -y nope -o "$T/keep.png" "$T/wp.ecsv"
t_true "leaves an older figure of the name alone" "test \"\$(cat $T/keep.png)\" = old"
t_fail "missing input file" 1 "rec: nosuch.ecsv: No such file or directory" rec plot -x t_s -y V_mps -o "$T/no.png" nosuch.ecsv

# --- usage errors: exit 2 ---
t_fail "no -o" 2 "name the x column with -x, the y columns with -y and the figure with -o" rec plot -x t_s -y V_mps "$T/wp.ecsv"
t_fail "no -x" 2 "name the x column with -x" rec plot -y V_mps -o "$T/no.png" "$T/wp.ecsv"
t_fail "no -y" 2 "name the x column with -x" rec plot -x t_s -o "$T/no.png" "$T/wp.ecsv"
t_fail "an empty name in -y" 2 "-y: 'V_mps,,ct' has an empty column name" rec plot -x t_s -y V_mps,,ct -o "$T/no.png" "$T/wp.ecsv"
for s in 800 800x 'x600' 800x600x2 10x600 800x30000 axb -5x600; do
    t_fail "bad --size $s" 2 "--size: '$s' is not WIDTHxHEIGHT, each 16 to 20000" rec plot -x t_s -y V_mps --size "$s" -o "$T/no.png" "$T/wp.ecsv"
done
t_fail "--size too small for the panels" 2 "--size 800x200 is too small for 3 panels" rec plot -x t_s -y V_mps -y ct -y z_m --size 800x200 -o "$T/no.png" "$T/wp.ecsv"
t_fail "--size too narrow" 2 "--size 100x400 is too small for 1 panel" rec plot -x t_s -y V_mps --size 100x400 -o "$T/no.png" "$T/wp.ecsv"
t_fail "more --ylabel than panels" 2 "2 --ylabel but 1 -y" rec plot -x t_s -y V_mps --ylabel a --ylabel b -o "$T/no.png" "$T/wp.ecsv"
t_fail "more than 16 panels" 2 "at most 16 panels: -y is given once more" rec plot -x t_s $(for i in $(seq 17); do printf -- '-y V_mps '; done) -o "$T/no.png" "$T/wp.ecsv"
t_fail "plot options with another command" 2 "go with plot" rec cat -x t_s "$T/wp.ecsv"
t_fail "select options with plot" 2 "-c, -w and -n go with select" rec plot -c t_s -x t_s -y V_mps -o "$T/no.png" "$T/wp.ecsv"
t_fail "-o needs an argument" 2 "option --output needs an argument" rec plot -x t_s -y V_mps "$T/wp.ecsv" -o
t_true "no usage error left a figure" "test ! -e $T/no.png"
