#include "rows.h"

#include <math.h>
#include <stdio.h>

static void solve_row(struct rotor_row *j, const struct disk *d, int trim,
                      struct disk_loads *scratch)
{
    struct err e;
    /* the trim needs the steady part only (K = 0); where no harmonics are
     * written, its last solve is the row's */
    int harmonics = j->f.K > 0;
    if (trim) {
        struct disk_flow f0 = j->f;
        f0.K = 0;
        if (disk_trim(d, &f0, j->T_req_N, harmonics ? scratch : &j->L, &e)) {
            snprintf(
                j->why, sizeof j->why,
                "ct %.6g (%.6g N) cannot be trimmed at V %.4g m/s, alpha_disk %.4g deg: %.150s "
                "(beyond the rotor's capability, or stalled)",
                j->T_req_N /
                    (j->f.rho_kgpm3 * M_PI * j->f.omega_radps * j->f.omega_radps * pow(d->R_m, 4)),
                j->T_req_N, j->f.V_mps, j->f.alpha_disk_rad * 180 / M_PI, e.msg);
            j->failed = 1;
            return;
        }
        j->f.collective_rad = f0.collective_rad;
    }
    if ((harmonics || !trim) && disk_solve(d, &j->f, &j->L, &e)) {
        snprintf(j->why, sizeof j->why, "%.300s", e.msg);
        j->failed = 1;
        return;
    }
    j->mismatch = j->T_req_N > 0 ? j->L.thrust_N / j->T_req_N - 1 : 0;
    if (trim && fabs(j->L.thrust_N - j->T_req_N) > 1e-6 * fmax(j->T_req_N, 1)) {
        snprintf(j->why, sizeof j->why, "the trim ends at %.6g N, not the %.6g N asked",
                 j->L.thrust_N, j->T_req_N);
        j->failed = 1;
    }
}

void rows_solve(struct rotor_row *rows, int n, const struct disk *d, int trim,
                void (*meanwhile)(void *), void *ctx)
{
#pragma omp parallel
    {
#pragma omp single nowait
        if (meanwhile) meanwhile(ctx);
        struct disk_loads scratch;
        int ok = disk_loads_alloc(&scratch, d->n, 0) == 0;
#pragma omp for schedule(dynamic)
        for (int i = 0; i < n; i++) {
            rows[i].failed = 0;
            if (ok)
                solve_row(&rows[i], d, trim, &scratch);
            else
                rows[i].failed = 1, snprintf(rows[i].why, sizeof rows[i].why, "out of memory");
        }
        disk_loads_free(&scratch);
    }
}
