/* static_tu.c - AMBSHADOW_STATIC: the whole library private to this file,
   unused functions and all, must still compile warning-free. */
#define AMBSHADOW_STATIC
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"

int main(void)
{
    ambs_blur_params bp = ambs_blur_default();
    ambs_blur_plan plan;
    return ambs_blur_plan_init(&plan, &bp) == AMBS_OK ? 0 : 1;
}
