#include "screenshot.hpp"

#include <glad/gl.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace mp::app {

Status write_framebuffer_png(const std::filesystem::path& path, int width, int height) {
    if (width <= 0 || height <= 0) return Error{path.string(), "", "the window has no pixels"};
    const std::size_t row = static_cast<std::size_t>(width) * 3;
    std::vector<std::uint8_t> pixels(row * static_cast<std::size_t>(height));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_BACK);
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, pixels.data());
    // GL's rows run bottom-up; stb writes top-down. A negative stride would do, but stb's
    // stride_in_bytes is documented for positive values only, so flip.
    std::vector<std::uint8_t> flipped(pixels.size());
    for (int y = 0; y < height; ++y)
        std::copy_n(pixels.data() + row * static_cast<std::size_t>(height - 1 - y), row,
                    flipped.data() + row * static_cast<std::size_t>(y));
    if (stbi_write_png(path.c_str(), width, height, 3, flipped.data(), static_cast<int>(row)) == 0)
        return Error{path.string(), "", "could not write the PNG (is the folder writable?)"};
    return Status::ok();
}

} // namespace mp::app
