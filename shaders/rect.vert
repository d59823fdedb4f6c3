#version 330 core
// Axis-aligned rectangles (plot panels, glyph pixels): one quad each, four vertices with the same
// attributes told apart by the low two bits of gl_VertexID.
layout(location = 0) in vec4 a_rect; // x0, y0, x1, y1 in canvas pixels, origin top-left, y down
layout(location = 1) in vec4 a_color;

uniform vec2 u_canvas_size;

flat out vec4 v_color;

void main() {
    vec2 p = vec2((gl_VertexID & 1) == 0 ? a_rect.x : a_rect.z,
                  (gl_VertexID & 2) == 0 ? a_rect.y : a_rect.w);
    v_color = a_color;
    gl_Position = vec4(p.x / u_canvas_size.x * 2.0 - 1.0, 1.0 - p.y / u_canvas_size.y * 2.0, 0.0, 1.0);
}
