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

namespace detail {

// P'(u) = (da u + db) u + dc of one segment (da = 3a, db = 2b, dc = c), times `scale`: a power
// of two that brings the largest coefficient into [1, 2), so that squared speeds neither
// underflow nor overflow at any curve size and rounding is the same at every scale. The exact
// method's knot distances are in these scaled units; unscale = 1 / scale converts back.
struct ArcLengthDerivative {
    glm::dvec2 da{0.0}, db{0.0}, dc{0.0};
    double scale = 1.0;
    double unscale = 1.0;
};

// One end of a knot interval. Each segment owns a run u_0 = 0 < u_1 < ... < u_m = 1 (both ends
// stored). exact: interval ends chosen so that an 8-point Gauss-Legendre rule is exact to rounding
// on every interval; table: the paper's regular u samples.
struct ArcLengthKnot {
    double u = 0.0;      // local parameter of the knot
    double s = 0.0;      // distance from the segment start (compensated sum; exact: scaled)
    double inv_ds = 0.0; // 1 / (next.s - s), 0 for an empty interval (and for the last knot)
    // Exact method: the first guess of u(s) inside an interval is the quintic Hermite
    // interpolant of u(s) from du/ds = 1 / f and d2u/ds2 = -f_u / f^3 at both ends (f the speed).
    double inv_speed = 0.0; // 1 / f, capped at 1e300 where the speed vanishes
    double bend = 0.0;      // -f_u / f^3, 0 where the speed vanishes
};

} // namespace detail

class ArcLengthTable {
public:
    ArcLengthTable() = default;
    ArcLengthTable(const Curve& curve, ArcLengthOptions options);

    // Rebuilds the data of segments in `range` only (after Curve::update_segments with the same
    // range) and the prefix sums after them. Cost: O(range) quadrature + O(n) additions.
    void update_segments(const Curve& curve, SegmentRange range);

    const ArcLengthOptions& options() const { return m_options; }
    double total_length() const { return m_total; } // L >= 0; 0 with no segments or zero length
    int segment_count() const { return static_cast<int>(m_segment_length.size()); }
    double segment_start(int i) const; // distance at the start of segment i

    // s in absolute length units. s <= 0 -> {0, 0}; s >= L -> {n - 1, 1} exactly; NaN -> {0, 0}.
    // Monotone in s. A zero-length curve maps everything to {0, 0}.
    CurveParam param_at_distance(double s) const;
    // L(U): distance from the start to `p` by this table's method.
    double distance_at_param(CurveParam p) const;

private:
    // The layout below is the implementation's to choose (arc_length.cpp); the table keeps its own
    // copy of the segments (as their derivatives, all the lookup needs), so it never dangles when
    // the Curve it came from is rebuilt or moved.
    using Knot = detail::ArcLengthKnot;
    using Derivative = detail::ArcLengthDerivative;

    // Where a segment's knots live in m_knots: [first, first + count). Runs need not be
    // contiguous or in order: an update that grows a segment's run moves it to the end of m_knots
    // instead of shifting every later segment (the hole is reclaimed by compact_knots()).
    struct KnotRun {
        int first = 0;
        int count = 0;
    };
    // The running compensated sum at each segment start, kept so that an update resumes it
    // exactly and gives bitwise the prefix sums of a full rebuild.
    struct PrefixState {
        double sum = 0.0;
        double carry = 0.0;
    };

    // Rebuilds the knots and lengths of segments first..last of `curve`.
    void rebuild_range(const Curve& curve, int first, int last);
    // Rewrites m_knots in segment order without holes.
    void compact_knots();
    // Recomputes m_segment_start and m_total from segment `from` on.
    void update_prefix_sums(int from);
    // The knot interval of segment i holding distance r from the segment start (the last knot
    // with knot.s <= r, never the segment's final knot).
    const Knot* find_interval(int i, double r) const;
    // Exact method: the local u in segment i at distance r from its start.
    double solve_exact(int i, double r) const;

    ArcLengthOptions m_options;
    std::vector<Derivative> m_derivatives; // size n
    std::vector<double> m_segment_start;   // prefix sums (compensated), size n
    std::vector<double> m_segment_length;  // size n
    std::vector<PrefixState> m_prefix;     // size n
    std::vector<KnotRun> m_runs;           // size n
    std::vector<Knot> m_knots;
    std::size_t m_live_knots = 0; // knots referenced by m_runs (the rest are holes)
    double m_total = 0.0;
};

} // namespace mp
