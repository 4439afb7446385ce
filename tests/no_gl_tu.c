/* no_gl_tu.c - AMBSHADOW_NO_GL leaves out every GL declaration and all
   GL code: ambs_gl must not exist. */
#define AMBSHADOW_NO_GL
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"

typedef int ambs_gl; /* would clash if the GL part were declared */

int main(void)
{
    ambs_gl unused = 0;
    return unused + (ambs_result_string(AMBS_OK)[0] == 's' ? 0 : 1);
}
