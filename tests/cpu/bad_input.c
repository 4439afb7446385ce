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
    EXPECT_U8(ambs_ambient_u8(NULL, depth, W, H, 0, out, 0), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_ambient_u8(&plan, NULL, W, H, 0, out, 0), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, W, H, 0, NULL, 0), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, 0, H, 0, out, 0), AMBS_ERR_BAD_SIZE);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, W, -1, 0, out, 0), AMBS_ERR_BAD_SIZE);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, AMBSHADOW_MAX_DIMENSION + 1, 1, 0, out, 0), AMBS_ERR_BAD_SIZE);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, INT_MAX, INT_MAX, 0, out, 0), AMBS_ERR_BAD_SIZE);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, W, H, W - 1, out, 0), AMBS_ERR_BAD_STRIDE);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, W, H, -W, out, 0), AMBS_ERR_BAD_STRIDE);
    EXPECT_U8(ambs_ambient_u8(&plan, depth, W, H, 0, out, -1), AMBS_ERR_BAD_STRIDE);
    EXPECT_U8(ambs_ambient_u8(&plan, top, 100, 1, 0, out, 0), AMBS_ERR_TOO_LARGE);
    EXPECT_U8(ambs_ambient_u8_rows(&plan, depth, W, H, 0, out, 0, 2, 1), AMBS_ERR_BAD_ROWS);
    EXPECT_U8(ambs_ambient_u8_rows(&plan, depth, W, H, 0, out, 0, -1, 1), AMBS_ERR_BAD_ROWS);
    EXPECT_U8(ambs_ambient_u8_rows(&plan, depth, W, H, 0, out, 0, 0, H + 1), AMBS_ERR_BAD_ROWS);
    EXPECT_U8(ambs_ambient_u8(&plan, out, W, H, 0, out + W, 0), AMBS_ERR_OVERLAP);
    {
        /* plans are caller-owned structs: a corrupted one is refused */
        ambs_ambient_plan broken = plan;
        broken.count = 0;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_SAMPLE_COUNT);
        broken = plan;
        broken.dx[3] = INT_MAX;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_OFFSET);
        EXPECT_U8(ambs_ambient_u8_reference_rows(&broken, depth, W, H, 0, out, 0, 0, H), AMBS_ERR_BAD_OFFSET);
        broken = plan;
        broken.level_min = 0;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.level_max = 256;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.layer_spacing = 0;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_LAYER_SPACING);
        broken.layer_spacing = 256;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_LAYER_SPACING);
        broken = plan;
        broken.cutoff_q = -1;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
        /* the hostile trial's case: cutoff_q below what level_max implies
           (the vector path said 255, the reference a wrapped 239) */
        broken = plan;
        broken.cutoff_q = 100;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
        EXPECT_U8(ambs_ambient_u8_reference_rows(&broken, depth, W, H, 0, out, 0, 0, H), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.depth_scale = 2.0f;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.tap_weight = 0.5f;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.threshold = NAN;
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_NOT_FINITE);
        broken = plan;
        broken.cutoff = 0.5f; /* a new cutoff without its derived fields */
        EXPECT_U8(ambs_ambient_u8(&broken, depth, W, H, 0, out, 0), AMBS_ERR_BAD_PLAN);
    }
    /* float: alignment of the pointer and of the stride */
    CHECK_EQ_INT(ambs_ambient_f32(&plan, (const float *)(const void *)((const char *)fbuf + 1), W, H,
                                  0, fout, 0), AMBS_ERR_MISALIGNED);
    CHECK_EQ_INT(ambs_ambient_f32(&plan, fbuf, W, H, W * 4 + 2, fout, 0), AMBS_ERR_BAD_STRIDE);
    CHECK_EQ_INT(ambs_ambient_f32(&plan, fbuf, W, H, 0, fbuf + 1, 0), AMBS_ERR_OVERLAP);
    CHECK_EQ_INT(ambs_ambient_f32(&plan, fbuf, W, H, 0, fout, W * 4), AMBS_OK);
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
    EXPECT_BLUR(ambs_blur_u8(&plan, src, W, H, 0, NULL, 0, tmp, 0, out, 0), AMBS_ERR_NULL_POINTER);
    EXPECT_BLUR(ambs_blur_u8(&plan, src, W, H, 0, depth, 0, NULL, 0, out, 0), AMBS_ERR_NULL_POINTER);
    EXPECT_BLUR(ambs_blur_u8(&plan, src, W, H, 0, depth, 0, tmp, 0, tmp, 0), AMBS_ERR_OVERLAP);
    EXPECT_BLUR(ambs_blur_u8(&plan, tmp, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_ERR_OVERLAP);
    EXPECT_BLUR(ambs_blur_u8(&plan, src, W, H, 0, out, 0, tmp, 0, out, 0), AMBS_ERR_OVERLAP);
    EXPECT_BLUR(ambs_blur_u8(&plan, src, W, H, 0, depth, 3, tmp, 0, out, 0), AMBS_ERR_BAD_STRIDE);
    EXPECT_BLUR(ambs_blur_u8_h_rows(&plan, src, W, H, 0, depth, 0, out, 0, 3, 2), AMBS_ERR_BAD_ROWS);
    EXPECT_BLUR(ambs_blur_u8_v_rows(NULL, src, W, H, 0, depth, 0, out, 0, 0, H), AMBS_ERR_NULL_POINTER);
    {
        ambs_blur_plan broken = plan;
        broken.weight[0] += 1; /* no longer sums to 65536 */
        EXPECT_BLUR(ambs_blur_u8(&broken, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.weight[0] = -broken.weight[0];
        broken.weight[1] += 2 * plan.weight[0];
        EXPECT_BLUR(ambs_blur_u8_reference(&broken, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.radius = AMBS_MAX_BLUR_RADIUS + 1;
        EXPECT_BLUR(ambs_blur_u8_h_rows(&broken, src, W, H, 0, depth, 0, out, 0, 0, H), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.tolerance_levels = -1;
        EXPECT_BLUR(ambs_blur_u8_v_rows(&broken, src, W, H, 0, depth, 0, out, 0, 0, H), AMBS_ERR_BAD_PLAN);
        broken = plan;
        broken.depth_aware = 2;
        EXPECT_BLUR(ambs_blur_u8(&broken, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_ERR_BAD_PLAN);
        /* the hostile trial's SIGFPE: a depth-aware plan whose centre
           weighs 0, on a pixel whose every other tap crosses a depth edge */
        memset(&broken, 0, sizeof broken);
        broken.radius = 1;
        broken.weight[0] = broken.weight[2] = 32768;
        broken.depth_aware = 1;
        memset(depth, 0, sizeof depth);
        depth[1] = 200;
        EXPECT_BLUR(ambs_blur_u8(&broken, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_ERR_BAD_PLAN);
        EXPECT_BLUR(ambs_blur_u8_reference(&broken, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_ERR_BAD_PLAN);
        EXPECT_BLUR(ambs_blur_u8_h_rows(&broken, src, W, H, 0, depth, 0, out, 0, 0, H), AMBS_ERR_BAD_PLAN);
        broken.depth_aware = 0; /* the plain blur has no division: allowed */
        CHECK_EQ_INT(ambs_blur_u8(&broken, src, W, H, 0, depth, 0, tmp, 0, out, 0), AMBS_OK);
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
    CHECK_EQ_INT(ambs_ambient_u8(&plan, depth, W, H, 0, want.b, 0), AMBS_OK);
    memcpy(out.b, &plan, sizeof plan);
    CHECK_EQ_INT(ambs_ambient_u8((const ambs_ambient_plan *)(const void *)out.b, depth, W, H, 0, out.b, 0), AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H) == 0);
    memcpy(out.b, &plan, sizeof plan);
    CHECK_EQ_INT(ambs_ambient_u8_reference_rows((const ambs_ambient_plan *)(const void *)out.b, depth, W, H, 0, out.b, 0, 0, H),
                 AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H) == 0);
    /* the blur plan inside the blur's output, and inside its tmp */
    CHECK_EQ_INT(ambs_blur_u8(&blur, depth, W, H, 0, NULL, 0, tmp, 0, want.b, 0), AMBS_OK);
    memcpy(out.b, &blur, sizeof blur);
    CHECK_EQ_INT(ambs_blur_u8((const ambs_blur_plan *)(const void *)out.b, depth, W, H, 0, NULL, 0, tmp, 0, out.b, 0), AMBS_OK);
    CHECK(memcmp(out.b, want.b, W * H) == 0);
    /* the composite's params and the fused call's desc inside its output */
    CHECK_EQ_INT(ambs_composite(&cp, colour, W, H, 0, depth, 0, want.b, 0), AMBS_OK);
    memcpy(out.b, &cp, sizeof cp);
    CHECK_EQ_INT(ambs_composite((const ambs_composite_params *)(const void *)out.b, colour, W, H, 0, depth, 0, out.b, 0), AMBS_OK);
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
        CHECK_EQ_INT(ambs_draw_sprites(out.b, 0, NULL, 0, W, H, s, 2), AMBS_ERR_OVERLAP);
    }
    free(out.b);
    free(want.b);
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
    EXPECT_U8(ambs_composite(&cp, rgba, W, H, 0, amb, 0, out, 0), AMBS_ERR_BAD_STRENGTH);
    cp.strength = NAN;
    EXPECT_U8(ambs_composite(&cp, rgba, W, H, 0, amb, 0, out, 0), AMBS_ERR_NOT_FINITE);
    cp.strength = 1.0f;
    EXPECT_U8(ambs_composite(NULL, rgba, W, H, 0, amb, 0, out, 0), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_composite(&cp, rgba, W, H, W * 4 - 1, amb, 0, out, 0), AMBS_ERR_BAD_STRIDE);
    EXPECT_U8(ambs_composite(&cp, rgba, W, H, 0, out + 3, 0, out, 0), AMBS_ERR_OVERLAP);
    EXPECT_U8(ambs_composite(&cp, out, W, H, 0, amb, 0, out + 4, 0), AMBS_ERR_OVERLAP);
    EXPECT_U8(ambs_draw_sprites(NULL, 0, NULL, 0, W, H, &s, 1), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, NULL, 1), AMBS_ERR_NULL_POINTER);
    EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, &s, -1), AMBS_ERR_BAD_SPRITE);
    EXPECT_U8(ambs_draw_sprites(out, 0, out + 2, 0, W, H, &s, 1), AMBS_ERR_OVERLAP);
    EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, 0, H, &s, 1), AMBS_ERR_BAD_SIZE);
    {   /* a sprite whose pixels lie in a target it is drawn into */
        ambs_sprite inside = s;
        inside.rgba = out + 4 * W; /* the colour target's second row */
        EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, &inside, 1), AMBS_ERR_OVERLAP);
        inside.rgba = out + 4 * W * H - 1; /* its last byte only */
        inside.width = inside.height = 1;
        EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, &inside, 1), AMBS_ERR_OVERLAP);
        inside.rgba = depth; /* the depth target */
        EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, &inside, 1), AMBS_ERR_OVERLAP);
        inside.rgba = out + 4 * W * (H - 1); /* just past a target of H - 1 rows: fine */
        CHECK_EQ_INT(ambs_draw_sprites(out, 0, NULL, 0, W, H - 1, &inside, 1), AMBS_OK);
    }
    {
        ambs_sprite two[2];
        two[0] = s;
        two[1] = s;
        two[1].width = 0; /* a bad sprite after a good one: still nothing drawn */
        EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, two, 2), AMBS_ERR_BAD_SPRITE);
        two[1] = s;
        two[1].rgba = NULL;
        EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, two, 2), AMBS_ERR_BAD_SPRITE);
        two[1] = s;
        two[1].stride = 7;
        EXPECT_U8(ambs_draw_sprites(out, 0, depth, 0, W, H, two, 2), AMBS_ERR_BAD_SPRITE);
    }
}
