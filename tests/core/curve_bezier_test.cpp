// Bezier kind: composite cubic of 3k + 1 points (M_B, section 1), pending points, touched ranges.
#include "core/curve.hpp"

#include "curve_fixtures.hpp"

#include <gtest/gtest.h>

namespace mp {
namespace {

CurveSpec two_segments() {
    CurveSpec spec;
    spec.kind = CurveKind::bezier;
    spec.points = {{100.0, 60.0}, {140.0, 180.0}, {260.0, 200.0}, {300.0, 100.0},
                   {330.0, 25.0}, {420.0, 40.0},  {460.0, 130.0}};
    return spec;
}

TEST(CurveBezier, HandComputedMidpoints) {
    const Curve curve(two_segments());
    ASSERT_EQ(curve.segment_count(), 2);
    // B(1/2) = (P0 + 3 P1 + 3 P2 + P3) / 8.
    // Segment 0: ((100,60) + 3 (140,180) + 3 (260,200) + (300,100)) / 8 = (1600, 1300) / 8.
    EXPECT_EQ(curve.position(0.5), glm::dvec2(200.0, 162.5));
    // Segment 1: ((300,100) + 3 (330,25) + 3 (420,40) + (460,130)) / 8 = (3010, 425) / 8.
    EXPECT_EQ(curve.position(1.5), glm::dvec2(376.25, 53.125));
    // B'(0) = 3 (P1 - P0), B'(1) = 3 (P3 - P2).
    EXPECT_EQ(curve.derivative(CurveParam{0, 0.0}), glm::dvec2(120.0, 360.0));
    EXPECT_EQ(curve.derivative(CurveParam{0, 1.0}), glm::dvec2(120.0, -300.0));
}

TEST(CurveBezier, InterpolatesOnlyTheJointPointsBitwise) {
    const CurveSpec spec = two_segments();
    const Curve curve(spec);
    EXPECT_EQ(curve.position(0.0), spec.points[0]);
    EXPECT_EQ(curve.position(1.0), spec.points[3]);
    EXPECT_EQ(curve.position(2.0), spec.points[6]);
    EXPECT_NE(curve.position(1.0 / 3.0), spec.points[1]);
}

TEST(CurveBezier, SegmentJUsesPoints3JTo3JPlus3) {
    const CurveSpec spec = two_segments();
    const Curve curve(spec);
    const auto& p = spec.points;
    for (int j = 0; j < 2; ++j) {
        const auto k = static_cast<std::size_t>(3 * j);
        const CubicSegment expected = bezier_segment(p[k], p[k + 1], p[k + 2], p[k + 3]);
        EXPECT_EQ(curve.segment(j).a, expected.a);
        EXPECT_EQ(curve.segment(j).b, expected.b);
        EXPECT_EQ(curve.segment(j).c, expected.c);
        EXPECT_EQ(curve.segment(j).d, expected.d);
    }
}

TEST(CurveBezier, PointsPastTheLastCompleteSegmentArePending) {
    CurveSpec spec = two_segments();
    EXPECT_EQ(pending_point_count(spec), 0);
    spec.points.push_back({500.0, 180.0});
    spec.points.push_back({540.0, 150.0});
    EXPECT_EQ(segment_count(spec), 2);
    EXPECT_EQ(pending_point_count(spec), 2);
    const Curve curve(spec);
    EXPECT_EQ(curve.segment_count(), 2);
    // The curve ends at point 6, not at the last (pending) point.
    EXPECT_EQ(curve.last_point(), spec.points[6]);
    EXPECT_EQ(curve.position(2.0), spec.points[6]);
    spec.points.push_back({580.0, 60.0});
    EXPECT_EQ(segment_count(spec), 3);
    EXPECT_EQ(pending_point_count(spec), 0);
}

TEST(CurveBezier, TooFewPointsGiveNoSegments) {
    CurveSpec spec;
    spec.kind = CurveKind::bezier;
    spec.points = {{10.0, 20.0}, {30.0, 40.0}, {50.0, 25.0}};
    EXPECT_EQ(segment_count(spec), 0);
    EXPECT_EQ(pending_point_count(spec), 3);
    const Curve curve(spec);
    EXPECT_EQ(curve.segment_count(), 0);
    EXPECT_EQ(curve.position(0.5), glm::dvec2(10.0, 20.0));
}

TEST(CurveBezier, TouchedSegments) {
    CurveSpec spec = two_segments();
    spec.points.push_back({500.0, 180.0}); // pending
    const SegmentRange joint = segments_touched_by_point(spec, 3);
    EXPECT_EQ(joint.first, 0);
    EXPECT_EQ(joint.last, 1);
    const SegmentRange handle = segments_touched_by_point(spec, 4);
    EXPECT_EQ(handle.first, 1);
    EXPECT_EQ(handle.last, 1);
    const SegmentRange start = segments_touched_by_point(spec, 0);
    EXPECT_EQ(start.first, 0);
    EXPECT_EQ(start.last, 0);
    const SegmentRange end = segments_touched_by_point(spec, 6);
    EXPECT_EQ(end.first, 1);
    EXPECT_EQ(end.last, 1);
    // Moving a pending point changes no segment.
    EXPECT_TRUE(segments_touched_by_point(spec, 7).empty());
}

} // namespace
} // namespace mp
