/* web_demo.c - the parallax scene in a browser: every documented parameter
   on a control, each stage on a switch, the frame time, and a button that
   checks the GPU's stages against the CPU path byte for byte. Built by
   `make web` with emscripten (-msimd128) into build/web/index.html (the page
   is examples/web/shell.html).

   Two renderers, the same bytes: WebGL2 through the GL helpers, and the CPU
   path in wasm (ambs_shade, SIMD128) drawn into a 2D canvas. Where the
   browser gives no WebGL2 the CPU path runs and the page says why; where it
   does, both are timed for a few frames and the faster runs (software WebGL
   such as SwiftShader is often slower than the CPU path); the page's
   "renderer" control picks one by hand.

   The controls are one table (DEMO_CONTROLS); the page builds them from it
   through the exported demo_control_* functions, so C and HTML cannot
   disagree on a name, a range or a help line. A setting the library refuses
   is not applied: the control goes back to the value in force and the
   library's reason shows beside it (demo_error). */
#define AMBSHADOW_IMPLEMENTATION
#include "../../ambshadow.h"
#include "../scene_build.h"

#include <GLES3/gl3.h>
#include <emscripten/emscripten.h>
#include <emscripten/html5.h>
#include <stdio.h>
#include <stdlib.h>

enum { W = 800, H = 600, TIMES = 31, TRIAL = 20 /* auto: frames of each renderer timed */ };

/*  id            label                     min     max    step   default  help */
#define DEMO_CONTROLS(X)                                                                               \
    X(RENDERER,     "renderer",               0,      2,     1,     0,      "auto: the faster of the two, as measured on this device; WebGL2: the GL helpers; CPU: ambs_shade in wasm") \
    X(STAGE,        "stage",                  0,      4,     1,     4,      "which pass to look at: every stage after the sprites is the same bytes on both renderers") \
    X(QUALITY,      "quality",                0,      4,     1,     0,      "a named level: taps a pixel, sample set, interleave and blur shape (docs/bench.md measures each)") \
    X(SCROLL_SPEED, "scroll speed (px/frame)",0,      8,     1,     1,      "parallax scrolling, whole pixels a frame: the ambient scrolls with the layers, no shimmer") \
    X(SAMPLES,      "samples (seed set)",     1,      16,    1,     16,     "how many of the seed's 16 Poisson points each pixel reads (quality seed only)") \
    X(SPREAD_X,     "spread x (px)",          0,      40,    0.1,   5.6,    "radius of the sample disc, across: how far a shadow reaches") \
    X(SPREAD_Y,     "spread y (px)",          0,      40,    0.1,   4.2,    "radius of the sample disc, up and down") \
    X(OFFSET_X,     "offset x (px)",          -20,    20,    0.1,   0.8,    "the disc's shift: shadows drop away from their casters") \
    X(OFFSET_Y,     "offset y (px, +down)",   -20,    20,    0.1,   -1.8,   "the disc's shift down (+) or up (-)") \
    X(THRESHOLD,    "threshold",              0,      0.2,   0.001, 0.01,   "a caster must be nearer than the pixel by more than this (depth units, below cutoff)") \
    X(CUTOFF,       "cutoff",                 0.001,  0.5,   0.001, 0.08,   "... and by less than this: casters far in front cast nothing; nearer ones cast darker") \
    X(SPACING,      "layer spacing (levels)", 1,      64,    1,     4,      "depth levels between adjacent layers of the map: threshold and cutoff count in layers of this size") \
    X(SIGMA,        "blur sigma (px)",        0,      21.3,  0.05,  2,      "the Gaussian blur of the raw ambient; 0 = no blur") \
    X(DEPTH_AWARE,  "depth-aware blur",       0,      1,     1,     0,      "the blur does not cross depth edges: no shadow bleeds onto its own caster (low..ultra: always)") \
    X(STRENGTH,     "strength",               0,      1,     0.01,  1,      "how much of the shade the composite applies, (0, 1]") \
    X(TINT_R,       "tint red",               0,      255,   1,     0,      "the colour of full shadow, red") \
    X(TINT_G,       "tint green",             0,      255,   1,     0,      "the colour of full shadow, green") \
    X(TINT_B,       "tint blue",              0,      255,   1,     0,      "the colour of full shadow, blue")

#define DEMO_ID(id, label, lo, hi, step, def, help) DEMO_##id,
enum { DEMO_CONTROLS(DEMO_ID) DEMO_CONTROL_COUNT };

typedef struct demo_control { const char *label; float lo, hi, step, def; const char *help; } demo_control;
#define DEMO_ROW(id, label, lo, hi, step, def, help) {label, lo, hi, step, def, help},
static const demo_control controls[DEMO_CONTROL_COUNT] = {DEMO_CONTROLS(DEMO_ROW)};

enum { RENDER_AUTO, RENDER_GL, RENDER_CPU };
static const char *const renderer_names[3] = {"auto", "WebGL2", "CPU (wasm)"};
/* What the stage switch shows (the last one is the composite). */
static const char *const stage_names[5] = {"colour", "depth", "raw ambient", "blurred ambient", "final"};
static const char *const stage_help[5] = {
    "the sprites' colour, before shading", "the depth pass: brighter is nearer",
    "the ambient pass: darker where nearer layers cast", "the raw ambient after the blur",
    "the colour times the blurred ambient"};
static const ambs_gl_texture_id stage_texture[4] = {AMBS_GL_COLOUR, AMBS_GL_DEPTH,
                                                    AMBS_GL_RAW_AMBIENT, AMBS_GL_AMBIENT};

/* A few recent timings; their median is what the page shows (a mean lags
   behind a change of setting). */
typedef struct timings { double v[TIMES]; int n, next; } timings;

static void timings_add(timings *t, double ms)
{
    t->v[t->next] = ms;
    t->next = (t->next + 1) % TIMES;
    if (t->n < TIMES) ++t->n;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double timings_median(const timings *t)
{
    double s[TIMES];
    if (!t->n) return 0.0;
    memcpy(s, t->v, sizeof s);
    qsort(s, (size_t)t->n, sizeof s[0], cmp_double);
    return s[t->n / 2];
}

static struct {
    float value[DEMO_CONTROL_COUNT];
    char error[DEMO_CONTROL_COUNT][200]; /* the library's reason for the last refused value */
    int version;                         /* bumped on every change the page must show */
    double scroll, last_frame;
    int frames;                          /* drawn so far */
    timings frame_ms, pass_ms[2];        /* frame to frame; each renderer's work */
    int gl_ok, cpu_ok, running;          /* which renderers exist; which one runs (RENDER_GL/CPU) */
    int trial;                           /* auto: frames left to time each renderer */
    int auto_choice;                     /* auto: the faster, once timed */
    double auto_ms[2];                   /* what the trial measured, GL and CPU */
    char why_cpu[200];                   /* why the CPU path runs, for the page */
    char status[300];
    ambs_gl *gl;
    scene s;
    ambs_sprite sprites[SCENE_MAX_SPRITES];
    ambs_gl_passes passes; /* the plans below, the window */
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_composite_params composite;
    /* the CPU renderer's images */
    unsigned char *colour, *depth, *raw, *tmp, *blurred, *out, *scratch;
    size_t scratch_size;
} demo;

EMSCRIPTEN_KEEPALIVE int demo_control_count(void) { return DEMO_CONTROL_COUNT; }
EMSCRIPTEN_KEEPALIVE const char *demo_control_label(int i) { return controls[i].label; }
EMSCRIPTEN_KEEPALIVE const char *demo_control_help(int i) { return controls[i].help; }
EMSCRIPTEN_KEEPALIVE float demo_control_min(int i) { return controls[i].lo; }
EMSCRIPTEN_KEEPALIVE float demo_control_max(int i) { return controls[i].hi; }
EMSCRIPTEN_KEEPALIVE float demo_control_step(int i) { return controls[i].step; }
EMSCRIPTEN_KEEPALIVE float demo_get(int i) { return i >= 0 && i < DEMO_CONTROL_COUNT ? demo.value[i] : 0; }
EMSCRIPTEN_KEEPALIVE const char *demo_error(int i) { return i >= 0 && i < DEMO_CONTROL_COUNT ? demo.error[i] : ""; }
EMSCRIPTEN_KEEPALIVE int demo_version(void) { return demo.version; }
/* Whether a control does anything now: the seed's sample count only at
   the seed level, the renderer only where both exist. */
EMSCRIPTEN_KEEPALIVE int demo_control_enabled(int i)
{
    if (i == DEMO_SAMPLES) return (int)demo.value[DEMO_QUALITY] == AMBS_QUALITY_SEED;
    if (i == DEMO_RENDERER) return demo.gl_ok && demo.cpu_ok;
    return i >= 0 && i < DEMO_CONTROL_COUNT;
}
/* The names and help lines of a select's options. */
EMSCRIPTEN_KEEPALIVE const char *demo_option_name(int control, int i)
{
    if (control == DEMO_QUALITY) return i >= 0 && i < AMBS_QUALITY_COUNT ? ambs_quality_name((ambs_quality)i) : "";
    if (control == DEMO_RENDERER) return i >= 0 && i < 3 ? renderer_names[i] : "";
    return control == DEMO_STAGE && i >= 0 && i < 5 ? stage_names[i] : "";
}
EMSCRIPTEN_KEEPALIVE const char *demo_option_help(int control, int i)
{
    if (control == DEMO_QUALITY) return i >= 0 && i < AMBS_QUALITY_COUNT ? ambs_quality_description((ambs_quality)i) : "";
    return control == DEMO_STAGE && i >= 0 && i < 5 ? stage_help[i] : "";
}
EMSCRIPTEN_KEEPALIVE double demo_frame_ms(void) { return timings_median(&demo.frame_ms); }
/* The running renderer's work a frame (WebGL2: up to glFinish). */
EMSCRIPTEN_KEEPALIVE double demo_pass_ms(void) { return timings_median(&demo.pass_ms[demo.running == RENDER_CPU]); }
EMSCRIPTEN_KEEPALIVE double demo_renderer_ms(int renderer) { return timings_median(&demo.pass_ms[renderer == RENDER_CPU]); }
EMSCRIPTEN_KEEPALIVE int demo_running(void) { return demo.running; }
/* What the auto choice was made from (0 until it is made). */
EMSCRIPTEN_KEEPALIVE double demo_auto_ms(int renderer) { return demo.auto_ms[renderer == RENDER_CPU]; }
EMSCRIPTEN_KEEPALIVE int demo_auto_choice(void) { return demo.trial ? 0 : demo.auto_choice; }
EMSCRIPTEN_KEEPALIVE int demo_frames(void) { return demo.frames; }
EMSCRIPTEN_KEEPALIVE int demo_has_gl(void) { return demo.gl_ok; }
EMSCRIPTEN_KEEPALIVE const char *demo_why_cpu(void) { return demo.why_cpu; }
EMSCRIPTEN_KEEPALIVE const char *demo_status(void) { return demo.status; }

/* The composite's parameters pass the library's own check (on one pixel). */
static ambs_result check_composite(const ambs_composite_params *cp)
{
    static const unsigned char px[4] = {0, 0, 0, 255}, one = 255;
    unsigned char out[4];
    return ambs_composite(cp, ambs_image_make(px, 1, 1, 0), ambs_image_make(&one, 1, 1, 0),
        ambs_image_make(out, 1, 1, 0));
}

/* Plans from the controls; returns the library's verdict and keeps the
   last good plans when it refuses. */
static ambs_result apply_controls(void)
{
    const float *v = demo.value;
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_blur_params bp = ambs_blur_default();
    ambs_composite_params cp = ambs_composite_default();
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_result r;
    ap.sample_count = (int)v[DEMO_SAMPLES];
    ap.spread_x = v[DEMO_SPREAD_X];
    ap.spread_y = v[DEMO_SPREAD_Y];
    ap.offset_x = v[DEMO_OFFSET_X];
    ap.offset_y = v[DEMO_OFFSET_Y];
    ap.threshold = v[DEMO_THRESHOLD];
    ap.cutoff = v[DEMO_CUTOFF];
    ap.layer_spacing = (int)v[DEMO_SPACING];
    bp.sigma = v[DEMO_SIGMA];
    bp.depth_aware = v[DEMO_DEPTH_AWARE] != 0;
    if ((int)v[DEMO_QUALITY] != AMBS_QUALITY_SEED) /* a level's set in place of the seed's samples */
        ambs_quality_apply((ambs_quality)(int)v[DEMO_QUALITY], &ap, &bp);
    cp.strength = v[DEMO_STRENGTH];
    cp.tint[0] = (unsigned char)v[DEMO_TINT_R];
    cp.tint[1] = (unsigned char)v[DEMO_TINT_G];
    cp.tint[2] = (unsigned char)v[DEMO_TINT_B];
    if ((r = ambs_ambient_plan_init(&plan, &ap)) != AMBS_OK || (r = ambs_blur_plan_init(&blur, &bp)) != AMBS_OK ||
        (r = check_composite(&cp)) != AMBS_OK)
        return r;
    demo.plan = plan;
    demo.blur = blur;
    demo.composite = cp;
    snprintf(demo.status, sizeof demo.status, "%d taps a pixel%s, blur sigma %.2f px%s", plan.count,
             plan.interleave ? " (4 interleaved subsets)" : "", (double)bp.sigma,
             bp.depth_aware ? ", depth-aware" : "");
    return AMBS_OK;
}

/* The renderer that runs: the one asked for where it exists, else the other. */
static void pick_renderer(void)
{
    int want = (int)demo.value[DEMO_RENDERER], before = demo.running;
    if (want == RENDER_GL && demo.gl_ok) demo.running = RENDER_GL;
    else if (want == RENDER_CPU || !demo.gl_ok) demo.running = RENDER_CPU;
    else if (demo.trial > 0) demo.running = demo.trial > TRIAL / 2 ? RENDER_GL : RENDER_CPU; /* auto: timing both */
    else demo.running = demo.auto_choice;
    if (demo.running != before) {
        ++demo.version;
        EM_ASM({ if (window.ambsShowRenderer) window.ambsShowRenderer($0); }, demo.running);
    }
}

/* Sets control i; returns 1 if it is in force, 0 if the library refused it
   (then the old value stays, and demo_error(i) says why). */
EMSCRIPTEN_KEEPALIVE int demo_set(int i, float v)
{
    float old;
    ambs_result r;
    if (i < 0 || i >= DEMO_CONTROL_COUNT) return 0;
    if (v < controls[i].lo) v = controls[i].lo;
    if (v > controls[i].hi) v = controls[i].hi;
    old = demo.value[i];
    demo.value[i] = v;
    ++demo.version;
    if ((r = apply_controls()) != AMBS_OK) {
        demo.value[i] = old;
        snprintf(demo.error[i], sizeof demo.error[i], "%g refused: %s; %g kept", (double)v, ambs_result_string(r),
                 (double)old);
        return 0;
    }
    demo.error[i][0] = 0;
    if (i == DEMO_RENDERER) pick_renderer();
    return 1;
}

EMSCRIPTEN_KEEPALIVE void demo_reset(void)
{
    int i;
    for (i = 0; i < DEMO_CONTROL_COUNT; ++i) {
        demo.value[i] = controls[i].def;
        demo.error[i][0] = 0;
    }
    ++demo.version;
    apply_controls();
    pick_renderer();
}

/* The sprites at the current scroll. */
static void place_sprites(void)
{
    int i;
    scene_scroll(&demo.s, demo.scroll);
    /* an interleaved level's pattern moves with the scroll (whole pixels:
       the scroll speed steps are whole), so it does not crawl on the ground */
    demo.plan.pattern_x = (int)demo.scroll;
    for (i = 0; i < demo.s.count; ++i) {
        demo.sprites[i].x = demo.s.sprite[i].x;
        demo.sprites[i].y = demo.s.sprite[i].y;
    }
}

/* GL: the passes up to the blurred ambient. */
static void gl_stages(void)
{
    static const unsigned char clear[4] = {0, 0, 0, 0};
    ambs_gl_clear(demo.gl, clear, 0);
    ambs_gl_draw_sprites(demo.gl, demo.sprites, demo.s.count, 1);
    ambs_gl_ambient(demo.gl, &demo.passes);
    ambs_gl_blur(demo.gl, &demo.passes);
}

static void gl_frame(int stage)
{
    gl_stages();
    if (stage >= 0 && stage < 4) ambs_gl_show(demo.gl, stage_texture[stage], NULL);
    else ambs_gl_composite(demo.gl, &demo.passes);
    glFinish(); /* so that the pass time is the GPU's, not the time to queue */
}

/* A one-channel map as opaque grey RGBA. */
static void grey_to_rgba(const unsigned char *map, unsigned char *rgba)
{
    size_t i, n = (size_t)W * H;
    for (i = 0; i < n; ++i) {
        rgba[4 * i] = rgba[4 * i + 1] = rgba[4 * i + 2] = map[i];
        rgba[4 * i + 3] = 255;
    }
}

/* The CPU path: the sprites, then one ambs_shade call (or the passes up to
   the stage shown), into the 2D canvas. */
static void cpu_frame(int stage)
{
    size_t i, n = (size_t)W * H;
    scene_clear(&demo.s, demo.colour, demo.depth);
    ambs_draw_sprites(demo.s.sprite, demo.s.count, ambs_image_make(demo.colour, W, H, 0),
        ambs_image_make(demo.depth, W, H, 0));
    if (stage == 4) {
        ambs_shade_desc d;
        memset(&d, 0, sizeof d);
        d.depth = demo.depth;
        d.colour = demo.colour;
        d.out = demo.out;
        d.width = W;
        d.height = H;
        d.ambient = &demo.plan;
        d.blur = &demo.blur;
        d.composite = &demo.composite;
        d.scratch = demo.scratch;
        d.scratch_size = demo.scratch_size;
        ambs_shade(&d);
        for (i = 0; i < n; ++i) demo.out[4 * i + 3] = 255; /* the canvas shows it opaque, as WebGL's alpha-less one */
    } else if (stage == 0) {
        memcpy(demo.out, demo.colour, 4 * n);
        for (i = 0; i < n; ++i) demo.out[4 * i + 3] = 255;
    } else if (stage == 1) {
        grey_to_rgba(demo.depth, demo.out);
    } else {
        ambs_ambient_u8(&demo.plan, ambs_image_make(demo.depth, W, H, 0), ambs_image_make(demo.raw, W, H, 0));
        if (stage == 3) ambs_blur_u8(&demo.blur, ambs_image_make(demo.raw, W, H, 0),
            ambs_image_make(demo.depth, W, H, 0), ambs_image_make(demo.tmp, W, H, 0),
            ambs_image_make(demo.blurred, W, H, 0));
        grey_to_rgba(stage == 3 ? demo.blurred : demo.raw, demo.out);
    }
    EM_ASM({ /* into the 2D canvas, one copy (no bare commas: this is a macro argument) */
        var c = document.getElementById("canvas2d");
        var g = c.getContext("2d");
        if (!window.ambsImage) window.ambsImage = g.createImageData($1, $2);
        window.ambsImage.data.set(HEAPU8.subarray($0, $0 + $1 * $2 * 4));
        g.putImageData(window.ambsImage, 0, 0);
    }, demo.out, W, H);
}

static void frame(void)
{
    double t0 = emscripten_get_now();
    int stage = (int)demo.value[DEMO_STAGE];
    pick_renderer();
    demo.scroll += demo.value[DEMO_SCROLL_SPEED];
    place_sprites();
    if (demo.running == RENDER_GL) gl_frame(stage);
    else cpu_frame(stage);
    timings_add(&demo.pass_ms[demo.running == RENDER_CPU], emscripten_get_now() - t0);
    if (demo.trial > 0 && --demo.trial == 0) { /* auto: the choice, made once from the trial's medians */
        demo.auto_ms[0] = demo_renderer_ms(RENDER_GL);
        demo.auto_ms[1] = demo_renderer_ms(RENDER_CPU);
        demo.auto_choice = demo.auto_ms[0] <= demo.auto_ms[1] ? RENDER_GL : RENDER_CPU;
        ++demo.version;
    }
    if (demo.last_frame > 0) timings_add(&demo.frame_ms, t0 - demo.last_frame);
    demo.last_frame = t0;
    ++demo.frames;
}

static size_t count_diff(const unsigned char *a, const unsigned char *b, size_t n)
{
    size_t i, d = 0;
    for (i = 0; i < n; ++i) d += a[i] != b[i];
    return d;
}

/* Reads every 8-bit stage of the current frame back from the GPU and runs
   the CPU path on the same input: depth from the same sprites; ambient,
   blur and composite from the GPU's own depth and colour (the colour "over"
   is the GPU's blending, within 1 level, so the composite starts from it).
   Returns the number of stages that differ in any byte (0 = all equal), -1
   where there is no GPU to compare, and says which in the status line. */
EMSCRIPTEN_KEEPALIVE int demo_check(void)
{
    size_t n = (size_t)W * H;
    unsigned char *gcol, *gdep, *graw, *gblur, *gfin, *ccol, *cdep, *craw, *ctmp, *cblur, *cfin;
    size_t d[4] = {0, 0, 0, 0};
    int bad = -2, k;
    GLuint fbo, tex;
    if (!demo.gl_ok) {
        snprintf(demo.status, sizeof demo.status, "check: no WebGL2 here, so no GPU result to compare with the CPU's");
        ++demo.version;
        return -1;
    }
    gcol = (unsigned char *)malloc(4 * n), gdep = (unsigned char *)malloc(n);
    graw = (unsigned char *)malloc(n), gblur = (unsigned char *)malloc(n);
    gfin = (unsigned char *)malloc(4 * n), ccol = (unsigned char *)malloc(4 * n);
    cdep = (unsigned char *)malloc(n), craw = (unsigned char *)malloc(n);
    ctmp = (unsigned char *)malloc(n), cblur = (unsigned char *)malloc(n);
    cfin = (unsigned char *)malloc(4 * n);
    if (gcol && gdep && graw && gblur && gfin && ccol && cdep && craw && ctmp && cblur && cfin) {
        place_sprites();
        gl_stages();
        /* the composite into a texture of our own, read back like the rest */
        glGenTextures(1, &tex);
        glBindTexture(GL_TEXTURE_2D, tex);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, W, H, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
        glGenFramebuffers(1, &fbo);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
        {
            ambs_gl_passes into = demo.passes;
            into.target.framebuffer = fbo;
            ambs_gl_composite(demo.gl, &into);
        }
        glReadPixels(0, 0, W, H, GL_RGBA, GL_UNSIGNED_BYTE, gfin);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &fbo);
        glDeleteTextures(1, &tex);
        for (k = 0; k < H / 2; ++k) { /* GL rows are bottom-up */
            unsigned char row[4 * W];
            memcpy(row, gfin + (size_t)k * 4 * W, 4 * W);
            memcpy(gfin + (size_t)k * 4 * W, gfin + (size_t)(H - 1 - k) * 4 * W, 4 * W);
            memcpy(gfin + (size_t)(H - 1 - k) * 4 * W, row, 4 * W);
        }
        ambs_gl_read(demo.gl, AMBS_GL_COLOUR, gcol, 0);
        ambs_gl_read(demo.gl, AMBS_GL_DEPTH, gdep, 0);
        ambs_gl_read(demo.gl, AMBS_GL_RAW_AMBIENT, graw, 0);
        ambs_gl_read(demo.gl, AMBS_GL_AMBIENT, gblur, 0);
        scene_clear(&demo.s, ccol, cdep);
        if (ambs_draw_sprites(demo.s.sprite, demo.s.count, ambs_image_make(ccol, W, H, 0),
            ambs_image_make(cdep, W, H, 0)) == AMBS_OK &&
            ambs_ambient_u8(&demo.plan, ambs_image_make(gdep, W, H, 0), ambs_image_make(craw, W, H, 0)) == AMBS_OK &&
            ambs_blur_u8(&demo.blur, ambs_image_make(craw, W, H, 0), ambs_image_make(gdep, W, H, 0),
                ambs_image_make(ctmp, W, H, 0), ambs_image_make(cblur, W, H, 0)) == AMBS_OK &&
            ambs_composite(&demo.composite, ambs_image_make(gcol, W, H, 0), ambs_image_make(cblur, W, H, 0),
                ambs_image_make(cfin, W, H, 0)) == AMBS_OK) {
            d[0] = count_diff(gdep, cdep, n);
            d[1] = count_diff(graw, craw, n);
            d[2] = count_diff(gblur, cblur, n);
            d[3] = count_diff(gfin, cfin, 4 * n);
            bad = (d[0] != 0) + (d[1] != 0) + (d[2] != 0) + (d[3] != 0);
        }
    }
    if (bad < 0) snprintf(demo.status, sizeof demo.status, "check: out of memory");
    else snprintf(demo.status, sizeof demo.status,
                  "GPU vs CPU, bytes differing: depth %zu, raw ambient %zu, blurred %zu, final %zu (%s)",
                  d[0], d[1], d[2], d[3], bad ? "MISMATCH" : "all equal");
    printf("demo_check: %s\n", demo.status);
    ++demo.version;
    free(gcol); free(gdep); free(graw); free(gblur); free(gfin);
    free(ccol); free(cdep); free(craw); free(ctmp); free(cblur); free(cfin);
    return bad < 0 ? 4 : bad;
}

/* The time of one read-back of the colour target (800 x 600 RGBA), for the
   browser test's report. */
EMSCRIPTEN_KEEPALIVE double demo_time_read(void)
{
    static unsigned char px[W * H * 4];
    double t0 = emscripten_get_now();
    if (!demo.gl_ok) return 0.0;
    ambs_gl_read(demo.gl, AMBS_GL_COLOUR, px, 0);
    return emscripten_get_now() - t0;
}

static ambs_gl_proc loader(const char *name) { return (ambs_gl_proc)emscripten_webgl_get_proc_address(name); }

/* The WebGL2 renderer, or 0 with the reason in demo.why_cpu. */
static int open_gl(void)
{
    EmscriptenWebGLContextAttributes a;
    EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx;
    ambs_gl_desc desc;
    char log[4096];
    ambs_result r;
    int i;
    emscripten_webgl_init_context_attributes(&a);
    a.majorVersion = 2;
    a.minorVersion = 0;
    a.alpha = 0;
    a.antialias = 0;
    a.preserveDrawingBuffer = 1; /* so a screenshot sees the last frame */
    ctx = emscripten_webgl_create_context("#canvas", &a);
    if (ctx <= 0 || emscripten_webgl_make_context_current(ctx) != EMSCRIPTEN_RESULT_SUCCESS) {
        snprintf(demo.why_cpu, sizeof demo.why_cpu, "this browser gives no WebGL2 context");
        return 0;
    }
    memset(&desc, 0, sizeof desc);
    desc.get_proc_address = loader;
    if ((r = ambs_gl_create(&demo.gl, &desc, log, sizeof log)) != AMBS_OK ||
        (r = ambs_gl_resize(demo.gl, W, H)) != AMBS_OK) {
        snprintf(demo.why_cpu, sizeof demo.why_cpu, "WebGL2 failed: %s", ambs_result_string(r));
        printf("web_demo: %s\n%s\n", ambs_result_string(r), log);
        return 0;
    }
    for (i = 0; i < demo.s.count; ++i) { /* the CPU's sprites, each with a texture */
        demo.sprites[i] = demo.s.sprite[i];
        if (ambs_gl_texture_from_rgba(demo.gl,
            ambs_image_make(demo.sprites[i].rgba, demo.sprites[i].width, demo.sprites[i].height, 0),
            &demo.sprites[i].texture) != AMBS_OK) {
            snprintf(demo.why_cpu, sizeof demo.why_cpu, "WebGL2 could not hold the sprites");
            return 0;
        }
    }
    demo.passes.ambient = &demo.plan;
    demo.passes.blur = &demo.blur;
    demo.passes.composite = &demo.composite;
    printf("web_demo: WebGL2: %s | %s\n", (const char *)glGetString(GL_RENDERER), (const char *)glGetString(GL_VERSION));
    return 1;
}

int main(void)
{
    size_t n = (size_t)W * H;
    if (!scene_build(&demo.s, W, H)) return 1;
    demo.colour = (unsigned char *)malloc(4 * n);
    demo.out = (unsigned char *)malloc(4 * n);
    demo.depth = (unsigned char *)malloc(n);
    demo.raw = (unsigned char *)malloc(n);
    demo.tmp = (unsigned char *)malloc(n);
    demo.blurred = (unsigned char *)malloc(n);
    {   /* scratch for the widest blur a control reaches */
        ambs_blur_params widest = ambs_blur_default();
        ambs_blur_plan plan;
        widest.sigma = controls[DEMO_SIGMA].hi;
        if (ambs_blur_plan_init(&plan, &widest) != AMBS_OK) return 1;
        demo.scratch_size = ambs_shade_scratch_size(&plan, W, 0);
        demo.scratch = (unsigned char *)malloc(demo.scratch_size);
    }
    demo.cpu_ok = demo.colour && demo.out && demo.depth && demo.raw && demo.tmp && demo.blurred && demo.scratch;
    demo.gl_ok = open_gl();
    if (!demo.cpu_ok && !demo.gl_ok) {
        printf("web_demo: out of memory, and %s\n", demo.why_cpu);
        return 1;
    }
    demo.trial = demo.gl_ok && demo.cpu_ok ? TRIAL : 0; /* auto: half the frames each, then the faster */
    demo.auto_choice = demo.gl_ok ? RENDER_GL : RENDER_CPU;
    demo_reset();
    printf("web_demo: running, %s, CPU path %s\n", demo.gl_ok ? "WebGL2" : demo.why_cpu, ambs_cpu_path());
    emscripten_set_main_loop(frame, 0, 0);
    return 0;
}
