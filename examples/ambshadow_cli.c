/* ambshadow_cli - runs the ambshadow pipeline on image files.

   usage: ambshadow_cli [options] DEPTH.pgm [COLOUR.ppm|COLOUR.pam]
   Writes the raw ambient (--raw), the blurred ambient (--ambient) and the
   composite of the colour image (--out) as PNG (.png) or PGM/PPM, then one
   line saying what it did (unless --quiet). Every error is one line on
   stderr naming the value and what is allowed, and a non-zero exit; the
   inputs and parameters are checked before the outputs are.

   Outputs are all or nothing: each is written to a new file beside it and
   renamed into place only once every output is complete, so a failed run
   leaves none of them and never removes or truncates a file it did not
   create. Two outputs, or an output and an input, that name one file (by
   device and inode where it exists, by resolved path where it does not)
   are refused, as is a path of PATH_MAX characters or more (cut short, it
   could name another file). An output through a symbolic link replaces
   the file it names; a file with other hard links is replaced under this
   name only (the other names keep the old bytes), as any write-then-rename
   does. A run killed by a signal it can catch removes its new files; one
   killed outright (SIGKILL, a power cut) may leave a .ambs-PID-N.tmp
   beside an output, never a changed output. */
#if defined(__unix__) || defined(__APPLE__)
#define _XOPEN_SOURCE 700 /* POSIX 2008 with realpath: open, fdopen, fchmod, access, getpid */
#define CLI_POSIX 1
#endif
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "image_io.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#ifdef CLI_POSIX
#include <fcntl.h>
#include <limits.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>
#endif
#ifndef PATH_MAX
#define PATH_MAX 4096
#endif

/* Every option: the flag, its value's name ("" for none), its help. The
   usage text and the "takes a value" test both come from here. */
#define CLI_OPTIONS(X)                                                                         \
    X("--quality", "NAME", "a named level: seed (the defaults), low, medium, high, ultra\n"    \
      "                        (low..ultra blur depth-aware: no halo; docs/bench.md measures\n" \
      "                        each; the other flags override it, wherever they stand)")     \
    X("--samples", "N", "the project's N-point spiral, N = 4, 8, 12, 16, 24, 32 or 64\n"      \
      "                        (default: the seed's own 16 points; interleaved, by a level\n"  \
      "                        or --interleave, each pixel takes N/4 of them)")              \
    X("--interleave", "", "each pixel of a 2x2 tile takes N/4 taps of its own (N from\n"     \
      "                        --samples, default 16); the blur hides the pattern")           \
    X("--half-res", "", "the ambient at half resolution, upsampled by nearest depth")         \
    X("--blur-approx", "KIND", "box (a box of the sigma's variance, fewer taps) or none")     \
    X("--report", "", "with an output, print each pass's time and the error against the\n"  \
      "                        converged reference (the mean over infinitely many samples,\n" \
      "                        blurred by the Gaussian, depth-aware where the run's blur is;\n" \
      "                        about 4 spread_x spread_y operations a pixel: minutes at 256)") \
    X("--spread", "PX[,PY]", "sample disc radius in pixels (default 5.6,4.2)")                \
    X("--offset", "DX,DY", "drop offset in pixels, +y down (default 0.8,-1.8)")               \
    X("--threshold", "T", "a caster must be nearer by more than T, depth units (default 0.01)") \
    X("--cutoff", "C", "... and by less than C, depth units, (T, 1] (default 0.08)")          \
    X("--layer-spacing", "S", "levels between your adjacent layers, 1..255, 0 = 4 (default 4,\n" \
      "                        the seed's: a caster 1 to 5 layers nearer casts)")             \
    X("--layers", "D0,D1,...", "YOUR layers' depth levels, back to front (0..255, increasing,\n" \
      "                        at most 64): a gap counts in layers, however far apart")     \
    X("--seed-shader", "", "the seed shader's UV geometry for this image size\n"              \
      "                        (a later --spread/--offset overrides it)")                     \
    X("--float", "", "run the float ambient path on the same depth")                          \
    X("--blur", "SIGMA", "Gaussian sigma in pixels, 0..21.3, 0 = none (default 2)")           \
    X("--depth-aware", "", "keep the blur from crossing depth edges (no halo; low..ultra do)") \
    X("--no-depth-aware", "", "let the blur cross depth edges, as the seed's (halos)")        \
    X("--tolerance", "T", "depth-aware tolerance, depth units 0..1 (default 0.01)")           \
    X("--strength", "S", "composite strength, (0, 1] (default 1)")                            \
    X("--tint", "R,G,B", "shadow colour, 0..255 each (default 0,0,0)")                        \
    X("--raw", "FILE", "write the raw ambient map (.pgm or .png; a file, not -)")             \
    X("--ambient", "FILE", "write the blurred ambient map (.pgm or .png)")                    \
    X("--out", "FILE", "write the composite (.ppm or .png; needs COLOUR)")                    \
    X("--quiet", "", "print nothing on success")                                              \
    X("--help", "", "this text (also -h)")

static void print_usage(void)
{
    fputs("usage: ambshadow_cli [options] DEPTH.pgm [COLOUR.ppm|COLOUR.pam]\n"
          "Ambient shadows from an 8-bit depth map (255 = nearest); the composite darkens\n"
          "COLOUR by them. Depth and colour are binary PGM/PPM/PAM files, maxval 255\n"
          "(standard input and output are not read or written).\n",
          stdout);
#define CLI_USAGE(flag, value, help) printf("  %-22s%s\n", flag " " value, help);
    CLI_OPTIONS(CLI_USAGE)
#undef CLI_USAGE
}

static int takes_value(const char *a)
{
#define CLI_TAKES(flag, value, help) if (value[0] && !strcmp(a, flag)) return 1;
    CLI_OPTIONS(CLI_TAKES)
#undef CLI_TAKES
    return 0;
}

/* One line on stderr, "ambshadow_cli: " first: a control character in it
   (a newline in a file name or value) shows as '?', so an error stays one
   line. */
static void one_line(const char *text)
{
    char line[16384];
    size_t i;
    snprintf(line, sizeof line, "%s", text);
    for (i = 0; line[i]; ++i)
        if ((unsigned char)line[i] < 32 || line[i] == 127) line[i] = '?';
    fprintf(stderr, "ambshadow_cli: %s\n", line);
}

/* One line on stderr; returns the exit status for a bad command line. */
static int fail(const char *fmt, ...)
{
    char text[16384]; /* two paths of PATH_MAX and the words between */
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    one_line(text);
    return 2;
}

/* Parses a finite float that is the whole of s. */
static int parse_float(const char *s, float *out)
{
    char *end;
    double v;
    errno = 0;
    v = strtod(s, &end);
    if (end == s || *end || !(v == v) || v > 1e30 || v < -1e30) return 0;
    if (errno == ERANGE && !(v > -1.0 && v < 1.0)) return 0; /* overflow; underflow is a tiny number */
    *out = (float)v;
    return 1;
}

/* Parses "A,B" (or "A" alone when allow_one, giving B = A). */
static int parse_pair(const char *s, float *a, float *b, int allow_one)
{
    char buf[128];
    char *comma;
    if (strlen(s) >= sizeof buf) return 0;
    strcpy(buf, s);
    comma = strchr(buf, ',');
    if (!comma) return allow_one && parse_float(buf, a) && parse_float(buf, b);
    *comma = 0;
    return parse_float(buf, a) && parse_float(comma + 1, b);
}

static int parse_int(const char *s, int lo, int hi, int *out)
{
    char *end;
    long v;
    errno = 0;
    v = strtol(s, &end, 10);
    if (end == s || *end || errno || v < lo || v > hi) return 0;
    *out = (int)v;
    return 1;
}

static int ends_with(const char *s, const char *tail)
{
    size_t n = strlen(s), m = strlen(tail), i;
    if (n < m) return 0;
    for (i = 0; i < m; ++i)
        if ((s[n - m + i] | 0x20) != tail[i]) return 0; /* ASCII, case-insensitive */
    return 1;
}

typedef struct options {
    const char *depth_path, *colour_path, *raw_path, *ambient_path, *out_path;
    unsigned char layers[AMBS_MAX_LAYERS];
    int have_spacing; /* --layer-spacing or --layers given: no hint about them */
    struct { const char *threshold, *cutoff, *blur, *tolerance, *strength; } text; /* as given */
    int use_float, seed_shader, have_spread, have_offset, quiet;
    int quality, set, interleave, half, no_blur, box, report; /* quality -1: none */
    int depth_aware; /* 0: as the level says, 1: on, 2: off (the last flag given) */
    float spread[2], offset[2];
    ambs_ambient_params ambient;
    ambs_blur_params blur;
    ambs_composite_params composite;
} options;

/* Returns 0 to go on, 1 after --help, 2 on a bad flag (message printed). */
static int parse_args(int argc, char **argv, options *o)
{
    int i;
    memset(o, 0, sizeof *o);
    o->ambient = ambs_ambient_default();
    o->blur = ambs_blur_default();
    o->composite = ambs_composite_default();
    o->quality = -1;
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        int with_value = takes_value(a);
        if (with_value && !v) return fail("%s needs a value (see --help)", a);
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            print_usage();
            return 1;
        } else if (!strcmp(a, "--quality")) {
            int q;
            for (q = 0; q < AMBS_QUALITY_COUNT && strcmp(v, ambs_quality_name((ambs_quality)q)); ++q) {}
            if (q == AMBS_QUALITY_COUNT) return fail("--quality %s: needs seed, low, medium, high or ultra", v);
            o->quality = q;
        } else if (!strcmp(a, "--samples")) {
            if (!parse_int(v, 1, AMBS_MAX_SAMPLES, &o->set) || !ambs_sample_set(o->set))
                return fail("--samples %s: needs 4, 8, 12, 16, 24, 32 or 64 (the project's sets)", v);
        } else if (!strcmp(a, "--blur-approx")) {
            o->box = !strcmp(v, "box");
            o->no_blur = !strcmp(v, "none");
            if (!o->box && !o->no_blur) return fail("--blur-approx %s: needs box or none", v);
        } else if (!strcmp(a, "--interleave")) {
            o->interleave = 1;
        } else if (!strcmp(a, "--half-res")) {
            o->half = 1;
        } else if (!strcmp(a, "--report")) {
            o->report = 1;
        } else if (!strcmp(a, "--spread")) {
            if (!parse_pair(v, &o->spread[0], &o->spread[1], 1))
                return fail("--spread %s: needs PX or PX,PY (pixels)", v);
            o->have_spread = 1;
        } else if (!strcmp(a, "--offset")) {
            if (!parse_pair(v, &o->offset[0], &o->offset[1], 0))
                return fail("--offset %s: needs DX,DY (pixels)", v);
            o->have_offset = 1;
        } else if (!strcmp(a, "--threshold")) {
            if (!parse_float(v, &o->ambient.threshold)) return fail("--threshold %s: needs a number in [0, 1)", v);
            o->text.threshold = v;
        } else if (!strcmp(a, "--cutoff")) {
            if (!parse_float(v, &o->ambient.cutoff)) return fail("--cutoff %s: needs a number in (threshold, 1]", v);
            o->text.cutoff = v;
        } else if (!strcmp(a, "--layer-spacing")) {
            if (!parse_int(v, 0, 255, &o->ambient.layer_spacing))
                return fail("--layer-spacing %s: needs an integer 0..255 (depth levels between layers; 0 = 4)", v);
            o->have_spacing = 1;
        } else if (!strcmp(a, "--layers")) {
            char buf[1024], *p = buf, *next;
            int n = 0, level;
            if (strlen(v) >= sizeof buf) return fail("--layers %s: needs at most 64 depth levels 0..255", v);
            strcpy(buf, v);
            for (;;) {
                next = strchr(p, ',');
                if (next) *next = 0;
                if (n == AMBS_MAX_LAYERS || !parse_int(p, 0, 255, &level))
                    return fail("--layers %s: needs 1 to 64 depth levels 0..255, comma-separated", v);
                o->layers[n++] = (unsigned char)level;
                if (!next) break;
                p = next + 1;
            }
            o->ambient.layers = o->blur.layers = o->layers; /* the blur's tolerance below its gaps */
            o->ambient.layer_count = o->blur.layer_count = n;
            o->have_spacing = 1;
        } else if (!strcmp(a, "--blur")) {
            if (!parse_float(v, &o->blur.sigma)) return fail("--blur %s: needs a number 0..21.3 (pixels)", v);
            o->text.blur = v;
        } else if (!strcmp(a, "--tolerance")) {
            if (!parse_float(v, &o->blur.depth_tolerance)) return fail("--tolerance %s: needs a number in [0, 1]", v);
            o->text.tolerance = v;
        } else if (!strcmp(a, "--strength")) {
            if (!parse_float(v, &o->composite.strength)) return fail("--strength %s: needs a number in (0, 1]", v);
            o->text.strength = v;
        } else if (!strcmp(a, "--tint")) {
            int c[3], k;
            char buf[64], *p = buf, *next;
            if (strlen(v) >= sizeof buf) return fail("--tint %s: needs R,G,B, each 0..255", v);
            strcpy(buf, v);
            for (k = 0; k < 3; ++k) {
                next = strchr(p, ',');
                if ((k < 2) != (next != NULL)) return fail("--tint %s: needs R,G,B, each 0..255", v);
                if (next) *next = 0;
                if (!parse_int(p, 0, 255, &c[k])) return fail("--tint %s: needs R,G,B, each 0..255", v);
                p = next + 1;
            }
            for (k = 0; k < 3; ++k) o->composite.tint[k] = (unsigned char)c[k];
        } else if (!strcmp(a, "--raw")) {
            o->raw_path = v;
        } else if (!strcmp(a, "--ambient")) {
            o->ambient_path = v;
        } else if (!strcmp(a, "--out")) {
            o->out_path = v;
        } else if (!strcmp(a, "--depth-aware")) {
            o->depth_aware = 1;
        } else if (!strcmp(a, "--no-depth-aware")) {
            o->depth_aware = 2;
        } else if (!strcmp(a, "--float")) {
            o->use_float = 1;
        } else if (!strcmp(a, "--seed-shader")) {
            o->seed_shader = 1;
        } else if (!strcmp(a, "--quiet")) {
            o->quiet = 1;
        } else if (a[0] == '-' && a[1]) {
            return fail("unknown option %s (see --help)", a);
        } else if (!o->depth_path) {
            o->depth_path = a;
        } else if (!o->colour_path) {
            o->colour_path = a;
        } else {
            return fail("too many input files: %s (one depth map and one colour image)", a);
        }
        if (with_value) ++i;
    }
    if (!o->depth_path) return fail("no depth map given (try --help)");
    if (o->ambient.layers) { /* a bad table is a bad command line, as a bad number is */
        if (o->ambient.layer_spacing != 0 && o->ambient.layer_spacing != AMBS_SEED_LAYER_SPACING)
            return fail("--layer-spacing %d with --layers: give one of them (a table's layers are the seed's 4 apart)",
                        o->ambient.layer_spacing);
        for (i = 1; i < o->ambient.layer_count; ++i)
            if (o->layers[i] <= o->layers[i - 1])
                return fail("--layers: %d after %d: the levels must increase, back to front", o->layers[i], o->layers[i - 1]);
    }
    return 0; /* the inputs, the parameters, then the outputs: run() checks them in that order */
}

/* A value as the user gave it, where a flag gave it (so that 1.0000001 is
   not shown as 1), else as the float in force in its fewest digits that
   read back as it (0.08, not 0.0799999982). */
static const char *shown(const char *given, float v, char *buf, size_t n)
{
    int digits;
    if (given) return given;
    for (digits = 1; digits < 9; ++digits) {
        snprintf(buf, n, "%.*g", digits, (double)v);
        if (strtof(buf, NULL) == v) return buf;
    }
    snprintf(buf, n, "%.9g", (double)v);
    return buf;
}

/* One line for a rejected parameter set: the value given and what is
   allowed, in the CLI's own terms. */
static void explain(ambs_result r, const options *o)
{
    const ambs_ambient_params *a = &o->ambient;
    char b1[64], b2[64];
    switch (r) {
    case AMBS_ERR_BAD_THRESHOLD: fail("--threshold %s: must be in [0, 1)", shown(o->text.threshold, a->threshold, b1, 64)); break;
    case AMBS_ERR_BAD_CUTOFF:
        if (o->text.threshold && !o->text.cutoff) /* the flag given is the one to name */
            fail("--threshold %s: must be below the cutoff (%s; --cutoff raises it)", o->text.threshold,
                 shown(NULL, a->cutoff, b1, 64));
        else
            fail("--cutoff %s: must be above the threshold (%s) and at most 1", shown(o->text.cutoff, a->cutoff, b1, 64),
                 shown(o->text.threshold, a->threshold, b2, 64));
        break;
    case AMBS_ERR_BAD_SPREAD: fail("--spread %g,%g: must be 0..%g pixels", a->spread_x, a->spread_y, AMBS_MAX_SHIFT); break;
    case AMBS_ERR_BAD_OFFSET: fail("--offset %g,%g: must be within +-%g pixels", a->offset_x, a->offset_y, AMBS_MAX_SHIFT); break;
    case AMBS_ERR_BAD_SIGMA:
        fail("--blur %s: must be 0..%.2f pixels (the kernel reaches 3 sigma, at most %d pixels)",
             shown(o->text.blur, o->blur.sigma, b1, 64), AMBS_MAX_BLUR_RADIUS / 3.0, AMBS_MAX_BLUR_RADIUS);
        break;
    case AMBS_ERR_BAD_TOLERANCE: fail("--tolerance %s: must be in [0, 1]", shown(o->text.tolerance, o->blur.depth_tolerance, b1, 64)); break;
    case AMBS_ERR_BAD_STRENGTH: fail("--strength %s: must be in (0, 1]", shown(o->text.strength, o->composite.strength, b1, 64)); break;
    case AMBS_ERR_BAD_LAYERS:
        if (a->layer_spacing != 0 && a->layer_spacing != AMBS_SEED_LAYER_SPACING)
            fail("--layer-spacing %d with --layers: give one of them (a table's layers are the seed's 4 apart)", a->layer_spacing);
        else
            fail("--layers: the levels must increase, back to front (each nearer than the last)");
        break;
    default: fail("%s", ambs_result_string(r)); break;
    }
}

/* The float path on the same 8-bit depth: d / 255, result rounded to 8 bits. */
static ambs_result ambient_via_float(const ambs_ambient_plan *plan, const img *depth,
                                     unsigned char *raw)
{
    size_t n = (size_t)depth->width * (size_t)depth->height, i;
    float *fd = (float *)malloc(n * sizeof(float)), *fa = (float *)malloc(n * sizeof(float));
    ambs_result r = AMBS_ERR_OUT_OF_MEMORY;
    if (fd && fa) {
        for (i = 0; i < n; ++i) fd[i] = (float)depth->pixels[i] / 255.0f;
        r = ambs_ambient_f32(plan, ambs_image_make(fd, depth->width, depth->height, 0),
            ambs_image_make(fa, depth->width, depth->height, 0));
        if (r == AMBS_OK)
            for (i = 0; i < n; ++i) raw[i] = (unsigned char)floor((double)fa[i] * 255.0 + 0.5);
    }
    free(fd);
    free(fa);
    return r;
}

/* Half resolution: downsample, the half-size ambient, upsample. */
static ambs_result ambient_half(const ambs_ambient_plan *plan, const img *depth, unsigned char *raw)
{
    int w = depth->width, h = depth->height, hw = AMBS_HALF_SIZE(w), hh = AMBS_HALF_SIZE(h);
    unsigned char *half = (unsigned char *)malloc((size_t)hw * (size_t)hh);
    unsigned char *half_ambient = (unsigned char *)malloc((size_t)hw * (size_t)hh);
    ambs_result r = AMBS_ERR_OUT_OF_MEMORY;
    if (half && half_ambient && (r = ambs_downsample_u8(ambs_image_make(depth->pixels, w, h, 0),
        ambs_image_make(half, AMBS_HALF_SIZE(w), AMBS_HALF_SIZE(h), 0))) == AMBS_OK &&
        (r = ambs_ambient_u8(plan, ambs_image_make(half, hw, hh, 0), ambs_image_make(half_ambient, hw, hh, 0))) == AMBS_OK)
        r = ambs_upsample_u8(ambs_image_make(half_ambient, AMBS_HALF_SIZE(w), AMBS_HALF_SIZE(h), 0),
            ambs_image_make(depth->pixels, w, h, 0), ambs_image_make(raw, w, h, 0));
    free(half);
    free(half_ambient);
    return r;
}

/* --report's measurement: the error of the raw and blurred maps against
   the converged reference (blurred by the Gaussian of the chosen sigma, the
   look every setting approximates: depth-aware where the run's blur is, as
   make bench measures each level). Computed before anything is written,
   so that a report that cannot be made leaves no output behind. */
typedef struct report_data { ambs_error e[2]; } report_data;

static int measure_report(const options *o, const img *depth, const unsigned char *raw, const unsigned char *blurred,
                          float sigma, report_data *rd)
{
    int w = depth->width, h = depth->height;
    size_t n = (size_t)w * (size_t)h;
    float *conv = (float *)malloc(n * sizeof(float)), *tmp = (float *)malloc(n * sizeof(float));
    float *conv_blurred = (float *)malloc(n * sizeof(float));
    ambs_blur_params bp = o->blur;
    ambs_blur_plan gauss;
    ambs_result r = AMBS_ERR_OUT_OF_MEMORY;
    bp.sigma = sigma;
    bp.shape = AMBS_BLUR_GAUSSIAN;
    if (conv && tmp && conv_blurred && (r = ambs_ambient_converged(&o->ambient,
        ambs_image_make(depth->pixels, w, h, 0), ambs_image_make(conv, w, h, 0))) == AMBS_OK &&
        (r = ambs_blur_plan_init(&gauss, &bp)) == AMBS_OK &&
        (r = ambs_blur_f32(&gauss, ambs_image_make(conv, w, h, 0), ambs_image_make(depth->pixels, w, h, 0),
            ambs_image_make(tmp, w, h, 0), ambs_image_make(conv_blurred, w, h, 0))) == AMBS_OK &&
        (r = ambs_measure_error(ambs_image_make(raw, w, h, 0), ambs_image_make(conv, w, h, 0), &rd->e[0])) == AMBS_OK)
        r = ambs_measure_error(ambs_image_make(blurred, w, h, 0), ambs_image_make(conv_blurred, w, h, 0),
            &rd->e[1]);
    free(conv);
    free(tmp);
    free(conv_blurred);
    if (r != AMBS_OK) (void)fail("--report: %s", ambs_result_string(r));
    return r == AMBS_OK;
}

static void print_report(const options *o, const img *depth, const report_data *rd, float reference_sigma,
                         double t_ambient, double t_blur, double t_composite)
{
    int k;
    printf("report: %dx%d, %d taps a pixel%s%s (%s); ambient %.2f ms, blur %.2f ms, composite %.2f ms\n",
           depth->width, depth->height, o->ambient.sample_count, o->ambient.interleave ? ", interleaved" : "",
           o->ambient.half_resolution ? ", half resolution" : "", ambs_cpu_path(), t_ambient, t_blur, t_composite);
    printf("report: error against the converged reference (blurred by the sigma %g Gaussian%s), in levels of 255:\n",
           (double)reference_sigma, o->blur.depth_aware ? ", depth-aware" : "");
    for (k = 0; k < 2; ++k)
        printf("report:   %-8s max %.1f, mean %.3f, PSNR %.1f dB, mean over the %ld shaded pixels %.3f\n",
               k ? "blurred" : "raw", rd->e[k].max_abs, rd->e[k].mean_abs, rd->e[k].psnr_db, rd->e[k].shaded_pixels,
               rd->e[k].shaded_mean_abs);
}

static double ms_since(clock_t t0) { return 1000.0 * (double)(clock() - t0) / CLOCKS_PER_SEC; }

/* ---- files ------------------------------------------------------------------ */

/* What names a file, for telling whether two paths are one file: its
   device and inode where it exists; else (POSIX) the resolved path of its
   directory joined with its own name; elsewhere the path as given. */
typedef struct file_id {
    int exists;
#ifdef CLI_POSIX
    dev_t dev;
    ino_t ino;
#endif
    char where[2 * PATH_MAX + 8]; /* a directory (PATH_MAX), "/", a name */
} file_id;

static void identify(const char *path, file_id *id)
{
#ifdef CLI_POSIX
    struct stat st;
    char dir[PATH_MAX], resolved[PATH_MAX];
    const char *slash = strrchr(path, '/'), *base = slash ? slash + 1 : path;
    memset(id, 0, sizeof *id);
    if (stat(path, &st) == 0) {
        id->exists = 1;
        id->dev = st.st_dev;
        id->ino = st.st_ino;
        return;
    }
    if (!slash) snprintf(dir, sizeof dir, ".");
    else if (slash == path) snprintf(dir, sizeof dir, "/");
    else snprintf(dir, sizeof dir, "%.*s", (int)(slash - path), path);
    snprintf(id->where, sizeof id->where, "%s/%s", realpath(dir, resolved) ? resolved : dir, base);
#else
    memset(id, 0, sizeof *id);
    snprintf(id->where, sizeof id->where, "%s", path);
#endif
}

static int same_file(const file_id *a, const file_id *b)
{
    if (a->exists != b->exists) return 0;
#ifdef CLI_POSIX
    if (a->exists) return a->dev == b->dev && a->ino == b->ino;
#endif
    return strcmp(a->where, b->where) == 0;
}

/* One output: where it goes, what it holds, and the new file it is written
   to first (temp[0] == 0 until that file exists). */
typedef struct output {
    const char *flag, *path;
    int colour; /* RGBA composite, else one-channel map */
    const unsigned char *pixels;
    char target[PATH_MAX];      /* the file replaced: path, or what its link names */
    char temp[PATH_MAX + 64];   /* its new file, beside it ("" until made) */
} output;

/* Says why an output cannot be written: `why`, or errno's reason. */
static int cannot_write_because(const output *out, const char *why)
{
    char line[PATH_MAX + 256];
    snprintf(line, sizeof line, "cannot write %s: %s", out->path, why ? why : errno ? strerror(errno) : "write failed");
    one_line(line);
    return 0;
}

static int cannot_write(const output *out) { return cannot_write_because(out, NULL); }

#ifdef CLI_POSIX
/* A signal that ends the run removes the new files it made first (their
   names are in outs), so that a killed run leaves nothing of its own. */
static output *signal_outs;
static int signal_count;

static void remove_temps_and_die(int sig)
{
    int i;
    for (i = 0; i < signal_count; ++i)
        if (signal_outs[i].temp[0]) unlink(signal_outs[i].temp); /* async-signal-safe */
    signal(sig, SIG_DFL);
    raise(sig);
}

static const int fatal_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGXFSZ, SIGPIPE};

static void watch_signals(output *outs, int n)
{
    struct sigaction sa;
    size_t i;
    signal_outs = outs;
    signal_count = n;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = remove_temps_and_die;
    sigemptyset(&sa.sa_mask);
    for (i = 0; i < sizeof fatal_signals / sizeof fatal_signals[0]; ++i) sigaction(fatal_signals[i], &sa, NULL);
}

/* Blocks (1) or lets through (0) those signals: the renames go as a group. */
static void hold_signals(int hold)
{
    sigset_t set;
    size_t i;
    sigemptyset(&set);
    for (i = 0; i < sizeof fatal_signals / sizeof fatal_signals[0]; ++i) sigaddset(&set, fatal_signals[i]);
    sigprocmask(hold ? SIG_BLOCK : SIG_UNBLOCK, &set, NULL);
}
#endif

/* Creates out's new file beside the file it replaces (a name no file has:
   created exclusively) and writes the image into it. The file replaced is
   out->path, or the file its symbolic link names (the link stays a link).
   It is checked first, as a program writing it in place would be refused:
   a directory, something not a regular file, a link to nothing, a file
   this user may not write, another user's file in a sticky directory (a
   rename over it fails). A replaced file keeps its mode and, where the
   user may give it, its owner and group. */
static int write_temp(output *out, int w, int h)
{
    FILE *f;
    int ok;
#ifdef CLI_POSIX
    struct stat st, dir_st;
    char dir[PATH_MAX];
    const char *slash;
    int k, fd = -1, exists;
    mode_t mode = 0666; /* less the umask, as any new file */
    errno = 0;
    snprintf(out->target, sizeof out->target, "%s", out->path);
    if (lstat(out->path, &st) == 0 && S_ISLNK(st.st_mode) && !realpath(out->path, out->target))
        return cannot_write_because(out, "a symbolic link to nothing");
    exists = stat(out->target, &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) return cannot_write_because(out, strerror(EISDIR));
    if (exists && !S_ISREG(st.st_mode)) return cannot_write_because(out, "not a regular file");
    if (exists && access(out->target, W_OK) != 0) return cannot_write(out);
    slash = strrchr(out->target, '/');
    if (!slash) snprintf(dir, sizeof dir, ".");
    else snprintf(dir, sizeof dir, "%.*s", slash == out->target ? 1 : (int)(slash - out->target), out->target);
    if (exists && stat(dir, &dir_st) == 0 && (dir_st.st_mode & S_ISVTX) && geteuid() != 0 && st.st_uid != geteuid() &&
        dir_st.st_uid != geteuid())
        return cannot_write_because(out, "another user's file in a sticky directory (only its owner may replace it)");
    if (exists) mode = st.st_mode & 07777; /* a replaced file keeps its mode */
    for (k = 0; k < 100 && fd < 0; ++k) {
        snprintf(out->temp, sizeof out->temp, "%s/.ambs-%ld-%d.tmp", dir, (long)getpid(), k);
        errno = 0;
        fd = open(out->temp, O_WRONLY | O_CREAT | O_EXCL, mode);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) {
        int why = errno;
        out->temp[0] = 0;
        errno = why;
        if (exists && (why == EACCES || why == EROFS))
            return cannot_write_because(out, "its directory is not writable (each output is written beside its "
                                             "name, then renamed into place)");
        return cannot_write(out);
    }
    if (exists) { /* open applied the umask; a new file is the user's own */
        fchmod(fd, mode);
        if (fchown(fd, st.st_uid, st.st_gid) != 0 && fchown(fd, (uid_t)-1, st.st_gid) != 0) {} /* best effort */
    }
    f = fdopen(fd, "wb");
    if (!f) {
        close(fd);
        unlink(out->temp);
        out->temp[0] = 0;
        return cannot_write(out);
    }
#else
    int k;
    snprintf(out->target, sizeof out->target, "%s", out->path);
    for (k = 0, f = NULL; k < 100 && !f; ++k) { /* a name no file has: "x" creates exclusively (C11) */
        snprintf(out->temp, sizeof out->temp, "%s.ambs-%d.tmp", out->path, k);
        errno = 0;
        f = fopen(out->temp, "wbx");
    }
    if (!f) {
        out->temp[0] = 0;
        return cannot_write(out);
    }
#endif
    errno = 0;
    ok = img_write_any(f, img_is_png_path(out->path), out->pixels, w, h, out->colour ? 4 : 1);
    ok = fclose(f) == 0 && ok;
    return ok ? 1 : cannot_write(out);
}

/* Every output or none: each written to its new file, then all renamed
   into place, with the signals that end a run held meanwhile (a killed run
   removes its new files first). On failure the new files go and the old
   ones stay as they were: write_temp has refused what a rename would fail
   on, short of the disk going away mid-run. */
static int write_outputs(output *outs, int n, int w, int h)
{
    int i, ok = 1;
#ifdef CLI_POSIX
    watch_signals(outs, n);
#endif
    for (i = 0; i < n && ok; ++i) ok = write_temp(&outs[i], w, h);
#ifdef CLI_POSIX
    hold_signals(1);
#endif
    for (i = 0; i < n && ok; ++i) {
#ifndef CLI_POSIX
        remove(outs[i].target); /* rename does not replace a file everywhere */
#endif
        errno = 0;
        if (rename(outs[i].temp, outs[i].target) == 0) outs[i].temp[0] = 0;
        else ok = cannot_write(&outs[i]);
    }
    for (i = 0; i < n; ++i)
        if (outs[i].temp[0]) remove(outs[i].temp); /* only files this run created */
#ifdef CLI_POSIX
    hold_signals(0);
#endif
    return ok;
}

/* Whether a path is too long for the buffers that name its file (file_id,
   output: PATH_MAX bytes, as the system's own limit), said once: cut short
   there it would name another file, which a run could then replace. */
static int too_long(const char *flag, const char *path)
{
    const size_t n = strlen(path);
    if (n < PATH_MAX) return 0;
    (void)fail("%s: a path of %lu characters: at most %d", flag, (unsigned long)n, PATH_MAX - 1);
    return 1;
}

/* An output's name: shorter than PATH_MAX, the file type it writes, a file
   (not "-"), and no other input's or output's file. */
static int check_outputs(const options *o, output *outs, int n)
{
    const char *inputs[2];
    file_id ids[5], in_ids[2];
    int i, j;
    inputs[0] = o->depth_path;
    inputs[1] = o->colour_path;
    for (i = 0; i < n; ++i) /* (the inputs are open already: the system took their paths) */
        if (too_long(outs[i].flag, outs[i].path)) return 2;
    for (i = 0; i < 2; ++i)
        if (inputs[i]) identify(inputs[i], &in_ids[i]);
    for (i = 0; i < n; ++i) {
        const char *path = outs[i].path, *flag = outs[i].flag;
        if (!strcmp(path, "-")) return fail("%s -: writing to standard output is not supported; give a file name", flag);
        if (!ends_with(path, ".png") && !ends_with(path, outs[i].colour ? ".ppm" : ".pgm"))
            return fail(outs[i].colour ? "%s %s: writes .png or .ppm files only" : "%s %s: writes .png or .pgm files only",
                        flag, path);
        identify(path, &ids[i]);
        for (j = 0; j < 2; ++j)
            if (inputs[j] && same_file(&ids[i], &in_ids[j]))
                return fail("%s %s: is an input file (%s); refusing to overwrite it", flag, path, inputs[j]);
        for (j = 0; j < i; ++j)
            if (same_file(&ids[i], &ids[j]))
                return fail("%s %s: names the same file as %s %s", flag, path, outs[j].flag, outs[j].path);
    }
    return 0;
}

/* An input file, or why not. */
static int load_input(const char *path, img *im)
{
    char err[256];
    memset(im, 0, sizeof *im);
    if (!strcmp(path, "-")) {
        (void)fail("-: reading standard input is not supported; give a file name");
        return 0;
    }
    if (img_load_pnm(path, im, err, sizeof err)) return 1;
    (void)fail("%s: %s", path, err);
    return 0;
}

/* The composite's parameters, by the library's own check on one pixel:
   refused before anything runs, whether or not --out is given. */
static int composite_params_ok(const options *o)
{
    static const unsigned char px[4] = {0, 0, 0, 255}, one = 255;
    unsigned char out[4];
    ambs_result r = ambs_composite(&o->composite, ambs_image_make(px, 1, 1, 0),
        ambs_image_make(&one, 1, 1, 0), ambs_image_make(out, 1, 1, 0));
    if (r != AMBS_OK) explain(r, o);
    return r == AMBS_OK;
}

/* Nothing shaded with the default spacing: the option that fits the map's
   own layers (from ambs_depth_layers), where they are not the seed's 4
   levels apart already (then the spacing is not why). */
static void hint_layers(const img *depth)
{
    unsigned char levels[256];
    int count, spacing, i;
    if (ambs_depth_layers(ambs_image_make(depth->pixels, depth->width, depth->height, 0), levels, &count,
        &spacing) != AMBS_OK ||
        count < 2)
        return;
    if (spacing && spacing != AMBS_SEED_LAYER_SPACING) {
        printf("ambshadow_cli: hint: nothing is shaded; this map's %d layers are %d levels apart: try --layer-spacing %d\n",
               count, spacing, spacing);
    } else if (!spacing && count <= AMBS_MAX_LAYERS) {
        printf("ambshadow_cli: hint: nothing is shaded; this map has %d layers, unevenly spaced: try --layers ", count);
        for (i = 0; i < count; ++i) printf("%s%d", i ? "," : "", levels[i]);
        printf("\n");
    }
}

static int run(const options *o_in)
{
    options o = *o_in;
    img depth, colour;
    unsigned char *raw = NULL, *tmp = NULL, *blurred = NULL, *rgba = NULL, *final_rgba = NULL;
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_result r = AMBS_OK;
    output outs[3];
    report_data rd;
    int status = 1, w, h, n_out = 0;
    size_t n, i, shaded = 0;
    double t_ambient, t_blur, t_composite = 0.0;
    float reference_sigma;
    clock_t t0;
    memset(&colour, 0, sizeof colour);
    /* 1. the inputs */
    if (!load_input(o.depth_path, &depth)) return 1;
    w = depth.width;
    h = depth.height;
    n = (size_t)w * (size_t)h;
    if (depth.channels != 1) {
        (void)fail("%s: the depth map must be a greyscale PGM (it has %d channels)",
                o.depth_path, depth.channels);
        goto done;
    }
    if (o.colour_path) {
        if (!load_input(o.colour_path, &colour)) goto done;
        if (colour.width != w || colour.height != h || colour.channels == 1) {
            (void)fail("%s: %dx%d with %d channel(s); needs RGB or RGBA of the depth map's %dx%d",
                    o.colour_path, colour.width, colour.height, colour.channels, w, h);
            goto done;
        }
    }
    /* 2. the parameters */
    if (o.seed_shader) {
        ambs_ambient_params seed = ambs_ambient_seed_shader(w, h);
        o.ambient.spread_x = seed.spread_x;
        o.ambient.spread_y = seed.spread_y;
        o.ambient.offset_x = seed.offset_x;
        o.ambient.offset_y = seed.offset_y;
    }
    if (o.have_spread) {
        o.ambient.spread_x = o.spread[0];
        o.ambient.spread_y = o.spread[1];
    }
    if (o.have_offset) {
        o.ambient.offset_x = o.offset[0];
        o.ambient.offset_y = o.offset[1];
    }
    if (o.quality >= 0) ambs_quality_apply((ambs_quality)o.quality, &o.ambient, &o.blur);
    if (o.interleave) o.ambient.interleave = 1;
    if (o.interleave && !o.set) o.set = 16;
    if (o.set) { /* interleaved by --interleave or by the level: each pixel a quarter of the set */
        o.ambient.samples = ambs_sample_set(o.set);
        o.ambient.sample_count = o.ambient.interleave ? o.set / 4 : o.set;
    }
    if (o.half) o.ambient.half_resolution = 1;
    if (o.box) o.blur.shape = AMBS_BLUR_BOX;
    if (o.depth_aware) o.blur.depth_aware = o.depth_aware == 1; /* over the level's choice */
    reference_sigma = o.blur.sigma; /* the look the report measures against */
    if (o.no_blur) o.blur.sigma = 0.0f;
    if (o.use_float && o.half) {
        fail("--float --half-res: the float path has no half resolution");
        status = 2;
        goto done;
    }
    if ((r = ambs_ambient_plan_init(&plan, &o.ambient)) != AMBS_OK ||
        (r = ambs_blur_plan_init(&blur, &o.blur)) != AMBS_OK) {
        explain(r, &o);
        goto done;
    }
    if (!composite_params_ok(&o)) goto done;
    if (o.report && (o.ambient.spread_x > 256.0f || o.ambient.spread_y > 256.0f)) {
        (void)fail("--report --spread %g,%g: the converged reference takes spreads up to 256 pixels",
                o.ambient.spread_x, o.ambient.spread_y);
        goto done;
    }
    /* 3. the outputs */
    if (!o.raw_path && !o.ambient_path && !o.out_path) {
        status = fail("nothing to write: give --raw, --ambient or --out");
        goto done;
    }
    if (o.out_path && !o.colour_path) {
        status = fail("--out %s: needs a colour image after the depth map", o.out_path);
        goto done;
    }
    raw = (unsigned char *)malloc(n);
    tmp = (unsigned char *)malloc(n);
    blurred = (unsigned char *)malloc(n);
    if (!raw || !tmp || !blurred) {
        (void)fail("out of memory for a %dx%d image", w, h);
        goto done;
    }
    memset(outs, 0, sizeof outs);
    if (o.raw_path) outs[n_out].flag = "--raw", outs[n_out].path = o.raw_path, outs[n_out++].pixels = raw;
    if (o.ambient_path) outs[n_out].flag = "--ambient", outs[n_out].path = o.ambient_path, outs[n_out++].pixels = blurred;
    if (o.out_path) outs[n_out].flag = "--out", outs[n_out].path = o.out_path, outs[n_out++].colour = 1;
    if (check_outputs(&o, outs, n_out)) {
        status = 2;
        goto done;
    }
    /* 4. the work, all of it before the first file */
    t0 = clock();
    r = o.use_float ? ambient_via_float(&plan, &depth, raw)
        : o.half    ? ambient_half(&plan, &depth, raw)
                    : ambs_ambient_u8(&plan, ambs_image_make(depth.pixels, w, h, 0),
                        ambs_image_make(raw, w, h, 0));
    t_ambient = ms_since(t0);
    t0 = clock();
    if (r == AMBS_OK) r = ambs_blur_u8(&blur, ambs_image_make(raw, w, h, 0),
        ambs_image_make(depth.pixels, w, h, 0), ambs_image_make(tmp, w, h, 0),
        ambs_image_make(blurred, w, h, 0));
    t_blur = ms_since(t0);
    if (r != AMBS_OK) {
        (void)fail("%s", ambs_result_string(r));
        goto done;
    }
    if (o.out_path) {
        rgba = (unsigned char *)malloc(n * 4);
        final_rgba = (unsigned char *)malloc(n * 4);
        if (!rgba || !final_rgba) {
            (void)fail("out of memory for a %dx%d image", w, h);
            goto done;
        }
        for (i = 0; i < n; ++i) {
            memcpy(rgba + 4 * i, colour.pixels + (size_t)colour.channels * i, 3);
            rgba[4 * i + 3] = colour.channels == 4 ? colour.pixels[4 * i + 3] : 255;
        }
        t0 = clock();
        if ((r = ambs_composite(&o.composite, ambs_image_make(rgba, w, h, 0),
            ambs_image_make(blurred, w, h, 0), ambs_image_make(final_rgba, w, h, 0))) != AMBS_OK) {
            explain(r, &o);
            goto done;
        }
        t_composite = ms_since(t0);
        outs[n_out - 1].pixels = final_rgba;
    }
    if (o.report && !measure_report(&o, &depth, raw, blurred, reference_sigma, &rd)) goto done;
    /* 5. the files, all or none */
    if (!write_outputs(outs, n_out, w, h)) goto done;
    for (i = 0; i < n; ++i) shaded += blurred[i] < 255;
    if (o.report) print_report(&o, &depth, &rd, reference_sigma, t_ambient, t_blur, t_composite);
    if (!o.quiet)
        printf("ambshadow_cli: %s %dx%d: ambient %.1f ms, blur %.1f ms, composite %.1f ms; "
               "%.1f%% of pixels shaded; wrote%s%s%s%s%s%s\n",
               o.depth_path, w, h, t_ambient, t_blur, t_composite, 100.0 * (double)shaded / (double)n,
               o.raw_path ? " " : "", o.raw_path ? o.raw_path : "", o.ambient_path ? " " : "",
               o.ambient_path ? o.ambient_path : "", o.out_path ? " " : "", o.out_path ? o.out_path : "");
    if (!shaded && !o.have_spacing && !o.quiet) hint_layers(&depth);
    status = 0;
done:
    free(depth.pixels);
    free(colour.pixels);
    free(raw);
    free(tmp);
    free(blurred);
    free(rgba);
    free(final_rgba);
    return status;
}

int main(int argc, char **argv)
{
    options o;
    int r = parse_args(argc, argv, &o);
    if (r == 1) return 0;
    if (r) return r;
    return run(&o);
}
