// Distance along the curve <-> curve parameter (section 1.3: "determine u such that
// L_arc(u) = s(t)"). Built from a Curve as an explicit object and rebuilt when the curve changes.
#pragma once

#include "arc_length_direct.hpp"
#include "curve.hpp"

#include <cstdint>
#include <utility>
#include <vector>

namespace mp {

enum class ArcLengthMethod {
    // Gauss-Legendre interval lengths with compensated prefix sums; lookup brackets the interval
    // and evaluates its direct interpolant of u(s) (degree 23, built on the interval's first
    // lookup) or, where there is none, polishes a first guess with a safeguarded Newton step.
    // max |L(U(s)) - s| <= 2e-15 L on smooth curves, <= 1e-13 L on degenerate ones (cusps,
    // zero-length handles or segments); measured against a long double reference: <= 1.7e-16 L
    // smooth, <= 5e-16 L degenerate (docs/arc-length.md).
    exact,
    // The paper's table: samples at regular u steps of `resolution` per segment, s by summed
    // chords, lookup by bracketing + linear interpolation. Kept to show its error beside exact:
    // about 0.03 * resolution^2 L (7.5e-5 L at the default 0.05); lengths come out short.
    table,
};
std::string_view to_string(ArcLengthMethod m); // "exact", "table"
std::optional<ArcLengthMethod> arc_length_method_from_string(std::string_view name);

struct ArcLengthOptions {
    ArcLengthMethod method = ArcLengthMethod::exact;
    double resolution = 0.05; // table only: u step, in (0, 1]; 1/resolution rounded up samples
    bool operator==(const ArcLengthOptions&) const = default;
};

// The table method's intervals per segment: 1 / resolution rounded up (at least 1). A table holds
// arc_length_table_steps(resolution) + 1 samples per segment (validate(Scene) bounds the total).
int arc_length_table_steps(double resolution);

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

// One end of a knot interval of the exact method. Each segment owns a run u_0 = 0 < u_1 < ... <
// u_m = 1 (both ends stored), the interval ends chosen so that an 8-point Gauss-Legendre rule is
// exact to rounding on every interval. Distances are in the segment's scaled units.
struct ArcLengthKnot {
    double u = 0.0;      // local parameter of the knot
    double s = 0.0;      // distance from the segment start to the knot (compensated sum)
    double inv_ds = 0.0; // 1 / (next.s - s), 0 for an empty interval (and for the last knot)
    // Exact method: the first guess of u(s) inside an interval is the quintic Hermite
    // interpolant of u(s) from du/ds = 1 / f and d2u/ds2 = -f_u / f^3 at both ends (f the speed).
    double inv_speed = 0.0; // 1 / f, capped at 1e300 where the speed vanishes
    double bend = 0.0;      // -f_u / f^3, 0 where the speed vanishes
};

// The first-guess data of the exact method at local parameter u of a segment with derivative d
// (u, inv_speed and bend set; s and inv_ds 0). Finite for every finite d (tested down to speeds
// of 1e-300).
ArcLengthKnot exact_knot_at(const ArcLengthDerivative& d, double u);

} // namespace detail

class ArcLengthTable {
public:
    ArcLengthTable() = default;
    ArcLengthTable(const Curve& curve, ArcLengthOptions options);

    // Cost: O(n) segments' quadrature (exact) or 1 / resolution chords per segment (table).
    // Builds from curve.segments() only; `curve` may be destroyed afterwards.

    // Rebuilds the data of segments in `range` only (after Curve::update_segments with the same
    // range) and the prefix sums after them. Cost: O(range) quadrature + O(range + n / 64)
    // additions. The result equals a full rebuild bitwise. Precondition (asserted): the segment
    // count is unchanged; an empty range does nothing.
    void update_segments(const Curve& curve, SegmentRange range);

    const ArcLengthOptions& options() const { return m_options; }
    double total_length() const { return m_total; } // L >= 0; 0 with no segments or zero length
    int segment_count() const { return static_cast<int>(m_segment_length.size()); }
    double segment_start(int i) const; // distance at the start of segment i

    // s in absolute length units. s <= 0 -> {0, 0}; s >= L -> {n - 1, 1} exactly; NaN -> {0, 0}.
    // Monotone in s to the rounding of u: for s1 < s2 the result never goes to an earlier
    // segment, nor back by more than 2 ulps of u within one (Newton's last step rounds either
    // way); next to a knot where the speed vanishes, where s pins u only loosely, the answer is
    // found by bisection and is monotone exactly. A zero-length curve maps everything to {0, 0};
    // zero-length segments are skipped (s at their distance lands at u = 0 of the next non-empty
    // segment). Cost: O(log n) branch-free bisection, then (exact) one polynomial where the
    // interval has a direct interpolant (the first lookup of an interval builds it, about 0.7 us),
    // else one 8-point quadrature and one third-order correction; degenerate intervals fall back
    // to safeguarded Newton + bisection. The answer does not depend on what was looked up before,
    // nor on other threads' lookups: safe to call from several threads at once.
    CurveParam param_at_distance(double s) const;
    // The exact method's lookup without the direct interpolant: always the quadrature polish
    // (kept to compare speed and results). Table: the same as param_at_distance.
    CurveParam param_at_distance_polished(double s) const;
    // Exact method: the fraction of the total length lying in intervals that have a direct
    // interpolant (builds every interval's), i.e. the share of uniformly spread requests that
    // skip the quadrature. Straight segments count too (their inverse is exact). 0 for the table
    // method and empty curves.
    double direct_fraction() const;
    // L(U): distance from the start to `p` by this table's method (p.u clamped to [0, 1]; p.segment
    // must be valid, asserted). Exact: one 8-point quadrature. Table: linear between samples, the
    // inverse of its param_at_distance.
    double distance_at_param(CurveParam p) const;

private:
    // The layout below is the implementation's to choose (arc_length.cpp); the table keeps its own
    // copy of the segments (as their derivatives, all the lookup needs), so it never dangles when
    // the Curve it came from is rebuilt or moved.
    using Knot = detail::ArcLengthKnot;
    using Derivative = detail::ArcLengthDerivative;

    // Where a segment's knots (exact) or samples (table) live in m_knots / m_samples:
    // [first, first + count). Runs need not be
    // contiguous or in order: an update that grows a segment's run moves it to the end of m_knots
    // instead of shifting every later segment (the hole is reclaimed by compact_knots()).
    struct KnotRun {
        int first = 0;
        int count = 0;
        // Exact method: knot_cells / the segment's length (scaled units), so that a distance r
        // from the segment start lies in cell min(r * cells_per_s, knot_cells - 1) of the index.
        double cells_per_s = 0.0;
    };
    // Exact method: an O(1) index into each run. The segment's distance is cut into knot_cells
    // equal cells; entry c of the segment's knot_cells + 1 entries in m_knot_cells is the last
    // knot (offset in the run, never the final knot) whose own cell is below c, entry c + 1 the
    // last whose cell is at most c: the interval holding r lies between the two (usually the same
    // knot or neighbours), so the lookup bisects one or two knots instead of the whole run.
    static constexpr int knot_cells = 32;
    // Fills the run's cells_per_s and the segment's index entries.
    void index_knots(int i);
    // Rebuilds the knots and lengths of segments first..last of `curve`.
    void rebuild_range(const Curve& curve, int first, int last);
    // Rewrites m_knots in segment order without holes.
    void compact_knots();
    // Table method: the sample index j in [0, steps) with u_j <= u < u_{j+1}, and u_j itself.
    int table_sample_below(double u) const;
    double table_u(int j) const;
    // Distances at segment starts, in two levels so that an edit does not touch all n of them:
    // block b of block_size segments starts at m_block_start[b], segment i at
    // m_block_start[i / block_size] + m_local_start[i]. Both levels are compensated sums; the
    // extra addition costs at most one rounding of L. Recomputes the local sums of the blocks
    // holding segments first..last, then every block start (n / block_size additions).
    static constexpr int block_size = 64;
    void update_prefix_sums(int first, int last);
    // The knot interval of segment i holding distance r from the segment start (the last knot
    // with knot.s <= r, never the segment's final knot).
    const Knot* find_interval(int i, double r) const;
    // param_at_distance, with (exact method) the direct interpolant or always the polish.
    CurveParam lookup(double s, bool allow_direct) const;
    // s -> (segment, distance from its start in absolute units); s in (0, L).
    std::pair<int, double> find_segment(double s) const;
    // Exact method: the local u in segment i at distance r from its start (scaled units).
    double solve_exact(int i, double r, bool allow_direct) const;
    // Exact method: the direct interpolant of the interval that knot k of segment i starts, from
    // the cache or built into `scratch`; null where the interval has none.
    const detail::DirectInterpolant* direct_interpolant(int i, const Knot& k,
                                                        detail::DirectInterpolant& scratch) const;

    ArcLengthOptions m_options;
    std::vector<Derivative> m_derivatives;   // size n
    std::vector<double> m_local_start;       // distance from the block's start, size n
    std::vector<double> m_block_start;       // size ceil(n / block_size)
    std::vector<double> m_block_length;      // size ceil(n / block_size)
    std::vector<double> m_segment_length;    // size n
    std::vector<KnotRun> m_runs;             // size n
    std::vector<Knot> m_knots;               // exact method
    std::vector<std::uint16_t> m_knot_cells; // exact method, (knot_cells + 1) per segment
    std::size_t m_live_knots = 0;            // knots referenced by m_runs (the rest are holes)
    // One slot per entry of m_knots, filled by lookups; not part of the value (a copy of the
    // table starts with an empty cache and answers the same).
    detail::DirectInterpolantCache m_direct;
    // Table method: per segment the distances at u = j * resolution, j = 0 .. m_table_steps
    // (the last at u = 1), m_table_steps + 1 per segment in segment order.
    std::vector<double> m_samples;
    int m_table_steps = 0;
    double m_total = 0.0;
};

} // namespace mp
