// libFuzzer target: the arc-length lookup (ArcLengthTable) and the segment rebuild on random
// curves, bypassing the scene reader so that the fuzzer spends its time on geometry.
//
// Input layout (every byte string decodes to some valid curve):
//   byte 0: curve kind (low 2 bits), coordinate encoding (bit 2: small grid, else raw doubles)
//   byte 1: alpha for catmull-rom: 0, 0.5, 1 or (byte - 3) / 252
//   byte 2: arc-length method (bit 0) and table resolution (the rest: 1/128 steps, 127: 1e-4)
//   byte 3: which point to move for the rebuild check; bytes 4-5: the move, 6-7: the change of
//   its tangent (small grid)
//   then per point x, y (and tx, ty for hermite): one signed byte each on the small grid (lots of
//   coincident, collinear and back-tracking points) or eight bytes each as a double (clamped to
//   the scene limits).
// Checked: the total length is finite and matches an independent long-double quadrature; the
// lookup is monotone, maps s <= 0 / s >= L / NaN as documented, and inverts distance_at_param;
// rebuilding only the segments a moved point touches gives the same curve and table as building
// from scratch.
#include "core/arc_length.hpp"
#include "core/curve.hpp"
#include "core/scene.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace {

[[noreturn]] void fail(const char* what, double value) {
    std::fprintf(stderr, "arc_length_fuzzer: %s (%.17g)\n", what, value);
    std::abort();
}

void check(bool ok, const char* what, double value = std::numeric_limits<double>::quiet_NaN()) {
    if (!ok) fail(what, value);
}

constexpr std::size_t max_fuzz_points = 64;
// The long double reference quadrature is the slow part: only this many segments are checked.
constexpr int max_reference_segments = 16;

class Reader {
public:
    Reader(const std::uint8_t* data, std::size_t size) : m_data(data), m_size(size) {}
    bool has(std::size_t bytes) const { return m_size - m_offset >= bytes; }
    std::uint8_t byte() { return has(1) ? m_data[m_offset++] : 0; }
    double grid() { return static_cast<double>(static_cast<std::int8_t>(byte())) * 0.25; }
    double raw() {
        double value = 0.0;
        if (has(sizeof value)) std::memcpy(&value, m_data + m_offset, sizeof value);
        m_offset += sizeof value;
        if (!std::isfinite(value)) return 0.0;
        return std::clamp(value, -mp::max_coordinate, mp::max_coordinate);
    }

private:
    const std::uint8_t* m_data;
    std::size_t m_size;
    std::size_t m_offset = 0;
};

// Independent reference for segment lengths: adaptive 10-point Gauss-Legendre on |P'(u)| in long
// double, nodes computed here by Newton's method on the Legendre polynomial.
constexpr int gauss_order = 10;
struct GaussRule {
    long double node[gauss_order];
    long double weight[gauss_order];
};

GaussRule make_gauss_rule() {
    GaussRule rule{};
    const long double pi = 3.141592653589793238462643383279502884L;
    for (int i = 0; i < gauss_order; ++i) {
        long double x = std::cos(pi * (i + 0.75L) / (gauss_order + 0.5L));
        long double derivative = 1.0L;
        for (int iteration = 0; iteration < 100; ++iteration) {
            long double p0 = 1.0L, p1 = x; // P_0, P_1, then the recurrence up to P_n
            for (int k = 2; k <= gauss_order; ++k) {
                const long double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
                p0 = p1;
                p1 = p2;
            }
            derivative = gauss_order * (x * p1 - p0) / (x * x - 1.0L);
            const long double step = p1 / derivative;
            x -= step;
            if (std::abs(step) < 1e-21L) break;
        }
        rule.node[i] = x;
        rule.weight[i] = 2.0L / ((1.0L - x * x) * derivative * derivative);
    }
    return rule;
}

long double speed(const mp::CubicSegment& s, long double u) {
    const long double dx = (3.0L * s.a.x * u + 2.0L * s.b.x) * u + s.c.x;
    const long double dy = (3.0L * s.a.y * u + 2.0L * s.b.y) * u + s.c.y;
    return std::sqrt(dx * dx + dy * dy);
}

long double gauss(const mp::CubicSegment& s, long double a, long double b) {
    static const GaussRule rule = make_gauss_rule();
    const long double half = 0.5L * (b - a), mid = 0.5L * (a + b);
    long double sum = 0.0L;
    for (int i = 0; i < gauss_order; ++i)
        sum += rule.weight[i] * speed(s, mid + half * rule.node[i]);
    return half * sum;
}

// `tolerance` is per unit of u (the error allowed on [a, b] is tolerance * (b - a)), so long
// double rounding noise (~1e-19 relative) never drives the recursion: smooth parts converge in a
// few halvings, kinks of |P'| (cusps, P' = 0) are refined along one path of `depth` halvings.
long double adaptive(const mp::CubicSegment& s, long double a, long double b, long double whole,
                     long double tolerance, int depth) {
    const long double m = 0.5L * (a + b);
    const long double left = gauss(s, a, m);
    const long double right = gauss(s, m, b);
    if (depth <= 0 || std::abs(left + right - whole) <= tolerance * (b - a)) return left + right;
    return adaptive(s, a, m, left, tolerance, depth - 1) +
           adaptive(s, m, b, right, tolerance, depth - 1);
}

// The speed |P'| is smooth except where P' = 0 (a cusp, where it has a V-shaped kink), and those
// points are minima of |P'|^2, i.e. roots of g = P' . P'' (a cubic). Splitting [0, 1] at the sign
// changes of g (found by sampling, then bisection in long double) leaves pieces on which |P'| is
// smooth up to their ends, where the adaptive rule converges; without the split it can accept a
// kink whose halves happen to agree.
long double speed_slope(const mp::CubicSegment& s, long double u) {
    const long double dx = (3.0L * s.a.x * u + 2.0L * s.b.x) * u + s.c.x;
    const long double dy = (3.0L * s.a.y * u + 2.0L * s.b.y) * u + s.c.y;
    const long double ddx = 6.0L * s.a.x * u + 2.0L * s.b.x;
    const long double ddy = 6.0L * s.a.y * u + 2.0L * s.b.y;
    return dx * ddx + dy * ddy;
}

long double reference_length(const mp::CubicSegment& s) {
    // In long double: in double the squares of coefficients of 1e-305 underflow, the tolerance
    // becomes 0 and the recursion never stops.
    auto norm = [](glm::dvec2 v) {
        return std::sqrt(static_cast<long double>(v.x) * v.x + static_cast<long double>(v.y) * v.y);
    };
    const long double scale = norm(s.a) + norm(s.b) + norm(s.c);
    constexpr int samples = 256;
    long double breaks[samples + 2];
    int count = 0;
    breaks[count++] = 0.0L;
    long double previous = speed_slope(s, 0.0L); // the last non-zero sample
    for (int i = 1; i <= samples; ++i) {
        const long double u = static_cast<long double>(i) / samples;
        const long double g = speed_slope(s, u);
        if ((previous < 0.0L && g > 0.0L) || (previous > 0.0L && g < 0.0L)) {
            long double lo = u - 1.0L / samples, hi = u;
            for (int k = 0; k < 80; ++k) {
                const long double mid = 0.5L * (lo + hi);
                ((speed_slope(s, mid) < 0.0L) == (previous < 0.0L) ? lo : hi) = mid;
            }
            breaks[count++] = 0.5L * (lo + hi);
        }
        if (g != 0.0L) previous = g;
    }
    breaks[count++] = 1.0L;
    long double total = 0.0L;
    for (int i = 0; i + 1 < count; ++i)
        total += adaptive(s, breaks[i], breaks[i + 1], gauss(s, breaks[i], breaks[i + 1]),
                          1e-17L * scale, 60);
    return total;
}

// Summed chords can exceed the true length only by the rounding of the sampled positions: a few
// ulps of the coordinates per sample (at 1e12 that is 1e-4 a sample, whatever the curve's size).
double table_rounding(const mp::Curve& curve, const mp::ArcLengthOptions& options) {
    const double samples_per_segment = std::ceil(1.0 / options.resolution);
    double total = 1e-300;
    for (const mp::CubicSegment& s : curve.segments()) {
        const glm::dvec2 size = glm::abs(s.a) + glm::abs(s.b) + glm::abs(s.c) + glm::abs(s.d);
        total +=
            samples_per_segment * 4.0 * std::numeric_limits<double>::epsilon() * (size.x + size.y);
    }
    return total;
}

bool same_segment(const mp::CubicSegment& p, const mp::CubicSegment& q) {
    return p.a == q.a && p.b == q.b && p.c == q.c && p.d == q.d && p.start == q.start &&
           p.end == q.end;
}

bool before_or_equal(mp::CurveParam p, mp::CurveParam q) {
    return p.segment < q.segment || (p.segment == q.segment && p.u <= q.u);
}

void check_table(const mp::Curve& curve, const mp::ArcLengthTable& table) {
    const int n = curve.segment_count();
    const double length = table.total_length();
    const bool exact = table.options().method == mp::ArcLengthMethod::exact;
    check(table.segment_count() == n, "table and curve disagree on the segment count", n);
    check(std::isfinite(length) && length >= 0.0, "total length not finite", length);
    if (n == 0) {
        check(length == 0.0, "a curve without segments has a length", length);
        return;
    }

    // Against the reference: the exact method to its goal (with room for the reference's own
    // error), the table's summed chords never longer than the curve.
    if (n <= max_reference_segments) {
        long double reference = 0.0L;
        for (const mp::CubicSegment& s : curve.segments())
            reference += reference_length(s);
        const double reference_d = static_cast<double>(reference);
        if (exact)
            check(std::abs(length - reference_d) <= 1e-12 * reference_d + 1e-300,
                  "exact total length differs from the reference", length - reference_d);
        else
            check(length <= reference_d * (1.0 + 1e-12) + table_rounding(curve, table.options()),
                  "table length exceeds the true length", length - reference_d);
    }

    constexpr double inf = std::numeric_limits<double>::infinity();
    constexpr double nan = std::numeric_limits<double>::quiet_NaN();
    for (double s : {-inf, -1.0, -0.0, 0.0, nan}) {
        const mp::CurveParam p = table.param_at_distance(s);
        check(p.segment == 0 && p.u == 0.0, "s <= 0 or NaN does not map to the start", s);
    }
    if (length == 0.0) {
        for (double s : {1.0, inf}) {
            const mp::CurveParam p = table.param_at_distance(s);
            check(p.segment == 0 && p.u == 0.0, "a zero-length curve does not map to the start");
        }
        return;
    }
    for (double s : {length, std::nextafter(length, inf), 2.0 * length, inf}) {
        const mp::CurveParam p = table.param_at_distance(s);
        check(p.segment == n - 1 && p.u == 1.0, "s >= L does not map to the end", s);
        check(curve.position(p) == curve.last_point(), "s >= L is not the last point", s);
    }

    constexpr int lookups = 257;
    mp::CurveParam previous{};
    for (int i = 0; i <= lookups; ++i) {
        const double s = length * static_cast<double>(i) / lookups;
        const mp::CurveParam p = table.param_at_distance(s);
        check(p.segment >= 0 && p.segment < n && p.u >= 0.0 && p.u <= 1.0,
              "lookup outside the curve", s);
        check(before_or_equal(previous, p), "lookup is not monotone", s);
        check(std::isfinite(glm::length(curve.position(p))), "position not finite", s);
        const double back = table.distance_at_param(p);
        check(std::abs(back - s) <= (exact ? 1e-12 : 1e-10) * length,
              "distance_at_param(param_at_distance(s)) != s", back - s);
        previous = p;
    }
    for (int i = 0; i < n; ++i) {
        const double start = table.segment_start(i);
        check(std::isfinite(start) && start >= 0.0 && start <= length, "segment start", start);
        if (i > 0) check(start >= table.segment_start(i - 1), "segment starts decrease", start);
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    Reader in(data, size);
    const std::uint8_t shape = in.byte();
    const std::uint8_t alpha_byte = in.byte();
    const std::uint8_t method_byte = in.byte();
    const std::uint8_t moved_byte = in.byte();
    const glm::dvec2 move{in.grid(), in.grid()};
    const glm::dvec2 tangent_move{in.grid(), in.grid()};

    mp::CurveSpec spec;
    spec.kind = static_cast<mp::CurveKind>(shape & 3);
    const bool small_grid = (shape & 4) != 0;
    spec.alpha = alpha_byte < 3 ? 0.5 * alpha_byte : (alpha_byte - 3) / 252.0;
    const bool hermite = spec.kind == mp::CurveKind::hermite;
    const std::size_t per_point = (hermite ? 4 : 2) * (small_grid ? 1 : 8);
    while (in.has(per_point) && spec.points.size() < max_fuzz_points) {
        auto next = [&] { return small_grid ? in.grid() : in.raw(); };
        const double x = next();
        const double y = next();
        spec.points.emplace_back(x, y);
        if (hermite) {
            const double tx = next();
            const double ty = next();
            spec.tangents.emplace_back(tx, ty);
        }
    }

    mp::ArcLengthOptions options;
    options.method = (method_byte & 1) ? mp::ArcLengthMethod::table : mp::ArcLengthMethod::exact;
    // Steps of 1/128 down to 1/128, and the smallest allowed (1e-4, 10^4 samples a segment, which
    // is slow to build) only for one value of the byte.
    const int step = method_byte >> 1;
    options.resolution = step == 127 ? mp::min_resolution : (step + 1) / 128.0;

    mp::Curve curve(spec);
    mp::ArcLengthTable table(curve, options);
    check_table(curve, table);
    if (spec.points.empty()) return 0;

    // Move one point (and its tangent), rebuild only what it touches, compare with a fresh build.
    const int moved = moved_byte % static_cast<int>(spec.points.size());
    const std::size_t index = static_cast<std::size_t>(moved);
    spec.points[index] =
        glm::clamp(spec.points[index] + move, -mp::max_coordinate, mp::max_coordinate);
    if (hermite) spec.tangents[index] += tangent_move;
    const mp::SegmentRange range = mp::segments_touched_by_point(spec, moved);
    curve.update_segments(spec, range);
    table.update_segments(curve, range);
    const mp::Curve fresh(spec);
    const mp::ArcLengthTable fresh_table(fresh, options);
    check(fresh.segment_count() == curve.segment_count(), "rebuild changed the segment count");
    for (int i = 0; i < fresh.segment_count(); ++i)
        check(same_segment(fresh.segment(i), curve.segment(i)),
              "segment not rebuilt after its point moved", i);
    const double length = fresh_table.total_length();
    check(std::abs(table.total_length() - length) <= 1e-14 * length,
          "updated table length differs from a fresh build", table.total_length() - length);
    for (int i = 0; i < fresh.segment_count(); ++i)
        check(std::abs(table.segment_start(i) - fresh_table.segment_start(i)) <= 1e-14 * length,
              "updated segment start differs from a fresh build", i);
    check_table(curve, table);
    return 0;
}
