/* Unit tests of lib/err: err_set, and err_prefix, which puts a place before
 * a message already in the error (the old message may be an argument). */
#include "check.h"
#include "err.h"

#include <string.h>

int main(void)
{
    struct err e;
    CHECK(err_set(&e, "%s:%d: bad", "a.ecsv", 3) == -1, "err_set returns -1");
    CHECK_STR(e.msg, "a.ecsv:3: bad", "err_set formats");
    CHECK(err_set(NULL, "x") == -1 && err_prefix(NULL, "y") == -1, "a NULL error is allowed");

    err_set(&e, "column r_m: not a number");
    CHECK(err_prefix(&e, "%s:%ld", "blade.ecsv", 12L) == -1, "err_prefix returns -1");
    CHECK_STR(e.msg, "blade.ecsv:12: column r_m: not a number", "the place before the message");
    err_prefix(&e, "bemt");
    CHECK_STR(e.msg, "bemt: blade.ecsv:12: column r_m: not a number", "prefixed twice");

    /* the old message as an argument of the prefix: copied before formatting */
    err_set(&e, "abc");
    err_prefix(&e, "[%s]", e.msg);
    CHECK_STR(e.msg, "[abc]: abc", "the message as the prefix's own argument");

    /* long messages are cut at the buffer, never overrun it; the prefix is kept */
    char big[3000];
    memset(big, 'm', sizeof big - 1);
    big[sizeof big - 1] = '\0';
    err_set(&e, "%s", big);
    CHECK(strlen(e.msg) == sizeof e.msg - 1, "a long message fills the buffer");
    err_prefix(&e, "file.ecsv:1");
    CHECK(strlen(e.msg) == sizeof e.msg - 1 && strncmp(e.msg, "file.ecsv:1: mmm", 16) == 0,
          "a prefix before a full buffer: the end of the message is cut");
    err_set(&e, "tail");
    err_prefix(&e, "%s", big);
    CHECK(strlen(e.msg) == sizeof e.msg - 1 && e.msg[0] == 'm', "a prefix longer than the buffer");

    /* an empty message: the prefix and the separator */
    e.msg[0] = '\0';
    err_prefix(&e, "here");
    CHECK_STR(e.msg, "here: ", "an empty message");
    return check_done();
}
