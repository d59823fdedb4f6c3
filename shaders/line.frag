#version 330 core
// Coverage of a capsule (round caps) of half width u_half_width around the segment [0, v_length]
// on the x axis of the segment's frame: 1 inside, a one-pixel linear ramp at the edge.
in vec2 v_local;
flat in float v_length;

uniform float u_half_width;
uniform vec4 u_color; // straight (not premultiplied) alpha

out vec4 o_color;

void main() {
    float along = clamp(v_local.x, 0.0, v_length);
    float dist = length(v_local - vec2(along, 0.0));
    float coverage = clamp(u_half_width - dist + 0.5, 0.0, 1.0);
    if (coverage <= 0.0) discard;
    o_color = vec4(u_color.rgb, u_color.a * coverage);
}
