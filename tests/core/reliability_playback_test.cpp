// Long playback (issue 5): 10^7 frames at 60 frames per second (46 hours of looping) must stay
// finite and on the path. The test plays the way the editor does, taking the elapsed time as
// frame * dt (never summing dt), and checks every frame against the normalized time derived here
// independently of the implementation (issue 12: it used to repeat the implementation's own
// fmod): the duration is a dyadic 87/32 s and a frame is 1/60 s, so the exact t of frame n is the
// integer (32 n mod 5220) / 5220, computed without floating point. A player that accumulated
// time, or reduced it with too little precision, drifts by ~1e-4 s by the end and fails.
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
// other frames compare t, and s with the profile evaluated at the exact t, which is what keeps
// the whole run to a few seconds.
constexpr std::int64_t full_check_stride = 997;

constexpr std::int64_t duration_32nds = 87;          // 2.71875 s
constexpr std::int64_t period = 60 * duration_32nds; // one duration in units of 1/(60*32) s

mp::Scene playback_scene() {
    mp::Scene scene;
    scene.curve.kind = mp::CurveKind::catmull_rom;
    scene.curve.points = {{1.5, -2.0}, {4.0, 3.25}, {9.0, 2.0}, {7.5, -4.0}, {12.0, -1.0}};
    scene.motion.spans.front().kind = mp::ProfileKind::sine_constant;
    scene.motion.spans.front().sine_constant = {0.25, 0.7};
    // 163.125 frames: not a whole number, so the loop seam falls between frames at varying
    // offsets; exactly representable, so the reference below is exact.
    scene.motion.set_duration(duration_32nds / 32.0);
    return scene;
}

// The normalized time the player should show at `frame`, exactly, as a fraction num / period:
// frame / 60 seconds is 32 frame / (60 * 32), and the duration is period / (60 * 32).
struct ExactT {
    std::int64_t num;
    double value() const { return static_cast<double>(num) / static_cast<double>(period); }
};
ExactT expected_t(std::int64_t frame, Playback mode) {
    const std::int64_t elapsed = 32 * frame;
    switch (mode) {
    case Playback::once:
        return {std::min(elapsed, period)};
    case Playback::loop:
        return {elapsed % period};
    case Playback::ping_pong: {
        const std::int64_t phase = elapsed % (2 * period);
        return {phase <= period ? phase : 2 * period - phase};
    }
    }
    return {0};
}

// The t of a sample and the one derived here may differ by the rounding of two different but
// equally exact reductions: far below a frame (1 / 163.125 = 6e-3 in t). The elapsed time the
// player gets, frame * (1.0 / 60), is itself off by up to 2e-11 s after 46 hours.
constexpr double t_tolerance = 1e-10;

void play(Playback mode) {
    const mp::Motion motion(playback_scene());
    const double length = motion.length();
    const mp::TimingFunction timing = playback_scene().motion.spans.front();
    const mp::MotionSample start = motion.at(0.0), end = motion.at(1.0);
    std::int64_t full_checks = 0;
    for (std::int64_t frame = 0; frame <= frame_count; ++frame) {
        const double seconds = static_cast<double>(frame) * frame_step;
        const mp::MotionSample m = motion.at_time(seconds, mode);
        const ExactT exact = expected_t(frame, mode);
        const double t = exact.value();
        // At the loop seam either end is right: t = 1 - tiny and t = 0 are the same instant.
        const bool at_seam = mode == Playback::loop && exact.num == 0;
        if (!(std::abs(m.t - t) <= t_tolerance || (at_seam && (m.t == 0.0 || m.t == 1.0)))) {
            FAIL() << "frame " << frame << " (" << seconds << " s): t = " << m.t << ", expected "
                   << t;
        }
        // s is the profile's at the exact time (or at the other end at the seam).
        const double want_s = at_seam && m.t == 1.0 ? 1.0 : mp::evaluate(timing, t).s;
        if (!(std::abs(m.s - want_s) <= 1e-9) || !std::isfinite(m.position.x) ||
            !std::isfinite(m.position.y)) {
            FAIL() << "frame " << frame << ": s = " << m.s << ", the profile gives " << want_s;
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
