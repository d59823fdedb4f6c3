#version 330 core
// Round points (control points, handles, the ball): one quad per disc, four vertices with the
// same attributes told apart by the low two bits of gl_VertexID, around its centre; disc.frag
// shapes it.
layout(location = 0) in vec2 a_center; // canvas pixels, origin top-left, y down
layout(location = 1) in vec3 a_shape;  // radius, ring width (0 = filled), outline width; pixels
layout(location = 2) in vec4 a_fill;
layout(location = 3) in vec4 a_outline;

uniform vec2 u_canvas_size;

out vec2 v_local; // offset from the centre, pixels
flat out vec3 v_shape;
flat out vec4 v_fill;
flat out vec4 v_outline;

void main() {
    float r = a_shape.x + 1.0; // one pixel of feather
    vec2 corner = vec2((gl_VertexID & 1) == 0 ? -r : r, (gl_VertexID & 2) == 0 ? -r : r);
    vec2 p = a_center + corner;
    v_local = corner;
    v_shape = a_shape;
    v_fill = a_fill;
    v_outline = a_outline;
    gl_Position = vec4(p.x / u_canvas_size.x * 2.0 - 1.0, 1.0 - p.y / u_canvas_size.y * 2.0, 0.0, 1.0);
}
