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
uniform sampler2D u_depth;
uniform sampler2D u_levels;
uniform ivec2 u_pattern;
uniform int u_layer_count;
uniform int u_layer_origins;
uniform ivec4 u_layer_depth[64 / 4];
uniform ivec4 u_layer_pattern[64 / 2];
int ambs_layer_depth(int i) { return u_layer_depth[i / 4][i % 4]; }
ivec2 ambs_layer_pattern(int i) { ivec4 v = u_layer_pattern[i / 2]; return i % 2 == 0 ? v.xy : v.zw; }
uniform ivec2 u_offset[64];
uniform vec2 u_offset_uv[64];
#ifndef AMBS_LMIN
uniform int u_level_min;
uniform int u_level_max;
uniform int u_cutoff_q;
uniform int u_spacing;
#define AMBS_OFF(i) u_offset[i]
#define AMBS_TAP_UV(i) u_offset_uv[i]
#define AMBS_DIV_S(x) ambs_idiv(x, u_spacing)
#define AMBS_LMIN u_level_min
#define AMBS_LMAX u_level_max
#define AMBS_CUTOFF_Q u_cutoff_q
#define AMBS_SPACING u_spacing
#endif
#ifndef AMBS_N
uniform int u_count;
uniform int u_interleave;
uniform int u_half;
uniform int u_layered;
#define AMBS_N u_count
#define AMBS_DIV_N(x) ambs_idiv(x, u_count)
#define AMBS_IL (u_interleave != 0)
#define AMBS_HALF (u_half != 0)
#define AMBS_LAYERED (u_layered != 0)
#endif
#ifdef AMBS_WINDOW
uniform sampler2D u_window;
#ifdef AMBS_VTAPS
in vec4 v_tap[AMBS_VTAPS];
#define AMBS_WINDOW_TAP(i) ((i) % 2 == 0 ? v_tap[(i) / 2].xy : v_tap[(i) / 2].zw)
#else
#define AMBS_WINDOW_TAP(i) ((c0 + vec2(AMBS_OFF(i))) * winv)
#endif
#endif
out vec4 o_ambient;
float ambs_mapped(float v) {
    return AMBS_LAYERED ? texelFetch(u_levels, ivec2(ambs_level(v), 0), 0).r : v;
}
ivec2 ambs_depth_texel(ivec2 q, ivec2 full, ivec2 size) {
    return AMBS_HALF ? ivec2(2 * q.x, full.y - 1 - 2 * (size.y - 1 - q.y)) : q;
}
float ambs_depth(ivec2 q, ivec2 full, ivec2 size) {
    return floor(ambs_mapped(texelFetch(u_depth, ambs_depth_texel(q, full, size), 0).r) * 255.0 + 0.5);
}
int ambs_layer_of(int d) {
    int layer = 0;
    for (int i = 1; i < u_layer_count; ++i) layer += int(2 * d >= ambs_layer_depth(i - 1) + ambs_layer_depth(i));
    return layer;
}
vec2 ambs_sums(ivec2 p, ivec2 full, ivec2 size) {
    int first = 0;
    if (AMBS_IL) {
        ivec2 own = ambs_depth_texel(p, full, size);
        ivec2 o = u_layer_origins == 0 ? u_pattern
                  : u_pattern + ambs_layer_pattern(ambs_layer_of(ambs_level(texelFetch(u_depth, own, 0).r)));
        first = AMBS_N * (((p.x + o.x) & 1) + 2 * ((size.y - 1 - p.y + o.y) & 1));
    }
    float nf = 0.0;
    float lf = 0.0;
    if (AMBS_HALF) {
        float base = ambs_depth(p, full, size);
        for (int i = 0; i < AMBS_N; ++i) {
            ivec2 q = clamp(p + AMBS_OFF(first + i), ivec2(0), size - 1);
            float level = ambs_depth(q, full, size) - base;
            float c = float(level >= float(AMBS_LMIN) && level <= float(AMBS_LMAX));
            nf += c;
            lf += c * level;
        }
        lf /= 255.0;
    } else {
        vec2 inv = 1.0 / vec2(full), uv = (vec2(p) + 0.5) * inv;
        float base = ambs_mapped(texelFetch(u_depth, p, 0).r);
        float lo = (float(AMBS_LMIN) - 0.5) / 255.0, hi = (float(AMBS_LMAX) + 0.5) / 255.0;
        for (int i = 0; i < AMBS_N; ++i) {
            float d = ambs_mapped(texture(u_depth, uv + AMBS_TAP_UV(first + i)).r) - base;
            float c = float(d > lo && d < hi);
            nf += c;
            lf += c * d;
        }
    }
    return vec2(nf, lf);
}
ivec4 ambs_finish(vec4 nf, vec4 lf) {
    ivec4 n = ivec4(nf);
    ivec4 lsum = ivec4(floor(lf * 255.0 + 0.5));
    ivec4 l = AMBS_DIV_S(lsum), r = lsum - l * AMBS_SPACING;
    ivec4 seed_q = 1024 * l + AMBS_DIV_S(1024 * r + AMBS_SPACING / 2);
    ivec4 a = max(ivec4(0), 255 * 256 * AMBS_N - 16 * (n * AMBS_CUTOFF_Q - seed_q));
    return AMBS_DIV_N((a + 128 * AMBS_N) >> 8);
}
void main() {
    ivec2 full = textureSize(u_depth, 0);
    ivec2 size = AMBS_HALF ? (full + 1) / 2 : full;
    ivec2 f = ivec2(gl_FragCoord.xy);
    vec4 nf = vec4(0.0), lf = vec4(0.0);
#ifdef AMBS_WINDOW
    vec2 winv = 1.0 / vec2(textureSize(u_window, 0)), c0 = vec2(4.0 * float(f.x) + 3.5, gl_FragCoord.y);
    vec4 base = texture(u_window, c0 * winv);
    float lo = (float(AMBS_LMIN) - 0.5) / 255.0, hi = (float(AMBS_LMAX) + 0.5) / 255.0;
    for (int i = 0; i < AMBS_N; ++i) {
        vec4 d = texture(u_window, AMBS_WINDOW_TAP(i)) - base;
        vec4 c = vec4(greaterThan(d, vec4(lo))) * vec4(lessThan(d, vec4(hi)));
        nf += c;
        lf += c * d;
    }
#else
    for (int j = 0; j < 4; ++j) {
        vec2 s = ambs_sums(AMBS_HALF ? f : ivec2(min(4 * f.x + j, size.x - 1), f.y), full, size);
        nf[j] = s.x;
        lf[j] = s.y;
        if (AMBS_HALF) break;
    }
#endif
    o_ambient = vec4(ambs_finish(nf, lf)) / 255.0;
}
