/* test_io: sphere/1 written and read back (exactly), the grid check that
 * turns rows into a sphere (any order, single pole rows, -180..180
 * longitudes, a filled hemisphere) and what it refuses, with the line it
 * names. */
#include "check.h"
#include "io.h"
#include "synth.h"

#include <stdlib.h>
#include <unistd.h>

static char dir[] = "/tmp/vtol-test-sphere-io.XXXXXX";

static void test_round_trip(void)
{
    char path[256];
    snprintf(path, sizeof path, "%s/s.ecsv", dir);
    FILE *fp = fopen(path, "w");
    struct sph_set set;
    set_init(&set);
    set.st = (struct sph_state){7, 2.5, -186.2, 0, 200, 0, 14.9, 0.0037, 32.5};
    synth(set_add(&set), 15, 33.42, 46.08, nose_lobe, phase_lon);
    struct sph *b = set_add(&set);
    synth(b, 15, 66.84, 46.08, omni, phase_lon);
    b->m = 2;
    struct err e;
    struct sph_writer *w = sphw_open(fp, 0, W_PHASOR, NULL, 0, "test", &e);
    CHECK(w && sphw_set(w, &set, &e) == 0 && sphw_close(w, &e) == 0, "write two spheres");
    fclose(fp);
    struct sph_reader *rd = sphr_open(path, &e);
    struct sph_set back;
    set_init(&back);
    struct sel all = {0};
    CHECK(rd && sphr_next(rd, &all, &back, &e) == 1, "read them back");
    int same = back.n == 2 && back.st.wp == 7 && back.st.pitch_deg == 14.9;
    for (int q = 0; same && q < 2; q++)
        for (size_t k = 0; k < sph_ndir(&set.s[q]); k++)
            same &= back.s[q].p[k] == set.s[q].p[k] && back.s[q].pre[k] == set.s[q].pre[k] &&
                    back.s[q].pim[k] == set.s[q].pim[k];
    CHECK(same, "every number reads back exactly, phasors too");
    CHECK(back.s[1].m == 2 && back.s[0].nlat == 13 && back.s[0].nlon == 24, "harmonics and grid");
    CHECK(sphr_next(rd, &all, &back, &e) == 0, "then the end");
    sphr_close(rd);
    /* a selection */
    struct sel h2 = {0};
    h2.m[0] = 2, h2.nm = 1;
    rd = sphr_open(path, &e);
    CHECK(sphr_next(rd, &h2, &back, &e) == 1 && back.n == 1 && back.s[0].m == 2,
          "-H 2 keeps harmonic 2");
    sphr_close(rd);
    struct sel h5 = {0};
    h5.m[0] = 5, h5.nm = 1;
    rd = sphr_open(path, &e);
    CHECK(sphr_next(rd, &h5, &back, &e) == -1 && strstr(e.msg, "no harmonic 5"),
          "a missing harmonic is an error");
    sphr_close(rd);
    struct sel wp3 = {0};
    wp3.wp[0] = 3, wp3.nwp = 1;
    rd = sphr_open(path, &e);
    CHECK(sphr_next(rd, &wp3, &back, &e) == 0 && sphr_check_end(rd, &wp3, &e) == -1 &&
              strstr(e.msg, "no waypoint 3"),
          "a missing waypoint is an error at the end");
    sphr_close(rd);
    set_free(&set);
    set_free(&back);
    unlink(path);
}

/* rows of a 90 deg grid: lat -90, 0, 90 x lon 0, 90, 180, 270 */
static size_t grid90(struct row *r, int single_poles, int signed_lon)
{
    size_t n = 0;
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 4; j++) {
            if (single_poles && i != 1 && j > 0) continue;
            double lon = 90.0 * j;
            if (signed_lon && lon > 180) lon -= 360;
            r[n] = (struct row){-90.0 + 90 * i, lon, 1 + 10 * i + j, 0, 0, 0, 0, (long)(100 + n)};
            n++;
        }
    return n;
}

static int build(struct row *r, size_t n, double fill, struct sph *s, struct err *e)
{
    memset(s, 0, sizeof *s);
    strcpy(s->source, "all");
    s->m = 1;
    s->file = "t.ecsv";
    s->line = 100;
    return grid_build(s, r, n, 0, 0, 0, fill, e);
}

static void test_grid_build(void)
{
    struct row r[16], t;
    struct sph s;
    struct err e;
    size_t n = grid90(r, 0, 0);
    /* reverse the order */
    for (size_t i = 0; i < n / 2; i++)
        t = r[i], r[i] = r[n - 1 - i], r[n - 1 - i] = t;
    CHECK(build(r, n, NAN, &s, &e) == 0 && s.nlat == 3 && s.nlon == 4 && s.p[1 * 4 + 2] == 13,
          "rows in any order land on their directions");
    sph_free(&s);
    n = grid90(r, 1, 1);
    CHECK(build(r, n, NAN, &s, &e) == 0 && s.p[3] == 1 && s.p[2 * 4 + 2] == 21 &&
              s.p[1 * 4 + 3] == 14,
          "single pole rows spread over the pole; lon -90 is lon 270");
    sph_free(&s);
    n = grid90(r, 0, 0);
    r[n] = r[5]; /* lat 0, lon 90 again */
    r[n].line = 200;
    CHECK(build(r, n + 1, NAN, &s, &e) == -1 && strstr(e.msg, "t.ecsv:200") &&
              strstr(e.msg, "given twice (first at line 105)"),
          "a direction given twice: both lines named");
    n = grid90(r, 0, 0);
    CHECK(build(r, n - 1, NAN, &s, &e) == -1 && strstr(e.msg, "(lat 90, lon 270) is missing"),
          "a missing direction is named");
    n = grid90(r, 0, 0);
    for (size_t i = 0; i < n; i++)
        if (r[i].lat == 0) r[i].lat = 10;
    CHECK(build(r, n, NAN, &s, &e) == -1 && strstr(e.msg, "not evenly spaced"),
          "uneven latitudes are refused");
    /* hanson --grid 7: latitudes -90 .. 85 do not reach 90 */
    struct row big[78];
    size_t m = 0;
    for (int i = 0; i < 26; i++)
        for (int j = 0; j < 3; j++, m++)
            big[m] = (struct row){-90 + 7.0 * i, 120.0 * j, 1, 0, 0, 0, 0, (long)m + 1};
    CHECK(build(big, m, NAN, &s, &e) == -1 && strstr(e.msg, "does not divide 180"),
          "a latitude step that does not divide 180 is refused");
    /* a hemisphere (lat -90..0) filled above */
    n = 0;
    for (int i = 0; i < 2; i++)
        for (int j = 0; j < 4; j++, n++)
            r[n] = (struct row){-90.0 + 90 * i, 90.0 * j, 1, 0, 0, 0, 0, (long)n + 2};
    CHECK(build(r, n, NAN, &s, &e) == -1 && strstr(e.msg, "from -90 to 90"),
          "a hemisphere alone is not a sphere");
    CHECK(build(r, n, -INFINITY, &s, &e) == 0 && s.nlat == 3 && s.p[2 * 4 + 1] == 0 && s.p[4] == 1,
          "with --fill -inf the upper half is silent");
    sph_free(&s);
}

static void write_file(const char *path, const char *text)
{
    FILE *fp = fopen(path, "w");
    fputs(text, fp);
    fclose(fp);
}

static const char *header =
    "wp,t_s,x_m,y_m,z_m,heading_deg,pitch_deg,gamma_deg,V_mps,radius_m,source,m,f_Hz,lat_deg,"
    "lon_deg,p_rms_Pa,spl_dB\n";

static void test_reader_errors(void)
{
    char path[256], text[4096];
    snprintf(path, sizeof path, "%s/bad.csv", dir);
    struct err e;
    struct sph_set set;
    set_init(&set);
    struct sel all = {0};
    /* a plain CSV stream of one 90 x 180 deg grid: 3 x 2 directions */
    const char *rows[] = {"0,1,0,0,0,0,0,0,0,10,all,1,100,-90,0,1,93.9794000867",
                          "0,1,0,0,0,0,0,0,0,10,all,1,100,-90,180,1,93.9794000867",
                          "0,1,0,0,0,0,0,0,0,10,all,1,100,0,0,1,93.9794000867",
                          "0,1,0,0,0,0,0,0,0,10,all,1,100,0,180,1,93.9794000867",
                          "0,1,0,0,0,0,0,0,0,10,all,1,100,90,0,1,93.9794000867",
                          "0,1,0,0,0,0,0,0,0,10,all,1,100,90,180,1,93.9794000867"};
    struct {
        int row;
        const char *replace, *want, *what;
    } cases[] = {
        {-1, NULL, NULL, "a good plain table reads"},
        {3, "0,1,0,0,0,0,0,0,0,10,all,1,100,0,180,1,80", ":5: column 'spl_dB': 80 disagrees",
         "spl_dB must match p_rms_Pa"},
        {3, "0,1.5,0,0,0,0,0,0,0,10,all,1,100,0,180,1,93.9794000867",
         ":5: column 't_s': 1.5, where waypoint 0 has 1", "the waypoint columns are constant"},
        {3, "0,1,0,0,0,0,0,0,0,11,all,1,100,0,180,1,93.9794000867", ":5: column 'radius_m'",
         "a sphere's radius is constant"},
        {3, "0,1,0,0,0,0,0,0,0,10,all,1,100,0,180,-1,93.9794000867",
         ":5: column 16 'p_rms_Pa': outside [0, 1e6]: '-1'", "a negative pressure is refused"},
        {3, "0,1,0,0,0,0,0,0,0,10,all,1,100,95,180,1,93.9794000867",
         ":5: column 14 'lat_deg': outside [-90, 90]: '95'", "a latitude beyond 90 is refused"},
        {3, "0,x,0,0,0,0,0,0,0,10,all,1,100,0,180,1,93.9794000867",
         ":5: column 2 't_s': not a number: 'x'", "a bad number is named with its column"},
        {3, "1,1,0,0,0,0,0,0,0,10,all,1,100,0,180,1,93.9794000867",
         ":2: source 'all', harmonic 1: the latitudes run from -90 to 0",
         "a waypoint cut short is incomplete"},
        {3, "0,1,0,0,0,0,0,0,0,10,all,1,100,nan,180,1,93.9794000867",
         ":5: column 14 'lat_deg': nan is not allowed", "nan where the schema forbids it"},
    };
    for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        strcpy(text, header);
        for (int i = 0; i < 6; i++) {
            strcat(text, (int)i == cases[c].row ? cases[c].replace : rows[i]);
            strcat(text, "\n");
        }
        write_file(path, text);
        struct sph_reader *rd = sphr_open(path, &e);
        int st = rd ? sphr_next(rd, &all, &set, &e) : -1;
        if (!cases[c].want) {
            CHECK(st == 1 && set.n == 1 && set.s[0].nlat == 3 && set.s[0].nlon == 2, cases[c].what);
        } else {
            int ok = st == -1 && strstr(e.msg, cases[c].want) != NULL;
            if (!ok) printf("# got: %s\n", st == -1 ? e.msg : "(no error)");
            CHECK(ok, cases[c].what);
        }
        sphr_close(rd);
    }
    /* a waypoint split in two */
    strcpy(text, header);
    for (int i = 0; i < 6; i++)
        strcat(text, rows[i]), strcat(text, "\n");
    for (int i = 0; i < 6; i++) {
        char r1[128];
        snprintf(r1, sizeof r1, "1%s\n", rows[i] + 1);
        strcat(text, r1);
    }
    strcat(text, rows[0]);
    strcat(text, "\n");
    write_file(path, text);
    struct sph_reader *rd = sphr_open(path, &e);
    int s1 = sphr_next(rd, &all, &set, &e), s2 = sphr_next(rd, &all, &set, &e),
        s3 = sphr_next(rd, &all, &set, &e);
    CHECK(s1 == 1 && s2 == 1 && s3 == -1 && strstr(e.msg, ":14: waypoint 0 again"),
          "a waypoint whose rows come back later is refused");
    sphr_close(rd);
    write_file(path, header);
    rd = sphr_open(path, &e);
    CHECK(rd && sphr_next(rd, &all, &set, &e) == -1 && strstr(e.msg, "no sphere rows"),
          "an empty stream is an error");
    sphr_close(rd);
    set_free(&set);
    unlink(path);
}

int main(void)
{
    if (!mkdtemp(dir)) {
        CHECK(0, "a scratch directory");
        return check_done();
    }
    test_round_trip();
    test_grid_build();
    test_reader_errors();
    rmdir(dir);
    return check_done();
}
