#include "curve_spec.hpp"

#include <algorithm>

namespace mp {

std::string_view to_string(CurveKind kind) {
    switch (kind) {
    case CurveKind::linear:
        return "linear";
    case CurveKind::catmull_rom:
        return "catmull-rom";
    case CurveKind::bezier:
        return "bezier";
    case CurveKind::hermite:
        return "hermite";
    }
    return "unknown";
}

std::optional<CurveKind> curve_kind_from_string(std::string_view name) {
    for (CurveKind kind :
         {CurveKind::linear, CurveKind::catmull_rom, CurveKind::bezier, CurveKind::hermite}) {
        if (name == to_string(kind)) return kind;
    }
    return std::nullopt;
}

int segment_count(const CurveSpec& spec) {
    const int points = static_cast<int>(spec.points.size());
    if (spec.kind == CurveKind::bezier) return points >= 4 ? (points - 1) / 3 : 0;
    return std::max(points - 1, 0);
}

glm::dvec2 hermite_out_tangent(const CurveSpec& spec, int i) {
    const auto k = static_cast<std::size_t>(i);
    return i >= 0 && k < spec.tangents.size() ? spec.tangents[k] : glm::dvec2(0.0);
}

glm::dvec2 hermite_in_tangent(const CurveSpec& spec, int i) {
    if (spec.tangents_in.empty()) return hermite_out_tangent(spec, i);
    const auto k = static_cast<std::size_t>(i);
    return i >= 0 && k < spec.tangents_in.size() ? spec.tangents_in[k] : glm::dvec2(0.0);
}

int pending_point_count(const CurveSpec& spec) {
    if (spec.kind != CurveKind::bezier) return 0;
    const int points = static_cast<int>(spec.points.size());
    const int segments = segment_count(spec);
    // With no complete segment every point is pending (nothing can be moved along yet).
    return segments == 0 ? points : points - (3 * segments + 1);
}

SegmentRange segments_touched_by_point(const CurveSpec& spec, int point_index) {
    const int n = segment_count(spec);
    const int points = static_cast<int>(spec.points.size());
    if (n == 0 || point_index < 0 || point_index >= points) return {};
    SegmentRange range;
    switch (spec.kind) {
    case CurveKind::linear:
    case CurveKind::hermite:
        // Segment i spans points i and i + 1.
        range = {point_index - 1, point_index};
        break;
    case CurveKind::catmull_rom:
        // Segment i reads points i - 1 .. i + 2 (positions and the three knot intervals between
        // them); the phantom points P(-1) = 2 P0 - P1 and P(n+1) = 2 Pn - P(n-1) only read points
        // that are already inside that window of the end segments.
        range = {point_index - 2, point_index + 1};
        break;
    case CurveKind::bezier:
        // Segment j reads points 3j .. 3j + 3; a joint point 3j belongs to segments j - 1 and j.
        if (point_index % 3 == 0) {
            range = {point_index / 3 - 1, point_index / 3};
        } else {
            range = {point_index / 3, point_index / 3};
        }
        break;
    }
    range.first = std::max(range.first, 0);
    range.last = std::min(range.last, n - 1);
    return range;
}

PointRange merged(PointRange a, PointRange b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return {std::min(a.first, b.first), std::max(a.last, b.last)};
}

} // namespace mp
