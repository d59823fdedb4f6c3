#include "image_quad.hpp"

#include "gl_state.hpp"
#include "shader_program.hpp"

#include <glad/gl.h>
#include <render/shaders_embedded.hpp>

namespace mp {

struct ImageQuad::Gl {
    ShaderProgram program;
    GLint canvas_size = -1, corners = -1, image = -1, opacity = -1;
    GLuint vao = 0, texture = 0;
    // What the texture holds now.
    const std::uint8_t* uploaded = nullptr;
    int width = 0, height = 0;
    std::uint64_t revision = 0;

    ~Gl() {
        if (texture != 0) glDeleteTextures(1, &texture);
        if (vao != 0) glDeleteVertexArrays(1, &vao);
    }
};

std::unique_ptr<ImageQuad> ImageQuad::create(std::string* error) {
    auto gl = std::make_unique<Gl>();
    gl->program = ShaderProgram::create("image", shaders::image_vert, shaders::image_frag, error);
    if (!gl->program.valid()) return nullptr;
    gl->canvas_size = gl->program.uniform("u_canvas_size");
    gl->corners = gl->program.uniform("u_corners");
    gl->image = gl->program.uniform("u_image");
    gl->opacity = gl->program.uniform("u_opacity");
    glGenVertexArrays(1, &gl->vao); // core profile draws need a VAO, even without attributes
    glGenTextures(1, &gl->texture);
    std::unique_ptr<ImageQuad> quad(new ImageQuad());
    quad->m_gl = std::move(gl);
    return quad;
}

ImageQuad::~ImageQuad() = default;

void ImageQuad::draw(const ImagePixels& pixels, const std::array<glm::vec2, 4>& corners,
                     float opacity, glm::ivec2 viewport_origin, glm::ivec2 size) {
    if (pixels.empty() || size.x <= 0 || size.y <= 0) return;
    Gl& gl = *m_gl;
    // Saved and restored: what ImGui's renderer (after us in the frame) relies on; the texture
    // unit, its binding and the unpack alignment besides the canvas draws' state.
    SavedGlState saved;
    saved.save();
    GLint active_texture = 0, texture = 0, unpack_alignment = 4;
    glGetIntegerv(GL_ACTIVE_TEXTURE, &active_texture);
    glActiveTexture(GL_TEXTURE0);
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &texture);
    glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpack_alignment);

    glBindTexture(GL_TEXTURE_2D, gl.texture);
    if (gl.uploaded != pixels.rgba || gl.width != pixels.width || gl.height != pixels.height ||
        gl.revision != pixels.revision) {
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, pixels.width, pixels.height, 0, GL_RGBA,
                     GL_UNSIGNED_BYTE, pixels.rgba);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        gl.uploaded = pixels.rgba;
        gl.width = pixels.width;
        gl.height = pixels.height;
        gl.revision = pixels.revision;
    }

    set_canvas_draw_state(viewport_origin, size); // the painter's blend and clipping
    glUseProgram(gl.program.id());
    glUniform2f(gl.canvas_size, static_cast<float>(size.x), static_cast<float>(size.y));
    glUniform2fv(gl.corners, 4, &corners[0].x);
    glUniform1i(gl.image, 0);
    glUniform1f(gl.opacity, opacity);
    glBindVertexArray(gl.vao);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);

    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(texture));
    glActiveTexture(static_cast<GLenum>(active_texture));
    glPixelStorei(GL_UNPACK_ALIGNMENT, unpack_alignment);
    saved.restore();
}

} // namespace mp
