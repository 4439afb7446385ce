/* tests/cpu/composite.c - part of test_cpu.c (one program: tests/test_cpu.c
   includes every part, then runs the tests in main): the composite: every
   rounding, strength, tint, over. */

/* ---- composite ------------------------------------------------------------------------ */

static void test_composite_rounding_exhaustive(void)
{
    static unsigned char rgba[256 * 256 * 4], amb[256 * 256], out[256 * 256 * 4];
    ambs_composite_params cp = ambs_composite_default();
    int c, a, bad = 0;
    for (a = 0; a < 256; ++a)
        for (c = 0; c < 256; ++c) {
            unsigned char *p = rgba + 4 * (a * 256 + c);
            p[0] = (unsigned char)c;
            p[1] = (unsigned char)(255 - c);
            p[2] = (unsigned char)(c ^ 0x5A);
            p[3] = (unsigned char)(a ^ c);
            amb[a * 256 + c] = (unsigned char)a;
        }
    CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(rgba, 256, 256, 0), ambs_image_make(amb, 256, 256, 0),
        ambs_image_make(out, 256, 256, 0)), AMBS_OK);
    for (a = 0; a < 256; ++a)
        for (c = 0; c < 256 * 4; ++c) {
            int i = a * 256 * 4 + c;
            int want = c % 4 == 3 ? rgba[i] : (int)floor(rgba[i] * a / 255.0 + 0.5);
            bad += out[i] != want;
        }
    CHECK_EQ_INT(bad, 0);
    /* strength 0 (a zeroed struct) is refused, not a silent "no shadow";
       a strength that rounds to s = 0 leaves the colour unchanged. */
    cp.strength = 0.0f;
    CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(rgba, 256, 256, 0), ambs_image_make(amb, 256, 256, 0),
        ambs_image_make(out, 256, 256, 0)), AMBS_ERR_BAD_STRENGTH);
    cp.strength = 0.001f;
    CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(rgba, 256, 256, 0), ambs_image_make(amb, 256, 256, 0),
        ambs_image_make(out, 256, 256, 0)), AMBS_OK);
    CHECK(memcmp(out, rgba, sizeof rgba) == 0);
    /* in place gives the same bytes */
    cp.strength = 1.0f;
    CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(rgba, 256, 256, 0), ambs_image_make(amb, 256, 256, 0),
        ambs_image_make(out, 256, 256, 0)), AMBS_OK);
    CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(rgba, 256, 256, 0), ambs_image_make(amb, 256, 256, 0),
        ambs_image_make(rgba, 256, 256, 0)), AMBS_OK);
    CHECK(memcmp(out, rgba, sizeof rgba) == 0);
}

static void test_composite_strength_tint(void)
{
    /* strength 0.5 -> s = 128; a = 0: ae = 255 - 128 = 127.
       tint 255: f = 127 + 128 = 255 -> c;  tint 128: f = 127 + 64 = 191
       -> 200*191/255 = 149.8 -> 150;  tint 0: f = 127 -> 99.6 -> 100. */
    unsigned char rgba[4] = {200, 200, 200, 77}, amb[1] = {0}, out[4];
    ambs_composite_params cp = ambs_composite_default();
    cp.strength = 0.5f;
    cp.tint[0] = 255;
    cp.tint[1] = 128;
    cp.tint[2] = 0;
    CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(rgba, 1, 1, 0), ambs_image_make(amb, 1, 1, 0),
        ambs_image_make(out, 1, 1, 0)), AMBS_OK);
    CHECK(out[0] == 200 && out[1] == 150 && out[2] == 100 && out[3] == 77);
    amb[0] = 255; /* no shadow: colour unchanged whatever the tint */
    CHECK_EQ_INT(ambs_composite(&cp, ambs_image_make(rgba, 1, 1, 0), ambs_image_make(amb, 1, 1, 0),
        ambs_image_make(out, 1, 1, 0)), AMBS_OK);
    CHECK(memcmp(out, rgba, 4) == 0);
}

/* The composite against the header's per-pixel formula written out here
   for every ambient byte, several colours, strengths and tints, both blend
   modes ("over": what out held, behind, by the colour's alpha), at a width
   of whole vector blocks and one with a scalar tail; the fast path and the
   reference (ambs_composite_reference, no kernel) alike. */
static void test_composite_formula(void)
{
    static const float strengths[] = {0.001f, 0.2f, 0.5f, 0.77f, 1.0f};
    static const unsigned char tints[][3] = {{0, 0, 0}, {255, 255, 255}, {30, 140, 255}, {1, 128, 254}};
    static const int widths[] = {256, 253};
    unsigned char rgba[256 * 4], amb[256], out[256 * 4], behind[256 * 4];
    size_t s, t, wi;
    int a, c, over, ref, bad = 0;
    for (a = 0; a < 256; ++a) {
        amb[a] = (unsigned char)a;
        for (c = 0; c < 4; ++c) {
            rgba[4 * a + c] = (unsigned char)hash2((unsigned)a, (unsigned)c);
            behind[4 * a + c] = (unsigned char)hash2((unsigned)a + 1000u, (unsigned)c);
        }
    }
    rgba[4 * 7 + 3] = 0; /* the alpha extremes */
    rgba[4 * 8 + 3] = 255;
    for (ref = 0; ref < 2; ++ref)
    for (over = 0; over < 2; ++over)
        for (wi = 0; wi < sizeof widths / sizeof widths[0]; ++wi)
            for (s = 0; s < sizeof strengths / sizeof strengths[0]; ++s)
                for (t = 0; t < sizeof tints / sizeof tints[0]; ++t) {
                    ambs_composite_params cp = ambs_composite_default();
                    int sq = (int)floor(strengths[s] * 255.0 + 0.5), w = widths[wi];
                    cp.strength = strengths[s];
                    cp.blend = over ? AMBS_BLEND_OVER : AMBS_BLEND_REPLACE;
                    memcpy(cp.tint, tints[t], 3);
                    memcpy(out, behind, sizeof out);
                    ambs_image c_img = ambs_image_make(rgba, w, 1, 0), a_img = ambs_image_make(amb, w, 1, 0);
                    ambs_image o_img = ambs_image_make(out, w, 1, 0);
                    CHECK_EQ_INT(ref ? ambs_composite_reference(&cp, c_img, a_img, o_img)
                                     : ambs_composite(&cp, c_img, a_img, o_img), AMBS_OK);
                    for (a = 0; a < w; ++a) {
                        int ae = 255 - ((255 - a) * sq + 127) / 255, alpha = rgba[4 * a + 3];
                        for (c = 0; c < 3; ++c) {
                            int f = ae + ((255 - ae) * tints[t][c] + 127) / 255;
                            int v = (rgba[4 * a + c] * f + 127) / 255;
                            if (over) v += (behind[4 * a + c] * (255 - alpha) + 127) / 255;
                            bad += out[4 * a + c] != (v > 255 ? 255 : v);
                        }
                        bad += out[4 * a + 3] != (over ? alpha + (behind[4 * a + 3] * (255 - alpha) + 127) / 255 : alpha);
                    }
                    bad += memcmp(out + 4 * w, behind + 4 * w, (size_t)(4 * (256 - w))) != 0; /* nothing past the row */
                }
    CHECK_EQ_INT(bad, 0);
}
