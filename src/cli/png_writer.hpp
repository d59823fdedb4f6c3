// PNG files for the render command: encoded with zlib at its fastest level, written atomically so a
// reader never sees half a file.
#pragma once

#include <core/expected.hpp>

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace mp::cli {

// An RGBA8 image, top row first (OffscreenContext::read_rgba's layout).
struct RgbaView {
    int width = 0;
    int height = 0;
    std::span<const std::uint8_t> pixels; // width * height * 4 bytes
};

// Encodes as an 8-bit RGB PNG: alpha is dropped (frames are opaque; a quarter less data to
// compress), filter "up" on every row, zlib level 1. Precondition: pixels.size() == width *
// height * 4, width and height >= 1 (asserted). Empty on failure (out of memory). Cost at
// 800 x 600 canvas frames: about 1-2 ms on one core (stb's deflate took about 8 ms).
std::vector<std::uint8_t> encode_png(RgbaView image);

// Writes encode_png(image) to a temporary file in the directory of `path` and renames it over
// `path`, so `path` is either the complete new file or untouched. Errors name the path and the
// system's reason. No fsync: frames are cheap to redo and many, durability is not worth the cost.
Status write_png_atomically(const std::filesystem::path& path, RgbaView image);

} // namespace mp::cli
