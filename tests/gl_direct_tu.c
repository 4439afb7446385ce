/* gl_direct_tu.c - AMBSHADOW_GL_DIRECT: a caller that already declares the
   GL functions (here through glcorearb.h's prototypes) needs no loader.
   Compiled and linked against libOpenGL; not run (it needs a context). */
#define GL_GLEXT_PROTOTYPES
#include <GL/glcorearb.h>

#define AMBSHADOW_GL_DIRECT
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"

int main(int argc, char **argv)
{
    ambs_gl *gl = NULL;
    ambs_gl_desc desc;
    (void)argv;
    memset(&desc, 0, sizeof desc);
    /* Only with a current context would this succeed; argc keeps it unrun. */
    if (argc > 99 && ambs_gl_create(&gl, &desc, NULL, 0) == AMBS_OK) ambs_gl_destroy(gl);
    return 0;
}
