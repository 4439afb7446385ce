/* bench_ambient.c - the fast 8-bit ambient pass and blur against their
   scalar references on the scene's depth map: median time of repeated runs, the
   ratio to the reference measured in the same run, and the error the
   speed-up costs (bytes that differ from the reference: must be 0).
   usage: bench_ambient [runs]    (build with -DAMBSHADOW_NO_SIMD for the
                                   scalar fast path) */
#define _POSIX_C_SOURCE 199309L /* clock_gettime */
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "../examples/scene_build.h"

#include <stdio.h>
#include <time.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + (double)t.tv_nsec * 1e-9;
}

static int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

typedef ambs_result (*ambient_fn)(const ambs_ambient_plan *, const unsigned char *, int, int, int,
                                  unsigned char *, int, int, int);

static double median_ms(ambient_fn fn, const ambs_ambient_plan *plan, const unsigned char *depth,
                        int w, int h, unsigned char *out, int runs)
{
    double t[101];
    int i;
    for (i = 0; i < runs; ++i) {
        double t0 = now();
        fn(plan, depth, w, h, 0, out, 0, 0, h);
        t[i] = (now() - t0) * 1e3;
    }
    qsort(t, (size_t)runs, sizeof t[0], by_value);
    return t[runs / 2];
}

int main(int argc, char **argv)
{
    static const int sizes[2][2] = {{800, 600}, {1920, 1080}};
    int runs = argc > 1 ? atoi(argv[1]) : 21, k;
    if (runs < 1 || runs > 101) runs = 21;
#if defined(__SSE2__) && !defined(AMBSHADOW_NO_SIMD)
    printf("fast path: interior loops + SSE2; %d runs each, medians\n", runs);
#else
    printf("fast path: interior loops, scalar (AMBSHADOW_NO_SIMD or no SSE2); %d runs each, medians\n", runs);
#endif
    for (k = 0; k < 2; ++k) {
        int w = sizes[k][0], h = sizes[k][1];
        size_t n = (size_t)w * (size_t)h, i, differ = 0;
        unsigned char *colour = (unsigned char *)malloc(4 * n), *depth = (unsigned char *)malloc(n);
        unsigned char *ref = (unsigned char *)malloc(n), *fast = (unsigned char *)malloc(n);
        ambs_ambient_params p = ambs_ambient_seed_shader(w, h);
        ambs_ambient_plan plan;
        double t_ref, t_fast;
        scene s;
        if (!colour || !depth || !ref || !fast || !scene_build(&s, w, h) ||
            ambs_ambient_plan_init(&plan, &p) != AMBS_OK)
            return 1;
        scene_scroll(&s, 0.0);
        scene_clear(&s, colour, depth);
        ambs_draw_sprites(colour, 0, depth, 0, w, h, s.sprite, s.count);
        t_ref = median_ms(ambs_ambient_u8_reference_rows, &plan, depth, w, h, ref, runs);
        t_fast = median_ms(ambs_ambient_u8_rows, &plan, depth, w, h, fast, runs);
        for (i = 0; i < n; ++i) differ += ref[i] != fast[i];
        printf("%4dx%-4d 16 samples: reference %8.2f ms   fast %7.2f ms   %5.1fx   bytes differing %zu\n",
               w, h, t_ref, t_fast, t_ref / t_fast, differ);
        {
            /* the rest of a CPU frame: the blur's fast path and reference, the composite */
            unsigned char *tmp = (unsigned char *)malloc(n), *blurred = (unsigned char *)malloc(n);
            unsigned char *blurred_ref = (unsigned char *)malloc(n);
            size_t blur_differ = 0;
            unsigned char *final_rgba = (unsigned char *)malloc(4 * n);
            ambs_blur_params bp = ambs_blur_default();
            ambs_blur_plan blur;
            ambs_composite_params cp = ambs_composite_default();
            double tb[101], tbr[101], tc[101];
            int r;
            if (!tmp || !blurred || !blurred_ref || !final_rgba || ambs_blur_plan_init(&blur, &bp) != AMBS_OK)
                return 1;
            for (r = 0; r < runs; ++r) {
                double t0 = now();
                ambs_blur_u8_reference(&blur, fast, w, h, 0, depth, 0, tmp, 0, blurred_ref, 0);
                tbr[r] = (now() - t0) * 1e3;
                t0 = now();
                ambs_blur_u8(&blur, fast, w, h, 0, depth, 0, tmp, 0, blurred, 0);
                tb[r] = (now() - t0) * 1e3;
                t0 = now();
                ambs_composite(&cp, colour, w, h, 0, blurred, 0, final_rgba, 0);
                tc[r] = (now() - t0) * 1e3;
            }
            qsort(tb, (size_t)runs, sizeof tb[0], by_value);
            qsort(tbr, (size_t)runs, sizeof tbr[0], by_value);
            qsort(tc, (size_t)runs, sizeof tc[0], by_value);
            for (i = 0; i < n; ++i) blur_differ += blurred[i] != blurred_ref[i];
            printf("          blur sigma 2:      reference %8.2f ms   fast %7.2f ms   %5.1fx   bytes differing %zu\n",
                   tbr[runs / 2], tb[runs / 2], tbr[runs / 2] / tb[runs / 2], blur_differ);
            printf("          composite          %6.2f ms\n", tc[runs / 2]);
            free(blurred_ref);
            free(tmp);
            free(blurred);
            free(final_rgba);
        }
        scene_free(&s);
        free(colour);
        free(depth);
        free(ref);
        free(fast);
    }
    return 0;
}
