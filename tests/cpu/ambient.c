/* tests/cpu/ambient.c - part of test_cpu.c (one program: tests/test_cpu.c
   includes every part, then runs the tests in main): the ambient pass:
   result strings, plans, 8-bit and float against hand cases, the seed shader
   transliterated, the fast path against the reference, scrolling, row
   ranges. */

/* ---- result strings ------------------------------------------------------- */

static void test_result_strings(void)
{
    int i, j;
    for (i = 0; i < AMBS_RESULT_COUNT; ++i) {
        const char *s = ambs_result_string((ambs_result)i);
        CHECK(s != NULL && s[0] != 0);
        for (j = 0; j < i; ++j) CHECK(strcmp(s, ambs_result_string((ambs_result)j)) != 0);
    }
    CHECK(strstr(ambs_result_string(AMBS_RESULT_COUNT), "unknown") != NULL);
}

/* ---- plan ------------------------------------------------------------------ */

static void test_offset_rounding_half_up(void)
{
    static const float off[][2] = {{0.5f, 1}, {-0.5f, 0}, {1.49f, 1}, {-1.5f, -1}, {-1.51f, -2}, {2.5f, 3}};
    size_t i;
    for (i = 0; i < sizeof off / sizeof off[0]; ++i) {
        ambs_ambient_plan plan = one_offset_plan(1, off[i][0], -off[i][0]);
        CHECK_EQ_INT(plan.dx[0], (int)off[i][1]);
        /* -v rounds half up too: -0.5 -> 0, 0.5 -> 1, ... */
        CHECK_EQ_INT(plan.dy[0], (int)floor(-(double)off[i][0] + 0.5));
    }
    {
        static const float s[2] = {1.0f, -1.0f};
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan;
        p.sample_count = 1;
        p.samples = s;
        p.spread_x = 2.25f;
        p.spread_y = 3.75f;
        p.offset_x = p.offset_y = 0.0f;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(plan.dx[0], 2);  /* floor(2.25 + 0.5) */
        CHECK_EQ_INT(plan.dy[0], -4); /* floor(-3.75 + 0.5) = floor(-3.25) */
    }
}

/* level_min/level_max against a brute-force scan of every level difference
   with the model's comparison threshold*255 < L < cutoff*255 in double. */
static void test_level_bounds_brute_force(void)
{
    int k, d;
    for (k = 0; k < 255; ++k)
        for (d = -1; d <= 1; ++d) {
            float t = (float)k / 255.0f, c;
            ambs_ambient_params p = ambs_ambient_default();
            ambs_ambient_plan plan;
            int L;
            if (d < 0) t = nextafterf(t, 0.0f);
            if (d > 0) t = nextafterf(t, 1.0f);
            c = t + 0.08f > 1.0f ? 1.0f : t + 0.08f;
            if (t < 0.0f || t >= 1.0f || c <= t) continue;
            p.threshold = t;
            p.cutoff = c;
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
            for (L = -255; L <= 255; ++L)
                CHECK_EQ_INT((double)t * 255.0 < L && L < (double)c * 255.0,
                             plan.level_min <= L && L <= plan.level_max);
        }
    {
        ambs_ambient_plan plan;
        ambs_ambient_params p = ambs_ambient_default();
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(plan.level_min, 3);     /* 0.01 * 255 = 2.55   */
        CHECK_EQ_INT(plan.level_max, 20);    /* 0.08 * 255 = 20.4   */
        CHECK_EQ_INT(plan.cutoff_q, 5222);   /* 20.4 * 256 = 5222.4 */
        p.threshold = 0.2f;                  /* 0.2f * 255 = 51.0000008 */
        p.cutoff = 0.3f;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(plan.level_min, 52);
    }
}

/* ---- ambient, 8-bit ----------------------------------------------------------- */

static void test_ambient_u8_hand(void)
{
    /* One sample one pixel to the right; threshold 0.01 (L >= 3 casts),
       cutoff 0.08 (L <= 20 casts, each casting 20.4 - L levels). */
    static const unsigned char depth[10] = {100, 103, 100, 102, 100, 120, 100, 121, 110, 100};
    /* x=0 sees L=3: 255 - 17.4 = 237.6 -> 238.  x=1 sees L=-3: 255.
       x=2 sees L=2 (not above 2.55): 255.  x=4 sees L=20: 255 - 0.4 -> 255.
       x=6 sees L=21 (not below 20.4): 255.  x=7 sees L=-11: 255.
       x=8 sees L=-10: 255.  x=9 clamps to itself: 255.
       x=3 sees L=-2, x=5 sees L=-20: 255. */
    static const unsigned char want[10] = {238, 255, 255, 255, 255, 255, 255, 255, 255, 255};
    /* With L = 10 (x=6 of the second row): 255 - 10.4 = 244.6 -> 245. */
    static const unsigned char depth2[3] = {100, 110, 110};
    unsigned char out[10];
    ambs_ambient_plan plan = one_offset_plan(1, 1.0f, 0.0f);
    int x;
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, 10, 1, 0), ambs_image_make(out, 10, 1, 0)), AMBS_OK);
    for (x = 0; x < 10; ++x) CHECK_EQ_INT(out[x], want[x]);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth2, 3, 1, 0), ambs_image_make(out, 3, 1, 0)), AMBS_OK);
    CHECK_EQ_INT(out[0], 245);
    CHECK_EQ_INT(out[1], 255);
}

static void test_ambient_u8_clamps_at_zero(void)
{
    static const unsigned char depth[2] = {0, 3};
    unsigned char out[2];
    ambs_ambient_plan plan;
    /* 16 maximal casters: 16 * 17.4 = 278.4 > 255 -> 0; 14: 255 - 243.6 -> 11 */
    plan = one_offset_plan(16, 1.0f, 0.0f);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, 2, 1, 0), ambs_image_make(out, 2, 1, 0)), AMBS_OK);
    CHECK_EQ_INT(out[0], 0);
    plan = one_offset_plan(14, 1.0f, 0.0f);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, 2, 1, 0), ambs_image_make(out, 2, 1, 0)), AMBS_OK);
    CHECK_EQ_INT(out[0], 11);
    plan = one_offset_plan(AMBS_MAX_SAMPLES, 1.0f, 0.0f);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, 2, 1, 0), ambs_image_make(out, 2, 1, 0)), AMBS_OK);
    CHECK_EQ_INT(out[0], 0);
}

static void test_ambient_u8_edge_clamp(void)
{
    /* Offset (-5, +5) reads past the bottom-left corner: clamped to (0, 2). */
    unsigned char depth[9], out[9];
    ambs_ambient_plan plan = one_offset_plan(1, -5.0f, 5.0f);
    int i;
    memset(depth, 100, sizeof depth);
    depth[2 * 3 + 0] = 110;
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, 3, 3, 0), ambs_image_make(out, 3, 3, 0)), AMBS_OK);
    for (i = 0; i < 9; ++i) CHECK_EQ_INT(out[i], i == 6 ? 255 : 245);
}

static void test_ambient_u8_stride(void)
{
    /* The same 3x3 case in padded rows: padding is never read or written. */
    unsigned char depth[3 * 7], out[3 * 5];
    ambs_ambient_plan plan = one_offset_plan(1, -5.0f, 5.0f);
    int x, y;
    memset(depth, 250, sizeof depth);
    memset(out, 7, sizeof out);
    for (y = 0; y < 3; ++y)
        for (x = 0; x < 3; ++x) depth[y * 7 + x] = (x == 0 && y == 2) ? 110 : 100;
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, 3, 3, 7), ambs_image_make(out, 3, 3, 5)), AMBS_OK);
    for (y = 0; y < 3; ++y)
        for (x = 0; x < 5; ++x)
            CHECK_EQ_INT(out[y * 5 + x], x >= 3 ? 7 : (x == 0 && y == 2) ? 255 : 245);
}

/* ---- ambient, float ------------------------------------------------------------ */

static void test_ambient_f32_hand(void)
{
    float depth[4] = {100 / 255.0f, 110 / 255.0f, 110 / 255.0f, 110 / 255.0f}, out[4];
    ambs_ambient_plan plan = one_offset_plan(1, 1.0f, 0.0f);
    double want = 1.0 - (0.08 - (double)(110 / 255.0f - 100 / 255.0f));
    CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(depth, 4, 1, 0), ambs_image_make(out, 4, 1, 0)), AMBS_OK);
    CHECK(fabs(out[0] - want) < 1e-6);
    CHECK(out[1] == 1.0f && out[2] == 1.0f && out[3] == 1.0f);
    plan = one_offset_plan(16, 1.0f, 0.0f);
    depth[1] = depth[0] + 0.011f;
    CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(depth, 4, 1, 0), ambs_image_make(out, 4, 1, 0)), AMBS_OK);
    CHECK(out[0] == 0.0f); /* 16 * 0.069 > 1: clamped */
}

static void test_ambient_f32_non_finite(void)
{
    float depth[6], out[6];
    ambs_ambient_plan plan = one_offset_plan(1, 1.0f, 0.0f);
    int i;
    depth[0] = 0.5f;
    depth[1] = NAN;       /* NaN caster: no shadow on x=0 */
    depth[2] = INFINITY;  /* NaN base at x=1, inf caster for it */
    depth[3] = -INFINITY;
    depth[4] = 1e-40f;    /* denormal */
    depth[5] = 2.0f;      /* outside [0, 1]: plain arithmetic */
    CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(depth, 6, 1, 0), ambs_image_make(out, 6, 1, 0)), AMBS_OK);
    for (i = 0; i < 6; ++i) CHECK(out[i] == out[i] && out[i] >= 0.0f && out[i] <= 1.0f);
    CHECK(out[0] == 1.0f && out[1] == 1.0f && out[2] == 1.0f && out[3] == 1.0f);
}

/* ---- the seed shader, transliterated --------------------------------------- */

/* The seed's GLSL, per pixel, in single precision, as a GL full-screen pass
   runs it: gl_TexCoord at the pixel centre, GL rows from the bottom, nearest
   sampling with clamp to edge, the seed's own sample table (+y up). */
static float seed_glsl_pixel(const float *depth, int w, int h, int x, int y_screen)
{
    static const float samples[16][2] = {
        {0.007937789f, 0.73124397f}, {-0.10177308f, -0.6509396f}, {-0.9906806f, -0.63400936f},
        {-0.5583586f, -0.3614012f},  {0.7163085f, 0.22836149f},   {-0.65210974f, 0.37117887f},
        {-0.12714535f, 0.112056136f}, {0.48898065f, -0.66669613f}, {-0.9744036f, 0.9155904f},
        {0.9274436f, -0.9896486f},   {0.9782181f, 0.90990245f},   {0.96427417f, -0.25506377f},
        {-0.5021933f, -0.9712455f},  {0.3091557f, -0.17652994f},  {0.4665941f, 0.96454906f},
        {-0.461774f, 0.9360856f}};
    const float spread = 0.007f, offset_u = 0.001f, offset_v = 0.003f;
    const float cutoff = 0.08f, threshold = 0.01f;
    int gl_row = h - 1 - y_screen, i;
    float u = ((float)x + 0.5f) / (float)w, v = ((float)gl_row + 0.5f) / (float)h;
    float base = depth[(size_t)y_screen * (size_t)w + (size_t)x], ambient = 1.0f;
    for (i = 0; i < 16; ++i) {
        float su = (u + offset_u) + samples[i][0] * spread;
        float sv = (v + offset_v) + samples[i][1] * spread;
        int tx = (int)floorf(su * (float)w), ty = (int)floorf(sv * (float)h);
        float diff;
        tx = tx < 0 ? 0 : tx > w - 1 ? w - 1 : tx;
        ty = ty < 0 ? 0 : ty > h - 1 ? h - 1 : ty;
        diff = depth[(size_t)(h - 1 - ty) * (size_t)w + (size_t)tx] - base;
        if (diff < cutoff && diff > threshold) {
            diff = diff < 0.0f ? 0.0f : diff > cutoff ? cutoff : diff;
            ambient -= cutoff - diff;
        }
    }
    return ambient < 0.0f ? 0.0f : ambient > 1.0f ? 1.0f : ambient;
}

static void test_seed_shader_preset(void)
{
    static const int sizes[][2] = {{800, 600}, {640, 480}, {320, 200}, {97, 61}, {1, 1}, {3, 500}, {1280, 720}};
    size_t k;
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k) {
        int w = sizes[k][0], h = sizes[k][1], x, y;
        size_t n = (size_t)w * (size_t)h, i, f32_mismatch = 0, u8_off = 0;
        unsigned char *d8 = (unsigned char *)malloc(n), *a8 = (unsigned char *)malloc(n);
        float *df = (float *)malloc(n * sizeof(float)), *af = (float *)malloc(n * sizeof(float));
        ambs_ambient_params p = ambs_ambient_seed_shader(w, h);
        ambs_ambient_plan plan;
        CHECK(d8 && a8 && df && af);
        if (!d8 || !a8 || !df || !af) return;
        layered_depth(d8, w, h, (unsigned)k);
        for (i = 0; i < n; ++i) df[i] = (float)d8[i] / 255.0f;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(df, w, h, 0), ambs_image_make(af, w, h, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(d8, w, h, 0), ambs_image_make(a8, w, h, 0)), AMBS_OK);
        for (y = 0; y < h; ++y)
            for (x = 0; x < w; ++x) {
                size_t at = (size_t)y * (size_t)w + (size_t)x;
                float want = seed_glsl_pixel(df, w, h, x, y);
                int want8 = (int)floor((double)want * 255.0 + 0.5);
                f32_mismatch += af[at] != want;
                /* 8-bit: the same model in 1/256-level fixed point. */
                u8_off += abs(a8[at] - want8) > 1;
            }
        if (f32_mismatch || u8_off)
            fprintf(stderr, "  seed preset %dx%d: %zu float pixels differ, %zu 8-bit pixels off by >1\n",
                    w, h, f32_mismatch, u8_off);
        CHECK_EQ_INT(f32_mismatch, 0);
        CHECK_EQ_INT(u8_off, 0);
        free(d8);
        free(a8);
        free(df);
        free(af);
    }
}

/* ---- the fast path against the reference --------------------------------------- */

/* ambs_ambient_u8 (interior loops, SSE2 where built in) must give the
   reference's bytes for every size, stride, split, sample set and range,
   at the borders, in the interior and where no interior exists. */
static void test_fast_matches_reference(void)
{
    static const int sizes[][2] = {{1, 1}, {15, 3}, {16, 16}, {17, 9}, {33, 40}, {100, 7}, {257, 63}};
    static unsigned char d[300 * 70], fast[300 * 70], ref[300 * 70];
    float samples[2 * AMBS_MAX_SAMPLES];
    size_t k;
    int trial, bad = 0, i;
    for (trial = 0; trial < 40; ++trial)
        for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k) {
            int w = sizes[k][0], h = sizes[k][1], stride = w + (trial % 3) * 5, y;
            unsigned r = hash2((unsigned)trial, (unsigned)k);
            ambs_ambient_params p = ambs_ambient_default();
            ambs_ambient_plan plan;
            for (i = 0; i < 2 * AMBS_MAX_SAMPLES; ++i)
                samples[i] = (float)((int)(hash2((unsigned)i, r) % 2001) - 1000) / 1000.0f;
            if (trial % 4) { /* custom sets of 1..64 samples, spreads up to 40 px */
                p.samples = samples;
                p.sample_count = 1 + (int)(r % AMBS_MAX_SAMPLES);
                p.spread_x = (float)(r % 400) / 10.0f;
                p.spread_y = (float)((r >> 9) % 400) / 10.0f;
                p.offset_x = (float)((int)((r >> 3) % 21) - 10);
                p.offset_y = (float)((int)((r >> 5) % 21) - 10);
            }
            p.threshold = (float)(r % 50) / 1000.0f;
            p.cutoff = p.threshold + 0.001f + (float)((r >> 7) % 300) / 1000.0f;
            if (p.cutoff > 1.0f || trial % 5 == 0) p.cutoff = 1.0f; /* cutoff_q 65280: 16 bits unsigned */
            if (trial % 3 == 1) p.layer_spacing = (int)((r >> 11) % 256); /* 0 = 4 */
            if (trial % 4 && trial % 7 < 3) { /* interleaved: 4 subsets of 1..16 taps */
                p.interleave = 1;
                p.sample_count = 1 + (int)(r % (AMBS_MAX_SAMPLES / 4));
            }
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
            plan.pattern_x = (int)(r % 7) - 3;
            plan.pattern_y = (int)((r >> 4) % 5) - 2;
            for (y = 0; y < h; ++y)
                for (i = 0; i < stride; ++i)
                    d[y * stride + i] = (unsigned char)(trial % 2 ? hash2((unsigned)i, (unsigned)y + r) % 256
                                                                  : 100 + hash2((unsigned)i / 3, (unsigned)y / 2 + r) % 25);
            memset(fast, 1, sizeof fast);
            memset(ref, 1, sizeof ref);
            CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, ambs_image_make(d, w, h, stride),
                ambs_image_make(fast, w, h, stride), 0, h / 3), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, ambs_image_make(d, w, h, stride),
                ambs_image_make(fast, w, h, stride), h / 3, h), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, ambs_image_make(d, w, h, stride),
                ambs_image_make(ref, w, h, stride), 0, h), AMBS_OK);
            bad += memcmp(fast, ref, (size_t)(stride * h)) != 0;
        }
    CHECK_EQ_INT(bad, 0);
}

/* Maps of one depth with a few casters and holes in it (rectangles and
   bars of other depths, as a 2D scene's layers are): a block whose taps'
   whole reach holds one depth is known to cast nothing from a run of
   uniform rows the fast path keeps block by block; every caster that
   enters a block's reach from below, above or the sides, at every row
   split, must still shade it as the reference does. */
static void test_fast_matches_reference_uniform(void)
{
    enum { MW = 300, MH = 90 };
    static unsigned char d[MW * MH], fast[MW * MH], ref[MW * MH];
    int trial, bad = 0;
    for (trial = 0; trial < 60; ++trial) {
        unsigned r = hash2((unsigned)trial, 77u);
        int w = 64 + (int)(r % 237), h = 20 + (int)((r >> 8) % 71), i, x, y, cut = (int)((r >> 3) % (unsigned)h);
        const int ground = 20 + (int)((r >> 5) % 60);
        ambs_ambient_params p = trial % 3 ? ambs_ambient_seed_shader(w * 4, h * 4) : ambs_ambient_default();
        ambs_ambient_plan plan;
        if (trial % 5 == 4) p.interleave = 1, p.sample_count = 4;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        memset(d, ground, sizeof d);
        for (i = 0; i < 1 + trial % 6; ++i) { /* rectangles: nearer (casting), farther, far nearer */
            unsigned q = hash2((unsigned)i, r);
            int x0 = (int)(q % (unsigned)w), y0 = (int)((q >> 9) % (unsigned)h);
            int rw = 1 + (int)((q >> 4) % 40), rh = 1 + (int)((q >> 13) % 12);
            int v = ground + (i % 3 == 0 ? plan.level_min + (int)(q % 8) : i % 3 == 1 ? -15 : 90);
            if (i % 4 == 3) rw = w, x0 = 0; /* a bar across the map */
            if (i % 4 == 2) { /* a casting column at (or beside) the first or last column of a block's reach */
                int j, dx_min = 0, dx_max = 0;
                for (j = 0; j < plan.count * (plan.interleave ? 4 : 1); ++j) {
                    dx_min = plan.dx[j] < dx_min ? plan.dx[j] : dx_min;
                    dx_max = plan.dx[j] > dx_max ? plan.dx[j] : dx_max;
                }
                rw = 1, rh = h, y0 = 0, v = ground + plan.level_min;
                x0 = 64 * (int)(q % 3) + ((q >> 2) % 2 ? 63 + dx_max - dx_min : 0) + (int)((q >> 3) % 3) - 1;
            }
            for (y = y0; y < y0 + rh && y < h; ++y)
                for (x = x0 < 0 ? 0 : x0; x < x0 + rw && x < w; ++x) d[y * w + x] = (unsigned char)v;
        }
        memset(fast, 1, sizeof fast);
        memset(ref, 1, sizeof ref);
        CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, ambs_image_make(d, w, h, 0), ambs_image_make(fast, w, h, 0), 0, cut),
                     AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, ambs_image_make(d, w, h, 0), ambs_image_make(fast, w, h, 0), cut, h),
                     AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8_reference(&plan, ambs_image_make(d, w, h, 0), ambs_image_make(ref, w, h, 0)),
                     AMBS_OK);
        bad += memcmp(fast, ref, (size_t)(w * h)) != 0;
    }
    CHECK_EQ_INT(bad, 0);
}

/* The ambient's whole-row shortcut: where every block's run of one depth
   covered the row before and the new bottom row of the taps' reach
   repeats the last, the interior is set whole. One pixel that differs
   (a caster, level_min levels nearer) in a map of one depth, in every
   column of the interior and its edges and at rows near the map's middle
   and bottom (where the clamped bottom row repeats), so that exactly one
   new bottom row differs from the one before; rows in two calls. */
static void test_ambient_repeated_rows(void)
{
    enum { W = 200, H = 40 };
    static unsigned char d[W * H], fast[W * H], ref[W * H];
    static const int widths[] = {70, 200}, rows[] = {0, 19, 33, 39};
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    size_t wi, ri;
    int x, bad = 0, cases = 0;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    for (wi = 0; wi < sizeof widths / sizeof widths[0]; ++wi)
        for (ri = 0; ri < sizeof rows / sizeof rows[0]; ++ri)
            for (x = 0; x < widths[wi]; ++x) {
                const int w = widths[wi];
                memset(d, 60, sizeof d);
                d[rows[ri] * w + x] = (unsigned char)(60 + plan.level_min);
                memset(fast, 1, sizeof fast);
                CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, ambs_image_make(d, w, H, 0), ambs_image_make(fast, w, H, 0),
                                                  0, H / 3), AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, ambs_image_make(d, w, H, 0), ambs_image_make(fast, w, H, 0),
                                                  H / 3, H), AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_u8_reference(&plan, ambs_image_make(d, w, H, 0),
                                                       ambs_image_make(ref, w, H, 0)), AMBS_OK);
                bad += memcmp(fast, ref, (size_t)(w * H)) != 0;
                ++cases;
            }
    CHECK_EQ_INT(bad, 0);
    CHECK(cases == 4 * 270);
}

/* The float fast path (vector kernels, unclamped interior) against the
   float reference, bit for bit: random and hostile depths (NaN, +-Inf,
   denormals, values outside [0, 1], steps at threshold), custom sets,
   spreads beyond the image, interleaved at several origins, spacings,
   strides, row splits. */
static void test_ambient_f32_fast_matches_reference(void)
{
    static const int sizes[][2] = {{1, 1}, {1, 30}, {30, 1}, {7, 5}, {16, 16}, {33, 9}, {100, 7}, {257, 31}};
    static float d[300 * 40], fast[300 * 40], ref[300 * 40];
    float samples[2 * AMBS_MAX_SAMPLES];
    const float specials[] = {NAN, INFINITY, -INFINITY, 1e-40f, -1e-40f, 2.0f, -3.0f, 0.0f, 1.0f};
    size_t k;
    int trial, bad = 0, i;
    for (trial = 0; trial < 24; ++trial)
        for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k) {
            int w = sizes[k][0], h = sizes[k][1], stride = w + (trial % 3) * 3, x, y, split;
            unsigned r = hash2((unsigned)trial + 77u, (unsigned)k);
            ambs_ambient_params p = ambs_ambient_default();
            ambs_ambient_plan plan;
            for (i = 0; i < 2 * AMBS_MAX_SAMPLES; ++i)
                samples[i] = (float)((int)(hash2((unsigned)i, r) % 2001) - 1000) / 1000.0f;
            if (trial % 4) {
                p.samples = samples;
                p.sample_count = 1 + (int)(r % AMBS_MAX_SAMPLES);
                p.spread_x = (float)(r % 400) / 10.0f;
                p.spread_y = (float)((r >> 9) % 400) / 10.0f;
            }
            if (trial % 5 == 4) { p.spread_x = 300.0f; p.spread_y = 90.0f; } /* beyond the image */
            if (trial % 3 == 1) p.layer_spacing = 1 + (int)((r >> 11) % 255);
            if (trial % 4 && trial % 7 < 3) {
                p.interleave = 1;
                p.sample_count = 1 + (int)(r % (AMBS_MAX_SAMPLES / 4));
            }
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
            plan.pattern_x = (int)(r % 7) - 3;
            plan.pattern_y = (int)((r >> 4) % 5) - 2;
            for (y = 0; y < h; ++y)
                for (x = 0; x < stride; ++x) {
                    unsigned q = hash2((unsigned)x, (unsigned)y * 31u + r);
                    d[y * stride + x] = q % 17 == 0 ? specials[(q >> 8) % (sizeof specials / sizeof specials[0])]
                                      : trial % 2 ? (float)(q % 1000) / 999.0f
                                                  : 0.4f + (float)((x / 3 + y / 2) % 4) * 0.0101f; /* steps near threshold */
                }
            CHECK_EQ_INT(ambs_ambient_f32_reference_rows(&plan, ambs_image_make(d, w, h, stride * 4),
                ambs_image_make(ref, w, h, stride * 4), 0, h), AMBS_OK);
            for (split = 0; split <= h; split += h > 4 ? h / 2 : 1) {
                memset(fast, 0, sizeof fast);
                CHECK_EQ_INT(ambs_ambient_f32_rows(&plan, ambs_image_make(d, w, h, stride * 4),
                    ambs_image_make(fast, w, h, stride * 4), 0, split), AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_f32_rows(&plan, ambs_image_make(d, w, h, stride * 4),
                    ambs_image_make(fast, w, h, stride * 4), split, h), AMBS_OK);
                for (y = 0; y < h; ++y) bad += memcmp(fast + y * stride, ref + y * stride, (size_t)w * sizeof(float)) != 0;
            }
        }
    CHECK_EQ_INT(bad, 0);
}

/* ---- translation equivariance -------------------------------------------------- */

static void test_scroll_shifts_ambient(void)
{
    enum { W = 120, H = 90, SX = 7, SY = -3 };
    static unsigned char a[W * H], b[W * H], ra[W * H], rb[W * H];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    int x, y, margin = 12, bad = 0;
    layered_depth(a, W, H, 99);
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) {
            int sx = x - SX, sy = y - SY;
            sx = sx < 0 ? 0 : sx >= W ? W - 1 : sx;
            sy = sy < 0 ? 0 : sy >= H ? H - 1 : sy;
            b[y * W + x] = a[sy * W + sx];
        }
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(a, W, H, 0), ambs_image_make(ra, W, H, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(b, W, H, 0), ambs_image_make(rb, W, H, 0)), AMBS_OK);
    for (y = margin; y < H - margin; ++y)
        for (x = margin; x < W - margin; ++x) bad += rb[y * W + x] != ra[(y - SY) * W + (x - SX)];
    CHECK_EQ_INT(bad, 0);
}

/* ---- row ranges ------------------------------------------------------------------ */

static void test_row_splits_match_whole(void)
{
    enum { W = 37, H = 23 };
    static unsigned char depth[W * H], whole[W * H], split[W * H], t1[W * H], t2[W * H],
        bw[W * H], bs[W * H];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan blur;
    static const int cuts[] = {0, 1, 2, 9, 10, 22, 23};
    int k, aware;
    layered_depth(depth, W, H, 5);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(whole, W, H, 0)), AMBS_OK);
    for (k = 0; k + 1 < (int)(sizeof cuts / sizeof cuts[0]); ++k)
        CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, ambs_image_make(depth, W, H, 0),
            ambs_image_make(split, W, H, 0), cuts[k], cuts[k + 1]),
                     AMBS_OK);
    CHECK(memcmp(whole, split, sizeof whole) == 0);
    for (aware = 0; aware < 2; ++aware) {
        bp.depth_aware = aware;
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(whole, W, H, 0), ambs_image_make(depth, W, H, 0),
            ambs_image_make(t1, W, H, 0), ambs_image_make(bw, W, H, 0)), AMBS_OK);
        for (k = 0; k + 1 < (int)(sizeof cuts / sizeof cuts[0]); ++k)
            CHECK_EQ_INT(ambs_blur_u8_h_rows(&blur, ambs_image_make(whole, W, H, 0),
                ambs_image_make(depth, W, H, 0), ambs_image_make(t2, W, H, 0), cuts[k], cuts[k + 1]), AMBS_OK);
        for (k = (int)(sizeof cuts / sizeof cuts[0]) - 2; k >= 0; --k)
            CHECK_EQ_INT(ambs_blur_u8_v_rows(&blur, ambs_image_make(t2, W, H, 0),
                ambs_image_make(depth, W, H, 0), ambs_image_make(bs, W, H, 0), cuts[k], cuts[k + 1]), AMBS_OK);
        CHECK(memcmp(bw, bs, sizeof bw) == 0);
    }
}
