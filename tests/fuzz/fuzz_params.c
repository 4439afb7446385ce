/* fuzz_params.c - libFuzzer target: arbitrary bytes as every parameter of
   the library (ambient, blur, composite, image sizes and strides). Each
   call either rejects them with a code and writes nothing, or runs and
   keeps the model's invariants (the fast ambient paths, 8-bit and float,
   and the blur equal to their references, 255 on flat depth, blur output
   within the input's range, composite no brighter than its input,
   ambs_shade equal to the passes one by one). Images up to 80 wide so the
   64-lane kernels run.
   Builds without libFuzzer too (fuzz_main.c). */
#define AMBSHADOW_IMPLEMENTATION
#define AMBSHADOW_NO_GL
#include "../../ambshadow.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_reader.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);


enum { MAXW = 80, MAXH = 20, MAXSTRIDE = MAXW + 4 };

/* A size the buffers hold, or the raw value where the library must reject
   it anyway (zero, negative, above AMBSHADOW_MAX_DIMENSION). */
static int fit(int raw, int max)
{
    if (raw <= 0 || raw > AMBSHADOW_MAX_DIMENSION) return raw;
    return 1 + (raw - 1) % max;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static float samples[2 * AMBS_MAX_SAMPLES];
    static unsigned char depth[MAXSTRIDE * MAXH], out[MAXSTRIDE * MAXH + 64], tmp[MAXW * MAXH];
    static unsigned char rgba[MAXW * MAXH * 4], final_rgba[MAXW * MAXH * 4 + 64];
    reader r;
    ambs_ambient_params ap;
    ambs_ambient_plan plan;
    ambs_blur_params bp;
    ambs_blur_plan blur;
    ambs_composite_params cp;
    int w, h, stride, i, use_custom;
    size_t k;
    r.p = data;
    r.n = size;
    ap = ambs_ambient_default(); /* every field the input does not give */
    bp = ambs_blur_default();
    cp = ambs_composite_default(); /* replace: its blend was the stack's, and "over" may brighten */
    ap.sample_count = take_int(&r);
    use_custom = take_int(&r) & 1;
    for (i = 0; i < 2 * AMBS_MAX_SAMPLES; ++i) samples[i] = take_float(&r);
    ap.samples = use_custom ? samples : NULL;
    ap.spread_x = take_float(&r);
    ap.spread_y = take_float(&r);
    ap.offset_x = take_float(&r);
    ap.offset_y = take_float(&r);
    ap.threshold = take_float(&r);
    ap.cutoff = take_float(&r);
    bp.sigma = take_float(&r);
    bp.depth_aware = take_int(&r);
    bp.depth_tolerance = take_float(&r);
    cp.strength = take_float(&r);
    take(&r, cp.tint, 3);
    w = fit(take_int(&r), MAXW);
    h = fit(take_int(&r), MAXH);
    stride = take_int(&r);
    stride = stride < 0 ? stride : stride % (MAXSTRIDE + 1); /* 0 = packed; < w is rejected */
    take(&r, depth, sizeof depth);
    take(&r, rgba, sizeof rgba);
    ap.layer_spacing = take_int(&r); /* last, so older corpus entries keep 0 = 4 */
    ap.layer_count = take_int(&r);   /* after it, a layer table (0: none): bytes as they come */
    {
        static unsigned char table[AMBS_MAX_LAYERS + 1];
        take(&r, table, sizeof table);
        ap.layers = ap.layer_count ? table : NULL;
        if (ap.layer_count > 0) ap.layer_count = 1 + ap.layer_count % (AMBS_MAX_LAYERS + 1); /* now and then too many */
    }

    memset(&plan, 0xAB, sizeof plan);
    if (ambs_ambient_plan_init(&plan, &ap) != AMBS_OK) {
        for (k = 0; k < sizeof plan; ++k)
            if (((unsigned char *)&plan)[k] != 0xAB) abort(); /* wrote on failure */
        return 0;
    }
    if (plan.level_min < 1) abort(); /* threshold >= 0: a pixel never shadows itself */
    memset(out, 0xCD, sizeof out);
    if (ambs_ambient_u8(&plan, ambs_image_make(depth, w, h, stride), ambs_image_make(out, w, h, stride)) != AMBS_OK) {
        for (k = 0; k < sizeof out; ++k)
            if (out[k] != 0xCD) abort();
        return 0;
    }
    if (w < 1 || h < 1 || w > MAXW || h > MAXH || (stride && stride < w)) abort(); /* accepted a bad size */
    /* The fast path gives the reference's bytes. */
    {
        static unsigned char ref[MAXSTRIDE * MAXH + 64];
        memcpy(ref, out, sizeof ref);
        if (ambs_ambient_u8_reference_rows(&plan, ambs_image_make(depth, w, h, stride),
            ambs_image_make(ref, w, h, stride), 0, h) != AMBS_OK ||
            memcmp(ref, out, sizeof ref) != 0)
            abort();
    }
    /* The float fast path gives the float reference's values, bit for bit,
       on the same depths as floats (byte 0 and 255 as NaN and +Inf). */
    {
        static float fd[MAXW * MAXH], fa[MAXW * MAXH], fr[MAXW * MAXH];
        for (k = 0; k < (size_t)(w * h); ++k)
            fd[k] = depth[k] == 0 ? NAN : depth[k] == 255 ? INFINITY : (float)depth[k] / 254.0f;
        if (ambs_ambient_f32(&plan, ambs_image_make(fd, w, h, 0), ambs_image_make(fa, w, h, 0)) != AMBS_OK ||
            ambs_ambient_f32_reference_rows(&plan, ambs_image_make(fd, w, h, 0), ambs_image_make(fr, w, h, 0),
                0, h) != AMBS_OK ||
            memcmp(fa, fr, (size_t)(w * h) * sizeof(float)) != 0)
            abort();
    }
    /* Flat depth casts nothing. */
    {
        static unsigned char flat[MAXSTRIDE * MAXH];
        memset(flat, depth[0], sizeof flat);
        if (ambs_ambient_u8(&plan, ambs_image_make(flat, w, h, stride), ambs_image_make(out, w, h, stride)) != AMBS_OK) abort();
        for (i = 0; i < h; ++i)
            for (k = 0; k < (size_t)w; ++k)
                if (out[(size_t)i * (size_t)(stride ? stride : w) + k] != 255) abort();
    }
    if (ambs_blur_plan_init(&blur, &bp) == AMBS_OK && w <= MAXW && h * w <= MAXW * MAXH) {
        unsigned char lo = 255, hi = 0;
        if (ambs_ambient_u8(&plan, ambs_image_make(depth, w, h, 0), ambs_image_make(tmp, w, h, 0)) != AMBS_OK) abort();
        for (k = 0; k < (size_t)(w * h); ++k) {
            if (tmp[k] < lo) lo = tmp[k];
            if (tmp[k] > hi) hi = tmp[k];
        }
        if (ambs_blur_u8(&blur, ambs_image_make(tmp, w, h, 0), ambs_image_make(depth, w, h, 0),
            ambs_image_make(out + 64, w, h, 0), ambs_image_make(out, w, h, 0)) == AMBS_OK) {
            static unsigned char bref[MAXW * MAXH], btmp[MAXW * MAXH];
            for (k = 0; k < (size_t)(w * h); ++k)
                if (out[k] < lo || out[k] > hi) abort(); /* weights >= 0, sum 1 */
            if (ambs_blur_u8_reference(&blur, ambs_image_make(tmp, w, h, 0), ambs_image_make(depth, w, h, 0),
                ambs_image_make(btmp, w, h, 0), ambs_image_make(bref, w, h, 0)) != AMBS_OK ||
                memcmp(bref, out, (size_t)(w * h)) != 0)
                abort(); /* the fast blur gives the reference's bytes */
            if (ambs_composite(&cp, ambs_image_make(rgba, w, h, 0), ambs_image_make(bref, w, h, 0),
                ambs_image_make(final_rgba, w, h, 0)) == AMBS_OK) {
                static unsigned char shaded[MAXW * MAXH * 4], scratch[3 * (64 + 2 * AMBS_MAX_BLUR_RADIUS) * MAXW + 65536];
                ambs_shade_desc d;
                memset(&d, 0, sizeof d);
                d.depth = depth;
                d.colour = rgba;
                d.out = shaded;
                d.width = w;
                d.height = h;
                d.ambient = &plan;
                d.blur = &blur;
                d.composite = &cp;
                d.scratch = scratch;
                d.scratch_size = sizeof scratch;
                d.band_rows = 1 + (int)(depth[1] % 64);
                if (ambs_shade(&d) != AMBS_OK || memcmp(shaded, final_rgba, (size_t)(w * h * 4)) != 0)
                    abort(); /* the fused call: the passes' bytes */
            }
        }
        if (ambs_composite(&cp, ambs_image_make(rgba, w, h, 0), ambs_image_make(tmp, w, h, 0),
            ambs_image_make(final_rgba, w, h, 0)) == AMBS_OK)
            for (k = 0; k < (size_t)(w * h * 4); ++k)
                if (final_rgba[k] > rgba[k]) abort(); /* shade only darkens (tint <= 255) */
    }
    return 0;
}
