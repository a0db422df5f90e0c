/* metric: Lmax, LAmax, SEL, LAeq from waypoint energies.  See metric.h. */
#include "metric.h"

#include "weight.h"

#include <math.h>
#include <string.h>

const struct metric_info metric_info[MET_COUNT] = {
    [MET_LMAX] = {"lmax", "lmax_dB", "d_lmax_dB", "Lmax", "dB", 1},
    [MET_LAMAX] = {"lamax", "lamax_dBA", "d_lamax_dB", "LAmax", "dBA", 1},
    [MET_SEL] = {"sel", "sel_dBA", "d_sel_dB", "SEL", "dBA", 1},
    [MET_LAEQ] = {"laeq", "laeq_dBA", "d_laeq_dB", "LAeq", "dBA", 1},
    [MET_SPL] = {"spl", "spl_dB", "d_spl_dB", "SPL", "dB", 0},
    [MET_SPLA] = {"spla", "spla_dBA", "d_spla_dB", "LA", "dBA", 0},
};

int metric_parse(const char *name)
{
    for (int m = 0; m < MET_COUNT; m++)
        if (strcmp(name, metric_info[m].name) == 0 || strcmp(name, metric_info[m].column) == 0)
            return m;
    return -1;
}

void metric_durations(const double *t, int n, double *dt)
{
    if (n == 1) dt[0] = 0;
    for (int i = 0; i < n && n > 1; i++)
        dt[i] = ((i + 1 < n ? t[i + 1] : t[i]) - (i > 0 ? t[i - 1] : t[i])) / 2;
}

double metric_max_dB(const double *e, int n)
{
    double m = 0;
    for (int i = 0; i < n; i++) {
        if (isnan(e[i])) return NAN; /* fmax would drop it */
        if (e[i] > m) m = e[i];
    }
    return db_from_energy(m);
}

double metric_sel_dB(const double *EA, const double *dt, int n)
{
    double s = 0;
    for (int i = 0; i < n; i++)
        s += EA[i] * dt[i];
    return db_from_energy(s);
}

double metric_laeq_dB(double sel_dB, double T_s)
{
    return sel_dB - 10 * log10(T_s);
}

double metric_value(enum metric m, const double *E, const double *EA, const double *dt, int n,
                    double T_s)
{
    switch (m) {
    case MET_LMAX:
    case MET_SPL: return metric_max_dB(E, n);
    case MET_LAMAX:
    case MET_SPLA: return metric_max_dB(EA, n);
    case MET_SEL: return metric_sel_dB(EA, dt, n);
    case MET_LAEQ: return metric_laeq_dB(metric_sel_dB(EA, dt, n), T_s);
    case MET_COUNT: break;
    }
    return NAN;
}
