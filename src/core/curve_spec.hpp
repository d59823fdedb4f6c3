// The curve as the user edits it: a kind and its control data. Everything else (segments, arc
// length, motion) is derived from this and rebuilt when it changes.
#pragma once

#include <glm/vec2.hpp>

#include <optional>
#include <string_view>
#include <vector>

namespace mp {

enum class CurveKind {
    linear,      // polyline through the points (the paper's "linear interpolation", fig. 1a)
    catmull_rom, // interpolates every point (the paper's "non-linear interpolation", fig. 1b)
    bezier,      // composite cubic Bezier, 3k+1 points, matrix M_B (section 1)
    hermite,     // composite cubic Hermite, one tangent per point, matrix M_H (section 1)
};

// "linear", "catmull-rom", "bezier", "hermite" (the scene file's spelling).
std::string_view to_string(CurveKind kind);
std::optional<CurveKind> curve_kind_from_string(std::string_view name);

// Limits that keep every derived structure bounded; the scene reader enforces them.
inline constexpr std::size_t max_control_points = 100000;
// Coordinates beyond this are refused: squared lengths of differences must stay finite.
inline constexpr double max_coordinate = 1e12;

struct CurveSpec {
    CurveKind kind = CurveKind::catmull_rom;
    std::vector<glm::dvec2> points;
    // Hermite only: dP/du at each point (same count as points). Ignored by the other kinds, but
    // kept, so switching kind and back loses nothing.
    std::vector<glm::dvec2> tangents;
    // Catmull-Rom only: knot exponent. 0 uniform, 0.5 centripetal (default), 1 chordal.
    double alpha = 0.5;

    bool operator==(const CurveSpec&) const = default;
};

// Number of complete segments the spec defines:
//   linear, catmull-rom, hermite: max(points - 1, 0); bezier: (points - 1) / 3 when points >= 4.
int segment_count(const CurveSpec& spec);

// Bezier only: points after the last complete segment (kept, drawn, but not moved along).
// 0 for the other kinds.
int pending_point_count(const CurveSpec& spec);

// Segments whose shape depends on control point `point_index` (inclusive range; empty when
// first > last). Moving that point only needs these rebuilt:
//   linear, hermite: the segments either side; catmull-rom: two either side (phantom points make
//   the ends depend on their neighbours); bezier: the segment(s) containing the point.
struct SegmentRange {
    int first = 0;
    int last = -1;
    bool empty() const { return first > last; }
};
SegmentRange segments_touched_by_point(const CurveSpec& spec, int point_index);

} // namespace mp
