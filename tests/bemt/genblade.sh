# bemt-genblade: blade STLs from blade/1 tables; every bad table line named,
# exit 1; usage errors exit 2; deterministic output.  Sourced by tests/run
# with tests/lib.sh.
Q=data/blades/quad1.blade
HEAD='r_m,chord_m,twist_deg,tc,airfoil'
table() { # NAME ROW...: a table in $T/NAME.blade with a good first row
    _f=$T/$1.blade; shift
    { echo "# made by tests/bemt/genblade.sh"; echo "$HEAD"; echo "0.2,0.1,10,0.12,4412"
      for _r in "$@"; do echo "$_r"; done; } > "$_f"
}

t_ok "quad1 generated" bemt-genblade $Q $T/q1.stl
t_ok "quad1 again" bemt-genblade $Q $T/q1b.stl
t_same "the output is deterministic" $T/q1.stl $T/q1b.stl
t_true "binary: 84 + 50 N bytes" "test \$(stat -c %s $T/q1.stl) = \$((84 + 50 * \$(od -An -tu4 -j80 -N4 $T/q1.stl)))"
t_true "the header names the table" "head -c 80 $T/q1.stl | grep -q 'bemt-genblade .*: $Q'"
t_ok "ASCII output" bemt-genblade -a -n 41 $Q $T/q1.ascii.stl
t_true "ASCII: solid ... endsolid" "head -1 $T/q1.ascii.stl | grep -q '^solid bemt-genblade' && tail -1 $T/q1.ascii.stl | grep -q '^endsolid'"

table tc 0.5,0.08,5,0.15,4412
t_fail "tc against the designation" 1 "tc.blade:4: tc 0.15 does not match airfoil '4412' \\(thickness 0.12\\)" bemt-genblade $T/tc.blade $T/out.stl
table foil 0.5,0.08,5,0.12,clarky.dat
t_fail "not a NACA 4-digit airfoil" 1 "foil.blade:4: airfoil: 'clarky.dat' is not a NACA 4-digit airfoil" bemt-genblade $T/foil.blade $T/out.stl
table num 0.5,0.08,five,0.12,4412
t_fail "a bad number" 1 "num.blade:4: column 3 'twist_deg': not a number: 'five'" bemt-genblade $T/num.blade $T/out.stl
table order 0.5,0.08,5,0.12,4412 0.4,0.08,5,0.12,4412
t_fail "radii must increase" 1 "order.blade:5: r_m 0.4: radii must increase" bemt-genblade $T/order.blade $T/out.stl
table chord 0.5,0,5,0.12,4412
t_fail "a zero chord" 1 "chord.blade:4: column 2 'chord_m': outside \(0, 100\]: '0'" bemt-genblade $T/chord.blade $T/out.stl
table one
t_fail "a single row" 1 "one.blade: 1 rows: a blade needs at least 2" bemt-genblade $T/one.blade $T/out.stl
printf 'r_m,chord_m,tc,airfoil\n0.2,0.1,0.12,4412\n' > $T/col.blade
t_fail "a missing column" 1 "col.blade:1: missing required column 'twist_deg'" bemt-genblade $T/col.blade $T/out.stl
t_fail "a missing table" 1 "nosuch.blade: No such file or directory" bemt-genblade $T/nosuch.blade $T/out.stl
t_fail "an unwritable output" 1 "bemt-genblade: /nonexistent/q.stl: No such file or directory" bemt-genblade $Q /nonexistent/q.stl
t_fail "no operands" 2 "need a TABLE and an OUT.stl" bemt-genblade
t_fail "an even point count" 2 "even" bemt-genblade -n 100 $Q $T/out.stl
t_ok "--help" bemt-genblade --help
