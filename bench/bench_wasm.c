/* bench_wasm.c - the CPU path as WebAssembly in node (issue 19): the
   example scene at 1920x1080, the seed's geometry, medians of repeated
   runs, one thread, against the naive per-pixel seed shader built the same
   way and timed in the same run. make bench builds it twice, plain wasm
   and with -msimd128, and prints both rows under one header.
   usage: node bench_wasm.js [--header] */
#define _POSIX_C_SOURCE 200112L
#define AMBSHADOW_IMPLEMENTATION
#define AMBSHADOW_NO_GL
#include "../ambshadow.h"
#include "../examples/scene_build.h"
#include "bench_common.h"

#include <stdio.h>
#include <string.h>

enum { W = 1920, H = 1080, RUNS = 9 };

int main(int argc, char **argv)
{
    unsigned char *colour = (unsigned char *)malloc(4 * W * H), *depth = (unsigned char *)malloc(W * H);
    unsigned char *raw = (unsigned char *)malloc(W * H), *tmp = (unsigned char *)malloc(W * H);
    unsigned char *blurred = (unsigned char *)malloc(W * H), *out = (unsigned char *)malloc(4 * W * H);
    unsigned char *naive = (unsigned char *)malloc(W * H);
    ambs_ambient_params ap = ambs_ambient_seed_shader(W, H);
    ambs_blur_params bp = ambs_blur_default();
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_shade_desc d;
    double t[3][RUNS], t_naive;
    scene sc;
    size_t differ = 0, i;
    int r;
    if (!colour || !depth || !raw || !tmp || !blurred || !out || !naive || !scene_build(&sc, W, H) || ambs_ambient_plan_init(&plan, &ap) != AMBS_OK ||
        ambs_blur_plan_init(&blur, &bp) != AMBS_OK)
        return 1;
    scene_draw(&sc, 0.0, colour, depth);
    d = bench_shade_desc(depth, colour, out, W, H, &plan, &blur, malloc(ambs_shade_scratch_size(&blur, W, 0)),
                         ambs_shade_scratch_size(&blur, W, 0));
    if (!d.scratch) return 1;
    t_naive = time_seed_shader(depth, W, H, naive, 3);
    for (r = 0; r < RUNS; ++r) {
        double t0 = now_ms(), t1, t2;
        ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(raw, W, H, 0));
        t1 = now_ms();
        ambs_blur_u8(&blur, ambs_image_make(raw, W, H, 0), ambs_image_make(depth, W, H, 0),
            ambs_image_make(tmp, W, H, 0), ambs_image_make(blurred, W, H, 0));
        t2 = now_ms();
        ambs_shade(&d);
        t[0][r] = t1 - t0;
        t[1][r] = t2 - t1;
        t[2][r] = now_ms() - t2;
    }
    for (i = 0; i < (size_t)W * H; ++i) differ += naive[i] != raw[i]; /* (and the naive loop is not optimised away) */
    if (argc > 1 && !strcmp(argv[1], "--header"))
        printf("\n## WebAssembly in node (bench/bench_wasm.c)\n\n"
               "The scene at %dx%d, the seed's geometry, one thread, medians of %d runs; emscripten -O2, run "
               "by node. Each build times the naive per-pixel seed shader (built the same way) in the same "
               "run.\n\n| build | naive seed shader | ambient | blur sigma 2 | ambs_shade (whole frame) | "
               "ambs_shade vs naive | the ambient's bytes differing from the naive shader's |\n|---|---|---|---|---|---|---|\n",
               W, H, RUNS);
    printf("| %s | %.1f ms | %.2f ms | %.2f ms | %.2f ms | %.0fx | %zu |\n", ambs_cpu_path(), t_naive,
           median_ms(t[0], RUNS), median_ms(t[1], RUNS), median_ms(t[2], RUNS), t_naive / median_ms(t[2], RUNS), differ);
    scene_free(&sc);
    free(d.scratch);
    free(colour); free(depth); free(raw); free(tmp); free(blurred); free(out); free(naive);
    return 0;
}
