// The four profiles through TimingFunction: names, dispatch, and the properties every profile has.
#include "core/timing.hpp"
#include "timing_test_util.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace mp {
namespace {

TEST(Timing, ProfileNamesRoundTrip) {
    for (ProfileKind k : {ProfileKind::linear, ProfileKind::sine, ProfileKind::sine_constant,
                          ProfileKind::trapezoid})
        EXPECT_EQ(profile_kind_from_string(to_string(k)), k);
    EXPECT_EQ(to_string(ProfileKind::sine_constant), "sine-constant");
    EXPECT_FALSE(profile_kind_from_string("sine_constant"));
    EXPECT_FALSE(profile_kind_from_string(""));
    for (TrapezoidParameter p :
         {TrapezoidParameter::t1, TrapezoidParameter::t2, TrapezoidParameter::v})
        EXPECT_EQ(trapezoid_parameter_from_string(to_string(p)), p);
    EXPECT_FALSE(trapezoid_parameter_from_string("t3"));
}

TEST(Timing, DispatchesToTheChosenProfile) {
    TimingFunction f;
    f.sine_constant = {0.1, 0.7};
    f.trapezoid = {0.3, 0.6, 2.0 / 1.3};
    for (double t : {0.05, 0.25, 0.5, 0.9}) {
        f.kind = ProfileKind::linear;
        EXPECT_EQ(evaluate(f, t).s, t);
        f.kind = ProfileKind::sine;
        EXPECT_EQ(evaluate(f, t).s, sine_ease(t).s);
        f.kind = ProfileKind::sine_constant;
        EXPECT_EQ(evaluate(f, t).s, evaluate(f.sine_constant, t).s);
        f.kind = ProfileKind::trapezoid;
        EXPECT_EQ(evaluate(f, t).s, evaluate(f.trapezoid, t).s);
    }
}

TEST(Timing, ValidatesBothParameterSetsWhateverTheProfile) {
    TimingFunction f;
    f.kind = ProfileKind::sine;
    EXPECT_TRUE(validate(f));
    f.sine_constant = {0.9, 0.1};
    ASSERT_FALSE(validate(f));
    EXPECT_EQ(validate(f).error().field, "k1");
    f.sine_constant = {};
    f.trapezoid.v = 1.9;
    f.derived = TrapezoidParameter::t1;
    ASSERT_FALSE(validate(f));
    EXPECT_EQ(validate(f).error().field, "t1"); // the message offers the derived parameter
}

TEST(Timing, EveryProfileIsAMonotoneMapOfTheUnitIntervalOntoItself) {
    std::vector<TimingFunction> all(4);
    all[0].kind = ProfileKind::linear;
    all[1].kind = ProfileKind::sine;
    all[2].kind = ProfileKind::sine_constant;
    all[3].kind = ProfileKind::trapezoid;
    for (const TimingFunction& f : all) {
        ASSERT_TRUE(validate(f));
        EXPECT_EQ(evaluate(f, 0.0).s, 0.0) << to_string(f.kind);
        EXPECT_EQ(evaluate(f, 1.0).s, 1.0) << to_string(f.kind);
        double previous = 0.0;
        for (int i = 0; i <= 10000; ++i) {
            const TimingSample x = evaluate(f, i / 10000.0);
            ASSERT_GE(x.s, previous) << to_string(f.kind);
            ASSERT_LE(x.s, 1.0);
            ASSERT_GE(x.v, 0.0);
            previous = x.s;
        }
        const test::Evaluator e = [f](double t) { return evaluate(f, t); };
        EXPECT_NEAR(test::area_under_velocity(e, std::vector<double>{0.2, 0.8}), 1.0, 1e-13)
            << to_string(f.kind);
    }
}

} // namespace
} // namespace mp
