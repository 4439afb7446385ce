/* tests/cpu/blur.c - part of test_cpu.c (one program: tests/test_cpu.c
   includes every part, then runs the tests in main): the blur: weights, hand
   cases, depth-aware, strides, ties, the fast path against the reference and
   its hard cases. */

/* ---- blur ----------------------------------------------------------------------------- */

static void test_blur_weights(void)
{
    static const float sigmas[] = {0.0f, 0.01f, 0.3f, 0.5f, 1.0f, 1.5f, 2.0f, 3.3f, 7.0f, 21.3f};
    size_t i;
    for (i = 0; i < sizeof sigmas / sizeof sigmas[0]; ++i) {
        ambs_blur_params bp = ambs_blur_default();
        ambs_blur_plan plan;
        double total = 0, s = sigmas[i];
        int k, sum = 0, r;
        bp.sigma = sigmas[i];
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        r = plan.radius;
        CHECK_EQ_INT(r, (int)ceil(3.0 * s));
        for (k = -r; k <= r; ++k) {
            sum += plan.weight[k + r];
            CHECK_EQ_INT(plan.weight[k + r], plan.weight[r - k]);
            if (k > 0) CHECK(plan.weight[k + r] <= plan.weight[k + r - 1]);
            if (r) total += exp(-(double)k * k / (2 * s * s));
        }
        CHECK_EQ_INT(sum, 65536);
        for (k = 1; k <= r; ++k) /* off-centre weights: plain rounding */
            CHECK(fabs(plan.weight[k + r] - exp(-(double)k * k / (2 * s * s)) / total * 65536) <= 0.5);
    }
}

static void test_blur_hand(void)
{
    /* sigma 0.3f: R = 1, q = {251, 65034, 251} (the centre takes the 1 the
       rounding lost). Impulse 255: sides 255*251/65536 = 0.98 -> 1, centre
       255*65034/65536 = 253.05 -> 253. Edge pixel 255 of {255, 0, 0}: the
       clamped left tap is 255 again: 255*65285/65536 = 254.02 -> 254. */
    static const unsigned char impulse[5] = {0, 0, 255, 0, 0}, edge[3] = {255, 0, 0};
    unsigned char tmp[5], out[5];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    bp.sigma = 0.3f;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    CHECK_EQ_INT(plan.radius, 1);
    CHECK_EQ_INT(plan.weight[0], 251);
    CHECK_EQ_INT(plan.weight[1], 65034);
    CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(impulse, 5, 1, 0), ambs_image_make(NULL, 5, 1, 0),
        ambs_image_make(tmp, 5, 1, 0), ambs_image_make(out, 5, 1, 0)), AMBS_OK);
    CHECK(out[0] == 0 && out[1] == 1 && out[2] == 253 && out[3] == 1 && out[4] == 0);
    CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(edge, 3, 1, 0), ambs_image_make(NULL, 3, 1, 0),
        ambs_image_make(tmp, 3, 1, 0), ambs_image_make(out, 3, 1, 0)), AMBS_OK);
    CHECK_EQ_INT(out[0], 254);
    /* The vertical pass does the same down a column. */
    CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(impulse, 1, 5, 0), ambs_image_make(NULL, 1, 5, 0),
        ambs_image_make(tmp, 1, 5, 0), ambs_image_make(out, 1, 5, 0)), AMBS_OK);
    CHECK(out[0] == 0 && out[1] == 1 && out[2] == 253 && out[3] == 1 && out[4] == 0);
}

static void test_blur_constant_and_identity(void)
{
    enum { W = 19, H = 11 };
    unsigned char src[W * H], tmp[W * H], out[W * H];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    int i, v;
    for (v = 0; v < 256; v += 51) {
        memset(src, v, sizeof src);
        bp.sigma = v == 255 ? 21.3f : 5.0f; /* the largest radius: 255 * 65536 sums */
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(NULL, W, H, 0),
            ambs_image_make(tmp, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_OK);
        for (i = 0; i < W * H; ++i) CHECK_EQ_INT(out[i], v);
    }
    for (i = 0; i < W * H; ++i) src[i] = (unsigned char)hash2((unsigned)i, 3);
    /* sigma 0, and sigma 0.01 (radius 1, weights 0, 65536, 0), plain and
       depth-aware: the identity, as one copy (tmp never written), in both
       passes alone and in rows with strides */
    for (v = 0; v < 4; ++v) {
        unsigned char depth[W * H], wide[2 * W * H];
        for (i = 0; i < W * H; ++i) depth[i] = (unsigned char)hash2((unsigned)i, 9);
        bp.sigma = v & 1 ? 0.01f : 0.0f;
        bp.depth_aware = v >> 1;
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        CHECK_EQ_INT(plan.weight[plan.radius], 65536);
        memset(tmp, 0xAB, sizeof tmp);
        CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
            ambs_image_make(tmp, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_OK);
        CHECK(memcmp(src, out, sizeof src) == 0 && untouched(tmp, sizeof tmp));
        memset(out, 0, sizeof out);
        CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, ambs_image_make(src, W, H, 0),
            ambs_image_make(depth, W, H, 0), ambs_image_make(out, W, H, 0), 2, 7), AMBS_OK);
        CHECK(memcmp(src + 2 * W, out + 2 * W, 5 * W) == 0 && out[0] == 0 && out[7 * W] == 0);
        memset(wide, 0xAB, sizeof wide);
        CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, ambs_image_make(src, W, H, 0),
            ambs_image_make(depth, W, H, 0), ambs_image_make(wide, W, H, 2 * W), 0, H), AMBS_OK);
        for (i = 0; i < H; ++i)
            CHECK(memcmp(wide + 2 * W * i, src + W * i, W) == 0 && untouched(wide + 2 * W * i + W, W));
    }
}

static void test_blur_depth_aware(void)
{
    enum { W = 12, H = 3 };
    unsigned char amb[W * H], depth[W * H], tmp[W * H], plain[W * H], aware[W * H];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    int x, y;
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) {
            amb[y * W + x] = x < 6 ? 100 : 200;
            depth[y * W + x] = x < 6 ? 10 : 50;
        }
    bp.sigma = 1.0f;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(amb, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(plain, W, H, 0)), AMBS_OK);
    CHECK(plain[5] > 100 && plain[6] < 200); /* the plain blur bleeds across */
    bp.depth_aware = 1;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    CHECK_EQ_INT(plan.tolerance_levels, 2);
    CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(amb, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(aware, W, H, 0)), AMBS_OK);
    CHECK(memcmp(aware, amb, sizeof amb) == 0); /* each side keeps its value */
    /* Within tolerance (2 levels) every tap counts: the plain blur's bytes. */
    for (x = 0; x < W * H; ++x) depth[x] = (unsigned char)(10 + (x % W >= 6) * 2);
    CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(amb, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(aware, W, H, 0)), AMBS_OK);
    CHECK(memcmp(aware, plain, sizeof amb) == 0);
    CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(amb, W, H, 0), ambs_image_make(NULL, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(aware, W, H, 0)),
                 AMBS_ERR_NULL_POINTER);
}

/* The float blur (ambs_blur_f32), depth-aware: each pass the kept taps'
   weighted sum over their weights, transcribed here in double; a hand case
   (each side of an edge keeps its value exactly); one depth level gives the
   plain float blur; within two roundings of the 8-bit blur; its errors. */
static void test_blur_f32_depth_aware(void)
{
    enum { W = 37, H = 23 };
    static float src[W * H], tmp[W * H], got[W * H], want[W * H], plain[W * H], pass1[W * H];
    static unsigned char amb[W * H], depth[W * H], level[W * H], t8[W * H], b8[W * H];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan, plain_plan;
    int i, x, y, k, pass;
    bp.sigma = 1.5f;
    CHECK_EQ_INT(ambs_blur_plan_init(&plain_plan, &bp), AMBS_OK);
    bp.depth_aware = 1;
    bp.depth_tolerance = 3.0f / 255.0f;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    CHECK_EQ_INT(plan.tolerance_levels, 3);
    /* an edge: 100 at depth 10 left of x = 18, 200 at depth 50 right of it */
    for (i = 0; i < W * H; ++i) {
        src[i] = i % W < 18 ? 100.0f : 200.0f;
        depth[i] = (unsigned char)(i % W < 18 ? 10 : 50);
    }
    CHECK_EQ_INT(ambs_blur_f32(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_OK);
    for (i = 0; i < W * H; ++i) CHECK(got[i] == src[i]);
    /* random values over a few depths 0..9 apart (some within the tolerance, some not) */
    for (i = 0; i < W * H; ++i) {
        amb[i] = (unsigned char)hash2((unsigned)i, 11u);
        src[i] = (float)amb[i];
        depth[i] = (unsigned char)(100 + 3 * (int)(hash2((unsigned)(i / 5), 12u) % 4));
        level[i] = 77;
    }
    for (pass = 0; pass < 2; ++pass) {
        const float *in = pass ? pass1 : src;
        float *to = pass ? want : pass1;
        for (y = 0; y < H; ++y)
            for (x = 0; x < W; ++x) {
                double sum = 0.0, q = 0.0;
                for (k = -plan.radius; k <= plan.radius; ++k) {
                    int tx = pass ? x : x + k, ty = pass ? y + k : y;
                    tx = tx < 0 ? 0 : tx >= W ? W - 1 : tx;
                    ty = ty < 0 ? 0 : ty >= H ? H - 1 : ty;
                    if (abs(depth[ty * W + tx] - depth[y * W + x]) > 3) continue;
                    sum += plan.weight[k + plan.radius] * (double)in[ty * W + tx];
                    q += plan.weight[k + plan.radius];
                }
                to[y * W + x] = (float)(sum / q);
            }
    }
    CHECK_EQ_INT(ambs_blur_f32(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_OK);
    CHECK(memcmp(got, want, sizeof got) == 0);
    { /* every image with its own stride (floats FS apart, the depth DS): the packed run's floats */
        enum { FS = W + 3, DS = W + 5 };
        static float src_s[FS * H], tmp_s[(FS + 1) * H], got_s[(FS + 2) * H];
        static unsigned char depth_s[DS * H];
        for (y = 0; y < H; ++y) {
            memcpy(src_s + y * FS, src + y * W, W * sizeof(float));
            memcpy(depth_s + y * DS, depth + y * W, W);
        }
        CHECK_EQ_INT(ambs_blur_f32(&plan, ambs_image_make(src_s, W, H, FS * 4), ambs_image_make(depth_s, W, H, DS),
            ambs_image_make(tmp_s, W, H, (FS + 1) * 4), ambs_image_make(got_s, W, H, (FS + 2) * 4)), AMBS_OK);
        for (y = 0; y < H; ++y) CHECK(memcmp(got_s + y * (FS + 2), want + y * W, W * sizeof(float)) == 0);
    }
    CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(amb, W, H, 0), ambs_image_make(depth, W, H, 0),
        ambs_image_make(t8, W, H, 0), ambs_image_make(b8, W, H, 0)), AMBS_OK);
    for (i = 0; i < W * H; ++i) CHECK(fabs(got[i] - b8[i]) <= 1.0); /* two roundings */
    CHECK_EQ_INT(ambs_blur_f32(&plain_plan, ambs_image_make(src, W, H, 0), ambs_image_make(NULL, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(plain, W, H, 0)), AMBS_OK);
    CHECK(memcmp(got, plain, sizeof got) != 0); /* the edges drop taps */
    CHECK_EQ_INT(ambs_blur_f32(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(level, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_OK);
    CHECK(memcmp(got, plain, sizeof got) == 0); /* one level: every tap kept */
    /* a depth-aware plan needs the depth, of the map's size, apart from tmp and dst */
    CHECK_EQ_INT(ambs_blur_f32(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(NULL, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_ERR_NULL_POINTER);
    CHECK_EQ_INT(ambs_blur_f32(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W - 1, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_ERR_BAD_SIZE);
    CHECK_EQ_INT(ambs_blur_f32(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(got, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_ERR_OVERLAP);
    CHECK_EQ_INT(ambs_blur_f32(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(tmp, W, H, 0),
        ambs_image_make(tmp, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_ERR_OVERLAP);
}

/* Every buffer of the blur with its own stride: the bytes of the packed run. */
static void test_blur_strides(void)
{
    enum { W = 13, H = 11 };
    static unsigned char amb[W * H], depth[W * H], tmp[W * H], want[W * H];
    static unsigned char amb_s[H * 17], depth_s[H * 29], tmp_s[H * 19], out_s[H * 23];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    int x, y, aware;
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) {
            amb[y * W + x] = amb_s[y * 17 + x] = (unsigned char)hash2((unsigned)x, (unsigned)y);
            depth[y * W + x] = depth_s[y * 29 + x] = (unsigned char)((x + 2 * y) / 5 * 9);
        }
    for (aware = 0; aware < 2; ++aware) {
        bp.sigma = 1.7f;
        bp.depth_aware = aware;
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(amb, W, H, 0), ambs_image_make(depth, W, H, 0),
            ambs_image_make(tmp, W, H, 0), ambs_image_make(want, W, H, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(amb_s, W, H, 17), ambs_image_make(depth_s, W, H, 29),
            ambs_image_make(tmp_s, W, H, 19), ambs_image_make(out_s, W, H, 23)), AMBS_OK);
        for (y = 0; y < H; ++y)
            for (x = 0; x < W; ++x) CHECK_EQ_INT(out_s[y * 23 + x], want[y * W + x]);
    }
}

/* Exact halves round up, in every path: with weights {1/4, 1/2, 1/4} a
   row 1,0,1,0,... sums to exactly half a level everywhere inside, so
   (sum + 32768) >> 16 gives 1 (and 0 if a path rounded halves down). The
   plan is made by hand: its fields are public. */
static void test_blur_ties_round_up(void)
{
    enum { N = 40 };
    unsigned char line[N], tmp[N], out[N], ref[N];
    ambs_blur_plan plan;
    int i;
    memset(&plan, 0, sizeof plan);
    plan.radius = 1;
    plan.weight[0] = 16384;
    plan.weight[1] = 32768;
    plan.weight[2] = 16384;
    for (i = 0; i < N; ++i) line[i] = (unsigned char)(i % 2 == 0);
    /* as a row (horizontal pass), then as a column (vertical pass) */
    CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, ambs_image_make(line, N, 1, 0), ambs_image_make(NULL, N, 1, 0),
        ambs_image_make(out, N, 1, 0), 0, 1), AMBS_OK);
    for (i = 1; i < N - 1; ++i) CHECK_EQ_INT(out[i], 1);
    CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, ambs_image_make(line, 1, N, 0), ambs_image_make(NULL, 1, N, 0),
        ambs_image_make(out, 1, N, 0), 0, N), AMBS_OK);
    for (i = 1; i < N - 1; ++i) CHECK_EQ_INT(out[i], 1);
    CHECK_EQ_INT(ambs_blur_u8_reference(&plan, ambs_image_make(line, N, 1, 0), ambs_image_make(NULL, N, 1, 0),
        ambs_image_make(tmp, N, 1, 0), ambs_image_make(ref, N, 1, 0)), AMBS_OK);
    for (i = 1; i < N - 1; ++i) CHECK_EQ_INT(ref[i], 1);
}

/* The fast blur (unclamped interior, SSE2 for the plain blur) against the
   reference: every sigma class (identity weights of 65536, R = 1, wide
   kernels wider than the image), plain and depth-aware, strides, splits. */
static void test_blur_fast_matches_reference(void)
{
    static const float sigmas[] = {0.0f, 0.01f, 0.3f, 1.0f, 2.0f, 5.0f, 21.3f};
    /* narrow rows (the fast path's whole row from a clamped copy when width
       + 2 radius <= 320), wide ones (only the edges copied) on both sides of
       that for the radii above, rows fewer than the taps, taller than them */
    static const int sizes[][2] = {{1, 1}, {7, 3}, {16, 16}, {17, 40}, {90, 33}, {300, 5},
                                   {193, 3}, {308, 8}, {309, 20}, {290, 70}, {400, 9}};
    static unsigned char src[410 * 70], depth[410 * 70], tmp[410 * 70], fast[410 * 70], ref[410 * 70];
    size_t a, k;
    int aware, bad = 0, i;
    for (a = 0; a < sizeof sigmas / sizeof sigmas[0]; ++a)
        for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k)
            for (aware = 0; aware < 2; ++aware) {
                int w = sizes[k][0], h = sizes[k][1], stride = w + (int)(a % 3) * 3, half = h / 2;
                ambs_blur_params bp = ambs_blur_default();
                ambs_blur_plan plan;
                bp.sigma = sigmas[a];
                bp.depth_aware = aware;
                bp.depth_tolerance = 0.02f;
                CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
                for (i = 0; i < stride * h; ++i) {
                    src[i] = (unsigned char)hash2((unsigned)i, (unsigned)a);
                    depth[i] = (unsigned char)(((i % stride) / 4 + (i / stride) / 3) * 3 % 40);
                }
                memset(fast, 7, sizeof fast);
                memset(ref, 7, sizeof ref);
                CHECK_EQ_INT(ambs_blur_u8_reference(&plan, ambs_image_make(src, w, h, stride),
                    ambs_image_make(depth, w, h, stride), ambs_image_make(tmp, w, h, stride),
                    ambs_image_make(ref, w, h, stride)), AMBS_OK);
                memset(tmp, 7, sizeof tmp); /* not the reference's first pass */
                CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, ambs_image_make(src, w, h, stride),
                    ambs_image_make(depth, w, h, stride), ambs_image_make(tmp, w, h, stride), half, h), AMBS_OK);
                CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, ambs_image_make(src, w, h, stride),
                    ambs_image_make(depth, w, h, stride), ambs_image_make(tmp, w, h, stride), 0, half), AMBS_OK);
                CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, ambs_image_make(tmp, w, h, stride),
                    ambs_image_make(depth, w, h, stride), ambs_image_make(fast, w, h, stride), 0, h), AMBS_OK);
                bad += memcmp(fast, ref, (size_t)(stride * h)) != 0;
                CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(src, w, h, stride),
                    ambs_image_make(depth, w, h, stride), ambs_image_make(tmp, w, h, stride),
                    ambs_image_make(fast, w, h, stride)), AMBS_OK);
                bad += memcmp(fast, ref, (size_t)(stride * h)) != 0;
            }
    CHECK_EQ_INT(bad, 0);
}

/* The depth-aware blur's vector path sums only the kept taps and divides
   per lane: held to the reference where that is hardest. Depths from a
   few levels (long runs and sharp edges) to noise, tolerances 0..255,
   the plans plan_init makes (symmetric; sigma 0.5 has a centre weight
   above 32768) and caller-made ones (asymmetric, weights of 0, a tiny
   centre so that the kept weights sum to almost nothing), values 0 and
   255 in runs of columns and of rows (the flat exits) and noise; rows wider than a 64-lane
   block, with a stride. */
static void test_blur_depth_aware_hard(void)
{
    enum { W = 203, H = 57, S = 211 };
    static unsigned char src[S * H], depth[S * H], tmp[S * H], fast[S * H], ref[S * H];
    static const float sigmas[] = {0.5f, 1.0f, 2.0f, 4.5f};
    static const int tolerances[] = {0, 1, 5, 40, 254, 255}, level_counts[] = {2, 5, 256, 256};
    int trial, i, bad = 0;
    for (trial = 0; trial < 48; ++trial) {
        ambs_blur_params bp = ambs_blur_default();
        ambs_blur_plan plan;
        int kind = trial % 4, levels = level_counts[trial / 12 % 4];
        bp.sigma = sigmas[trial % 4];
        bp.depth_aware = 1;
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        plan.tolerance_levels = tolerances[trial % 6];
        if (trial % 3 == 2) { /* a caller's plan: asymmetric, some weights 0, a centre of 1 */
            int k, sum = 0, r = plan.radius;
            for (k = 0; k <= 2 * r; ++k) {
                plan.weight[k] = k == r ? 1 : (int)(hash2((unsigned)trial, (unsigned)k) % 3 == 0 ? 0 : hash2((unsigned)k, (unsigned)trial) % 9000);
                sum += plan.weight[k];
            }
            plan.weight[0] += 65536 - sum; /* may pass 32768: the widening path */
            if (plan.weight[0] < 0 || plan.weight[0] > 65535) continue;
        }
        for (i = 0; i < S * H; ++i) {
            unsigned hsh = hash2((unsigned)i, (unsigned)trial + 77u);
            int x = i % S, y = i / S;
            if (levels == 256 && kind < 2) /* noise */
                depth[i] = (unsigned char)(hsh >> 8 & 255);
            else if (trial % 8 >= 4) /* flat layers with sprites on them: long runs of rows */
                depth[i] = (unsigned char)((x >= 40 && x < 120 && y >= 8 && y < 30 ? 2 : x >= 150 && y >= 20 ? 1 : 0) *
                                           (255 / (levels - 1)) / 2 + (kind == 3 && x % 37 == 0));
            else
                depth[i] = (unsigned char)((x / 9 + y / 5) % levels * (255 / (levels - 1)));
            if (trial % 5 == 4) /* bands of rows, 0 then 255: the vertical pass's flat runs start and end */
                src[i] = (unsigned char)(x < 150 ? (y / 11 % 2) * 255 : (int)(hsh >> 16 & 255));
            else
                src[i] = (unsigned char)((x / 70 + trial) % 3 == 0 ? 255 : (x / 70 + trial) % 3 == 1 ? 0 : (int)(hsh >> 16 & 255));
        }
        memset(fast, 7, sizeof fast);
        memset(ref, 9, sizeof ref);
        CHECK_EQ_INT(ambs_blur_u8_reference(&plan, ambs_image_make(src, W, H, S),
            ambs_image_make(depth, W, H, S), ambs_image_make(tmp, W, H, S), ambs_image_make(ref, W, H, S)), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(src, W, H, S), ambs_image_make(depth, W, H, S),
            ambs_image_make(tmp, W, H, S), ambs_image_make(fast, W, H, S)), AMBS_OK);
        for (i = 0; i < S * H; ++i) bad += i % S < W && fast[i] != ref[i];
        { /* the same plan, plain: the flat exits and the symmetric or caller's weights */
            ambs_blur_plan plain = plan;
            plain.depth_aware = 0;
            CHECK_EQ_INT(ambs_blur_u8_reference(&plain, ambs_image_make(src, W, H, S),
                ambs_image_make(NULL, W, H, 0), ambs_image_make(tmp, W, H, S), ambs_image_make(ref, W, H, S)), AMBS_OK);
            CHECK_EQ_INT(ambs_blur_u8(&plain, ambs_image_make(src, W, H, S), ambs_image_make(NULL, W, H, 0),
                ambs_image_make(tmp, W, H, S), ambs_image_make(fast, W, H, S)), AMBS_OK);
            for (i = 0; i < S * H; ++i) bad += i % S < W && fast[i] != ref[i];
            CHECK_EQ_INT(ambs_blur_u8_reference(&plan, ambs_image_make(src, W, H, S),
                ambs_image_make(depth, W, H, S), ambs_image_make(tmp, W, H, S), ambs_image_make(ref, W, H, S)), AMBS_OK);
            CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, ambs_image_make(src, W, H, S),
                ambs_image_make(depth, W, H, S), ambs_image_make(tmp, W, H, S), 0, H), AMBS_OK);
        }
        memset(fast, 7, sizeof fast); /* the vertical pass in bands: each starts its runs afresh */
        CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, ambs_image_make(tmp, W, H, S),
            ambs_image_make(depth, W, H, S), ambs_image_make(fast, W, H, S), 0, 19), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, ambs_image_make(tmp, W, H, S),
            ambs_image_make(depth, W, H, S), ambs_image_make(fast, W, H, S), 19, H), AMBS_OK);
        for (i = 0; i < S * H; ++i) bad += i % S < W && fast[i] != ref[i];
    }
    CHECK_EQ_INT(bad, 0);
}

/* The kept taps' division, (2 S + Q) / (2 Q) per lane, where it is
   closest to a tie: radius-1 plans with every split of the weights (the
   centre above and below 32768: both product paths), depths A A B
   repeating so that a pixel keeps its left tap, its right one or neither,
   random values; the fast pass against the reference. */
static void test_blur_kept_division(void)
{
    enum { W = 259 };
    static unsigned char src[W * 2], depth[W * 2], fast[W * 2], ref[W * 2];
    int trial, i, bad = 0;
    for (i = 0; i < W * 2; ++i) depth[i] = (unsigned char)(i % W % 3 == 2 ? 90 : 10);
    for (trial = 0; trial < 3000; ++trial) {
        ambs_blur_params bp = ambs_blur_default();
        ambs_blur_plan plan;
        int w0 = 1 + (int)(hash2((unsigned)trial, 1u) % 40000u), w2 = 1 + (int)(hash2((unsigned)trial, 2u) % 25000u);
        bp.sigma = 1.0f;
        bp.depth_aware = 1;
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        if (w0 + w2 >= 65536) continue;
        plan.radius = 1;
        plan.weight[0] = w0;
        plan.weight[2] = w2;
        plan.weight[1] = 65536 - w0 - w2;
        plan.tolerance_levels = 2;
        for (i = 0; i < W * 2; ++i) src[i] = (unsigned char)(hash2((unsigned)i, (unsigned)trial + 5u) >> 4);
        CHECK_EQ_INT(ambs_blur_u8_reference(&plan, ambs_image_make(src, W, 2, 0),
            ambs_image_make(depth, W, 2, 0), ambs_image_make(fast, W, 2, 0), ambs_image_make(ref, W, 2, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, ambs_image_make(src, W, 2, 0),
            ambs_image_make(depth, W, 2, 0), ambs_image_make(fast, W, 2, 0), 0, 2), AMBS_OK);
        /* the reference's horizontal pass alone: its vertical one, the identity here, is not */
        CHECK_EQ_INT(ambs_blur_u8_reference(&plan, ambs_image_make(src, W, 1, 0),
            ambs_image_make(depth, W, 1, 0), ambs_image_make(ref + W, W, 1, 0), ambs_image_make(ref, W, 1, 0)), AMBS_OK);
        for (i = 0; i < W; ++i) bad += fast[i] != ref[i];
    }
    CHECK_EQ_INT(bad, 0);
}

/* A row wider than the vertical pass's sweep holds (AMBS__SWEPT_BLOCKS
   blocks: 8192 pixels at 16 lanes, 16384 at 32): the blocks past them take
   the per-lane edge test; the bytes are the reference's either way. */
static void test_blur_past_the_swept_blocks(void)
{
    enum { W = 32768, H = 16 }; /* the largest width (AMBSHADOW_MAX_DIMENSION) */
    unsigned char *src = (unsigned char *)malloc(W * H), *depth = (unsigned char *)malloc(W * H);
    unsigned char *tmp = (unsigned char *)malloc(W * H), *fast = (unsigned char *)malloc(W * H);
    unsigned char *ref = (unsigned char *)malloc(W * H);
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    int i, aware, bad = 0;
    CHECK(src && depth && tmp && fast && ref);
    if (!src || !depth || !tmp || !fast || !ref) goto done;
    for (i = 0; i < W * H; ++i) {
        int x = i % W, y = i / W;
        depth[i] = (unsigned char)((x / 700 + y / 5) % 3 * 40);
        src[i] = (unsigned char)((x / 300) % 2 ? 255 : hash2((unsigned)i, 9u) >> 8);
    }
    for (aware = 0; aware < 2; ++aware) {
        bp.depth_aware = aware;
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8_reference(&plan, ambs_image_make(src, W, H, 0),
            ambs_image_make(depth, W, H, 0), ambs_image_make(tmp, W, H, 0), ambs_image_make(ref, W, H, 0)), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
            ambs_image_make(tmp, W, H, 0), ambs_image_make(fast, W, H, 0)), AMBS_OK);
        bad += memcmp(fast, ref, (size_t)W * H) != 0;
    }
    CHECK_EQ_INT(bad, 0);
done:
    free(src); free(depth); free(tmp); free(fast); free(ref);
}

/* The vertical pass tests a block's taps one by one only where its
   window's rows step by more than tolerance / R in some lane (a tap is
   at most R steps from the centre). Ramps down one column of every 16
   (so every vector block holds one) by each step up to tolerance / R + 1
   a row: up to tolerance / R no tap crosses an edge, above it the far
   taps do. And an edge at every row of the image below rows all 255 (which
   the pass skips, reading the steps of the rows after them afresh).
   Box and Gaussian kernels, against the reference. */
static void test_blur_depth_steps(void)
{
    enum { W = 150, H = 48, GAP = 20 };
    static unsigned char src[W * H], depth[W * H], tmp[W * H], fast[W * H], ref[W * H];
    static const int tolerances[] = {0, 5, 12, 40};
    int ti, box, s, e, i, bad = 0;
    for (box = 0; box < 2; ++box)
        for (ti = 0; ti < 4; ++ti) {
            ambs_blur_params bp = ambs_blur_default();
            ambs_blur_plan plan;
            int tol = tolerances[ti];
            bp.depth_aware = 1;
            if (box) bp.shape = AMBS_BLUR_BOX;
            CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
            plan.tolerance_levels = tol;
            for (s = 0; s <= tol / plan.radius + 1; ++s) { /* ramps */
                for (i = 0; i < W * H; ++i) {
                    int x = i % W, y = i / W, d = s * y;
                    depth[i] = (unsigned char)(x % 16 == 5 ? (d < 255 ? d : 255) : 100);
                    src[i] = (unsigned char)(hash2((unsigned)i, (unsigned)(s + 16 * ti)) >> 8);
                }
                CHECK_EQ_INT(ambs_blur_u8_reference(&plan, ambs_image_make(src, W, H, 0),
                    ambs_image_make(depth, W, H, 0), ambs_image_make(tmp, W, H, 0), ambs_image_make(ref, W, H, 0)), AMBS_OK);
                CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
                    ambs_image_make(tmp, W, H, 0), ambs_image_make(fast, W, H, 0)), AMBS_OK);
                bad += memcmp(fast, ref, sizeof ref) != 0;
            }
            for (e = 1; e < H; ++e) { /* an edge above row e; rows above GAP all 255 */
                for (i = 0; i < W * H; ++i) {
                    int x = i % W, y = i / W;
                    depth[i] = (unsigned char)(y < e ? 60 : 61 + tol);
                    src[i] = (unsigned char)(y < GAP ? 255 : (x * 7 + y * 13) % 200);
                }
                CHECK_EQ_INT(ambs_blur_u8_reference(&plan, ambs_image_make(src, W, H, 0),
                    ambs_image_make(depth, W, H, 0), ambs_image_make(tmp, W, H, 0), ambs_image_make(ref, W, H, 0)), AMBS_OK);
                CHECK_EQ_INT(ambs_blur_u8(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
                    ambs_image_make(tmp, W, H, 0), ambs_image_make(fast, W, H, 0)), AMBS_OK);
                bad += memcmp(fast, ref, sizeof ref) != 0;
            }
        }
    CHECK_EQ_INT(bad, 0);
}

/* Along a row a block's flags (every tap 255; a depth that may cross an
   edge) come from a few loads of its taps' reach, 64 blocks at a time:
   one shaded pixel in a row of 255, and one depth above or below the
   rest under a shaded row, at every position of a narrow row and about
   the 64th block of the wide rows' middle span (it starts at pixel 64) at
   16, 32 and 64 lanes, with a box kernel (its farthest tap weighs as much
   as its centre), against the reference. */
static void test_blur_along_every_position(void)
{
    enum { H = 1, MAXW = 4400 };
    static const int widths[] = {300, 1200, 2300, 4400};
    static unsigned char src[MAXW * H], depth[MAXW * H], tmp[MAXW * H], fast[MAXW * H], ref[MAXW * H];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    size_t wi;
    int bad = 0, cases = 0, s, i, what;
    bp.depth_aware = 1;
    bp.shape = AMBS_BLUR_BOX;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    for (wi = 0; wi < sizeof widths / sizeof widths[0]; ++wi) {
        const int w = widths[wi], chunk = w > 300 ? 64 + (w > 2300 ? 4096 : w > 1200 ? 2048 : 1024) : 0;
        ambs_image a = ambs_image_make(src, w, H, 0), d = ambs_image_make(depth, w, H, 0);
        ambs_image t = ambs_image_make(tmp, w, H, 0);
        for (s = 0; s < w; ++s) {
            if (chunk && (s < chunk - 100 || s > chunk + 100) && s < w - 80) continue;
            for (what = 0; what < 3; ++what) {
                for (i = 0; i < w * H; ++i) {
                    src[i] = (unsigned char)(what == 0 ? (i % w == s ? 0 : 255) : 40 + (i * 7) % 150);
                    depth[i] = (unsigned char)(what > 0 && i % w == s ? (what == 1 ? 200 : 0) : 50);
                }
                CHECK_EQ_INT(ambs_blur_u8_reference(&plan, a, d, t, ambs_image_make(ref, w, H, 0)), AMBS_OK);
                CHECK_EQ_INT(ambs_blur_u8(&plan, a, d, t, ambs_image_make(fast, w, H, 0)), AMBS_OK);
                bad += memcmp(fast, ref, (size_t)(w * H)) != 0;
                ++cases;
            }
        }
    }
    CHECK(cases > 1000);
    CHECK_EQ_INT(bad, 0);
}

/* Down the columns the sweep finds each block's last shaded row and last
   depth step: one shaded pixel in an image of 255, and one depth above or
   below the rest under a shaded image, at every column (each block's
   first and last, the overlapping last block's) and at rows near the
   top, the middle and the bottom, box kernel, the vertical pass against
   the reference's. */
static void test_blur_columns_every_position(void)
{
    enum { W = 150, H = 40 };
    static const int rows[] = {2, H / 2, H - 3};
    static unsigned char src[W * H], depth[W * H], fast[W * H], ref[W * H];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    int bad = 0, c, ri, i, what;
    bp.depth_aware = 1;
    bp.shape = AMBS_BLUR_BOX;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    for (c = 0; c < W; ++c)
        for (ri = 0; ri < 3; ++ri)
            for (what = 0; what < 3; ++what) {
                const int at = rows[ri] * W + c;
                for (i = 0; i < W * H; ++i) {
                    src[i] = (unsigned char)(what == 0 ? (i == at ? 0 : 255) : 40 + (i * 7) % 150);
                    depth[i] = (unsigned char)(what > 0 && i == at ? (what == 1 ? 200 : 0) : 50);
                }
                CHECK_EQ_INT(ambs__blur_pass(&plan, src, W, H, W, depth, W, ref, W, 0, H, 1, 1, ambs__any_row), AMBS_OK);
                CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, ambs_image_make(src, W, H, 0), ambs_image_make(depth, W, H, 0),
                    ambs_image_make(fast, W, H, 0), 0, H), AMBS_OK);
                bad += memcmp(fast, ref, sizeof ref) != 0;
            }
    CHECK_EQ_INT(bad, 0);
}

/* Down the columns the second block of a row starts at the first
   address after the first block's that is a multiple of the vector
   (where the rows lie whole vectors apart), so the blocks fall with the
   maps' addresses (ambs__v_block_lead): the maps at
   every byte offset from a 64-byte boundary, the depths and the output at
   other offsets than the values, rows a multiple of 64 bytes apart and
   not, widths from one block to a few; one shaded pixel in an image of
   255 (found by the sweep a block at a time), one depth above the rest
   under a shaded image, and depth stripes under texture; plain and
   depth-aware, the vertical pass against the reference's. */
static unsigned char *at_64(unsigned char *p, int offset) /* offset bytes past p's first 64-byte boundary */
{
    return p + (64 - (uintptr_t)p % 64) % 64 + offset;
}

static void test_blur_columns_every_alignment(void)
{
    enum { H = 24, SPAN = 320 * (H + 2) + 256 };
    static const int widths[] = {64, 65, 128, 130, 200}, pads[] = {0, 3}; /* stride: the width rounded up to 64, + a pad */
    static unsigned char srcb[SPAN], depthb[SPAN], fastb[SPAN], refb[SPAN];
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    int bad = 0, o, wi, si, what, aware, x, y;
    for (aware = 0; aware < 2; ++aware) {
        bp.depth_aware = aware;
        CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
        for (wi = 0; wi < (int)(sizeof widths / sizeof widths[0]); ++wi)
            for (si = 0; si < 2; ++si)
                for (o = 0; o < 64; ++o)
                    for (what = 0; what < 3; ++what) {
                        const int w = widths[wi], stride = (w + 63) / 64 * 64 + pads[si];
                        unsigned char *src = at_64(srcb, o), *depth = at_64(depthb, o * 7 % 64);
                        unsigned char *fast = at_64(fastb, o * 13 % 64), *ref = at_64(refb, o * 13 % 64);
                        const int at_x = (o * 5) % w, at_y = H / 2;
                        for (y = 0; y < H; ++y)
                            for (x = 0; x < w; ++x) {
                                const int i = y * stride + x, spot = x == at_x && y == at_y;
                                src[i] = (unsigned char)(what == 0 ? (spot ? 0 : 255) : 40 + (x * 7 + y * 3) % 150);
                                depth[i] = (unsigned char)(what == 1 ? (spot ? 200 : 50) : what == 2 ? (y / 3 + x / 50) % 3 * 60 : 50);
                            }
                        memset(fast, 7, (size_t)(H * stride));
                        memset(ref, 7, (size_t)(H * stride));
                        CHECK_EQ_INT(ambs__blur_pass(&plan, src, w, H, stride, depth, stride, ref, stride, 0, H, 1, 1,
                                                     ambs__any_row), AMBS_OK);
                        CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, ambs_image_make(src, w, H, stride),
                                                         ambs_image_make(depth, w, H, stride),
                                                         ambs_image_make(fast, w, H, stride), 0, H), AMBS_OK);
                        bad += memcmp(fast, ref, (size_t)(H * stride)) != 0;
                    }
    }
    CHECK_EQ_INT(bad, 0);
}

/* Rows whose taps are all 255 are set whole (the blur) or copied (the
   composite) after a test of the row: one shaded pixel anywhere in a
   row of 255, at a block's first or last byte or in the row's last
   partial block, must still be found, and so must a whole shaded row at
   the edge of a box blur's reach (its outermost taps weigh as much as its
   centre). Widths around the vector blocks (16..64 bytes) and the test's
   four blocks a step (256), every pass on its own rows in two pieces (a
   piece's first rows read taps above it), plain and depth-aware, the
   composite out of place, in place and over what out holds, against the
   references. */
static void test_unshaded_rows(void)
{
    enum { H = 20, MAXW = 1000 };
    static const int widths[] = {1, 15, 16, 17, 63, 64, 65, 255, 256, 257, 300, 1000};
    static unsigned char amb[MAXW * H], depth[MAXW * H], tmp[MAXW * H], fast[MAXW * H], ref[MAXW * H];
    static unsigned char rgba[4 * MAXW * H], out[4 * MAXW * H], want[4 * MAXW * H];
    ambs_composite_params cp = ambs_composite_default();
    size_t wi;
    int aware, box, bad = 0, bad_composite = 0, i, xi, yi;
    for (i = 0; i < 4 * MAXW * H; ++i) rgba[i] = (unsigned char)hash2((unsigned)i, 3u);
    for (box = 0; box < 2; ++box)
        for (aware = 0; aware < 2; ++aware) {
            ambs_blur_params bp = ambs_blur_default();
            ambs_blur_plan plan;
            bp.depth_aware = aware;
            if (box) bp.shape = AMBS_BLUR_BOX, bp.sigma = 6.0f;
            CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
            for (wi = 0; wi < sizeof widths / sizeof widths[0]; ++wi) {
                const int w = widths[wi], xs[6] = {0, 1, w / 2, w - 2, w - 1, -1}, ys[4] = {0, 7, H / 2 - 3, H - 1};
                for (xi = 0; xi < 6; ++xi) /* x -1: the whole row shaded (0) */
                    for (yi = 0; yi < 4; ++yi) {
                        const int x = xs[xi] < 0 ? 0 : xs[xi], y = ys[yi];
                        ambs_image a = ambs_image_make(amb, w, H, 0), d = ambs_image_make(depth, w, H, 0);
                        ambs_image t = ambs_image_make(tmp, w, H, 0), f = ambs_image_make(fast, w, H, 0);
                        memset(amb, 255, sizeof amb);
                        for (i = 0; i < w * H; ++i) depth[i] = (unsigned char)(i % w < w / 3 ? 10 : 200);
                        if (xs[xi] < 0) memset(amb + y * w, 0, (size_t)w);
                        else amb[y * w + x] = (unsigned char)(40 + xi + yi);
                        CHECK_EQ_INT(ambs_blur_u8_reference(&plan, a, d, t, ambs_image_make(ref, w, H, 0)), AMBS_OK);
                        memset(tmp, 7, sizeof tmp);
                        memset(fast, 7, sizeof fast);
                        CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, a, d, t, H / 2, H), AMBS_OK);
                        CHECK_EQ_INT(ambs_blur_u8_h_rows(&plan, a, d, t, 0, H / 2), AMBS_OK);
                        CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, t, d, f, H / 2, H), AMBS_OK);
                        CHECK_EQ_INT(ambs_blur_u8_v_rows(&plan, t, d, f, 0, H / 2), AMBS_OK);
                        bad += memcmp(fast, ref, (size_t)(w * H)) != 0;
                        if (aware || box) continue;
                        /* the composite of that shade: out of place, in place, and over what out holds */
                        cp.blend = AMBS_BLEND_REPLACE;
                        CHECK_EQ_INT(ambs_composite_reference(&cp, ambs_image_make(rgba, w, H, 0), a,
                            ambs_image_make(want, w, H, 0)), AMBS_OK);
                        memset(out, 7, sizeof out);
                        CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(rgba, w, H, 0), a,
                            ambs_image_make(out, w, H, 0)), AMBS_OK);
                        bad_composite += memcmp(out, want, (size_t)(4 * w * H)) != 0;
                        memcpy(out, rgba, (size_t)(4 * w * H));
                        CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(out, w, H, 0), a,
                            ambs_image_make(out, w, H, 0)), AMBS_OK);
                        bad_composite += memcmp(out, want, (size_t)(4 * w * H)) != 0;
                        cp.blend = AMBS_BLEND_OVER; /* out holds the colour reversed: alpha < 255 shows it */
                        for (i = 0; i < 4 * w * H; ++i) out[i] = want[i] = rgba[4 * w * H - 1 - i];
                        CHECK_EQ_INT(ambs_composite_reference(&cp, ambs_image_make(rgba, w, H, 0), a,
                            ambs_image_make(want, w, H, 0)), AMBS_OK);
                        CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(rgba, w, H, 0), a,
                            ambs_image_make(out, w, H, 0)), AMBS_OK);
                        bad_composite += memcmp(out, want, (size_t)(4 * w * H)) != 0;
                    }
            }
        }
    CHECK_EQ_INT(bad, 0);
    CHECK_EQ_INT(bad_composite, 0);
}
