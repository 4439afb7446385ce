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
uniform sampler2D u_depth;
out vec4 o_window;
void main() {
#ifdef AMBS_PACKED
    vec2 inv = 1.0 / vec2(textureSize(u_depth, 0)), c = vec2(4.0 * floor(gl_FragCoord.x) + 0.5, gl_FragCoord.y);
#else
    vec2 inv = 1.0 / vec2(textureSize(u_depth, 0)), c = vec2(gl_FragCoord.x - 3.0, gl_FragCoord.y);
#endif
    o_window = vec4(texture(u_depth, c * inv).r, texture(u_depth, (c + vec2(1.0, 0.0)) * inv).r,
                    texture(u_depth, (c + vec2(2.0, 0.0)) * inv).r, texture(u_depth, (c + vec2(3.0, 0.0)) * inv).r);
}
