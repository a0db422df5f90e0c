/* afile: a named output file that appears whole or not at all.  See afile.h. */
#include "afile.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char *copy(const char *s)
{
    size_t n = strlen(s) + 1;
    return memcpy(err_xrealloc(NULL, n), s, n);
}

static void release(struct afile *af)
{
    free(af->path), free(af->dest), free(af->tmp);
    af->path = af->dest = af->tmp = NULL;
    af->fp = NULL;
}

/* Creates the temporary ".BASE.PID.N" beside dest (mode: the target's if it
 * exists, else 0666 less the umask); its fd, or -1 with errno set. */
static int create_tmp(struct afile *af, const struct stat *old)
{
    const char *slash = strrchr(af->dest, '/');
    int dirlen = slash ? (int)(slash - af->dest + 1) : 0;
    const char *base = af->dest + dirlen;
    size_t size = strlen(af->dest) + 48;
    af->tmp = err_xrealloc(NULL, size);
    int fd = -1;
    /* O_EXCL: two writers (threads, processes) never share a temporary */
    for (int n = 0; n < 1000 && fd < 0; n++) {
        /* the base cut so that the name stays within NAME_MAX */
        snprintf(af->tmp, size, "%.*s.%.200s.%ld.%d", dirlen, af->dest, base, (long)getpid(), n);
        fd = open(af->tmp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd >= 0 && old)
        (void)fchmod(fd, old->st_mode & 0777); /* best effort: the data matter more */
    return fd;
}

int afile_open(struct afile *af, const char *path, struct err *e)
{
    memset(af, 0, sizeof *af);
    struct stat st;
    int exists = stat(path, &st) == 0; /* through links */
    if (exists && S_ISDIR(st.st_mode)) return err_set(e, "%s: is a directory", path);
    if (exists && !S_ISREG(st.st_mode)) {
        /* a device or FIFO: written in place, never replaced nor removed */
        if (!(af->fp = fopen(path, "wb"))) return err_set(e, "%s: %s", path, strerror(errno));
        af->path = copy(path);
        return 0;
    }
    struct stat lst;
    char *target = NULL;
    if (exists && lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode))
        target = realpath(path, NULL); /* replace the file, keep the link */
    af->path = copy(path);
    af->dest = target ? target : copy(path);
    int fd = create_tmp(af, exists ? &st : NULL);
    if (fd < 0 || !(af->fp = fdopen(fd, "wb"))) {
        int why = errno;
        if (fd >= 0) {
            close(fd);
            unlink(af->tmp);
        }
        release(af);
        return err_set(e, "%s: %s", path, strerror(why));
    }
    return 0;
}

int afile_close(struct afile *af, struct err *e)
{
    if (!af->fp) {
        release(af);
        return err_set(e, "afile_close: not open");
    }
    int why = 0;
    if (ferror(af->fp)) why = errno ? errno : EIO;
    if (fflush(af->fp) != 0 && !why) why = errno;
    /* the data on the disk before the name points at them (EINVAL: a file
     * system that cannot sync) */
    if (!why && af->tmp && fsync(fileno(af->fp)) != 0 && errno != EINVAL) why = errno;
    if (fclose(af->fp) != 0 && !why) why = errno;
    af->fp = NULL;
    int rc = 0;
    if (why)
        rc = err_set(e, "%s: write error: %s", af->path, strerror(why));
    else if (af->tmp && rename(af->tmp, af->dest) != 0)
        rc = err_set(e, "%s: cannot replace it with %s: %s", af->path, af->tmp, strerror(errno));
    if (rc && af->tmp) unlink(af->tmp);
    release(af);
    return rc;
}

void afile_discard(struct afile *af)
{
    if (af->fp) fclose(af->fp);
    if (af->tmp) unlink(af->tmp);
    release(af);
}
