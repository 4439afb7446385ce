/* bench_gl.c - the GL helpers' passes against the seed's own ambient
   shader, ported to GLSL 3.30 as written, on the same context in the same
   run: 1920x1080, the example scene's depth, seed geometry, each pass
   glFinish-bounded, the best of repeated runs (a GPU's or llvmpipe's time,
   not the time to queue). Prints markdown rows for docs/bench.md.
   usage: bench_gl [runs] */
#define _POSIX_C_SOURCE 200112L
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "../examples/egl_headless.h"
#include "../examples/scene_build.h"

#include "bench_common.h"

#include <GL/glcorearb.h>
#include <stdio.h>

enum { W = 1920, H = 1080 };

static ambs_gl_proc loader(const char *name) { return (ambs_gl_proc)eglGetProcAddress(name); }

/* The seed's shader with only what GLSL 3.30 core requires changed:
   texture() for texture2D, an out variable for gl_FragColor, a varying for
   gl_TexCoord[0]. Its loop, its 16 points, its float arithmetic as written. */
static const char seed_vs[] =
    "#version 330 core\n"
    "out vec2 uv;\n"
    "void main() {\n"
    "    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));\n"
    "    uv = p * 0.5 + 0.5;\n"
    "    gl_Position = vec4(p, 0.0, 1.0);\n"
    "}\n";
static const char seed_fs[] =
    "#version 330 core\n"
    "uniform sampler2D depthMap;\n"
    "in vec2 uv;\n"
    "out vec4 fragColor;\n"
    "const int numSamples = 16;\n"
    "vec2 samples[numSamples];\n"
    "void main() {\n"
    "    samples[0] = vec2(0.007937789, 0.73124397);  samples[1] = vec2(-0.10177308, -0.6509396);\n"
    "    samples[2] = vec2(-0.9906806, -0.63400936);  samples[3] = vec2(-0.5583586, -0.3614012);\n"
    "    samples[4] = vec2(0.7163085, 0.22836149);    samples[5] = vec2(-0.65210974, 0.37117887);\n"
    "    samples[6] = vec2(-0.12714535, 0.112056136); samples[7] = vec2(0.48898065, -0.66669613);\n"
    "    samples[8] = vec2(-0.9744036, 0.9155904);    samples[9] = vec2(0.9274436, -0.9896486);\n"
    "    samples[10] = vec2(0.9782181, 0.90990245);   samples[11] = vec2(0.96427417, -0.25506377);\n"
    "    samples[12] = vec2(-0.5021933, -0.9712455);  samples[13] = vec2(0.3091557, -0.17652994);\n"
    "    samples[14] = vec2(0.4665941, 0.96454906);   samples[15] = vec2(-0.461774, 0.9360856);\n"
    "    float spread = 0.007;\n"
    "    vec2 depthOffset = vec2(0.001, 0.003);\n"
    "    vec2 baseCoord = uv;\n"
    "    float baseDepth = texture(depthMap, baseCoord).r;\n"
    "    float ambient = 1.0;\n"
    "    for (int i = 0; i < numSamples; i++) {\n"
    "        float offsetDepth = texture(depthMap, baseCoord + depthOffset + (samples[i] * spread)).r;\n"
    "        float diff = offsetDepth - baseDepth;\n"
    "        float cutoff = 0.08;\n"
    "        float threshold = 0.01;\n"
    "        if (diff < cutoff && diff > 0.01) {\n"
    "            diff = clamp(diff, 0.0, cutoff);\n"
    "            diff = cutoff - diff;\n"
    "            ambient -= diff;\n"
    "        }\n"
    "    }\n"
    "    fragColor = vec4(ambient, ambient, ambient, 1.0);\n"
    "}\n";

#define GL_FUNCS(X)                                                                                    \
    X(PFNGLCREATESHADERPROC, CreateShader) X(PFNGLSHADERSOURCEPROC, ShaderSource)                      \
    X(PFNGLCOMPILESHADERPROC, CompileShader) X(PFNGLCREATEPROGRAMPROC, CreateProgram)                  \
    X(PFNGLATTACHSHADERPROC, AttachShader) X(PFNGLLINKPROGRAMPROC, LinkProgram)                        \
    X(PFNGLUSEPROGRAMPROC, UseProgram) X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                          \
    X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays) X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)          \
    X(PFNGLDRAWARRAYSPROC, DrawArrays) X(PFNGLFINISHPROC, Finish) X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer) \
    X(PFNGLVIEWPORTPROC, Viewport) X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                            \
    X(PFNGLBINDTEXTUREPROC, BindTexture) X(PFNGLTEXPARAMETERIPROC, TexParameteri)                      \
    X(PFNGLGETSTRINGPROC, GetString) X(PFNGLGENTEXTURESPROC, GenTextures)                              \
    X(PFNGLTEXIMAGE2DPROC, TexImage2D) X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                    \
    X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D) X(PFNGLGENQUERIESPROC, GenQueries)        \
    X(PFNGLBEGINQUERYPROC, BeginQuery) X(PFNGLENDQUERYPROC, EndQuery)                                  \
    X(PFNGLGETQUERYOBJECTUI64VPROC, GetQueryObjectui64v)
#define GL_MEMBER(type, name) type name;
static struct { GL_FUNCS(GL_MEMBER) } gl;

/* The floor of any pass on this driver: a 1920x1080 pass that writes a
   constant into an R8 map, and one that fetches one texel a pixel. */
static const char empty_fs[] = "#version 330 core\nout vec4 o;\nvoid main() { o = vec4(0.5); }\n";
static const char fetch_fs[] = "#version 330 core\nuniform sampler2D depthMap;\nout vec4 o;\n"
                               "void main() { o = vec4(texelFetch(depthMap, ivec2(gl_FragCoord.xy), 0).r); }\n";

static unsigned compile_fs(const char *f)
{
    const char *v = seed_vs;
    unsigned p = gl.CreateProgram(), vs = gl.CreateShader(GL_VERTEX_SHADER), fs = gl.CreateShader(GL_FRAGMENT_SHADER);
    int ok = 0;
    gl.ShaderSource(vs, 1, &v, NULL);
    gl.ShaderSource(fs, 1, &f, NULL);
    gl.CompileShader(vs);
    gl.CompileShader(fs);
    gl.AttachShader(p, vs);
    gl.AttachShader(p, fs);
    gl.LinkProgram(p);
    gl.GetProgramiv(p, GL_LINK_STATUS, &ok);
    return ok ? p : 0;
}

typedef enum { SEED, AMBIENT, BLUR, COMPOSITE, CHAIN } what;

static unsigned seed_fbo; /* the seed's target: an R8 map of the frame's size, as its shader writes */

/* A framebuffer of a new W x H texture of that format. */
static unsigned target_of(int internal, unsigned format)
{
    unsigned tex, fbo;
    gl.GenTextures(1, &tex);
    gl.BindTexture(GL_TEXTURE_2D, tex);
    gl.TexImage2D(GL_TEXTURE_2D, 0, internal, W, H, 0, format, GL_UNSIGNED_BYTE, NULL);
    gl.GenFramebuffers(1, &fbo);
    gl.BindFramebuffer(GL_FRAMEBUFFER, fbo);
    gl.FramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
    gl.BindTexture(GL_TEXTURE_2D, 0);
    return fbo;
}

static void run_once(ambs_gl *ctx, what w, unsigned seed, unsigned vao, const ambs_gl_passes *p)
{
    switch (w) {
    case SEED:
        gl.BindFramebuffer(GL_FRAMEBUFFER, seed_fbo);
        gl.Viewport(0, 0, W, H);
        gl.UseProgram(seed);
        gl.ActiveTexture(GL_TEXTURE0);
        gl.BindTexture(GL_TEXTURE_2D, ambs_gl_texture(ctx, AMBS_GL_DEPTH));
        gl.BindVertexArray(vao);
        gl.DrawArrays(GL_TRIANGLES, 0, 3);
        gl.BindVertexArray(0);
        gl.UseProgram(0);
        gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
        break;
    case AMBIENT: ambs_gl_ambient(ctx, p); break;
    case BLUR: ambs_gl_blur(ctx, p); break;
    case COMPOSITE: ambs_gl_composite(ctx, p); break;
    case CHAIN: ambs_gl_run_passes(ctx, p); break;
    }
}

/* The best of runs: the GPU's own time (a GL_TIME_ELAPSED query, GL 3.3
   core) and the wall time to glFinish. */
typedef struct timing { double gpu, finish; } timing;
static unsigned query;
static timing best_ms(ambs_gl *ctx, what w, unsigned seed, unsigned vao, const ambs_gl_passes *p, int runs)
{
    timing best = {1e30, 1e30};
    int i;
    run_once(ctx, w, seed, vao, p); /* warm up: compile, allocate */
    gl.Finish();
    for (i = 0; i < runs; ++i) {
        double t0 = now_ms(), t;
        GLuint64 ns = 0;
        gl.BeginQuery(GL_TIME_ELAPSED, query);
        run_once(ctx, w, seed, vao, p);
        gl.EndQuery(GL_TIME_ELAPSED);
        gl.Finish();
        t = now_ms() - t0;
        gl.GetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
        if (t < best.finish) best.finish = t;
        if ((double)ns * 1e-6 < best.gpu) best.gpu = (double)ns * 1e-6;
    }
    return best;
}

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 5;
    egl_headless e;
    ambs_gl *ctx = NULL;
    ambs_gl_desc desc;
    ambs_gl_passes passes;
    ambs_ambient_params ap = ambs_ambient_seed_shader(W, H);
    ambs_ambient_plan plan;
    scene s;
    char err[1024], log[4096];
    static unsigned char colour[W * H * 4], depth[W * H];
    unsigned seed, empty, fetch, vao;
    timing t_seed, t_amb, t_blur, t_comp, t_chain, t_empty, t_fetch, p_amb, p_blur, p_chain;
    int use_query;
    if (runs < 1 || runs > 50) runs = 5;
    if (!egl_headless_open(&e, 0, err, sizeof err)) {
        fprintf(stderr, "bench_gl: %s\n", err);
        return 1;
    }
#define GL_LOAD(type, name) gl.name = (type)eglGetProcAddress("gl" #name);
    GL_FUNCS(GL_LOAD)
    memset(&desc, 0, sizeof desc);
    desc.get_proc_address = loader;
    if (ambs_gl_create(&ctx, &desc, log, sizeof log) != AMBS_OK || ambs_gl_resize(ctx, W, H) != AMBS_OK ||
        !scene_build(&s, W, H) || ambs_ambient_plan_init(&plan, &ap) != AMBS_OK || !(seed = compile_fs(seed_fs)) ||
        !(empty = compile_fs(empty_fs)) || !(fetch = compile_fs(fetch_fs))) {
        fprintf(stderr, "bench_gl: set-up failed\n%s\n", log);
        return 1;
    }
    scene_draw(&s, 0.0, colour, depth);
    ambs_gl_upload(ctx, AMBS_GL_DEPTH, depth, 0);
    ambs_gl_upload(ctx, AMBS_GL_COLOUR, colour, 0);
    gl.GenVertexArrays(1, &vao);
    gl.GenQueries(1, &query);
    memset(&passes, 0, sizeof passes);
    passes.ambient = &plan;
    /* the composite's target (a surfaceless context has no window), and the seed's */
    passes.target.framebuffer = target_of(GL_RGBA8, GL_RGBA);
    seed_fbo = target_of(GL_R8, GL_RED);
    t_seed = best_ms(ctx, SEED, seed, vao, &passes, runs);
    t_amb = best_ms(ctx, AMBIENT, seed, vao, &passes, runs);
    t_blur = best_ms(ctx, BLUR, seed, vao, &passes, runs);
    t_comp = best_ms(ctx, COMPOSITE, seed, vao, &passes, runs);
    t_chain = best_ms(ctx, CHAIN, seed, vao, &passes, runs);
    t_empty = best_ms(ctx, SEED, empty, vao, &passes, runs);
    t_fetch = best_ms(ctx, SEED, fetch, vao, &passes, runs);
    { /* the same passes prepared (ambs_gl_prepare: the plan's values compiled in), on a context of their own */
        ambs_gl *pc = NULL;
        if (ambs_gl_create(&pc, &desc, log, sizeof log) != AMBS_OK || ambs_gl_resize(pc, W, H) != AMBS_OK ||
            ambs_gl_upload(pc, AMBS_GL_DEPTH, depth, 0) != AMBS_OK || ambs_gl_upload(pc, AMBS_GL_COLOUR, colour, 0) != AMBS_OK ||
            ambs_gl_prepare(pc, &passes) != AMBS_OK)
            return 1;
        p_amb = best_ms(pc, AMBIENT, seed, vao, &passes, runs);
        p_blur = best_ms(pc, BLUR, seed, vao, &passes, runs);
        p_chain = best_ms(pc, CHAIN, seed, vao, &passes, runs);
        ambs_gl_destroy(pc);
    }
    printf("\n## GL passes (bench/bench_gl.c): %s | %s, EGL %s\n\n", (const char *)gl.GetString(GL_RENDERER),
           (const char *)gl.GetString(GL_VERSION), e.platform);
    /* A query is the GPU's time only where the driver times the work itself:
       llvmpipe ends it before its deferred rasterisation runs, so a query
       far below the time to glFinish is not used. */
    use_query = t_seed.gpu > 0.5 * t_seed.finish;
    printf("1920x1080, the scene's depth, seed geometry; best of %d: the GPU's time by GL_TIME_ELAPSED "
           "queries, and the wall time to glFinish. Ratios from the %s. The seed's shader is its GLSL as "
           "written (float UVs, 16 samples, texture()).\n\n", runs,
           use_query ? "queries" : "glFinish times: this driver's queries end long before its work does "
                                   "(the seed's shader: a query of a fraction of its glFinish time)");
    printf("| pass | GPU time (query) | to glFinish | vs the seed's ambient shader | target (issue 11) |\n"
           "|---|---|---|---|---|\n");
#define PICK(t) (use_query ? (t).gpu : (t).finish)
    {
        const struct { const char *what; const timing *t; const char *want; } row[] = {
            {"the seed's ambient shader, as written", &t_seed, ""},
            {"ambs_gl_ambient, 16 samples", &t_amb, "<= 1.0x"},
            {"ambs_gl_blur, sigma 2, both passes", &t_blur, "<= 1.2x"},
            {"ambs_gl_composite", &t_comp, ""},
            {"ambs_gl_run_passes (the chain)", &t_chain, "<= 2.5x"},
            {"ambs_gl_ambient, prepared (ambs_gl_prepare: the plan's values compiled in)", &p_amb, "<= 1.0x"},
            {"ambs_gl_blur, prepared", &p_blur, "<= 1.2x"},
            {"ambs_gl_run_passes, prepared", &p_chain, "<= 2.5x"},
            {"a pass that writes a constant (this driver's floor of any pass)", &t_empty, ""},
            {"a pass that fetches one texel a pixel", &t_fetch, ""}};
        size_t i;
        for (i = 0; i < sizeof row / sizeof row[0]; ++i)
            printf("| %s | %.2f ms | %.2f ms | %.2fx | %s |\n", row[i].what, row[i].t->gpu, row[i].t->finish,
                   PICK(*row[i].t) / PICK(t_seed), row[i].want);
    }
    {
        const double r[3] = {PICK(t_amb) / PICK(t_seed), PICK(t_blur) / PICK(t_seed), PICK(t_chain) / PICK(t_seed)};
        const double rp[3] = {PICK(p_amb) / PICK(t_seed), PICK(p_blur) / PICK(t_seed), PICK(p_chain) / PICK(t_seed)};
        const double want[3] = {1.0, 1.2, 2.5};
        const char *name[3] = {"ambient", "blur", "chain"};
        /* fetches a pixel, 4 pixels a texel wherever the model allows: the depth window's 4 (each texel the
           depths of 4 pixels side by side), the ambient's 17 for 4 pixels (the seed's 17 for one), the blur's
           5 texels for a row of 4 (its 2R + 4 = 16 taps) and 13 for a column of 4, the composite's 2 (the
           colour, the packed ambient); a fetch costs what one of the seed's does (its time less an empty
           pass's, over its 17: fetches in a row overlap, so a pass of one fetch costs more a fetch) */
        const double fetch_ms = (PICK(t_seed) - PICK(t_empty)) / 17.0;
        const double fetches = 4.0 + 17.0 / 4.0 + 5.0 / 4.0 + 13.0 / 4.0 + 2.0;
        const double floor_chain = 5.0 * PICK(t_empty) + fetches * fetch_ms;
        int i;
        printf("\nTargets:");
        for (i = 0; i < 3; ++i)
            printf(" %s %.2fx, prepared %.2fx (%s %.2fx)%s", name[i], r[i], rp[i],
                   r[i] <= want[i] ? "met, <=" : rp[i] <= want[i] ? "met prepared, <=" : "missed, wanted <=", want[i],
                   i < 2 ? ";" : ".");
        printf(" On this driver a pass costs %.2f ms however little it does, and each of the seed's 17 fetches "
               "a pixel %.2f ms more (its %.2f ms less an empty pass, over 17). The ambient does the seed's "
               "per-tap work (one lookup, a subtract, two compares, two adds) for 4 pixels side by side a "
               "fragment, each lookup bringing their 4 depths from a window of the depth map (its own pass: 4 "
               "fetches a pixel), and keeps the 8-bit model exact; the raw ambient and the blur's two maps hold "
               "4 pixels a texel, so the blur's row of 4 pixels is 5 fetches and its column 13; the composite "
               "fetches the colour and the packed ambient and writes RGBA8 with the exact integer arithmetic of "
               "section 8. Those %.2f fetches a pixel in 5 passes (the window, the raw ambient, the blur's two, "
               "the composite) are %.2f ms at that cost, %.2fx the seed's shader, %s.\n",
               PICK(t_empty), fetch_ms, PICK(t_seed), fetches, floor_chain, floor_chain / PICK(t_seed),
               floor_chain / PICK(t_seed) <= 2.5
                   ? "below the 2.5x wanted: the rest of the chain's time goes to its exact 8-bit arithmetic (the "
                     "ambient's finish, the blur's weights and conversions for 4 pixels, the composite's integers), "
                     "not to fetches"
                   : "above the 2.5x wanted: no chain of these passes fetches less");
    }
    { /* live parameters (issue 17): the chain with a new plan every frame
         (spread and offset moving, as a jumping sprite's shadow would)
         against the same plan every frame, each frame timed to glFinish;
         then the first frame of each named level on a new context against
         its steady frames; then a fixed plan prepared (its values compiled in) */
        enum { FRAMES = 9 };
        double fixed[FRAMES], live[FRAMES], first[AMBS_QUALITY_COUNT], steady[AMBS_QUALITY_COUNT], prepared[FRAMES];
        double worst_first = 0.0, r_live, r_prepared, create_ms;
        ambs_ambient_plan moving;
        ambs_gl *fresh = NULL;
        int k, q, worst = 0;
        passes.ambient = &plan;
        passes.blur = NULL;
        run_once(ctx, CHAIN, seed, vao, &passes);
        for (k = 0; k < FRAMES; ++k) {
            double t0 = now_ms();
            run_once(ctx, CHAIN, seed, vao, &passes);
            gl.Finish();
            fixed[k] = now_ms() - t0;
        }
        for (k = 0; k < FRAMES; ++k) {
            ambs_ambient_params mp = ap;
            double t0;
            mp.spread_x = ap.spread_x + 0.37f * (float)(k + 1);
            mp.offset_y = ap.offset_y - 0.5f * (float)(k + 1);
            mp.cutoff = ap.cutoff + 0.01f * (float)(k % 3);
            if (ambs_ambient_plan_init(&moving, &mp) != AMBS_OK) return 1;
            passes.ambient = &moving;
            t0 = now_ms();
            run_once(ctx, CHAIN, seed, vao, &passes);
            gl.Finish();
            live[k] = now_ms() - t0;
        }
        passes.ambient = &plan;
        if (ambs_gl_prepare(ctx, &passes) != AMBS_OK) return 1;
        run_once(ctx, CHAIN, seed, vao, &passes);
        for (k = 0; k < FRAMES; ++k) {
            double t0 = now_ms();
            run_once(ctx, CHAIN, seed, vao, &passes);
            gl.Finish();
            prepared[k] = now_ms() - t0;
        }
        {
            double t0 = now_ms();
            if (ambs_gl_create(&fresh, &desc, log, sizeof log) != AMBS_OK || ambs_gl_resize(fresh, W, H) != AMBS_OK) return 1;
            create_ms = now_ms() - t0;
        }
        ambs_gl_upload(fresh, AMBS_GL_DEPTH, depth, 0);
        ambs_gl_upload(fresh, AMBS_GL_COLOUR, colour, 0);
        for (q = 0; q < AMBS_QUALITY_COUNT; ++q) {
            ambs_ambient_params lp = ap;
            ambs_blur_params bp = ambs_blur_default();
            ambs_ambient_plan lplan;
            ambs_blur_plan lblur;
            double t0, runs5[5];
            if (ambs_quality_apply((ambs_quality)q, &lp, &bp) != AMBS_OK || ambs_ambient_plan_init(&lplan, &lp) != AMBS_OK ||
                ambs_blur_plan_init(&lblur, &bp) != AMBS_OK)
                return 1;
            passes.ambient = &lplan;
            passes.blur = &lblur;
            t0 = now_ms();
            run_once(fresh, CHAIN, seed, vao, &passes);
            gl.Finish();
            first[q] = now_ms() - t0;
            for (k = 0; k < 5; ++k) {
                t0 = now_ms();
                run_once(fresh, CHAIN, seed, vao, &passes);
                gl.Finish();
                runs5[k] = now_ms() - t0;
            }
            steady[q] = median_ms(runs5, 5);
            if (first[q] / steady[q] > worst_first) {
                worst_first = first[q] / steady[q];
                worst = q;
            }
        }
        ambs_gl_destroy(fresh);
        passes.ambient = &plan;
        passes.blur = NULL;
        r_live = median_ms(live, FRAMES) / median_ms(fixed, FRAMES);
        r_prepared = median_ms(prepared, FRAMES) / median_ms(fixed, FRAMES);
        printf("\nLive parameters (issue 17), the chain to glFinish, medians of %d frames: the same plan every "
               "frame %.2f ms; a new plan every frame (spread, offset and cutoff moving) %.2f ms, %.2fx (%s, "
               "wanted <= 1.25x); that plan prepared (ambs_gl_prepare: its values compiled in) %.2f ms, %.2fx. "
               "The first frame of each named level on a new context (ambs_gl_create took %.1f ms, compiling "
               "the levels' programs), against its steady frames:", FRAMES, median_ms(fixed, FRAMES),
               median_ms(live, FRAMES), r_live, r_live <= 1.25 ? "met" : "missed", median_ms(prepared, FRAMES),
               r_prepared, create_ms);
        for (q = 0; q < AMBS_QUALITY_COUNT; ++q)
            printf(" %s %.1f / %.1f ms%s", ambs_quality_name((ambs_quality)q), first[q], steady[q],
                   q + 1 < AMBS_QUALITY_COUNT ? ";" : ".");
        printf(" Worst %.2fx (%s) (%s, wanted <= 2x).\n", worst_first, ambs_quality_name((ambs_quality)worst),
               worst_first <= 2.0 ? "met" : "missed");
    }
    { /* every quality variant's chain (bench_common.h's table), on the same context */
        int v;
        printf("\n| quality variant on GL (ambs_gl_run_passes) | GPU time (query) | to glFinish | vs the seed's ambient shader |\n"
               "|---|---|---|---|\n");
        for (v = 0; v < NV; ++v) {
            ambs_ambient_params lp;
            ambs_blur_params bp;
            ambs_ambient_plan lplan;
            ambs_blur_plan lblur;
            timing t;
            variant_params(&variants[v], W, H, &lp, &bp);
            if (ambs_ambient_plan_init(&lplan, &lp) != AMBS_OK || ambs_blur_plan_init(&lblur, &bp) != AMBS_OK) return 1;
            passes.ambient = &lplan;
            passes.blur = &lblur;
            t = best_ms(ctx, CHAIN, seed, vao, &passes, runs);
            printf("| %s | %.2f ms | %.2f ms | %.2fx |\n", variants[v].label, t.gpu, t.finish, PICK(t) / PICK(t_seed));
        }
    }
    scene_free(&s);
    ambs_gl_destroy(ctx);
    egl_headless_close(&e);
    return 0;
}
