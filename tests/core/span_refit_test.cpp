// Span re-fit: the dragged frame lands where it was dropped (to 1e-12, through the motion's own
// evaluator), the profile keeps s(0) = 0 and s(1) = 1, the other frames follow the new profile,
// smooth keys keep their handle, and what cannot be dragged says why.
#include "core/span_refit.hpp"

#include "core/frame_spacing.hpp"
#include "core/motion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mp {
namespace {

// 4 s at 24 fps, keys at 0, 1.5 s (place 0.4) and 4 s; span 0 `first`, span 1 a sine.
Scene scene_with(TimingFunction first, bool smooth_middle = false) {
    Scene s;
    s.curve.kind = CurveKind::catmull_rom;
    s.curve.points = {{112, 318}, {243, 407}, {395, 288}, {521, 371}, {587, 196}};
    s.motion.keys = {{0.0, KeyPlace::at_fraction(0.0), false},
                     {1.5, KeyPlace::at_fraction(0.4), smooth_middle},
                     {4.0, KeyPlace::at_fraction(1.0), false}};
    s.motion.spans = {first, TimingFunction{}};
    return s;
}

TimingFunction bezier(double x1, double y1, double x2, double y2) {
    TimingFunction f;
    f.kind = ProfileKind::cubic_bezier;
    f.cubic_bezier = {x1, y1, x2, y2};
    return f;
}

// Re-fits span `span` through frame `frame` at `place`, applies it as the editor would (SetSpan:
// the scene's span replaced, the motion rebuilt) and returns the new motion.
Motion refit_and_rebuild(Scene& scene, int span, long frame, double place,
                         SpanRefit* out = nullptr) {
    const Motion before(scene);
    const double t = frame_time(frame, scene.motion.fps) / before.duration();
    Expected<SpanRefit> r = refit_span(before.timing(), span, t, place);
    EXPECT_TRUE(r) << (r ? "" : r.error().message);
    if (!r) return before;
    if (out) *out = *r;
    scene.motion.spans[static_cast<std::size_t>(span)] = r->profile;
    EXPECT_TRUE(validate(scene).is_ok());
    return Motion(scene);
}

TEST(SpanRefit, DraggedFrameLandsWhereDroppedForEveryStartingProfile) {
    TimingFunction sine, linear, trapezoid, sc, preset;
    linear.kind = ProfileKind::linear;
    trapezoid.kind = ProfileKind::trapezoid;
    sc.kind = ProfileKind::sine_constant;
    preset.kind = ProfileKind::preset;
    preset.preset = Preset::out_back;
    for (const TimingFunction& f :
         {sine, linear, trapezoid, sc, preset, bezier(0.2, 0.1, 0.7, 0.95)}) {
        for (const long frame : {1L, 7L, 18L, 35L}) {
            for (const double place : {0.01, 0.17, 0.33, 0.399}) {
                Scene scene = scene_with(f);
                const Motion after = refit_and_rebuild(scene, 0, frame, place);
                EXPECT_NEAR(after.at_frame(frame, 24.0).s, place, 1e-12)
                    << to_string(f.kind) << " frame " << frame << " place " << place;
                // The span still runs from key 0's place to key 1's.
                const TimingFunction& p = after.timing().span_profile(0);
                EXPECT_EQ(evaluate(p, 0.0).s, 0.0);
                EXPECT_EQ(evaluate(p, 1.0).s, 1.0);
                EXPECT_EQ(after.at_frame(36, 24.0).s, 0.4);
            }
        }
    }
}

TEST(SpanRefit, LinearStartsAsItselfAndTheOtherFramesFollowTheProfile) {
    TimingFunction linear;
    linear.kind = ProfileKind::linear;
    const TimingFunction b = as_cubic_bezier(linear);
    for (const double t : {0.1, 0.37, 0.5, 0.92})
        EXPECT_NEAR(evaluate(b, t).s, t, 1e-15);
    Scene scene = scene_with(linear);
    const Motion after = refit_and_rebuild(scene, 0, 12, 0.18); // from 0.1333
    // Every frame of the span is where the span's profile puts it (the chart and the motion agree).
    const KeyedTiming& timing = after.timing();
    for (long n = 1; n < 36; ++n) {
        const double seconds = frame_time(n, 24.0);
        const double s = evaluate(timing.span_profile(0), seconds / 1.5).s * 0.4;
        EXPECT_NEAR(after.at_frame(n, 24.0).s, s, 1e-12) << "frame " << n;
    }
    // Ease: the frames before the dragged one moved forward with it, monotone in time.
    for (long n = 1; n < 36; ++n)
        EXPECT_LT(after.at_frame(n - 1, 24.0).s, after.at_frame(n, 24.0).s);
    EXPECT_GT(after.at_frame(6, 24.0).s, 0.4 * 6.0 / 36.0);
}

TEST(SpanRefit, XHandlesStayAndTheFreeHandleBesideASmoothKeyMovesAlone) {
    Scene scene = scene_with(bezier(0.3, 0.2, 0.6, 0.8), true);
    scene.motion.spans[1] = bezier(0.25, 0.3, 0.75, 1.0);
    const Motion before(scene);
    SpanRefit r;
    const Motion after = refit_and_rebuild(scene, 0, 20, 0.3, &r);
    EXPECT_NEAR(after.at_frame(20, 24.0).s, 0.3, 1e-12);
    EXPECT_EQ(r.profile.cubic_bezier.x1, 0.3);
    EXPECT_EQ(r.profile.cubic_bezier.x2, 0.6);
    EXPECT_EQ(r.profile.cubic_bezier.y2, 0.8) << "key 1 is smooth: its handle is smoothing's";
    EXPECT_NE(r.profile.cubic_bezier.y1, 0.2);
    EXPECT_FALSE(after.timing().speeds(1).jump) << "key 1 stays smooth";
}

TEST(SpanRefit, RefusesWhatCannotBeDragged) {
    Scene scene = scene_with(TimingFunction{});
    const Motion motion(scene);
    const double t_in = frame_time(10, 24.0) / 4.0;
    EXPECT_FALSE(refit_span(motion.timing(), 2, t_in, 0.2)) << "no span 2";
    EXPECT_FALSE(refit_span(motion.timing(), 1, t_in, 0.2)) << "frame 10 is in span 0";
    EXPECT_FALSE(refit_span(motion.timing(), 0, 0.0, 0.2)) << "a key, not an in-between";
    EXPECT_FALSE(refit_span(motion.timing(), 0, t_in, std::nan("")));
    Scene rest = scene;
    rest.motion.keys[1].place = KeyPlace::at_fraction(0.0);
    const Expected<SpanRefit> r = refit_span(Motion(rest).timing(), 0, t_in, 0.2);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().field, "spans/0");
    EXPECT_NE(r.error().message.find("rest"), std::string::npos);
    // Both keys of span 1 smooth: key 1 is, and the last key is never smoothed (free).
    Scene both = scene_with(bezier(0.3, 0.2, 0.6, 0.8), true);
    both.motion.keys.insert(both.motion.keys.begin() + 2, {3.0, KeyPlace::at_fraction(0.7), true});
    both.motion.spans.push_back(TimingFunction{});
    ASSERT_TRUE(validate(both).is_ok());
    EXPECT_FALSE(refit_span(Motion(both).timing(), 1, frame_time(50, 24.0) / 4.0, 0.5));
}

TEST(SpanRefit, TooFarIsClampedToTheHandleLimitAndSaysSo) {
    Scene scene = scene_with(TimingFunction{});
    const Motion motion(scene);
    // Frame 1 of 36 asked to be at the far key's place: |y| would exceed max_bezier_y.
    Expected<SpanRefit> r = refit_span(motion.timing(), 0, frame_time(1, 24.0) / 4.0, 0.4);
    ASSERT_TRUE(r);
    EXPECT_FALSE(r->clamped) << "reachable";
    r = refit_span(motion.timing(), 0, frame_time(1, 24.0) / 4.0, 1e6);
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->clamped);
    EXPECT_LE(std::abs(r->profile.cubic_bezier.y1), max_bezier_y);
    EXPECT_LE(std::abs(r->profile.cubic_bezier.y2), max_bezier_y);
}

} // namespace
} // namespace mp
