// Reading and writing scene files (JSON, format in docs/scene-format.md). The only I/O in core.
#pragma once

#include "expected.hpp"
#include "scene.hpp"

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace mp {

// Parses and validates. `file_name` only labels errors. Every error names the file, the field
// path and the problem; nothing throws. Rules (docs/scene-format.md): version 1; unknown fields are
// errors (a typo must not be ignored silently); numbers must be finite (1e999 is caught); the
// fields of validate(Scene) and check_curve_complete() are enforced; a trapezoid needs two of
// t1/t2/v (the third is derived and "derived" records which) or all three satisfying eq. 14.
// Files larger than max_scene_file_bytes are refused unread.
Expected<Scene> parse_scene(std::string_view json_text, std::string_view file_name = "");
Expected<Scene> read_scene_file(const std::filesystem::path& path);

inline constexpr std::size_t max_scene_file_bytes = 64u << 20;

// The reader's strictness. The default is what a scene file must be; the editor's autosave
// recovery reads a curve still being built (0 or 1 points, a Bezier short of 4) with
// require_complete_curve = false.
struct SceneReadOptions {
    bool require_complete_curve = true;
};
Expected<Scene> parse_scene(std::string_view json_text, std::string_view file_name,
                            SceneReadOptions options);
Expected<Scene> read_scene_file(const std::filesystem::path& path, SceneReadOptions options);

// Serializes with full round-trip precision (parse_scene(scene_to_json(s)) == s). Writes every
// field, the unused profile parameters, alpha and tangents included, so nothing is lost when the
// editor switches kind or profile. Does not validate: write what the document holds.
std::string scene_to_json(const Scene& scene);
// Atomic: writes a temporary file in the same directory, fsyncs it, renames it over `path`, and
// fsyncs the directory. An interrupted save leaves the old file intact.
Status write_scene_file(const std::filesystem::path& path, const Scene& scene);
// The same atomic write for any text (the CLI's CSV export and the editor's autosave use it).
Status write_file_atomically(const std::filesystem::path& path, std::string_view contents);

} // namespace mp
