/* hanson/loads: loads/1 streams from memory read waypoint by waypoint: the
 * rotor blocks and their stations (more than the first allocation), the
 * loads where the kernel takes them, the arrays kept for the next
 * waypoint, the line of the next waypoint, and the checks of a waypoint
 * against the first. */
#include "check.h"
#include "loads.h"
#include "memsrc.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static char text[1 << 20];
static size_t len;

static void put(const char *fmt, int wp, const char *rotor, int B, int s, int k, double fx)
{
    len += (size_t)snprintf(text + len, sizeof text - len, fmt, wp, 2.5 * wp, rotor, B, s,
                            0.1 + 0.008 * s, k, fx, 1e-3 * s);
}

/* A plain loads/1 table: for each waypoint wp < nwp, rotor "a" of 2 blades
 * with na stations and harmonics k = 0..2, then rotor "b" of 3 blades with
 * nb stations (nb_later after the first waypoint) and only k = 0;
 * fx = 100 wp + 10 k + s / 1000. */
static const char *stream(int nwp, int na, int nb, int nb_later)
{
    static const char *row = "%d,%g,0,0,100,0,5,0,20,5,1.2,340,%s,%d,1,2,1,-1,1,100,0.01,1,5,"
                             "100,%d,%.17g,0.008,0.1,0.12,10,%d,%.17g,0.5,%.17g,0\n";
    len = (size_t)snprintf(text, sizeof text,
                           "wp,t_s,x_m,y_m,z_m,heading_deg,pitch_deg,gamma_deg,V_mps,"
                           "alpha_disk_deg,rho_kgpm3,c_mps,rotor,blades,R_m,hub_x_m,hub_y_m,"
                           "hub_z_m,spin,omega_radps,ct,w_in_mps,collective_deg,power_W,station,"
                           "r_m,dr_m,chord_m,tc,twist_deg,k,fx_re_Npm,fx_im_Npm,fphi_re_Npm,"
                           "fphi_im_Npm\n");
    for (int wp = 0; wp < nwp; wp++) {
        for (int s = 0; s < na; s++)
            for (int k = 0; k <= 2; k++)
                put(row, wp, "a", 2, s, k, 100 * wp + 10 * k + s / 1000.0);
        for (int s = 0; s < (wp ? nb_later : nb); s++)
            put(row, wp, "b", 3, s, 0, 100 * wp + s / 1000.0);
    }
    return text;
}

static void test_read(void)
{
    struct err e;
    const char *s = stream(2, 100, 3, 3);
    struct src src = {s, strlen(s), 0, 4096};
    struct rec_reader *r = rec_open_fn(read_src, &src, "l.csv", "loads/1", 0, &e);
    struct loads_reader *ld = r ? loads_open(r, &e) : NULL;
    CHECK(ld != NULL, "a loads/1 table: its columns bound by name");
    if (!ld) return;
    const struct waypoint *w;
    CHECK(loads_next(ld, &w, &e) == 1, "the first waypoint");
    const struct rotor_block *a = &w->rot[0], *b = &w->rot[1];
    CHECK(w->wp == 0 && w->line == 2 && w->nrot == 2 && strcmp(w->file, "l.csv") == 0,
          "waypoint 0 from line 2, two rotors, its file for messages");
    CHECK(!strcmp(a->name, "a") && a->B == 2 && a->n == 100 && a->K == 2 && a->line == 2,
          "rotor a: 2 blades, 100 stations (more than the first 64), K = 2");
    CHECK(!strcmp(b->name, "b") && b->B == 3 && b->n == 3 && b->K == 0 && b->line == 302,
          "rotor b: 3 blades, 3 stations, K = 0, from line 302");
    CHECK(a->fx[99 * LOADS_NK + 2] == 20 + 0.099 + 0.5 * I && a->have[99 * LOADS_NK + 2] &&
              a->fx[70 * LOADS_NK] == 0.07 + 0.5 * I,
          "station s's harmonic k at s * LOADS_NK + k");
    CHECK(a->r[99] == 0.1 + 0.008 * 99 && a->fphi[5 * LOADS_NK + 1] == 1e-3 * 5,
          "the strips and the in-plane loads");
    CHECK(loads_next_line(ld) == 305, "the next waypoint's first line");
    CHECK(loads_next(ld, &w, &e) == 1 && w->wp == 1 && w->line == 305 && w->t == 2.5,
          "the second waypoint");
    CHECK(w->rot[0].fx[99 * LOADS_NK + 2] == 120 + 0.099 + 0.5 * I && w->rot[1].n == 3,
          "... its own loads, in the blocks of the first");
    CHECK(loads_next_line(ld) == 0, "the last waypoint: no next line");
    CHECK(loads_next(ld, &w, &e) == 0, "then the end");
    loads_close(ld);
    rec_close(r);
}

static int first_error(const char *s, struct err *e)
{
    struct src src = {s, strlen(s), 0, SIZE_MAX};
    struct rec_reader *r = rec_open_fn(read_src, &src, "l.csv", "loads/1", 0, e);
    struct loads_reader *ld = r ? loads_open(r, e) : NULL;
    const struct waypoint *w;
    int st = -1, n = 0;
    while (ld && (st = loads_next(ld, &w, e)) > 0)
        n++;
    loads_close(ld);
    rec_close(r);
    return st < 0 ? n : -1;
}

static void test_shape(void)
{
    struct err e;
    CHECK(first_error(stream(2, 4, 2, 1), &e) == 1 &&
              strstr(e.msg, "l.csv:28: waypoint 1, rotor 'b': 1 stations and 0 harmonics, 2 and "
                            "0 in waypoint 0 (line 2)"),
          "a waypoint with a station fewer than the first: refused, after the first");
    CHECK(first_error(stream(2, 4, 2, 0), &e) == 1 &&
              strstr(e.msg, "l.csv:16: waypoint 1 lacks rotor 'b', which waypoint 0 (line 2) has"),
          "a waypoint without a rotor of the first");
    CHECK(first_error(stream(3, 4, 2, 2), &e) == -1, "three waypoints of one shape: no error");
}

int main(void)
{
    test_read();
    test_shape();
    return check_done();
}
