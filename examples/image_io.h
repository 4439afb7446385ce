/* image_io.h - the examples' own small image code: 8-bit PNM/PAM reading
   and writing, and an uncompressed (stored-deflate) PNG writer.
   Single header for the examples and tests only; not part of ambshadow.h.

   img_read_pnm parses P5 (PGM), P6 (PPM) and P7 (PAM: GRAYSCALE, RGB or
   RGB_ALPHA) with maxval 255 from memory, so a fuzzer can drive it; it
   rejects anything else with a one-line reason naming what it found, and
   never reads past the buffer. The writers write to an open FILE, or to a
   path (the _path forms). */
#ifndef IMAGE_IO_H
#define IMAGE_IO_H

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define IMG_MAX_DIMENSION 16384
#define IMG_MAX_FILE_BYTES ((size_t)1 << 30)

typedef struct img {
    int width, height, channels; /* channels: 1 grey, 3 RGB, 4 RGBA */
    unsigned char *pixels;       /* width * height * channels, packed */
} img;

typedef struct img__cursor {
    const unsigned char *p, *end;
} img__cursor;

static inline int img__space(int c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

/* Skips whitespace and '#' comments between PNM header fields. */
static inline void img__skip(img__cursor *c)
{
    while (c->p < c->end) {
        if (img__space(*c->p)) c->p++;
        else if (*c->p == '#') while (c->p < c->end && *c->p != '\n') c->p++;
        else break;
    }
}

/* A decimal field of at most 9 digits (so no overflow); -1 if there is none. */
static inline long img__number(img__cursor *c)
{
    long v = 0;
    int digits = 0;
    img__skip(c);
    while (c->p < c->end && *c->p >= '0' && *c->p <= '9') {
        if (++digits > 9) return -1;
        v = v * 10 + (*c->p++ - '0');
    }
    return digits ? v : -1;
}

static inline int img__fail(char *err, size_t errlen, const char *msg)
{
    if (err && errlen) snprintf(err, errlen, "%s", msg);
    return 0;
}

/* Reads one PAM header line "KEY value" into key/value; 0 at end of data,
   -1 for a key or value longer than its buffer (never cut short). */
static inline int img__pam_line(img__cursor *c, char *key, size_t keylen, char *value, size_t vallen)
{
    size_t k = 0, v = 0;
    int too_long = 0;
    while (c->p < c->end && (*c->p == '\n' || *c->p == ' ' || *c->p == '\t' || *c->p == '\r')) c->p++;
    if (c->p >= c->end) return 0;
    if (*c->p == '#') {
        while (c->p < c->end && *c->p != '\n') c->p++;
        key[0] = value[0] = 0;
        return 1;
    }
    while (c->p < c->end && !img__space(*c->p)) {
        if (k + 1 < keylen) key[k++] = (char)*c->p;
        else too_long = 1;
        c->p++;
    }
    key[k] = 0;
    while (c->p < c->end && (*c->p == ' ' || *c->p == '\t')) c->p++;
    while (c->p < c->end && *c->p != '\n') {
        if (v + 1 < vallen) value[v++] = (char)*c->p;
        else too_long = 1;
        c->p++;
    }
    while (v > 0 && img__space(value[v - 1])) v--;
    value[v] = 0;
    if (c->p < c->end) c->p++; /* the newline */
    return too_long ? -1 : 1;
}

static inline long img__parse_long(const char *s)
{
    long v = 0;
    int digits = 0;
    for (; *s; ++s) {
        if (*s < '0' || *s > '9' || ++digits > 9) return -1;
        v = v * 10 + (*s - '0');
    }
    return digits ? v : -1;
}

/* One numeric PAM field; its text is reported if it is not a number. */
static inline int img__pam_number(const char *key, const char *value, long *out, char *err, size_t errlen)
{
    *out = img__parse_long(value);
    if (*out >= 0) return 1;
    if (err && errlen) snprintf(err, errlen, "PAM %s '%s' is not a whole number", key, value);
    return 0;
}

/* The channels a PAM TUPLTYPE means, 0 for one this reader does not take. */
static inline long img__tupltype_depth(const char *t)
{
    if (!strcmp(t, "GRAYSCALE")) return 1;
    if (!strcmp(t, "RGB")) return 3;
    if (!strcmp(t, "RGB_ALPHA")) return 4;
    return 0;
}

static inline int img__pam_header(img__cursor *c, long *w, long *h, long *depth, long *maxval,
                           char *err, size_t errlen)
{
    static const char *const names[4] = {"WIDTH", "HEIGHT", "DEPTH", "MAXVAL"};
    long *fields[4];
    char key[16], value[64], tupltype[64] = "";
    int i;
    fields[0] = w;
    fields[1] = h;
    fields[2] = depth;
    fields[3] = maxval;
    *w = *h = *depth = *maxval = -1; /* -1: not given */
    for (;;) {
        int line = img__pam_line(c, key, sizeof key, value, sizeof value);
        if (!line) return img__fail(err, errlen, "truncated PAM header (no ENDHDR)");
        if (line < 0) return img__fail(err, errlen, "PAM header line too long");
        if (!strcmp(key, "ENDHDR")) {
            if (value[0]) return img__fail(err, errlen, "PAM ENDHDR with more on its line");
            break;
        }
        for (i = 0; i < 4 && strcmp(key, names[i]); ++i) {}
        if (i < 4) {
            if (*fields[i] >= 0) {
                if (err && errlen) snprintf(err, errlen, "PAM %s given twice", key);
                return 0;
            }
            if (!img__pam_number(key, value, fields[i], err, errlen)) return 0;
        } else if (!strcmp(key, "TUPLTYPE")) {
            if (tupltype[0]) return img__fail(err, errlen, "PAM TUPLTYPE given twice");
            snprintf(tupltype, sizeof tupltype, "%s", value);
        } else if (key[0] != 0) {
            if (err && errlen) snprintf(err, errlen, "unknown PAM header field %s", key);
            return 0;
        }
    }
    for (i = 0; i < 4; ++i)
        if (*fields[i] < 0) {
            if (err && errlen) snprintf(err, errlen, "PAM header has no %s", names[i]);
            return 0;
        }
    if (tupltype[0]) {
        long want = img__tupltype_depth(tupltype);
        if (!want) {
            if (err && errlen) snprintf(err, errlen, "PAM TUPLTYPE %s: only GRAYSCALE, RGB and RGB_ALPHA are read", tupltype);
            return 0;
        }
        if (want != *depth) {
            if (err && errlen) snprintf(err, errlen, "PAM TUPLTYPE %s needs DEPTH %ld, the header says %ld", tupltype, want, *depth);
            return 0;
        }
    }
    return 1;
}

/* Parses a whole PNM file held in memory. On success fills *out (free
   out->pixels with free()) and returns 1; else returns 0 with err set. */
static inline int img_read_pnm(const unsigned char *data, size_t size, img *out, char *err, size_t errlen)
{
    img__cursor c;
    long w, h, maxval, channels;
    size_t bytes;
    memset(out, 0, sizeof *out);
    if (!data || size < 2 || data[0] != 'P' || (data[1] != '5' && data[1] != '6' && data[1] != '7'))
        return img__fail(err, errlen, "not a binary PGM/PPM/PAM file (magic P5, P6 or P7)");
    c.p = data + 2;
    c.end = data + size;
    if (data[1] == '7') {
        if (c.p >= c.end || *c.p != '\n') return img__fail(err, errlen, "malformed PAM header");
        if (!img__pam_header(&c, &w, &h, &channels, &maxval, err, errlen)) return 0;
        if (channels != 1 && channels != 3 && channels != 4)
            return img__fail(err, errlen, "PAM DEPTH must be 1, 3 or 4");
    } else {
        channels = data[1] == '5' ? 1 : 3;
        if (c.p >= c.end || !(img__space(*c.p) || *c.p == '#'))
            return img__fail(err, errlen, "malformed PNM header (no space after the magic number)");
        w = img__number(&c);
        h = img__number(&c);
        maxval = img__number(&c);
        if (w < 0 || h < 0 || maxval < 0) return img__fail(err, errlen, "malformed PNM header");
        if (c.p < c.end && *c.p == '#') /* a comment right after maxval: its newline ends the header */
            while (c.p < c.end && *c.p != '\n') c.p++;
        if (c.p >= c.end || !img__space(*c.p)) return img__fail(err, errlen, "malformed PNM header");
        c.p++; /* exactly one whitespace byte before the raster */
    }
    if (w < 1 || h < 1 || w > IMG_MAX_DIMENSION || h > IMG_MAX_DIMENSION)
        return img__fail(err, errlen, "image size out of range (1..16384 per side)");
    if (maxval != 255) {
        if (err && errlen)
            snprintf(err, errlen, "maxval %ld, only 8-bit (255) is read: try pamdepth 255", maxval);
        return 0;
    }
    bytes = (size_t)w * (size_t)h * (size_t)channels;
    if ((size_t)(c.end - c.p) < bytes) return img__fail(err, errlen, "truncated pixel data");
    out->pixels = (unsigned char *)malloc(bytes);
    if (!out->pixels) return img__fail(err, errlen, "out of memory");
    memcpy(out->pixels, c.p, bytes);
    out->width = (int)w;
    out->height = (int)h;
    out->channels = (int)channels;
    return 1;
}

/* Reads a whole file (at most IMG_MAX_FILE_BYTES) and parses it. */
/* "what: the system's reason" (errno), e.g. "cannot open: No such file or directory". */
static inline int img__fail_errno(char *err, size_t errlen, const char *what)
{
    if (err && errlen) snprintf(err, errlen, "%s: %s", what, errno ? strerror(errno) : "unknown error");
    return 0;
}

static inline int img_load_pnm(const char *path, img *out, char *err, size_t errlen)
{
    FILE *f;
    unsigned char *buf = NULL;
    size_t size = 0, cap = 0;
    int ok;
    memset(out, 0, sizeof *out);
    errno = 0;
    f = fopen(path, "rb");
    if (!f) return img__fail_errno(err, errlen, "cannot open");
    for (;;) {
        size_t n;
        if (size == cap) {
            unsigned char *grown;
            if (cap >= IMG_MAX_FILE_BYTES) {
                free(buf);
                fclose(f);
                return img__fail(err, errlen, "file too large");
            }
            cap = cap ? cap * 2 : 65536;
            grown = (unsigned char *)realloc(buf, cap);
            if (!grown) {
                free(buf);
                fclose(f);
                return img__fail(err, errlen, "out of memory");
            }
            buf = grown;
        }
        errno = 0;
        n = fread(buf + size, 1, cap - size, f);
        size += n;
        if (n == 0) break;
    }
    ok = !ferror(f); /* a directory opens, then fails here: "Is a directory" */
    if (!ok) img__fail_errno(err, errlen, "cannot read");
    fclose(f);
    if (ok) ok = img_read_pnm(buf, size, out, err, errlen);
    free(buf);
    return ok;
}

/* Writes P5 (1 channel) or P6 (3 channels) from packed pixels to f. */
static inline int img_write_pnm(FILE *f, const unsigned char *pixels, int w, int h, int channels)
{
    size_t body = (size_t)w * (size_t)h * (size_t)channels;
    return fprintf(f, "P%c\n%d %d\n255\n", channels == 1 ? '5' : '6', w, h) > 0 &&
           fwrite(pixels, 1, body, f) == body;
}

static inline unsigned long img__crc(unsigned long crc, const unsigned char *p, size_t n)
{
    static unsigned long table[256];
    static int ready = 0;
    size_t i;
    if (!ready) {
        unsigned long k;
        for (k = 0; k < 256; ++k) {
            unsigned long c = k;
            int b;
            for (b = 0; b < 8; ++b) c = (c & 1) ? 0xEDB88320UL ^ (c >> 1) : c >> 1;
            table[k] = c;
        }
        ready = 1;
    }
    crc ^= 0xFFFFFFFFUL;
    for (i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xFF] ^ (crc >> 8);
    return crc ^ 0xFFFFFFFFUL;
}

static inline void img__be32(unsigned char *p, unsigned long v)
{
    p[0] = (unsigned char)(v >> 24);
    p[1] = (unsigned char)(v >> 16);
    p[2] = (unsigned char)(v >> 8);
    p[3] = (unsigned char)v;
}

static inline void img__chunk(FILE *f, const char *type, const unsigned char *data, size_t n, int *ok)
{
    unsigned char head[8], tail[4];
    unsigned long crc;
    img__be32(head, (unsigned long)n);
    memcpy(head + 4, type, 4);
    crc = img__crc(img__crc(0, head + 4, 4), data, n);
    img__be32(tail, crc);
    *ok &= fwrite(head, 1, 8, f) == 8 && fwrite(data, 1, n, f) == n && fwrite(tail, 1, 4, f) == 4;
}

/* Writes an 8-bit PNG, 1 (grey), 3 (RGB) or 4 (RGBA) channels, with the
   image data in stored (uncompressed) deflate blocks, to f. */
static inline int img_write_png(FILE *f, const unsigned char *pixels, int w, int h, int channels)
{
    static const unsigned char signature[8] = {137, 80, 78, 71, 13, 10, 26, 10};
    static const unsigned char colour_type[5] = {0, 0, 0, 2, 6};
    size_t row = (size_t)w * (size_t)channels + 1, raw = row * (size_t)h;
    size_t blocks = raw / 65535 + 1, zlen = 2 + raw + 5 * blocks + 4, i, z = 0, done = 0;
    unsigned long a = 1, b = 0;
    unsigned char ihdr[13], *zbuf;
    int ok = 1;
    zbuf = (unsigned char *)malloc(zlen);
    if (!zbuf) return 0;
    zbuf[z++] = 0x78; /* zlib header: deflate, 32K window, no dictionary */
    zbuf[z++] = 0x01;
    do { /* raw > 0: a PNG row holds at least its filter byte */
        size_t n = raw - done < 65535 ? raw - done : 65535;
        zbuf[z++] = (unsigned char)(done + n == raw); /* BFINAL, BTYPE 00 = stored */
        zbuf[z++] = (unsigned char)(n & 0xFF);
        zbuf[z++] = (unsigned char)(n >> 8);
        zbuf[z++] = (unsigned char)(~n & 0xFF);
        zbuf[z++] = (unsigned char)((~n >> 8) & 0xFF);
        for (i = 0; i < n; ++i, ++done) {
            size_t r = done / row, c = done % row;
            unsigned char v = c == 0 ? 0 : pixels[r * (row - 1) + c - 1]; /* filter 0 */
            zbuf[z++] = v;
            a = (a + v) % 65521;
            b = (b + a) % 65521;
        }
    } while (done < raw);
    img__be32(zbuf + z, (b << 16) | a);
    z += 4;
    img__be32(ihdr, (unsigned long)w);
    img__be32(ihdr + 4, (unsigned long)h);
    ihdr[8] = 8;
    ihdr[9] = colour_type[channels];
    ihdr[10] = ihdr[11] = ihdr[12] = 0;
    ok &= fwrite(signature, 1, 8, f) == 8;
    img__chunk(f, "IHDR", ihdr, 13, &ok);
    img__chunk(f, "IDAT", zbuf, z, &ok);
    img__chunk(f, "IEND", ihdr, 0, &ok); /* no data; fwrite wants a pointer */
    free(zbuf);
    return ok;
}

/* Whether path ends in ".png" (any case). */
static inline int img_is_png_path(const char *path)
{
    size_t n = strlen(path);
    return n >= 4 && path[n - 4] == '.' && (path[n - 3] | 32) == 'p' && (path[n - 2] | 32) == 'n' &&
           (path[n - 1] | 32) == 'g';
}

/* PNG (keeping alpha) or PNM: P5 for grey, P6 for RGB or RGBA (alpha
   dropped), to f. */
static inline int img_write_any(FILE *f, int png, const unsigned char *pixels, int w, int h, int channels)
{
    if (png) return img_write_png(f, pixels, w, h, channels);
    if (channels == 4) {
        size_t n = (size_t)w * (size_t)h, i;
        unsigned char *rgb = (unsigned char *)malloc(n * 3);
        int ok;
        if (!rgb) return 0;
        for (i = 0; i < n; ++i) memcpy(rgb + 3 * i, pixels + 4 * i, 3);
        ok = img_write_pnm(f, rgb, w, h, 3);
        free(rgb);
        return ok;
    }
    return img_write_pnm(f, pixels, w, h, channels);
}

/* img_write_any to a new file at path (PNG if it ends in .png); 0 on any
   error, errno saying why where the system said. */
static inline int img_write_path(const char *path, const unsigned char *pixels, int w, int h, int channels)
{
    FILE *f = fopen(path, "wb");
    int ok;
    if (!f) return 0;
    ok = img_write_any(f, img_is_png_path(path), pixels, w, h, channels);
    return fclose(f) == 0 && ok;
}

#endif /* IMAGE_IO_H */
