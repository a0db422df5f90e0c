/* fuzz: what the fuzz targets tests/fuzz/fuzz_*.c share (tests/fuzz/fuzz.c).
 *
 * Each target is built twice: with libFuzzer by `make fuzz` (clang,
 * FUZZ_LIBFUZZER defined), and with tests/fuzz/replay.c by `make check`,
 * which runs it on every file of its corpus tests/fuzz/corpus_<name>/.  A
 * finding (a crash, a sanitizer's report, a hang, an exit status a stage
 * never uses) aborts under libFuzzer, so that libFuzzer saves the input;
 * under the replay it is a "not ok" line naming the corpus file, and the
 * replay goes on with the next file. */
#ifndef FUZZ_FUZZ_H
#define FUZZ_FUZZ_H

#include <stddef.h>
#include <stdint.h>

/* The repository root, where the fixtures are (tests/data, data/). */
#ifndef FUZZ_ROOT
#define FUZZ_ROOT "."
#endif

/* The scratch folder of this process, made on first use (under $TMPDIR)
 * and removed at exit. */
const char *fuzz_dir(void);

/* Copies the file FUZZ_ROOT/src into the scratch folder as name, then the
 * text extra (if not NULL) after it; its path (static, until the next call
 * of fuzz_fixture or fuzz_file). */
const char *fuzz_fixture(const char *src, const char *name, const char *extra);

/* Writes size bytes into the scratch folder as name; its path (static,
 * until the next call). */
const char *fuzz_file(const char *name, const void *data, size_t size);

/* Runs main_fn(argc, argv) in a child process (its own process group), with
 * the data on its standard input, its standard output to nothing and its
 * standard error kept.  Returns its exit status when it ends as a stage
 * does (0, or 1 and 2 through err_die and usage errors); anything else is
 * a finding: the child's standard error is printed and fuzz_finding called
 * (-1 returned under the replay).  A child that runs longer than
 * $FUZZ_STAGE_TIMEOUT seconds (default 10) is killed: a hang.  Under
 * libFuzzer the child's coverage counters are merged into the fuzzer's.
 * With $FUZZ_VERBOSE set, every run's status and standard error go to
 * standard error (to see what a corpus file reaches). */
int fuzz_stage(int (*main_fn)(int, char **), int argc, char **argv, const uint8_t *data,
               size_t size);

/* The names row of the required columns of a stream schema (e.g.
 * "loads/1"), in the schema's order, with its newline: the header of a
 * stage's input made of rows only, so that the fuzzer mutates the rows,
 * not a header the record reader's target covers.  Static. */
const char *fuzz_names_row(const char *schema);

/* text followed by size bytes of data, in a buffer of this module (until
 * the next call); *n its length. */
const uint8_t *fuzz_join(const char *text, const uint8_t *data, size_t size, size_t *n);

/* A finding: the message on standard error, then abort() under libFuzzer;
 * under the replay a "not ok" line naming the corpus file, counted. */
void fuzz_finding(const char *fmt, ...) __attribute__((format(printf, 1, 2)));

#ifndef FUZZ_LIBFUZZER
/* Defined by the replay (tests/fuzz/replay.c): the corpus file it runs,
 * and the findings so far. */
extern const char *fuzz_replay_input;
extern int fuzz_replay_findings;
#endif

#endif
