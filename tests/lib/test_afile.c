/* Unit tests of lib/afile: a named output appears whole or not at all.  A
 * full disk is made by /dev/full (ENOSPC, written in place) and, for the
 * temporary that is renamed, by a file size limit (RLIMIT_FSIZE with SIGXFSZ
 * ignored: EFBIG), which needs no mount. */
#include "afile.h"
#include "check.h"

#include <dirent.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[256];

/* The entries of the scratch directory besides . and .. */
static int entries(void)
{
    DIR *d = opendir(dir);
    int n = 0;
    for (const struct dirent *de; d && (de = readdir(d));)
        n += strcmp(de->d_name, ".") != 0 && strcmp(de->d_name, "..") != 0;
    if (d) closedir(d);
    return n;
}

static void slurp(const char *path, char *buf, size_t size)
{
    FILE *fp = fopen(path, "rb");
    size_t n = fp ? fread(buf, 1, size - 1, fp) : 0;
    buf[n] = '\0';
    if (fp) fclose(fp);
}

static int put(const char *path, const char *text, struct err *e)
{
    struct afile af;
    if (afile_open(&af, path, e)) return -1;
    fputs(text, af.fp);
    return afile_close(&af, e);
}

/* Writes n bytes under a file size limit of 1000 bytes. */
static int put_limited(const char *path, size_t n, struct err *e)
{
    struct rlimit old, lim = {1000, 1000};
    getrlimit(RLIMIT_FSIZE, &old);
    lim.rlim_max = old.rlim_max;
    void (*h)(int) = signal(SIGXFSZ, SIG_IGN);
    setrlimit(RLIMIT_FSIZE, &lim);
    struct afile af;
    int rc = afile_open(&af, path, e);
    if (rc == 0) {
        for (size_t i = 0; i < n; i++)
            putc('x', af.fp);
        rc = afile_close(&af, e);
    }
    setrlimit(RLIMIT_FSIZE, &old);
    signal(SIGXFSZ, h);
    return rc;
}

int main(void)
{
    snprintf(dir, sizeof dir, "%s/test_afile.XXXXXX", getenv("TMPDIR") ? getenv("TMPDIR") : "/tmp");
    if (!mkdtemp(dir)) {
        perror(dir);
        return 1;
    }
    char path[512], link[512], buf[4096];
    struct err e;
    snprintf(path, sizeof path, "%s/out.txt", dir);
    snprintf(link, sizeof link, "%s/link.txt", dir);

    CHECK(put(path, "one\n", &e) == 0, "a new file is written");
    slurp(path, buf, sizeof buf);
    CHECK_STR(buf, "one\n", "its contents");
    CHECK(entries() == 1, "no temporary is left");

    chmod(path, 0640);
    CHECK(put(path, "two\n", &e) == 0, "an existing file is replaced");
    slurp(path, buf, sizeof buf);
    struct stat st;
    CHECK(stat(path, &st) == 0 && (st.st_mode & 0777) == 0640, "its mode is kept");
    CHECK_STR(buf, "two\n", "the new contents");

    /* discarded: the old file as it was, nothing else */
    struct afile af;
    CHECK(afile_open(&af, path, &e) == 0, "open over an existing file");
    fputs("half a file", af.fp);
    CHECK(entries() == 2, "the data go to a temporary beside it");
    afile_discard(&af);
    afile_discard(&af); /* twice: harmless */
    slurp(path, buf, sizeof buf);
    CHECK_STR(buf, "two\n", "afile_discard leaves the old file as it was");
    CHECK(entries() == 1, "and removes the temporary");

    /* a write error on the temporary (EFBIG here, ENOSPC on a full disk) */
    CHECK(put_limited(path, 500, &e) == 0, "within the file size limit");
    CHECK(put_limited(path, 5000, &e) == -1 && strstr(e.msg, path) && strstr(e.msg, "write error"),
          "a write error fails, naming the file");
    slurp(path, buf, sizeof buf);
    CHECK(strlen(buf) == 500, "the target is left whole, as it was");
    CHECK(entries() == 1, "no temporary is left after the write error");
    char fresh[512];
    snprintf(fresh, sizeof fresh, "%s/fresh.txt", dir);
    CHECK(put_limited(fresh, 5000, &e) == -1 && access(fresh, F_OK) != 0,
          "a new file that fails is never created");

    /* a link to a regular file: the file replaced, the link kept */
    if (symlink("out.txt", link) == 0) {
        CHECK(put(link, "three\n", &e) == 0, "written through a link");
        struct stat ls;
        CHECK(lstat(link, &ls) == 0 && S_ISLNK(ls.st_mode), "the link is kept");
        slurp(path, buf, sizeof buf);
        CHECK_STR(buf, "three\n", "the file it names is replaced");
        CHECK(entries() == 2, "no temporary is left beside the link");
        unlink(link);
    }

    /* devices are written in place and never removed */
    if (access("/dev/full", W_OK) == 0) {
        CHECK(put("/dev/full", "x\n", &e) == -1 && strstr(e.msg, "/dev/full: write error"),
              "/dev/full: a full disk is an error");
        CHECK(stat("/dev/full", &st) == 0 && S_ISCHR(st.st_mode), "/dev/full is not removed");
        if (symlink("/dev/full", link) == 0) {
            CHECK(put(link, "x\n", &e) == -1 && strstr(e.msg, "write error"),
                  "a link to /dev/full: the write error");
            struct stat ls;
            CHECK(lstat(link, &ls) == 0 && S_ISLNK(ls.st_mode), "the link to /dev/full is kept");
            unlink(link);
        }
    }
    CHECK(put("/dev/null", "x\n", &e) == 0, "/dev/null is written in place");
    CHECK(stat("/dev/null", &st) == 0 && S_ISCHR(st.st_mode), "/dev/null is still a device");

    CHECK(put(dir, "x", &e) == -1 && strstr(e.msg, "is a directory"), "a directory is refused");
    char missing[600];
    snprintf(missing, sizeof missing, "%s/no/such/out.txt", dir);
    CHECK(put(missing, "x", &e) == -1 && strstr(e.msg, missing), "a missing directory, named");

    unlink(path);
    rmdir(dir);
    return check_done();
}
