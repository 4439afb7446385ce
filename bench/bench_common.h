/* bench_common.h - what every bench shares: a clock, medians, the
   baseline every ratio is against (the seed's shader transliterated pixel
   by pixel) and the table of quality variants. Define _POSIX_C_SOURCE
   (clock_gettime) before any include, and include ambshadow.h first. */
#ifndef BENCH_COMMON_H
#define BENCH_COMMON_H
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static inline double now_ms(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec * 1e3 + (double)t.tv_nsec * 1e-6;
}

static inline int by_value(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

/* The seed's GLSL, pixel by pixel, as written: float UV coordinates per
   pixel and sample, a nearest lookup with clamp, the float comparisons,
   the result to 8 bits. No plan, no integer offsets: what one writes first. */
static inline void seed_shader_naive(const unsigned char *depth, int w, int h, unsigned char *out)
{
    static const float samples[16][2] = {
        {0.007937789f, 0.73124397f}, {-0.10177308f, -0.6509396f}, {-0.9906806f, -0.63400936f},
        {-0.5583586f, -0.3614012f},  {0.7163085f, 0.22836149f},   {-0.65210974f, 0.37117887f},
        {-0.12714535f, 0.112056136f}, {0.48898065f, -0.66669613f}, {-0.9744036f, 0.9155904f},
        {0.9274436f, -0.9896486f},   {0.9782181f, 0.90990245f},   {0.96427417f, -0.25506377f},
        {-0.5021933f, -0.9712455f},  {0.3091557f, -0.17652994f},  {0.4665941f, 0.96454906f},
        {-0.461774f, 0.9360856f}};
    int x, y, i;
    for (y = 0; y < h; ++y)
        for (x = 0; x < w; ++x) {
            /* GL's texture coordinates: row 0 at the bottom */
            float u = ((float)x + 0.5f) / (float)w, v = ((float)(h - 1 - y) + 0.5f) / (float)h;
            float base = depth[(size_t)y * (size_t)w + (size_t)x] / 255.0f, ambient = 1.0f;
            for (i = 0; i < 16; ++i) {
                float su = u + 0.001f + samples[i][0] * 0.007f, sv = v + 0.003f + samples[i][1] * 0.007f;
                int tx = (int)floorf(su * (float)w), ty = (int)floorf(sv * (float)h);
                float diff;
                tx = tx < 0 ? 0 : tx >= w ? w - 1 : tx;
                ty = ty < 0 ? 0 : ty >= h ? h - 1 : ty;
                diff = depth[(size_t)(h - 1 - ty) * (size_t)w + (size_t)tx] / 255.0f - base;
                if (diff < 0.08f && diff > 0.01f) ambient -= 0.08f - diff;
            }
            ambient = ambient < 0.0f ? 0.0f : ambient;
            out[(size_t)y * (size_t)w + (size_t)x] = (unsigned char)(ambient * 255.0f + 0.5f);
        }
}

/* The quality variants every bench measures.  X(label, taps a pixel, sample set (0: the seed's), interleave, half
   resolution, blur: 0 Gaussian, 1 box, 2 none; depth-aware blur) */
#define VARIANTS(X)                                                 \
    X("seed 16 (SEED)", 16, 0, 0, 0, 0, 0)                         \
    X("spiral 4", 4, 4, 0, 0, 0, 0)                                \
    X("spiral 8", 8, 8, 0, 0, 0, 0)                                \
    X("spiral 12", 12, 12, 0, 0, 0, 0)                             \
    X("spiral 16", 16, 16, 0, 0, 0, 0)                             \
    X("spiral 24", 24, 24, 0, 0, 0, 0)                             \
    X("spiral 32", 32, 32, 0, 0, 0, 0)                             \
    X("spiral 64", 64, 64, 0, 0, 0, 0)                             \
    X("interleaved 4 of 16, plain blur", 4, 16, 1, 0, 0, 0)        \
    X("interleaved 4 of 16 (MEDIUM)", 4, 16, 1, 0, 0, 1)           \
    X("interleaved 4 of 16, box (LOW)", 4, 16, 1, 0, 1, 1)         \
    X("interleaved 8 of 32 (HIGH)", 8, 32, 1, 0, 0, 1)             \
    X("interleaved 16 of 64 (ULTRA)", 16, 64, 1, 0, 0, 1)          \
    X("half res, spiral 16", 16, 16, 0, 1, 0, 0)                   \
    X("half res, interleaved 4 of 16", 4, 16, 1, 1, 0, 0)          \
    X("spiral 16, box blur", 16, 16, 0, 0, 1, 0)                   \
    X("spiral 16, depth-aware blur", 16, 16, 0, 0, 0, 1)           \
    X("spiral 16, no blur", 16, 16, 0, 0, 2, 0)

typedef struct variant {
    const char *label;
    int taps, set, interleave, half, blur, aware;
} variant;
#define VARIANT_ROW(label, taps, set, il, half, blur, aware) {label, taps, set, il, half, blur, aware},
static const variant variants[] = {VARIANTS(VARIANT_ROW)};
enum { NV = sizeof variants / sizeof variants[0] };

/* A variant's parameters on the seed shader's geometry for w x h (blur
   "none" is sigma 0). Needs ambshadow.h included first. */
static inline void variant_params(const variant *v, int w, int h, ambs_ambient_params *ap, ambs_blur_params *bp)
{
    *ap = ambs_ambient_seed_shader(w, h);
    *bp = ambs_blur_default();
    ap->sample_count = v->taps;
    ap->samples = v->set ? ambs_sample_set(v->set) : NULL;
    ap->interleave = v->interleave;
    ap->half_resolution = v->half;
    bp->shape = v->blur == 1 ? AMBS_BLUR_BOX : AMBS_BLUR_GAUSSIAN;
    if (v->blur == 2) bp->sigma = 0.0f;
    bp->depth_aware = v->aware;
}

/* A fused call's description: the images, the plans (NULL: defaults) and
   the scratch (sized for the plan's blur). Needs ambshadow.h first. */
static inline ambs_shade_desc bench_shade_desc(const unsigned char *depth, const unsigned char *colour,
                                               unsigned char *out, int w, int h, const ambs_ambient_plan *plan,
                                               const ambs_blur_plan *blur, void *scratch, size_t scratch_size)
{
    ambs_shade_desc d;
    memset(&d, 0, sizeof d);
    d.depth = depth;
    d.colour = colour;
    d.out = out;
    d.width = w;
    d.height = h;
    d.ambient = plan;
    d.blur = blur;
    d.scratch = scratch;
    d.scratch_size = scratch_size;
    return d;
}

/* The median of n timings (sorts them). */
static inline double median_ms(double *t, int n)
{
    qsort(t, (size_t)n, sizeof *t, by_value);
    return t[n / 2];
}

/* The baseline: the median of runs (at most 16) of the naive seed shader. */
static inline double time_seed_shader(const unsigned char *depth, int w, int h, unsigned char *out, int runs)
{
    double t[16];
    int i;
    for (i = 0; i < runs && i < 16; ++i) {
        double t0 = now_ms();
        seed_shader_naive(depth, w, h, out);
        t[i] = now_ms() - t0;
    }
    return median_ms(t, i);
}
#endif
