/* fuzz_plans.c - libFuzzer target: caller-edited plans. Plans are public
   structs, so a caller may hand any bytes to every call that takes one.
   Each input starts from a plan that ambs_ambient_plan_init and
   ambs_blur_plan_init made, then overwrites the fields its mask picks with
   raw bytes (optionally re-deriving the ambient plan's derived fields, or
   giving the blur arbitrary non-negative weights summing to 65536, centre 0
   included), and holds every call to the rules of the manual's section 7:
   a plan is refused with a code and nothing written, or every path gives
   the reference's bytes (8-bit and float ambient, both blur passes, the
   fused ambs_shade against the reference passes); never a signal.
   Builds without libFuzzer too (fuzz_main.c). */
#define AMBSHADOW_IMPLEMENTATION
#define AMBSHADOW_NO_GL
#include "../../ambshadow.h"

#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "fuzz_reader.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);


enum { W = 80, H = 20 };

/* Every field of the ambient plan, as (offset, size): one mask bit each. */
#define AMB_FIELD(f) {offsetof(ambs_ambient_plan, f), sizeof(((ambs_ambient_plan *)0)->f)}
static const struct { size_t at, n; } amb_fields[] = {
    AMB_FIELD(count), AMB_FIELD(dx), AMB_FIELD(dy), AMB_FIELD(interleave), AMB_FIELD(pattern_x),
    AMB_FIELD(pattern_y), AMB_FIELD(half_resolution), AMB_FIELD(level_min), AMB_FIELD(level_max),
    AMB_FIELD(cutoff_q), AMB_FIELD(layer_spacing), AMB_FIELD(threshold), AMB_FIELD(cutoff),
    AMB_FIELD(depth_scale), AMB_FIELD(tap_weight), AMB_FIELD(layer_count), AMB_FIELD(layers),
    AMB_FIELD(level_of)};
#define BLUR_FIELD(f) {offsetof(ambs_blur_plan, f), sizeof(((ambs_blur_plan *)0)->f)}
static const struct { size_t at, n; } blur_fields[] = {
    BLUR_FIELD(radius), BLUR_FIELD(weight), BLUR_FIELD(depth_aware), BLUR_FIELD(tolerance_levels)};

static int untouched(const unsigned char *p, size_t n, unsigned char fill)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (p[i] != fill) return 0;
    return 1;
}

/* The ambient plan: made by plan_init from a few input bytes, then edited. */
static void edited_ambient(reader *r, ambs_ambient_plan *plan)
{
    ambs_ambient_params ap = ambs_ambient_default();
    uint32_t pick = take_u32(r), mask = take_u32(r);
    size_t i;
    ap.layer_spacing = (int)(pick & 255);
    ap.interleave = (int)(pick >> 8) & 1;
    if (ap.interleave) ap.sample_count = 4;
    ap.threshold = (float)((pick >> 9) & 63) / 256.0f;
    ap.cutoff = ap.threshold + (float)(1 + ((pick >> 15) & 63)) / 256.0f;
    if (pick >> 21 & 1) { /* a layer table: sorted distinct bytes of the input */
        static unsigned char table[AMBS_MAX_LAYERS];
        unsigned char raw[AMBS_MAX_LAYERS];
        int seen[256] = {0}, n = 0, v;
        take(r, raw, sizeof raw);
        for (v = 0; v < (int)sizeof raw && v < 1 + (int)(pick >> 22 & 63); ++v) seen[raw[v]] = 1;
        for (v = 0; v < 256; ++v)
            if (seen[v]) table[n++] = (unsigned char)v;
        ap.layers = table;
        ap.layer_count = n;
        ap.layer_spacing = 0;
    }
    if (ambs_ambient_plan_init(plan, &ap) != AMBS_OK) abort(); /* every pick is in range */
    for (i = 0; i < sizeof amb_fields / sizeof amb_fields[0]; ++i)
        if (mask >> i & 1) take(r, (unsigned char *)plan + amb_fields[i].at, amb_fields[i].n);
    if (mask >> 31 & 1) { /* a consistent edit: the derived fields of the edited inputs */
        ambs_ambient_plan derived;
        ap.threshold = plan->threshold;
        ap.cutoff = plan->cutoff;
        ap.layer_spacing = plan->layer_spacing;
        ap.sample_count = plan->count;
        ap.interleave = 0;
        ap.samples = NULL;
        ap.layers = plan->layer_count ? plan->layers : NULL;
        ap.layer_count = plan->layer_count;
        if (plan->count >= 1 && plan->count <= AMBS_SEED_SAMPLE_COUNT &&
            ambs_ambient_plan_init(&derived, &ap) == AMBS_OK) {
            plan->level_min = derived.level_min;
            plan->level_max = derived.level_max;
            plan->cutoff_q = derived.cutoff_q;
            plan->depth_scale = derived.depth_scale;
            plan->tap_weight = derived.tap_weight;
        }
    }
}

/* The blur plan, likewise; or any non-negative weights summing to 65536. */
static void edited_blur(reader *r, ambs_blur_plan *blur)
{
    ambs_blur_params bp = ambs_blur_default();
    uint32_t pick = take_u32(r), mask = take_u32(r);
    size_t i;
    bp.sigma = (float)(pick & 255) / 32.0f;
    bp.depth_aware = (int)(pick >> 8) & 1;
    bp.shape = (pick >> 9 & 1) ? AMBS_BLUR_BOX : AMBS_BLUR_GAUSSIAN;
    ambs_blur_plan_init(blur, &bp);
    for (i = 0; i < sizeof blur_fields / sizeof blur_fields[0]; ++i)
        if (mask >> i & 1) take(r, (unsigned char *)blur + blur_fields[i].at, blur_fields[i].n);
    if (mask >> 31 & 1) {
        unsigned char raw[2 * AMBS_MAX_BLUR_RADIUS + 1];
        int k, radius = (int)((pick >> 10) % 9), total = 0, sum = 0;
        take(r, raw, sizeof raw);
        for (k = 0; k <= 2 * radius; ++k) total += raw[k];
        if (total == 0) raw[radius] = 1, total = 1;
        memset(blur->weight, 0, sizeof blur->weight);
        blur->radius = radius;
        for (k = 0; k <= 2 * radius; ++k) sum += blur->weight[k] = (int)((long)raw[k] * 65536 / total);
        for (k = 0; sum < 65536; k = (k + 1) % (2 * radius + 1)) /* the remainder, wherever a weight is */
            if (raw[k]) ++blur->weight[k], ++sum;
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static unsigned char depth[W * H], raw[W * H], ref[W * H], tmp[W * H], out[W * H], bref[W * H];
    static unsigned char rgba[W * H * 4], shaded[W * H * 4], want[W * H * 4];
    static unsigned char scratch[3 * (64 + 2 * AMBS_MAX_BLUR_RADIUS) * W + 65536]; /* and the ambient's state */
    static float fd[W * H], fa[W * H], fr[W * H];
    reader r;
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_composite_params cp = ambs_composite_default();
    int amb_ok, blur_ok, w, h;
    size_t k, n;
    r.p = data;
    r.n = size;
    edited_ambient(&r, &plan);
    edited_blur(&r, &blur);
    w = 1 + (int)(take_u32(&r) % W);
    h = 1 + (int)(take_u32(&r) % H);
    n = (size_t)w * (size_t)h;
    take(&r, depth, n);
    take(&r, rgba, 4 * n);

    memset(raw, 0xCD, sizeof raw);
    amb_ok = ambs_ambient_u8(&plan, ambs_image_make(depth, w, h, 0), ambs_image_make(raw, w, h, 0)) == AMBS_OK;
    if (!amb_ok) {
        if (!untouched(raw, sizeof raw, 0xCD)) abort(); /* wrote on failure */
        if (ambs_ambient_u8_reference_rows(&plan, ambs_image_make(depth, w, h, 0),
            ambs_image_make(ref, w, h, 0), 0, h) == AMBS_OK) abort();
        for (k = 0; k < n; ++k) fd[k] = (float)depth[k] / 255.0f;
        if (ambs_ambient_f32(&plan, ambs_image_make(fd, w, h, 0), ambs_image_make(fa, w, h, 0)) == AMBS_OK) abort(); /* one rule for every path */
    } else {
        if (ambs_ambient_u8_reference_rows(&plan, ambs_image_make(depth, w, h, 0),
            ambs_image_make(ref, w, h, 0), 0, h) != AMBS_OK ||
            memcmp(ref, raw, n) != 0)
            abort(); /* the fast path gives the reference's bytes */
        for (k = 0; k < n; ++k) fd[k] = (float)depth[k] / 255.0f;
        if (ambs_ambient_f32(&plan, ambs_image_make(fd, w, h, 0), ambs_image_make(fa, w, h, 0)) != AMBS_OK ||
            ambs_ambient_f32_reference_rows(&plan, ambs_image_make(fd, w, h, 0), ambs_image_make(fr, w, h, 0),
                0, h) != AMBS_OK ||
            memcmp(fa, fr, n * sizeof(float)) != 0)
            abort();
    }
    if (!amb_ok) memcpy(raw, depth, n); /* something to blur all the same */

    memset(out, 0xCD, sizeof out);
    blur_ok = ambs_blur_u8(&blur, ambs_image_make(raw, w, h, 0), ambs_image_make(depth, w, h, 0),
        ambs_image_make(tmp, w, h, 0), ambs_image_make(out, w, h, 0)) == AMBS_OK;
    if (!blur_ok) {
        if (!untouched(out, sizeof out, 0xCD)) abort();
        if (ambs_blur_u8_reference(&blur, ambs_image_make(raw, w, h, 0), ambs_image_make(depth, w, h, 0),
            ambs_image_make(tmp, w, h, 0), ambs_image_make(bref, w, h, 0)) == AMBS_OK) abort();
        return 0;
    }
    if (ambs_blur_u8_reference(&blur, ambs_image_make(raw, w, h, 0), ambs_image_make(depth, w, h, 0),
        ambs_image_make(tmp, w, h, 0), ambs_image_make(bref, w, h, 0)) != AMBS_OK ||
        memcmp(bref, out, n) != 0)
        abort(); /* the fast blur gives the reference's bytes */
    if (!amb_ok) return 0;

    /* the fused call: the reference passes' bytes, or the half-resolution refusal */
    if (ambs_composite(&cp, ambs_image_make(rgba, w, h, 0), ambs_image_make(bref, w, h, 0),
        ambs_image_make(want, w, h, 0)) != AMBS_OK) abort();
    {
        ambs_shade_desc d;
        ambs_result res;
        memset(&d, 0, sizeof d);
        d.depth = depth;
        d.colour = rgba;
        d.out = shaded;
        d.width = w;
        d.height = h;
        d.ambient = &plan;
        d.blur = &blur;
        d.scratch = scratch;
        d.scratch_size = sizeof scratch;
        d.band_rows = 1 + (int)(depth[0] % 64);
        res = ambs_shade(&d);
        if (plan.half_resolution ? res != AMBS_ERR_HALF_RESOLUTION
                                 : res != AMBS_OK || memcmp(shaded, want, 4 * n) != 0)
            abort();
    }
    return 0;
}
