#version 330 core
int ambs_level(float v) { return int(floor(v * 255.0 + 0.5)); }
int ambs_div255(int x) { return (x + 127) / 255; }
uniform sampler2D u_sprite;
uniform ivec2 u_origin;
uniform ivec2 u_target;
uniform float u_layer;
out vec4 o_depth;
void main() {
    ivec2 screen = ivec2(int(gl_FragCoord.x), u_target.y - 1 - int(gl_FragCoord.y));
    vec4 c = texelFetch(u_sprite, screen - u_origin, 0);
    if (ambs_level(c.a) < 128) discard;
    o_depth = vec4(u_layer, 0.0, 0.0, 1.0);
}
