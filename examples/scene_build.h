/* scene_build.h - the examples' procedural parallax scene, after the seed's
   test scene: a sky, far mountains, six tightly packed hill layers, trees
   and the letters "AMBIENT" between them. Every element, the sky too, is an
   RGBA8 sprite with a layer depth, drawn back to front with
   ambs_draw_sprites (or ambs_gl_draw_sprites).
   Needs ambshadow.h included first (declarations only). */
#ifndef SCENE_BUILD_H
#define SCENE_BUILD_H

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define SCENE_MAX_SPRITES 48

typedef struct scene {
    int width, height, count;
    ambs_sprite sprite[SCENE_MAX_SPRITES];
    unsigned char *pixels[SCENE_MAX_SPRITES]; /* owned sprite pixels        */
    int home_x[SCENE_MAX_SPRITES];            /* x at scroll 0              */
    int wrap[SCENE_MAX_SPRITES];              /* x repeats with this period,
                                                 0 = fixed (the sky)        */
} scene;

static inline unsigned scene__hash(unsigned x, unsigned y)
{
    unsigned h = x * 374761393u + y * 668265263u;
    h = (h ^ (h >> 13)) * 1274126177u;
    return h ^ (h >> 16);
}

static inline unsigned char scene__u8(double v) { return (unsigned char)(v < 0 ? 0 : v > 255 ? 255 : v + 0.5); }

static inline void scene__put(unsigned char *p, double r, double g, double b, double a)
{
    p[0] = scene__u8(r);
    p[1] = scene__u8(g);
    p[2] = scene__u8(b);
    p[3] = scene__u8(a);
}

static unsigned char *scene__add(scene *s, int w, int h, int x, int y, int depth, int wrap)
{
    int i = s->count;
    unsigned char *px;
    if (i >= SCENE_MAX_SPRITES) return NULL;
    px = (unsigned char *)calloc((size_t)w * (size_t)h, 4);
    if (!px) return NULL;
    s->pixels[i] = px;
    s->sprite[i].rgba = px;
    s->sprite[i].width = w;
    s->sprite[i].height = h;
    s->sprite[i].stride = 0;
    s->sprite[i].x = x;
    s->sprite[i].y = y;
    s->sprite[i].depth = (unsigned char)depth;
    s->home_x[i] = x;
    s->wrap[i] = wrap;
    s->count++;
    return px;
}

/* A ridge line: height above the sprite's bottom at column x, periodic in
   the screen width so a sprite twice as wide tiles when it scrolls. */
static double scene__ridge(int layer, int x, int period, double amplitude)
{
    double t = 6.283185307179586 * (double)x / (double)period;
    return amplitude * (0.55 * sin(t * (2 + layer % 3) + layer * 1.7) +
                        0.30 * sin(t * (5 + layer) + layer * 0.6) +
                        0.15 * sin(t * (11 + 2 * layer) + layer));
}

/* A layer of ground 2*width wide whose top edge follows a ridge line,
   antialiased (coverage alpha) so the colour pass blends and the depth
   pass alpha-tests. */
static inline int scene__hill(scene *s, int layer, int top, double amplitude, int depth,
                       double r, double g, double b)
{
    int w = 2 * s->width, h = s->height - top, x, y;
    unsigned char *px = scene__add(s, w, h, 0, top, depth, s->width);
    if (!px) return 0;
    for (x = 0; x < w; ++x) {
        double edge = amplitude + 4 + scene__ridge(layer, x, s->width, amplitude);
        for (y = 0; y < h; ++y) {
            double cover = (double)y - edge + 0.5;
            double shade = 1.0 - 0.25 * (double)y / (double)h;
            double grain = (double)(scene__hash((unsigned)x, (unsigned)(y + layer * 977)) & 15) - 8;
            if (cover <= 0) continue;
            scene__put(px + 4 * ((size_t)y * (size_t)w + (size_t)x), r * shade + grain,
                       g * shade + grain, b * shade + grain * 0.5, cover >= 1 ? 255 : 255 * cover);
        }
    }
    return 1;
}

static inline int scene__tree(scene *s, int x, int ground, int depth, int size)
{
    int w = size, h = 2 * size, px_x, px_y;
    double cx = w / 2.0, cy = size * 0.75, radius = size * 0.45;
    unsigned char *px = scene__add(s, w, h, x - w / 2, ground - h, depth, s->width);
    if (!px) return 0;
    for (px_y = 0; px_y < h; ++px_y)
        for (px_x = 0; px_x < w; ++px_x) {
            unsigned char *p = px + 4 * ((size_t)px_y * (size_t)w + (size_t)px_x);
            double dx = px_x + 0.5 - cx, dy = px_y + 0.5 - cy;
            double cover = radius - sqrt(dx * dx + dy * dy) + 0.5;
            double leaf = (double)(scene__hash((unsigned)px_x, (unsigned)px_y + 31u) & 31);
            if (cover > 0)
                scene__put(p, 40 + leaf, 110 + leaf, 40, cover >= 1 ? 255 : 255 * cover);
            else if (fabs(dx) < size * 0.08 && px_y > cy)
                scene__put(p, 100, 66, 38, 255);
        }
    return 1;
}

static inline int scene__letters(scene *s, const char *text, int x, int y, int scale, int depth)
{
    /* 5x7 glyphs, one bit per column, top row first. */
    static const char glyph_names[] = "AMBIENT";
    static const unsigned char glyphs[7][7] = {
        {14, 17, 17, 31, 17, 17, 17}, {17, 27, 21, 21, 17, 17, 17}, {30, 17, 17, 30, 17, 17, 30},
        {14, 4, 4, 4, 4, 4, 14},      {31, 16, 16, 30, 16, 16, 31}, {17, 25, 21, 19, 17, 17, 17},
        {31, 4, 4, 4, 4, 4, 4}};
    int n = (int)strlen(text), cell = 6 * scale, w = n * cell, h = 7 * scale, i, gx, gy;
    unsigned char *px = scene__add(s, w, h, x, y, depth, s->width);
    if (!px) return 0;
    for (i = 0; i < n; ++i) {
        const char *g = strchr(glyph_names, text[i]);
        if (!g) continue;
        for (gy = 0; gy < h; ++gy)
            for (gx = 0; gx < 5 * scale; ++gx)
                if (glyphs[g - glyph_names][gy / scale] & (16 >> (gx / scale)))
                    scene__put(px + 4 * ((size_t)gy * (size_t)w + (size_t)(i * cell + gx)),
                               230 - 2 * gy, 120 + gx, 40, 255);
    }
    return 1;
}

static inline void scene_free(scene *s)
{
    int i;
    for (i = 0; i < s->count; ++i) free(s->pixels[i]);
    memset(s, 0, sizeof *s);
}

/* Builds the scene for a width x height screen; 0 on out of memory. */
static inline int scene_build(scene *s, int width, int height)
{
    static const int tree_x[6] = {90, 260, 430, 610, 700, 150};
    int i, x, y, ok = 1;
    unsigned char *sky;
    double u = height / 600.0; /* designed at the seed's 800x600 */
    memset(s, 0, sizeof *s);
    s->width = width;
    s->height = height;
    sky = scene__add(s, width, height, 0, 0, 0, 0);
    if (!sky) return 0;
    for (y = 0; y < height; ++y)
        for (x = 0; x < width; ++x) {
            double t = (double)y / height;
            scene__put(sky + 4 * ((size_t)y * (size_t)width + (size_t)x), 120 + 110 * t,
                       170 + 70 * t, 235, 255);
        }
    ok &= scene__hill(s, 7, (int)(180 * u), 50 * u, 30, 120, 135, 170); /* mountains */
    for (i = 0; i < 6 && ok; ++i) {
        int depth = 40 + 8 * i, top = (int)((250 + 52 * i) * u);
        ok &= scene__hill(s, i, top, (28 - 2 * i) * u, depth, 80 + 18 * i, 150 - 8 * i, 60);
        if (i == 1) ok &= scene__letters(s, "AMBIENT", width / 2 - (int)(200 * u),
                                         (int)(280 * u), (int)(10 * u) > 0 ? (int)(10 * u) : 1,
                                         depth + 4);
        else
            ok &= scene__tree(s, tree_x[i] * width / 800, top + (int)(60 * u), depth + 4,
                              (int)((36 + 6 * i) * u) > 2 ? (int)((36 + 6 * i) * u) : 2);
    }
    if (!ok) scene_free(s);
    return ok;
}

/* Places every sprite for a horizontal camera position: nearer layers
   (higher depth) move further, each wrapping with its period. */
static inline void scene_scroll(scene *s, double scroll)
{
    int i;
    for (i = 0; i < s->count; ++i) {
        int shift = (int)floor(scroll * (0.2 + s->sprite[i].depth / 128.0));
        int x = s->home_x[i] - shift;
        int p = s->wrap[i], span = p + s->sprite[i].width;
        if (!p) continue;
        if (s->sprite[i].width >= 2 * s->width) x = -(((shift % p) + p) % p);
        else x = ((x + s->sprite[i].width) % span + span) % span - s->sprite[i].width;
        s->sprite[i].x = x;
    }
}

/* The frame's starting point: everything transparent at depth 0 (the sky
   sprite then covers it all). */
static inline void scene_clear(const scene *s, unsigned char *colour, unsigned char *depth)
{
    size_t n = (size_t)s->width * (size_t)s->height;
    memset(colour, 0, n * 4);
    memset(depth, 0, n);
}

/* The frame at a camera position: placed, cleared, every sprite drawn
   into colour and depth (packed, the scene's size). */
static inline ambs_result scene_draw(scene *s, double scroll, unsigned char *colour, unsigned char *depth)
{
    scene_scroll(s, scroll);
    scene_clear(s, colour, depth);
    return ambs_draw_sprites(s->sprite, s->count, ambs_image_make(colour, s->width, s->height, 0),
                             ambs_image_make(depth, s->width, s->height, 0));
}

#endif /* SCENE_BUILD_H */
