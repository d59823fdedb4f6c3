#include "painter.hpp"

#include "gl_state.hpp"
#include "shader_program.hpp"

#include <glad/gl.h>
#include <glm/common.hpp>
#include <render/shaders_embedded.hpp>

#include <algorithm>
#include <cstdint>
#include <initializer_list>

namespace mp {

namespace {

// Floats per vertex of each kind (see the attribute set-up in flush()); a quad has four.
constexpr std::size_t floats_per_line = 4;             // p0, p1
constexpr std::size_t floats_per_disc = 2 + 3 + 4 + 4; // centre, shape, fill, outline
constexpr std::size_t floats_per_rect = 4 + 4;         // rect, colour
constexpr int vertices_per_quad = 4;

constexpr float min_width = 0.5f;

// Appends `floats` four times: one copy per corner of the quad.
void push_quad(std::vector<float>& data, std::initializer_list<float> floats) {
    for (int corner = 0; corner < vertices_per_quad; ++corner)
        data.insert(data.end(), floats);
}

const void* byte_offset(std::size_t first_float, std::size_t extra_floats = 0) {
    // GL takes buffer offsets as pointers (the "pointer" of glVertexAttribPointer).
    return reinterpret_cast<const void*>(
        static_cast<std::uintptr_t>((first_float + extra_floats) * sizeof(float)));
}

void attribute(GLuint location, int components, std::size_t stride_floats, std::size_t first_float,
               std::size_t offset_floats) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE,
                          static_cast<GLsizei>(stride_floats * sizeof(float)),
                          byte_offset(first_float, offset_floats));
}

} // namespace

struct Painter::Gl {
    ShaderProgram line, disc, rect;
    GLint line_canvas_size = -1, line_half_width = -1, line_color = -1;
    GLint disc_canvas_size = -1, rect_canvas_size = -1;
    GLuint vao = 0, vbo = 0, ibo = 0;
    std::size_t capacity_bytes = 0;
    int index_quads = 0; // quads the index pattern in `ibo` covers

    ~Gl() {
        if (ibo != 0) glDeleteBuffers(1, &ibo);
        if (vbo != 0) glDeleteBuffers(1, &vbo);
        if (vao != 0) glDeleteVertexArrays(1, &vao);
    }
};

std::unique_ptr<Painter> Painter::create(std::string* error) {
    auto gl = std::make_unique<Gl>();
    gl->line = ShaderProgram::create("line", shaders::line_vert, shaders::line_frag, error);
    if (!gl->line.valid()) return nullptr;
    gl->disc = ShaderProgram::create("disc", shaders::disc_vert, shaders::disc_frag, error);
    if (!gl->disc.valid()) return nullptr;
    gl->rect = ShaderProgram::create("rect", shaders::rect_vert, shaders::rect_frag, error);
    if (!gl->rect.valid()) return nullptr;
    gl->line_canvas_size = gl->line.uniform("u_canvas_size");
    gl->line_half_width = gl->line.uniform("u_half_width");
    gl->line_color = gl->line.uniform("u_color");
    gl->disc_canvas_size = gl->disc.uniform("u_canvas_size");
    gl->rect_canvas_size = gl->rect.uniform("u_canvas_size");

    // Creating the VAO and buffer binds them; put back what the caller had bound.
    GLint previous_vao = 0, previous_buffer = 0;
    glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &previous_vao);
    glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &previous_buffer);
    glGenVertexArrays(1, &gl->vao);
    glGenBuffers(1, &gl->vbo);
    glGenBuffers(1, &gl->ibo);
    glBindVertexArray(gl->vao);
    glBindBuffer(GL_ARRAY_BUFFER, gl->vbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gl->ibo); // VAO state: stays with our VAO
    glBindVertexArray(static_cast<GLuint>(previous_vao));
    glBindBuffer(GL_ARRAY_BUFFER, static_cast<GLuint>(previous_buffer));

    std::unique_ptr<Painter> painter(new Painter());
    painter->m_gl = std::move(gl);
    return painter;
}

Painter::~Painter() = default;

void Painter::clear() {
    m_data.clear();
    m_commands.clear();
}

Painter::Command& Painter::command_for(Kind kind, float width, glm::vec4 color) {
    // Consecutive primitives of one kind (and, for lines, one width and colour) become one draw.
    if (!m_commands.empty()) {
        Command& last = m_commands.back();
        const bool same_style = kind != Kind::lines || (last.width == width && last.color == color);
        if (last.kind == kind && same_style) return last;
    }
    m_commands.push_back(Command{kind, m_data.size(), 0, width, color});
    return m_commands.back();
}

void Painter::polyline(std::span<const glm::vec2> points, float width, glm::vec4 color) {
    if (points.size() < 2) return;
    Command& c = command_for(Kind::lines, std::max(width, min_width), color);
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
        push_quad(m_data, {points[i].x, points[i].y, points[i + 1].x, points[i + 1].y});
    c.quads += static_cast<int>(points.size() - 1);
}

void Painter::segments(std::span<const glm::vec2> endpoints, float width, glm::vec4 color) {
    const std::size_t pairs = endpoints.size() / 2;
    if (pairs == 0) return;
    Command& c = command_for(Kind::lines, std::max(width, min_width), color);
    for (std::size_t i = 0; i < pairs; ++i) {
        const glm::vec2 a = endpoints[2 * i], b = endpoints[2 * i + 1];
        push_quad(m_data, {a.x, a.y, b.x, b.y});
    }
    c.quads += static_cast<int>(pairs);
}

void Painter::segment(glm::vec2 p0, glm::vec2 p1, float width, glm::vec4 color) {
    const glm::vec2 endpoints[2] = {p0, p1};
    segments(endpoints, width, color);
}

void Painter::disc(const Disc& d) {
    if (!(d.radius > 0.0f)) return;
    Command& c = command_for(Kind::discs, 0.0f, glm::vec4(0.0f));
    push_quad(m_data, {d.center.x, d.center.y, d.radius, std::max(d.ring_width, 0.0f),
                       std::max(d.outline_width, 0.0f), d.fill.r, d.fill.g, d.fill.b, d.fill.a,
                       d.outline.r, d.outline.g, d.outline.b, d.outline.a});
    ++c.quads;
}

void Painter::rect(glm::vec2 lo, glm::vec2 hi, glm::vec4 color) {
    Command& c = command_for(Kind::rects, 0.0f, glm::vec4(0.0f));
    const glm::vec2 a = glm::min(lo, hi), b = glm::max(lo, hi);
    push_quad(m_data, {a.x, a.y, b.x, b.y, color.r, color.g, color.b, color.a});
    ++c.quads;
}

std::size_t Painter::pending_quads() const {
    std::size_t n = 0;
    for (const Command& c : m_commands)
        n += static_cast<std::size_t>(c.quads);
    return n;
}

void Painter::flush(glm::ivec2 viewport_origin, glm::ivec2 size, const glm::vec4* background) {
    if (size.x <= 0 || size.y <= 0) {
        clear();
        return;
    }
    Gl& gl = *m_gl;
    SavedGlState saved;
    saved.save();

    set_canvas_draw_state(viewport_origin, size); // blending does not touch the clear
    if (background) {
        glClearColor(background->r, background->g, background->b, background->a);
        glClear(GL_COLOR_BUFFER_BIT);
    }

    if (!m_commands.empty()) {
        glBindVertexArray(gl.vao);
        glBindBuffer(GL_ARRAY_BUFFER, gl.vbo);
        const std::size_t bytes = m_data.size() * sizeof(float);
        // New storage only when it must grow: orphaning every flush (glBufferData(nullptr)) has
        // llvmpipe allocate fresh storage each frame. Reusing it costs at most a wait for the
        // previous frame's draws, which are long done by the next frame.
        if (bytes > gl.capacity_bytes) {
            gl.capacity_bytes = std::max(bytes, gl.capacity_bytes + gl.capacity_bytes / 2);
            glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(gl.capacity_bytes), nullptr,
                         GL_STREAM_DRAW);
        }
        glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), m_data.data());

        // The index pattern (two triangles per quad: corners 0 1 2 and 2 1 3, the strip order the
        // shaders expect) restarts at 0 for every draw, since each draw's attributes start at its
        // own first vertex; it only has to cover the largest draw.
        int most_quads = 0;
        for (const Command& c : m_commands)
            most_quads = std::max(most_quads, c.quads);
        if (most_quads > gl.index_quads) {
            gl.index_quads = std::max(most_quads, 2 * gl.index_quads);
            std::vector<GLuint> indices;
            indices.reserve(static_cast<std::size_t>(gl.index_quads) * 6);
            for (GLuint q = 0; q < static_cast<GLuint>(gl.index_quads); ++q)
                for (const GLuint corner : {0u, 1u, 2u, 2u, 1u, 3u})
                    indices.push_back(4 * q + corner);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                         static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)), indices.data(),
                         GL_STATIC_DRAW);
        }

        const glm::vec2 canvas(size);
        GLuint current = 0;
        auto use = [&current](const ShaderProgram& p) {
            if (current == p.id()) return false;
            glUseProgram(p.id());
            current = p.id();
            return true;
        };
        for (const Command& c : m_commands) {
            if (c.quads <= 0) continue;
            switch (c.kind) {
            case Kind::lines:
                if (use(gl.line)) glUniform2f(gl.line_canvas_size, canvas.x, canvas.y);
                glUniform1f(gl.line_half_width, 0.5f * c.width);
                glUniform4f(gl.line_color, c.color.r, c.color.g, c.color.b, c.color.a);
                attribute(0, 2, floats_per_line, c.first_float, 0);
                attribute(1, 2, floats_per_line, c.first_float, 2);
                glDisableVertexAttribArray(2);
                glDisableVertexAttribArray(3);
                break;
            case Kind::discs:
                if (use(gl.disc)) glUniform2f(gl.disc_canvas_size, canvas.x, canvas.y);
                attribute(0, 2, floats_per_disc, c.first_float, 0);
                attribute(1, 3, floats_per_disc, c.first_float, 2);
                attribute(2, 4, floats_per_disc, c.first_float, 5);
                attribute(3, 4, floats_per_disc, c.first_float, 9);
                break;
            case Kind::rects:
                if (use(gl.rect)) glUniform2f(gl.rect_canvas_size, canvas.x, canvas.y);
                attribute(0, 4, floats_per_rect, c.first_float, 0);
                attribute(1, 4, floats_per_rect, c.first_float, 4);
                glDisableVertexAttribArray(2);
                glDisableVertexAttribArray(3);
                break;
            }
            glDrawElements(GL_TRIANGLES, 6 * c.quads, GL_UNSIGNED_INT, nullptr);
        }
    }

    saved.restore();
    clear();
}

} // namespace mp
