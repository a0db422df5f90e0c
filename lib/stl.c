/* stl: STL triangle meshes, ASCII or binary. */
#include "stl.h"

#include "afile.h"
#include "num.h"

#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { STL_HEADER = 80, STL_RECORD = 50 };

/* The raw triangles of a file before welding: float corners, as stored. */
struct soup {
    float (*c)[9];
    long n, cap;
};

static void soup_add(struct soup *s, const float c[9])
{
    if (s->n == s->cap) {
        s->cap = s->cap ? 2 * s->cap : 1024;
        s->c = err_xrealloc(s->c, (size_t)s->cap * sizeof *s->c);
    }
    memcpy(s->c[s->n++], c, sizeof *s->c);
}

static int read_file(const char *path, unsigned char **buf, size_t *size, struct err *e)
{
    FILE *fp = fopen(path, "rb");
    if (!fp) return err_set(e, "%s: %s", path, strerror(errno));
    size_t cap = 1 << 16, n = 0;
    unsigned char *b = err_xrealloc(NULL, cap + 1);
    size_t got;
    while ((got = fread(b + n, 1, cap - n, fp)) > 0) {
        n += got;
        if (n == cap) b = err_xrealloc(b, (cap *= 2) + 1);
    }
    int bad = ferror(fp) ? errno : 0;
    fclose(fp);
    if (bad) {
        free(b);
        return err_set(e, "%s: %s", path, strerror(bad));
    }
    b[n] = '\0'; /* the ASCII parser reads a C string */
    *buf = b;
    *size = n;
    return 0;
}

static uint32_t get_u32(const unsigned char *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static float get_f32(const unsigned char *p)
{
    uint32_t u = get_u32(p);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* Text as an ASCII STL holds it: printable bytes and white space only. */
static int looks_ascii(const unsigned char *b, size_t n)
{
    for (size_t i = 0; i < n; i++)
        if (b[i] < 0x20
                ? !(b[i] == '\t' || b[i] == '\n' || b[i] == '\r' || b[i] == '\f' || b[i] == '\v')
                : b[i] == 0x7f)
            return 0;
    return 1;
}

static int parse_binary(const char *path, const unsigned char *b, size_t size, struct soup *s,
                        struct err *e)
{
    uint32_t n = get_u32(b + STL_HEADER);
    unsigned long long need = 84 + (unsigned long long)STL_RECORD * n;
    /* a size that disagrees with the count is a file cut short (or padded),
     * whether or not it ends on a whole record: reading what is there would
     * take part of a mesh for the whole */
    if (size != need)
        return err_set(e,
                       "%s: truncated or corrupt binary STL: its header counts %lu triangles, "
                       "which need %llu bytes; the file holds %llu",
                       path, (unsigned long)n, need, (unsigned long long)size);
    long have = (long)n;
    for (long i = 0; i < have; i++) {
        const unsigned char *rec = b + 84 + (size_t)i * STL_RECORD + 12; /* past the normal */
        float c[9];
        for (int k = 0; k < 9; k++)
            c[k] = get_f32(rec + 4 * k);
        for (int k = 0; k < 9; k++)
            if (!isfinite(c[k]))
                return err_set(e, "%s: triangle %ld: a corner is not finite", path, i + 1);
        soup_add(s, c);
    }
    return 0;
}

/* The ASCII tokenizer: white-space separated words, with their line. */
struct lexer {
    const char *p;
    long line;
    char word[64];
};

/* Next word into lx->word (truncated); 0 at the end of the text. */
static int next_word(struct lexer *lx)
{
    for (; *lx->p == ' ' || *lx->p == '\t' || *lx->p == '\r' || *lx->p == '\n' || *lx->p == '\f' ||
           *lx->p == '\v';
         lx->p++)
        if (*lx->p == '\n') lx->line++;
    if (!*lx->p) return 0;
    size_t n = 0;
    for (; *lx->p && !strchr(" \t\r\n\f\v", *lx->p); lx->p++)
        if (n + 1 < sizeof lx->word) lx->word[n++] = *lx->p;
    lx->word[n] = '\0';
    return 1;
}

static void skip_line(struct lexer *lx)
{
    while (*lx->p && *lx->p != '\n')
        lx->p++;
}

static int expect(struct lexer *lx, const char *path, const char *want, struct err *e)
{
    if (!next_word(lx))
        return err_set(e, "%s:%ld: the file ends where '%s' should be", path, lx->line, want);
    if (strcmp(lx->word, want) != 0)
        return err_set(e, "%s:%ld: expected '%s', found '%s'", path, lx->line, want, lx->word);
    return 0;
}

static int read_float(struct lexer *lx, const char *path, float *out, struct err *e)
{
    double d;
    if (!next_word(lx)) return err_set(e, "%s:%ld: the file ends inside a vertex", path, lx->line);
    if (num_parse_double(lx->word, strlen(lx->word), &d) != NUM_OK || !isfinite(d) ||
        fabs(d) > 3.4e38)
        return err_set(e, "%s:%ld: not a coordinate: '%s'", path, lx->line, lx->word);
    *out = (float)d; /* STL is single precision: ASCII and binary copies weld alike */
    return 0;
}

/* facet normal n n n / outer loop / vertex x y z (3) / endloop / endfacet,
 * with lx->word == "facet" on entry. */
static int parse_facet(struct lexer *lx, const char *path, struct soup *s, struct err *e)
{
    float c[9], nrm;
    if (expect(lx, path, "normal", e)) return -1;
    for (int k = 0; k < 3; k++)
        if (read_float(lx, path, &nrm, e)) /* checked, then ignored */
            return -1;
    if (expect(lx, path, "outer", e) || expect(lx, path, "loop", e)) return -1;
    for (int k = 0; k < 3; k++) {
        if (expect(lx, path, "vertex", e)) return -1;
        for (int j = 0; j < 3; j++)
            if (read_float(lx, path, &c[3 * k + j], e)) return -1;
    }
    if (expect(lx, path, "endloop", e) || expect(lx, path, "endfacet", e)) return -1;
    soup_add(s, c);
    return 0;
}

/* One or more "solid name ... endsolid name" blocks. */
static int parse_ascii(const char *path, const char *text, struct soup *s, struct err *e)
{
    struct lexer lx = {text, 1, ""};
    int in_solid = 0;
    while (next_word(&lx)) {
        if (!in_solid && strcmp(lx.word, "solid") == 0) {
            skip_line(&lx); /* the name */
            in_solid = 1;
        } else if (in_solid && strcmp(lx.word, "endsolid") == 0) {
            skip_line(&lx);
            in_solid = 0;
        } else if (in_solid && strcmp(lx.word, "facet") == 0) {
            if (parse_facet(&lx, path, s, e)) return -1;
        } else {
            return err_set(e, "%s:%ld: expected '%s', found '%s'", path, lx.line,
                           in_solid ? "facet' or 'endsolid" : "solid", lx.word);
        }
    }
    if (in_solid)
        return err_set(e, "%s:%ld: the file ends inside a solid (no 'endsolid')", path, lx.line);
    return 0;
}

/* -0 and +0 are one coordinate; everything else welds by its exact bits. */
static uint32_t weld_bits(float f)
{
    uint32_t u;
    if (f == 0) f = 0;
    memcpy(&u, &f, sizeof u);
    return u;
}

static uint64_t hash_corner(const uint32_t k[3])
{
    uint64_t h = 1469598103934665603u;
    for (int i = 0; i < 3; i++) {
        h ^= k[i];
        h *= 1099511628211u;
        h ^= h >> 29;
    }
    return h;
}

/* Welds the soup into m: vertices numbered in order of first appearance, so
 * the result depends on the file only. */
static void weld(const struct soup *s, double scale, struct stl_mesh *m)
{
    size_t cap = 16;
    while (cap < 6 * (size_t)s->n)
        cap *= 2;
    int *slot = err_xrealloc(NULL, cap * sizeof *slot);
    memset(slot, 0xff, cap * sizeof *slot); /* -1: empty */
    uint32_t(*key)[3] = err_xrealloc(NULL, 3 * (size_t)s->n * sizeof *key);
    m->v = err_xrealloc(NULL, 3 * (size_t)s->n * sizeof *m->v);
    m->t = err_xrealloc(NULL, (size_t)s->n * sizeof *m->t);
    m->nv = m->nt = 0;
    for (long i = 0; i < s->n; i++) {
        int idx[3];
        for (int k = 0; k < 3; k++) {
            uint32_t b[3];
            for (int j = 0; j < 3; j++)
                b[j] = weld_bits(s->c[i][3 * k + j]);
            size_t h = (size_t)hash_corner(b) & (cap - 1);
            while (slot[h] >= 0 && memcmp(key[slot[h]], b, sizeof b) != 0)
                h = (h + 1) & (cap - 1);
            if (slot[h] < 0) {
                slot[h] = m->nv;
                memcpy(key[m->nv], b, sizeof b);
                for (int j = 0; j < 3; j++)
                    m->v[m->nv][j] = (double)s->c[i][3 * k + j] * scale;
                m->nv++;
            }
            idx[k] = slot[h];
        }
        if (idx[0] != idx[1] && idx[1] != idx[2] && idx[2] != idx[0])
            memcpy(m->t[m->nt++], idx, sizeof idx);
    }
    free(slot);
    free(key);
}

void stl_bounds(const struct stl_mesh *m, double lo[3], double hi[3])
{
    for (int j = 0; j < 3; j++) {
        lo[j] = HUGE_VAL;
        hi[j] = -HUGE_VAL;
    }
    for (int i = 0; i < m->nv; i++)
        for (int j = 0; j < 3; j++) {
            lo[j] = fmin(lo[j], m->v[i][j]);
            hi[j] = fmax(hi[j], m->v[i][j]);
        }
}

/* Binary iff the size is 84 + 50 N; a file that is not text is binary too,
 * so that a cut-off binary file says so rather than failing as ASCII. */
static int parse_any(const char *path, const unsigned char *b, size_t size, struct soup *s,
                     struct err *e)
{
    if (size == 0) return err_set(e, "%s: empty file", path);
    if (size >= 84 && size == 84 + 50 * (uint64_t)get_u32(b + STL_HEADER))
        return parse_binary(path, b, size, s, e);
    if (looks_ascii(b, size)) return parse_ascii(path, (const char *)b, s, e);
    if (size < 84)
        return err_set(e, "%s: not an STL file (%lu bytes: too short for binary, not text)", path,
                       (unsigned long)size);
    return parse_binary(path, b, size, s, e);
}

int stl_read(const char *path, double scale, struct stl_mesh *m, struct err *e)
{
    memset(m, 0, sizeof *m);
    if (!(scale > 0) || !isfinite(scale))
        return err_set(e, "%s: scale %g: must be positive", path, scale);
    unsigned char *buf = NULL;
    size_t size = 0;
    if (read_file(path, &buf, &size, e)) return -1;
    struct soup s = {NULL, 0, 0};
    int st = parse_any(path, buf, size, &s, e);
    free(buf);
    if (st == 0 && s.n == 0) st = err_set(e, "%s: no triangles", path);
    if (st == 0) {
        weld(&s, scale, m);
        if (m->nt == 0) {
            stl_free(m);
            st = err_set(e, "%s: every triangle is degenerate", path);
        }
    }
    free(s.c);
    return st;
}

/* The facet normal of the corners as float, written for other programs
 * (readers here ignore it). */
static void facet_normal(const float c[9], float n[3])
{
    double u[3], w[3], d[3];
    for (int j = 0; j < 3; j++) {
        u[j] = (double)c[3 + j] - c[j];
        w[j] = (double)c[6 + j] - c[j];
    }
    d[0] = u[1] * w[2] - u[2] * w[1];
    d[1] = u[2] * w[0] - u[0] * w[2];
    d[2] = u[0] * w[1] - u[1] * w[0];
    double len = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int j = 0; j < 3; j++)
        n[j] = len > 0 ? (float)(d[j] / len) : 0.0f;
}

static void corners(const struct stl_mesh *m, int t, float c[9])
{
    for (int k = 0; k < 3; k++)
        for (int j = 0; j < 3; j++)
            c[3 * k + j] = (float)m->v[m->t[t][k]][j];
}

static void put_u32(unsigned char *p, uint32_t u)
{
    for (int i = 0; i < 4; i++)
        p[i] = (unsigned char)(u >> (8 * i));
}

static void put_f32(unsigned char *p, float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    put_u32(p, u);
}

static int write_binary(FILE *fp, const struct stl_mesh *m, const char *header)
{
    unsigned char head[84] = {0}, rec[STL_RECORD];
    size_t hl = header ? strlen(header) : 0;
    memcpy(head, header ? header : "", hl < STL_HEADER ? hl : STL_HEADER);
    put_u32(head + STL_HEADER, (uint32_t)m->nt);
    if (fwrite(head, 1, sizeof head, fp) != sizeof head) return -1;
    for (int t = 0; t < m->nt; t++) {
        float c[9], n[3];
        corners(m, t, c);
        facet_normal(c, n);
        memset(rec, 0, sizeof rec);
        for (int j = 0; j < 3; j++)
            put_f32(rec + 4 * j, n[j]);
        for (int k = 0; k < 9; k++)
            put_f32(rec + 12 + 4 * k, c[k]);
        if (fwrite(rec, 1, sizeof rec, fp) != sizeof rec) return -1;
    }
    return 0;
}

/* %.9g gives every float back exactly, so ASCII and binary copies weld to
 * the same mesh. */
static int write_ascii(FILE *fp, const struct stl_mesh *m, const char *name)
{
    if (fprintf(fp, "solid %s\n", name) < 0) return -1;
    for (int t = 0; t < m->nt; t++) {
        float c[9], n[3];
        corners(m, t, c);
        facet_normal(c, n);
        fprintf(fp, "  facet normal %.9g %.9g %.9g\n    outer loop\n", n[0], n[1], n[2]);
        for (int k = 0; k < 3; k++)
            fprintf(fp, "      vertex %.9g %.9g %.9g\n", c[3 * k], c[3 * k + 1], c[3 * k + 2]);
        if (fprintf(fp, "    endloop\n  endfacet\n") < 0) return -1;
    }
    return fprintf(fp, "endsolid %s\n", name) < 0 ? -1 : 0;
}

/* The solid name on one line, without the white space that ends a word. */
static void solid_name(const char *header, char *out, size_t n)
{
    size_t k = 0;
    for (const char *p = header ? header : ""; *p && k + 1 < n; p++)
        out[k++] = (*p == '\n' || *p == '\r' || *p == '\t') ? ' ' : *p;
    out[k] = '\0';
}

int stl_write(const char *path, const struct stl_mesh *m, int ascii, const char *header,
              struct err *e)
{
    /* a temporary renamed over path: a full disk leaves no truncated mesh */
    struct afile out;
    if (afile_open(&out, path, e)) return -1;
    if (ascii) {
        char name[256];
        solid_name(header, name, sizeof name);
        write_ascii(out.fp, m, name);
    } else {
        write_binary(out.fp, m, header);
    }
    return afile_close(&out, e); /* a failed write left the stream's error set */
}

void stl_free(struct stl_mesh *m)
{
    free(m->v);
    free(m->t);
    m->v = NULL;
    m->t = NULL;
    m->nv = m->nt = 0;
}

double stl_signed_volume(const struct stl_mesh *m)
{
    double v = 0;
    for (int t = 0; t < m->nt; t++) {
        const double *a = m->v[m->t[t][0]], *b = m->v[m->t[t][1]], *c = m->v[m->t[t][2]];
        v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
             a[2] * (b[0] * c[1] - b[1] * c[0]);
    }
    return v / 6;
}
