// Frame spacing: every mark is the playback evaluator's sample at that frame, bitwise; the last
// frame is the path's end; keys mark their nearest frame; onion frames are the neighbours.
#include "core/frame_spacing.hpp"

#include <gtest/gtest.h>

namespace mp {
namespace {

// Asymmetric, away from the origin, three keys with different profiles.
Scene keyed_scene(double duration, double fps) {
    Scene s;
    s.curve.kind = CurveKind::catmull_rom;
    s.curve.points = {{112, 318}, {243, 407}, {395, 288}, {521, 371}, {587, 196}};
    s.motion.fps = fps;
    s.motion.keys = {{0.0, KeyPlace::at_fraction(0.0), false},
                     {duration * 0.37, KeyPlace::at_fraction(0.61), false},
                     {duration, KeyPlace::at_fraction(1.0), false}};
    s.motion.spans.assign(2, TimingFunction{});
    s.motion.spans[1].kind = ProfileKind::trapezoid;
    return s;
}

TEST(FrameSpacing, EachMarkIsTheMotionAtItsFrameTimeExactly) {
    const Scene scene = keyed_scene(4.0, 24.0);
    ASSERT_TRUE(validate(scene).is_ok());
    const Motion motion(scene);
    const FrameSpacing spacing = frame_spacing(motion, 24.0);
    ASSERT_EQ(spacing.step, 1);
    ASSERT_EQ(spacing.marks.size(), 97u); // frames 0 .. 96
    for (const FrameMark& m : spacing.marks) {
        const MotionSample want = motion.at(frame_time(m.frame, 24.0) / motion.duration());
        EXPECT_EQ(m.seconds, frame_time(m.frame, 24.0));
        EXPECT_EQ(m.sample.t, want.t) << "frame " << m.frame;
        EXPECT_EQ(m.sample.position.x, want.position.x) << "frame " << m.frame;
        EXPECT_EQ(m.sample.position.y, want.position.y) << "frame " << m.frame;
        EXPECT_DOUBLE_EQ(m.speed, want.v * motion.length() / motion.duration());
    }
    const glm::dvec2 end = motion.curve().last_point();
    EXPECT_EQ(end, glm::dvec2(587, 196));
    EXPECT_EQ(spacing.marks.back().sample.position.x, end.x);
    EXPECT_EQ(spacing.marks.back().sample.position.y, end.y);
    EXPECT_EQ(spacing.marks.front().sample.position.x, 112.0);
    EXPECT_EQ(spacing.marks.front().sample.position.y, 318.0);
}

TEST(FrameSpacing, LastFrameFollowsTheFrameRuleWhenDurationIsNotWholeFrames) {
    // 0.7 s at 30 fps has its frame 21 at exactly 0.7 s (scene.hpp), so the last mark is the end.
    const Scene scene = keyed_scene(0.7, 30.0);
    const Motion motion(scene);
    const FrameSpacing spacing = frame_spacing(motion, 30.0);
    ASSERT_EQ(spacing.marks.back().frame, 21);
    EXPECT_EQ(spacing.marks.back().sample.t, 1.0);
    // 1.01 s at 24 fps: the last frame is 24 (1.0 s), short of the end.
    const Motion short_motion(keyed_scene(1.01, 24.0));
    EXPECT_EQ(frame_spacing(short_motion, 24.0).marks.back().frame, 24);
}

TEST(FrameSpacing, OnTwosAndThreesKeepEveryStepthFrame) {
    const Motion motion(keyed_scene(4.0, 24.0));
    const FrameSpacing twos = frame_spacing(motion, 24.0, 2);
    ASSERT_EQ(twos.marks.size(), 49u);
    for (std::size_t i = 0; i < twos.marks.size(); ++i)
        EXPECT_EQ(twos.marks[i].frame, static_cast<long>(2 * i));
    const FrameSpacing threes = frame_spacing(motion, 24.0, 3);
    ASSERT_EQ(threes.marks.size(), 33u);
    EXPECT_EQ(threes.marks.back().frame, 96);
    EXPECT_EQ(threes.marks.back().sample.position,
              frame_spacing(motion, 24.0).marks.back().sample.position);
}

TEST(FrameSpacing, KeysMarkTheirNearestFrame) {
    const Motion motion(keyed_scene(4.0, 24.0)); // key 1 at 1.48 s = frame 35.52 -> 36
    const FrameSpacing spacing = frame_spacing(motion, 24.0);
    std::vector<long> keyed;
    for (const FrameMark& m : spacing.marks)
        if (m.key) keyed.push_back(m.frame);
    EXPECT_EQ(keyed, (std::vector<long>{0, 36, 96}));
    // On fives frames 36 and 96 are not shown; 35 and 95 are over half a frame from keys 1 and
    // 2: only key 0 has a mark.
    keyed.clear();
    for (const FrameMark& m : frame_spacing(motion, 24.0, 5).marks)
        if (m.key) keyed.push_back(m.frame);
    EXPECT_EQ(keyed, (std::vector<long>{0}));
}

TEST(FrameSpacing, MaxSpeedIsTheLargestMarkSpeed) {
    const Motion motion(keyed_scene(4.0, 24.0));
    const FrameSpacing spacing = frame_spacing(motion, 24.0);
    double top = 0.0;
    for (const FrameMark& m : spacing.marks)
        top = std::max(top, std::abs(m.speed));
    EXPECT_EQ(spacing.max_speed, top);
    EXPECT_GT(top, 0.0);
}

TEST(FrameSpacing, HugeFrameCountsRaiseTheStep) {
    Scene scene = keyed_scene(1e5, 1000.0); // 10^8 frames
    const Motion motion(scene);
    const FrameSpacing spacing = frame_spacing(motion, 1000.0, 2);
    EXPECT_LE(static_cast<long>(spacing.marks.size()), max_frame_marks);
    EXPECT_EQ(spacing.step % 2, 0);
    EXPECT_EQ(spacing.marks[1].frame, spacing.step);
    const SpanChart chart = span_chart(motion, 0, 1000.0, 2);
    EXPECT_LE(static_cast<long>(chart.ticks.size()), max_frame_marks);
    EXPECT_EQ(chart.step % 2, 0);
    EXPECT_GT(chart.ticks.size(), 100u);
}

TEST(FrameSpacing, FrameOnStepRoundsDownToAMultiple) {
    EXPECT_EQ(frame_on_step(0.0, 24.0, 2), 0);
    EXPECT_EQ(frame_on_step(-1.0, 24.0, 2), 0);
    EXPECT_EQ(frame_on_step(frame_time(13, 24.0), 24.0, 1), 13);
    EXPECT_EQ(frame_on_step(frame_time(13, 24.0), 24.0, 2), 12);
    EXPECT_EQ(frame_on_step(frame_time(14, 24.0), 24.0, 2), 14);
    EXPECT_EQ(frame_on_step(frame_time(14, 24.0), 24.0, 3), 12);
    EXPECT_EQ(frame_on_step(0.7, 30.0, 1), 21); // the frame rule, not floor(0.7 * 30) = 20
}

TEST(FrameSpacing, SpanChartTicksAreTheMotionsPlacesAtTheInBetweens) {
    const Motion motion(keyed_scene(4.0, 24.0)); // key 1 at 1.48 s = frame 35.52, place 0.61
    const SpanChart first = span_chart(motion, 0, 24.0);
    ASSERT_EQ(first.ticks.size(), 35u); // frames 1 .. 35
    EXPECT_EQ(first.ticks.front().frame, 1);
    EXPECT_EQ(first.ticks.back().frame, 35);
    EXPECT_EQ(first.p1, 0.61);
    for (const ChartTick& tick : first.ticks) {
        EXPECT_EQ(tick.place, motion.at_frame(tick.frame, 24.0).s) << "frame " << tick.frame;
        EXPECT_DOUBLE_EQ(tick.local, tick.place / 0.61);
        EXPECT_GT(tick.local, 0.0);
        EXPECT_LT(tick.local, 1.0);
    }
    const SpanChart second = span_chart(motion, 1, 24.0, 2); // frames 36, 38, .., 94
    ASSERT_EQ(second.ticks.size(), 30u);
    EXPECT_EQ(second.ticks.front().frame, 36);
    EXPECT_EQ(second.ticks.back().frame, 94);
    EXPECT_NEAR(second.ticks.front().local, (motion.at_frame(36, 24.0).s - 0.61) / (1.0 - 0.61),
                1e-15);
}

TEST(FrameSpacing, OnionFramesAreTheNeighboursInsideTheMotion) {
    const std::vector<OnionFrame> f = onion_frames(10, 3, 2, 14);
    ASSERT_EQ(f.size(), 5u); // 8, 12, 6, 14, 4 (16 is past the end)
    EXPECT_EQ(f[0].frame, 8);
    EXPECT_EQ(f[0].distance, -1);
    EXPECT_EQ(f[1].frame, 12);
    EXPECT_EQ(f[1].distance, 1);
    EXPECT_EQ(f[4].frame, 4);
    EXPECT_EQ(f[4].distance, -3);
    EXPECT_TRUE(onion_frames(0, 0, 1, 10).empty());
    EXPECT_EQ(onion_frames(0, 2, 1, 10).size(), 2u);
}

} // namespace
} // namespace mp
