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
uniform sampler2D u_src;
uniform sampler2D u_depth;
uniform ivec2 u_dir;
uniform ivec2 u_size;
#ifndef AMBS_TOL
uniform float u_weight[2 * 64 + 1];
uniform int u_tolerance;
#define AMBS_W(k) u_weight[k]
#define AMBS_TOL u_tolerance
#endif
#ifndef AMBS_R
uniform int u_radius;
uniform int u_aware;
#define AMBS_R u_radius
#define AMBS_AWARE (u_aware != 0)
#endif
#ifndef AMBS_ALONG_ROWS
#define AMBS_ALONG_ROWS (u_dir.x != 0)
#endif
out vec4 o_value;
float ambs_w_at(int k) { return k >= 0 && k <= 2 * AMBS_R ? AMBS_W(k) : 0.0; }
vec4 ambs_w4(int t) { return vec4(ambs_w_at(t), ambs_w_at(t - 1), ambs_w_at(t - 2), ambs_w_at(t - 3)); }
void main() {
    vec2 inv = 1.0 / vec2(u_size), tinv = 1.0 / vec2(textureSize(u_src, 0));
    ivec2 p = ivec2(gl_FragCoord.xy);
    float x0 = 4.0 * float(p.x) + 0.5, y0 = float(p.y) + 0.5;
    vec4 xs = min(vec4(x0, x0 + 1.0, x0 + 2.0, x0 + 3.0), float(u_size.x) - 0.5) * inv.x;
    vec4 centre = vec4(0.0);
    if (AMBS_AWARE)
        for (int c = 0; c < 4; ++c) centre[c] = floor(texture(u_depth, vec2(xs[c], y0 * inv.y)).r * 255.0 + 0.5);
    vec4 sum = vec4(0.0);
    vec4 wsum = vec4(0.0);
    if (AMBS_ALONG_ROWS) {
        int k0 = -((AMBS_R + 3) >> 2), k1 = (AMBS_R + 3) >> 2, last = (u_size.x - 1) & 3;
        vec4 tx[2 * ((64 + 3) >> 2) + 1];
        for (int k = k0; k <= k1; ++k) {
            vec4 v = floor(texture(u_src, vec2(float(p.x + k) + 0.5, y0) * tinv) * 255.0 + 0.5);
            vec4 x = vec4(4 * (p.x + k)) + vec4(0.0, 1.0, 2.0, 3.0);
            v = p.x + k < 0 ? vec4(v.x) : v;
            tx[k - k0] = mix(v, vec4(v[last]), greaterThan(x, vec4(float(u_size.x - 1))));
        }
        for (int t = 0; t <= 2 * AMBS_R + 3; ++t) {
            int m = t - AMBS_R;
            vec2 q = vec2(x0 + float(m), y0) * inv;
            vec4 w = ambs_w4(t);
            if (AMBS_AWARE) {
                float d = floor(texture(u_depth, q).r * 255.0 + 0.5);
                w *= vec4(lessThanEqual(abs(vec4(d) - centre), vec4(float(AMBS_TOL))));
                wsum += w;
            }
            sum += w * tx[(m >> 2) - k0][m & 3];
        }
    } else {
        for (int k = -AMBS_R; k <= AMBS_R; ++k) {
            float y = (y0 + float(k)) * inv.y;
            vec4 w = vec4(AMBS_W(AMBS_R - k));
            if (AMBS_AWARE) {
                vec4 d;
                for (int c = 0; c < 4; ++c) d[c] = floor(texture(u_depth, vec2(xs[c], y)).r * 255.0 + 0.5);
                w *= vec4(lessThanEqual(abs(d - centre), vec4(float(AMBS_TOL))));
                wsum += w;
            }
            sum += w * floor(texture(u_src, vec2((float(p.x) + 0.5) * tinv.x, y)) * 255.0 + 0.5);
        }
    }
    ivec4 s = ivec4(sum), q = ivec4(wsum);
    ivec4 v = AMBS_AWARE ? (2 * s + q) / (2 * q) : (s + 32768) >> 16;
    o_value = vec4(v) / 255.0;
}
