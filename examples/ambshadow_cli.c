/* ambshadow_cli - runs the ambshadow pipeline on image files.

   usage: ambshadow_cli [options] DEPTH.pgm [COLOUR.ppm|COLOUR.pam]
   Writes the raw ambient (--raw), the blurred ambient (--ambient) and the
   composite of the colour image (--out); PNG where the name ends in .png,
   else PGM/PPM. Every error is one line on stderr and a non-zero exit. */
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
#include "image_io.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char usage[] =
    "usage: ambshadow_cli [options] DEPTH.pgm [COLOUR.ppm|COLOUR.pam]\n"
    "  --samples N         Poisson samples, 1..16 (default 16)\n"
    "  --spread PX[,PY]    sample disc radius in pixels (default 5.6,4.2)\n"
    "  --offset DX,DY      drop offset in pixels, +y down (default 0.8,-1.8)\n"
    "  --threshold T       depth units 0..1 (default 0.01)\n"
    "  --cutoff C          depth units 0..1 (default 0.08)\n"
    "  --seed-shader       the seed shader's UV geometry for this image size\n"
    "                      (later --spread/--offset override it)\n"
    "  --float             run the float ambient path on the same depth\n"
    "  --blur SIGMA        Gaussian sigma in pixels, 0 = none (default 2)\n"
    "  --depth-aware       keep the blur from crossing depth edges\n"
    "  --tolerance T       depth-aware tolerance, depth units (default 0.01)\n"
    "  --strength S        composite strength 0..1 (default 1)\n"
    "  --tint R,G,B        shadow colour, 0..255 each (default 0,0,0)\n"
    "  --raw FILE          write the raw ambient map (PGM or .png)\n"
    "  --ambient FILE      write the blurred ambient map (PGM or .png)\n"
    "  --out FILE          write the composite (PPM or .png; needs COLOUR)\n"
    "  --help              this text\n";

static int fail(const char *a, const char *b)
{
    fprintf(stderr, "ambshadow_cli: %s%s\n", a, b ? b : "");
    return 2;
}

/* Parses a finite float that is the whole of s. */
static int parse_float(const char *s, float *out)
{
    char *end;
    double v;
    errno = 0;
    v = strtod(s, &end);
    if (end == s || *end || errno || !(v == v) || v > 1e30 || v < -1e30) return 0;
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

typedef struct options {
    const char *depth_path, *colour_path, *raw_path, *ambient_path, *out_path;
    int use_float, seed_shader, have_spread, have_offset;
    float spread[2], offset[2];
    ambs_ambient_params ambient;
    ambs_blur_params blur;
    ambs_composite_params composite;
} options;

/* Returns 0 to go on, 1 after --help, 2 on a bad flag (message printed). */
static int parse_args(int argc, char **argv, options *o)
{
    int i, n;
    memset(o, 0, sizeof *o);
    o->ambient = ambs_ambient_default();
    o->blur = ambs_blur_default();
    o->composite = ambs_composite_default();
    for (i = 1; i < argc; ++i) {
        const char *a = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        int takes_value = strcmp(a, "--samples") == 0 || strcmp(a, "--spread") == 0 ||
                          strcmp(a, "--offset") == 0 || strcmp(a, "--threshold") == 0 ||
                          strcmp(a, "--cutoff") == 0 || strcmp(a, "--blur") == 0 ||
                          strcmp(a, "--tolerance") == 0 || strcmp(a, "--strength") == 0 ||
                          strcmp(a, "--tint") == 0 || strcmp(a, "--raw") == 0 ||
                          strcmp(a, "--ambient") == 0 || strcmp(a, "--out") == 0;
        if (takes_value && !v) return fail("missing value after ", a);
        if (!strcmp(a, "--help")) {
            fputs(usage, stdout);
            return 1;
        } else if (!strcmp(a, "--samples")) {
            if (!parse_int(v, 1, AMBS_SEED_SAMPLE_COUNT, &o->ambient.sample_count))
                return fail("--samples needs an integer 1..16, got ", v);
        } else if (!strcmp(a, "--spread")) {
            if (!parse_pair(v, &o->spread[0], &o->spread[1], 1))
                return fail("--spread needs PX or PX,PY, got ", v);
            o->have_spread = 1;
        } else if (!strcmp(a, "--offset")) {
            if (!parse_pair(v, &o->offset[0], &o->offset[1], 0))
                return fail("--offset needs DX,DY, got ", v);
            o->have_offset = 1;
        } else if (!strcmp(a, "--threshold")) {
            if (!parse_float(v, &o->ambient.threshold)) return fail("--threshold needs a number, got ", v);
        } else if (!strcmp(a, "--cutoff")) {
            if (!parse_float(v, &o->ambient.cutoff)) return fail("--cutoff needs a number, got ", v);
        } else if (!strcmp(a, "--blur")) {
            if (!parse_float(v, &o->blur.sigma)) return fail("--blur needs a number, got ", v);
        } else if (!strcmp(a, "--tolerance")) {
            if (!parse_float(v, &o->blur.depth_tolerance)) return fail("--tolerance needs a number, got ", v);
        } else if (!strcmp(a, "--strength")) {
            if (!parse_float(v, &o->composite.strength)) return fail("--strength needs a number, got ", v);
        } else if (!strcmp(a, "--tint")) {
            int c[3], k;
            char buf[64], *p = buf, *next;
            if (strlen(v) >= sizeof buf) return fail("--tint needs R,G,B, got ", v);
            strcpy(buf, v);
            for (k = 0; k < 3; ++k) {
                next = strchr(p, ',');
                if ((k < 2) != (next != NULL)) return fail("--tint needs R,G,B, got ", v);
                if (next) *next = 0;
                if (!parse_int(p, 0, 255, &c[k])) return fail("--tint needs R,G,B in 0..255, got ", v);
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
            o->blur.depth_aware = 1;
        } else if (!strcmp(a, "--float")) {
            o->use_float = 1;
        } else if (!strcmp(a, "--seed-shader")) {
            o->seed_shader = 1;
        } else if (a[0] == '-' && a[1]) {
            return fail("unknown option ", a);
        } else if (!o->depth_path) {
            o->depth_path = a;
        } else if (!o->colour_path) {
            o->colour_path = a;
        } else {
            return fail("too many input files: ", a);
        }
        if (takes_value) ++i;
    }
    n = (o->raw_path != NULL) + (o->ambient_path != NULL) + (o->out_path != NULL);
    if (!o->depth_path) return fail("no depth map given (try --help)", NULL);
    if (!n) return fail("nothing to write: give --raw, --ambient or --out", NULL);
    if (o->out_path && !o->colour_path) return fail("--out needs a colour image", NULL);
    return 0;
}

/* The float path on the same 8-bit depth: d / 255, result rounded to 8 bits. */
static ambs_result ambient_via_float(const ambs_ambient_plan *plan, const img *depth,
                                     unsigned char *raw)
{
    size_t n = (size_t)depth->width * (size_t)depth->height, i;
    float *fd = (float *)malloc(n * sizeof(float)), *fa = (float *)malloc(n * sizeof(float));
    ambs_result r = AMBS_ERR_NULL_POINTER;
    if (fd && fa) {
        for (i = 0; i < n; ++i) fd[i] = (float)depth->pixels[i] / 255.0f;
        r = ambs_ambient_f32(plan, fd, depth->width, depth->height, 0, fa, 0);
        if (r == AMBS_OK)
            for (i = 0; i < n; ++i) raw[i] = (unsigned char)floor((double)fa[i] * 255.0 + 0.5);
    }
    free(fd);
    free(fa);
    return r;
}

static int run(const options *o_in)
{
    options o = *o_in;
    img depth, colour;
    unsigned char *raw = NULL, *tmp = NULL, *blurred = NULL, *rgba = NULL, *final_rgba = NULL;
    char err[256];
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_result r = AMBS_OK;
    int status = 1, w, h;
    size_t n, i;
    memset(&colour, 0, sizeof colour);
    if (!img_load_pnm(o.depth_path, &depth, err, sizeof err)) {
        fprintf(stderr, "ambshadow_cli: %s: %s\n", o.depth_path, err);
        return 1;
    }
    w = depth.width;
    h = depth.height;
    n = (size_t)w * (size_t)h;
    if (depth.channels != 1) {
        fprintf(stderr, "ambshadow_cli: %s: the depth map must be a greyscale PGM\n", o.depth_path);
        goto done;
    }
    if (o.colour_path) {
        if (!img_load_pnm(o.colour_path, &colour, err, sizeof err)) {
            fprintf(stderr, "ambshadow_cli: %s: %s\n", o.colour_path, err);
            goto done;
        }
        if (colour.width != w || colour.height != h || colour.channels == 1) {
            fprintf(stderr, "ambshadow_cli: %s: must be an RGB or RGBA image of the depth map's size\n",
                    o.colour_path);
            goto done;
        }
    }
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
    if ((r = ambs_ambient_plan_init(&plan, &o.ambient)) != AMBS_OK ||
        (r = ambs_blur_plan_init(&blur, &o.blur)) != AMBS_OK) {
        fprintf(stderr, "ambshadow_cli: bad parameters: %s\n", ambs_result_string(r));
        goto done;
    }
    raw = (unsigned char *)malloc(n);
    tmp = (unsigned char *)malloc(n);
    blurred = (unsigned char *)malloc(n);
    if (!raw || !tmp || !blurred) {
        fprintf(stderr, "ambshadow_cli: out of memory\n");
        goto done;
    }
    r = o.use_float ? ambient_via_float(&plan, &depth, raw)
                    : ambs_ambient_u8(&plan, depth.pixels, w, h, 0, raw, 0);
    if (r == AMBS_OK) r = ambs_blur_u8(&blur, raw, w, h, 0, depth.pixels, 0, tmp, 0, blurred, 0);
    if (r != AMBS_OK) {
        fprintf(stderr, "ambshadow_cli: %s\n", ambs_result_string(r));
        goto done;
    }
    if (o.out_path) {
        rgba = (unsigned char *)malloc(n * 4);
        final_rgba = (unsigned char *)malloc(n * 4);
        if (!rgba || !final_rgba) {
            fprintf(stderr, "ambshadow_cli: out of memory\n");
            goto done;
        }
        for (i = 0; i < n; ++i) {
            memcpy(rgba + 4 * i, colour.pixels + (size_t)colour.channels * i, 3);
            rgba[4 * i + 3] = colour.channels == 4 ? colour.pixels[4 * i + 3] : 255;
        }
        if ((r = ambs_composite(&o.composite, rgba, w, h, 0, blurred, 0, final_rgba, 0)) != AMBS_OK) {
            fprintf(stderr, "ambshadow_cli: bad parameters: %s\n", ambs_result_string(r));
            goto done;
        }
    }
    if ((o.raw_path && !img_write_any(o.raw_path, raw, w, h, 1)) ||
        (o.ambient_path && !img_write_any(o.ambient_path, blurred, w, h, 1)) ||
        (o.out_path && !img_write_any(o.out_path, final_rgba, w, h, 4))) {
        fprintf(stderr, "ambshadow_cli: cannot write an output file\n");
        goto done;
    }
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
