#version 330 core
// A filled disc or a ring with a smooth one-pixel edge, and an optional outline band on the
// outside of it. Colours are straight alpha.
in vec2 v_local;
flat in vec3 v_shape;
flat in vec4 v_fill;
flat in vec4 v_outline;

out vec4 o_color;

void main() {
    float d = length(v_local);
    float radius = v_shape.x;
    float coverage = clamp(radius - d + 0.5, 0.0, 1.0);
    if (v_shape.y > 0.0) coverage *= clamp(d - (radius - v_shape.y) + 0.5, 0.0, 1.0);
    if (coverage <= 0.0) discard;
    float outline = v_shape.z > 0.0 ? clamp(d - (radius - v_shape.z) + 0.5, 0.0, 1.0) : 0.0;
    vec4 c = mix(v_fill, v_outline, outline);
    o_color = vec4(c.rgb, c.a * coverage);
}
