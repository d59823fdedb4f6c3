#include "gl_loader.hpp"

#include <glad/gl.h>

namespace mp {

bool load_gl(GlGetProcAddress get_proc_address, const char** error) {
    auto fail = [error](const char* why) {
        if (error) *error = why;
        return false;
    };
    if (!get_proc_address) return fail("load_gl: no get-proc-address function");
    // GlGetProcAddress and GLADloadfunc are the same C function-pointer type (void (*)() returned
    // by name), so no cast is needed and none could hide a signature mismatch.
    const int version = gladLoadGL(get_proc_address);
    if (version == 0) return fail("load_gl: no GL context is current or glGetString is missing");
    if (!GLAD_GL_VERSION_3_3)
        return fail("load_gl: the context is older than OpenGL 3.3 (the renderer needs 3.3 core)");
    return true;
}

} // namespace mp
