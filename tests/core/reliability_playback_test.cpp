// Long playback (issue 5): 10^7 frames at 60 frames per second (46 hours of looping) must stay
// finite and on the path. The test plays the way the editor does, taking the elapsed time as
// frame * dt (never summing dt), and checks every frame against the normalized time derived
// independently here from the elapsed time modulo the duration. A player that accumulated time,
// or reduced it with too little precision, drifts by ~1e-4 s by the end and fails.
#include "core/motion.hpp"
#include "core/scene.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <cstdint>

namespace {

using glm::dvec2;
using Playback = mp::Motion::Playback;

constexpr std::int64_t frame_count = 10'000'000;
constexpr double frame_step = 1.0 / 60.0; // seconds
// Every this many frames the sample is also compared in full with at(t) (positions, s, v); the
// other frames compare t and check that the position is the curve's point at the sample's
// parameter, which is what keeps the whole run to a few seconds.
constexpr std::int64_t full_check_stride = 997;

mp::Scene playback_scene() {
    mp::Scene scene;
    scene.curve.kind = mp::CurveKind::catmull_rom;
    scene.curve.points = {{1.5, -2.0}, {4.0, 3.25}, {9.0, 2.0}, {7.5, -4.0}, {12.0, -1.0}};
    scene.motion.spans.front().kind = mp::ProfileKind::sine_constant;
    scene.motion.spans.front().sine_constant = {0.25, 0.7};
    // Not a whole number of frames, so the loop seam falls between frames at varying offsets.
    scene.motion.set_duration(2.7);
    return scene;
}

// The normalized time the player should show `seconds` after the start.
double expected_t(double seconds, double duration, Playback mode) {
    switch (mode) {
    case Playback::once:
        return std::min(seconds / duration, 1.0);
    case Playback::loop:
        return std::fmod(seconds, duration) / duration;
    case Playback::ping_pong: {
        const double phase = std::fmod(seconds, 2.0 * duration);
        return phase <= duration ? phase / duration : (2.0 * duration - phase) / duration;
    }
    }
    return 0.0;
}

// The t of a sample and the one derived here may differ by the rounding of two different but
// equally exact reductions: far below a frame (1 / (60 * 2.7) = 6e-3 in t).
constexpr double t_tolerance = 1e-12;

void play(Playback mode) {
    const mp::Motion motion(playback_scene());
    const double duration = motion.duration();
    const double length = motion.length();
    const mp::MotionSample start = motion.at(0.0), end = motion.at(1.0);
    std::int64_t full_checks = 0;
    for (std::int64_t frame = 0; frame <= frame_count; ++frame) {
        const double seconds = static_cast<double>(frame) * frame_step;
        const mp::MotionSample m = motion.at_time(seconds, mode);
        const double t = expected_t(seconds, duration, mode);
        // At the loop seam either end is right: t = 1 - tiny and t = 0 are the same instant.
        const bool at_seam = mode == Playback::loop && (t < t_tolerance || t > 1.0 - t_tolerance);
        if (!(std::abs(m.t - t) <= t_tolerance || (at_seam && (m.t == 0.0 || m.t == 1.0)))) {
            FAIL() << "frame " << frame << " (" << seconds << " s): t = " << m.t << ", expected "
                   << t;
        }
        if (m.param.segment < 0 || m.param.segment >= motion.curve().segment_count() ||
            !(m.param.u >= 0.0 && m.param.u <= 1.0) ||
            m.position != motion.curve().position(m.param)) {
            FAIL() << "frame " << frame << ": the position is not on the curve";
        }
        if (frame % full_check_stride == 0 || frame == frame_count) {
            ++full_checks;
            const mp::MotionSample want =
                at_seam && m.t != t ? (m.t == 0.0 ? start : end) : motion.at(t);
            ASSERT_TRUE(std::isfinite(m.position.x) && std::isfinite(m.position.y));
            ASSERT_LE(glm::length(m.position - want.position), 1e-9 * length)
                << "frame " << frame << " (" << seconds << " s)";
            ASSERT_NEAR(m.s, want.s, 1e-11) << "frame " << frame;
            ASSERT_NEAR(m.v, want.v, 1e-9) << "frame " << frame;
            ASSERT_NEAR(motion.arc_length().distance_at_param(m.param), m.s * length,
                        1e-12 * length)
                << "frame " << frame;
        }
    }
    EXPECT_GT(full_checks, frame_count / full_check_stride);
}

TEST(ReliabilityPlayback, TenMillionLoopingFramesStayOnThePath) {
    play(Playback::loop);
}

TEST(ReliabilityPlayback, TenMillionPingPongFramesStayOnThePath) {
    play(Playback::ping_pong);
}

TEST(ReliabilityPlayback, OncePlaybackHoldsTheEndsBitwise) {
    const mp::Motion motion(playback_scene());
    const dvec2 first = motion.curve().first_point(), last = motion.curve().last_point();
    EXPECT_EQ(motion.at_time(0.0, Playback::once).position, first);
    EXPECT_EQ(motion.at_time(-5.0, Playback::once).position, first);
    EXPECT_EQ(motion.at_time(motion.duration(), Playback::once).position, last);
    EXPECT_EQ(
        motion.at_time(static_cast<double>(frame_count) * frame_step, Playback::once).position,
        last);
    // Ping-pong turns on the last point and comes back to the first.
    EXPECT_EQ(motion.at_time(motion.duration(), Playback::ping_pong).position, last);
    EXPECT_EQ(motion.at_time(2.0 * motion.duration(), Playback::ping_pong).position, first);
}

TEST(ReliabilityPlayback, LoopSeamIsEitherEnd) {
    // Whole periods, a power of two of them so that the product is exact: one of the two ends.
    const mp::Motion motion(playback_scene());
    const dvec2 first = motion.curve().first_point(), last = motion.curve().last_point();
    for (double periods : {1.0, 2.0, 1024.0, 1048576.0}) {
        const dvec2 p = motion.at_time(periods * motion.duration(), Playback::loop).position;
        EXPECT_TRUE(p == first || p == last) << periods << " periods";
    }
}

} // namespace
