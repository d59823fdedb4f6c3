// One linked GL program from a vertex and a fragment shader held as text (the embedded files of
// shaders/). Compile and link logs are reported with the shader's name. Move-only; deletes the
// program when destroyed, so it must be destroyed while its context is current.
#pragma once

#include <string>
#include <string_view>

namespace mp {

class ShaderProgram {
public:
    ShaderProgram() = default; // no program (id 0)
    ~ShaderProgram();
    ShaderProgram(ShaderProgram&& other) noexcept;
    ShaderProgram& operator=(ShaderProgram&& other) noexcept;
    ShaderProgram(const ShaderProgram&) = delete;
    ShaderProgram& operator=(const ShaderProgram&) = delete;

    // Precondition: a GL 3.3 context is current and load_gl() succeeded. `name` labels the
    // logs ("line" -> "line.vert: 0:12: error ..."). On failure returns an empty program and
    // writes the compile or link log to `error` (when given).
    static ShaderProgram create(std::string_view name, std::string_view vertex_source,
                                std::string_view fragment_source, std::string* error = nullptr);

    bool valid() const { return m_id != 0; }
    unsigned id() const { return m_id; }
    // Location of a uniform; -1 when the program has none by that name (GL ignores -1 writes).
    int uniform(const char* name) const;

private:
    explicit ShaderProgram(unsigned id) : m_id(id) {}
    unsigned m_id = 0;
};

} // namespace mp
