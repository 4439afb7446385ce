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
    float y0 = float(p.y) + 0.5;
    vec4 centre = vec4(0.0);
    if (AMBS_AWARE) centre = floor(texture(u_depth, vec2(float(p.x) + 0.5, y0) * tinv) * 255.0 + 0.5);
    vec4 sum = vec4(0.0);
    vec4 wsum = vec4(0.0);
    bool aware = AMBS_AWARE;
    if (AMBS_ALONG_ROWS) {
        int k0 = -((AMBS_R + 3) >> 2), k1 = (AMBS_R + 3) >> 2, last = (u_size.x - 1) & 3;
        vec4 tx[2 * ((64 + 3) >> 2) + 1];
        vec4 dx[2 * ((64 + 3) >> 2) + 1];
        for (int k = k0; k <= k1; ++k) {
            vec2 q = vec2(float(p.x + k) + 0.5, y0) * tinv;
            vec4 v = floor(texture(u_src, q) * 255.0 + 0.5);
            bvec4 past = greaterThan(vec4(4 * (p.x + k)) + vec4(0.0, 1.0, 2.0, 3.0), vec4(float(u_size.x - 1)));
            v = p.x + k < 0 ? vec4(v.x) : v;
            tx[k - k0] = mix(v, vec4(v[last]), past);
            if (AMBS_AWARE) {
                vec4 d = floor(texture(u_depth, q) * 255.0 + 0.5);
                d = p.x + k < 0 ? vec4(d.x) : d;
                dx[k - k0] = mix(d, vec4(d[last]), past);
            }
        }
        if (AMBS_AWARE) {
            vec4 lo = dx[0], hi = dx[0];
            for (int k = 1; k <= k1 - k0; ++k) {
                lo = min(lo, dx[k]);
                hi = max(hi, dx[k]);
            }
            aware = max(max(hi.x, hi.y), max(hi.z, hi.w)) - min(min(lo.x, lo.y), min(lo.z, lo.w)) > float(AMBS_TOL);
        }
        if (aware)
            for (int t = 0; t <= 2 * AMBS_R + 3; ++t) {
                int m = t - AMBS_R;
                vec4 w = ambs_w4(t) * vec4(lessThanEqual(abs(vec4(dx[(m >> 2) - k0][m & 3]) - centre), vec4(float(AMBS_TOL))));
                wsum += w;
                sum += w * tx[(m >> 2) - k0][m & 3];
            }
        else
            for (int t = 0; t <= 2 * AMBS_R + 3; ++t) {
                int m = t - AMBS_R;
                sum += ambs_w4(t) * tx[(m >> 2) - k0][m & 3];
            }
    } else {
        float x = (float(p.x) + 0.5) * tinv.x;
        vec4 dy[2 * 64 + 1];
        if (AMBS_AWARE) {
            vec4 lo = centre, hi = centre;
            for (int k = -AMBS_R; k <= AMBS_R; ++k) {
                dy[k + AMBS_R] = floor(texture(u_depth, vec2(x, (y0 + float(k)) * inv.y)) * 255.0 + 0.5);
                lo = min(lo, dy[k + AMBS_R]);
                hi = max(hi, dy[k + AMBS_R]);
            }
            aware = any(greaterThan(hi - lo, vec4(float(AMBS_TOL))));
        }
        if (aware)
            for (int k = -AMBS_R; k <= AMBS_R; ++k) {
                vec4 w = AMBS_W(AMBS_R - k) * vec4(lessThanEqual(abs(dy[k + AMBS_R] - centre), vec4(float(AMBS_TOL))));
                wsum += w;
                sum += w * floor(texture(u_src, vec2(x, (y0 + float(k)) * inv.y)) * 255.0 + 0.5);
            }
        else
            for (int k = -AMBS_R; k <= AMBS_R; ++k)
                sum += AMBS_W(AMBS_R - k) * floor(texture(u_src, vec2(x, (y0 + float(k)) * inv.y)) * 255.0 + 0.5);
    }
    vec4 e = floor(sum / max(wsum, 1.0) + 0.75);
    e -= vec4(greaterThan(2.0 * (e * wsum - sum), wsum));
    ivec4 v = aware ? ivec4(e) : (ivec4(sum) + 32768) >> 16;
    o_value = vec4(v) / 255.0;
}
