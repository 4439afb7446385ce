#version 330 core
int ambs_level(float v) { return int(floor(v * 255.0 + 0.5)); }
int ambs_div255(int x) { x += 128; return (x + (x >> 8)) >> 8; }
int ambs_idiv(int n, int d) {
    int q = int(float(n) / float(d));
    return q + int((q + 1) * d <= n) - int(q * d > n);
}
uniform sampler2D u_src;
uniform sampler2D u_depth;
out vec4 o_value;
void main() {
    ivec2 full = textureSize(u_depth, 0);
    ivec2 hs = textureSize(u_src, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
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
    o_value = vec4(texelFetch(u_src, ivec2(best.x, hs.y - 1 - best.y), 0).r);
}
