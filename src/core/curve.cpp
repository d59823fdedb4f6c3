#include "curve.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace mp {

std::string_view to_string(Continuity c) {
    switch (c) {
    case Continuity::C0:
        return "C0";
    case Continuity::G1:
        return "G1";
    case Continuity::C1:
        return "C1";
    case Continuity::C2:
        return "C2";
    }
    return "unknown";
}

namespace {

CubicSegment build_segment(const CurveSpec& spec, int i) {
    switch (spec.kind) {
    case CurveKind::linear:
        return polyline_segment(spec, i);
    case CurveKind::catmull_rom:
        return catmull_rom_segment(spec, i);
    case CurveKind::bezier:
        return bezier_segment(spec, i);
    case CurveKind::hermite:
        return hermite_segment(spec, i);
    }
    return {};
}

} // namespace

Curve::Curve(const CurveSpec& spec) {
    assert((spec.kind != CurveKind::hermite || spec.tangents.size() == spec.points.size()) &&
           "hermite specs need one tangent per point");
    const int n = mp::segment_count(spec);
    m_segments.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        m_segments.push_back(build_segment(spec, i));
    if (!spec.points.empty()) {
        m_first = spec.points.front();
        // Bezier points past the last complete segment are pending: the curve ends at 3n.
        m_last = n > 0 ? m_segments.back().end : spec.points.front();
    }
}

void Curve::update_segments(const CurveSpec& spec, SegmentRange range) {
    assert(mp::segment_count(spec) == segment_count() && "update keeps the segment count");
    if (m_segments.empty()) {
        if (!spec.points.empty()) m_first = m_last = spec.points.front();
        return;
    }
    const int first = std::max(range.first, 0);
    const int last = std::min(range.last, segment_count() - 1);
    for (int i = first; i <= last; ++i)
        m_segments[static_cast<std::size_t>(i)] = build_segment(spec, i);
    m_first = m_segments.front().start;
    m_last = m_segments.back().end;
}

CurveParam Curve::param_from_global(double U) const {
    const int n = segment_count();
    // NaN fails every comparison and lands on the start, like U <= 0.
    if (n == 0 || !(U > 0.0)) return {0, 0.0};
    if (U >= n) return {n - 1, 1.0};
    const double whole = std::floor(U);
    // Exact: U and floor(U) share their exponent range (Sterbenz).
    return {static_cast<int>(whole), U - whole};
}

namespace {

// Asserted in debug builds; release builds clamp rather than read out of bounds.
int checked_segment(int segment, int count) {
    assert(segment >= 0 && segment < count && "segment index in range");
    return std::clamp(segment, 0, count - 1);
}

} // namespace

glm::dvec2 Curve::position(CurveParam p) const {
    if (m_segments.empty()) return m_first;
    return segment(checked_segment(p.segment, segment_count())).position(p.u);
}

glm::dvec2 Curve::derivative(CurveParam p) const {
    if (m_segments.empty()) return glm::dvec2(0.0);
    return segment(checked_segment(p.segment, segment_count())).derivative(p.u);
}

glm::dvec2 Curve::second_derivative(CurveParam p) const {
    if (m_segments.empty()) return glm::dvec2(0.0);
    return segment(checked_segment(p.segment, segment_count())).second_derivative(p.u);
}

namespace {

// |v1 - v2| <= tolerance * max(|v1|, |v2|, scale, tiny).
bool nearly_equal(glm::dvec2 v1, glm::dvec2 v2, double scale, double tolerance) {
    const double tiny = std::numeric_limits<double>::min();
    const double size = std::max({glm::length(v1), glm::length(v2), scale, tiny});
    return glm::length(v1 - v2) <= tolerance * size;
}

// Same direction: both non-zero, pointing the same way, sine of the angle <= tolerance.
bool same_direction(glm::dvec2 v1, glm::dvec2 v2, double tolerance) {
    const double l1 = glm::length(v1);
    const double l2 = glm::length(v2);
    if (!(l1 > 0.0) || !(l2 > 0.0)) return false;
    const double cross = v1.x * v2.y - v1.y * v2.x;
    const double dot = glm::dot(v1, v2);
    return dot > 0.0 && std::abs(cross) <= tolerance * l1 * l2;
}

} // namespace

std::vector<Continuity> Curve::joint_continuity(double tolerance) const {
    std::vector<Continuity> joints;
    const int n = segment_count();
    if (n < 2) return joints;
    joints.reserve(static_cast<std::size_t>(n - 1));
    for (int i = 0; i + 1 < n; ++i)
        joints.push_back(joint_continuity_at(i, tolerance));
    return joints;
}

Continuity Curve::joint_continuity_at(int joint, double tolerance) const {
    const CubicSegment& left = segment(joint);
    const CubicSegment& right = segment(joint + 1);
    const glm::dvec2 d1 = left.derivative(1.0);
    const glm::dvec2 d2 = right.derivative(0.0);
    if (nearly_equal(d1, d2, 0.0, tolerance)) {
        // Second derivatives are compared on the scale of the first ones too: on a straight
        // run both are rounding noise around zero, and noise must not demote C2 to C1.
        const double scale = std::max(glm::length(d1), glm::length(d2));
        return nearly_equal(left.second_derivative(1.0), right.second_derivative(0.0), scale,
                            tolerance)
                   ? Continuity::C2
                   : Continuity::C1;
    }
    return same_direction(d1, d2, tolerance) ? Continuity::G1 : Continuity::C0;
}

} // namespace mp
