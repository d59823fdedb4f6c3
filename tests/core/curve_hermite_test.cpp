// Hermite kind: segment i from P_i to P_{i+1} with tangents T_i, T_{i+1} as dP/du (M_H).
#include "core/curve.hpp"

#include <gtest/gtest.h>

namespace mp {
namespace {

CurveSpec three_points() {
    CurveSpec spec;
    spec.kind = CurveKind::hermite;
    spec.points = {{50.0, 80.0}, {210.0, 140.0}, {330.0, 60.0}};
    spec.tangents = {{160.0, 240.0}, {200.0, -40.0}, {-80.0, -120.0}};
    return spec;
}

TEST(CurveHermite, HandComputedMidpoint) {
    const Curve curve(three_points());
    ASSERT_EQ(curve.segment_count(), 2);
    // P(1/2) = (P0 + P1) / 2 + (T0 - T1) / 8.
    // Segment 0: (130, 110) + ((160,240) - (200,-40)) / 8 = (130 - 5, 110 + 35).
    EXPECT_EQ(curve.position(0.5), glm::dvec2(125.0, 145.0));
    // Segment 1: (270, 100) + ((200,-40) - (-80,-120)) / 8 = (270 + 35, 100 + 10).
    EXPECT_EQ(curve.position(1.5), glm::dvec2(305.0, 110.0));
    // P'(1/2) = 1.5 (P1 - P0) - (T0 + T1) / 4 = (240, 90) - (90, 50).
    EXPECT_EQ(curve.derivative(0.5), glm::dvec2(150.0, 40.0));
}

TEST(CurveHermite, TangentsAreDerivativesAtThePoints) {
    const CurveSpec spec = three_points();
    const Curve curve(spec);
    for (int i = 0; i < 2; ++i) {
        const auto k = static_cast<std::size_t>(i);
        EXPECT_EQ(curve.position(CurveParam{i, 0.0}), spec.points[k]);
        EXPECT_EQ(curve.position(CurveParam{i, 1.0}), spec.points[k + 1]);
        EXPECT_EQ(curve.derivative(CurveParam{i, 0.0}), spec.tangents[k]);
        const glm::dvec2 end = curve.derivative(CurveParam{i, 1.0});
        EXPECT_NEAR(end.x, spec.tangents[k + 1].x, 1e-12);
        EXPECT_NEAR(end.y, spec.tangents[k + 1].y, 1e-12);
    }
}

TEST(CurveHermite, EachSegmentIsTheMatrixFormOfItsData) {
    const CurveSpec spec = three_points();
    const Curve curve(spec);
    const CubicSegment expected =
        hermite_segment(spec.points[1], spec.points[2], spec.tangents[1], spec.tangents[2]);
    EXPECT_EQ(curve.segment(1).a, expected.a);
    EXPECT_EQ(curve.segment(1).b, expected.b);
    EXPECT_EQ(curve.segment(1).c, expected.c);
    EXPECT_EQ(curve.segment(1).d, expected.d);
}

TEST(CurveHermite, ZeroTangentsGiveAnEasedStraightSegment) {
    CurveSpec spec;
    spec.kind = CurveKind::hermite;
    spec.points = {{10.0, 30.0}, {90.0, 70.0}};
    spec.tangents = {{0.0, 0.0}, {0.0, 0.0}};
    const Curve curve(spec);
    // P(u) = P0 + (3u^2 - 2u^3) (P1 - P0): on the chord, ease in and out.
    for (int j = 0; j <= 10; ++j) {
        const double u = j / 10.0;
        const double h = 3 * u * u - 2 * u * u * u;
        EXPECT_NEAR(curve.position(u).x, 10.0 + 80.0 * h, 1e-12);
        EXPECT_NEAR(curve.position(u).y, 30.0 + 40.0 * h, 1e-12);
    }
    EXPECT_EQ(curve.derivative(0.0), glm::dvec2(0.0));
}

TEST(CurveHermite, TouchedSegmentsForPointsAndTangents) {
    const CurveSpec spec = three_points();
    const SegmentRange mid = segments_touched_by_point(spec, 1);
    EXPECT_EQ(mid.first, 0);
    EXPECT_EQ(mid.last, 1);
    // A tangent edit at point 1 is the same range; rebuilding it matches a full rebuild.
    CurveSpec edited = spec;
    edited.tangents[1] = {-30.0, 90.0};
    Curve curve(spec);
    curve.update_segments(edited, mid);
    const Curve full(edited);
    for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(curve.segment(i).a, full.segment(i).a);
        EXPECT_EQ(curve.segment(i).b, full.segment(i).b);
        EXPECT_EQ(curve.segment(i).c, full.segment(i).c);
    }
}

} // namespace
} // namespace mp
