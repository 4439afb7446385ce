/* dump_glsl.c - writes every embedded shader, for each GLSL version the
   library targets, into DIR as NAME.VERSION.vert|frag: for glslangValidator
   (tests/test_glsl.sh) and for docs/glsl/ (make glsl), the shader text a
   web developer's engine takes.
   usage: dump_glsl DIR */
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"

#include <stdio.h>

int main(int argc, char **argv)
{
    /* in ambs_gl_shader_id's order; the array's size must be the count */
    static const char *const names[] = {
        "fullscreen", "sprite", "sprite_depth", "sprite_colour_depth",
        "ambient_u8", "ambient_f32", "blur", "composite", "show", "upsample", "game_sprite",
        "depth_window"};
    typedef char one_name_a_shader[sizeof names / sizeof names[0] == AMBS_GL_SHADER_COUNT ? 1 : -1];
    static const char *const versions[2][2] = {{"#version 330 core", "330"}, {"#version 300 es", "300es"}};
    char text[16384], path[4096];
    int id, v;
    (void)sizeof(one_name_a_shader);
    if (argc != 2) {
        fprintf(stderr, "usage: dump_glsl DIR\n");
        return 2;
    }
    for (v = 0; v < 2; ++v)
        for (id = 0; id < AMBS_GL_SHADER_COUNT; ++id) {
            int n = ambs_gl_shader_text((ambs_gl_shader_id)id, versions[v][0], text, (int)sizeof text);
            FILE *f;
            if (n < 0 || n >= (int)sizeof text) return 1;
            snprintf(path, sizeof path, "%s/%s.%s.%s", argv[1], names[id], versions[v][1],
                     id <= AMBS_GL_VS_SPRITE ? "vert" : "frag");
            f = fopen(path, "w");
            if (!f || fwrite(text, 1, (size_t)n, f) != (size_t)n || fclose(f) != 0) return 1;
            printf("%s\n", path);
        }
    return 0;
}
