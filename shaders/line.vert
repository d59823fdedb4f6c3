#version 330 core
// Thick anti-aliased line segments without a geometry shader. Each segment (a_p0 -> a_p1, in
// canvas pixels, origin top-left, y down) is one quad of four vertices with the same attributes,
// told apart by the low two bits of gl_VertexID (painter.cpp's index pattern). The quad spans the
// segment's capsule grown by half the width plus one pixel of feather; line.frag cuts the capsule
// out with a smooth edge.
layout(location = 0) in vec2 a_p0;
layout(location = 1) in vec2 a_p1;

uniform vec2 u_canvas_size; // pixels
uniform float u_half_width; // pixels

out vec2 v_local;        // position in the segment's frame: x along from a_p0, y across
flat out float v_length; // segment length in pixels

void main() {
    vec2 d = a_p1 - a_p0;
    float len = length(d);
    vec2 dir = len > 1e-6 ? d / len : vec2(1.0, 0.0);
    vec2 across = vec2(-dir.y, dir.x);
    float r = u_half_width + 1.0;
    vec2 corner = vec2((gl_VertexID & 1) == 0 ? -r : len + r, (gl_VertexID & 2) == 0 ? -r : r);
    vec2 p = a_p0 + dir * corner.x + across * corner.y;
    v_local = corner;
    v_length = len;
    gl_Position = vec4(p.x / u_canvas_size.x * 2.0 - 1.0, 1.0 - p.y / u_canvas_size.y * 2.0, 0.0, 1.0);
}
