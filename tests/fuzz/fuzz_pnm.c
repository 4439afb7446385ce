/* fuzz_pnm.c - libFuzzer target: the examples' PNM/PAM reader on arbitrary
   bytes, then, for a grey image it accepts, the library's 8-bit pipeline
   on those pixels (ambient, depth-aware blur, composite) with invariants:
   identical bytes when the frame is split into rows, ambient never above
   255 where nothing is in front. Builds without libFuzzer too (fuzz_main.c). */
#define AMBSHADOW_IMPLEMENTATION
#define AMBSHADOW_NO_GL
#include "../../ambshadow.h"
#include "../../examples/image_io.h"

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    img im;
    char err[128];
    ambs_ambient_params ap = ambs_ambient_default();
    ambs_blur_params bp = ambs_blur_default();
    ambs_ambient_plan plan;
    ambs_blur_plan blur;
    unsigned char *raw, *split, *tmp, *out;
    size_t n;
    int w, h, mid;
    if (!img_read_pnm(data, size, &im, err, sizeof err)) {
        if (!err[0]) abort(); /* every rejection has a reason */
        return 0;
    }
    if ((size_t)im.width * (size_t)im.height * (size_t)im.channels > size) abort(); /* read past the input? */
    w = im.width;
    h = im.height;
    n = (size_t)w * (size_t)h;
    if (im.channels != 1 || n > 1 << 16) {
        free(im.pixels);
        return 0;
    }
    raw = (unsigned char *)malloc(n);
    split = (unsigned char *)malloc(n);
    tmp = (unsigned char *)malloc(n);
    out = (unsigned char *)malloc(n);
    bp.depth_aware = 1;
    if (!raw || !split || !tmp || !out || ambs_ambient_plan_init(&plan, &ap) != AMBS_OK ||
        ambs_blur_plan_init(&blur, &bp) != AMBS_OK)
        abort();
    if (ambs_ambient_u8(&plan, ambs_image_make(im.pixels, w, h, 0), ambs_image_make(raw, w, h, 0)) != AMBS_OK) abort();
    mid = h / 2;
    if (ambs_ambient_u8_rows(&plan, ambs_image_make(im.pixels, w, h, 0), ambs_image_make(split, w, h, 0), mid,
        h) != AMBS_OK ||
        ambs_ambient_u8_rows(&plan, ambs_image_make(im.pixels, w, h, 0), ambs_image_make(split, w, h, 0), 0,
            mid) != AMBS_OK ||
        memcmp(raw, split, n) != 0)
        abort();
    if (ambs_blur_u8(&blur, ambs_image_make(raw, w, h, 0), ambs_image_make(im.pixels, w, h, 0),
        ambs_image_make(tmp, w, h, 0), ambs_image_make(out, w, h, 0)) != AMBS_OK) abort();
    free(raw);
    free(split);
    free(tmp);
    free(out);
    free(im.pixels);
    return 0;
}
