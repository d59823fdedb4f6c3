// Linear kind (the paper's fig. 1a) and the Curve plumbing shared by every kind: global parameter,
// clamping, degenerate specs.
#include "core/curve.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace mp {
namespace {

CurveSpec polyline() {
    CurveSpec spec;
    spec.kind = CurveKind::linear;
    spec.points = {{120.0, 40.0}, {180.0, 120.0}, {300.0, 90.0}, {310.0, 250.0}};
    return spec;
}

TEST(CurvePolyline, HandComputedPoints) {
    const Curve curve(polyline());
    ASSERT_EQ(curve.segment_count(), 3);
    // U = 0.5: halfway along (120,40)-(180,120).
    EXPECT_EQ(curve.position(0.5), glm::dvec2(150.0, 80.0));
    // U = 1.25: (180,120) + 0.25 (120, -30).
    EXPECT_EQ(curve.position(1.25), glm::dvec2(210.0, 112.5));
    // U = 2.75: (300,90) + 0.75 (10, 160).
    EXPECT_EQ(curve.position(2.75), glm::dvec2(307.5, 210.0));
    EXPECT_EQ(curve.derivative(1.25), glm::dvec2(120.0, -30.0));
    EXPECT_EQ(curve.second_derivative(1.25), glm::dvec2(0.0));
}

TEST(CurvePolyline, PassesThroughEveryPointBitwise) {
    const CurveSpec spec = polyline();
    const Curve curve(spec);
    for (int i = 0; i < 4; ++i) {
        EXPECT_EQ(curve.position(static_cast<double>(i)), spec.points[static_cast<std::size_t>(i)])
            << "point " << i;
    }
    EXPECT_EQ(curve.first_point(), spec.points.front());
    EXPECT_EQ(curve.last_point(), spec.points.back());
}

TEST(CurvePolyline, GlobalParameterSplitsIntoSegmentAndLocalU) {
    const Curve curve(polyline());
    const CurveParam p = curve.param_from_global(1.25);
    EXPECT_EQ(p.segment, 1);
    EXPECT_EQ(p.u, 0.25);
    EXPECT_EQ(p.global(), 1.25);
    // An integer U starts the next segment, except at the end.
    EXPECT_EQ(curve.param_from_global(2.0).segment, 2);
    EXPECT_EQ(curve.param_from_global(2.0).u, 0.0);
    const CurveParam end = curve.param_from_global(3.0);
    EXPECT_EQ(end.segment, 2);
    EXPECT_EQ(end.u, 1.0);
}

TEST(CurvePolyline, ParameterOutsideTheDomainIsClamped) {
    const CurveSpec spec = polyline();
    const Curve curve(spec);
    EXPECT_EQ(curve.position(-0.5), spec.points.front());
    EXPECT_EQ(curve.position(7.0), spec.points.back());
    EXPECT_EQ(curve.position(std::numeric_limits<double>::infinity()), spec.points.back());
    EXPECT_EQ(curve.position(std::numeric_limits<double>::quiet_NaN()), spec.points.front());
    EXPECT_EQ(curve.param_from_global(-1.0).u, 0.0);
}

TEST(CurvePolyline, DegenerateSpecs) {
    CurveSpec empty;
    empty.kind = CurveKind::linear;
    const Curve none(empty);
    EXPECT_EQ(none.segment_count(), 0);
    EXPECT_EQ(none.position(0.5), glm::dvec2(0.0));
    EXPECT_TRUE(none.joint_continuity().empty());

    CurveSpec one = empty;
    one.points = {{42.0, -7.5}};
    const Curve single(one);
    EXPECT_EQ(single.segment_count(), 0);
    EXPECT_EQ(single.position(0.0), glm::dvec2(42.0, -7.5));
    EXPECT_EQ(single.position(1.0), glm::dvec2(42.0, -7.5));
    EXPECT_EQ(single.last_point(), glm::dvec2(42.0, -7.5));

    // Coincident points: a zero-length segment, still finite.
    CurveSpec twice = empty;
    twice.points = {{5.0, 6.0}, {5.0, 6.0}, {9.0, 6.0}};
    const Curve repeated(twice);
    EXPECT_EQ(repeated.position(0.5), glm::dvec2(5.0, 6.0));
    EXPECT_EQ(repeated.position(1.5), glm::dvec2(7.0, 6.0));
}

TEST(CurvePolyline, SegmentCountAndTouchedSegments) {
    const CurveSpec spec = polyline();
    EXPECT_EQ(segment_count(spec), 3);
    EXPECT_EQ(pending_point_count(spec), 0);
    const SegmentRange first = segments_touched_by_point(spec, 0);
    EXPECT_EQ(first.first, 0);
    EXPECT_EQ(first.last, 0);
    const SegmentRange middle = segments_touched_by_point(spec, 2);
    EXPECT_EQ(middle.first, 1);
    EXPECT_EQ(middle.last, 2);
    const SegmentRange last = segments_touched_by_point(spec, 3);
    EXPECT_EQ(last.first, 2);
    EXPECT_EQ(last.last, 2);
    EXPECT_TRUE(segments_touched_by_point(spec, 4).empty());
    EXPECT_TRUE(segments_touched_by_point(spec, -1).empty());
}

TEST(CurvePolyline, KindNamesRoundTrip) {
    for (CurveKind kind :
         {CurveKind::linear, CurveKind::catmull_rom, CurveKind::bezier, CurveKind::hermite}) {
        EXPECT_EQ(curve_kind_from_string(to_string(kind)), kind);
    }
    EXPECT_EQ(to_string(CurveKind::catmull_rom), "catmull-rom");
    EXPECT_FALSE(curve_kind_from_string("catmull_rom").has_value());
    EXPECT_FALSE(curve_kind_from_string("").has_value());
}

} // namespace
} // namespace mp
