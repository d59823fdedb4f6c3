// Distance along the curve <-> curve parameter (section 1.3: "determine u such that
// L_arc(u) = s(t)"). Built from a Curve as an explicit object and rebuilt when the curve changes.
#pragma once

#include "curve.hpp"

#include <vector>

namespace mp {

enum class ArcLengthMethod {
    // Gauss-Legendre interval lengths with compensated prefix sums; lookup brackets the interval
    // and polishes a first guess with a safeguarded Newton step. max |L(U(s)) - s| <= 2e-15 L on
    // smooth curves, <= 1e-13 L on degenerate ones (cusps, zero-length handles or segments).
    exact,
    // The paper's table: samples at regular u steps of `resolution` per segment, s by summed
    // chords, lookup by bracketing + linear interpolation. Kept to show its error beside exact.
    table,
};
std::string_view to_string(ArcLengthMethod m); // "exact", "table"
std::optional<ArcLengthMethod> arc_length_method_from_string(std::string_view name);

struct ArcLengthOptions {
    ArcLengthMethod method = ArcLengthMethod::exact;
    double resolution = 0.05; // table only: u step, in (0, 1]; 1/resolution rounded up samples
    bool operator==(const ArcLengthOptions&) const = default;
};

class ArcLengthTable {
public:
    ArcLengthTable() = default;
    ArcLengthTable(const Curve& curve, ArcLengthOptions options);

    // Rebuilds the data of segments in `range` only (after Curve::update_segments with the same
    // range) and the prefix sums after them. Cost: O(range) quadrature + O(n) additions.
    void update_segments(const Curve& curve, SegmentRange range);

    const ArcLengthOptions& options() const { return m_options; }
    double total_length() const { return m_total; } // L >= 0; 0 with no segments or zero length
    int segment_count() const { return static_cast<int>(m_segments.size()); }
    double segment_start(int i) const; // distance at the start of segment i

    // s in absolute length units. s <= 0 -> {0, 0}; s >= L -> {n - 1, 1} exactly; NaN -> {0, 0}.
    // Monotone in s. A zero-length curve maps everything to {0, 0}.
    CurveParam param_at_distance(double s) const;
    // L(U): distance from the start to `p` by this table's method.
    double distance_at_param(CurveParam p) const;

private:
    // The layout below is the implementation's to choose (arc_length.cpp); the table keeps its own
    // copy of the segments, so it never dangles when the Curve it came from is rebuilt or moved.
    ArcLengthOptions m_options;
    std::vector<CubicSegment> m_segments;
    std::vector<double> m_segment_start;  // prefix sums (compensated), size n
    std::vector<double> m_segment_length; // size n
    std::vector<int> m_first_knot;        // per segment, index into the knot arrays; size n + 1
    std::vector<double> m_knot_u;         // interval boundaries in local u
    std::vector<double> m_knot_s;         // distance from the segment start at each knot
    double m_total = 0.0;
};

} // namespace mp
