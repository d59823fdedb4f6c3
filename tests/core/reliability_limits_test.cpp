// Bounded cost and finite numbers at the edges of the documented limits (issue 12): the arc-length
// table's size is capped for every valid scene, a duration too short to give finite speeds is
// refused, tiny curves measure the same speed as large ones, and a subnormal k1 keeps the
// sine-constant acceleration a number.
#include "core/motion.hpp"
#include "core/motion_plot.hpp"
#include "core/scene.hpp"
#include "core/timing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace {

mp::Scene many_points(std::size_t n, mp::ArcLengthMethod method, double resolution) {
    mp::Scene s;
    s.curve.kind = mp::CurveKind::linear;
    for (std::size_t i = 0; i < n; ++i)
        s.curve.points.emplace_back(static_cast<double>(i), static_cast<double>(i % 7));
    s.motion.arc_length.method = method;
    s.motion.arc_length.resolution = resolution;
    return s;
}

TEST(ArcLengthTableSize, LargestPointCountAtFinestResolutionIsRefusedBeforeAllocating) {
    // (100 000 - 1) segments x 10 001 samples = 1e9 doubles (8 GB) without the cap.
    const mp::Status s = mp::validate(
        many_points(mp::max_control_points, mp::ArcLengthMethod::table, mp::min_resolution));
    ASSERT_FALSE(s);
    EXPECT_EQ(s.error().field, "/motion/arc_length/resolution");
    EXPECT_NE(s.error().message.find("limit"), std::string::npos) << s.error().message;
}

TEST(ArcLengthTableSize, TableJustUnderTheCapIsAccepted) {
    // 1 / 0.05 = 20 intervals, 21 samples a segment: 99 999 x 21 = 2.1 M samples <= 4.19 M.
    EXPECT_TRUE(
        mp::validate(many_points(mp::max_control_points, mp::ArcLengthMethod::table, 0.05)));
    // 419 segments at 1e-4 (10 001 samples each) = 4 190 419 <= 4 194 304; 420 is over.
    EXPECT_TRUE(mp::validate(many_points(420, mp::ArcLengthMethod::table, mp::min_resolution)));
    EXPECT_FALSE(mp::validate(many_points(421, mp::ArcLengthMethod::table, mp::min_resolution)));
}

TEST(ArcLengthTableSize, ExactMethodHasNoTableAndIsNotCapped) {
    EXPECT_TRUE(mp::validate(
        many_points(mp::max_control_points, mp::ArcLengthMethod::exact, mp::min_resolution)));
}

TEST(MinimumDuration, SubnormalDurationIsRefusedWithTheLimit) {
    mp::Scene s = many_points(3, mp::ArcLengthMethod::exact, 0.05);
    s.motion.set_duration(5e-324);
    const mp::Status st = mp::validate(s);
    ASSERT_FALSE(st);
    EXPECT_EQ(st.error().field, "/motion/duration");
    EXPECT_NE(st.error().message.find("at least 0.000001"), std::string::npos)
        << st.error().message;
    s.motion.set_duration(mp::min_duration);
    EXPECT_TRUE(mp::validate(s));
    // At the minimum every speed of the largest curve is still finite.
    const mp::Motion m(s);
    EXPECT_TRUE(std::isfinite(m.length() / m.duration()));
}

// A correct three-point polyline at any scale: its measured speed is the profile's (pi/2 at
// t = 0.5 for sine), not 0 because the squares of a 1e-200 step underflow.
TEST(MeasuredVelocity, SameAtEveryScaleOfTheCurve) {
    auto series_at = [](double scale) {
        mp::Scene s;
        s.curve.kind = mp::CurveKind::linear;
        s.curve.points = {{0.0, 0.0}, {3.0 * scale, 4.0 * scale}, {6.0 * scale, 0.0}};
        s.motion.spans.front().kind = mp::ProfileKind::sine;
        return mp::measured_velocity_series(mp::Motion(s), 100);
    };
    const auto unit = series_at(1.0);
    for (double scale : {1e-160, 1e-200, 1e-300}) {
        const auto tiny = series_at(scale);
        ASSERT_EQ(tiny.size(), unit.size());
        for (std::size_t i = 0; i < unit.size(); ++i)
            ASSERT_NEAR(tiny[i].y, unit[i].y, 1e-9 * std::max(1.0, unit[i].y))
                << "scale " << scale << " at t = " << unit[i].x;
    }
    // The middle sample (t = 0.5 is between samples 49 and 50: t = 0.495 .. 0.505) is near pi/2.
    EXPECT_NEAR(unit[49].y, std::numbers::pi / 2, 1e-3);
}

TEST(SineConstantAcceleration, FiniteForSubnormalK1) {
    const double tiny = 4 * std::numeric_limits<double>::denorm_min();
    for (double k1 : {tiny, std::numeric_limits<double>::denorm_min(), 1e-310}) {
        const mp::SineConstantProfile p{k1, 0.5};
        for (double t : {0.0, k1 / 2, k1 * 0.75}) {
            if (!(t < k1)) continue; // halving the smallest subnormal rounds: section B
            const mp::TimingSample s = mp::evaluate(p, t);
            EXPECT_TRUE(std::isfinite(s.a) && s.a > 0.0)
                << "k1 " << k1 << " t " << t << " a " << s.a;
            EXPECT_TRUE(std::isfinite(s.v) && s.v >= 0.0) << "k1 " << k1 << " v " << s.v;
            EXPECT_TRUE(s.s >= 0.0 && s.s <= 1.0);
        }
    }
}

TEST(SineConstantAcceleration, KeepsTheClosedFormWhereItIsRepresentable) {
    // eq. 5 differentiated and divided by eq. 11's d: a(0) = (pi/2) / k1 / d.
    const double k1 = 0.25, k2 = 0.75;
    const double d = 2.0 / std::numbers::pi * k1 + (k2 - k1) + 2.0 / std::numbers::pi * (1.0 - k2);
    const mp::TimingSample s = mp::evaluate(mp::SineConstantProfile{k1, k2}, 0.0);
    EXPECT_NEAR(s.a, std::numbers::pi / 2 / k1 / d, 1e-12);
    const mp::TimingSample e = mp::evaluate(mp::SineConstantProfile{k1, k2}, 1.0);
    EXPECT_NEAR(e.a, -std::numbers::pi / 2 / (1.0 - k2) / d, 1e-12);
    // A k1 of 1e-300 gives a(0) = 1.57e300 / d, representable: the exact value, not the cap.
    const mp::TimingSample small = mp::evaluate(mp::SineConstantProfile{1e-300, 0.5}, 0.0);
    const double d_small = 2.0 / std::numbers::pi * 1e-300 + 0.5 + 2.0 / std::numbers::pi * 0.5;
    EXPECT_NEAR(small.a / (std::numbers::pi / 2 / 1e-300 / d_small), 1.0, 1e-12);
}

} // namespace
