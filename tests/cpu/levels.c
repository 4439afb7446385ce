/* tests/cpu/levels.c - part of test_cpu.c (one program: tests/test_cpu.c
   includes every part, then runs the tests in main): sample sets, tap
   counts, interleave, half resolution, quality levels, the converged
   reference and the error measure. */

/* ---- sample sets and quality variants ---------------------------------------- */

/* Every set lies in the unit disc, its points at least 1.5 / sqrt(N)
   apart (the manual's promise), and N taps at one offset darken as 16 do. */
static void test_sample_sets(void)
{
#define SET_COUNT(n) n,
    static const int counts[] = {AMBS_SAMPLE_SET_COUNTS(SET_COUNT)};
#undef SET_COUNT
    static const unsigned char depth[2] = {100, 110};
    size_t k;
    int i, j;
    CHECK(ambs_sample_set(5) == NULL && ambs_sample_set(0) == NULL && ambs_sample_set(128) == NULL);
    for (k = 0; k < sizeof counts / sizeof counts[0]; ++k) {
        int n = counts[k];
        const float *s = ambs_sample_set(n);
        double closest = 9.0;
        ambs_ambient_plan plan;
        unsigned char out[2];
        CHECK(s != NULL);
        if (!s) continue;
        for (i = 0; i < n; ++i) {
            CHECK(s[2 * i] * s[2 * i] + s[2 * i + 1] * s[2 * i + 1] <= 1.0f);
            for (j = 0; j < i; ++j) {
                double d = hypot(s[2 * i] - s[2 * j], s[2 * i + 1] - s[2 * j + 1]);
                closest = d < closest ? d : closest;
            }
        }
        CHECK(closest * sqrt((double)n) >= 1.5);
        /* n taps one pixel right weigh 16 / n each: L = 10 over 16 seed
           samples is 16 (5222 - 2560) > 65280 - ... -> 89 (as the seed's 16) */
        plan = one_offset_plan(n, 1.0f, 0.0f);
        if (n >= 16) {
            CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, 2, 1, 0),
                ambs_image_make(out, 2, 1, 0)), AMBS_OK);
            CHECK_EQ_INT(out[0], 89);
        }
    }
}

/* Every tap count's finish (16-bit for N | 16, 32-bit for 16 N = 2^j or
   3 * 2^j, scalar otherwise) against the reference, at several spacings,
   on dense casters (the sums at their largest) and on noise. */
static void test_tap_count_finishes(void)
{
    enum { W = 77, H = 19 };
    static unsigned char d[W * H], fast[W * H], ref[W * H];
    static const int counts[] = {1, 2, 3, 5, 6, 8, 12, 16, 24, 32, 48, 63, 64}, spacings[] = {1, 4, 64, 3};
    float samples[2 * AMBS_MAX_SAMPLES];
    size_t c, s, kind;
    int i, bad = 0;
    for (i = 0; i < 2 * AMBS_MAX_SAMPLES; ++i) samples[i] = (float)((int)(hash2((unsigned)i, 7u) % 2001) - 1000) / 1000.0f;
    for (kind = 0; kind < 2; ++kind)
        for (c = 0; c < sizeof counts / sizeof counts[0]; ++c)
            for (s = 0; s < 4; ++s) {
                ambs_ambient_params p = ambs_ambient_default();
                ambs_ambient_plan plan;
                for (i = 0; i < W * H; ++i) /* dense: every tap a caster at the cutoff's edge; noise */
                    d[i] = (unsigned char)(kind ? (int)(hash2((unsigned)i, 3u) % 256) : (i % 3 ? 0 : 20 * spacings[s] / 4 % 256));
                p.samples = samples;
                p.sample_count = counts[c];
                p.layer_spacing = spacings[s];
                p.cutoff = kind ? 0.5f : 0.08f;
                CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(d, W, H, 0),
                    ambs_image_make(fast, W, H, 0)), AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, ambs_image_make(d, W, H, 0),
                    ambs_image_make(ref, W, H, 0), 0, H), AMBS_OK);
                bad += memcmp(fast, ref, sizeof fast) != 0;
            }
    CHECK_EQ_INT(bad, 0);
}

/* Interleaved: each pixel gets exactly the ambient of its own subset's
   plan (points 4i + k), at any scroll origin. */
static void test_interleave_is_subsets(void)
{
    enum { W = 41, H = 23 };
    static unsigned char d[W * H], all[W * H], ref[W * H], one[W * H];
    static const int origins[][2] = {{0, 0}, {1, 0}, {0, 1}, {-3, 6}};
    const float *set = ambs_sample_set(32);
    float sub[2 * 8];
    size_t o;
    int k, i, x, y, bad = 0;
    layered_depth(d, W, H, 5);
    for (o = 0; o < 4; ++o) {
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan, sp;
        p.samples = set;
        p.sample_count = 8;
        p.interleave = 1;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        plan.pattern_x = origins[o][0];
        plan.pattern_y = origins[o][1];
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(d, W, H, 0), ambs_image_make(all, W, H, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, ambs_image_make(d, W, H, 0),
            ambs_image_make(ref, W, H, 0), 0, H), AMBS_OK);
        CHECK(memcmp(all, ref, sizeof all) == 0);
        for (k = 0; k < 4; ++k) {
            ambs_ambient_params q = p;
            for (i = 0; i < 8; ++i) {
                sub[2 * i] = set[2 * (4 * i + k)];
                sub[2 * i + 1] = set[2 * (4 * i + k) + 1];
            }
            q.samples = sub;
            q.interleave = 0;
            CHECK_EQ_INT(ambs_ambient_plan_init(&sp, &q), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8(&sp, ambs_image_make(d, W, H, 0), ambs_image_make(one, W, H, 0)), AMBS_OK);
            for (y = 0; y < H; ++y)
                for (x = 0; x < W; ++x)
                    if ((((x + origins[o][0]) & 1) + 2 * ((y + origins[o][1]) & 1)) == k)
                        bad += all[y * W + x] != one[y * W + x];
        }
    }
    CHECK_EQ_INT(bad, 0);
}

/* Shimmer: scrolling the map by one pixel (and the pattern's origin with
   it) scrolls the ambient exactly, away from the borders, for every
   full-resolution integer variant. */
static void test_shimmer_is_zero(void)
{
    enum { W = 90, H = 60, M = 12 };
    static unsigned char d[W * H], moved[W * H], a[W * H], b[W * H];
    int variant, x, y, sx, bad = 0;
    layered_depth(d, W, H, 11);
    for (variant = 0; variant < 3; ++variant)
        for (sx = 0; sx < 2; ++sx) { /* scroll in x, then in y */
            ambs_ambient_params p = ambs_ambient_default();
            ambs_ambient_plan plan;
            int ox = sx ? 0 : 1, oy = sx ? 1 : 0;
            if (variant) {
                p.samples = ambs_sample_set(variant == 1 ? 24 : 64);
                p.sample_count = variant == 1 ? 24 : 16;
                p.interleave = variant == 2;
            }
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(d, W, H, 0), ambs_image_make(a, W, H, 0)), AMBS_OK);
            for (y = 0; y < H; ++y) /* the world moved by (-ox, -oy) on screen */
                for (x = 0; x < W; ++x) moved[y * W + x] = d[(y + oy) % H * W + (x + ox) % W];
            plan.pattern_x += ox; /* the camera's scroll */
            plan.pattern_y += oy;
            CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(moved, W, H, 0), ambs_image_make(b, W, H, 0)), AMBS_OK);
            for (y = M; y < H - M; ++y)
                for (x = M; x < W - M; ++x) bad += b[y * W + x] != a[(y + oy) * W + x + ox];
        }
    CHECK_EQ_INT(bad, 0);
}

/* Half resolution: the downsample takes the even pixels, the upsample the
   nearest-depth candidate of section 8 (transcribed again here), on odd
   sizes and any row split. */
static void test_half_resolution(void)
{
    static const int sizes[][2] = {{1, 1}, {3, 2}, {2, 3}, {333, 77}};
    size_t k;
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k) {
        int w = sizes[k][0], h = sizes[k][1], hw = AMBS_HALF_SIZE(w), hh = AMBS_HALF_SIZE(h), x, y, c, bad = 0;
        size_t n = (size_t)w * (size_t)h;
        unsigned char *d = (unsigned char *)malloc(n), *half = (unsigned char *)malloc(n);
        unsigned char *ha = (unsigned char *)malloc(n), *up = (unsigned char *)malloc(n), *up2 = (unsigned char *)malloc(n);
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan;
        if (!d || !half || !ha || !up || !up2) return;
        layered_depth(d, w, h, (unsigned)k);
        CHECK_EQ_INT(ambs_downsample_u8(ambs_image_make(d, w, h, 0),
            ambs_image_make(half, AMBS_HALF_SIZE(w), AMBS_HALF_SIZE(h), 0)), AMBS_OK);
        for (y = 0; y < hh; ++y)
            for (x = 0; x < hw; ++x) bad += half[y * hw + x] != d[2 * y * w + 2 * x];
        p.half_resolution = 1;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(half, hw, hh, 0), ambs_image_make(ha, hw, hh, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_upsample_u8(ambs_image_make(ha, AMBS_HALF_SIZE(w), AMBS_HALF_SIZE(h), 0),
            ambs_image_make(d, w, h, 0), ambs_image_make(up, w, h, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_upsample_u8_rows(ambs_image_make(ha, AMBS_HALF_SIZE(w), AMBS_HALF_SIZE(h), 0),
            ambs_image_make(d, w, h, 0), ambs_image_make(up2, w, h, 0), 0, h / 2), AMBS_OK);
        CHECK_EQ_INT(ambs_upsample_u8_rows(ambs_image_make(ha, AMBS_HALF_SIZE(w), AMBS_HALF_SIZE(h), 0),
            ambs_image_make(d, w, h, 0), ambs_image_make(up2, w, h, 0), h / 2, h), AMBS_OK);
        CHECK(memcmp(up, up2, n) == 0);
        for (y = 0; y < h; ++y)
            for (x = 0; x < w; ++x) {
                int cxs[2] = {x / 2, x % 2 ? x / 2 + 1 : x / 2 - 1}, cys[2] = {y / 2, y % 2 ? y / 2 + 1 : y / 2 - 1};
                int best = -1, bd = 999;
                for (c = 0; c < 4; ++c) {
                    int cx = cxs[c % 2] < 0 ? 0 : cxs[c % 2] >= hw ? hw - 1 : cxs[c % 2];
                    int cy = cys[c / 2] < 0 ? 0 : cys[c / 2] >= hh ? hh - 1 : cys[c / 2];
                    int diff = abs(d[2 * cy * w + 2 * cx] - d[y * w + x]);
                    if (diff < bd) {
                        bd = diff;
                        best = ha[cy * hw + cx];
                    }
                }
                bad += up[y * w + x] != best;
            }
        CHECK_EQ_INT(bad, 0);
        /* the plan's offsets are the full plan's geometry halved */
        CHECK_EQ_INT(plan.dx[0], (int)floor(0.4 + 0.5 * 5.6 * ambs_seed_samples()[0] + 0.5));
        CHECK_EQ_INT(ambs_upsample_u8(ambs_image_make(ha, AMBS_HALF_SIZE(w), AMBS_HALF_SIZE(h), 0),
            ambs_image_make(d, w, h, 0), ambs_image_make((unsigned char *)d, w, h, 0)), AMBS_ERR_OVERLAP);
        free(d);
        free(half);
        free(ha);
        free(up);
        free(up2);
    }
}

/* The converged reference on cases with a known answer: flat depth is
   255; a vertical step edge (L = 10 nearer to the right) shades a pixel m
   columns left of it by the disc's share beyond x = (m - 0.5) / spread:
   the circular segment (acos c - c sqrt(1 - c^2)) / pi. */
static void test_converged_reference(void)
{
    enum { W = 40, H = 9, EDGE = 25 };
    static unsigned char d[W * H];
    static float out[W * H];
    ambs_ambient_params p = ambs_ambient_default();
    int x, y;
    double worst = 0.0;
    p.spread_x = 6.0f;
    p.spread_y = 3.0f;
    p.offset_x = p.offset_y = 0.0f;
    memset(d, 77, sizeof d);
    CHECK_EQ_INT(ambs_ambient_converged(&p, ambs_image_make(d, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_OK);
    for (x = 0; x < W * H; ++x) CHECK(out[x] == 255.0f);
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) d[y * W + x] = (unsigned char)(x >= EDGE ? 110 : 100);
    CHECK_EQ_INT(ambs_ambient_converged(&p, ambs_image_make(d, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_OK);
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) {
            int m = EDGE - x;
            double c = (m - 0.5) / 6.0, share = x >= EDGE ? 0.0 : c >= 1.0 ? 0.0 : (acos(c) - c * sqrt(1.0 - c * c)) / 3.141592653589793;
            double want = 255.0 - 16.0 * share * (5222.0 - 2560.0) / 256.0;
            double e = fabs(out[y * W + x] - (want < 0.0 ? 0.0 : want));
            worst = e > worst ? e : worst;
        }
    CHECK(worst < 0.01);
    /* the sample set is not the reference's business: an interleaved or
       half-resolution level gives the same reference */
    {
        static float again[W * H];
        ambs_ambient_params q = p;
        ambs_quality_apply(AMBS_QUALITY_ULTRA, &q, NULL);
        q.half_resolution = 1;
        CHECK_EQ_INT(ambs_ambient_converged(&q, ambs_image_make(d, W, H, 0), ambs_image_make(again, W, H, 0)), AMBS_OK);
        CHECK(memcmp(again, out, sizeof again) == 0);
    }
    p.spread_x = 300.0f;
    CHECK_EQ_INT(ambs_ambient_converged(&p, ambs_image_make(d, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_SPREAD);
}

/* The error measure by hand, the float blur against the 8-bit one, the
   box blur's weights, the quality levels. */
static void test_error_blur_levels(void)
{
    static const unsigned char map[4] = {255, 250, 255, 0};
    static const float ref[4] = {255.0f, 252.5f, 254.0f, 0.0f};
    enum { W = 30, H = 20 };
    static unsigned char src[W * H], tmp[W * H], dst[W * H];
    static float fs[W * H], ft[W * H], fd[W * H];
    ambs_error e;
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan blur;
    ambs_ambient_params ap = ambs_ambient_default(), seed = ambs_ambient_default();
    ambs_ambient_plan p1, p2;
    int i, q;
    CHECK_EQ_INT(ambs_measure_error(ambs_image_make(map, 4, 1, 0), ambs_image_make(ref, 4, 1, 0), &e), AMBS_OK);
    CHECK(e.max_abs == 2.5 && e.mean_abs == 3.5 / 4 && e.shaded_pixels == 3 && fabs(e.shaded_mean_abs - 3.5 / 3) < 1e-12);
    CHECK(fabs(e.psnr_db - 10.0 * log10(255.0 * 255.0 * 4 / (2.5 * 2.5 + 1.0))) < 1e-9);
    CHECK_EQ_INT(ambs_measure_error(ambs_image_make(map, 1, 1, 0), ambs_image_make(ref, 1, 1, 0), &e), AMBS_OK);
    CHECK(e.psnr_db == 999.0 && e.shaded_pixels == 0);
    {   /* the result over the map or the reference it reads (a hostile trial's): refused, untouched */
        union { ambs_error e; unsigned char map[sizeof(ambs_error) + 16]; float ref[sizeof(ambs_error) / 4 + 4]; } u;
        memset(u.map, 100, sizeof u.map);
        CHECK_EQ_INT(ambs_measure_error(ambs_image_make(u.map, 16, 1, 0), ambs_image_make(ref, 1, 1, 0), &u.e),
                     AMBS_ERR_BAD_SIZE);
        CHECK_EQ_INT(ambs_measure_error(ambs_image_make(u.map + 8, 1, 1, 0), ambs_image_make(ref, 1, 1, 0), &u.e),
                     AMBS_ERR_OVERLAP);
        CHECK(u.map[8] == 100 && u.map[0] == 100);
        for (i = 0; i < 4; ++i) u.ref[i] = 250.0f;
        CHECK_EQ_INT(ambs_measure_error(ambs_image_make(map, 4, 1, 0), ambs_image_make(u.ref, 4, 1, 0), &u.e),
                     AMBS_ERR_OVERLAP);
        CHECK(u.ref[0] == 250.0f && u.ref[3] == 250.0f);
    }
    {   /* a NaN reference pixel, first or later, is never lost */
        float nan_ref[4];
        for (i = 0; i < 4; ++i) {
            memcpy(nan_ref, ref, sizeof nan_ref);
            nan_ref[i] = NAN;
            CHECK_EQ_INT(ambs_measure_error(ambs_image_make(map, 4, 1, 0), ambs_image_make(nan_ref, 4, 1, 0),
                &e), AMBS_OK);
            CHECK(e.max_abs != e.max_abs && e.mean_abs != e.mean_abs && e.psnr_db != e.psnr_db &&
                  e.shaded_mean_abs != e.shaded_mean_abs);
        }
        nan_ref[0] = NAN;
        CHECK_EQ_INT(ambs_measure_error(ambs_image_make(map, 1, 1, 0), ambs_image_make(nan_ref, 1, 1, 0), &e), AMBS_OK); /* the one pixel */
        CHECK(e.max_abs != e.max_abs && e.psnr_db != e.psnr_db && e.shaded_pixels == 1);
    }
    for (i = 0; i < W * H; ++i) fs[i] = src[i] = (unsigned char)hash2((unsigned)i, 3u);
    for (q = 0; q < 2; ++q) {
        bp.shape = q ? AMBS_BLUR_BOX : AMBS_BLUR_GAUSSIAN;
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(src, W, H, 0), ambs_image_make(NULL, W, H, 0),
            ambs_image_make(tmp, W, H, 0), ambs_image_make(dst, W, H, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_f32(&blur, ambs_image_make(fs, W, H, 0), ambs_image_make(NULL, W, H, 0),
            ambs_image_make(ft, W, H, 0), ambs_image_make(fd, W, H, 0)), AMBS_OK);
        for (i = 0; i < W * H; ++i) CHECK(fabs(fd[i] - dst[i]) <= 1.0); /* two roundings */
    }
    CHECK_EQ_INT(blur.radius, 3); /* r (r + 1) / 3 = 4 */
    for (i = 0; i < 7; ++i) CHECK(blur.weight[i] == 9362 || (i == 3 && blur.weight[i] == 65536 - 6 * 9362));
    bp.shape = (ambs_blur_shape)2;
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_ERR_BAD_ARGUMENT);
    /* SEED is the defaults, byte for byte; every level makes a plan */
    CHECK_EQ_INT(ambs_quality_apply(AMBS_QUALITY_SEED, &ap, NULL), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_plan_init(&p1, &ap), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_plan_init(&p2, &seed), AMBS_OK);
    CHECK(memcmp(&p1, &p2, sizeof p1) == 0);
    for (q = 0; q < AMBS_QUALITY_COUNT; ++q) {
        bp = ambs_blur_default();
        CHECK_EQ_INT(ambs_quality_apply((ambs_quality)q, &ap, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_plan_init(&p1, &ap), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        CHECK(ambs_quality_name((ambs_quality)q) != NULL && ambs_quality_description((ambs_quality)q) != NULL);
        for (i = 0; i < q; ++i) CHECK(strcmp(ambs_quality_name((ambs_quality)q), ambs_quality_name((ambs_quality)i)) != 0);
    }
    CHECK_EQ_INT(ambs_quality_apply(AMBS_QUALITY_COUNT, &ap, &bp), AMBS_ERR_BAD_ARGUMENT);
    CHECK(ambs_quality_name(AMBS_QUALITY_COUNT) == NULL);
    /* interleave needs 4 * sample_count points; 0/1 flags only */
    ap = ambs_ambient_default();
    ap.interleave = 1;
    CHECK_EQ_INT(ambs_ambient_plan_init(&p1, &ap), AMBS_ERR_BAD_SAMPLE_COUNT); /* 16 seed points: 4 a subset */
    ap.sample_count = 4;
    CHECK_EQ_INT(ambs_ambient_plan_init(&p1, &ap), AMBS_OK);
    ap.interleave = 2;
    CHECK_EQ_INT(ambs_ambient_plan_init(&p1, &ap), AMBS_ERR_BAD_ARGUMENT);
}
