/* columns: the columns of sphere/1 as the reader and the writer of sphere
 * know them (private to io.c and write.c). */
#ifndef SPHERE_COLUMNS_H
#define SPHERE_COLUMNS_H

#include "grid.h"
#include "rec.h"
#include "schema.h"

enum {
    C_WP,
    C_T,
    C_X,
    C_Y,
    C_Z,
    C_HEAD,
    C_PITCH,
    C_GAMMA,
    C_V,
    C_RADIUS,
    C_SOURCE,
    C_M,
    C_F,
    C_LAT,
    C_LON,
    C_P,
    C_SPL,
    C_PRE,
    C_PIM,
    C_SPLA,
    C_DELTA,
    NCOL
};

/* Their names; their units, types and which are required are sphere/1's
 * (schemas/sphere-1.schema), looked up, not written again here. */
static const char *const col_names[NCOL] = {
    "wp",        "t_s",      "x_m",      "y_m",     "z_m",     "heading_deg", "pitch_deg",
    "gamma_deg", "V_mps",    "radius_m", "source",  "m",       "f_Hz",        "lat_deg",
    "lon_deg",   "p_rms_Pa", "spl_dB",   "p_re_Pa", "p_im_Pa", "spla_dBA",    "delta_dB",
};

/* The schema's entry of column c. */
static inline const struct schema_field *col_field(int c)
{
    return schema_field_find(schema_find("sphere/1"), col_names[c]);
}

static const int state_cols[] = {C_T, C_X, C_Y, C_Z, C_HEAD, C_PITCH, C_GAMMA, C_V};

/* The eight numbers of a flight state, in the order of state_cols. */
static inline void state_values(const struct sph_state *st, double v[8])
{
    v[0] = st->t_s, v[1] = st->x_m, v[2] = st->y_m, v[3] = st->z_m;
    v[4] = st->heading_deg, v[5] = st->pitch_deg, v[6] = st->gamma_deg, v[7] = st->V_mps;
}

#endif
