/* The quadrotor's optimal-control problem: derivatives, trims, and the
 * minimum-time manoeuvres of the seed paper with quad1. */
#include "check.h"
#include "colloc.h"
#include "flight.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static const char *veh = "data/vehicles/quad1.vehicle";

static int load(struct flight *fl, const char *mission, struct err *e)
{
    struct vehicle v;
    struct mission m;
    if (vehicle_load(veh, &v, e) || mission_load(mission, &m, e))
        return -1;
    return flight_setup(fl, &v, &m, e);
}

static void test_derivatives(void)
{
    static struct flight fl;
    struct err e;
    CHECK(load(&fl, "data/missions/approach.mission", &e) == 0, "quad1 and the approach load");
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
    char what[128];
    snprintf(what, sizeof what, "flight NLP: analytic vs central differences %.2g", w);
    /* central differences with steps of 1e-6 relative: round-off of the
     * O(1e5) W power terms limits them to ~1e-5 */
    CHECK(w < 1e-4, what);
    fl.w_energy = 1 / fl.hover_power_W;
    w = colloc_check_derivatives(&o, &c, 0.9, NULL);
    snprintf(what, sizeof what, "flight NLP with the energy cost: %.2g", w);
    CHECK(w < 1e-4, what);
    colloc_free(&c);
}

int main(void)
{
    test_derivatives();
    return check_done();
}
