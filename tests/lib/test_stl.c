/* STL reading and writing: binary and ASCII copies, welding, degenerate
 * triangles, scale, volume and bounds, and every malformed file with its
 * message. */
#include "check.h"
#include "stl.h"

#include <math.h>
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

/* A small closed mesh whose corners are not round numbers: a latitude-longitude
 * sphere of radius 0.3 m about (0.1, 0.2, -0.05), 6 bands of 8, wound outwards. */
static void small_sphere(struct stl_mesh *m)
{
    enum { NLAT = 6, NLON = 8 };
    m->nv = 2 + (NLAT - 1) * NLON;
    m->nt = 2 * NLON * (NLAT - 1);
    m->v = malloc((size_t)m->nv * sizeof *m->v);
    m->t = malloc((size_t)m->nt * sizeof *m->t);
    const double c[3] = {0.1, 0.2, -0.05}, r = 0.3;
    for (int j = 0; j < 3; j++) {
        m->v[0][j] = c[j] + (j == 2 ? -r : 0); /* south pole */
        m->v[1][j] = c[j] + (j == 2 ? r : 0);  /* north pole */
    }
    for (int a = 1; a < NLAT; a++)
        for (int b = 0; b < NLON; b++) {
            double lat = -M_PI / 2 + M_PI * a / NLAT, lon = 2 * M_PI * b / NLON;
            double *v = m->v[2 + (a - 1) * NLON + b];
            v[0] = c[0] + r * cos(lat) * cos(lon);
            v[1] = c[1] + r * cos(lat) * sin(lon);
            v[2] = c[2] + r * sin(lat);
        }
    int t = 0;
#define RING(a, b) (2 + ((a)-1) * NLON + ((b) % NLON))
    for (int b = 0; b < NLON; b++) {
        int *s = m->t[t++], *n = m->t[t++];
        s[0] = 0, s[1] = RING(1, b + 1), s[2] = RING(1, b);
        n[0] = 1, n[1] = RING(NLAT - 1, b), n[2] = RING(NLAT - 1, b + 1);
        for (int a = 1; a + 1 < NLAT; a++) {
            int *p = m->t[t++], *q = m->t[t++];
            p[0] = RING(a, b), p[1] = RING(a, b + 1), p[2] = RING(a + 1, b + 1);
            q[0] = RING(a, b), q[1] = RING(a + 1, b + 1), q[2] = RING(a + 1, b);
        }
    }
#undef RING
}

/* The closed form of the mesh's volume: each triangle with the centre is a
 * tetrahedron; the sum must be below the sphere's 4/3 pi r^3 and positive. */
static void geometry(void)
{
    struct stl_mesh m;
    small_sphere(&m);
    double vol = stl_signed_volume(&m), want = 0;
    for (int t = 0; t < m.nt; t++) {
        const double *a = m.v[m.t[t][0]], *b = m.v[m.t[t][1]], *c = m.v[m.t[t][2]];
        double u[3], w[3], d[3];
        for (int j = 0; j < 3; j++) {
            double o = j == 0 ? 0.1 : j == 1 ? 0.2 : -0.05;
            u[j] = b[j] - a[j], w[j] = c[j] - a[j], d[j] = a[j] - o;
        }
        want += (d[0] * (u[1] * w[2] - u[2] * w[1]) - d[1] * (u[0] * w[2] - u[2] * w[0]) +
                 d[2] * (u[0] * w[1] - u[1] * w[0])) /
                6;
    }
    CHECK_NEAR(vol, want, 1e-15, "signed volume: the same about the origin as about the centre");
    CHECK(vol > 0 && vol < 4.0 / 3 * M_PI * 0.027, "outward winding: 0 < volume < the sphere's");
    double lo[3], hi[3];
    stl_bounds(&m, lo, hi);
    CHECK(lo[2] == -0.05 - 0.3 && hi[2] == -0.05 + 0.3, "bounds: the poles in z");
    CHECK_NEAR(hi[0], 0.1 + 0.3, 1e-15, "bounds: the equator in x");
    stl_free(&m);
    struct stl_mesh empty = {0};
    stl_bounds(&empty, lo, hi);
    CHECK(lo[0] > hi[0], "bounds of an empty mesh: lo > hi");
}

static void copies(void)
{
    struct stl_mesh m, b, a, s;
    struct err e;
    small_sphere(&m);
    const char *pb = tmp_path(0), *pa = tmp_path(1), *ps = tmp_path(2);
    CHECK(stl_write(pb, &m, 0, "small sphere", &e) == 0, "binary written");
    CHECK(stl_write(pa, &m, 1, "small sphere", &e) == 0, "ASCII written");
    CHECK(stl_write(ps, &m, 0, "solid small sphere (a binary header)", &e) == 0,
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
    CHECK(fp && fread(head, 1, 80, fp) == 80 && strcmp(head, "small sphere") == 0,
          "the header is written, zero-padded");
    if (fp) fclose(fp);
    stl_free(&mm);

    stl_free(&b);
    /* truncated: not 84 + 50 N bytes any more */
    CHECK(truncate(pb, 84 + 50 * 3 + 17) == 0, "binary cut short");
    CHECK(stl_read(pb, 1, &b, &e) < 0 && strstr(e.msg, pb) && strstr(e.msg, "truncated"),
          "truncated binary: an error naming the file");
    printf("# %s\n", e.msg);
    /* cut at a record: the size is 84 + 50 N' for an N' below the count */
    CHECK(truncate(pb, 84 + 50 * 3) == 0, "binary cut at a record");
    char want[128];
    snprintf(want, sizeof want, "counts %d triangles, which need %d bytes; the file holds %d", m.nt,
             84 + 50 * m.nt, 84 + 50 * 3);
    CHECK(stl_read(pb, 1, &b, &e) < 0 && strstr(e.msg, pb) && strstr(e.msg, want) && b.nt == 0,
          "cut at a record: an error naming the file, the bytes expected and found");
    printf("# %s\n", e.msg);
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
    /* a count of 0xFFFFFFFF over one record: an error, not one triangle read */
    c[4] = 0;
    memcpy(rec + 84, c, sizeof c);
    memset(rec + 80, 0xff, 4);
    fp = fopen(p, "wb");
    fwrite(rec, 1, sizeof rec, fp);
    fclose(fp);
    CHECK(stl_read(p, 1, &m, &e) < 0 && strstr(e.msg, p) &&
              strstr(e.msg, "counts 4294967295 triangles, which need 214748364834 bytes; the "
                            "file holds 134"),
          "a count of 0xFFFFFFFF: an error with the bytes expected and found");
    printf("# %s\n", e.msg);
    /* a file of 100 triangles 3 % short: 3 records (150 bytes) missing */
    unsigned char big[84 + 50 * 100] = {0};
    big[80] = 100;
    for (int t = 0; t < 100; t++) {
        float tc[12] = {0, 0, 1, (float)t, 0, 0, (float)t + 1, 0, 0, (float)t, 1, 0};
        memcpy(big + 84 + 50 * t, tc, sizeof tc);
    }
    fp = fopen(p, "wb");
    fwrite(big, 1, sizeof big - 150, fp);
    fclose(fp);
    CHECK(stl_read(p, 1, &m, &e) < 0 && strstr(e.msg, p) &&
              strstr(e.msg, "which need 5084 bytes; the file holds 4934"),
          "3 percent short at a record boundary: an error, not 97 triangles read");
    fp = fopen(p, "wb");
    fwrite(big, 1, sizeof big, fp);
    fclose(fp);
    CHECK(stl_read(p, 1, &m, &e) == 0 && m.nt == 100, "the same file whole: 100 triangles");
    stl_free(&m);
    remove(p);
}

int main(void)
{
    geometry();
    copies();
    ascii_forms();
    binary_forms();
    return check_done();
}
