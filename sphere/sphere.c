/* sphere: the noise-sphere tool.  Reads sphere/1 streams and combines,
 * weights, resamples, inspects, draws and exports them; imports plain tables.
 * One options table for all subcommands (each takes the options that apply
 * to it); the work is in commands.c and the files it calls. */
#include "commands.h"
#include "err.h"
#include "num.h"
#include "opt.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    O_WP = 256,
    O_SOURCE,
    O_COHERENT,
    O_NAME,
    O_VALUE,
    O_TEMP,
    O_HUMID,
    O_PRESS,
    O_RADIUS,
    O_STEP,
    O_ROTATE,
    O_HEADING,
    O_REGION,
    O_DIR,
    O_PNG,
    O_RANGE,
    O_GRID,
    O_COLS,
    O_SIZE,
    O_TITLE,
    O_FORMAT,
    O_PREFIX,
    O_DIRID,
    O_REFERENCE,
    O_LAT,
    O_LON,
    O_LEVEL,
    O_FILL,
    O_FREQ,
    O_TIME,
    O_POSITION,
    O_PITCH,
    O_GAMMA,
    O_SPEED,
    O_END
};

static const struct opt_spec specs[] = {
    {"wp", O_WP, "LIST", "waypoints to keep (1-3, 0,5); import: the waypoint index"},
    {"harmonics", 'H', "LIST", "harmonics to keep (1-10, 1,3)"},
    {"source", O_SOURCE, "NAMES", "sources to keep (fl,fr); import: the source name"},
    {"coherent", O_COHERENT, NULL, "sum: add the complex amplitudes (p_re_Pa, p_im_Pa)"},
    {"name", O_NAME, "NAME", "sum: the source name of the sum (all; coherent)"},
    {"value", O_VALUE, "spl|spla|delta", "stats, png, diff: which level (spl)"},
    {"temperature", O_TEMP, "C", "stats, resample: air temperature in Celsius (20)"},
    {"humidity", O_HUMID, "PCT", "stats, resample: relative humidity in percent (70)"},
    {"pressure", O_PRESS, "KPA", "stats, resample: air pressure in kPa (101.325)"},
    {"radius", O_RADIUS, "M", "resample: the new sphere radius; import: the table's radius"},
    {"step", O_STEP, "DEG", "resample: the new grid step; export hemisphere: its step (5)"},
    {"rotate", O_ROTATE, "DEG", "resample: turn the pattern about +z (counter-clockwise)"},
    {"heading", O_HEADING, "DEG", "resample, import: set heading_deg"},
    {"region", O_REGION, "N=LAT0:LAT1/LON0:LON1", "stats: a region besides F and R"},
    {"dir", O_DIR, "LAT,LON", "spectrum: a direction (repeat for more)"},
    {"output", 'o', "FILE", "png: the picture, .png or .svg"},
    {"png", O_PNG, "FILE", "draw the result in FILE instead of writing it (png -o FILE)"},
    {"range", O_RANGE, "LO:HI", "pictures: the colour bar range in dB (automatic)"},
    {"grid", O_GRID, NULL, "pictures: every selected sphere as a panel of one figure"},
    {"cols", O_COLS, "N", "pictures with --grid: panels a row"},
    {"size", O_SIZE, "WxH", "pictures: the page size in pixels (points for SVG)"},
    {"title", O_TITLE, "TEXT", "pictures: a title over the figure"},
    {"format", O_FORMAT, "noisemodelling|hemisphere", "export: the table to write"},
    {"prefix", O_PREFIX, "HZ|LW", "export noisemodelling: band column prefix (HZ)"},
    {"dir-id", O_DIRID, "N", "export noisemodelling: DIR_ID of the first waypoint (1)"},
    {"reference", O_REFERENCE, "mean|max",
     "export noisemodelling: attenuation re the mean or the maximum (mean)"},
    {"lat", O_LAT, "COL", "import: latitude column (lat_deg)"},
    {"lon", O_LON, "COL", "import: longitude column (lon_deg)"},
    {"level", O_LEVEL, "COL", "import: level column in dB (spl_dB)"},
    {"fill", O_FILL, "DB", "import: the level of the directions the table lacks"},
    {"harmonic", 'm', "M", "import: the harmonic (1)"},
    {"frequency", O_FREQ, "HZ", "import: the frequency (required)"},
    {"time", O_TIME, "S", "import: t_s (0)"},
    {"position", O_POSITION, "X,Y,Z", "import: the centre of gravity (0,0,0)"},
    {"pitch", O_PITCH, "DEG", "import: pitch_deg (0)"},
    {"gamma", O_GAMMA, "DEG", "import: gamma_deg (0)"},
    {"speed", O_SPEED, "MPS", "import: V_mps (0)"},
    {0, 0, 0, 0},
};

static const struct opt_prog prog = {
    "sphere",
    "COMMAND [options] [SPHERE...]",
    "Noise spheres (sphere/1): combine, weight, resample, inspect, draw and export them.\n"
    "Commands: select, sum, diff, weight, oaspl, spectrum, stats, resample, png, export, import.",
    specs,
    1,
    NULL,
    0,
};

static const char *cmd_names[NCMD] = {"select", "sum",      "diff", "weight", "oaspl", "spectrum",
                                      "stats",  "resample", "png",  "export", "import"};

#define ONLY(...) (cmd_mask((const int[]){__VA_ARGS__, -1}))
static unsigned cmd_mask(const int *c)
{
    unsigned m = 0;
    for (; *c >= 0; c++)
        m |= 1u << *c;
    return m;
}

/* The commands that draw their result instead of writing it, with --png. */
#define PICTURE ONLY(CMD_PNG, CMD_SELECT, CMD_SUM, CMD_DIFF, CMD_WEIGHT, CMD_OASPL, CMD_RESAMPLE)

/* The subcommands an option applies to (all: ~0). */
static unsigned option_commands(int key)
{
    switch (key) {
    case O_WP:
    case O_SOURCE: return ~0u;
    case 'H': return ~(1u << CMD_IMPORT);
    case O_COHERENT:
    case O_NAME: return ONLY(CMD_SUM);
    case O_VALUE: return ONLY(CMD_STATS, CMD_PNG, CMD_DIFF) | PICTURE;
    case O_TEMP:
    case O_HUMID:
    case O_PRESS: return ONLY(CMD_STATS, CMD_RESAMPLE);
    case O_RADIUS:
    case O_HEADING: return ONLY(CMD_RESAMPLE, CMD_IMPORT);
    case O_STEP: return ONLY(CMD_RESAMPLE, CMD_EXPORT);
    case O_ROTATE: return ONLY(CMD_RESAMPLE);
    case O_REGION: return ONLY(CMD_STATS);
    case O_DIR: return ONLY(CMD_SPECTRUM);
    case 'o':
    case O_PNG:
    case O_RANGE:
    case O_GRID:
    case O_COLS:
    case O_SIZE:
    case O_TITLE: return PICTURE;
    case O_FORMAT:
    case O_PREFIX:
    case O_DIRID:
    case O_REFERENCE: return ONLY(CMD_EXPORT);
    default: return ONLY(CMD_IMPORT);
    }
}

/* Two numbers "A,B" (or three) into v. */
static void parse_numbers(const struct opt_state *st, const char *opt, const char *arg, double *v,
                          int n)
{
    const char *p = arg;
    for (int i = 0; i < n; i++) {
        const char *end = i < n - 1 ? strchr(p, ',') : p + strlen(p);
        if (!end || num_parse_double(p, (size_t)(end - p), &v[i]) != NUM_OK || !isfinite(v[i]))
            opt_usage_error(st, "%s: '%s' is not %d numbers separated by commas", opt, arg, n);
        else
            p = end + 1;
    }
}

static void parse_list(const struct opt_state *st, const char *opt, const char *arg, long long *out,
                       int *n)
{
    *n = num_parse_int_list(arg, out, 256);
    if (*n <= 0) opt_usage_error(st, "%s: '%s' is not a list (1-10, 1,3,5)", opt, arg);
}

static void parse_sources(const struct opt_state *st, const char *arg, struct sel *sel)
{
    const char *p = arg;
    sel->nsource = 0;
    while (*p) {
        size_t len = strcspn(p, ",");
        if (len == 0 || len >= SPH_NAME_MAX || sel->nsource == 16)
            opt_usage_error(st, "--source: '%s' is not a list of up to 16 names", arg);
        else {
            memcpy(sel->source[sel->nsource], p, len);
            sel->source[sel->nsource++][len] = '\0';
            p += len + (p[len] == ',');
        }
    }
    if (!sel->nsource) opt_usage_error(st, "--source: a name");
}

/* Parses one option of export's and import's into o. */
static void take_table_option(const struct opt_state *st, struct options *o, int key,
                              const char *arg)
{
    switch (key) {
    case O_FORMAT:
        if (strcmp(arg, "noisemodelling") == 0)
            o->format = FORMAT_NM;
        else if (strcmp(arg, "hemisphere") == 0)
            o->format = FORMAT_HEMI;
        else
            opt_usage_error(st, "--format: noisemodelling or hemisphere, not '%s'", arg);
        break;
    case O_PREFIX:
        if (strcmp(arg, "HZ") != 0 && strcmp(arg, "LW") != 0)
            opt_usage_error(st, "--prefix: HZ or LW, not '%s'", arg);
        o->ex.prefix = arg;
        break;
    case O_DIRID: o->dir_id = (int)opt_int(st, "--dir-id", arg, 0, 1000000000); break;
    case O_REFERENCE:
        if (strcmp(arg, "mean") != 0 && strcmp(arg, "max") != 0)
            opt_usage_error(st, "--reference: mean or max, not '%s'", arg);
        o->ex.reference_max = strcmp(arg, "max") == 0;
        break;
    case O_LAT: o->imp.lat_col = arg; break;
    case O_LON: o->imp.lon_col = arg; break;
    case O_LEVEL: o->imp.level_col = arg; break;
    case O_FILL: {
        double v;
        if (num_parse_double(arg, strlen(arg), &v) != NUM_OK || isnan(v) || (isinf(v) && v > 0))
            opt_usage_error(st, "--fill: a level in dB or -inf, not '%s'", arg);
        o->imp.fill_dB = v;
        break;
    }
    case 'm': o->imp.m = opt_int(st, "-m", arg, 0, 100000); break;
    case O_FREQ: o->imp.f_Hz = opt_double(st, "--frequency", arg, 0, 1e6); break;
    case O_TIME: o->imp.st.t_s = opt_double(st, "--time", arg, -1e9, 1e9); break;
    case O_POSITION: {
        double v[3];
        parse_numbers(st, "--position", arg, v, 3);
        o->imp.st.x_m = v[0], o->imp.st.y_m = v[1], o->imp.st.z_m = v[2];
        break;
    }
    case O_PITCH: o->imp.st.pitch_deg = opt_double(st, "--pitch", arg, -180, 180); break;
    case O_GAMMA: o->imp.st.gamma_deg = opt_double(st, "--gamma", arg, -90, 90); break;
    case O_SPEED: o->imp.st.V_mps = opt_double(st, "--speed", arg, 0, 1000); break;
    }
}

/* Parses one option of the table into o. */
static void take_option(struct opt_state *st, struct options *o, int key, const char *arg)
{
    struct err e;
    switch (key) {
    case O_WP: parse_list(st, "--wp", arg, o->sel.wp, &o->sel.nwp); break;
    case 'H': parse_list(st, "-H", arg, o->sel.m, &o->sel.nm); break;
    case O_SOURCE: parse_sources(st, arg, &o->sel); break;
    case O_COHERENT: o->coherent = 1; break;
    case O_NAME:
        if (!*arg || strlen(arg) >= SPH_NAME_MAX || strchr(arg, '\n'))
            opt_usage_error(st, "--name: 1 to %d characters", SPH_NAME_MAX - 1);
        o->name = arg;
        break;
    case O_VALUE:
        o->value_given = 1;
        if (strcmp(arg, "spl") == 0)
            o->value = V_SPL;
        else if (strcmp(arg, "spla") == 0)
            o->value = V_SPLA;
        else if (strcmp(arg, "delta") == 0)
            o->value = V_DELTA;
        else
            opt_usage_error(st, "--value: spl, spla or delta, not '%s'", arg);
        break;
    case O_TEMP: o->air.T_K = 273.15 + opt_double(st, "--temperature", arg, -60, 60); break;
    case O_HUMID: o->air.rh_pct = opt_double(st, "--humidity", arg, 0, 100); break;
    case O_PRESS: o->air.p_Pa = 1000 * opt_double(st, "--pressure", arg, 10, 200); break;
    case O_RADIUS:
        o->radius = opt_double(st, "--radius", arg, 1e-3, 1e6);
        o->radius_given = 1;
        break;
    case O_STEP:
        o->step = opt_double(st, "--step", arg, 0.1, 90);
        if (fabs(180 / o->step - nearbyint(180 / o->step)) > 1e-9)
            opt_usage_error(st, "--step: %s does not divide 180", arg);
        o->step_given = 1;
        break;
    case O_ROTATE:
        o->rotate = opt_double(st, "--rotate", arg, -360, 360);
        o->rotate_given = 1;
        break;
    case O_HEADING:
        o->heading = opt_double(st, "--heading", arg, -360, 360);
        o->heading_given = 1;
        break;
    case O_REGION:
        if (o->nregions == MAX_REGIONS - 2)
            opt_usage_error(st, "--region: at most %d", MAX_REGIONS - 2);
        if (region_parse(arg, &o->regions[o->nregions], &e))
            opt_usage_error(st, "--region: %s", e.msg);
        o->nregions++;
        break;
    case O_DIR:
        if (o->ndirs == MAX_DIRS) opt_usage_error(st, "--dir: at most %d directions", MAX_DIRS);
        parse_numbers(st, "--dir", arg, o->dirs[o->ndirs], 2);
        if (fabs(o->dirs[o->ndirs][0]) > 90)
            opt_usage_error(st, "--dir: latitude %g outside -90..90", o->dirs[o->ndirs][0]);
        o->ndirs++;
        break;
    case 'o':
    case O_PNG: o->output = arg; break;
    case O_RANGE:
        if (plot_range_parse(arg, &o->range, &e)) opt_usage_error(st, "--range: %s", e.msg);
        o->range_given = 1;
        break;
    case O_GRID: o->grid = 1; break;
    case O_COLS: o->cols = (int)opt_int(st, "--cols", arg, 1, 16); break;
    case O_SIZE:
        if (opt_parse_size(arg, 100, 10000, 0, &o->width, &o->height))
            opt_usage_error(st, "--size: WxH, each 100 to 10000, not '%s'", arg);
        break;
    case O_TITLE: o->title = arg; break;
    default: take_table_option(st, o, key, arg); break;
    }
}

/* What the command needs that the options did not say. */
static void check_command(const struct opt_state *st, struct options *o, int nfiles)
{
    if (o->cmd == CMD_DIFF && nfiles != 2)
        opt_usage_error(st, "diff: two spheres, A and B (A - B)");
    if (o->cmd != CMD_SUM && o->cmd != CMD_DIFF && nfiles > 1)
        opt_usage_error(st, "%s: at most one input", cmd_names[o->cmd]);
    if (o->cmd == CMD_SUM && nfiles > 64) opt_usage_error(st, "sum: at most 64 inputs");
    if (o->cmd == CMD_PNG && !o->output)
        opt_usage_error(st, "png: the picture's file (-o FILE.png or FILE.svg)");
    if (o->cmd != CMD_PNG && !o->output &&
        (o->range_given || o->grid || o->cols || o->width || o->title))
        opt_usage_error(
            st, "--range, --grid, --cols, --size and --title go with a picture (--png FILE)");
    if (o->cmd == CMD_SPECTRUM && o->ndirs == 0)
        opt_usage_error(st, "spectrum: at least one --dir LAT,LON");
    if (o->cmd == CMD_RESAMPLE && !o->radius_given && !o->step_given && !o->rotate_given &&
        !o->heading_given)
        opt_usage_error(st, "resample: --radius, --step, --rotate or --heading");
    if (o->value_given && !o->output && o->cmd != CMD_STATS && o->cmd != CMD_DIFF)
        opt_usage_error(st, "%s: --value goes with a picture (--png FILE)", cmd_names[o->cmd]);
    if (o->cmd == CMD_DIFF && o->value_given && o->value == V_DELTA)
        opt_usage_error(st, "diff: --value spl or spla");
    if (o->cmd == CMD_IMPORT) {
        if (nfiles != 1) opt_usage_error(st, "import: one table");
        if (!o->radius_given || !(o->imp.f_Hz > 0 || o->imp.m == 0))
            opt_usage_error(st, "import: --radius and --frequency (the table's radius and "
                                "frequency)");
        if (o->sel.nwp > 1 || o->sel.nsource > 1)
            opt_usage_error(st, "import: one --wp and one --source");
        o->imp.st.wp = o->sel.nwp ? o->sel.wp[0] : 0;
        if (o->sel.nsource) snprintf(o->imp.source, sizeof o->imp.source, "%s", o->sel.source[0]);
        o->imp.radius_m = o->radius;
        if (o->heading_given) o->imp.st.heading_deg = o->heading;
    }
    if (o->cmd == CMD_EXPORT && o->step_given && o->format != FORMAT_HEMI)
        opt_usage_error(st, "export: --step is for --format hemisphere");
    if (o->step_given) o->ex.step_deg = o->step;
}

int main(int argc, char **argv)
{
    struct opt_state st;
    static struct options o;
    static const int given_cap = O_END;
    static int given[O_END];
    o.air = (struct air){293.15, 70, 101325};
    o.ex = (struct export_opts){0, "HZ", 5, NULL};
    o.dir_id = 1;
    o.imp = (struct import_opts){"lat_deg", "lon_deg", "spl_dB", {0}, "all", 1, 0, 0, NAN};
    o.format = -1;
    opt_init(&st, &prog, argc, argv);
    const char *arg;
    int key;
    while ((key = opt_next(&st, &arg)) != -1) {
        if (key > 0 && key < given_cap) given[key] = 1;
        take_option(&st, &o, key, arg);
    }
    o.header_mode = st.header_mode;
    o.history = st.command;
    /* the command: the first operand, or png for --png FILE */
    int first = optind;
    o.cmd = NCMD;
    for (int c = 0; first < argc && c < NCMD; c++)
        if (strcmp(argv[first], cmd_names[c]) == 0) o.cmd = (enum cmd)c;
    if (o.cmd != NCMD)
        first++;
    else if (given[O_PNG])
        o.cmd = CMD_PNG;
    else if (first < argc)
        opt_usage_error(&st,
                        "unknown command '%s' (select, sum, diff, weight, oaspl, spectrum, "
                        "stats, resample, png, export, import)",
                        argv[first]);
    else
        opt_usage_error(&st, "a command: select, sum, diff, weight, oaspl, spectrum, stats, "
                             "resample, png, export or import");
    for (int k = 1; k < given_cap; k++)
        if (given[k] && !(option_commands(k) & (1u << o.cmd))) {
            const char *name = "?";
            for (const struct opt_spec *s = specs; s->key; s++)
                if (s->key == k) name = s->lng;
            opt_usage_error(&st, "--%s is not an option of 'sphere %s'", name, cmd_names[o.cmd]);
        }
    if (o.cmd == CMD_EXPORT && o.format < 0)
        opt_usage_error(&st, "export: --format noisemodelling or hemisphere");
    check_command(&st, &o, argc - first);
    run_command(&o, argv + first, argc - first);
    opt_finish();
    opt_free(&st);
    return 0;
}
