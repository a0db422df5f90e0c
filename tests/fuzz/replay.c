/* replay: runs the fuzz target over every file of the corpus directories
 * given: an "ok" line at the end, a "not ok" line for each finding of the
 * target (tests/fuzz/fuzz.h); a crash fails the test run. */
#include "err.h"
#include "fuzz.h"

#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

const char *fuzz_replay_input;
int fuzz_replay_findings;

static int cmp(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

int main(int argc, char **argv)
{
    int files = 0;
    for (int a = 1; a < argc; a++) {
        DIR *d = opendir(argv[a]);
        if (!d) {
            printf("not ok - cannot open corpus %s\n", argv[a]);
            return 1;
        }
        char **names = NULL;
        int n = 0;
        for (struct dirent *de; (de = readdir(d));) {
            if (de->d_name[0] == '.') continue;
            names = err_xrealloc(names, (size_t)(n + 1) * sizeof *names);
            names[n++] = strdup(de->d_name);
        }
        closedir(d);
        if (n > 0) qsort(names, (size_t)n, sizeof *names, cmp);
        for (int i = 0; i < n; i++) {
            char path[4096];
            snprintf(path, sizeof path, "%s/%s", argv[a], names[i]);
            FILE *f = fopen(path, "rb");
            if (!f) {
                printf("not ok - cannot read %s\n", path);
                return 1;
            }
            uint8_t *buf = NULL;
            size_t len = 0, cap = 0;
            for (;;) {
                if (len == cap) buf = err_xrealloc(buf, cap = cap ? 2 * cap : 4096);
                size_t k = fread(buf + len, 1, cap - len, f);
                if (k == 0) break;
                len += k;
            }
            fclose(f);
            fuzz_replay_input = path;
            LLVMFuzzerTestOneInput(buf, len);
            free(buf);
            free(names[i]);
            files++;
        }
        free(names);
    }
    if (fuzz_replay_findings == 0)
        printf("ok - %d corpus files replayed without a crash or a finding\n", files);
    return files > 0 && fuzz_replay_findings == 0 ? 0 : 1;
}
