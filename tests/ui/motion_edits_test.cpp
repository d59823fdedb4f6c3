// Panel edits of the motion: values that would break the paper's constraints are clamped or
// refused with a reason, and the result always validates and is never NaN.
#include "ui/motion_edits.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace mp {
namespace {

MotionSpec sine_constant(double k1, double k2) {
    MotionSpec m;
    m.spans.front().kind = ProfileKind::sine_constant;
    m.spans.front().sine_constant = {k1, k2};
    return m;
}

MotionSpec trapezoid(double t1, double t2, TrapezoidParameter derived) {
    MotionSpec m;
    m.spans.front().kind = ProfileKind::trapezoid;
    m.spans.front().derived = derived;
    m.spans.front().trapezoid = *solve_trapezoid(t1, t2, 0.0, TrapezoidParameter::v);
    return m;
}

TEST(SineConstantEdit, K1AboveK2IsClampedToK2WithTheReason) {
    const MotionEdit e = edit_sine_constant(sine_constant(0.2, 0.6), true, 0.75);
    ASSERT_TRUE(e.accepted);
    EXPECT_EQ(e.motion.spans.front().sine_constant.k1, 0.6);
    ASSERT_TRUE(e.message);
    EXPECT_EQ(e.message->severity, Severity::warning);
    EXPECT_NE(e.message->text.find("k1 must be <= k2"), std::string::npos) << e.message->text;
}

TEST(SineConstantEdit, K2BelowK1AndOutOfRangeAreClamped) {
    EXPECT_EQ(edit_sine_constant(sine_constant(0.3, 0.6), false, 0.1)
                  .motion.spans.front()
                  .sine_constant.k2,
              0.3);
    EXPECT_EQ(edit_sine_constant(sine_constant(0.3, 0.6), false, 1.7)
                  .motion.spans.front()
                  .sine_constant.k2,
              1.0);
    EXPECT_EQ(edit_sine_constant(sine_constant(0.3, 0.6), true, -2.0)
                  .motion.spans.front()
                  .sine_constant.k1,
              0.0);
}

TEST(SineConstantEdit, NaNIsRefused) {
    const MotionSpec m = sine_constant(0.3, 0.6);
    const MotionEdit e = edit_sine_constant(m, true, std::numeric_limits<double>::quiet_NaN());
    EXPECT_FALSE(e.accepted);
    EXPECT_EQ(e.motion, m);
    ASSERT_TRUE(e.message);
    EXPECT_EQ(e.message->severity, Severity::error);
}

TEST(TrapezoidEdit, DerivedVFollowsEq17) {
    const MotionEdit e =
        edit_trapezoid(trapezoid(0.2, 0.8, TrapezoidParameter::v), TrapezoidParameter::t1, 0.4);
    ASSERT_TRUE(e.accepted);
    EXPECT_FALSE(e.message);
    EXPECT_DOUBLE_EQ(e.motion.spans.front().trapezoid.v, 2.0 / (1.0 + 0.8 - 0.4)); // eq. 17
}

TEST(TrapezoidEdit, T1PastT2IsClampedWhenVIsDerived) {
    const MotionEdit e =
        edit_trapezoid(trapezoid(0.2, 0.5, TrapezoidParameter::v), TrapezoidParameter::t1, 0.9);
    ASSERT_TRUE(e.accepted);
    EXPECT_DOUBLE_EQ(e.motion.spans.front().trapezoid.t1, 0.5);
    EXPECT_DOUBLE_EQ(e.motion.spans.front().trapezoid.v, 2.0);
    ASSERT_TRUE(e.message);
    EXPECT_NE(e.message->text.find("clamped"), std::string::npos) << e.message->text;
}

TEST(TrapezoidEdit, VThatPushesDerivedT2PastOneIsClampedWithTheCoreReason) {
    // t1 = 0.3: t2 = 2/v + t1 - 1 <= 1 needs v >= 2 / 1.7.
    MotionSpec m = trapezoid(0.3, 0.8, TrapezoidParameter::t2);
    const MotionEdit e = edit_trapezoid(m, TrapezoidParameter::v, 1.0);
    ASSERT_TRUE(e.accepted);
    EXPECT_NEAR(e.motion.spans.front().trapezoid.v, 2.0 / 1.7, 1e-9);
    EXPECT_LE(e.motion.spans.front().trapezoid.t2, 1.0);
    ASSERT_TRUE(e.message);
    EXPECT_EQ(e.message->text.rfind("v must be between", 0), 0u) << e.message->text;
    EXPECT_NE(e.message->text.find("v clamped to 1.176"), std::string::npos) << e.message->text;
    EXPECT_TRUE(validate(e.motion.spans.front()));
}

TEST(TrapezoidEdit, EditingTheDerivedParameterIsRefused) {
    const MotionSpec m = trapezoid(0.2, 0.8, TrapezoidParameter::v);
    const MotionEdit e = edit_trapezoid(m, TrapezoidParameter::v, 1.5);
    EXPECT_FALSE(e.accepted);
    EXPECT_EQ(e.motion, m);
}

// Seeded stress: whatever is typed, the result validates, is finite, and satisfies eq. 14.
TEST(TrapezoidEdit, AnyValueGivesAValidProfile) {
    std::mt19937 rng(20240501);
    std::uniform_real_distribution<double> wild(-3.0, 4.0);
    const TrapezoidParameter params[] = {TrapezoidParameter::t1, TrapezoidParameter::t2,
                                         TrapezoidParameter::v};
    MotionSpec m = trapezoid(0.25, 0.75, TrapezoidParameter::v);
    for (int i = 0; i < 3000; ++i) {
        m.spans.front().derived = params[rng() % 3];
        const TrapezoidParameter which = params[rng() % 3];
        double value = wild(rng);
        if (i % 97 == 0) value = std::numeric_limits<double>::infinity();
        const MotionEdit e = edit_trapezoid(m, which, value);
        const TrapezoidProfile& p = e.motion.spans.front().trapezoid;
        ASSERT_TRUE(std::isfinite(p.t1) && std::isfinite(p.t2) && std::isfinite(p.v)) << i;
        ASSERT_TRUE(validate(e.motion.spans.front()))
            << i << ": " << validate(e.motion.spans.front()).error().message;
        ASSERT_NEAR(p.v * (1.0 + p.t2 - p.t1) / 2.0, 1.0, 1e-9) << "eq. 14, iteration " << i;
        m = e.motion;
    }
}

TEST(DurationEdit, ClampsIntoTheValidRange) {
    const MotionSpec m;
    EXPECT_EQ(edit_duration(m, 0.0).motion.duration(), 0.05);
    EXPECT_EQ(edit_duration(m, 2e6).motion.duration(), 1e6);
    EXPECT_EQ(edit_duration(m, 7.5).motion.duration(), 7.5);
    EXPECT_FALSE(edit_duration(m, std::nan("")).accepted);
}

TEST(ResolutionEdit, ClampsIntoTheValidRange) {
    const MotionSpec m;
    EXPECT_EQ(edit_resolution(m, 0.0).motion.arc_length.resolution, 1e-4);
    EXPECT_EQ(edit_resolution(m, 3.0).motion.arc_length.resolution, 1.0);
    EXPECT_TRUE(edit_resolution(m, 0.1).accepted);
}

} // namespace
} // namespace mp
