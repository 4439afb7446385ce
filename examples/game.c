/* game.c - what a game does with ambshadow, to copy: a GLFW window, the
   game's own background drawn with its own GL, sprites at the game's own
   layer numbers (64, 128, 192, 255: not the seed's tight packing), the
   library's shadows composited OVER the background, the game's own HUD
   drawn after, and live tuning keys.

   keys  Q/A  spread +/-        W/S  cutoff +/-        E/D  layer spacing +/-
         R/F  strength +/-      T/G  blur sigma +/-    O    over / replace
         L    next quality level (seed, low, medium, high, ultra)
         space  pause           Esc  quit              (settings: title bar)

   game --frames N --screenshot out.ppm [--strength S] [--quality N]  draws N frames,
   saves the window as a PPM (or .png) and exits (the test under Xvfb). */
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "image_io.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <GL/gl.h> /* the game's own drawing: GL 1.1 calls, in every GL */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum { W = 640, H = 360, SPRITES = 9 };

/* The game's art: rounded boxes in a colour, and the layer each sits on. */
typedef struct art { int w, h, layer; unsigned char r, g, b; } art;
static const art arts[SPRITES] = {
    {260, 140, 64, 90, 110, 150},  {200, 180, 64, 80, 100, 140},  {180, 90, 128, 70, 150, 70},
    {240, 70, 128, 60, 140, 60},   {60, 120, 192, 150, 90, 50},   {90, 60, 192, 200, 170, 60},
    {40, 40, 255, 230, 60, 40},    {120, 30, 255, 240, 220, 200}, {70, 50, 255, 60, 200, 230}};

static unsigned char *make_box(const art *a)
{
    unsigned char *px = (unsigned char *)malloc((size_t)a->w * (size_t)a->h * 4);
    int x, y;
    if (!px) return NULL;
    for (y = 0; y < a->h; ++y)
        for (x = 0; x < a->w; ++x) {
            unsigned char *p = px + 4 * ((size_t)y * (size_t)a->w + (size_t)x);
            int dx = x < 8 ? 8 - x : x >= a->w - 8 ? x - (a->w - 9) : 0;
            int dy = y < 8 ? 8 - y : y >= a->h - 8 ? y - (a->h - 9) : 0;
            double shade = 1.0 - 0.3 * y / a->h;
            p[0] = (unsigned char)(a->r * shade);
            p[1] = (unsigned char)(a->g * shade);
            p[2] = (unsigned char)(a->b * shade);
            p[3] = dx * dx + dy * dy <= 64 ? 255 : 0; /* rounded corners */
        }
    return px;
}

typedef struct game {
    ambs_ambient_params ambient;
    ambs_blur_params blur;
    ambs_composite_params composite;
    int quality; /* an ambs_quality, applied over the tuned params */
    int paused, dirty;
} game;

static float clampf(float v, float lo, float hi) { return v < lo ? lo : v > hi ? hi : v; }

static void on_key(GLFWwindow *win, int key, int scancode, int action, int mods)
{
    game *g = (game *)glfwGetWindowUserPointer(win);
    ambs_ambient_params *a = &g->ambient;
    (void)scancode;
    (void)mods;
    if (action == GLFW_RELEASE) return;
    switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(win, 1); break;
    case GLFW_KEY_SPACE: g->paused = !g->paused; break;
    case GLFW_KEY_Q: a->spread_x = a->spread_y = clampf(a->spread_x + 1, 0, 60); break;
    case GLFW_KEY_A: a->spread_x = a->spread_y = clampf(a->spread_x - 1, 0, 60); break;
    case GLFW_KEY_W: a->cutoff = clampf(a->cutoff + 0.01f, a->threshold + 0.01f, 1); break;
    case GLFW_KEY_S: a->cutoff = clampf(a->cutoff - 0.01f, a->threshold + 0.01f, 1); break;
    case GLFW_KEY_E: a->layer_spacing = a->layer_spacing < 255 ? a->layer_spacing + 8 : 255; break;
    case GLFW_KEY_D: a->layer_spacing = a->layer_spacing > 8 ? a->layer_spacing - 8 : 1; break;
    case GLFW_KEY_R: g->composite.strength = clampf(g->composite.strength + 0.05f, 0.05f, 1); break;
    case GLFW_KEY_F: g->composite.strength = clampf(g->composite.strength - 0.05f, 0.05f, 1); break;
    case GLFW_KEY_T: g->blur.sigma = clampf(g->blur.sigma + 0.5f, 0, 21); break;
    case GLFW_KEY_G: g->blur.sigma = clampf(g->blur.sigma - 0.5f, 0, 21); break;
    case GLFW_KEY_L: g->quality = (g->quality + 1) % AMBS_QUALITY_COUNT; break;
    case GLFW_KEY_O:
        g->composite.blend = g->composite.blend == AMBS_BLEND_OVER ? AMBS_BLEND_REPLACE : AMBS_BLEND_OVER;
        break;
    default: return;
    }
    g->dirty = 1;
}

/* The game's own background: a sky in horizontal bands, by scissored clears. */
static void draw_background(int fb_w, int fb_h)
{
    int i;
    glViewport(0, 0, fb_w, fb_h);
    glEnable(GL_SCISSOR_TEST);
    for (i = 0; i < 16; ++i) {
        glScissor(0, fb_h * i / 16, fb_w, fb_h / 16 + 1);
        glClearColor(0.35f + 0.03f * (float)i, 0.55f + 0.02f * (float)i, 0.95f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);
}

/* The game's own HUD after the library: a bar at the top. */
static void draw_hud(int fb_w, int fb_h)
{
    glEnable(GL_SCISSOR_TEST);
    glScissor(10, fb_h - 20, fb_w / 3, 10);
    glClearColor(1.0f, 0.85f, 0.2f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
}

static int save_window(const char *path, int fb_w, int fb_h)
{
    unsigned char *px = (unsigned char *)malloc((size_t)fb_w * (size_t)fb_h * 4);
    unsigned char *flipped = (unsigned char *)malloc((size_t)fb_w * (size_t)fb_h * 4);
    int y, ok = px && flipped;
    if (ok) {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, fb_w, fb_h, GL_RGBA, GL_UNSIGNED_BYTE, px);
        for (y = 0; y < fb_h; ++y) /* GL's rows run bottom-up */
            memcpy(flipped + (size_t)y * (size_t)fb_w * 4, px + (size_t)(fb_h - 1 - y) * (size_t)fb_w * 4,
                   (size_t)fb_w * 4);
        ok = img_write_path(path, flipped, fb_w, fb_h, 4);
    }
    free(px);
    free(flipped);
    return ok;
}

int main(int argc, char **argv)
{
    static const unsigned char transparent[4] = {0, 0, 0, 0};
    GLFWwindow *win;
    ambs_gl *gl = NULL;
    ambs_gl_desc desc;
    ambs_sprite sprites[SPRITES];
    unsigned char *pixels[SPRITES];
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_gl_passes passes;
    ambs_result r;
    game g;
    char log[4096], title[200];
    const char *screenshot = NULL;
    long frame = 0, frames = -1;
    float strength = 1.0f;
    int i, status = 1, quality = 0;
    for (i = 1; i + 1 < argc; i += 2) {
        if (!strcmp(argv[i], "--frames")) frames = atol(argv[i + 1]);
        else if (!strcmp(argv[i], "--screenshot")) screenshot = argv[i + 1];
        else if (!strcmp(argv[i], "--strength")) strength = (float)atof(argv[i + 1]);
        else if (!strcmp(argv[i], "--quality")) quality = atoi(argv[i + 1]);
    }
    if (!glfwInit()) {
        fprintf(stderr, "game: glfwInit failed (no display?)\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, 1);
    glfwWindowHint(GLFW_RESIZABLE, 0);
    win = glfwCreateWindow(W, H, "game", NULL, NULL);
    if (!win) {
        fprintf(stderr, "game: no GL 3.3 core window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(win);
    glfwSwapInterval(1);

    /* The library: a context, its targets at the window's size, plans. */
    memset(&desc, 0, sizeof desc);
    desc.get_proc_address = glfwGetProcAddress;
    memset(&g, 0, sizeof g);
    g.ambient = ambs_ambient_default();
    g.ambient.layer_spacing = 64; /* our layers are 64 levels apart */
    g.ambient.spread_x = g.ambient.spread_y = 12.0f;
    g.ambient.offset_x = 4.0f;
    g.ambient.offset_y = 6.0f;
    g.blur = ambs_blur_default();
    g.composite = ambs_composite_default();
    g.composite.strength = strength;
    g.composite.blend = AMBS_BLEND_OVER; /* keep our background */
    g.quality = quality >= 0 && quality < AMBS_QUALITY_COUNT ? quality : 0;
    g.dirty = 1;
    glfwSetWindowUserPointer(win, &g);
    glfwSetKeyCallback(win, on_key);
    memset(sprites, 0, sizeof sprites);
    memset(pixels, 0, sizeof pixels);
    if ((r = ambs_gl_create(&gl, &desc, log, sizeof log)) != AMBS_OK) {
        fprintf(stderr, "game: %s\n%s\n", ambs_result_string(r), log);
        goto done;
    }
    {
        int fb_w, fb_h;
        glfwGetFramebufferSize(win, &fb_w, &fb_h);
        if ((r = ambs_gl_resize(gl, fb_w, fb_h)) != AMBS_OK) {
            fprintf(stderr, "game: %s\n", ambs_result_string(r));
            goto done;
        }
    }
    for (i = 0; i < SPRITES; ++i) {
        if (!(pixels[i] = make_box(&arts[i]))) goto done;
        sprites[i].rgba = pixels[i];
        sprites[i].width = arts[i].w;
        sprites[i].height = arts[i].h;
        sprites[i].depth = (unsigned char)arts[i].layer;
        if ((r = ambs_gl_texture_from_rgba(gl, ambs_image_make(pixels[i], arts[i].w, arts[i].h, 0),
            &sprites[i].texture)) != AMBS_OK) {
            fprintf(stderr, "game: %s\n", ambs_result_string(r));
            goto done;
        }
    }
    memset(&passes, 0, sizeof passes);
    passes.ambient = &plan;
    passes.blur = &blur;
    passes.composite = &g.composite;

    while (!glfwWindowShouldClose(win) && (frames < 0 || frame < frames)) {
        int fb_w, fb_h;
        double t = (double)frame / 60.0;
        if (g.dirty) { /* the level's sample set and blur shape over the tuned values */
            ambs_ambient_params ap = g.ambient;
            ambs_blur_params bp = g.blur;
            ambs_quality_apply((ambs_quality)g.quality, &ap, &bp);
            if ((r = ambs_ambient_plan_init(&plan, &ap)) != AMBS_OK ||
                (r = ambs_blur_plan_init(&blur, &bp)) != AMBS_OK) {
                fprintf(stderr, "game: %s\n", ambs_result_string(r));
                goto done;
            }
            snprintf(title, sizeof title, "game | %s | spread %.0f cutoff %.2f layer spacing %d strength %.2f blur %.1f %s",
                     ambs_quality_name((ambs_quality)g.quality), g.ambient.spread_x, g.ambient.cutoff,
                     g.ambient.layer_spacing, g.composite.strength, g.blur.sigma,
                     g.composite.blend == AMBS_BLEND_OVER ? "over" : "replace");
            glfwSetWindowTitle(win, title);
            g.dirty = 0;
        }
        for (i = 0; i < SPRITES; ++i) { /* nearer layers move further */
            double speed = arts[i].layer / 64.0;
            sprites[i].x = (int)fmod(60.0 * i + (g.paused ? 0 : 30.0 * t * speed), (double)(W + 200)) - 150;
            sprites[i].y = H - arts[i].h - 20 * (4 - arts[i].layer / 64) - (i % 3) * 25;
        }
        glfwGetFramebufferSize(win, &fb_w, &fb_h);
        draw_background(fb_w, fb_h);                   /* 1. ours, with our GL      */
        ambs_gl_clear(gl, transparent, 0);             /* 2. the library's targets  */
        ambs_gl_draw_sprites(gl, sprites, SPRITES, 1); /*    our sprites, our layers */
        passes.target.fb_width = fb_w;                 /* 3. shadows, over our frame */
        passes.target.fb_height = fb_h;
        if ((r = ambs_gl_run_passes(gl, &passes)) != AMBS_OK) {
            fprintf(stderr, "game: %s\n", ambs_result_string(r));
            goto done;
        }
        draw_hud(fb_w, fb_h);                          /* 4. ours again             */
        if (screenshot && frames >= 0 && frame == frames - 1 && !save_window(screenshot, fb_w, fb_h)) {
            fprintf(stderr, "game: cannot write %s\n", screenshot);
            goto done;
        }
        glfwSwapBuffers(win);
        glfwPollEvents();
        ++frame;
    }
    status = 0;
done:
    for (i = 0; i < SPRITES; ++i) {
        ambs_gl_delete_texture(gl, sprites[i].texture);
        free(pixels[i]);
    }
    ambs_gl_destroy(gl);
    glfwDestroyWindow(win);
    glfwTerminate();
    return status;
}
