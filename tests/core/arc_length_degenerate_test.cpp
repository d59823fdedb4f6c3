// Arc length on degenerate curves (the list): zero-length handles, cusps and near-cusps,
// back-tracking control points, repeated points, zero-length segments, zero-length curves, and
// extreme scales. Goal: |L(U(s)) - s| <= 1e-13 L (held here at 2e-15 L), monotone, no NaN,
// exact ends.
#include "core/arc_length.hpp"

#include "arc_length_reference.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace mp {
namespace {

// The issue asks for 1e-13 L on degenerate curves; the cusp splitting holds them to the smooth
// goal (measured: at most 5e-16 L over these cases).
constexpr double degenerate_tolerance = 2e-15;

struct Case {
    std::string name;
    CurveSpec spec;
};

CurveSpec make(CurveKind kind, std::vector<glm::dvec2> points,
               std::vector<glm::dvec2> tangents = {}, double alpha = 0.5) {
    CurveSpec spec;
    spec.kind = kind;
    spec.points = std::move(points);
    spec.tangents = std::move(tangents);
    spec.alpha = alpha;
    return spec;
}

std::vector<Case> degenerate_cases() {
    std::vector<Case> cases;
    const glm::dvec2 a{100.0, 100.0}, b{300.0, 300.0}, c{100.0, 300.0}, d{300.0, 100.0};
    cases.push_back({"zero-length handles", make(CurveKind::bezier, {a, a, d, d})});
    cases.push_back({"one zero-length handle", make(CurveKind::bezier, {a, a, c, d})});
    // x and y control values (100, 300, 100, 300) and (100, 300, 300, 100): P'(1/2) = 0.
    cases.push_back({"cusp", make(CurveKind::bezier, {a, b, c, d})});
    for (double eps : {1e-3, 1e-6, 1e-9, 1e-12}) {
        cases.push_back({"near-cusp " + std::to_string(eps),
                         make(CurveKind::bezier, {a, b, c + glm::dvec2(eps * 200.0, 0.0), d})});
    }
    cases.push_back(
        {"back-tracking collinear",
         make(CurveKind::bezier, {{40.0, 310.0}, {280.0, 130.0}, {-40.0, 370.0}, {200.0, 190.0}})});
    cases.push_back(
        {"all four Bezier points on a line, P1 past P3",
         make(CurveKind::bezier, {{10.0, 20.0}, {70.0, 50.0}, {30.0, 30.0}, {50.0, 40.0}})});
    cases.push_back(
        {"repeated polyline points", make(CurveKind::linear, {a, a, b, b, b, c, d, d})});
    for (double alpha : {0.0, 0.5, 1.0}) {
        cases.push_back({"repeated Catmull-Rom points alpha " + std::to_string(alpha),
                         make(CurveKind::catmull_rom, {a, a, b, c, c, c, d, d}, {}, alpha)});
    }
    cases.push_back({"zero-length Bezier segment in the middle",
                     make(CurveKind::bezier, {a, b, c, d, d, d, d, c, b, a})});
    cases.push_back({"Hermite zero tangents and repeated points",
                     make(CurveKind::hermite, {a, b, b, c},
                          {{0.0, 0.0}, {0.0, 0.0}, {0.0, 0.0}, {400.0, -100.0}})});
    cases.push_back({"Hermite tangent reversing the chord (a loop)",
                     make(CurveKind::hermite, {a, d}, {{-900.0, 50.0}, {-900.0, -50.0}})});
    cases.push_back(
        {"far from the origin", make(CurveKind::bezier, {a + 1e9, b + 1e9, c + 1e9, d + 1.5e9})});
    cases.push_back({"tiny", make(CurveKind::catmull_rom,
                                  {a * 1e-9, b * 1e-9, c * 1e-9, d * 1e-9, (a + d) * 0.7e-9})});
    cases.push_back({"huge", make(CurveKind::catmull_rom,
                                  {a * 1e9, b * 1e9, c * 1e9, d * 1e9, (a + d) * 0.7e9})});
    return cases;
}

TEST(ArcLengthDegenerate, InversionLengthMonotonicityAndEnds) {
    for (const Case& test_case : degenerate_cases()) {
        SCOPED_TRACE(test_case.name);
        const Curve curve(test_case.spec);
        const ArcLengthTable table(curve, {});
        const std::vector<long double> starts = test::reference_segment_starts(curve);
        const long double length = starts.back();
        ASSERT_GT(length, 0.0L);
        EXPECT_LE(std::fabs(table.total_length() - length) / length, 1e-15L);

        std::mt19937_64 rng(41);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<double> s;
        for (int i = 0; i < 1500; ++i)
            s.push_back(unit(rng) * table.total_length());
        for (int i = 0; i <= 500; ++i)
            s.push_back(table.total_length() * i / 500.0);
        std::sort(s.begin(), s.end());
        double worst = 0.0;
        CurveParam previous{0, 0.0};
        for (double v : s) {
            const CurveParam p = table.param_at_distance(v);
            ASSERT_TRUE(std::isfinite(p.u)) << "s = " << v;
            ASSERT_TRUE(p.u >= 0.0 && p.u <= 1.0) << "s = " << v;
            ASSERT_TRUE(previous.segment < p.segment ||
                        (previous.segment == p.segment && previous.u <= p.u))
                << "not monotone at s = " << v;
            previous = p;
            const long double reached = test::reference_distance(curve, starts, p);
            worst = std::max(worst, static_cast<double>(std::fabs(reached - v) / length));
        }
        EXPECT_LE(worst, degenerate_tolerance);
        EXPECT_EQ(curve.position(table.param_at_distance(table.total_length())),
                  curve.last_point());
        EXPECT_EQ(curve.position(table.param_at_distance(0.0)), curve.first_point());
    }
}

// Where the speed vanishes at a knot (zero-length handles, cusps, repeated points), a distance
// of 1e-12 L pins u only to about 1e-9 of the interval: the lookup must still be monotone there
// (to the rounding of u),
// over geometric sweeps of s from 1e-300 L up, toward every segment start and end, and over runs
// of consecutive doubles (docs/reliability.md recorded decreases of up to 2.4e-10 in u here).
TEST(ArcLengthDegenerate, MonotoneWhereTheSpeedVanishes) {
    std::vector<Case> cases = degenerate_cases();
    cases.push_back({"zero first handle (reliability finding 4)",
                     make(CurveKind::bezier, {{1, 1}, {1, 1}, {5, 5}, {3, 3}})});
    for (const Case& test_case : cases) {
        SCOPED_TRACE(test_case.name);
        const Curve curve(test_case.spec);
        const ArcLengthTable table(curve, {});
        const double length = table.total_length();
        std::vector<double> s;
        for (int i = 0; i < table.segment_count(); ++i) {
            const double start = table.segment_start(i);
            const double end = i + 1 < table.segment_count() ? table.segment_start(i + 1) : length;
            for (double f = 1e-300; f < 1e-3; f *= 1.37) {
                s.push_back(start + f * length);
                s.push_back(end - f * length);
            }
            double v = start + 1e-13 * length;
            for (int k = 0; k < 300; ++k, v = std::nextafter(v, length))
                s.push_back(v);
        }
        std::sort(s.begin(), s.end());
        // The promise (arc_length.hpp): never back by more than 2 roundings of u, never into an
        // earlier segment.
        CurveParam previous{0, 0.0};
        int decreases = 0;
        for (double v : s) {
            const CurveParam p = table.param_at_distance(v);
            ASSERT_TRUE(std::isfinite(p.u)) << "s = " << v;
            const double allowed = 2.0 * (std::nextafter(previous.u, 2.0) - previous.u);
            if (!(previous.segment < p.segment ||
                  (previous.segment == p.segment && previous.u - allowed <= p.u))) {
                ++decreases;
                if (decreases <= 3)
                    ADD_FAILURE() << "not monotone at s = " << v << ": u " << previous.u << " -> "
                                  << p.u;
            }
            if (previous.segment < p.segment || previous.u < p.u) previous = p;
        }
        EXPECT_EQ(decreases, 0);
    }
}

// Speeds of 1e-100 at a knot (a handle 1e-100 long): the knot's first-guess data must stay finite
// (the fourth power of 1 / speed overflowed) and lookups there accurate.
TEST(ArcLengthDegenerate, TinySpeedAtAKnotStaysFinite) {
    for (double handle : {1e-100, 1e-200, 1e-300}) {
        SCOPED_TRACE(handle);
        detail::ArcLengthDerivative d;
        d.da = {1.0, -1.5};
        d.db = {-0.5, 1.0};
        d.dc = {handle, 0.5 * handle};
        const detail::ArcLengthKnot knot = detail::exact_knot_at(d, 0.0);
        EXPECT_TRUE(std::isfinite(knot.inv_speed));
        EXPECT_TRUE(std::isfinite(knot.bend));
        const Curve curve(make(CurveKind::bezier, {{0, 0}, {handle, 0}, {1, 1}, {2, 0}}));
        const ArcLengthTable table(curve, {});
        const std::vector<long double> starts = test::reference_segment_starts(curve);
        for (double f : {1e-12, 1e-6, 0.01, 0.5}) {
            const double v = f * table.total_length();
            const CurveParam p = table.param_at_distance(v);
            const long double reached = test::reference_distance(curve, starts, p);
            EXPECT_LE(std::fabs(reached - v) / starts.back(), degenerate_tolerance) << f;
        }
    }
}

TEST(ArcLengthDegenerate, ZeroLengthSegmentsAreSkipped) {
    // Segments 0, 2 and 3 have zero length: distances land on the others, and the distance at a
    // segment start is reached on the non-empty segment after it.
    const glm::dvec2 a{50.0, 80.0}, b{130.0, 20.0}, c{130.0, 120.0};
    const Curve curve(make(CurveKind::linear, {a, a, b, b, b, c}));
    const ArcLengthTable table(curve, {});
    EXPECT_EQ(table.total_length(), 200.0);
    EXPECT_EQ(table.segment_start(1), 0.0);
    EXPECT_EQ(table.segment_start(2), 100.0);
    EXPECT_EQ(table.segment_start(4), 100.0);
    const CurveParam start = table.param_at_distance(1e-9);
    EXPECT_EQ(start.segment, 1);
    const CurveParam joint = table.param_at_distance(100.0);
    EXPECT_EQ(joint.segment, 4);
    EXPECT_EQ(joint.u, 0.0);
    EXPECT_EQ(curve.position(joint), b);
    const CurveParam mid = table.param_at_distance(150.0);
    EXPECT_EQ(mid.segment, 4);
    EXPECT_EQ(mid.u, 0.5);
}

TEST(ArcLengthDegenerate, ZeroLengthCurveMapsEverythingToTheStart) {
    const glm::dvec2 p{70.0, -20.0};
    for (CurveKind kind : {CurveKind::linear, CurveKind::catmull_rom, CurveKind::bezier}) {
        const Curve curve(make(kind, {p, p, p, p}));
        for (ArcLengthMethod method : {ArcLengthMethod::exact, ArcLengthMethod::table}) {
            const ArcLengthTable table(curve, {method, 0.05});
            EXPECT_EQ(table.total_length(), 0.0);
            for (double s : {-1.0, 0.0, 1.0, 1e300}) {
                const CurveParam q = table.param_at_distance(s);
                EXPECT_EQ(q.segment, 0);
                EXPECT_EQ(q.u, 0.0);
                EXPECT_EQ(curve.position(q), p);
            }
        }
    }
}

TEST(ArcLengthDegenerate, CuspHasTheAnalyticLength) {
    // Control points (100,100), (300,300), (100,300), (300,100): x(u) = 100 + 600 u - 1200 u^2 +
    // 800 u^3, y(u) = 100 + 600 u - 600 u^2, so with w = 1 - 2u
    //   P'(u) = 600 (w^2, w),  |P'| = 600 |w| sqrt(w^2 + 1)   (a cusp at u = 1/2),
    //   L(u) = 100 (2^1.5 - (w^2 + 1)^1.5) for u <= 1/2, mirrored after it; L = 200 (2 sqrt 2 - 1).
    const Curve curve(
        make(CurveKind::bezier, {{100.0, 100.0}, {300.0, 300.0}, {100.0, 300.0}, {300.0, 100.0}}));
    const ArcLengthTable table(curve, {});
    const long double length = 200.0L * (2.0L * std::sqrt(2.0L) - 1.0L);
    EXPECT_LE(std::fabs(table.total_length() - length) / length, 1e-15L);
    const auto distance = [&](long double u) {
        const long double w = 1.0L - 2.0L * u;
        const long double part = 100.0L * (std::pow(w * w + 1.0L, 1.5L) - 1.0L);
        return u <= 0.5L ? 0.5L * length - part : 0.5L * length + part;
    };
    double worst = 0.0;
    for (int i = 0; i <= 2000; ++i) {
        const double s = table.total_length() * i / 2000.0;
        const CurveParam p = table.param_at_distance(s);
        worst = std::max(worst, static_cast<double>(std::fabs(distance(p.u) - s) / length));
    }
    EXPECT_LE(worst, degenerate_tolerance);
    const CurveParam half = table.param_at_distance(0.5 * table.total_length());
    EXPECT_NEAR(curve.position(half).x, 200.0, 1e-9);
    EXPECT_NEAR(curve.position(half).y, 250.0, 1e-9);
}

} // namespace
} // namespace mp
