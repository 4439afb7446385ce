/* ambshadow.h - v0.1 - 2D ambient shadows for layered 2D scenes - MIT licence, see end of file

   Layers and sprites that stand in front of others cast soft, slightly
   dropped shadows onto what lies behind them: the 2D cousin of screen-space
   ambient occlusion, after JC's "2D Ambient Shadows" (TriangularPixels, 2008).

   ======================================================================
   1. COMPILING & LINKING
   ======================================================================
   In exactly one C or C++ file:

       #define AMBSHADOW_IMPLEMENTATION
       #include "ambshadow.h"

   Everywhere else just #include "ambshadow.h". C99 or C++11 or later.
   The implementation uses <math.h> (floor, ceil, exp): link with -lm.
   Do not build it with -ffast-math: the float path's NaN rules need IEEE
   comparisons.

   ======================================================================
   2. THE PIPELINE
   ======================================================================
     a. colour + depth pass  ambs_draw_sprites: RGBA8 sprites, back to front,
                             "over" blended into an RGBA8 colour image and,
                             alpha-tested, into an 8-bit depth image.
     b. ambient pass         ambs_ambient_u8 (8-bit depth, exact integers) or
                             ambs_ambient_f32 (float depth, the seed's float
                             expressions) -> the raw ambient map.
     c. blur                 ambs_blur_u8: separable Gaussian, optionally
                             depth-aware (no bleeding across layer edges).
     d. composite            ambs_composite: colour x blurred ambient.

   ======================================================================
   3. USAGE (the whole CPU pipeline)
   ======================================================================
       ambs_ambient_params ap = ambs_ambient_default();  // seed values
       ambs_ambient_plan   plan;
       ambs_blur_params    bp = ambs_blur_default();     // sigma 2 px
       ambs_blur_plan      blur;
       ambs_composite_params cp = ambs_composite_default();
       ambs_result r;

       if ((r = ambs_ambient_plan_init(&plan, &ap)) != AMBS_OK ||
           (r = ambs_blur_plan_init(&blur, &bp)) != AMBS_OK) {
           fprintf(stderr, "ambshadow: %s\n", ambs_result_string(r));
           return 1;
       }
       // every frame; each buffer is W*H (colour W*H*4), caller-owned:
       memset(depth, 0, W * H);                         // background = 0
       ambs_draw_sprites(colour, 0, depth, 0, W, H, sprites, nsprites);
       ambs_ambient_u8(&plan, depth, W, H, 0, raw, 0);
       ambs_blur_u8(&blur, raw, W, H, 0, depth, 0, tmp, 0, blurred, 0);
       ambs_composite(&cp, colour, W, H, 0, blurred, 0, final_rgba, 0);

   Each call returns AMBS_OK or an error code (section 7). A stride of 0
   means "tightly packed". Nothing allocates; plans are plain structs.

   ======================================================================
   4. CONFIGURATION MACROS (define before the #include)
   ======================================================================
     AMBSHADOW_IMPLEMENTATION  emit the implementation in this file
     AMBSHADOW_STATIC          make every function static to this file
     AMBSHADOW_DEF             storage class of the API (default extern)
     AMBSHADOW_ASSERT(x)       internal invariant checks (default assert.h)
     AMBSHADOW_MALLOC(sz) / AMBSHADOW_FREE(p)
                               define both or neither (only the GL context
                               allocates; the CPU calls never do)
     AMBSHADOW_MAX_DIMENSION   largest accepted width or height (1 << 15)

   ======================================================================
   5. CONVENTIONS
   ======================================================================
   - Images are W x H with a row stride in BYTES; memory row 0 is the TOP of
     the screen. Depth and ambient maps are 1 byte per pixel (or 1 float for
     float depth), colour is RGBA8, straight (not premultiplied) alpha.
   - Every geometric parameter is in pixels of the depth map, +x right,
     +y DOWN. Depth 255 (1.0) is nearest the viewer, 0 the background.
   - Sampling is nearest with clamp to edge at INTEGER offsets, computed once
     by ambs_ambient_plan_init:  o_i = floor(offset + s_i * spread + 0.5)
     per axis (round half up), evaluated in double from the float inputs.
     That is exactly where a GL nearest-filtered lookup at a texel centre
     lands, and it makes the result translation-equivariant: scrolling the
     depth map by whole pixels scrolls the ambient map (away from borders).
   - The seed's 16 Poisson points (ambs_seed_samples()) are stored in this +y
     down convention: the seed's y negated.
   - ambs_ambient_seed_shader(W, H) converts the seed shader's UV geometry
     (spread 0.007, offset (0.001, 0.003), GL +y up, anisotropic on a
     non-square screen) into these pixel units for a W x H screen.

   ======================================================================
   6. EXACTNESS
   ======================================================================
   8-bit ambient (ambs_ambient_u8). With b the pixel's depth level and d_i
   the level at sample i, L = d_i - b (an integer in -255..255):
       L contributes  iff  threshold*255 < L < cutoff*255
   decided exactly once per plan (level_min = floor(threshold*255) + 1,
   level_max = ceil(cutoff*255) - 1, computed exactly in double), and it
   contributes (cutoff*255 - L) levels in 1/256-level fixed point:
       cutoff_q = floor(cutoff * 255 * 256 + 0.5)
       sum      = SUM over contributing i of (cutoff_q - 256 * L)
       ambient  = (max(0, 255*256 - sum) + 128) >> 8        (0..255)
   All sums are exact 32-bit integers (at most 64 samples).

   Float ambient (ambs_ambient_f32) runs the seed's expressions in single
   precision, in sample order:  a = 1; diff = d_i - b;
   if (diff < cutoff && diff > threshold) a -= cutoff - diff;  then clamp
   to [0, 1]. Any comparison with NaN is false, so a NaN or infinite depth
   casts and receives nothing; the output is never NaN.

   Blur (ambs_blur_u8). Weights w_k = exp(-k^2 / (2 sigma^2)), k = -R..R,
   R = ceil(3 sigma), quantised to q_k = floor(w_k / SUM w * 65536 + 0.5);
   the centre weight takes the rounding remainder so the q_k sum to exactly
   65536. Horizontal pass then vertical pass, each with clamp to edge and
   an 8-bit result (the same bytes a GPU ping-pong through R8 gives):
       out = (SUM q_k * v_k + 32768) >> 16
   Depth-aware: a tap counts only if |depth_tap - depth_centre| <= tol,
   tol = floor(depth_tolerance * 255); with Q = SUM of the counted q_k:
       out = (2 * SUM q_k * v_k + Q) / (2 * Q)     (round half up)
   With every tap counted that equals the plain blur.

   Composite (ambs_composite), per pixel with a = blurred ambient:
       div255(x) = (x + 127) / 255      (exact round-to-nearest, x <= 65025)
       s  = floor(strength * 255 + 0.5)
       ae = 255 - div255((255 - a) * s)          shade scaled by strength
       f  = ae + div255((255 - ae) * tint_c)     shadow colour tint_c
       out_c = div255(c * f),  out_alpha = alpha
   With strength 1 and tint black: out_c = round(c * a / 255).

   Colour pass: out_c = div255(src_c * A + dst_c * (255 - A)),
   out_alpha = A + div255(dst_alpha * (255 - A)), A = sprite alpha; the depth
   byte is written where A >= 128 (alpha rounded to 0 or 1).

   Row ranges: every per-frame call has a _rows form computing rows y0..y1-1
   only; the bytes do not depend on how a frame is split. The blur is two
   phases: run ambs_blur_u8_h_rows over all rows (split as you like), then
   ambs_blur_u8_v_rows.

   On 32-bit x86 with x87 maths (FLT_EVAL_METHOD 2) the float path may
   round differently; the 8-bit paths are exact everywhere.

   ======================================================================
   7. ERRORS
   ======================================================================
   Every call validates all of its input first and returns an ambs_result;
   on any error it writes nothing. ambs_result_string(r) gives a readable
   sentence. Rejected: NULL pointers, width/height <= 0 or above
   AMBSHADOW_MAX_DIMENSION, stride < 0 or smaller than a row, a float
   stride or pointer not aligned to float, extents that overflow size_t,
   bad row ranges, an output overlapping an input it must not, NaN or
   infinite parameters, 0 <= threshold < cutoff <= 1 violated, sample
   count outside 1..AMBS_MAX_SAMPLES (1..16 with the seed table), sample
   points outside [-1, 1], spread < 0, |offset| or spread above
   AMBS_MAX_SHIFT pixels, sigma outside 0..AMBS_MAX_BLUR_RADIUS/3,
   strength or depth_tolerance outside [0, 1], bad sprites.

   ======================================================================
   8. REVISIONS
   ======================================================================
     0.1 (2026-12-12)  CPU reference pipeline.

   LICENSE: MIT, see end of file.
*/
#ifndef AMBSHADOW_H
#define AMBSHADOW_H

#include <stddef.h>

#ifndef AMBSHADOW_DEF
#ifdef AMBSHADOW_STATIC
#if defined(__GNUC__) || defined(__clang__)
#define AMBSHADOW_DEF static __attribute__((unused))
#else
#define AMBSHADOW_DEF static
#endif
#else
#define AMBSHADOW_DEF extern
#endif
#endif

#ifndef AMBSHADOW_MAX_DIMENSION
#define AMBSHADOW_MAX_DIMENSION (1 << 15)
#endif

#define AMBS_MAX_SAMPLES 64
#define AMBS_SEED_SAMPLE_COUNT 16
#define AMBS_MAX_BLUR_RADIUS 64
#define AMBS_MAX_SHIFT 65536.0f

#ifdef __cplusplus
extern "C" {
#endif

typedef enum ambs_result {
    AMBS_OK = 0,
    AMBS_ERR_NULL_POINTER,
    AMBS_ERR_BAD_SIZE,
    AMBS_ERR_BAD_STRIDE,
    AMBS_ERR_TOO_LARGE,
    AMBS_ERR_MISALIGNED,
    AMBS_ERR_BAD_ROWS,
    AMBS_ERR_OVERLAP,
    AMBS_ERR_NOT_FINITE,
    AMBS_ERR_BAD_SAMPLE_COUNT,
    AMBS_ERR_BAD_SAMPLES,
    AMBS_ERR_BAD_SPREAD,
    AMBS_ERR_BAD_OFFSET,
    AMBS_ERR_BAD_THRESHOLD,
    AMBS_ERR_BAD_CUTOFF,
    AMBS_ERR_BAD_SIGMA,
    AMBS_ERR_BAD_TOLERANCE,
    AMBS_ERR_BAD_STRENGTH,
    AMBS_ERR_BAD_SPRITE,
    AMBS_RESULT_COUNT
} ambs_result;

/* A readable sentence for a result code (never NULL). */
AMBSHADOW_DEF const char *ambs_result_string(ambs_result r);

/* The seed shader's 16 Poisson disc points: 2 * AMBS_SEED_SAMPLE_COUNT
   floats, (x, y) pairs, +y down (the seed's y negated). */
AMBSHADOW_DEF const float *ambs_seed_samples(void);

/* ---- ambient pass ---------------------------------------------------- */
typedef struct ambs_ambient_params {
    int          sample_count; /* 1..AMBS_MAX_SAMPLES                     */
    const float *samples;      /* sample_count (x, y) pairs in [-1, 1],
                                  +y down; NULL = the seed table        */
    float spread_x, spread_y;  /* disc radius in pixels, >= 0             */
    float offset_x, offset_y;  /* drop offset in pixels, +y down          */
    float threshold;           /* depth units: a caster must be nearer by
                                  more than this ...                      */
    float cutoff;              /* ... and by less than this               */
} ambs_ambient_params;

/* The seed's values at the seed's own 800x600 screen: 16 seed samples,
   spread (5.6, 4.2) px, offset (0.8, -1.8) px, threshold 0.01, cutoff 0.08. */
AMBSHADOW_DEF ambs_ambient_params ambs_ambient_default(void);
/* The seed shader's exact UV geometry converted for a width x height screen:
   spread (0.007 W, 0.007 H), offset (0.001 W, -0.003 H). */
AMBSHADOW_DEF ambs_ambient_params ambs_ambient_seed_shader(int width, int height);

/* Everything the per-frame ambient calls need, decided once. */
typedef struct ambs_ambient_plan {
    int   count;
    int   dx[AMBS_MAX_SAMPLES], dy[AMBS_MAX_SAMPLES]; /* integer offsets  */
    int   level_min, level_max; /* 8-bit: L contributes iff in this range */
    int   cutoff_q;             /* cutoff * 255 in 1/256 levels           */
    float threshold, cutoff;    /* float path                             */
} ambs_ambient_plan;

AMBSHADOW_DEF ambs_result ambs_ambient_plan_init(ambs_ambient_plan *plan,
                                                 const ambs_ambient_params *params);

/* Raw ambient from 8-bit depth. out must not overlap depth. */
AMBSHADOW_DEF ambs_result ambs_ambient_u8(const ambs_ambient_plan *plan,
    const unsigned char *depth, int width, int height, int depth_stride,
    unsigned char *out, int out_stride);
AMBSHADOW_DEF ambs_result ambs_ambient_u8_rows(const ambs_ambient_plan *plan,
    const unsigned char *depth, int width, int height, int depth_stride,
    unsigned char *out, int out_stride, int y0, int y1);

/* Raw ambient in [0, 1] from float depth (strides in bytes, multiples of 4). */
AMBSHADOW_DEF ambs_result ambs_ambient_f32(const ambs_ambient_plan *plan,
    const float *depth, int width, int height, int depth_stride,
    float *out, int out_stride);
AMBSHADOW_DEF ambs_result ambs_ambient_f32_rows(const ambs_ambient_plan *plan,
    const float *depth, int width, int height, int depth_stride,
    float *out, int out_stride, int y0, int y1);

/* ---- blur -------------------------------------------------------------- */
typedef struct ambs_blur_params {
    float sigma;           /* Gaussian sigma in pixels; 0 = copy            */
    int   depth_aware;     /* nonzero: taps across a depth edge are dropped */
    float depth_tolerance; /* depth units: same surface iff |diff| <= this  */
} ambs_blur_params;

/* sigma 2 px, plain blur, depth_tolerance 0.01 (the default threshold:
   pixels that cannot shadow each other count as one surface). */
AMBSHADOW_DEF ambs_blur_params ambs_blur_default(void);

typedef struct ambs_blur_plan {
    int radius;                              /* R = ceil(3 sigma)           */
    int weight[2 * AMBS_MAX_BLUR_RADIUS + 1];/* q_{-R..R}, sum 65536        */
    int depth_aware;
    int tolerance_levels;
} ambs_blur_plan;

AMBSHADOW_DEF ambs_result ambs_blur_plan_init(ambs_blur_plan *plan,
                                              const ambs_blur_params *params);

/* Both passes. depth is read only for a depth-aware plan (else may be NULL);
   tmp holds the horizontal pass (W x H bytes); dst may not overlap src or
   tmp, tmp may not overlap src. */
AMBSHADOW_DEF ambs_result ambs_blur_u8(const ambs_blur_plan *plan,
    const unsigned char *src, int width, int height, int src_stride,
    const unsigned char *depth, int depth_stride,
    unsigned char *tmp, int tmp_stride,
    unsigned char *dst, int dst_stride);
/* One pass over rows y0..y1-1: _h reads rows y0..y1-1 of src, _v reads src
   rows y0-R..y1-1+R (clamped), so run _h over the whole image first. */
AMBSHADOW_DEF ambs_result ambs_blur_u8_h_rows(const ambs_blur_plan *plan,
    const unsigned char *src, int width, int height, int src_stride,
    const unsigned char *depth, int depth_stride,
    unsigned char *dst, int dst_stride, int y0, int y1);
AMBSHADOW_DEF ambs_result ambs_blur_u8_v_rows(const ambs_blur_plan *plan,
    const unsigned char *src, int width, int height, int src_stride,
    const unsigned char *depth, int depth_stride,
    unsigned char *dst, int dst_stride, int y0, int y1);

/* ---- composite --------------------------------------------------------- */
typedef struct ambs_composite_params {
    float         strength; /* 0 = no shadow .. 1 = full ambient         */
    unsigned char tint[3];  /* colour of full shadow; black by default    */
} ambs_composite_params;

AMBSHADOW_DEF ambs_composite_params ambs_composite_default(void);

/* out = colour x ambient (RGBA8; out may be the colour buffer itself). */
AMBSHADOW_DEF ambs_result ambs_composite(const ambs_composite_params *params,
    const unsigned char *rgba, int width, int height, int rgba_stride,
    const unsigned char *ambient, int ambient_stride,
    unsigned char *out, int out_stride);
AMBSHADOW_DEF ambs_result ambs_composite_rows(const ambs_composite_params *params,
    const unsigned char *rgba, int width, int height, int rgba_stride,
    const unsigned char *ambient, int ambient_stride,
    unsigned char *out, int out_stride, int y0, int y1);

/* ---- colour + depth pass ----------------------------------------------- */
typedef struct ambs_sprite {
    const unsigned char *rgba; /* straight-alpha RGBA8 pixels             */
    int width, height, stride; /* stride in bytes, 0 = width * 4          */
    int x, y;                  /* top-left on screen, may be off screen   */
    unsigned char depth;       /* layer depth level, 255 = nearest        */
} ambs_sprite;

/* Draws sprites[0..count-1] in order (back to front). colour (RGBA8) or
   depth (8-bit) may be NULL to skip that target; the caller clears them. */
AMBSHADOW_DEF ambs_result ambs_draw_sprites(
    unsigned char *colour, int colour_stride,
    unsigned char *depth, int depth_stride,
    int width, int height, const ambs_sprite *sprites, int count);

#ifdef __cplusplus
}
#endif
#endif /* AMBSHADOW_H */

/* ======================================================================== */
#ifdef AMBSHADOW_IMPLEMENTATION
#ifndef AMBSHADOW_IMPLEMENTATION_DONE
#define AMBSHADOW_IMPLEMENTATION_DONE

#include <math.h>
#include <stdint.h>
#include <string.h>

#if defined(AMBSHADOW_MALLOC) != defined(AMBSHADOW_FREE)
#error "ambshadow.h: define both AMBSHADOW_MALLOC and AMBSHADOW_FREE, or neither"
#endif
#ifndef AMBSHADOW_MALLOC
#include <stdlib.h>
#define AMBSHADOW_MALLOC(sz) malloc(sz)
#define AMBSHADOW_FREE(p) free(p)
#endif
#ifndef AMBSHADOW_ASSERT
#include <assert.h>
#define AMBSHADOW_ASSERT(x) assert(x)
#endif

#ifdef __cplusplus
extern "C" {
#endif

static const float ambs__seed_samples[2 * AMBS_SEED_SAMPLE_COUNT] = {
     0.007937789f, -0.73124397f,   -0.10177308f,  0.6509396f,
    -0.9906806f,    0.63400936f,   -0.5583586f,   0.3614012f,
     0.7163085f,   -0.22836149f,   -0.65210974f, -0.37117887f,
    -0.12714535f,  -0.112056136f,   0.48898065f,  0.66669613f,
    -0.9744036f,   -0.9155904f,     0.9274436f,   0.9896486f,
     0.9782181f,   -0.90990245f,    0.96427417f,  0.25506377f,
    -0.5021933f,    0.9712455f,     0.3091557f,   0.17652994f,
     0.4665941f,   -0.96454906f,   -0.461774f,   -0.9360856f,
};

AMBSHADOW_DEF const float *ambs_seed_samples(void) { return ambs__seed_samples; }

AMBSHADOW_DEF const char *ambs_result_string(ambs_result r)
{
    switch (r) {
    case AMBS_OK:                   return "success";
    case AMBS_ERR_NULL_POINTER:     return "a required pointer is NULL";
    case AMBS_ERR_BAD_SIZE:         return "width or height is not in 1..AMBSHADOW_MAX_DIMENSION";
    case AMBS_ERR_BAD_STRIDE:       return "a stride is negative, shorter than a row, or not a multiple of the pixel size";
    case AMBS_ERR_TOO_LARGE:        return "the image extent overflows the address space";
    case AMBS_ERR_MISALIGNED:       return "a float buffer is not aligned to float";
    case AMBS_ERR_BAD_ROWS:         return "the row range is not 0 <= y0 <= y1 <= height";
    case AMBS_ERR_OVERLAP:          return "an output buffer overlaps an input it must not";
    case AMBS_ERR_NOT_FINITE:       return "a parameter is NaN or infinite";
    case AMBS_ERR_BAD_SAMPLE_COUNT: return "sample_count is not in 1..AMBS_MAX_SAMPLES (1..16 with the seed table)";
    case AMBS_ERR_BAD_SAMPLES:      return "a sample point lies outside [-1, 1]";
    case AMBS_ERR_BAD_SPREAD:       return "spread is negative or above AMBS_MAX_SHIFT pixels";
    case AMBS_ERR_BAD_OFFSET:       return "offset is above AMBS_MAX_SHIFT pixels";
    case AMBS_ERR_BAD_THRESHOLD:    return "threshold is not in [0, 1)";
    case AMBS_ERR_BAD_CUTOFF:       return "cutoff is not in (threshold, 1]";
    case AMBS_ERR_BAD_SIGMA:        return "blur sigma is not in 0..AMBS_MAX_BLUR_RADIUS/3 pixels";
    case AMBS_ERR_BAD_TOLERANCE:    return "depth_tolerance is not in [0, 1]";
    case AMBS_ERR_BAD_STRENGTH:     return "strength is not in [0, 1]";
    case AMBS_ERR_BAD_SPRITE:       return "a sprite has no pixels, a bad size or a bad stride";
    case AMBS_RESULT_COUNT:         break;
    }
    return "unknown ambshadow result code";
}

/* ---- validation -------------------------------------------------------- */

static int ambs__finite(float v) { return v == v && v - v == 0.0f; }

/* Checks one image and returns its stride in bytes (0 = packed) through
   *stride_out. elem is the size a pointer and stride must be aligned to. */
static ambs_result ambs__check_image(const void *p, int width, int height,
                                     int stride, int pixel_bytes, int elem,
                                     size_t *stride_out)
{
    size_t row, extent;
    if (!p) return AMBS_ERR_NULL_POINTER;
    if (width <= 0 || height <= 0 || width > AMBSHADOW_MAX_DIMENSION ||
        height > AMBSHADOW_MAX_DIMENSION)
        return AMBS_ERR_BAD_SIZE;
    row = (size_t)width * (size_t)pixel_bytes;
    if (stride < 0) return AMBS_ERR_BAD_STRIDE;
    if (stride == 0) stride_out[0] = row;
    else stride_out[0] = (size_t)stride;
    if (stride_out[0] < row || stride_out[0] % (size_t)elem != 0)
        return AMBS_ERR_BAD_STRIDE;
    if ((uintptr_t)p % (uintptr_t)elem != 0) return AMBS_ERR_MISALIGNED;
    if (stride_out[0] > (SIZE_MAX - row) / (size_t)height) return AMBS_ERR_TOO_LARGE;
    extent = stride_out[0] * (size_t)(height - 1) + row;
    if ((uintptr_t)p > UINTPTR_MAX - extent) return AMBS_ERR_TOO_LARGE;
    return AMBS_OK;
}

/* Whether two validated images' byte ranges [first, last) intersect; a_px
   and b_px are their bytes per pixel. */
static int ambs__overlap(const void *a, size_t a_stride, int a_px, const void *b,
                         size_t b_stride, int b_px, int width, int height)
{
    uintptr_t rows = (uintptr_t)(height - 1), w = (uintptr_t)width;
    uintptr_t a0 = (uintptr_t)a, a1 = a0 + a_stride * rows + w * (uintptr_t)a_px;
    uintptr_t b0 = (uintptr_t)b, b1 = b0 + b_stride * rows + w * (uintptr_t)b_px;
    return a0 < b1 && b0 < a1;
}

static ambs_result ambs__check_rows(int height, int y0, int y1)
{
    return (y0 < 0 || y1 > height || y0 > y1) ? AMBS_ERR_BAD_ROWS : AMBS_OK;
}

static int ambs__clamp(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }

/* Exact for 0 <= x <= 255 * 255: x / 255 never lies on a half. */
static int ambs__div255(int x) { return (x + 127) / 255; }

/* ---- ambient ----------------------------------------------------------- */

AMBSHADOW_DEF ambs_ambient_params ambs_ambient_default(void)
{
    ambs_ambient_params p;
    p.sample_count = AMBS_SEED_SAMPLE_COUNT;
    p.samples = NULL;
    p.spread_x = 5.6f;
    p.spread_y = 4.2f;
    p.offset_x = 0.8f;
    p.offset_y = -1.8f;
    p.threshold = 0.01f;
    p.cutoff = 0.08f;
    return p;
}

AMBSHADOW_DEF ambs_ambient_params ambs_ambient_seed_shader(int width, int height)
{
    ambs_ambient_params p = ambs_ambient_default();
    p.spread_x = 0.007f * (float)width;
    p.spread_y = 0.007f * (float)height;
    p.offset_x = 0.001f * (float)width;
    p.offset_y = -0.003f * (float)height;
    return p;
}

static ambs_result ambs__check_shift(float v, ambs_result err)
{
    if (!ambs__finite(v)) return AMBS_ERR_NOT_FINITE;
    return (v > AMBS_MAX_SHIFT || v < -AMBS_MAX_SHIFT) ? err : AMBS_OK;
}

static ambs_result ambs__check_ambient_params(const ambs_ambient_params *p)
{
    const float *s = p->samples ? p->samples : ambs__seed_samples;
    int max = p->samples ? AMBS_MAX_SAMPLES : AMBS_SEED_SAMPLE_COUNT;
    ambs_result r;
    int i;
    if (p->sample_count < 1 || p->sample_count > max) return AMBS_ERR_BAD_SAMPLE_COUNT;
    for (i = 0; i < 2 * p->sample_count; ++i) {
        if (!ambs__finite(s[i])) return AMBS_ERR_NOT_FINITE;
        if (s[i] < -1.0f || s[i] > 1.0f) return AMBS_ERR_BAD_SAMPLES;
    }
    if ((r = ambs__check_shift(p->spread_x, AMBS_ERR_BAD_SPREAD)) != AMBS_OK) return r;
    if ((r = ambs__check_shift(p->spread_y, AMBS_ERR_BAD_SPREAD)) != AMBS_OK) return r;
    if (p->spread_x < 0.0f || p->spread_y < 0.0f) return AMBS_ERR_BAD_SPREAD;
    if ((r = ambs__check_shift(p->offset_x, AMBS_ERR_BAD_OFFSET)) != AMBS_OK) return r;
    if ((r = ambs__check_shift(p->offset_y, AMBS_ERR_BAD_OFFSET)) != AMBS_OK) return r;
    if (!ambs__finite(p->threshold) || !ambs__finite(p->cutoff)) return AMBS_ERR_NOT_FINITE;
    if (p->threshold < 0.0f || p->threshold >= 1.0f) return AMBS_ERR_BAD_THRESHOLD;
    if (p->cutoff <= p->threshold || p->cutoff > 1.0f) return AMBS_ERR_BAD_CUTOFF;
    return AMBS_OK;
}

static int ambs__round_offset(float offset, float s, float spread)
{
    return (int)floor((double)offset + (double)s * (double)spread + 0.5);
}

AMBSHADOW_DEF ambs_result ambs_ambient_plan_init(ambs_ambient_plan *plan,
                                                 const ambs_ambient_params *params)
{
    const float *s;
    ambs_result r;
    int i;
    if (!plan || !params) return AMBS_ERR_NULL_POINTER;
    if ((r = ambs__check_ambient_params(params)) != AMBS_OK) return r;
    s = params->samples ? params->samples : ambs__seed_samples;
    memset(plan, 0, sizeof *plan);
    plan->count = params->sample_count;
    for (i = 0; i < plan->count; ++i) {
        plan->dx[i] = ambs__round_offset(params->offset_x, s[2 * i], params->spread_x);
        plan->dy[i] = ambs__round_offset(params->offset_y, s[2 * i + 1], params->spread_y);
    }
    /* float * 255 is exact in double, so these are the exact integer bounds
       of threshold*255 < L < cutoff*255. */
    plan->level_min = (int)floor((double)params->threshold * 255.0) + 1;
    plan->level_max = (int)ceil((double)params->cutoff * 255.0) - 1;
    plan->cutoff_q = (int)floor((double)params->cutoff * 255.0 * 256.0 + 0.5);
    plan->threshold = params->threshold;
    plan->cutoff = params->cutoff;
    return AMBS_OK;
}

static ambs_result ambs__check_plan(const ambs_ambient_plan *plan)
{
    if (!plan) return AMBS_ERR_NULL_POINTER;
    return (plan->count < 1 || plan->count > AMBS_MAX_SAMPLES) ? AMBS_ERR_BAD_SAMPLE_COUNT
                                                                : AMBS_OK;
}

static int ambs__ambient_u8_pixel(const ambs_ambient_plan *plan, const unsigned char *depth,
                                  size_t stride, int width, int height, int x, int y)
{
    int base = depth[(size_t)y * stride + (size_t)x];
    int sum = 0, i, a;
    for (i = 0; i < plan->count; ++i) {
        int sx = ambs__clamp(x + plan->dx[i], 0, width - 1);
        int sy = ambs__clamp(y + plan->dy[i], 0, height - 1);
        int level = depth[(size_t)sy * stride + (size_t)sx] - base;
        if (level >= plan->level_min && level <= plan->level_max)
            sum += plan->cutoff_q - 256 * level;
    }
    a = 255 * 256 - sum;
    if (a < 0) a = 0;
    return (a + 128) >> 8;
}

AMBSHADOW_DEF ambs_result ambs_ambient_u8_rows(const ambs_ambient_plan *plan,
    const unsigned char *depth, int width, int height, int depth_stride,
    unsigned char *out, int out_stride, int y0, int y1)
{
    size_t ds, os;
    ambs_result r;
    int x, y;
    if ((r = ambs__check_plan(plan)) != AMBS_OK) return r;
    if ((r = ambs__check_image(depth, width, height, depth_stride, 1, 1, &ds)) != AMBS_OK) return r;
    if ((r = ambs__check_image(out, width, height, out_stride, 1, 1, &os)) != AMBS_OK) return r;
    if ((r = ambs__check_rows(height, y0, y1)) != AMBS_OK) return r;
    if (ambs__overlap(depth, ds, 1, out, os, 1, width, height)) return AMBS_ERR_OVERLAP;
    for (y = y0; y < y1; ++y)
        for (x = 0; x < width; ++x)
            out[(size_t)y * os + (size_t)x] =
                (unsigned char)ambs__ambient_u8_pixel(plan, depth, ds, width, height, x, y);
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_ambient_u8(const ambs_ambient_plan *plan,
    const unsigned char *depth, int width, int height, int depth_stride,
    unsigned char *out, int out_stride)
{
    return ambs_ambient_u8_rows(plan, depth, width, height, depth_stride, out, out_stride,
                                0, height);
}

static const float *ambs__f32_at(const float *base, size_t stride, int x, int y)
{
    return (const float *)(const void *)((const unsigned char *)base + (size_t)y * stride) + x;
}

static float ambs__ambient_f32_pixel(const ambs_ambient_plan *plan, const float *depth,
                                     size_t stride, int width, int height, int x, int y)
{
    float base = *ambs__f32_at(depth, stride, x, y);
    float ambient = 1.0f;
    int i;
    for (i = 0; i < plan->count; ++i) {
        int sx = ambs__clamp(x + plan->dx[i], 0, width - 1);
        int sy = ambs__clamp(y + plan->dy[i], 0, height - 1);
        float diff = *ambs__f32_at(depth, stride, sx, sy) - base;
        if (diff < plan->cutoff && diff > plan->threshold) ambient -= plan->cutoff - diff;
    }
    return ambient < 0.0f ? 0.0f : (ambient > 1.0f ? 1.0f : ambient);
}

AMBSHADOW_DEF ambs_result ambs_ambient_f32_rows(const ambs_ambient_plan *plan,
    const float *depth, int width, int height, int depth_stride,
    float *out, int out_stride, int y0, int y1)
{
    size_t ds, os;
    ambs_result r;
    int x, y;
    int fs = (int)sizeof(float);
    if ((r = ambs__check_plan(plan)) != AMBS_OK) return r;
    if ((r = ambs__check_image(depth, width, height, depth_stride, fs, fs, &ds)) != AMBS_OK) return r;
    if ((r = ambs__check_image(out, width, height, out_stride, fs, fs, &os)) != AMBS_OK) return r;
    if ((r = ambs__check_rows(height, y0, y1)) != AMBS_OK) return r;
    if (ambs__overlap(depth, ds, fs, out, os, fs, width, height)) return AMBS_ERR_OVERLAP;
    for (y = y0; y < y1; ++y) {
        float *row = (float *)(void *)((unsigned char *)out + (size_t)y * os);
        for (x = 0; x < width; ++x)
            row[x] = ambs__ambient_f32_pixel(plan, depth, ds, width, height, x, y);
    }
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_ambient_f32(const ambs_ambient_plan *plan,
    const float *depth, int width, int height, int depth_stride,
    float *out, int out_stride)
{
    return ambs_ambient_f32_rows(plan, depth, width, height, depth_stride, out, out_stride,
                                 0, height);
}

/* ---- blur -------------------------------------------------------------- */

AMBSHADOW_DEF ambs_blur_params ambs_blur_default(void)
{
    ambs_blur_params p;
    p.sigma = 2.0f;
    p.depth_aware = 0;
    p.depth_tolerance = 0.01f;
    return p;
}

AMBSHADOW_DEF ambs_result ambs_blur_plan_init(ambs_blur_plan *plan,
                                              const ambs_blur_params *params)
{
    double w[2 * AMBS_MAX_BLUR_RADIUS + 1], total = 0.0;
    int k, sum = 0, radius;
    if (!plan || !params) return AMBS_ERR_NULL_POINTER;
    if (!ambs__finite(params->sigma) || !ambs__finite(params->depth_tolerance))
        return AMBS_ERR_NOT_FINITE;
    if (params->sigma < 0.0f || (double)params->sigma * 3.0 > AMBS_MAX_BLUR_RADIUS)
        return AMBS_ERR_BAD_SIGMA;
    if (params->depth_tolerance < 0.0f || params->depth_tolerance > 1.0f)
        return AMBS_ERR_BAD_TOLERANCE;
    radius = (int)ceil((double)params->sigma * 3.0);
    memset(plan, 0, sizeof *plan);
    plan->radius = radius;
    plan->depth_aware = params->depth_aware != 0;
    plan->tolerance_levels = (int)floor((double)params->depth_tolerance * 255.0);
    if (radius == 0) {
        plan->weight[0] = 65536;
        return AMBS_OK;
    }
    for (k = -radius; k <= radius; ++k) {
        double s = (double)params->sigma;
        w[k + radius] = exp(-(double)(k * k) / (2.0 * s * s));
        total += w[k + radius];
    }
    for (k = 0; k <= 2 * radius; ++k) {
        plan->weight[k] = (int)floor(w[k] / total * 65536.0 + 0.5);
        sum += plan->weight[k];
    }
    plan->weight[radius] += 65536 - sum; /* weights sum to exactly 1.0 */
    return AMBS_OK;
}

/* One output pixel of a blur pass along a line of n pixels: v[i * step] are
   the values, d[i * step] the depths (NULL = plain blur). */
static int ambs__blur_tap_line(const ambs_blur_plan *plan, const unsigned char *v,
                               const unsigned char *d, ptrdiff_t step, int n, int i)
{
    int r = plan->radius, k, sum = 0, wsum = 0;
    int centre = d ? d[(ptrdiff_t)i * step] : 0;
    for (k = -r; k <= r; ++k) {
        ptrdiff_t j = (ptrdiff_t)ambs__clamp(i + k, 0, n - 1) * step;
        int q = plan->weight[k + r];
        if (d) {
            int dd = d[j] - centre;
            if (dd > plan->tolerance_levels || -dd > plan->tolerance_levels) continue;
            wsum += q;
        }
        sum += q * v[j];
    }
    if (!d) return (sum + 32768) >> 16;
    return (2 * sum + wsum) / (2 * wsum);
}

static ambs_result ambs__check_blur(const ambs_blur_plan *plan,
    const unsigned char *src, int width, int height, int src_stride,
    const unsigned char *depth, int depth_stride,
    unsigned char *dst, int dst_stride, int y0, int y1,
    size_t *ss, size_t *ds, size_t *os)
{
    ambs_result r;
    if (!plan) return AMBS_ERR_NULL_POINTER;
    if (plan->radius < 0 || plan->radius > AMBS_MAX_BLUR_RADIUS) return AMBS_ERR_BAD_SIGMA;
    if ((r = ambs__check_image(src, width, height, src_stride, 1, 1, ss)) != AMBS_OK) return r;
    if (plan->depth_aware &&
        (r = ambs__check_image(depth, width, height, depth_stride, 1, 1, ds)) != AMBS_OK)
        return r;
    if ((r = ambs__check_image(dst, width, height, dst_stride, 1, 1, os)) != AMBS_OK) return r;
    if ((r = ambs__check_rows(height, y0, y1)) != AMBS_OK) return r;
    if (ambs__overlap(src, *ss, 1, dst, *os, 1, width, height)) return AMBS_ERR_OVERLAP;
    if (plan->depth_aware && ambs__overlap(depth, *ds, 1, dst, *os, 1, width, height))
        return AMBS_ERR_OVERLAP;
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_blur_u8_h_rows(const ambs_blur_plan *plan,
    const unsigned char *src, int width, int height, int src_stride,
    const unsigned char *depth, int depth_stride,
    unsigned char *dst, int dst_stride, int y0, int y1)
{
    size_t ss, ds = 0, os;
    int x, y;
    ambs_result r = ambs__check_blur(plan, src, width, height, src_stride, depth, depth_stride,
                                     dst, dst_stride, y0, y1, &ss, &ds, &os);
    if (r != AMBS_OK) return r;
    for (y = y0; y < y1; ++y) {
        const unsigned char *v = src + (size_t)y * ss;
        const unsigned char *d = plan->depth_aware ? depth + (size_t)y * ds : NULL;
        for (x = 0; x < width; ++x)
            dst[(size_t)y * os + (size_t)x] =
                (unsigned char)ambs__blur_tap_line(plan, v, d, 1, width, x);
    }
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_blur_u8_v_rows(const ambs_blur_plan *plan,
    const unsigned char *src, int width, int height, int src_stride,
    const unsigned char *depth, int depth_stride,
    unsigned char *dst, int dst_stride, int y0, int y1)
{
    size_t ss, ds = 0, os;
    int x, y;
    ambs_result r = ambs__check_blur(plan, src, width, height, src_stride, depth, depth_stride,
                                     dst, dst_stride, y0, y1, &ss, &ds, &os);
    if (r != AMBS_OK) return r;
    for (y = y0; y < y1; ++y)
        for (x = 0; x < width; ++x) {
            const unsigned char *d = plan->depth_aware ? depth + x : NULL;
            dst[(size_t)y * os + (size_t)x] = (unsigned char)ambs__blur_tap_line(
                plan, src + x, d, (ptrdiff_t)ss, height, y);
        }
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_blur_u8(const ambs_blur_plan *plan,
    const unsigned char *src, int width, int height, int src_stride,
    const unsigned char *depth, int depth_stride,
    unsigned char *tmp, int tmp_stride,
    unsigned char *dst, int dst_stride)
{
    size_t ss, ds = 0, ts, os;
    ambs_result r = ambs__check_blur(plan, src, width, height, src_stride, depth, depth_stride,
                                     dst, dst_stride, 0, height, &ss, &ds, &os);
    if (r != AMBS_OK) return r;
    if ((r = ambs__check_image(tmp, width, height, tmp_stride, 1, 1, &ts)) != AMBS_OK) return r;
    if (ambs__overlap(tmp, ts, 1, src, ss, 1, width, height) ||
        ambs__overlap(tmp, ts, 1, dst, os, 1, width, height) ||
        (plan->depth_aware && ambs__overlap(tmp, ts, 1, depth, ds, 1, width, height)))
        return AMBS_ERR_OVERLAP;
    r = ambs_blur_u8_h_rows(plan, src, width, height, src_stride, depth, depth_stride,
                            tmp, tmp_stride, 0, height);
    AMBSHADOW_ASSERT(r == AMBS_OK);
    return ambs_blur_u8_v_rows(plan, tmp, width, height, tmp_stride, depth, depth_stride,
                               dst, dst_stride, 0, height);
}

/* ---- composite --------------------------------------------------------- */

AMBSHADOW_DEF ambs_composite_params ambs_composite_default(void)
{
    ambs_composite_params p;
    p.strength = 1.0f;
    p.tint[0] = p.tint[1] = p.tint[2] = 0;
    return p;
}

AMBSHADOW_DEF ambs_result ambs_composite_rows(const ambs_composite_params *params,
    const unsigned char *rgba, int width, int height, int rgba_stride,
    const unsigned char *ambient, int ambient_stride,
    unsigned char *out, int out_stride, int y0, int y1)
{
    size_t cs, as, os;
    ambs_result r;
    int x, y, c, strength_q;
    if (!params) return AMBS_ERR_NULL_POINTER;
    if (!ambs__finite(params->strength)) return AMBS_ERR_NOT_FINITE;
    if (params->strength < 0.0f || params->strength > 1.0f) return AMBS_ERR_BAD_STRENGTH;
    if ((r = ambs__check_image(rgba, width, height, rgba_stride, 4, 1, &cs)) != AMBS_OK) return r;
    if ((r = ambs__check_image(ambient, width, height, ambient_stride, 1, 1, &as)) != AMBS_OK) return r;
    if ((r = ambs__check_image(out, width, height, out_stride, 4, 1, &os)) != AMBS_OK) return r;
    if ((r = ambs__check_rows(height, y0, y1)) != AMBS_OK) return r;
    /* Writing over the colour input is fine pixel by pixel, but only when the
       two are the same buffer; any other overlap would read written bytes. */
    if ((out != rgba || os != cs) && ambs__overlap(rgba, cs, 4, out, os, 4, width, height))
        return AMBS_ERR_OVERLAP;
    if (ambs__overlap(ambient, as, 1, out, os, 4, width, height)) return AMBS_ERR_OVERLAP;
    strength_q = (int)floor((double)params->strength * 255.0 + 0.5);
    for (y = y0; y < y1; ++y) {
        const unsigned char *src = rgba + (size_t)y * cs;
        const unsigned char *amb = ambient + (size_t)y * as;
        unsigned char *dst = out + (size_t)y * os;
        for (x = 0; x < width; ++x) {
            int ae = 255 - ambs__div255((255 - amb[x]) * strength_q);
            for (c = 0; c < 3; ++c) {
                int f = ae + ambs__div255((255 - ae) * params->tint[c]);
                dst[4 * x + c] = (unsigned char)ambs__div255(src[4 * x + c] * f);
            }
            dst[4 * x + 3] = src[4 * x + 3];
        }
    }
    return AMBS_OK;
}

AMBSHADOW_DEF ambs_result ambs_composite(const ambs_composite_params *params,
    const unsigned char *rgba, int width, int height, int rgba_stride,
    const unsigned char *ambient, int ambient_stride,
    unsigned char *out, int out_stride)
{
    return ambs_composite_rows(params, rgba, width, height, rgba_stride, ambient,
                               ambient_stride, out, out_stride, 0, height);
}

/* ---- colour + depth pass ----------------------------------------------- */

static ambs_result ambs__check_sprite(const ambs_sprite *s)
{
    size_t stride;
    if (!s->rgba) return AMBS_ERR_BAD_SPRITE;
    return ambs__check_image(s->rgba, s->width, s->height, s->stride, 4, 1, &stride) == AMBS_OK
               ? AMBS_OK : AMBS_ERR_BAD_SPRITE;
}

static void ambs__draw_sprite(unsigned char *colour, size_t cs, unsigned char *depth,
                              size_t ds, int width, int height, const ambs_sprite *s)
{
    size_t ss = s->stride ? (size_t)s->stride : (size_t)s->width * 4;
    /* Clip in long long: x + width may not fit in int for a far-off sprite. */
    long long x0 = s->x < 0 ? 0 : s->x, y0 = s->y < 0 ? 0 : s->y;
    long long x1 = (long long)s->x + s->width, y1 = (long long)s->y + s->height;
    long long x, y;
    if (x1 > width) x1 = width;
    if (y1 > height) y1 = height;
    for (y = y0; y < y1; ++y) {
        const unsigned char *src = s->rgba + (size_t)(y - s->y) * ss;
        for (x = x0; x < x1; ++x) {
            const unsigned char *p = src + (size_t)(x - s->x) * 4;
            int a = p[3];
            if (colour) {
                unsigned char *q = colour + (size_t)y * cs + (size_t)x * 4;
                int c;
                for (c = 0; c < 3; ++c)
                    q[c] = (unsigned char)ambs__div255(p[c] * a + q[c] * (255 - a));
                q[3] = (unsigned char)(a + ambs__div255(q[3] * (255 - a)));
            }
            if (depth && a >= 128) depth[(size_t)y * ds + (size_t)x] = s->depth;
        }
    }
}

AMBSHADOW_DEF ambs_result ambs_draw_sprites(
    unsigned char *colour, int colour_stride,
    unsigned char *depth, int depth_stride,
    int width, int height, const ambs_sprite *sprites, int count)
{
    size_t cs = 0, ds = 0;
    ambs_result r;
    int i;
    if (!colour && !depth) return AMBS_ERR_NULL_POINTER;
    if (count < 0) return AMBS_ERR_BAD_SPRITE;
    if (count > 0 && !sprites) return AMBS_ERR_NULL_POINTER;
    if (colour &&
        (r = ambs__check_image(colour, width, height, colour_stride, 4, 1, &cs)) != AMBS_OK)
        return r;
    if (depth &&
        (r = ambs__check_image(depth, width, height, depth_stride, 1, 1, &ds)) != AMBS_OK)
        return r;
    if (colour && depth && ambs__overlap(colour, cs, 4, depth, ds, 1, width, height))
        return AMBS_ERR_OVERLAP;
    for (i = 0; i < count; ++i)
        if ((r = ambs__check_sprite(&sprites[i])) != AMBS_OK) return r;
    for (i = 0; i < count; ++i)
        ambs__draw_sprite(colour, cs, depth, ds, width, height, &sprites[i]);
    return AMBS_OK;
}

#ifdef __cplusplus
}
#endif
#endif /* AMBSHADOW_IMPLEMENTATION_DONE */
#endif /* AMBSHADOW_IMPLEMENTATION */

/*
------------------------------------------------------------------------------
MIT License

Copyright (c) 2026 the ambshadow authors

Permission is hereby granted, free of charge, to any person obtaining a copy of
this software and associated documentation files (the "Software"), to deal in
the Software without restriction, including without limitation the rights to
use, copy, modify, merge, publish, distribute, sublicense, and/or sell copies
of the Software, and to permit persons to whom the Software is furnished to do
so, subject to the following conditions:

The above copyright notice and this permission notice shall be included in all
copies or substantial portions of the Software.

THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND, EXPRESS OR
IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES OF MERCHANTABILITY,
FITNESS FOR A PARTICULAR PURPOSE AND NONINFRINGEMENT. IN NO EVENT SHALL THE
AUTHORS OR COPYRIGHT HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER
LIABILITY, WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING FROM,
OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR OTHER DEALINGS IN THE
SOFTWARE.
------------------------------------------------------------------------------
*/
