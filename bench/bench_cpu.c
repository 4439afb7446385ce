/* bench_cpu.c - the CPU path against the naive per-pixel transliteration
   of the seed's shader, built with the same flags and timed in the same
   run: the example scene, seed geometry, medians of repeated runs, one
   thread (one call over the frame) and two (the bench's own threads over
   the _rows calls, stripes of 32 rows dealt out in turn; the fused call's
   rows in one piece a thread), the bytes each fast path differs from its reference (must be
   0), and instructions a pixel where the CPU's counter can be read.

   usage: bench_cpu [--header] [runs]
   Prints markdown: --header first prints the machine, compiler and date
   (make bench writes both into docs/bench.md). */
#define _POSIX_C_SOURCE 200112L /* clock_gettime, pthreads */
#define _DEFAULT_SOURCE         /* syscall (the instruction counter) */
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "../examples/scene_build.h"
#include "bench_common.h"
#include "bench_worker.h"

#include <unistd.h> /* sysconf */
#include <stdio.h>
#include <string.h>
#include <time.h>
#include <errno.h>
#ifdef __linux__
#include <linux/perf_event.h>
#include <sys/ioctl.h>
#include <sys/syscall.h>
#endif

#ifndef BENCH_FLAGS
#define BENCH_FLAGS "(not given)"
#endif

typedef struct frame {
    int w, h;
    unsigned char *colour, *depth, *raw, *tmp, *blurred, *final_rgba, *scratch[2];
    size_t scratch_size;
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_composite_params cp;
    int split; /* two threads of the fused call: the first takes rows [0, split), 0 = half the frame */
} frame;

/* One thread's share of a pass: with one thread the frame in one call,
   else stripes of STRIPE rows, every `every`-th one from `first` (so that flat and busy parts of a frame spread over both
   threads, as a job system's work queue would); passes are separated by
   joins. */
enum { STRIPE = 32 };
typedef struct job { frame *f; int pass, first, every, y0, y1; } job;

static void run_stripe(const job *j);

static void run_rows(const job *j)
{
    job s = *j;
    int k;
    if (j->every == 1) { /* one thread: one call over the frame, as a game without threads makes it */
        s.y0 = 0;
        s.y1 = j->f->h;
        run_stripe(&s);
        return;
    }
    if (j->pass >= 4) { /* the fused call: a thread's rows in one piece, or every band would shade its halo again */
        const int split = j->f->split > 0 ? j->f->split : j->f->h / 2;
        s.y0 = j->every == 1 || j->first == 0 ? 0 : split;
        s.y1 = j->every == 1 || j->first == 1 ? j->f->h : split;
        run_stripe(&s);
        return;
    }
    for (k = j->first; k * STRIPE < j->f->h; k += j->every) {
        s.y0 = k * STRIPE;
        s.y1 = s.y0 + STRIPE < j->f->h ? s.y0 + STRIPE : j->f->h;
        run_stripe(&s);
    }
}

static void run_stripe(const job *j)
{
    frame *f = j->f;
    switch (j->pass) {
    case 0: ambs_ambient_u8_rows(&f->plan, ambs_image_make(f->depth, f->w, f->h, 0),
        ambs_image_make(f->raw, f->w, f->h, 0), j->y0, j->y1); break;
    case 1: ambs_blur_u8_h_rows(&f->blur, ambs_image_make(f->raw, f->w, f->h, 0),
        ambs_image_make(f->depth, f->w, f->h, 0), ambs_image_make(f->tmp, f->w, f->h, 0), j->y0, j->y1); break;
    case 2: ambs_blur_u8_v_rows(&f->blur, ambs_image_make(f->tmp, f->w, f->h, 0),
        ambs_image_make(f->depth, f->w, f->h, 0), ambs_image_make(f->blurred, f->w, f->h, 0), j->y0, j->y1); break;
    case 3: ambs_composite_rows(&f->cp, ambs_image_make(f->colour, f->w, f->h, 0),
        ambs_image_make(f->blurred, f->w, f->h, 0), ambs_image_make(f->final_rgba, f->w, f->h, 0), j->y0,
        j->y1); break;
    default: { /* the fused call (5: in place, final_rgba its colour and out); each thread its own scratch */
        ambs_shade_desc d = bench_shade_desc(f->depth, j->pass == 5 ? f->final_rgba : f->colour, f->final_rgba, f->w,
                                             f->h, &f->plan, &f->blur, f->scratch[j->first], f->scratch_size);
        d.composite = &f->cp;
        ambs_shade_rows(&d, j->y0, j->y1);
    } break;
    }
}

/* run_rows as a bench_task */
static void run_rows_task(void *j) { run_rows((const job *)j); }

/* Passes first..last (0 ambient, 1-2 blur, 3 composite, 4 fused, 5 fused in place) over the frame,
   split between `threads` threads (1 or 2) by rows. */
static void run_passes(frame *f, int first, int last, int threads)
{
    int pass;
    for (pass = first; pass <= last; ++pass) {
        job a;
        a.f = f;
        a.pass = pass;
        a.first = 0;
        a.every = threads == 2 && bench_worker.running ? 2 : 1; /* no second thread: every stripe here */
        if (threads == 0) {
            bench_run_both(run_rows_task, NULL, &a); /* the second thread alone */
        } else if (a.every == 2) {
            job b = a;
            b.first = 1;
            bench_run_both(run_rows_task, &a, &b);
        } else {
            run_rows(&a);
        }
    }
}

enum { MAX_RUNS = 101 };

/* Median ms of `runs` runs of passes first..last. */
static double time_passes(frame *f, int first, int last, int threads, int runs)
{
    double t[MAX_RUNS];
    int i;
    for (i = 0; i < runs; ++i) {
        double t0 = now_ms();
        run_passes(f, first, last, threads);
        t[i] = now_ms() - t0;
    }
    return median_ms(t, runs);
}

/* Sets of passes timed a run of each in turn, each set's median into its
   ms: the host's drift over the runs moves them alike, so their ratios
   hold (three are targets). A set runs on its threads (1 or 2; 0: one,
   the second thread, so that its core's speed shows), with its own
   ambient and blur plans where it has them (else f's), and with one of
   f's maps (map: &f->depth or &f->raw) replaced by with where it has one. */
typedef struct turn {
    int first, last, threads;
    const ambs_ambient_plan *ambient;
    const ambs_blur_plan *blur;
    unsigned char **map, *with;
    double ms;
} turn;
static void time_in_turn(frame *f, turn *set, int sets, int runs)
{
    enum { MAX_SETS = 4 };
    const ambs_ambient_plan own_ambient = f->plan;
    const ambs_blur_plan own = f->blur;
    double t[MAX_SETS][MAX_RUNS];
    int i, k;
    for (i = 0; i < runs; ++i)
        for (k = 0; k < sets && k < MAX_SETS; ++k) {
            unsigned char *const keep = set[k].map ? *set[k].map : NULL;
            double t0;
            f->plan = set[k].ambient ? *set[k].ambient : own_ambient;
            f->blur = set[k].blur ? *set[k].blur : own;
            if (set[k].map) *set[k].map = set[k].with;
            t0 = now_ms();
            run_passes(f, set[k].first, set[k].last, set[k].threads);
            t[k][i] = now_ms() - t0;
            if (set[k].map) *set[k].map = keep;
        }
    f->plan = own_ambient;
    f->blur = own;
    for (k = 0; k < sets && k < MAX_SETS; ++k) set[k].ms = median_ms(t[k], runs);
}

/* Median ms of one thread's fused call over rows [y0, y1). */
static double time_fused_rows(frame *f, int y0, int y1, int runs)
{
    double t[MAX_RUNS];
    job j;
    int i;
    j.f = f;
    j.pass = 4;
    j.first = 0;
    j.every = 1;
    j.y0 = y0;
    j.y1 = y1;
    for (i = 0; i < runs; ++i) {
        double t0 = now_ms();
        run_stripe(&j);
        t[i] = now_ms() - t0;
    }
    return median_ms(t, runs);
}

/* The row that gives two threads of the fused call the same work: where
   one thread takes as long for the rows above it as for those below (a
   game's job system balances its split by the last frame's cost the same
   way). The halves of the scene differ: its sky casts less than its hills. */
static int balanced_split(frame *f, int runs)
{
    int lo = 1, hi = f->h - 1;
    while (hi - lo > 4) {
        const int y = (lo + hi) / 2;
        if (time_fused_rows(f, 0, y, runs) < time_fused_rows(f, y, f->h, runs)) lo = y;
        else hi = y;
    }
    return (lo + hi) / 2;
}

/* The CPU's retired-instruction counter for this thread, user space only
   (Linux perf_event_open), or -1 with why: virtual machines often have no
   counters to give. */
static int counter_open(char *why, size_t size)
{
#ifdef __linux__
    struct perf_event_attr a;
    long fd;
    memset(&a, 0, sizeof a);
    a.type = PERF_TYPE_HARDWARE;
    a.size = sizeof a;
    a.config = PERF_COUNT_HW_INSTRUCTIONS;
    a.disabled = 1;
    a.exclude_kernel = 1;
    a.exclude_hv = 1;
    fd = syscall(SYS_perf_event_open, &a, 0, -1, -1, 0);
    if (fd < 0) snprintf(why, size, "perf_event_open(instructions): %s", strerror(errno));
    return (int)fd;
#else
    snprintf(why, size, "no perf_event_open on this system");
    return -1;
#endif
}

/* Instructions a pixel for one run of passes first..last on one thread. */
static double instructions_per_pixel(frame *f, int fd, int first, int last)
{
    long long count = 0;
#ifdef __linux__
    ioctl(fd, PERF_EVENT_IOC_RESET, 0);
    ioctl(fd, PERF_EVENT_IOC_ENABLE, 0);
    run_passes(f, first, last, 1);
    ioctl(fd, PERF_EVENT_IOC_DISABLE, 0);
    if (read(fd, &count, sizeof count) != (ssize_t)sizeof count) count = 0;
#else
    (void)f; (void)fd; (void)first; (void)last;
#endif
    return (double)count / ((double)f->w * (double)f->h);
}

static double time_reference(frame *f, int blur, int runs)
{
    double t[MAX_RUNS];
    int i;
    for (i = 0; i < runs; ++i) {
        double t0 = now_ms();
        if (blur) ambs_blur_u8_reference(&f->blur, ambs_image_make(f->raw, f->w, f->h, 0),
            ambs_image_make(f->depth, f->w, f->h, 0), ambs_image_make(f->tmp, f->w, f->h, 0),
            ambs_image_make(f->blurred, f->w, f->h, 0));
        else ambs_ambient_u8_reference_rows(&f->plan, ambs_image_make(f->depth, f->w, f->h, 0),
            ambs_image_make(f->raw, f->w, f->h, 0), 0, f->h);
        t[i] = now_ms() - t0;
    }
    return median_ms(t, runs);
}

/* Of the blocks of 64 pixels a blur pass shades (some tap below 255),
   how many have a pixel with a tap across a depth edge (more than the
   plan's tolerance from its own depth), counted tap by tap: the blocks
   the depth-aware blur must sum the kept taps of, and how many of those
   blocks' pixels have such a tap; of those blocks, by_pixels[p] how many
   have p such pixels (0..64), and runs[n] how many need n runs of 16
   pixels to cover them (n 1..4, each run from the next such pixel on):
   what a kernel packing those pixels, or runs of them, into full
   vectors would compute. Along the rows of src (vertical 0) or down its
   columns; taps clamped as the blur clamps them. */
static void count_edge_blocks(const frame *f, const unsigned char *src, int vertical, long *shaded, long *across,
                              long *pixels_across, long by_pixels[65], long runs[5])
{
    const int r = f->blur.radius, tol = f->blur.tolerance_levels;
    int x, y, i, t;
    *shaded = *across = *pixels_across = 0;
    for (i = 0; i <= 64; ++i) by_pixels[i] = 0;
    for (i = 0; i < 5; ++i) runs[i] = 0;
    for (y = 0; y < f->h; ++y)
        for (x = 0; x < f->w; x += 64) {
            int lit = 1, cross = 0, pixels = 0, run_end = x, block_runs = 0;
            for (i = x; i < x + 64 && i < f->w; ++i) {
                int own_cross = 0;
                for (t = -r; t <= r; ++t) {
                    int tx = vertical ? i : i + t, ty = vertical ? y + t : y;
                    size_t at, own = (size_t)y * (size_t)f->w + (size_t)i;
                    tx = tx < 0 ? 0 : tx >= f->w ? f->w - 1 : tx;
                    ty = ty < 0 ? 0 : ty >= f->h ? f->h - 1 : ty;
                    at = (size_t)ty * (size_t)f->w + (size_t)tx;
                    lit &= src[at] == 255;
                    own_cross |= abs(f->depth[at] - f->depth[own]) > tol;
                }
                cross |= own_cross;
                pixels += own_cross;
                if (own_cross && i >= run_end) {
                    ++block_runs;
                    run_end = i + 16;
                }
            }
            *shaded += !lit;
            *across += !lit && cross;
            *pixels_across += !lit && cross ? pixels : 0;
            by_pixels[pixels] += !lit && cross;
            runs[block_runs] += !lit && cross;
        }
}

/* The kept kernel's work on a block of 64 pixels with its inputs at hand,
   in ns: the depth-aware pass along a row of depth stripes 8 pixels wide
   (every block across edges), less the same pass where every tap is 255
   (every block flat: the same edge tests, a store), the row and its maps
   in the first-level cache (not 4 KB apart, which would make their loads
   wait on each other's stores); 200 passes a sample. */
static double kept_work_ns(const ambs_blur_plan *aware, int runs)
{
    enum { WIDE = 8192, REPEAT = 200, BLOCKS = WIDE / 64 };
    static unsigned char buffer[3 * WIDE + 1024];
    unsigned char *raw = buffer, *depth = buffer + WIDE + 192, *out = buffer + 2 * WIDE + 448;
    double t[2][MAX_RUNS];
    int x, r, i, blank;
    for (x = 0; x < WIDE; ++x) depth[x] = (unsigned char)(x / 8 % 2 ? 200 : 0);
    for (r = 0; r < runs; ++r)
        for (blank = 0; blank < 2; ++blank) {
            double t0;
            for (x = 0; x < WIDE; ++x) raw[x] = (unsigned char)(blank ? 255 : 40 + x * 7 % 200);
            t0 = now_ms();
            for (i = 0; i < REPEAT; ++i)
                ambs_blur_u8_h_rows(aware, ambs_image_make(raw, WIDE, 1, 0), ambs_image_make(depth, WIDE, 1, 0),
                                    ambs_image_make(out, WIDE, 1, 0), 0, 1);
            t[blank][r] = (now_ms() - t0) / REPEAT;
        }
    {
        const double ns = 1e6 * (median_ms(t[0], runs) - median_ms(t[1], runs)) / BLOCKS;
        return ns > 0.0 ? ns : 0.0; /* (a difference of two medians: noise may take it below 0) */
    }
}

/* What a kernel that packs the crossing pixels into full vectors adds to
   a pass at least, in ms: count[k] blocks (k 1..slots) each need k
   slots of a vector (runs of 16: 4 slots; pixels: 64), a vector costing
   vector_ns, and each block takes the cheaper of that and its own kept
   block (block_ns more than a plain one); *vectors (where given) gains
   the vectors. */
static double packed_ms(const long *count, int slots, double vector_ns, double block_ns, double *vectors)
{
    double ms = 0.0;
    int k;
    for (k = 1; k <= slots; ++k) {
        const double share = (double)k / slots;
        if (share * vector_ns < block_ns) {
            ms += 1e-6 * (double)count[k] * share * vector_ns;
            if (vectors) *vectors += (double)count[k] * share;
        } else {
            ms += 1e-6 * (double)count[k] * block_ns;
        }
    }
    return ms;
}

static size_t count_diff(const unsigned char *a, const unsigned char *b, size_t n)
{
    size_t i, d = 0;
    for (i = 0; i < n; ++i) d += a[i] != b[i];
    return d;
}

/* Issue 19's game loop: at each size the game draws its frame (the
   scene's background and sprites, colour and depth, scrolled a pixel a
   frame) and then calls ambs_shade, so that its inputs are as fresh or
   as cold in the caches as a game leaves them; the time is ambs_shade's
   alone, against the same call repeated on one frame (warm), and the
   naive seed shader at that size timed in the same run. */
static void game_loop_rows(int runs, double *warm_4k, double *naive_4k)
{
    static const int sizes[3][2] = {{1280, 720}, {1920, 1080}, {3840, 2160}};
    int si;
    printf("\n| game loop: the frame drawn, then ambs_shade (one thread) | ambs_shade, drawn each frame | "
           "ambs_shade, repeated on one frame | vs naive seed shader (drawn each frame) |\n|---|---|---|---|\n");
    for (si = 0; si < 3; ++si) {
        int w = sizes[si][0], h = sizes[si][1], r;
        size_t n = (size_t)w * (size_t)h;
        unsigned char *colour = (unsigned char *)malloc(4 * n), *depth = (unsigned char *)malloc(n);
        unsigned char *out = (unsigned char *)malloc(4 * n), *naive = (unsigned char *)malloc(n);
        ambs_ambient_params ap = ambs_ambient_seed_shader(w, h);
        ambs_ambient_plan plan;
        size_t scratch_size = ambs_shade_scratch_size(NULL, w, 0);
        ambs_shade_desc d = bench_shade_desc(depth, colour, out, w, h, &plan, NULL, malloc(scratch_size), scratch_size);
        double cold[MAX_RUNS], warm[MAX_RUNS], t_naive, t_before = 0.0; /* (set on the first frame) */
        scene sc;
        if (!colour || !depth || !out || !naive || !d.scratch || !scene_build(&sc, w, h) ||
            ambs_ambient_plan_init(&plan, &ap) != AMBS_OK) {
            printf("| %dx%d | (no memory) | | |\n", w, h);
            return;
        }
        for (r = 0; r < runs; ++r) {
            double t0;
            scene_draw(&sc, (double)r, colour, depth);
            /* the baseline before the frames and after, as for the passes above: one of 4K is 0.6 s,
               long enough for the host's load to move */
            if (r == 0) t_before = time_seed_shader(depth, w, h, naive, si == 2 ? 3 : 5);
            t0 = now_ms();
            ambs_shade(&d);
            cold[r] = now_ms() - t0;
        }
        ambs_shade(&d); /* warm: the last frame again and again */
        for (r = 0; r < runs; ++r) {
            double t0 = now_ms();
            ambs_shade(&d);
            warm[r] = now_ms() - t0;
        }
        t_naive = time_seed_shader(depth, w, h, naive, si == 2 ? 3 : 5);
        printf("| %dx%d (the naive baseline %.0f ms before, %.0f after) | %.2f ms | %.2f ms | %.0fx |\n", w, h, t_before,
               t_naive, median_ms(cold, runs), median_ms(warm, runs), 0.5 * (t_before + t_naive) / median_ms(cold, runs));
        t_naive = 0.5 * (t_before + t_naive);
        if (si == 2) *warm_4k = median_ms(warm, runs), *naive_4k = t_naive;
        scene_free(&sc);
        free(colour); free(depth); free(out); free(naive); free(d.scratch);
    }
}

static void print_header(void)
{
    char model[256] = "unknown";
    FILE *f = fopen("/proc/cpuinfo", "r");
    time_t t = time(NULL);
    char date[64];
    if (f) {
        char line[512];
        while (fgets(line, sizeof line, f))
            if (!strncmp(line, "model name", 10) && strchr(line, ':')) {
                snprintf(model, sizeof model, "%s", strchr(line, ':') + 2);
                model[strcspn(model, "\n")] = 0;
                break;
            }
        fclose(f);
    }
    strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", gmtime(&t));
    printf("# CPU bench (`make bench`)\n\n");
    printf("Written by bench/bench_cpu.c from what it measured, %s. Machine: %s, %ld online CPU(s); "
           "compiler %s; flags `%s`. The example scene at 1920x1080, the seed's geometry "
           "(ambs_ambient_seed_shader), 16 samples, blur sigma 2, default composite. Medians; every ratio "
           "is against the naive per-pixel transliteration of the seed's shader, timed in the same run "
           "with the same flags. This machine is shared: expect +-20%% between runs.\n",
           date, model, sysconf(_SC_NPROCESSORS_ONLN), __VERSION__, BENCH_FLAGS);
}

int main(int argc, char **argv)
{
    int runs = 41, a, header = 0;
    frame f;
    scene s;
    size_t n;
    unsigned char *naive, *ref, *frame_ref;
    ambs_ambient_params ap;
    ambs_blur_params bp = ambs_blur_default();
    double t_naive, t_naive_before, t_naive_after, t_ref, t_amb1, t_amb2, t_blur_ref, t_blur1, t_blur2, t_comp1, t_comp2, t_all1, t_all2;
    double t_turn_all, t_turn_fused; /* pass by pass and fused, a run of each in turn */
    double t_turn_plain, t_turn_aware; /* the plain and the depth-aware blur, a run of each in turn */
    double t_turn_one, t_turn_two, t_turn_there; /* the fused call on one thread, on two and on the second alone, in turn */
    double t_fused1, t_fused2, t_worst_amb, t_worst_blur, t_worst_all, t_aware_ref, t_aware1, t_aware2;
    size_t d_aware, d_f32;
    double t_f32_ref, t_f32, t_over1, t_id_blur, t_id_fused, t_copy, t_table = 0.0, t_table_plain = 0.0;
    int table_layers = 0;
    double t_inplace, t_aware_level, t_blank_blur, t_warm_4k = 0.0, t_naive_4k = 0.0;
    double t_kept_work = 0.0; /* ns, the kept kernel on a block, in cache (kept_work_ns) */
    /* each pass by itself (the default build): plain, depth-aware, over one level, nothing shaded */
    double t_pass_plain[2] = {0, 0}, t_pass_aware[2] = {0, 0}, t_pass_level[2] = {0, 0}, t_pass_blank[2] = {0, 0};
    long edge_shaded[2], edge_across[2]; /* the depth-aware blur's shaded blocks, and those with a tap across an edge */
    long edge_pixels[2];                 /* those blocks' pixels with a tap across an edge */
    long edge_by_pixels[2][65], edge_runs[2][5]; /* those blocks by their crossing pixels, and the runs of 16 those need */
    size_t d_inplace;
    enum { COUNTED = 4 };
    static const struct { const char *what; int first, last; } counted[COUNTED] = {
        {"ambient", 0, 0}, {"blur, both passes", 1, 2}, {"composite", 3, 3}, {"fused pipeline", 4, 4}};
    double ipp[COUNTED];
    char why[200] = "";
    int counter;
    size_t d_fused;
    size_t d_naive, d_amb, d_blur;
    for (a = 1; a < argc; ++a) {
        if (!strcmp(argv[a], "--header")) header = 1;
        else runs = atoi(argv[a]);
    }
    if (runs < 1 || runs > MAX_RUNS) runs = 41;
    memset(&f, 0, sizeof f);
    f.w = 1920;
    f.h = 1080;
    n = (size_t)f.w * (size_t)f.h;
    f.colour = (unsigned char *)malloc(4 * n);
    f.final_rgba = (unsigned char *)malloc(4 * n);
    f.depth = (unsigned char *)malloc(n);
    f.raw = (unsigned char *)malloc(n);
    f.tmp = (unsigned char *)malloc(n);
    f.blurred = (unsigned char *)malloc(n);
    naive = (unsigned char *)malloc(n);
    ref = (unsigned char *)malloc(n);
    frame_ref = (unsigned char *)malloc(4 * n);
    ap = ambs_ambient_seed_shader(f.w, f.h);
    f.cp = ambs_composite_default();
    if (ambs_blur_plan_init(&f.blur, &bp) != AMBS_OK) return 1;
    f.scratch_size = ambs_shade_scratch_size(&f.blur, f.w, 0);
    f.scratch[0] = (unsigned char *)malloc(f.scratch_size);
    f.scratch[1] = (unsigned char *)malloc(f.scratch_size);
    if (!f.scratch[0] || !f.scratch[1] || !f.colour || !f.final_rgba || !f.depth || !f.raw || !f.tmp || !f.blurred || !naive || !ref || !frame_ref ||
        !scene_build(&s, f.w, f.h) || ambs_ambient_plan_init(&f.plan, &ap) != AMBS_OK ||
        ambs_blur_plan_init(&f.blur, &bp) != AMBS_OK)
        return 1;
    scene_draw(&s, 0.0, f.colour, f.depth);
    if (!bench_worker_start()) printf("(no second thread could be made: the 2-thread columns are one thread's)\n");

    /* the baseline before and after the passes: this host's speed drifts,
       and the ratios use the mean of the two medians */
    t_naive_before = time_seed_shader(f.depth, f.w, f.h, naive, runs < 5 ? runs : 5); /* 200 ms a run: 5 are enough */
    t_ref = time_reference(&f, 0, runs < 5 ? runs : 5);
    memcpy(ref, f.raw, n);
    t_amb1 = time_passes(&f, 0, 0, 1, runs);
    t_amb2 = time_passes(&f, 0, 0, 2, runs);
    d_amb = count_diff(ref, f.raw, n);
    d_naive = count_diff(naive, f.raw, n);
    t_blur_ref = time_reference(&f, 1, runs < 5 ? runs : 5);
    memcpy(ref, f.blurred, n);
    t_blur1 = time_passes(&f, 1, 2, 1, runs);
    t_blur2 = time_passes(&f, 1, 2, 2, runs);
    d_blur = count_diff(ref, f.blurred, n);
    t_comp1 = time_passes(&f, 3, 3, 1, runs);
    t_comp2 = time_passes(&f, 3, 3, 2, runs);
    f.cp.blend = AMBS_BLEND_OVER; /* over the last frame */
    t_over1 = time_passes(&f, 3, 3, 1, runs);
    f.cp.blend = AMBS_BLEND_REPLACE;
    t_all1 = time_passes(&f, 0, 3, 1, runs);
    t_all2 = time_passes(&f, 0, 3, 2, runs);
    memcpy(frame_ref, f.final_rgba, 4 * n); /* the pass-by-pass frame */
    t_fused1 = time_passes(&f, 4, 4, 1, runs);
    { /* and the two in turn */
        turn both[2] = {{0, 3, 1, NULL, NULL, NULL, NULL, 0.0}, {4, 4, 1, NULL, NULL, NULL, NULL, 0.0}};
        time_in_turn(&f, both, 2, runs);
        t_turn_all = both[0].ms;
        t_turn_fused = both[1].ms;
    }
    f.split = balanced_split(&f, runs);
    t_fused2 = time_passes(&f, 4, 4, 2, runs);
    { /* the target's scaling: one thread and two, a run of each in turn */
        turn threads[3] = {{4, 4, 1, NULL, NULL, NULL, NULL, 0.0}, {4, 4, 2, NULL, NULL, NULL, NULL, 0.0},
                           {4, 4, 0, NULL, NULL, NULL, NULL, 0.0}};
        time_in_turn(&f, threads, 3, runs);
        t_turn_one = threads[0].ms;
        t_turn_two = threads[1].ms;
        t_turn_there = threads[2].ms;
    }
    d_fused = count_diff(frame_ref, f.final_rgba, 4 * n);
    memcpy(f.final_rgba, f.colour, 4 * n); /* in place: the frame shaded where it lies, once against the passes */
    run_passes(&f, 5, 5, 1);
    d_inplace = count_diff(frame_ref, f.final_rgba, 4 * n);
    t_inplace = time_passes(&f, 5, 5, 1, runs); /* (each run shades the last one's frame again: the same work) */
    if ((counter = counter_open(why, sizeof why)) >= 0) /* on the scene, while it is in f */
        for (a = 0; a < COUNTED; ++a) ipp[a] = instructions_per_pixel(&f, counter, counted[a].first, counted[a].last);
    t_naive_after = time_seed_shader(f.depth, f.w, f.h, naive, runs < 5 ? runs : 5);
    t_naive = 0.5 * (t_naive_before + t_naive_after);
    { /* the depth-aware blur (tolerance 0.01) on the scene's ambient */
        ambs_blur_plan plain = f.blur;
        ambs_blur_params aware = ambs_blur_default();
        aware.depth_aware = 1;
        ambs_blur_plan_init(&f.blur, &aware);
        time_passes(&f, 0, 0, 1, 1); /* the scene's raw ambient again */
        t_aware_ref = time_reference(&f, 1, runs < 5 ? runs : 5);
        memcpy(ref, f.blurred, n);
        t_aware1 = time_passes(&f, 1, 2, 1, runs);
        t_aware2 = time_passes(&f, 1, 2, 2, runs);
        d_aware = count_diff(ref, f.blurred, n);
        count_edge_blocks(&f, f.raw, 0, &edge_shaded[0], &edge_across[0], &edge_pixels[0], edge_by_pixels[0], edge_runs[0]);
        count_edge_blocks(&f, f.tmp, 1, &edge_shaded[1], &edge_across[1], &edge_pixels[1], edge_by_pixels[1], edge_runs[1]);
        { /* in turn: the plain blur and this one (the target's ratio); this one where no tap crosses
             an edge (the same ambient over one depth level); the plain one where every tap is 255
             (nothing shaded: its flat tests and stores alone) */
            unsigned char *level = (unsigned char *)malloc(n), *blank = (unsigned char *)malloc(n);
            turn blurs[4] = {{1, 2, 1, NULL, &plain, NULL, NULL, 0.0}, {1, 2, 1, NULL, NULL, NULL, NULL, 0.0},
                             {1, 2, 1, NULL, NULL, &f.depth, NULL, 0.0}, {1, 2, 1, NULL, &plain, &f.raw, NULL, 0.0}};
            if (!level || !blank) return 1;
            memset(level, 0, n);
            memset(blank, 255, n);
            blurs[2].with = level;
            blurs[3].with = blank;
            time_in_turn(&f, blurs, 4, runs);
            t_turn_plain = blurs[0].ms;
            t_turn_aware = blurs[1].ms;
            t_aware_level = blurs[2].ms;
            t_blank_blur = blurs[3].ms;
            for (a = 0; header && a < 2; ++a) { /* the same four, each pass by itself: along the rows, then
                                                    down the columns of the depth-aware pass along them (tmp) */
                turn pass[4] = {{1 + a, 1 + a, 1, NULL, &plain, NULL, NULL, 0.0}, {1 + a, 1 + a, 1, NULL, NULL, NULL, NULL, 0.0},
                                {1 + a, 1 + a, 1, NULL, NULL, &f.depth, NULL, 0.0}, {1 + a, 1 + a, 1, NULL, &plain, NULL, NULL, 0.0}};
                pass[2].with = level;
                pass[3].map = a == 0 ? &f.raw : &f.tmp; /* the pass's source, all 255 */
                pass[3].with = blank;
                if (a == 1) run_passes(&f, 1, 1, 1);
                time_in_turn(&f, pass, 4, runs);
                t_pass_blank[a] = pass[3].ms;
                t_pass_plain[a] = pass[0].ms;
                t_pass_aware[a] = pass[1].ms;
                t_pass_level[a] = pass[2].ms;
            }
            if (header) t_kept_work = kept_work_ns(&f.blur, runs);
            free(level);
            free(blank);
        }
        f.blur = plain;
    }
    { /* sigma 0, the blur turned off: the identity costs a copy (the blur's
         both passes, src to dst) and the fused call composites the raw rows */
        ambs_blur_plan plain = f.blur;
        ambs_blur_params none = ambs_blur_default();
        double t[MAX_RUNS];
        int r;
        none.sigma = 0.0f;
        ambs_blur_plan_init(&f.blur, &none);
        {
            double t0;
            for (r = 0; r < runs; ++r) {
                t0 = now_ms();
                ambs_blur_u8(&f.blur, ambs_image_make(f.raw, f.w, f.h, 0),
                    ambs_image_make(f.depth, f.w, f.h, 0), ambs_image_make(f.tmp, f.w, f.h, 0),
                    ambs_image_make(f.blurred, f.w, f.h, 0));
                t[r] = now_ms() - t0;
            }
            t_id_blur = median_ms(t, runs);
            for (r = 0; r < runs; ++r) {
                t0 = now_ms();
                memcpy(f.blurred, f.raw, n);
                t[r] = now_ms() - t0;
            }
            t_copy = median_ms(t, runs);
        }
        t_id_fused = time_passes(&f, 4, 4, 1, runs);
        f.blur = plain;
    }
    { /* the scene's own depths as a layer table (ambs_depth_layers), as a game with uneven layers has
         one: the fused frame in turn with the same frame without it */
        ambs_ambient_params listed = ap;
        ambs_ambient_plan table_plan;
        unsigned char levels[256];
        turn table[2] = {{4, 4, 1, NULL, NULL, NULL, NULL, 0.0}, {4, 4, 1, NULL, NULL, NULL, NULL, 0.0}};
        if (ambs_depth_layers(ambs_image_make(f.depth, f.w, f.h, 0), levels, &table_layers, NULL) != AMBS_OK)
            return 1;
        listed.layers = levels;
        listed.layer_count = table_layers;
        if (table_layers <= AMBS_MAX_LAYERS && ambs_ambient_plan_init(&table_plan, &listed) == AMBS_OK) {
            table[1].ambient = &table_plan;
            time_in_turn(&f, table, 2, runs);
            t_table_plain = table[0].ms;
            t_table = table[1].ms;
        }
    }
    { /* the float path on the scene's depth as floats: reference and fast, the same floats */
        float *fd = (float *)malloc(n * sizeof(float)), *fa = (float *)malloc(n * sizeof(float)),
              *fr = (float *)malloc(n * sizeof(float));
        double t[MAX_RUNS];
        size_t i;
        int r;
        if (!fd || !fa || !fr) return 1;
        for (i = 0; i < n; ++i) fd[i] = (float)f.depth[i] / 255.0f;
        for (r = 0; r < (runs < 5 ? runs : 5); ++r) {
            double t0 = now_ms();
            ambs_ambient_f32_reference_rows(&f.plan, ambs_image_make(fd, f.w, f.h, 0),
                ambs_image_make(fr, f.w, f.h, 0), 0, f.h);
            t[r] = now_ms() - t0;
        }
        t_f32_ref = median_ms(t, r);
        for (r = 0; r < runs; ++r) {
            double t0 = now_ms();
            ambs_ambient_f32(&f.plan, ambs_image_make(fd, f.w, f.h, 0), ambs_image_make(fa, f.w, f.h, 0));
            t[r] = now_ms() - t0;
        }
        t_f32 = median_ms(t, r);
        for (d_f32 = 0, i = 0; i < n; ++i) d_f32 += memcmp(&fa[i], &fr[i], sizeof(float)) != 0;
        free(fd); free(fa); free(fr);
    }
    { /* the worst case for flat-block skipping: random depth, no flat region */
        size_t i;
        unsigned x = 12345u;
        for (i = 0; i < n; ++i) {
            x = x * 1103515245u + 12345u;
            f.depth[i] = (unsigned char)(x >> 24);
        }
        t_worst_amb = time_passes(&f, 0, 0, 1, runs);
        t_worst_blur = time_passes(&f, 1, 2, 1, runs);
        t_worst_all = time_passes(&f, 0, 3, 1, runs);
    }

    if (header) print_header();
    printf("\n## %s build: vector path %s\n\n", BENCH_FLAGS, ambs_cpu_path());
    printf("| pass (1920x1080) | 1 thread | vs naive seed shader | 2 threads | 2-thread scaling | bytes differing |\n");
    printf("|---|---|---|---|---|---|\n");
    printf("| naive seed shader (per pixel, float UVs; before the passes %.0f ms, after %.0f) | %.2f ms | 1.0x | | | %zu from ambs_ambient_u8 (its float rounding against the 8-bit fixed point) |\n",
           t_naive_before, t_naive_after, t_naive, d_naive);
    printf("| ambient reference (scalar, per tap clamps) | %.2f ms | %.1fx | | | |\n", t_ref, t_naive / t_ref);
    printf("| ambient fast, 16 samples | %.2f ms | %.0fx | %.2f ms | %.2fx | %zu from the reference |\n", t_amb1,
           t_naive / t_amb1, t_amb2, t_amb1 / t_amb2, d_amb);
    printf("| blur sigma 2 reference | %.2f ms | | | | |\n", t_blur_ref);
    printf("| blur sigma 2 fast (both passes) | %.2f ms | | %.2f ms | %.2fx | %zu from the reference |\n", t_blur1,
           t_blur2, t_blur1 / t_blur2, d_blur);
    printf("| blur sigma 2 depth-aware, reference / fast | %.2f ms / %.2f ms | | %.2f ms | %.2fx | %zu from the reference |\n",
           t_aware_ref, t_aware1, t_aware2, t_aware1 / t_aware2, d_aware);
    printf("| float ambient (ambs_ambient_f32), reference / fast | %.2f ms / %.2f ms | %.0fx | | | %zu floats from the reference |\n",
           t_f32_ref, t_f32, t_naive / t_f32, d_f32);
    printf("| composite | %.2f ms | | %.2f ms | %.2fx | |\n", t_comp1, t_comp2, t_comp1 / t_comp2);
    printf("| composite, blend over (what out holds behind) | %.2f ms | | | | |\n", t_over1);
    printf("| whole pipeline (ambient + blur + composite, pass by pass) | %.2f ms | %.0fx | %.2f ms | %.2fx | |\n",
           t_all1, t_naive / t_all1, t_all2, t_all1 / t_all2);
    printf("| ambient fast, random depth (no flat block) | %.2f ms | %.0fx | | | |\n", t_worst_amb, t_naive / t_worst_amb);
    printf("| blur fast, on that ambient | %.2f ms | | | | |\n", t_worst_blur);
    printf("| whole pipeline, random depth | %.2f ms | %.0fx | | | |\n", t_worst_all, t_naive / t_worst_all);
    printf("| whole pipeline fused (ambs_shade, bands of 64 rows; 2 threads: ambs_shade_rows split at row %d, "
           "where one thread takes as long above as below) | %.2f ms | %.0fx | %.2f ms | %.2fx | %zu from pass by pass |\n",
           f.split, t_fused1, t_naive / t_fused1, t_fused2, t_fused1 / t_fused2, d_fused);
    printf("| whole pipeline fused, in place (out = colour: the unshaded pixels left as they are) | %.2f ms | %.0fx | | | %zu from pass by pass |\n",
           t_inplace, t_naive / t_inplace, d_inplace);
    printf("| blur sigma 0 (off: the identity), ambs_blur_u8 / a memcpy of the map | %.3f ms / %.3f ms | | | | |\n",
           t_id_blur, t_copy);
    printf("| whole pipeline fused, sigma 0 | %.2f ms | %.0fx | | | |\n", t_id_fused, t_naive / t_id_fused);
    if (t_table > 0.0)
        printf("| whole pipeline fused, the scene's %d depths as a layer table (ambs_depth_layers; in turn with the "
               "frame without it, %.2f ms: %.2fx) | %.2f ms | %.0fx | | | |\n",
               table_layers, t_table_plain, t_table / t_table_plain, t_table, t_naive / t_table);
    else
        printf("| whole pipeline fused, the scene's %d depths as a layer table | not measured (more than "
               "AMBS_MAX_LAYERS) | | | | |\n", table_layers);
    if (counter >= 0) {
        printf("\nInstructions a pixel (the CPU's counter, one run, one thread, the scene):");
        for (a = 0; a < COUNTED; ++a) printf("%s %s %.2f", a ? "," : "", counted[a].what, ipp[a]);
        printf(".\n");
        close(counter);
    } else {
        printf("\nInstructions a pixel: not measured, this machine gives no counter (%s).\n", why);
    }
    if (header) game_loop_rows(runs < 9 ? runs : 9, &t_warm_4k, &t_naive_4k);
    if (header) { /* the default build: issue 9's targets against what was just measured */
        enum { TARGETS = 9 };
        struct { const char *what, *wanted; double got, want; int at_least; const char *unit; } t[TARGETS] = {
            {"ambient, 16 samples, vs the naive seed shader", ">= 300x", 0, 300, 1, "x"},
            {"whole pipeline fused at 1920x1080, vs the naive seed shader", ">= 120x", 0, 120, 1, "x"},
            {"whole pipeline fused at 3840x2160 (the game loop's repeated frame), vs the naive seed shader at that size",
             ">= 110x", 0, 110, 1, "x"},
            {"whole pipeline fused against pass by pass, a run of each in turn (the bands' maps stay in cache)",
             "<= 0.95x", 0, 0.95, 0, "x"},
            {"whole pipeline, random depth, vs the naive seed shader", ">= 60x", 0, 60, 1, "x"},
            {"exact Gaussian sigma 2, both passes", "<= 1 ms", 0, 1, 0, " ms"},
            {"exact Gaussian sigma 2, both passes, vs the naive seed shader", ">= 300x", 0, 300, 1, "x"},
            {"ambs_shade_rows on 2 threads against 1, a run of each in turn", ">= 1.8x", 0, 1.8, 1, "x"},
            {"depth-aware blur against the plain one, a run of each in turn (what LOW..ULTRA cost for no halo)",
             "<= 1.5x", 0, 1.5, 0, "x"}};
        int i;
        t[0].got = t_naive / t_amb1;
        t[1].got = t_naive / t_fused1;
        t[2].got = t_warm_4k > 0.0 ? t_naive_4k / t_warm_4k : 0.0;
        t[3].got = t_turn_fused / t_turn_all;
        t[4].got = t_naive / t_worst_all;
        t[5].got = t_blur1;
        t[6].got = t_naive / t_blur1;
        t[7].got = t_turn_one / t_turn_two;
        t[8].got = t_turn_aware / t_turn_plain;
        printf("\n| target (issues 9, 17 and 19, this build) | wanted | measured | |\n|---|---|---|---|\n");
        for (i = 0; i < TARGETS; ++i) {
            double factor = t[i].at_least ? t[i].want / t[i].got : t[i].got / t[i].want;
            if (factor <= 1.0) printf("| %s | %s | %.2f%s | met |\n", t[i].what, t[i].wanted, t[i].got, t[i].unit);
            else printf("| %s | %s | %.2f%s | missed by %.2fx |\n", t[i].what, t[i].wanted, t[i].got, t[i].unit, factor);
        }
        printf("\nSigma 0 (issue 16: the identity costs no more than a copy): ambs_blur_u8 %.2fx a memcpy of "
               "the map (%s); ambs_shade at sigma 0 %.2fx its time at sigma 2 (%s).\n",
               t_id_blur / t_copy, t_id_blur <= 1.25 * t_copy ? "met, within 1.25x" : "missed, above 1.25x",
               t_id_fused / t_fused1, t_id_fused <= t_fused1 ? "met" : "missed");
        printf("\nWhat this run measured about them: the naive baseline took %.0f ms before the passes and "
               "%.0f ms after (the host's load moves every ratio with it; a quiet host keeps the two within a few "
               "percent). The ambient: %.2f ms on random depth (every block shaded) and %.2f ms on the scene, "
               "where the blocks that cast nothing are skipped (a block whose taps' whole reach holds one depth "
               "known from the one new row's loads, the rest by their taps' maximum; a row whose every block's "
               "run goes on while its new row repeats the last, whole); each of its 16 taps is a "
               "load, a saturating subtract, a subtract, a compare and two masked adds per 64 pixels on AVX-512. "
               "The fused call keeps the bands' maps in cache: %.2f ms fused, %.2f ms pass by pass, a run of each "
               "in turn (neither follows a run of itself), the target's ratio; %.2f and %.2f ms each repeated "
               "on its own, where the passes find their 2 MB maps in this machine's cache from their own last "
               "run, so fusing saves less. The "
               "plain blur: %.2f ms; along a row a block of 64 pixels is 7 loads and 28 madds (two taps of one "
               "pixel a 16-bit pair), down the columns 13 loads, 16 zips and 16 madds. The depth-aware blur: %.2f "
               "ms. Timed a run of each in turn (as what follows here): the plain blur %.2f ms, of which %.2f ms "
               "are what it costs where nothing is shaded (its flat tests and stores); the depth-aware blur "
               "%.2f ms, %.2fx the plain one (the target's ratio); over one depth level, the same ambient (no tap "
               "crosses an edge), %.2f ms, so %.2f ms (a difference of two medians, within the host's noise "
               "where it is below 0) go to its edge "
               "tests and %.2f ms to the blocks whose taps cross an edge (counted tap by tap: %ld of the %ld "
               "blocks that shade anything along the rows, %ld of %ld down the columns; shade lies at depth edges), "
               "which test each tap's depth, find the kept taps' weights (on AVX-512 six terms' taps, then their "
               "twins, at once in a 64-entry table; elsewhere two terms' four taps in a 16-entry one, but on "
               "SSE2, which counts them beside the values) and divide a pixel. The "
               "composite in place "
               "(%.2f ms for the whole frame) writes only the shaded pixels; into its own out it streams the "
               "colour in and out (%.2f ms pass by pass). Two threads, a run of each in turn: the fused frame "
               "%.2f ms on one thread, %.2f ms on two (%.2fx, the target's ratio), and %.2f ms on the second "
               "thread by itself, %.2fx this one's time (above 1: something else shares its core, and two "
               "threads gain less).\n",
               t_naive_before, t_naive_after, t_worst_amb, t_amb1, t_turn_fused, t_turn_all, t_fused1, t_all1,
               t_blur1, t_aware1, t_turn_plain, t_blank_blur, t_turn_aware, t_turn_aware / t_turn_plain,
               t_aware_level, t_aware_level - t_turn_plain, t_turn_aware - t_aware_level, edge_across[0], edge_shaded[0],
               edge_across[1], edge_shaded[1], t_inplace, t_comp1, t_turn_one, t_turn_two, t_turn_one / t_turn_two,
               t_turn_there, t_turn_there / t_turn_one);
        { /* what 1.5x asks of each pass's blocks whose taps cross an edge, from what was measured above */
            const double row_blocks = (double)f.h * ((f.w + 63) / 64); /* a pass's blocks of 64 pixels */
            const double allow = 0.5 * (t_pass_plain[0] + t_pass_plain[1]); /* what 1.5x lets the passes add */
            const double tests = t_pass_level[0] - t_pass_plain[0] + t_pass_level[1] - t_pass_plain[1];
            double cross[2], block_ns[2], plain_ns[2], by_runs[2], by_pixels[2], left;
            double vectors_runs = 0.0, vectors_pixels = 0.0; /* packed, both passes */
            double left_runs, left_pixels;                      /* what 1.5x leaves them for their gathering */
            for (a = 0; a < 2; ++a) {
                cross[a] = t_pass_aware[a] - t_pass_level[a];
                block_ns[a] = edge_across[a] > 0 ? 1e6 * cross[a] / (double)edge_across[a] : 0.0;
                /* a shaded block of the plain pass: its time less the unshaded blocks' share of the
                   pass where nothing is shaded */
                plain_ns[a] = edge_shaded[a] > 0 ? 1e6 *
                              (t_pass_plain[a] - t_pass_blank[a] * (row_blocks - (double)edge_shaded[a]) / row_blocks) /
                              (double)edge_shaded[a] : 0.0;
            }
            left = allow - tests - cross[1]; /* what 1.5x leaves the rows' crossing blocks */
            printf("\nWhat 1.5x asks of the depth-aware blur, pass by pass (each pass by itself, a run of each in "
                   "turn; down the columns over the depth-aware pass along the rows): along the rows the plain "
                   "pass %.3f ms (%.1f ns a shaded block, of %ld), the depth-aware one %.3f ms, and %.3f ms over "
                   "one depth level, where no tap crosses an edge; down the columns %.3f ms (%.1f ns a shaded "
                   "block, of %ld), %.3f ms and %.3f ms. For 1.5x the depth-aware passes may take %.3f ms more "
                   "than the plain ones. Reading the depths and testing them for edges (the passes over one "
                   "level less the plain ones) takes %.3f ms of that; the blocks whose taps cross an edge take "
                   "the rest: along the rows %.3f ms (%ld blocks, %.1f ns each), down the columns %.3f ms (%ld "
                   "blocks, %.1f ns each). The edge tests and the columns' crossing blocks alone take %.0f%% of "
                   "what 1.5x allows, ",
                   t_pass_plain[0], plain_ns[0], edge_shaded[0], t_pass_aware[0], t_pass_level[0], t_pass_plain[1],
                   plain_ns[1], edge_shaded[1], t_pass_aware[1], t_pass_level[1], allow, tests, cross[0],
                   edge_across[0], block_ns[0], cross[1], edge_across[1], block_ns[1],
                   100.0 * (tests + cross[1]) / allow);
            if (left <= 0.0)
                printf("which leaves the rows' crossing blocks nothing. ");
            else if (edge_across[0] > 0 && cross[0] > 0.0)
                printf("which leaves the rows' crossing blocks %.1f ns each, %.0f%% of what they cost. ",
                       1e6 * left / (double)edge_across[0], 100.0 * left / cross[0]);
            else
                printf("which leaves the rows' crossing blocks %.3f ms. ", left);
            printf("In those blocks the kernel tests each tap but the centre against the centre's depth, sums "
                   "the kept taps and their weights and divides; of their pixels %.0f%% along the rows and "
                   "%.0f%% down the columns have a tap across an edge. ",
                   100.0 * (double)edge_pixels[0] / (64.0 * (double)edge_across[0]),
                   100.0 * (double)edge_pixels[1] / (64.0 * (double)edge_across[1]));
            /* A kernel for those pixels alone: the rest of each block still summed plainly, the
               crossing pixels packed into full vectors, a vector what today's kept kernel costs with
               its inputs in cache, its gathering free */
            for (a = 0; a < 2; ++a) {
                by_runs[a] = packed_ms(edge_runs[a], 4, t_kept_work, block_ns[a], &vectors_runs);
                by_pixels[a] = packed_ms(edge_by_pixels[a], 64, t_kept_work, block_ns[a], &vectors_pixels);
            }
            left_runs = allow - tests - by_runs[0] - by_runs[1];
            left_pixels = allow - tests - by_pixels[0] - by_pixels[1];
            printf("What packing the crossing pixels into full vectors would leave, with today's kept kernel: "
                   "the rest of each block still needs its plain sum, and a vector of those pixels costs the "
                   "kernel's work, %.1f ns a block (a row of depth stripes in the first-level cache, every block "
                   "across edges, less the same row with every tap 255). With the gathering free and each block "
                   "taking the cheaper of its own kept block and its pixels' share of vectors, the edge tests "
                   "and that work add %.3f ms packing runs of 16, four a vector (along the rows %ld, %ld, %ld "
                   "and %ld of the crossing blocks need 1, 2, 3 and 4 runs; down the columns %ld, %ld, %ld and "
                   "%ld), %.0f%% of what 1.5x allows, and %.3f ms packing every such pixel, 64 a vector, %.0f%%. ",
                   t_kept_work, tests + by_runs[0] + by_runs[1], edge_runs[0][1], edge_runs[0][2], edge_runs[0][3],
                   edge_runs[0][4], edge_runs[1][1], edge_runs[1][2], edge_runs[1][3], edge_runs[1][4],
                   100.0 * (allow - left_runs) / allow, allow - left_pixels, 100.0 * (allow - left_pixels) / allow);
            if (left_pixels <= 0.0)
                printf("With this kernel no packing reaches 1.5x, before any gathering. ");
            else if (vectors_pixels > 0.0)
                printf("That leaves %s%.2f ns a vector of 64 pixels (%.0f vectors) packed densely, to find those "
                       "pixels and gather each vector's %d vectors of taps (values and depths) from up to 64 "
                       "places. ", left_runs > 0.0 ? "" : "runs of 16 nothing, and ",
                       1e6 * left_pixels / vectors_pixels, vectors_pixels, 2 * (2 * f.blur.radius + 1));
            if (left_runs > 0.0 && vectors_runs > 0.0)
                printf("Runs of 16 leave %.2f ns a run (%.0f runs) for gathering theirs. ",
                       1e6 * left_runs / (4.0 * vectors_runs), 4.0 * vectors_runs);
            printf("These bound designs built on this kernel; a kernel of fewer instructions moves every figure "
                   "here.\n");
        }
    }
    bench_worker_stop();
    scene_free(&s);
    free(f.colour); free(f.final_rgba); free(f.depth); free(f.raw); free(f.tmp); free(f.blurred);
    free(naive); free(ref); free(frame_ref); free(f.scratch[0]); free(f.scratch[1]);
    return 0;
}
