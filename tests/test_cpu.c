/* test_cpu.c - the CPU reference pipeline against hand-computed cases,
   independent re-derivations (brute force, double arithmetic, a per-pixel
   transliteration of the seed's GLSL) and invariants. */
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "test.h"

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* ---- helpers ------------------------------------------------------------- */

static unsigned hash2(unsigned x, unsigned y)
{
    unsigned h = x * 2654435761u ^ (y + 0x9E3779B9u) * 40503u;
    h ^= h >> 15;
    h *= 2246822519u;
    return h ^ (h >> 13);
}

/* A layered depth map: blocks of depths chosen so that neighbouring levels
   differ by amounts on both sides of threshold and cutoff. */
static void layered_depth(unsigned char *d, int w, int h, unsigned seed)
{
    static const unsigned char levels[] = {0, 60, 62, 63, 70, 80, 81, 83, 100, 120, 121, 140, 200, 255};
    int x, y;
    for (y = 0; y < h; ++y)
        for (x = 0; x < w; ++x)
            d[(size_t)y * (size_t)w + (size_t)x] =
                levels[hash2((unsigned)(x / 5) + seed, (unsigned)(y / 4)) % sizeof levels];
}

/* count samples at a fixed pixel offset: plans whose offsets are known
   exactly. Below 16, the plan's other taps (of 16) sit on the pixel itself
   (L = 0 never casts), so each of the count weighs one seed sample, 1/16. */
static ambs_ambient_plan one_offset_plan(int count, float dx, float dy)
{
    static const float zeros[2 * AMBS_MAX_SAMPLES];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    int i;
    p.sample_count = count;
    p.samples = zeros;
    p.spread_x = p.spread_y = 0.0f;
    p.offset_x = dx;
    p.offset_y = dy;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    for (i = count; i < 16; ++i) plan.dx[i] = plan.dy[i] = 0;
    if (count < 16) {
        plan.count = 16;
        plan.tap_weight = 1.0f;
    }
    return plan;
}

/* 16 taps for spread 1 and offset (1, 0): tap 0 one pixel right, the
   other 15 on the pixel itself, so the one casts as one seed sample. */
static const float one_right_of_16[32] = {0, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0,
                                          -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0};
static void one_right_params(ambs_ambient_params *p)
{
    p->sample_count = 16;
    p->samples = one_right_of_16;
    p->spread_x = p->spread_y = 1.0f;
    p->offset_x = 1.0f;
    p->offset_y = 0.0f;
}

/* A fused call on packed images: the fields every test sets (the rest 0,
   the defaults). */
static ambs_shade_desc shade_desc(const unsigned char *depth, const unsigned char *colour, unsigned char *out, int w,
                                  int h, const ambs_ambient_plan *plan, const ambs_blur_plan *blur, void *scratch,
                                  size_t scratch_size)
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

/* Whether n bytes still hold the 0xAB a test filled them with. */
static int untouched(const unsigned char *p, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (p[i] != 0xAB) return 0;
    return 1;
}

/* ---- result strings ------------------------------------------------------- */

static void test_result_strings(void)
{
    int i, j;
    for (i = 0; i < AMBS_RESULT_COUNT; ++i) {
        const char *s = ambs_result_string((ambs_result)i);
        CHECK(s != NULL && s[0] != 0);
        for (j = 0; j < i; ++j) CHECK(strcmp(s, ambs_result_string((ambs_result)j)) != 0);
    }
    CHECK(strstr(ambs_result_string(AMBS_RESULT_COUNT), "unknown") != NULL);
}

/* ---- plan ------------------------------------------------------------------ */

static void test_offset_rounding_half_up(void)
{
    static const float off[][2] = {{0.5f, 1}, {-0.5f, 0}, {1.49f, 1}, {-1.5f, -1}, {-1.51f, -2}, {2.5f, 3}};
    size_t i;
    for (i = 0; i < sizeof off / sizeof off[0]; ++i) {
        ambs_ambient_plan plan = one_offset_plan(1, off[i][0], -off[i][0]);
        CHECK_EQ_INT(plan.dx[0], (int)off[i][1]);
        /* -v rounds half up too: -0.5 -> 0, 0.5 -> 1, ... */
        CHECK_EQ_INT(plan.dy[0], (int)floor(-(double)off[i][0] + 0.5));
    }
    {
        static const float s[2] = {1.0f, -1.0f};
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan;
        p.sample_count = 1;
        p.samples = s;
        p.spread_x = 2.25f;
        p.spread_y = 3.75f;
        p.offset_x = p.offset_y = 0.0f;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(plan.dx[0], 2);  /* floor(2.25 + 0.5) */
        CHECK_EQ_INT(plan.dy[0], -4); /* floor(-3.75 + 0.5) = floor(-3.25) */
    }
}

/* level_min/level_max against a brute-force scan of every level difference
   with the model's comparison threshold*255 < L < cutoff*255 in double. */
static void test_level_bounds_brute_force(void)
{
    int k, d;
    for (k = 0; k < 255; ++k)
        for (d = -1; d <= 1; ++d) {
            float t = (float)k / 255.0f, c;
            ambs_ambient_params p = ambs_ambient_default();
            ambs_ambient_plan plan;
            int L;
            if (d < 0) t = nextafterf(t, 0.0f);
            if (d > 0) t = nextafterf(t, 1.0f);
            c = t + 0.08f > 1.0f ? 1.0f : t + 0.08f;
            if (t < 0.0f || t >= 1.0f || c <= t) continue;
            p.threshold = t;
            p.cutoff = c;
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
            for (L = -255; L <= 255; ++L)
                CHECK_EQ_INT((double)t * 255.0 < L && L < (double)c * 255.0,
                             plan.level_min <= L && L <= plan.level_max);
        }
    {
        ambs_ambient_plan plan;
        ambs_ambient_params p = ambs_ambient_default();
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(plan.level_min, 3);     /* 0.01 * 255 = 2.55   */
        CHECK_EQ_INT(plan.level_max, 20);    /* 0.08 * 255 = 20.4   */
        CHECK_EQ_INT(plan.cutoff_q, 5222);   /* 20.4 * 256 = 5222.4 */
        p.threshold = 0.2f;                  /* 0.2f * 255 = 51.0000008 */
        p.cutoff = 0.3f;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(plan.level_min, 52);
    }
}

/* ---- ambient, 8-bit ----------------------------------------------------------- */

static void test_ambient_u8_hand(void)
{
    /* One sample one pixel to the right; threshold 0.01 (L >= 3 casts),
       cutoff 0.08 (L <= 20 casts, each casting 20.4 - L levels). */
    static const unsigned char depth[10] = {100, 103, 100, 102, 100, 120, 100, 121, 110, 100};
    /* x=0 sees L=3: 255 - 17.4 = 237.6 -> 238.  x=1 sees L=-3: 255.
       x=2 sees L=2 (not above 2.55): 255.  x=4 sees L=20: 255 - 0.4 -> 255.
       x=6 sees L=21 (not below 20.4): 255.  x=7 sees L=-11: 255.
       x=8 sees L=-10: 255.  x=9 clamps to itself: 255.
       x=3 sees L=-2, x=5 sees L=-20: 255. */
    static const unsigned char want[10] = {238, 255, 255, 255, 255, 255, 255, 255, 255, 255};
    /* With L = 10 (x=6 of the second row): 255 - 10.4 = 244.6 -> 245. */
    static const unsigned char depth2[3] = {100, 110, 110};
    unsigned char out[10];
    ambs_ambient_plan plan = one_offset_plan(1, 1.0f, 0.0f);
    int x;
    CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, 10, 1, 0, out, 0), AMBS_OK);
    for (x = 0; x < 10; ++x) CHECK_EQ_INT(out[x], want[x]);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, depth2, 3, 1, 0, out, 0), AMBS_OK);
    CHECK_EQ_INT(out[0], 245);
    CHECK_EQ_INT(out[1], 255);
}

static void test_ambient_u8_clamps_at_zero(void)
{
    static const unsigned char depth[2] = {0, 3};
    unsigned char out[2];
    ambs_ambient_plan plan;
    /* 16 maximal casters: 16 * 17.4 = 278.4 > 255 -> 0; 14: 255 - 243.6 -> 11 */
    plan = one_offset_plan(16, 1.0f, 0.0f);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, 2, 1, 0, out, 0), AMBS_OK);
    CHECK_EQ_INT(out[0], 0);
    plan = one_offset_plan(14, 1.0f, 0.0f);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, 2, 1, 0, out, 0), AMBS_OK);
    CHECK_EQ_INT(out[0], 11);
    plan = one_offset_plan(AMBS_MAX_SAMPLES, 1.0f, 0.0f);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, 2, 1, 0, out, 0), AMBS_OK);
    CHECK_EQ_INT(out[0], 0);
}

static void test_ambient_u8_edge_clamp(void)
{
    /* Offset (-5, +5) reads past the bottom-left corner: clamped to (0, 2). */
    unsigned char depth[9], out[9];
    ambs_ambient_plan plan = one_offset_plan(1, -5.0f, 5.0f);
    int i;
    memset(depth, 100, sizeof depth);
    depth[2 * 3 + 0] = 110;
    CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, 3, 3, 0, out, 0), AMBS_OK);
    for (i = 0; i < 9; ++i) CHECK_EQ_INT(out[i], i == 6 ? 255 : 245);
}

static void test_ambient_u8_stride(void)
{
    /* The same 3x3 case in padded rows: padding is never read or written. */
    unsigned char depth[3 * 7], out[3 * 5];
    ambs_ambient_plan plan = one_offset_plan(1, -5.0f, 5.0f);
    int x, y;
    memset(depth, 250, sizeof depth);
    memset(out, 7, sizeof out);
    for (y = 0; y < 3; ++y)
        for (x = 0; x < 3; ++x) depth[y * 7 + x] = (x == 0 && y == 2) ? 110 : 100;
    CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, 3, 3, 7, out, 5), AMBS_OK);
    for (y = 0; y < 3; ++y)
        for (x = 0; x < 5; ++x)
            CHECK_EQ_INT(out[y * 5 + x], x >= 3 ? 7 : (x == 0 && y == 2) ? 255 : 245);
}

/* ---- ambient, float ------------------------------------------------------------ */

static void test_ambient_f32_hand(void)
{
    float depth[4] = {100 / 255.0f, 110 / 255.0f, 110 / 255.0f, 110 / 255.0f}, out[4];
    ambs_ambient_plan plan = one_offset_plan(1, 1.0f, 0.0f);
    double want = 1.0 - (0.08 - (double)(110 / 255.0f - 100 / 255.0f));
    CHECK_EQ_INT(ambs_ambient_f32(&plan, depth, 4, 1, 0, out, 0), AMBS_OK);
    CHECK(fabs(out[0] - want) < 1e-6);
    CHECK(out[1] == 1.0f && out[2] == 1.0f && out[3] == 1.0f);
    plan = one_offset_plan(16, 1.0f, 0.0f);
    depth[1] = depth[0] + 0.011f;
    CHECK_EQ_INT(ambs_ambient_f32(&plan, depth, 4, 1, 0, out, 0), AMBS_OK);
    CHECK(out[0] == 0.0f); /* 16 * 0.069 > 1: clamped */
}

static void test_ambient_f32_non_finite(void)
{
    float depth[6], out[6];
    ambs_ambient_plan plan = one_offset_plan(1, 1.0f, 0.0f);
    int i;
    depth[0] = 0.5f;
    depth[1] = NAN;       /* NaN caster: no shadow on x=0 */
    depth[2] = INFINITY;  /* NaN base at x=1, inf caster for it */
    depth[3] = -INFINITY;
    depth[4] = 1e-40f;    /* denormal */
    depth[5] = 2.0f;      /* outside [0, 1]: plain arithmetic */
    CHECK_EQ_INT(ambs_ambient_f32(&plan, depth, 6, 1, 0, out, 0), AMBS_OK);
    for (i = 0; i < 6; ++i) CHECK(out[i] == out[i] && out[i] >= 0.0f && out[i] <= 1.0f);
    CHECK(out[0] == 1.0f && out[1] == 1.0f && out[2] == 1.0f && out[3] == 1.0f);
}

/* ---- the seed shader, transliterated --------------------------------------- */

/* The seed's GLSL, per pixel, in single precision, as a GL full-screen pass
   runs it: gl_TexCoord at the pixel centre, GL rows from the bottom, nearest
   sampling with clamp to edge, the seed's own sample table (+y up). */
static float seed_glsl_pixel(const float *depth, int w, int h, int x, int y_screen)
{
    static const float samples[16][2] = {
        {0.007937789f, 0.73124397f}, {-0.10177308f, -0.6509396f}, {-0.9906806f, -0.63400936f},
        {-0.5583586f, -0.3614012f},  {0.7163085f, 0.22836149f},   {-0.65210974f, 0.37117887f},
        {-0.12714535f, 0.112056136f}, {0.48898065f, -0.66669613f}, {-0.9744036f, 0.9155904f},
        {0.9274436f, -0.9896486f},   {0.9782181f, 0.90990245f},   {0.96427417f, -0.25506377f},
        {-0.5021933f, -0.9712455f},  {0.3091557f, -0.17652994f},  {0.4665941f, 0.96454906f},
        {-0.461774f, 0.9360856f}};
    const float spread = 0.007f, offset_u = 0.001f, offset_v = 0.003f;
    const float cutoff = 0.08f, threshold = 0.01f;
    int gl_row = h - 1 - y_screen, i;
    float u = ((float)x + 0.5f) / (float)w, v = ((float)gl_row + 0.5f) / (float)h;
    float base = depth[(size_t)y_screen * (size_t)w + (size_t)x], ambient = 1.0f;
    for (i = 0; i < 16; ++i) {
        float su = (u + offset_u) + samples[i][0] * spread;
        float sv = (v + offset_v) + samples[i][1] * spread;
        int tx = (int)floorf(su * (float)w), ty = (int)floorf(sv * (float)h);
        float diff;
        tx = tx < 0 ? 0 : tx > w - 1 ? w - 1 : tx;
        ty = ty < 0 ? 0 : ty > h - 1 ? h - 1 : ty;
        diff = depth[(size_t)(h - 1 - ty) * (size_t)w + (size_t)tx] - base;
        if (diff < cutoff && diff > threshold) {
            diff = diff < 0.0f ? 0.0f : diff > cutoff ? cutoff : diff;
            ambient -= cutoff - diff;
        }
    }
    return ambient < 0.0f ? 0.0f : ambient > 1.0f ? 1.0f : ambient;
}

static void test_seed_shader_preset(void)
{
    static const int sizes[][2] = {{800, 600}, {640, 480}, {320, 200}, {97, 61}, {1, 1}, {3, 500}, {1280, 720}};
    size_t k;
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k) {
        int w = sizes[k][0], h = sizes[k][1], x, y;
        size_t n = (size_t)w * (size_t)h, i, f32_mismatch = 0, u8_off = 0;
        unsigned char *d8 = (unsigned char *)malloc(n), *a8 = (unsigned char *)malloc(n);
        float *df = (float *)malloc(n * sizeof(float)), *af = (float *)malloc(n * sizeof(float));
        ambs_ambient_params p = ambs_ambient_seed_shader(w, h);
        ambs_ambient_plan plan;
        CHECK(d8 && a8 && df && af);
        if (!d8 || !a8 || !df || !af) return;
        layered_depth(d8, w, h, (unsigned)k);
        for (i = 0; i < n; ++i) df[i] = (float)d8[i] / 255.0f;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_f32(&plan, df, w, h, 0, af, 0), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, d8, w, h, 0, a8, 0), AMBS_OK);
        for (y = 0; y < h; ++y)
            for (x = 0; x < w; ++x) {
                size_t at = (size_t)y * (size_t)w + (size_t)x;
                float want = seed_glsl_pixel(df, w, h, x, y);
                int want8 = (int)floor((double)want * 255.0 + 0.5);
                f32_mismatch += af[at] != want;
                /* 8-bit: the same model in 1/256-level fixed point. */
                u8_off += abs(a8[at] - want8) > 1;
            }
        if (f32_mismatch || u8_off)
            fprintf(stderr, "  seed preset %dx%d: %zu float pixels differ, %zu 8-bit pixels off by >1\n",
                    w, h, f32_mismatch, u8_off);
        CHECK_EQ_INT(f32_mismatch, 0);
        CHECK_EQ_INT(u8_off, 0);
        free(d8);
        free(a8);
        free(df);
        free(af);
    }
}

/* ---- the fast path against the reference --------------------------------------- */

/* ambs_ambient_u8 (interior loops, SSE2 where built in) must give the
   reference's bytes for every size, stride, split, sample set and range,
   at the borders, in the interior and where no interior exists. */
static void test_fast_matches_reference(void)
{
    static const int sizes[][2] = {{1, 1}, {15, 3}, {16, 16}, {17, 9}, {33, 40}, {100, 7}, {257, 63}};
    static unsigned char d[300 * 70], fast[300 * 70], ref[300 * 70];
    float samples[2 * AMBS_MAX_SAMPLES];
    size_t k;
    int trial, bad = 0, i;
    for (trial = 0; trial < 40; ++trial)
        for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k) {
            int w = sizes[k][0], h = sizes[k][1], stride = w + (trial % 3) * 5, y;
            unsigned r = hash2((unsigned)trial, (unsigned)k);
            ambs_ambient_params p = ambs_ambient_default();
            ambs_ambient_plan plan;
            for (i = 0; i < 2 * AMBS_MAX_SAMPLES; ++i)
                samples[i] = (float)((int)(hash2((unsigned)i, r) % 2001) - 1000) / 1000.0f;
            if (trial % 4) { /* custom sets of 1..64 samples, spreads up to 40 px */
                p.samples = samples;
                p.sample_count = 1 + (int)(r % AMBS_MAX_SAMPLES);
                p.spread_x = (float)(r % 400) / 10.0f;
                p.spread_y = (float)((r >> 9) % 400) / 10.0f;
                p.offset_x = (float)((int)((r >> 3) % 21) - 10);
                p.offset_y = (float)((int)((r >> 5) % 21) - 10);
            }
            p.threshold = (float)(r % 50) / 1000.0f;
            p.cutoff = p.threshold + 0.001f + (float)((r >> 7) % 300) / 1000.0f;
            if (p.cutoff > 1.0f || trial % 5 == 0) p.cutoff = 1.0f; /* cutoff_q 65280: 16 bits unsigned */
            if (trial % 3 == 1) p.layer_spacing = (int)((r >> 11) % 256); /* 0 = 4 */
            if (trial % 4 && trial % 7 < 3) { /* interleaved: 4 subsets of 1..16 taps */
                p.interleave = 1;
                p.sample_count = 1 + (int)(r % (AMBS_MAX_SAMPLES / 4));
            }
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
            plan.pattern_x = (int)(r % 7) - 3;
            plan.pattern_y = (int)((r >> 4) % 5) - 2;
            for (y = 0; y < h; ++y)
                for (i = 0; i < stride; ++i)
                    d[y * stride + i] = (unsigned char)(trial % 2 ? hash2((unsigned)i, (unsigned)y + r) % 256
                                                                  : 100 + hash2((unsigned)i / 3, (unsigned)y / 2 + r) % 25);
            memset(fast, 1, sizeof fast);
            memset(ref, 1, sizeof ref);
            CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, d, w, h, stride, fast, stride, 0, h / 3), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, d, w, h, stride, fast, stride, h / 3, h), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, d, w, h, stride, ref, stride, 0, h), AMBS_OK);
            bad += memcmp(fast, ref, (size_t)(stride * h)) != 0;
        }
    CHECK_EQ_INT(bad, 0);
}

/* The float fast path (vector kernels, unclamped interior) against the
   float reference, bit for bit: random and hostile depths (NaN, +-Inf,
   denormals, values outside [0, 1], steps at threshold), custom sets,
   spreads beyond the image, interleaved at several origins, spacings,
   strides, row splits. */
static void test_ambient_f32_fast_matches_reference(void)
{
    static const int sizes[][2] = {{1, 1}, {1, 30}, {30, 1}, {7, 5}, {16, 16}, {33, 9}, {100, 7}, {257, 31}};
    static float d[300 * 40], fast[300 * 40], ref[300 * 40];
    float samples[2 * AMBS_MAX_SAMPLES];
    const float specials[] = {NAN, INFINITY, -INFINITY, 1e-40f, -1e-40f, 2.0f, -3.0f, 0.0f, 1.0f};
    size_t k;
    int trial, bad = 0, i;
    for (trial = 0; trial < 24; ++trial)
        for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k) {
            int w = sizes[k][0], h = sizes[k][1], stride = w + (trial % 3) * 3, x, y, split;
            unsigned r = hash2((unsigned)trial + 77u, (unsigned)k);
            ambs_ambient_params p = ambs_ambient_default();
            ambs_ambient_plan plan;
            for (i = 0; i < 2 * AMBS_MAX_SAMPLES; ++i)
                samples[i] = (float)((int)(hash2((unsigned)i, r) % 2001) - 1000) / 1000.0f;
            if (trial % 4) {
                p.samples = samples;
                p.sample_count = 1 + (int)(r % AMBS_MAX_SAMPLES);
                p.spread_x = (float)(r % 400) / 10.0f;
                p.spread_y = (float)((r >> 9) % 400) / 10.0f;
            }
            if (trial % 5 == 4) { p.spread_x = 300.0f; p.spread_y = 90.0f; } /* beyond the image */
            if (trial % 3 == 1) p.layer_spacing = 1 + (int)((r >> 11) % 255);
            if (trial % 4 && trial % 7 < 3) {
                p.interleave = 1;
                p.sample_count = 1 + (int)(r % (AMBS_MAX_SAMPLES / 4));
            }
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
            plan.pattern_x = (int)(r % 7) - 3;
            plan.pattern_y = (int)((r >> 4) % 5) - 2;
            for (y = 0; y < h; ++y)
                for (x = 0; x < stride; ++x) {
                    unsigned q = hash2((unsigned)x, (unsigned)y * 31u + r);
                    d[y * stride + x] = q % 17 == 0 ? specials[(q >> 8) % (sizeof specials / sizeof specials[0])]
                                      : trial % 2 ? (float)(q % 1000) / 999.0f
                                                  : 0.4f + (float)((x / 3 + y / 2) % 4) * 0.0101f; /* steps near threshold */
                }
            CHECK_EQ_INT(ambs_ambient_f32_reference_rows(&plan, d, w, h, stride * 4, ref, stride * 4, 0, h), AMBS_OK);
            for (split = 0; split <= h; split += h > 4 ? h / 2 : 1) {
                memset(fast, 0, sizeof fast);
                CHECK_EQ_INT(ambs_ambient_f32_rows(&plan, d, w, h, stride * 4, fast, stride * 4, 0, split), AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_f32_rows(&plan, d, w, h, stride * 4, fast, stride * 4, split, h), AMBS_OK);
                for (y = 0; y < h; ++y) bad += memcmp(fast + y * stride, ref + y * stride, (size_t)w * sizeof(float)) != 0;
            }
        }
    CHECK_EQ_INT(bad, 0);
}

/* ---- sample sets and quality variants ---------------------------------------- */

/* Every set lies in the unit disc, its points at least 1.5 / sqrt(N)
   apart (the manual's promise), and N taps at one offset darken as 16 do. */
static void test_sample_sets(void)
{
#define SET_COUNT(n) n,
    static const int counts[] = {AMBS_SAMPLE_SET_COUNTS(SET_COUNT)};
#undef SET_COUNT
    static const unsigned char depth[2] = {100, 110};
    size_t k;
    int i, j;
    CHECK(ambs_sample_set(5) == NULL && ambs_sample_set(0) == NULL && ambs_sample_set(128) == NULL);
    for (k = 0; k < sizeof counts / sizeof counts[0]; ++k) {
        int n = counts[k];
        const float *s = ambs_sample_set(n);
        double closest = 9.0;
        ambs_ambient_plan plan;
        unsigned char out[2];
        CHECK(s != NULL);
        if (!s) continue;
        for (i = 0; i < n; ++i) {
            CHECK(s[2 * i] * s[2 * i] + s[2 * i + 1] * s[2 * i + 1] <= 1.0f);
            for (j = 0; j < i; ++j) {
                double d = hypot(s[2 * i] - s[2 * j], s[2 * i + 1] - s[2 * j + 1]);
                closest = d < closest ? d : closest;
            }
        }
        CHECK(closest * sqrt((double)n) >= 1.5);
        /* n taps one pixel right weigh 16 / n each: L = 10 over 16 seed
           samples is 16 (5222 - 2560) > 65280 - ... -> 89 (as the seed's 16) */
        plan = one_offset_plan(n, 1.0f, 0.0f);
        if (n >= 16) {
            CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, 2, 1, 0, out, 0), AMBS_OK);
            CHECK_EQ_INT(out[0], 89);
        }
    }
}

/* Every tap count's finish (16-bit for N | 16, 32-bit for 16 N = 2^j or
   3 * 2^j, scalar otherwise) against the reference, at several spacings,
   on dense casters (the sums at their largest) and on noise. */
static void test_tap_count_finishes(void)
{
    enum { W = 77, H = 19 };
    static unsigned char d[W * H], fast[W * H], ref[W * H];
    static const int counts[] = {1, 2, 3, 5, 6, 8, 12, 16, 24, 32, 48, 63, 64}, spacings[] = {1, 4, 64, 3};
    float samples[2 * AMBS_MAX_SAMPLES];
    size_t c, s, kind;
    int i, bad = 0;
    for (i = 0; i < 2 * AMBS_MAX_SAMPLES; ++i) samples[i] = (float)((int)(hash2((unsigned)i, 7u) % 2001) - 1000) / 1000.0f;
    for (kind = 0; kind < 2; ++kind)
        for (c = 0; c < sizeof counts / sizeof counts[0]; ++c)
            for (s = 0; s < 4; ++s) {
                ambs_ambient_params p = ambs_ambient_default();
                ambs_ambient_plan plan;
                for (i = 0; i < W * H; ++i) /* dense: every tap a caster at the cutoff's edge; noise */
                    d[i] = (unsigned char)(kind ? (int)(hash2((unsigned)i, 3u) % 256) : (i % 3 ? 0 : 20 * spacings[s] / 4 % 256));
                p.samples = samples;
                p.sample_count = counts[c];
                p.layer_spacing = spacings[s];
                p.cutoff = kind ? 0.5f : 0.08f;
                CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_u8(&plan, d, W, H, 0, fast, 0), AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, d, W, H, 0, ref, 0, 0, H), AMBS_OK);
                bad += memcmp(fast, ref, sizeof fast) != 0;
            }
    CHECK_EQ_INT(bad, 0);
}

/* Interleaved: each pixel gets exactly the ambient of its own subset's
   plan (points 4i + k), at any scroll origin. */
static void test_interleave_is_subsets(void)
{
    enum { W = 41, H = 23 };
    static unsigned char d[W * H], all[W * H], ref[W * H], one[W * H];
    static const int origins[][2] = {{0, 0}, {1, 0}, {0, 1}, {-3, 6}};
    const float *set = ambs_sample_set(32);
    float sub[2 * 8];
    size_t o;
    int k, i, x, y, bad = 0;
    layered_depth(d, W, H, 5);
    for (o = 0; o < 4; ++o) {
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan, sp;
        p.samples = set;
        p.sample_count = 8;
        p.interleave = 1;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        plan.pattern_x = origins[o][0];
        plan.pattern_y = origins[o][1];
        CHECK_EQ_INT(ambs_ambient_u8(&plan, d, W, H, 0, all, 0), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, d, W, H, 0, ref, 0, 0, H), AMBS_OK);
        CHECK(memcmp(all, ref, sizeof all) == 0);
        for (k = 0; k < 4; ++k) {
            ambs_ambient_params q = p;
            for (i = 0; i < 8; ++i) {
                sub[2 * i] = set[2 * (4 * i + k)];
                sub[2 * i + 1] = set[2 * (4 * i + k) + 1];
            }
            q.samples = sub;
            q.interleave = 0;
            CHECK_EQ_INT(ambs_ambient_plan_init(&sp, &q), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8(&sp, d, W, H, 0, one, 0), AMBS_OK);
            for (y = 0; y < H; ++y)
                for (x = 0; x < W; ++x)
                    if ((((x + origins[o][0]) & 1) + 2 * ((y + origins[o][1]) & 1)) == k)
                        bad += all[y * W + x] != one[y * W + x];
        }
    }
    CHECK_EQ_INT(bad, 0);
}

/* Shimmer: scrolling the map by one pixel (and the pattern's origin with
   it) scrolls the ambient exactly, away from the borders, for every
   full-resolution integer variant. */
static void test_shimmer_is_zero(void)
{
    enum { W = 90, H = 60, M = 12 };
    static unsigned char d[W * H], moved[W * H], a[W * H], b[W * H];
    int variant, x, y, sx, bad = 0;
    layered_depth(d, W, H, 11);
    for (variant = 0; variant < 3; ++variant)
        for (sx = 0; sx < 2; ++sx) { /* scroll in x, then in y */
            ambs_ambient_params p = ambs_ambient_default();
            ambs_ambient_plan plan;
            int ox = sx ? 0 : 1, oy = sx ? 1 : 0;
            if (variant) {
                p.samples = ambs_sample_set(variant == 1 ? 24 : 64);
                p.sample_count = variant == 1 ? 24 : 16;
                p.interleave = variant == 2;
            }
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8(&plan, d, W, H, 0, a, 0), AMBS_OK);
            for (y = 0; y < H; ++y) /* the world moved by (-ox, -oy) on screen */
                for (x = 0; x < W; ++x) moved[y * W + x] = d[(y + oy) % H * W + (x + ox) % W];
            plan.pattern_x += ox; /* the camera's scroll */
            plan.pattern_y += oy;
            CHECK_EQ_INT(ambs_ambient_u8(&plan, moved, W, H, 0, b, 0), AMBS_OK);
            for (y = M; y < H - M; ++y)
                for (x = M; x < W - M; ++x) bad += b[y * W + x] != a[(y + oy) * W + x + ox];
        }
    CHECK_EQ_INT(bad, 0);
}

/* Half resolution: the downsample takes the even pixels, the upsample the
   nearest-depth candidate of section 8 (transcribed again here), on odd
   sizes and any row split. */
static void test_half_resolution(void)
{
    static const int sizes[][2] = {{1, 1}, {3, 2}, {2, 3}, {333, 77}};
    size_t k;
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k) {
        int w = sizes[k][0], h = sizes[k][1], hw = AMBS_HALF_SIZE(w), hh = AMBS_HALF_SIZE(h), x, y, c, bad = 0;
        size_t n = (size_t)w * (size_t)h;
        unsigned char *d = (unsigned char *)malloc(n), *half = (unsigned char *)malloc(n);
        unsigned char *ha = (unsigned char *)malloc(n), *up = (unsigned char *)malloc(n), *up2 = (unsigned char *)malloc(n);
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan;
        if (!d || !half || !ha || !up || !up2) return;
        layered_depth(d, w, h, (unsigned)k);
        CHECK_EQ_INT(ambs_downsample_u8(d, w, h, 0, half, 0), AMBS_OK);
        for (y = 0; y < hh; ++y)
            for (x = 0; x < hw; ++x) bad += half[y * hw + x] != d[2 * y * w + 2 * x];
        p.half_resolution = 1;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, half, hw, hh, 0, ha, 0), AMBS_OK);
        CHECK_EQ_INT(ambs_upsample_u8(ha, 0, d, w, h, 0, up, 0), AMBS_OK);
        CHECK_EQ_INT(ambs_upsample_u8_rows(ha, 0, d, w, h, 0, up2, 0, 0, h / 2), AMBS_OK);
        CHECK_EQ_INT(ambs_upsample_u8_rows(ha, 0, d, w, h, 0, up2, 0, h / 2, h), AMBS_OK);
        CHECK(memcmp(up, up2, n) == 0);
        for (y = 0; y < h; ++y)
            for (x = 0; x < w; ++x) {
                int cxs[2] = {x / 2, x % 2 ? x / 2 + 1 : x / 2 - 1}, cys[2] = {y / 2, y % 2 ? y / 2 + 1 : y / 2 - 1};
                int best = -1, bd = 999;
                for (c = 0; c < 4; ++c) {
                    int cx = cxs[c % 2] < 0 ? 0 : cxs[c % 2] >= hw ? hw - 1 : cxs[c % 2];
                    int cy = cys[c / 2] < 0 ? 0 : cys[c / 2] >= hh ? hh - 1 : cys[c / 2];
                    int diff = abs(d[2 * cy * w + 2 * cx] - d[y * w + x]);
                    if (diff < bd) {
                        bd = diff;
                        best = ha[cy * hw + cx];
                    }
                }
                bad += up[y * w + x] != best;
            }
        CHECK_EQ_INT(bad, 0);
        /* the plan's offsets are the full plan's geometry halved */
        CHECK_EQ_INT(plan.dx[0], (int)floor(0.4 + 0.5 * 5.6 * ambs_seed_samples()[0] + 0.5));
        CHECK_EQ_INT(ambs_upsample_u8(ha, 0, d, w, h, 0, (unsigned char *)d, 0), AMBS_ERR_OVERLAP);
        free(d);
        free(half);
        free(ha);
        free(up);
        free(up2);
    }
}

/* The converged reference on cases with a known answer: flat depth is
   255; a vertical step edge (L = 10 nearer to the right) shades a pixel m
   columns left of it by the disc's share beyond x = (m - 0.5) / spread:
   the circular segment (acos c - c sqrt(1 - c^2)) / pi. */
static void test_converged_reference(void)
{
    enum { W = 40, H = 9, EDGE = 25 };
    static unsigned char d[W * H];
    static float out[W * H];
    ambs_ambient_params p = ambs_ambient_default();
    int x, y;
    double worst = 0.0;
    p.spread_x = 6.0f;
    p.spread_y = 3.0f;
    p.offset_x = p.offset_y = 0.0f;
    memset(d, 77, sizeof d);
    CHECK_EQ_INT(ambs_ambient_converged(&p, d, W, H, 0, out, 0), AMBS_OK);
    for (x = 0; x < W * H; ++x) CHECK(out[x] == 255.0f);
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) d[y * W + x] = (unsigned char)(x >= EDGE ? 110 : 100);
    CHECK_EQ_INT(ambs_ambient_converged(&p, d, W, H, 0, out, 0), AMBS_OK);
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) {
            int m = EDGE - x;
            double c = (m - 0.5) / 6.0, share = x >= EDGE ? 0.0 : c >= 1.0 ? 0.0 : (acos(c) - c * sqrt(1.0 - c * c)) / 3.141592653589793;
            double want = 255.0 - 16.0 * share * (5222.0 - 2560.0) / 256.0;
            double e = fabs(out[y * W + x] - (want < 0.0 ? 0.0 : want));
            worst = e > worst ? e : worst;
        }
    CHECK(worst < 0.01);
    /* the sample set is not the reference's business: an interleaved or
       half-resolution level gives the same reference */
    {
        static float again[W * H];
        ambs_ambient_params q = p;
        ambs_quality_apply(AMBS_QUALITY_ULTRA, &q, NULL);
        q.half_resolution = 1;
        CHECK_EQ_INT(ambs_ambient_converged(&q, d, W, H, 0, again, 0), AMBS_OK);
        CHECK(memcmp(again, out, sizeof again) == 0);
    }
    p.spread_x = 300.0f;
    CHECK_EQ_INT(ambs_ambient_converged(&p, d, W, H, 0, out, 0), AMBS_ERR_BAD_SPREAD);
}

/* The error measure by hand, the float blur against the 8-bit one, the
   box blur's weights, the quality levels. */
static void test_error_blur_levels(void)
{
    static const unsigned char map[4] = {255, 250, 255, 0};
    static const float ref[4] = {255.0f, 252.5f, 254.0f, 0.0f};
    enum { W = 30, H = 20 };
    static unsigned char src[W * H], tmp[W * H], dst[W * H];
    static float fs[W * H], ft[W * H], fd[W * H];
    ambs_error e;
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan blur;
    ambs_ambient_params ap = ambs_ambient_default(), seed = ambs_ambient_default();
    ambs_ambient_plan p1, p2;
    int i, q;
    CHECK_EQ_INT(ambs_measure_error(map, 0, ref, 0, 4, 1, &e), AMBS_OK);
    CHECK(e.max_abs == 2.5 && e.mean_abs == 3.5 / 4 && e.shaded_pixels == 3 && fabs(e.shaded_mean_abs - 3.5 / 3) < 1e-12);
    CHECK(fabs(e.psnr_db - 10.0 * log10(255.0 * 255.0 * 4 / (2.5 * 2.5 + 1.0))) < 1e-9);
    CHECK_EQ_INT(ambs_measure_error(map, 0, ref, 0, 1, 1, &e), AMBS_OK);
    CHECK(e.psnr_db == 999.0 && e.shaded_pixels == 0);
    {   /* a NaN reference pixel, first or later, is never lost */
        float nan_ref[4];
        for (i = 0; i < 4; ++i) {
            memcpy(nan_ref, ref, sizeof nan_ref);
            nan_ref[i] = NAN;
            CHECK_EQ_INT(ambs_measure_error(map, 0, nan_ref, 0, 4, 1, &e), AMBS_OK);
            CHECK(e.max_abs != e.max_abs && e.mean_abs != e.mean_abs && e.psnr_db != e.psnr_db &&
                  e.shaded_mean_abs != e.shaded_mean_abs);
        }
        nan_ref[0] = NAN;
        CHECK_EQ_INT(ambs_measure_error(map, 0, nan_ref, 0, 1, 1, &e), AMBS_OK); /* the one pixel */
        CHECK(e.max_abs != e.max_abs && e.psnr_db != e.psnr_db && e.shaded_pixels == 1);
    }
    for (i = 0; i < W * H; ++i) fs[i] = src[i] = (unsigned char)hash2((unsigned)i, 3u);
    for (q = 0; q < 2; ++q) {
        bp.shape = q ? AMBS_BLUR_BOX : AMBS_BLUR_GAUSSIAN;
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&blur, src, W, H, 0, NULL, 0, tmp, 0, dst, 0), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_f32(&blur, fs, W, H, 0, ft, 0, fd, 0), AMBS_OK);
        for (i = 0; i < W * H; ++i) CHECK(fabs(fd[i] - dst[i]) <= 1.0); /* two roundings */
    }
    CHECK_EQ_INT(blur.radius, 3); /* r (r + 1) / 3 = 4 */
    for (i = 0; i < 7; ++i) CHECK(blur.weight[i] == 9362 || (i == 3 && blur.weight[i] == 65536 - 6 * 9362));
    bp.shape = (ambs_blur_shape)2;
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_ERR_BAD_ARGUMENT);
    /* SEED is the defaults, byte for byte; every level makes a plan */
    CHECK_EQ_INT(ambs_quality_apply(AMBS_QUALITY_SEED, &ap, NULL), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_plan_init(&p1, &ap), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_plan_init(&p2, &seed), AMBS_OK);
    CHECK(memcmp(&p1, &p2, sizeof p1) == 0);
    for (q = 0; q < AMBS_QUALITY_COUNT; ++q) {
        bp = ambs_blur_default();
        CHECK_EQ_INT(ambs_quality_apply((ambs_quality)q, &ap, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_plan_init(&p1, &ap), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        CHECK(ambs_quality_name((ambs_quality)q) != NULL && ambs_quality_description((ambs_quality)q) != NULL);
        for (i = 0; i < q; ++i) CHECK(strcmp(ambs_quality_name((ambs_quality)q), ambs_quality_name((ambs_quality)i)) != 0);
    }
    CHECK_EQ_INT(ambs_quality_apply(AMBS_QUALITY_COUNT, &ap, &bp), AMBS_ERR_BAD_ARGUMENT);
    CHECK(ambs_quality_name(AMBS_QUALITY_COUNT) == NULL);
    /* interleave needs 4 * sample_count points; 0/1 flags only */
    ap = ambs_ambient_default();
    ap.interleave = 1;
    CHECK_EQ_INT(ambs_ambient_plan_init(&p1, &ap), AMBS_ERR_BAD_SAMPLE_COUNT); /* 16 seed points: 4 a subset */
    ap.sample_count = 4;
    CHECK_EQ_INT(ambs_ambient_plan_init(&p1, &ap), AMBS_OK);
    ap.interleave = 2;
    CHECK_EQ_INT(ambs_ambient_plan_init(&p1, &ap), AMBS_ERR_BAD_ARGUMENT);
}

/* ---- layer tables ------------------------------------------------------------- */

/* A map of layers drawn from a table: block b is layer k(b); `numbers`
   gets the same blocks at 4 k (the seed's tightly packed layers). */
static void layer_table_maps(unsigned char *table_map, unsigned char *numbers, int w, int h,
                             const unsigned char *layers, int count, unsigned seed)
{
    int x, y;
    for (y = 0; y < h; ++y)
        for (x = 0; x < w; ++x) {
            int k = (int)(hash2((unsigned)(x / 3) + seed, (unsigned)(y / 2)) % (unsigned)count);
            table_map[(size_t)y * (size_t)w + (size_t)x] = layers[k];
            numbers[(size_t)y * (size_t)w + (size_t)x] = (unsigned char)(4 * k);
        }
}

/* LOW..ULTRA are halo-free: on the nearest layer (nothing can shade it)
   every pixel stays 255 after the blur, while the layers behind are
   shaded; SEED's plain blur darkens the nearest layer's edges (the halo
   the levels remove, so this test can fail). */
static void test_levels_halo_free(void)
{
    enum { W = 160, H = 90 };
    static unsigned char depth[W * H], raw[W * H], tmp[W * H], out[W * H];
    int q, x, y;
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) /* far 40, a mid layer 44, a near one 48 over both */
            depth[y * W + x] = (unsigned char)(x >= 60 && x < 110 && y >= 25 && y < 65 ? 48
                                               : (x / 20 + y / 15) % 2 ? 44 : 40);
    for (q = 0; q < AMBS_QUALITY_COUNT; ++q) {
        ambs_ambient_params ap = ambs_ambient_default();
        ambs_blur_params bp = ambs_blur_default();
        ambs_ambient_plan plan;
        ambs_blur_plan blur;
        int halo = 0, shaded = 0, i;
        CHECK_EQ_INT(ambs_quality_apply((ambs_quality)q, &ap, &bp), AMBS_OK);
        ap.spread_x = ap.spread_y = 4.0f;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, W, H, 0, raw, 0), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&blur, raw, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_OK);
        for (i = 0; i < W * H; ++i) {
            halo += depth[i] == 48 && out[i] < 255;
            shaded += depth[i] < 48 && out[i] < 255;
        }
        CHECK(shaded > 100);
        if (q == AMBS_QUALITY_SEED) CHECK(halo > 0);
        else CHECK_EQ_INT(halo, 0);
    }
}

/* The game trial's layer sets: any listed depths give the bytes of the
   same layers 4 levels apart with the seed's values, on every CPU path
   (reference, fast with splits and strides, the fused call, the float
   path on the same depths as floats, the converged reference), for
   plain and interleaved plans and reaches past the fast path's tile. */
static void test_layer_table_is_the_seed_look(void)
{
    enum { W = 150, H = 40, S = W + 7 };
    static const unsigned char uneven[5] = {0, 30, 100, 180, 250}, even[5] = {10, 60, 110, 160, 210};
    static const unsigned char many[40] = {1,  3,  5,  9,  12, 20, 21, 22, 30, 31, 40, 50, 60, 70,
                                           71, 80, 90, 99, 100, 110, 120, 121, 130, 140, 150, 160, 170, 180,
                                           181, 190, 200, 201, 210, 220, 230, 240, 250, 252, 254, 255};
    static const struct { const unsigned char *layers; int count; } tables[3] = {{uneven, 5}, {even, 5}, {many, 40}};
    static unsigned char map[S * H], numbers[W * H], got[S * H], want[W * H], colour[W * H * 4], a[W * H * 4],
        b[W * H * 4], raw[W * H], tmp[W * H], blurred[W * H], scratch[1 << 16];
    static float fmap[W * H], fnum[W * H], fgot[W * H], fwant[W * H], cgot[W * H], cwant[W * H];
    int t, v, i, x, y;
    for (i = 0; i < W * H * 4; ++i) colour[i] = (unsigned char)hash2((unsigned)i, 77u);
    for (t = 0; t < 3; ++t)
        for (v = 0; v < 4; ++v) { /* the seed; an interleaved level; a wide reach; the widest */
            ambs_ambient_params lp = ambs_ambient_default(), sp;
            ambs_ambient_plan lplan, splan;
            ambs_blur_params bp = ambs_blur_default();
            ambs_blur_plan blur;
            ambs_composite_params cp = ambs_composite_default();
            if (v == 1) CHECK_EQ_INT(ambs_quality_apply(AMBS_QUALITY_HIGH, &lp, &bp), AMBS_OK);
            if (v == 1 && t == 2) /* the depth-aware blur reads raw depths: its tolerance below the
                                     smallest gap (the manual's rule), here layers 1 apart */
                bp.depth_tolerance = 0.0f;
            if (v >= 2) lp.spread_x = lp.spread_y = v == 2 ? 30.0f : 3000.0f;
            lp.cutoff = 0.3f; /* farther layers cast too */
            sp = lp;
            lp.layers = tables[t].layers;
            lp.layer_count = tables[t].count;
            CHECK_EQ_INT(ambs_ambient_plan_init(&lplan, &lp), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_plan_init(&splan, &sp), AMBS_OK);
            lplan.pattern_x = splan.pattern_x = 3;
            lplan.pattern_y = splan.pattern_y = 6;
            layer_table_maps(map, numbers, W, H, tables[t].layers, tables[t].count, (unsigned)(t * 4 + v));
            CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&splan, numbers, W, H, 0, want, 0, 0, H), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&lplan, map, W, H, 0, got, 0, 0, H), AMBS_OK);
            CHECK(memcmp(got, want, sizeof want) == 0);
            memset(got, 0, sizeof got);
            CHECK_EQ_INT(ambs_ambient_u8(&lplan, map, W, H, 0, got, 0), AMBS_OK);
            CHECK(memcmp(got, want, sizeof want) == 0);
            for (y = 0; y < H; ++y) /* strided, rows split */
                for (x = 0; x < W; ++x) map[(size_t)y * S + (size_t)x] = tables[t].layers[numbers[y * W + x] / 4];
            memset(got, 0xAB, sizeof got);
            CHECK_EQ_INT(ambs_ambient_u8_rows(&lplan, map, W, H, S, got, S, 0, 13), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8_rows(&lplan, map, W, H, S, got, S, 13, H), AMBS_OK);
            for (y = 0; y < H; ++y) CHECK(memcmp(got + (size_t)y * S, want + (size_t)y * W, W) == 0);
            layer_table_maps(map, numbers, W, H, tables[t].layers, tables[t].count, (unsigned)(t * 4 + v));
            /* the fused call: the layered frame is the seed frame of the numbers */
            CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
            {
                ambs_shade_desc d = shade_desc(map, colour, a, W, H, &lplan, &blur, scratch, sizeof scratch);
                CHECK_EQ_INT(ambs_shade(&d), AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&splan, numbers, W, H, 0, raw, 0, 0, H), AMBS_OK);
                CHECK_EQ_INT(ambs_blur_u8_reference(&blur, raw, W, H, 0, numbers, 0, tmp, 0, blurred, 0), AMBS_OK);
                CHECK_EQ_INT(ambs_composite(&cp, colour, W, H, 0, blurred, 0, b, 0), AMBS_OK);
                CHECK(memcmp(a, b, sizeof a) == 0);
            }
            /* float: the same depths as floats give the same floats */
            for (i = 0; i < W * H; ++i) {
                fmap[i] = (float)map[i] / 255.0f;
                fnum[i] = (float)numbers[i] / 255.0f;
            }
            CHECK_EQ_INT(ambs_ambient_f32_reference_rows(&splan, fnum, W, H, 0, fwant, 0, 0, H), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_f32(&lplan, fmap, W, H, 0, fgot, 0), AMBS_OK);
            CHECK(memcmp(fgot, fwant, sizeof fwant) == 0);
            if (v < 3) { /* the converged reference too */
                CHECK_EQ_INT(ambs_ambient_converged(&sp, numbers, W, H, 0, cwant, 0), AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_converged(&lp, map, W, H, 0, cgot, 0), AMBS_OK);
                CHECK(memcmp(cgot, cwant, sizeof cwant) == 0);
            }
        }
}

/* The fast path's tiles across a wide row, for many reaches (so tiles of
   odd and even widths), interleaved: the reference's bytes. */
static void test_layer_table_tiles(void)
{
    enum { W = 1000, H = 9 };
    static const unsigned char layers[4] = {5, 40, 41, 200};
    static unsigned char map[W * H], numbers[W * H], got[W * H], want[W * H];
    int spread;
    layer_table_maps(map, numbers, W, H, layers, 4, 99u);
    for (spread = 1; spread <= 40; spread += 3) {
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan;
        CHECK_EQ_INT(ambs_quality_apply(AMBS_QUALITY_ULTRA, &p, NULL), AMBS_OK);
        p.spread_x = (float)spread;
        p.spread_y = (float)(spread % 7);
        p.cutoff = 0.2f;
        p.layers = layers;
        p.layer_count = 4;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        plan.pattern_x = spread;
        CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, map, W, H, 0, want, 0, 0, H), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, map, W, H, 0, got, 0), AMBS_OK);
        CHECK(memcmp(got, want, sizeof want) == 0);
    }
}

/* Between two listed layers a depth rounds linearly (half up), below the
   first it is the first, above the last the last: level_of by hand. */
static void test_layer_table_between_layers(void)
{
    static const unsigned char layers[3] = {20, 120, 123};
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    static const struct { int depth, level; } want[] = {
        {0, 0}, {19, 0}, {20, 0}, {32, 0},  /* 4 * 12 / 100 = 0.48 */
        {33, 1},                            /* 0.52 */
        {45, 1}, {70, 2}, {95, 3}, {107, 3}, {108, 4}, /* 3.52 rounds up to 4 */
        {119, 4}, {120, 4}, {121, 5},       /* 4 + 4 / 3 = 5.33 */
        {122, 7},                           /* 4 + 8 / 3 = 6.67 */
        {123, 8}, {200, 8}, {255, 8}};
    ambs_ambient_plan one;
    float f;
    size_t i;
    p.layers = layers;
    p.layer_count = 3;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(plan.layer_spacing, 4);
    for (i = 0; i < sizeof want / sizeof want[0]; ++i) CHECK_EQ_INT(plan.level_of[want[i].depth], want[i].level);
    /* the float path: linearly, unrounded, clamped; a listed depth exactly its level */
    CHECK(ambs__layer_depth(&plan, 70.0f / 255.0f) == 2.0f / 255.0f);
    f = ambs__layer_depth(&plan, 32.0f / 255.0f);
    CHECK(fabsf(f - 0.48f / 255.0f) < 1e-6f);
    CHECK(ambs__layer_depth(&plan, 120.0f / 255.0f) == 4.0f / 255.0f);
    CHECK(ambs__layer_depth(&plan, 0.0f) == 0.0f && ambs__layer_depth(&plan, 1.0f) == 8.0f / 255.0f);
    CHECK(ambs__layer_depth(&plan, INFINITY) == 8.0f / 255.0f && ambs__layer_depth(&plan, -INFINITY) == 0.0f);
    f = ambs__layer_depth(&plan, NAN);
    CHECK(f != f);
    /* one layer: nothing can be nearer than anything */
    p.layer_count = 1;
    CHECK_EQ_INT(ambs_ambient_plan_init(&one, &p), AMBS_OK);
    for (i = 0; i < 256; ++i) CHECK_EQ_INT(one.level_of[i], 0);
    /* without a table, level_of is the identity */
    p = ambs_ambient_default();
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    for (i = 0; i < 256; ++i) CHECK_EQ_INT(plan.level_of[i], (int)i);
}

/* A map's own layer set, for the table or the spacing that fits it. */
static void test_depth_layers(void)
{
    static const unsigned char map[2 * 6] = {110, 10, 60, 10, 60, 110, 9, 9, 9, 9, 9, 9};
    unsigned char levels[256];
    int count = -1, spacing = -1;
    CHECK_EQ_INT(ambs_depth_layers(map, 3, 1, 0, levels, &count, &spacing), AMBS_OK);
    CHECK(count == 3 && levels[0] == 10 && levels[1] == 60 && levels[2] == 110 && spacing == 50);
    CHECK_EQ_INT(ambs_depth_layers(map + 3, 3, 2, 6, levels, &count, &spacing), AMBS_OK); /* 10 60 110 / 9 9 9 */
    CHECK(count == 4 && levels[0] == 9 && levels[1] == 10 && spacing == 0); /* 9, 10, 60, 110: uneven */
    CHECK_EQ_INT(ambs_depth_layers(map + 6, 6, 1, 0, levels, &count, NULL), AMBS_OK);
    CHECK(count == 1 && levels[0] == 9);
    CHECK_EQ_INT(ambs_depth_layers(map, 6, 2, 0, levels, NULL, &spacing), AMBS_ERR_NULL_POINTER);
    CHECK_EQ_INT(ambs_depth_layers(map, 6, 2, 5, levels, &count, &spacing), AMBS_ERR_BAD_STRIDE);
}

static void test_bad_layer_tables(void)
{
    static const unsigned char up[3] = {0, 50, 200}, flat[3] = {0, 50, 50}, down[3] = {0, 60, 50};
    static unsigned char depth[8 * 4], out[8 * 4];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan, broken;
    p.layers = flat;
    p.layer_count = 3;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYERS);
    p.layers = down;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYERS);
    p.layers = up;
    p.layer_count = 0;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYERS);
    p.layer_count = AMBS_MAX_LAYERS + 1;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYERS);
    p.layers = NULL;
    p.layer_count = 3;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_NULL_POINTER);
    p.layers = up;
    p.layer_spacing = 8; /* a table and another spacing: which one? */
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYERS);
    p.layer_spacing = 0;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    broken = plan;
    broken.level_of[60] = 9; /* a table edited by hand */
    CHECK_EQ_INT(ambs_ambient_u8(&broken, depth, 8, 4, 0, out, 0), AMBS_ERR_BAD_PLAN);
    broken = plan;
    broken.layers[1] = 0;
    CHECK_EQ_INT(ambs_ambient_u8(&broken, depth, 8, 4, 0, out, 0), AMBS_ERR_BAD_LAYERS);
    broken = plan;
    broken.layer_spacing = 8;
    CHECK_EQ_INT(ambs_ambient_f32_reference_rows(&broken, (const float *)(const void *)depth, 2, 4, 0,
                                                 (float *)(void *)out, 0, 0, 4), AMBS_ERR_BAD_LAYERS);
}

/* ---- layer spacing ------------------------------------------------------------- */

/* A map of layer numbers 0..layers-1 in blocks, each times spacing. */
static void layer_numbers(unsigned char *d, int w, int h, int layers, int spacing, unsigned seed)
{
    int x, y;
    for (y = 0; y < h; ++y)
        for (x = 0; x < w; ++x)
            d[(size_t)y * (size_t)w + (size_t)x] =
                (unsigned char)(spacing * (int)(hash2((unsigned)(x / 4) + seed, (unsigned)(y / 3)) % (unsigned)layers));
}

/* Layers S levels apart with layer_spacing S give exactly the bytes of the
   same layers 4 levels apart with the seed's values: the seed's look at any
   spacing (the natural one: the fixed point rounds only once, and a gap of
   g layers is g * 1024 seed 1/256-levels exactly). */
static void test_layer_spacing_matches_seed_scale(void)
{
    enum { W = 61, H = 47 };
    static const int spacings[] = {1, 2, 3, 5, 16, 64, 100, 128, 255};
    static unsigned char seed_d[W * H], d[W * H], want[W * H], got[W * H], ref[W * H];
    static float seed_f[W * H], df[W * H], want_f[W * H], got_f[W * H];
    size_t k;
    int i;
    for (k = 0; k < sizeof spacings / sizeof spacings[0]; ++k) {
        int s = spacings[k], layers = s >= 4 ? 255 / s + 1 : 64, trial;
        for (trial = 0; trial < 3; ++trial) {
            ambs_ambient_params p = ambs_ambient_default();
            ambs_ambient_plan seed_plan, plan;
            float max_f = 0.0f;
            if (trial == 1) { p.spread_x = 12.0f; p.spread_y = 9.0f; p.cutoff = 0.3f; }
            if (trial == 2) { p.threshold = 0.0f; p.cutoff = 1.0f; }
            layer_numbers(seed_d, W, H, layers, 4, (unsigned)(trial + 10 * s));
            layer_numbers(d, W, H, layers, s, (unsigned)(trial + 10 * s));
            CHECK_EQ_INT(ambs_ambient_plan_init(&seed_plan, &p), AMBS_OK);
            p.layer_spacing = s;
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8(&seed_plan, seed_d, W, H, 0, want, 0), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8(&plan, d, W, H, 0, got, 0), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, d, W, H, 0, ref, 0, 0, H), AMBS_OK);
            CHECK(memcmp(want, got, sizeof got) == 0);
            CHECK(memcmp(want, ref, sizeof ref) == 0);
            /* float depth: the same within float rounding (no gap sits near
               threshold or cutoff here) */
            for (i = 0; i < W * H; ++i) {
                seed_f[i] = seed_d[i] / 255.0f;
                df[i] = d[i] / 255.0f;
            }
            CHECK_EQ_INT(ambs_ambient_f32(&seed_plan, seed_f, W, H, 0, want_f, 0), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_f32(&plan, df, W, H, 0, got_f, 0), AMBS_OK);
            for (i = 0; i < W * H; ++i)
                if (fabsf(want_f[i] - got_f[i]) > max_f) max_f = fabsf(want_f[i] - got_f[i]);
            CHECK(max_f < 1e-4f);
        }
    }
}

/* Hand cases at layer spacing 64, one sample one pixel right. */
static void test_layer_spacing_hand(void)
{
    /* 0 -> 64: L = 64 is 4 seed levels: 65280 - (5222 - 1024) = 61082 -> 239.
       0 -> 63: 63 * 1024 / 64 = 1008: 61066 -> 239 (it casts: 3.94 > 2.55).
       0 -> 40: 2.5 seed levels, not above 2.55: 255 (level_min = 41).
       0 -> 255: 15.94 seed levels: 65280 - 5222 + 4080 = 64138 -> 251. */
    static const unsigned char depth[8] = {0, 64, 0, 63, 0, 40, 0, 255};
    static const unsigned char want[8] = {239, 255, 239, 255, 255, 255, 251, 255};
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    unsigned char out[8];
    int x;
    one_right_params(&p);
    p.layer_spacing = 64;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(plan.level_min, 41);  /* 0.01 * 255 * 64 / 4 = 40.8 */
    CHECK_EQ_INT(plan.level_max, 255); /* 0.08 * 255 * 16 = 326.4, clamped */
    /* each pixel alone: a 2x1 image so the sample is the right neighbour */
    for (x = 0; x < 8; x += 2) {
        CHECK_EQ_INT(ambs_ambient_u8(&plan, depth + x, 2, 1, 0, out + x, 0), AMBS_OK);
        CHECK_EQ_INT(out[x], want[x]);
    }
    /* layer_spacing 0 is the seed's 4 */
    p.layer_spacing = 0;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(plan.layer_spacing, AMBS_SEED_LAYER_SPACING);
    p.layer_spacing = 256;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYER_SPACING);
    p.layer_spacing = -1;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYER_SPACING);
}

/* Section 6's spacing formula re-derived in double, sample by sample, on
   random maps, spacings and sample sets, against the reference. */
static void test_layer_spacing_double(void)
{
    enum { W = 37, H = 29 };
    static unsigned char d[W * H], out[W * H];
    int trial, x, y, i, bad = 0;
    for (trial = 0; trial < 40; ++trial) {
        unsigned r = hash2((unsigned)trial, 99u);
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan;
        p.layer_spacing = 1 + (int)(r % 255);
        p.threshold = (float)(r % 40) / 1000.0f;
        p.cutoff = p.threshold + 0.02f + (float)((r >> 8) % 500) / 1000.0f;
        p.spread_x = p.spread_y = 3.0f + (float)(trial % 5);
        for (i = 0; i < W * H; ++i) d[i] = (unsigned char)(hash2((unsigned)i / 3, r) % 256);
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, d, W, H, 0, out, 0, 0, H), AMBS_OK);
        for (y = 0; y < H; ++y)
            for (x = 0; x < W; ++x) {
                double n = 0, lsum = 0, t = (double)p.threshold * 255.0, c = (double)p.cutoff * 255.0, a;
                for (i = 0; i < plan.count; ++i) {
                    int sx = x + plan.dx[i] < 0 ? 0 : x + plan.dx[i] >= W ? W - 1 : x + plan.dx[i];
                    int sy = y + plan.dy[i] < 0 ? 0 : y + plan.dy[i] >= H ? H - 1 : y + plan.dy[i];
                    double seed_levels = (double)(d[sy * W + sx] - d[y * W + x]) * 4.0 / p.layer_spacing;
                    if (t < seed_levels && seed_levels < c) { n += 1; lsum += d[sy * W + sx] - d[y * W + x]; }
                }
                a = 65280.0 - (n * floor(c * 256.0 + 0.5) - floor(lsum * 1024.0 / p.layer_spacing + 0.5));
                bad += out[y * W + x] != (int)floor(((a < 0 ? 0 : a) + 128.0) / 256.0);
            }
    }
    CHECK_EQ_INT(bad, 0);
}

/* Layers at a game's natural numbers (64, 128, 255 over a background 0)
   cast nothing with the seed's spacing and the seed's look with theirs. */
static void test_layer_spacing_natural_depths(void)
{
    enum { W = 120, H = 90 };
    static unsigned char d[W * H], out[W * H];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    int x, y, shaded_seed = 0, shaded = 0;
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x)
            d[y * W + x] = (unsigned char)(x > 80 && y > 20 ? 255 : x > 50 && y > 40 ? 128 : x > 20 && y > 10 ? 64 : 0);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, d, W, H, 0, out, 0), AMBS_OK);
    for (x = 0; x < W * H; ++x) shaded_seed += out[x] < 255;
    p.layer_spacing = 64;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, d, W, H, 0, out, 0), AMBS_OK);
    for (x = 0; x < W * H; ++x) shaded += out[x] < 255;
    CHECK_EQ_INT(shaded_seed, 0);
    CHECK(shaded > 100);
}

/* The SIMD finish divides by S in float; it is exact for every numerator
   the 8-bit path can make (brute force, all S and all level sums). */
static void test_layer_spacing_float_division(void)
{
    int s, lsum, bad = 0;
    for (s = 1; s <= 255; ++s)
        for (lsum = 0; lsum <= AMBS_MAX_SAMPLES * 255; ++lsum) {
            int n = 1024 * lsum + s / 2;
            volatile float q = (float)n / (float)s;
            bad += (int)q != n / s;
        }
    CHECK_EQ_INT(bad, 0);
}

/* Every vector kernel this build has against the reference, on the maps
   that sit on the model's edges: steps at threshold and cutoff, maximal
   casters with 64 samples, offsets beyond the image, flat and random
   depth; 1x1, 1xN, Nx1 and wide images with odd strides; spacings with
   the 16-bit finish (4, 64) and the scalar one (37); every row split. */
static void test_fast_path_adversarial(void)
{
    static const int sizes[][2] = {{1, 1}, {1, 40}, {40, 1}, {31, 2}, {33, 17}, {100, 3}, {257, 5}, {70, 70}};
    static const int spacings[] = {4, 64, 37};
    static unsigned char d[300 * 80], fast[300 * 80], ref[300 * 80];
    static float ones[2 * AMBS_MAX_SAMPLES];
    size_t k, sp;
    int kind, set, bad = 0, i;
    for (i = 0; i < 2 * AMBS_MAX_SAMPLES; ++i) ones[i] = i % 2 ? 0.0f : 1.0f; /* every sample 1 px right */
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k)
        for (kind = 0; kind < 4; ++kind)
            for (set = 0; set < 3; ++set)
                for (sp = 0; sp < sizeof spacings / sizeof spacings[0]; ++sp) {
                    int w = sizes[k][0], h = sizes[k][1], stride = w + 3 + (int)sp, x, y, split;
                    ambs_ambient_params p = ambs_ambient_default();
                    ambs_ambient_plan plan;
                    p.layer_spacing = spacings[sp];
                    if (set == 1) { p.sample_count = AMBS_MAX_SAMPLES; p.samples = ones; p.spread_x = 1.0f; p.spread_y = 0.0f; p.offset_x = 0.0f; p.offset_y = 0.0f; }
                    if (set == 2) { p.spread_x = 300.0f; p.spread_y = 90.0f; p.cutoff = 1.0f; } /* beyond the image */
                    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
                    for (y = 0; y < h; ++y)
                        for (x = 0; x < stride; ++x) {
                            unsigned r = hash2((unsigned)x, (unsigned)(y * 7 + kind));
                            int v = kind == 0 ? 100 + (int)((x / 2 + y) % 4) * (plan.level_min - 1 + (int)(r % 3)) /* steps at threshold */
                                  : kind == 1 ? ((x + y) % 5 ? 255 : 0)                                    /* maximal casters */
                                  : kind == 2 ? 77                                                         /* flat */
                                  : (int)(r % 256);
                            d[y * stride + x] = (unsigned char)(v < 0 ? 0 : v > 255 ? 255 : v);
                        }
                    CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, d, w, h, stride, ref, stride, 0, h), AMBS_OK);
                    for (split = 0; split <= h; split += h > 8 ? h / 4 : 1) {
                        memset(fast, 9, sizeof fast);
                        CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, d, w, h, stride, fast, stride, 0, split), AMBS_OK);
                        CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, d, w, h, stride, fast, stride, split, h), AMBS_OK);
                        for (y = 0; y < h; ++y) bad += memcmp(fast + y * stride, ref + y * stride, (size_t)w) != 0;
                    }
                    { /* the blur of these maps: mostly 255 with shaded spots, flat blocks and not */
                        static unsigned char t1[300 * 80], b1[300 * 80], t2[300 * 80], b2[300 * 80];
                        ambs_blur_params bp = ambs_blur_default();
                        ambs_blur_plan blur;
                        bp.sigma = set == 2 ? 5.0f : 2.0f;
                        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
                        CHECK_EQ_INT(ambs_blur_u8(&blur, ref, w, h, stride, NULL, 0, t1, 0, b1, 0), AMBS_OK);
                        CHECK_EQ_INT(ambs_blur_u8_reference(&blur, ref, w, h, stride, NULL, 0, t2, 0, b2, 0), AMBS_OK);
                        bad += memcmp(b1, b2, (size_t)w * (size_t)h) != 0;
                    }
                }
    CHECK_EQ_INT(bad, 0);
}

/* Which kernels ran: the build says what it expects (the Makefile builds
   the test once per target and names it). */
static void test_cpu_path(void)
{
    const char *path = ambs_cpu_path();
    printf("  vector path: %s\n", path);
    CHECK(path != NULL);
#ifdef AMBS_TEST_EXPECT_PATH
    CHECK(strncmp(path, AMBS_TEST_EXPECT_PATH, strlen(AMBS_TEST_EXPECT_PATH)) == 0);
#endif
}

/* ---- translation equivariance -------------------------------------------------- */

static void test_scroll_shifts_ambient(void)
{
    enum { W = 120, H = 90, SX = 7, SY = -3 };
    static unsigned char a[W * H], b[W * H], ra[W * H], rb[W * H];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    int x, y, margin = 12, bad = 0;
    layered_depth(a, W, H, 99);
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) {
            int sx = x - SX, sy = y - SY;
            sx = sx < 0 ? 0 : sx >= W ? W - 1 : sx;
            sy = sy < 0 ? 0 : sy >= H ? H - 1 : sy;
            b[y * W + x] = a[sy * W + sx];
        }
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, a, W, H, 0, ra, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, b, W, H, 0, rb, 0), AMBS_OK);
    for (y = margin; y < H - margin; ++y)
        for (x = margin; x < W - margin; ++x) bad += rb[y * W + x] != ra[(y - SY) * W + (x - SX)];
    CHECK_EQ_INT(bad, 0);
}

/* ---- row ranges ------------------------------------------------------------------ */

static void test_row_splits_match_whole(void)
{
    enum { W = 37, H = 23 };
    static unsigned char depth[W * H], whole[W * H], split[W * H], t1[W * H], t2[W * H],
        bw[W * H], bs[W * H];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan blur;
    static const int cuts[] = {0, 1, 2, 9, 10, 22, 23};
    int k, aware;
    layered_depth(depth, W, H, 5);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, W, H, 0, whole, 0), AMBS_OK);
    for (k = 0; k + 1 < (int)(sizeof cuts / sizeof cuts[0]); ++k)
        CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, depth, W, H, 0, split, 0, cuts[k], cuts[k + 1]),
                     AMBS_OK);
    CHECK(memcmp(whole, split, sizeof whole) == 0);
    for (aware = 0; aware < 2; ++aware) {
        bp.depth_aware = aware;
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&blur, whole, W, H, 0, depth, 0, t1, 0, bw, 0), AMBS_OK);
        for (k = 0; k + 1 < (int)(sizeof cuts / sizeof cuts[0]); ++k)
            CHECK_EQ_INT(ambs_blur_u8_h_rows(&blur, whole, W, H, 0, depth, 0, t2, 0, cuts[k],
                                             cuts[k + 1]), AMBS_OK);
        for (k = (int)(sizeof cuts / sizeof cuts[0]) - 2; k >= 0; --k)
            CHECK_EQ_INT(ambs_blur_u8_v_rows(&blur, t2, W, H, 0, depth, 0, bs, 0, cuts[k],
                                             cuts[k + 1]), AMBS_OK);
        CHECK(memcmp(bw, bs, sizeof bw) == 0);
    }
}

/* ---- blur ----------------------------------------------------------------------------- */

static void test_blur_weights(void)
{
    static const float sigmas[] = {0.0f, 0.01f, 0.3f, 0.5f, 1.0f, 1.5f, 2.0f, 3.3f, 7.0f, 21.3f};
    size_t i;
    for (i = 0; i < sizeof sigmas / sizeof sigmas[0]; ++i) {
        ambs_blur_params bp = ambs_blur_default();
        ambs_blur_plan plan;
        double total = 0, s = sigmas[i];
        int k, sum = 0, r;
        bp.sigma = sigmas[i];
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        r = plan.radius;
        CHECK_EQ_INT(r, (int)ceil(3.0 * s));
        for (k = -r; k <= r; ++k) {
            sum += plan.weight[k + r];
            CHECK_EQ_INT(plan.weight[k + r], plan.weight[r - k]);
            if (k > 0) CHECK(plan.weight[k + r] <= plan.weight[k + r - 1]);
            if (r) total += exp(-(double)k * k / (2 * s * s));
        }
        CHECK_EQ_INT(sum, 65536);
        for (k = 1; k <= r; ++k) /* off-centre weights: plain rounding */
            CHECK(fabs(plan.weight[k + r] - exp(-(double)k * k / (2 * s * s)) / total * 65536) <= 0.5);
    }
}

static void test_blur_hand(void)
{
    /* sigma 0.3f: R = 1, q = {251, 65034, 251} (the centre takes the 1 the
       rounding lost). Impulse 255: sides 255*251/65536 = 0.98 -> 1, centre
       255*65034/65536 = 253.05 -> 253. Edge pixel 255 of {255, 0, 0}: the
       clamped left tap is 255 again: 255*65285/65536 = 254.02 -> 254. */
    static const unsigned char impulse[5] = {0, 0, 255, 0, 0}, edge[3] = {255, 0, 0};
    unsigned char tmp[5], out[5];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    bp.sigma = 0.3f;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    CHECK_EQ_INT(plan.radius, 1);
    CHECK_EQ_INT(plan.weight[0], 251);
    CHECK_EQ_INT(plan.weight[1], 65034);
    CHECK_EQ_INT(ambs_blur_u8(&plan, impulse, 5, 1, 0, NULL, 0, tmp, 0, out, 0), AMBS_OK);
    CHECK(out[0] == 0 && out[1] == 1 && out[2] == 253 && out[3] == 1 && out[4] == 0);
    CHECK_EQ_INT(ambs_blur_u8(&plan, edge, 3, 1, 0, NULL, 0, tmp, 0, out, 0), AMBS_OK);
    CHECK_EQ_INT(out[0], 254);
    /* The vertical pass does the same down a column. */
    CHECK_EQ_INT(ambs_blur_u8(&plan, impulse, 1, 5, 0, NULL, 0, tmp, 0, out, 0), AMBS_OK);
    CHECK(out[0] == 0 && out[1] == 1 && out[2] == 253 && out[3] == 1 && out[4] == 0);
}

static void test_blur_constant_and_identity(void)
{
    enum { W = 19, H = 11 };
    unsigned char src[W * H], tmp[W * H], out[W * H];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    int i, v;
    for (v = 0; v < 256; v += 51) {
        memset(src, v, sizeof src);
        bp.sigma = v == 255 ? 21.3f : 5.0f; /* the largest radius: 255 * 65536 sums */
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&plan, src, W, H, 0, NULL, 0, tmp, 0, out, 0), AMBS_OK);
        for (i = 0; i < W * H; ++i) CHECK_EQ_INT(out[i], v);
    }
    for (i = 0; i < W * H; ++i) src[i] = (unsigned char)hash2((unsigned)i, 3);
    /* sigma 0, and sigma 0.01 (radius 1, weights 0, 65536, 0), plain and
       depth-aware: the identity, as one copy (tmp never written), in both
       passes alone and in rows with strides */
    for (v = 0; v < 4; ++v) {
        unsigned char depth[W * H], wide[2 * W * H];
        for (i = 0; i < W * H; ++i) depth[i] = (unsigned char)hash2((unsigned)i, 9);
        bp.sigma = v & 1 ? 0.01f : 0.0f;
        bp.depth_aware = v >> 1;
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        CHECK_EQ_INT(plan.weight[plan.radius], 65536);
        memset(tmp, 0xAB, sizeof tmp);
        CHECK_EQ_INT(ambs_blur_u8(&plan, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_OK);
        CHECK(memcmp(src, out, sizeof src) == 0 && untouched(tmp, sizeof tmp));
        memset(out, 0, sizeof out);
        CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, src, W, H, 0, depth, 0, out, 0, 2, 7), AMBS_OK);
        CHECK(memcmp(src + 2 * W, out + 2 * W, 5 * W) == 0 && out[0] == 0 && out[7 * W] == 0);
        memset(wide, 0xAB, sizeof wide);
        CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, src, W, H, 0, depth, 0, wide, 2 * W, 0, H), AMBS_OK);
        for (i = 0; i < H; ++i)
            CHECK(memcmp(wide + 2 * W * i, src + W * i, W) == 0 && untouched(wide + 2 * W * i + W, W));
    }
}

static void test_blur_depth_aware(void)
{
    enum { W = 12, H = 3 };
    unsigned char amb[W * H], depth[W * H], tmp[W * H], plain[W * H], aware[W * H];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    int x, y;
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) {
            amb[y * W + x] = x < 6 ? 100 : 200;
            depth[y * W + x] = x < 6 ? 10 : 50;
        }
    bp.sigma = 1.0f;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_u8(&plan, amb, W, H, 0, depth, 0, tmp, 0, plain, 0), AMBS_OK);
    CHECK(plain[5] > 100 && plain[6] < 200); /* the plain blur bleeds across */
    bp.depth_aware = 1;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    CHECK_EQ_INT(plan.tolerance_levels, 2);
    CHECK_EQ_INT(ambs_blur_u8(&plan, amb, W, H, 0, depth, 0, tmp, 0, aware, 0), AMBS_OK);
    CHECK(memcmp(aware, amb, sizeof amb) == 0); /* each side keeps its value */
    /* Within tolerance (2 levels) every tap counts: the plain blur's bytes. */
    for (x = 0; x < W * H; ++x) depth[x] = (unsigned char)(10 + (x % W >= 6) * 2);
    CHECK_EQ_INT(ambs_blur_u8(&plan, amb, W, H, 0, depth, 0, tmp, 0, aware, 0), AMBS_OK);
    CHECK(memcmp(aware, plain, sizeof amb) == 0);
    CHECK_EQ_INT(ambs_blur_u8(&plan, amb, W, H, 0, NULL, 0, tmp, 0, aware, 0),
                 AMBS_ERR_NULL_POINTER);
}

/* Every buffer of the blur with its own stride: the bytes of the packed run. */
static void test_blur_strides(void)
{
    enum { W = 13, H = 11 };
    static unsigned char amb[W * H], depth[W * H], tmp[W * H], want[W * H];
    static unsigned char amb_s[H * 17], depth_s[H * 29], tmp_s[H * 19], out_s[H * 23];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    int x, y, aware;
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) {
            amb[y * W + x] = amb_s[y * 17 + x] = (unsigned char)hash2((unsigned)x, (unsigned)y);
            depth[y * W + x] = depth_s[y * 29 + x] = (unsigned char)((x + 2 * y) / 5 * 9);
        }
    for (aware = 0; aware < 2; ++aware) {
        bp.sigma = 1.7f;
        bp.depth_aware = aware;
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&plan, amb, W, H, 0, depth, 0, tmp, 0, want, 0), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&plan, amb_s, W, H, 17, depth_s, 29, tmp_s, 19, out_s, 23), AMBS_OK);
        for (y = 0; y < H; ++y)
            for (x = 0; x < W; ++x) CHECK_EQ_INT(out_s[y * 23 + x], want[y * W + x]);
    }
}

/* Exact halves round up, in every path: with weights {1/4, 1/2, 1/4} a
   row 1,0,1,0,... sums to exactly half a level everywhere inside, so
   (sum + 32768) >> 16 gives 1 (and 0 if a path rounded halves down). The
   plan is made by hand: its fields are public. */
static void test_blur_ties_round_up(void)
{
    enum { N = 40 };
    unsigned char line[N], tmp[N], out[N], ref[N];
    ambs_blur_plan plan;
    int i;
    memset(&plan, 0, sizeof plan);
    plan.radius = 1;
    plan.weight[0] = 16384;
    plan.weight[1] = 32768;
    plan.weight[2] = 16384;
    for (i = 0; i < N; ++i) line[i] = (unsigned char)(i % 2 == 0);
    /* as a row (horizontal pass), then as a column (vertical pass) */
    CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, line, N, 1, 0, NULL, 0, out, 0, 0, 1), AMBS_OK);
    for (i = 1; i < N - 1; ++i) CHECK_EQ_INT(out[i], 1);
    CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, line, 1, N, 0, NULL, 0, out, 0, 0, N), AMBS_OK);
    for (i = 1; i < N - 1; ++i) CHECK_EQ_INT(out[i], 1);
    CHECK_EQ_INT(ambs_blur_u8_reference(&plan, line, N, 1, 0, NULL, 0, tmp, 0, ref, 0), AMBS_OK);
    for (i = 1; i < N - 1; ++i) CHECK_EQ_INT(ref[i], 1);
}

/* The fast blur (unclamped interior, SSE2 for the plain blur) against the
   reference: every sigma class (identity weights of 65536, R = 1, wide
   kernels wider than the image), plain and depth-aware, strides, splits. */
static void test_blur_fast_matches_reference(void)
{
    static const float sigmas[] = {0.0f, 0.01f, 0.3f, 1.0f, 2.0f, 5.0f, 21.3f};
    static const int sizes[][2] = {{1, 1}, {7, 3}, {16, 16}, {17, 40}, {90, 33}, {300, 5}};
    static unsigned char src[310 * 50], depth[310 * 50], tmp[310 * 50], fast[310 * 50], ref[310 * 50];
    size_t a, k;
    int aware, bad = 0, i;
    for (a = 0; a < sizeof sigmas / sizeof sigmas[0]; ++a)
        for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k)
            for (aware = 0; aware < 2; ++aware) {
                int w = sizes[k][0], h = sizes[k][1], stride = w + (int)(a % 3) * 3, half = h / 2;
                ambs_blur_params bp = ambs_blur_default();
                ambs_blur_plan plan;
                bp.sigma = sigmas[a];
                bp.depth_aware = aware;
                bp.depth_tolerance = 0.02f;
                CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
                for (i = 0; i < stride * h; ++i) {
                    src[i] = (unsigned char)hash2((unsigned)i, (unsigned)a);
                    depth[i] = (unsigned char)(((i % stride) / 4 + (i / stride) / 3) * 3 % 40);
                }
                memset(fast, 7, sizeof fast);
                memset(ref, 7, sizeof ref);
                CHECK_EQ_INT(ambs_blur_u8_reference(&plan, src, w, h, stride, depth, stride, tmp, stride, ref, stride), AMBS_OK);
                CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, src, w, h, stride, depth, stride, tmp, stride, half, h), AMBS_OK);
                CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, src, w, h, stride, depth, stride, tmp, stride, 0, half), AMBS_OK);
                CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, tmp, w, h, stride, depth, stride, fast, stride, 0, h), AMBS_OK);
                bad += memcmp(fast, ref, (size_t)(stride * h)) != 0;
                CHECK_EQ_INT(ambs_blur_u8(&plan, src, w, h, stride, depth, stride, tmp, stride, fast, stride), AMBS_OK);
                bad += memcmp(fast, ref, (size_t)(stride * h)) != 0;
            }
    CHECK_EQ_INT(bad, 0);
}

/* The depth-aware blur's vector path sums only the kept taps and divides
   per lane: held to the reference where that is hardest. Depths from a
   few levels (long runs and sharp edges) to noise, tolerances 0..255,
   the plans plan_init makes (symmetric; sigma 0.5 has a centre weight
   above 32768) and caller-made ones (asymmetric, weights of 0, a tiny
   centre so that the kept weights sum to almost nothing), values 0 and
   255 in runs of columns and of rows (the flat exits) and noise; rows wider than a 64-lane
   block, with a stride. */
static void test_blur_depth_aware_hard(void)
{
    enum { W = 203, H = 57, S = 211 };
    static unsigned char src[S * H], depth[S * H], tmp[S * H], fast[S * H], ref[S * H];
    static const float sigmas[] = {0.5f, 1.0f, 2.0f, 4.5f};
    static const int tolerances[] = {0, 1, 5, 40, 254, 255}, level_counts[] = {2, 5, 256, 256};
    int trial, i, bad = 0;
    for (trial = 0; trial < 48; ++trial) {
        ambs_blur_params bp = ambs_blur_default();
        ambs_blur_plan plan;
        int kind = trial % 4, levels = level_counts[trial / 12 % 4];
        bp.sigma = sigmas[trial % 4];
        bp.depth_aware = 1;
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        plan.tolerance_levels = tolerances[trial % 6];
        if (trial % 3 == 2) { /* a caller's plan: asymmetric, some weights 0, a centre of 1 */
            int k, sum = 0, r = plan.radius;
            for (k = 0; k <= 2 * r; ++k) {
                plan.weight[k] = k == r ? 1 : (int)(hash2((unsigned)trial, (unsigned)k) % 3 == 0 ? 0 : hash2((unsigned)k, (unsigned)trial) % 9000);
                sum += plan.weight[k];
            }
            plan.weight[0] += 65536 - sum; /* may pass 32768: the widening path */
            if (plan.weight[0] < 0 || plan.weight[0] > 65535) continue;
        }
        for (i = 0; i < S * H; ++i) {
            unsigned hsh = hash2((unsigned)i, (unsigned)trial + 77u);
            int x = i % S, y = i / S;
            if (levels == 256 && kind < 2) /* noise */
                depth[i] = (unsigned char)(hsh >> 8 & 255);
            else if (trial % 8 >= 4) /* flat layers with sprites on them: long runs of rows */
                depth[i] = (unsigned char)((x >= 40 && x < 120 && y >= 8 && y < 30 ? 2 : x >= 150 && y >= 20 ? 1 : 0) *
                                           (255 / (levels - 1)) / 2 + (kind == 3 && x % 37 == 0));
            else
                depth[i] = (unsigned char)((x / 9 + y / 5) % levels * (255 / (levels - 1)));
            if (trial % 5 == 4) /* bands of rows, 0 then 255: the vertical pass's flat runs start and end */
                src[i] = (unsigned char)(x < 150 ? (y / 11 % 2) * 255 : (int)(hsh >> 16 & 255));
            else
                src[i] = (unsigned char)((x / 70 + trial) % 3 == 0 ? 255 : (x / 70 + trial) % 3 == 1 ? 0 : (int)(hsh >> 16 & 255));
        }
        memset(fast, 7, sizeof fast);
        memset(ref, 9, sizeof ref);
        CHECK_EQ_INT(ambs_blur_u8_reference(&plan, src, W, H, S, depth, S, tmp, S, ref, S), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&plan, src, W, H, S, depth, S, tmp, S, fast, S), AMBS_OK);
        for (i = 0; i < S * H; ++i) bad += i % S < W && fast[i] != ref[i];
        { /* the same plan, plain: the flat exits and the symmetric or caller's weights */
            ambs_blur_plan plain = plan;
            plain.depth_aware = 0;
            CHECK_EQ_INT(ambs_blur_u8_reference(&plain, src, W, H, S, NULL, 0, tmp, S, ref, S), AMBS_OK);
            CHECK_EQ_INT(ambs_blur_u8(&plain, src, W, H, S, NULL, 0, tmp, S, fast, S), AMBS_OK);
            for (i = 0; i < S * H; ++i) bad += i % S < W && fast[i] != ref[i];
            CHECK_EQ_INT(ambs_blur_u8_reference(&plan, src, W, H, S, depth, S, tmp, S, ref, S), AMBS_OK);
            CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, src, W, H, S, depth, S, tmp, S, 0, H), AMBS_OK);
        }
        memset(fast, 7, sizeof fast); /* the vertical pass in bands: each starts its runs afresh */
        CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, tmp, W, H, S, depth, S, fast, S, 0, 19), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, tmp, W, H, S, depth, S, fast, S, 19, H), AMBS_OK);
        for (i = 0; i < S * H; ++i) bad += i % S < W && fast[i] != ref[i];
    }
    CHECK_EQ_INT(bad, 0);
}

/* ---- composite ------------------------------------------------------------------------ */

static void test_composite_rounding_exhaustive(void)
{
    static unsigned char rgba[256 * 256 * 4], amb[256 * 256], out[256 * 256 * 4];
    ambs_composite_params cp = ambs_composite_default();
    int c, a, bad = 0;
    for (a = 0; a < 256; ++a)
        for (c = 0; c < 256; ++c) {
            unsigned char *p = rgba + 4 * (a * 256 + c);
            p[0] = (unsigned char)c;
            p[1] = (unsigned char)(255 - c);
            p[2] = (unsigned char)(c ^ 0x5A);
            p[3] = (unsigned char)(a ^ c);
            amb[a * 256 + c] = (unsigned char)a;
        }
    CHECK_EQ_INT(ambs_composite(&cp, rgba, 256, 256, 0, amb, 0, out, 0), AMBS_OK);
    for (a = 0; a < 256; ++a)
        for (c = 0; c < 256 * 4; ++c) {
            int i = a * 256 * 4 + c;
            int want = c % 4 == 3 ? rgba[i] : (int)floor(rgba[i] * a / 255.0 + 0.5);
            bad += out[i] != want;
        }
    CHECK_EQ_INT(bad, 0);
    /* strength 0 (a zeroed struct) is refused, not a silent "no shadow";
       a strength that rounds to s = 0 leaves the colour unchanged. */
    cp.strength = 0.0f;
    CHECK_EQ_INT(ambs_composite(&cp, rgba, 256, 256, 0, amb, 0, out, 0), AMBS_ERR_BAD_STRENGTH);
    cp.strength = 0.001f;
    CHECK_EQ_INT(ambs_composite(&cp, rgba, 256, 256, 0, amb, 0, out, 0), AMBS_OK);
    CHECK(memcmp(out, rgba, sizeof rgba) == 0);
    /* in place gives the same bytes */
    cp.strength = 1.0f;
    CHECK_EQ_INT(ambs_composite(&cp, rgba, 256, 256, 0, amb, 0, out, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_composite(&cp, rgba, 256, 256, 0, amb, 0, rgba, 0), AMBS_OK);
    CHECK(memcmp(out, rgba, sizeof rgba) == 0);
}

static void test_composite_strength_tint(void)
{
    /* strength 0.5 -> s = 128; a = 0: ae = 255 - 128 = 127.
       tint 255: f = 127 + 128 = 255 -> c;  tint 128: f = 127 + 64 = 191
       -> 200*191/255 = 149.8 -> 150;  tint 0: f = 127 -> 99.6 -> 100. */
    unsigned char rgba[4] = {200, 200, 200, 77}, amb[1] = {0}, out[4];
    ambs_composite_params cp = ambs_composite_default();
    cp.strength = 0.5f;
    cp.tint[0] = 255;
    cp.tint[1] = 128;
    cp.tint[2] = 0;
    CHECK_EQ_INT(ambs_composite(&cp, rgba, 1, 1, 0, amb, 0, out, 0), AMBS_OK);
    CHECK(out[0] == 200 && out[1] == 150 && out[2] == 100 && out[3] == 77);
    amb[0] = 255; /* no shadow: colour unchanged whatever the tint */
    CHECK_EQ_INT(ambs_composite(&cp, rgba, 1, 1, 0, amb, 0, out, 0), AMBS_OK);
    CHECK(memcmp(out, rgba, 4) == 0);
}

/* The composite against the header's per-pixel formula written out here
   for every ambient byte, several colours, strengths and tints, both blend
   modes ("over": what out held, behind, by the colour's alpha), at a width
   of whole vector blocks and one with a scalar tail. */
static void test_composite_formula(void)
{
    static const float strengths[] = {0.001f, 0.2f, 0.5f, 0.77f, 1.0f};
    static const unsigned char tints[][3] = {{0, 0, 0}, {255, 255, 255}, {30, 140, 255}, {1, 128, 254}};
    static const int widths[] = {256, 253};
    unsigned char rgba[256 * 4], amb[256], out[256 * 4], behind[256 * 4];
    size_t s, t, wi;
    int a, c, over, bad = 0;
    for (a = 0; a < 256; ++a) {
        amb[a] = (unsigned char)a;
        for (c = 0; c < 4; ++c) {
            rgba[4 * a + c] = (unsigned char)hash2((unsigned)a, (unsigned)c);
            behind[4 * a + c] = (unsigned char)hash2((unsigned)a + 1000u, (unsigned)c);
        }
    }
    rgba[4 * 7 + 3] = 0; /* the alpha extremes */
    rgba[4 * 8 + 3] = 255;
    for (over = 0; over < 2; ++over)
        for (wi = 0; wi < sizeof widths / sizeof widths[0]; ++wi)
            for (s = 0; s < sizeof strengths / sizeof strengths[0]; ++s)
                for (t = 0; t < sizeof tints / sizeof tints[0]; ++t) {
                    ambs_composite_params cp = ambs_composite_default();
                    int sq = (int)floor(strengths[s] * 255.0 + 0.5), w = widths[wi];
                    cp.strength = strengths[s];
                    cp.blend = over ? AMBS_BLEND_OVER : AMBS_BLEND_REPLACE;
                    memcpy(cp.tint, tints[t], 3);
                    memcpy(out, behind, sizeof out);
                    CHECK_EQ_INT(ambs_composite(&cp, rgba, w, 1, 0, amb, 0, out, 0), AMBS_OK);
                    for (a = 0; a < w; ++a) {
                        int ae = 255 - ((255 - a) * sq + 127) / 255, alpha = rgba[4 * a + 3];
                        for (c = 0; c < 3; ++c) {
                            int f = ae + ((255 - ae) * tints[t][c] + 127) / 255;
                            int v = (rgba[4 * a + c] * f + 127) / 255;
                            if (over) v += (behind[4 * a + c] * (255 - alpha) + 127) / 255;
                            bad += out[4 * a + c] != (v > 255 ? 255 : v);
                        }
                        bad += out[4 * a + 3] != (over ? alpha + (behind[4 * a + 3] * (255 - alpha) + 127) / 255 : alpha);
                    }
                    bad += memcmp(out + 4 * w, behind + 4 * w, (size_t)(4 * (256 - w))) != 0; /* nothing past the row */
                }
    CHECK_EQ_INT(bad, 0);
}

/* ---- sprites ---------------------------------------------------------------------------- */

static void test_draw_sprites(void)
{
    static const unsigned char px[16] = {200, 100, 50, 0, 200, 100, 50, 127,
                                         200, 100, 50, 128, 200, 100, 50, 255};
    unsigned char colour[16], depth[4];
    ambs_sprite s;
    int x, c;
    memset(&s, 0, sizeof s);
    s.rgba = px;
    s.width = 4;
    s.height = 1;
    s.depth = 77;
    for (x = 0; x < 4; ++x) {
        colour[4 * x] = 10;
        colour[4 * x + 1] = 20;
        colour[4 * x + 2] = 30;
        colour[4 * x + 3] = 255;
    }
    memset(depth, 0, 4);
    CHECK_EQ_INT(ambs_draw_sprites(colour, 0, depth, 0, 4, 1, &s, 1), AMBS_OK);
    CHECK(depth[0] == 0 && depth[1] == 0 && depth[2] == 77 && depth[3] == 77); /* alpha test */
    for (x = 0; x < 4; ++x) {
        int a = px[4 * x + 3];
        static const int dst[3] = {10, 20, 30};
        for (c = 0; c < 3; ++c)
            CHECK_EQ_INT(colour[4 * x + c], (int)floor((px[4 * x + c] * a + dst[c] * (255 - a)) / 255.0 + 0.5));
        CHECK_EQ_INT(colour[4 * x + 3], 255);
    }
    /* Clipping: half off the left edge, far off screen, a huge negative y. */
    memset(depth, 0, 4);
    s.x = -2;
    CHECK_EQ_INT(ambs_draw_sprites(NULL, 0, depth, 0, 4, 1, &s, 1), AMBS_OK);
    CHECK(depth[0] == 77 && depth[1] == 77 && depth[2] == 0 && depth[3] == 0);
    memset(depth, 0, 4);
    s.x = INT_MAX - 1;
    CHECK_EQ_INT(ambs_draw_sprites(NULL, 0, depth, 0, 4, 1, &s, 1), AMBS_OK);
    s.x = 0;
    s.y = INT_MIN;
    CHECK_EQ_INT(ambs_draw_sprites(NULL, 0, depth, 0, 4, 1, &s, 1), AMBS_OK);
    CHECK(depth[0] == 0 && depth[1] == 0 && depth[2] == 0 && depth[3] == 0);
}

/* A sprite sheet's cell, mirrored: the same pixels as the cell cut out and
   mirrored by hand, drawn whole; cells outside the image refused. */
static void test_sprite_cells_and_flips(void)
{
    enum { SW = 7, SH = 5, W = 12, H = 9 };
    static unsigned char sheet[SW * SH * 4], cut[3 * 4 * 4];
    unsigned char c1[W * H * 4], d1[W * H], c2[W * H * 4], d2[W * H];
    ambs_sprite cell, whole;
    int flip, pos, x, y, i;
    for (i = 0; i < SW * SH * 4; ++i) sheet[i] = (unsigned char)hash2((unsigned)i, 4u);
    for (i = 0; i < SW * SH; ++i) sheet[4 * i + 3] = (unsigned char)(i % 3 == 0 ? 0 : i % 3 == 1 ? 255 : 140);
    for (flip = 0; flip < 4; ++flip)
        for (pos = 0; pos < 3; ++pos) {
            static const int at[3][2] = {{2, 3}, {-1, -2}, {10, 7}}; /* inside, off the top left, off the bottom right */
            memset(&cell, 0, sizeof cell);
            cell.rgba = sheet;
            cell.width = SW;
            cell.height = SH;
            cell.src_x = 2;
            cell.src_y = 1;
            cell.src_width = 3;
            cell.src_height = 4;
            cell.flip = flip;
            cell.x = at[pos][0];
            cell.y = at[pos][1];
            cell.depth = 99;
            for (y = 0; y < 4; ++y) /* the cell by hand, mirrored by hand */
                for (x = 0; x < 3; ++x)
                    memcpy(cut + 4 * (y * 3 + x),
                           sheet + 4 * ((1 + (flip & AMBS_FLIP_Y ? 3 - y : y)) * SW + 2 + (flip & AMBS_FLIP_X ? 2 - x : x)), 4);
            whole = cell;
            whole.rgba = cut;
            whole.width = 3;
            whole.height = 4;
            whole.src_x = whole.src_y = whole.src_width = whole.src_height = whole.flip = 0;
            for (i = 0; i < W * H * 4; ++i) c1[i] = c2[i] = (unsigned char)(i * 3);
            memset(d1, 7, sizeof d1);
            memset(d2, 7, sizeof d2);
            CHECK_EQ_INT(ambs_draw_sprites(c1, 0, d1, 0, W, H, &cell, 1), AMBS_OK);
            CHECK_EQ_INT(ambs_draw_sprites(c2, 0, d2, 0, W, H, &whole, 1), AMBS_OK);
            CHECK(memcmp(c1, c2, sizeof c1) == 0 && memcmp(d1, d2, sizeof d1) == 0);
        }
    cell.flip = 4;
    CHECK_EQ_INT(ambs_draw_sprites(c1, 0, d1, 0, W, H, &cell, 1), AMBS_ERR_BAD_SPRITE);
    cell.flip = 0;
    cell.src_x = 5; /* 5 + 3 > 7 */
    CHECK_EQ_INT(ambs_draw_sprites(c1, 0, d1, 0, W, H, &cell, 1), AMBS_ERR_BAD_SPRITE);
    cell.src_x = -1;
    CHECK_EQ_INT(ambs_draw_sprites(c1, 0, d1, 0, W, H, &cell, 1), AMBS_ERR_BAD_SPRITE);
    cell.src_x = 0;
    cell.src_height = -2;
    CHECK_EQ_INT(ambs_draw_sprites(c1, 0, d1, 0, W, H, &cell, 1), AMBS_ERR_BAD_SPRITE);
    cell.src_height = 0; /* 0: the whole height from src_y = 1: 1 + 5 > 5 */
    CHECK_EQ_INT(ambs_draw_sprites(c1, 0, d1, 0, W, H, &cell, 1), AMBS_ERR_BAD_SPRITE);
    cell.src_y = 0;
    CHECK_EQ_INT(ambs_draw_sprites(c1, 0, d1, 0, W, H, &cell, 1), AMBS_OK);
}

/* ---- hard cases ---------------------------------------------------------------------- */

/* A threshold exactly on a level: only threshold 0 is one in float (k/255
   is never a binary fraction for 0 < k < 255). L = 0 must not cast, L = 1
   must. 0.2f is 51.0000008 levels: L = 51 does not cast, L = 52 does, in
   the 8-bit and the float path alike. */
static void test_threshold_on_a_level(void)
{
    static const unsigned char flat0[2] = {40, 40}, one[2] = {40, 41};
    static const unsigned char l51[2] = {0, 51}, l52[2] = {0, 52};
    unsigned char out[2];
    float fd[2], fo[2];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    one_right_params(&p);
    p.threshold = 0.0f;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, flat0, 2, 1, 0, out, 0), AMBS_OK);
    CHECK_EQ_INT(out[0], 255);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, one, 2, 1, 0, out, 0), AMBS_OK);
    CHECK_EQ_INT(out[0], 236); /* 255 - (20.4 - 1) = 235.6 -> 236 */
    p.threshold = 0.2f;
    p.cutoff = 0.3f; /* 76.5 levels */
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, l51, 2, 1, 0, out, 0), AMBS_OK);
    CHECK_EQ_INT(out[0], 255);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, l52, 2, 1, 0, out, 0), AMBS_OK);
    CHECK_EQ_INT(out[0], 231); /* 255 - (76.5 - 52) = 230.5 -> 231 (cutoff_q 19584 - 13312) */
    fd[0] = 0.0f;
    fd[1] = 51.0f / 255.0f;
    CHECK_EQ_INT(ambs_ambient_f32(&plan, fd, 2, 1, 0, fo, 0), AMBS_OK);
    CHECK(fo[0] == 1.0f);
    fd[1] = 52.0f / 255.0f;
    CHECK_EQ_INT(ambs_ambient_f32(&plan, fd, 2, 1, 0, fo, 0), AMBS_OK);
    CHECK(fo[0] < 1.0f);
}

static void test_flat_and_thin_images(void)
{
    static const int sizes[][2] = {{1, 1}, {1, 37}, {37, 1}, {2, 2}, {63, 41}};
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan blur;
    size_t k;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    bp.sigma = 3.0f;
    bp.depth_aware = 1;
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k) {
        int w = sizes[k][0], h = sizes[k][1], i;
        unsigned char d[63 * 41], out[63 * 41], tmp[63 * 41], b[63 * 41];
        /* flat depth casts nothing, at any level */
        memset(d, 137, sizeof d);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, d, w, h, 0, out, 0), AMBS_OK);
        for (i = 0; i < w * h; ++i) CHECK_EQ_INT(out[i], 255);
        /* a thin image with layers: the blur stays within the input's range
           and the 1-pixel cases clamp every tap to the one pixel */
        layered_depth(d, w, h, (unsigned)k);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, d, w, h, 0, out, 0), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&blur, out, w, h, 0, d, 0, tmp, 0, b, 0), AMBS_OK);
        if (w * h == 1) {
            CHECK_EQ_INT(out[0], 255);
            CHECK_EQ_INT(b[0], 255);
        }
    }
}

static void test_huge_and_tiny_params(void)
{
    unsigned char d[12], out[12];
    float fd[12], fo[12];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    static const float zero[2] = {0.0f, 0.0f};
    int i;
    for (i = 0; i < 12; ++i) d[i] = (unsigned char)(100 + (i == 11) * 10);
    /* offsets of AMBS_MAX_SHIFT pixels clamp to the bottom-right corner */
    p.sample_count = 1;
    p.samples = zero;
    p.offset_x = AMBS_MAX_SHIFT;
    p.offset_y = AMBS_MAX_SHIFT;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, d, 4, 3, 0, out, 0), AMBS_OK);
    /* one tap of 1 weighs 16 seed samples: 65280 - 16 (5222 - 2560) = 22688 -> 89 */
    for (i = 0; i < 12; ++i) CHECK_EQ_INT(out[i], i == 11 ? 255 : 89);
    p.offset_x = -AMBS_MAX_SHIFT;
    p.spread_x = AMBS_MAX_SHIFT; /* spread at its bound too: accepted */
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    /* tiny: a cutoff below one level casts nothing in 8 bits ... */
    p = ambs_ambient_default();
    p.threshold = 0.0f;
    p.cutoff = 1e-30f;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK(plan.level_max < plan.level_min);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, d, 4, 3, 0, out, 0), AMBS_OK);
    for (i = 0; i < 12; ++i) CHECK_EQ_INT(out[i], 255);
    /* ... and denormal depths and thresholds stay defined in float */
    p.threshold = 1e-40f;
    p.cutoff = 1.0f;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    for (i = 0; i < 12; ++i) fd[i] = (float)i * 1e-39f;
    CHECK_EQ_INT(ambs_ambient_f32(&plan, fd, 4, 3, 0, fo, 0), AMBS_OK);
    for (i = 0; i < 12; ++i) CHECK(fo[i] == fo[i] && fo[i] >= 0.0f && fo[i] <= 1.0f);
    /* the largest cutoff: every nearer level casts */
    p.threshold = 0.0f;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(plan.level_min, 1);
    CHECK_EQ_INT(plan.level_max, 254);
}

static void test_determinism(void)
{
    enum { W = 90, H = 70 };
    static unsigned char d[W * H], a1[W * H], a2[W * H], t[W * H], b1[W * H], b2[W * H];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan1, plan2;
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan blur;
    layered_depth(d, W, H, 42);
    bp.depth_aware = 1;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan1, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan2, &p), AMBS_OK);
    CHECK(memcmp(&plan1, &plan2, sizeof plan1) == 0);
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan1, d, W, H, 0, a1, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_u8(&blur, a1, W, H, 0, d, 0, t, 0, b1, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan2, d, W, H, 0, a2, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_u8(&blur, a2, W, H, 0, d, 0, t, 0, b2, 0), AMBS_OK);
    CHECK(memcmp(a1, a2, sizeof a1) == 0 && memcmp(b1, b2, sizeof b1) == 0);
}

/* ---- bad input: the code, and nothing written --------------------------------------------- */

/* ---- the fused call ----------------------------------------------------------- */

/* ambs_shade against the three calls one by one: every band size (1, 2, 7,
   the default, larger than the image), row splits, depth-aware and plain,
   OVER onto what out holds, in place (out = colour), odd strides. */
static void test_shade_matches_passes(void)
{
    enum { W = 97, H = 61 };
    static const int bands[] = {1, 2, 7, 0, 500};
    static unsigned char depth[W * H], colour[(W + 3) * 4 * H], raw[W * H], tmp[W * H], blurred[W * H];
    static unsigned char want[(W + 3) * 4 * H], got[(W + 3) * 4 * H], scratch[3 * (500 + 2 * 64) * W];
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_blur_params bp = ambs_blur_default();
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_composite_params cp = ambs_composite_default();
    ambs_shade_desc d;
    const int cs = (W + 3) * 4;
    size_t b;
    int i, mode, bad = 0;
    layered_depth(depth, W, H, 5u);
    for (i = 0; i < cs * H; ++i) colour[i] = (unsigned char)hash2((unsigned)i, 3u);
    for (mode = 0; mode < 6; ++mode) { /* 4, 5: the blur off (sigma 0), or so narrow that it is a copy */
        bp.depth_aware = mode & 1;
        bp.sigma = mode == 3 ? 6.0f : mode == 4 ? 0.0f : mode == 5 ? 0.01f : 2.0f;
        cp.blend = mode == 2 ? AMBS_BLEND_OVER : AMBS_BLEND_REPLACE;
        ap.layer_spacing = mode == 3 ? 37 : 4;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, W, H, 0, raw, 0), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8_reference(&blur, raw, W, H, 0, depth, 0, tmp, 0, blurred, 0), AMBS_OK);
        for (i = 0; i < cs * H; ++i) want[i] = (unsigned char)(i * 7); /* what out held before */
        CHECK_EQ_INT(ambs_composite(&cp, colour, W, H, cs, blurred, 0, want, cs), AMBS_OK);
        for (b = 0; b < sizeof bands / sizeof bands[0]; ++b) {
            int split;
            d = shade_desc(depth, colour, got, W, H, &plan, &blur, scratch, ambs_shade_scratch_size(W, &blur, bands[b]));
            d.colour_stride = d.out_stride = cs;
            d.composite = &cp;
            d.band_rows = bands[b];
            CHECK(d.scratch_size > 0 && d.scratch_size <= sizeof scratch);
            for (split = 0; split <= H; split += 20) {
                for (i = 0; i < cs * H; ++i) got[i] = (unsigned char)(i * 7);
                CHECK_EQ_INT(ambs_shade_rows(&d, 0, split), AMBS_OK);
                CHECK_EQ_INT(ambs_shade_rows(&d, split, H), AMBS_OK);
                for (i = 0; i < H; ++i) bad += memcmp(got + i * cs, want + i * cs, (size_t)W * 4) != 0;
            }
        }
    }
    CHECK_EQ_INT(bad, 0);
    /* in place, and every default (seed plan, sigma 2, default composite) */
    {
        static unsigned char inplace[W * 4 * H];
        ambs_ambient_params dap = ambs_ambient_default();
        ambs_blur_params dbp = ambs_blur_default();
        memcpy(inplace, colour, sizeof inplace);
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &dap), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &dbp), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, W, H, 0, raw, 0), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&blur, raw, W, H, 0, depth, 0, tmp, 0, blurred, 0), AMBS_OK);
        cp = ambs_composite_default();
        CHECK_EQ_INT(ambs_composite(&cp, colour, W, H, cs, blurred, 0, want, 0), AMBS_OK);
        d = shade_desc(depth, inplace, inplace, W, H, NULL, NULL, scratch, sizeof scratch);
        for (i = 0; i < H; ++i) memcpy(inplace + i * W * 4, colour + i * cs, (size_t)W * 4);
        CHECK_EQ_INT(ambs_shade(&d), AMBS_OK);
        CHECK(memcmp(inplace, want, sizeof inplace) == 0);
    }
}

/* Bad descriptions: a named error and nothing written. */
static void test_shade_errors(void)
{
    enum { W = 20, H = 10 };
    static unsigned char depth[W * H], colour[W * H * 4], out[W * H * 4], scratch[8192];
    ambs_shade_desc d;
    ambs_composite_params cp = ambs_composite_default();
    memset(depth, 50, sizeof depth);
    memset(out, 0xAB, sizeof out);
    d = shade_desc(depth, colour, out, W, H, NULL, NULL, scratch, 10);
    CHECK_EQ_INT(ambs_shade(NULL), AMBS_ERR_NULL_POINTER);
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_SCRATCH_TOO_SMALL);
    d.scratch_size = ambs_shade_scratch_size(W, NULL, 0);
    CHECK(d.scratch_size > 0 && d.scratch_size <= sizeof scratch);
    d.height = 0;
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_BAD_SIZE);
    d.height = H;
    d.band_rows = -1;
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_BAD_ARGUMENT);
    d.band_rows = 0;
    d.out = colour + 4; /* overlaps colour, not the same image */
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_OVERLAP);
    d.out = out;
    d.scratch = out;
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_OVERLAP);
    d.scratch = scratch;
    cp.strength = 0.0f;
    d.composite = &cp;
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_BAD_STRENGTH);
    d.composite = NULL;
    {   /* a half-resolution plan's offsets are for the half-size map */
        ambs_ambient_params ap = ambs_ambient_default();
        ambs_ambient_plan half;
        ap.half_resolution = 1;
        CHECK_EQ_INT(ambs_ambient_plan_init(&half, &ap), AMBS_OK);
        d.ambient = &half;
        CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_HALF_RESOLUTION);
        d.ambient = NULL;
    }
    CHECK_EQ_INT(ambs_shade_rows(&d, 3, 2), AMBS_ERR_BAD_ROWS);
    CHECK(untouched(out, sizeof out));
    CHECK_EQ_INT(ambs_shade(&d), AMBS_OK);
    CHECK_EQ_INT(ambs_shade_scratch_size(0, NULL, 0), 0);
}

static void test_bad_ambient_params(void)
{
    static const float far_sample[2] = {1.5f, 0.0f}, nan_sample[2] = {NAN, 0.0f};
    struct { int field; float value; ambs_result want; } cases[] = {
        {0, NAN, AMBS_ERR_NOT_FINITE},        {0, -0.01f, AMBS_ERR_BAD_THRESHOLD},
        {0, 1.0f, AMBS_ERR_BAD_THRESHOLD},    {1, INFINITY, AMBS_ERR_NOT_FINITE},
        {1, 0.01f, AMBS_ERR_BAD_CUTOFF},      {1, 0.005f, AMBS_ERR_BAD_CUTOFF},
        {1, 1.01f, AMBS_ERR_BAD_CUTOFF},      {2, -1.0f, AMBS_ERR_BAD_SPREAD},
        {2, 1e6f, AMBS_ERR_BAD_SPREAD},       {2, NAN, AMBS_ERR_NOT_FINITE},
        {3, 1e6f, AMBS_ERR_BAD_OFFSET},       {3, -INFINITY, AMBS_ERR_NOT_FINITE},
        {4, 0, AMBS_ERR_BAD_SAMPLE_COUNT},    {4, 17, AMBS_ERR_BAD_SAMPLE_COUNT},
        {4, -3, AMBS_ERR_BAD_SAMPLE_COUNT},   {5, 0, AMBS_ERR_BAD_SAMPLES},
        {6, 0, AMBS_ERR_NOT_FINITE},          {7, 65, AMBS_ERR_BAD_SAMPLE_COUNT},
    };
    size_t i;
    ambs_ambient_plan plan;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        ambs_ambient_params p = ambs_ambient_default();
        static const float many[2 * 65];
        switch (cases[i].field) {
        case 0: p.threshold = cases[i].value; break;
        case 1: p.cutoff = cases[i].value; break;
        case 2: p.spread_y = cases[i].value; break;
        case 3: p.offset_x = cases[i].value; break;
        case 4: p.sample_count = (int)cases[i].value; break;
        case 5: p.samples = far_sample; p.sample_count = 1; break;
        case 6: p.samples = nan_sample; p.sample_count = 1; break;
        default: p.samples = many; p.sample_count = (int)cases[i].value; break;
        }
        memset(&plan, 0xAB, sizeof plan);
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), cases[i].want);
        CHECK(untouched((const unsigned char *)&plan, sizeof plan));
    }
    CHECK_EQ_INT(ambs_ambient_plan_init(NULL, NULL), AMBS_ERR_NULL_POINTER);
}

static void test_bad_images(void)
{
    enum { W = 8, H = 4 };
    static unsigned char depth[W * H], out[W * H * 4 + 8];
    float fbuf[W * H + 2], fout[W * H];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    const unsigned char *top = (const unsigned char *)(UINTPTR_MAX - 16);
    memset(depth, 9, sizeof depth);
    memset(fbuf, 0, sizeof fbuf);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
#define EXPECT_U8(call, want)                                                      \
    do {                                                                           \
        memset(out, 0xAB, sizeof out);                                             \
        CHECK_EQ_INT(call, want);                                                  \
        CHECK(untouched(out, sizeof out));                                         \
    } while (0)
    EXPECT_U8(ambs_ambient_u8(NULL, depth, W, H, 0, out, 0), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_ambient_u8(&plan, NULL, W, H, 0, out, 0), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, W, H, 0, NULL, 0), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, 0, H, 0, out, 0), AMBS_ERR_BAD_SIZE);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, W, -1, 0, out, 0), AMBS_ERR_BAD_SIZE);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, AMBSHADOW_MAX_DIMENSION + 1, 1, 0, out, 0), AMBS_ERR_BAD_SIZE);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, INT_MAX, INT_MAX, 0, out, 0), AMBS_ERR_BAD_SIZE);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, W, H, W - 1, out, 0), AMBS_ERR_BAD_STRIDE);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, W, H, -W, out, 0), AMBS_ERR_BAD_STRIDE);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, W, H, 0, out, -1), AMBS_ERR_BAD_STRIDE);
    EXPECT_U8(ambs_ambient_u8(&plan, top, 100, 1, 0, out, 0), AMBS_ERR_TOO_LARGE);
    EXPECT_U8(ambs_ambient_u8_rows(&plan, depth, W, H, 0, out, 0, 2, 1), AMBS_ERR_BAD_ROWS);
    EXPECT_U8(ambs_ambient_u8_rows(&plan, depth, W, H, 0, out, 0, -1, 1), AMBS_ERR_BAD_ROWS);
    EXPECT_U8(ambs_ambient_u8_rows(&plan, depth, W, H, 0, out, 0, 0, H + 1), AMBS_ERR_BAD_ROWS);
    EXPECT_U8(ambs_ambient_u8(&plan, out, W, H, 0, out + W, 0), AMBS_ERR_OVERLAP);
    {
        /* plans are caller-owned structs: a corrupted one is refused */
        ambs_ambient_plan broken = plan;
        broken.count = 0;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_SAMPLE_COUNT);
        broken = plan;
        broken.dx[3] = INT_MAX;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_OFFSET);
        EXPECT_U8(ambs_ambient_u8_reference_rows(&broken, depth, W, H, 0, out, 0, 0, H), AMBS_ERR_BAD_OFFSET);
        broken = plan;
        broken.level_min = 0;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.level_max = 256;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.layer_spacing = 0;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_LAYER_SPACING);
        broken.layer_spacing = 256;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_LAYER_SPACING);
        broken = plan;
        broken.cutoff_q = -1;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
        /* the hostile trial's case: cutoff_q below what level_max implies
           (the vector path said 255, the reference a wrapped 239) */
        broken = plan;
        broken.cutoff_q = 100;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
        EXPECT_U8(ambs_ambient_u8_reference_rows(&broken, depth, W, H, 0, out, 0, 0, H), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.depth_scale = 2.0f;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.tap_weight = 0.5f;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.threshold = NAN;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_NOT_FINITE);
        broken = plan;
        broken.cutoff = 0.5f; /* a new cutoff without its derived fields */
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
    }
    /* float: alignment of the pointer and of the stride */
    CHECK_EQ_INT(ambs_ambient_f32(&plan, (const float *)(const void *)((const char *)fbuf + 1), W, H,
                                  0, fout, 0), AMBS_ERR_MISALIGNED);
    CHECK_EQ_INT(ambs_ambient_f32(&plan, fbuf, W, H, W * 4 + 2, fout, 0), AMBS_ERR_BAD_STRIDE);
    CHECK_EQ_INT(ambs_ambient_f32(&plan, fbuf, W, H, 0, fbuf + 1, 0), AMBS_ERR_OVERLAP);
    CHECK_EQ_INT(ambs_ambient_f32(&plan, fbuf, W, H, 0, fout, W * 4), AMBS_OK);
}

static void test_bad_blur(void)
{
    enum { W = 8, H = 4 };
    static unsigned char src[W * H], depth[W * H], tmp[W * H], out[W * H];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    struct { float sigma, tol; ambs_result want; } cases[] = {
        {-1.0f, 0.01f, AMBS_ERR_BAD_SIGMA}, {NAN, 0.01f, AMBS_ERR_NOT_FINITE},
        {21.4f, 0.01f, AMBS_ERR_BAD_SIGMA}, {1.0f, -0.5f, AMBS_ERR_BAD_TOLERANCE},
        {1.0f, 1.5f, AMBS_ERR_BAD_TOLERANCE}, {1.0f, INFINITY, AMBS_ERR_NOT_FINITE}};
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        bp.sigma = cases[i].sigma;
        bp.depth_tolerance = cases[i].tol;
        memset(&plan, 0xAB, sizeof plan);
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), cases[i].want);
        CHECK(untouched((const unsigned char *)&plan, sizeof plan));
    }
    bp = ambs_blur_default();
    bp.depth_aware = 1;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
#define EXPECT_BLUR(call, want)                                                    \
    do {                                                                           \
        memset(out, 0xAB, sizeof out);                                             \
        memset(tmp, 0xAB, sizeof tmp);                                             \
        CHECK_EQ_INT(call, want);                                                  \
        CHECK(untouched(out, sizeof out) && untouched(tmp, sizeof tmp));           \
    } while (0)
    EXPECT_BLUR(ambs_blur_u8(&plan, src, W, H, 0, NULL, 0, tmp, 0, out, 0), AMBS_ERR_NULL_POINTER);
    EXPECT_BLUR(ambs_blur_u8(&plan, src, W, H, 0, depth, 0, NULL, 0, out, 0), AMBS_ERR_NULL_POINTER);
    EXPECT_BLUR(ambs_blur_u8(&plan, src, W, H, 0, depth, 0, tmp, 0, tmp, 0), AMBS_ERR_OVERLAP);
    EXPECT_BLUR(ambs_blur_u8(&plan, tmp, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_ERR_OVERLAP);
    EXPECT_BLUR(ambs_blur_u8(&plan, src, W, H, 0, out, 0, tmp, 0, out, 0), AMBS_ERR_OVERLAP);
    EXPECT_BLUR(ambs_blur_u8(&plan, src, W, H, 0, depth, 3, tmp, 0, out, 0), AMBS_ERR_BAD_STRIDE);
    EXPECT_BLUR(ambs_blur_u8_h_rows(&plan, src, W, H, 0, depth, 0, out, 0, 3, 2), AMBS_ERR_BAD_ROWS);
    EXPECT_BLUR(ambs_blur_u8_v_rows(NULL, src, W, H, 0, depth, 0, out, 0, 0, H), AMBS_ERR_NULL_POINTER);
    {
        ambs_blur_plan broken = plan;
        broken.weight[0] += 1; /* no longer sums to 65536 */
        EXPECT_BLUR(ambs_blur_u8(&broken, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.weight[0] = -broken.weight[0];
        broken.weight[1] += 2 * plan.weight[0];
        EXPECT_BLUR(ambs_blur_u8_reference(&broken, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.radius = AMBS_MAX_BLUR_RADIUS + 1;
        EXPECT_BLUR(ambs_blur_u8_h_rows(&broken, src, W, H, 0, depth, 0, out, 0, 0, H), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.tolerance_levels = -1;
        EXPECT_BLUR(ambs_blur_u8_v_rows(&broken, src, W, H, 0, depth, 0, out, 0, 0, H), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.depth_aware = 2;
        EXPECT_BLUR(ambs_blur_u8(&broken, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_ERR_BAD_PLAN);
        /* the hostile trial's SIGFPE: a depth-aware plan whose centre
           weighs 0, on a pixel whose every other tap crosses a depth edge */
        memset(&broken, 0, sizeof broken);
        broken.radius = 1;
        broken.weight[0] = broken.weight[2] = 32768;
        broken.depth_aware = 1;
        memset(depth, 0, sizeof depth);
        depth[1] = 200;
        EXPECT_BLUR(ambs_blur_u8(&broken, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_ERR_BAD_PLAN);
        EXPECT_BLUR(ambs_blur_u8_reference(&broken, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_ERR_BAD_PLAN);
        EXPECT_BLUR(ambs_blur_u8_h_rows(&broken, src, W, H, 0, depth, 0, out, 0, 0, H), AMBS_ERR_BAD_PLAN);
        broken.depth_aware = 0; /* the plain blur has no division: allowed */
        CHECK_EQ_INT(ambs_blur_u8(&broken, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_OK);
    }
}

/* A caller's struct inside the very buffer a call writes (the hostile
   trial's crash and hang): each call reads its own copy, so the bytes are
   those of the struct kept elsewhere; sprites inside a target are refused. */
static void test_structs_in_outputs(void)
{
    enum { W = 64, H = 40 };
    /* allocated: memory whose type is what was last copied into it */
    struct { unsigned char *b; } out, want;
    static unsigned char depth[W * H], colour[W * H * 4], tmp[W * H], scratch[1 << 16];
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_blur_params bp = ambs_blur_default();
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_composite_params cp = ambs_composite_default();
    ambs_shade_desc d;
    int i;
    out.b = (unsigned char *)malloc(W * H * 4);
    want.b = (unsigned char *)malloc(W * H * 4);
    CHECK(out.b && want.b);
    if (!out.b || !want.b) return;
    layered_depth(depth, W, H, 8u);
    for (i = 0; i < W * H * 4; ++i) colour[i] = (unsigned char)hash2((unsigned)i, 6u);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
    /* the ambient plan inside the ambient's output */
    CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, W, H, 0, want.b, 0), AMBS_OK);
    memcpy(out.b, &plan, sizeof plan);
    CHECK_EQ_INT(ambs_ambient_u8((const ambs_ambient_plan *)(const void *)out.b, depth, W, H, 0, out.b, 0), AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H) == 0);
    memcpy(out.b, &plan, sizeof plan);
    CHECK_EQ_INT(ambs_ambient_u8_reference_rows((const ambs_ambient_plan *)(const void *)out.b, depth, W, H, 0, out.b, 0, 0, H),
                 AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H) == 0);
    /* the blur plan inside the blur's output, and inside its tmp */
    CHECK_EQ_INT(ambs_blur_u8(&blur, depth, W, H, 0, NULL, 0, tmp, 0, want.b, 0), AMBS_OK);
    memcpy(out.b, &blur, sizeof blur);
    CHECK_EQ_INT(ambs_blur_u8((const ambs_blur_plan *)(const void *)out.b, depth, W, H, 0, NULL, 0, tmp, 0, out.b, 0), AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H) == 0);
    /* the composite's params and the fused call's desc inside its output */
    CHECK_EQ_INT(ambs_composite(&cp, colour, W, H, 0, depth, 0, want.b, 0), AMBS_OK);
    memcpy(out.b, &cp, sizeof cp);
    CHECK_EQ_INT(ambs_composite((const ambs_composite_params *)(const void *)out.b, colour, W, H, 0, depth, 0, out.b, 0), AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H * 4) == 0);
    d = shade_desc(depth, colour, want.b, W, H, &plan, &blur, scratch, sizeof scratch);
    CHECK_EQ_INT(ambs_shade(&d), AMBS_OK);
    d.out = out.b;
    memcpy(out.b, &d, sizeof d);
    memcpy(out.b + 512, &plan, sizeof plan); /* and its plan after it */
    ((ambs_shade_desc *)(void *)out.b)->ambient = (const ambs_ambient_plan *)(const void *)(out.b + 512);
    CHECK_EQ_INT(ambs_shade((const ambs_shade_desc *)(const void *)out.b), AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H * 4) == 0);
    {   /* sprites inside the colour target they are drawn into */
        ambs_sprite *s = (ambs_sprite *)(void *)out.b;
        memset(s, 0, 2 * sizeof *s);
        s[0].rgba = s[1].rgba = colour;
        s[0].width = s[1].width = 8;
        s[0].height = s[1].height = 8;
        CHECK_EQ_INT(ambs_draw_sprites(out.b, 0, NULL, 0, W, H, s, 2), AMBS_ERR_OVERLAP);
    }
    free(out.b);
    free(want.b);
}

static void test_bad_composite_and_sprites(void)
{
    enum { W = 4, H = 2 };
    static unsigned char rgba[W * H * 4], amb[W * H], out[W * H * 4], depth[W * H];
    ambs_composite_params cp = ambs_composite_default();
    ambs_sprite s;
    memset(&s, 0, sizeof s);
    s.rgba = rgba;
    s.width = 2;
    s.height = 2;
#undef EXPECT_U8
#define EXPECT_U8(call, want)                                                      \
    do {                                                                           \
        memset(out, 0xAB, sizeof out);                                             \
        memset(depth, 0xAB, sizeof depth);                                         \
        CHECK_EQ_INT(call, want);                                                  \
        CHECK(untouched(out, sizeof out) && untouched(depth, sizeof depth));       \
    } while (0)
    cp.strength = 1.5f;
    EXPECT_U8(ambs_composite(&cp, rgba, W, H, 0, amb, 0, out, 0), AMBS_ERR_BAD_STRENGTH);
    cp.strength = NAN;
    EXPECT_U8(ambs_composite(&cp, rgba, W, H, 0, amb, 0, out, 0), AMBS_ERR_NOT_FINITE);
    cp.strength = 1.0f;
    EXPECT_U8(ambs_composite(NULL, rgba, W, H, 0, amb, 0, out, 0), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_composite(&cp, rgba, W, H, W * 4 - 1, amb, 0, out, 0), AMBS_ERR_BAD_STRIDE);
    EXPECT_U8(ambs_composite(&cp, rgba, W, H, 0, out + 3, 0, out, 0), AMBS_ERR_OVERLAP);
    EXPECT_U8(ambs_composite(&cp, out, W, H, 0, amb, 0, out + 4, 0), AMBS_ERR_OVERLAP);
    EXPECT_U8(ambs_draw_sprites(NULL, 0, NULL, 0, W, H, &s, 1), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, NULL, 1), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, &s, -1), AMBS_ERR_BAD_SPRITE);
    EXPECT_U8(ambs_draw_sprites(out, 0, out + 2, 0, W, H, &s, 1), AMBS_ERR_OVERLAP);
    EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, 0, H, &s, 1), AMBS_ERR_BAD_SIZE);
    {   /* a sprite whose pixels lie in a target it is drawn into */
        ambs_sprite inside = s;
        inside.rgba = out + 4 * W; /* the colour target's second row */
        EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, &inside, 1), AMBS_ERR_OVERLAP);
        inside.rgba = out + 4 * W * H - 1; /* its last byte only */
        inside.width = inside.height = 1;
        EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, &inside, 1), AMBS_ERR_OVERLAP);
        inside.rgba = depth; /* the depth target */
        EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, &inside, 1), AMBS_ERR_OVERLAP);
        inside.rgba = out + 4 * W * (H - 1); /* just past a target of H - 1 rows: fine */
        CHECK_EQ_INT(ambs_draw_sprites(out, 0, NULL, 0, W, H - 1, &inside, 1), AMBS_OK);
    }
    {
        ambs_sprite two[2];
        two[0] = s;
        two[1] = s;
        two[1].width = 0; /* a bad sprite after a good one: still nothing drawn */
        EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, two, 2), AMBS_ERR_BAD_SPRITE);
        two[1] = s;
        two[1].rgba = NULL;
        EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, two, 2), AMBS_ERR_BAD_SPRITE);
        two[1] = s;
        two[1].stride = 7;
        EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, two, 2), AMBS_ERR_BAD_SPRITE);
    }
}

int main(int argc, char **argv)
{
    const char *suite = test_args(argc, argv, "test_cpu");
    TEST(test_result_strings);
    TEST(test_offset_rounding_half_up);
    TEST(test_level_bounds_brute_force);
    TEST(test_ambient_u8_hand);
    TEST(test_ambient_u8_clamps_at_zero);
    TEST(test_ambient_u8_edge_clamp);
    TEST(test_ambient_u8_stride);
    TEST(test_ambient_f32_hand);
    TEST(test_ambient_f32_non_finite);
    TEST(test_ambient_f32_fast_matches_reference);
    TEST(test_seed_shader_preset);
    TEST(test_fast_matches_reference);
    TEST(test_sample_sets);
    TEST(test_tap_count_finishes);
    TEST(test_interleave_is_subsets);
    TEST(test_shimmer_is_zero);
    TEST(test_half_resolution);
    TEST(test_converged_reference);
    TEST(test_error_blur_levels);
    TEST(test_fast_path_adversarial);
    TEST(test_cpu_path);
    TEST(test_layer_spacing_matches_seed_scale);
    TEST(test_layer_spacing_hand);
    TEST(test_layer_spacing_double);
    TEST(test_layer_spacing_natural_depths);
    TEST(test_layer_spacing_float_division);
    TEST(test_layer_table_is_the_seed_look);
    TEST(test_layer_table_tiles);
    TEST(test_layer_table_between_layers);
    TEST(test_bad_layer_tables);
    TEST(test_depth_layers);
    TEST(test_scroll_shifts_ambient);
    TEST(test_row_splits_match_whole);
    TEST(test_blur_weights);
    TEST(test_blur_hand);
    TEST(test_blur_constant_and_identity);
    TEST(test_blur_depth_aware);
    TEST(test_blur_strides);
    TEST(test_blur_fast_matches_reference);
    TEST(test_blur_ties_round_up);
    TEST(test_blur_depth_aware_hard);
    TEST(test_levels_halo_free);
    TEST(test_composite_rounding_exhaustive);
    TEST(test_composite_strength_tint);
    TEST(test_composite_formula);
    TEST(test_draw_sprites);
    TEST(test_sprite_cells_and_flips);
    TEST(test_threshold_on_a_level);
    TEST(test_flat_and_thin_images);
    TEST(test_huge_and_tiny_params);
    TEST(test_determinism);
    TEST(test_shade_matches_passes);
    TEST(test_shade_errors);
    TEST(test_bad_ambient_params);
    TEST(test_bad_images);
    TEST(test_bad_blur);
    TEST(test_bad_composite_and_sprites);
    TEST(test_structs_in_outputs);
    return test_summary(suite);
}
