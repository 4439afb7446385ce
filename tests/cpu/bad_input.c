/* tests/cpu/bad_input.c - part of test_cpu.c (one program: tests/test_cpu.c
   includes every part, then runs the tests in main): bad input: the code,
   and nothing written. */

static void test_bad_ambient_params(void)
{
    static const float far_sample[2] = {1.5f, 0.0f}, nan_sample[2] = {NAN, 0.0f};
    struct { int field; float value; ambs_result want; } cases[] = {
        {0, NAN, AMBS_ERR_NOT_FINITE},        {0, -0.01f, AMBS_ERR_BAD_THRESHOLD},
        {0, 1.0f, AMBS_ERR_BAD_THRESHOLD},    {1, INFINITY, AMBS_ERR_NOT_FINITE},
        {1, 0.01f, AMBS_ERR_BAD_CUTOFF},      {1, 0.005f, AMBS_ERR_BAD_CUTOFF},
        {1, 1.01f, AMBS_ERR_BAD_CUTOFF},      {2, -1.0f, AMBS_ERR_BAD_SPREAD},
        {2, 1e6f, AMBS_ERR_BAD_SPREAD},       {2, NAN, AMBS_ERR_NOT_FINITE},
        {3, 1e6f, AMBS_ERR_BAD_OFFSET},       {3, -INFINITY, AMBS_ERR_NOT_FINITE},
        {4, 0, AMBS_ERR_BAD_SAMPLE_COUNT},    {4, 17, AMBS_ERR_BAD_SAMPLE_COUNT},
        {4, -3, AMBS_ERR_BAD_SAMPLE_COUNT},   {5, 0, AMBS_ERR_BAD_SAMPLES},
        {6, 0, AMBS_ERR_NOT_FINITE},          {7, 65, AMBS_ERR_BAD_SAMPLE_COUNT},
    };
    size_t i;
    ambs_ambient_plan plan;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        ambs_ambient_params p = ambs_ambient_default();
        static const float many[2 * 65];
        switch (cases[i].field) {
        case 0: p.threshold = cases[i].value; break;
        case 1: p.cutoff = cases[i].value; break;
        case 2: p.spread_y = cases[i].value; break;
        case 3: p.offset_x = cases[i].value; break;
        case 4: p.sample_count = (int)cases[i].value; break;
        case 5: p.samples = far_sample; p.sample_count = 1; break;
        case 6: p.samples = nan_sample; p.sample_count = 1; break;
        default: p.samples = many; p.sample_count = (int)cases[i].value; break;
        }
        memset(&plan, 0xAB, sizeof plan);
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), cases[i].want);
        CHECK(untouched((const unsigned char *)&plan, sizeof plan));
    }
    CHECK_EQ_INT(ambs_ambient_plan_init(NULL, NULL), AMBS_ERR_NULL_POINTER);
}

static void test_bad_images(void)
{
    enum { W = 8, H = 4 };
    static unsigned char depth[W * H], out[W * H * 4 + 8];
    float fbuf[W * H + 2], fout[W * H];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    const unsigned char *top = (const unsigned char *)(UINTPTR_MAX - 16);
    memset(depth, 9, sizeof depth);
    memset(fbuf, 0, sizeof fbuf);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
#define EXPECT_U8(call, want)                                                      \
    do {                                                                           \
        memset(out, 0xAB, sizeof out);                                             \
        CHECK_EQ_INT(call, want);                                                  \
        CHECK(untouched(out, sizeof out));                                         \
    } while (0)
    EXPECT_U8(ambs_ambient_u8(NULL, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_ambient_u8(&plan, ambs_image_make(NULL, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(NULL, W, H, 0)), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_ambient_u8(&plan, ambs_image_make(depth, 0, H, 0), ambs_image_make(out, 0, H, 0)), AMBS_ERR_BAD_SIZE);
    EXPECT_U8(ambs_ambient_u8(&plan, ambs_image_make(depth, W, -1, 0), ambs_image_make(out, W, -1, 0)), AMBS_ERR_BAD_SIZE);
    EXPECT_U8(ambs_ambient_u8(&plan, ambs_image_make(depth, AMBSHADOW_MAX_DIMENSION + 1, 1, 0),
        ambs_image_make(out, AMBSHADOW_MAX_DIMENSION + 1, 1, 0)), AMBS_ERR_BAD_SIZE);
    EXPECT_U8(ambs_ambient_u8(&plan, ambs_image_make(depth, INT_MAX, INT_MAX, 0),
        ambs_image_make(out, INT_MAX, INT_MAX, 0)), AMBS_ERR_BAD_SIZE);
    EXPECT_U8(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, W - 1), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_STRIDE);
    EXPECT_U8(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, -W), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_STRIDE);
    EXPECT_U8(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, -1)), AMBS_ERR_BAD_STRIDE);
    EXPECT_U8(ambs_ambient_u8(&plan, ambs_image_make(top, 100, 1, 0), ambs_image_make(out, 100, 1, 0)), AMBS_ERR_TOO_LARGE);
    EXPECT_U8(ambs_ambient_u8_rows(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0), 2,
        1), AMBS_ERR_BAD_ROWS);
    EXPECT_U8(ambs_ambient_u8_rows(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0), -1,
        1), AMBS_ERR_BAD_ROWS);
    EXPECT_U8(ambs_ambient_u8_rows(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0), 0,
        H + 1), AMBS_ERR_BAD_ROWS);
    EXPECT_U8(ambs_ambient_u8(&plan, ambs_image_make(out, W, H, 0), ambs_image_make(out + W, W, H, 0)), AMBS_ERR_OVERLAP);
    {
        /* plans are caller-owned structs: a corrupted one is refused */
        ambs_ambient_plan broken = plan;
        broken.count = 0;
        EXPECT_U8(ambs_ambient_u8(&broken, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_SAMPLE_COUNT);
        broken = plan;
        broken.dx[3] = INT_MAX;
        EXPECT_U8(ambs_ambient_u8(&broken, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_OFFSET);
        EXPECT_U8(ambs_ambient_u8_reference_rows(&broken, ambs_image_make(depth, W, H, 0),
            ambs_image_make(out, W, H, 0), 0, H), AMBS_ERR_BAD_OFFSET);
        broken = plan;
        broken.level_min = 0;
        EXPECT_U8(ambs_ambient_u8(&broken, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.level_max = 256;
        EXPECT_U8(ambs_ambient_u8(&broken, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.layer_spacing = 0;
        EXPECT_U8(ambs_ambient_u8(&broken, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_LAYER_SPACING);
        broken.layer_spacing = 256;
        EXPECT_U8(ambs_ambient_u8(&broken, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_LAYER_SPACING);
        broken = plan;
        broken.cutoff_q = -1;
        EXPECT_U8(ambs_ambient_u8(&broken, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_PLAN);
        /* the hostile trial's case: cutoff_q below what level_max implies
           (the vector path said 255, the reference a wrapped 239) */
        broken = plan;
        broken.cutoff_q = 100;
        EXPECT_U8(ambs_ambient_u8(&broken, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_PLAN);
        EXPECT_U8(ambs_ambient_u8_reference_rows(&broken, ambs_image_make(depth, W, H, 0),
            ambs_image_make(out, W, H, 0), 0, H), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.depth_scale = 2.0f;
        EXPECT_U8(ambs_ambient_u8(&broken, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.tap_weight = 0.5f;
        EXPECT_U8(ambs_ambient_u8(&broken, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.threshold = NAN;
        EXPECT_U8(ambs_ambient_u8(&broken, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_NOT_FINITE);
        broken = plan;
        broken.cutoff = 0.5f; /* a new cutoff without its derived fields */
        EXPECT_U8(ambs_ambient_u8(&broken, ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_PLAN);
    }
    /* float: alignment of the pointer and of the stride */
    CHECK_EQ_INT(ambs_ambient_f32(&plan,
        ambs_image_make((const float *)(const void *)((const char *)fbuf + 1), W, H, 0),
        ambs_image_make(fout, W, H, 0)), AMBS_ERR_MISALIGNED);
    CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(fbuf, W, H, W * 4 + 2),
        ambs_image_make(fout, W, H, 0)), AMBS_ERR_BAD_STRIDE);
    CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(fbuf, W, H, 0), ambs_image_make(fbuf + 1, W, H, 0)), AMBS_ERR_OVERLAP);
    CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(fbuf, W, H, 0), ambs_image_make(fout, W, H, W * 4)), AMBS_OK);
}

static void test_bad_blur(void)
{
    enum { W = 8, H = 4 };
    static unsigned char src[W * H], depth[W * H], tmp[W * H], out[W * H];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    struct { float sigma, tol; ambs_result want; } cases[] = {
        {-1.0f, 0.01f, AMBS_ERR_BAD_SIGMA}, {NAN, 0.01f, AMBS_ERR_NOT_FINITE},
        {21.4f, 0.01f, AMBS_ERR_BAD_SIGMA}, {1.0f, -0.5f, AMBS_ERR_BAD_TOLERANCE},
        {1.0f, 1.5f, AMBS_ERR_BAD_TOLERANCE}, {1.0f, INFINITY, AMBS_ERR_NOT_FINITE}};
    size_t i;
    for (i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        bp.sigma = cases[i].sigma;
        bp.depth_tolerance = cases[i].tol;
        memset(&plan, 0xAB, sizeof plan);
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), cases[i].want);
        CHECK(untouched((const unsigned char *)&plan, sizeof plan));
    }
    /* the largest sigma as a caller writes it (the float nearest 64 / 3 lies
       above it), at the largest radius; the next float is refused */
    bp.sigma = AMBS_MAX_BLUR_RADIUS / 3.0f;
    bp.depth_tolerance = 0.01f;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    CHECK_EQ_INT(plan.radius, AMBS_MAX_BLUR_RADIUS);
    CHECK(plan.weight[0] > 0);
    bp.sigma = nextafterf(bp.sigma, 100.0f);
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_ERR_BAD_SIGMA);
    bp = ambs_blur_default();
    bp.depth_aware = 1;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
#define EXPECT_BLUR(call, want)                                                    \
    do {                                                                           \
        memset(out, 0xAB, sizeof out);                                             \
        memset(tmp, 0xAB, sizeof tmp);                                             \
        CHECK_EQ_INT(call, want);                                                  \
        CHECK(untouched(out, sizeof out) && untouched(tmp, sizeof tmp));           \
    } while (0)
    EXPECT_BLUR(ambs_blur_u8(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(NULL, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_NULL_POINTER);
    EXPECT_BLUR(ambs_blur_u8(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(NULL, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_NULL_POINTER);
    EXPECT_BLUR(ambs_blur_u8(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(tmp, W, H, 0)), AMBS_ERR_OVERLAP);
    EXPECT_BLUR(ambs_blur_u8(&plan, ambs_image_make(tmp, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_OVERLAP);
    EXPECT_BLUR(ambs_blur_u8(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(out, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_OVERLAP);
    EXPECT_BLUR(ambs_blur_u8(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 3),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_STRIDE);
    EXPECT_BLUR(ambs_blur_u8_h_rows(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(out, W, H, 0), 3, 2), AMBS_ERR_BAD_ROWS);
    EXPECT_BLUR(ambs_blur_u8_v_rows(NULL, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(out, W, H, 0), 0, H), AMBS_ERR_NULL_POINTER);
    {
        ambs_blur_plan broken = plan;
        broken.weight[0] += 1; /* no longer sums to 65536 */
        EXPECT_BLUR(ambs_blur_u8(&broken, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
            ambs_image_make(tmp, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.weight[0] = -broken.weight[0];
        broken.weight[1] += 2 * plan.weight[0];
        EXPECT_BLUR(ambs_blur_u8_reference(&broken, ambs_image_make(src, W, H, 0),
            ambs_image_make(depth, W, H, 0), ambs_image_make(tmp, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.radius = AMBS_MAX_BLUR_RADIUS + 1;
        EXPECT_BLUR(ambs_blur_u8_h_rows(&broken, ambs_image_make(src, W, H, 0),
            ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0), 0, H), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.tolerance_levels = -1;
        EXPECT_BLUR(ambs_blur_u8_v_rows(&broken, ambs_image_make(src, W, H, 0),
            ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0), 0, H), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.depth_aware = 2;
        EXPECT_BLUR(ambs_blur_u8(&broken, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
            ambs_image_make(tmp, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_PLAN);
        /* the hostile trial's SIGFPE: a depth-aware plan whose centre
           weighs 0, on a pixel whose every other tap crosses a depth edge */
        memset(&broken, 0, sizeof broken);
        broken.radius = 1;
        broken.weight[0] = broken.weight[2] = 32768;
        broken.depth_aware = 1;
        memset(depth, 0, sizeof depth);
        depth[1] = 200;
        EXPECT_BLUR(ambs_blur_u8(&broken, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
            ambs_image_make(tmp, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_PLAN);
        EXPECT_BLUR(ambs_blur_u8_reference(&broken, ambs_image_make(src, W, H, 0),
            ambs_image_make(depth, W, H, 0), ambs_image_make(tmp, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_PLAN);
        EXPECT_BLUR(ambs_blur_u8_h_rows(&broken, ambs_image_make(src, W, H, 0),
            ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0), 0, H), AMBS_ERR_BAD_PLAN);
        broken.depth_aware = 0; /* the plain blur has no division: allowed */
        CHECK_EQ_INT(ambs_blur_u8(&broken, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
            ambs_image_make(tmp, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_OK);
    }
}

/* A caller's struct inside the very buffer a call writes (the hostile
   trial's crash and hang): each call reads its own copy, so the bytes are
   those of the struct kept elsewhere; sprites inside a target are refused. */
static void test_structs_in_outputs(void)
{
    enum { W = 64, H = 40 };
    /* allocated: memory whose type is what was last copied into it */
    struct { unsigned char *b; } out, want;
    static unsigned char depth[W * H], colour[W * H * 4], tmp[W * H], scratch[1 << 16];
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_blur_params bp = ambs_blur_default();
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_composite_params cp = ambs_composite_default();
    ambs_shade_desc d;
    int i;
    out.b = (unsigned char *)malloc(W * H * 4);
    want.b = (unsigned char *)malloc(W * H * 4);
    CHECK(out.b && want.b);
    if (!out.b || !want.b) return;
    layered_depth(depth, W, H, 8u);
    for (i = 0; i < W * H * 4; ++i) colour[i] = (unsigned char)hash2((unsigned)i, 6u);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
    /* the ambient plan inside the ambient's output */
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(want.b, W, H, 0)), AMBS_OK);
    memcpy(out.b, &plan, sizeof plan);
    CHECK_EQ_INT(ambs_ambient_u8((const ambs_ambient_plan *)(const void *)out.b,
        ambs_image_make(depth, W, H, 0), ambs_image_make(out.b, W, H, 0)), AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H) == 0);
    memcpy(out.b, &plan, sizeof plan);
    CHECK_EQ_INT(ambs_ambient_u8_reference_rows((const ambs_ambient_plan *)(const void *)out.b,
        ambs_image_make(depth, W, H, 0), ambs_image_make(out.b, W, H, 0), 0, H),
                 AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H) == 0);
    /* the blur plan inside the blur's output, and inside its tmp */
    CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(depth, W, H, 0), ambs_image_make(NULL, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(want.b, W, H, 0)), AMBS_OK);
    memcpy(out.b, &blur, sizeof blur);
    CHECK_EQ_INT(ambs_blur_u8((const ambs_blur_plan *)(const void *)out.b, ambs_image_make(depth, W, H, 0),
        ambs_image_make(NULL, W, H, 0), ambs_image_make(tmp, W, H, 0), ambs_image_make(out.b, W, H, 0)), AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H) == 0);
    /* the composite's params and the fused call's desc inside its output */
    CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(colour, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(want.b, W, H, 0)), AMBS_OK);
    memcpy(out.b, &cp, sizeof cp);
    CHECK_EQ_INT(ambs_composite((const ambs_composite_params *)(const void *)out.b,
        ambs_image_make(colour, W, H, 0), ambs_image_make(depth, W, H, 0), ambs_image_make(out.b, W, H, 0)), AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H * 4) == 0);
    d = shade_desc(depth, colour, want.b, W, H, &plan, &blur, scratch, sizeof scratch);
    CHECK_EQ_INT(ambs_shade(&d), AMBS_OK);
    d.out = out.b;
    memcpy(out.b, &d, sizeof d);
    memcpy(out.b + 512, &plan, sizeof plan); /* and its plan after it */
    ((ambs_shade_desc *)(void *)out.b)->ambient = (const ambs_ambient_plan *)(const void *)(out.b + 512);
    CHECK_EQ_INT(ambs_shade((const ambs_shade_desc *)(const void *)out.b), AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H * 4) == 0);
    {   /* sprites inside the colour target they are drawn into */
        ambs_sprite *s = (ambs_sprite *)(void *)out.b;
        memset(s, 0, 2 * sizeof *s);
        s[0].rgba = s[1].rgba = colour;
        s[0].width = s[1].width = 8;
        s[0].height = s[1].height = 8;
        CHECK_EQ_INT(ambs_draw_sprites(s, 2, ambs_image_make(out.b, W, H, 0), ambs_image_make(NULL, W, H, 0)), AMBS_ERR_OVERLAP);
    }
    free(out.b);
    free(want.b);
}

/* ambs__overlap_rows against the bytes two images mark, on every small
   placement (rows of 1..5 bytes, 1..3 rows, each its own; strides from a
   row's bytes to 3 more; offsets 0..15; and a byte range of 1..12 bytes
   as one row at b's stride, as ambs__overlaps_image asks): exactly where
   the strides are equal, and never "apart" where they share a byte
   (strides unequal: the byte ranges). */
static void test_overlap_exact(void)
{
    static unsigned char buf[512];
    static int mark[512];
    int ar, ah, br, bh, sa, sb, oa, ob, y, x, gen = 0, wrong = 0, shared = 0, apart = 0;
    for (ar = 1; ar <= 12; ++ar)
        for (ah = 1; ah <= 3; ++ah)
            for (br = 1; br <= 5; ++br)
                for (bh = 1; bh <= 3; ++bh)
                    for (sb = br; sb <= br + 3; ++sb)
                        for (sa = ah == 1 && ar > 5 ? sb : ar; sa <= (ah == 1 && ar > 5 ? sb : ar + 3); ++sa)
                            for (oa = 0; oa < 16; ++oa)
                                for (ob = 0; ob < 16; ++ob) {
                                    int share = 0, got;
                                    ++gen;
                                    for (y = 0; y < ah; ++y)
                                        for (x = 0; x < ar; ++x) mark[oa + y * sa + x] = gen;
                                    for (y = 0; y < bh; ++y)
                                        for (x = 0; x < br; ++x) share |= mark[ob + y * sb + x] == gen;
                                    got = ambs__overlap_rows(buf + oa, (size_t)sa, (size_t)ar, ah, buf + ob, (size_t)sb,
                                                             (size_t)br, bh);
                                    wrong += sa == sb ? got != share : got < share;
                                    shared += sa == sb && share;
                                    apart += sa == sb && !share && (oa < ob ? ob - oa : oa - ob) < sa * (ah < bh ? ah : bh);
                                }
    CHECK_EQ_INT(wrong, 0);
    CHECK(shared > 0 && apart > 0); /* apart: within each other's rows' reach, equal strides */
}

/* The other calls that read one image and write another, each with the
   two side by side in one atlas (sharing no byte): accepted, and the
   bytes of the same call on buffers of their own; the half-size maps of
   the half-resolution path, a sprite sheet beside its target, and the
   error measure's result in a map's row padding. One byte more, and they
   meet. */
static void test_atlas_other_calls(void)
{
    enum { W = 16, H = 8, S = 64 };
    static unsigned char atlas[S * H], depth[W * H], half[(W / 2) * (H / 2)], up[W * H];
    static unsigned char sheet[256 * 8], target[W * H * 4], sprite[8 * 8 * 4];
    ambs_image d = ambs_image_make(atlas, W, H, S), none = ambs_image_make(NULL, 0, 0, 0);
    ambs_sprite sp = {0};
    ambs_error e;
    int y, same = 1;
    layered_depth(depth, W, H, 5u);
    for (y = 0; y < H; ++y) memcpy(atlas + y * S, depth + y * W, W);
    /* the half map at columns 32.., the upsampled one at 16.. (its half map at 40..) */
    CHECK_EQ_INT(ambs_downsample_u8(ambs_image_make(depth, W, H, 0), ambs_image_make(half, W / 2, H / 2, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_downsample_u8(d, ambs_image_make(atlas + 32, W / 2, H / 2, S)), AMBS_OK);
    for (y = 0; y < H / 2; ++y) same &= memcmp(atlas + 32 + y * S, half + y * (W / 2), W / 2) == 0;
    CHECK_EQ_INT(ambs_downsample_u8(d, ambs_image_make(atlas + W - 1, W / 2, H / 2, S)), AMBS_ERR_OVERLAP);
    for (y = 0; y < H / 2; ++y) memcpy(atlas + 40 + y * S, half + y * (W / 2), W / 2);
    CHECK_EQ_INT(ambs_upsample_u8(ambs_image_make(half, W / 2, H / 2, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(up, W, H, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_upsample_u8(ambs_image_make(atlas + 40, W / 2, H / 2, S), d, ambs_image_make(atlas + W, W, H, S)),
        AMBS_OK);
    for (y = 0; y < H; ++y) same &= memcmp(atlas + W + y * S, up + y * W, W) == 0;
    CHECK_EQ_INT(ambs_upsample_u8(ambs_image_make(atlas + 2 * W - 1, W / 2, H / 2, S), d,
        ambs_image_make(atlas + W, W, H, S)), AMBS_ERR_OVERLAP);
    /* a sheet of rows 256 bytes: the target its first 64, the sprite from byte 128 */
    for (y = 0; y < (int)sizeof sprite; ++y) sprite[y] = (unsigned char)(y * 37 + 255 * ((y & 3) == 3));
    for (y = 0; y < 8; ++y) memcpy(sheet + 128 + y * 256, sprite + y * 32, 32);
    sp.width = sp.height = 8;
    sp.x = 3;
    sp.y = 1;
    sp.rgba = sprite;
    CHECK_EQ_INT(ambs_draw_sprites(&sp, 1, ambs_image_make(target, W, H, 0), none), AMBS_OK);
    sp.rgba = sheet + 128;
    sp.stride = 256;
    CHECK_EQ_INT(ambs_draw_sprites(&sp, 1, ambs_image_make(sheet, W, H, 256), none), AMBS_OK);
    for (y = 0; y < H; ++y) same &= memcmp(sheet + y * 256, target + y * W * 4, W * 4) == 0;
    sp.rgba = sheet + W * 4 - 4;
    CHECK_EQ_INT(ambs_draw_sprites(&sp, 1, ambs_image_make(sheet, W, H, 256), none), AMBS_ERR_OVERLAP);
    /* the error's struct in the padding of the map's first row (bytes 16..63: the map is 16 wide) */
    {
        static float ref[W * H];
        static double map_store[S * H / 8]; /* aligned for the struct */
        unsigned char *map = (unsigned char *)map_store;
        ambs_error want, *in_padding = (ambs_error *)(void *)(map + 16);
        for (y = 0; y < W * H; ++y) ref[y] = (float)(y % 7) / 7.0f, map[(y / W) * S + y % W] = (unsigned char)(y * 3);
        CHECK(sizeof e <= S - W);
        CHECK_EQ_INT(ambs_measure_error(ambs_image_make(map, W, H, S), ambs_image_make(ref, W, H, 0), &want), AMBS_OK);
        CHECK_EQ_INT(ambs_measure_error(ambs_image_make(map, W, H, S), ambs_image_make(ref, W, H, 0), in_padding), AMBS_OK);
        memcpy(&e, map + 16, sizeof e);
        CHECK(memcmp(&e, &want, sizeof e) == 0);
        CHECK_EQ_INT(ambs_measure_error(ambs_image_make(map, W, H, S), ambs_image_make(ref, W, H, 0),
            (ambs_error *)(void *)(map + 8)), AMBS_ERR_OVERLAP);
    }
    CHECK(same);
}

/* Two images side by side in one buffer (an atlas: each row's left half
   one, its right half the other) share no byte and are not refused: the
   ambient from the left half into the right is the ambient into a buffer
   of its own. One column more, and they meet. */
static void test_atlas_images(void)
{
    enum { W = 64, H = 24 };
    static unsigned char atlas[H][2 * W], depth[W * H], want[W * H];
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_ambient_plan plan;
    int y, same = 1;
    layered_depth(depth, W, H, 3u);
    for (y = 0; y < H; ++y) memcpy(atlas[y], depth + y * W, W);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(want, W, H, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(&atlas[0][0], W, H, 2 * W),
        ambs_image_make(&atlas[0][W], W, H, 2 * W)), AMBS_OK);
    for (y = 0; y < H; ++y) same &= memcmp(&atlas[y][W], want + y * W, W) == 0;
    CHECK(same);
    for (y = 0; y < H; ++y) memset(&atlas[y][W], 0xAB, W);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(&atlas[0][0], W, H, 2 * W),
        ambs_image_make(&atlas[0][W - 1], W, H, 2 * W)), AMBS_ERR_OVERLAP);
    for (y = 0; y < H; ++y) same &= untouched(&atlas[y][W], W);
    CHECK(same);
}

static void test_bad_composite_and_sprites(void)
{
    enum { W = 4, H = 2 };
    static unsigned char rgba[W * H * 4], amb[W * H], out[W * H * 4], depth[W * H];
    ambs_composite_params cp = ambs_composite_default();
    ambs_sprite s;
    memset(&s, 0, sizeof s);
    s.rgba = rgba;
    s.width = 2;
    s.height = 2;
#undef EXPECT_U8
#define EXPECT_U8(call, want)                                                      \
    do {                                                                           \
        memset(out, 0xAB, sizeof out);                                             \
        memset(depth, 0xAB, sizeof depth);                                         \
        CHECK_EQ_INT(call, want);                                                  \
        CHECK(untouched(out, sizeof out) && untouched(depth, sizeof depth));       \
    } while (0)
    cp.strength = 1.5f;
    EXPECT_U8(ambs_composite(&cp, ambs_image_make(rgba, W, H, 0), ambs_image_make(amb, W, H, 0),
        ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_STRENGTH);
    cp.strength = NAN;
    EXPECT_U8(ambs_composite(&cp, ambs_image_make(rgba, W, H, 0), ambs_image_make(amb, W, H, 0),
        ambs_image_make(out, W, H, 0)), AMBS_ERR_NOT_FINITE);
    cp.strength = 1.0f;
    EXPECT_U8(ambs_composite(NULL, ambs_image_make(rgba, W, H, 0), ambs_image_make(amb, W, H, 0),
        ambs_image_make(out, W, H, 0)), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_composite(&cp, ambs_image_make(rgba, W, H, W * 4 - 1), ambs_image_make(amb, W, H, 0),
        ambs_image_make(out, W, H, 0)), AMBS_ERR_BAD_STRIDE);
    EXPECT_U8(ambs_composite(&cp, ambs_image_make(rgba, W, H, 0), ambs_image_make(out + 3, W, H, 0),
        ambs_image_make(out, W, H, 0)), AMBS_ERR_OVERLAP);
    EXPECT_U8(ambs_composite(&cp, ambs_image_make(out, W, H, 0), ambs_image_make(amb, W, H, 0),
        ambs_image_make(out + 4, W, H, 0)), AMBS_ERR_OVERLAP);
    EXPECT_U8(ambs_draw_sprites(&s, 1, ambs_image_make(NULL, W, H, 0), ambs_image_make(NULL, W, H, 0)), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_draw_sprites(NULL, 1, ambs_image_make(out, W, H, 0), ambs_image_make(depth, W, H, 0)), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_draw_sprites(&s, -1, ambs_image_make(out, W, H, 0), ambs_image_make(depth, W, H, 0)), AMBS_ERR_BAD_SPRITE);
    EXPECT_U8(ambs_draw_sprites(&s, 1, ambs_image_make(out, W, H, 0), ambs_image_make(out + 2, W, H, 0)), AMBS_ERR_OVERLAP);
    EXPECT_U8(ambs_draw_sprites(&s, 1, ambs_image_make(out, 0, H, 0), ambs_image_make(depth, 0, H, 0)), AMBS_ERR_BAD_SIZE);
    {   /* a sprite whose pixels lie in a target it is drawn into */
        ambs_sprite inside = s;
        inside.rgba = out + 4 * W; /* the colour target's second row */
        EXPECT_U8(ambs_draw_sprites(&inside, 1, ambs_image_make(out, W, H, 0),
            ambs_image_make(depth, W, H, 0)), AMBS_ERR_OVERLAP);
        inside.rgba = out + 4 * W * H - 1; /* its last byte only */
        inside.width = inside.height = 1;
        EXPECT_U8(ambs_draw_sprites(&inside, 1, ambs_image_make(out, W, H, 0),
            ambs_image_make(depth, W, H, 0)), AMBS_ERR_OVERLAP);
        inside.rgba = depth; /* the depth target */
        EXPECT_U8(ambs_draw_sprites(&inside, 1, ambs_image_make(out, W, H, 0),
            ambs_image_make(depth, W, H, 0)), AMBS_ERR_OVERLAP);
        inside.rgba = out + 4 * W * (H - 1); /* just past a target of H - 1 rows: fine */
        CHECK_EQ_INT(ambs_draw_sprites(&inside, 1, ambs_image_make(out, W, H - 1, 0),
            ambs_image_make(NULL, W, H - 1, 0)), AMBS_OK);
    }
    {
        ambs_sprite two[2];
        two[0] = s;
        two[1] = s;
        two[1].width = 0; /* a bad sprite after a good one: still nothing drawn */
        EXPECT_U8(ambs_draw_sprites(two, 2, ambs_image_make(out, W, H, 0), ambs_image_make(depth, W, H, 0)), AMBS_ERR_BAD_SPRITE);
        two[1] = s;
        two[1].rgba = NULL;
        EXPECT_U8(ambs_draw_sprites(two, 2, ambs_image_make(out, W, H, 0), ambs_image_make(depth, W, H, 0)), AMBS_ERR_BAD_SPRITE);
        two[1] = s;
        two[1].stride = 7;
        EXPECT_U8(ambs_draw_sprites(two, 2, ambs_image_make(out, W, H, 0), ambs_image_make(depth, W, H, 0)), AMBS_ERR_BAD_SPRITE);
    }
}

/* Every call's images have one size (a half image AMBS_HALF_SIZE of it):
   an image one pixel wider or taller than the first is refused with
   AMBS_ERR_BAD_SIZE and nothing is written; an image without pixels is
   the pass's own business (draw_sprites skips it, its size from the
   other). */
static void test_image_sizes(void)
{
    enum { W = 9, H = 5, N = 16 * 8 * 4 };
    static unsigned char depth[N], rgba[N], amb[N], tmp[N], out[N], sprite[2 * 2 * 4];
    static float fdepth[N], ftmp[N], fout[N];
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_ambient_plan plan;
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan blur;
    ambs_composite_params cp = ambs_composite_default();
    ambs_error err;
    ambs_sprite s;
    const ambs_image d = ambs_image_make(depth, W, H, 16), c = ambs_image_make(rgba, W, H, 64);
    const ambs_image none = {NULL, 0, 0, 0};
    int k, bad = 0;
    memset(depth, 7, sizeof depth);
    memset(rgba, 200, sizeof rgba);
    memset(amb, 128, sizeof amb);
    memset(sprite, 255, sizeof sprite);
    memset(&s, 0, sizeof s);
    s.rgba = sprite;
    s.width = 2;
    s.height = 2;
    s.depth = 99;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
    for (k = 0; k < 2; ++k) { /* one pixel wider, then taller, than the first image */
        const int w = W + (k == 0), h = H + (k == 1);
        const ambs_image o8 = ambs_image_make(out, w, h, 16), o32 = ambs_image_make(out, w, h, 64);
        const ambs_image of = ambs_image_make(fout, w, h, 64), t8 = ambs_image_make(tmp, w, h, 16);
        const ambs_image hf = ambs_image_make(out, AMBS_HALF_SIZE(W) + (k == 0), AMBS_HALF_SIZE(H) + (k == 1), 16);
        const ambs_image fd = ambs_image_make(fdepth, W, H, 64), ft = ambs_image_make(ftmp, w, h, 64);
        ambs_result got[17];
        int i;
        memset(out, 0xAB, sizeof out);
        got[0] = ambs_ambient_u8(&plan, d, o8);
        got[1] = ambs_ambient_u8_reference(&plan, d, o8);
        got[2] = ambs_ambient_f32(&plan, fd, of);
        got[3] = ambs_ambient_f32_reference(&plan, fd, of);
        got[4] = ambs_blur_u8(&blur, d, none, ambs_image_make(tmp, W, H, 16), o8);
        got[5] = ambs_blur_u8(&blur, d, none, t8, ambs_image_make(out, W, H, 16));
        got[6] = ambs_blur_u8_reference(&blur, d, ambs_image_make(amb, w, h, 16), ambs_image_make(tmp, W, H, 16),
                                        ambs_image_make(out, W, H, 16));
        got[7] = ambs_blur_u8_h_rows(&blur, d, none, o8, 0, H);
        got[8] = ambs_blur_f32(&blur, fd, none, ft, of);
        got[9] = ambs_composite(&cp, c, ambs_image_make(amb, W, H, 16), o32);
        got[10] = ambs_composite_reference(&cp, c, ambs_image_make(amb, w, h, 16), ambs_image_make(out, W, H, 64));
        got[11] = ambs_draw_sprites(&s, 1, o32, d);
        got[12] = ambs_downsample_u8(d, hf);
        got[13] = ambs_upsample_u8(hf, d, ambs_image_make(tmp, W, H, 16));
        got[14] = ambs_upsample_u8(ambs_image_make(amb, AMBS_HALF_SIZE(W), AMBS_HALF_SIZE(H), 16), d, o8);
        got[15] = ambs_measure_error(o8, fd, &err);
        got[16] = ambs_ambient_converged(&ap, d, of);
        for (i = 0; i < 17; ++i)
            if (got[i] != AMBS_ERR_BAD_SIZE) {
                printf("  call %d (k %d): %s\n", i, k, ambs_result_string(got[i]));
                ++bad;
            }
        CHECK(untouched(out, sizeof out));
    }
    CHECK_EQ_INT(bad, 0);
    /* the same sizes are fine; draw_sprites with no colour takes the depth's size */
    CHECK_EQ_INT(ambs_ambient_u8(&plan, d, ambs_image_make(out, W, H, 16)), AMBS_OK);
    CHECK_EQ_INT(ambs_draw_sprites(&s, 1, none, d), AMBS_OK);
    CHECK_EQ_INT(depth[16 + 1], 99);
    CHECK_EQ_INT(depth[16 * (H - 1)], 7);
    CHECK_EQ_INT(ambs_draw_sprites(&s, 1, c, none), AMBS_OK);
    CHECK_EQ_INT(ambs_draw_sprites(&s, 1, none, none), AMBS_ERR_NULL_POINTER);
}
