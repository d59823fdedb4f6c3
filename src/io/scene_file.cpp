#include "scene_file.hpp"

#include "file_io.hpp"

namespace mp {

Expected<Scene> read_scene_file(const std::filesystem::path& path) {
    return read_scene_file(path, SceneReadOptions{});
}

Expected<Scene> read_scene_file(const std::filesystem::path& path, SceneReadOptions options) {
    Expected<std::string> text = read_regular_file(path, max_scene_file_bytes);
    if (!text) return text.error();
    return parse_scene(*text, path.string(), options);
}

Status write_scene_file(const std::filesystem::path& path, const Scene& scene) {
    return write_file_atomically(path, scene_to_json(scene));
}

} // namespace mp
