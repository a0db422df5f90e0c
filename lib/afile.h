/* afile: a named output file that appears whole or not at all.
 *
 * afile_open() writes to a temporary file beside the target (in its
 * directory, so that the rename is atomic); afile_close() checks every write
 * (ferror, fflush, fsync, fclose) and only then renames the temporary over
 * the target.  On any error, or on afile_discard(), the temporary is removed
 * and the target is left as it was: a full disk, a killed run or a bad input
 * never leaves a truncated file under the target's name, and a reader of the
 * target (another process sharing a cache) sees the old file or the new one.
 *
 * A target that exists and is not a regular file (/dev/stdout, /dev/full, a
 * FIFO) cannot be replaced: it is written in place, still checked, and never
 * removed.  A symbolic link to a regular file is followed: the file it names
 * is replaced and the link kept.  A temporary left by a killed process is
 * named ".NAME.PID.N" beside the target. */
#ifndef VTOL_AFILE_H
#define VTOL_AFILE_H

#include "err.h"

#include <stdio.h>

struct afile {
    FILE *fp;   /* write here (binary mode: no translation on any system) */
    char *path; /* the target as given, for messages */
    char *dest; /* what the temporary is renamed to: the target, or the file it links to */
    char *tmp;  /* the temporary; NULL when the target is written in place */
};

/* Opens the temporary (or the target in place); on failure e names path
 * and the reason, and af holds nothing to close. */
int afile_open(struct afile *af, const char *path, struct err *e);

/* Checks the writes, closes and renames; -1 with e naming the path and the
 * reason (e.g. "No space left on device") after removing the temporary.
 * af is freed either way. */
int afile_close(struct afile *af, struct err *e);

/* Closes and removes the temporary, leaving the target as it was (a
 * target written in place keeps what was written).  Safe on an af whose
 * open failed or that is already closed. */
void afile_discard(struct afile *af);

#endif
