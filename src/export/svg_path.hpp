// SVG path data ("d", SVG 1.1 section 8.3 / SVG 2 "Paths") and transforms, as cubic Beziers:
// lines and quadratic Beziers become cubics exactly (degree elevation), cubics are kept, and
// elliptical arcs are approximated by cubics within arc_tolerance of the arc's own size (so
// within that fraction of the path's size).
#pragma once

#include "bezier_math.hpp"

#include <core/expected.hpp>

#include <string_view>
#include <vector>

namespace mp::exporting {

// Each arc's cubics stay within arc_tolerance x (the diagonal of the arc's bounding box) of the
// true ellipse; 10x under the 1e-6 of the path size promised by import.
inline constexpr double arc_tolerance = 1e-7;

struct SvgSubpath {
    std::vector<Bezier> pieces;
    bool closed = false;    // ended by Z (its closing line is one of the pieces when it has length)
    std::size_t offset = 0; // where its moveto is in the path data
};

// Errors: field "d", message with the character offset and what was expected, e.g.
// "at character 12: expected a number after 'C', found 'x'". A path must start with M/m.
// `error_offset`, when given, receives the 0-based offset of the error in `d`.
Expected<std::vector<SvgSubpath>> parse_path_data(std::string_view d,
                                                  std::size_t* error_offset = nullptr);

// The 2D affine map x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Affine {
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
    glm::dvec2 apply(glm::dvec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
    Affine then(const Affine& outer) const; // outer after this
};
// A transform list: matrix, translate, scale, rotate (with an optional centre), skewX, skewY,
// separated by white space and/or commas. Errors: field "transform".
Expected<Affine> parse_transform(std::string_view text);

Bezier transformed(const Bezier& b, const Affine& m);

} // namespace mp::exporting
