#version 330 core
int ambs_level(float v) { return int(floor(v * 255.0 + 0.5)); }
int ambs_div255(int x) { x += 128; return (x + (x >> 8)) >> 8; }
int ambs_idiv(int n, int d) {
    int q = int(float(n) / float(d));
    return q + int((q + 1) * d <= n) - int(q * d > n);
}
ivec4 ambs_idiv(ivec4 n, int d) {
    ivec4 q = ivec4(vec4(n) / float(d));
    return q + ivec4(lessThanEqual((q + 1) * d, n)) - ivec4(greaterThan(q * d, n));
}
uniform sampler2D u_sprite;
uniform ivec2 u_origin;
uniform ivec2 u_target;
uniform float u_layer;
uniform ivec4 u_cell;
uniform ivec2 u_flip;
layout(location = 0) out vec4 o_colour;
layout(location = 1) out vec4 o_depth;
void main() {
    ivec2 screen = ivec2(int(gl_FragCoord.x), u_target.y - 1 - int(gl_FragCoord.y));
    ivec2 local = screen - u_origin;
    vec4 c = texelFetch(u_sprite, u_cell.xy + ivec2(u_flip.x != 0 ? u_cell.z - 1 - local.x : local.x,
                                                      u_flip.y != 0 ? u_cell.w - 1 - local.y : local.y), 0);
    o_colour = c;
    o_depth = vec4(u_layer, 0.0, 0.0, ambs_level(c.a) >= 128 ? 1.0 : 0.0);
}
