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
uniform sampler2D u_colour;
uniform sampler2D u_ambient;
uniform ivec2 u_size;
uniform ivec4 u_view;
uniform int u_strength;
uniform ivec3 u_tint;
out vec4 o_colour;
void main() {
    ivec2 size = u_size;
    ivec2 q = ivec2(gl_FragCoord.xy) - u_view.xy;
#ifdef AMBS_SAME_SIZE
    ivec2 p = q;
#else
    ivec2 p = clamp(ivec2(ambs_idiv(q.x * size.x, u_view.z), ambs_idiv(q.y * size.y, u_view.w)), ivec2(0), size - 1);
#endif
    vec2 c0 = vec2(p) + 0.5;
    vec4 cf = texture(u_colour, c0 / vec2(size));
    ivec4 c = ivec4(floor(cf * 255.0 + 0.5));
    int a = ambs_level(texture(u_ambient, vec2(float(p.x >> 2) + 0.5, c0.y) / vec2(textureSize(u_ambient, 0)))[p.x & 3]);
#ifdef AMBS_PLAIN
    ivec3 f = ivec3(a);
#else
    int ae = 255 - ambs_div255((255 - a) * u_strength);
    ivec3 f = ivec3(ae) + ivec3(ambs_div255((255 - ae) * u_tint.r),
                                ambs_div255((255 - ae) * u_tint.g),
                                ambs_div255((255 - ae) * u_tint.b));
#endif
    ivec3 o = ivec3(ambs_div255(c.r * f.r), ambs_div255(c.g * f.g), ambs_div255(c.b * f.b));
    o_colour = vec4(vec3(o), float(c.a)) / 255.0;
}
