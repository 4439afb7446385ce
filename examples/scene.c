/* scene - the main example: builds the procedural parallax scene, runs the
   whole CPU pipeline of ambshadow.h and writes the seed's five stage images:
       scene_colour.png  scene_depth.png  scene_raw_ambient.png
       scene_blurred_ambient.png  scene_final.png
   usage: scene [output-directory] [width height]    (default . 800 600) */
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "image_io.h"
#include "scene_build.h"

#include <stdio.h>
#include <string.h>

enum { PATH_BYTES = 4096 }; /* a stage's path: the directory, "/", its name */

static int write_stage(const char *dir, const char *name, const unsigned char *px, int w, int h,
                       int channels)
{
    char path[PATH_BYTES];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (!img_write_path(path, px, w, h, channels)) {
        fprintf(stderr, "scene: cannot write %s\n", path);
        return 0;
    }
    printf("wrote %s\n", path);
    return 1;
}

static int check(ambs_result r, const char *what)
{
    if (r != AMBS_OK) fprintf(stderr, "scene: %s: %s\n", what, ambs_result_string(r));
    return r == AMBS_OK;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : ".";
    int w = argc > 3 ? atoi(argv[2]) : 800, h = argc > 3 ? atoi(argv[3]) : 600, ok;
    ambs_ambient_params ap;
    ambs_ambient_plan plan;
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan blur;
    ambs_composite_params cp = ambs_composite_default();
    unsigned char *colour, *depth, *raw, *tmp, *blurred, *final_rgba;
    scene s;
    size_t n;
    if (w < 16 || h < 16 || w > 8192 || h > 8192) {
        fprintf(stderr, "usage: scene [output-directory] [width height] (16..8192)\n");
        return 2;
    }
    /* The default parameters are the seed's at 800x600; scale them with the screen. */
    ap = ambs_ambient_seed_shader(w, h);
    if (!scene_build(&s, w, h)) {
        fprintf(stderr, "scene: out of memory\n");
        return 1;
    }
    n = (size_t)w * (size_t)h;
    colour = (unsigned char *)malloc(n * 4);
    final_rgba = (unsigned char *)malloc(n * 4);
    depth = (unsigned char *)malloc(n);
    raw = (unsigned char *)malloc(n);
    tmp = (unsigned char *)malloc(n);
    blurred = (unsigned char *)malloc(n);
    ok = colour && final_rgba && depth && raw && tmp && blurred;
    if (!ok) fprintf(stderr, "scene: out of memory\n");
    ok = ok && check(ambs_ambient_plan_init(&plan, &ap), "ambient parameters") &&
         check(ambs_blur_plan_init(&blur, &bp), "blur parameters");
    if (ok) {
        scene_scroll(&s, 0.0);
        scene_clear(&s, colour, depth);
        /* each buffer as an image: pixels, width, height, stride (0: packed) */
        ambs_image c = ambs_image_make(colour, w, h, 0), d = ambs_image_make(depth, w, h, 0);
        ambs_image a = ambs_image_make(raw, w, h, 0), t = ambs_image_make(tmp, w, h, 0);
        ambs_image b = ambs_image_make(blurred, w, h, 0), f = ambs_image_make(final_rgba, w, h, 0);
        ok = check(ambs_draw_sprites(s.sprite, s.count, c, d), "sprites") &&
             check(ambs_ambient_u8(&plan, d, a), "ambient") &&
             check(ambs_blur_u8(&blur, a, d, t, b), "blur") &&
             check(ambs_composite(&cp, c, b, f), "composite");
    }
    { /* the five stages; first every path's length, so that none is cut short
         (it would name another file) and, where one would be, none is written */
        const struct { const char *name; const unsigned char *pixels; int channels; } stage[] = {
            {"scene_colour.png", colour, 4}, {"scene_depth.png", depth, 1}, {"scene_raw_ambient.png", raw, 1},
            {"scene_blurred_ambient.png", blurred, 1}, {"scene_final.png", final_rgba, 4}};
        const size_t stages = sizeof stage / sizeof stage[0];
        size_t i, longest = 0;
        for (i = 0; i < stages; ++i)
            if (strlen(stage[i].name) > longest) longest = strlen(stage[i].name);
        if (ok && strlen(dir) + 1 + longest >= PATH_BYTES) {
            fprintf(stderr, "scene: an output directory of %lu characters: at most %lu\n", (unsigned long)strlen(dir),
                    (unsigned long)(PATH_BYTES - 2 - longest));
            ok = 0;
        }
        for (i = 0; ok && i < stages; ++i) ok = write_stage(dir, stage[i].name, stage[i].pixels, w, h, stage[i].channels);
    }
    free(colour);
    free(final_rgba);
    free(depth);
    free(raw);
    free(tmp);
    free(blurred);
    scene_free(&s);
    return ok ? 0 : 1;
}
