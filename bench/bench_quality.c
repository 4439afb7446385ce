/* bench_quality.c - speed against error: every quality variant on three
   depth maps at three sizes, timed (medians, one thread and two) against
   the naive per-pixel seed shader built with the same flags and timed in
   the same run, and measured (ambs_measure_error) against the converged
   reference (ambs_ambient_converged, blurred by the exact sigma-2
   Gaussian in float) and against the seed's own 16-point output.

   usage: bench_quality [runs] [svg path] | bench_quality --parallax
   Prints markdown (make bench appends it to docs/bench.md) and draws
   docs/speed_vs_error.svg from the 1920x1080 scene's rows. */
#define _POSIX_C_SOURCE 200112L
#define AMBSHADOW_IMPLEMENTATION
#define AMBSHADOW_NO_GL
#include "../ambshadow.h"
#include "../examples/scene_build.h"
#include "bench_common.h"
#include "bench_worker.h"

#include <stdio.h>
#include <string.h>

/* One frame's buffers and plans for a variant. */
typedef struct work {
    int w, h, hw, hh;
    const unsigned char *depth;
    unsigned char *half, *half_ambient, *raw, *tmp, *blurred;
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    int use_blur;
} work;

typedef struct job { work *k; int pass, part, parts; } job;

/* Rows [y0, y1) of n, part p of parts. */
static void rows_of(int n, int p, int parts, int *y0, int *y1)
{
    *y0 = (int)((long)n * p / parts);
    *y1 = (int)((long)n * (p + 1) / parts);
}

/* Pass 0: ambient (half res: of the half-size map); pass 1:
   upsample (half res) and horizontal blur; pass 2: vertical blur. */
static void run_job(void *arg)
{
    const job *j = (const job *)arg;
    work *k = j->k;
    int y0, y1;
    if (j->pass == 0) {
        if (k->plan.half_resolution) {
            rows_of(k->hh, j->part, j->parts, &y0, &y1);
            ambs_ambient_u8_rows(&k->plan, ambs_image_make(k->half, k->hw, k->hh, 0),
                ambs_image_make(k->half_ambient, k->hw, k->hh, 0), y0, y1);
        } else {
            rows_of(k->h, j->part, j->parts, &y0, &y1);
            ambs_ambient_u8_rows(&k->plan, ambs_image_make(k->depth, k->w, k->h, 0),
                ambs_image_make(k->raw, k->w, k->h, 0), y0, y1);
        }
    } else {
        rows_of(k->h, j->part, j->parts, &y0, &y1);
        if (j->pass == 1 && k->plan.half_resolution)
            ambs_upsample_u8_rows(ambs_image_make(k->half_ambient, AMBS_HALF_SIZE(k->w), AMBS_HALF_SIZE(k->h), 0),
                ambs_image_make(k->depth, k->w, k->h, 0), ambs_image_make(k->raw, k->w, k->h, 0), y0, y1);
        if (k->use_blur && j->pass == 1) ambs_blur_u8_h_rows(&k->blur, ambs_image_make(k->raw, k->w, k->h, 0),
            ambs_image_make(k->depth, k->w, k->h, 0), ambs_image_make(k->tmp, k->w, k->h, 0), y0, y1);
        if (k->use_blur && j->pass == 2) ambs_blur_u8_v_rows(&k->blur, ambs_image_make(k->tmp, k->w, k->h, 0),
            ambs_image_make(k->depth, k->w, k->h, 0), ambs_image_make(k->blurred, k->w, k->h, 0), y0, y1);
    }
}

/* The variant's frame on `threads` threads (1 or 2: the bench's worker), passes joined. */
static void run_frame(work *k, int threads)
{
    job jobs[2];
    int pass;
    for (pass = 0; pass < 3; ++pass) {
        jobs[0].k = jobs[1].k = k;
        jobs[0].pass = jobs[1].pass = pass;
        jobs[0].parts = jobs[1].parts = threads;
        jobs[0].part = 0;
        jobs[1].part = 1;
        if (pass == 0 && k->plan.half_resolution) /* the half-size map, before the threads */
            ambs_downsample_u8(ambs_image_make(k->depth, k->w, k->h, 0),
                ambs_image_make(k->half, AMBS_HALF_SIZE(k->w), AMBS_HALF_SIZE(k->h), 0));
        if (threads == 2) bench_run_both(run_job, &jobs[0], &jobs[1]);
        else run_job(&jobs[0]);
    }
    if (!k->use_blur) memcpy(k->blurred, k->raw, (size_t)k->w * (size_t)k->h);
}

/* layers: a layer table for the plan (NULL: none) */
static int work_init_layers(work *k, const variant *v, const unsigned char *depth, int w, int h,
                            const unsigned char *layers, int layer_count)
{
    ambs_ambient_params ap;
    ambs_blur_params bp;
    size_t n = (size_t)w * (size_t)h;
    variant_params(v, w, h, &ap, &bp);
    ap.layers = layers;
    ap.layer_count = layer_count;
    memset(k, 0, sizeof *k);
    k->w = w;
    k->h = h;
    k->hw = AMBS_HALF_SIZE(w);
    k->hh = AMBS_HALF_SIZE(h);
    k->depth = depth;
    k->use_blur = v->blur != 2;
    k->half = (unsigned char *)malloc(n);
    k->half_ambient = (unsigned char *)malloc(n);
    k->raw = (unsigned char *)malloc(n);
    k->tmp = (unsigned char *)malloc(n);
    k->blurred = (unsigned char *)malloc(n);
    return k->half && k->half_ambient && k->raw && k->tmp && k->blurred &&
           ambs_ambient_plan_init(&k->plan, &ap) == AMBS_OK && ambs_blur_plan_init(&k->blur, &bp) == AMBS_OK;
}

static int work_init(work *k, const variant *v, const unsigned char *depth, int w, int h)
{
    return work_init_layers(k, v, depth, w, h, NULL, 0);
}

static void work_free(work *k)
{
    free(k->half);
    free(k->half_ambient);
    free(k->raw);
    free(k->tmp);
    free(k->blurred);
}

static double time_frame(work *k, int threads, int runs)
{
    double t[64];
    int r;
    run_frame(k, threads); /* warm */
    for (r = 0; r < runs; ++r) {
        double t0 = now_ms();
        run_frame(k, threads);
        t[r] = now_ms() - t0;
    }
    return median_ms(t, runs);
}

/* ---- the depth maps --------------------------------------------------------- */

static unsigned rnd(unsigned *s)
{
    *s = *s * 1664525u + 1013904223u;
    return *s >> 8;
}

static void fill_rect(unsigned char *d, int w, int h, int x0, int y0, int rw, int rh, int level)
{
    int x, y;
    for (y = y0 < 0 ? 0 : y0; y < y0 + rh && y < h; ++y)
        for (x = x0 < 0 ? 0 : x0; x < x0 + rw && x < w; ++x) d[(size_t)y * (size_t)w + (size_t)x] = (unsigned char)level;
}

/* 0: the examples' scene; 1: many small sprites on a few layers (busy);
   2: large flat layers (few edges). Layers 4 levels apart, the default
   spacing; sizes in proportion to the frame. */
static const char *const map_names[3] = {"scene", "many small sprites", "large flat layers"};
static int make_map(int kind, unsigned char *d, int w, int h)
{
    unsigned s = 12345u + (unsigned)kind;
    int i;
    memset(d, 0, (size_t)w * (size_t)h);
    if (kind == 0) {
        scene sc;
        if (!scene_build(&sc, w, h)) return 0;
        scene_scroll(&sc, 0.0);
        ambs_draw_sprites(sc.sprite, sc.count, ambs_image_make(NULL, w, h, 0), ambs_image_make(d, w, h, 0));
        scene_free(&sc);
    } else if (kind == 1) {
        for (i = 0; i < 3000; ++i) {
            int sz = (int)(rnd(&s) % 24u + 6u) * w / 1920 + 1;
            fill_rect(d, w, h, (int)(rnd(&s) % (unsigned)w), (int)(rnd(&s) % (unsigned)h), sz, sz * 3 / 4 + 1,
                      100 + 4 * (int)(rnd(&s) % 6u));
        }
    } else {
        for (i = 0; i < 12; ++i)
            fill_rect(d, w, h, (int)(rnd(&s) % (unsigned)w) - w / 4, (int)(rnd(&s) % (unsigned)h) - h / 4, w / 2, h / 3,
                      100 + 4 * (i % 5));
    }
    return 1;
}

/* ---- measures ------------------------------------------------------------------ */

/* Mean |ambient(scrolled map) - scrolled ambient| away from the borders,
   scrolled one pixel in x (dir 0) or y; the pattern's origin moves with it. */
static double shimmer(work *k, unsigned char *moved, unsigned char *first, int dir)
{
    const int m = 40;
    const unsigned char *orig = k->depth;
    double sum = 0.0;
    int x, y, ox = dir ? 0 : 1, oy = dir ? 1 : 0;
    long count = 0;
    run_frame(k, 1);
    memcpy(first, k->raw, (size_t)k->w * (size_t)k->h);
    for (y = 0; y < k->h; ++y)
        for (x = 0; x < k->w; ++x)
            moved[(size_t)y * (size_t)k->w + (size_t)x] =
                orig[(size_t)((y + oy) % k->h) * (size_t)k->w + (size_t)((x + ox) % k->w)];
    k->depth = moved;
    k->plan.pattern_x += ox;
    k->plan.pattern_y += oy;
    run_frame(k, 1);
    for (y = m; y < k->h - m; ++y)
        for (x = m; x < k->w - m; ++x) {
            sum += abs(k->raw[(size_t)y * (size_t)k->w + (size_t)x] - first[(size_t)(y + oy) * (size_t)k->w + (size_t)(x + ox)]);
            ++count;
        }
    k->depth = orig;
    k->plan.pattern_x -= ox;
    k->plan.pattern_y -= oy;
    return sum / (double)count;
}

typedef struct row {
    double t1, t2, speedup;
    ambs_error raw, blurred, blurred_seed;
    double shimmer_x, shimmer_y;
    double halo_share; /* of the nearest layer's pixels, darkened */
    int halo_max;      /* levels */
} row;

/* The halo: of the pixels on the map's nearest layer (its highest depth;
   nothing can shade them), the share darkened after the blur, and by how
   much at most. */
static void measure_halo(const unsigned char *d, const unsigned char *blurred, size_t n, row *o)
{
    size_t i, on = 0, dark = 0;
    int top = 0;
    for (i = 0; i < n; ++i) top = d[i] > top ? d[i] : top;
    o->halo_max = 0;
    for (i = 0; i < n; ++i)
        if (d[i] == top) {
            ++on;
            dark += blurred[i] < 255;
            o->halo_max = 255 - blurred[i] > o->halo_max ? 255 - blurred[i] : o->halo_max;
        }
    o->halo_share = on ? (double)dark / (double)on : 0.0;
}

static void to_float(const unsigned char *a, float *f, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i) f[i] = a[i];
}

/* ---- parallax ------------------------------------------------------------------ */

/* Four layers scrolling left at their own whole-pixel speeds, wrapping
   (issue 17's parallax), the game's layer table {40, 44, 48, 100}: the far
   one (depth 40, flat) 1 px a frame, rectangles at 44 and at 48 together
   2 px (so 48's shadows stand still on 44), rectangles at 100 3 px. The
   pattern's origin: one, the camera's, following the front layer
   (pattern_x), or one a layer, each layer's own scroll
   (layer_pattern_x). */
enum { PAR_W = 1280, PAR_H = 720, PAR_FRAMES = 6, PAR_MARGIN = 40, PAR_LAYERS = 4 };
static const int par_depth[PAR_LAYERS] = {40, 44, 48, 100}, par_speed[PAR_LAYERS] = {1, 2, 2, 3};
static const unsigned char par_table[PAR_LAYERS] = {40, 44, 48, 100};
static void parallax_map(unsigned char *d, int frame)
{
    unsigned s = 777u;
    int layer, i, x, y;
    memset(d, par_depth[0], (size_t)PAR_W * PAR_H);
    for (layer = 1; layer < PAR_LAYERS; ++layer)
        for (i = 0; i < 40; ++i) {
            int x0 = (int)(rnd(&s) % PAR_W) - par_speed[layer] * frame, y0 = (int)(rnd(&s) % PAR_H);
            int rw = 24 + (int)(rnd(&s) % 64u), rh = 16 + (int)(rnd(&s) % 48u);
            for (y = y0; y < y0 + rh && y < PAR_H; ++y)
                for (x = x0; x < x0 + rw; ++x)
                    d[(size_t)y * PAR_W + (size_t)(((x % PAR_W) + PAR_W) % PAR_W)] = (unsigned char)par_depth[layer];
        }
}

/* The blurred ambient's frame-to-frame change in receiving layer `layer`'s
   own frame (pixel x of frame f + 1 against x + speed of frame f, where
   both are that layer's), away from the borders, over PAR_FRAMES frames:
   the mean, the largest, and the share of pixels that change. */
typedef struct par_change { double mean, share, ms; int max; } par_change;
static int parallax_change(const variant *v, int per_layer, par_change change[2])
{
    static unsigned char maps[PAR_FRAMES + 1][PAR_W * PAR_H], out[PAR_FRAMES + 1][PAR_W * PAR_H];
    work k;
    int f, layer, x, y;
    for (f = 0; f <= PAR_FRAMES; ++f) {
        parallax_map(maps[f], f);
        if (!work_init_layers(&k, v, maps[f], PAR_W, PAR_H, par_table, PAR_LAYERS)) return 0;
        if (per_layer)
            for (layer = 0; layer < PAR_LAYERS; ++layer) k.plan.layer_pattern_x[layer] = par_speed[layer] * f;
        else
            k.plan.pattern_x = par_speed[PAR_LAYERS - 1] * f;
        if (f == 1) change[0].ms = change[1].ms = time_frame(&k, 1, 7); /* ambient + blur, one thread (frame 1: odd origins, flips) */
        run_frame(&k, 1);
        memcpy(out[f], k.blurred, sizeof out[f]);
        work_free(&k);
    }
    for (layer = 0; layer < 2; ++layer) {
        double sum = 0.0;
        long n = 0, moved = 0;
        change[layer].max = 0;
        for (f = 0; f < PAR_FRAMES; ++f)
            for (y = PAR_MARGIN; y < PAR_H - PAR_MARGIN; ++y)
                for (x = PAR_MARGIN; x < PAR_W - PAR_MARGIN - 3; ++x) {
                    size_t now = (size_t)y * PAR_W + (size_t)x, before = now + (size_t)par_speed[layer];
                    int dv;
                    if (maps[f + 1][now] != par_depth[layer] || maps[f][before] != par_depth[layer]) continue;
                    dv = abs(out[f + 1][now] - out[f][before]);
                    sum += dv;
                    moved += dv != 0;
                    change[layer].max = dv > change[layer].max ? dv : change[layer].max;
                    ++n;
                }
        change[layer].mean = n ? sum / (double)n : 0.0;
        change[layer].share = n ? (double)moved / (double)n : 0.0;
    }
    return 1;
}

static void parallax_bench(void)
{
    int v, layer;
    printf("\n## Parallax: the interleave pattern on layers the camera does not follow (issue 17)\n\n"
           "%dx%d, %d frames, the layer table {40, 44, 48, 100}, four layers scrolling left: depth 40 (flat) at "
           "1 px a frame, rectangles at 44 and 48 together at 2 px (48's shadows stand still on 44), rectangles "
           "at 100 at 3 px. The pattern's origin: one, the camera's (pattern_x following the front layer), or "
           "one a layer (layer_pattern_x: each layer's own scroll). Change: the |difference| of the blurred "
           "ambient between a frame and the next in each receiving layer's own frame (a pixel against the one "
           "it was, on that layer in both), away from the borders: mean, largest, share of pixels that change. "
           "Twin: the same points not interleaved (4 times the taps), the same blur; what changes in it is the "
           "shadows' own motion (on 44, that of the rectangles at 100, a layer nearer in the table). Target: "
           "with an origin a layer, each interleaved level's mean within 1.2x of its twin's. Time: ambient + "
           "blur of frame 1 (origins of both parities), one thread, median of 7 runs.\n\n"
           "| level | receiving layer | one origin: mean, max, share; time | an origin a layer | twin's | target |\n"
           "|---|---|---|---|---|---|\n",
           PAR_W, PAR_H, PAR_FRAMES);
    for (v = 0; v < NV; ++v) {
        variant twin = variants[v];
        par_change one[2], each[2], b[2];
        if (!variants[v].interleave || variants[v].half || !strchr(variants[v].label, '(')) continue; /* the named levels */
        twin.taps *= 4;
        twin.interleave = 0;
        if (!parallax_change(&variants[v], 0, one) || !parallax_change(&variants[v], 1, each) ||
            !parallax_change(&twin, 0, b))
            return;
        for (layer = 0; layer < 2; ++layer) {
            int met = each[layer].mean <= 1.2 * b[layer].mean;
            printf("| %s | %d (%d px a frame) | %.3f, %d, %.1f%%; %.2f ms | %.3f, %d, %.1f%%; %.2f ms | "
                   "%.3f, %d, %.1f%%; %.2f ms | %s |\n",
                   variants[v].label, par_depth[layer], par_speed[layer], one[layer].mean, one[layer].max,
                   100.0 * one[layer].share, one[layer].ms, each[layer].mean, each[layer].max,
                   100.0 * each[layer].share, each[layer].ms, b[layer].mean, b[layer].max, 100.0 * b[layer].share,
                   b[layer].ms, met ? "met" : "missed");
        }
    }
}

/* ---- the plot ------------------------------------------------------------------- */

/* Time (log axis) against blurred shaded error, one labelled point per
   variant, the Pareto front (nothing both faster and better) joined. */
static void write_svg(const char *path, const row *rows, int w, int h, const char *map)
{
    const double W = 1000, H = 560, L = 80, R = 370, T = 50, B = 60;
    double tmin = 1e9, tmax = 0, emax = 0;
    int i, j, front[NV], nf = 0;
    FILE *f = fopen(path, "w");
    if (!f) return;
    for (i = 0; i < NV; ++i) {
        tmin = rows[i].t1 < tmin ? rows[i].t1 : tmin;
        tmax = rows[i].t1 > tmax ? rows[i].t1 : tmax;
        emax = rows[i].blurred.shaded_mean_abs > emax ? rows[i].blurred.shaded_mean_abs : emax;
    }
    tmin *= 0.8; /* the points' own range, ticks at 1, 2 and 5 of each decade */
    tmax *= 1.25;
    emax = ceil(emax);
#define SX(t) (L + (log10(t) - log10(tmin)) / (log10(tmax) - log10(tmin)) * (W - L - R))
#define SY(e) (H - B - (e) / emax * (H - T - B))
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" font-family=\"sans-serif\" font-size=\"12\">\n", W, H);
    fprintf(f, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    fprintf(f, "<text x=\"%.0f\" y=\"24\" font-size=\"15\">Speed against error: %s, %dx%d, one thread (bench/bench_quality.c)</text>\n", L, map, w, h);
    fprintf(f, "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"black\"/>\n", L, H - B, W - R, H - B);
    fprintf(f, "<line x1=\"%.0f\" y1=\"%.0f\" x2=\"%.0f\" y2=\"%.0f\" stroke=\"black\"/>\n", L, T, L, H - B);
    for (i = (int)floor(log10(tmin)); i <= (int)ceil(log10(tmax)); ++i)
        for (j = 0; j < 3; ++j) {
            double t = (j == 0 ? 1.0 : j == 1 ? 2.0 : 5.0) * pow(10.0, i);
            if (t < tmin || t > tmax) continue;
            fprintf(f, "<line x1=\"%.1f\" y1=\"%.0f\" x2=\"%.1f\" y2=\"%.0f\" stroke=\"#ccc\"/><text x=\"%.1f\" y=\"%.0f\" text-anchor=\"middle\">%g ms</text>\n",
                    SX(t), T, SX(t), H - B, SX(t), H - B + 18, t);
        }
    for (i = 0; i <= (int)emax; ++i)
        fprintf(f, "<line x1=\"%.0f\" y1=\"%.1f\" x2=\"%.0f\" y2=\"%.1f\" stroke=\"#eee\"/><text x=\"%.0f\" y=\"%.1f\" text-anchor=\"end\">%d</text>\n",
                L, SY(i), W - R, SY(i), L - 6, SY(i) + 4, i);
    fprintf(f, "<text x=\"%.0f\" y=\"%.0f\" text-anchor=\"middle\">time of ambient + blur, ms (log)</text>\n", (L + W - R) / 2, H - 16);
    fprintf(f, "<text transform=\"translate(22 %.0f) rotate(-90)\" text-anchor=\"middle\">blurred, mean abs error over shaded pixels (levels)</text>\n", (T + H - B) / 2);
    for (i = 0; i < NV; ++i) { /* on the front: no other variant faster and better */
        int dominated = 0;
        for (j = 0; j < NV; ++j)
            if (j != i && rows[j].t1 <= rows[i].t1 && rows[j].blurred.shaded_mean_abs <= rows[i].blurred.shaded_mean_abs &&
                (rows[j].t1 < rows[i].t1 || rows[j].blurred.shaded_mean_abs < rows[i].blurred.shaded_mean_abs))
                dominated = 1;
        if (!dominated) front[nf++] = i;
    }
    for (i = 1; i < nf; ++i) /* by time */
        for (j = i; j > 0 && rows[front[j]].t1 < rows[front[j - 1]].t1; --j) {
            int x = front[j];
            front[j] = front[j - 1];
            front[j - 1] = x;
        }
    fprintf(f, "<polyline fill=\"none\" stroke=\"#d33\" stroke-width=\"2\" points=\"");
    for (i = 0; i < nf; ++i) fprintf(f, "%.1f,%.1f ", SX(rows[front[i]].t1), SY(rows[front[i]].blurred.shaded_mean_abs));
    fprintf(f, "\"/>\n");
    for (i = 0; i < NV; ++i) {
        double x = SX(rows[i].t1), y = SY(rows[i].blurred.shaded_mean_abs);
        fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"%s\"/><text x=\"%.1f\" y=\"%.1f\" font-size=\"11\">%d</text>\n",
                x, y, variants[i].set ? "#247" : "#d80", x + 5, y - 5, i + 1);
        fprintf(f, "<text x=\"%.0f\" y=\"%.1f\">%d  %s: %.2f ms, %.2f</text>\n", W - R + 16, T + 14.0 + 27.0 * i, i + 1,
                variants[i].label, rows[i].t1, rows[i].blurred.shaded_mean_abs);
    }
    fprintf(f, "<text x=\"%.0f\" y=\"%.0f\" fill=\"#d33\">red: the Pareto front (nothing both faster and better)</text>\n", L + 10, T + 14);
    fprintf(f, "</svg>\n");
#undef SX
#undef SY
    fclose(f);
}

int main(int argc, char **argv)
{
    static const int sizes[3][2] = {{1280, 720}, {1920, 1080}, {3840, 2160}};
    int runs = argc > 1 ? atoi(argv[1]) : 7, si, m, v;
    const char *svg = argc > 2 ? argv[2] : "docs/speed_vs_error.svg";
    row plot[NV];
    if (argc > 1 && !strcmp(argv[1], "--parallax")) { /* that table alone */
        parallax_bench();
        return 0;
    }
    if (runs < 1 || runs > 64) runs = 7;
    if (!bench_worker_start()) printf("(no second thread could be made: the 2-thread column is one thread's)\n");
    printf("\n## Speed against error (bench/bench_quality.c)\n\n"
           "Every variant on three depth maps at three sizes, the seed shader's geometry for each size "
           "(ambs_ambient_seed_shader), layers 4 levels apart. Time: ambient + blur (sigma 2; the "
           "composite is the same for all), median of %d runs, one thread and two (the bench's "
           "second thread, made once, over the _rows calls); speed-up against the naive per-pixel seed shader timed in "
           "this run. Errors in levels of 255, against the converged reference "
           "(ambs_ambient_converged, blurred by the exact sigma-2 Gaussian in float, ambs_blur_f32; for a "
           "depth-aware variant by its depth-aware form, the kept taps' weights normalised) and against the "
           "seed's 16-point output: max, mean, PSNR, and the mean over the shaded pixels (below 255 in "
           "either map). Shimmer: mean change of the raw ambient when the map scrolls one pixel in x / "
           "in y (the pattern's origin with it), away from the borders. Halo: of the nearest layer's "
           "pixels (the map's highest depth, which nothing can shade), the share the blur darkens and by "
           "how many levels at most. Vector path: %s.\n",
           runs, ambs_cpu_path());
    for (si = 0; si < 3; ++si) {
        int w = sizes[si][0], h = sizes[si][1];
        size_t n = (size_t)w * (size_t)h;
        unsigned char *d = (unsigned char *)malloc(n), *moved = (unsigned char *)malloc(n), *first = (unsigned char *)malloc(n);
        unsigned char *naive = (unsigned char *)malloc(n);
        float *conv = (float *)malloc(n * 4), *conv_b = (float *)malloc(n * 4), *ft = (float *)malloc(n * 4);
        float *seed_bf = (float *)malloc(n * 4), *conv_ba = (float *)malloc(n * 4);
        double t_naive;
        if (!d || !moved || !first || !naive || !conv || !conv_b || !ft || !seed_bf || !conv_ba) return 1;
        for (m = 0; m < 3; ++m) {
            ambs_ambient_params ap = ambs_ambient_seed_shader(w, h);
            ambs_blur_params bp = ambs_blur_default();
            ambs_blur_plan gauss, gauss_aware;
            row rows[NV];
            make_map(0, d, w, h); /* the baseline before each map, on the scene: this host's speed drifts */
            t_naive = time_seed_shader(d, w, h, naive, 3);
            make_map(m, d, w, h);
            ambs_blur_plan_init(&gauss, &bp);
            ambs_ambient_converged(&ap, ambs_image_make(d, w, h, 0), ambs_image_make(conv, w, h, 0));
            ambs_blur_f32(&gauss, ambs_image_make(conv, w, h, 0), ambs_image_make(NULL, w, h, 0),
                ambs_image_make(ft, w, h, 0), ambs_image_make(conv_b, w, h, 0));
            bp.depth_aware = 1;
            ambs_blur_plan_init(&gauss_aware, &bp);
            ambs_blur_f32(&gauss_aware, ambs_image_make(conv, w, h, 0), ambs_image_make(d, w, h, 0),
                ambs_image_make(ft, w, h, 0), ambs_image_make(conv_ba, w, h, 0));
            printf("\n### %s, %dx%d (naive seed shader: %.1f ms)\n\n", map_names[m], w, h, t_naive);
            printf("| variant | taps/px | 1 thread | 2 threads | vs naive | blurred: shaded mean, mean, max, PSNR | raw: shaded mean, max, PSNR "
                   "| vs seed, blurred: shaded mean, PSNR | shimmer x, y | halo: share, max |\n|---|---|---|---|---|---|---|---|---|---|\n");
            for (v = 0; v < NV; ++v) {
                work k;
                row *o = &rows[v];
                if (!work_init(&k, &variants[v], d, w, h)) return 1;
                o->t1 = time_frame(&k, 1, runs);
                o->t2 = time_frame(&k, 2, runs);
                o->speedup = t_naive / o->t1;
                run_frame(&k, 1);
                ambs_measure_error(ambs_image_make(k.raw, w, h, 0), ambs_image_make(conv, w, h, 0), &o->raw);
                ambs_measure_error(ambs_image_make(k.blurred, w, h, 0),
                    ambs_image_make(variants[v].aware ? conv_ba : conv_b, w, h, 0), &o->blurred);
                measure_halo(d, k.blurred, n, o);
                if (v == 0) to_float(k.blurred, seed_bf, n); /* the seed's output: the second reference */
                ambs_measure_error(ambs_image_make(k.blurred, w, h, 0), ambs_image_make(seed_bf, w, h, 0),
                    &o->blurred_seed);
                o->shimmer_x = shimmer(&k, moved, first, 0);
                o->shimmer_y = shimmer(&k, moved, first, 1);
                printf("| %s | %.2g | %.2f ms | %.2f ms | %.0fx | %.2f, %.3f, %.0f, %.1f dB | %.2f, %.0f, %.1f dB | %.2f, %.1f dB | %.3f, %.3f | %.1f%%, %d |\n",
                       variants[v].label, variants[v].taps / (variants[v].half ? 4.0 : 1.0), o->t1, o->t2, o->speedup,
                       o->blurred.shaded_mean_abs, o->blurred.mean_abs, o->blurred.max_abs, o->blurred.psnr_db,
                       o->raw.shaded_mean_abs, o->raw.max_abs, o->raw.psnr_db, o->blurred_seed.shaded_mean_abs,
                       o->blurred_seed.psnr_db, o->shimmer_x, o->shimmer_y, 100.0 * o->halo_share, o->halo_max);
                fflush(stdout);
                work_free(&k);
            }
            if (si == 1 && m == 0) memcpy(plot, rows, sizeof plot);
        }
        free(d); free(moved); free(first); free(naive);
        free(conv); free(conv_b); free(ft); free(seed_bf); free(conv_ba);
    }
    write_svg(svg, plot, sizes[1][0], sizes[1][1], map_names[0]);
    printf("\n![speed against error](speed_vs_error.svg)\n\n`%s`: the 1920x1080 scene's rows, drawn by the bench.\n", svg);
    parallax_bench();
    bench_worker_stop();
    return 0;
}
