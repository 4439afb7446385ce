/* tests/cpu/helpers.c - part of test_cpu.c (one program: tests/test_cpu.c
   includes every part, then runs the tests in main): the helpers every part
   uses: hashes, maps, canaries. */

/* ---- helpers ------------------------------------------------------------- */

static unsigned hash2(unsigned x, unsigned y)
{
    unsigned h = x * 2654435761u ^ (y + 0x9E3779B9u) * 40503u;
    h ^= h >> 15;
    h *= 2246822519u;
    return h ^ (h >> 13);
}

/* A layered depth map: blocks of depths chosen so that neighbouring levels
   differ by amounts on both sides of threshold and cutoff. */
static void layered_depth(unsigned char *d, int w, int h, unsigned seed)
{
    static const unsigned char levels[] = {0, 60, 62, 63, 70, 80, 81, 83, 100, 120, 121, 140, 200, 255};
    int x, y;
    for (y = 0; y < h; ++y)
        for (x = 0; x < w; ++x)
            d[(size_t)y * (size_t)w + (size_t)x] =
                levels[hash2((unsigned)(x / 5) + seed, (unsigned)(y / 4)) % sizeof levels];
}

/* count samples at a fixed pixel offset: plans whose offsets are known
   exactly. Below 16, the plan's other taps (of 16) sit on the pixel itself
   (L = 0 never casts), so each of the count weighs one seed sample, 1/16. */
static ambs_ambient_plan one_offset_plan(int count, float dx, float dy)
{
    static const float zeros[2 * AMBS_MAX_SAMPLES];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    int i;
    p.sample_count = count;
    p.samples = zeros;
    p.spread_x = p.spread_y = 0.0f;
    p.offset_x = dx;
    p.offset_y = dy;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    for (i = count; i < 16; ++i) plan.dx[i] = plan.dy[i] = 0;
    if (count < 16) {
        plan.count = 16;
        plan.tap_weight = 1.0f;
    }
    return plan;
}

/* 16 taps for spread 1 and offset (1, 0): tap 0 one pixel right, the
   other 15 on the pixel itself, so the one casts as one seed sample. */
static const float one_right_of_16[32] = {0, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0,
                                          -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0, -1, 0};
static void one_right_params(ambs_ambient_params *p)
{
    p->sample_count = 16;
    p->samples = one_right_of_16;
    p->spread_x = p->spread_y = 1.0f;
    p->offset_x = 1.0f;
    p->offset_y = 0.0f;
}

/* Bytes enough for a fused call's scratch of band_rows + 2 radius rows
   of width w, for a static buffer: the three band maps and (under 64 KB)
   the ambient's state; each test still asks ambs_shade_scratch_size. */
#define SHADE_SCRATCH(rows, w) (3 * (rows) * (w) + 65536)

/* A fused call on packed images: the fields every test sets (the rest 0,
   the defaults). */
static ambs_shade_desc shade_desc(const unsigned char *depth, const unsigned char *colour, unsigned char *out, int w,
                                  int h, const ambs_ambient_plan *plan, const ambs_blur_plan *blur, void *scratch,
                                  size_t scratch_size)
{
    ambs_shade_desc d;
    memset(&d, 0, sizeof d);
    d.depth = depth;
    d.colour = colour;
    d.out = out;
    d.width = w;
    d.height = h;
    d.ambient = plan;
    d.blur = blur;
    d.scratch = scratch;
    d.scratch_size = scratch_size;
    return d;
}

/* Whether n bytes still hold the 0xAB a test filled them with. */
static int untouched(const unsigned char *p, size_t n)
{
    size_t i;
    for (i = 0; i < n; ++i)
        if (p[i] != 0xAB) return 0;
    return 1;
}
