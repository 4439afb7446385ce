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
uniform sampler2D u_depth;
out vec4 o_value;
float ambs_upsampled(ivec2 p, ivec2 full, ivec2 hs) {
    int x = p.x, y = full.y - 1 - p.y;
    ivec2 c0 = ivec2(x >> 1, y >> 1);
    ivec2 c1 = clamp(ivec2((x & 1) != 0 ? c0.x + 1 : c0.x - 1, (y & 1) != 0 ? c0.y + 1 : c0.y - 1), ivec2(0), hs - 1);
    float d = floor(texelFetch(u_depth, p, 0).r * 255.0 + 0.5);
    ivec2 best = c0;
    float best_diff = 256.0;
    for (int c = 0; c < 4; ++c) {
        ivec2 cc = ivec2((c & 1) != 0 ? c1.x : c0.x, (c & 2) != 0 ? c1.y : c0.y);
        float diff = abs(floor(texelFetch(u_depth, ivec2(2 * cc.x, full.y - 1 - 2 * cc.y), 0).r * 255.0 + 0.5) - d);
        if (diff < best_diff) {
            best_diff = diff;
            best = cc;
        }
    }
    return texelFetch(u_src, ivec2(best.x, hs.y - 1 - best.y), 0).r;
}
void main() {
    ivec2 full = textureSize(u_depth, 0), hs = textureSize(u_src, 0), f = ivec2(gl_FragCoord.xy);
    vec4 v;
    for (int j = 0; j < 4; ++j) v[j] = ambs_upsampled(ivec2(min(4 * f.x + j, full.x - 1), f.y), full, hs);
    o_value = v;
}
