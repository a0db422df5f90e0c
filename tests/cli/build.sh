# The build: install into a staging directory, and the schema generator's
# own errors.
make -s install BUILD="$BUILD" DESTDIR="$T/stage" PREFIX=/usr > "$T/install.log" 2>&1
t_true "make install puts rec in PREFIX/bin" "test -x $T/stage/usr/bin/rec"
t_true "make install puts the man pages in PREFIX/share/man" "test -f $T/stage/usr/share/man/man1/rec.1 && test -f $T/stage/usr/share/man/man5/vtolnoise-records.5 && test -f $T/stage/usr/share/man/man7/vtolnoise.7"
t_true "make install puts the schemas in PREFIX/share/vtolnoise" "test -f $T/stage/usr/share/vtolnoise/schemas/loads-1.schema"
t_ok "the installed rec runs" "$T/stage/usr/bin/rec" schema loads/1
t_true "make install puts bemt's XFOIL shim in PREFIX/lib/vtolnoise" "test -f $T/stage/usr/lib/vtolnoise/xfoil_nofpe.so && test -x $T/stage/usr/bin/bemt"
printf 'schema x/1\nkind stream\ncolumn a m float64 maybe no text\n' > "$T/bad.schema"
t_fail "schemagen: a bad field is an error with file and line" 1 "bad.schema:3: expected yes or no, not 'maybe'" awk -f tools/schemagen.awk "$T/bad.schema"
printf 'schema x/1\nkind stream\ncolumn a m float32 yes no text\n' > "$T/bad2.schema"
t_fail "schemagen: an unknown type is an error" 1 "bad2.schema:3: type must be float64, int64 or string" awk -f tools/schemagen.awk "$T/bad2.schema"
