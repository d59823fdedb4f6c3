// Playback time is derived from the clock, never accumulated.
#include "ui/playback.hpp"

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
