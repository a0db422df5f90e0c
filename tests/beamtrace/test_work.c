/* The work estimate beamtrace's --max-work is checked against
 * (field_estimate): the launch set counted without being made, and the ray
 * steps estimated against the steps the tracer counts, in free space, over
 * a rigid plane with a receiver grid, and with steps far smaller than a
 * beam's window (where the beams run on until they are past the receivers
 * by their reach). */
#include "beamcase.h"

/* The estimate and the steps counted, for one case. */
static void compare(const char *what, const struct scene *sc, const struct profile *atm,
                    const struct sphere_grid *g, vec3 src, const vec3 *p, int n,
                    const struct case_run *c)
{
    double box[6] = {INFINITY, -INFINITY, INFINITY, -INFINITY, INFINITY, -INFINITY};
    for (int i = 0; i < n; i++) {
        const double q[3] = {p[i].x, p[i].y, p[i].z};
        for (int k = 0; k < 3; k++)
            box[2 * k] = fmin(box[2 * k], q[k]), box[2 * k + 1] = fmax(box[2 * k + 1], q[k]);
    }
    const struct sphere_grid *grids[1] = {g};
    double f = c->f_Hz;
    struct field_source fs = {src, c->heading, c->gamma, c->V, c->Rs, 1, grids, &f};
    struct field_opts o = {c->dtheta_deg * M_PI / 180,
                           fmin(1.0, c->Rs),
                           c->step_m,
                           c->reflections,
                           c->incoherent,
                           20e-6 * pow(10, c->floor_dB / 20),
                           NULL,
                           NULL};
    struct field_work w;
    field_estimate(sc, atm, box, &fs, &o, &w);
    double complex *out = malloc((size_t)n * sizeof *out);
    struct field_stats st;
    case_field(sc, atm, g, src, p, n, c, out, &st);
    free(out);
    char label[300];
    snprintf(label, sizeof label, "%s: the estimate counts the beams (%.0f)", what, w.beams);
    CHECK(w.beams == st.beams, label);
    double ratio = w.steps / (st.b.steps > 0 ? st.b.steps : 1);
    snprintf(label, sizeof label,
             "%s: %.3g ray steps estimated, %ld counted (x %.2f, within "
             "a factor of 2)",
             what, w.steps, st.b.steps, ratio);
    CHECK(ratio > 0.5 && ratio < 2, label);
}

int main(void)
{
    int same = 1;
    for (double d = 0.3; d <= 30; d *= 1.7) {
        struct launch_dir *L;
        int n = launch_grid(d * M_PI / 180, 0.3, &L);
        free(L);
        same &= launch_count(d * M_PI / 180) == n;
    }
    CHECK(same, "launch_count: the count of launch_grid (0.3 to 30 deg)");
    struct profile *air = profile_uniform(293.15, 101325, 70);
    struct sphere_grid omni;
    double one = 1.0;
    case_sphere(&omni, 5, case_omni, &one);
    struct case_run c = case_defaults();
    c.floor_dB = -20;

    /* free space: receivers on a line 1 km off, and two right under the source */
    vec3 line[21], under[2] = {v3(0, 0, 100), v3(0, 0, 0)};
    for (int i = 0; i < 21; i++)
        line[i] = v3(1000, -100 + 10 * i, 50);
    compare("free space, a line 1 km off", NULL, air, &omni, v3(0, 0, 150), line, 21, &c);
    compare("free space, two receivers below", NULL, air, &omni, v3(0, 0, 200), under, 2, &c);
    c.step_m = 0.05;
    compare("free space, two receivers below, 5 cm steps", NULL, air, &omni, v3(0, 0, 200), under,
            2, &c);
    c.step_m = 0;

    /* a rigid plane with a receiver grid (the scene's domain bounds the beams) */
    struct scene *sc = case_scene("ground_z_m = 0\nreceiver_spacing_m = 20\n"
                                  "receiver_region_m = -300 300 -300 300\n");
    if (sc) {
        int n;
        const struct receiver *rx = scene_receivers(sc, &n);
        vec3 *p = malloc((size_t)n * sizeof *p);
        for (int i = 0; i < n; i++)
            p[i] = rx[i].p;
        compare("rigid plane, 961 receivers", sc, air, &omni, v3(-100, 0, 120), p, n, &c);
        c.dtheta_deg = 4;
        compare("rigid plane, 961 receivers, 4 deg", sc, air, &omni, v3(-100, 0, 120), p, n, &c);
        free(p);
        scene_free(sc);
    } else {
        CHECK(0, "the plane's scene loads");
    }
    free(omni.p);
    profile_free(air);
    return check_done();
}
