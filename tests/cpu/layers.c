/* tests/cpu/layers.c - part of test_cpu.c (one program: tests/test_cpu.c
   includes every part, then runs the tests in main): layer tables and layer
   spacing (the seed's look for any layer set), and the halo-free quality
   levels on layers. */

/* ---- layer tables ------------------------------------------------------------- */

/* A map of layers drawn from a table: block b is layer k(b); `numbers`
   gets the same blocks at 4 k (the seed's tightly packed layers). */
static void layer_table_maps(unsigned char *table_map, unsigned char *numbers, int w, int h,
                             const unsigned char *layers, int count, unsigned seed)
{
    int x, y;
    for (y = 0; y < h; ++y)
        for (x = 0; x < w; ++x) {
            int k = (int)(hash2((unsigned)(x / 3) + seed, (unsigned)(y / 2)) % (unsigned)count);
            table_map[(size_t)y * (size_t)w + (size_t)x] = layers[k];
            numbers[(size_t)y * (size_t)w + (size_t)x] = (unsigned char)(4 * k);
        }
}

/* Level q's raw ambient (spread: the disc's radius both ways, 0: the
   level's own) and its blur of it, over a w x h depth map. */
static void level_shaded(ambs_quality q, float spread, const unsigned char *depth, int w, int h, unsigned char *raw,
                         unsigned char *tmp, unsigned char *out)
{
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_blur_params bp = ambs_blur_default();
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    CHECK_EQ_INT(ambs_quality_apply(q, &ap, &bp), AMBS_OK);
    if (spread > 0.0f) ap.spread_x = ap.spread_y = spread;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, w, h, 0), ambs_image_make(raw, w, h, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(raw, w, h, 0), ambs_image_make(depth, w, h, 0),
        ambs_image_make(tmp, w, h, 0), ambs_image_make(out, w, h, 0)), AMBS_OK);
}

/* LOW..ULTRA are halo-free where layers lie more than the tolerance apart:
   on the nearest layer (nothing can shade it) every pixel stays 255 after
   the blur, while the layers behind are shaded; SEED's plain blur darkens
   the nearest layer's edges (the halo the levels remove, so this test can
   fail). Depths within the tolerance of each other do pass shade on. */
static void test_levels_halo_free(void)
{
    enum { W = 160, H = 90 };
    static unsigned char depth[W * H], raw[W * H], tmp[W * H], out[W * H];
    int q, x, y, i, halo;
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) /* far 40, a mid layer 44, a near one 48 over both */
            depth[y * W + x] = (unsigned char)(x >= 60 && x < 110 && y >= 25 && y < 65 ? 48
                                               : (x / 20 + y / 15) % 2 ? 44 : 40);
    for (q = 0; q < AMBS_QUALITY_COUNT; ++q) {
        int shaded = 0;
        level_shaded((ambs_quality)q, 4.0f, depth, W, H, raw, tmp, out);
        for (i = 0, halo = 0; i < W * H; ++i) {
            halo += depth[i] == 48 && out[i] < 255;
            shaded += depth[i] < 48 && out[i] < 255;
        }
        CHECK(shaded > 100);
        if (q == AMBS_QUALITY_SEED) CHECK(halo > 0);
        else CHECK_EQ_INT(halo, 0);
    }
    /* what the manual says of depths within the tolerance (2 levels) of
       each other: one surface, and a chain of them passes shade along. The
       nearest layer (40, bottom half) casts onto a rim at 36 (right half of
       row 15, 4 below it) beside one at 38 (left half, within 2 of both):
       the pass along the rows carries the 36's shade into the 38, the pass
       down the columns the 38's into the 40 */
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x) depth[y * W + x] = (unsigned char)(y > 15 ? 40 : y < 15 ? 0 : x < 80 ? 38 : 36);
    level_shaded(AMBS_QUALITY_MEDIUM, 0.0f, depth, W, H, raw, tmp, out);
    for (i = 0, halo = 0; i < W * H; ++i) {
        CHECK(depth[i] < 40 || raw[i] == 255); /* nothing casts onto it */
        halo += depth[i] == 40 && out[i] < 255;
    }
    CHECK(halo > 0);
}

/* The game trial's layer sets: any listed depths give the bytes of the
   same layers 4 levels apart with the seed's values, on every CPU path
   (reference, fast with splits and strides, the fused call, the float
   path on the same depths as floats, the converged reference), for
   plain and interleaved plans and reaches past the fast path's tile. */
static void test_layer_table_is_the_seed_look(void)
{
    enum { W = 150, H = 40, S = W + 7 };
    static const unsigned char uneven[5] = {0, 30, 100, 180, 250}, even[5] = {10, 60, 110, 160, 210};
    static const unsigned char many[40] = {1,  3,  5,  9,  12, 20, 21, 22, 30, 31, 40, 50, 60, 70,
                                           71, 80, 90, 99, 100, 110, 120, 121, 130, 140, 150, 160, 170, 180,
                                           181, 190, 200, 201, 210, 220, 230, 240, 250, 252, 254, 255};
    static const struct { const unsigned char *layers; int count; } tables[3] = {{uneven, 5}, {even, 5}, {many, 40}};
    static unsigned char map[S * H], numbers[W * H], got[S * H], want[W * H], colour[W * H * 4], a[W * H * 4],
        b[W * H * 4], raw[W * H], tmp[W * H], blurred[W * H], scratch[1 << 16];
    static float fmap[W * H], fnum[W * H], fgot[W * H], fwant[W * H], cgot[W * H], cwant[W * H];
    int t, v, i, x, y;
    for (i = 0; i < W * H * 4; ++i) colour[i] = (unsigned char)hash2((unsigned)i, 77u);
    for (t = 0; t < 3; ++t)
        for (v = 0; v < 4; ++v) { /* the seed; an interleaved level; a wide reach; the widest */
            ambs_ambient_params lp = ambs_ambient_default(), sp;
            ambs_ambient_plan lplan, splan;
            ambs_blur_params bp = ambs_blur_default();
            ambs_blur_plan blur;
            ambs_composite_params cp = ambs_composite_default();
            if (v == 1) CHECK_EQ_INT(ambs_quality_apply(AMBS_QUALITY_HIGH, &lp, &bp), AMBS_OK);
            if (v >= 2) lp.spread_x = lp.spread_y = v == 2 ? 30.0f : 3000.0f;
            lp.cutoff = 0.3f; /* farther layers cast too */
            sp = lp;
            lp.layers = bp.layers = tables[t].layers; /* the blur's tolerance below the table's gaps */
            lp.layer_count = bp.layer_count = tables[t].count;
            CHECK_EQ_INT(ambs_ambient_plan_init(&lplan, &lp), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_plan_init(&splan, &sp), AMBS_OK);
            lplan.pattern_x = splan.pattern_x = 3;
            lplan.pattern_y = splan.pattern_y = 6;
            layer_table_maps(map, numbers, W, H, tables[t].layers, tables[t].count, (unsigned)(t * 4 + v));
            CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&splan, ambs_image_make(numbers, W, H, 0),
                ambs_image_make(want, W, H, 0), 0, H), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&lplan, ambs_image_make(map, W, H, 0),
                ambs_image_make(got, W, H, 0), 0, H), AMBS_OK);
            CHECK(memcmp(got, want, sizeof want) == 0);
            memset(got, 0, sizeof got);
            CHECK_EQ_INT(ambs_ambient_u8(&lplan, ambs_image_make(map, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_OK);
            CHECK(memcmp(got, want, sizeof want) == 0);
            for (y = 0; y < H; ++y) /* strided, rows split */
                for (x = 0; x < W; ++x) map[(size_t)y * S + (size_t)x] = tables[t].layers[numbers[y * W + x] / 4];
            memset(got, 0xAB, sizeof got);
            CHECK_EQ_INT(ambs_ambient_u8_rows(&lplan, ambs_image_make(map, W, H, S),
                ambs_image_make(got, W, H, S), 0, 13), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8_rows(&lplan, ambs_image_make(map, W, H, S),
                ambs_image_make(got, W, H, S), 13, H), AMBS_OK);
            for (y = 0; y < H; ++y) CHECK(memcmp(got + (size_t)y * S, want + (size_t)y * W, W) == 0);
            layer_table_maps(map, numbers, W, H, tables[t].layers, tables[t].count, (unsigned)(t * 4 + v));
            /* the fused call: the layered frame is the seed frame of the numbers */
            CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
            {
                ambs_shade_desc d = shade_desc(map, colour, a, W, H, &lplan, &blur, scratch, sizeof scratch);
                CHECK_EQ_INT(ambs_shade(&d), AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&splan, ambs_image_make(numbers, W, H, 0),
                    ambs_image_make(raw, W, H, 0), 0, H), AMBS_OK);
                CHECK_EQ_INT(ambs_blur_u8_reference(&blur, ambs_image_make(raw, W, H, 0),
                    ambs_image_make(numbers, W, H, 0), ambs_image_make(tmp, W, H, 0),
                    ambs_image_make(blurred, W, H, 0)), AMBS_OK);
                CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(colour, W, H, 0),
                    ambs_image_make(blurred, W, H, 0), ambs_image_make(b, W, H, 0)), AMBS_OK);
                CHECK(memcmp(a, b, sizeof a) == 0);
            }
            /* float: the same depths as floats give the same floats */
            for (i = 0; i < W * H; ++i) {
                fmap[i] = (float)map[i] / 255.0f;
                fnum[i] = (float)numbers[i] / 255.0f;
            }
            CHECK_EQ_INT(ambs_ambient_f32_reference_rows(&splan, ambs_image_make(fnum, W, H, 0),
                ambs_image_make(fwant, W, H, 0), 0, H), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_f32(&lplan, ambs_image_make(fmap, W, H, 0),
                ambs_image_make(fgot, W, H, 0)), AMBS_OK);
            CHECK(memcmp(fgot, fwant, sizeof fwant) == 0);
            if (v < 3) { /* the converged reference too */
                CHECK_EQ_INT(ambs_ambient_converged(&sp, ambs_image_make(numbers, W, H, 0),
                    ambs_image_make(cwant, W, H, 0)), AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_converged(&lp, ambs_image_make(map, W, H, 0),
                    ambs_image_make(cgot, W, H, 0)), AMBS_OK);
                CHECK(memcmp(cgot, cwant, sizeof cwant) == 0);
            }
        }
}

/* The fast path's tiles across a wide row, for many reaches (so tiles of
   odd and even widths), interleaved: the reference's bytes. */
static void test_layer_table_tiles(void)
{
    enum { W = 1000, H = 9 };
    static const unsigned char layers[4] = {5, 40, 41, 200};
    static unsigned char map[W * H], numbers[W * H], got[W * H], want[W * H];
    int spread;
    layer_table_maps(map, numbers, W, H, layers, 4, 99u);
    for (spread = 1; spread <= 40; spread += 3) {
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan;
        CHECK_EQ_INT(ambs_quality_apply(AMBS_QUALITY_ULTRA, &p, NULL), AMBS_OK);
        p.spread_x = (float)spread;
        p.spread_y = (float)(spread % 7);
        p.cutoff = 0.2f;
        p.layers = layers;
        p.layer_count = 4;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        plan.pattern_x = spread;
        CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, ambs_image_make(map, W, H, 0),
            ambs_image_make(want, W, H, 0), 0, H), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(map, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_OK);
        CHECK(memcmp(got, want, sizeof want) == 0);
    }
}

/* A layer table's tiles of one depth are set whole (nothing casts there):
   a flat map with a few single casters, so that many tiles hold none but
   some read one in their margin (a caster in a tile's last row or column
   of taps shades its edge), at several reaches: the reference's bytes. */
static void test_layer_table_flat_tiles(void)
{
    enum { W = 1400, H = 100 };
    static const unsigned char layers[3] = {0, 100, 200};
    static unsigned char map[W * H], got[W * H], want[W * H];
    int spread, i, shaded = 0;
    memset(map, 0, sizeof map);
    for (i = 0; i < 30; ++i) map[hash2((unsigned)i, 5u) % (W * H)] = (unsigned char)(i & 1 ? 200 : 100);
    for (spread = 2; spread <= 30; spread += 7) {
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan;
        p.spread_x = (float)spread;
        p.spread_y = (float)(spread / 2 + 1);
        p.cutoff = 0.2f;
        p.layers = layers;
        p.layer_count = 3;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, ambs_image_make(map, W, H, 0),
            ambs_image_make(want, W, H, 0), 0, H), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(map, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_OK);
        CHECK(memcmp(got, want, sizeof want) == 0);
        for (i = 0; i < W * H; ++i) shaded += want[i] != 255;
    }
    CHECK(shaded > 0);
    {   /* casters in a tile's margin only, where its taps reach farthest: right of the first tile in
           one of its rows (below the first), then down the whole of the next band's (as the tiles'
           sizes go), and below the third tile's last row */
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan;
        int reach[4], rows, tw, far = 0, low = 0, y;
        p.layers = layers;
        p.layer_count = 3;
        p.cutoff = 0.2f;
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        ambs__plan_reach(&plan, reach);
        tw = ambs__layer_tile(reach, &rows);
        for (i = 1; i < plan.count; ++i) {
            far = plan.dx[i] > plan.dx[far] ? i : far;
            low = plan.dy[i] > plan.dy[low] ? i : low;
        }
        CHECK(plan.dx[far] == reach[1] && plan.dy[low] == reach[3] && 3 * tw < W && 2 * rows + reach[3] <= H && rows > 10);
        memset(map, 0, sizeof map);
        map[(10 + plan.dy[far]) * W + tw - 1 + reach[1]] = 200;
        for (y = rows + reach[2]; y < 2 * rows + reach[3]; ++y) map[y * W + tw - 1 + reach[1]] = 200;
        map[(rows - 1 + reach[3]) * W + 2 * tw + 5 + plan.dx[low]] = 200;
        CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, ambs_image_make(map, W, H, 0),
            ambs_image_make(want, W, H, 0), 0, H), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(map, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_OK);
        CHECK(memcmp(got, want, sizeof want) == 0);
        CHECK(want[10 * W + tw - 1] != 255 && want[(rows + 10) * W + tw - 1] != 255 &&
              want[(rows - 1) * W + 2 * tw + 5] != 255);
    }
}

/* Per-layer pattern origins (plan.layer_pattern_x/y): each pixel takes
   the subset its own layer's origin gives it, so on the pixels of layer i
   the result is that of a plan whose global origin is pattern + layer i's
   (the invariant the reference is held to, independently of how it
   computes), and the fast path gives the reference's bytes: wide rows of
   tiles, maps of listed depths and of depths between them, every
   interleaved level, random origins. A depth takes the nearest listed
   layer's origin (a tie: the nearer the viewer). */
static void test_layer_patterns(void)
{
    enum { W = 700, H = 11 };
    static const unsigned char layers[4] = {10, 20, 40, 41};
    static unsigned char map[W * H], numbers[W * H], got[W * H], want[W * H], one[W * H];
    static float fmap[W * H], fwant[W * H], fone[W * H];
    unsigned seed = 5u;
    int q, round, i, x, bad = 0, fbad = 0, checked = 0;
    ambs_ambient_plan plan;
    ambs_ambient_params p;
    layer_table_maps(map, numbers, W, H, layers, 4, 7u);
    for (x = 0; x < W * H; x += 5) map[x] = (unsigned char)(x % 60); /* depths between the layers too */
    for (x = 0; x < W * H; ++x) fmap[x] = (float)map[x] / 255.0f;
    for (q = 0; q < AMBS_QUALITY_COUNT; ++q)
        for (round = 0; round < 3; ++round) {
            p = ambs_ambient_default();
            CHECK_EQ_INT(ambs_quality_apply((ambs_quality)q, &p, NULL), AMBS_OK);
            if (!p.interleave) break;
            p.layers = layers;
            p.layer_count = 4;
            p.cutoff = 0.3f;
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
            plan.pattern_x = (int)(hash2(seed, 1u) % 9u) - 4;
            plan.pattern_y = (int)(hash2(seed, 2u) % 9u) - 4;
            for (i = 0; i < 4; ++i) {
                plan.layer_pattern_x[i] = (int)(hash2(seed, 10u + (unsigned)i) % 7u) - 3;
                plan.layer_pattern_y[i] = (int)(hash2(seed, 20u + (unsigned)i) % 7u) - 3;
            }
            ++seed;
            CHECK_EQ_INT(ambs_ambient_u8_reference(&plan, ambs_image_make(map, W, H, 0), ambs_image_make(want, W, H, 0)),
                         AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(map, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_OK);
            CHECK(memcmp(got, want, sizeof want) == 0);
            CHECK_EQ_INT(ambs_ambient_f32_reference(&plan, ambs_image_make(fmap, W, H, 0),
                                                    ambs_image_make(fwant, W, H, 0)), AMBS_OK);
            for (i = 0; i < 4; ++i) { /* layer i's pixels: the plan of its origin, globally */
                ambs_ambient_plan g = plan;
                int j;
                g.pattern_x += plan.layer_pattern_x[i];
                g.pattern_y += plan.layer_pattern_y[i];
                for (j = 0; j < 4; ++j) g.layer_pattern_x[j] = g.layer_pattern_y[j] = 0;
                CHECK_EQ_INT(ambs_ambient_u8_reference(&g, ambs_image_make(map, W, H, 0), ambs_image_make(one, W, H, 0)),
                             AMBS_OK);
                CHECK_EQ_INT(ambs_ambient_f32_reference(&g, ambs_image_make(fmap, W, H, 0),
                                                        ambs_image_make(fone, W, H, 0)), AMBS_OK);
                for (x = 0; x < W * H; ++x) {
                    int d = map[x], nearest = 0, k;
                    for (k = 1; k < 4; ++k) /* the nearest listed depth, a tie upward */
                        if (abs(d - layers[k]) <= abs(d - layers[nearest])) nearest = k;
                    if (nearest != i) continue;
                    ++checked;
                    bad += want[x] != one[x];
                    fbad += !(fwant[x] == fone[x]);
                }
            }
        }
    CHECK(checked > 4 * W * H);
    CHECK_EQ_INT(bad, 0);
    CHECK_EQ_INT(fbad, 0);
    /* the ties, by hand: 15 is as near 10 as 20 and takes 20's; 30 likewise 40's */
    p = ambs_ambient_default();
    p.layers = layers;
    p.layer_count = 4;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs__layer_of(&plan, 2.0f * 14.0f), 0);
    CHECK_EQ_INT(ambs__layer_of(&plan, 2.0f * 15.0f), 1);
    CHECK_EQ_INT(ambs__layer_of(&plan, 2.0f * 29.0f), 1);
    CHECK_EQ_INT(ambs__layer_of(&plan, 2.0f * 30.0f), 2);
    CHECK_EQ_INT(ambs__layer_of(&plan, 2.0f * 255.0f), 3);
    /* an origin for a layer the plan does not have is refused, as with no table at all */
    plan.layer_pattern_x[4] = 1;
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(map, W, H, 0), ambs_image_make(got, W, H, 0)),
                 AMBS_ERR_BAD_PLAN);
    p = ambs_ambient_default();
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    plan.layer_pattern_y[0] = 2;
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(map, W, H, 0), ambs_image_make(got, W, H, 0)),
                 AMBS_ERR_BAD_PLAN);
}

/* The blur given the ambient's table keeps its tolerance below the
   table's smallest gap (every listed layer its own surface); a bad table
   is refused as the ambient refuses it. By hand. */
static void test_blur_layer_table(void)
{
    static const unsigned char wide[3] = {10, 13, 20}, close[2] = {40, 41}, apart[2] = {0, 200}, bad[2] = {9, 9};
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    CHECK_EQ_INT(plan.tolerance_levels, 2); /* floor(0.01 * 255) */
    bp.layers = wide;
    bp.layer_count = 3;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    CHECK_EQ_INT(plan.tolerance_levels, 2); /* gaps 3 and 7: below both already */
    bp.layers = close;
    bp.layer_count = 2;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    CHECK_EQ_INT(plan.tolerance_levels, 0);
    bp.layers = apart;
    bp.depth_tolerance = 1.0f;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_OK);
    CHECK_EQ_INT(plan.tolerance_levels, 199);
    bp.layers = bad;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_ERR_BAD_LAYERS);
    bp.layers = NULL;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_ERR_BAD_LAYERS);
    bp.layers = wide;
    bp.layer_count = AMBS_MAX_LAYERS + 1;
    CHECK_EQ_INT(ambs_blur_plan_init(&plan, &bp), AMBS_ERR_BAD_LAYERS);
}

/* Between two listed layers a depth rounds linearly (half up), below the
   first it is the first, above the last the last: level_of by hand. */
static void test_layer_table_between_layers(void)
{
    static const unsigned char layers[3] = {20, 120, 123};
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    static const struct { int depth, level; } want[] = {
        {0, 0}, {19, 0}, {20, 0}, {32, 0},  /* 4 * 12 / 100 = 0.48 */
        {33, 1},                            /* 0.52 */
        {45, 1}, {70, 2}, {95, 3}, {107, 3}, {108, 4}, /* 3.52 rounds up to 4 */
        {119, 4}, {120, 4}, {121, 5},       /* 4 + 4 / 3 = 5.33 */
        {122, 7},                           /* 4 + 8 / 3 = 6.67 */
        {123, 8}, {200, 8}, {255, 8}};
    ambs_ambient_plan one;
    float f;
    size_t i;
    p.layers = layers;
    p.layer_count = 3;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(plan.layer_spacing, 4);
    for (i = 0; i < sizeof want / sizeof want[0]; ++i) CHECK_EQ_INT(plan.level_of[want[i].depth], want[i].level);
    /* the float path: linearly, unrounded, clamped; a listed depth exactly its level */
    CHECK(ambs__layer_depth(&plan, 70.0f / 255.0f) == 2.0f / 255.0f);
    f = ambs__layer_depth(&plan, 32.0f / 255.0f);
    CHECK(fabsf(f - 0.48f / 255.0f) < 1e-6f);
    CHECK(ambs__layer_depth(&plan, 120.0f / 255.0f) == 4.0f / 255.0f);
    CHECK(ambs__layer_depth(&plan, 0.0f) == 0.0f && ambs__layer_depth(&plan, 1.0f) == 8.0f / 255.0f);
    CHECK(ambs__layer_depth(&plan, INFINITY) == 8.0f / 255.0f && ambs__layer_depth(&plan, -INFINITY) == 0.0f);
    f = ambs__layer_depth(&plan, NAN);
    CHECK(f != f);
    /* one layer: nothing can be nearer than anything */
    p.layer_count = 1;
    CHECK_EQ_INT(ambs_ambient_plan_init(&one, &p), AMBS_OK);
    for (i = 0; i < 256; ++i) CHECK_EQ_INT(one.level_of[i], 0);
    /* without a table, level_of is the identity */
    p = ambs_ambient_default();
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    for (i = 0; i < 256; ++i) CHECK_EQ_INT(plan.level_of[i], (int)i);
}

/* A map's own layer set, for the table or the spacing that fits it. */
static void test_depth_layers(void)
{
    static const unsigned char map[2 * 6] = {110, 10, 60, 10, 60, 110, 9, 9, 9, 9, 9, 9};
    unsigned char levels[256];
    int count = -1, spacing = -1;
    CHECK_EQ_INT(ambs_depth_layers(ambs_image_make(map, 3, 1, 0), levels, &count, &spacing), AMBS_OK);
    CHECK(count == 3 && levels[0] == 10 && levels[1] == 60 && levels[2] == 110 && spacing == 50);
    CHECK_EQ_INT(ambs_depth_layers(ambs_image_make(map + 3, 3, 2, 6), levels, &count, &spacing), AMBS_OK); /* 10 60 110 / 9 9 9 */
    CHECK(count == 4 && levels[0] == 9 && levels[1] == 10 && spacing == 0); /* 9, 10, 60, 110: uneven */
    CHECK_EQ_INT(ambs_depth_layers(ambs_image_make(map + 6, 6, 1, 0), levels, &count, NULL), AMBS_OK);
    CHECK(count == 1 && levels[0] == 9);
    CHECK_EQ_INT(ambs_depth_layers(ambs_image_make(map, 6, 2, 0), levels, NULL, &spacing), AMBS_ERR_NULL_POINTER);
    CHECK_EQ_INT(ambs_depth_layers(ambs_image_make(map, 6, 2, 5), levels, &count, &spacing), AMBS_ERR_BAD_STRIDE);
}

static void test_bad_layer_tables(void)
{
    static const unsigned char up[3] = {0, 50, 200}, flat[3] = {0, 50, 50}, down[3] = {0, 60, 50};
    static unsigned char depth[8 * 4], out[8 * 4];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan, broken;
    p.layers = flat;
    p.layer_count = 3;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYERS);
    p.layers = down;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYERS);
    p.layers = up;
    p.layer_count = 0;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYERS);
    p.layer_count = AMBS_MAX_LAYERS + 1;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYERS);
    p.layers = NULL;
    p.layer_count = 3;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_NULL_POINTER);
    p.layers = up;
    p.layer_spacing = 8; /* a table and another spacing: which one? */
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYERS);
    p.layer_spacing = 0;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    broken = plan;
    broken.level_of[60] = 9; /* a table edited by hand */
    CHECK_EQ_INT(ambs_ambient_u8(&broken, ambs_image_make(depth, 8, 4, 0), ambs_image_make(out, 8, 4, 0)), AMBS_ERR_BAD_PLAN);
    broken = plan;
    broken.layers[1] = 0;
    CHECK_EQ_INT(ambs_ambient_u8(&broken, ambs_image_make(depth, 8, 4, 0), ambs_image_make(out, 8, 4, 0)), AMBS_ERR_BAD_LAYERS);
    broken = plan;
    broken.layer_spacing = 8;
    CHECK_EQ_INT(ambs_ambient_f32_reference_rows(&broken,
        ambs_image_make((const float *)(const void *)depth, 2, 4, 0),
        ambs_image_make((float *)(void *)out, 2, 4, 0), 0, 4), AMBS_ERR_BAD_LAYERS);
}

/* ---- layer spacing ------------------------------------------------------------- */

/* A map of layer numbers 0..layers-1 in blocks, each times spacing. */
static void layer_numbers(unsigned char *d, int w, int h, int layers, int spacing, unsigned seed)
{
    int x, y;
    for (y = 0; y < h; ++y)
        for (x = 0; x < w; ++x)
            d[(size_t)y * (size_t)w + (size_t)x] =
                (unsigned char)(spacing * (int)(hash2((unsigned)(x / 4) + seed, (unsigned)(y / 3)) % (unsigned)layers));
}

/* Layers S levels apart with layer_spacing S give exactly the bytes of the
   same layers 4 levels apart with the seed's values: the seed's look at any
   spacing (the natural one: the fixed point rounds only once, and a gap of
   g layers is g * 1024 seed 1/256-levels exactly). */
static void test_layer_spacing_matches_seed_scale(void)
{
    enum { W = 61, H = 47 };
    static const int spacings[] = {1, 2, 3, 5, 16, 64, 100, 128, 255};
    static unsigned char seed_d[W * H], d[W * H], want[W * H], got[W * H], ref[W * H];
    static float seed_f[W * H], df[W * H], want_f[W * H], got_f[W * H];
    size_t k;
    int i;
    for (k = 0; k < sizeof spacings / sizeof spacings[0]; ++k) {
        int s = spacings[k], layers = s >= 4 ? 255 / s + 1 : 64, trial;
        for (trial = 0; trial < 3; ++trial) {
            ambs_ambient_params p = ambs_ambient_default();
            ambs_ambient_plan seed_plan, plan;
            float max_f = 0.0f;
            if (trial == 1) { p.spread_x = 12.0f; p.spread_y = 9.0f; p.cutoff = 0.3f; }
            if (trial == 2) { p.threshold = 0.0f; p.cutoff = 1.0f; }
            layer_numbers(seed_d, W, H, layers, 4, (unsigned)(trial + 10 * s));
            layer_numbers(d, W, H, layers, s, (unsigned)(trial + 10 * s));
            CHECK_EQ_INT(ambs_ambient_plan_init(&seed_plan, &p), AMBS_OK);
            p.layer_spacing = s;
            CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8(&seed_plan, ambs_image_make(seed_d, W, H, 0),
                ambs_image_make(want, W, H, 0)), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(d, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, ambs_image_make(d, W, H, 0),
                ambs_image_make(ref, W, H, 0), 0, H), AMBS_OK);
            CHECK(memcmp(want, got, sizeof got) == 0);
            CHECK(memcmp(want, ref, sizeof ref) == 0);
            /* float depth: the same within float rounding (no gap sits near
               threshold or cutoff here) */
            for (i = 0; i < W * H; ++i) {
                seed_f[i] = seed_d[i] / 255.0f;
                df[i] = d[i] / 255.0f;
            }
            CHECK_EQ_INT(ambs_ambient_f32(&seed_plan, ambs_image_make(seed_f, W, H, 0),
                ambs_image_make(want_f, W, H, 0)), AMBS_OK);
            CHECK_EQ_INT(ambs_ambient_f32(&plan, ambs_image_make(df, W, H, 0),
                ambs_image_make(got_f, W, H, 0)), AMBS_OK);
            for (i = 0; i < W * H; ++i)
                if (fabsf(want_f[i] - got_f[i]) > max_f) max_f = fabsf(want_f[i] - got_f[i]);
            CHECK(max_f < 1e-4f);
        }
    }
}

/* Hand cases at layer spacing 64, one sample one pixel right. */
static void test_layer_spacing_hand(void)
{
    /* 0 -> 64: L = 64 is 4 seed levels: 65280 - (5222 - 1024) = 61082 -> 239.
       0 -> 63: 63 * 1024 / 64 = 1008: 61066 -> 239 (it casts: 3.94 > 2.55).
       0 -> 40: 2.5 seed levels, not above 2.55: 255 (level_min = 41).
       0 -> 255: 15.94 seed levels: 65280 - 5222 + 4080 = 64138 -> 251. */
    static const unsigned char depth[8] = {0, 64, 0, 63, 0, 40, 0, 255};
    static const unsigned char want[8] = {239, 255, 239, 255, 255, 255, 251, 255};
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    unsigned char out[8];
    int x;
    one_right_params(&p);
    p.layer_spacing = 64;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(plan.level_min, 41);  /* 0.01 * 255 * 64 / 4 = 40.8 */
    CHECK_EQ_INT(plan.level_max, 255); /* 0.08 * 255 * 16 = 326.4, clamped */
    /* each pixel alone: a 2x1 image so the sample is the right neighbour */
    for (x = 0; x < 8; x += 2) {
        CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth + x, 2, 1, 0),
            ambs_image_make(out + x, 2, 1, 0)), AMBS_OK);
        CHECK_EQ_INT(out[x], want[x]);
    }
    /* layer_spacing 0 is the seed's 4 */
    p.layer_spacing = 0;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(plan.layer_spacing, AMBS_SEED_LAYER_SPACING);
    p.layer_spacing = 256;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYER_SPACING);
    p.layer_spacing = -1;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_ERR_BAD_LAYER_SPACING);
}

/* Section 6's spacing formula re-derived in double, sample by sample, on
   random maps, spacings and sample sets, against the reference. */
static void test_layer_spacing_double(void)
{
    enum { W = 37, H = 29 };
    static unsigned char d[W * H], out[W * H];
    int trial, x, y, i, bad = 0;
    for (trial = 0; trial < 40; ++trial) {
        unsigned r = hash2((unsigned)trial, 99u);
        ambs_ambient_params p = ambs_ambient_default();
        ambs_ambient_plan plan;
        p.layer_spacing = 1 + (int)(r % 255);
        p.threshold = (float)(r % 40) / 1000.0f;
        p.cutoff = p.threshold + 0.02f + (float)((r >> 8) % 500) / 1000.0f;
        p.spread_x = p.spread_y = 3.0f + (float)(trial % 5);
        for (i = 0; i < W * H; ++i) d[i] = (unsigned char)(hash2((unsigned)i / 3, r) % 256);
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
        CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, ambs_image_make(d, W, H, 0),
            ambs_image_make(out, W, H, 0), 0, H), AMBS_OK);
        for (y = 0; y < H; ++y)
            for (x = 0; x < W; ++x) {
                double n = 0, lsum = 0, t = (double)p.threshold * 255.0, c = (double)p.cutoff * 255.0, a;
                for (i = 0; i < plan.count; ++i) {
                    int sx = x + plan.dx[i] < 0 ? 0 : x + plan.dx[i] >= W ? W - 1 : x + plan.dx[i];
                    int sy = y + plan.dy[i] < 0 ? 0 : y + plan.dy[i] >= H ? H - 1 : y + plan.dy[i];
                    double seed_levels = (double)(d[sy * W + sx] - d[y * W + x]) * 4.0 / p.layer_spacing;
                    if (t < seed_levels && seed_levels < c) { n += 1; lsum += d[sy * W + sx] - d[y * W + x]; }
                }
                a = 65280.0 - (n * floor(c * 256.0 + 0.5) - floor(lsum * 1024.0 / p.layer_spacing + 0.5));
                bad += out[y * W + x] != (int)floor(((a < 0 ? 0 : a) + 128.0) / 256.0);
            }
    }
    CHECK_EQ_INT(bad, 0);
}

/* Layers at a game's natural numbers (64, 128, 255 over a background 0)
   cast nothing with the seed's spacing and the seed's look with theirs. */
static void test_layer_spacing_natural_depths(void)
{
    enum { W = 120, H = 90 };
    static unsigned char d[W * H], out[W * H];
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    int x, y, shaded_seed = 0, shaded = 0;
    for (y = 0; y < H; ++y)
        for (x = 0; x < W; ++x)
            d[y * W + x] = (unsigned char)(x > 80 && y > 20 ? 255 : x > 50 && y > 40 ? 128 : x > 20 && y > 10 ? 64 : 0);
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(d, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_OK);
    for (x = 0; x < W * H; ++x) shaded_seed += out[x] < 255;
    p.layer_spacing = 64;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(d, W, H, 0), ambs_image_make(out, W, H, 0)), AMBS_OK);
    for (x = 0; x < W * H; ++x) shaded += out[x] < 255;
    CHECK_EQ_INT(shaded_seed, 0);
    CHECK(shaded > 100);
}

/* The SIMD finish divides by S in float; it is exact for every numerator
   the 8-bit path can make (brute force, all S and all level sums). */
static void test_layer_spacing_float_division(void)
{
    int s, lsum, bad = 0;
    for (s = 1; s <= 255; ++s)
        for (lsum = 0; lsum <= AMBS_MAX_SAMPLES * 255; ++lsum) {
            int n = 1024 * lsum + s / 2;
            volatile float q = (float)n / (float)s;
            bad += (int)q != n / s;
        }
    CHECK_EQ_INT(bad, 0);
}

/* A plan re-derived from its own table (params.layers = plan.layers, as a
   game changing one parameter may do): the table is read before the plan
   is cleared, so it is the plan a table of the caller's gives. And a table
   with a reach of AMBS_MAX_SHIFT, whose tile's size overflowed an int (a
   hostile trial's UBSan report), gives the reference's bytes. */
static void test_layer_table_from_its_plan(void)
{
    enum { W = 24, H = 16 };
    static const unsigned char mine[] = {0, 30, 100, 180, 250};
    unsigned char depth[W * H], got[W * H], want[W * H];
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_ambient_plan plan, fresh;
    int i;
    for (i = 0; i < W * H; ++i) depth[i] = mine[hash2((unsigned)i, 9u) % 5];
    ap.layers = mine;
    ap.layer_count = 5;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    ap.cutoff = 0.1f;
    CHECK_EQ_INT(ambs_ambient_plan_init(&fresh, &ap), AMBS_OK);
    ap.layers = plan.layers;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    CHECK(memcmp(&plan, &fresh, sizeof plan) == 0);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8_reference(&fresh, ambs_image_make(depth, W, H, 0), ambs_image_make(want, W, H, 0)),
                 AMBS_OK);
    CHECK(memcmp(got, want, sizeof got) == 0);
    ap = ambs_ambient_default();
    ap.layers = mine;
    ap.layer_count = 5;
    ap.spread_x = ap.spread_y = (float)AMBS_MAX_SHIFT;
    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(got, W, H, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_ambient_u8_reference(&plan, ambs_image_make(depth, W, H, 0), ambs_image_make(want, W, H, 0)),
                 AMBS_OK);
    CHECK(memcmp(got, want, sizeof got) == 0);
}

/* Every vector kernel this build has against the reference, on the maps
   that sit on the model's edges: steps at threshold and cutoff, maximal
   casters with 64 samples, offsets beyond the image, flat and random
   depth; 1x1, 1xN, Nx1 and wide images with odd strides; spacings with
   the 16-bit finish (4, 64) and the scalar one (37); every row split. */
static void test_fast_path_adversarial(void)
{
    static const int sizes[][2] = {{1, 1}, {1, 40}, {40, 1}, {31, 2}, {33, 17}, {100, 3}, {257, 5}, {70, 70}};
    static const int spacings[] = {4, 64, 37};
    static unsigned char d[300 * 80], fast[300 * 80], ref[300 * 80];
    static float ones[2 * AMBS_MAX_SAMPLES];
    size_t k, sp;
    int kind, set, bad = 0, i;
    for (i = 0; i < 2 * AMBS_MAX_SAMPLES; ++i) ones[i] = i % 2 ? 0.0f : 1.0f; /* every sample 1 px right */
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k)
        for (kind = 0; kind < 4; ++kind)
            for (set = 0; set < 3; ++set)
                for (sp = 0; sp < sizeof spacings / sizeof spacings[0]; ++sp) {
                    int w = sizes[k][0], h = sizes[k][1], stride = w + 3 + (int)sp, x, y, split;
                    ambs_ambient_params p = ambs_ambient_default();
                    ambs_ambient_plan plan;
                    p.layer_spacing = spacings[sp];
                    if (set == 1) { p.sample_count = AMBS_MAX_SAMPLES; p.samples = ones; p.spread_x = 1.0f; p.spread_y = 0.0f; p.offset_x = 0.0f; p.offset_y = 0.0f; }
                    if (set == 2) { p.spread_x = 300.0f; p.spread_y = 90.0f; p.cutoff = 1.0f; } /* beyond the image */
                    CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &p), AMBS_OK);
                    for (y = 0; y < h; ++y)
                        for (x = 0; x < stride; ++x) {
                            unsigned r = hash2((unsigned)x, (unsigned)(y * 7 + kind));
                            int v = kind == 0 ? 100 + (int)((x / 2 + y) % 4) * (plan.level_min - 1 + (int)(r % 3)) /* steps at threshold */
                                  : kind == 1 ? ((x + y) % 5 ? 255 : 0)                                    /* maximal casters */
                                  : kind == 2 ? 77                                                         /* flat */
                                  : (int)(r % 256);
                            d[y * stride + x] = (unsigned char)(v < 0 ? 0 : v > 255 ? 255 : v);
                        }
                    CHECK_EQ_INT(ambs_ambient_u8_reference_rows(&plan, ambs_image_make(d, w, h, stride),
                        ambs_image_make(ref, w, h, stride), 0, h), AMBS_OK);
                    for (split = 0; split <= h; split += h > 8 ? h / 4 : 1) {
                        memset(fast, 9, sizeof fast);
                        CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, ambs_image_make(d, w, h, stride),
                            ambs_image_make(fast, w, h, stride), 0, split), AMBS_OK);
                        CHECK_EQ_INT(ambs_ambient_u8_rows(&plan, ambs_image_make(d, w, h, stride),
                            ambs_image_make(fast, w, h, stride), split, h), AMBS_OK);
                        for (y = 0; y < h; ++y) bad += memcmp(fast + y * stride, ref + y * stride, (size_t)w) != 0;
                    }
                    { /* the blur of these maps: mostly 255 with shaded spots, flat blocks and not */
                        static unsigned char t1[300 * 80], b1[300 * 80], t2[300 * 80], b2[300 * 80];
                        ambs_blur_params bp = ambs_blur_default();
                        ambs_blur_plan blur;
                        bp.sigma = set == 2 ? 5.0f : 2.0f;
                        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
                        CHECK_EQ_INT(ambs_blur_u8(&blur, ambs_image_make(ref, w, h, stride),
                            ambs_image_make(NULL, w, h, 0), ambs_image_make(t1, w, h, 0),
                            ambs_image_make(b1, w, h, 0)), AMBS_OK);
                        CHECK_EQ_INT(ambs_blur_u8_reference(&blur, ambs_image_make(ref, w, h, stride),
                            ambs_image_make(NULL, w, h, 0), ambs_image_make(t2, w, h, 0),
                            ambs_image_make(b2, w, h, 0)), AMBS_OK);
                        bad += memcmp(b1, b2, (size_t)w * (size_t)h) != 0;
                    }
                }
    CHECK_EQ_INT(bad, 0);
}

/* Which kernels ran: the build says what it expects (the Makefile builds
   the test once per target and names it). */
static void test_cpu_path(void)
{
    const char *path = ambs_cpu_path();
    printf("  vector path: %s\n", path);
    CHECK(path != NULL);
#ifdef AMBS_TEST_EXPECT_PATH
    CHECK(strncmp(path, AMBS_TEST_EXPECT_PATH, strlen(AMBS_TEST_EXPECT_PATH)) == 0);
#endif
}
