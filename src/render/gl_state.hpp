// The GL state the canvas's draws (the painter's batches, the image quads) change: saved before
// and written back after, so a caller (ImGui's renderer in the editor) finds the context as it
// left it, and the one draw state both set for the canvas rectangle.
#pragma once

#include <glad/gl.h>
#include <glm/vec2.hpp>

namespace mp {

struct SavedGlState {
    GLint program = 0, vao = 0, array_buffer = 0;
    GLboolean blend = GL_FALSE, scissor = GL_FALSE, depth = GL_FALSE, stencil = GL_FALSE,
              cull = GL_FALSE;
    GLint blend_src_rgb = 0, blend_dst_rgb = 0, blend_src_alpha = 0, blend_dst_alpha = 0;
    GLint blend_equation_rgb = 0, blend_equation_alpha = 0;
    GLint viewport[4] = {}, scissor_box[4] = {};
    GLint polygon_mode[2] = {GL_FILL, GL_FILL};
    GLfloat clear_color[4] = {};

    void save();
    void restore() const;
};

// Draws go to the rectangle at `viewport_origin` of `size` pixels (viewport and scissor), filled,
// without depth, stencil or culling, blended straight-alpha "over" for colour while alpha
// accumulates coverage, so an opaque background stays opaque (PNG frames have alpha 255).
void set_canvas_draw_state(glm::ivec2 viewport_origin, glm::ivec2 size);

} // namespace mp
