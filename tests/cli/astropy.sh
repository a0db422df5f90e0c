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
    # the end of a stream: astropy reads the '# end: N rows' line as a comment
    # and meta.trailer as a key; what it writes back keeps the key but not the
    # line, so it is refused until the key is deleted
    rec cat tests/cli/ground.ecsv > "$T/trailer.ecsv"
    t_true "the test stream ends with its end line" "tail -1 $T/trailer.ecsv | grep -qx '# end: 3 rows'"
    t_ok "astropy reads a stream with its end line: 3 rows, meta.trailer True" $PY -c "
from astropy.table import Table
t = Table.read('$T/trailer.ecsv', format='ascii.ecsv')
assert len(t) == 3 and t.meta['trailer'] is True, (len(t), t.meta)
assert list(t['note']) == ['plain', 'with, comma', 'say \"hi\"'], list(t['note'])
t.write('$T/astropy_key.ecsv', format='ascii.ecsv', delimiter=',', overwrite=True)"
    t_fail "astropy's rewrite with trailer: true but no end line is refused" 1 \
        "astropy_key\\.ecsv:[0-9]+: the stream ends without its '# end: N rows' line" rec check "$T/astropy_key.ecsv"
    if $PY -c 'import pandas' 2>/dev/null; then
        t_ok "pandas reads a stream with its end line (comment='#')" $PY -c "
import pandas
d = pandas.read_csv('$T/trailer.ecsv', comment='#')
assert len(d) == 3 and list(d.columns)[:2] == ['wp', 't_s'], d"
    else
        echo "# pandas is not installed: its check is not run"
    fi
    $PY -c "
from astropy.table import Table
t = Table.read('tests/cli/ground.ecsv', format='ascii.ecsv')
del t.meta['trailer']
t.write('$T/astropy.ecsv', format='ascii.ecsv', delimiter=',', overwrite=True)" 2>"$T/py.err"
    t_ok "rec checks what astropy writes" rec check "$T/astropy.ecsv"
    rec cat --header=none tests/cli/ground.ecsv > "$T/a.csv"
    rec select -w 'wp>=0' --header=none "$T/astropy.ecsv" > "$T/b.csv"
    t_sh "astropy's rows read back to the same numbers" "awk -F, 'NR==FNR {for (i = 1; i <= NF; i++) a[FNR, i] = \$i; next} {for (i = 1; i <= NF; i++) if (a[FNR, i] + 0 != \$i + 0 && a[FNR, i] != \$i) exit 1}' $T/a.csv $T/b.csv"
    t_sh "history and schema survive astropy" "rec info $T/astropy.ecsv | grep -q 'beamtrace 0.1.0: beamtrace -s vertiport.scene'"
fi
