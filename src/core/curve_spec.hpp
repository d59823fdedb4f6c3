// The curve as the user edits it: a kind and its control data. Everything else (segments, arc
// length, motion) is derived from this and rebuilt when it changes.
#pragma once

#include "handle_type.hpp"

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
    // kept, so switching kind and back loses nothing. With `tangents_in` empty this is the tangent
    // on both sides of the point (every joint C1); otherwise it is the out tangent, the one the
    // segment starting at the point leaves with.
    std::vector<glm::dvec2> tangents;
    // Hermite only, optional: the in tangent at each point, dP/du of the segment ending there.
    // Empty (the usual case, and every file written before it existed): in = out = `tangents`.
    // Non-empty: one per point, same limits as `tangents`. A shape-keeping insert
    // (curve_edit.hpp) creates it, because splitting a segment at u scales the tangents on the
    // two sides of the new point by u and 1 - u (the same direction, different lengths).
    std::vector<glm::dvec2> tangents_in;
    // Bezier anchors and Hermite points, optional: the handle type of each point
    // (core/handle_type_rules.hpp), one per control point when present; a Bezier handle's entry is
    // unused (its anchor's entry governs it). Empty (every file written before it existed, and
    // curves made in code): each point has the type its geometry shows (inferred_handle_type), so
    // old files keep their exact shape and their edits behave as before.
    std::vector<HandleType> handle_types;
    // Catmull-Rom only: knot exponent. 0 uniform, 0.5 centripetal (default), 1 chordal.
    double alpha = 0.5;

    bool operator==(const CurveSpec&) const = default;
};

// Number of complete segments the spec defines:
//   linear, catmull-rom, hermite: max(points - 1, 0); bezier: (points - 1) / 3 when points >= 4.
int segment_count(const CurveSpec& spec);

// Hermite: the tangent arriving at point i (tangents_in[i], or tangents[i] when tangents_in is
// empty) and the one leaving it (tangents[i]). Zero when the point has no tangent stored.
glm::dvec2 hermite_in_tangent(const CurveSpec& spec, int i);
glm::dvec2 hermite_out_tangent(const CurveSpec& spec, int i);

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

// A run of control points first..last (inclusive; empty when first > last).
struct PointRange {
    int first = 0;
    int last = -1;
    bool empty() const { return first > last; }
    bool operator==(const PointRange&) const = default;
};
// The run covering both (an empty run is neutral).
PointRange merged(PointRange a, PointRange b);

} // namespace mp
