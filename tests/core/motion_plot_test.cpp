// Plot series: the profile curves at t = i / n, and the measured speed of the ball, which lies on
// v(t) with the exact arc length and shows the error of a coarse table.
#include "core/motion_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mp {
namespace {

Scene straight(ProfileKind profile) {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    scene.curve.points = {{30.0, 20.0}, {630.0, 420.0}};
    scene.motion.spans.front().kind = profile;
    return scene;
}

TEST(MotionPlot, ProfileSeriesSampleTheProfile) {
    TimingFunction sine;
    sine.kind = ProfileKind::sine;
    const auto v = profile_velocity_series(sine, 4);
    const auto s = profile_distance_series(sine, 4);
    ASSERT_EQ(v.size(), 5u);
    ASSERT_EQ(s.size(), 5u);
    for (int i = 0; i <= 4; ++i) {
        const double t = i / 4.0;
        EXPECT_EQ(v[i].x, t);
        EXPECT_EQ(s[i].x, t);
        EXPECT_NEAR(v[i].y, std::numbers::pi / 2 * std::sin(std::numbers::pi * t), 1e-15);
        EXPECT_NEAR(s[i].y, (1.0 - std::cos(std::numbers::pi * t)) / 2.0, 1e-15);
    }
    EXPECT_EQ(s.back().y, 1.0);
}

TEST(MotionPlot, MeasuredSpeedOnAStraightLineIsTheDistanceQuotient) {
    // A chord of a straight line is the arc: the measured speed is (s(t+dt) - s(t)) / dt exactly.
    const Motion motion(straight(ProfileKind::sine));
    const int n = 50;
    const auto measured = measured_velocity_series(motion, n);
    ASSERT_EQ(measured.size(), static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double t0 = static_cast<double>(i) / n, t1 = static_cast<double>(i + 1) / n;
        EXPECT_NEAR(measured[i].x, 0.5 * (t0 + t1), 1e-15);
        const double expected = (sine_ease(t1).s - sine_ease(t0).s) / (t1 - t0);
        EXPECT_NEAR(measured[i].y, expected, 1e-11) << i;
    }
    // The midpoint rule's error is dt^2 / 24 * |v''| <= (pi^3 / 2) / 24 / n^2.
    EXPECT_LT(max_velocity_deviation(motion, n), std::pow(std::numbers::pi, 3) / 48.0 / (n * n));
}

TEST(MotionPlot, LinearProfileMeasuresUnitSpeed) {
    const Motion motion(straight(ProfileKind::linear));
    for (const glm::dvec2& p : measured_velocity_series(motion, 20))
        EXPECT_NEAR(p.y, 1.0, 1e-12);
    EXPECT_LT(max_velocity_deviation(motion, 20), 1e-12);
}

TEST(MotionPlot, ACoarseTableShowsItsError) {
    Scene scene;
    scene.curve.kind = CurveKind::hermite;
    scene.curve.points = {{100.0, 150.0}, {300.0, 450.0}, {500.0, 150.0}};
    scene.curve.tangents = {{200.0, 700.0}, {600.0, 0.0}, {200.0, -700.0}};
    scene.motion.spans.front().kind = ProfileKind::linear;
    scene.motion.arc_length = {ArcLengthMethod::exact, 0.05};
    const double exact = max_velocity_deviation(Motion(scene), 200);
    scene.motion.arc_length = {ArcLengthMethod::table, 0.25};
    const double table = max_velocity_deviation(Motion(scene), 200);
    // Exact: only the chord's shortfall on the bends, O(dt^2); the table's speed jumps at knots.
    EXPECT_LT(exact, 1e-3);
    EXPECT_GT(table, 10.0 * exact);
}

// A 5-point zig-zag as in issue 10: chords between 240 samples cut its three corners and read
// max |on screen - v(t)| = 0.936 with the exact method. The ball's real travel is the arc length
// between the parameters the lookup chose: true at the corners.
Scene zig_zag(ArcLengthMethod method, double resolution) {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    // Uneven legs, so that no corner falls on a sample (there a chord would be exact).
    scene.curve.points = {
        {100.0, 100.0}, {180.0, 420.0}, {300.0, 120.0}, {430.0, 390.0}, {520.0, 140.0}};
    scene.motion.spans.front().kind = ProfileKind::sine;
    scene.motion.arc_length = {method, resolution};
    return scene;
}

// A Catmull-Rom through 61 points on a dense wave: 240 samples cross a wiggle in about one
// step, so a chord would cut every one of them.
Scene wiggly(ArcLengthMethod method, double resolution) {
    Scene scene;
    scene.curve.kind = CurveKind::catmull_rom;
    for (int i = 0; i <= 60; ++i)
        scene.curve.points.push_back({40.0 + 12.0 * i, 300.0 + (i % 2 == 0 ? -90.0 : 90.0)});
    scene.motion.spans.front().kind = ProfileKind::sine;
    scene.motion.arc_length = {method, resolution};
    return scene;
}

TEST(MotionPlot, TheExactMethodAgreesAtTheCornersOfAZigZag) {
    const Motion motion(zig_zag(ArcLengthMethod::exact, 0.05));
    EXPECT_LT(max_velocity_deviation(motion, 240), 1e-6);
    // Every sample, the ones over a corner included, is the profile's mean speed.
    const auto measured = measured_velocity_series(motion, 240);
    ASSERT_EQ(measured.size(), 240u);
    for (int i = 0; i < 240; ++i) {
        const double t0 = i / 240.0, t1 = (i + 1) / 240.0;
        const double mean = (sine_ease(t1).s - sine_ease(t0).s) / (t1 - t0);
        EXPECT_NEAR(measured[static_cast<std::size_t>(i)].y, mean, 1e-9) << i;
    }
}

TEST(MotionPlot, TheExactMethodAgreesOnADenseWigglyCurve) {
    const Motion motion(wiggly(ArcLengthMethod::exact, 0.05));
    EXPECT_LT(max_velocity_deviation(motion, 240), 1e-6);
    // The measured distance ends at the whole path.
    const PlotSeries series = PlotSeries::compute(motion, 240);
    EXPECT_NEAR(series.measured_distance.back().y, 1.0, 1e-14);
    EXPECT_EQ(series.max_deviation, max_velocity_deviation(motion, 240));
}

TEST(MotionPlot, ACoarseTableStillShowsItsErrorOnAWigglyCurve) {
    // The table's error in s is about 0.03 resolution^2 L; its speed error, the slope of that
    // over a wiggle, is far larger than the exact method's 1e-6.
    const double table = max_velocity_deviation(Motion(wiggly(ArcLengthMethod::table, 0.25)), 240);
    EXPECT_GT(table, 1e-2);
    const double fine = max_velocity_deviation(Motion(wiggly(ArcLengthMethod::table, 0.05)), 240);
    EXPECT_GT(fine, 1e-4);
    EXPECT_LT(fine, table) << "a finer table errs less";
}

TEST(MotionPlot, TheTablesMotionMeasuresWithTheExactLength) {
    // exact_distance_at does not trust the lookup: with the table method it is the exact
    // method's distance, bitwise, and so is the length the series is normalized by.
    const Motion table(wiggly(ArcLengthMethod::table, 0.25));
    const Motion exact(wiggly(ArcLengthMethod::exact, 0.05));
    EXPECT_EQ(table.exact_length(), exact.length());
    EXPECT_NE(table.length(), exact.length()) << "the table's chord length is short";
    for (const CurveParam p : {CurveParam{0, 0.0}, CurveParam{7, 0.3}, CurveParam{59, 1.0}})
        EXPECT_EQ(table.exact_distance_at(p), exact.arc_length().distance_at_param(p));
}

TEST(MotionPlot, AZeroLengthPathMeasuresZeroSpeed) {
    Scene scene = straight(ProfileKind::sine);
    scene.curve.points = {{5.0, 5.0}, {5.0, 5.0}};
    for (const glm::dvec2& p : measured_velocity_series(Motion(scene), 10))
        EXPECT_EQ(p.y, 0.0);
}

} // namespace
} // namespace mp
