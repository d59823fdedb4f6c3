#include "shader_program.hpp"

#include <glad/gl.h>

#include <utility>
#include <vector>

namespace mp {

namespace {

std::string info_log(GLuint object, bool is_program) {
    GLint length = 0;
    if (is_program)
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    else
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    if (length <= 1) return "(no log)";
    std::vector<char> log(static_cast<std::size_t>(length));
    if (is_program)
        glGetProgramInfoLog(object, length, nullptr, log.data());
    else
        glGetShaderInfoLog(object, length, nullptr, log.data());
    return std::string(log.data());
}

// Returns the shader id, or 0 with the log (prefixed by `label`) in `error`.
GLuint compile(GLenum stage, std::string_view source, const std::string& label,
               std::string* error) {
    const GLuint shader = glCreateShader(stage);
    const GLchar* text = source.data();
    const GLint length = static_cast<GLint>(source.size());
    glShaderSource(shader, 1, &text, &length);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return shader;
    if (error) *error = label + ": compile failed: " + info_log(shader, false);
    glDeleteShader(shader);
    return 0;
}

} // namespace

ShaderProgram::~ShaderProgram() {
    if (m_id != 0) glDeleteProgram(m_id);
}

ShaderProgram::ShaderProgram(ShaderProgram&& other) noexcept : m_id(std::exchange(other.m_id, 0)) {}

ShaderProgram& ShaderProgram::operator=(ShaderProgram&& other) noexcept {
    if (this != &other) {
        if (m_id != 0) glDeleteProgram(m_id);
        m_id = std::exchange(other.m_id, 0);
    }
    return *this;
}

ShaderProgram ShaderProgram::create(std::string_view name, std::string_view vertex_source,
                                    std::string_view fragment_source, std::string* error) {
    const std::string base(name);
    const GLuint vs = compile(GL_VERTEX_SHADER, vertex_source, base + ".vert", error);
    if (vs == 0) return {};
    const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_source, base + ".frag", error);
    if (fs == 0) {
        glDeleteShader(vs);
        return {};
    }
    const GLuint program = glCreateProgram();
    glAttachShader(program, vs);
    glAttachShader(program, fs);
    glLinkProgram(program);
    // The shaders are owned by the program once linked; flag them for deletion with it.
    glDetachShader(program, vs);
    glDetachShader(program, fs);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok != GL_TRUE) {
        if (error) *error = base + ": link failed: " + info_log(program, true);
        glDeleteProgram(program);
        return {};
    }
    return ShaderProgram(program);
}

int ShaderProgram::uniform(const char* name) const {
    return m_id == 0 ? -1 : glGetUniformLocation(m_id, name);
}

} // namespace mp
