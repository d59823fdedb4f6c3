// Reading a PNG or JPEG into RGBA pixels (stb_image) for the reference image and sprites, and the
// rule that places such files relative to the scene file that names them.
#pragma once

#include "core/expected.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mp {

// Larger images are refused: a texture side above this is not guaranteed by GL 3.3 drivers, and
// 8192^2 RGBA is already 256 MiB.
inline constexpr int max_image_side = 8192;
inline constexpr std::size_t max_image_file_bytes = 256u << 20;

// Decoded pixels: 8-bit RGBA, straight alpha, rows from the top of the image down.
struct RgbaImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba; // width * height * 4 bytes
};

// Errors (naming the file): missing, not a regular file, not a PNG/JPEG stb_image can decode
// (with its reason), a side above max_image_side. Nothing throws.
Expected<RgbaImage> read_image_file(const std::filesystem::path& path);

// Where an image path of a scene points: an absolute path as it is, a relative one against the
// folder of `scene_file` (the working directory when the scene has no file yet).
std::filesystem::path resolve_scene_relative(const std::filesystem::path& scene_file,
                                             const std::string& image_path);
// The path to store in a scene for `image`: relative to the scene file's folder (generic '/'
// separators), or `image` as given when the scene has no file yet or no relative path exists.
std::string relative_to_scene(const std::filesystem::path& scene_file,
                              const std::filesystem::path& image);

} // namespace mp
