# One consistent chain by default: what a user who types the README gets.
# The README's first pipeline, run as written up to bemt, gives loads whose
# thrust is trajopt's; so does bemt's default in both manoeuvres, with the
# XFOIL polars the pipeline uses.
awk '/^```/ {n++; next} n == 1' README.md > "$T/pipeline"
t_true "the README's first block is the pipeline trajopt | bemt | hanson | beamtrace | footprint" \
    "grep -q '^trajopt ' $T/pipeline && grep -q '| bemt ' $T/pipeline && grep -q '| footprint ' $T/pipeline"
# its lines up to bemt's, the last continuation dropped
awk '{print} /\| bemt / {exit}' "$T/pipeline" | sed '$ s/ *\\$//' > "$T/first"
sh "$T/first" > "$T/loads.ecsv" 2> "$T/first.err"
t_ok "the README's trajopt | bemt runs as written and writes loads/1" rec check -s loads/1 "$T/loads.ecsv"
# thrust of a rotor row: B sum over stations of fx(k = 0) dr, against ct rho pi Omega^2 R^4
rec select -c wp,rotor,dr_m,fx_re_Npm,blades,ct,rho_kgpm3,omega_radps,R_m -w k=0 --header=none "$T/loads.ecsv" |
    awk -F, '{k = $1 "," $2; T[k] += $5 * $3 * $4; want[k] = $6 * $7 * 3.14159265358979 * $8 * $8 * $9 ^ 4}
        END {for (k in T) {d = T[k] / want[k] - 1; if (d < 0) d = -d; if (d > worst) worst = d; n++}
             printf "%d %.6g\n", n, worst}' > "$T/worst"
echo "# the README's pipeline: rotor rows, worst relative thrust error: $(cat "$T/worst")"
t_true "the README's pipeline: every waypoint's and rotor's thrust is trajopt's within 1 % (trimmed, not 2.2 times it)" \
    "awk '{exit !(\$1 == 128 && \$2 <= 0.01)}' $T/worst"
for man in approach departure; do
    trajopt -q data/vehicles/quad1.vehicle -m data/missions/$man.mission > "$T/$man.ecsv"
    bemt -q --totals data/vehicles/quad1.vehicle "$T/$man.ecsv" > "$T/$man.tot"
    t_true "$man: bemt's default thrust equals trajopt's within 1 % at every waypoint and rotor" \
        "rec select -c ct,ct_bemt --header=none $T/$man.tot | awk -F, '{d = \$2 / \$1 - 1; if (d < 0) d = -d; if (d > 0.01) bad = 1; n++} END {exit bad || n < 100}'"
done
