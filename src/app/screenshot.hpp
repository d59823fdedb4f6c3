// File > Export screenshot PNG: the window's framebuffer as rendered this frame.
#pragma once

#include "core/expected.hpp"

#include <filesystem>

namespace mp::app {

// Reads the back buffer (call after rendering, before swapping) of size width x height and writes
// it as an RGB PNG, top row first. Errors name the file.
Status write_framebuffer_png(const std::filesystem::path& path, int width, int height);

} // namespace mp::app
