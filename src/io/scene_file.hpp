// Scene files: core's text reader/writer (core/scene_json.hpp) over file_io.hpp.
#pragma once

#include "core/expected.hpp"
#include "core/scene.hpp"
#include "core/scene_json.hpp"

#include <filesystem>

namespace mp {

// Reads a regular file of at most max_scene_file_bytes and parses it (parse_scene). Special files
// are refused unread (file_io.hpp). Errors name the file.
Expected<Scene> read_scene_file(const std::filesystem::path& path);
Expected<Scene> read_scene_file(const std::filesystem::path& path, SceneReadOptions options);

// scene_to_json through write_file_atomically (atomic; links, special files, owners as there).
Status write_scene_file(const std::filesystem::path& path, const Scene& scene);

} // namespace mp
