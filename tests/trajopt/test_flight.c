/* The quadrotor's optimal-control problem: derivatives, trims, and the
 * minimum-time manoeuvres of the seed paper with quad1. */
#include "check.h"
#include "colloc.h"
#include "flight.h"
#include "mapfile.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *veh = "data/vehicles/quad1.vehicle";

static int load(struct flight *fl, const char *mission, const struct rotormap *map, struct err *e)
{
    struct vehicle v;
    struct mission m;
    if (vehicle_load(veh, &v, e) || mission_load(mission, &m, e)) return -1;
    return flight_setup(fl, &v, &m, map, e);
}

/* The momentum model of fl sampled on a 16 x 13 x 21 grid (u 0..40 m/s,
 * w -10..10 m/s, C_T 0.002..0.010) and fitted: a rotor map that is the
 * model itself, for checks of the map's path against the model's. */
static int momentum_map(const struct flight *fl, double power_scale, struct rotormap *map)
{
    struct rotormap_axis ax[RMAP_DIM] = {
        {16, 0, 40.0 / 15}, {13, -10, 20.0 / 12}, {21, 0.002, 0.008 / 20}};
    size_t n = 16 * 13 * 21;
    double *val = malloc(sizeof(double) * 2 * n);
    struct err e;
    for (int i = 0; i < 16; i++)
        for (int j = 0; j < 13; j++)
            for (int k = 0; k < 21; k++) {
                double u = ax[0].lo + i * ax[0].h, w = ax[1].lo + j * ax[1].h,
                       ct = ax[2].lo + k * ax[2].h, wi, P, th;
                size_t c = ((size_t)i * 13 + j) * 21 + k;
                if (rotor_inflow(&fl->rp, ct, u, w, &wi, &e)) return free(val), -1;
                flight_rotor(fl, fl->rp.rho_kgpm3, ct, u, w, wi, &P, &th);
                val[MAP_POWER * n + c] = power_scale * P;
                val[MAP_COLLECTIVE * n + c] = th * 180 / M_PI;
            }
    int rc = rotormap_fit(map, ax, 1, MAP_NF, val, &e);
    free(val);
    return rc;
}

static void test_derivatives(const struct rotormap *map)
{
    static struct flight fl;
    struct err e;
    const char *with = map ? " with a rotor map" : "";
    char what[128];
    snprintf(what, sizeof what, "quad1 and the approach load%s", with);
    CHECK(load(&fl, "data/missions/approach.mission", map, &e) == 0, what);
    struct ocp o;
    flight_ocp(&fl, &o);
    struct colloc c;
    colloc_init(&c, &o, 4, NULL, &e);
    flight_guess(&fl, &o, &c);
    /* move off the trims so every term is exercised */
    for (int p = 0; p < 9; p++) {
        double *z = c.z + p * c.nz;
        z[X_Q] += 0.01 * sin(p + 1.0);
        z[X_CTF] *= 1 + 0.05 * cos(p);
        z[NX + F_WIF] *= 1 + 0.03 * sin(2.0 * p);
        z[X_U] += 0.5;
        z[X_W] += 0.3 * cos(3.0 * p);
    }
    double w = colloc_check_derivatives(&o, &c, 0.9, NULL);
    snprintf(what, sizeof what, "flight NLP%s: analytic vs central differences %.2g", with, w);
    /* central differences with steps of 1e-6 relative: round-off of the
     * O(1e5) W power terms limits them to ~1e-5 */
    CHECK(w < 1e-4, what);
    fl.w_energy = 1 / fl.hover_power_W;
    w = colloc_check_derivatives(&o, &c, 0.9, NULL);
    snprintf(what, sizeof what, "flight NLP%s with the energy cost: %.2g", with, w);
    CHECK(w < 1e-4, what);
    colloc_free(&c);
}

struct run {
    struct flight fl;
    struct ocp o;
    struct colloc c;
    int ok;
};

static void run_map(struct run *r, const char *vehicle, const char *mission, int N,
                    const struct rotormap *map)
{
    struct vehicle v;
    struct mission m;
    struct err e;
    r->ok = vehicle_load(vehicle, &v, &e) == 0 && mission_load(mission, &m, &e) == 0 &&
            flight_setup(&r->fl, &v, &m, map, &e) == 0 &&
            flight_solve(&r->fl, &r->o, &r->c, N, 5e-3, 0, -1, &e) == 0;
    if (!r->ok) printf("# %s: %s\n", mission, e.msg);
}

static void run(struct run *r, const char *vehicle, const char *mission, int N)
{
    run_map(r, vehicle, mission, N, NULL);
}

static double deg(double r)
{
    return r * 180 / M_PI;
}

/* Every bound at every node and midpoint, to 1e-9 of its scale. */
static void check_bounds(struct run *r, const char *name)
{
    const struct ocp *o = &r->o;
    double worst = 0;
    for (int p = 0; p <= 2 * r->c.N; p++) {
        const double *z = r->c.z + p * r->c.nz;
        for (int i = 0; i < NX; i++) {
            double lo = o->x_lo[i], hi = o->x_hi[i];
            worst = fmax(worst, fmax(lo - z[i], z[i] - hi) / o->x_scale[i]);
        }
        for (int j = 0; j < FU; j++)
            worst =
                fmax(worst, fmax(o->u_lo[j] - z[NX + j], z[NX + j] - o->u_hi[j]) / o->u_scale[j]);
        double g[FG];
        o->g(o->ctx, z, z + NX, g);
        for (int k = 0; k < FG; k++)
            worst = fmax(worst, fmax(o->g_lo[k] - g[k], g[k] - o->g_hi[k]) / o->g_scale[k]);
    }
    char what[160];
    snprintf(what, sizeof what, "%s: bounds, Glauert and power hold at all %d points (%.2g)", name,
             2 * r->c.N + 1, worst);
    CHECK(worst < 1e-8, what);
    /* and the induced velocities are the branch continuous with hover, the
     * root rotor_inflow picks (Glauert has others in the windmill range) */
    double dev = 0;
    struct err e;
    for (int p = 0; p <= 2 * r->c.N; p++) {
        const double *z = r->c.z + p * r->c.nz;
        double wf, wr;
        if (rotor_inflow(&r->fl.rp, fmax(z[X_CTF], 0), z[X_U], z[X_W], &wf, &e) ||
            rotor_inflow(&r->fl.rp, fmax(z[X_CTR], 0), z[X_U], z[X_W], &wr, &e))
            dev = INFINITY;
        else
            dev = fmax(dev, fmax(fabs(wf - z[NX + F_WIF]), fabs(wr - z[NX + F_WIR])));
    }
    snprintf(what, sizeof what, "%s: w_in on the hover branch at every point (%.2g m/s)", name,
             dev);
    CHECK(dev < 1e-6, what);
}

static void check_steady_end(struct run *r, const char *name)
{
    double f[NX];
    const double *z = r->c.z + 2 * r->c.N * r->c.nz;
    model_f(&r->fl.m, z, z + NX, f);
    char what[160];
    snprintf(what, sizeof what, "%s: steady at t_f: u' %.1e, w' %.1e, q' %.1e", name, f[X_U],
             f[X_W], f[X_Q]);
    CHECK(fabs(f[X_U]) < 1e-8 && fabs(f[X_W]) < 1e-8 && fabs(f[X_Q]) < 1e-8, what);
    snprintf(what, sizeof what, "%s: the final state is the trim (theta %.9g deg)", name,
             deg(z[X_TH]));
    CHECK(fabs(z[X_TH] - r->fl.end[X_TH]) < 1e-8 && fabs(z[X_CTF] - r->fl.end[X_CTF]) < 1e-9 &&
              fabs(z[X_CTR] - r->fl.end[X_CTR]) < 1e-9,
          what);
}

static double max_abs_pitch(const struct run *r)
{
    double m = 0;
    for (int p = 0; p <= 2 * r->c.N; p++)
        m = fmax(m, fabs(r->c.z[p * r->c.nz + X_TH]));
    return m;
}

/* The seed's waypoints A-D (its Fig. 6 captions) beside ours. */
struct wp {
    double t, V, alpha_deg, x, tol_V, tol_alpha, tol_x;
    const char *name;
};

static void check_waypoint(struct run *r, const struct wp *w)
{
    double z[FZ], f[NX];
    colloc_eval(&r->o, &r->c, w->t, z, z + NX);
    model_f(&r->fl.m, z, z + NX, f);
    double V = hypot(z[X_U], z[X_W]), gamma = atan2(f[X_H], f[X_XE]);
    double alpha = deg(z[X_TH] - gamma);
    char what[200];
    snprintf(what, sizeof what,
             "%s t = %g s: V %.2f m/s (seed %.1f), alpha_disk %.2f deg (seed %.0f), x %.2f m "
             "(seed %.2f)",
             w->name, w->t, V, w->V, alpha, w->alpha_deg, z[X_XE], w->x);
    /* tol_alpha < 0: the seed's alpha is not met; only the sign (nose up) */
    int alpha_ok = w->tol_alpha < 0 ? alpha > 5 : fabs(alpha - w->alpha_deg) <= w->tol_alpha;
    CHECK(fabs(V - w->V) <= w->tol_V && alpha_ok && fabs(z[X_XE] - w->x) <= w->tol_x, what);
}

static void test_manoeuvres(void)
{
    static struct run a, d, a2, d2;
    run(&a, veh, "data/missions/approach.mission", 100);
    run(&d, veh, "data/missions/departure.mission", 100);
    CHECK(a.ok && d.ok, "approach and departure solve with N = 100");
    if (!a.ok || !d.ok) return;
    char what[160];
    /* the seed: 15.47 s and 17.27 s; quad1's Omega and the cruise speed were
     * chosen to fit them and the waypoints (data/vehicles/quad1.vehicle) */
    snprintf(what, sizeof what, "approach: t_f = %.4f s (seed 15.47 s)", a.c.tf);
    CHECK(fabs(a.c.tf - 15.47) < 0.1, what);
    snprintf(what, sizeof what, "departure: t_f = %.4f s (seed 17.27 s)", d.c.tf);
    CHECK(fabs(d.c.tf - 17.27) < 0.3, what);
    snprintf(what, sizeof what, "approach: pitch reaches the limit (%.6f deg)",
             deg(max_abs_pitch(&a)));
    CHECK(max_abs_pitch(&a) > a.fl.mis.pitch_max_rad * (1 - 1e-6), what);
    snprintf(what, sizeof what, "departure: pitch reaches the limit (%.6f deg)",
             deg(max_abs_pitch(&d)));
    CHECK(max_abs_pitch(&d) > d.fl.mis.pitch_max_rad * (1 - 1e-6), what);
    check_bounds(&a, "approach");
    check_bounds(&d, "departure");
    check_steady_end(&a, "approach");
    check_steady_end(&d, "departure");
    const double *za = a.c.z + 2 * a.c.N * a.c.nz;
    CHECK(fabs(za[X_XE]) < 1e-9 && hypot(za[X_U], za[X_W]) < 1e-9, "approach: hover at x = 0");
    const double *zd = d.c.z;
    CHECK(zd[X_XE] == 0 && hypot(zd[X_U], zd[X_W]) == 0, "departure: starts in hover at x = 0");
    double pmax = 0;
    for (int p = 0; p <= 2 * d.c.N; p++)
        pmax = fmax(pmax, flight_power(&d.fl, d.c.z + p * d.c.nz));
    snprintf(what, sizeof what,
             "departure: the power limit is not reached (%.1f of %.0f kW), as in the seed",
             pmax / 1e3, d.fl.power_available_W / 1e3);
    CHECK(pmax < d.fl.power_available_W, what);

    /* Waypoints: V within 0.5 m/s, alpha within 0.5 deg; x within 3 % of
     * the 270 m manoeuvre (A, D) or 0.5 m (B, C).  B's alpha: the seed
     * prints 0 deg, but at 3.6 m/s, 2.7 m and 2.5 s before the hover the
     * vehicle must still decelerate at ~1.5 m/s^2 (pitch ~8 deg): ours is
     * near the limit; checked only as nose-up. */
    static const struct wp A = {2.5, 32.8, 15, -180.4, 0.5, 0.5, 8, "A (approach)"};
    static const struct wp B = {13, 3.6, 0, -2.7, 0.5, -1, 0.5, "B (approach)"};
    static const struct wp C = {2.5, 3.3, -15, 2.38, 0.3, 0.5, 0.3, "C (departure)"};
    static const struct wp D = {15, 33.7, -15, 240.31, 0.5, 0.5, 3, "D (departure)"};
    check_waypoint(&a, &A);
    check_waypoint(&a, &B);
    check_waypoint(&d, &C);
    check_waypoint(&d, &D);

    /* mesh convergence: N to 2N */
    run(&a2, veh, "data/missions/approach.mission", 200);
    run(&d2, veh, "data/missions/departure.mission", 200);
    CHECK(a2.ok && d2.ok, "N = 200 solves");
    if (a2.ok && d2.ok) {
        snprintf(what, sizeof what, "approach: t_f N = 100 -> 200 changes by %.2g s (< 1e-3)",
                 a2.c.tf - a.c.tf);
        CHECK(fabs(a2.c.tf - a.c.tf) < 1e-3, what);
        snprintf(what, sizeof what, "departure: t_f N = 100 -> 200 changes by %.2g s (< 2e-3)",
                 d2.c.tf - d.c.tf);
        CHECK(fabs(d2.c.tf - d.c.tf) < 2e-3, what);
    }
    colloc_free(&a.c), colloc_free(&d.c), colloc_free(&a2.c), colloc_free(&d2.c);
}

static void write_file(const char *path, const char *src, const char *key, const char *line)
{
    FILE *in = fopen(src, "r"), *out = fopen(path, "w");
    char buf[512];
    size_t n = strlen(key);
    while (in && out && fgets(buf, sizeof buf, in))
        fputs(strncmp(buf, key, n) == 0 ? line : buf, out);
    if (in) fclose(in);
    if (out) fclose(out);
}

static void test_power_and_costs(void)
{
    static struct run t, lim, en;
    const char *dir = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    char vpath[512], mpath[512];
    snprintf(vpath, sizeof vpath, "%s/trajopt_lowpower_%d.vehicle", dir, (int)getpid());
    snprintf(mpath, sizeof mpath, "%s/trajopt_energy_%d.mission", dir, (int)getpid());
    write_file(vpath, veh, "power_available_W", "power_available_W = 66e3\n");
    write_file(mpath, "data/missions/departure.mission", "cost", "cost = energy\n");
    run(&t, veh, "data/missions/departure.mission", 100);
    run(&lim, vpath, "data/missions/departure.mission", 100);
    run(&en, veh, mpath, 100);
    CHECK(t.ok && lim.ok && en.ok, "departure: time, power-limited and energy solve");
    if (t.ok && lim.ok && en.ok) {
        double pmax = 0;
        for (int p = 0; p <= 2 * lim.c.N; p++)
            pmax = fmax(pmax, flight_power(&lim.fl, lim.c.z + p * lim.c.nz));
        char what[160];
        snprintf(what, sizeof what, "power limit 66 kW: active (max %.4f kW), t_f %.3f s > %.3f s",
                 pmax / 1e3, lim.c.tf, t.c.tf);
        CHECK(pmax > 66e3 * (1 - 1e-6) && pmax < 66e3 * (1 + 1e-8) && lim.c.tf > t.c.tf + 1, what);
        check_bounds(&lim, "power-limited departure");
        /* the energy of each solution, by Simpson on its own mesh */
        double E[2] = {0, 0};
        struct run *rs[2] = {&t, &en};
        for (int k = 0; k < 2; k++)
            for (int i = 0; i < rs[k]->c.N; i++) {
                double h = rs[k]->c.tf * (rs[k]->c.tau[i + 1] - rs[k]->c.tau[i]);
                const double *z = rs[k]->c.z + 2 * i * rs[k]->c.nz;
                E[k] +=
                    h / 6 *
                    (flight_power(&rs[k]->fl, z) + 4 * flight_power(&rs[k]->fl, z + rs[k]->c.nz) +
                     flight_power(&rs[k]->fl, z + 2 * rs[k]->c.nz));
            }
        snprintf(what, sizeof what, "minimum energy: %.1f kJ <= minimum time's %.1f kJ", E[1] / 1e3,
                 E[0] / 1e3);
        CHECK(E[1] <= E[0] * (1 + 1e-6), what);
    }
    remove(vpath);
    remove(mpath);
    colloc_free(&t.c), colloc_free(&lim.c), colloc_free(&en.c);
}

static void test_infeasible(void)
{
    static struct flight fl;
    struct vehicle v;
    struct mission m;
    struct err e;
    vehicle_load(veh, &v, &e);
    mission_load("data/missions/departure.mission", &m, &e);
    v.power_available_W = 50e3;
    CHECK(flight_setup(&fl, &v, &m, NULL, &e) < 0 && strstr(e.msg, "beyond the power available"),
          "hover beyond the power available is refused");
    vehicle_load(veh, &v, &e);
    v.ct_max = 0.004;
    CHECK(flight_setup(&fl, &v, &m, NULL, &e) < 0 && strstr(e.msg, "ct_max"),
          "a trim beyond ct_max is refused");
}

/* Largest |map - model| of the total power over the points of r's solution,
 * the model's power evaluated at the same states and controls. */
static double power_gap(const struct run *r, const struct flight *model)
{
    double worst = 0;
    struct err e;
    for (int p = 0; p <= 2 * r->c.N; p++) {
        double z[FZ];
        memcpy(z, r->c.z + p * r->c.nz, sizeof z);
        for (int g = 0; g < 2; g++) /* the model's power needs its own w_in */
            rotor_inflow(&model->rp, fmax(z[g ? X_CTR : X_CTF], 0), z[X_U], z[X_W],
                         &z[NX + (g ? F_WIR : F_WIF)], &e);
        worst = fmax(worst, fabs(flight_power(&r->fl, z) - flight_power(model, z)));
    }
    return worst;
}

/* trajopt with a map that is the momentum model sampled on a grid flies as
 * it does without a map: same t_f, power and collective. */
static void test_rotor_map(void)
{
    static struct flight base;
    static struct rotormap map;
    static struct run a0, a1, d0, d1, l0, l1;
    struct err e;
    char what[200];
    if (load(&base, "data/missions/approach.mission", NULL, &e) || momentum_map(&base, 1, &map)) {
        CHECK(0, "the momentum model's map is built");
        return;
    }
    const char *dir = getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp";
    char vpath[512];
    snprintf(vpath, sizeof vpath, "%s/trajopt_mapped_%d.vehicle", dir, (int)getpid());
    write_file(vpath, veh, "power_available_W", "power_available_W = 66e3\n");
    run_map(&a0, veh, "data/missions/approach.mission", 100, NULL);
    run_map(&a1, veh, "data/missions/approach.mission", 100, &map);
    run_map(&d0, veh, "data/missions/departure.mission", 100, NULL);
    run_map(&d1, veh, "data/missions/departure.mission", 100, &map);
    run_map(&l0, vpath, "data/missions/departure.mission", 100, NULL);
    run_map(&l1, vpath, "data/missions/departure.mission", 100, &map);
    remove(vpath);
    CHECK(a0.ok && a1.ok && d0.ok && d1.ok && l0.ok && l1.ok,
          "approach, departure and the 66 kW departure solve with the map");
    if (!(a0.ok && a1.ok && d0.ok && d1.ok && l0.ok && l1.ok)) return;
    struct run *with[3] = {&a1, &d1, &l1}, *without[3] = {&a0, &d0, &l0};
    static const char *name[3] = {"approach", "departure", "66 kW departure"};
    /* the power limit is inactive in the first two (t_f is then the
     * kinematic optimum), active in the third, where t_f follows the power */
    static const double tf_tol[3] = {1e-6, 1e-6, 1e-3};
    for (int k = 0; k < 3; k++) {
        snprintf(what, sizeof what, "%s with the momentum map: t_f %.6f s, without %.6f s", name[k],
                 with[k]->c.tf, without[k]->c.tf);
        CHECK(fabs(with[k]->c.tf - without[k]->c.tf) < tf_tol[k], what);
        double gap = power_gap(with[k], &without[k]->fl);
        snprintf(what, sizeof what,
                 "%s: the map's power against the model's along the path: within %.0f W "
                 "(%.2g of the hover power)",
                 name[k], gap, gap / base.hover_power_W);
        CHECK(gap < 3e-3 * base.hover_power_W, what);
    }
    double pmax = 0;
    for (int p = 0; p <= 2 * l1.c.N; p++)
        pmax = fmax(pmax, flight_power(&l1.fl, l1.c.z + p * l1.c.nz));
    snprintf(what, sizeof what, "66 kW departure with the map: the limit is active (%.4f kW)",
             pmax / 1e3);
    CHECK(pmax > 66e3 * (1 - 1e-6) && pmax < 66e3 * (1 + 1e-8), what);
    /* one rotor's power and collective at waypoints, map against model */
    double dP = 0, dth = 0;
    for (int i = 0; i <= 30; i++) {
        double z[FZ], t = a0.c.tf * i / 30;
        colloc_eval(&a0.o, &a0.c, t, z, z + NX);
        for (int g = 0; g < 2; g++) {
            double ct = z[g ? X_CTR : X_CTF], wi, P0, P1, th0, th1;
            rotor_inflow(&base.rp, fmax(ct, 0), z[X_U], z[X_W], &wi, &e);
            flight_rotor(&a0.fl, base.rp.rho_kgpm3, ct, z[X_U], z[X_W], wi, &P0, &th0);
            flight_rotor(&a1.fl, base.rp.rho_kgpm3, ct, z[X_U], z[X_W], wi, &P1, &th1);
            dP = fmax(dP, fabs(P1 - P0));
            dth = fmax(dth, fabs(deg(th1 - th0)));
        }
    }
    snprintf(what, sizeof what,
             "approach waypoints: a rotor's power within %.1f W, collective within %.3g deg of "
             "the model",
             dP, dth);
    CHECK(dP < 100 && dth < 0.02, what);
    colloc_free(&a0.c), colloc_free(&a1.c), colloc_free(&d0.c), colloc_free(&d1.c);
    colloc_free(&l0.c), colloc_free(&l1.c);
    rotormap_free(&map);
    /* the trims are checked with the map's power: twice the model's power
     * puts the hover (59.6 kW by the model) beyond the 100 kW available */
    static struct flight twice;
    if (momentum_map(&base, 2, &map) == 0) {
        int rc = load(&twice, "data/missions/approach.mission", &map, &e);
        snprintf(what, sizeof what, "a map of twice the power: the hover trim is refused (%.120s)",
                 rc ? e.msg : "accepted");
        CHECK(rc < 0 && strstr(e.msg, "hover trim at 0 m/s needs 119"), what);
        rotormap_free(&map);
    }
}

int main(void)
{
    static struct flight fl;
    static struct rotormap map;
    struct err e;
    test_derivatives(NULL);
    if (load(&fl, "data/missions/approach.mission", NULL, &e) == 0 &&
        momentum_map(&fl, 1, &map) == 0)
        test_derivatives(&map);
    else
        CHECK(0, "the momentum model's map is built");
    rotormap_free(&map);
    test_rotor_map();
    test_infeasible();
    test_manoeuvres();
    test_power_and_costs();
    return check_done();
}
