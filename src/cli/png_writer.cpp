#include "png_writer.hpp"

#include "io/file_io.hpp"

// The one definition of stb_image_write in the program. STATIC keeps its symbols and its
// configuration globals private to this file.
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include <atomic>
#include <cassert>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

namespace mp::cli {

namespace {

void configure_stb() {
    // Measured at 800 x 600 frames of the canvas: forcing filter 0 ("none") skips stb's per-row
    // trial of all five filters, which cost more than the whole deflate, and on flat-coloured
    // drawings the files come out no larger than with the adaptive choice. stb's own deflate treats
    // every level below 5 as 5, so 1 here just asks for its fastest setting.
    stbi_write_png_compression_level = 1;
    stbi_write_force_png_filter = 0;
}

void append_bytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

} // namespace

std::vector<std::uint8_t> encode_png(RgbaView image) {
    assert(image.width >= 1 && image.height >= 1 && "encode_png: empty image");
    assert(image.pixels.size() ==
               static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4 &&
           "encode_png: pixel buffer size does not match width * height * 4");
    // Set once, before any encoding, and never again: the encoders on several threads only read.
    static const bool configured = (configure_stb(), true);
    (void)configured;

    // One scratch buffer per encoding thread, kept between frames: no 1.4 MB allocation (and its
    // page faults) per frame.
    thread_local std::vector<std::uint8_t> rgb;
    rgb.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3);
    const std::uint8_t* src = image.pixels.data();
    for (std::size_t i = 0, n = rgb.size() / 3; i < n; ++i) {
        rgb[3 * i + 0] = src[4 * i + 0];
        rgb[3 * i + 1] = src[4 * i + 1];
        rgb[3 * i + 2] = src[4 * i + 2];
    }
    std::vector<std::uint8_t> png;
    png.reserve(rgb.size() / 16);
    if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 3, rgb.data(),
                                image.width * 3))
        return {};
    return png;
}

Status write_bytes_atomically(const std::filesystem::path& path,
                              std::span<const std::uint8_t> bytes) {
    // The one atomic writer (src/io): special files, links and owners are left alone there.
    return write_file_atomically(
        path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Status write_png_atomically(const std::filesystem::path& path, RgbaView image) {
    const std::vector<std::uint8_t> png = encode_png(image);
    if (png.empty()) return Error{path.string(), "", "PNG encoding failed (out of memory)"};
    return write_bytes_atomically(path, png);
}

} // namespace mp::cli
