/* rows: a batch of rotor rows against disk_trim and disk_solve called one
 * row at a time, the same bytes on one thread and on several, and a
 * thrust beyond the rotor kept as that row's failure. */
#include "check.h"
#include "rows.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _OPENMP
#include <omp.h>
#endif

/* cl = 2 pi alpha, cd = 0.01 */
static void thin(const void *ctx, double alpha, double re, double mach, double *cl, double *cd)
{
    (void)ctx, (void)re, (void)mach;
    *cl = 2 * M_PI * alpha;
    *cd = 0.01;
}

enum { NS = 30, NROW = 12, K = 3 };
static struct station st[NS];

static struct disk make_disk(void)
{
    double R = 1, hub = 0.15;
    for (int i = 0; i < NS; i++) {
        double dr = (R - hub) / NS, r = hub + (i + 0.5) * dr;
        st[i] = (struct station){r, dr, 0.08, (14 - 8 * r / R) * M_PI / 180, 0.12, thin, NULL};
    }
    return (struct disk){3, R, hub, NS, st, 1, 1};
}

/* Row i: speeds 0 to 22 m/s at alpha_disk -5 to +5 deg, thrust around 600 N. */
static void make_rows(struct rotor_row *rows, int k)
{
    for (int i = 0; i < NROW; i++) {
        struct rotor_row *j = &rows[i];
        disk_loads_free(&j->L);
        memset(j, 0, sizeof *j);
        disk_loads_alloc(&j->L, NS, k);
        j->collective0_rad = 0;
        j->f = (struct disk_flow){
            120, 1.2, 1.8e-5, 340, 2.0 * i, (i - 6) * M_PI / 180 * 5 / 6, i % 2 ? 1 : -1,
            0,   24,  0,      k};
        j->T_req_N = 500 + 20 * i;
    }
}

static int same_loads(const struct disk_loads *a, const struct disk_loads *b)
{
    size_t nh = (size_t)a->n * (a->K + 1);
    return a->thrust_N == b->thrust_N && a->power_W == b->power_W &&
           memcmp(a->fx_re, b->fx_re, nh * sizeof(double)) == 0 &&
           memcmp(a->fphi_im, b->fphi_im, nh * sizeof(double)) == 0 &&
           memcmp(a->cl, b->cl, (size_t)a->n * sizeof(double)) == 0;
}

static void test_against_one_at_a_time(void)
{
    struct disk d = make_disk();
    static struct rotor_row rows[NROW];
    make_rows(rows, K);
    rows_solve(rows, NROW, &d, 1, NULL, NULL);
    int ok = 1, met = 1, same = 1;
    struct disk_loads L;
    disk_loads_alloc(&L, NS, K);
    for (int i = 0; i < NROW; i++) {
        ok &= !rows[i].failed;
        met &= fabs(rows[i].L.thrust_N - rows[i].T_req_N) <= 1e-6 * rows[i].T_req_N;
        /* by hand: the trim on the steady part, then the harmonics at its collective */
        struct disk_flow f0 = rows[i].f;
        f0.collective_rad = rows[i].collective0_rad;
        f0.K = 0;
        struct err e;
        struct disk_loads L0;
        disk_loads_alloc(&L0, NS, 0);
        disk_trim(&d, &f0, rows[i].T_req_N, &L0, &e);
        disk_loads_free(&L0);
        struct disk_flow f = rows[i].f;
        same &= f0.collective_rad == f.collective_rad;
        disk_solve(&d, &f, &L, &e);
        same &= same_loads(&L, &rows[i].L);
    }
    disk_loads_free(&L);
    CHECK(ok, "trim: every row trimmed");
    CHECK(met, "trim: every row's thrust as asked, to 1e-6");
    CHECK(same, "trim: the collective of disk_trim and the loads of disk_solve there, to the bit");

    make_rows(rows, K);
    rows_solve(rows, NROW, &d, 0, NULL, NULL);
    int kept = 1, mism = 1;
    disk_loads_alloc(&L, NS, K);
    for (int i = 0; i < NROW; i++) {
        struct err e;
        kept &= !rows[i].failed && rows[i].f.collective_rad == rows[i].collective0_rad;
        disk_solve(&d, &rows[i].f, &L, &e);
        kept &= same_loads(&L, &rows[i].L);
        mism &= rows[i].mismatch == rows[i].L.thrust_N / rows[i].T_req_N - 1;
    }
    disk_loads_free(&L);
    CHECK(kept, "no trim: each row solved at its own collective");
    CHECK(mism, "no trim: the mismatch is thrust / asked - 1");
    for (int i = 0; i < NROW; i++)
        disk_loads_free(&rows[i].L);
}

static void count_call(void *ctx)
{
    ++*(int *)ctx;
}

static void test_threads(void)
{
#ifdef _OPENMP
    struct disk d = make_disk();
    static struct rotor_row one[NROW], two[NROW];
    make_rows(one, K);
    make_rows(two, K);
    int n0 = omp_get_max_threads();
    omp_set_num_threads(1);
    rows_solve(one, NROW, &d, 1, NULL, NULL);
    omp_set_num_threads(3);
    int calls = 0;
    rows_solve(two, NROW, &d, 1, count_call, &calls);
    omp_set_num_threads(n0);
    CHECK(calls == 1, "threads: the caller's work meanwhile runs once, done on return");
    int same = 1;
    for (int i = 0; i < NROW; i++)
        same &=
            one[i].f.collective_rad == two[i].f.collective_rad && same_loads(&one[i].L, &two[i].L);
    CHECK(same, "threads: one thread and three give the same bits");
    for (int i = 0; i < NROW; i++)
        disk_loads_free(&one[i].L), disk_loads_free(&two[i].L);
#else
    CHECK(1, "threads: built without OpenMP");
#endif
}

static void test_failure(void)
{
    struct disk d = make_disk();
    static struct rotor_row rows[NROW];
    make_rows(rows, 0);
    rows[4].T_req_N = 1e6; /* far beyond the rotor */
    rows_solve(rows, NROW, &d, 1, NULL, NULL);
    int others = 1;
    for (int i = 0; i < NROW; i++)
        if (i != 4) others &= !rows[i].failed;
    CHECK(rows[4].failed && strstr(rows[4].why, "cannot be trimmed") &&
              strstr(rows[4].why, "beyond the rotor's capability"),
          "failure: an impossible thrust is kept in its row, with why");
    CHECK(others, "failure: the other rows are solved");
    for (int i = 0; i < NROW; i++)
        disk_loads_free(&rows[i].L);
}

int main(void)
{
    test_against_one_at_a_time();
    test_threads();
    test_failure();
    return check_done();
}
