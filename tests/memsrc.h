/* memsrc.h: a rec_readfn over a string in memory, `chunk` bytes at a time at
 * most (SIZE_MAX: as much as asked), for the reader's tests. */
#ifndef VTOL_MEMSRC_H
#define VTOL_MEMSRC_H

#include <string.h>
#include <sys/types.h>

struct src {
    const char *s;
    size_t len, pos, chunk;
};

static inline ssize_t read_src(void *ctx, char *buf, size_t n)
{
    struct src *src = ctx;
    size_t k = src->len - src->pos;
    if (k > src->chunk) k = src->chunk;
    if (k > n) k = n;
    memcpy(buf, src->s + src->pos, k);
    src->pos += k;
    return (ssize_t)k;
}

#endif
