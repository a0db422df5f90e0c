/* Unit tests of rec_bind_as: an input's columns bound with the unit and type
 * of the schema a program reads it as, a plain CSV (which declares none) too. */
#include "check.h"
#include "memsrc.h"
#include "rec.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* A plain CSV in memory, read as no schema in particular. */
static struct src src;
static struct rec_reader *open_text(const char *text)
{
    src = (struct src){text, strlen(text), 0, SIZE_MAX};
    struct err e;
    return rec_open_fn(read_src, &src, "t.csv", NULL, REC_CHECK_DECLARED, &e);
}

int main(void)
{
    static const char *const names[] = {"wp", "t_s", "x_m", "y_m", "z_m"};
    int h[5];
    struct err e;
    struct rec_reader *r = open_text("wp,t_s,x_m,y_m,z_m,extra\n3,1.5,10,20,30,x\n");
    CHECK(r && rec_bind_as(r, "waypoints/1", names, 5, REC_REQUIRED, h, &e) == 0,
          "a plain CSV binds as waypoints/1");
    CHECK(r && rec_next(r, &e) == 1 && rec_int(r, h[0]) == 3 && rec_num(r, h[1]) == 1.5 &&
              rec_num(r, h[4]) == 30,
          "wp an integer, the others numbers, as the schema has them");
    rec_close(r);
    r = open_text("wp,t_s,x_m,y_m\n3,1.5,10,20\n");
    CHECK(r && rec_bind_as(r, "waypoints/1", names, 5, REC_REQUIRED, h, &e) < 0 &&
              strstr(e.msg, "missing required column 'z_m'"),
          "a required column missing");
    rec_close(r);
    r = open_text("wp,t_s\n3,1.5\n");
    CHECK(r && rec_bind_as(r, "waypoints/1", names + 4, 1, 0, h, &e) == 0 && h[0] == -1,
          "an optional column absent: handle -1");
    static const char *const bad[] = {"f_rx_Hz"};
    CHECK(r && rec_bind_as(r, "waypoints/1", bad, 1, 0, h, &e) < 0 &&
              strstr(e.msg, "column 'f_rx_Hz' is not in schema 'waypoints/1'"),
          "a column the schema does not have is the program's error");
    rec_close(r);
    return check_done();
}
