/* two_tu_main.c - uses ambshadow.h through its declarations only (the
   implementation lives in two_tu_impl.c); compiled as C and as C++. */
#include "../ambshadow.h"

#include <stdio.h>

int main(void)
{
    ambs_ambient_params p = ambs_ambient_default();
    ambs_ambient_plan plan;
    unsigned char depth[4] = {0, 0, 10, 10}, out[4];
    if (ambs_ambient_plan_init(&plan, &p) != AMBS_OK) return 1;
    if (ambs_ambient_u8(&plan, ambs_image_make(depth, 2, 2, 0), ambs_image_make(out, 2, 2, 0)) != AMBS_OK) return 1;
    if (ambs_ambient_u8(&plan, ambs_image_make(depth, 0, 2, 0), ambs_image_make(out, 0, 2, 0)) != AMBS_ERR_BAD_SIZE) return 1;
    printf("two translation units: ok (%s)\n", ambs_result_string(AMBS_ERR_BAD_SIZE));
    return 0;
}
