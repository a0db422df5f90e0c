# hanson: GSL (Bessel functions).
hanson_CFLAGS = $(shell pkg-config --cflags gsl 2>/dev/null)
hanson_LDLIBS = $(shell pkg-config --libs gsl 2>/dev/null)
