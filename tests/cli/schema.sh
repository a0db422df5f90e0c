# The schema compiler (tools/schemagen.awk) refuses a bad `range` line with
# the schema file and line named, and compiles the repository's schemas.
t_ok "every schema of the repository compiles" sh -c "awk -f tools/schemagen.awk schemas/*.schema > $T/table.c"
t_true "the table holds the ranges" "grep -q '\"(0, R_m\\]\"' $T/table.c && grep -q '\"{-1, 1}\"' $T/table.c"

head_="schema  t/1
kind    stream
title   test
column  R_m  m  float64 yes no radius
column  c_m  m  float64 yes no chord
column  s    -  int64   yes no spin
column  n    -  string  yes no name"
# bad_range NAME LINE REGEX: a schema of head_ and LINE is refused at line 8
bad_range() {
    printf '%s\n%s\n' "$head_" "$2" > "$T/$1.schema"
    t_fail "schemagen: $1" 1 "$1\\.schema:8: $3" awk -f tools/schemagen.awk "$T/$1.schema"
}
bad_range unknown "range   x_m  [0, 1]" "range for 'x_m', not a field above it"
printf '%s\n%s\n%s\n' "$head_" "range   c_m  (0, R_m]" "range   c_m  (0, 1]" > "$T/twice.schema"
t_fail "schemagen: a second range for a field" 1 "twice\\.schema:9: a second range for 'c_m'" awk -f tools/schemagen.awk "$T/twice.schema"
bad_range string "range   n  [0, 1]" "range for the string field 'n'"
bad_range shape "range   c_m  0, 1" "range must be \\[a, b\\]"
bad_range ref "range   c_m  (0, D_m]" "range refers to 'D_m', not a field of t/1"
bad_range endword "range   c_m  (0, 2*]" "range end"
bad_range factor "range   c_m  (0, x*R_m]" "bad factor 'x'"
bad_range set "range   s  {-1, one}" "set value 'one' is not a number"
bad_range empty "range   s  {}" "an empty set"
bad_range short "range   c_m" "a range line needs a field and an interval"
