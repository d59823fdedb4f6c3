// Continuity at joints (section 1, fig. 3), measured from the derivatives on both sides.
#include "core/curve.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mp {
namespace {

using C = Continuity;

TEST(Continuity, BezierJointWithTheC2ConditionsIsC2) {
    // Second segment: Q0 = P3, Q1 = 2 P3 - P2 (C1), Q2 = P1 - 4 P2 + 4 P3 (C2:
    // P1 - 2 P2 + P3 = Q0 - 2 Q1 + Q2).
    const glm::dvec2 p0{100.0, 50.0}, p1{130.0, 140.0}, p2{220.0, 160.0}, p3{260.0, 90.0};
    CurveSpec spec;
    spec.kind = CurveKind::bezier;
    spec.points = {p0, p1, p2, p3, 2.0 * p3 - p2, p1 - 4.0 * p2 + 4.0 * p3, {420.0, 75.0}};
    const Curve curve(spec);
    EXPECT_EQ(curve.joint_continuity(), std::vector<C>{C::C2});
}

TEST(Continuity, BezierJointWithMirroredHandlesIsC1) {
    const glm::dvec2 p2{220.0, 160.0}, p3{260.0, 90.0};
    CurveSpec spec;
    spec.kind = CurveKind::bezier;
    spec.points = {{100.0, 50.0}, {130.0, 140.0}, p2,           p3,
                   2.0 * p3 - p2, {380.0, 10.0},  {420.0, 75.0}};
    EXPECT_EQ(Curve(spec).joint_continuity(), std::vector<C>{C::C1});
}

TEST(Continuity, BezierJointWithCollinearHandlesOfDifferentLengthIsG1) {
    const glm::dvec2 p2{220.0, 160.0}, p3{260.0, 90.0};
    CurveSpec spec;
    spec.kind = CurveKind::bezier;
    spec.points = {{100.0, 50.0},        {130.0, 140.0}, p2,           p3,
                   p3 + 2.5 * (p3 - p2), {380.0, 10.0},  {420.0, 75.0}};
    EXPECT_EQ(Curve(spec).joint_continuity(), std::vector<C>{C::G1});
}

TEST(Continuity, CornerIsC0AndACuspIsNotG1) {
    CurveSpec spec;
    spec.kind = CurveKind::linear;
    spec.points = {{10.0, 20.0}, {60.0, 45.0}, {80.0, 10.0}};
    EXPECT_EQ(Curve(spec).joint_continuity(), std::vector<C>{C::C0});
    // Reversing direction: tangents are anti-parallel, which is not the same direction.
    spec.points = {{10.0, 20.0}, {60.0, 45.0}, {30.0, 30.0}};
    EXPECT_EQ(Curve(spec).joint_continuity(), std::vector<C>{C::C0});
}

TEST(Continuity, EvenlySpacedStraightPolylineIsC2AndUnevenIsG1) {
    CurveSpec spec;
    spec.kind = CurveKind::linear;
    spec.points = {{10.0, 20.0}, {40.0, 60.0}, {70.0, 100.0}, {130.0, 180.0}};
    EXPECT_EQ(Curve(spec).joint_continuity(), (std::vector<C>{C::C2, C::G1}));
}

TEST(Continuity, HermiteIsC1AndUniformCatmullRomIsC1) {
    CurveSpec hermite;
    hermite.kind = CurveKind::hermite;
    hermite.points = {{50.0, 80.0}, {210.0, 140.0}, {330.0, 60.0}, {400.0, 150.0}};
    hermite.tangents = {{160.0, 240.0}, {200.0, -40.0}, {-80.0, -120.0}, {50.0, 50.0}};
    EXPECT_EQ(Curve(hermite).joint_continuity(), (std::vector<C>{C::C1, C::C1}));

    CurveSpec uniform;
    uniform.kind = CurveKind::catmull_rom;
    uniform.alpha = 0.0;
    uniform.points = hermite.points;
    EXPECT_EQ(Curve(uniform).joint_continuity(), (std::vector<C>{C::C1, C::C1}));
}

TEST(Continuity, CentripetalCatmullRomWithUnequalChordsIsG1) {
    // Non-uniform knots: dP/dt is continuous, but each segment maps its own knot interval onto
    // u in [0, 1], so dP/du jumps by the ratio of the intervals: the same direction, G1.
    CurveSpec spec;
    spec.kind = CurveKind::catmull_rom;
    spec.alpha = 0.5;
    spec.points = {{50.0, 80.0}, {210.0, 140.0}, {240.0, 60.0}, {400.0, 150.0}};
    EXPECT_EQ(Curve(spec).joint_continuity(), (std::vector<C>{C::G1, C::G1}));
}

TEST(Continuity, ToleranceDecidesNearMisses) {
    // Handles mirrored up to a relative 1e-7: C1 at tolerance 1e-6, G1 at the default 1e-9.
    const glm::dvec2 p2{220.0, 160.0}, p3{260.0, 90.0};
    CurveSpec spec;
    spec.kind = CurveKind::bezier;
    spec.points = {{100.0, 50.0}, {130.0, 140.0}, p2, p3, p3 + (1.0 + 1e-7) * (p3 - p2),
                   {380.0, 10.0}, {420.0, 75.0}};
    const Curve curve(spec);
    EXPECT_EQ(curve.joint_continuity(), std::vector<C>{C::G1});
    EXPECT_EQ(curve.joint_continuity(1e-6), std::vector<C>{C::C1});
}

TEST(Continuity, Names) {
    EXPECT_EQ(to_string(C::C0), "C0");
    EXPECT_EQ(to_string(C::G1), "G1");
    EXPECT_EQ(to_string(C::C1), "C1");
    EXPECT_EQ(to_string(C::C2), "C2");
}

} // namespace
} // namespace mp
