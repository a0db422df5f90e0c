# bench/lib.sh: what the benchmark scripts share (sourced).
set -eu
BUILD=${BUILD:-build}
TMP=${BENCH_TMP:-${TMPDIR:-/tmp}}/vtolnoise-bench
mkdir -p "$TMP"
# median of the numbers on stdin
median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
# wall seconds of one run of a command, its output discarded
seconds() {
    s=$(date +%s.%N); "$@" > /dev/null 2>&1; e=$(date +%s.%N)
    echo "$s $e" | awk '{printf "%.4f\n", $2 - $1}'
}
