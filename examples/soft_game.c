/* soft_game.c - a software-rendered game on ambshadow's CPU path, to copy:
   its own framebuffer, five parallax layers at the game's own depths (a
   layer table: 20, 70, 150, 200, 250, not the seed's tight packing), each
   scrolling at its own speed, sprites cut from one sprite sheet (cells,
   flips), and the whole shading in one call, ambs_shade_rows, split over
   two threads, each with its own scratch.

   With SDL2 (make builds build/soft_game_sdl where pkg-config finds sdl2):
   a window; L cycles the quality level, space pauses, Esc quits.
   Without it: frames drawn, the last saved (.png or .ppm).

   soft_game [--frames N] [--save FILE] [--threads 1|2] [--quality Q]
             [--strength S]      draws N frames (default 60; with --save the
                                 last is saved, as the test does) */
#define _POSIX_C_SOURCE 200112L /* pthreads */
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "image_io.h"

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef SOFT_GAME_SDL
#include <SDL.h>
#endif

enum { W = 640, H = 360, LAYERS = 5, PER_LAYER = 7, SHEET_W = 96, SHEET_H = 48, BAND_W = W + 64, BAND_H = 140 };

/* The game's own depths, back to front: whatever its author picked. The
   layer table also lists the sky (0), the farthest layer: a depth below
   the first listed layer counts as that layer, and the sky must be one
   behind the hills to receive their shadows. */
static const unsigned char layer_depth[LAYERS] = {20, 70, 150, 200, 250};
static const unsigned char layer_table[LAYERS + 1] = {0, 20, 70, 150, 200, 250};
static const int layer_speed[LAYERS] = {1, 2, 3, 5, 8}; /* pixels a frame: parallax */

/* The sheet: three 32x48 cells (a hill, a tree, a crate), drawn by code. */
static void make_sheet(unsigned char *px)
{
    int x, y;
    for (y = 0; y < SHEET_H; ++y)
        for (x = 0; x < SHEET_W; ++x) {
            unsigned char *p = px + 4 * (y * SHEET_W + x);
            int cell = x / 32, cx = x % 32 - 16, on = 0;
            unsigned char r = 0, g = 0, b = 0;
            if (cell == 0) { on = y > 18 + cx * cx / 12; r = 90, g = 150, b = 80; }              /* hill */
            else if (cell == 1) { on = (y < 30 && cx * cx + (y - 15) * (y - 15) < 150) || (y >= 30 && cx > -3 && cx < 3);
                                  r = y < 30 ? 40 : 110, g = y < 30 ? 130 : 80, b = 40; }           /* tree */
            else { on = y >= 16 && cx > -14 && cx < 14; r = 170, g = 120, b = 60;                  /* crate */
                   if ((y - 16) % 8 == 0 || cx == -13 || cx == 13) r = 120, g = 80, b = 40; }
            p[0] = r, p[1] = g, p[2] = b, p[3] = on ? 255 : 0;
        }
}

/* A layer's ground: a band with a wavy top, period 64 px (so it scrolls
   by wrapping), bluer and lighter the farther it is. */
static void make_band(unsigned char *px, int layer)
{
    int x, y;
    for (y = 0; y < BAND_H; ++y)
        for (x = 0; x < BAND_W; ++x) {
            unsigned char *p = px + 4 * (y * BAND_W + x);
            int c = x % 64 - 32, top = 10 + (c * c) / (40 + 10 * layer) + (layer * 7) % 5;
            p[0] = (unsigned char)(50 + 12 * (LAYERS - layer) + y / 4);
            p[1] = (unsigned char)(100 + 18 * (LAYERS - layer));
            p[2] = (unsigned char)(60 + 25 * (LAYERS - layer));
            p[3] = y >= top ? 255 : 0;
        }
}

typedef struct game {
    unsigned char *colour, *depth, *out, *scratch[2], sheet[SHEET_W * SHEET_H * 4], band[LAYERS][BAND_W * BAND_H * 4];
    size_t scratch_size;
    ambs_sprite sprites[LAYERS * (PER_LAYER + 1)];
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_composite_params composite;
    int quality, threads, frame;
} game;

/* The plans for a quality level, at the game's own layer depths; 0 where
   the library refuses a value (the message says which). */
static int set_quality(game *g, int q, float strength)
{
    ambs_ambient_params ap = ambs_ambient_seed_shader(W, H); /* the seed's look at this size */
    ambs_blur_params bp = ambs_blur_default();
    ambs_result r;
    ap.layers = bp.layers = layer_table; /* the blur too: each layer its own surface */
    ap.layer_count = bp.layer_count = LAYERS + 1;
    ap.cutoff = 0.12f; /* up to 7 layers in front cast (0.08: 5) */
    g->quality = q % AMBS_QUALITY_COUNT;
    g->composite = ambs_composite_default();
    g->composite.strength = strength;
    if ((r = ambs_quality_apply((ambs_quality)g->quality, &ap, &bp)) != AMBS_OK ||
        (r = ambs_ambient_plan_init(&g->plan, &ap)) != AMBS_OK || (r = ambs_blur_plan_init(&g->blur, &bp)) != AMBS_OK) {
        fprintf(stderr, "soft_game: %s\n", ambs_result_string(r));
        return 0;
    }
    if (!(strength > 0.0f && strength <= 1.0f)) { /* the composite checks it per call; say it once, here */
        fprintf(stderr, "soft_game: --strength %g: must be in (0, 1]\n", (double)strength);
        return 0;
    }
    return 1;
}

/* The world at frame f: each layer's sprites scrolled by its own speed. */
static void place(game *g)
{
    int l, i;
    for (l = 0; l < LAYERS; ++l) {
        ambs_sprite *band = &g->sprites[l * (PER_LAYER + 1)]; /* the ground first, then what stands on it */
        memset(band, 0, sizeof *band);
        band->rgba = g->band[l];
        band->width = BAND_W;
        band->height = BAND_H;
        band->x = -((g->frame * layer_speed[l]) % 64);
        band->y = 150 + 45 * l;
        band->depth = layer_depth[l];
        for (i = 0; i < PER_LAYER; ++i) {
            ambs_sprite *s = &g->sprites[l * (PER_LAYER + 1) + 1 + i];
            int span = W + 96, x = (i * span / PER_LAYER + 37 * l - g->frame * layer_speed[l]) % span;
            memset(s, 0, sizeof *s);
            s->rgba = g->sheet;
            s->width = SHEET_W;
            s->height = SHEET_H;
            s->src_x = 32 * ((i + l) % 3); /* a cell of the sheet */
            s->src_width = 32;
            s->src_height = SHEET_H;
            s->flip = i % 2 ? AMBS_FLIP_X : 0;
            s->x = (x < 0 ? x + span : x) - 48;
            s->y = 118 + 45 * l - (i * 13) % 20;
            s->depth = layer_depth[l];
        }
    }
    /* an interleaved level's pattern goes with each layer (its own
       scroll, whole pixels; the sky, table entry 0, stands still), so it
       crawls on none */
    for (l = 0; l < LAYERS; ++l) g->plan.layer_pattern_x[l + 1] = g->frame * layer_speed[l];
}

typedef struct job { game *g; int y0, y1, k; ambs_result r; } job;

static void *shade_band(void *arg)
{
    const job *j = (const job *)arg;
    ambs_shade_desc d;
    memset(&d, 0, sizeof d);
    d.depth = j->g->depth;
    d.colour = j->g->colour;
    d.out = j->g->out;
    d.width = W;
    d.height = H;
    d.ambient = &j->g->plan;
    d.blur = &j->g->blur;
    d.composite = &j->g->composite;
    d.scratch = j->g->scratch[j->k];
    d.scratch_size = j->g->scratch_size;
    ((job *)arg)->r = ambs_shade_rows(&d, j->y0, j->y1); /* any split gives the same bytes */
    return NULL;
}

/* One frame: sky and ground, the sprites back to front, then the shading;
   0 (with the library's reason said) where a call refuses. */
static int draw(game *g)
{
    ambs_result r;
    job jobs[2];
    pthread_t t;
    int y, x, k;
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) {
            unsigned char *p = g->colour + 4 * (y * W + x);
            p[0] = (unsigned char)(120 + y / 6), p[1] = (unsigned char)(170 + y / 8), p[2] = 235, p[3] = 255;
            g->depth[y * W + x] = 0; /* the sky: behind every layer */
        }
    place(g);
    if ((r = ambs_draw_sprites(g->sprites, LAYERS * (PER_LAYER + 1), ambs_image_make(g->colour, W, H, 0),
        ambs_image_make(g->depth, W, H, 0))) != AMBS_OK) {
        fprintf(stderr, "soft_game: %s\n", ambs_result_string(r));
        return 0;
    }
    for (k = 0; k < 2; ++k) { /* the top and bottom halves (one thread: both here, in turn) */
        jobs[k].g = g;
        jobs[k].k = k;
        jobs[k].y0 = k * H / 2;
        jobs[k].y1 = (k + 1) * H / 2;
    }
    if (g->threads == 2 && pthread_create(&t, NULL, shade_band, &jobs[1]) == 0) {
        shade_band(&jobs[0]);
        pthread_join(t, NULL);
    } else {
        shade_band(&jobs[0]);
        shade_band(&jobs[1]);
    }
    ++g->frame;
    for (k = 0; k < 2; ++k)
        if (jobs[k].r != AMBS_OK) {
            fprintf(stderr, "soft_game: %s\n", ambs_result_string(jobs[k].r));
            return 0;
        }
    return 1;
}

int main(int argc, char **argv)
{
    static game g;
    const char *save = NULL;
    int frames = 60, frames_given = 0, i, q = 0;
    float strength = 1.0f;
    for (i = 1; i < argc; ++i) {
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(argv[i], "--frames") && v) frames = atoi(v), frames_given = 1, ++i;
        else if (!strcmp(argv[i], "--save") && v) save = v, ++i;
        else if (!strcmp(argv[i], "--threads") && v) g.threads = atoi(v), ++i;
        else if (!strcmp(argv[i], "--quality") && v) q = atoi(v), ++i;
        else if (!strcmp(argv[i], "--strength") && v) strength = (float)atof(v), ++i;
        else {
            fprintf(stderr, "usage: soft_game [--frames N] [--save FILE] [--threads 1|2] [--quality 0..%d] [--strength S]\n",
                    AMBS_QUALITY_COUNT - 1);
            return 2;
        }
    }
    if (g.threads != 1) g.threads = 2;
    g.colour = (unsigned char *)malloc((size_t)W * H * 4);
    g.out = (unsigned char *)calloc((size_t)W * H, 4);
    g.depth = (unsigned char *)malloc((size_t)W * H);
    make_sheet(g.sheet);
    for (i = 0; i < LAYERS; ++i) make_band(g.band[i], i);
    if (!g.colour || !g.out || !g.depth) {
        fprintf(stderr, "soft_game: out of memory\n");
        return 1;
    }
    if (q < 0 || q >= AMBS_QUALITY_COUNT) {
        fprintf(stderr, "soft_game: --quality %d: needs 0..%d\n", q, AMBS_QUALITY_COUNT - 1);
        return 1;
    }
    if (!set_quality(&g, q, strength)) return 1;
    { /* scratch for the levels' blur: each uses the default sigma (2), so one size serves them all */
        ambs_blur_params bp = ambs_blur_default();
        ambs_blur_plan widest;
        ambs_blur_plan_init(&widest, &bp);
        g.scratch_size = ambs_shade_scratch_size(&widest, W, 0);
        g.scratch[0] = (unsigned char *)malloc(g.scratch_size);
        g.scratch[1] = (unsigned char *)malloc(g.scratch_size);
        if (!g.scratch[0] || !g.scratch[1]) return 1;
    }
#ifdef SOFT_GAME_SDL
    {
        SDL_Window *win;
        SDL_Renderer *ren;
        SDL_Texture *tex;
        int running = 1, paused = 0, n = 0;
        if (SDL_Init(SDL_INIT_VIDEO) != 0) {
            fprintf(stderr, "soft_game: %s\n", SDL_GetError());
            return 1;
        }
        win = SDL_CreateWindow("soft_game: L = quality", SDL_WINDOWPOS_UNDEFINED, SDL_WINDOWPOS_UNDEFINED, W, H, 0);
        ren = win ? SDL_CreateRenderer(win, -1, SDL_RENDERER_SOFTWARE) : NULL;
        tex = ren ? SDL_CreateTexture(ren, SDL_PIXELFORMAT_ABGR8888, SDL_TEXTUREACCESS_STREAMING, W, H) : NULL;
        if (!tex) {
            fprintf(stderr, "soft_game: %s\n", SDL_GetError());
            return 1;
        }
        while (running && (!frames_given || n < frames)) { /* a window runs until Esc, or N frames */
            SDL_Event e;
            while (SDL_PollEvent(&e)) {
                if (e.type == SDL_QUIT || (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_ESCAPE)) running = 0;
                if (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_l) set_quality(&g, g.quality + 1, strength);
                if (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_SPACE) paused = !paused;
            }
            if (!paused && !draw(&g)) return 1;
            SDL_UpdateTexture(tex, NULL, g.out, W * 4); /* RGBA bytes: ABGR8888 on little-endian */
            SDL_RenderCopy(ren, tex, NULL, NULL);
            SDL_RenderPresent(ren);
            ++n;
        }
        SDL_DestroyTexture(tex);
        SDL_DestroyRenderer(ren);
        SDL_DestroyWindow(win);
        SDL_Quit();
        printf("soft_game: %d frames in a window (SDL2), quality %s\n", n, ambs_quality_name((ambs_quality)g.quality));
    }
#else
    (void)frames_given; /* frames into a PNG: always N of them */
    for (i = 0; i < frames; ++i)
        if (!draw(&g)) return 1;
    printf("soft_game: %d frames, %d thread(s), quality %s, CPU path %s\n", frames, g.threads,
           ambs_quality_name((ambs_quality)g.quality), ambs_cpu_path());
#endif
    if (save && !img_write_path(save, g.out, W, H, 4)) {
        fprintf(stderr, "soft_game: cannot write %s\n", save);
        return 1;
    }
    free(g.colour);
    free(g.out);
    free(g.depth);
    free(g.scratch[0]);
    free(g.scratch[1]);
    return 0;
}
