// Scene text (JSON, format in docs/scene-format.md) <-> Scene. Text only: reading and writing
// files is src/io/scene_file.hpp (read_scene_file, write_scene_file).
#pragma once

#include "expected.hpp"
#include "scene.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace mp {

// Parses and validates. `file_name` only labels errors. Every error names the file, the field
// path and the problem; nothing throws. Rules (docs/scene-format.md): version 1; unknown fields are
// errors (a typo must not be ignored silently); numbers must be finite (1e999 is caught); the
// fields of validate(Scene) and check_curve_complete() are enforced; a trapezoid needs two of
// t1/t2/v (the third is derived and "derived" records which) or all three satisfying eq. 14.
// Texts larger than max_scene_file_bytes are refused unread. Before any JSON tree is built the
// text is checked against the front-end limits below (one pass, no tree), so any text costs a
// bounded amount of memory and time; a NUL byte anywhere and a key that appears twice in one
// object are refused with their position. Messages quote at most max_quoted_chars of the input,
// with control characters escaped (message_text.hpp).
Expected<Scene> parse_scene(std::string_view json_text, std::string_view file_name = "");

inline constexpr std::size_t max_scene_file_bytes = 64u << 20;
// Front-end limits. A scene nests 4 deep ({"curve": {"points": [[x, y]]}}) and holds at most
// 3 values per point and per tangent; its strings are names ("catmull-rom") and short keys.
inline constexpr std::size_t max_scene_json_depth = 32;
inline constexpr std::size_t max_scene_json_values = 6 * max_control_points + 1000;
// Image paths (/object/sprite, /reference_image/path) are the longest strings.
inline constexpr std::size_t max_scene_string_bytes = 1024;
// Characters of one number: a double needs at most 17 significant digits and an exponent.
inline constexpr std::size_t max_scene_number_chars = 100;
// Bytes of white space in a row outside strings: the JSON lexer keeps the white space before each
// token, so without a limit 64 MiB of spaces would cost 64 MiB. Indentation needs far less.
inline constexpr std::size_t max_scene_blank_run = std::size_t{1} << 16;

// The reader's strictness. The default is what a scene file must be; the editor's autosave
// recovery reads a curve still being built (0 or 1 points, a Bezier short of 4) with
// require_complete_curve = false.
struct SceneReadOptions {
    bool require_complete_curve = true;
};
Expected<Scene> parse_scene(std::string_view json_text, std::string_view file_name,
                            SceneReadOptions options);

// The scene text read in chunks, so that a large file is never held whole: the reader makes up
// to three passes from byte 0 (the raw bytes' limits, the structure's limits and the path of a
// number overflow, the tree), each through one 64 KiB buffer. No I/O here:
// src/io implements it over a file (read_scene_file). Text past max_scene_file_bytes is refused.
class SceneTextSource {
public:
    virtual ~SceneTextSource() = default;
    // Up to `capacity` bytes from byte `offset` of the text into `buffer`; 0 at its end. An
    // Error (naming the file and what failed) ends the reading with that Error.
    virtual Expected<std::size_t> read_at(std::uint64_t offset, char* buffer,
                                          std::size_t capacity) = 0;
};
// As parse_scene of the whole text, with the same messages.
Expected<Scene> parse_scene(SceneTextSource& text, std::string_view file_name,
                            SceneReadOptions options);

// Serializes with full round-trip precision (parse_scene(scene_to_json(s)) == s). Writes every
// field, the unused profile parameters, alpha and tangents included, so nothing is lost when the
// editor switches kind or profile. Does not validate: write what the document holds.
std::string scene_to_json(const Scene& scene);

} // namespace mp
