#include "kv.h"

#include "num.h"
#include "schema.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct entry {
    char *key;
    long line;
    int nvals;
    char **vals;
    double *nums;
    long long *ints;
};

/* The lines of one key, in file order (built once the file is read, so
 * that a scene of thousands of buildings is not read in quadratic time). */
struct key_lines {
    const char *key;
    int n;
    int *ent;
};

struct kv {
    char *file;
    const struct schema *schema;
    struct entry *ent;
    int nent, cap;
    struct key_lines *keys; /* NULL while loading */
    int nkeys;
};

static void *xmalloc(size_t n)
{
    void *p = err_xrealloc(NULL, n);
    memset(p, 0, n);
    return p;
}

static const struct key_lines *key_index(const struct kv *kv, const char *key)
{
    for (int k = 0; k < kv->nkeys; k++)
        if (strcmp(kv->keys[k].key, key) == 0) return &kv->keys[k];
    return NULL;
}

static const struct entry *find(const struct kv *kv, const char *key, int n)
{
    if (kv->keys) {
        const struct key_lines *kl = key_index(kv, key);
        return kl && n >= 0 && n < kl->n ? &kv->ent[kl->ent[n]] : NULL;
    }
    for (int i = 0; i < kv->nent; i++)
        if (strcmp(kv->ent[i].key, key) == 0 && n-- == 0) return &kv->ent[i];
    return NULL;
}

static void build_index(struct kv *kv)
{
    kv->keys = xmalloc(((size_t)kv->nent + 1) * sizeof *kv->keys);
    for (int i = 0; i < kv->nent; i++) { /* the keys and their counts */
        struct key_lines *kl = (struct key_lines *)key_index(kv, kv->ent[i].key);
        if (!kl) {
            kl = &kv->keys[kv->nkeys++];
            kl->key = kv->ent[i].key;
        }
        kl->n++;
    }
    for (int k = 0; k < kv->nkeys; k++) {
        kv->keys[k].ent = xmalloc((size_t)kv->keys[k].n * sizeof *kv->keys[k].ent);
        kv->keys[k].n = 0;
    }
    for (int i = 0; i < kv->nent; i++) {
        struct key_lines *kl = (struct key_lines *)key_index(kv, kv->ent[i].key);
        kl->ent[kl->n++] = i;
    }
}

/* Splits the value text into tokens: words, or "quoted text" (with \" and \\). */
static int split_values(char *p, struct entry *en, const char *file, long line, struct err *e)
{
    int cap = 4;
    en->vals = xmalloc((size_t)cap * sizeof *en->vals);
    for (;;) {
        while (*p == ' ' || *p == '\t')
            p++;
        if (!*p || *p == '#') break;
        char *tok = xmalloc(strlen(p) + 1), *o = tok;
        if (*p == '"') {
            p++;
            while (*p && *p != '"') {
                if (*p == '\\' && (p[1] == '"' || p[1] == '\\')) p++;
                *o++ = *p++;
            }
            if (*p != '"') {
                free(tok);
                return err_set(e, "%s:%ld: unterminated quoted value", file, line);
            }
            p++;
        } else {
            while (*p && *p != ' ' && *p != '\t' && *p != '#')
                *o++ = *p++;
        }
        if (en->nvals == cap)
            en->vals = err_xrealloc(en->vals, (size_t)(cap *= 2) * sizeof *en->vals);
        en->vals[en->nvals++] = tok;
    }
    return 0;
}

/* The unit suffix of a key: what follows its last underscore. */
static const char *base_end(const char *key)
{
    const char *u = strrchr(key, '_');
    return u ? u : key + strlen(key);
}

static int check_entry(const struct kv *kv, struct entry *en, struct err *e)
{
    const struct schema *s = kv->schema;
    const struct schema_field *f = schema_field_find(s, en->key);
    if (!f) {
        size_t bl = (size_t)(base_end(en->key) - en->key);
        for (int i = 0; i < s->nfields; i++) {
            const char *k = s->fields[i].name;
            if ((size_t)(base_end(k) - k) == bl && strncmp(k, en->key, bl) == 0 && bl > 0)
                return err_set(e, "%s:%ld: key '%s': wrong unit; %s wants '%s' (in %s)", kv->file,
                               en->line, en->key, s->name, k,
                               *s->fields[i].unit ? s->fields[i].unit : "no unit");
        }
        return err_set(e, "%s:%ld: unknown key '%s' (%s; rec schema %s lists the keys)", kv->file,
                       en->line, en->key, s->name, s->name);
    }
    if (f->count ? en->nvals != f->count : en->nvals < 1)
        return f->count ? err_set(e, "%s:%ld: key '%s' takes %d value%s, not %d", kv->file,
                                  en->line, en->key, f->count, f->count > 1 ? "s" : "", en->nvals)
                        : err_set(e, "%s:%ld: key '%s' has no value", kv->file, en->line, en->key);
    if (!f->repeat && find(kv, en->key, 0) != en)
        return err_set(e, "%s:%ld: key '%s' is set again (first on line %ld)", kv->file, en->line,
                       en->key, find(kv, en->key, 0)->line);
    en->nums = xmalloc((size_t)en->nvals * sizeof *en->nums);
    en->ints = xmalloc((size_t)en->nvals * sizeof *en->ints);
    for (int i = 0; i < en->nvals; i++) {
        const char *v = en->vals[i];
        enum num_status st = NUM_OK;
        if (strcmp(f->datatype, "float64") == 0) {
            st = num_parse_double(v, strlen(v), &en->nums[i]);
            if (st == NUM_OK && !(en->nums[i] == en->nums[i]))
                return err_set(e, "%s:%ld: key '%s': value %d is nan", kv->file, en->line, en->key,
                               i + 1);
        } else if (strcmp(f->datatype, "int64") == 0) {
            st = num_parse_int(v, strlen(v), &en->ints[i]);
            en->nums[i] = (double)en->ints[i];
        }
        if (st != NUM_OK)
            return err_set(
                e, "%s:%ld: key '%s': value %d '%s': %s", kv->file, en->line, en->key, i + 1, v,
                st == NUM_SYNTAX && strcmp(f->datatype, "int64") == 0 ? "not an integer"
                                                                      : num_status_str(st));
    }
    return 0;
}

/* The value of a range's other key (its first value), nan when absent. */
static double ref_value(const struct kv *kv, const char *ref)
{
    const struct entry *en = ref ? find(kv, ref, 0) : NULL;
    return en && en->nvals > 0 ? en->nums[0] : NAN;
}

/* Every number against its key's range (or finite), once the whole file is
 * read, since a range may refer to a key set further down. */
static int check_ranges(const struct kv *kv, struct err *e)
{
    for (int i = 0; i < kv->nent; i++) {
        const struct entry *en = &kv->ent[i];
        const struct schema_field *f = schema_field_find(kv->schema, en->key);
        if (strcmp(f->datatype, "string") == 0) continue;
        double lo = ref_value(kv, f->range ? f->range->lo.ref : NULL);
        double hi = ref_value(kv, f->range ? f->range->hi.ref : NULL);
        for (int k = 0; k < en->nvals; k++)
            if (!schema_value_ok(f, en->nums[k], lo, hi)) {
                char why[256];
                schema_value_why(f, lo, hi, why, sizeof why);
                if (en->nvals == 1)
                    return err_set(e, "%s:%ld: key '%s': %s is %s", kv->file, en->line, en->key,
                                   en->vals[k], why);
                return err_set(e, "%s:%ld: key '%s': value %d, %s, is %s", kv->file, en->line,
                               en->key, k + 1, en->vals[k], why);
            }
    }
    return 0;
}

static int parse_line(struct kv *kv, char *line, long lineno, struct err *e)
{
    char *p = line;
    while (*p == ' ' || *p == '\t')
        p++;
    if (!*p || *p == '#') return 0;
    char *eq = strchr(p, '=');
    if (!eq) return err_set(e, "%s:%ld: expected 'key = value'", kv->file, lineno);
    char *kend = eq;
    while (kend > p && (kend[-1] == ' ' || kend[-1] == '\t'))
        kend--;
    if (kend == p) return err_set(e, "%s:%ld: no key before '='", kv->file, lineno);
    for (char *q = p; q < kend; q++)
        if (!((*q >= 'a' && *q <= 'z') || (*q >= 'A' && *q <= 'Z') || (*q >= '0' && *q <= '9') ||
              *q == '_'))
            return err_set(e, "%s:%ld: key '%.*s' has a character other than letters, digits, _",
                           kv->file, lineno, (int)(kend - p), p);
    if (kv->nent == kv->cap)
        kv->ent =
            err_xrealloc(kv->ent, (size_t)(kv->cap = kv->cap ? 2 * kv->cap : 16) * sizeof *kv->ent);
    struct entry *en = &kv->ent[kv->nent++];
    memset(en, 0, sizeof *en);
    en->key = xmalloc((size_t)(kend - p) + 1);
    memcpy(en->key, p, (size_t)(kend - p));
    en->line = lineno;
    if (split_values(eq + 1, en, kv->file, lineno, e) < 0) return -1;
    return check_entry(kv, en, e);
}

struct kv *kv_load(const char *path, const char *schema, struct err *e)
{
    const struct schema *s = schema_find(schema);
    if (!s || s->kind != SCHEMA_KEYS) {
        err_set(e, "'%s' is not a key-file schema", schema);
        return NULL;
    }
    FILE *fp = fopen(path, "r");
    if (!fp) {
        err_set(e, "%s: %s", path, strerror(errno));
        return NULL;
    }
    struct kv *kv = xmalloc(sizeof *kv);
    kv->file = xmalloc(strlen(path) + 1);
    strcpy(kv->file, path);
    kv->schema = s;
    char *line = NULL;
    size_t cap = 0;
    long lineno = 0;
    ssize_t n;
    int bad = 0;
    while (!bad && (n = getline(&line, &cap, fp)) >= 0) {
        lineno++;
        if ((size_t)n != strlen(line)) {
            bad = err_set(e, "%s:%ld: a NUL byte: not a text file", path, lineno);
            break;
        }
        while (n > 0 && (line[n - 1] == '\n' || line[n - 1] == '\r'))
            line[--n] = '\0';
        bad = parse_line(kv, line, lineno, e) < 0;
    }
    if (!bad && ferror(fp)) bad = err_set(e, "%s: read error: %s", path, strerror(errno));
    free(line);
    fclose(fp);
    for (int i = 0; !bad && i < s->nfields; i++)
        if (s->fields[i].required && !find(kv, s->fields[i].name, 0))
            bad = err_set(e, "%s: missing required key '%s' (%s: %s)", path, s->fields[i].name,
                          s->name, s->fields[i].description);
    if (!bad) {
        build_index(kv);
        bad = check_ranges(kv, e) < 0;
    }
    if (bad) {
        kv_free(kv);
        return NULL;
    }
    return kv;
}

void kv_free(struct kv *kv)
{
    if (!kv) return;
    for (int i = 0; i < kv->nent; i++) {
        for (int j = 0; j < kv->ent[i].nvals; j++)
            free(kv->ent[i].vals[j]);
        free(kv->ent[i].vals);
        free(kv->ent[i].nums);
        free(kv->ent[i].ints);
        free(kv->ent[i].key);
    }
    for (int k = 0; k < kv->nkeys; k++)
        free(kv->keys[k].ent);
    free(kv->keys);
    free(kv->ent);
    free(kv->file);
    free(kv);
}

const char *kv_file(const struct kv *kv)
{
    return kv->file;
}

int kv_lines(const struct kv *kv, const char *key)
{
    if (kv->keys) {
        const struct key_lines *kl = key_index(kv, key);
        return kl ? kl->n : 0;
    }
    int n = 0;
    for (int i = 0; i < kv->nent; i++)
        n += strcmp(kv->ent[i].key, key) == 0;
    return n;
}

int kv_count(const struct kv *kv, const char *key, int n)
{
    const struct entry *en = find(kv, key, n);
    return en ? en->nvals : 0;
}

double kv_num(const struct kv *kv, const char *key, int n, int i)
{
    const struct entry *en = find(kv, key, n);
    return en && i < en->nvals && en->nums ? en->nums[i] : NAN;
}

long long kv_int(const struct kv *kv, const char *key, int n, int i)
{
    const struct entry *en = find(kv, key, n);
    return en && i < en->nvals && en->ints ? en->ints[i] : 0;
}

const char *kv_str(const struct kv *kv, const char *key, int n, int i)
{
    const struct entry *en = find(kv, key, n);
    return en && i < en->nvals ? en->vals[i] : NULL;
}

long kv_line(const struct kv *kv, const char *key, int n)
{
    const struct entry *en = find(kv, key, n);
    return en ? en->line : 0;
}

char *kv_path(const struct kv *kv, const char *key, int n, int i, char *buf, size_t size)
{
    const char *v = kv_str(kv, key, n, i);
    if (!v) return NULL;
    const char *slash = strrchr(kv->file, '/');
    int len;
    if (v[0] == '/' || !slash)
        len = snprintf(buf, size, "%s", v);
    else
        len = snprintf(buf, size, "%.*s/%s", (int)(slash - kv->file), kv->file, v);
    return len >= 0 && (size_t)len < size ? buf : NULL;
}

static int kv_verror(const struct kv *kv, const char *key, int n, struct err *e, const char *fmt,
                     va_list ap)
{
    char msg[900];
    vsnprintf(msg, sizeof msg, fmt, ap);
    long line = kv_line(kv, key, n);
    if (line) return err_set(e, "%s:%ld: %s: %s", kv->file, line, key, msg);
    return err_set(e, "%s: %s: %s", kv->file, key, msg);
}

int kv_error(const struct kv *kv, const char *key, struct err *e, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    kv_verror(kv, key, 0, e, fmt, ap);
    va_end(ap);
    return -1;
}

int kv_error_at(const struct kv *kv, const char *key, int n, struct err *e, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    kv_verror(kv, key, n, e, fmt, ap);
    va_end(ap);
    return -1;
}
