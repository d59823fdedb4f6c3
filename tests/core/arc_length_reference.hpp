// Test-only reference arc length in long double (64-bit mantissa on x86-64, unit roundoff 5.4e-20),
// so that errors of the double implementation at the 1e-16 level are visible. Independent of
// arc_length.cpp: each segment is split at the critical points of its speed (roots of
// P' . P'', found by bisection in long double), so that any kink of the speed
// (a cusp, where P' = 0) sits on a piece's end; each piece is integrated by adaptive bisection of
// a 20-point Gauss-Legendre rule (whole vs. two halves).
#pragma once

#include "core/curve.hpp"
#include "core/gauss_legendre.hpp"

#include <cmath>
#include <vector>

namespace mp::test {

struct LongDerivative {
    long double ax, ay, bx, by, cx, cy; // P'(u) = (a u + b) u + c, from the double segment
    explicit LongDerivative(const CubicSegment& s)
        : ax(3.0L * s.a.x), ay(3.0L * s.a.y), bx(2.0L * s.b.x), by(2.0L * s.b.y), cx(s.c.x),
          cy(s.c.y) {}
    long double speed(long double u) const {
        const long double x = (ax * u + bx) * u + cx;
        const long double y = (ay * u + by) * u + cy;
        return std::sqrt(x * x + y * y);
    }
};

inline constexpr auto reference_rule = gauss_legendre::half_rule<long double, 20>();

inline long double reference_rule_integral(const LongDerivative& f, long double lo,
                                           long double hi) {
    const long double mid = 0.5L * (lo + hi);
    const long double half = 0.5L * (hi - lo);
    long double sum = 0.0L;
    for (std::size_t j = 0; j < reference_rule.x.size(); ++j) {
        sum += reference_rule.w[j] * (f.speed(mid - half * reference_rule.x[j]) +
                                      f.speed(mid + half * reference_rule.x[j]));
    }
    return sum * half;
}

inline long double reference_adaptive(const LongDerivative& f, long double lo, long double hi,
                                      long double whole, long double tolerance, int depth) {
    const long double mid = 0.5L * (lo + hi);
    const long double left = reference_rule_integral(f, lo, mid);
    const long double right = reference_rule_integral(f, mid, hi);
    const long double both = left + right;
    // A fixed absolute tolerance (not halved per level): the rounding noise of a rule shrinks
    // with its interval, so every branch stops, and near a kink the error falls like width^2.
    if (depth >= 48 || std::fabs(both - whole) <= tolerance) return both;
    return reference_adaptive(f, lo, mid, left, tolerance, depth + 1) +
           reference_adaptive(f, mid, hi, right, tolerance, depth + 1);
}

// Where |P'| has a local extremum inside (lo, hi): the roots of the cubic
//   g(u) = P' . P'' = 2|A|^2 u^3 + 3 (A.B) u^2 + (|B|^2 + 2 A.C) u + B.C   (P' = A u^2 + B u + C),
// found by bisection on the pieces where g is monotone (split at the roots of g').
inline std::vector<long double> speed_critical_points(const LongDerivative& f, long double lo,
                                                      long double hi) {
    const long double aa = f.ax * f.ax + f.ay * f.ay;
    const long double ab = f.ax * f.bx + f.ay * f.by;
    const long double bb = f.bx * f.bx + f.by * f.by;
    const long double ac = f.ax * f.cx + f.ay * f.cy;
    const long double bc = f.bx * f.cx + f.by * f.cy;
    const auto g = [&](long double u) {
        return ((2.0L * aa * u + 3.0L * ab) * u + (bb + 2.0L * ac)) * u + bc;
    };
    // g'(u) = 6 aa u^2 + 6 ab u + (bb + 2 ac).
    std::vector<long double> ends{lo};
    const long double qa = 6.0L * aa, qb = 6.0L * ab, qc = bb + 2.0L * ac;
    if (qa != 0.0L) {
        const long double disc = qb * qb - 4.0L * qa * qc;
        if (disc > 0.0L) {
            const long double root = std::sqrt(disc);
            for (long double r : {(-qb - root) / (2.0L * qa), (-qb + root) / (2.0L * qa)}) {
                if (r > lo && r < hi) ends.push_back(r);
            }
        }
    } else if (qb != 0.0L) {
        const long double r = -qc / qb;
        if (r > lo && r < hi) ends.push_back(r);
    }
    ends.push_back(hi);
    std::vector<long double> roots;
    for (std::size_t i = 0; i + 1 < ends.size(); ++i) {
        long double x0 = ends[i];
        long double x1 = ends[i + 1];
        const long double g0 = g(x0);
        const long double g1 = g(x1);
        if (!((g0 < 0.0L && g1 > 0.0L) || (g0 > 0.0L && g1 < 0.0L))) continue;
        const bool rising = g0 < 0.0L;
        for (int it = 0; it < 100 && x1 - x0 > 0.0L; ++it) {
            const long double mid = 0.5L * (x0 + x1);
            if (mid <= x0 || mid >= x1) break;
            ((g(mid) < 0.0L) == rising ? x0 : x1) = mid;
        }
        roots.push_back(0.5L * (x0 + x1));
    }
    return roots;
}

// Length of `segment` between local parameters lo <= hi, to about 1e-19 of the segment's size
// (each accepted interval agrees with its halves to 1e-20 of it).
inline long double reference_length(const CubicSegment& segment, long double lo, long double hi) {
    if (!(hi > lo)) return 0.0L;
    const LongDerivative f(segment);
    const long double scale =
        reference_rule_integral(f, 0.0L, 1.0L) + f.speed(0.0L) + f.speed(1.0L);
    std::vector<long double> ends{lo};
    for (long double r : speed_critical_points(f, lo, hi))
        ends.push_back(r);
    ends.push_back(hi);
    long double total = 0.0L;
    for (std::size_t i = 0; i + 1 < ends.size(); ++i) {
        const long double whole = reference_rule_integral(f, ends[i], ends[i + 1]);
        total += reference_adaptive(f, ends[i], ends[i + 1], whole, 1e-20L * scale, 0);
    }
    return total;
}

// Distances at segment starts, in long double; the last entry is the total length.
inline std::vector<long double> reference_segment_starts(const Curve& curve) {
    std::vector<long double> starts{0.0L};
    for (const CubicSegment& s : curve.segments()) {
        starts.push_back(starts.back() + reference_length(s, 0.0L, 1.0L));
    }
    return starts;
}

// L(p) in long double, given reference_segment_starts(curve).
inline long double reference_distance(const Curve& curve, const std::vector<long double>& starts,
                                      CurveParam p) {
    if (curve.segment_count() == 0) return 0.0L;
    return starts[static_cast<std::size_t>(p.segment)] +
           reference_length(curve.segment(p.segment), 0.0L, static_cast<long double>(p.u));
}

} // namespace mp::test
