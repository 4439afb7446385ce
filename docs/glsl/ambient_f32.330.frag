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
uniform int u_layer_count;
uniform float u_layers[64];
uniform int u_count;
uniform ivec2 u_offset[64];
uniform float u_threshold;
uniform float u_cutoff;
uniform float u_depth_scale;
uniform float u_tap_weight;
uniform int u_interleave;
uniform ivec2 u_pattern;
uniform ivec4 u_layer_pattern[64 / 2];
uniform int u_layer_origins;
ivec2 ambs_layer_pattern(int i) { ivec4 v = u_layer_pattern[i / 2]; return i % 2 == 0 ? v.xy : v.zw; }
out vec4 o_ambient;
int ambs_layer_of(float d) {
    int layer = 0;
    for (int i = 1; i < u_layer_count; ++i) layer += int(2.0 * (d * 255.0) >= u_layers[i - 1] + u_layers[i]);
    return layer;
}
float ambs_layer_depth(float d) {
    if (u_layer_count == 0) return d;
    float level = d * 255.0;
    if (!(level > u_layers[0])) return 0.0;
    if (level >= u_layers[u_layer_count - 1]) return float(4 * (u_layer_count - 1)) / 255.0;
    int i = 0;
    for (int j = 1; j < u_layer_count - 1; ++j) i += int(level >= u_layers[j]);
    return (4.0 * float(i) + 4.0 * (level - u_layers[i]) / (u_layers[i + 1] - u_layers[i])) / 255.0;
}
float ambs_ambient_at(ivec2 p, ivec2 size) {
    ivec2 o = u_layer_origins == 0 ? u_pattern
              : u_pattern + ambs_layer_pattern(ambs_layer_of(texelFetch(u_depth, p, 0).r));
    int first = u_interleave != 0 ? u_count * (((p.x + o.x) & 1) + 2 * ((size.y - 1 - p.y + o.y) & 1)) : 0;
    float base = ambs_layer_depth(texelFetch(u_depth, p, 0).r);
    float ambient = 1.0;
    for (int i = 0; i < u_count; ++i) {
        ivec2 q = clamp(p + u_offset[first + i], ivec2(0), size - 1);
        float diff = (ambs_layer_depth(texelFetch(u_depth, q, 0).r) - base) * u_depth_scale;
        if (diff < u_cutoff && diff > u_threshold) ambient -= (u_cutoff - diff) * u_tap_weight;
    }
    return clamp(ambient, 0.0, 1.0);
}
void main() {
    ivec2 size = textureSize(u_depth, 0), f = ivec2(gl_FragCoord.xy);
    vec4 v;
    for (int j = 0; j < 4; ++j) v[j] = ambs_ambient_at(ivec2(min(4 * f.x + j, size.x - 1), f.y), size);
    o_ambient = v;
}
