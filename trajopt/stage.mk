# trajopt: Ipopt (C interface) and GSL (ODE check, roots).
trajopt_CFLAGS = $(shell pkg-config --cflags ipopt gsl 2>/dev/null)
trajopt_LDLIBS = $(shell pkg-config --libs ipopt gsl 2>/dev/null)
