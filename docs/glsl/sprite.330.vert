#version 330 core
uniform ivec4 u_rect;
uniform ivec2 u_target;
void main() {
    ivec2 corner = ivec2(gl_VertexID & 1, gl_VertexID >> 1);
    vec2 px = vec2(u_rect.xy + corner * u_rect.zw);
    gl_Position = vec4(px.x * 2.0 / float(u_target.x) - 1.0,
                       1.0 - px.y * 2.0 / float(u_target.y), 0.0, 1.0);
}
