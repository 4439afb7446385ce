/* fuzz_reader.h - the fuzz targets' input reader: values taken from the
   front of the fuzzer's bytes, zero once they run out (so every input,
   however short, is a whole case). */
#ifndef FUZZ_READER_H
#define FUZZ_READER_H

#include <stdint.h>
#include <string.h>

typedef struct reader { const uint8_t *p; size_t n; } reader;

static inline void take(reader *r, void *out, size_t k)
{
    memset(out, 0, k);
    if (r->n < k) k = r->n;
    memcpy(out, r->p, k);
    r->p += k;
    r->n -= k;
}

static inline float take_float(reader *r) { float v; take(r, &v, sizeof v); return v; }
static inline int take_int(reader *r) { int v; take(r, &v, sizeof v); return v; }
static inline uint32_t take_u32(reader *r) { uint32_t v; take(r, &v, sizeof v); return v; }

#endif /* FUZZ_READER_H */
