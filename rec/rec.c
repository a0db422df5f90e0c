/* rec: look at and reshape record streams between stages.
 *
 *   rec info [FILE]               schema, history and columns
 *   rec cols [FILE]               column names, one a line
 *   rec check [-s SCHEMA] [FILE]  validate the header and every row
 *   rec cat [FILE]                read and write back (history appended)
 *   rec select [-c COLS] [-w COND]... [FILE]
 *   rec schema [NAME]             the compiled-in schemas
 *   rec plot -x COL -y COLS... -o FIG [FILE]   line plots (recplot.c)
 *
 * See rec(1). */
#include "err.h"
#include "kv.h"
#include "num.h"
#include "opt.h"
#include "rec.h"
#include "recplot.h"
#include "schema.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    OPT_COLS = 'c',
    OPT_WHERE = 'w',
    OPT_SCHEMA = 's',
    OPT_COUNT = 'n',
    OPT_X = 'x',
    OPT_Y = 'y',
    OPT_OUT = 'o',
    OPT_BY = 256,
    OPT_TITLE,
    OPT_SIZE,
    OPT_XLABEL,
    OPT_YLABEL,
    OPT_MARKERS,
};

static const struct opt_spec specs[] = {
    {"columns", OPT_COLS, "LIST", "select: the columns to keep, comma separated, in this order"},
    {"where", OPT_WHERE, "COND",
     "select: keep rows where COND holds (col=v, col!=v, col<v, col<=v, col>v, col>=v); "
     "repeatable"},
    {"schema", OPT_SCHEMA, "NAME", "check: the schema the stream must have (default: its own)"},
    {"count", OPT_COUNT, "N", "select: stop after N rows"},
    {"x", OPT_X, "COL", "plot: the column along x"},
    {"y", OPT_Y, "COL[,COL...]",
     "plot: a panel of these columns against x; repeat for panels below"},
    {"output", OPT_OUT, "FILE", "plot: the figure, FILE.png or FILE.svg"},
    {"by", OPT_BY, "COL", "plot: a line per value of COL (a rotor, a parameter)"},
    {"title", OPT_TITLE, "TEXT", "plot: the figure's title"},
    {"size", OPT_SIZE, "WxH", "plot: the page in pixels (PNG) or points (SVG); default 800 wide"},
    {"xlabel", OPT_XLABEL, "TEXT", "plot: the x axis title (default: the column and its unit)"},
    {"ylabel", OPT_YLABEL, "TEXT",
     "plot: a panel's y axis title, the first for the first -y; repeatable"},
    {"markers", OPT_MARKERS, NULL, "plot: a dot at every point"},
    {0, 0, 0, 0},
};

static const struct opt_prog prog = {
    "rec",
    "[options] info|cols|check|cat|select|schema|plot [FILE|NAME]",
    "Inspect, check and reshape the record streams of the vtolnoise toolchain.",
    specs,
    1,
    NULL,
    0,
};

#define MAX_WHERE 32

struct cond {
    char *col;
    char op[3];
    char *value;
    double num;
    int numeric; /* value parses as a number */
    int index;   /* column index in the input */
};

struct options {
    const char *command;
    const char *file;
    char *columns;
    const char *schema;
    long long count;
    struct cond where[MAX_WHERE];
    int nwhere;
    struct recplot_opts plot;
    int plot_opts; /* a plot option was given */
};

static _Noreturn void die_err(const struct err *e)
{
    err_die(EXIT_DATA, "%s", e->msg);
}

/* Opens the input checked against `schema`, or against its own declared
 * schema when that is NULL. */
static struct rec_reader *open_input(const char *file, const char *schema)
{
    struct err e;
    struct rec_reader *r = rec_open_path(file ? file : "-", schema, REC_CHECK_DECLARED, &e);
    if (!r) die_err(&e);
    return r;
}

static void parse_cond(const struct opt_state *st, const char *s, struct cond *c)
{
    static const char *ops[] = {"!=", "<=", ">=", "=", "<", ">"};
    for (const char *p = s; *p; p++)
        for (int k = 0; k < 6; k++)
            if (strncmp(p, ops[k], strlen(ops[k])) == 0 && p > s) {
                c->col = strndup(s, (size_t)(p - s));
                strcpy(c->op, ops[k]);
                c->value = strdup(p + strlen(ops[k]));
                c->numeric = num_parse_double(c->value, strlen(c->value), &c->num) == NUM_OK;
                return;
            }
    opt_usage_error(st, "--where: '%s' is not COLUMN OP VALUE", s);
}

static int holds(const struct cond *c, const char *text, size_t len)
{
    int cmp;
    double v;
    if (c->numeric && num_parse_double(text, len, &v) == NUM_OK) {
        if (v != v || c->num != c->num) /* nan equals only nan, and is not ordered */
            return strcmp(c->op, "=") == 0    ? (v != v) == (c->num != c->num)
                   : strcmp(c->op, "!=") == 0 ? (v != v) != (c->num != c->num)
                                              : 0;
        cmp = v < c->num ? -1 : v > c->num ? 1 : 0;
    } else {
        cmp = strcmp(text, c->value);
    }
    if (strcmp(c->op, "=") == 0) return cmp == 0;
    if (strcmp(c->op, "!=") == 0) return cmp != 0;
    if (strcmp(c->op, "<") == 0) return cmp < 0;
    if (strcmp(c->op, "<=") == 0) return cmp <= 0;
    if (strcmp(c->op, ">") == 0) return cmp > 0;
    return cmp >= 0;
}

static void cmd_info(const struct options *o)
{
    struct rec_reader *r = open_input(o->file, NULL);
    printf("file: %s\n", rec_filename(r));
    printf("format: %s\n", rec_is_plain(r) ? "plain CSV" : "ECSV 1.0");
    printf("schema: %s\n", *rec_schema(r) ? rec_schema(r) : "(none)");
    const struct schema *s = *rec_schema(r) ? schema_find(rec_schema(r)) : NULL;
    if (s) printf("title: %s\n", s->title);
    printf("history:\n");
    for (int i = 0; i < rec_nhistory(r); i++)
        printf("  %s\n", rec_history(r, i));
    printf("columns:\n");
    for (int i = 0; i < rec_ncols(r); i++) {
        const struct rec_col *c = rec_col(r, i);
        const struct schema_field *f = s ? schema_field_find(s, c->name) : NULL;
        printf("  %-16s %-8s %-8s %s%s\n", c->name, *c->unit ? c->unit : "-",
               *c->datatype ? c->datatype : "-", *c->description ? c->description : "",
               s && !f ? " [not in schema]" : "");
    }
    rec_close(r);
}

static void cmd_cols(const struct options *o)
{
    struct rec_reader *r = open_input(o->file, NULL);
    for (int i = 0; i < rec_ncols(r); i++)
        printf("%s\n", rec_col(r, i)->name);
    rec_close(r);
}

/* A key file named *.vehicle, *.mission or *.scene has the schema of its kind. */
static const char *schema_by_suffix(const char *file)
{
    static const char *kinds[] = {"vehicle", "mission", "scene"};
    const char *dot = file ? strrchr(file, '.') : NULL;
    for (int i = 0; dot && i < 3; i++)
        if (strcmp(dot + 1, kinds[i]) == 0) {
            static char name[32];
            snprintf(name, sizeof name, "%s/1", kinds[i]);
            return name;
        }
    return NULL;
}

static void check_keys(const char *file, const char *schema)
{
    struct err e;
    if (!file)
        err_die(EXIT_DATA, "check -s %s: name the key file (it is not read from stdin)", schema);
    struct kv *kv = kv_load(file, schema, &e);
    if (!kv) die_err(&e);
    printf("%s: %s: ok\n", file, schema);
    kv_free(kv);
}

static void cmd_check(const struct options *o)
{
    struct err e;
    const char *keys = o->schema ? o->schema : schema_by_suffix(o->file);
    if (keys && schema_find(keys) && schema_find(keys)->kind == SCHEMA_KEYS) {
        check_keys(o->file, keys);
        return;
    }
    if (o->schema && !schema_find(o->schema))
        err_die(EXIT_DATA, "unknown schema '%s' (rec schema lists them)", o->schema);
    /* The header is checked against the schema on open. */
    struct rec_reader *r = open_input(o->file, o->schema);
    const char *want = o->schema ? o->schema : rec_schema(r);
    if (!*want)
        err_die(EXIT_DATA, "%s: no meta.schema in the stream; say which with -s", rec_filename(r));
    const struct schema *s = schema_find(want);
    if (!s)
        err_die(EXIT_DATA, "%s: unknown schema '%s' (rec schema lists them)", rec_filename(r),
                want);
    for (int i = 0; i < rec_ncols(r); i++) {
        const struct schema_field *f = schema_field_find(s, rec_col(r, i)->name);
        int h;
        enum rec_type t = !f                                    ? REC_STRING
                          : strcmp(f->datatype, "int64") == 0   ? REC_INT64
                          : strcmp(f->datatype, "float64") == 0 ? REC_FLOAT64
                                                                : REC_STRING;
        if (rec_bind(r, rec_col(r, i)->name, f ? f->unit : rec_col(r, i)->unit, t, 0, &h, &e) < 0)
            die_err(&e);
    }
    long rows = 0;
    int st;
    while ((st = rec_next(r, &e)) > 0)
        rows++;
    if (st < 0) die_err(&e);
    err_info("%s: %s, %ld rows, %d columns: ok", rec_filename(r), want, rows, rec_ncols(r));
    printf("%s: %s: %ld rows ok\n", rec_filename(r), want, rows);
    rec_close(r);
}

static int list_has(const char *list, const char *name)
{
    size_t n = strlen(name);
    for (const char *p = list; *p;) {
        const char *end = strchr(p, ',');
        size_t len = end ? (size_t)(end - p) : strlen(p);
        if (len == n && strncmp(p, name, n) == 0) return 1;
        if (!end) break;
        p = end + 1;
    }
    return 0;
}

static void cmd_copy(struct options *o, const struct opt_state *st)
{
    struct err e;
    struct rec_reader *r = open_input(o->file, NULL);
    /* A selection that drops a required column is no longer of the schema. */
    const char *schema = rec_schema(r);
    const struct schema *s = schema_find(schema);
    for (int i = 0; o->columns && s && i < s->nfields; i++)
        if (s->fields[i].required && !list_has(o->columns, s->fields[i].name)) schema = NULL;
    struct rec_writer *w = rec_writer_new(stdout, NULL, schema, st->header_mode);
    int *map = NULL, nmap = 0;
    if (o->columns) {
        char *list = strdup(o->columns);
        for (char *tok = strtok(list, ","); tok; tok = strtok(NULL, ",")) {
            int i = rec_find(r, tok);
            if (i < 0) err_die(EXIT_DATA, "%s: no column '%s'", rec_filename(r), tok);
            const struct rec_col *c = rec_col(r, i);
            map = err_xrealloc(map, (size_t)(nmap + 1) * sizeof *map);
            map[nmap] = i;
            if (rec_w_col(w, c->name, c->unit, *c->datatype ? c->datatype : "string",
                          c->description) != nmap)
                opt_usage_error(st, "--columns: '%s' is named twice", tok);
            nmap++;
        }
        free(list);
    } else {
        rec_w_input_cols(w, r);
    }
    struct cond *where = o->where;
    for (int k = 0; k < o->nwhere; k++)
        if ((where[k].index = rec_find(r, where[k].col)) < 0)
            err_die(EXIT_DATA, "%s: --where: no column '%s'", rec_filename(r), where[k].col);
    rec_w_history(w, r, st->command);
    if (rec_w_begin(w, &e) < 0) die_err(&e);
    long long n = 0;
    int status = 0;
    while ((o->count < 0 || n < o->count) && (status = rec_next(r, &e)) > 0) {
        int keep = 1;
        for (int k = 0; k < o->nwhere && keep; k++) {
            size_t len;
            const char *t = rec_text(r, where[k].index, &len);
            keep = holds(&where[k], t, len);
        }
        if (!keep) continue;
        if (map) {
            for (int k = 0; k < nmap; k++) {
                size_t len;
                const char *t = rec_text(r, map[k], &len);
                rec_w_text(w, k, t, len);
            }
        } else {
            rec_w_copy_input(w, r);
        }
        if (rec_w_row(w, &e) < 0) die_err(&e);
        n++;
    }
    if (status < 0) die_err(&e);
    if (rec_w_end(w, &e) < 0) die_err(&e);
    free(map);
    rec_close(r);
}

static void print_schema(const struct schema *s)
{
    static const char *kinds[] = {"stream", "table", "keys"};
    printf("schema  %s\nkind    %s\ntitle   %s\n", s->name, kinds[s->kind], s->title);
    for (int i = 0; i < s->nfields; i++) {
        const struct schema_field *f = &s->fields[i];
        if (s->kind == SCHEMA_KEYS) {
            char count[16];
            if (f->count)
                snprintf(count, sizeof count, "%d%s", f->count, f->repeat ? "*" : "");
            else
                snprintf(count, sizeof count, "+%s", f->repeat ? "*" : "");
            printf("key     %s %s %s %s %s %s\n", f->name, *f->unit ? f->unit : "-", f->datatype,
                   f->required ? "yes" : "no", count, f->description);
        } else {
            printf("column  %s %s %s %s %s %s\n", f->name, *f->unit ? f->unit : "-", f->datatype,
                   f->required ? "yes" : "no", f->nan_ok ? "yes" : "no", f->description);
        }
    }
    for (int i = 0; i < s->nfields; i++)
        if (s->fields[i].range)
            printf("range   %s %s\n", s->fields[i].name, s->fields[i].range->text);
}

static void cmd_schema(const char *name)
{
    if (!name) {
        for (int i = 0; i < schema_count; i++)
            printf("%-14s %-6s %s\n", schema_table[i].name,
                   schema_table[i].kind == SCHEMA_STREAM  ? "stream"
                   : schema_table[i].kind == SCHEMA_TABLE ? "table"
                                                          : "keys",
                   schema_table[i].title);
        return;
    }
    const struct schema *s = schema_find(name);
    if (!s) err_die(EXIT_DATA, "unknown schema '%s' (rec schema lists them)", name);
    print_schema(s);
}

/* One more -y or --ylabel: one a panel. */
static void add_arg(const struct opt_state *st, const char *opt, const char **list, int *n,
                    const char *arg)
{
    if (*n == RECPLOT_MAX_PANELS)
        opt_usage_error(st, "at most %d panels: %s is given once more", RECPLOT_MAX_PANELS, opt);
    list[(*n)++] = arg;
}

static void parse_plot_opt(const struct opt_state *st, int c, const char *arg,
                           struct recplot_opts *p)
{
    switch (c) {
    case OPT_X: p->x = arg; break;
    case OPT_Y: add_arg(st, "-y", p->y, &p->npanels, arg); break;
    case OPT_OUT: p->out = arg; break;
    case OPT_BY: p->by = arg; break;
    case OPT_TITLE: p->title = arg; break;
    case OPT_SIZE:
        if (opt_parse_size(arg, 16, 20000, 0, &p->width, &p->height) < 0)
            opt_usage_error(st, "--size: '%s' is not WIDTHxHEIGHT, each 16 to 20000", arg);
        break;
    case OPT_XLABEL: p->xlabel = arg; break;
    case OPT_YLABEL: add_arg(st, "--ylabel", p->ylabel, &p->nylabels, arg); break;
    case OPT_MARKERS: p->markers = 1; break;
    }
}

int main(int argc, char **argv)
{
    struct opt_state st;
    struct options o = {0};
    o.count = -1;
    opt_init(&st, &prog, argc, argv);
    const char *arg;
    int c;
    while ((c = opt_next(&st, &arg)) != -1) {
        switch (c) {
        case OPT_COLS: o.columns = strdup(arg); break;
        case OPT_WHERE:
            if (o.nwhere == MAX_WHERE)
                opt_usage_error(&st, "at most %d --where conditions", MAX_WHERE);
            parse_cond(&st, arg, &o.where[o.nwhere++]);
            break;
        case OPT_SCHEMA: o.schema = arg; break;
        case OPT_COUNT: o.count = opt_int(&st, "--count", arg, 0, 1LL << 62); break;
        default:
            parse_plot_opt(&st, c, arg, &o.plot);
            o.plot_opts = 1;
            break;
        }
    }
    if (optind >= argc)
        opt_usage_error(&st, "no command (info, cols, check, cat, select, schema or plot)");
    o.command = argv[optind++];
    if (optind < argc) o.file = argv[optind++];
    if (optind < argc) opt_usage_error(&st, "too many operands");
    int is_select = strcmp(o.command, "select") == 0;
    if (!is_select && (o.columns || o.nwhere || o.count >= 0))
        opt_usage_error(&st, "-c, -w and -n go with select");
    if (o.schema && strcmp(o.command, "check") != 0) opt_usage_error(&st, "-s goes with check");
    int is_plot = strcmp(o.command, "plot") == 0;
    if (o.plot_opts && !is_plot)
        opt_usage_error(
            &st,
            "-x, -y, -o, --by, --title, --size, --xlabel, --ylabel and --markers go with plot");
    if (o.plot.nylabels > o.plot.npanels)
        opt_usage_error(&st, "%d --ylabel but %d -y: one --ylabel a panel at most", o.plot.nylabels,
                        o.plot.npanels);
    if (is_plot && (!o.plot.x || !o.plot.npanels || !o.plot.out))
        opt_usage_error(
            &st, "plot: name the x column with -x, the y columns with -y and the figure with -o");

    if (strcmp(o.command, "info") == 0)
        cmd_info(&o);
    else if (strcmp(o.command, "cols") == 0)
        cmd_cols(&o);
    else if (strcmp(o.command, "check") == 0)
        cmd_check(&o);
    else if (strcmp(o.command, "cat") == 0 || is_select)
        cmd_copy(&o, &st);
    else if (strcmp(o.command, "schema") == 0)
        cmd_schema(o.file);
    else if (is_plot)
        recplot_run(&o.plot, o.file, &st);
    else
        opt_usage_error(&st, "unknown command '%s'", o.command);
    opt_finish();
    free(o.columns);
    for (int k = 0; k < o.nwhere; k++) {
        free(o.where[k].col);
        free(o.where[k].value);
    }
    opt_free(&st);
    return 0;
}
