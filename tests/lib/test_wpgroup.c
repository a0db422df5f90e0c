/* lib/wpgroup: rows grouped into waypoints, from streams in memory: where
 * each waypoint begins and ends, its columns from its first row, the line
 * of the next one, a waypoint that comes again, a waypoint column that
 * differs, bad records and bindings, an empty stream. */
#include "check.h"
#include "memsrc.h"
#include "wpgroup.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

static const char *const cols[] = {"t_s", "x_m", "z_m"};

/* A sphere/1 stream from rows "wp,t_s,x_m,z_m[,more]": the other columns
 * fixed (the schema requires them all), more fields added at the end. */
static const char *sphere(const char *rows)
{
    static char s[8192];
    size_t k = (size_t)snprintf(s, sizeof s,
                                "wp,t_s,x_m,y_m,z_m,heading_deg,pitch_deg,gamma_deg,V_mps,radius_m,"
                                "source,m,f_Hz,lat_deg,lon_deg,p_rms_Pa,spl_dB\n");
    while (*rows) {
        int n = (int)strcspn(rows, "\n"), c = 0, i = 0;
        for (; i < n && c < 3; i++) /* wp, t_s, x_m */
            c += rows[i] == ',';
        int z = (int)strcspn(rows + i, ",\n");
        k += (size_t)snprintf(s + k, sizeof s - k, "%.*s0,%.*s,0,0,0,10,20,all,1,30,0,0,1,94%.*s\n",
                              i, rows, z, rows + i, n - i - z, rows + i + z);
        rows += n + (rows[n] == '\n');
    }
    return s;
}

static struct rec_reader *open_str(struct src *src, const char *rows, const char *schema,
                                   struct err *e)
{
    const char *s = sphere(rows);
    *src = (struct src){s, strlen(s), 0, SIZE_MAX};
    return rec_open_fn(read_src, src, "w.csv", schema, 0, e);
}

/* The events of a whole stream as a string: B<wp>@<line> for a beginning,
 * r for a later row, E<wp>><next line> for an end, then 0 or -1. */
static int events(const char *csv, const char *why, char *out, size_t size, struct err *e)
{
    struct src src;
    struct rec_reader *r = open_str(&src, csv, "sphere/1", e);
    if (!r) return -1;
    struct wpgroup g;
    size_t k = 0;
    out[0] = 0;
    int st = wpgroup_bind(&g, r, cols, 3, why, e);
    while (st >= 0 && (st = wpgroup_next(&g, e)) > 0 && k < size) {
        if (st == WPGROUP_BEGIN)
            k += snprintf(out + k, size - k, "B%lld@%ld ", g.wp, g.line);
        else if (st == WPGROUP_ROW)
            k += snprintf(out + k, size - k, "r ");
        else
            k += snprintf(out + k, size - k, "E%lld>%ld ", g.wp, g.next_line);
    }
    if (st == 0 && k < size) snprintf(out + k, size - k, "0 nwp=%ld %g", g.nwp, g.v[1]);
    if (st == 0 && wpgroup_next(&g, e) != 0) st = -2;
    wpgroup_free(&g);
    rec_close(r);
    return st;
}

static void test_groups(void)
{
    struct err e;
    char ev[256];
    const char *s = "0,1,10,5\n0,1,10,5\n"
                    "1,2,20,5\n1,2,20,5\n1,2,20,5\n"
                    "3,4,40,5\n";
    CHECK(events(s, NULL, ev, sizeof ev, &e) == 0, "three waypoints: no error");
    CHECK_STR(ev, "B0@2 r E0>4 B1@4 r r E1>7 B3@7 E3>0 0 nwp=3 40",
              "each waypoint begins, has its rows and ends before the next one begins; "
              "the next one's line at an end, 0 at the stream's end; the last one's columns kept");
    CHECK(events("7,1,2,3\n", NULL, ev, sizeof ev, &e) == 0 &&
              strcmp(ev, "B7@2 E7>0 0 nwp=1 2") == 0,
          "one row: a waypoint that begins and ends");
    CHECK(events("", NULL, ev, sizeof ev, &e) == 0 && strcmp(ev, "0 nwp=0 0") == 0,
          "no rows: no waypoint, 0 at once");
    CHECK(events("5,1,2,3\n5,1,2,3\n2,1,2,3\n9,1,2,3\n", NULL, ev, sizeof ev, &e) == 0 &&
              strcmp(ev, "B5@2 r E5>4 B2@4 E2>5 B9@5 E9>0 0 nwp=3 2") == 0,
          "the indices need not increase");
}

static void test_again(void)
{
    struct err e;
    char ev[256];
    CHECK(events("0,1,2,3\n0,1,2,3\n1,2,2,3\n0,1,2,3\n", NULL, ev, sizeof ev, &e) == -1,
          "a waypoint that comes again: an error");
    CHECK_STR(e.msg,
              "w.csv:5: waypoint 0 again, after waypoint 1: the rows of a waypoint come together "
              "(its first rows at line 2)",
              "... naming its line, the waypoint before it and its first line");
    CHECK_STR(ev, "B0@2 r E0>4 B1@4 E1>5 ", "... after the end of the waypoint before it");
    char rows[1024] = "";
    for (int k = 0; k < 70; k++) /* more waypoints than the first allocation */
        snprintf(rows + strlen(rows), sizeof rows - strlen(rows), "%d,1,2,3\n", 100 - k);
    strcat(rows, "40,1,2,3\n");
    char big[4096];
    CHECK(events(rows, NULL, big, sizeof big, &e) == -1 &&
              strstr(e.msg, "w.csv:72: waypoint 40 again, after waypoint 31: the rows of a "
                            "waypoint come together (its first rows at line 62)"),
          "... found among many waypoints in decreasing order");
}

static void test_differs(void)
{
    struct err e;
    char ev[256];
    const char *s = "0,1,10,5\n0,1,10,5\n2,3,10,5\n2,3,10.5,5\n";
    CHECK(events(s, NULL, ev, sizeof ev, &e) == -1, "a waypoint column that differs: an error");
    CHECK_STR(e.msg,
              "w.csv:5: waypoint 2: column x_m = 10.5 here, 10 on the first row of the waypoint "
              "(line 4)",
              "... naming the file, line, waypoint, column, both values and the first row's line");
    CHECK_STR(ev, "B0@2 r E0>4 B2@4 ", "... after the rows before it");
    CHECK(events(s, "one source position a waypoint", ev, sizeof ev, &e) == -1, "with a why");
    CHECK_STR(e.msg,
              "w.csv:5: waypoint 2: column x_m = 10.5 here, 10 on the first row of the waypoint "
              "(line 4): one source position a waypoint",
              "... the why added to the message");
    CHECK(events("0,0.1,2,3\n0,0.30000000000000004,2,3\n", NULL, ev, sizeof ev, &e) == -1 &&
              strstr(e.msg, "column t_s = 0.30000000000000004 here, 0.1 on the first row"),
          "values shown to the digit that differs (round-trip)");
    CHECK(events("0,1,2,3\n0,1,2,3,4\n", NULL, ev, sizeof ev, &e) == -1 &&
              strstr(e.msg, "w.csv:3: 18 fields, expected 17"),
          "a bad record: the reader's error");
    CHECK(events("0,1,2,3\n1,1,2,inf\n", NULL, ev, sizeof ev, &e) == -1 &&
              strstr(e.msg, "w.csv:3: column 5 'z_m': outside") && strcmp(ev, "B0@2 ") == 0,
          "a waypoint column outside its range on the next waypoint's first row: the reader's "
          "error, before the end of the previous waypoint");
}

static void test_bind(void)
{
    struct err e;
    struct src src;
    struct rec_reader *r = open_str(&src, "0,1,2,3\n", "sphere/1", &e);
    struct wpgroup g;
    static const char *const bad[] = {"t_s", "speed_mps"};
    CHECK(r && wpgroup_bind(&g, r, bad, 2, NULL, &e) == -1 &&
              strstr(e.msg, "w.csv: column 'speed_mps' is not in schema 'sphere/1'"),
          "a column the schema lacks: a program error");
    CHECK(r && wpgroup_bind(&g, r, cols, WPGROUP_MAX_COLS + 1, NULL, &e) == -1 &&
              strstr(e.msg, "at most 16"),
          "more than WPGROUP_MAX_COLS columns");
    wpgroup_free(&g);
    rec_close(r);
    r = open_str(&src, "0,1,2,3\n", NULL, &e);
    CHECK(r && wpgroup_bind(&g, r, cols, 3, NULL, &e) == -1 &&
              strstr(e.msg, "column 'wp' is not in schema '(none)'"),
          "a reader without a schema: the columns cannot be looked up");
    wpgroup_free(&g);
    rec_close(r);
}

int main(void)
{
    test_groups();
    test_again();
    test_differs();
    test_bind();
    return check_done();
}
