# funclen.awk: the functions of C files longer than lim lines (awk -v lim=80
# -f tools/funclen.awk FILE...), as "file:line: name length".  It reads the
# tree as it is written: a definition is a line that starts with its type and
# name, the body's braces alone at the start of their lines.
FNR == 1 { name = ""; cand = ""; start = 0 }
/^[A-Za-z_].*\(/ && !/;[ \t]*$/ && !/^(if|for|while|switch|return)/ {
    s = $0; sub(/\(.*/, "", s); n = split(s, w, /[ \t*]+/); cand = w[n]; candline = FNR
}
/^\{/ && cand != "" { name = cand; start = candline; cand = "" }
/^\}/ && name != "" { len = FNR - start + 1; if (len > lim) printf "%s:%d: %s %d\n", FILENAME, start, name, len; name = "" }
