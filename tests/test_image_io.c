/* test_image_io.c - the examples' image code: PNM files round-trip, and
   a written PNG is checked by an independent reader here: signature,
   chunk order, every CRC (bitwise, no table), the zlib header, each
   stored block's LEN/NLEN, the Adler-32, and the pixels row by row. */
#include "../examples/image_io.h"
#include "test.h"

#include <stdlib.h>
#include <string.h>

static unsigned long be32(const unsigned char *p)
{
    return ((unsigned long)p[0] << 24) | ((unsigned long)p[1] << 16) | ((unsigned long)p[2] << 8) | p[3];
}

static unsigned long crc_bitwise(const unsigned char *p, size_t n)
{
    unsigned long c = 0xFFFFFFFFUL;
    size_t i;
    int b;
    for (i = 0; i < n; ++i) {
        c ^= p[i];
        for (b = 0; b < 8; ++b) c = (c >> 1) ^ (0xEDB88320UL & (0UL - (c & 1)));
    }
    return c ^ 0xFFFFFFFFUL;
}

static unsigned char *read_all(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    unsigned char *buf;
    long len;
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    len = ftell(f);
    fseek(f, 0, SEEK_SET);
    buf = (unsigned char *)malloc((size_t)len);
    *n = buf && fread(buf, 1, (size_t)len, f) == (size_t)len ? (size_t)len : 0;
    fclose(f);
    return buf;
}

/* Checks the PNG at path holds exactly w x h x channels pixels px. */
static void check_png(const char *path, const unsigned char *px, int w, int h, int channels)
{
    static const unsigned char sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    static const int colour_type[5] = {-1, 0, -1, 2, 6};
    size_t n = 0, at = 8, z = 0, zlen = 0, raw_at = 0, row = (size_t)w * (size_t)channels + 1;
    unsigned char *f = read_all(path, &n), *zdata = NULL, *raw;
    unsigned long a = 1, b = 0;
    int chunk = 0, done = 0;
    raw = (unsigned char *)malloc(row * (size_t)h);
    CHECK(f && raw && n > 8 && memcmp(f, sig, 8) == 0);
    if (!f || !raw) return;
    while (at + 12 <= n && !done) {
        size_t len = be32(f + at);
        const unsigned char *type = f + at + 4;
        CHECK(at + 12 + len <= n);
        if (at + 12 + len > n) break;
        CHECK_EQ_INT(be32(f + at + 8 + len), crc_bitwise(type, len + 4));
        if (chunk == 0) { /* IHDR first */
            CHECK(memcmp(type, "IHDR", 4) == 0 && len == 13);
            CHECK(be32(f + at + 8) == (unsigned long)w && be32(f + at + 12) == (unsigned long)h);
            CHECK(f[at + 16] == 8 && f[at + 17] == colour_type[channels]);
        } else if (memcmp(type, "IDAT", 4) == 0) {
            zdata = f + at + 8;
            zlen = len;
        } else {
            CHECK(memcmp(type, "IEND", 4) == 0 && len == 0);
            done = 1;
        }
        at += 12 + len;
        ++chunk;
    }
    CHECK(done && zdata && zlen >= 6);
    if (!zdata) return;
    CHECK(zdata[0] == 0x78 && ((zdata[0] << 8) | zdata[1]) % 31 == 0); /* zlib header check bits */
    z = 2;
    for (;;) { /* stored blocks */
        int final;
        size_t len;
        if (z + 5 > zlen) break;
        final = zdata[z] & 1;
        CHECK_EQ_INT(zdata[z] >> 1, 0); /* BTYPE 00 */
        len = (size_t)zdata[z + 1] | ((size_t)zdata[z + 2] << 8);
        CHECK_EQ_INT(len ^ 0xFFFF, (size_t)zdata[z + 3] | ((size_t)zdata[z + 4] << 8));
        z += 5;
        CHECK(z + len <= zlen && raw_at + len <= row * (size_t)h);
        if (z + len > zlen || raw_at + len > row * (size_t)h) break;
        memcpy(raw + raw_at, zdata + z, len);
        raw_at += len;
        z += len;
        if (final) break;
    }
    CHECK_EQ_INT(raw_at, row * (size_t)h);
    for (at = 0; at < raw_at; ++at) {
        a = (a + raw[at]) % 65521;
        b = (b + a) % 65521;
    }
    CHECK(z + 4 <= zlen && be32(zdata + z) == ((b << 16) | a));
    for (at = 0; at < (size_t)h; ++at) {
        CHECK_EQ_INT(raw[at * row], 0); /* filter: none */
        CHECK(memcmp(raw + at * row + 1, px + at * (row - 1), row - 1) == 0);
    }
    free(f);
    free(raw);
}

static void test_png_writer(void)
{
    static const int sizes[][2] = {{1, 1}, {3, 2}, {200, 130}, {300, 300}}; /* the last spans blocks */
    size_t k;
    int c;
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; ++k)
        for (c = 1; c <= 4; ++c) {
            int w = sizes[k][0], h = sizes[k][1];
            size_t n = (size_t)w * (size_t)h * (size_t)c, i;
            unsigned char *px;
            if (c == 2) continue; /* no grey+alpha PNGs */
            px = (unsigned char *)malloc(n);
            CHECK(px != NULL);
            if (!px) return;
            for (i = 0; i < n; ++i) px[i] = (unsigned char)(i * 2654435761u >> 13);
            CHECK(img_write_path("build/test_image_io.png", px, w, h, c));
            check_png("build/test_image_io.png", px, w, h, c);
            free(px);
        }
}

static void test_pnm_round_trip(void)
{
    unsigned char px[5 * 4 * 3];
    char err[128];
    img back;
    int c;
    size_t i;
    for (i = 0; i < sizeof px; ++i) px[i] = (unsigned char)(i * 37);
    for (c = 1; c <= 3; c += 2) {
        CHECK(img_write_path("build/test_image_io.pnm", px, 5, 4, c));
        CHECK(img_load_pnm("build/test_image_io.pnm", &back, err, sizeof err));
        CHECK(back.width == 5 && back.height == 4 && back.channels == c);
        CHECK(back.pixels && memcmp(back.pixels, px, (size_t)(5 * 4 * c)) == 0);
        free(back.pixels);
    }
    CHECK(!img_load_pnm("build/no_such_file.pnm", &back, err, sizeof err) && err[0]);
}

int main(int argc, char **argv)
{
    const char *suite = test_args(argc, argv, "test_image_io");
    TEST(test_png_writer);
    TEST(test_pnm_round_trip);
    return test_summary(suite);
}
