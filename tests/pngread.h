/* pngread.h: a PNG read back through cairo, for the tests that check
 * figures pixel by pixel (ARGB32 or RGB24 rows of 'stride' bytes). */
#ifndef VTOL_TESTS_PNGREAD_H
#define VTOL_TESTS_PNGREAD_H

#include "plot.h"

#include <cairo.h>
#include <stdint.h>

struct image {
    cairo_surface_t *s;
    int w, h, stride;
    const unsigned char *data;
};

/* Reads path into im; -1 (im->s NULL) if cairo cannot. */
static inline int image_load(const char *path, struct image *im)
{
    im->s = cairo_image_surface_create_from_png(path);
    if (cairo_surface_status(im->s) != CAIRO_STATUS_SUCCESS) {
        cairo_surface_destroy(im->s);
        im->s = NULL;
        return -1;
    }
    im->w = cairo_image_surface_get_width(im->s);
    im->h = cairo_image_surface_get_height(im->s);
    im->stride = cairo_image_surface_get_stride(im->s);
    im->data = cairo_image_surface_get_data(im->s);
    return 0;
}

/* The colour of pixel (i, j), column i from the left, row j from the top
 * (cairo's native-endian 0xAARRGGBB words; alpha ignored). */
static inline struct plot_rgb image_rgb(const struct image *im, int i, int j)
{
    uint32_t p = ((const uint32_t *)(const void *)(im->data + (size_t)j * im->stride))[i];
    return (struct plot_rgb){(p >> 16 & 255) / 255.0, (p >> 8 & 255) / 255.0, (p & 255) / 255.0};
}

static inline void image_free(struct image *im)
{
    if (im->s) cairo_surface_destroy(im->s);
    im->s = NULL;
}

#endif
