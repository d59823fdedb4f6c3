// A curve built from a CurveSpec: its segments as cubics, evaluated at a global parameter U.
#pragma once

#include "cubic_segment.hpp"
#include "curve_spec.hpp"

#include <span>
#include <vector>

namespace mp {

// A position on the curve as (segment index, local u). The global parameter U = segment + u is
// only for output; keeping the pair avoids the rounding of U's integer part at large n.
struct CurveParam {
    int segment = 0;
    double u = 0.0; // [0, 1]
    double global() const { return segment + u; }
};

// How smoothly two segments meet at a joint (section 1, fig. 3), measured from derivatives.
enum class Continuity {
    C0, // positions meet (always, by construction); tangents disagree
    G1, // tangent directions agree, magnitudes differ
    C1, // first derivatives agree
    C2, // first and second derivatives agree
};
std::string_view to_string(Continuity c); // "C0", "G1", "C1", "C2"

// Relative tolerance used to call two derivative vectors equal: |d1 - d2| <= tol * max(|d1|, |d2|,
// tiny), and directions equal when the sine of the angle between them is <= tol (and they point
// the same way; a zero vector has no direction). Second derivatives are compared on the scale
// max(|d1|, |d2|, |dd1|, |dd2|), so that rounding noise on a straight run is not a C2 break.
inline constexpr double continuity_tolerance = 1e-9;

class Curve {
public:
    Curve() = default;
    // Builds every segment. Degenerate specs are defined: 0 points -> no segments, position (0,0);
    // 1 point -> no segments, position is that point; too few Bezier points -> no segments.
    // Precondition (asserted): hermite specs have tangents.size() == points.size().
    explicit Curve(const CurveSpec& spec);

    // Rebuilds only `range` after the spec changed without changing its segment count (a point
    // moved, a tangent or alpha edited). Cost: O(range size).
    void update_segments(const CurveSpec& spec, SegmentRange range);

    int segment_count() const { return static_cast<int>(m_segments.size()); }
    std::span<const CubicSegment> segments() const { return m_segments; }
    const CubicSegment& segment(int i) const { return m_segments[static_cast<std::size_t>(i)]; }

    // U in [0, n]; values outside are clamped. U == n gives the last point exactly.
    CurveParam param_from_global(double U) const;
    glm::dvec2 position(CurveParam p) const;
    glm::dvec2 derivative(CurveParam p) const;
    glm::dvec2 second_derivative(CurveParam p) const;
    glm::dvec2 position(double U) const { return position(param_from_global(U)); }
    glm::dvec2 derivative(double U) const { return derivative(param_from_global(U)); }
    glm::dvec2 second_derivative(double U) const { return second_derivative(param_from_global(U)); }

    glm::dvec2 first_point() const { return m_first; }
    glm::dvec2 last_point() const { return m_last; }

    // Continuity at each of the n - 1 interior joints (joint i is between segments i and i + 1).
    std::vector<Continuity> joint_continuity(double tolerance = continuity_tolerance) const;
    // One joint of the above (0 <= joint < n - 1), so an edit can re-measure only its joints.
    Continuity joint_continuity_at(int joint, double tolerance = continuity_tolerance) const;

private:
    std::vector<CubicSegment> m_segments;
    glm::dvec2 m_first{0.0}, m_last{0.0};
};

// The segment a single kind builds, exposed so tests can check each construction separately.
// `i` is the segment index; preconditions as for Curve.
CubicSegment polyline_segment(const CurveSpec& spec, int i);    // curve_polyline.cpp
CubicSegment catmull_rom_segment(const CurveSpec& spec, int i); // curve_catmull_rom.cpp
CubicSegment bezier_segment(const CurveSpec& spec, int i);      // curve_bezier.cpp
CubicSegment hermite_segment(const CurveSpec& spec, int i);     // curve_hermite.cpp

} // namespace mp
