/* gl_demo - the parallax scene in a window (GLFW, GL 3.3 core), scrolling,
   with ambient shadows from the GL helpers, tuned live.

   keys  1..5   show colour, depth, raw ambient, blurred ambient, final
         space  pause / resume scrolling      left/right  scroll by hand
         Q/A    spread  +/-                   W/S  offset x +/-
         E/D    offset y +/-                  R/F  cutoff +/-
         T/G    threshold +/-                 Y/H  blur sigma +/-
         U/J    strength +/-                  B    depth-aware blur on/off
         I/K    layer spacing +/-
         Esc    quit                          (settings go to the title bar) */
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "scene_build.h"

#include <GLFW/glfw3.h>
#include <stdio.h>

enum { W = 800, H = 600 };

typedef struct demo {
    ambs_ambient_params ambient;
    ambs_blur_params blur;
    ambs_composite_params composite;
    int stage, paused, dirty;
    double scroll;
} demo;

static float clampf(float v, float lo, float hi) { return v < lo ? lo : v > hi ? hi : v; }

static void on_key(GLFWwindow *win, int key, int scancode, int action, int mods)
{
    demo *d = (demo *)glfwGetWindowUserPointer(win);
    ambs_ambient_params *a = &d->ambient;
    (void)scancode;
    (void)mods;
    if (action == GLFW_RELEASE) return;
    switch (key) {
    case GLFW_KEY_ESCAPE: glfwSetWindowShouldClose(win, 1); break;
    case GLFW_KEY_1: case GLFW_KEY_2: case GLFW_KEY_3: case GLFW_KEY_4: case GLFW_KEY_5:
        d->stage = key - GLFW_KEY_1; break;
    case GLFW_KEY_SPACE: d->paused = !d->paused; break;
    case GLFW_KEY_LEFT: d->scroll -= 8; break;
    case GLFW_KEY_RIGHT: d->scroll += 8; break;
    case GLFW_KEY_Q: a->spread_x = clampf(a->spread_x * 1.1f, 0, 200); a->spread_y = clampf(a->spread_y * 1.1f, 0, 200); break;
    case GLFW_KEY_A: a->spread_x /= 1.1f; a->spread_y /= 1.1f; break;
    case GLFW_KEY_W: a->offset_x += 0.5f; break;
    case GLFW_KEY_S: a->offset_x -= 0.5f; break;
    case GLFW_KEY_E: a->offset_y += 0.5f; break;
    case GLFW_KEY_D: a->offset_y -= 0.5f; break;
    case GLFW_KEY_R: a->cutoff = clampf(a->cutoff + 0.005f, a->threshold + 0.005f, 1); break;
    case GLFW_KEY_F: a->cutoff = clampf(a->cutoff - 0.005f, a->threshold + 0.005f, 1); break;
    case GLFW_KEY_T: a->threshold = clampf(a->threshold + 0.002f, 0, a->cutoff - 0.005f); break;
    case GLFW_KEY_G: a->threshold = clampf(a->threshold - 0.002f, 0, a->cutoff - 0.005f); break;
    case GLFW_KEY_Y: d->blur.sigma = clampf(d->blur.sigma + 0.25f, 0, 20); break;
    case GLFW_KEY_H: d->blur.sigma = clampf(d->blur.sigma - 0.25f, 0, 20); break;
    case GLFW_KEY_U: d->composite.strength = clampf(d->composite.strength + 0.05f, 0, 1); break;
    case GLFW_KEY_J: d->composite.strength = clampf(d->composite.strength - 0.05f, 0, 1); break;
    case GLFW_KEY_B: d->blur.depth_aware = !d->blur.depth_aware; break;
    case GLFW_KEY_I: a->layer_spacing = a->layer_spacing < 255 ? a->layer_spacing + 1 : 255; break;
    case GLFW_KEY_K: a->layer_spacing = a->layer_spacing > 1 ? a->layer_spacing - 1 : 1; break;
    default: return;
    }
    d->dirty = 1;
}

/* What keys 1..5 show. */
static const ambs_gl_texture_id stage_texture[4] = {AMBS_GL_COLOUR, AMBS_GL_DEPTH,
                                                    AMBS_GL_RAW_AMBIENT, AMBS_GL_AMBIENT};

int main(void)
{
    GLFWwindow *win;
    ambs_gl *gl = NULL;
    ambs_gl_desc desc;
    ambs_sprite sprites[SCENE_MAX_SPRITES];
    ambs_gl_passes passes;
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    static const unsigned char clear[4] = {0, 0, 0, 0};
    char log[4096], title[256];
    demo d;
    scene s;
    ambs_result r;
    int i;
    if (!glfwInit()) {
        fprintf(stderr, "gl_demo: glfwInit failed\n");
        return 1;
    }
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, 1);
    win = glfwCreateWindow(W, H, "ambshadow", NULL, NULL);
    if (!win) {
        fprintf(stderr, "gl_demo: no GL 3.3 core window\n");
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(win);
    glfwSwapInterval(1);
    memset(&desc, 0, sizeof desc);
    desc.get_proc_address = glfwGetProcAddress;
    memset(&d, 0, sizeof d);
    d.ambient = ambs_ambient_seed_shader(W, H);
    d.blur = ambs_blur_default();
    d.composite = ambs_composite_default();
    d.stage = 4;
    d.dirty = 1;
    glfwSetWindowUserPointer(win, &d);
    glfwSetKeyCallback(win, on_key);
    memset(sprites, 0, sizeof sprites);
    if (!scene_build(&s, W, H)) return 1;
    if ((r = ambs_gl_create(&gl, &desc, log, sizeof log)) != AMBS_OK ||
        (r = ambs_gl_resize(gl, W, H)) != AMBS_OK) {
        fprintf(stderr, "gl_demo: %s\n%s", ambs_result_string(r), log);
        return 1;
    }
    for (i = 0; i < s.count; ++i) { /* the CPU's sprites, each with a texture */
        sprites[i] = s.sprite[i];
        ambs_gl_texture_from_rgba(gl,
            ambs_image_make(sprites[i].rgba, sprites[i].width, sprites[i].height, 0), &sprites[i].texture);
    }
    memset(&passes, 0, sizeof passes);
    passes.ambient = &plan;
    passes.blur = &blur;
    passes.composite = &d.composite;
    while (!glfwWindowShouldClose(win)) {
        int fb_w, fb_h;
        if (d.dirty) {
            if (ambs_ambient_plan_init(&plan, &d.ambient) != AMBS_OK ||
                ambs_blur_plan_init(&blur, &d.blur) != AMBS_OK)
                break;
            snprintf(title, sizeof title,
                     "ambshadow | spread %.1f,%.1f offset %.1f,%.1f thr %.3f cut %.3f spacing %d blur %.2f%s str %.2f",
                     d.ambient.spread_x, d.ambient.spread_y, d.ambient.offset_x, d.ambient.offset_y,
                     d.ambient.threshold, d.ambient.cutoff, d.ambient.layer_spacing, d.blur.sigma,
                     d.blur.depth_aware ? " aware" : "", d.composite.strength);
            glfwSetWindowTitle(win, title);
            d.dirty = 0;
        }
        if (!d.paused) d.scroll += 1.0;
        scene_scroll(&s, d.scroll);
        for (i = 0; i < s.count; ++i) {
            sprites[i].x = s.sprite[i].x;
            sprites[i].y = s.sprite[i].y;
        }
        glfwGetFramebufferSize(win, &fb_w, &fb_h);
        passes.target.fb_width = fb_w;
        passes.target.fb_height = fb_h;
        ambs_gl_clear(gl, clear, 0);
        ambs_gl_draw_sprites(gl, sprites, s.count, 1);
        ambs_gl_ambient(gl, &passes);
        ambs_gl_blur(gl, &passes);
        if (d.stage == 4) ambs_gl_composite(gl, &passes);
        else ambs_gl_show(gl, stage_texture[d.stage], &passes.target);
        glfwSwapBuffers(win);
        glfwPollEvents();
    }
    for (i = 0; i < s.count; ++i) ambs_gl_delete_texture(gl, sprites[i].texture);
    ambs_gl_destroy(gl);
    scene_free(&s);
    glfwDestroyWindow(win);
    glfwTerminate();
    return 0;
}
