#version 330 core
// One textured quad (the reference image, a sprite) from four corners given as uniforms, in
// canvas pixels (origin top-left, y down), in the order top-left, top-right, bottom-left,
// bottom-right of the image, drawn as a four-vertex triangle strip without vertex attributes.
uniform vec2 u_canvas_size;
uniform vec2 u_corners[4];

out vec2 v_uv; // texture coordinates: (0, 0) the image's first (top) row, left column

void main() {
    vec2 p = u_corners[gl_VertexID];
    v_uv = vec2((gl_VertexID & 1) == 0 ? 0.0 : 1.0, (gl_VertexID & 2) == 0 ? 0.0 : 1.0);
    gl_Position = vec4(p.x / u_canvas_size.x * 2.0 - 1.0, 1.0 - p.y / u_canvas_size.y * 2.0, 0.0, 1.0);
}
