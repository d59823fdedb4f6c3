// The motion (eq. 1 and the five steps): positions against hand-computed points on straight
// paths, exact arrival, clamping, playback time, the fixed-step stepper, degenerate scenes.
#include "core/motion.hpp"
#include "io/scene_file.hpp"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <string>

namespace mp {
namespace {

// A straight line from (100, 200) to (700, 500), length 600 * sqrt(1.25).
Scene line_scene(ProfileKind profile) {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    scene.curve.points = {{100.0, 200.0}, {700.0, 500.0}};
    scene.motion.spans.front().kind = profile;
    scene.motion.set_duration(2.5);
    return scene;
}

// Two straight segments of lengths 300 and 100: (50, 40) -> (350, 40) -> (350, 140).
Scene elbow_scene(ProfileKind profile) {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    scene.curve.points = {{50.0, 40.0}, {350.0, 40.0}, {350.0, 140.0}};
    scene.motion.spans.front().kind = profile;
    return scene;
}

TEST(Motion, LinearProfileOnALineMovesAtConstantSpeed) {
    const Motion motion(line_scene(ProfileKind::linear));
    const double length = 600.0 * std::sqrt(1.25);
    EXPECT_NEAR(motion.length(), length, 1e-12 * length);
    for (int i = 0; i <= 64; ++i) {
        const double t = i / 64.0;
        const MotionSample m = motion.at(t);
        EXPECT_EQ(m.t, t);
        EXPECT_EQ(m.s, t);
        EXPECT_EQ(m.v, 1.0);
        EXPECT_NEAR(m.param.u, t, 1e-14);
        EXPECT_NEAR(m.position.x, 100.0 + 600.0 * t, 1e-12);
        EXPECT_NEAR(m.position.y, 200.0 + 300.0 * t, 1e-12);
    }
}

TEST(Motion, SineProfileOnAnElbowFollowsTheDistance) {
    // Step 2: the ball is s(t) * 400 along the elbow; past 300 it is on the vertical leg.
    const Motion motion(elbow_scene(ProfileKind::sine));
    ASSERT_NEAR(motion.length(), 400.0, 1e-12);
    for (int i = 0; i <= 100; ++i) {
        const double t = i / 100.0;
        const double d = 400.0 * (1.0 - std::cos(std::numbers::pi * t)) / 2.0; // eq. 2
        const glm::dvec2 expected =
            d <= 300.0 ? glm::dvec2(50.0 + d, 40.0) : glm::dvec2(350.0, 40.0 + (d - 300.0));
        const MotionSample m = motion.at(t);
        EXPECT_NEAR(m.position.x, expected.x, 1e-10) << "t = " << t;
        EXPECT_NEAR(m.position.y, expected.y, 1e-10) << "t = " << t;
        EXPECT_EQ(m.param.segment, d < 300.0 - 1e-9 ? 0 : (d > 300.0 + 1e-9 ? 1 : m.param.segment));
        EXPECT_EQ(m.v, sine_ease(t).v);
    }
}

TEST(Motion, EveryShippedSceneStartsAndArrivesExactly) {
    const std::filesystem::path dir =
        std::filesystem::path(MOTIONPATH_SOURCE_DIR) / "assets" / "scenes";
    int scenes = 0;
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        const Expected<Scene> scene = read_scene_file(entry.path());
        ASSERT_TRUE(scene) << scene.error().describe();
        for (ArcLengthMethod method : {ArcLengthMethod::exact, ArcLengthMethod::table}) {
            Scene s = *scene;
            s.motion.arc_length = {method, 0.25}; // a coarse table: the paper's ball stopped short
            const Motion motion(s);
            EXPECT_EQ(motion.at(0.0).position, motion.curve().first_point()) << entry.path();
            EXPECT_EQ(motion.at(1.0).position, motion.curve().last_point()) << entry.path();
            EXPECT_EQ(motion.at(1.0).position, s.curve.kind == CurveKind::bezier
                                                   ? s.curve.points[3 * (s.curve.points.size() / 3)]
                                                   : s.curve.points.back());
            EXPECT_EQ(motion.at(1.0).param.global(), motion.curve().segment_count());
        }
        ++scenes;
    }
    EXPECT_GE(scenes, 5);
}

TEST(Motion, PositionIsAtTheTimedDistanceAlongTheCurve) {
    const Expected<Scene> scene =
        read_scene_file(std::filesystem::path(MOTIONPATH_SOURCE_DIR) / "assets/scenes/demo.json");
    ASSERT_TRUE(scene) << scene.error().describe();
    const Motion motion(*scene);
    const double length = motion.length();
    double previous = 0.0;
    for (int i = 0; i <= 500; ++i) {
        const double t = i / 500.0;
        const MotionSample m = motion.at(t);
        EXPECT_EQ(m.s, evaluate(motion.timing(), t).s);
        EXPECT_NEAR(motion.arc_length().distance_at_param(m.param), m.s * length, 1e-12 * length)
            << "t = " << t;
        EXPECT_EQ(m.position, motion.curve().position(m.param));
        EXPECT_GE(m.param.global(), previous);
        previous = m.param.global();
    }
}

TEST(Motion, TimeIsClamped) {
    const Motion motion(elbow_scene(ProfileKind::sine));
    EXPECT_EQ(motion.at(-2.0).position, motion.at(0.0).position);
    EXPECT_EQ(motion.at(3.0).position, motion.at(1.0).position);
    EXPECT_EQ(motion.at(std::numeric_limits<double>::quiet_NaN()).position,
              motion.at(0.0).position);
    EXPECT_EQ(motion.at(-2.0).t, 0.0);
    EXPECT_EQ(motion.at(3.0).t, 1.0);
}

TEST(Motion, PlaybackTimeOnceLoopAndPingPong) {
    const Motion motion(line_scene(ProfileKind::linear)); // duration 2.5 s, s = t
    using P = Motion::Playback;
    EXPECT_DOUBLE_EQ(motion.at_time(1.25, P::once).t, 0.5);
    EXPECT_EQ(motion.at_time(7.0, P::once).t, 1.0);
    EXPECT_EQ(motion.at_time(-1.0, P::once).t, 0.0);
    EXPECT_DOUBLE_EQ(motion.at_time(2.5 + 0.625, P::loop).t, 0.25);
    EXPECT_DOUBLE_EQ(motion.at_time(-0.625, P::loop).t, 0.75); // before the start: wraps
    EXPECT_DOUBLE_EQ(motion.at_time(2.5 + 0.625, P::ping_pong).t, 0.75);
    EXPECT_DOUBLE_EQ(motion.at_time(5.0 + 0.625, P::ping_pong).t, 0.25);
    EXPECT_EQ(motion.at_time(2.5, P::ping_pong).position, motion.curve().last_point());
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(motion.at_time(inf, P::once).position, motion.curve().last_point());
    EXPECT_EQ(motion.at_time(-inf, P::loop).position, motion.curve().first_point());
    EXPECT_EQ(motion.at_time(std::nan(""), P::ping_pong).position, motion.curve().first_point());
}

TEST(Motion, LongLoopingPlaybackIsDerivedNotAccumulated) {
    // Ten million frames at 60 Hz: t comes from frame / 60 modulo the duration each time.
    const Motion motion(elbow_scene(ProfileKind::sine));
    const double d = motion.duration();
    for (long frame = 0; frame <= 10'000'000; frame += 9973) {
        const double seconds = static_cast<double>(frame) / 60.0;
        const MotionSample m = motion.at_time(seconds, Motion::Playback::loop);
        ASSERT_NEAR(m.t, std::fmod(seconds, d) / d, 1e-12) << "frame " << frame;
        ASSERT_TRUE(std::isfinite(m.position.x) && std::isfinite(m.position.y));
        ASSERT_EQ(m.position, motion.curve().position(m.param));
    }
}

TEST(MotionStepper, StepsAreIOverNAndTheLastIsExactlyOne) {
    const Motion motion(elbow_scene(ProfileKind::trapezoid));
    for (int steps : {1, 3, 7, 10, 1000}) {
        MotionStepper stepper(motion, steps);
        int i = 0;
        MotionSample last;
        while (!stepper.done()) {
            last = stepper.next();
            EXPECT_EQ(last.t, i == steps ? 1.0 : static_cast<double>(i) / steps);
            EXPECT_EQ(last.position, motion.at(last.t).position);
            ++i;
        }
        EXPECT_EQ(i, steps + 1);
        EXPECT_EQ(last.t, 1.0);
        EXPECT_EQ(last.position, glm::dvec2(350.0, 140.0)); // bitwise: the ball arrives
    }
}

TEST(MotionStepper, DistanceTravelledPerStepIsVelocityTimesStep) {
    // eq. 1 (read as distance = v(t) * Δt): on a straight line the step's distance over L is
    // s(t + Δt) - s(t) = v(t) Δt + O(Δt^2), so the error shrinks with the square of the step.
    const Motion motion(line_scene(ProfileKind::sine));
    double worst_coarse = 0.0, worst_fine = 0.0;
    for (auto [steps, worst] : {std::pair{100, &worst_coarse}, std::pair{1000, &worst_fine}}) {
        MotionStepper stepper(motion, steps);
        MotionSample previous = stepper.next();
        while (!stepper.done()) {
            const MotionSample m = stepper.next();
            const double travelled = glm::length(m.position - previous.position) / motion.length();
            *worst = std::max(*worst, std::fabs(travelled - previous.v * (m.t - previous.t)));
            previous = m;
        }
    }
    // Taylor: the remainder is at most max|s''| dt^2 / 2 = (pi^2 / 2) dt^2 / 2.
    const double bound = std::numbers::pi * std::numbers::pi / 4.0;
    EXPECT_LE(worst_coarse, bound * 1e-4 * (1 + 1e-6));
    EXPECT_GT(worst_coarse, 0.9 * bound * 1e-4); // and it is reached: the test can see the term
    EXPECT_LE(worst_fine, bound * 1e-6 * (1 + 1e-6));
}

TEST(Motion, DegenerateScenesAreDefined) {
    Scene none;
    none.curve.kind = CurveKind::linear;
    const Motion empty(none);
    EXPECT_EQ(empty.length(), 0.0);
    EXPECT_EQ(empty.at(0.5).position, glm::dvec2(0.0));

    Scene one = none;
    one.curve.points = {{12.5, -3.0}};
    const Motion single(one);
    for (double t : {0.0, 0.3, 1.0})
        EXPECT_EQ(single.at(t).position, glm::dvec2(12.5, -3.0));

    Scene still = none;
    still.curve.kind = CurveKind::catmull_rom;
    still.curve.points = {{7.0, 8.0}, {7.0, 8.0}, {7.0, 8.0}};
    const Motion stay(still);
    EXPECT_EQ(stay.length(), 0.0);
    for (double t : {0.0, 0.5, 1.0}) {
        const MotionSample m = stay.at(t);
        EXPECT_EQ(m.position, glm::dvec2(7.0, 8.0));
        EXPECT_TRUE(std::isfinite(m.v));
    }

    Scene short_bezier = none;
    short_bezier.curve.kind = CurveKind::bezier;
    short_bezier.curve.points = {{1.0, 2.0}, {3.0, 4.0}, {5.0, 1.0}};
    const Motion pending(short_bezier);
    EXPECT_EQ(pending.at(1.0).position, glm::dvec2(1.0, 2.0)); // no segment yet: stays put
}

// Dragging one point: the local update must give the motion a full rebuild gives, for every kind
// and every point (a wrong SegmentRange would leave a stale segment and show up here).
TEST(Motion, UpdatePointMatchesAFullRebuild) {
    for (CurveKind kind :
         {CurveKind::linear, CurveKind::catmull_rom, CurveKind::bezier, CurveKind::hermite}) {
        Scene scene;
        scene.curve.kind = kind;
        for (int i = 0; i < 7; ++i) {
            scene.curve.points.push_back({120.0 + 90.0 * i, 310.0 + 70.0 * std::sin(1.3 * i)});
            scene.curve.tangents.push_back({80.0 + 5.0 * i, -40.0 + 11.0 * i});
        }
        for (int moved = 0; moved < 7; ++moved) {
            Motion local(scene);
            Scene edited = scene;
            edited.curve.points[static_cast<std::size_t>(moved)] += glm::dvec2(13.0, -27.0);
            edited.curve.tangents[static_cast<std::size_t>(moved)] *= 1.5;
            local.update_point(edited, moved);
            const Motion full(edited);
            ASSERT_EQ(local.length(), full.length()) << to_string(kind) << " point " << moved;
            for (int i = 0; i <= 50; ++i) {
                const double t = i / 50.0;
                const MotionSample a = local.at(t);
                const MotionSample b = full.at(t);
                EXPECT_EQ(a.position.x, b.position.x) << to_string(kind) << " point " << moved;
                EXPECT_EQ(a.position.y, b.position.y) << to_string(kind) << " point " << moved;
            }
        }
    }
}

TEST(Motion, TheExactReferenceOfATableMotionFollowsAnUpdate) {
    // The table method's motion keeps an exact reference for exact_distance_at; a one-point
    // update must leave it as a full rebuild would, bitwise.
    Scene scene;
    scene.curve.kind = CurveKind::catmull_rom;
    for (int i = 0; i < 7; ++i)
        scene.curve.points.push_back({120.0 + 90.0 * i, 310.0 + 70.0 * std::sin(1.3 * i)});
    scene.motion.arc_length = {ArcLengthMethod::table, 0.1};
    for (int moved = 0; moved < 7; ++moved) {
        Motion local(scene);
        Scene edited = scene;
        edited.curve.points[static_cast<std::size_t>(moved)] += glm::dvec2(13.0, -27.0);
        local.update_point(edited, moved);
        const Motion full(edited);
        Scene exact_scene = edited;
        exact_scene.motion.arc_length = {ArcLengthMethod::exact, 0.05};
        const Motion exact(exact_scene);
        ASSERT_EQ(local.exact_length(), full.exact_length()) << "point " << moved;
        ASSERT_EQ(local.exact_length(), exact.length()) << "point " << moved;
        for (int i = 0; i <= 20; ++i) {
            const CurveParam p = local.at(i / 20.0).param;
            EXPECT_EQ(local.exact_distance_at(p), full.exact_distance_at(p)) << "point " << moved;
            EXPECT_EQ(local.exact_distance_at(p), exact.arc_length().distance_at_param(p));
        }
    }
}

} // namespace
} // namespace mp
