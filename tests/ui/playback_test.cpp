// Playback time is derived from the clock, never accumulated.
#include "ui/playback.hpp"

#include "ui/editor_model.hpp"

#include "core/motion.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>

namespace mp {
namespace {

TEST(Playback, TimeIsElapsedClockTimesSpeed) {
    Playback p;
    EXPECT_EQ(p.time(5.0), 0.0);
    p.play(10.0);
    EXPECT_DOUBLE_EQ(p.time(12.5), 2.5);
    p.set_speed(2.0, 12.5);
    EXPECT_DOUBLE_EQ(p.time(13.0), 3.5) << "speed changes re-anchor without a jump";
    p.pause(13.0);
    EXPECT_DOUBLE_EQ(p.time(50.0), 3.5);
    p.play(60.0);
    EXPECT_DOUBLE_EQ(p.time(61.0), 5.5);
    p.rewind(61.0);
    EXPECT_TRUE(p.playing());
    EXPECT_DOUBLE_EQ(p.time(62.0), 2.0);
}

TEST(Playback, SpeedIsClampedAndNaNIgnored) {
    Playback p;
    EXPECT_EQ(p.set_speed(100.0, 0.0), Playback::max_speed);
    EXPECT_EQ(p.set_speed(0.0, 0.0), Playback::min_speed);
    EXPECT_EQ(p.set_speed(std::nan(""), 0.0), Playback::min_speed);
}

TEST(Playback, OnceStopsAtTheEndAndPlayStartsOver) {
    Playback p;
    p.set_mode(Motion::Playback::once);
    p.play(0.0);
    p.update(2.0, 3.0);
    EXPECT_TRUE(p.playing());
    p.update(3.2, 3.0);
    EXPECT_FALSE(p.playing());
    EXPECT_EQ(p.time(10.0), 3.0);
    p.play(10.0);
    EXPECT_DOUBLE_EQ(p.time(10.5), 0.5);
}

// Ten million 60 Hz frames of looping: the time is computed, not summed, so it is exact, and
// the ball is still on the path.
TEST(Playback, LongLoopingStaysExactAndOnThePath) {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    scene.curve.points = {{10.0, 5.0}, {110.0, 5.0}};
    scene.motion.set_duration(3.0);
    const Motion motion(scene);
    Playback p;
    p.play(0.0);
    const double frames = 1e7;
    const double now = frames / 60.0;
    EXPECT_DOUBLE_EQ(p.time(now), now);
    for (double f : {frames - 2.0, frames - 1.0, frames}) {
        const MotionSample s = motion.at_time(p.time(f / 60.0), Motion::Playback::loop);
        ASSERT_TRUE(std::isfinite(s.position.x) && std::isfinite(s.position.y));
        EXPECT_NEAR(s.position.y, 5.0, 1e-9);
        EXPECT_GE(s.position.x, 10.0 - 1e-9);
        EXPECT_LE(s.position.x, 110.0 + 1e-9);
        EXPECT_GE(s.t, 0.0);
        EXPECT_LE(s.t, 1.0);
    }
}

} // namespace
} // namespace mp

namespace mp {
namespace {

// On twos: the ball shows frames 0, 2, 4, ... only, each exactly where Motion::at_frame puts it,
// in loop and ping-pong too; off (step 0) it shows the clock's time.
TEST(PlaybackOnTwos, ShowsEverySecondFrameExactly) {
    Scene scene;
    scene.curve.kind = CurveKind::catmull_rom;
    scene.curve.points = {{112, 318}, {243, 407}, {395, 288}, {521, 371}};
    scene.motion.set_duration(2.0); // 48 frames at 24 fps
    const Motion motion(scene);
    const double fps = scene.motion.fps, d = motion.duration();
    Playback p;
    p.set_frame_step(2);
    EXPECT_EQ(p.frame_step(), 2);
    p.play(100.0);
    for (const double elapsed : {0.0, 0.03, 1.0 / 24.0, 0.0834, 0.125, 0.99, 1.999, 2.01, 3.3}) {
        const double shown = p.shown_seconds(100.0 + elapsed, d, fps);
        const long wrapped = last_frame_of(std::fmod(elapsed, d), fps);
        EXPECT_EQ(shown, frame_time(wrapped - wrapped % 2, fps)) << "elapsed " << elapsed;
        const long frame = std::lround(shown * fps);
        EXPECT_EQ(frame % 2, 0);
        EXPECT_EQ(motion.at_time(shown, Motion::Playback::once).position,
                  motion.at_frame(frame, fps).position);
    }
    // Exactly on an odd frame's time: the even frame before it (a clock started at 0, so the
    // elapsed time is the frame time itself, not a difference of rounded clock readings).
    Playback exact;
    exact.set_frame_step(2);
    exact.play(0.0);
    EXPECT_EQ(exact.shown_seconds(frame_time(13, fps), d, fps), frame_time(12, fps));
    EXPECT_EQ(exact.shown_seconds(frame_time(14, fps), d, fps), frame_time(14, fps));
    // Threes, ping-pong: 2.5 s is 0.5 s back from the end, 1.5 s = frame 36.
    p.set_frame_step(3);
    p.set_mode(Motion::Playback::ping_pong);
    EXPECT_EQ(p.shown_seconds(102.5, d, fps), frame_time(36, fps));
    EXPECT_EQ(p.shown_seconds(102.55, d, fps), frame_time(33, fps)); // 1.45 s = frame 34.8
    // Off: the clock's time, wrapped.
    p.set_frame_step(0);
    p.set_mode(Motion::Playback::loop);
    EXPECT_EQ(p.shown_seconds(100.3, d, fps), p.time(100.3));
    EXPECT_EQ(p.shown_seconds(102.3, d, fps), std::fmod(p.time(102.3), d));
    p.set_frame_step(9);
    EXPECT_EQ(p.frame_step(), Playback::max_frame_step);
}

TEST(PlaybackOnTwos, WrappedTimeIsWhatAtTimeShows) {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    scene.curve.points = {{10, 5}, {110, 45}};
    scene.motion.set_duration(3.0);
    const Motion motion(scene);
    for (const Motion::Playback mode :
         {Motion::Playback::once, Motion::Playback::loop, Motion::Playback::ping_pong})
        for (const double s : {-4.0, 0.0, 1.2, 3.0, 4.7, 6.0, 8.9, 1e7 + 0.3})
            EXPECT_EQ(motion.at(wrapped_time(s, 3.0, mode) / 3.0).position,
                      motion.at_time(s, mode).position)
                << "mode " << int(mode) << " s " << s;
}

// The model's ball on twos: each frame it draws is Motion::at_frame of an even frame, bitwise.
TEST(PlaybackOnTwos, TheModelDrawsTheBallAtEvenFramesOnly) {
    Scene scene;
    scene.curve.kind = CurveKind::catmull_rom;
    scene.curve.points = {{112, 318}, {243, 407}, {395, 288}, {521, 371}};
    scene.motion.set_duration(2.0);
    EditorModel model;
    model.document().reset(scene, {});
    model.rebuild();
    ASSERT_NE(model.motion(), nullptr);
    const Motion& motion = *model.motion();
    model.playback().set_frame_step(2);
    model.playback().play(5.0);
    long previous = -1;
    int changes = 0;
    for (int i = 0; i <= 150; ++i) { // 2.5 s at 60 Hz: through the loop's seam
        model.advance(5.0 + i / 60.0);
        const long frame = std::lround(model.shown_time() * 24.0);
        ASSERT_EQ(frame % 2, 0) << "display frame " << i;
        EXPECT_EQ(model.sample().position, motion.at_frame(frame, 24.0).position);
        if (frame != previous) ++changes;
        previous = frame;
    }
    EXPECT_GE(changes, 30) << "the ball moves on, every second frame";
}

} // namespace
} // namespace mp
