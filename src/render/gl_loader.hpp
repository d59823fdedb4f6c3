// Loads GL 3.3 core entry points for the current context through any get-proc-address function
// (glfwGetProcAddress in the editor, OSMesaGetProcAddress headless), so one renderer serves both.
#pragma once

namespace mp {

using GlProc = void (*)();
using GlGetProcAddress = GlProc (*)(const char* name);

// Call once after making a context current. Returns false (and the reason in `error`) when the
// context is not GL >= 3.3 core or entry points are missing.
bool load_gl(GlGetProcAddress get_proc_address, const char** error = nullptr);

} // namespace mp
