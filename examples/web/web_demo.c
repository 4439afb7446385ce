/* web_demo.c - the parallax scene in a browser: WebGL2 through the GL
   helpers, scrolling, every documented parameter on a slider, each stage on
   a switch, the frame time, and a button that checks the GPU's stages
   against the CPU path byte for byte. Built by `make web` with emscripten
   into build/web/index.html (the page is examples/web/shell.html).

   The controls are one table (DEMO_CONTROLS); the page builds its sliders
   from it through the exported demo_control_* functions, so C and HTML
   cannot disagree on a name or a range. */
#define AMBSHADOW_IMPLEMENTATION
#include "../../ambshadow.h"
#include "../scene_build.h"

#include <GLES3/gl3.h>
#include <emscripten/emscripten.h>
#include <emscripten/html5.h>
#include <stdio.h>

enum { W = 800, H = 600 };

/*         id           label                   min     max    step   default */
#define DEMO_CONTROLS(X)                                                        \
    X(STAGE,        "stage",                   0,      4,     1,     4)        \
    X(QUALITY,      "quality",                 0,      4,     1,     0)        \
    X(SCROLL_SPEED, "scroll speed (px/frame)", 0,      8,     1,     1)        \
    X(SAMPLES,      "samples (seed set)",      1,      16,    1,     16)       \
    X(SPREAD_X,     "spread x (px)",           0,      40,    0.1,   5.6)      \
    X(SPREAD_Y,     "spread y (px)",           0,      40,    0.1,   4.2)      \
    X(OFFSET_X,     "offset x (px)",           -20,    20,    0.1,   0.8)      \
    X(OFFSET_Y,     "offset y (px, +down)",    -20,    20,    0.1,   -1.8)     \
    X(THRESHOLD,    "threshold",               0,      0.2,   0.001, 0.01)     \
    X(CUTOFF,       "cutoff",                  0.001,  0.5,   0.001, 0.08)     \
    X(SPACING,      "layer spacing (levels)",  1,      64,    1,     4)        \
    X(SIGMA,        "blur sigma (px)",         0,      21.3,  0.05,  2)        \
    X(DEPTH_AWARE,  "depth-aware blur",        0,      1,     1,     0)        \
    X(STRENGTH,     "strength",                0,      1,     0.01,  1)        \
    X(TINT_R,       "tint red",                0,      255,   1,     0)        \
    X(TINT_G,       "tint green",              0,      255,   1,     0)        \
    X(TINT_B,       "tint blue",               0,      255,   1,     0)

#define DEMO_ID(id, label, lo, hi, step, def) DEMO_##id,
enum { DEMO_CONTROLS(DEMO_ID) DEMO_CONTROL_COUNT };

typedef struct demo_control { const char *label; float lo, hi, step, def; } demo_control;
#define DEMO_ROW(id, label, lo, hi, step, def) {label, lo, hi, step, def},
static const demo_control controls[DEMO_CONTROL_COUNT] = {DEMO_CONTROLS(DEMO_ROW)};

/* What the stage switch shows (the last one is the composite). */
static const char *const stage_names[5] = {"colour", "depth", "raw ambient", "blurred ambient", "final"};
static const ambs_gl_texture_id stage_texture[4] = {AMBS_GL_COLOUR, AMBS_GL_DEPTH,
                                                    AMBS_GL_RAW_AMBIENT, AMBS_GL_AMBIENT};

static struct {
    float value[DEMO_CONTROL_COUNT];
    int dirty;
    double scroll, frame_ms, pass_ms, last_frame;
    char status[256];
    ambs_gl *gl;
    scene s;
    ambs_sprite sprites[SCENE_MAX_SPRITES];
    ambs_gl_passes passes; /* the plans below, the window */
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_composite_params composite;
} demo;

EMSCRIPTEN_KEEPALIVE int demo_control_count(void) { return DEMO_CONTROL_COUNT; }
EMSCRIPTEN_KEEPALIVE const char *demo_control_label(int i) { return controls[i].label; }
EMSCRIPTEN_KEEPALIVE float demo_control_min(int i) { return controls[i].lo; }
EMSCRIPTEN_KEEPALIVE float demo_control_max(int i) { return controls[i].hi; }
EMSCRIPTEN_KEEPALIVE float demo_control_step(int i) { return controls[i].step; }
EMSCRIPTEN_KEEPALIVE float demo_get(int i) { return i >= 0 && i < DEMO_CONTROL_COUNT ? demo.value[i] : 0; }
/* The names of a select's options: the stages, the quality levels. */
EMSCRIPTEN_KEEPALIVE const char *demo_option_name(int control, int i)
{
    if (control == DEMO_QUALITY) return i >= 0 && i < AMBS_QUALITY_COUNT ? ambs_quality_name((ambs_quality)i) : "";
    return control == DEMO_STAGE && i >= 0 && i < 5 ? stage_names[i] : "";
}
EMSCRIPTEN_KEEPALIVE double demo_frame_ms(void) { return demo.frame_ms; }
EMSCRIPTEN_KEEPALIVE double demo_pass_ms(void) { return demo.pass_ms; }
EMSCRIPTEN_KEEPALIVE const char *demo_status(void) { return demo.status; }

EMSCRIPTEN_KEEPALIVE void demo_reset(void)
{
    int i;
    for (i = 0; i < DEMO_CONTROL_COUNT; ++i) demo.value[i] = controls[i].def;
    demo.dirty = 1;
}

EMSCRIPTEN_KEEPALIVE void demo_set(int i, float v)
{
    if (i < 0 || i >= DEMO_CONTROL_COUNT) return;
    demo.value[i] = v;
    demo.dirty = 1;
}

/* Parameters from the controls; a rejected set keeps the last good plans
   and puts the library's reason in the status line. */
static void apply_controls(void)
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
    if ((r = ambs_ambient_plan_init(&plan, &ap)) != AMBS_OK || (r = ambs_blur_plan_init(&blur, &bp)) != AMBS_OK) {
        snprintf(demo.status, sizeof demo.status, "rejected: %s", ambs_result_string(r));
    } else {
        demo.plan = plan;
        demo.blur = blur;
        demo.composite = cp;
        snprintf(demo.status, sizeof demo.status, "ok");
    }
    demo.dirty = 0;
}

/* The sprites' positions for the current scroll, and the passes up to the
   blurred ambient. */
static void draw_stages(void)
{
    static const unsigned char clear[4] = {0, 0, 0, 0};
    int i;
    scene_scroll(&demo.s, demo.scroll);
    /* an interleaved level's pattern moves with the scroll (whole pixels:
       the scroll speed steps are whole), so it does not crawl on the ground */
    demo.plan.pattern_x = (int)demo.scroll;
    for (i = 0; i < demo.s.count; ++i) {
        demo.sprites[i].x = demo.s.sprite[i].x;
        demo.sprites[i].y = demo.s.sprite[i].y;
    }
    ambs_gl_clear(demo.gl, clear, 0);
    ambs_gl_draw_sprites(demo.gl, demo.sprites, demo.s.count, 1);
    ambs_gl_ambient(demo.gl, &demo.passes);
    ambs_gl_blur(demo.gl, &demo.passes);
}

static void frame(void)
{
    double t0 = emscripten_get_now();
    int stage = (int)demo.value[DEMO_STAGE];
    if (demo.dirty) apply_controls();
    demo.scroll += demo.value[DEMO_SCROLL_SPEED];
    draw_stages();
    if (stage >= 0 && stage < 4) ambs_gl_show(demo.gl, stage_texture[stage], NULL);
    else ambs_gl_composite(demo.gl, &demo.passes);
    glFinish(); /* so that pass_ms is the GPU's time, not the time to queue */
    demo.pass_ms = emscripten_get_now() - t0;
    if (demo.last_frame > 0) demo.frame_ms = 0.9 * demo.frame_ms + 0.1 * (t0 - demo.last_frame);
    demo.last_frame = t0;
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
   Returns the number of stages that differ in any byte (0 = all equal) and
   says which in the status line and on the console. */
EMSCRIPTEN_KEEPALIVE int demo_check(void)
{
    size_t n = (size_t)W * H;
    unsigned char *gcol = (unsigned char *)malloc(4 * n), *gdep = (unsigned char *)malloc(n);
    unsigned char *graw = (unsigned char *)malloc(n), *gblur = (unsigned char *)malloc(n);
    unsigned char *gfin = (unsigned char *)malloc(4 * n), *ccol = (unsigned char *)malloc(4 * n);
    unsigned char *cdep = (unsigned char *)malloc(n), *craw = (unsigned char *)malloc(n);
    unsigned char *ctmp = (unsigned char *)malloc(n), *cblur = (unsigned char *)malloc(n);
    unsigned char *cfin = (unsigned char *)malloc(4 * n);
    size_t d[4] = {0, 0, 0, 0};
    int bad = -1, k;
    GLuint fbo, tex;
    if (demo.dirty) apply_controls();
    if (gcol && gdep && graw && gblur && gfin && ccol && cdep && craw && ctmp && cblur && cfin) {
        draw_stages();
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
        if (ambs_draw_sprites(ccol, 0, cdep, 0, W, H, demo.s.sprite, demo.s.count) == AMBS_OK &&
            ambs_ambient_u8(&demo.plan, gdep, W, H, 0, craw, 0) == AMBS_OK &&
            ambs_blur_u8(&demo.blur, craw, W, H, 0, gdep, 0, ctmp, 0, cblur, 0) == AMBS_OK &&
            ambs_composite(&demo.composite, gcol, W, H, 0, cblur, 0, cfin, 0) == AMBS_OK) {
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
    ambs_gl_read(demo.gl, AMBS_GL_COLOUR, px, 0);
    return emscripten_get_now() - t0;
}

static ambs_gl_proc loader(const char *name) { return (ambs_gl_proc)emscripten_webgl_get_proc_address(name); }

int main(void)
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
        printf("web_demo: this browser gives no WebGL2 context\n");
        return 1;
    }
    demo_reset();
    memset(&desc, 0, sizeof desc);
    desc.get_proc_address = loader;
    if (!scene_build(&demo.s, W, H)) return 1;
    if ((r = ambs_gl_create(&demo.gl, &desc, log, sizeof log)) != AMBS_OK ||
        (r = ambs_gl_resize(demo.gl, W, H)) != AMBS_OK) {
        printf("web_demo: %s\n%s\n", ambs_result_string(r), log);
        return 1;
    }
    for (i = 0; i < demo.s.count; ++i) { /* the CPU's sprites, each with a texture */
        demo.sprites[i] = demo.s.sprite[i];
        if (ambs_gl_texture_from_rgba(demo.gl, demo.sprites[i].rgba, demo.sprites[i].width,
                                      demo.sprites[i].height, 0, &demo.sprites[i].texture) != AMBS_OK)
            return 1;
    }
    demo.passes.ambient = &demo.plan;
    demo.passes.blur = &demo.blur;
    demo.passes.composite = &demo.composite;
    apply_controls();
    printf("web_demo: running, %s | %s\n", (const char *)glGetString(GL_RENDERER),
           (const char *)glGetString(GL_VERSION));
    emscripten_set_main_loop(frame, 0, 0);
    return 0;
}
