/* output: what the subcommands share: their input opened and read waypoint
 * by waypoint, their output (a sphere/1 stream, or a picture drawn at the
 * end), and the time spent in each for -v.  A failure ends the program
 * (exit 1) with its message. */
#ifndef SPHERE_OUTPUT_H
#define SPHERE_OUTPUT_H

#include "commands.h"
#include "render.h"

/* Seconds spent reading, writing and drawing, for -v. */
struct out_spent {
    double read, write, draw;
};
extern struct out_spent out_spent;

/* The output: a sphere/1 stream, opened with the first set written; or, with
 * o->output, a picture of the spheres, drawn at the end. */
struct out {
    const struct options *o;
    struct rec_reader *in[64];
    int nin;
    const char *history;
    struct sph_writer *w;
    struct sph keep[RENDER_MAX_PANELS];
    struct sph_state states[RENDER_MAX_PANELS];
    int nkeep;
};

double now_s(void);
struct sph_reader *open_input(const char *file);
/* The next waypoint of rd into set: 1, or 0 at the end (checked). */
int next_set(struct sph_reader *rd, const struct sel *sel, struct sph_set *set);
/* The optional columns every sphere of set can fill. */
unsigned flags_of(const struct sph_set *set);
/* out for the inputs rd[0..n) (their history, and history, or o's, added). */
void out_init(struct out *out, const struct options *o, struct sph_reader *const *rd, int n,
              const char *history);
/* The stream begun with the optional columns flags (nothing for a picture). */
void out_open(struct out *out, unsigned flags);
/* A waypoint's spheres written (or kept for the picture). */
void out_set(struct out *out, const struct sph_set *set, unsigned flags);
/* The stream ended, or the picture drawn. */
void out_close(struct out *out);
/* The history line with the air it used (malloc'd). */
char *history_with_air(const struct options *o);
/* Ends the program with e's message if rc is not 0. */
void die_if(int rc, const struct err *e);

#endif
