/* fuzz_main.c - runs a libFuzzer target without libFuzzer: each argument
   is a file or a directory of files, fed to LLVMFuzzerTestOneInput once.
   Replays the regression corpus under any compiler (and its sanitizers). */
#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static int run_file(const char *path)
{
    FILE *f = fopen(path, "rb");
    unsigned char *buf;
    long n;
    if (!f) return 0;
    if (fseek(f, 0, SEEK_END) != 0 || (n = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        fclose(f);
        return 0;
    }
    buf = (unsigned char *)malloc((size_t)n + 1);
    if (!buf || fread(buf, 1, (size_t)n, f) != (size_t)n) {
        free(buf);
        fclose(f);
        return 0;
    }
    fclose(f);
    LLVMFuzzerTestOneInput(buf, (size_t)n);
    free(buf);
    return 1;
}

int main(int argc, char **argv)
{
    int i, count = 0;
    for (i = 1; i < argc; ++i) {
        DIR *d = opendir(argv[i]);
        if (!d) {
            if (!run_file(argv[i])) {
                fprintf(stderr, "fuzz_main: cannot read %s\n", argv[i]);
                return 1;
            }
            ++count;
            continue;
        }
        for (;;) {
            struct dirent *e = readdir(d);
            char path[4096];
            if (!e) break;
            if (e->d_name[0] == '.') continue;
            snprintf(path, sizeof path, "%s/%s", argv[i], e->d_name);
            if (!run_file(path)) {
                fprintf(stderr, "fuzz_main: cannot read %s\n", path);
                closedir(d);
                return 1;
            }
            ++count;
        }
        closedir(d);
    }
    printf("replayed %d inputs\n", count);
    return 0;
}
