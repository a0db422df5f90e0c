# tests/lib.sh: helpers for the shell test cases (sourced by tests/run).
#
# Every helper prints "ok - NAME" or "not ok - NAME: detail".  Commands run
# from the repository root with $BUILD/bin first on PATH; $T is a scratch
# directory of the case file.

# tests/bin (recawk, setcol: streams edited by column name) comes first on PATH.
PATH=$ROOT/tests/bin:$PATH
export PATH

_out=$T/.out
_err=$T/.err

_report() { # ok? name detail
    if [ "$1" = 0 ]; then
        echo "ok - $2"
    else
        echo "not ok - $2: $3"
        if [ -s "$_err" ]; then sed 's/^/    stderr: /' "$_err" | head -5; fi
    fi
}

# t_ok NAME CMD...: CMD exits 0.
t_ok() {
    _n=$1; shift
    "$@" >"$_out" 2>"$_err"
    _s=$?
    [ $_s = 0 ]; _report $? "$_n" "exit $_s"
}

# t_sh NAME 'shell text': the shell text exits 0.
t_sh() {
    _n=$1; shift
    sh -c "$1" >"$_out" 2>"$_err"
    _s=$?
    [ $_s = 0 ]; _report $? "$_n" "exit $_s"
}

# t_fail NAME STATUS REGEX CMD...: CMD exits STATUS, stdout holds no header,
# no records and no trailer (a stage that fails before its first row writes
# nothing), and stderr matches the extended regular expression REGEX, within
# 10 s (T_FAIL_TIMEOUT; the sanitizer build allows more).
t_fail() {
    _n=$1; _want=$2; _re=$3; shift 3
    timeout "${T_FAIL_TIMEOUT:-10}" "$@" >"$_out" 2>"$_err"
    _s=$?
    if [ $_s = 124 ]; then
        _report 1 "$_n" "still running after ${T_FAIL_TIMEOUT:-10} s: a bad input must fail fast"
    elif [ $_s != "$_want" ]; then
        _report 1 "$_n" "exit $_s, expected $_want"
    elif ! grep -Eq -- "$_re" "$_err"; then
        _report 1 "$_n" "stderr does not match /$_re/"
    elif [ "$(grep -cv '^#' "$_out")" -gt 0 ] || grep -q '^# end: ' "$_out"; then
        _report 1 "$_n" "stdout holds a header, records or a trailer: $(grep -v '^#' "$_out" | head -c 200)"
    else
        _report 0 "$_n"
    fi
}

# t_same NAME FILE1 FILE2: the files are byte-identical.
t_same() {
    if cmp -s "$2" "$3"; then _report 0 "$1"; else
        _report 1 "$1" "$2 and $3 differ: $(diff "$2" "$3" | head -3 | tr '\n' ' ')"
    fi
}

# t_out NAME WANTFILE CMD...: CMD exits 0 and its stdout equals WANTFILE.
t_out() {
    _n=$1; _want=$2; shift 2
    "$@" >"$_out" 2>"$_err"
    _s=$?
    if [ $_s != 0 ]; then _report 1 "$_n" "exit $_s"
    elif cmp -s "$_out" "$_want"; then _report 0 "$_n"
    else _report 1 "$_n" "output differs from $_want: $(diff "$_out" "$_want" | head -4 | tr '\n' ' ')"
    fi
}

# t_true NAME 'condition text' : the shell condition holds.
t_true() {
    if sh -c "$2" >/dev/null 2>&1; then _report 0 "$1"; else _report 1 "$1" "false: $2"; fi
}
