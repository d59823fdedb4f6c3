// The linear profile and the sine ease (eq. 2-3) against their closed forms and properties.
#include "core/timing.hpp"
#include "core/timing_trig.hpp"
#include "timing_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mp {
namespace {

constexpr double pi = std::numbers::pi;

TEST(TimingLinear, IsTheIdentityWithUnitSpeed) {
    for (int i = 0; i <= 1000; ++i) {
        const double t = i / 1000.0;
        const TimingSample x = linear_ease(t);
        EXPECT_EQ(x.s, t);
        EXPECT_EQ(x.v, 1.0);
        EXPECT_EQ(x.a, 0.0);
    }
}

TEST(TimingLinear, ClampsOutsideTheUnitInterval) {
    EXPECT_EQ(linear_ease(-0.5).s, 0.0);
    EXPECT_EQ(linear_ease(7.0).s, 1.0);
    EXPECT_EQ(linear_ease(std::numeric_limits<double>::quiet_NaN()).s, 0.0);
}

TEST(TimingTrig, QuarterSinCosMatchesTheLibraryToAnUlp) {
    // The profiles' own sin/cos on [0, pi/4] against glibc, which is correctly rounded there.
    double worst_sin = 0.0, worst_cos = 0.0;
    for (int i = 0; i <= 100000; ++i) {
        const double x = pi / 4 * i / 100000.0;
        const auto [s, c] = detail::quarter_sincos(x);
        worst_sin = std::max(worst_sin, std::fabs(s - std::sin(x)));
        worst_cos = std::max(worst_cos, std::fabs(c - std::cos(x)));
    }
    EXPECT_LE(worst_sin, 1.2e-16); // one ulp of values below 1
    EXPECT_LE(worst_cos, 1.2e-16);
    EXPECT_EQ(detail::quarter_sincos(0.0).sin, 0.0);
    EXPECT_EQ(detail::quarter_sincos(0.0).cos, 1.0);
}

TEST(TimingSine, MatchesEquations2And3) {
    for (int i = 0; i <= 10000; ++i) {
        const double t = i / 10000.0;
        const TimingSample x = sine_ease(t);
        const double s_paper = (std::sin(t * pi - pi / 2.0) + 1.0) / 2.0; // eq. 2
        const double v_paper = pi / 2.0 * std::cos(t * pi - pi / 2.0);    // eq. 3
        const double a_closed = pi * pi / 2.0 * std::cos(pi * t);         // d/dt of eq. 3
        EXPECT_NEAR(x.s, s_paper, 4e-16) << "t = " << t;
        EXPECT_NEAR(x.v, v_paper, 2e-15) << "t = " << t;
        EXPECT_NEAR(x.a, a_closed, 1e-14) << "t = " << t;
    }
}

TEST(TimingSine, EndsExactlyAndAtRest) {
    EXPECT_EQ(sine_ease(0.0).s, 0.0);
    EXPECT_EQ(sine_ease(0.0).v, 0.0);
    EXPECT_EQ(sine_ease(1.0).s, 1.0);
    EXPECT_EQ(sine_ease(1.0).v, 0.0);
    EXPECT_EQ(sine_ease(-3.0).s, 0.0);
    EXPECT_EQ(sine_ease(2.0).s, 1.0);
    EXPECT_EQ(sine_ease(std::numeric_limits<double>::quiet_NaN()).s, 0.0);
}

TEST(TimingSine, KeepsRelativeAccuracyNearTheStart) {
    // s = sin^2(pi t / 2) ~ (pi t / 2)^2; the paper's 1 - cos form would return 0 here.
    const double t = 1e-9;
    const double expected = std::pow(pi * t / 2.0, 2.0);
    EXPECT_NEAR(sine_ease(t).s / expected, 1.0, 1e-12);
}

TEST(TimingSine, IsSymmetricMonotoneAndHasUnitArea) {
    const test::Evaluator f = [](double t) { return sine_ease(t); };
    double previous = -1.0;
    for (int i = 0; i <= 20000; ++i) {
        const double t = i / 20000.0;
        const TimingSample x = f(t);
        EXPECT_GE(x.s, previous) << "t = " << t;
        EXPECT_GE(x.v, 0.0);
        previous = x.s;
        EXPECT_NEAR(x.s + f(1.0 - t).s, 1.0, 4e-16) << "t = " << t;
        EXPECT_NEAR(x.v, f(1.0 - t).v, 2e-15) << "t = " << t;
    }
    EXPECT_NEAR(test::area_under_velocity(f, {}), 1.0, 1e-14);
}

TEST(TimingSine, VelocityAndAccelerationAreDerivatives) {
    const test::Evaluator f = [](double t) { return sine_ease(t); };
    for (int i = 1; i < 100; ++i) {
        const double t = i / 100.0;
        EXPECT_NEAR(test::central_ds(f, t, 1e-5), f(t).v, 1e-8) << "t = " << t;
        EXPECT_NEAR(test::central_dv(f, t, 1e-5), f(t).a, 1e-7) << "t = " << t;
    }
}

} // namespace
} // namespace mp
