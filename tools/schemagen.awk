# schemagen.awk: schemas/*.schema -> C table (lib/schema.h).
#
# A schema file has `#` comments, and lines
#   schema  NAME              e.g. waypoints/1
#   kind    stream|table|keys
#   title   TEXT
#   column  NAME UNIT TYPE REQUIRED NAN DESCRIPTION...
#   key     NAME UNIT TYPE REQUIRED COUNT DESCRIPTION...
#   range   NAME INTERVAL      e.g. (0, R_m], [-90, 90], {-1, 1}
# UNIT is - when there is none; REQUIRED and NAN are yes or no; COUNT is the
# number of values (a number, or + for one or more, and a trailing * when the
# key may repeat).  A range line bounds a field of the schema above it: an
# interval with [ or ( ends, each a number (inf and -inf too), another field
# of the schema or a number times it (0.5*R_m), or a set {a, b, ...} of the
# values allowed.
function cstr(s) {
    gsub(/\\/, "\\\\", s); gsub(/"/, "\\\"", s)
    return "\"" s "\""
}
function rest(n,    i, s) {
    s = ""
    for (i = n; i <= NF; i++) s = s (i > n ? " " : "") $i
    return s
}
function fail(msg) {
    printf "%s:%d: %s\n", FILENAME, FNR, msg > "/dev/stderr"
    err = 1
    exit 1
}
function yesno(v) {
    if (v == "yes") return 1
    if (v == "no") return 0
    fail("expected yes or no, not '" v "'")
}
function isnum(v) {
    return v ~ /^[-+]?(inf|([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?)$/
}
function cnum(v) {
    if (v == "inf" || v == "+inf") return "INFINITY"
    if (v == "-inf") return "-INFINITY"
    return v
}
# One end of an interval -> C initialiser {v, ref, open}; refs are checked
# against the schema's fields when the schema ends.
function bound(v, open,    f) {
    if (isnum(v)) return "{" cnum(v) ", 0, " open "}"
    f = 1
    if (v ~ /\*/) { f = v; sub(/\*.*/, "", f); sub(/^[^*]*\*/, "", v); if (!isnum(f)) fail("bad factor '" f "'") }
    if (v !~ /^[A-Za-z_][A-Za-z0-9_]*$/) fail("range end '" v "' is neither a number nor a field")
    nrefs++; refname[nrefs] = v; refschema[nrefs] = ns + 1; refline[nrefs] = FNR
    return "{" cnum(f) ", " cstr(v) ", " open "}"
}
function parse_range(spec, k,    n, a, i, body, lo, hi) {
    gsub(/[ \t]/, "", spec)
    if (spec ~ /^\{.*\}$/) {
        body = substr(spec, 2, length(spec) - 2)
        n = split(body, a, ",")
        if (n < 1) fail("an empty set")
        rset[k] = ""
        for (i = 1; i <= n; i++) {
            if (!isnum(a[i])) fail("set value '" a[i] "' is not a number")
            rset[k] = rset[k] (i > 1 ? ", " : "") cnum(a[i])
        }
        rnset[k] = n
        rlo[k] = "{0, 0, 0}"; rhi[k] = "{0, 0, 0}"
        return
    }
    if (spec !~ /^[[(][^,]+,[^,]+[])]$/) fail("range must be [a, b], (a, b], [a, b), (a, b) or {a, b, ...}")
    body = substr(spec, 2, length(spec) - 2)
    split(body, a, ",")
    rlo[k] = bound(a[1], substr(spec, 1, 1) == "(")
    rhi[k] = bound(a[2], substr(spec, length(spec), 1) == ")")
    rnset[k] = 0
}
function flush_schema(    i, j, ok) {
    if (name == "") return
    if (kind == "") fail("no kind line")
    for (i = 1; i <= nrefs; i++) {
        if (refschema[i] != ns + 1) continue
        ok = 0
        for (j = 1; j <= nall; j++) if (fschema[j] == ns + 1 && fname[j] == refname[i]) ok = 1
        if (!ok) { FNR = refline[i]; fail("range refers to '" refname[i] "', not a field of " name) }
    }
    ns++
    sname[ns] = name; skind[ns] = kind; stitle[ns] = title; sfile[ns] = file; snf[ns] = nf
    name = ""; kind = ""; title = ""
}
FNR == 1 { flush_schema(); file = FILENAME; sub(/.*\//, "", file); nf = 0 }
/^[ \t]*#/ || NF == 0 { next }
$1 == "schema" { name = $2; next }
$1 == "kind" {
    if ($2 == "stream") kind = "SCHEMA_STREAM"
    else if ($2 == "table") kind = "SCHEMA_TABLE"
    else if ($2 == "keys") kind = "SCHEMA_KEYS"
    else fail("kind must be stream, table or keys")
    next
}
$1 == "title" { title = rest(2); next }
$1 == "column" || $1 == "key" {
    if (name == "") fail("field before the schema line")
    if (NF < 7) fail("a " $1 " line needs 6 fields and a description")
    if ($4 != "float64" && $4 != "int64" && $4 != "string") fail("type must be float64, int64 or string")
    nf++; nall++
    fname[nall] = $2; funit[nall] = ($3 == "-" ? "" : $3); ftype[nall] = $4
    freq[nall] = yesno($5)
    fnan[nall] = 0; fcount[nall] = 1; frep[nall] = 0
    if ($1 == "column") fnan[nall] = yesno($6)
    else {
        c = $6
        if (c ~ /\*$/) { frep[nall] = 1; sub(/\*$/, "", c) }
        if (c == "+") fcount[nall] = 0
        else if (c ~ /^[0-9]+$/) fcount[nall] = c + 0
        else fail("count must be a number or +, optionally followed by *")
    }
    fdesc[nall] = rest(7)
    fschema[nall] = ns + 1
    frange[nall] = ""
    next
}
$1 == "range" {
    if (NF < 3) fail("a range line needs a field and an interval")
    k = 0
    for (j = 1; j <= nall; j++) if (fschema[j] == ns + 1 && fname[j] == $2) k = j
    if (!k) fail("range for '" $2 "', not a field above it")
    if (frange[k] != "") fail("a second range for '" $2 "'")
    if (ftype[k] == "string") fail("range for the string field '" $2 "'")
    frange[k] = rest(3)
    parse_range(frange[k], k)
    next
}
{ fail("unknown line '" $1 "'") }
END {
    if (err) exit 1
    flush_schema()
    print "/* Generated by tools/schemagen.awk from schemas/: do not edit. */"
    print "#include \"schema.h\""
    print "#include <math.h>"
    for (k = 1; k <= nall; k++) {
        if (frange[k] == "") continue
        if (rnset[k]) printf "static const double set_%d[] = {%s};\n", k, rset[k]
        printf "static const struct schema_range range_%d = {%s, %s, %d, %s, %s};\n", k, rlo[k], rhi[k], \
            rnset[k], rnset[k] ? "set_" k : "0", cstr(frange[k])
    }
    k = 1
    for (s = 1; s <= ns; s++) {
        printf "static const struct schema_field fields_%d[] = {\n", s
        for (i = 0; i < snf[s]; i++) {
            printf "    {%s, %s, %s, %d, %d, %d, %d, %s, %s},\n", cstr(fname[k]), cstr(funit[k]), \
                cstr(ftype[k]), freq[k], fnan[k], fcount[k], frep[k], cstr(fdesc[k]), \
                frange[k] == "" ? "0" : "&range_" k
            k++
        }
        print "};"
    }
    print "const struct schema schema_table[] = {"
    for (s = 1; s <= ns; s++)
        printf "    {%s, %s, %s, %s, %d, fields_%d},\n", cstr(sname[s]), skind[s], cstr(stitle[s]), \
            cstr(sfile[s]), snf[s], s
    print "};"
    printf "const int schema_count = %d;\n", ns
}
