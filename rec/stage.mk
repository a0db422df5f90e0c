# rec: the record-stream utility (rec(1)); rec plot draws with lib/plot (cairo).
rec_CFLAGS = $(lib_CFLAGS)
rec_LDLIBS = $(lib_LDLIBS)
