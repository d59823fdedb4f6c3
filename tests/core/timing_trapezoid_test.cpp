// Trapezoidal velocity (eq. 13-17 and the three distance formulas): the paper's formulas, the
// derived parameter, the edge cases t1 = 0, t2 = 1, t1 = t2, and the error messages.
#include "core/timing.hpp"
#include "timing_test_util.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace mp {
namespace {

// The paper's three distance formulas after eq. 17, literally, and the velocity they integrate.
struct PaperTrapezoid {
    double t1, t2, v;
    double s(double t) const {
        if (t <= t1 && t1 > 0) return v * t * t / (2 * t1);
        if (t <= t2) return v * t1 / 2 + v * (t - t1);
        return v * t1 / 2 + v * (t2 - t1) + (v - (v / 2 * (t - t2) / (1.0 - t2))) * (t - t2);
    }
    double velocity(double t) const {
        if (t <= t1 && t1 > 0) return v * t / t1;
        if (t <= t2) return v;
        return v * (1.0 - t) / (1.0 - t2);
    }
};

const std::vector<TrapezoidProfile> profiles = [] {
    std::vector<TrapezoidProfile> out;
    for (auto [t1, t2] : std::vector<std::pair<double, double>>{{0.2, 0.8},
                                                                {0.1, 0.5},
                                                                {0.3, 0.9},
                                                                {0.0, 0.6},
                                                                {0.4, 1.0},
                                                                {0.0, 1.0},
                                                                {0.5, 0.5},
                                                                {0.0, 0.0},
                                                                {1.0, 1.0},
                                                                {0.25, 0.75},
                                                                {1e-9, 0.5}})
        out.push_back(solve_trapezoid(t1, t2, 0.0, TrapezoidParameter::v).value());
    return out;
}();

test::Evaluator evaluator(TrapezoidProfile p) {
    return [p](double t) { return evaluate(p, t); };
}

TEST(TimingTrapezoid, DerivesVByEquation17) {
    const TrapezoidProfile p = solve_trapezoid(0.2, 0.8, 0.0, TrapezoidParameter::v).value();
    EXPECT_EQ(p.t1, 0.2);
    EXPECT_EQ(p.t2, 0.8);
    EXPECT_DOUBLE_EQ(p.v, 1.25);
    EXPECT_EQ(solve_trapezoid(0.0, 1.0, 0.0, TrapezoidParameter::v)->v, 1.0);
    EXPECT_EQ(solve_trapezoid(0.5, 0.5, 0.0, TrapezoidParameter::v)->v, 2.0);
}

TEST(TimingTrapezoid, DerivesT1AndT2ByEquations15And16) {
    for (const TrapezoidProfile& p : profiles) {
        const Expected<TrapezoidProfile> t1 =
            solve_trapezoid(0.0, p.t2, p.v, TrapezoidParameter::t1);
        ASSERT_TRUE(t1) << t1.error().message;
        EXPECT_NEAR(t1->t1, p.t1, 1e-15);
        EXPECT_NEAR(t1->t1, 1.0 + p.t2 - 2.0 / p.v, 1e-15); // eq. 15
        const Expected<TrapezoidProfile> t2 =
            solve_trapezoid(p.t1, 0.0, p.v, TrapezoidParameter::t2);
        ASSERT_TRUE(t2) << t2.error().message;
        EXPECT_NEAR(t2->t2, p.t2, 1e-15);
        EXPECT_NEAR(t2->t2, 2.0 / p.v + p.t1 - 1.0, 1e-15); // eq. 16
        // Every derived triple satisfies eq. 14.
        for (const TrapezoidProfile& q : {p, t1.value(), t2.value()}) {
            EXPECT_NEAR(0.5 * q.v * (1.0 + q.t2 - q.t1), 1.0, 1e-15);
            EXPECT_TRUE(validate(q));
        }
    }
}

TEST(TimingTrapezoid, MatchesThePapersDistanceFormulas) {
    for (const TrapezoidProfile& p : profiles) {
        const PaperTrapezoid paper{p.t1, p.t2, p.v};
        for (int i = 0; i <= 5000; ++i) {
            const double t = i / 5000.0;
            const TimingSample x = evaluate(p, t);
            EXPECT_NEAR(x.s, paper.s(t), 2e-15) << p.t1 << " " << p.t2 << " t = " << t;
            EXPECT_NEAR(x.v, paper.velocity(t), 2e-15) << p.t1 << " " << p.t2 << " t = " << t;
        }
    }
}

TEST(TimingTrapezoid, StartsAndEndsExactlyWithTheRightSpeed) {
    for (const TrapezoidProfile& p : profiles) {
        EXPECT_EQ(evaluate(p, 0.0).s, 0.0);
        EXPECT_EQ(evaluate(p, 1.0).s, 1.0);
        EXPECT_DOUBLE_EQ(evaluate(p, 0.0).v, p.t1 > 0 ? 0.0 : p.v);
        EXPECT_DOUBLE_EQ(evaluate(p, 1.0).v, p.t2 < 1 ? 0.0 : p.v);
    }
}

TEST(TimingTrapezoid, SAndVAreContinuousAtT1AndT2) {
    for (const TrapezoidProfile& p : profiles) {
        for (double k : {p.t1, p.t2}) {
            if (k <= 0.0 || k >= 1.0) continue;
            const double eps = 1e-12;
            EXPECT_NEAR(evaluate(p, k - eps).s, evaluate(p, k).s, 1e-11);
            EXPECT_NEAR(evaluate(p, k + eps).s, evaluate(p, k).s, 1e-11);
            EXPECT_NEAR(evaluate(p, k - eps).v, evaluate(p, k + eps).v, 1e-9 * p.v / k + 1e-9);
            EXPECT_NEAR(evaluate(p, k).v, p.v, 1e-15); // the plateau
        }
    }
}

TEST(TimingTrapezoid, AccelerationIsPiecewiseConstantAndRightHanded) {
    const TrapezoidProfile p{0.2, 0.8, 1.25};
    EXPECT_DOUBLE_EQ(evaluate(p, 0.0).a, 1.25 / 0.2);
    EXPECT_DOUBLE_EQ(evaluate(p, 0.1).a, 1.25 / 0.2);
    EXPECT_EQ(evaluate(p, 0.2).a, 0.0); // right-hand value at the corner
    EXPECT_EQ(evaluate(p, 0.5).a, 0.0);
    EXPECT_DOUBLE_EQ(evaluate(p, 0.8).a, -1.25 / 0.2);
    EXPECT_DOUBLE_EQ(evaluate(p, 1.0).a, -1.25 / 0.2); // left-hand at the end
    // a = dv/dt away from the corners.
    const test::Evaluator f = evaluator(p);
    for (double t : {0.05, 0.15, 0.3, 0.7, 0.85, 0.95})
        EXPECT_NEAR(test::central_dv(f, t, 1e-6), f(t).a, 1e-6) << t;
}

TEST(TimingTrapezoid, AreaUnderVelocityIsOne) {
    for (const TrapezoidProfile& p : profiles) {
        const std::vector<double> breaks{p.t1, p.t2};
        EXPECT_NEAR(test::area_under_velocity(evaluator(p), breaks), 1.0, 1e-13)
            << p.t1 << " " << p.t2;
    }
}

TEST(TimingTrapezoid, VelocityIsTheDerivativeOfDistance) {
    for (const TrapezoidProfile& p : profiles) {
        if (p.t1 > 0 && p.t1 < 1e-3) continue;
        const test::Evaluator f = evaluator(p);
        for (int i = 1; i < 200; ++i) {
            const double t = i / 200.0;
            if (!test::away_from({p.t1, p.t2}, t, 1e-4)) continue;
            EXPECT_NEAR(test::central_ds(f, t, 1e-6), f(t).v, 1e-8) << p.t1 << " t = " << t;
        }
    }
}

TEST(TimingTrapezoid, IsMonotoneAndSymmetricWhenT1IsOneMinusT2) {
    for (const TrapezoidProfile& p : profiles) {
        double previous = 0.0;
        for (int i = 0; i <= 20000; ++i) {
            const TimingSample x = evaluate(p, i / 20000.0);
            ASSERT_GE(x.s, previous) << p.t1 << " " << p.t2 << " i = " << i;
            ASSERT_LE(x.s, 1.0);
            ASSERT_GE(x.v, 0.0);
            previous = x.s;
        }
    }
    for (const TrapezoidProfile& p : {profiles[0], profiles[5], profiles[6], profiles[9]}) {
        for (int i = 0; i <= 1000; ++i) {
            const double t = i / 1000.0;
            EXPECT_NEAR(evaluate(p, t).s + evaluate(p, 1.0 - t).s, 1.0, 1e-15);
            EXPECT_NEAR(evaluate(p, t).v, evaluate(p, 1.0 - t).v, 1e-14);
        }
    }
}

TEST(TimingTrapezoid, NoDivisionByZeroWithoutAccelerationOrDeceleration) {
    // t1 = 0: starts at full speed; t2 = 1: arrives at full speed; both: s = t.
    for (double t = 0.0; t <= 1.0; t += 1.0 / 64) {
        const TimingSample start = evaluate(TrapezoidProfile{0.0, 0.5, 4.0 / 3.0}, t);
        const TimingSample end = evaluate(TrapezoidProfile{0.5, 1.0, 4.0 / 3.0}, t);
        const TimingSample both = evaluate(TrapezoidProfile{0.0, 1.0, 1.0}, t);
        for (const TimingSample& x : {start, end, both}) {
            EXPECT_TRUE(std::isfinite(x.s) && std::isfinite(x.v) && std::isfinite(x.a));
        }
        EXPECT_EQ(both.s, t);
        EXPECT_EQ(both.v, 1.0);
    }
}

TEST(TimingTrapezoid, DenormalPhaseLengthsKeepSAndVFinite) {
    // t1 = 1e-310: v / t1 overflows, but s and v must not.
    const TrapezoidProfile p = solve_trapezoid(1e-310, 0.5, 0.0, TrapezoidParameter::v).value();
    for (double t : {0.0, 5e-311, 1e-310, 0.25, 1.0}) {
        const TimingSample x = evaluate(p, t);
        EXPECT_TRUE(std::isfinite(x.s) && x.s >= 0.0 && x.s <= 1.0) << t << ": " << x.s;
        EXPECT_TRUE(std::isfinite(x.v) && x.v >= 0.0) << t << ": " << x.v;
    }
    const SineConstantProfile q{1e-310, 0.5};
    for (double t : {0.0, 5e-311, 1e-310, 0.25, 1.0}) {
        const TimingSample x = evaluate(q, t);
        EXPECT_TRUE(std::isfinite(x.s) && x.s >= 0.0 && x.s <= 1.0) << t << ": " << x.s;
        EXPECT_TRUE(std::isfinite(x.v) && x.v >= 0.0) << t << ": " << x.v;
    }
}

TEST(TimingTrapezoid, OrderErrorNamesT1AndTheValidRange) {
    const Expected<TrapezoidProfile> r = solve_trapezoid(0.9, 0.8, 0.0, TrapezoidParameter::v);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().field, "t1");
    EXPECT_EQ(r.error().message, "must be <= t2 (0.8), got 0.9; valid t1 is in [0, 0.8]");
}

TEST(TimingTrapezoid, VelocityOutsideOneToTwoIsRefused) {
    for (double v : {0.5, 2.5}) {
        const Expected<TrapezoidProfile> r = solve_trapezoid(0.2, 0.0, v, TrapezoidParameter::t2);
        ASSERT_FALSE(r);
        EXPECT_EQ(r.error().field, "v");
        EXPECT_NE(r.error().message.find("must be between 1 and 2"), std::string::npos)
            << r.error().message;
    }
}

TEST(TimingTrapezoid, DerivedValueOutOfRangeSaysWhatWouldBeValid) {
    // t1 = 0.3, v = 2/1.9: eq. 16 gives t2 = 1.2. v must be at least 2 / (2 - 0.3).
    const Expected<TrapezoidProfile> t2 =
        solve_trapezoid(0.3, 0.0, 2.0 / 1.9, TrapezoidParameter::t2);
    ASSERT_FALSE(t2);
    EXPECT_EQ(t2.error().field, "v");
    EXPECT_EQ(t2.error().message,
              "must be between 1.1764705882352942 and 2 for t1 = 0.3: derived t2 = 2/v + t1 - 1 "
              "(eq. 16) would be 1.2000000000000002, more than 1");

    // t2 = 0.2, v = 1.2: eq. 15 gives t1 = 1.2 - 1.6667 < 0; v must be at least 2 / 1.2.
    const Expected<TrapezoidProfile> t1 = solve_trapezoid(0.0, 0.2, 1.2, TrapezoidParameter::t1);
    ASSERT_FALSE(t1);
    EXPECT_EQ(t1.error().field, "v");
    EXPECT_NE(t1.error().message.find("must be between 1.6666666666666667 and 2 for t2 = 0.2"),
              std::string::npos)
        << t1.error().message;
    EXPECT_NE(t1.error().message.find("less than 0"), std::string::npos);
}

TEST(TimingTrapezoid, AllThreeMustSatisfyEquation14) {
    EXPECT_TRUE(validate(TrapezoidProfile{0.2, 0.8, 1.25 + 5e-10}));
    const Status bad = validate(TrapezoidProfile{0.2, 0.8, 1.3});
    ASSERT_FALSE(bad);
    EXPECT_EQ(bad.error().field, "v");
    EXPECT_NE(bad.error().message.find("violate eq. 14"), std::string::npos);
    EXPECT_NE(bad.error().message.find("v would be 1.25"), std::string::npos)
        << bad.error().message;

    const Status by_t2 = validate(TrapezoidProfile{0.2, 0.8, 1.3}, TrapezoidParameter::t2);
    ASSERT_FALSE(by_t2);
    EXPECT_EQ(by_t2.error().field, "t2");
    // eq. 16: t2 = 2 / 1.3 + 0.2 - 1
    EXPECT_NE(
        by_t2.error().message.find("t2 would be " + std::to_string(2 / 1.3 - 0.8).substr(0, 6)),
        std::string::npos)
        << by_t2.error().message;
}

TEST(TimingTrapezoid, RoundingAtTheRangeEndsIsNotAnError) {
    // v derived from (0.3, 1) and fed back: eq. 16 lands a rounding error away from t2 = 1.
    const double v = solve_trapezoid(0.3, 1.0, 0.0, TrapezoidParameter::v)->v;
    const Expected<TrapezoidProfile> back = solve_trapezoid(0.3, 0.0, v, TrapezoidParameter::t2);
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_LE(back->t2, 1.0);
    EXPECT_NEAR(back->t2, 1.0, 1e-15);
}

} // namespace
} // namespace mp
