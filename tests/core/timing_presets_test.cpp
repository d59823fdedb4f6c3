// Every preset and the new profiles: ends exact, closed forms at chosen points, v = ds/dt.
#include "core/timing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace {

using mp::Preset;

TEST(Presets, EveryNameRoundTripsAndEndsAreExact) {
    for (int i = 0; i < mp::preset_count; ++i) {
        const auto p = static_cast<Preset>(i);
        ASSERT_EQ(mp::preset_from_string(mp::to_string(p)), p) << i;
        EXPECT_EQ(mp::evaluate(p, 0.0).s, 0.0) << mp::to_string(p);
        EXPECT_EQ(mp::evaluate(p, 1.0).s, 1.0) << mp::to_string(p);
    }
    EXPECT_FALSE(mp::preset_from_string("in-out-wobble"));
}

TEST(Presets, VelocityIsTheDerivativeOfS) {
    for (int i = 0; i < mp::preset_count; ++i) {
        const auto p = static_cast<Preset>(i);
        for (double t = 0.03; t < 0.98; t += 0.0471) {
            if (std::fabs(t - 0.5) < 0.01) continue; // in-out-circ is vertical at 1/2
            const double h = 1e-7;
            const double numeric = (mp::evaluate(p, t + h).s - mp::evaluate(p, t - h).s) / (2 * h);
            const double v = mp::evaluate(p, t).v;
            // bounce has corners where its parabolas meet (1/2.75 ...): skip the neighbourhood.
            EXPECT_NEAR(v, numeric, 1e-4 * std::max(1.0, std::fabs(v)))
                << mp::to_string(p) << " t = " << t;
        }
    }
}

TEST(Presets, ClosedFormsAtChosenPoints) {
    constexpr double pi = std::numbers::pi;
    EXPECT_DOUBLE_EQ(mp::evaluate(Preset::in_quad, 0.3).s, 0.09);
    EXPECT_DOUBLE_EQ(mp::evaluate(Preset::out_cubic, 0.3).s, 1.0 - 0.7 * 0.7 * 0.7);
    EXPECT_DOUBLE_EQ(mp::evaluate(Preset::in_out_quart, 0.25).s, 0.5 * std::pow(0.5, 4));
    EXPECT_DOUBLE_EQ(mp::evaluate(Preset::in_out_quint, 0.75).s, 1.0 - 0.5 * std::pow(0.5, 5));
    EXPECT_NEAR(mp::evaluate(Preset::in_sine, 0.4).s, 1.0 - std::cos(pi * 0.4 / 2), 1e-15);
    EXPECT_DOUBLE_EQ(mp::evaluate(Preset::in_expo, 0.5).s, std::pow(2.0, -5.0));
    EXPECT_DOUBLE_EQ(mp::evaluate(Preset::out_expo, 0.5).s, 1.0 - std::pow(2.0, -5.0));
    EXPECT_NEAR(mp::evaluate(Preset::in_circ, 0.6).s, 1.0 - std::sqrt(1.0 - 0.36), 1e-15);
    const double c1 = 1.70158;
    EXPECT_NEAR(mp::evaluate(Preset::in_back, 0.4).s, (c1 + 1) * 0.064 - c1 * 0.16, 1e-15);
    EXPECT_LT(mp::evaluate(Preset::in_back, 0.4).s, 0.0); // undershoots
    EXPECT_NEAR(mp::evaluate(Preset::out_elastic, 0.1).s,
                std::pow(2.0, -1.0) * std::sin((1.0 - 0.75) * 2 * pi / 3) + 1.0, 1e-15);
    EXPECT_NEAR(mp::evaluate(Preset::out_bounce, 0.2).s, 7.5625 * 0.04, 1e-15);
    EXPECT_NEAR(mp::evaluate(Preset::out_bounce, 0.5).s,
                7.5625 * std::pow(0.5 - 1.5 / 2.75, 2) + 0.75, 1e-15);
    EXPECT_NEAR(mp::evaluate(Preset::in_bounce, 0.5).s,
                1.0 - (7.5625 * std::pow(0.5 - 1.5 / 2.75, 2) + 0.75), 1e-15);
    // CSS ease-in-out is cubic-bezier(0.42, 0, 0.58, 1), symmetric: s(1/2) = 1/2.
    EXPECT_NEAR(mp::evaluate(Preset::ease_in_out, 0.5).s, 0.5, 1e-15);
}

TEST(Profiles, MinJerkHoldAndAreas) {
    EXPECT_DOUBLE_EQ(mp::min_jerk_ease(0.5).s, 0.5);
    EXPECT_DOUBLE_EQ(mp::min_jerk_ease(0.5).v, 30.0 / 16.0);
    EXPECT_EQ(mp::min_jerk_ease(1.0).s, 1.0);
    EXPECT_EQ(mp::min_jerk_ease(0.0).v, 0.0);
    EXPECT_EQ(mp::hold_ease(0.999).s, 0.0);
    EXPECT_EQ(mp::hold_ease(1.0).s, 1.0);
    // Area under v of min-jerk is 1 (Simpson, error (1/180) h^4 max|v''''| = 4e-8 for h = 0.01).
    const int n = 100;
    double area = 0;
    for (int i = 0; i <= n; ++i) {
        const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        area += w * mp::min_jerk_ease(static_cast<double>(i) / n).v;
    }
    EXPECT_NEAR(area / (3.0 * n), 1.0, 1e-7);
}

} // namespace
