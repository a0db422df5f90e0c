# Interoperability: astropy's ECSV reader (an independent implementation of
# the format) reads every stream we write with the same columns, units,
# schema, history and values; what astropy writes (delimiter=',') we read.
PY=/usr/bin/python3
if ! $PY -c 'import astropy' 2>/dev/null; then
    echo "not ok - astropy is not installed (tools/deps.sh installs python3-astropy)"
else
    for f in tests/data/*.ecsv tests/cli/ground.ecsv; do
        rec cat --header=none "$f" > "$T/rows.csv"
        rec info "$f" | awk '/^columns:/ {c = 1; next} c {print $1 "," ($2 == "-" ? "" : $2)}' > "$T/cols.txt"
        t_ok "astropy reads $f like rec does" $PY - "$f" "$T/rows.csv" "$T/cols.txt" <<'PYEOF'
import csv, math, sys
from astropy.table import Table
t = Table.read(sys.argv[1], format='ascii.ecsv')
cols = [l.rstrip('\n').split(',') for l in open(sys.argv[3])]
assert t.colnames == [c[0] for c in cols], (t.colnames, cols)
for name, unit in cols:
    got = '' if t[name].unit is None else str(t[name].unit)
    assert got.replace(' ', '') == unit.replace(' ', ''), (name, got, unit)
rows = list(csv.reader(open(sys.argv[2])))
assert len(rows) == len(t), (len(rows), len(t))
for row, trow in zip(rows, t):
    for text, v in zip(row, trow):
        if isinstance(v, str):
            assert v == text, (v, text)
        else:
            x = float(text)
            assert (math.isnan(x) and math.isnan(v)) or float(v) == x, (v, text)
assert 'schema' in t.meta and 'history' in t.meta
PYEOF
    done
    $PY -c "
from astropy.table import Table
t = Table.read('tests/cli/ground.ecsv', format='ascii.ecsv')
t.write('$T/astropy.ecsv', format='ascii.ecsv', delimiter=',', overwrite=True)" 2>"$T/py.err"
    t_ok "rec checks what astropy writes" rec check "$T/astropy.ecsv"
    rec cat --header=none tests/cli/ground.ecsv > "$T/a.csv"
    rec select -w 'wp>=0' --header=none "$T/astropy.ecsv" > "$T/b.csv"
    t_sh "astropy's rows read back to the same numbers" "awk -F, 'NR==FNR {for (i = 1; i <= NF; i++) a[FNR, i] = \$i; next} {for (i = 1; i <= NF; i++) if (a[FNR, i] + 0 != \$i + 0 && a[FNR, i] != \$i) exit 1}' $T/a.csv $T/b.csv"
    t_sh "history and schema survive astropy" "rec info $T/astropy.ecsv | grep -q 'beamtrace 0.1.0: beamtrace -s vertiport.scene'"
fi
