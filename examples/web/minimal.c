/* minimal.c - ambshadow on an emscripten WebGL2 context, the least that
   shows shadows: two sprites on a ground, the GL helpers' whole chain each
   frame. `make web` builds it into build/web/minimal.html (emscripten's own
   page). web_demo.c is the full demo; this is the part to copy.

   What a WebGL2 program adds to the native GL loop (README, "In a game
   (GL)"; section 4 of the manual): a context from
   emscripten_webgl_create_context, the loader
   from emscripten_webgl_get_proc_address, and a main loop the browser
   drives (emscripten_set_main_loop), since a page must not block. */
#define AMBSHADOW_IMPLEMENTATION
#include "../../ambshadow.h"

#include <emscripten/emscripten.h>
#include <emscripten/html5.h>
#include <stdio.h>

enum { W = 320, H = 200 };

static ambs_gl *gl;
static ambs_sprite sprites[3];
static ambs_gl_passes passes; /* zero: the seed's plan, sigma 2, the window */
static int frames;

static ambs_gl_proc loader(const char *name) { return (ambs_gl_proc)emscripten_webgl_get_proc_address(name); }

/* A w x h sprite of one colour (straight-alpha RGBA8), as a texture. */
static unsigned int solid(int w, int h, unsigned char r, unsigned char g, unsigned char b)
{
    static unsigned char px[W * H * 4];
    unsigned int texture = 0;
    int i;
    for (i = 0; i < w * h; ++i) {
        px[4 * i] = r;
        px[4 * i + 1] = g;
        px[4 * i + 2] = b;
        px[4 * i + 3] = 255;
    }
    ambs_gl_texture_from_rgba(gl, ambs_image_make(px, w, h, 0), &texture);
    return texture;
}

static void frame(void)
{
    static const unsigned char clear[4] = {0, 0, 0, 0};
    sprites[1].x = 60 + (frames % 120); /* the middle layer moves: its shadow goes with it */
    ambs_gl_clear(gl, clear, 0);                   /* colour and depth */
    ambs_gl_draw_sprites(gl, sprites, 3, 1);       /* back to front, colour + depth */
    ambs_gl_run_passes(gl, &passes);               /* ambient, blur, composite to the canvas */
    if (++frames == 2) printf("minimal: running\n"); /* the browser test waits for this line */
}

int main(void)
{
    EmscriptenWebGLContextAttributes a;
    EMSCRIPTEN_WEBGL_CONTEXT_HANDLE ctx;
    ambs_gl_desc desc = {0};
    char log[2048];
    emscripten_webgl_init_context_attributes(&a);
    a.majorVersion = 2; /* WebGL2 is GLES 3.0: the helpers' "#version 300 es" */
    a.preserveDrawingBuffer = 1;
    ctx = emscripten_webgl_create_context("#canvas", &a);
    if (ctx <= 0 || emscripten_webgl_make_context_current(ctx) != EMSCRIPTEN_RESULT_SUCCESS) {
        printf("minimal: no WebGL2 here\n");
        return 1;
    }
    emscripten_set_canvas_element_size("#canvas", W, H);
    desc.get_proc_address = loader;
    if (ambs_gl_create(&gl, &desc, log, sizeof log) != AMBS_OK || ambs_gl_resize(gl, W, H) != AMBS_OK) {
        printf("minimal: %s\n", log);
        return 1;
    }
    /* layers back to front: a ground (depth 40), a box (120), a post (200);
       depth levels 4 apart are the seed's tightly packed layers, and these
       are farther apart, so say how far: layer_spacing in a plan */
    sprites[0].texture = solid(W, 80, 90, 140, 60);
    sprites[0].width = W, sprites[0].height = 80, sprites[0].y = 120, sprites[0].depth = 40;
    sprites[1].texture = solid(60, 50, 200, 120, 60);
    sprites[1].width = 60, sprites[1].height = 50, sprites[1].y = 95, sprites[1].depth = 120;
    sprites[2].texture = solid(16, 120, 120, 90, 70);
    sprites[2].width = 16, sprites[2].height = 120, sprites[2].x = 230, sprites[2].y = 60, sprites[2].depth = 200;
    {
        static ambs_ambient_plan plan;
        ambs_ambient_params p = ambs_ambient_default();
        p.layer_spacing = 80; /* 40, 120, 200: one layer each */
        p.spread_x = p.spread_y = 12.0f;
        ambs_ambient_plan_init(&plan, &p);
        passes.ambient = &plan;
    }
    emscripten_set_main_loop(frame, 0, 0);
    return 0;
}
