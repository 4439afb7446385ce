#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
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
uniform sampler2D u_src;
uniform ivec4 u_view;
uniform int u_grey;
uniform int u_packed;
uniform ivec2 u_size;
out vec4 o_colour;
void main() {
    ivec2 size = u_packed != 0 ? u_size : textureSize(u_src, 0);
    ivec2 q = ivec2(gl_FragCoord.xy) - u_view.xy;
    ivec2 p = clamp(ivec2(ambs_idiv(q.x * size.x, u_view.z), ambs_idiv(q.y * size.y, u_view.w)), ivec2(0), size - 1);
    vec4 c = u_packed != 0 ? vec4(texelFetch(u_src, ivec2(p.x >> 2, p.y), 0)[p.x & 3]) : texelFetch(u_src, p, 0);
    o_colour = u_grey != 0 ? vec4(c.rrr, 1.0) : c;
}
