# hanson: GSL (Bessel functions), OpenMP over the sphere's directions.
hanson_CFLAGS = $(shell pkg-config --cflags gsl 2>/dev/null) -fopenmp
hanson_LDLIBS = $(shell pkg-config --libs gsl 2>/dev/null) -fopenmp
