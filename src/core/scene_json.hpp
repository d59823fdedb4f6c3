// Reading and writing scene files (JSON, format in docs/scene-format.md). The only I/O in core.
#pragma once

#include "expected.hpp"
#include "scene.hpp"

#include <filesystem>
#include <string>
#include <string_view>

namespace mp {

// Parses and validates. `file_name` only labels errors. Every error names the file, the field
// path and the problem; nothing throws.
Expected<Scene> parse_scene(std::string_view json_text, std::string_view file_name = "");
Expected<Scene> read_scene_file(const std::filesystem::path& path);

// Serializes with full round-trip precision (parse_scene(scene_to_json(s)) == s).
std::string scene_to_json(const Scene& scene);
// Atomic: writes a temporary file in the same directory, fsyncs it, renames it over `path`, and
// fsyncs the directory. An interrupted save leaves the old file intact.
Status write_scene_file(const std::filesystem::path& path, const Scene& scene);
// The same atomic write for any text (the CLI's CSV export and the editor's autosave use it).
Status write_file_atomically(const std::filesystem::path& path, std::string_view contents);

} // namespace mp
