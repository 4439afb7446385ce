/* tests/cpu/shade.c - part of test_cpu.c (one program: tests/test_cpu.c
   includes every part, then runs the tests in main): the fused call against
   the passes, and its errors. */

/* ---- the fused call ----------------------------------------------------------- */

/* ambs_shade against the three calls one by one: every band size (1, 2, 7,
   the default, larger than the image), row splits, depth-aware and plain,
   OVER onto what out holds, in place (out = colour), odd strides; an odd
   width, and one of whole vectors (128), whose band maps at the scratch's
   odd addresses have the vertical blur's second block start at the first
   aligned address (ambs__v_block_lead). */
static void shade_matches_passes(const int W)
{
    enum { WMAX = 128, H = 61 };
    static const int bands[] = {1, 2, 7, 0, 500};
    static unsigned char depth[WMAX * H], colour[(WMAX + 3) * 4 * H], raw[WMAX * H], tmp[WMAX * H], blurred[WMAX * H];
    static unsigned char want[(WMAX + 3) * 4 * H], got[(WMAX + 3) * 4 * H], scratch[SHADE_SCRATCH(500 + 2 * 64, WMAX) + 64];
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_blur_params bp = ambs_blur_default();
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    ambs_composite_params cp = ambs_composite_default();
    ambs_shade_desc d;
    const int cs = (W + 3) * 4;
    size_t b;
    int i, mode, bad = 0;
    layered_depth(depth, W, H, 5u);
    for (i = 0; i < cs * H; ++i) colour[i] = (unsigned char)hash2((unsigned)i, 3u);
    for (mode = 0; mode < 6; ++mode) { /* 4, 5: the blur off (sigma 0), or so narrow that it is a copy */
        bp.depth_aware = mode & 1;
        bp.sigma = mode == 3 ? 6.0f : mode == 4 ? 0.0f : mode == 5 ? 0.01f : 2.0f;
        cp.blend = mode == 2 ? AMBS_BLEND_OVER : AMBS_BLEND_REPLACE;
        ap.layer_spacing = mode == 3 ? 37 : 4;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(raw, W, H, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8_reference(&blur, ambs_image_make(raw, W, H, 0),
            ambs_image_make(depth, W, H, 0), ambs_image_make(tmp, W, H, 0), ambs_image_make(blurred, W, H, 0)), AMBS_OK);
        for (i = 0; i < cs * H; ++i) want[i] = (unsigned char)(i * 7); /* what out held before */
        CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(colour, W, H, cs), ambs_image_make(blurred, W, H, 0),
            ambs_image_make(want, W, H, cs)), AMBS_OK);
        for (b = 0; b < sizeof bands / sizeof bands[0]; ++b) {
            int split;
            /* exactly the size asked, at an odd address too (the ambient's state inside it is aligned) */
            d = shade_desc(depth, colour, got, W, H, &plan, &blur, scratch + b, ambs_shade_scratch_size(&blur, W,
                bands[b]));
            d.colour_stride = d.out_stride = cs;
            d.composite = &cp;
            d.band_rows = bands[b];
            CHECK(d.scratch_size > 0 && d.scratch_size + b <= sizeof scratch);
            for (split = 0; split <= H; split += 20) {
                for (i = 0; i < cs * H; ++i) got[i] = (unsigned char)(i * 7);
                CHECK_EQ_INT(ambs_shade_rows(&d, 0, split), AMBS_OK);
                CHECK_EQ_INT(ambs_shade_rows(&d, split, H), AMBS_OK);
                for (i = 0; i < H; ++i) bad += memcmp(got + i * cs, want + i * cs, (size_t)W * 4) != 0;
            }
        }
    }
    CHECK_EQ_INT(bad, 0);
    /* in place, and every default (seed plan, sigma 2, default composite) */
    {
        static unsigned char inplace[WMAX * 4 * H];
        ambs_ambient_params dap = ambs_ambient_default();
        ambs_blur_params dbp = ambs_blur_default();
        memcpy(inplace, colour, (size_t)W * 4 * H);
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &dap), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &dbp), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(raw, W, H, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(raw, W, H, 0), ambs_image_make(depth, W, H, 0),
            ambs_image_make(tmp, W, H, 0), ambs_image_make(blurred, W, H, 0)), AMBS_OK);
        cp = ambs_composite_default();
        CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(colour, W, H, cs), ambs_image_make(blurred, W, H, 0),
            ambs_image_make(want, W, H, 0)), AMBS_OK);
        d = shade_desc(depth, inplace, inplace, W, H, NULL, NULL, scratch, sizeof scratch);
        for (i = 0; i < H; ++i) memcpy(inplace + i * W * 4, colour + i * cs, (size_t)W * 4);
        CHECK_EQ_INT(ambs_shade(&d), AMBS_OK);
        CHECK(memcmp(inplace, want, (size_t)W * 4 * H) == 0);
    }
}

static void test_shade_matches_passes(void)
{
    shade_matches_passes(97);
    shade_matches_passes(128);
}

/* Rows all 255 (a frame's sky): the fused call tests each raw row once
   and knows the blur and the composite of such rows without reading
   them. One shaded row (a tap one row down, onto a strip 8 levels
   nearer) or two, at every row, every band size against it, through a box
   blur (its farthest tap weighs as much as its centre: a row taken for
   all 255 one row too far shows), plain and depth-aware, replacing and
   over what out held (whose composite reads every row), against the
   passes one by one. */
static void test_shade_unshaded_rows(void)
{
    enum { W = 70, H = 40 };
    static const int bands[] = {1, 2, 3, 5, 8, 0};
    static unsigned char depth[W * H], colour[W * 4 * H], raw[W * H], tmp[W * H], blurred[W * H];
    static unsigned char want[W * 4 * H], got[W * 4 * H], scratch[SHADE_SCRATCH(64 + 2 * 64, W)];
    const ambs_ambient_plan plan = one_offset_plan(1, 0.0f, 1.0f);
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan blur;
    ambs_composite_params cp = ambs_composite_default();
    ambs_shade_desc d;
    int i, x, y, mode, b, strips, bad = 0, shaded_rows = 0;
    for (i = 0; i < W * 4 * H; ++i) colour[i] = (unsigned char)hash2((unsigned)i, 9u);
    bp.shape = AMBS_BLUR_BOX;
    for (mode = 0; mode < 8; ++mode) {
        bp.depth_aware = mode & 1;
        strips = 1 + (mode >> 1 & 1);
        cp.blend = mode >> 2 ? AMBS_BLEND_OVER : AMBS_BLEND_REPLACE;
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        CHECK(blur.radius > 0 && blur.weight[0] > 9000); /* 65536 / 7 a tap */
        for (y = 0; y < H; ++y) {
            memset(depth, 10, sizeof depth);
            for (i = 0; i < strips; ++i)
                for (x = 20; x < 40; ++x) depth[((y + 17 * i) % H) * W + x] = 18;
            CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(raw, W, H, 0)), AMBS_OK);
            for (i = 0; i < W * H; i += W) shaded_rows += !ambs__unshaded_bytes(raw + i, W);
            CHECK_EQ_INT(ambs_blur_u8_reference(&blur, ambs_image_make(raw, W, H, 0), ambs_image_make(depth, W, H, 0),
                                                ambs_image_make(tmp, W, H, 0), ambs_image_make(blurred, W, H, 0)), AMBS_OK);
            for (i = 0; i < W * 4 * H; ++i) want[i] = (unsigned char)(i * 7); /* what out held before */
            CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(colour, W, H, 0), ambs_image_make(blurred, W, H, 0),
                                        ambs_image_make(want, W, H, 0)), AMBS_OK);
            for (b = 0; b < (int)(sizeof bands / sizeof bands[0]); ++b) {
                d = shade_desc(depth, colour, got, W, H, &plan, &blur, scratch, ambs_shade_scratch_size(&blur, W, bands[b]));
                d.band_rows = bands[b];
                d.composite = &cp;
                CHECK(d.scratch_size > 0 && d.scratch_size <= sizeof scratch);
                for (i = 0; i < W * 4 * H; ++i) got[i] = (unsigned char)(i * 7);
                CHECK_EQ_INT(ambs_shade_rows(&d, 0, y / 2), AMBS_OK); /* two calls: the second starts mid-frame */
                CHECK_EQ_INT(ambs_shade_rows(&d, y / 2, H), AMBS_OK);
                bad += memcmp(got, want, sizeof got) != 0;
            }
        }
    }
    CHECK_EQ_INT(bad, 0);
    /* the case meant: one shaded row a strip (the row above it; none above row 0) */
    CHECK_EQ_INT(shaded_rows, 4 * (H - 1) + 4 * (2 * H - 2));
}

/* Bad descriptions: a named error and nothing written. */
static void test_shade_errors(void)
{
    enum { W = 20, H = 10 };
    static unsigned char depth[W * H], colour[W * H * 4], out[W * H * 4], scratch[SHADE_SCRATCH(64 + 2 * 6, W)];
    ambs_shade_desc d;
    ambs_composite_params cp = ambs_composite_default();
    memset(depth, 50, sizeof depth);
    memset(out, 0xAB, sizeof out);
    d = shade_desc(depth, colour, out, W, H, NULL, NULL, scratch, 10);
    CHECK_EQ_INT(ambs_shade(NULL), AMBS_ERR_NULL_POINTER);
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_SCRATCH_TOO_SMALL);
    d.scratch_size = ambs_shade_scratch_size(NULL, W, 0);
    CHECK(d.scratch_size > 0 && d.scratch_size <= sizeof scratch);
    d.height = 0;
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_BAD_SIZE);
    d.height = H;
    d.band_rows = -1;
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_BAD_ARGUMENT);
    d.band_rows = 0;
    d.out = colour + 4; /* overlaps colour, not the same image */
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_OVERLAP);
    d.out = out;
    d.scratch = out;
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_OVERLAP);
    d.scratch = scratch;
    cp.strength = 0.0f;
    d.composite = &cp;
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_BAD_STRENGTH);
    d.composite = NULL;
    {   /* a half-resolution plan's offsets are for the half-size map */
        ambs_ambient_params ap = ambs_ambient_default();
        ambs_ambient_plan half;
        ap.half_resolution = 1;
        CHECK_EQ_INT(ambs_ambient_plan_init(&half, &ap), AMBS_OK);
        d.ambient = &half;
        CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_HALF_RESOLUTION);
        d.ambient = NULL;
    }
    CHECK_EQ_INT(ambs_shade_rows(&d, 3, 2), AMBS_ERR_BAD_ROWS);
    d.scratch_size = ambs_shade_scratch_size(NULL, W, 0) - 1; /* one byte short */
    CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_SCRATCH_TOO_SMALL);
    {   /* an identity plan of any radius is a copy: no halo rows, and its size exact too */
        ambs_blur_plan copy;
        memset(&copy, 0, sizeof copy);
        copy.radius = 3;
        copy.weight[3] = 65536;
        d.blur = &copy;
        d.scratch_size = ambs_shade_scratch_size(&copy, W, 0);
        CHECK(d.scratch_size > 0 && d.scratch_size < ambs_shade_scratch_size(NULL, W, 0));
        --d.scratch_size;
        CHECK_EQ_INT(ambs_shade(&d), AMBS_ERR_SCRATCH_TOO_SMALL);
        ++d.scratch_size;
        CHECK(untouched(out, sizeof out));
        CHECK_EQ_INT(ambs_shade(&d), AMBS_OK);
        d.blur = NULL;
        d.scratch_size = ambs_shade_scratch_size(NULL, W, 0);
    }
    CHECK_EQ_INT(ambs_shade(&d), AMBS_OK);
    CHECK_EQ_INT(ambs_shade_scratch_size(NULL, 0, 0), 0);
}
