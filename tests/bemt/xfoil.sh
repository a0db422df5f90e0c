# CLI cases of bemt's XFOIL policy, with fake XFOIL programs (shell scripts
# given with --xfoil) that sleep, loop, crash or fail at one Reynolds
# number: a polar that cannot be computed is exit 1 naming the airfoil and
# Re, within seconds; --allow-substitute takes the neighbours' (a warning,
# exit 0); a run that fails once is retried and gives the clean polar.
# Each run has its own cache in $T; the CPU limit is 0.1 s (the wall-clock
# backstop 2 s) so that every case ends within a few seconds.
V=data/vehicles/quad1.vehicle
trajopt -q --at 0,15.46 "$V" -m data/missions/approach.mission > "$T/wp.ecsv"

# fake NAME MODE RE_LO RE_HI: $T/xfoil-NAME, an XFOIL that reads the script on
# standard input and writes the polar file p.pol of a linear-lift section
# (CL = 0.4 + 0.1 alpha), except for a Reynolds number in [RE_LO, RE_HI],
# where it does MODE: sleep, loop (burn CPU), crash
# (SIGSEGV), fail (exit 1), or once (fail the first run at that Re, then
# write the polar).
fake() {
    cat > "$T/xfoil-$1" <<EOF
#!/bin/sh
re=\$(awk '\$1 == "VISC" {print \$2}')
bad=\$(awk -v re="\$re" 'BEGIN {print (re >= $3 && re <= $4) ? 1 : 0}')
if [ "\$bad" = 1 ]; then
    echo " fake XFOIL: $2 at Re \$re"
    case $2 in
    sleep) exec sleep 600 ;;
    loop) while :; do :; done ;;
    crash) kill -SEGV \$\$ ;;
    fail) exit 1 ;;
    once) if mkdir "$T/once.\$re" 2> /dev/null; then exit 1; fi ;;
    esac
fi
awk -v re="\$re" 'BEGIN {
    print " XFOIL         Version 6.99 (fake)"
    print "   alpha    CL        CD       CDp       CM"
    print "  ------ -------- --------- --------- --------"
    cd0 = 0.006 * (1e6 / re) ^ 0.2
    for (a = -16; a <= 16; a += 1)
        printf "  %6.3f %8.4f %9.5f %9.5f %8.4f\n", a, 0.4 + 0.1 * a, cd0 + 2e-4 * a * a, cd0 / 2, -0.1
}' > p.pol
EOF
    chmod +x "$T/xfoil-$1"
}
# quad1's section runs at Re 1e5 .. 5.6e6 (8 polars); the one at 316228 misbehaves
for m in sleep loop crash fail once; do fake $m $m 3e5 3.5e5; done
fake loopall loop 0 1e99
fake good fail 1 0

now() { date +%s.%N; }
within() { # NAME START SECONDS: the time since START is below SECONDS
    t_true "$1 (within $3 s)" "awk -v t0=$2 -v t1=$(now) 'BEGIN {exit !(t1 - t0 < $3)}'"
}
X="--xfoil-timeout 0.1 -j 8"

bemt -q --totals $X --cache "$T/c-good" --xfoil "$T/xfoil-good" "$V" "$T/wp.ecsv" > "$T/good.ecsv" 2> "$T/good.err"
t_ok "the fake XFOIL's polars give a totals/1 stream" rec check -s totals/1 "$T/good.ecsv"
t_true "eight polars cached" "test \$(ls $T/c-good | wc -l) = 8"

t0=$(now)
t_fail "a fake XFOIL that sleeps at one Re: exit 1 naming the airfoil and Re, the wall-clock backstop" 1 \
    "xfoil: section .* at Re 316228, Mach 0: timed out: no end after 2 s of wall-clock time.*twice" \
    bemt --totals $X --cache "$T/c-sleep" --xfoil "$T/xfoil-sleep" "$V" "$T/wp.ecsv"
within "the sleeping XFOIL is killed" "$t0" 8
t_true "the error counts the polars and names --allow-substitute" \
    "grep -q 'XFOIL could not compute 1 of 8 polars (each retried once); --allow-substitute' $_err"
t_true "the failed polar is not cached, the other seven are" "test \$(ls $T/c-sleep | wc -l) = 7"
t_true "no process of the sleeping XFOIL is left" "! pgrep -fx 'sleep 600' > /dev/null"

t0=$(now)
t_fail "a fake XFOIL that loops at one Re: exit 1, its CPU time counted" 1 \
    "xfoil: section .* at Re 316228, Mach 0: timed out: 0.1 s of CPU time used.*twice" \
    bemt --totals $X --cache "$T/c-loop" --xfoil "$T/xfoil-loop" "$V" "$T/wp.ecsv"
within "the looping XFOIL is killed" "$t0" 5

t0=$(now)
t_fail "a fake XFOIL that crashes at one Re: exit 1 naming the signal" 1 \
    "xfoil: section .* at Re 316228, Mach 0: killed by signal 11" \
    bemt --totals $X --cache "$T/c-crash" --xfoil "$T/xfoil-crash" "$V" "$T/wp.ecsv"
within "the crash is reported at once" "$t0" 5

t_fail "a fake XFOIL that fails at one Re: exit 1 with its exit status and log" 1 \
    "xfoil: section .* at Re 316228, Mach 0: exit status 1 \\(log: fake XFOIL: fail at Re 316227.766" \
    bemt --totals $X --cache "$T/c-fail" --xfoil "$T/xfoil-fail" "$V" "$T/wp.ecsv"

t0=$(now)
t_fail "a fake XFOIL that loops at every Re: exit 1, all eight named" 1 \
    "XFOIL could not compute 8 of 8 polars" \
    bemt --totals $X --cache "$T/c-loopall" --xfoil "$T/xfoil-loopall" "$V" "$T/wp.ecsv"
t_true "... one line for each" "test \$(grep -c 'timed out: 0.1 s of CPU time used' $_err) = 8"
within "eight looping XFOILs, twice each, on any number of cores" "$t0" 10
t_fail "... and --allow-substitute cannot help: no polar at all" 1 \
    "XFOIL: no polar for any airfoil of the blade" \
    bemt --totals --allow-substitute $X --cache "$T/c-loopall" --xfoil "$T/xfoil-loopall" "$V" "$T/wp.ecsv"

for m in sleep loop crash fail; do
    t0=$(now)
    bemt --totals --allow-substitute $X --cache "$T/c-sub-$m" --xfoil "$T/xfoil-$m" "$V" "$T/wp.ecsv" > "$T/sub-$m.ecsv" 2> "$T/sub-$m.err"
    t_true "--allow-substitute, XFOIL that does '$m' at one Re: exit 0, a totals/1 stream" \
        "rec check -s totals/1 $T/sub-$m.ecsv"
    t_true "--allow-substitute, '$m': the substitution warned" \
        "grep -q 'XFOIL failed for 1 of 8 polars, each retried once .-v names them.; --allow-substitute: those Reynolds numbers take their neighbours' $T/sub-$m.err"
    within "--allow-substitute, '$m'" "$t0" 8
done

# a run that fails only the first time: retried, and the polar is the clean one
bemt -v --totals $X --cache "$T/c-once" --xfoil "$T/xfoil-once" "$V" "$T/wp.ecsv" > "$T/once.ecsv" 2> "$T/once.err"
t_true "a run that fails once: exit 0" "rec check -s totals/1 $T/once.ecsv"
t_true "... the same totals as a clean run" \
    "grep -v xfoil- $T/once.ecsv > $T/once.cmp && grep -v xfoil- $T/good.ecsv | cmp -s - $T/once.cmp"
t_true "... the same eight cached polars as a clean run" \
    "cd $T/c-once && for f in *; do cmp -s \$f ../c-good/\$f || exit 1; done && test \$(ls | wc -l) = 8"
t_true "... -v names the retried run and counts the retries" \
    "grep -q 'at Re 316228, Mach 0: exit status 1 .*; the retry with relaxed settings succeeded' $T/once.err && grep -q 'XFOIL: 1 of 8 runs failed and were retried with relaxed settings, 1 of those succeeded' $T/once.err && grep -q 'XFOIL ran 9 times for 8 polars' $T/once.err"
bemt -q --totals $X --cache "$T/c-once" --xfoil /nonexistent/xfoil "$V" "$T/wp.ecsv" > "$T/once2.ecsv" 2> "$T/once2.err"
t_true "... and the next run takes all eight from the cache" "rec check -s totals/1 $T/once2.ecsv"

t_fail "--xfoil-timeout must be positive" 2 "xfoil-timeout" bemt --xfoil-timeout 0 "$V" "$T/wp.ecsv"
