// SVG path import: the first <path> of an SVG file (or the one with a given id) as a composite
// cubic Bezier curve (CurveKind::bezier, 3k + 1 points). Lines and quadratic Beziers become
// cubics exactly, elliptical arcs cubics within 1e-7 of their size (svg_path.hpp), the element's
// and its ancestors' transform attributes are applied, and so is every enclosing <svg>'s viewport
// (viewBox onto width/height with preserveAspectRatio, svg_viewport.hpp), so the curve is in the
// drawing's CSS pixels (mm, pt, in... at 96 px per inch). SVG's y axis points down and the
// scene's up, so y is negated (the curve looks the same in the editor as in the SVG viewer). The
// motion gets MotionSpec's defaults. A DOCTYPE is accepted; its plain-text internal entities are
// expanded and other entity declarations refused (xml_reader.hpp).
#pragma once

#include <core/expected.hpp>
#include <core/scene.hpp>

#include <filesystem>
#include <optional>
#include <string_view>

namespace mp::exporting {

// Errors name the file and the place: "drawing.svg: line 4, column 12: ..." for malformed XML or
// path data; "<path id="p2"> (line 9, column 3): has 2 subpaths ..." for more than one subpath;
// no <path> (or none with that id); an element with an unusable transform.
Expected<Scene> import_svg_path(std::string_view svg_text, std::string_view file_name,
                                std::optional<std::string_view> path_id = {});
Expected<Scene> import_svg_file(const std::filesystem::path& path,
                                std::optional<std::string_view> path_id = {});

inline constexpr std::size_t max_svg_file_bytes = 64u << 20;

} // namespace mp::exporting
