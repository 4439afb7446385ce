/* test_stack - the stack each CPU call needs, as the manual gives it for a
   job system's threads: each call runs on a thread whose stack was filled
   with a pattern beforehand, and the deepest byte it changed is measured
   (the thread's own few KB included, as a thread's size must hold them).
   The claims are held where they were measured (x86-64, gcc or clang, an
   optimised build without sanitizers); elsewhere the sizes are printed. */
#define _POSIX_C_SOURCE 200112L
#define AMBSHADOW_IMPLEMENTATION
#define AMBSHADOW_NO_GL
#include "../ambshadow.h"
#include "../examples/scene_build.h"
#include "test.h"

#include <pthread.h>

enum { W = 640, H = 360, STACK = 1 << 20, KB = 1024 };

#if defined(__x86_64__) && defined(__OPTIMIZE__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define STACK_CLAIMS 1 /* the manual's figures: held here */
#else
#define STACK_CLAIMS 0
#endif

typedef enum call { SHADE, AMBIENT, BLUR, COMPOSITE } call;
typedef struct job {
    call what;
    const ambs_ambient_plan *plan;
    const ambs_blur_plan *blur;
    ambs_result result;
} job;

static unsigned char colour[W * H * 4], depth[W * H], raw[W * H], tmp[W * H], blurred[W * H], out[W * H * 4];
static unsigned char *scratch;

static void *run(void *arg)
{
    job *j = (job *)arg;
    ambs_image d = ambs_image_make(depth, W, H, 0), r = ambs_image_make(raw, W, H, 0);
    ambs_image b = ambs_image_make(blurred, W, H, 0);
    switch (j->what) {
    case SHADE: {
        ambs_shade_desc s = {.depth = depth, .colour = colour, .out = out, .width = W, .height = H,
                             .ambient = j->plan, .blur = j->blur, .scratch = scratch};
        s.scratch_size = ambs_shade_scratch_size(j->blur, W, 0);
        j->result = ambs_shade(&s);
    } break;
    case AMBIENT: j->result = ambs_ambient_u8(j->plan, d, r); break;
    case BLUR: j->result = ambs_blur_u8(j->blur, r, d, ambs_image_make(tmp, W, H, 0), b); break;
    default: {
        ambs_composite_params cp = ambs_composite_default();
        j->result = ambs_composite(&cp, ambs_image_make(colour, W, H, 0), b, ambs_image_make(out, W, H, 0));
    }
    }
    return NULL;
}

/* Bytes of stack the call used on its thread; 0 where no thread could run it. */
static size_t stack_used(job *j)
{
    unsigned char *stack = NULL;
    pthread_attr_t attr;
    pthread_t thread;
    size_t i;
    int ok;
    if (posix_memalign((void **)&stack, 4096, STACK) != 0) return 0;
    memset(stack, 0xA5, STACK);
    ok = pthread_attr_init(&attr) == 0;
    ok = ok && pthread_attr_setstack(&attr, stack, STACK) == 0 && pthread_create(&thread, &attr, run, j) == 0;
    if (ok) pthread_join(thread, NULL);
    for (i = 0; i < STACK && stack[i] == 0xA5; ++i) {
    }
    free(stack);
    return ok ? STACK - i : 0;
}

/* Every call the manual gives a stack for, on the plans that reach deepest:
   the defaults, each named level, a layer table, half resolution, and the
   seed shader's geometry for 8K (a reach too wide for the ambient's edge
   ring, whose edges then gather their own: a hostile trial's 47.6 KB). */
static void test_stack_claims(void)
{
    static const unsigned char layers[] = {0, 40, 48, 56, 64, 72, 80, 100, 130};
    static const struct { call what; const char *name; size_t claim_kb; } calls[] = {
        {SHADE, "ambs_shade_rows", 36}, {AMBIENT, "ambs_ambient_u8", 52}, {BLUR, "ambs_blur_u8", 36},
        {COMPOSITE, "ambs_composite", 12}};
    size_t most[4] = {0, 0, 0, 0};
    int c, v;
    scene s;
    CHECK(scene_build(&s, W, H));
    CHECK_EQ_INT(scene_draw(&s, 0.0, colour, depth), AMBS_OK);
    scene_free(&s);
    memset(raw, 200, sizeof raw);
    scratch = (unsigned char *)malloc(3 * (64 + 2 * AMBS_MAX_BLUR_RADIUS) * W + (1 << 16));
    CHECK(scratch != NULL);
    if (!scratch) return;
    for (v = 0; v < 9; ++v) {
        ambs_ambient_params ap = v == 8 ? ambs_ambient_seed_shader(7680, 4320) : ambs_ambient_seed_shader(W, H);
        ambs_blur_params bp = ambs_blur_default();
        ambs_ambient_plan plan;
        ambs_blur_plan blur;
        if (v >= 1 && v <= 5) ambs_quality_apply((ambs_quality)(v - 1), &ap, &bp); /* SEED .. ULTRA */
        if (v == 6) ap.layers = bp.layers = layers, ap.layer_count = bp.layer_count = 9, bp.depth_aware = 1;
        if (v == 7) ap.half_resolution = 1, bp.sigma = 20.0f; /* the widest blur too */
        CHECK_EQ_INT(ambs_ambient_plan_init(&plan, &ap), AMBS_OK);
        CHECK_EQ_INT(ambs_blur_plan_init(&blur, &bp), AMBS_OK);
        for (c = 0; c < 4; ++c) {
            job j;
            size_t used;
            j.what = calls[c].what;
            j.plan = &plan;
            j.blur = &blur;
            j.result = AMBS_ERR_BAD_ARGUMENT;
            if (v == 7 && j.what == SHADE) continue; /* refused: a half-size map's offsets */
            used = stack_used(&j);
            CHECK(used > 0);
            CHECK_EQ_INT(j.result, AMBS_OK);
            CHECK(ambs_shade_scratch_size(&blur, W, 0) <= 3 * (64 + 2 * AMBS_MAX_BLUR_RADIUS) * W + (1 << 16));
            if (used > most[c]) most[c] = used;
        }
    }
    for (c = 0; c < 4; ++c) {
        printf("  %s: %.1f KB of stack at most (the manual: a %d KB thread)\n", calls[c].name,
               (double)most[c] / KB, (int)calls[c].claim_kb);
        if (STACK_CLAIMS) CHECK(most[c] <= calls[c].claim_kb * KB);
    }
    if (!STACK_CLAIMS) printf("  (not x86-64 with an optimised build: the sizes printed, not held)\n");
    free(scratch);
}

int main(int argc, char **argv)
{
    const char *suite = test_args(argc, argv, "test_stack");
    TEST(test_stack_claims);
    return test_summary(suite);
}
