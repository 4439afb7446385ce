/* tests/cpu/sprites.c - part of test_cpu.c (one program: tests/test_cpu.c
   includes every part, then runs the tests in main): the sprite pass:
   blending, clipping, sheets and flips. */

/* ---- sprites ---------------------------------------------------------------------------- */

static void test_draw_sprites(void)
{
    static const unsigned char px[16] = {200, 100, 50, 0, 200, 100, 50, 127,
                                         200, 100, 50, 128, 200, 100, 50, 255};
    unsigned char colour[16], depth[4];
    ambs_sprite s;
    int x, c;
    memset(&s, 0, sizeof s);
    s.rgba = px;
    s.width = 4;
    s.height = 1;
    s.depth = 77;
    for (x = 0; x < 4; ++x) {
        colour[4 * x] = 10;
        colour[4 * x + 1] = 20;
        colour[4 * x + 2] = 30;
        colour[4 * x + 3] = 255;
    }
    memset(depth, 0, 4);
    CHECK_EQ_INT(ambs_draw_sprites(&s, 1, ambs_image_make(colour, 4, 1, 0), ambs_image_make(depth, 4, 1, 0)), AMBS_OK);
    CHECK(depth[0] == 0 && depth[1] == 0 && depth[2] == 77 && depth[3] == 77); /* alpha test */
    for (x = 0; x < 4; ++x) {
        int a = px[4 * x + 3];
        static const int dst[3] = {10, 20, 30};
        for (c = 0; c < 3; ++c)
            CHECK_EQ_INT(colour[4 * x + c], (int)floor((px[4 * x + c] * a + dst[c] * (255 - a)) / 255.0 + 0.5));
        CHECK_EQ_INT(colour[4 * x + 3], 255);
    }
    /* Clipping: half off the left edge, far off screen, a huge negative y. */
    memset(depth, 0, 4);
    s.x = -2;
    CHECK_EQ_INT(ambs_draw_sprites(&s, 1, ambs_image_make(NULL, 4, 1, 0), ambs_image_make(depth, 4, 1, 0)), AMBS_OK);
    CHECK(depth[0] == 77 && depth[1] == 77 && depth[2] == 0 && depth[3] == 0);
    memset(depth, 0, 4);
    s.x = INT_MAX - 1;
    CHECK_EQ_INT(ambs_draw_sprites(&s, 1, ambs_image_make(NULL, 4, 1, 0), ambs_image_make(depth, 4, 1, 0)), AMBS_OK);
    s.x = 0;
    s.y = INT_MIN;
    CHECK_EQ_INT(ambs_draw_sprites(&s, 1, ambs_image_make(NULL, 4, 1, 0), ambs_image_make(depth, 4, 1, 0)), AMBS_OK);
    CHECK(depth[0] == 0 && depth[1] == 0 && depth[2] == 0 && depth[3] == 0);
}

/* A sprite sheet's cell, mirrored: the same pixels as the cell cut out and
   mirrored by hand, drawn whole; cells outside the image refused. */
static void test_sprite_cells_and_flips(void)
{
    enum { SW = 7, SH = 5, W = 12, H = 9 };
    static unsigned char sheet[SW * SH * 4], cut[3 * 4 * 4];
    unsigned char c1[W * H * 4], d1[W * H], c2[W * H * 4], d2[W * H];
    ambs_sprite cell, whole;
    int flip, pos, x, y, i;
    for (i = 0; i < SW * SH * 4; ++i) sheet[i] = (unsigned char)hash2((unsigned)i, 4u);
    for (i = 0; i < SW * SH; ++i) sheet[4 * i + 3] = (unsigned char)(i % 3 == 0 ? 0 : i % 3 == 1 ? 255 : 140);
    for (flip = 0; flip < 4; ++flip)
        for (pos = 0; pos < 3; ++pos) {
            static const int at[3][2] = {{2, 3}, {-1, -2}, {10, 7}}; /* inside, off the top left, off the bottom right */
            memset(&cell, 0, sizeof cell);
            cell.rgba = sheet;
            cell.width = SW;
            cell.height = SH;
            cell.src_x = 2;
            cell.src_y = 1;
            cell.src_width = 3;
            cell.src_height = 4;
            cell.flip = flip;
            cell.x = at[pos][0];
            cell.y = at[pos][1];
            cell.depth = 99;
            for (y = 0; y < 4; ++y) /* the cell by hand, mirrored by hand */
                for (x = 0; x < 3; ++x)
                    memcpy(cut + 4 * (y * 3 + x),
                           sheet + 4 * ((1 + (flip & AMBS_FLIP_Y ? 3 - y : y)) * SW + 2 + (flip & AMBS_FLIP_X ? 2 - x : x)), 4);
            whole = cell;
            whole.rgba = cut;
            whole.width = 3;
            whole.height = 4;
            whole.src_x = whole.src_y = whole.src_width = whole.src_height = whole.flip = 0;
            for (i = 0; i < W * H * 4; ++i) c1[i] = c2[i] = (unsigned char)(i * 3);
            memset(d1, 7, sizeof d1);
            memset(d2, 7, sizeof d2);
            CHECK_EQ_INT(ambs_draw_sprites(&cell, 1, ambs_image_make(c1, W, H, 0),
                ambs_image_make(d1, W, H, 0)), AMBS_OK);
            CHECK_EQ_INT(ambs_draw_sprites(&whole, 1, ambs_image_make(c2, W, H, 0),
                ambs_image_make(d2, W, H, 0)), AMBS_OK);
            CHECK(memcmp(c1, c2, sizeof c1) == 0 && memcmp(d1, d2, sizeof d1) == 0);
        }
    cell.flip = 4;
    CHECK_EQ_INT(ambs_draw_sprites(&cell, 1, ambs_image_make(c1, W, H, 0), ambs_image_make(d1, W, H, 0)), AMBS_ERR_BAD_SPRITE);
    cell.flip = 0;
    cell.src_x = 5; /* 5 + 3 > 7 */
    CHECK_EQ_INT(ambs_draw_sprites(&cell, 1, ambs_image_make(c1, W, H, 0), ambs_image_make(d1, W, H, 0)), AMBS_ERR_BAD_SPRITE);
    cell.src_x = -1;
    CHECK_EQ_INT(ambs_draw_sprites(&cell, 1, ambs_image_make(c1, W, H, 0), ambs_image_make(d1, W, H, 0)), AMBS_ERR_BAD_SPRITE);
    cell.src_x = 0;
    cell.src_height = -2;
    CHECK_EQ_INT(ambs_draw_sprites(&cell, 1, ambs_image_make(c1, W, H, 0), ambs_image_make(d1, W, H, 0)), AMBS_ERR_BAD_SPRITE);
    cell.src_height = 0; /* 0: the whole height from src_y = 1: 1 + 5 > 5 */
    CHECK_EQ_INT(ambs_draw_sprites(&cell, 1, ambs_image_make(c1, W, H, 0), ambs_image_make(d1, W, H, 0)), AMBS_ERR_BAD_SPRITE);
    cell.src_y = 0;
    CHECK_EQ_INT(ambs_draw_sprites(&cell, 1, ambs_image_make(c1, W, H, 0), ambs_image_make(d1, W, H, 0)), AMBS_OK);
}
