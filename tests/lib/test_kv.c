/* Unit tests of lib/kv: values, repeated keys, paths and messages. */
#include "check.h"
#include "kv.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *write_tmp(const char *dir, const char *name, const char *text)
{
    static char path[512];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "w");
    fputs(text, f);
    fclose(f);
    return path;
}

int main(void)
{
    char dir[] = "/tmp/test_kv.XXXXXX";
    if (!mkdtemp(dir)) return 1;
    struct err e;
    const char *scene = "# a scene\n"
                        "name = \"two boxes\"   # with a comment\n"
                        "box_m = 0 0 10 10 30\n"
                        "box_m = 20 0 30 10 45.5\n"
                        "ground_dem = dem/terrain.asc\n"
                        "receiver_region_m = -600 600 -300 300\n";
    const char *path = write_tmp(dir, "a.scene", scene);
    struct kv *kv = kv_load(path, "scene/1", &e);
    CHECK(kv != NULL, "a scene file loads");
    if (kv) {
        CHECK_STR(kv_str(kv, "name", 0, 0), "two boxes", "a quoted value with spaces");
        CHECK(kv_lines(kv, "box_m") == 2, "a repeated key keeps each line");
        CHECK(kv_num(kv, "box_m", 1, 4) == 45.5, "value 5 of the second box");
        CHECK(kv_line(kv, "box_m", 1) == 4, "line of the second box");
        CHECK(kv_count(kv, "receiver_region_m", 0) == 4, "four values");
        CHECK(kv_lines(kv, "mesh") == 0 && kv_str(kv, "mesh", 0, 0) == NULL, "absent key");
        char buf[600], want[600];
        snprintf(want, sizeof want, "%s/dem/terrain.asc", dir);
        CHECK_STR(kv_path(kv, "ground_dem", 0, 0, buf, sizeof buf), want,
                  "a path is relative to the key file");
        kv_error(kv, "box_m", &e, "height %g is below the ground", -1.0);
        char msg[700];
        snprintf(msg, sizeof msg, "%s:3: box_m: height -1 is below the ground", path);
        CHECK_STR(e.msg, msg, "kv_error names the file and line");
        kv_free(kv);
    }
    /* thousands of lines of one key, interleaved with another: each in order,
     * with its own line number (the lines of a key are indexed once loaded) */
    size_t big = 20000 * 48;
    char *text = malloc(big), *q = text;
    for (int i = 0; i < 20000; i++)
        q += sprintf(q, i % 2 ? "box_m = %d 0 1 1 5\n" : "polygon_m = %d 0 0 1 0 1 1\n", i);
    path = write_tmp(dir, "many.scene", text);
    free(text);
    kv = kv_load(path, "scene/1", &e);
    int order = kv && kv_lines(kv, "box_m") == 10000 && kv_lines(kv, "polygon_m") == 10000;
    for (int i = 0; order && i < 10000; i++)
        order = kv_num(kv, "box_m", i, 0) == 2 * i + 1 && kv_line(kv, "box_m", i) == 2 * i + 2 &&
                kv_num(kv, "polygon_m", i, 0) == 2 * i && kv_count(kv, "polygon_m", i) == 7;
    CHECK(order, "10000 lines each of two interleaved keys: each in order, with its line");
    CHECK(kv && kv_str(kv, "box_m", 10000, 0) == NULL && kv_line(kv, "box_m", -1) == 0,
          "past the last line of a key: nothing");
    kv_free(kv);
    path = write_tmp(dir, "b.scene", "box_m = 0 0 10 10\n");
    CHECK(!kv_load(path, "scene/1", &e) && strstr(e.msg, ":1: key 'box_m' takes 5 values, not 4"),
          "a box with four values is refused");
    path = write_tmp(dir, "c.scene", "box_m = 0 0 10 10 nan\n");
    CHECK(!kv_load(path, "scene/1", &e) && strstr(e.msg, "value 5 is nan"), "nan is refused");
    path = write_tmp(dir, "d.scene", "box_m = 0 0 10 10 1e999\n");
    CHECK(!kv_load(path, "scene/1", &e) && strstr(e.msg, "out of range"), "overflow is refused");
    CHECK(!kv_load("/nonexistent/x.scene", "scene/1", &e) && strstr(e.msg, "No such file"),
          "a missing file is reported");
    CHECK(!kv_load(path, "ground/1", &e) && strstr(e.msg, "not a key-file schema"),
          "a stream schema is not a key schema");
    char cmd[600];
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    CHECK(system(cmd) == 0, "clean up");
    return check_done();
}
