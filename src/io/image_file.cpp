#include "image_file.hpp"

#include "file_io.hpp"

// stb_image is a single-header library: this file holds its implementation. Only the decoders of
// the formats we promise, and no stdio (the bytes come from read_regular_file). Static, so a
// program that links this library may hold its own stb_image (the CLI tests decode PNGs with one).
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_NO_STDIO
#include <stb/stb_image.h>

#include <cstring>
#include <system_error>

namespace mp {

Expected<RgbaImage> read_image_file(const std::filesystem::path& path) {
    Expected<std::string> bytes = read_regular_file(path, max_image_file_bytes);
    if (!bytes) return bytes.error();
    const std::string file = path.string();
    if (bytes->size() > static_cast<std::size_t>(INT32_MAX))
        return Error{file, "", "is too large to decode"};
    int w = 0, h = 0, channels = 0;
    const auto* data = reinterpret_cast<const stbi_uc*>(bytes->data());
    const int size = static_cast<int>(bytes->size());
    // The size first, from the header alone, so a hostile header cannot ask for gigabytes.
    if (!stbi_info_from_memory(data, size, &w, &h, &channels))
        return Error{file, "",
                     std::string("is not a PNG or JPEG image that can be read (") +
                         stbi_failure_reason() + ")"};
    if (w <= 0 || h <= 0 || w > max_image_side || h > max_image_side)
        return Error{file, "",
                     "is " + std::to_string(w) + " x " + std::to_string(h) + " pixels; at most " +
                         std::to_string(max_image_side) + " pixels a side are shown"};
    stbi_uc* pixels = stbi_load_from_memory(data, size, &w, &h, &channels, 4);
    if (!pixels)
        return Error{file, "", std::string("could not be decoded (") + stbi_failure_reason() + ")"};
    RgbaImage image;
    image.width = w;
    image.height = h;
    image.rgba.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
    std::memcpy(image.rgba.data(), pixels, image.rgba.size());
    stbi_image_free(pixels);
    return image;
}

std::filesystem::path resolve_scene_relative(const std::filesystem::path& scene_file,
                                             const std::string& image_path) {
    const std::filesystem::path p(image_path);
    if (p.is_absolute() || scene_file.empty()) return p;
    return scene_file.parent_path() / p;
}

std::string relative_to_scene(const std::filesystem::path& scene_file,
                              const std::filesystem::path& image) {
    if (scene_file.empty()) return image.generic_string();
    std::error_code ec;
    const std::filesystem::path base = std::filesystem::absolute(scene_file, ec).parent_path();
    if (ec) return image.generic_string();
    const std::filesystem::path target = std::filesystem::absolute(image, ec);
    if (ec) return image.generic_string();
    const std::filesystem::path rel = target.lexically_relative(base);
    return rel.empty() ? image.generic_string() : rel.generic_string();
}

} // namespace mp
