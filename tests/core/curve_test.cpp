// Properties every curve kind shares, over seeded random curves: end points, joints meet,
// derivatives agree with finite differences, and incremental updates equal a full rebuild.
#include "core/curve.hpp"

#include "curve_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mp {
namespace {

bool same_segment(const CubicSegment& x, const CubicSegment& y) {
    return x.a == y.a && x.b == y.b && x.c == y.c && x.d == y.d && x.start == y.start &&
           x.end == y.end;
}

TEST(CurveProperties, EndPointsAndJointsForEveryKind) {
    for (CurveKind kind : test::all_kinds) {
        const CurveSpec spec = test::random_walk(kind, 12, 5);
        const Curve curve(spec);
        ASSERT_EQ(curve.segment_count(), 12) << to_string(kind);
        EXPECT_EQ(curve.position(0.0), spec.points.front()) << to_string(kind);
        EXPECT_EQ(curve.position(12.0), spec.points.back()) << to_string(kind);
        EXPECT_EQ(curve.last_point(), spec.points.back()) << to_string(kind);
        for (int i = 0; i + 1 < 12; ++i) {
            EXPECT_EQ(curve.segment(i).end, curve.segment(i + 1).start) << to_string(kind);
        }
    }
}

TEST(CurveProperties, DerivativesMatchCentralDifferences) {
    for (CurveKind kind : test::all_kinds) {
        const Curve curve(test::random_walk(kind, 6, 9));
        const double h = 1e-5;
        for (int j = 1; j < 60; ++j) {
            const double U = 6.0 * j / 60.0 + 0.013; // inside segments, away from joints
            const CurveParam p = curve.param_from_global(U);
            const CubicSegment& s = curve.segment(p.segment);
            const glm::dvec2 d = (s.position(p.u + h) - s.position(p.u - h)) / (2 * h);
            const glm::dvec2 dd = (s.derivative(p.u + h) - s.derivative(p.u - h)) / (2 * h);
            EXPECT_NEAR(curve.derivative(p).x, d.x, 1e-5 * (1.0 + std::abs(d.x)))
                << to_string(kind);
            EXPECT_NEAR(curve.derivative(p).y, d.y, 1e-5 * (1.0 + std::abs(d.y)))
                << to_string(kind);
            EXPECT_NEAR(curve.second_derivative(p).x, dd.x, 1e-5 * (1.0 + std::abs(dd.x)));
            EXPECT_NEAR(curve.second_derivative(p).y, dd.y, 1e-5 * (1.0 + std::abs(dd.y)));
        }
    }
}

TEST(CurveProperties, UpdateOfTheTouchedRangeEqualsAFullRebuildForEveryPoint) {
    for (CurveKind kind : test::all_kinds) {
        const CurveSpec spec = test::random_walk(kind, 7, 13);
        for (int k = 0; k < static_cast<int>(spec.points.size()); ++k) {
            CurveSpec moved = spec;
            moved.points[static_cast<std::size_t>(k)] += glm::dvec2(-4.5, 6.25);
            Curve curve(spec);
            curve.update_segments(moved, segments_touched_by_point(moved, k));
            const Curve full(moved);
            for (int i = 0; i < full.segment_count(); ++i) {
                EXPECT_TRUE(same_segment(curve.segment(i), full.segment(i)))
                    << to_string(kind) << " point " << k << " segment " << i;
            }
            EXPECT_EQ(curve.first_point(), full.first_point());
            EXPECT_EQ(curve.last_point(), full.last_point());
        }
    }
}

TEST(CurveProperties, AlphaEditRebuildsEverySegment) {
    CurveSpec spec = test::random_walk(CurveKind::catmull_rom, 5, 2, 0.5);
    Curve curve(spec);
    spec.alpha = 1.0;
    curve.update_segments(spec, {0, 4});
    const Curve full(spec);
    for (int i = 0; i < 5; ++i)
        EXPECT_TRUE(same_segment(curve.segment(i), full.segment(i)));
}

} // namespace
} // namespace mp
