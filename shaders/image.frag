#version 330 core
// The image's straight-alpha RGBA, its alpha scaled by the layer's opacity.
in vec2 v_uv;

uniform sampler2D u_image;
uniform float u_opacity;

out vec4 o_color;

void main() {
    vec4 c = texture(u_image, v_uv);
    o_color = vec4(c.rgb, c.a * u_opacity);
}
