/* rxset: receivers by position.  See rxset.h. */
#include "rxset.h"

#include "err.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

const char *const surface_names[SURF_COUNT] = {"ground", "roof", "facade", "free"};

int surface_parse(const char *s)
{
    for (int i = 0; i < SURF_COUNT; i++)
        if (strcmp(s, surface_names[i]) == 0) return i;
    return -1;
}

/* The bits of x, with -0 made +0 so that equal numbers hash alike. */
static uint64_t bits(double x)
{
    uint64_t u;
    if (x == 0) x = 0;
    memcpy(&u, &x, sizeof u);
    return u;
}

static size_t hash(double x, double y, double z)
{
    uint64_t h = bits(x) * 0x9e3779b97f4a7c15u;
    h = (h ^ (h >> 29) ^ bits(y)) * 0xbf58476d1ce4e5b9u;
    h = (h ^ (h >> 31) ^ bits(z)) * 0x94d049bb133111ebu;
    return (size_t)(h ^ (h >> 32));
}

int rxset_find(const struct rxset *s, double x, double y, double z)
{
    if (!s->nslot) return -1;
    for (size_t k = hash(x, y, z) & (s->nslot - 1);; k = (k + 1) & (s->nslot - 1)) {
        int i = s->slot[k];
        if (i < 0) return -1;
        if (s->x[i] == x && s->y[i] == y && s->z[i] == z) return i;
    }
}

static void place(struct rxset *s, int i)
{
    size_t k = hash(s->x[i], s->y[i], s->z[i]) & (s->nslot - 1);
    while (s->slot[k] >= 0)
        k = (k + 1) & (s->nslot - 1);
    s->slot[k] = i;
}

int rxset_add(struct rxset *s, double x, double y, double z, int surface, long line)
{
    if (s->n == s->cap) {
        s->cap = s->cap ? 2 * s->cap : 1024;
        size_t c = (size_t)s->cap;
        s->x = err_xrealloc(s->x, c * sizeof *s->x);
        s->y = err_xrealloc(s->y, c * sizeof *s->y);
        s->z = err_xrealloc(s->z, c * sizeof *s->z);
        s->surf = err_xrealloc(s->surf, c * sizeof *s->surf);
        s->line = err_xrealloc(s->line, c * sizeof *s->line);
    }
    int i = s->n++;
    s->x[i] = x, s->y[i] = y, s->z[i] = z;
    s->surf[i] = (unsigned char)surface;
    s->line[i] = line;
    if (2 * (size_t)s->n > s->nslot) { /* load at most 1/2 */
        s->nslot = s->nslot ? 2 * s->nslot : 4096;
        s->slot = err_xrealloc(s->slot, s->nslot * sizeof *s->slot);
        memset(s->slot, 0xff, s->nslot * sizeof *s->slot);
        for (int j = 0; j < s->n; j++)
            place(s, j);
    } else {
        place(s, i);
    }
    return i;
}

void rxset_free(struct rxset *s)
{
    free(s->x);
    free(s->y);
    free(s->z);
    free(s->surf);
    free(s->line);
    free(s->slot);
    memset(s, 0, sizeof *s);
}
