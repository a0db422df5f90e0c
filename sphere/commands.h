/* commands: the subcommands of sphere, each a loop over the waypoints of its
 * input streams calling the computations of the other files.  They end the
 * program with a message on bad input (err_die), as main would. */
#ifndef SPHERE_COMMANDS_H
#define SPHERE_COMMANDS_H

#include "export.h"
#include "import.h"
#include "io.h"
#include "plot.h"
#include "resample.h"
#include "stats.h"

enum cmd {
    CMD_SELECT,
    CMD_SUM,
    CMD_DIFF,
    CMD_WEIGHT,
    CMD_OASPL,
    CMD_SPECTRUM,
    CMD_STATS,
    CMD_RESAMPLE,
    CMD_PNG,
    CMD_EXPORT,
    CMD_IMPORT,
    NCMD
};

enum { FORMAT_NM, FORMAT_HEMI };

#define MAX_DIRS 64

struct options {
    enum cmd cmd;
    const char *history; /* the meta.history line of this run */
    int header_mode;
    struct sel sel;
    int coherent;
    const char *name;
    enum sph_value value;
    int value_given;
    struct air air;
    double radius, step, rotate, heading;
    int radius_given, step_given, rotate_given, heading_given;
    struct region regions[MAX_REGIONS];
    int nregions;
    double dirs[MAX_DIRS][2];
    int ndirs;
    const char *output;
    struct plot_range range;
    int range_given, grid, cols;
    double width, height;
    const char *title;
    int format;
    struct export_opts ex;
    int dir_id;
    struct import_opts imp;
};

/* Runs o->cmd on the input files (n of them; "-" is standard input). */
void run_command(const struct options *o, char *const *files, int n);

#endif
