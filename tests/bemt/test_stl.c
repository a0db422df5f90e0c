/* STL reading and writing: binary and ASCII copies, welding, degenerate
 * triangles, scale, and every malformed file with its message. */
#include "check.h"
#include "loft.h"
#include "naca.h"
#include "stl.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char scratch[3][512];

static const char *tmp_path(int i)
{
    const char *dir = getenv("TMPDIR");
    snprintf(scratch[i], sizeof scratch[i], "%s/test_stl.%ld.%d.stl", dir && *dir ? dir : "/tmp",
             (long)getpid(), i);
    return scratch[i];
}

static void put_text(const char *path, const char *text)
{
    FILE *fp = fopen(path, "wb");
    fputs(text, fp);
    fclose(fp);
}

static int same_mesh(const struct stl_mesh *a, const struct stl_mesh *b)
{
    return a->nv == b->nv && a->nt == b->nt &&
           memcmp(a->v, b->v, (size_t)a->nv * sizeof *a->v) == 0 &&
           memcmp(a->t, b->t, (size_t)a->nt * sizeof *a->t) == 0;
}

/* A small closed blade: two stations of a 21-point NACA 2412. */
static void small_blade(struct stl_mesh *m)
{
    static double x[21], y[21];
    struct err e;
    naca4_coords("2412", 21, x, y, &e);
    struct loft_station st[2] = {{0.3, 0.1, 0.2, x, y}, {0.6, 0.08, 0.1, x, y}};
    loft_blade(st, 2, 21, 1, m, &e);
}

static void copies(void)
{
    struct stl_mesh m, b, a, s;
    struct err e;
    small_blade(&m);
    const char *pb = tmp_path(0), *pa = tmp_path(1), *ps = tmp_path(2);
    CHECK(stl_write(pb, &m, 0, "small blade", &e) == 0, "binary written");
    CHECK(stl_write(pa, &m, 1, "small blade", &e) == 0, "ASCII written");
    CHECK(stl_write(ps, &m, 0, "solid small blade (a binary header)", &e) == 0,
          "binary with a 'solid' header written");
    CHECK(stl_read(pb, 1, &b, &e) == 0 && stl_read(pa, 1, &a, &e) == 0 &&
              stl_read(ps, 1, &s, &e) == 0,
          "the three read back");
    CHECK(b.nv == m.nv && b.nt == m.nt, "binary: every vertex and triangle back");
    int exact = b.nt == m.nt; /* welding renumbers: compare the corners */
    for (int t = 0; t < b.nt && exact; t++)
        for (int k = 0; k < 3; k++)
            for (int j = 0; j < 3; j++)
                exact &= b.v[b.t[t][k]][j] == (double)(float)m.v[m.t[t][k]][j];
    CHECK(exact, "binary: each triangle's corners as float, triangles in order");
    CHECK(same_mesh(&a, &b), "ASCII and binary read back identically");
    CHECK(same_mesh(&s, &b), "a binary header starting with 'solid' is still binary");
    struct stl_mesh mm;
    int scaled = stl_read(pb, 1e-3, &mm, &e) == 0 && mm.nv == b.nv;
    for (int i = 0; i < b.nv && scaled; i++)
        for (int j = 0; j < 3; j++)
            scaled &= mm.v[i][j] == b.v[i][j] * 1e-3;
    CHECK(scaled, "scale multiplies each coordinate");
    FILE *fp = fopen(pb, "rb");
    char head[81] = {0};
    CHECK(fp && fread(head, 1, 80, fp) == 80 && strcmp(head, "small blade") == 0,
          "the header is written, zero-padded");
    if (fp) fclose(fp);
    stl_free(&mm);

    stl_free(&b);
    /* truncated: not 84 + 50 N bytes any more */
    CHECK(truncate(pb, 84 + 50 * 3 + 17) == 0, "binary cut short");
    CHECK(stl_read(pb, 1, &b, &e) < 0 && strstr(e.msg, pb) && strstr(e.msg, "truncated"),
          "truncated binary: an error naming the file");
    printf("# %s\n", e.msg);
    /* a wrong count in the header, the size a whole number of records */
    CHECK(truncate(pb, 84 + 50 * 3) == 0, "binary cut at a record");
    printf("# a warning is expected on stderr:\n");
    fflush(stdout);
    CHECK(stl_read(pb, 1, &b, &e) == 0 && b.nt == 3, "header count wrong: the size is trusted");
    stl_free(&b);
    stl_free(&a);
    stl_free(&s);
    stl_free(&m);
    remove(pb);
    remove(pa);
    remove(ps);
}

#define TRI(a, b, c)                                                                               \
    "facet normal 0 0 1\n outer loop\n  vertex " a "\n  vertex " b "\n  vertex " c                 \
    "\n endloop\nendfacet\n"

static void ascii_forms(void)
{
    struct stl_mesh m;
    struct err e;
    const char *p = tmp_path(0);
    /* CRLF, exponents, two solids, -0, a degenerate triangle */
    /* clang-format off */
    put_text(p, "solid one\r\n"
                TRI("0 0 0", "1e0 0 0", "0 1E+0 0")
                "endsolid one\r\n"
                "solid two with a long name\n"
                TRI("-0 -0.0 0", "0 1 0", "0 0 1")
                TRI("1 0 0", "0.1e1 0 0", "0 0 1")
                "endsolid\n");
    /* clang-format on */
    CHECK(stl_read(p, 1, &m, &e) == 0, "CRLF, exponents and two solids read");
    CHECK(m.nt == 2, "the degenerate triangle (two corners alike) is dropped");
    CHECK(m.nv == 4, "-0 and +0 weld, 1e0 and 1 weld");
    stl_free(&m);

    /* clang-format off */
    put_text(p, "solid s\n"
                TRI("0 0 0", "1 0 0", "0 1 0")
                "facet normal 0 0 1\n outer loop\n"
                "  vertex 0 0 0\n  vertex 1 0 0\n  vertx 0 1 0\n");
    /* clang-format on */
    CHECK(stl_read(p, 1, &m, &e) < 0 && strstr(e.msg, p) &&
              strstr(e.msg, ":13: expected 'vertex', found 'vertx'"),
          "a bad keyword: the file and its line");
    printf("# %s\n", e.msg);
    put_text(p, "solid s\n" TRI("0 0 0", "1 0,5 0", "0 1 0") "endsolid s\n");
    CHECK(stl_read(p, 1, &m, &e) < 0 && strstr(e.msg, ":5: not a coordinate: '0,5'"),
          "a bad number: the file and its line");
    printf("# %s\n", e.msg);
    put_text(p, "solid s\n" TRI("0 0 0", "1 0 0", "0 1 0"));
    CHECK(stl_read(p, 1, &m, &e) < 0 && strstr(e.msg, "no 'endsolid'"), "no endsolid");
    put_text(p, "solid s\nendsolid s\n");
    CHECK(stl_read(p, 1, &m, &e) < 0 && strstr(e.msg, p) && strstr(e.msg, "no triangles"),
          "a solid without triangles");
    put_text(p, "hello world\n");
    CHECK(stl_read(p, 1, &m, &e) < 0 && strstr(e.msg, ":1: expected 'solid', found 'hello'"),
          "text that is not STL");
    put_text(p, "");
    CHECK(stl_read(p, 1, &m, &e) < 0 && strstr(e.msg, p) && strstr(e.msg, "empty file"),
          "an empty file");
    printf("# %s\n", e.msg);
    put_text(p, "\x01\x02\x03 binary junk");
    CHECK(stl_read(p, 1, &m, &e) < 0 && strstr(e.msg, "not an STL file"), "short binary junk");
    remove(p);
    CHECK(stl_read(p, 1, &m, &e) < 0 && strstr(e.msg, p) && strstr(e.msg, "No such file"),
          "a missing file");
    CHECK(stl_read("/", 1, &m, &e) < 0 && strstr(e.msg, "/: "), "a directory");
    printf("# %s\n", e.msg);
}

static void binary_forms(void)
{
    struct stl_mesh m;
    struct err e;
    const char *p = tmp_path(0);
    unsigned char rec[84 + 50] = {0};
    rec[80] = 1;
    float c[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
    memcpy(rec + 84, c, sizeof c); /* a little-endian machine, as is every target here */
    FILE *fp = fopen(p, "wb");
    fwrite(rec, 1, sizeof rec, fp);
    fclose(fp);
    CHECK(stl_read(p, 1, &m, &e) == 0 && m.nt == 1 && m.nv == 3 && m.v[1][0] == 1,
          "a one-triangle binary file");
    stl_free(&m);
    c[4] = 1.0f / 0.0f;
    memcpy(rec + 84, c, sizeof c);
    fp = fopen(p, "wb");
    fwrite(rec, 1, sizeof rec, fp);
    fclose(fp);
    CHECK(stl_read(p, 1, &m, &e) < 0 && strstr(e.msg, "triangle 1: a corner is not finite"),
          "a non-finite corner: the triangle named");
    CHECK(stl_read(p, 0, &m, &e) < 0 && strstr(e.msg, "scale"), "a zero scale is refused");
    remove(p);
}

int main(void)
{
    copies();
    ascii_forms();
    binary_forms();
    return check_done();
}
