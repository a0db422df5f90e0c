/* render: pictures of noise spheres, lat/lon maps in the manner of the
 * paper's Fig. 5: longitude -180..180 across (the nose in the middle, the left
 * side at +90), latitude -90..90 up, a colour bar in dB, and a title with the
 * waypoint, harmonic, frequency, speed and disk angle of attack. */
#ifndef SPHERE_RENDER_H
#define SPHERE_RENDER_H

#include "grid.h"
#include "plot.h"

#define RENDER_MAX_PANELS 64

struct render_opts {
    const char *path; /* .png or .svg */
    enum sph_value value;
    int fixed_range; /* range given; otherwise automatic, shared by the panels */
    struct plot_range range;
    int cols;             /* panels a row; 0: about square */
    double width, height; /* page size; 0: from the panel count */
    const char *title;    /* over the whole figure, or NULL */
};

/* Where things went, for tests. */
struct render_layout {
    int n;
    struct plot_axes map[RENDER_MAX_PANELS];
    double bar[4]; /* colour bar left, top, width, height */
    struct plot_range range;
    enum plot_cmap cmap;
};

/* The disk angle of attack the title shows: pitch - gamma (docs/physics.md §1.2;
 * sphere/1 has no alpha_disk_deg column). */
double render_alpha_disk_deg(const struct sph_state *st);

/* Draws the n spheres s[i] (of flight states st[i]) as the panels of one
 * figure, written to o->path.  The levels are o->value; differences use the
 * diverging map with a range symmetric about 0 (at most -20..20 dB), levels
 * the sequential map with a range down to 60 dB below the highest level,
 * unless o gives one.
 * Returns 0, or -1 with e set. */
int render_spheres(const struct render_opts *o, const struct sph *const *s,
                   const struct sph_state *const *st, int n, struct render_layout *lay,
                   struct err *e);

#endif
