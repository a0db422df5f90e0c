# The tree's form, checked like its behaviour: every C file as .clang-format
# lays it out (format the tree with `make format`), and no function of the
# programs and lib/ longer than 80 lines but the exceptions named, each with
# its reason, in tools/long-functions.txt.
SRC_DIRS="lib rec trajopt bemt hanson bpm sphere beamtrace footprint bench tests"
find $SRC_DIRS -name '*.[ch]' | sort > "$T/files"
: > "$T/unformatted"
while read -r f; do
    clang-format --dry-run -Werror "$f" > /dev/null 2>&1 || echo "$f" >> "$T/unformatted"
done < "$T/files"
t_true "every C file is as .clang-format lays it out ($(wc -l < "$T/files") files; unformatted: $(head -5 "$T/unformatted" | tr '\n' ' '))" \
    "test -s $T/files && ! test -s $T/unformatted"
grep -v '^tests/' "$T/files" | grep '\.c$' | xargs awk -v lim=80 -f tools/funclen.awk |
    awk '{sub(/:[0-9]+:$/, "", $1); print $1, $2}' | sort > "$T/long"
grep -v '^#' tools/long-functions.txt | awk 'NF {print $1, $2}' | sort > "$T/allowed"
t_true "no function over 80 lines but those tools/long-functions.txt names (over: $(comm -23 "$T/long" "$T/allowed" | tr '\n' ' '))" \
    "test -z \"\$(comm -23 $T/long $T/allowed)\""
t_true "... and each one named there is still long (stale: $(comm -13 "$T/long" "$T/allowed" | tr '\n' ' '))" \
    "test -z \"\$(comm -13 $T/long $T/allowed)\""
t_true "each exception has its reason" "awk '!/^#/ && NF && NF < 4 {bad = 1} END {exit bad}' tools/long-functions.txt"
# the checker itself: a 90-line function is found, an 80-line one is not
awk 'BEGIN {print "static int f(void)\n{"; for (i = 0; i < 86; i++) print "    x++;"; print "    return 0;\n}"}' > "$T/long.c"
awk 'BEGIN {print "int g(int a,\n      int b)\n{"; for (i = 0; i < 75; i++) print "    x++;"; print "}"}' > "$T/short.c"
t_true "tools/funclen.awk finds a 90-line function and passes an 80-line one" \
    "test \"\$(awk -v lim=80 -f tools/funclen.awk $T/long.c $T/short.c)\" = '$T/long.c:1: f 90'"
