#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
int ambs_level(float v) { return int(floor(v * 255.0 + 0.5)); }
int ambs_div255(int x) { x += 128; return (x + (x >> 8)) >> 8; }
uniform sampler2D u_src;
uniform sampler2D u_depth;
uniform ivec2 u_dir;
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
out vec4 o_value;
void main() {
    vec2 inv = 1.0 / vec2(textureSize(u_src, 0));
    vec2 uv = gl_FragCoord.xy * inv, step = vec2(u_dir) * inv;
    ivec2 p = ivec2(gl_FragCoord.xy);
    float centre = AMBS_AWARE ? floor(texelFetch(u_depth, p, 0).r * 255.0 + 0.5) : 0.0;
    float sum = 0.0;
    float wsum = 0.0;
    for (int k = -AMBS_R; k <= AMBS_R; ++k) {
        vec2 q = uv + float(k) * step;
        float w = AMBS_W(k + AMBS_R);
        if (AMBS_AWARE) {
            float d = abs(floor(texture(u_depth, q).r * 255.0 + 0.5) - centre);
            w *= float(d <= float(AMBS_TOL));
            wsum += w;
        }
        sum += w * floor(texture(u_src, q).r * 255.0 + 0.5);
    }
    int v = AMBS_AWARE ? (2 * int(sum) + int(wsum)) / (2 * int(wsum)) : (int(sum) + 32768) >> 16;
    o_value = vec4(float(v) / 255.0);
}
