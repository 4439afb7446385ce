/* tests/cpu/hard.c - part of test_cpu.c (one program: tests/test_cpu.c
   includes every part, then runs the tests in main): hard cases: thresholds
   on a level, flat and thin images, huge and tiny parameters, determinism. */

/* ---- hard cases ---------------------------------------------------------------------- */

/* A threshold exactly on a level: only threshold 0 is one in float (k/255
   is never a binary fraction for 0 < k < 255). L = 0 must not cast, L = 1
   must. 0.2f is 51.0000008 levels: L = 51 does not cast, L = 52 does, in
   the 8-bit and the float path alike. */
static void test_threshold_on_a_level(void)
{
    static const unsigned char flat0[2] = {40, 40}, one[2] = {40, 41};
    static const unsigned char l51[2] = {0, 51}, l52[2] = {0, 52};
    unsigned char out[2];
    float fd[2], fo[2];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    one_right_params(&p);
    p.threshold = 0.0f;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(flat0, 2, 1, 0), ambs_image_make(out, 2, 1, 0)), AMBS_OK);
    CHECK_EQ_INT(out[0], 255);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(one, 2, 1, 0), ambs_image_make(out, 2, 1, 0)), AMBS_OK);
    CHECK_EQ_INT(out[0], 236); /* 255 - (20.4 - 1) = 235.6 -> 236 */
    p.threshold = 0.2f;
    p.cutoff = 0.3f; /* 76.5 levels */
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(l51, 2, 1, 0), ambs_image_make(out, 2, 1, 0)), AMBS_OK);
    CHECK_EQ_INT(out[0], 255);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(l52, 2, 1, 0), ambs_image_make(out, 2, 1, 0)), AMBS_OK);
    CHECK_EQ_INT(out[0], 231); /* 255 - (76.5 - 52) = 230.5 -> 231 (cutoff_q 19584 - 13312) */
    fd[0] = 0.0f;
    fd[1] = 51.0f / 255.0f;
    CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(fd, 2, 1, 0), ambs_image_make(fo, 2, 1, 0)), AMBS_OK);
    CHECK(fo[0] == 1.0f);
    fd[1] = 52.0f / 255.0f;
    CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(fd, 2, 1, 0), ambs_image_make(fo, 2, 1, 0)), AMBS_OK);
    CHECK(fo[0] < 1.0f);
}

static void test_flat_and_thin_images(void)
{
    static const int sizes[][2] = {{1, 1}, {1, 37}, {37, 1}, {2, 2}, {63, 41}};
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan blur;
    size_t k;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    bp.sigma = 3.0f;
    bp.depth_aware = 1;
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k) {
        int w = sizes[k][0], h = sizes[k][1], i;
        unsigned char d[63 * 41], out[63 * 41], tmp[63 * 41], b[63 * 41];
        /* flat depth casts nothing, at any level */
        memset(d, 137, sizeof d);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(d, w, h, 0), ambs_image_make(out, w, h, 0)), AMBS_OK);
        for (i = 0; i < w * h; ++i) CHECK_EQ_INT(out[i], 255);
        /* a thin image with layers: the blur stays within the input's range
           and the 1-pixel cases clamp every tap to the one pixel */
        layered_depth(d, w, h, (unsigned)k);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(d, w, h, 0), ambs_image_make(out, w, h, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(out, w, h, 0), ambs_image_make(d, w, h, 0),
            ambs_image_make(tmp, w, h, 0), ambs_image_make(b, w, h, 0)), AMBS_OK);
        if (w * h == 1) {
            CHECK_EQ_INT(out[0], 255);
            CHECK_EQ_INT(b[0], 255);
        }
    }
}

static void test_huge_and_tiny_params(void)
{
    unsigned char d[12], out[12];
    float fd[12], fo[12];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    static const float zero[2] = {0.0f, 0.0f};
    int i;
    for (i = 0; i < 12; ++i) d[i] = (unsigned char)(100 + (i == 11) * 10);
    /* offsets of AMBS_MAX_SHIFT pixels clamp to the bottom-right corner */
    p.sample_count = 1;
    p.samples = zero;
    p.offset_x = AMBS_MAX_SHIFT;
    p.offset_y = AMBS_MAX_SHIFT;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(d, 4, 3, 0), ambs_image_make(out, 4, 3, 0)), AMBS_OK);
    /* one tap of 1 weighs 16 seed samples: 65280 - 16 (5222 - 2560) = 22688 -> 89 */
    for (i = 0; i < 12; ++i) CHECK_EQ_INT(out[i], i == 11 ? 255 : 89);
    p.offset_x = -AMBS_MAX_SHIFT;
    p.spread_x = AMBS_MAX_SHIFT; /* spread at its bound too: accepted */
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    /* tiny: a cutoff below one level casts nothing in 8 bits ... */
    p = ambs_ambient_default();
    p.threshold = 0.0f;
    p.cutoff = 1e-30f;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK(plan.level_max < plan.level_min);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(d, 4, 3, 0), ambs_image_make(out, 4, 3, 0)), AMBS_OK);
    for (i = 0; i < 12; ++i) CHECK_EQ_INT(out[i], 255);
    /* ... and denormal depths and thresholds stay defined in float */
    p.threshold = 1e-40f;
    p.cutoff = 1.0f;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    for (i = 0; i < 12; ++i) fd[i] = (float)i * 1e-39f;
    CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(fd, 4, 3, 0), ambs_image_make(fo, 4, 3, 0)), AMBS_OK);
    for (i = 0; i < 12; ++i) CHECK(fo[i] == fo[i] && fo[i] >= 0.0f && fo[i] <= 1.0f);
    /* the largest cutoff: every nearer level casts */
    p.threshold = 0.0f;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(plan.level_min, 1);
    CHECK_EQ_INT(plan.level_max, 254);
}

static void test_determinism(void)
{
    enum { W = 90, H = 70 };
    static unsigned char d[W * H], a1[W * H], a2[W * H], t[W * H], b1[W * H], b2[W * H];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan1, plan2;
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan blur;
    layered_depth(d, W, H, 42);
    bp.depth_aware = 1;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan1, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan2, &p), AMBS_OK);
    CHECK(memcmp(&plan1, &plan2, sizeof plan1) == 0);
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan1, ambs_image_make(d, W, H, 0), ambs_image_make(a1, W, H, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(a1, W, H, 0), ambs_image_make(d, W, H, 0),
        ambs_image_make(t, W, H, 0), ambs_image_make(b1, W, H, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan2, ambs_image_make(d, W, H, 0), ambs_image_make(a2, W, H, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(a2, W, H, 0), ambs_image_make(d, W, H, 0),
        ambs_image_make(t, W, H, 0), ambs_image_make(b2, W, H, 0)), AMBS_OK);
    CHECK(memcmp(a1, a2, sizeof a1) == 0 && memcmp(b1, b2, sizeof b1) == 0);
}
