/* test_gl.c - the GL helpers on a real GL (headless EGL: a GPU driver's
   EGL device, or Mesa's llvmpipe on the surfaceless platform), once on a
   GL 3.3 core context and once on GLES 3.0. Every pass is read back and
   compared with the CPU reference: 8-bit passes byte for byte, the float
   ambient pass within a stated bound, the colour "over" blend within one
   level. The helpers must leave the caller's GL state as they found it.
   No EGL display: the test says so and fails (tests/have.sh skips it first
   where no context can open). Built with emscripten it runs in a browser
   on a WebGL2 context instead (GLES 3.0 only; tests/web/). */
#include <stdlib.h>
/* An allocator that fails on demand: the helpers' allocation failures
   must leave the context as it was. */
static int fail_allocation; /* the fail_allocation-th call from now fails */
static void *test_malloc(size_t n) { return fail_allocation && --fail_allocation == 0 ? NULL : malloc(n); }
#define AMBSHADOW_MALLOC(n) test_malloc(n)
#define AMBSHADOW_FREE(p) free(p)
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "../examples/scene_build.h"
#include "test.h"

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#include <emscripten/html5.h>
#else
#include "../examples/egl_headless.h"
#include <GL/glcorearb.h>
#endif
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- the test's own GL calls ------------------------------------------------ */
#define TEST_GL_FUNCTIONS(X)                                                                  \
    X(PFNGLGETERRORPROC, GetError) X(PFNGLGETSTRINGPROC, GetString)                           \
    X(PFNGLGETINTEGERVPROC, GetIntegerv) X(PFNGLGETBOOLEANVPROC, GetBooleanv)                 \
    X(PFNGLGETFLOATVPROC, GetFloatv) X(PFNGLISENABLEDPROC, IsEnabled) X(PFNGLENABLEPROC, Enable) \
    X(PFNGLDISABLEPROC, Disable) X(PFNGLVIEWPORTPROC, Viewport) X(PFNGLSCISSORPROC, Scissor)   \
    X(PFNGLACTIVETEXTUREPROC, ActiveTexture) X(PFNGLBINDTEXTUREPROC, BindTexture)             \
    X(PFNGLGENTEXTURESPROC, GenTextures) X(PFNGLDELETETEXTURESPROC, DeleteTextures)           \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D) X(PFNGLTEXPARAMETERIPROC, TexParameteri)               \
    X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers) X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers) \
    X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                                              \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)                                    \
    X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus) X(PFNGLREADPIXELSPROC, ReadPixels) \
    X(PFNGLPIXELSTOREIPROC, PixelStorei) X(PFNGLGENBUFFERSPROC, GenBuffers)                   \
    X(PFNGLDELETEBUFFERSPROC, DeleteBuffers) X(PFNGLBINDBUFFERPROC, BindBuffer)               \
    X(PFNGLBUFFERDATAPROC, BufferData) X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)           \
    X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays) X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray) \
    X(PFNGLGENSAMPLERSPROC, GenSamplers) X(PFNGLDELETESAMPLERSPROC, DeleteSamplers)           \
    X(PFNGLBINDSAMPLERPROC, BindSampler) X(PFNGLSAMPLERPARAMETERIPROC, SamplerParameteri)     \
    X(PFNGLCREATESHADERPROC, CreateShader) X(PFNGLSHADERSOURCEPROC, ShaderSource)             \
    X(PFNGLCOMPILESHADERPROC, CompileShader) X(PFNGLCREATEPROGRAMPROC, CreateProgram)         \
    X(PFNGLATTACHSHADERPROC, AttachShader) X(PFNGLLINKPROGRAMPROC, LinkProgram)               \
    X(PFNGLUSEPROGRAMPROC, UseProgram) X(PFNGLDELETEPROGRAMPROC, DeleteProgram)               \
    X(PFNGLDELETESHADERPROC, DeleteShader) X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)   \
    X(PFNGLBLENDEQUATIONSEPARATEPROC, BlendEquationSeparate) X(PFNGLCOLORMASKPROC, ColorMask) \
    X(PFNGLGETPROGRAMIVPROC, GetProgramiv) X(PFNGLCLEARCOLORPROC, ClearColor) X(PFNGLCLEARPROC, Clear)   \
    X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer) X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray) \
    X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation) X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)     \
    X(PFNGLUNIFORM1IPROC, Uniform1i) X(PFNGLUNIFORM1FPROC, Uniform1f) X(PFNGLUNIFORM2FPROC, Uniform2f)          \
    X(PFNGLDRAWARRAYSPROC, DrawArrays) X(PFNGLBLENDEQUATIONPROC, BlendEquation)

/* Desktop GL's own (not in GLES or WebGL2): loaded where they exist. */
#ifdef __EMSCRIPTEN__
#define TEST_GL_DESKTOP_FUNCTIONS(X)
#else
#define TEST_GL_DESKTOP_FUNCTIONS(X) X(PFNGLPOLYGONMODEPROC, PolygonMode) X(PFNGLLOGICOPPROC, LogicOp)
#endif

/* Per draw buffer and per viewport (GL 3.0 / 4.0 / 4.1, GLES 3.2): loaded
   where they exist, called where the version has them (indexed_level). */
#ifdef __EMSCRIPTEN__
#define TEST_GL_INDEXED_FUNCTIONS(X)
#else
#define TEST_GL_INDEXED_FUNCTIONS(X)                                                            \
    X(PFNGLCOLORMASKIPROC, ColorMaski) X(PFNGLENABLEIPROC, Enablei) X(PFNGLDISABLEIPROC, Disablei) \
    X(PFNGLISENABLEDIPROC, IsEnabledi) X(PFNGLGETBOOLEANI_VPROC, GetBooleani_v)                 \
    X(PFNGLGETINTEGERI_VPROC, GetIntegeri_v) X(PFNGLGETFLOATI_VPROC, GetFloati_v)               \
    X(PFNGLBLENDFUNCSEPARATEIPROC, BlendFuncSeparatei)                                          \
    X(PFNGLBLENDEQUATIONSEPARATEIPROC, BlendEquationSeparatei) X(PFNGLVIEWPORTINDEXEDFPROC, ViewportIndexedf)
#endif

#define TEST_GL_MEMBER(type, name) type name;
static struct {
    TEST_GL_FUNCTIONS(TEST_GL_MEMBER) TEST_GL_DESKTOP_FUNCTIONS(TEST_GL_MEMBER) TEST_GL_INDEXED_FUNCTIONS(TEST_GL_MEMBER)
} gl;
static int desktop; /* this context is desktop GL: its extra state is tested too */

/* One GL context at a time: EGL natively, WebGL2 on the page's canvas in a
   browser. */
#ifdef __EMSCRIPTEN__
static EMSCRIPTEN_WEBGL_CONTEXT_HANDLE webgl;
static ambs_gl_proc loader(const char *name) { return (ambs_gl_proc)emscripten_webgl_get_proc_address(name); }
static const char *context_open(int es, char *err, size_t errlen)
{
    EmscriptenWebGLContextAttributes a;
    (void)es;
    emscripten_webgl_init_context_attributes(&a);
    a.majorVersion = 2;
    a.minorVersion = 0;
    webgl = emscripten_webgl_create_context("#canvas", &a);
    if (webgl <= 0 || emscripten_webgl_make_context_current(webgl) != EMSCRIPTEN_RESULT_SUCCESS) {
        snprintf(err, errlen, "no WebGL2 context on #canvas");
        return NULL;
    }
    return "WebGL2";
}
static void context_close(void) { emscripten_webgl_destroy_context(webgl); }
#else
static egl_headless egl;
static ambs_gl_proc loader(const char *name) { return (ambs_gl_proc)eglGetProcAddress(name); }
static const char *context_open(int es, char *err, size_t errlen)
{
    return egl_headless_open(&egl, es, err, errlen) ? egl.platform : NULL;
}
static void context_close(void) { egl_headless_close(&egl); }
#endif

static int load_test_gl(void)
{
#define TEST_GL_LOAD(type, name)                                 \
    gl.name = (type)loader("gl" #name);                          \
    if (!gl.name) {                                              \
        fprintf(stderr, "test_gl: cannot load gl" #name "\n");   \
        return 0;                                                \
    }
    TEST_GL_FUNCTIONS(TEST_GL_LOAD)
#define TEST_GL_LOAD_DESKTOP(type, name) gl.name = (type)loader("gl" #name);
    TEST_GL_DESKTOP_FUNCTIONS(TEST_GL_LOAD_DESKTOP)
    TEST_GL_INDEXED_FUNCTIONS(TEST_GL_LOAD_DESKTOP)
    return 1;
}

#define CHECK_NO_GL_ERROR() CHECK_EQ_INT(gl.GetError(), GL_NO_ERROR)

/* ---- comparison helpers ------------------------------------------------------- */

static size_t count_diff(const unsigned char *a, const unsigned char *b, size_t n, int *max_diff)
{
    size_t i, c = 0;
    *max_diff = 0;
    for (i = 0; i < n; ++i) {
        int d = abs(a[i] - b[i]);
        if (d) ++c;
        if (d > *max_diff) *max_diff = d;
    }
    return c;
}

#define CHECK_SAME_BYTES(what, gpu, cpu, n)                                                  \
    do {                                                                                     \
        int test__max;                                                                       \
        size_t test__c = count_diff(gpu, cpu, n, &test__max);                                \
        if (test__c) fprintf(stderr, "  %s: %zu bytes differ (max %d)\n", what, test__c, test__max); \
        CHECK_EQ_INT(test__c, 0);                                                            \
    } while (0)

/* A caller-owned RGBA8 render target, read back in CPU row order. */
typedef struct target { GLuint tex, fbo; int w, h; } target;

static target target_make(int w, int h)
{
    target t;
    t.w = w;
    t.h = h;
    gl.GenTextures(1, &t.tex);
    gl.BindTexture(GL_TEXTURE_2D, t.tex);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    gl.GenFramebuffers(1, &t.fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, t.tex, 0);
    CHECK_EQ_INT(gl.CheckFramebufferStatus(GL_FRAMEBUFFER), GL_FRAMEBUFFER_COMPLETE);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    return t;
}

static void target_read(const target *t, unsigned char *rgba)
{
    int y;
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, t->fbo);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
    for (y = 0; y < t->h; ++y)
        gl.ReadPixels(0, t->h - 1 - y, t->w, 1, GL_RGBA, GL_UNSIGNED_BYTE, rgba + (size_t)y * (size_t)t->w * 4);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, 0);
}

static void target_free(target *t)
{
    gl.DeleteFramebuffers(1, &t->fbo);
    gl.DeleteTextures(1, &t->tex);
}

static unsigned hash2(unsigned x, unsigned y)
{
    unsigned h = x * 2654435761u ^ (y + 0x9E3779B9u) * 40503u;
    h ^= h >> 15;
    h *= 2246822519u;
    return h ^ (h >> 13);
}

/* ---- one depth map through ambient, blur and composite ------------------------- */

typedef struct pipeline_case {
    const char *name;
    int w, h;
    const unsigned char *depth, *colour; /* CPU order */
    ambs_ambient_params ambient;
    ambs_blur_params blur;
    ambs_composite_params composite;
    int pattern_x, pattern_y; /* interleaved plans: the scroll origin */
    int layer_patterns;       /* nonzero: each layer of the table its own origin too */
} pipeline_case;

/* Layer i's pattern origin in the test cases: small, of both parities. */
static int layer_origin(int i, int axis) { return (int)(hash2((unsigned)i, 40u + (unsigned)axis) % 7u) - 3; }

/* Uploads depth and colour, runs each GL pass and compares each with the
   CPU reference byte for byte. */
static void check_pipeline(ambs_gl *ctx, const pipeline_case *c)
{
    size_t n = (size_t)c->w * (size_t)c->h;
    unsigned char *raw = (unsigned char *)malloc(n), *tmp = (unsigned char *)malloc(n);
    unsigned char *blurred = (unsigned char *)malloc(n), *final_rgba = (unsigned char *)malloc(4 * n);
    unsigned char *gpu = (unsigned char *)malloc(4 * n), *half = (unsigned char *)malloc(n);
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_gl_passes passes;
    target t;
    char what[128];
    size_t i;
    static const unsigned char zero4[4] = {0, 0, 0, 0};
    CHECK(raw && tmp && blurred && final_rgba && gpu && half);
    if (!raw || !tmp || !blurred || !final_rgba || !gpu || !half) return;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &c->ambient), AMBS_OK);
    plan.pattern_x = c->pattern_x;
    plan.pattern_y = c->pattern_y;
    for (i = 0; c->layer_patterns && i < (size_t)plan.layer_count; ++i) {
        plan.layer_pattern_x[i] = layer_origin((int)i, 0);
        plan.layer_pattern_y[i] = layer_origin((int)i, 1);
    }
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &c->blur), AMBS_OK);
    if (plan.half_resolution) { /* the CPU's three calls; half holds the half-size ambient */
        int hw = AMBS_HALF_SIZE(c->w), hh = AMBS_HALF_SIZE(c->h);
        CHECK_EQ_INT(ambs_downsample_u8(ambs_image_make(c->depth, c->w, c->h, 0),
            ambs_image_make(tmp, AMBS_HALF_SIZE(c->w), AMBS_HALF_SIZE(c->h), 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(tmp, hw, hh, 0), ambs_image_make(half, hw, hh, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_upsample_u8(ambs_image_make(half, AMBS_HALF_SIZE(c->w), AMBS_HALF_SIZE(c->h), 0),
            ambs_image_make(c->depth, c->w, c->h, 0), ambs_image_make(raw, c->w, c->h, 0)), AMBS_OK);
    } else {
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(c->depth, c->w, c->h, 0),
            ambs_image_make(raw, c->w, c->h, 0)), AMBS_OK);
    }
    CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(raw, c->w, c->h, 0),
        ambs_image_make(c->depth, c->w, c->h, 0), ambs_image_make(tmp, c->w, c->h, 0),
        ambs_image_make(blurred, c->w, c->h, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_composite(&c->composite, ambs_image_make(c->colour, c->w, c->h, 0),
        ambs_image_make(blurred, c->w, c->h, 0), ambs_image_make(final_rgba, c->w, c->h, 0)), AMBS_OK);

    memset(&passes, 0, sizeof passes);
    passes.ambient = &plan;
    passes.blur = &blur;
    passes.composite = &c->composite;
    CHECK_EQ_INT(ambs_gl_resize(ctx, c->w, c->h), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_DEPTH, c->depth, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_COLOUR, c->colour, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_ambient(ctx, &passes), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_RAW_AMBIENT, gpu, 0), AMBS_OK);
    snprintf(what, sizeof what, "%s %dx%d raw ambient", c->name, c->w, c->h);
    CHECK_SAME_BYTES(what, gpu, raw, n);
    if (plan.half_resolution) {
        size_t hn = (size_t)AMBS_HALF_SIZE(c->w) * (size_t)AMBS_HALF_SIZE(c->h);
        CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_HALF_AMBIENT, gpu, 0), AMBS_OK);
        snprintf(what, sizeof what, "%s %dx%d half-size ambient", c->name, c->w, c->h);
        CHECK_SAME_BYTES(what, gpu, half, hn);
    }
    CHECK_EQ_INT(ambs_gl_blur(ctx, &passes), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_AMBIENT, gpu, 0), AMBS_OK);
    snprintf(what, sizeof what, "%s %dx%d blurred ambient", c->name, c->w, c->h);
    CHECK_SAME_BYTES(what, gpu, blurred, n);
    t = target_make(c->w, c->h);
    passes.target.framebuffer = t.fbo;
    CHECK_EQ_INT(ambs_gl_composite(ctx, &passes), AMBS_OK);
    target_read(&t, gpu);
    snprintf(what, sizeof what, "%s %dx%d composite", c->name, c->w, c->h);
    CHECK_SAME_BYTES(what, gpu, final_rgba, 4 * n);
    /* The three passes in one call give the same frame. */
    CHECK_EQ_INT(ambs_gl_clear(ctx, zero4, 0), AMBS_OK); /* the raw and blurred maps are */
    CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_DEPTH, c->depth, 0), AMBS_OK); /* recomputed */
    CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_COLOUR, c->colour, 0), AMBS_OK);
    memset(gpu, 0, 4 * n);
    CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_AMBIENT, gpu, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_run_passes(ctx, &passes), AMBS_OK);
    target_read(&t, gpu);
    snprintf(what, sizeof what, "%s %dx%d run_passes", c->name, c->w, c->h);
    CHECK_SAME_BYTES(what, gpu, final_rgba, 4 * n);
    /* ambs_gl_show: a one-channel map as grey with alpha 1. */
    CHECK_EQ_INT(ambs_gl_show(ctx, AMBS_GL_DEPTH, &passes.target), AMBS_OK);
    target_read(&t, gpu);
    for (i = 0; i < 4 * n; ++i) final_rgba[i] = i % 4 == 3 ? 255 : c->depth[i / 4];
    snprintf(what, sizeof what, "%s %dx%d show depth", c->name, c->w, c->h);
    CHECK_SAME_BYTES(what, gpu, final_rgba, 4 * n);
    target_free(&t);
    CHECK_NO_GL_ERROR();
    free(raw);
    free(tmp);
    free(blurred);
    free(final_rgba);
    free(gpu);
    free(half);
}

/* The layer spacings the GL path is held to the CPU's bytes at. */
static const int layer_spacings[4] = {1, 16, 64, 128};

/* Depth maps that sit on the model's edges: level steps of 2, 3, 20 and 21
   around a base (just below/above threshold 2.55 and cutoff 20.4), dense
   casters (clamp at 0), noise, and layers at the spacings above. */

static void hard_depth(unsigned char *d, int w, int h, int kind)
{
    static const int steps[] = {0, 2, 3, 20, 21, 1, 19, -3};
    int x, y;
    for (y = 0; y < h; ++y)
        for (x = 0; x < w; ++x) {
            unsigned r = hash2((unsigned)x, (unsigned)y + 77u * (unsigned)kind);
            int v;
            if (kind == 0) v = 100 + steps[(x / 3 + y / 2) % 8];
            else if (kind == 1) v = (x + y) % 7 == 0 ? 0 : 3; /* nearly every sample a maximal caster */
            else if (kind >= 4) { /* layers S apart, S = 1, 16, 64, 128 */
                int sp = layer_spacings[kind - 4];
                v = sp * (int)(hash2((unsigned)x / 4, (unsigned)y / 3) % (unsigned)(255 / sp + 1));
            }
            else v = (int)(r % 256);
            d[(size_t)y * (size_t)w + (size_t)x] = (unsigned char)(v > 255 ? 255 : v);
        }
}

static void test_hard_cases(ambs_gl *ctx)
{
    static const int sizes[][2] = {{1, 1}, {2, 1}, {1, 9}, {17, 5}, {64, 64}, {333, 77}, {5, 300}};
    size_t k;
    int kind;
    static float spiral[2 * AMBS_MAX_SAMPLES];
    for (k = 0; k < AMBS_MAX_SAMPLES; ++k) { /* a golden-angle spiral filling the disc */
        double r = sqrt((k + 0.5) / AMBS_MAX_SAMPLES), a = 2.399963229728653 * (double)k;
        spiral[2 * k] = (float)(r * cos(a));
        spiral[2 * k + 1] = (float)(r * sin(a));
    }
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k)
        for (kind = 0; kind < 8; ++kind) {
            int w = sizes[k][0], h = sizes[k][1];
            size_t n = (size_t)w * (size_t)h, i;
            unsigned char *d = (unsigned char *)malloc(n), *c = (unsigned char *)malloc(4 * n);
            pipeline_case pc;
            static const float dense[2 * AMBS_MAX_SAMPLES] = {0};
            if (!d || !c) return;
            memset(&pc, 0, sizeof pc);
            hard_depth(d, w, h, kind);
            for (i = 0; i < 4 * n; ++i) c[i] = (unsigned char)hash2((unsigned)i, 5u);
            pc.name = kind == 0 ? "threshold/cutoff steps" : kind == 1 ? "dense casters"
                    : kind == 2 ? "noise, layer spacing 37" : kind == 3 ? "largest arrays: 64 samples, blur radius 64"
                    : kind == 4 ? "layer spacing 1" : kind == 5 ? "layer spacing 16"
                    : kind == 6 ? "layer spacing 64" : "layer spacing 128";
            pc.w = w;
            pc.h = h;
            pc.depth = d;
            pc.colour = c;
            pc.ambient = ambs_ambient_default();
            pc.pattern_x = pc.pattern_y = 0;
            if (kind == 1) { /* 64 samples, all one pixel right: sums far past 255 */
                pc.ambient.sample_count = AMBS_MAX_SAMPLES;
                pc.ambient.samples = dense;
                pc.ambient.offset_x = 1.0f;
                pc.ambient.offset_y = 0.0f;
            }
            if (kind == 2) { /* offsets larger than the image: border clamping */
                pc.ambient.spread_x = 40.0f;
                pc.ambient.spread_y = 25.0f;
                pc.ambient.threshold = 0.2f; /* 0.2f*255 lands just above level 51 */
                pc.ambient.cutoff = 0.6f;
                pc.ambient.layer_spacing = 37; /* odd: the 1/256 rounding of 1024 L / S is live */
            }
            if (kind == 3) { /* the largest uniform arrays the shaders declare */
                pc.ambient.sample_count = AMBS_MAX_SAMPLES;
                pc.ambient.samples = spiral;
                pc.ambient.spread_x = pc.ambient.spread_y = 7.0f;
                pc.ambient.cutoff = 0.5f;
            }
            if (kind >= 4) pc.ambient.layer_spacing = layer_spacings[kind - 4];
            pc.blur = ambs_blur_default();
            pc.blur.sigma = kind == 2 ? 4.5f : kind == 3 ? 21.3f : 1.3f; /* 21.3: radius 64 */
            pc.blur.depth_aware = kind != 1 && kind != 3;
            pc.composite = ambs_composite_default();
            if (kind == 2) {
                pc.composite.strength = 0.6f;
                pc.composite.tint[0] = 30;
                pc.composite.tint[1] = 0;
                pc.composite.tint[2] = 90;
            }
            check_pipeline(ctx, &pc);
            free(d);
            free(c);
        }
}

/* The 8-bit ambient's depth window is W + 3 texels a row: at the driver's
   widest maps it cannot be made, and the ambient reads the depth a pixel
   a fetch instead (the uniform program). Both sides of that limit, live
   and prepared: the CPU's bytes. */
static void test_window_limit(ambs_gl *ctx)
{
    GLint max = 0;
    int k, prepared;
    gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
    if (max <= 0 || max > AMBSHADOW_MAX_DIMENSION) return; /* (the library's own limit is smaller) */
    for (k = 0; k < 2; ++k)
        for (prepared = 0; prepared < 2; ++prepared) {
            int w = (int)max - 3 + k, h = 3;
            size_t n = (size_t)w * (size_t)h, i;
            unsigned char *d = (unsigned char *)malloc(n), *c = (unsigned char *)malloc(4 * n);
            pipeline_case pc;
            if (!d || !c) return;
            memset(&pc, 0, sizeof pc);
            hard_depth(d, w, h, 2);
            for (i = 0; i < 4 * n; ++i) c[i] = (unsigned char)hash2((unsigned)i, 7u);
            pc.name = k ? "no depth window (W + 3 > GL_MAX_TEXTURE_SIZE)" : "depth window of GL_MAX_TEXTURE_SIZE";
            pc.w = w;
            pc.h = h;
            pc.depth = d;
            pc.colour = c;
            pc.ambient = ambs_ambient_default(); /* one subset, full size: the window's plan */
            pc.ambient.spread_x = 12.0f;
            pc.blur = ambs_blur_default();
            pc.composite = ambs_composite_default();
            if (prepared) {
                ambs_ambient_plan plan;
                ambs_gl_passes p;
                CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &pc.ambient), AMBS_OK);
                memset(&p, 0, sizeof p);
                p.ambient = &plan;
                CHECK_EQ_INT(ambs_gl_prepare(ctx, &p), AMBS_OK);
            }
            check_pipeline(ctx, &pc);
            free(d);
            free(c);
        }
}

/* A caller's own blur plan need not be symmetric (section 7): weights
   that shift the image a row or a column, a lopsided kernel, plain and
   depth-aware; GL rows run bottom-up, so a pass that reads its taps the
   wrong way round mirrors these and only these. GL == CPU byte for byte. */
static void test_asymmetric_blur(ambs_gl *ctx)
{
    static const int sizes[][2] = {{4, 3}, {37, 23}};
    static const int weights[][7] = {{0, 0, 65536}, {0, 1, 65535}, {3000, 20000, 42536},
                                     {9000, 0, 4000, 30000, 12536, 0, 10000}};
    static const int radius[] = {1, 1, 1, 3};
    size_t s, p;
    int aware, i;
    for (s = 0; s < sizeof sizes / sizeof sizes[0]; ++s)
        for (p = 0; p < sizeof radius / sizeof radius[0]; ++p)
            for (aware = 0; aware < 2; ++aware) {
                int w = sizes[s][0], h = sizes[s][1];
                size_t n = (size_t)w * (size_t)h;
                unsigned char *raw = (unsigned char *)malloc(n), *depth = (unsigned char *)malloc(n);
                unsigned char *tmp = (unsigned char *)malloc(n), *cpu = (unsigned char *)malloc(n);
                unsigned char *gpu = (unsigned char *)malloc(n);
                ambs_blur_plan plan;
                ambs_gl_passes passes;
                if (!raw || !depth || !tmp || !cpu || !gpu) return;
                memset(&plan, 0, sizeof plan);
                memset(&passes, 0, sizeof passes);
                plan.radius = radius[p];
                for (i = 0; i <= 2 * radius[p]; ++i) plan.weight[i] = weights[p][i];
                plan.depth_aware = aware && plan.weight[plan.radius] > 0; /* an aware plan keeps its centre */
                plan.tolerance_levels = 3;
                for (i = 0; i < (int)n; ++i) {
                    raw[i] = (unsigned char)(i / w * 97 + i % w * 31 + hash2((unsigned)i, 9u) % 40);
                    depth[i] = (unsigned char)((i % w / 3 + i / w / 2) % 4 * 5);
                }
                CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(raw, w, h, 0), ambs_image_make(depth, w, h, 0),
                    ambs_image_make(tmp, w, h, 0), ambs_image_make(cpu, w, h, 0)), AMBS_OK);
                passes.blur = &plan;
                CHECK_EQ_INT(ambs_gl_resize(ctx, w, h), AMBS_OK);
                CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_RAW_AMBIENT, raw, 0), AMBS_OK);
                CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_DEPTH, depth, 0), AMBS_OK);
                CHECK_EQ_INT(ambs_gl_blur(ctx, &passes), AMBS_OK);
                CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_AMBIENT, gpu, 0), AMBS_OK);
                if (memcmp(cpu, gpu, n) != 0)
                    printf("  asymmetric blur plan %d (radius %d%s) at %dx%d: GL differs from the CPU\n", (int)p,
                           radius[p], plan.depth_aware ? ", depth-aware" : "", w, h);
                CHECK(memcmp(cpu, gpu, n) == 0);
                free(raw); free(depth); free(tmp); free(cpu); free(gpu);
            }
}

/* Every quality variant with integer arithmetic: the project's sample
   sets, interleaved at several scroll origins, at half resolution, the
   box blur, the named levels; CPU == GL byte for byte. */
static void test_quality_variants(ambs_gl *ctx, int thorough)
{
    static const int all_counts[] = {4, 8, 12, 16, 24, 32, 64}, few_counts[] = {12};
    static const int origins[][2] = {{0, 0}, {1, 0}, {-3, 5}, {2, -1}};
    static const int sizes[][2] = {{1, 1}, {3, 2}, {333, 77}, {61, 37}};
    const int *counts = thorough ? all_counts : few_counts;
    size_t ncounts = thorough ? 7 : 1, k, j, o;
    int q;
    for (k = thorough ? 0 : 3; k < (thorough ? 3u : 4u); ++k) { /* quick: 61x37 alone */
        int w = sizes[k][0], h = sizes[k][1];
        size_t n = (size_t)w * (size_t)h, i;
        unsigned char *d = (unsigned char *)malloc(n), *c = (unsigned char *)malloc(4 * n);
        pipeline_case pc;
        ambs_ambient_plan plan;
        ambs_gl_passes passes;
        if (!d || !c) return;
        hard_depth(d, w, h, 4 + (int)k % 2); /* layers 1 or 16 apart */
        for (i = 0; i < 4 * n; ++i) c[i] = (unsigned char)hash2((unsigned)i, 9u);
        memset(&pc, 0, sizeof pc);
        pc.w = w;
        pc.h = h;
        pc.depth = d;
        pc.colour = c;
        pc.composite = ambs_composite_default();
        for (j = 0; j < ncounts; ++j)
            for (o = thorough ? 0 : 3; o < 4; ++o) { /* plain, interleaved twice, half resolution interleaved */
                pc.name = o == 3 ? "half resolution, interleaved" : o ? "interleaved sample set" : "sample set";
                pc.ambient = ambs_ambient_default();
                pc.ambient.layer_spacing = k % 2 ? 16 : 1;
                pc.ambient.samples = ambs_sample_set(counts[j]);
                pc.ambient.sample_count = counts[j];
                if (o) { /* subsets of N / 4 taps */
                    if (counts[j] % 4) continue;
                    pc.ambient.interleave = 1;
                    pc.ambient.sample_count = counts[j] / 4;
                }
                pc.ambient.half_resolution = o == 3 || (o == 0 && counts[j] == 12);
                pc.pattern_x = origins[o][0];
                pc.pattern_y = origins[o][1];
                pc.blur = ambs_blur_default();
                pc.blur.shape = o == 2 ? AMBS_BLUR_BOX : AMBS_BLUR_GAUSSIAN;
                check_pipeline(ctx, &pc);
            }
        for (q = 0; q < (thorough ? AMBS_QUALITY_COUNT : 0); ++q) {
            pc.name = ambs_quality_name((ambs_quality)q);
            pc.ambient = ambs_ambient_default();
            pc.blur = ambs_blur_default();
            CHECK_EQ_INT(ambs_quality_apply((ambs_quality)q, &pc.ambient, &pc.blur), AMBS_OK);
            pc.pattern_x = 7;
            pc.pattern_y = -2;
            check_pipeline(ctx, &pc);
        }
        if (w > 3) { /* the caller's own depth texture, LINEAR and REPEAT: the passes' sampler overrides both */
            unsigned char *flipped = (unsigned char *)malloc(n), *cpu = (unsigned char *)malloc(n);
            unsigned char *cpu_b = (unsigned char *)malloc(n), *tmp = (unsigned char *)malloc(n), *gpu = (unsigned char *)malloc(n);
            ambs_blur_plan blur;
            ambs_blur_params bp = ambs_blur_default();
            GLuint tex;
            int y;
            if (!flipped || !cpu || !cpu_b || !tmp || !gpu) return;
            for (y = 0; y < h; ++y) memcpy(flipped + (size_t)(h - 1 - y) * (size_t)w, d + (size_t)y * (size_t)w, (size_t)w);
            gl.GenTextures(1, &tex);
            gl.BindTexture(GL_TEXTURE_2D, tex);
            gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
            gl.TexImage2D(GL_TEXTURE_2D, 0, GL_R8, w, h, 0, GL_RED, GL_UNSIGNED_BYTE, flipped);
            gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
            gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
            gl.BindTexture(GL_TEXTURE_2D, 0);
            pc.ambient = ambs_ambient_default();
            pc.ambient.layer_spacing = k % 2 ? 16 : 1;
            pc.ambient.spread_x = 30.0f; /* past the borders: where REPEAT would wrap */
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &pc.ambient), AMBS_OK);
            bp.depth_aware = 1;
            CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(d, w, h, 0), ambs_image_make(cpu, w, h, 0)), AMBS_OK);
            CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(cpu, w, h, 0), ambs_image_make(d, w, h, 0),
                ambs_image_make(tmp, w, h, 0), ambs_image_make(cpu_b, w, h, 0)), AMBS_OK);
            memset(&passes, 0, sizeof passes);
            passes.ambient = &plan;
            passes.blur = &blur;
            passes.depth_texture = tex;
            CHECK_EQ_INT(ambs_gl_resize(ctx, w, h), AMBS_OK);
            CHECK_EQ_INT(ambs_gl_ambient(ctx, &passes), AMBS_OK);
            CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_RAW_AMBIENT, gpu, 0), AMBS_OK);
            CHECK_SAME_BYTES("caller's LINEAR/REPEAT depth texture, raw ambient", gpu, cpu, n);
            CHECK_EQ_INT(ambs_gl_blur(ctx, &passes), AMBS_OK);
            CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_AMBIENT, gpu, 0), AMBS_OK);
            CHECK_SAME_BYTES("caller's LINEAR/REPEAT depth texture, depth-aware blur", gpu, cpu_b, n);
            gl.DeleteTextures(1, &tex);
            free(flipped);
            free(cpu);
            free(cpu_b);
            free(tmp);
            free(gpu);
        }
        /* a half-resolution plan on float depth is refused */
        pc.ambient = ambs_ambient_default();
        pc.ambient.half_resolution = 1;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &pc.ambient), AMBS_OK);
        memset(&passes, 0, sizeof passes);
        passes.ambient = &plan;
        passes.depth_is_float = 1;
        CHECK_EQ_INT(ambs_gl_run_passes(ctx, &passes), AMBS_ERR_BAD_ARGUMENT);
        free(d);
        free(c);
    }
}

/* ---- the scene: sprites on the GPU, then the whole chain ------------------------ */

static void test_scene(ambs_gl *ctx)
{
    enum { W = 800, H = 600 };
    scene s;
    size_t n = (size_t)W * H;
    unsigned char *colour = (unsigned char *)malloc(4 * n), *depth = (unsigned char *)malloc(n);
    unsigned char *gpu = (unsigned char *)malloc(4 * n);
    ambs_sprite sprites[SCENE_MAX_SPRITES];
    int k, max_diff;
    size_t diff;
    pipeline_case pc;
    static const unsigned char black[4] = {0, 0, 0, 0};
    CHECK(colour && depth && gpu && scene_build(&s, W, H));
    if (!colour || !depth || !gpu) return;
    memset(&pc, 0, sizeof pc);
    CHECK_EQ_INT(scene_draw(&s, 37.0, colour, depth), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_resize(ctx, W, H), AMBS_OK);
    for (k = 0; k < s.count; ++k) {
        /* the same sprite structs as the CPU pass, with their textures */
        sprites[k] = s.sprite[k];
        CHECK_EQ_INT(ambs_gl_texture_from_rgba(ctx,
            ambs_image_make(sprites[k].rgba, sprites[k].width, sprites[k].height, sprites[k].stride),
            &sprites[k].texture), AMBS_OK);
    }
    /* Colour and depth in one draw a sprite. */
    CHECK_EQ_INT(ambs_gl_clear(ctx, black, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_draw_sprites(ctx, sprites, s.count, 1), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_DEPTH, gpu, 0), AMBS_OK);
    CHECK_SAME_BYTES("scene depth (colour+depth draw)", gpu, depth, n);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_COLOUR, gpu, 0), AMBS_OK);
    diff = count_diff(gpu, colour, 4 * n, &max_diff);
    printf("  scene colour: GPU blending vs CPU div255: %zu of %zu bytes differ, max %d\n", diff, 4 * n, max_diff);
    CHECK(max_diff <= 1);
    /* Depth only. */
    CHECK_EQ_INT(ambs_gl_clear(ctx, black, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_draw_sprites(ctx, sprites, s.count, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_DEPTH, gpu, 0), AMBS_OK);
    CHECK_SAME_BYTES("scene depth (depth-only draw)", gpu, depth, n);
    for (k = 0; k < s.count; ++k) ambs_gl_delete_texture(ctx, sprites[k].texture);
    CHECK_NO_GL_ERROR();
    /* The rest of the chain on the CPU's depth and colour. */
    pc.name = "scene";
    pc.w = W;
    pc.h = H;
    pc.depth = depth;
    pc.colour = colour;
    pc.ambient = ambs_ambient_seed_shader(W, H);
    pc.blur = ambs_blur_default();
    pc.composite = ambs_composite_default();
    check_pipeline(ctx, &pc);
    pc.blur.depth_aware = 1;
    pc.composite.strength = 0.75f;
    pc.composite.tint[2] = 120;
    check_pipeline(ctx, &pc);
    scene_free(&s);
    free(colour);
    free(depth);
    free(gpu);
}

/* ---- a game's own frame: its background survives, its drawing goes in ------------ */

/* Like a game: its own framebuffer (50x40, a background colour), the
   library's colour target cleared transparent, two sprites (one opaque, one
   at alpha 100), the chain composited OVER into a rectangle of the game's
   framebuffer given top-left, +y down. Against the CPU path doing the same
   on the same bytes: the background exact where nothing was drawn, every
   byte within 1 level (GL blending), exact where alpha is 0 or 255. Then
   the game draws its own background into the library's colour target
   through ambs_gl_framebuffer, and the sprites go over it. */
static void test_caller_frame(ambs_gl *ctx)
{
    enum { W = 40, H = 30, FW = 50, FH = 40, RX = 5, RY = 4 };
    static const unsigned char clear[4] = {0, 0, 0, 0}, bg[4] = {10, 200, 30, 255};
    static unsigned char px_a[8 * 6 * 4], px_b[12 * 5 * 4], colour[W * H * 4], depth[W * H];
    static unsigned char raw[W * H], tmp[W * H], blurred[W * H], frame[FW * FH * 4], got[FW * FH * 4];
    ambs_sprite sp[2];
    ambs_composite_params cp = ambs_composite_default();
    ambs_gl_passes passes;
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_blur_params bp = ambs_blur_default();
    target t;
    int i, x, y, max_diff = 0, exact_bad = 0, outside_bad = 0;
    for (i = 0; i < 8 * 6; ++i) { px_a[4 * i] = 250; px_a[4 * i + 1] = 120; px_a[4 * i + 2] = 40; px_a[4 * i + 3] = 255; }
    for (i = 0; i < 12 * 5; ++i) { px_b[4 * i] = 90; px_b[4 * i + 1] = 60; px_b[4 * i + 2] = 220; px_b[4 * i + 3] = 100; }
    memset(sp, 0, sizeof sp);
    sp[0].rgba = px_a; sp[0].width = 8; sp[0].height = 6; sp[0].x = 10; sp[0].y = 12; sp[0].depth = 12;
    sp[1].rgba = px_b; sp[1].width = 12; sp[1].height = 5; sp[1].x = 14; sp[1].y = 9; sp[1].depth = 16;
    ap.spread_x = ap.spread_y = 4.0f;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
    cp.blend = AMBS_BLEND_OVER;
    memset(colour, 0, sizeof colour);
    memset(depth, 0, sizeof depth);
    CHECK_EQ_INT(ambs_draw_sprites(sp, 2, ambs_image_make(colour, W, H, 0), ambs_image_make(depth, W, H, 0)), AMBS_OK);
    /* GL: the game's framebuffer with its background */
    t = target_make(FW, FH);
    gl.BindFramebuffer(GL_FRAMEBUFFER, t.fbo);
    gl.ClearColor(bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    CHECK_EQ_INT(ambs_gl_resize(ctx, W, H), AMBS_OK);
    for (i = 0; i < 2; ++i)
        CHECK_EQ_INT(ambs_gl_texture_from_rgba(ctx, ambs_image_make(sp[i].rgba, sp[i].width, sp[i].height, 0),
            &sp[i].texture), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_clear(ctx, clear, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_draw_sprites(ctx, sp, 2, 1), AMBS_OK);
    memset(&passes, 0, sizeof passes);
    passes.ambient = &plan;
    passes.blur = &blur;
    passes.composite = &cp;
    passes.target.framebuffer = t.fbo;
    passes.target.fb_width = FW;
    passes.target.fb_height = FH;
    passes.target.x = RX;
    passes.target.y = RY;
    passes.target.width = W;
    passes.target.height = H;
    CHECK_EQ_INT(ambs_gl_run_passes(ctx, &passes), AMBS_OK);
    target_read(&t, got);
    /* CPU: the same frame from the GPU's colour pass (its blending is within
       1 level of the CPU's; the composite's own "over" is what is tested) */
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_COLOUR, colour, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(raw, W, H, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(raw, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(blurred, W, H, 0)), AMBS_OK);
    for (i = 0; i < FW * FH; ++i) memcpy(frame + 4 * i, bg, 4);
    CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(colour, W, H, 0), ambs_image_make(blurred, W, H, 0),
        ambs_image_make(frame + (RY * FW + RX) * 4, W, H, FW * 4)), AMBS_OK);
    for (y = 0; y < FH; ++y)
        for (x = 0; x < FW; ++x) {
            int inside = x >= RX && x < RX + W && y >= RY && y < RY + H, c;
            int a = inside ? colour[((y - RY) * W + (x - RX)) * 4 + 3] : 0;
            for (c = 0; c < 4; ++c) {
                int i4 = (y * FW + x) * 4 + c, d = abs(got[i4] - frame[i4]);
                if (d > max_diff) max_diff = d;
                if ((a == 0 || a == 255) && d) ++exact_bad;
                if (!inside && got[i4] != bg[c]) ++outside_bad;
            }
        }
    printf("  caller's frame, composite over: max %d level(s) from the CPU's \"over\"\n", max_diff);
    CHECK(max_diff <= 1);
    CHECK_EQ_INT(exact_bad, 0);
    CHECK_EQ_INT(outside_bad, 0);
    CHECK(got[((RY + 1) * FW + RX + 1) * 4 + 1] == bg[1]); /* the background shows through */
    /* The game's own drawing into the library's colour target. */
    CHECK(ambs_gl_framebuffer(ctx, AMBS_GL_COLOUR) != 0);
    CHECK_EQ_INT(ambs_gl_framebuffer(ctx, AMBS_GL_DEPTH_F32), 0);
    CHECK_EQ_INT(ambs_gl_clear(ctx, clear, 0), AMBS_OK);
    gl.BindFramebuffer(GL_FRAMEBUFFER, ambs_gl_framebuffer(ctx, AMBS_GL_COLOUR));
    gl.ClearColor(bg[0] / 255.0f, bg[1] / 255.0f, bg[2] / 255.0f, 1.0f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    CHECK_EQ_INT(ambs_gl_draw_sprites(ctx, sp, 2, 1), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_COLOUR, got, 0), AMBS_OK);
    for (i = 0; i < W * H; ++i) memcpy(colour + 4 * i, bg, 4);
    CHECK_EQ_INT(ambs_draw_sprites(sp, 2, ambs_image_make(colour, W, H, 0), ambs_image_make(NULL, W, H, 0)), AMBS_OK);
    {
        int md;
        count_diff(got, colour, (size_t)W * H * 4, &md);
        CHECK(md <= 1);
        CHECK(memcmp(got, bg, 4) == 0);
    }
    for (i = 0; i < 2; ++i) ambs_gl_delete_texture(ctx, sp[i].texture);
    target_free(&t);
    CHECK_NO_GL_ERROR();
}

/* ---- float depth: within rounding of the CPU float path --------------------------- */

static void test_float_path(ambs_gl *ctx)
{
    enum { W = 257, H = 131 };
    static float fd[W * H], fa[W * H];
    static unsigned char want[W * H], gpu[W * H];
    static const int spacings[2] = {AMBS_SEED_LAYER_SPACING, 16};
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    int i, k, max_diff;
    size_t diff;
    for (i = 0; i < W * H; ++i) {
        unsigned r = hash2((unsigned)i, 9u);
        /* layers with jitter: differences near threshold and cutoff in float */
        fd[i] = (float)((r >> 4) % 6) * 0.03f + (float)(r % 1000) * 1e-5f;
    }
    for (k = 0; k < 2; ++k) {
        p.layer_spacing = spacings[k];
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(fd, W, H, 0), ambs_image_make(fa, W, H, 0)), AMBS_OK);
        for (i = 0; i < W * H; ++i) want[i] = (unsigned char)floor((double)fa[i] * 255.0 + 0.5);
        CHECK_EQ_INT(ambs_gl_resize(ctx, W, H), AMBS_OK);
        CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_DEPTH_F32, fd, 0), AMBS_OK);
        {
            ambs_gl_passes fp;
            memset(&fp, 0, sizeof fp);
            fp.ambient = &plan;
            fp.depth_is_float = 1;
            CHECK_EQ_INT(ambs_gl_ambient(ctx, &fp), AMBS_OK);
        }
        CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_RAW_AMBIENT, gpu, 0), AMBS_OK);
        diff = count_diff(gpu, want, (size_t)W * H, &max_diff);
        printf("  float path, layer spacing %d: %zu of %d pixels differ from the CPU float path rounded to 8 bits, max %d\n",
               spacings[k], diff, W * H, max_diff);
        /* The bound: GPU float arithmetic and its float-to-unorm rounding may
           differ from the CPU's only within rounding of a level or of the
           threshold/cutoff comparisons: at most one level, on at most 1% of
           pixels. */
        CHECK(max_diff <= 1);
        CHECK(diff * 100 <= (size_t)W * H);
    }
    CHECK_NO_GL_ERROR();
}

/* ---- live parameters and prepared plans ---------------------------------------------- */

/* A plan whose values move every frame (spread, offset, threshold, cutoff,
   sigma's weights at one radius, the pattern) runs on its structure's
   program with the values as uniforms; a prepared plan on a program with
   them compiled in: the CPU's bytes both ways, frame after frame. */
static void test_live_and_prepared(ambs_gl *ctx)
{
    enum { W = 83, H = 47 };
    static unsigned char depth[W * H], raw[W * H], tmp[W * H], blurred[W * H], gpu[W * H];
    int frame, prepared, v;
    hard_depth(depth, W, H, 2);
    CHECK_EQ_INT(ambs_gl_resize(ctx, W, H), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_DEPTH, depth, 0), AMBS_OK);
    for (v = 0; v < 3; ++v)
        for (prepared = 0; prepared < 2; ++prepared)
            for (frame = 0; frame < 4; ++frame) {
                ambs_ambient_params ap = ambs_ambient_default();
                ambs_blur_params bp = ambs_blur_default();
                ambs_ambient_plan plan;
                ambs_blur_plan blur;
                ambs_gl_passes p;
                char what[96];
                if (v == 1) CHECK_EQ_INT(ambs_quality_apply(AMBS_QUALITY_HIGH, &ap, &bp), AMBS_OK);
                ap.spread_x += 0.9f * (float)frame;
                ap.offset_y -= 0.6f * (float)frame;
                ap.threshold += 0.004f * (float)frame;
                ap.cutoff += 0.03f * (float)frame;
                ap.layer_spacing = v == 2 ? 3 + frame : 4;
                ap.half_resolution = v == 2;
                bp.sigma = 1.7f + 0.1f * (float)frame; /* radius 6 throughout: one structure */
                bp.depth_aware = v == 1;
                CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
                CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
                CHECK_EQ_INT(blur.radius, 6);
                plan.pattern_x = frame;
                plan.pattern_y = 1 - frame;
                if (plan.half_resolution) {
                    static unsigned char half_depth[W * H], half[W * H];
                    CHECK_EQ_INT(ambs_downsample_u8(ambs_image_make(depth, W, H, 0),
                        ambs_image_make(half_depth, AMBS_HALF_SIZE(W), AMBS_HALF_SIZE(H), 0)), AMBS_OK);
                    CHECK_EQ_INT(ambs_ambient_u8(&plan,
                        ambs_image_make(half_depth, AMBS_HALF_SIZE(W), AMBS_HALF_SIZE(H), 0),
                        ambs_image_make(half, AMBS_HALF_SIZE(W), AMBS_HALF_SIZE(H), 0)), AMBS_OK);
                    CHECK_EQ_INT(ambs_upsample_u8(ambs_image_make(half, AMBS_HALF_SIZE(W), AMBS_HALF_SIZE(H), 0),
                        ambs_image_make(depth, W, H, 0), ambs_image_make(raw, W, H, 0)), AMBS_OK);
                } else {
                    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0),
                        ambs_image_make(raw, W, H, 0)), AMBS_OK);
                }
                CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(raw, W, H, 0),
                    ambs_image_make(depth, W, H, 0), ambs_image_make(tmp, W, H, 0),
                    ambs_image_make(blurred, W, H, 0)), AMBS_OK);
                memset(&p, 0, sizeof p);
                p.ambient = &plan;
                p.blur = &blur;
                if (prepared) CHECK_EQ_INT(ambs_gl_prepare(ctx, &p), AMBS_OK);
                CHECK_EQ_INT(ambs_gl_ambient(ctx, &p), AMBS_OK);
                CHECK_EQ_INT(ambs_gl_blur(ctx, &p), AMBS_OK);
                CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_RAW_AMBIENT, gpu, 0), AMBS_OK);
                snprintf(what, sizeof what, "%s plan %d, frame %d, raw", prepared ? "prepared" : "live", v, frame);
                CHECK_SAME_BYTES(what, gpu, raw, (size_t)W * H);
                CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_AMBIENT, gpu, 0), AMBS_OK);
                snprintf(what, sizeof what, "%s plan %d, frame %d, blurred", prepared ? "prepared" : "live", v, frame);
                CHECK_SAME_BYTES(what, gpu, blurred, (size_t)W * H);
            }
    CHECK_EQ_INT(ambs_gl_prepare(NULL, NULL), AMBS_ERR_NULL_POINTER);
    CHECK_NO_GL_ERROR();
}

/* A driver that refuses a specialised program: glShaderSource handed to
   the library replaces the text of every shader of one blur structure
   (radius 9) with text that does not compile. */
#ifdef APIENTRY
#define TEST_APIENTRY APIENTRY
#elif defined(GL_APIENTRY)
#define TEST_APIENTRY GL_APIENTRY
#else
#define TEST_APIENTRY
#endif
static PFNGLSHADERSOURCEPROC real_shader_source;
static int shader_texts; /* how many shaders the library has handed over */
static void TEST_APIENTRY refusing_shader_source(GLuint sh, GLsizei n, const GLchar *const *text, const GLint *len)
{
    static const GLchar *const broken = "this is not GLSL";
    static char copy[32768];
    GLsizei i;
    ++shader_texts;
    for (i = 0; i < n; ++i) {
        size_t k = len && len[i] >= 0 ? (size_t)len[i] : strlen(text[i]);
        if (k >= sizeof copy) k = sizeof copy - 1;
        memcpy(copy, text[i], k);
        copy[k] = 0;
        if (strstr(copy, "#define AMBS_R 9\n")) {
            real_shader_source(sh, 1, &broken, NULL);
            return;
        }
    }
    real_shader_source(sh, n, text, len);
}
static PFNGLDRAWARRAYSPROC real_draw_arrays;
static int draws; /* how many draws the library has made */
static void TEST_APIENTRY counting_draw_arrays(GLenum mode, GLint first, GLsizei count)
{
    ++draws;
    real_draw_arrays(mode, first, count);
}
/* the library's GL: its shader texts refused as above and counted, its draws counted */
static ambs_gl_proc refusing_loader(const char *name)
{
    if (!strcmp(name, "glDrawArrays")) {
        real_draw_arrays = (PFNGLDRAWARRAYSPROC)loader(name);
        return (ambs_gl_proc)counting_draw_arrays;
    }
    if (strcmp(name, "glShaderSource")) return loader(name);
    real_shader_source = (PFNGLSHADERSOURCEPROC)loader(name);
    return (ambs_gl_proc)refusing_shader_source;
}

/* A context of its own on that GL (checked); NULL where none was made */
static ambs_gl *counted_context(void)
{
    ambs_gl_desc desc;
    ambs_gl *ctx = NULL;
    char log[4096];
    memset(&desc, 0, sizeof desc);
    desc.get_proc_address = refusing_loader;
    CHECK_EQ_INT(ambs_gl_create(&ctx, &desc, log, sizeof log), AMBS_OK);
    return ctx;
}

/* That structure's compile fails once and is not tried again: not each
   frame, nor by a second ambs_gl_prepare (which says it failed); the
   uniform program serves with the CPU's bytes, frame after frame, while
   the other structures compile as before. */
static void test_refused_program_remembered(void)
{
    enum { W = 45, H = 29 };
    static unsigned char depth[W * H], raw[W * H], tmp[W * H], blurred[W * H], gpu[W * H];
    ambs_gl *ctx = counted_context();
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_blur_params bp = ambs_blur_default();
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_gl_passes p;
    char what[64];
    int frame, before = 0, first = 0;
    if (!ctx) return;
    hard_depth(depth, W, H, 1);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_resize(ctx, W, H), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_DEPTH, depth, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(raw, W, H, 0)), AMBS_OK);
    memset(&p, 0, sizeof p);
    p.ambient = &plan;
    p.blur = &blur;
    for (frame = 0; frame < 6; ++frame) {
        bp.sigma = frame < 4 ? 2.9f + 0.02f * (float)frame : 1.3f; /* radius 9 (refused), then 4 (compiles) */
        bp.depth_aware = frame == 3;
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        CHECK_EQ_INT(blur.radius, frame < 4 ? 9 : 4);
        CHECK_EQ_INT(ambs_blur_u8_reference(&blur, ambs_image_make(raw, W, H, 0), ambs_image_make(depth, W, H, 0),
                                            ambs_image_make(tmp, W, H, 0), ambs_image_make(blurred, W, H, 0)), AMBS_OK);
        before = shader_texts;
        CHECK_EQ_INT(ambs_gl_ambient(ctx, &p), AMBS_OK);
        CHECK_EQ_INT(ambs_gl_blur(ctx, &p), AMBS_OK);
        CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_AMBIENT, gpu, 0), AMBS_OK);
        snprintf(what, sizeof what, "refused program, frame %d", frame);
        CHECK_SAME_BYTES(what, gpu, blurred, (size_t)W * H);
        if (frame == 0) first = shader_texts - before;
        else if (frame == 1 || frame == 2 || frame == 5) CHECK_EQ_INT(shader_texts - before, 0);
        else CHECK(shader_texts - before > 0); /* a new structure: depth-aware (refused too), radius 4 */
    }
    CHECK(first > 0); /* the refused one was tried, on its first frame */
    bp.sigma = 2.9f;
    bp.depth_aware = 0;
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_prepare(ctx, &p), AMBS_ERR_GL_COMPILE); /* its structure's, remembered as refused */
    before = shader_texts;
    CHECK_EQ_INT(ambs_gl_prepare(ctx, &p), AMBS_ERR_GL_COMPILE);
    CHECK_EQ_INT(shader_texts - before, 0);
    CHECK_EQ_INT(ambs_gl_blur(ctx, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_AMBIENT, gpu, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_u8_reference(&blur, ambs_image_make(raw, W, H, 0), ambs_image_make(depth, W, H, 0),
                                        ambs_image_make(tmp, W, H, 0), ambs_image_make(blurred, W, H, 0)), AMBS_OK);
    CHECK_SAME_BYTES("refused program, prepared", gpu, blurred, (size_t)W * H);
    CHECK_EQ_INT(shader_texts - before, 0);
    ambs_gl_destroy(ctx);
    CHECK_NO_GL_ERROR();
}

/* ambs_gl_resize draws the named levels once with the programs the
   context holds, and compiles none: not even where other structures
   prepared since have pushed some of them out of the cache (a resize a
   frame, a window dragged, would compile them each time). A level's next
   frame compiles what it lacks and gives the CPU's bytes. And a prepare
   between two passes of a frame leaves the maps as they were. */
static void test_resize_compiles_nothing(void)
{
    enum { W = 53, H = 31 };
    static unsigned char depth[W * H], raw[W * H], tmp[W * H], blurred[W * H], gpu[W * H];
    ambs_gl *ctx = counted_context(); /* for its counts (nothing here is refused) */
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_blur_params bp = ambs_blur_default();
    ambs_ambient_plan plan, other;
    ambs_blur_plan blur, other_blur;
    ambs_gl_passes p, q;
    int k, before;
    if (!ctx) return;
    hard_depth(depth, W, H, 1);
    before = shader_texts;
    draws = 0;
    CHECK_EQ_INT(ambs_gl_resize(ctx, W, H), AMBS_OK);
    CHECK_EQ_INT(shader_texts - before, 0);
    CHECK(draws >= 2 * AMBS_QUALITY_COUNT); /* each level's ambient and blur, once */
    draws = 0;
    CHECK_EQ_INT(ambs_gl_resize(ctx, AMBSHADOW_MAX_DIMENSION + 1, H), AMBS_ERR_BAD_SIZE);
    CHECK_EQ_INT(draws, 0); /* a refused size: nothing drawn */
    memset(&p, 0, sizeof p);
    q = p;
    for (k = 0; k < 12; ++k) { /* structures of their own: tap counts and radii no level has */
        ambs_ambient_params op = ambs_ambient_default();
        ambs_blur_params ob = ambs_blur_default();
        op.sample_count = 3 + k;
        ob.sigma = 1.1f + 0.45f * (float)k;
        CHECK_EQ_INT(ambs_ambient_plan_init(&other, &op), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_plan_init(&other_blur, &ob), AMBS_OK);
        if (other_blur.radius == 9) continue; /* the loader refuses those */
        q.ambient = &other;
        q.blur = &other_blur;
        CHECK_EQ_INT(ambs_gl_prepare(ctx, &q), AMBS_OK);
    }
    before = shader_texts;
    CHECK_EQ_INT(ambs_gl_resize(ctx, W + 2, H), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_resize(ctx, W, H), AMBS_OK);
    CHECK_EQ_INT(shader_texts - before, 0);
    CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_DEPTH, depth, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_quality_apply(AMBS_QUALITY_HIGH, &ap, &bp), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(raw, W, H, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(raw, W, H, 0), ambs_image_make(depth, W, H, 0),
                              ambs_image_make(tmp, W, H, 0), ambs_image_make(blurred, W, H, 0)), AMBS_OK);
    p.ambient = &plan;
    p.blur = &blur;
    CHECK_EQ_INT(ambs_gl_ambient(ctx, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_prepare(ctx, &q), AMBS_OK); /* another plan's, between the passes */
    CHECK_EQ_INT(ambs_gl_blur(ctx, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_AMBIENT, gpu, 0), AMBS_OK);
    CHECK_SAME_BYTES("HIGH after the cache let it go, a prepare between its passes", gpu, blurred, (size_t)W * H);
    CHECK_EQ_INT(ambs_gl_prepare(ctx, &q), AMBS_OK); /* after the frame: its maps as they were */
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_AMBIENT, gpu, 0), AMBS_OK);
    CHECK_SAME_BYTES("HIGH's map after a prepare", gpu, blurred, (size_t)W * H);
    ambs_gl_destroy(ctx);
    CHECK_NO_GL_ERROR();
    { /* the cache's order: a plan prepared before a resize stays the newest, so the next plans
         push the levels out before it (a resize that made the levels newest would push it out) */
        ambs_ambient_params op = ambs_ambient_default();
        ambs_blur_params ob = ambs_blur_default();
        ambs_ambient_plan kept_plan;
        ambs_blur_plan kept_blur;
        ctx = counted_context();
        if (!ctx) return;
        CHECK_EQ_INT(ambs_gl_resize(ctx, W, H), AMBS_OK);
        op.sample_count = 5;
        ob.sigma = 1.3f;
        CHECK_EQ_INT(ambs_ambient_plan_init(&kept_plan, &op), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_plan_init(&kept_blur, &ob), AMBS_OK);
        q.ambient = &kept_plan;
        q.blur = &kept_blur;
        CHECK_EQ_INT(ambs_gl_prepare(ctx, &q), AMBS_OK);
        CHECK_EQ_INT(ambs_gl_resize(ctx, W + 1, H), AMBS_OK);
        for (k = 0; k < 3; ++k) { /* three more plans of their own: 12 programs into the 16 places */
            op.sample_count = 6 + k;
            ob.sigma = 1.7f + 0.4f * (float)k;
            CHECK_EQ_INT(ambs_ambient_plan_init(&other, &op), AMBS_OK);
            CHECK_EQ_INT(ambs_blur_plan_init(&other_blur, &ob), AMBS_OK);
            q.ambient = &other;
            q.blur = &other_blur;
            CHECK_EQ_INT(ambs_gl_prepare(ctx, &q), AMBS_OK);
        }
        q.ambient = &kept_plan;
        q.blur = &kept_blur;
        before = shader_texts;
        CHECK_EQ_INT(ambs_gl_prepare(ctx, &q), AMBS_OK);
        CHECK_EQ_INT(shader_texts - before, 0);
        ambs_gl_destroy(ctx);
        CHECK_NO_GL_ERROR();
    }
}

/* ---- sprite sheets, flips, and a game's own sprite shader ---------------------------- */

/* The test's own program from two shaders' text, linked (checked); the
   attributes a_pos and a_texel, where it has them, at locations 0 and 1. */
static GLuint link_program(const char *vs, const char *fs)
{
    GLuint p = gl.CreateProgram(), v = gl.CreateShader(GL_VERTEX_SHADER), f = gl.CreateShader(GL_FRAGMENT_SHADER);
    GLint ok = 0;
    gl.ShaderSource(v, 1, &vs, NULL);
    gl.ShaderSource(f, 1, &fs, NULL);
    gl.CompileShader(v);
    gl.CompileShader(f);
    gl.AttachShader(p, v);
    gl.AttachShader(p, f);
    gl.BindAttribLocation(p, 0, "a_pos");
    gl.BindAttribLocation(p, 1, "a_texel");
    gl.LinkProgram(p);
    gl.DeleteShader(v);
    gl.DeleteShader(f);
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    CHECK(ok);
    return p;
}

/* A game's vertex shader: quads in screen pixels (+y down) with the image
   texel at each corner; the fragment shader is the library's
   AMBS_GL_FS_GAME_SPRITE, as a game would copy it. */
static GLuint game_sprite_program(int es)
{
    static const char vs_body[] =
        "in vec2 a_pos;\nin vec2 a_texel;\nuniform vec2 u_screen;\nout vec2 v_texel;\n"
        "void main() {\n    v_texel = a_texel;\n"
        "    gl_Position = vec4(a_pos.x * 2.0 / u_screen.x - 1.0, 1.0 - a_pos.y * 2.0 / u_screen.y, 0.0, 1.0);\n}\n";
    const char *version = es ? "#version 300 es\n" : "#version 330 core\n";
    char vs[1024], fs[4096];
    snprintf(vs, sizeof vs, "%s%s", version, vs_body);
    CHECK(ambs_gl_shader_text(AMBS_GL_FS_GAME_SPRITE, es ? "#version 300 es" : "#version 330 core", fs, sizeof fs) < (int)sizeof fs);
    return link_program(vs, fs);
}

/* The same sprites drawn by the CPU (into cpu_c, cpu_d) and by GL over
   one clear colour and depth, GL's colour read back into gl_c. */
static void draw_cpu_and_gl(ambs_gl *ctx, const ambs_sprite *sp, int n, int w, int h, const unsigned char clear[4],
                            unsigned char clear_depth, unsigned char *cpu_c, unsigned char *cpu_d, unsigned char *gl_c)
{
    int i;
    CHECK_EQ_INT(ambs_gl_resize(ctx, w, h), AMBS_OK);
    for (i = 0; i < w * h; ++i) memcpy(cpu_c + 4 * i, clear, 4);
    memset(cpu_d, clear_depth, (size_t)w * h);
    CHECK_EQ_INT(ambs_draw_sprites(sp, n, ambs_image_make(cpu_c, w, h, 0), ambs_image_make(cpu_d, w, h, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_clear(ctx, clear, clear_depth), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_draw_sprites(ctx, sp, n, 1), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_COLOUR, gl_c, 0), AMBS_OK);
}

/* Translucent sprites stacked: each GPU blend rounds once, so a pixel
   that k translucent sprites (0 < alpha < 255) covered may be k levels
   from the CPU's div255 (the error of the colour beneath carries on,
   scaled by 1 - alpha); opaque and transparent ones exactly. Four
   sprites, each a column further right, so that the pixels see 0..4 of
   them; alphas on both sides of 128 and the extremes. */
static void test_stacked_translucent(ambs_gl *ctx)
{
    enum { W = 40, H = 6, SW = 16, N = 4 };
    static const unsigned char alphas[N] = {200, 127, 128, 1};
    static unsigned char px[N][SW * H * 4], cpu_c[W * H * 4], cpu_d[W * H], gl_c[W * H * 4];
    static const unsigned char clear[4] = {90, 10, 250, 255};
    ambs_sprite sp[N];
    int i, k, x, y, c, worst[N + 1] = {0}, bad = 0;
    for (k = 0; k < N; ++k) {
        for (i = 0; i < SW * H; ++i) {
            const unsigned h = hash2((unsigned)i, 40u + (unsigned)k);
            px[k][4 * i] = (unsigned char)h, px[k][4 * i + 1] = (unsigned char)(h >> 8);
            px[k][4 * i + 2] = (unsigned char)(h >> 16), px[k][4 * i + 3] = alphas[k];
        }
        memset(&sp[k], 0, sizeof sp[k]);
        sp[k].rgba = px[k];
        sp[k].width = SW;
        sp[k].height = H;
        sp[k].x = 6 * k;
        sp[k].depth = (unsigned char)(50 * k + 20);
        CHECK_EQ_INT(ambs_gl_texture_from_rgba(ctx, ambs_image_make(px[k], SW, H, 0), &sp[k].texture), AMBS_OK);
    }
    draw_cpu_and_gl(ctx, sp, N, W, H, clear, 0, cpu_c, cpu_d, gl_c);
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) {
            int over = 0; /* the translucent sprites on this pixel (all of them are) */
            for (k = 0; k < N; ++k) over += x >= sp[k].x && x < sp[k].x + SW;
            for (c = 0; c < 4; ++c) {
                const int d = abs((int)gl_c[4 * (y * W + x) + c] - (int)cpu_c[4 * (y * W + x) + c]);
                if (d > worst[over]) worst[over] = d;
                bad += d > over;
            }
        }
    printf("  stacked translucent sprites: colour at most %d, %d, %d, %d, %d level(s) from the CPU under 0..4 of them\n",
           worst[0], worst[1], worst[2], worst[3], worst[4]);
    CHECK_EQ_INT(bad, 0);
    for (k = 0; k < N; ++k) ambs_gl_delete_texture(ctx, sp[k].texture);
    CHECK_NO_GL_ERROR();
}

/* Sheet cells, flipped every way, partly off screen: ambs_gl_draw_sprites
   gives the CPU's depth exactly and its colour within GPU blending's one
   level (exactly where alpha is 0 or 255); a game's own shader drawing the
   same sprites into ambs_gl_sprite_framebuffer gives ambs_gl_draw_sprites's
   bytes, colour and depth. */
static void test_sprite_sheets(ambs_gl *ctx, int es)
{
    enum { W = 40, H = 30, SW = 16, SH = 12, N = 6 };
    static unsigned char sheet[SW * SH * 4], cpu_c[W * H * 4], cpu_d[W * H], gl_c[W * H * 4], gl_d[W * H];
    static unsigned char own_c[W * H * 4], own_d[W * H];
    static const unsigned char clear[4] = {20, 40, 60, 255};
    ambs_sprite sp[N];
    unsigned int tex = 0;
    float quads[N * 6 * 4];
    GLuint prog, vao, vbo;
    int i, k, max_diff;
    size_t diff;
    for (i = 0; i < SW * SH * 4; ++i) sheet[i] = (unsigned char)hash2((unsigned)i, 21u);
    for (i = 0; i < SW * SH; ++i) sheet[4 * i + 3] = (unsigned char)(i % 5 == 0 ? 0 : i % 7 == 0 ? 90 : 255);
    CHECK_EQ_INT(ambs_gl_texture_from_rgba(ctx, ambs_image_make(sheet, SW, SH, 0), &tex), AMBS_OK);
    for (i = 0; i < N; ++i) {
        memset(&sp[i], 0, sizeof sp[i]);
        sp[i].rgba = sheet;
        sp[i].texture = tex;
        sp[i].width = SW;
        sp[i].height = SH;
        sp[i].src_x = 4 * (i % 3);
        sp[i].src_y = 3 * (i % 2);
        sp[i].src_width = 5 + i % 2;
        sp[i].src_height = 7 + i % 3;
        sp[i].flip = i % 4;
        sp[i].x = i == 5 ? -3 : 6 * i;
        sp[i].y = i == 4 ? H - 4 : 3 + 2 * i;
        sp[i].depth = (unsigned char)(40 * i + 30);
    }
    draw_cpu_and_gl(ctx, sp, N, W, H, clear, 5, cpu_c, cpu_d, gl_c);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_DEPTH, gl_d, 0), AMBS_OK);
    CHECK_SAME_BYTES("sheet cells and flips, depth", gl_d, cpu_d, (size_t)W * H);
    diff = count_diff(gl_c, cpu_c, (size_t)W * H * 4, &max_diff);
    CHECK(max_diff <= 1);
    printf("  sheet cells and flips: colour %zu bytes within 1 of the CPU (GPU blending of alpha 90)\n", diff);
    /* the game's own renderer: one quad a sprite, two triangles */
    for (i = 0; i < N; ++i) {
        float x0 = (float)sp[i].x, y0 = (float)sp[i].y, x1 = x0 + (float)sp[i].src_width, y1 = y0 + (float)sp[i].src_height;
        float u0 = (float)sp[i].src_x, v0 = (float)sp[i].src_y;
        float u1 = u0 + (float)sp[i].src_width, v1 = v0 + (float)sp[i].src_height, t;
        float corner[6][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 0}, {1, 1}, {0, 1}};
        if (sp[i].flip & AMBS_FLIP_X) t = u0, u0 = u1, u1 = t;
        if (sp[i].flip & AMBS_FLIP_Y) t = v0, v0 = v1, v1 = t;
        for (k = 0; k < 6; ++k) {
            float *q = quads + (i * 6 + k) * 4;
            q[0] = corner[k][0] ? x1 : x0;
            q[1] = corner[k][1] ? y1 : y0;
            q[2] = corner[k][0] ? u1 : u0;
            q[3] = corner[k][1] ? v1 : v0;
        }
    }
    prog = game_sprite_program(es);
    gl.GenVertexArrays(1, &vao);
    gl.BindVertexArray(vao);
    gl.GenBuffers(1, &vbo);
    gl.BindBuffer(GL_ARRAY_BUFFER, vbo);
    gl.BufferData(GL_ARRAY_BUFFER, (GLsizeiptr)sizeof quads, quads, GL_STATIC_DRAW);
    gl.VertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 16, (const void *)0);
    gl.VertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, 16, (const void *)8);
    gl.EnableVertexAttribArray(0);
    gl.EnableVertexAttribArray(1);
    CHECK_EQ_INT(ambs_gl_clear(ctx, clear, 5), AMBS_OK);
    CHECK(ambs_gl_sprite_framebuffer(ctx) != 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, ambs_gl_sprite_framebuffer(ctx));
    gl.Viewport(0, 0, W, H);
    gl.Enable(GL_BLEND); /* the manual's blending, section 4 */
    gl.BlendEquation(GL_FUNC_ADD);
    gl.BlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    gl.UseProgram(prog);
    gl.ActiveTexture(GL_TEXTURE0);
    gl.BindTexture(GL_TEXTURE_2D, tex);
    gl.Uniform1i(gl.GetUniformLocation(prog, "u_image"), 0);
    gl.Uniform2f(gl.GetUniformLocation(prog, "u_screen"), (float)W, (float)H);
    for (i = 0; i < N; ++i) { /* one draw a sprite: its layer is a uniform */
        gl.Uniform1f(gl.GetUniformLocation(prog, "u_layer"), (float)sp[i].depth / 255.0f);
        gl.DrawArrays(GL_TRIANGLES, i * 6, 6);
    }
    gl.Disable(GL_BLEND);
    gl.BlendFuncSeparate(GL_ONE, GL_ZERO, GL_ONE, GL_ZERO);
    gl.UseProgram(0);
    gl.BindVertexArray(0);
    gl.BindBuffer(GL_ARRAY_BUFFER, 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_COLOUR, own_c, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_DEPTH, own_d, 0), AMBS_OK);
    CHECK_SAME_BYTES("a game's own sprite shader, colour", own_c, gl_c, (size_t)W * H * 4);
    CHECK_SAME_BYTES("a game's own sprite shader, depth", own_d, gl_d, (size_t)W * H);
    gl.DeleteBuffers(1, &vbo);
    gl.DeleteVertexArrays(1, &vao);
    gl.DeleteProgram(prog);
    ambs_gl_delete_texture(ctx, tex);
    CHECK_NO_GL_ERROR();
}

/* ---- layer tables: the CPU's bytes ------------------------------------------------ */

/* Maps of layers from a game's own depths (evenly and unevenly spaced, many
   layers), through every 8-bit variant (plain, interleaved, half
   resolution, depth-aware blur), one table after another (the table's
   texture changes between calls); then the float path within its bound. */
static void test_layer_tables(ambs_gl *ctx)
{
    enum { W = 97, H = 41 };
    static const unsigned char even[5] = {10, 60, 110, 160, 210}, uneven[5] = {0, 30, 100, 180, 250};
    static const unsigned char many[12] = {3, 9, 40, 41, 42, 90, 130, 131, 180, 200, 230, 255};
    static const struct { const unsigned char *layers; int count; } tables[3] = {{even, 5}, {uneven, 5}, {many, 12}};
    static unsigned char depth[W * H], colour[W * H * 4], want[W * H], gpu[W * H];
    static float fd[W * H], fa[W * H];
    int t, v, i, max_diff;
    size_t diff;
    for (i = 0; i < W * H * 4; ++i) colour[i] = (unsigned char)hash2((unsigned)i, 5u);
    for (t = 0; t < 3; ++t) {
        for (i = 0; i < W * H; ++i) /* blocks of layers, with depths between them on some */
            depth[i] = tables[t].layers[hash2((unsigned)(i % W / 4), (unsigned)(i / W / 3) + (unsigned)t) % (unsigned)tables[t].count] +
                       (unsigned char)(i % 17 == 0 && tables[t].layers[0] < 200 ? 1 : 0);
        for (v = 0; v < 6; ++v) {
            static const char *const names[6] = {"layer table", "layer table, interleaved", "layer table, half resolution",
                                                 "layer table, depth-aware blur", "layer table, interleaved, an origin a layer",
                                                 "layer table, interleaved at half resolution, an origin a layer"};
            pipeline_case pc;
            memset(&pc, 0, sizeof pc);
            pc.name = names[v];
            pc.w = W;
            pc.h = H;
            pc.depth = depth;
            pc.colour = colour;
            pc.ambient = ambs_ambient_default();
            pc.blur = ambs_blur_default();
            pc.composite = ambs_composite_default();
            if (v == 1 || v >= 4) CHECK_EQ_INT(ambs_quality_apply(AMBS_QUALITY_MEDIUM, &pc.ambient, &pc.blur), AMBS_OK);
            pc.ambient.half_resolution = v == 2 || v == 5;
            pc.layer_patterns = v >= 4;
            pc.blur.depth_aware = v == 3;
            pc.blur.layers = tables[t].layers; /* the blur's tolerance below the table's gaps */
            pc.blur.layer_count = tables[t].count;
            pc.ambient.cutoff = 0.25f;
            pc.ambient.layers = tables[t].layers;
            pc.ambient.layer_count = tables[t].count;
            pc.pattern_x = t;
            pc.pattern_y = v;
            check_pipeline(ctx, &pc);
        }
        for (v = 0; v < 2; ++v) { /* the float path on the same depths as floats; interleaved, an origin a layer */
            ambs_ambient_params p = ambs_ambient_default();
            ambs_ambient_plan plan;
            ambs_gl_passes fp;
            if (v) CHECK_EQ_INT(ambs_quality_apply(AMBS_QUALITY_MEDIUM, &p, NULL), AMBS_OK);
            p.cutoff = 0.25f;
            p.layers = tables[t].layers;
            p.layer_count = tables[t].count;
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
            for (i = 0; v && i < plan.layer_count; ++i) {
                plan.layer_pattern_x[i] = layer_origin(i, 0);
                plan.layer_pattern_y[i] = layer_origin(i, 1);
            }
            for (i = 0; i < W * H; ++i) fd[i] = (float)depth[i] / 255.0f;
            CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(fd, W, H, 0), ambs_image_make(fa, W, H, 0)), AMBS_OK);
            for (i = 0; i < W * H; ++i) want[i] = (unsigned char)floor((double)fa[i] * 255.0 + 0.5);
            CHECK_EQ_INT(ambs_gl_resize(ctx, W, H), AMBS_OK);
            CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_DEPTH_F32, fd, 0), AMBS_OK);
            memset(&fp, 0, sizeof fp);
            fp.ambient = &plan;
            fp.depth_is_float = 1;
            CHECK_EQ_INT(ambs_gl_ambient(ctx, &fp), AMBS_OK);
            CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_RAW_AMBIENT, gpu, 0), AMBS_OK);
            diff = count_diff(gpu, want, (size_t)W * H, &max_diff);
            {   /* layers' whole levels make many ambients land on exact halves of a
                   level (n taps of cutoff 0.25 = 63.75 levels), where the GPU's
                   conversion to 8 bits may round either way: the other
                   differences are what the bound holds to */
                size_t off_half = 0;
                for (i = 0; i < W * H; ++i) {
                    double x = (double)fa[i] * 255.0, frac = x - floor(x);
                    off_half += gpu[i] != want[i] && fabs(frac - 0.5) > 1e-4;
                }
                printf("  float path, layer table %d%s: %zu of %d pixels differ from the CPU float path rounded to 8 bits, "
                       "max %d; %zu not on a half level\n", t, v ? ", interleaved, an origin a layer" : "", diff, W * H,
                       max_diff, off_half);
                CHECK(max_diff <= 1); /* the float path's bound (test_float_path) */
                CHECK(off_half * 100 <= (size_t)W * H);
            }
        }
    }
    {   /* the game trial's tie: 129 sits exactly the threshold (0.6375 layers)
           below 180; the GPU must map it with the CPU's operations */
        static float tie[16 * 16], tie_a[16 * 16];
        static unsigned char tie_gpu[16 * 16];
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan;
        ambs_gl_passes fp;
        int d;
        p.layers = uneven;
        p.layer_count = 5;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        for (i = 0; i < 16 * 16; ++i) tie[i] = 180.0f / 255.0f;
        tie[8 * 16 + 8] = 129.0f / 255.0f;
        CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(tie, 16, 16, 0),
            ambs_image_make(tie_a, 16, 16, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_gl_resize(ctx, 16, 16), AMBS_OK);
        CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_DEPTH_F32, tie, 0), AMBS_OK);
        memset(&fp, 0, sizeof fp);
        fp.ambient = &plan;
        fp.depth_is_float = 1;
        CHECK_EQ_INT(ambs_gl_ambient(ctx, &fp), AMBS_OK);
        CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_RAW_AMBIENT, tie_gpu, 0), AMBS_OK);
        d = abs((int)tie_gpu[8 * 16 + 8] - (int)floor((double)tie_a[8 * 16 + 8] * 255.0 + 0.5));
        CHECK(d <= 1);
    }
    CHECK_NO_GL_ERROR();
}

/* ---- the caller's GL state -------------------------------------------------------- */

typedef struct gl_snapshot { GLint v[128]; GLboolean mask[4]; GLfloat clear[4]; int n; } gl_snapshot;

/* What this context sets per draw buffer and per viewport: 0 nothing (GLES
   3.0, WebGL2), 1 masks and blending (GL 3.0), 2 blend functions too (GL
   4.0, GLES 3.2), 3 viewports and scissor tests too (GL 4.1). */
#ifndef __EMSCRIPTEN__
static int indexed_level(void)
{
    const char *v = (const char *)gl.GetString(GL_VERSION);
    const int at = ambs__gl_version10(v); /* held to real strings in test_gl_version */
    if (strstr(v, "OpenGL ES ")) return at >= 32 ? 2 : 0;
    return at >= 41 ? 3 : at >= 40 ? 2 : at >= 30 ? 1 : 0;
}
#endif

/* The version the state save reads from GL_VERSION, on drivers' own
   strings (hand-read) */
static void test_gl_version(void)
{
    static const struct { const char *version; int want; } cases[] = {
        {"4.6.0 NVIDIA 535.54.03", 46}, {"4.5 (Core Profile) Mesa 22.3.6", 45},
        {"3.3 (Compatibility Profile) Mesa 23.0.4", 33}, {"4.6.0 - Build 31.0.101.4502", 46},
        {"4.1 Metal - 83.1", 41}, {"OpenGL ES 3.2 NVIDIA 535.54.03", 32}, {"OpenGL ES 3.2 Mesa 22.3.6", 32},
        {"OpenGL ES 3.0 (WebGL 2.0 (OpenGL ES 3.0 Chromium))", 30},
        {"OpenGL ES 3.1 (ANGLE 2.1.0 git hash: 1a2b3c4d)", 31}, {"OpenGL 4.6", 0}, {"", 0}, {NULL, 0}};
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        if (ambs__gl_version10(cases[i].version) != cases[i].want)
            fprintf(stderr, "  GL_VERSION \"%s\": %d, not %d\n", cases[i].version ? cases[i].version : "(null)",
                    ambs__gl_version10(cases[i].version), cases[i].want);
        CHECK_EQ_INT(ambs__gl_version10(cases[i].version), cases[i].want);
    }
}

/* The caller's own state at draw buffers 1 and 2 and viewports 1 and 2
   (hostile: masks, blending and viewports unlike the first's) or back to
   GL's defaults (0). */
static void indexed_state(int hostile)
{
#ifndef __EMSCRIPTEN__
    const int level = indexed_level();
    GLuint i;
    for (i = 1; level >= 1 && i <= 2; ++i) {
        gl.ColorMaski(i, hostile ? GL_FALSE : GL_TRUE, GL_TRUE, hostile && i == 2 ? GL_FALSE : GL_TRUE, GL_TRUE);
        if (hostile && i == 1) gl.Enablei(GL_BLEND, i);
        else gl.Disablei(GL_BLEND, i);
        if (level >= 2) {
            gl.BlendFuncSeparatei(i, hostile ? GL_SRC_COLOR : GL_ONE, hostile ? GL_DST_COLOR : GL_ZERO, GL_ONE,
                                  hostile ? GL_SRC_ALPHA : GL_ZERO);
            gl.BlendEquationSeparatei(i, hostile ? GL_MAX : GL_FUNC_ADD, hostile ? GL_MIN : GL_FUNC_ADD);
        }
        if (level >= 3) {
            gl.ViewportIndexedf(i, hostile ? 2.0f * (float)i : 0.0f, 1.0f, hostile ? 9.0f : 1.0f, 7.0f);
            if (hostile && i == 2) gl.Enablei(GL_SCISSOR_TEST, i);
            else gl.Disablei(GL_SCISSOR_TEST, i);
        }
    }
#else
    (void)hostile;
#endif
}

static void snapshot(gl_snapshot *s)
{
    static const GLenum single[] = {
        GL_CURRENT_PROGRAM, GL_DRAW_FRAMEBUFFER_BINDING, GL_READ_FRAMEBUFFER_BINDING, GL_ACTIVE_TEXTURE,
        GL_VERTEX_ARRAY_BINDING, GL_ARRAY_BUFFER_BINDING, GL_ELEMENT_ARRAY_BUFFER_BINDING,
        GL_PIXEL_UNPACK_BUFFER_BINDING, GL_PIXEL_PACK_BUFFER_BINDING, GL_UNPACK_ALIGNMENT,
        GL_UNPACK_ROW_LENGTH, GL_UNPACK_SKIP_ROWS, GL_UNPACK_SKIP_PIXELS, GL_UNPACK_IMAGE_HEIGHT,
        GL_UNPACK_SKIP_IMAGES, GL_PACK_ALIGNMENT, GL_PACK_ROW_LENGTH, GL_PACK_SKIP_ROWS,
        GL_PACK_SKIP_PIXELS, GL_BLEND_SRC_RGB, GL_BLEND_DST_RGB, GL_BLEND_SRC_ALPHA, GL_BLEND_DST_ALPHA,
        GL_BLEND_EQUATION_RGB, GL_BLEND_EQUATION_ALPHA};
    static const GLenum caps[] = {GL_BLEND, GL_DEPTH_TEST, GL_SCISSOR_TEST, GL_STENCIL_TEST,
                                  GL_CULL_FACE, GL_DITHER, GL_RASTERIZER_DISCARD};
    GLint active;
    size_t i;
    int u;
    memset(s, 0, sizeof *s);
    for (i = 0; i < sizeof single / sizeof single[0]; ++i) gl.GetIntegerv(single[i], &s->v[s->n++]);
    for (i = 0; i < sizeof caps / sizeof caps[0]; ++i) s->v[s->n++] = gl.IsEnabled(caps[i]);
    gl.GetIntegerv(GL_VIEWPORT, &s->v[s->n]);
    s->n += 4;
    gl.GetIntegerv(GL_SCISSOR_BOX, &s->v[s->n]);
    s->n += 4;
    gl.GetIntegerv(GL_ACTIVE_TEXTURE, &active);
    for (u = 0; u < 4; ++u) {
        gl.ActiveTexture((GLenum)(GL_TEXTURE0 + u));
        gl.GetIntegerv(GL_TEXTURE_BINDING_2D, &s->v[s->n++]);
        gl.GetIntegerv(GL_SAMPLER_BINDING, &s->v[s->n++]);
    }
    gl.ActiveTexture((GLenum)active);
    gl.GetBooleanv(GL_COLOR_WRITEMASK, s->mask);
    gl.GetFloatv(GL_COLOR_CLEAR_VALUE, s->clear);
#ifndef __EMSCRIPTEN__
    {
        const int level = indexed_level();
        GLuint b;
        for (b = 1; level >= 1 && b <= 2; ++b) {
            GLboolean m[4];
            GLfloat vp[4];
            int k;
            gl.GetBooleani_v(GL_COLOR_WRITEMASK, b, m);
            for (k = 0; k < 4; ++k) s->v[s->n++] = m[k];
            s->v[s->n++] = gl.IsEnabledi(GL_BLEND, b);
            if (level >= 2) {
                static const GLenum blend[] = {GL_BLEND_SRC_RGB, GL_BLEND_DST_RGB, GL_BLEND_SRC_ALPHA,
                                               GL_BLEND_DST_ALPHA, GL_BLEND_EQUATION_RGB, GL_BLEND_EQUATION_ALPHA};
                for (k = 0; k < 6; ++k) gl.GetIntegeri_v(blend[k], b, &s->v[s->n++]);
            }
            if (level >= 3) {
                gl.GetFloati_v(GL_VIEWPORT, b, vp);
                for (k = 0; k < 4; ++k) s->v[s->n++] = (GLint)vp[k];
                s->v[s->n++] = gl.IsEnabledi(GL_SCISSOR_TEST, b);
            }
        }
    }
#endif
    CHECK(s->n <= (int)(sizeof s->v / sizeof s->v[0]));
#ifndef __EMSCRIPTEN__
    if (desktop) {
        static const GLenum store[] = {GL_UNPACK_SWAP_BYTES, GL_UNPACK_LSB_FIRST, GL_PACK_SWAP_BYTES,
                                       GL_PACK_LSB_FIRST, GL_LOGIC_OP_MODE};
        for (i = 0; i < sizeof store / sizeof store[0]; ++i) gl.GetIntegerv(store[i], &s->v[s->n++]);
        s->v[s->n++] = gl.IsEnabled(GL_COLOR_LOGIC_OP);
        gl.GetIntegerv(GL_POLYGON_MODE, &s->v[s->n]);
        s->n += 2;
    }
#endif
}

static GLuint tiny_program(int es)
{
    const char *vs = es ? "#version 300 es\nvoid main() { gl_Position = vec4(0.0); }\n"
                        : "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n";
    const char *fs = es ? "#version 300 es\nprecision mediump float;\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n"
                        : "#version 330 core\nout vec4 o;\nvoid main() { o = vec4(1.0); }\n";
    return link_program(vs, fs);
}

/* The state a game might have when it calls the helpers: everything away
   from the defaults, including what would break a pass (a mipmapping
   sampler, a bound unpack buffer, colour writes masked, rasterizer discard). */
typedef struct caller_state { GLuint program, tex[4], sampler, vao, vbo, ebo, unpack, pack; target draw, read; } caller_state;

/* Desktop GL's own state, hostile (1: bytes swapped in transfers, an
   inverting logic op, outlines only) or back to GL's defaults (0). */
static void desktop_state(int hostile)
{
#ifndef __EMSCRIPTEN__
    if (!desktop) return;
    gl.PixelStorei(GL_UNPACK_SWAP_BYTES, hostile);
    gl.PixelStorei(GL_UNPACK_LSB_FIRST, hostile);
    gl.PixelStorei(GL_PACK_SWAP_BYTES, hostile);
    gl.PixelStorei(GL_PACK_LSB_FIRST, hostile);
    if (hostile) gl.Enable(GL_COLOR_LOGIC_OP);
    else gl.Disable(GL_COLOR_LOGIC_OP);
    gl.LogicOp(hostile ? GL_INVERT : GL_COPY);
    gl.PolygonMode(GL_FRONT_AND_BACK, hostile ? GL_LINE : GL_FILL);
#else
    (void)hostile;
#endif
}

static void set_caller_state(caller_state *c, int es)
{
    int u;
    c->program = tiny_program(es);
    gl.UseProgram(c->program);
    c->draw = target_make(8, 8);
    c->read = target_make(8, 8);
    gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, c->draw.fbo);
    gl.BindFramebuffer(GL_READ_FRAMEBUFFER, c->read.fbo);
    gl.Viewport(3, 5, 17, 19);
    gl.Scissor(1, 2, 3, 4);
    gl.GenTextures(4, c->tex);
    for (u = 0; u < 4; ++u) {
        gl.ActiveTexture((GLenum)(GL_TEXTURE0 + u));
        gl.BindTexture(GL_TEXTURE_2D, c->tex[u]);
    }
    gl.GenSamplers(1, &c->sampler);
    gl.SamplerParameteri(c->sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    gl.BindSampler(0, c->sampler);
    gl.BindSampler(1, c->sampler);
    gl.ActiveTexture(GL_TEXTURE3);
    gl.GenVertexArrays(1, &c->vao);
    gl.BindVertexArray(c->vao);
    gl.GenBuffers(1, &c->vbo);
    gl.GenBuffers(1, &c->ebo);
    gl.GenBuffers(1, &c->unpack);
    gl.GenBuffers(1, &c->pack);
    gl.BindBuffer(GL_ARRAY_BUFFER, c->vbo);
    gl.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, c->ebo);
    gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, c->unpack);
    gl.BufferData(GL_PIXEL_UNPACK_BUFFER, 64, NULL, GL_STREAM_DRAW);
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, c->pack);
    gl.BufferData(GL_PIXEL_PACK_BUFFER, 64, NULL, GL_STREAM_READ);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 2);
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 7);
    gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 1);
    gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 1);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 8);
    gl.PixelStorei(GL_PACK_ROW_LENGTH, 5);
    gl.PixelStorei(GL_PACK_SKIP_ROWS, 2);
    gl.BlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_DST_ALPHA);
    gl.BlendEquationSeparate(GL_FUNC_REVERSE_SUBTRACT, GL_FUNC_SUBTRACT);
    gl.ColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    gl.Enable(GL_BLEND);
    gl.Enable(GL_SCISSOR_TEST);
    gl.Enable(GL_DEPTH_TEST);
    gl.Enable(GL_STENCIL_TEST);
    gl.Enable(GL_CULL_FACE);
    gl.Disable(GL_DITHER);
    gl.Enable(GL_RASTERIZER_DISCARD);
    desktop_state(1);
    indexed_state(1);
}

static void clear_caller_state(caller_state *c)
{
    gl.UseProgram(0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.BindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
    gl.BindBuffer(GL_PIXEL_PACK_BUFFER, 0);
    gl.BindVertexArray(0);
    gl.BindSampler(0, 0);
    gl.BindSampler(1, 0);
    gl.DeleteProgram(c->program);
    gl.DeleteTextures(4, c->tex);
    gl.DeleteSamplers(1, &c->sampler);
    gl.DeleteVertexArrays(1, &c->vao);
    gl.DeleteBuffers(1, &c->vbo);
    gl.DeleteBuffers(1, &c->ebo);
    gl.DeleteBuffers(1, &c->unpack);
    gl.DeleteBuffers(1, &c->pack);
    target_free(&c->draw);
    target_free(&c->read);
    gl.Disable(GL_BLEND);
    gl.Disable(GL_SCISSOR_TEST);
    gl.Disable(GL_DEPTH_TEST);
    gl.Disable(GL_STENCIL_TEST);
    gl.Disable(GL_CULL_FACE);
    gl.Disable(GL_RASTERIZER_DISCARD);
    gl.Enable(GL_DITHER);
    gl.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.BlendFuncSeparate(GL_ONE, GL_ZERO, GL_ONE, GL_ZERO);
    gl.BlendEquationSeparate(GL_FUNC_ADD, GL_FUNC_ADD);
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl.PixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    gl.PixelStorei(GL_UNPACK_SKIP_ROWS, 0);
    gl.PixelStorei(GL_UNPACK_SKIP_PIXELS, 0);
    gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
    gl.PixelStorei(GL_PACK_ROW_LENGTH, 0);
    gl.PixelStorei(GL_PACK_SKIP_ROWS, 0);
    gl.Viewport(0, 0, 8, 8);
    gl.ActiveTexture(GL_TEXTURE0);
    desktop_state(0);
    indexed_state(0);
}

static void check_state_kept(const char *what, const gl_snapshot *before)
{
    gl_snapshot after;
    int i, same = 1;
    snapshot(&after);
    for (i = 0; i < before->n; ++i)
        if (before->v[i] != after.v[i]) {
            fprintf(stderr, "  %s: state item %d was %d, now %d\n", what, i, before->v[i], after.v[i]);
            same = 0;
        }
    for (i = 0; i < 4; ++i) same &= before->mask[i] == after.mask[i] && before->clear[i] == after.clear[i];
    if (!same) fprintf(stderr, "  %s changed the caller's GL state\n", what);
    CHECK(same);
    CHECK_NO_GL_ERROR();
}

static void test_state_restored(ambs_gl *ctx, int es)
{
    enum { W = 61, H = 37 };
    static unsigned char depth[W * H], colour[W * H * 4], raw[W * H], got[W * H * 4], float_raw[W * H];
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_ambient_plan plan;
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan blur;
    ambs_composite_params cp = ambs_composite_default();
    static const unsigned char rgba[4] = {1, 2, 3, 4}, sprite_px[4 * 4] = {255, 0, 0, 255, 0, 255, 0, 255,
                                                                           0, 0, 255, 255, 9, 9, 9, 0};
    ambs_sprite sprite;
    ambs_gl_passes passes, fpasses;
    ambs_gl_target rect;
    caller_state c;
    gl_snapshot before;
    int i;
    float fdepth[W * H];
    hard_depth(depth, W, H, 0);
    for (i = 0; i < W * H * 4; ++i) colour[i] = (unsigned char)hash2((unsigned)i, 1u);
    for (i = 0; i < W * H; ++i) fdepth[i] = depth[i] / 255.0f;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(raw, W, H, 0)), AMBS_OK);
    memset(&sprite, 0, sizeof sprite);
    memset(&passes, 0, sizeof passes);
    passes.ambient = &plan;
    passes.blur = &blur;
    passes.composite = &cp;
    fpasses = passes;
    fpasses.depth_is_float = 1;
    /* the float path from a clean state, to hold the hostile state's to */
    CHECK_EQ_INT(ambs_gl_resize(ctx, W, H), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_DEPTH_F32, fdepth, 0), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_ambient(ctx, &fpasses), AMBS_OK);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_RAW_AMBIENT, float_raw, 0), AMBS_OK);

    set_caller_state(&c, es);
    snapshot(&before);
#define KEPT(call)                               \
    do {                                         \
        CHECK_EQ_INT(call, AMBS_OK);             \
        check_state_kept(#call, &before);        \
    } while (0)
    KEPT(ambs_gl_resize(ctx, W, H));
    KEPT(ambs_gl_texture_from_rgba(ctx, ambs_image_make(sprite_px, 2, 2, 0), &sprite.texture));
    sprite.width = sprite.height = 2;
    sprite.x = 3;
    sprite.y = 4;
    sprite.depth = 200;
    KEPT(ambs_gl_clear(ctx, rgba, 7));
    KEPT(ambs_gl_draw_sprites(ctx, &sprite, 1, 1));
    KEPT(ambs_gl_draw_sprites(ctx, &sprite, 1, 0));
    KEPT(ambs_gl_upload(ctx, AMBS_GL_DEPTH, depth, 0));
    KEPT(ambs_gl_upload(ctx, AMBS_GL_DEPTH_F32, fdepth, 0));
    KEPT(ambs_gl_upload(ctx, AMBS_GL_COLOUR, colour, 0));
    KEPT(ambs_gl_prepare(ctx, &fpasses));
    KEPT(ambs_gl_prepare(ctx, &passes));
    KEPT(ambs_gl_ambient(ctx, &fpasses));
    KEPT(ambs_gl_read(ctx, AMBS_GL_RAW_AMBIENT, got, 0));
    CHECK_SAME_BYTES("float ambient under caller state", got, float_raw, (size_t)W * H);
    KEPT(ambs_gl_ambient(ctx, &passes));
    KEPT(ambs_gl_read(ctx, AMBS_GL_RAW_AMBIENT, got, 0));
    /* Even from this hostile state the pass gave the reference's bytes. */
    CHECK_SAME_BYTES("ambient under caller state", got, raw, (size_t)W * H);
    KEPT(ambs_gl_blur(ctx, &passes));
    passes.target.framebuffer = c.draw.fbo;
    passes.target.fb_width = passes.target.fb_height = 8;
    passes.target.x = passes.target.y = 1;
    passes.target.width = passes.target.height = 5;
    KEPT(ambs_gl_composite(ctx, &passes));
    cp.blend = AMBS_BLEND_OVER;
    KEPT(ambs_gl_composite(ctx, &passes));
    cp.blend = AMBS_BLEND_REPLACE;
    memset(&rect, 0, sizeof rect);
    rect.framebuffer = c.draw.fbo;
    rect.fb_width = rect.fb_height = 8;
    rect.x = 2;
    rect.width = rect.height = 3;
    KEPT(ambs_gl_show(ctx, AMBS_GL_AMBIENT, &rect));
    {   /* a caller framebuffer with nothing attached: refused, nothing drawn, no GL error */
        GLuint empty = 0;
        gl.GenFramebuffers(1, &empty);
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, empty); /* a name becomes a framebuffer when bound */
        gl.BindFramebuffer(GL_DRAW_FRAMEBUFFER, c.draw.fbo);
        memset(&passes.target, 0, sizeof passes.target);
        passes.target.framebuffer = empty;
        passes.target.fb_width = passes.target.fb_height = 8;
        CHECK_EQ_INT(ambs_gl_run_passes(ctx, &passes), AMBS_ERR_GL_FRAMEBUFFER);
        check_state_kept("run_passes into an incomplete framebuffer", &before);
        CHECK_EQ_INT(ambs_gl_composite(ctx, &passes), AMBS_ERR_GL_FRAMEBUFFER);
        CHECK_EQ_INT(ambs_gl_show(ctx, AMBS_GL_AMBIENT, &passes.target), AMBS_ERR_GL_FRAMEBUFFER);
        check_state_kept("composite into an incomplete framebuffer", &before);
        gl.DeleteFramebuffers(1, &empty);
    }
    memset(&passes.target, 0, sizeof passes.target);
    passes.target.framebuffer = c.draw.fbo;
    passes.target.fb_width = passes.target.fb_height = 8;
    KEPT(ambs_gl_run_passes(ctx, &passes));
    KEPT(ambs_gl_read(ctx, AMBS_GL_COLOUR, got, 0));
    CHECK_SAME_BYTES("colour upload under caller state", got, colour, (size_t)W * H * 4);
    ambs_gl_delete_texture(ctx, sprite.texture);
    /* A program deleted while current lives until it stops being current;
       the helper must then leave 0 bound rather than fail to rebind it. */
    gl.DeleteProgram(c.program);
    CHECK_EQ_INT(ambs_gl_ambient(ctx, &passes), AMBS_OK);
    {
        GLint cur = -1;
        gl.GetIntegerv(GL_CURRENT_PROGRAM, &cur);
        CHECK_EQ_INT(cur, 0);
    }
    CHECK_NO_GL_ERROR();
    c.program = 0;
    clear_caller_state(&c);
    CHECK_NO_GL_ERROR();
}

/* ---- errors ----------------------------------------------------------------------- */

static void test_errors(int es)
{
    ambs_gl *ctx = NULL;
    ambs_gl_desc desc;
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_ambient_plan plan;
    char log[4096];
    unsigned char px[4];
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    memset(&desc, 0, sizeof desc);
    CHECK_EQ_INT(ambs_gl_create(&ctx, &desc, log, sizeof log), AMBS_ERR_NULL_POINTER);
    CHECK(ctx == NULL);
    /* A version without these features: the compile log names the version. */
    desc.get_proc_address = loader;
    desc.glsl_version = es ? "#version 100" : "#version 120";
    CHECK_EQ_INT(ambs_gl_create(&ctx, &desc, log, sizeof log), AMBS_ERR_GL_COMPILE);
    CHECK(ctx == NULL);
    CHECK(strstr(log, desc.glsl_version) != NULL);
    gl.GetError(); /* a failed compile may leave no error, or one: start clean */
    desc.glsl_version = NULL;
    CHECK_EQ_INT(ambs_gl_create(&ctx, &desc, NULL, 0), AMBS_OK);
    if (!ctx) return;
    CHECK_EQ_INT(ambs_gl_ambient(ctx, NULL), AMBS_ERR_GL_NOT_SIZED);
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_DEPTH, px, 0), AMBS_ERR_GL_NOT_SIZED);
    CHECK_EQ_INT(ambs_gl_resize(ctx, 0, 5), AMBS_ERR_BAD_SIZE);
    {
        /* above the driver's limit: a size error before any GL call */
        GLint max = 0;
        gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &max);
        if (max < AMBSHADOW_MAX_DIMENSION) {
            unsigned char *wide = (unsigned char *)calloc((size_t)max + 1, 4);
            unsigned int tex = 12345u;
            CHECK_EQ_INT(ambs_gl_resize(ctx, max + 1, 4), AMBS_ERR_BAD_SIZE);
            CHECK(wide != NULL);
            CHECK_EQ_INT(ambs_gl_texture_from_rgba(ctx, ambs_image_make(wide, max + 1, 1, 0), &tex), AMBS_ERR_BAD_SIZE);
            CHECK_EQ_INT(ambs_gl_texture_from_rgba(ctx, ambs_image_make(wide, 1, max + 1, 4), &tex), AMBS_ERR_BAD_SIZE);
            CHECK_EQ_INT(tex, 12345u);
            CHECK_NO_GL_ERROR();
            free(wide);
        }
    }
    CHECK_EQ_INT(ambs_gl_resize(ctx, 1, 1), AMBS_OK);
    {   /* the default framebuffer as the target: refused where it is incomplete
           (a surfaceless context has none), with no GL error left behind */
        ambs_gl_passes p;
        GLenum status;
        memset(&p, 0, sizeof p);
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
        status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            CHECK_EQ_INT(ambs_gl_composite(ctx, &p), AMBS_ERR_GL_FRAMEBUFFER);
            CHECK_EQ_INT(ambs_gl_run_passes(ctx, &p), AMBS_ERR_GL_FRAMEBUFFER);
            CHECK_EQ_INT(ambs_gl_show(ctx, AMBS_GL_AMBIENT, NULL), AMBS_ERR_GL_FRAMEBUFFER);
        } else {
            CHECK_EQ_INT(ambs_gl_composite(ctx, &p), AMBS_OK);
        }
        CHECK_EQ_INT(ambs_gl_ambient(ctx, &p), AMBS_OK); /* no target: no check */
        CHECK_NO_GL_ERROR();
    }
    {   /* a resize that fails (its allocation) leaves the context as it was */
        static const unsigned char level[1] = {77};
        unsigned int names[AMBS_GL_TEXTURE_COUNT];
        int t;
        CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_DEPTH, level, 0), AMBS_OK);
        for (t = 0; t < AMBS_GL_TEXTURE_COUNT; ++t) names[t] = ambs_gl_texture(ctx, (ambs_gl_texture_id)t);
        fail_allocation = 1;
        CHECK_EQ_INT(ambs_gl_resize(ctx, 7, 5), AMBS_ERR_OUT_OF_MEMORY);
        fail_allocation = 0;
        for (t = 0; t < AMBS_GL_TEXTURE_COUNT; ++t) CHECK(names[t] == ambs_gl_texture(ctx, (ambs_gl_texture_id)t));
        px[0] = 0;
        CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_DEPTH, px, 0), AMBS_OK); /* still 1x1, still holding 77 */
        CHECK_EQ_INT(px[0], 77);
        CHECK_NO_GL_ERROR();
    }
    CHECK_EQ_INT(ambs_gl_ambient(ctx, NULL), AMBS_OK); /* NULL: every default */
    CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_DEPTH_F32, px, 0), AMBS_ERR_BAD_ARGUMENT);
    CHECK_EQ_INT(ambs_gl_read(ctx, (ambs_gl_texture_id)99, px, 0), AMBS_ERR_BAD_ARGUMENT);
    CHECK_EQ_INT(ambs_gl_show(ctx, AMBS_GL_DEPTH_F32, NULL), AMBS_ERR_BAD_ARGUMENT);
    CHECK_EQ_INT(ambs_gl_upload(ctx, AMBS_GL_DEPTH, NULL, 0), AMBS_ERR_NULL_POINTER);
    CHECK_EQ_INT(ambs_gl_draw_sprites(ctx, NULL, 1, 0), AMBS_ERR_NULL_POINTER);
    CHECK_EQ_INT(ambs_gl_draw_sprites(ctx, NULL, -1, 0), AMBS_ERR_BAD_SPRITE);
    { /* depth_is_float a 0/1 flag as the others: 2 and -1 refused */
        static const int flags[2] = {2, -1};
        ambs_gl_passes p;
        int f;
        memset(&p, 0, sizeof p);
        for (f = 0; f < 2; ++f) {
            p.depth_is_float = flags[f];
            CHECK_EQ_INT(ambs_gl_ambient(ctx, &p), AMBS_ERR_BAD_ARGUMENT);
            CHECK_EQ_INT(ambs_gl_run_passes(ctx, &p), AMBS_ERR_BAD_ARGUMENT);
        }
    }
    {
        /* names GL does not know: refused, and nothing left in the error queue */
        ambs_sprite ghost;
        ambs_gl_passes p;
        memset(&ghost, 0, sizeof ghost);
        ghost.texture = 987654u;
        ghost.width = ghost.height = 1;
        CHECK_EQ_INT(ambs_gl_draw_sprites(ctx, &ghost, 1, 1), AMBS_ERR_BAD_SPRITE);
        memset(&p, 0, sizeof p);
        p.colour_texture = 987654u;
        CHECK_EQ_INT(ambs_gl_run_passes(ctx, &p), AMBS_ERR_GL_BAD_NAME);
        p.colour_texture = 0;
        p.depth_texture = 987655u;
        CHECK_EQ_INT(ambs_gl_ambient(ctx, &p), AMBS_ERR_GL_BAD_NAME);
        p.depth_texture = 0;
        p.target.framebuffer = 987656u;
        CHECK_EQ_INT(ambs_gl_composite(ctx, &p), AMBS_ERR_GL_BAD_NAME);
        CHECK_NO_GL_ERROR();
    }
    {
        ambs_composite_params cp = ambs_composite_default();
        ambs_blur_params bp = ambs_blur_default();
        ambs_blur_plan blur;
        ambs_gl_passes p;
        static const unsigned char grey[4] = {9, 9, 9, 9};
        unsigned char before[4], after[4];
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        memset(&p, 0, sizeof p);
        p.ambient = &plan;
        p.blur = &blur;
        p.composite = &cp;
        /* run_passes checks everything first: a bad composite draws nothing */
        CHECK_EQ_INT(ambs_gl_clear(ctx, grey, 9), AMBS_OK);
        CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_RAW_AMBIENT, before, 0), AMBS_OK);
        cp.strength = 2.0f;
        CHECK_EQ_INT(ambs_gl_run_passes(ctx, &p), AMBS_ERR_BAD_STRENGTH);
        cp.strength = 0.0f; /* a zeroed composite struct: refused, not "no shadow" */
        CHECK_EQ_INT(ambs_gl_run_passes(ctx, &p), AMBS_ERR_BAD_STRENGTH);
        cp.strength = 1.0f;
        cp.blend = (ambs_blend)7;
        CHECK_EQ_INT(ambs_gl_run_passes(ctx, &p), AMBS_ERR_BAD_ARGUMENT);
        cp.blend = AMBS_BLEND_REPLACE;
        p.target.width = -4;
        CHECK_EQ_INT(ambs_gl_run_passes(ctx, &p), AMBS_ERR_BAD_SIZE);
        CHECK_EQ_INT(ambs_gl_read(ctx, AMBS_GL_RAW_AMBIENT, after, 0), AMBS_OK);
        CHECK(memcmp(before, after, 1) == 0);
        p.target.width = 0;
        p.target.x = 5; /* outside a 1x1 framebuffer */
        CHECK_EQ_INT(ambs_gl_composite(ctx, &p), AMBS_ERR_BAD_SIZE);
    }
    CHECK_NO_GL_ERROR();
    ambs_gl_destroy(ctx);
    ambs_gl_destroy(NULL);
    CHECK_NO_GL_ERROR();
}

/* ---- main --------------------------------------------------------------------------- */

static ambs_gl *suite_ctx;
static int suite_es;
static void suite_scene(void) { test_scene(suite_ctx); }
static void suite_hard_cases(void) { test_hard_cases(suite_ctx); }
static void suite_asymmetric_blur(void) { test_asymmetric_blur(suite_ctx); }
static void suite_float_path(void) { test_float_path(suite_ctx); }
static void suite_caller_frame(void) { test_caller_frame(suite_ctx); }
static void suite_layer_tables(void) { test_layer_tables(suite_ctx); }
static void suite_sprite_sheets(void) { test_sprite_sheets(suite_ctx, suite_es); }
static void suite_stacked_translucent(void) { test_stacked_translucent(suite_ctx); }
static void suite_live_and_prepared(void) { test_live_and_prepared(suite_ctx); }
/* Every case, unless AMBS_TEST_QUICK is set: the valgrind run, where every
   new plan's program (and every new context's) takes llvmpipe's compiler
   seconds; there one map, one half-resolution interleaved plan and the
   caller's texture (the new code paths), and no second context. */
static int quick(void) { return getenv("AMBS_TEST_QUICK") != NULL; }
static void suite_window_limit(void) { if (!quick()) test_window_limit(suite_ctx); }
static void suite_resize_compiles_nothing(void) { if (!quick()) test_resize_compiles_nothing(); }
static void suite_quality_variants(void) { test_quality_variants(suite_ctx, !quick()); }
/* A context whose caller resets state itself: no save and restore, the
   same bytes (the passes set all they rely on). */
static void suite_caller_resets_state(void)
{
    ambs_gl_desc desc;
    ambs_gl *ctx = NULL;
    char log[4096];
    memset(&desc, 0, sizeof desc);
    desc.get_proc_address = loader;
    desc.caller_resets_state = 1;
    if (quick()) return;
    CHECK_EQ_INT(ambs_gl_create(&ctx, &desc, log, sizeof log), AMBS_OK);
    if (!ctx) return;
    test_quality_variants(ctx, 0);
    { /* and it does leave its own state behind */
        GLint prog = 0;
        gl.UseProgram(0);
        CHECK_EQ_INT(ambs_gl_ambient(ctx, NULL), AMBS_OK);
        gl.GetIntegerv(GL_CURRENT_PROGRAM, &prog);
        CHECK(prog != 0);
    }
    ambs_gl_destroy(ctx);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0); /* ours to reset now */
    gl.UseProgram(0);
    gl.BindVertexArray(0);
}
static void suite_state_restored(void) { test_state_restored(suite_ctx, suite_es); }
static void suite_errors(void) { test_errors(suite_es); }
static void suite_refused_program_remembered(void) { test_refused_program_remembered(); }
static void suite_gl_version(void) { test_gl_version(); }

static int run_api(int es)
{
    ambs_gl_desc desc;
    char err[1024], log[4096];
    const char *where;
    ambs_result r;
    if (!(where = context_open(es, err, sizeof err))) {
        fprintf(stderr,
                "test_gl: *** NO GL: %s.\n"
                "test_gl: *** The GL tests cannot run here; install libegl-mesa0 libgl1-mesa-dri.\n", err);
        return 0;
    }
    if (!load_test_gl()) {
        context_close();
        return 0;
    }
    printf("test_gl: %s on %s: %s | %s\n", es ? "GLES 3.0" : "GL 3.3 core", where,
           (const char *)gl.GetString(GL_RENDERER), (const char *)gl.GetString(GL_VERSION));
    memset(&desc, 0, sizeof desc);
    desc.get_proc_address = loader;
    r = ambs_gl_create(&suite_ctx, &desc, log, sizeof log);
    if (r != AMBS_OK) {
        fprintf(stderr, "test_gl: ambs_gl_create: %s\n%s\n", ambs_result_string(r), log);
        context_close();
        return 0;
    }
    suite_es = es;
    desktop = !es;
    TEST(suite_scene);
    TEST(suite_hard_cases);
    TEST(suite_window_limit);
    TEST(suite_asymmetric_blur);
    TEST(suite_float_path);
    TEST(suite_caller_frame);
    TEST(suite_layer_tables);
    TEST(suite_sprite_sheets);
    TEST(suite_stacked_translucent);
    TEST(suite_live_and_prepared);
    TEST(suite_quality_variants);
    TEST(suite_caller_resets_state);
    TEST(suite_state_restored);
    TEST(suite_errors);
    TEST(suite_refused_program_remembered);
    TEST(suite_resize_compiles_nothing);
    TEST(suite_gl_version);
    ambs_gl_destroy(suite_ctx);
    context_close();
    return 1;
}

int main(int argc, char **argv)
{
    const char *suite = test_args(argc, argv, "test_gl");
    int api, opened = 0;
#ifdef __EMSCRIPTEN__
    for (api = 1; api < 2; ++api) { /* WebGL2 is GLES 3.0 */
#else
    for (api = 0; api < (quick() ? 1 : 2); ++api) { /* quick (valgrind): GL 3.3, the same C code as GLES */
#endif
        if (run_api(api)) ++opened;
        else ++test__failed;
    }
    if (!opened) fprintf(stderr, "test_gl: *** NO GL CONTEXT COULD BE OPENED: 0 GL tests ran ***\n");
    return test_summary(suite);
}
