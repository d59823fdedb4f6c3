// a(t) of every profile and of the keyed timing against central differences of v(t) (issue 10:
// the acceleration graph plots the closed forms), and the windowed series the zoomed graphs draw
// (motion_plot.hpp profile_series).
#include "core/keyed_timing.hpp"
#include "core/motion_plot.hpp"
#include "core/timing.hpp"

#include "timing_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace mp {
namespace {

// a against (v(t + h) - v(t - h)) / 2h at t = 0.013 .. 0.987, away from the profile's corners.
void expect_acceleration_matches(const test::Evaluator& f, const std::vector<double>& corners,
                                 const std::string& what, double rel = 1e-5) {
    constexpr double h = 1e-6;
    int checked = 0;
    for (int i = 1; i < 76; ++i) {
        const double t = 0.013 * i;
        if (!test::away_from(corners, t, 1e-4)) continue;
        const double a = f(t).a;
        ASSERT_TRUE(std::isfinite(a)) << what << " at t = " << t;
        EXPECT_NEAR(test::central_dv(f, t, h), a, rel * (1.0 + std::fabs(a)))
            << what << " at t = " << t;
        ++checked;
    }
    EXPECT_GT(checked, 60) << what;
}

TEST(Acceleration, ClosedFormsAreTheDerivativeOfV) {
    expect_acceleration_matches([](double t) { return sine_ease(t); }, {}, "sine (eq. 3)");
    expect_acceleration_matches([](double t) { return min_jerk_ease(t); }, {}, "min-jerk");
    expect_acceleration_matches([](double t) { return linear_ease(t); }, {}, "linear");
    const SineConstantProfile sc{0.3, 0.6};
    expect_acceleration_matches([&](double t) { return evaluate(sc, t); }, {0.3, 0.6},
                                "sine-constant (eq. 5, 8, 10)");
    const TrapezoidProfile tp{0.25, 0.5, 2.0 / 1.25};
    expect_acceleration_matches([&](double t) { return evaluate(tp, t); }, {0.25, 0.5},
                                "trapezoid (eq. 13)");
    for (const CubicBezierProfile& b :
         {CubicBezierProfile{0.42, 0.0, 0.58, 1.0}, CubicBezierProfile{0.2, 0.9, 0.6, -0.3},
          CubicBezierProfile{0.9, 0.1, 0.1, 0.9}}) {
        expect_acceleration_matches([&](double t) { return evaluate(b, t); }, {},
                                    "cubic-bezier " + std::to_string(b.x1) + " " +
                                        std::to_string(b.y1));
    }
    for (Preset p : {Preset::ease, Preset::in_out_cubic, Preset::in_out_sine, Preset::out_expo,
                     Preset::out_back, Preset::in_quint})
        expect_acceleration_matches([&](double t) { return evaluate(p, t); }, {0.5},
                                    std::string(to_string(p)));
}

KeyedTiming mixed_timing() {
    TimingFunction sc;
    sc.kind = ProfileKind::sine_constant;
    TimingFunction trap;
    trap.kind = ProfileKind::trapezoid;
    TimingFunction bez;
    bez.kind = ProfileKind::cubic_bezier;
    return KeyedTiming({{0.0, 0.0, false}, {1.0, 0.4, false}, {1.5, 0.3, false}, {4.0, 1.0, false}},
                       {sc, trap, bez});
}

TEST(Acceleration, KeyedTimingScalesEachSpanByItsDistanceOverItsWidthSquared) {
    const KeyedTiming timing = mixed_timing();
    // Corners: the keys (0.25, 0.375) and the sections inside the spans.
    const std::vector<double> corners{
        0.25, 0.375, 0.05, 0.2, 0.25 + 0.125 * 0.2, 0.25 + 0.125 * 0.8};
    expect_acceleration_matches([&](double t) { return timing.evaluate(t); }, corners,
                                "keyed timing");
}

TEST(ProfileSeries, SamplesTheWindowAndStepsAtKeys) {
    const KeyedTiming timing = mixed_timing();
    const auto a = profile_series(timing, PlotQuantity::acceleration, 0.2, 0.3, 7);
    // 8 evenly spaced samples (none on the key) plus the key at 0.25 from both sides.
    ASSERT_EQ(a.size(), 10u);
    EXPECT_EQ(a.front().x, 0.2);
    EXPECT_EQ(a.back().x, 0.3);
    for (const glm::dvec2& p : a)
        EXPECT_EQ(p.y, timing.evaluate(p.x).a) << p.x;
    bool step = false;
    for (std::size_t i = 0; i + 1 < a.size(); ++i) {
        EXPECT_LE(a[i].x, a[i + 1].x);
        if (a[i + 1].x == 0.25) {
            EXPECT_EQ(a[i].x, std::nextafter(0.25, 0.0));
            step = true;
        }
    }
    EXPECT_TRUE(step);
    // The whole motion's velocity at the plain sample times.
    // Key 1 (t = 0.25) falls on a sample: only its left limit is added; key 2 (0.375) adds two.
    const auto v = profile_series(timing, PlotQuantity::velocity, 0.0, 1.0, 4);
    ASSERT_EQ(v.size(), 5u + 1u + 2u);
    for (std::size_t i = 0; i + 1 < v.size(); ++i)
        EXPECT_LT(v[i].x, v[i + 1].x) << i;
    const auto s = profile_series(timing, PlotQuantity::distance, 0.0, 1.0, 8);
    EXPECT_EQ(s.back().y, 1.0);
    EXPECT_EQ(s.front().y, 0.0);
}

} // namespace
} // namespace mp
