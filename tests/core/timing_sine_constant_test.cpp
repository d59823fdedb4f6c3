// Ease with constant speed (eq. 4-12): the paper's formulas normalized by eq. 12, the limits
// k1 = 0, k2 = 1 and k1 = k2, continuity at k1 and k2, area, derivatives, validation.
#include "core/timing.hpp"
#include "timing_test_util.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace mp {
namespace {

constexpr double pi = std::numbers::pi;

// The paper, literally: eq. 4, 7, 9 for s; eq. 5, 8, 10 for v; eq. 11 for the total distance.
struct PaperSineConstant {
    double k1, k2;
    double total() const { return k1 / (pi / 2) + k2 - k1 + (1.0 - k2) / (pi / 2); } // eq. 11
    double s(double t) const {
        if (t <= k1 && k1 > 0)
            return k1 / (pi / 2) * (std::sin(pi / 2 * (t / k1 - 1.0)) + 1.0); // eq. 4
        if (t <= k2) return t + k1 / (pi / 2) - k1;                           // eq. 7
        return (1.0 - k2) / (pi / 2) * std::sin(pi / 2 * ((t - k2) / (1.0 - k2))) + k1 / (pi / 2) +
               k2 - k1; // eq. 9
    }
    double v(double t) const {
        if (t <= k1 && k1 > 0) return std::cos(pi / 2 * (t / k1 - 1.0)); // eq. 5
        if (t <= k2) return 1.0;                                         // eq. 8
        return std::cos(pi / 2 * ((t - k2) / (1.0 - k2)));               // eq. 10
    }
};

const std::vector<SineConstantProfile> profiles{
    {0.2, 0.8}, {0.1, 0.6}, {0.35, 0.4}, {0.0, 0.7},   {0.3, 1.0},  {0.0, 1.0},
    {0.5, 0.5}, {0.0, 0.0}, {1.0, 1.0},  {0.25, 0.75}, {1e-9, 0.5}, {0.5, 1.0 - 1e-9},
};

test::Evaluator evaluator(SineConstantProfile p) {
    return [p](double t) { return evaluate(p, t); };
}

TEST(TimingSineConstant, MatchesEquations4To12) {
    for (const SineConstantProfile& p : profiles) {
        const PaperSineConstant paper{p.k1, p.k2};
        for (int i = 0; i <= 5000; ++i) {
            const double t = i / 5000.0;
            const TimingSample x = evaluate(p, t);
            EXPECT_NEAR(x.s, paper.s(t) / paper.total(), 2e-15)
                << "k1 = " << p.k1 << " k2 = " << p.k2 << " t = " << t; // eq. 12
            EXPECT_NEAR(x.v, paper.v(t) / paper.total(), 2e-15)
                << "k1 = " << p.k1 << " k2 = " << p.k2 << " t = " << t;
        }
    }
}

TEST(TimingSineConstant, StartsAndEndsExactly) {
    for (const SineConstantProfile& p : profiles) {
        EXPECT_EQ(evaluate(p, 0.0).s, 0.0) << p.k1 << " " << p.k2;
        EXPECT_EQ(evaluate(p, 1.0).s, 1.0) << p.k1 << " " << p.k2;
        EXPECT_EQ(evaluate(p, -1.0).s, 0.0);
        EXPECT_EQ(evaluate(p, 2.0).s, 1.0);
        // At rest at an end that has an ease section; moving at the constant speed otherwise.
        const PaperSineConstant paper{p.k1, p.k2};
        const double d = paper.total();
        EXPECT_NEAR(evaluate(p, 0.0).v, p.k1 > 0 ? 0.0 : 1.0 / d, 1e-15);
        EXPECT_NEAR(evaluate(p, 1.0).v, p.k2 < 1 ? 0.0 : 1.0 / d, 1e-15);
    }
}

TEST(TimingSineConstant, LimitsAreTheSimplerProfiles) {
    for (int i = 0; i <= 1000; ++i) {
        const double t = i / 1000.0;
        // k1 = 0, k2 = 1: all constant speed, s = t.
        EXPECT_NEAR(evaluate(SineConstantProfile{0.0, 1.0}, t).s, t, 1e-16);
        // k1 = k2 = 0: a quarter sine decelerating, s = sin(pi t / 2).
        EXPECT_NEAR(evaluate(SineConstantProfile{0.0, 0.0}, t).s, std::sin(pi * t / 2), 1e-15);
        // k1 = k2 = 1: a quarter sine accelerating, s = 1 - cos(pi t / 2).
        EXPECT_NEAR(evaluate(SineConstantProfile{1.0, 1.0}, t).s, 1.0 - std::cos(pi * t / 2),
                    1e-15);
        // k1 = k2 = 0.5: two quarter sines meet; that is the sine ease of eq. 2.
        EXPECT_NEAR(evaluate(SineConstantProfile{0.5, 0.5}, t).s, sine_ease(t).s, 1e-15);
        EXPECT_NEAR(evaluate(SineConstantProfile{0.5, 0.5}, t).v, sine_ease(t).v, 1e-14);
    }
}

TEST(TimingSineConstant, SAndVAreContinuousAtK1AndK2) {
    for (const SineConstantProfile& p : profiles) {
        const double total = PaperSineConstant{p.k1, p.k2}.total();
        for (double k : {p.k1, p.k2}) {
            if (k <= 0.0 || k >= 1.0) continue;
            // A step well inside the narrowest neighbouring section; the ease sections' largest
            // acceleration, pi / (2 width) / total, scales the tolerances of v and a.
            double width = 1.0;
            for (double w : {p.k1, p.k2 - p.k1, 1.0 - p.k2})
                if (w > 0.0) width = std::min(width, w);
            const double eps = 1e-6 * width;
            const double a_max = pi / (2.0 * width) / total;
            const TimingSample left = evaluate(p, k - eps);
            const TimingSample at = evaluate(p, k);
            const TimingSample right = evaluate(p, k + eps);
            EXPECT_NEAR(left.s, at.s, 2.0 * eps) << "k = " << k;
            EXPECT_NEAR(right.s, at.s, 2.0 * eps) << "k = " << k;
            EXPECT_NEAR(left.v, right.v, 4.0 * a_max * eps) << "k = " << k;
            // The junction slope is 1 before normalization (the paper's circle in fig. 5).
            EXPECT_NEAR(at.v * total, 1.0, 1e-12);
            // Acceleration is continuous there too: the quarter sines end with zero slope.
            EXPECT_NEAR(left.a, right.a, 1e-5 * a_max) << "k = " << k;
        }
    }
}

TEST(TimingSineConstant, AreaUnderVelocityIsOne) {
    for (const SineConstantProfile& p : profiles) {
        const std::vector<double> breaks{p.k1, p.k2};
        EXPECT_NEAR(test::area_under_velocity(evaluator(p), breaks), 1.0, 1e-13)
            << p.k1 << " " << p.k2;
    }
}

TEST(TimingSineConstant, VelocityAndAccelerationAreDerivatives) {
    for (const SineConstantProfile& p : profiles) {
        // A section shorter than 1e-3 is too sharp for the difference step.
        if ((p.k1 > 0 && p.k1 < 1e-3) || (p.k2 < 1 && 1.0 - p.k2 < 1e-3)) continue;
        const test::Evaluator f = evaluator(p);
        for (int i = 1; i < 200; ++i) {
            const double t = i / 200.0;
            if (!test::away_from({p.k1, p.k2}, t, 1e-4)) continue;
            EXPECT_NEAR(test::central_ds(f, t, 1e-6), f(t).v, 1e-7) << p.k1 << " " << t;
            EXPECT_NEAR(test::central_dv(f, t, 1e-6), f(t).a, 1e-5 * (1 + std::fabs(f(t).a)))
                << p.k1 << " " << t;
        }
    }
}

TEST(TimingSineConstant, IsMonotoneAndSymmetricWhenK1IsOneMinusK2) {
    for (const SineConstantProfile& p : profiles) {
        double previous = 0.0;
        for (int i = 0; i <= 20000; ++i) {
            const TimingSample x = evaluate(p, i / 20000.0);
            ASSERT_GE(x.s, previous) << p.k1 << " " << p.k2 << " i = " << i;
            ASSERT_GE(x.v, 0.0);
            ASSERT_LE(x.s, 1.0);
            previous = x.s;
        }
    }
    for (const SineConstantProfile p :
         {SineConstantProfile{0.25, 0.75}, SineConstantProfile{0.5, 0.5},
          SineConstantProfile{0.0, 1.0}}) {
        for (int i = 0; i <= 1000; ++i) {
            const double t = i / 1000.0;
            EXPECT_NEAR(evaluate(p, t).s + evaluate(p, 1.0 - t).s, 1.0, 1e-15);
            EXPECT_NEAR(evaluate(p, t).v, evaluate(p, 1.0 - t).v, 1e-14);
        }
    }
}

TEST(TimingSineConstant, ValidationNamesTheParameterAndTheValidRange) {
    EXPECT_TRUE(validate(SineConstantProfile{0.0, 0.0}));
    EXPECT_TRUE(validate(SineConstantProfile{1.0, 1.0}));

    const Status order = validate(SineConstantProfile{0.9, 0.3});
    ASSERT_FALSE(order);
    EXPECT_EQ(order.error().field, "k1");
    EXPECT_EQ(order.error().message, "must be <= k2 (0.3), got 0.9; valid k1 is in [0, 0.3]");

    const Status range = validate(SineConstantProfile{0.2, 1.5});
    ASSERT_FALSE(range);
    EXPECT_EQ(range.error().field, "k2");
    EXPECT_EQ(range.error().message, "must be between 0 and 1, got 1.5");

    const Status nan = validate(SineConstantProfile{std::nan(""), 0.5});
    ASSERT_FALSE(nan);
    EXPECT_EQ(nan.error().field, "k1");
    EXPECT_NE(nan.error().message.find("finite"), std::string::npos);
}

} // namespace
} // namespace mp
