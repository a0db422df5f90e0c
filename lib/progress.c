#include "progress.h"

#include "err.h"

#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

double progress_clock(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

void progress_init(struct progress *p)
{
    p->bar = err_is_verbose() && isatty(2);
    p->t0_s = progress_clock();
    p->drawn_s = -1;
}

void progress_bar(struct progress *p, const char *label, long done, long total, const char *unit)
{
    if (!p->bar) return;
    if (done >= total) {
        if (p->drawn_s >= 0) fputs("\r\033[K", stderr);
        p->drawn_s = -1;
        fflush(stderr);
        return;
    }
    double now = progress_clock();
    if (p->drawn_s >= 0 && now - p->drawn_s < 0.1) return;
    p->drawn_s = now;
    enum { WIDTH = 40 };
    int k = total > 0 ? (int)(WIDTH * (double)done / total) : 0;
    fprintf(stderr, "\r%s: %s [%.*s%*s] %ld/%ld %s", err_prog(), label, k,
            "########################################", WIDTH - k, "", done, total, unit);
    fflush(stderr);
}

char *progress_left(double elapsed_s, double done, char *buf, size_t size)
{
    if (!(done > 0 && done <= 1) || !(elapsed_s >= 0)) {
        snprintf(buf, size, "time left unknown");
        return buf;
    }
    double left = elapsed_s * (1 - done) / done;
    if (done == 1)
        snprintf(buf, size, "done");
    else if (left < 60)
        snprintf(buf, size, "about %.0f s left", ceil(left));
    else if (left < 3600)
        snprintf(buf, size, "about %d min %d s left", (int)(left / 60), (int)fmod(left, 60));
    else
        snprintf(buf, size, "about %d h %d min left", (int)(left / 3600), (int)fmod(left / 60, 60));
    return buf;
}

long progress_input_lines(const char *path)
{
    int fd = strcmp(path, "-") ? open(path, O_RDONLY) : 0;
    struct stat sb;
    long n = -1;
    if (fd >= 0 && fstat(fd, &sb) == 0 && S_ISREG(sb.st_mode)) {
        char buf[1 << 16];
        ssize_t got;
        off_t at = 0;
        n = 0;
        while ((got = pread(fd, buf, sizeof buf, at)) > 0) {
            for (const char *c = buf; (c = memchr(c, '\n', (size_t)(buf + got - c))); c++)
                n++;
            at += got;
        }
        n = got < 0 ? -1 : n + 1; /* the last line may lack its newline */
    }
    if (fd > 0) close(fd);
    return n;
}
