/* probe_egl.c - exits 0 when a headless GL 3.3 core context opens (for tests/have.sh). */
#include "../examples/egl_headless.h"
#include <GL/glcorearb.h>

int main(void)
{
    egl_headless e;
    char err[512];
    if (!egl_headless_open(&e, 0, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return 1;
    }
    egl_headless_close(&e);
    return 0;
}
