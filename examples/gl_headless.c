/* gl_headless - the scene through the GL helpers, with no window: EGL on a
   GPU driver or Mesa's llvmpipe. Draws the sprites (colour and depth in one
   draw each), runs ambient, blur and composite on the GPU, writes the final
   image as PNG and says how it compares with the CPU reference.
   usage: gl_headless [out.png]        (default gl_final.png, in the current
                                        directory) */
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "egl_headless.h"
#include "image_io.h"
#include "scene_build.h"

#include <GL/glcorearb.h>

enum { W = 800, H = 600 };

static ambs_gl_proc loader(const char *name) { return (ambs_gl_proc)eglGetProcAddress(name); }

/* The CPU reference of the same frame, for the comparison. */
static int cpu_frame(const scene *s, const ambs_ambient_plan *plan, const ambs_blur_plan *blur,
                     const ambs_composite_params *cp, unsigned char *final_rgba)
{
    size_t n = (size_t)W * H;
    unsigned char *colour = (unsigned char *)malloc(4 * n), *depth = (unsigned char *)malloc(n);
    unsigned char *raw = (unsigned char *)malloc(n), *tmp = (unsigned char *)malloc(n);
    unsigned char *blurred = (unsigned char *)malloc(n);
    int ok = colour && depth && raw && tmp && blurred;
    if (ok) {
        scene_clear(s, colour, depth);
        ambs_image c = ambs_image_make(colour, W, H, 0), d = ambs_image_make(depth, W, H, 0);
        ambs_image a = ambs_image_make(raw, W, H, 0), t = ambs_image_make(tmp, W, H, 0);
        ambs_image b = ambs_image_make(blurred, W, H, 0), f = ambs_image_make(final_rgba, W, H, 0);
        ok = ambs_draw_sprites(s->sprite, s->count, c, d) == AMBS_OK && ambs_ambient_u8(plan, d, a) == AMBS_OK &&
             ambs_blur_u8(blur, a, d, t, b) == AMBS_OK && ambs_composite(cp, c, b, f) == AMBS_OK;
    }
    free(colour);
    free(depth);
    free(raw);
    free(tmp);
    free(blurred);
    return ok;
}

int main(int argc, char **argv)
{
    const char *out = argc > 1 ? argv[1] : "gl_final.png";
    static const unsigned char clear[4] = {0, 0, 0, 0};
    static unsigned char gpu[W * H * 4], cpu[W * H * 4];
    ambs_ambient_params ap = ambs_ambient_seed_shader(W, H);
    ambs_blur_params bp = ambs_blur_default();
    ambs_composite_params cp = ambs_composite_default();
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_sprite sprites[SCENE_MAX_SPRITES];
    ambs_gl_passes passes;
    ambs_gl_desc desc;
    ambs_gl *gl = NULL;
    egl_headless egl;
    char err[1024], log[4096];
    scene s;
    ambs_result r;
    PFNGLGENTEXTURESPROC gen_textures;
    PFNGLGENFRAMEBUFFERSPROC gen_fbos;
    PFNGLBINDTEXTUREPROC bind_texture;
    PFNGLTEXIMAGE2DPROC tex_image;
    PFNGLBINDFRAMEBUFFERPROC bind_fbo;
    PFNGLFRAMEBUFFERTEXTURE2DPROC fbo_texture;
    PFNGLREADPIXELSPROC read_pixels;
    GLuint target_tex, target_fbo;
    int i, y, status = 1;
    size_t differ = 0;

    if (!egl_headless_open(&egl, 0, err, sizeof err)) {
        fprintf(stderr, "gl_headless: %s\n", err);
        return 1;
    }
    if (!scene_build(&s, W, H)) {
        fprintf(stderr, "gl_headless: out of memory\n");
        egl_headless_close(&egl);
        return 1;
    }
    scene_scroll(&s, 0.0);
    memset(sprites, 0, sizeof sprites);
    memset(&desc, 0, sizeof desc);
    desc.get_proc_address = loader;
    if ((r = ambs_gl_create(&gl, &desc, log, sizeof log)) != AMBS_OK ||
        (r = ambs_gl_resize(gl, W, H)) != AMBS_OK || (r = ambs_ambient_plan_init(&plan, &ap)) != AMBS_OK ||
        (r = ambs_blur_plan_init(&blur, &bp)) != AMBS_OK) {
        fprintf(stderr, "gl_headless: %s\n%s", ambs_result_string(r), log);
        goto done;
    }
    for (i = 0; i < s.count; ++i) { /* the CPU's sprites, each with a texture */
        sprites[i] = s.sprite[i];
        if ((r = ambs_gl_texture_from_rgba(gl,
            ambs_image_make(sprites[i].rgba, sprites[i].width, sprites[i].height, sprites[i].stride),
            &sprites[i].texture)) != AMBS_OK) {
            fprintf(stderr, "gl_headless: %s\n", ambs_result_string(r));
            goto done;
        }
    }

    /* The frame, all on the GPU, into our own framebuffer. */
    gen_textures = (PFNGLGENTEXTURESPROC)eglGetProcAddress("glGenTextures");
    gen_fbos = (PFNGLGENFRAMEBUFFERSPROC)eglGetProcAddress("glGenFramebuffers");
    bind_texture = (PFNGLBINDTEXTUREPROC)eglGetProcAddress("glBindTexture");
    tex_image = (PFNGLTEXIMAGE2DPROC)eglGetProcAddress("glTexImage2D");
    bind_fbo = (PFNGLBINDFRAMEBUFFERPROC)eglGetProcAddress("glBindFramebuffer");
    fbo_texture = (PFNGLFRAMEBUFFERTEXTURE2DPROC)eglGetProcAddress("glFramebufferTexture2D");
    read_pixels = (PFNGLREADPIXELSPROC)eglGetProcAddress("glReadPixels");
    gen_textures(1, &target_tex);
    bind_texture(GL_TEXTURE_2D, target_tex);
    tex_image(GL_TEXTURE_2D, 0, GL_RGBA8, W, H, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    gen_fbos(1, &target_fbo);
    bind_fbo(GL_FRAMEBUFFER, target_fbo);
    fbo_texture(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target_tex, 0);
    bind_fbo(GL_FRAMEBUFFER, 0);

    memset(&passes, 0, sizeof passes);
    passes.ambient = &plan;
    passes.blur = &blur;
    passes.composite = &cp;
    passes.target.framebuffer = target_fbo; /* W x H, all of it: the zeros */
    if ((r = ambs_gl_clear(gl, clear, 0)) != AMBS_OK ||
        (r = ambs_gl_draw_sprites(gl, sprites, s.count, 1)) != AMBS_OK ||
        (r = ambs_gl_run_passes(gl, &passes)) != AMBS_OK) {
        fprintf(stderr, "gl_headless: %s\n", ambs_result_string(r));
        goto done;
    }

    bind_fbo(GL_READ_FRAMEBUFFER, target_fbo);
    for (y = 0; y < H; ++y) /* GL row 0 is the bottom */
        read_pixels(0, H - 1 - y, W, 1, GL_RGBA, GL_UNSIGNED_BYTE, gpu + (size_t)y * W * 4);
    bind_fbo(GL_READ_FRAMEBUFFER, 0);
    if (!img_write_path(out, gpu, W, H, 4)) {
        fprintf(stderr, "gl_headless: cannot write %s\n", out);
        goto done;
    }
    if (!cpu_frame(&s, &plan, &blur, &cp, cpu)) goto done;
    for (i = 0; i < W * H * 4; ++i) differ += gpu[i] != cpu[i];
    printf("wrote %s (EGL %s)\n", out, egl.platform);
    printf("GL vs CPU reference: %zu of %d bytes differ (the colour pass's GPU blending rounds"
           " on its own; every other pass is exact)\n", differ, W * H * 4);
    status = 0;
done:
    for (i = 0; i < s.count; ++i) ambs_gl_delete_texture(gl, sprites[i].texture); /* 0: none */
    ambs_gl_destroy(gl);
    scene_free(&s);
    egl_headless_close(&egl);
    return status;
}
