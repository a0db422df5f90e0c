/* kv: key files (vehicle, mission, scene), checked against their schema.
 *
 *   # comment
 *   mass_kg = 455            # comments may follow a value
 *   rotors  = fl fr rl rr    # a key may hold several values
 *   title   = "a text with spaces"
 *
 * Keys carry their unit in their name, as columns do (mass_kg, hub_x_m).  On
 * load every key is checked against the schema: unknown keys (with a hint when
 * only the unit differs), missing required keys, repeated keys, the number of
 * values and their type, each error naming the file and line.  See
 * vtolnoise-records(5). */
#ifndef VTOL_KV_H
#define VTOL_KV_H

#include "err.h"

#include <stddef.h>

struct kv;

/* Loads and checks path against the keys schema `schema` (e.g. "vehicle/1"). */
struct kv *kv_load(const char *path, const char *schema, struct err *e);
void kv_free(struct kv *kv);

const char *kv_file(const struct kv *kv);

/* Number of lines that set key (0 if absent; more than one only for keys the
 * schema lets repeat). */
int kv_lines(const struct kv *kv, const char *key);
/* Number of values on the n-th line of key. */
int kv_count(const struct kv *kv, const char *key, int n);
/* Value i of the n-th line of key (already checked to parse as its type). */
double kv_num(const struct kv *kv, const char *key, int n, int i);
long long kv_int(const struct kv *kv, const char *key, int n, int i);
const char *kv_str(const struct kv *kv, const char *key, int n, int i);
/* Line number of the n-th line of key, 0 if absent. */
long kv_line(const struct kv *kv, const char *key, int n);

/* A path value resolved against the directory of the key file; returns
 * buf, or NULL if it does not fit. */
char *kv_path(const struct kv *kv, const char *key, int n, int i, char *buf, size_t size);

/* Sets e to "file:line: key: message" for the first line of key and returns -1:
 * for the checks a program makes on values (ranges, consistency). */
int kv_error(const struct kv *kv, const char *key, struct err *e, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
/* The same for line n of a key that may repeat (n from 0). */
int kv_error_at(const struct kv *kv, const char *key, int n, struct err *e, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));

#endif
