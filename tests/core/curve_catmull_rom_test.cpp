// Catmull-Rom kind: interpolation for every alpha, the uniform closed form, the non-uniform
// (Barry-Goldman) construction, phantom end points, coincident points, and the segments a moved
// point touches.
#include "core/curve.hpp"

#include "curve_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mp {
namespace {

CurveSpec five_points(double alpha) {
    CurveSpec spec;
    spec.kind = CurveKind::catmull_rom;
    spec.alpha = alpha;
    spec.points = {{110.0, 40.0}, {160.0, 130.0}, {300.0, 150.0}, {320.0, 60.0}, {450.0, 95.0}};
    return spec;
}

// The Barry-Goldman pyramid for knots t0 < t1 < t2 < t3 evaluated at t in [t1, t2]: an
// independent construction of the non-uniform Catmull-Rom segment from P1 to P2.
glm::dvec2 barry_goldman(glm::dvec2 p0, glm::dvec2 p1, glm::dvec2 p2, glm::dvec2 p3, double alpha,
                         double u) {
    const double t0 = 0.0;
    const double t1 = t0 + std::pow(std::hypot(p1.x - p0.x, p1.y - p0.y), alpha);
    const double t2 = t1 + std::pow(std::hypot(p2.x - p1.x, p2.y - p1.y), alpha);
    const double t3 = t2 + std::pow(std::hypot(p3.x - p2.x, p3.y - p2.y), alpha);
    const double t = t1 + u * (t2 - t1);
    const glm::dvec2 a1 = ((t1 - t) * p0 + (t - t0) * p1) / (t1 - t0);
    const glm::dvec2 a2 = ((t2 - t) * p1 + (t - t1) * p2) / (t2 - t1);
    const glm::dvec2 a3 = ((t3 - t) * p2 + (t - t2) * p3) / (t3 - t2);
    const glm::dvec2 b1 = ((t2 - t) * a1 + (t - t0) * a2) / (t2 - t0);
    const glm::dvec2 b2 = ((t3 - t) * a2 + (t - t1) * a3) / (t3 - t1);
    return ((t2 - t) * b1 + (t - t1) * b2) / (t2 - t1);
}

TEST(CurveCatmullRom, InterpolatesEveryPointForEachAlpha) {
    for (double alpha : {0.0, 0.5, 1.0}) {
        const CurveSpec spec = five_points(alpha);
        const Curve curve(spec);
        ASSERT_EQ(curve.segment_count(), 4);
        for (int i = 0; i < 5; ++i) {
            EXPECT_EQ(curve.position(static_cast<double>(i)),
                      spec.points[static_cast<std::size_t>(i)])
                << "alpha " << alpha << " point " << i;
        }
        // Both sides of every joint meet (the cubic itself, not just the stored end point).
        for (int i = 0; i + 1 < 4; ++i) {
            const CubicSegment& s = curve.segment(i);
            const glm::dvec2 end = ((s.a + s.b) + s.c) + s.d;
            EXPECT_NEAR(end.x, spec.points[static_cast<std::size_t>(i) + 1].x, 1e-9);
            EXPECT_NEAR(end.y, spec.points[static_cast<std::size_t>(i) + 1].y, 1e-9);
        }
    }
}

TEST(CurveCatmullRom, UniformMidpointIsTheClassicFormula) {
    // Uniform Catmull-Rom at u = 1/2: (-P0 + 9 P1 + 9 P2 - P3) / 16. For segment 1:
    // (-(110,40) + 9 (160,130) + 9 (300,150) - (320,60)) / 16 = (3710, 2420) / 16.
    const Curve curve(five_points(0.0));
    const glm::dvec2 mid = curve.position(1.5);
    EXPECT_NEAR(mid.x, 3710.0 / 16.0, 1e-12);
    EXPECT_NEAR(mid.y, 2420.0 / 16.0, 1e-12);
    // Tangent at a point is (P_{i+1} - P_{i-1}) / 2: at P2, ((320,60) - (160,130)) / 2.
    EXPECT_NEAR(curve.derivative(2.0).x, 80.0, 1e-12);
    EXPECT_NEAR(curve.derivative(2.0).y, -35.0, 1e-12);
}

TEST(CurveCatmullRom, NonUniformSegmentsMatchTheBarryGoldmanPyramid) {
    for (double alpha : {0.25, 0.5, 1.0}) {
        const CurveSpec spec = five_points(alpha);
        const Curve curve(spec);
        const auto& p = spec.points;
        for (int i = 1; i <= 2; ++i) { // interior segments: no phantom points involved
            const auto k = static_cast<std::size_t>(i);
            for (int j = 0; j <= 20; ++j) {
                const double u = j / 20.0;
                const glm::dvec2 expected =
                    barry_goldman(p[k - 1], p[k], p[k + 1], p[k + 2], alpha, u);
                const glm::dvec2 actual = curve.position(CurveParam{i, u});
                EXPECT_NEAR(actual.x, expected.x, 1e-10) << "alpha " << alpha << " seg " << i;
                EXPECT_NEAR(actual.y, expected.y, 1e-10) << "alpha " << alpha << " seg " << i;
            }
        }
    }
}

TEST(CurveCatmullRom, EndSegmentsUseThePhantomPoints) {
    for (double alpha : {0.0, 0.5, 1.0}) {
        const CurveSpec spec = five_points(alpha);
        const Curve curve(spec);
        const auto& p = spec.points;
        const glm::dvec2 before = 2.0 * p[0] - p[1]; // P(-1)
        const glm::dvec2 after = 2.0 * p[4] - p[3];  // P(n+1)
        for (int j = 0; j <= 20; ++j) {
            const double u = j / 20.0;
            const glm::dvec2 first = barry_goldman(before, p[0], p[1], p[2], alpha, u);
            const glm::dvec2 last = barry_goldman(p[2], p[3], p[4], after, alpha, u);
            EXPECT_NEAR(curve.position(CurveParam{0, u}).x, first.x, 1e-10);
            EXPECT_NEAR(curve.position(CurveParam{0, u}).y, first.y, 1e-10);
            EXPECT_NEAR(curve.position(CurveParam{3, u}).x, last.x, 1e-10);
            EXPECT_NEAR(curve.position(CurveParam{3, u}).y, last.y, 1e-10);
        }
    }
}

TEST(CurveCatmullRom, TwoPointsGiveTheStraightSegmentAtConstantSpeed) {
    for (double alpha : {0.0, 0.5, 1.0}) {
        CurveSpec spec;
        spec.kind = CurveKind::catmull_rom;
        spec.alpha = alpha;
        spec.points = {{30.0, 70.0}, {130.0, 20.0}};
        const Curve curve(spec);
        ASSERT_EQ(curve.segment_count(), 1);
        for (int j = 0; j <= 8; ++j) {
            const double u = j / 8.0;
            EXPECT_NEAR(curve.position(u).x, 30.0 + 100.0 * u, 1e-12);
            EXPECT_NEAR(curve.position(u).y, 70.0 - 50.0 * u, 1e-12);
            EXPECT_NEAR(curve.derivative(u).x, 100.0, 1e-12);
        }
    }
}

TEST(CurveCatmullRom, CoincidentPointsStayFinite) {
    for (double alpha : {0.0, 0.5, 1.0}) {
        CurveSpec spec;
        spec.kind = CurveKind::catmull_rom;
        spec.alpha = alpha;
        spec.points = {{10.0, 10.0}, {10.0, 10.0}, {60.0, 35.0},
                       {60.0, 35.0}, {60.0, 35.0}, {90.0, 5.0}};
        const Curve curve(spec);
        for (int j = 0; j <= 500; ++j) {
            const double U = 5.0 * j / 500.0;
            const glm::dvec2 p = curve.position(U);
            const glm::dvec2 d = curve.derivative(U);
            const glm::dvec2 dd = curve.second_derivative(U);
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y))
                << "alpha " << alpha << " U " << U;
            ASSERT_TRUE(std::isfinite(d.x) && std::isfinite(d.y))
                << "alpha " << alpha << " U " << U;
            ASSERT_TRUE(std::isfinite(dd.x) && std::isfinite(dd.y)) << "alpha " << alpha;
        }
        for (int i = 0; i < 6; ++i) {
            EXPECT_EQ(curve.position(static_cast<double>(i)),
                      spec.points[static_cast<std::size_t>(i)]);
        }
        if (alpha > 0.0) {
            // A zero knot interval: the segment between coincident points stays on the point.
            for (int seg : {0, 2, 3}) {
                EXPECT_EQ(curve.position(CurveParam{seg, 0.5}),
                          spec.points[static_cast<std::size_t>(seg)])
                    << "alpha " << alpha << " segment " << seg;
            }
        }
    }
}

TEST(CurveCatmullRom, TinyChordsDoNotUnderflowToZeroIntervals) {
    // A chord of 2.2e-170: its square underflows to 0, so |d| must not be sqrt(dx^2 + dy^2).
    CurveSpec spec;
    spec.kind = CurveKind::catmull_rom;
    spec.alpha = 1.0;
    spec.points = {{3e-170, 1e-170}, {5e-170, 2e-170}, {1.0, 0.5}, {1.5, 2.0}};
    const Curve curve(spec);
    for (int j = 0; j <= 60; ++j) {
        const double U = 3.0 * j / 60.0;
        const glm::dvec2 p = curve.position(U);
        const glm::dvec2 d = curve.derivative(U);
        ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y)) << "U " << U;
        ASSERT_TRUE(std::isfinite(d.x) && std::isfinite(d.y)) << "U " << U;
    }
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(curve.position(static_cast<double>(i)), spec.points[static_cast<std::size_t>(i)]);
    }
    // Segment 1 still matches the pyramid, whose first knot interval is the tiny chord: with an
    // underflowed (zero) interval its start tangent would vanish instead.
    const auto& p = spec.points;
    for (int j = 0; j <= 10; ++j) {
        const double u = j / 10.0;
        const glm::dvec2 expected = barry_goldman(p[0], p[1], p[2], p[3], 1.0, u);
        EXPECT_NEAR(curve.position(CurveParam{1, u}).x, expected.x, 1e-12);
        EXPECT_NEAR(curve.position(CurveParam{1, u}).y, expected.y, 1e-12);
    }
}

// Moving any point and rebuilding only segments_touched_by_point gives bitwise the curve of a
// full rebuild (so nothing outside the range depends on the point), and every segment inside the
// range really changes (so the range is not wider than it must be).
TEST(CurveCatmullRom, MovingAPointRebuildsExactlyTheTouchedSegments) {
    for (double alpha : {0.0, 0.5, 1.0}) {
        CurveSpec spec = test::random_walk(CurveKind::catmull_rom, 9, 21, alpha);
        const int points = static_cast<int>(spec.points.size());
        for (int k = 0; k < points; ++k) {
            CurveSpec moved = spec;
            moved.points[static_cast<std::size_t>(k)] += glm::dvec2(7.25, -3.5);
            Curve incremental(spec);
            const SegmentRange range = segments_touched_by_point(moved, k);
            incremental.update_segments(moved, range);
            const Curve full(moved);
            const Curve before(spec);
            for (int i = 0; i < full.segment_count(); ++i) {
                const CubicSegment& a = incremental.segment(i);
                const CubicSegment& b = full.segment(i);
                EXPECT_TRUE(a.a == b.a && a.b == b.b && a.c == b.c && a.d == b.d &&
                            a.start == b.start && a.end == b.end)
                    << "alpha " << alpha << " point " << k << " segment " << i;
                const bool inside = i >= range.first && i <= range.last;
                const bool changed = before.segment(i).a != b.a || before.segment(i).b != b.b ||
                                     before.segment(i).c != b.c || before.segment(i).d != b.d;
                EXPECT_EQ(changed, inside)
                    << "alpha " << alpha << " point " << k << " segment " << i;
            }
        }
    }
}

TEST(CurveCatmullRom, TouchedRangeIsTwoSegmentsEitherSide) {
    const CurveSpec spec = five_points(0.5);
    const SegmentRange mid = segments_touched_by_point(spec, 2);
    EXPECT_EQ(mid.first, 0);
    EXPECT_EQ(mid.last, 3);
    const SegmentRange first = segments_touched_by_point(spec, 0);
    EXPECT_EQ(first.first, 0);
    EXPECT_EQ(first.last, 1);
    const SegmentRange last = segments_touched_by_point(spec, 4);
    EXPECT_EQ(last.first, 2);
    EXPECT_EQ(last.last, 3);
}

} // namespace
} // namespace mp
