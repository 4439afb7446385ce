#version 300 es
precision highp float;
precision highp int;
precision highp sampler2D;
#ifdef AMBS_VTAPS
uniform float u_window_scale;
uniform vec2 u_window_tap[2 * AMBS_VTAPS];
out vec4 v_tap[AMBS_VTAPS];
#endif
void main() {
    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
#ifdef AMBS_VTAPS
    vec2 uv = (p * 0.5 + 0.5) * vec2(u_window_scale, 1.0);
    for (int j = 0; j < AMBS_VTAPS; ++j) v_tap[j] = vec4(uv + u_window_tap[2 * j], uv + u_window_tap[2 * j + 1]);
#endif
    gl_Position = vec4(p, 0.0, 1.0);
}
