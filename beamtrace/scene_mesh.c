/* scene_mesh: triangle-mesh buildings from STL (lib/stl) or Wavefront OBJ
 * (v and f lines; polygons fanned from their first corner).  A building
 * mesh must be closed (every edge shared by two triangles wound against each
 * other), so that it has an inside; it is turned to face outwards. */
#include "scene_int.h"

#include "num.h"
#include "stl.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* The words of one line (comments cut), in place. */
static int split(char *line, char **w, int max)
{
    char *h = strchr(line, '#');
    if (h) *h = '\0';
    int n = 0;
    for (char *p = line; *p;) {
        while (*p && isspace((unsigned char)*p))
            p++;
        if (!*p) break;
        if (n < max) w[n] = p;
        n++;
        while (*p && !isspace((unsigned char)*p))
            p++;
        if (*p) *p++ = '\0';
    }
    return n;
}

/* The vertex index of an f word ("i", "i/t", "i//n", "i/t/n"; negative:
 * counted back from the last v), 0-based; -1 if it is not one. */
static long obj_index(const char *w, long nv)
{
    size_t len = strcspn(w, "/");
    long long k;
    if (num_parse_int(w, len, &k) != NUM_OK || k == 0) return -1;
    k = k > 0 ? k - 1 : nv + k;
    return k >= 0 && k < nv ? (long)k : -1;
}

static int obj_read(const char *path, double scale, struct stl_mesh *m, struct err *e)
{
    memset(m, 0, sizeof *m);
    char *text = scene_read_text(path, e);
    if (!text) return -1;
    long cap_v = 0, cap_t = 0, line = 0;
    int st = 0;
    enum { MAXW = 256 };
    char *w[MAXW];
    long idx[MAXW];
    for (char *p = text, *nl; p && st == 0; p = nl ? nl + 1 : NULL) {
        line++;
        nl = strchr(p, '\n');
        if (nl) *nl = '\0';
        int n = split(p, w, MAXW);
        if (n == 0) continue;
        if (strcmp(w[0], "v") == 0) {
            if (n != 4 && n != 5) {
                st = err_set(e, "%s:%ld: 'v' takes x y z (and an optional w), not %d values", path,
                             line, n - 1);
                break;
            }
            double c[3];
            for (int j = 0; j < 3 && st == 0; j++)
                if (num_parse_double(w[1 + j], strlen(w[1 + j]), &c[j]) != NUM_OK ||
                    !isfinite(c[j]))
                    st = err_set(e, "%s:%ld: not a coordinate: '%.40s'", path, line, w[1 + j]);
            if (st) break;
            if (m->nv == cap_v)
                m->v = err_xrealloc(m->v, (size_t)(cap_v = cap_v ? 2 * cap_v : 256) * sizeof *m->v);
            for (int j = 0; j < 3; j++)
                m->v[m->nv][j] = c[j] * scale;
            m->nv++;
        } else if (strcmp(w[0], "f") == 0) {
            if (n < 4 || n > MAXW) {
                st = err_set(e, "%s:%ld: a face takes 3 to %d corners, not %d", path, line,
                             MAXW - 1, n - 1);
                break;
            }
            for (int k = 1; k < n && st == 0; k++)
                if ((idx[k] = obj_index(w[k], m->nv)) < 0)
                    st = err_set(e,
                                 "%s:%ld: corner %d '%.40s': not a vertex index (1 to %d, or -1 "
                                 "back)",
                                 path, line, k, w[k], m->nv);
            for (int k = 2; k + 1 < n && st == 0; k++) {
                if (m->nt == cap_t)
                    m->t = err_xrealloc(m->t,
                                        (size_t)(cap_t = cap_t ? 2 * cap_t : 256) * sizeof *m->t);
                m->t[m->nt][0] = (int)idx[1];
                m->t[m->nt][1] = (int)idx[k];
                m->t[m->nt][2] = (int)idx[k + 1];
                m->nt++;
            }
        } else if (strcmp(w[0], "vt") && strcmp(w[0], "vn") && strcmp(w[0], "vp") &&
                   strcmp(w[0], "g") && strcmp(w[0], "o") && strcmp(w[0], "s") &&
                   strcmp(w[0], "usemtl") && strcmp(w[0], "mtllib") && strcmp(w[0], "l") &&
                   strcmp(w[0], "p")) {
            st = err_set(e,
                         "%s:%ld: '%.40s': not an OBJ statement beamtrace reads (v, f; vt, vn, g, "
                         "o, s, usemtl, mtllib, l, p are passed over)",
                         path, line, w[0]);
        }
    }
    free(text);
    if (st == 0 && m->nt == 0) st = err_set(e, "%s: no faces", path);
    if (st) stl_free(m);
    return st;
}

struct vkey {
    double c[3];
    int i;
};

static int cmp_vkey(const void *a, const void *b)
{
    const struct vkey *p = a, *q = b;
    for (int j = 0; j < 3; j++)
        if (p->c[j] != q->c[j]) return p->c[j] < q->c[j] ? -1 : 1;
    return p->i - q->i;
}

/* Vertices at the same point become one (an OBJ may repeat them); the
 * triangles left with two corners alike are dropped. */
static void weld(struct stl_mesh *m)
{
    struct vkey *k = err_xrealloc(NULL, (size_t)m->nv * sizeof *k);
    int *to = err_xrealloc(NULL, (size_t)m->nv * sizeof *to);
    for (int i = 0; i < m->nv; i++) {
        memcpy(k[i].c, m->v[i], sizeof k[i].c);
        k[i].i = i;
    }
    qsort(k, (size_t)m->nv, sizeof *k, cmp_vkey);
    for (int r = 0; r < m->nv; r++)
        to[k[r].i] =
            r > 0 && cmp_vkey(&(struct vkey){{k[r].c[0], k[r].c[1], k[r].c[2]}, 0},
                              &(struct vkey){{k[r - 1].c[0], k[r - 1].c[1], k[r - 1].c[2]}, 0}) == 0
                ? to[k[r - 1].i]
                : k[r].i;
    int nt = 0;
    for (int t = 0; t < m->nt; t++) {
        int a = to[m->t[t][0]], b = to[m->t[t][1]], c = to[m->t[t][2]];
        if (a != b && b != c && c != a) {
            m->t[nt][0] = a, m->t[nt][1] = b, m->t[nt][2] = c;
            nt++;
        }
    }
    m->nt = nt;
    free(k);
    free(to);
}

struct edge {
    int lo, hi, dir; /* dir: +1 if the triangle runs lo -> hi */
};

static int cmp_edge(const void *a, const void *b)
{
    const struct edge *p = a, *q = b;
    if (p->lo != q->lo) return p->lo < q->lo ? -1 : 1;
    if (p->hi != q->hi) return p->hi < q->hi ? -1 : 1;
    return p->dir - q->dir;
}

/* Every edge in exactly two triangles, once each way. */
static int check_closed(const char *path, const struct stl_mesh *m, struct err *e)
{
    size_t ne = 3 * (size_t)m->nt;
    struct edge *ed = err_xrealloc(NULL, ne * sizeof *ed);
    for (int t = 0; t < m->nt; t++)
        for (int k = 0; k < 3; k++) {
            int a = m->t[t][k], b = m->t[t][(k + 1) % 3];
            ed[3 * (size_t)t + k] = (struct edge){a < b ? a : b, a < b ? b : a, a < b ? 1 : -1};
        }
    qsort(ed, ne, sizeof *ed, cmp_edge);
    int st = 0;
    for (size_t i = 0; i < ne && st == 0;) {
        size_t j = i;
        while (j < ne && ed[j].lo == ed[i].lo && ed[j].hi == ed[i].hi)
            j++;
        const double *a = m->v[ed[i].lo], *b = m->v[ed[i].hi];
        if (j - i != 2)
            st = err_set(e,
                         "%s: %s mesh: the edge (%g, %g, %g)-(%g, %g, %g) belongs to %d "
                         "triangle%s, not 2 (a building must be a closed surface)",
                         path, j - i == 1 ? "an open" : "a non-manifold", a[0], a[1], a[2], b[0],
                         b[1], b[2], (int)(j - i), j - i == 1 ? "" : "s");
        else if (ed[i].dir == ed[i + 1].dir)
            st = err_set(e,
                         "%s: the triangles at the edge (%g, %g, %g)-(%g, %g, %g) are wound "
                         "the same way (the mesh's orientation is inconsistent)",
                         path, a[0], a[1], a[2], b[0], b[1], b[2]);
        i = j;
    }
    free(ed);
    return st;
}

static int ends_with(const char *s, const char *ext)
{
    size_t n = strlen(s), k = strlen(ext);
    return n > k && strcasecmp(s + n - k, ext) == 0;
}

int mesh_load(const char *path, double scale, int bi, int mat, struct tris *tr, struct err *e)
{
    struct stl_mesh m;
    int st;
    if (ends_with(path, ".stl"))
        st = stl_read(path, scale, &m, e);
    else if (ends_with(path, ".obj"))
        st = obj_read(path, scale, &m, e);
    else
        return err_set(e, "%s: a mesh file is .stl or .obj", path);
    if (st) return -1;
    weld(&m);
    if (m.nt == 0) st = err_set(e, "%s: every face is degenerate", path);
    if (st == 0) st = check_closed(path, &m, e);
    double vol = st == 0 ? stl_signed_volume(&m) : 0;
    if (st == 0 && !(fabs(vol) > 0)) st = err_set(e, "%s: the mesh encloses no volume", path);
    if (st == 0) {
        int v0 = tr->nv, flip = vol < 0; /* wound inwards: turn every triangle */
        for (int i = 0; i < m.nv; i++)
            tris_vertex(tr, m.v[i][0], m.v[i][1], m.v[i][2]);
        for (int t = 0; t < m.nt; t++) {
            int a = v0 + m.t[t][0], b = v0 + m.t[t][flip ? 2 : 1], c = v0 + m.t[t][flip ? 1 : 2];
            tris_add(tr, a, b, c, SURF_FACADE, mat, bi);
            /* a roof faces up more than it faces sideways: slopes under 60 degrees */
            if (tris_normal(tr, tr->nt - 1).z > 0.5) tr->kind[tr->nt - 1] = SURF_ROOF;
        }
    }
    stl_free(&m);
    return st;
}
