// The heading along the path (core/heading.hpp): closed forms (a straight line's constant
// heading, a circle's angular speed = speed / radius), a corner turned over the set frames with
// the sine ease, and continuity across +-pi.
// Circles are Bezier arcs (bezier_circle below): position within 1e-9 r, curvature within about
// 2e-5 of 1 / r (measured for 15 degree arcs; the curvature error falls as step^4).
#include "core/heading.hpp"

#include "curve_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace mp {
namespace {

constexpr double pi = std::numbers::pi;

Scene scene_of(CurveKind kind, std::vector<glm::dvec2> points) {
    Scene scene;
    scene.curve.kind = kind;
    scene.curve.points = std::move(points);
    return scene; // the default motion: one sine span over 3 s at 24 fps
}

// A circle of radius r around c as Bezier arcs of `step` radians from angle a0 counter-clockwise:
// handles of length 4/3 tan(step / 4) r along the tangents, which for 15 degree arcs stays within
// 1e-9 r of the circle (the error falls as step^6), with tangents continuous at the joints.
std::vector<glm::dvec2> bezier_circle(glm::dvec2 c, double r, double a0, double step, int arcs) {
    const double k = 4.0 / 3.0 * std::tan(step / 4.0) * r;
    std::vector<glm::dvec2> out;
    auto at = [&](double a) { return c + r * glm::dvec2(std::cos(a), std::sin(a)); };
    auto tangent = [&](double a) { return glm::dvec2(-std::sin(a), std::cos(a)); };
    for (int i = 0; i < arcs; ++i) {
        const double a = a0 + step * i, b = a + step;
        if (i == 0) out.push_back(at(a));
        out.push_back(at(a) + k * tangent(a));
        out.push_back(at(b) - k * tangent(b));
        out.push_back(at(b));
    }
    return out;
}

TEST(Heading, StraightLineHasTheConstantHeadingOfItsDirection) {
    const Scene scene = scene_of(CurveKind::linear, {{120.0, 40.0}, {320.0, 190.0}});
    const Motion motion(scene);
    const HeadingTrack track = make_heading_track(motion, {});
    EXPECT_TRUE(track.corners.empty());
    const double expected = std::atan2(150.0, 200.0);
    for (int i = 0; i <= 50; ++i) {
        const HeadingSample h = heading_at(track, motion, i / 50.0);
        EXPECT_NEAR(h.angle, expected, 1e-14) << i;
        EXPECT_EQ(h.angular_speed, 0.0) << i;
    }
}

TEST(Heading, OffsetIsAddedToEveryHeading) {
    const Scene scene = scene_of(CurveKind::linear, {{120.0, 40.0}, {-80.0, 40.0}});
    const Motion motion(scene);
    const HeadingTrack track = make_heading_track(motion, {0.25, 6});
    EXPECT_NEAR(heading_at(track, motion, 0.3).angle, pi + 0.25, 1e-14);
}

TEST(Heading, AngularSpeedOnACircleIsSpeedOverRadius) {
    // 18 Bezier arcs of 15 degrees (270 degrees) on a circle of radius 150: curvature 1 / 150 to
    // within the arcs' error, so omega = kappa * speed = speed / radius.
    const double radius = 150.0;
    const Scene scene =
        scene_of(CurveKind::bezier, bezier_circle({410.0, 260.0}, radius, 0.4, pi / 12.0, 18));
    const Motion motion(scene);
    const HeadingTrack track = make_heading_track(motion, {});
    EXPECT_TRUE(track.corners.empty());
    const double units_per_second = motion.length() / motion.duration();
    for (int i = 1; i < 40; ++i) {
        const double t = i / 40.0;
        const MotionSample m = motion.at(t);
        const HeadingSample h = heading_at(track, motion, m);
        const double speed = m.v * units_per_second;
        EXPECT_NEAR(h.angular_speed, speed / radius, 1e-4 * speed / radius) << "t = " << t;
        // Counter-clockwise: the heading is the radius direction plus a quarter turn.
        const glm::dvec2 r = m.position - glm::dvec2(410.0, 260.0);
        const double expected = std::atan2(r.y, r.x) + pi / 2.0;
        EXPECT_NEAR(std::remainder(h.angle - expected, 2.0 * pi), 0.0, 1e-6) << "t = " << t;
    }
}

TEST(Heading, AngularSpeedIsTheTimeDerivativeOfTheHeading) {
    for (CurveKind kind : {CurveKind::catmull_rom, CurveKind::hermite, CurveKind::bezier}) {
        Scene scene;
        scene.curve = test::random_walk(kind, 9, 77);
        const Motion motion(scene);
        const HeadingTrack track = make_heading_track(motion, {0.0, 0});
        for (int i = 1; i < 200; ++i) {
            const double t = i / 200.0, h = 1e-6;
            const double a0 = heading_at(track, motion, t - h).angle;
            const double a1 = heading_at(track, motion, t + h).angle;
            const double numeric = (a1 - a0) / (2.0 * h * motion.duration());
            const double exact = heading_at(track, motion, t).angular_speed;
            // Skip the instants where the ball crosses a corner (Bezier joints of this walk).
            if (std::fabs(a1 - a0) > 1e-2) continue;
            EXPECT_NEAR(numeric, exact, 1e-4 * (1.0 + std::fabs(exact)))
                << to_string(kind) << " t = " << t;
        }
    }
}

// An L: right 200, then up 200. The ball passes the corner at s = 1/2, which the symmetric sine
// profile reaches at t = 1/2 (1.5 s of 3 s).
Scene elbow() {
    return scene_of(CurveKind::linear, {{100.0, 100.0}, {300.0, 100.0}, {300.0, 300.0}});
}

TEST(Heading, CornerTurnsOverTheSetFramesWithTheSineEase) {
    const Scene scene = elbow();
    const Motion motion(scene);
    const HeadingTrack track = make_heading_track(motion, {0.0, 6});
    ASSERT_EQ(track.corners.size(), 1u);
    EXPECT_NEAR(track.corners[0].turn, pi / 2.0, 1e-15);
    EXPECT_NEAR(track.corners[0].t, 0.5, 1e-12);
    // 6 frames at 24 fps = 0.25 s around 1.5 s: from frame 33 (1.375 s) to frame 39 (1.625 s).
    auto frame_heading = [&](long n) {
        return heading_at(track, motion, motion.at_frame(n, 24.0));
    };
    for (long n = 0; n <= 33; ++n)
        EXPECT_NEAR(frame_heading(n).angle, 0.0, 1e-9) << n;
    for (long n = 39; n <= 72; ++n)
        EXPECT_NEAR(frame_heading(n).angle, pi / 2.0, 1e-9) << n;
    double previous = 0.0;
    for (long n = 34; n <= 38; ++n) {
        const double a = frame_heading(n).angle;
        const double x = (n - 33) / 6.0; // the eased share: (1 - cos(pi x)) / 2
        EXPECT_NEAR(a, pi / 2.0 * 0.5 * (1.0 - std::cos(pi * x)), 1e-9) << n;
        EXPECT_GT(a, previous) << n;
        EXPECT_GT(frame_heading(n).angular_speed, 0.0) << n;
        previous = a;
    }
    // Halfway through the turn at the corner itself, from either side of the joint.
    EXPECT_NEAR(heading_at(track, motion, 0.5).angle, pi / 4.0, 1e-9);
    // The eased turn's angular speed integrates to the turn: sum over 1 ms steps.
    double integral = 0.0;
    const double dt = 1e-4;
    for (double t = 0.0; t < 1.0; t += dt)
        integral += heading_at(track, motion, t + 0.5 * dt).angular_speed * dt * motion.duration();
    EXPECT_NEAR(integral, pi / 2.0, 1e-6);
}

TEST(Heading, CornerWithZeroFramesSnaps) {
    const Scene scene = elbow();
    const Motion motion(scene);
    const HeadingTrack track = make_heading_track(motion, {0.0, 0});
    EXPECT_NEAR(heading_at(track, motion, 0.5 - 1e-9).angle, 0.0, 1e-12);
    EXPECT_NEAR(heading_at(track, motion, 0.5 + 1e-9).angle, pi / 2.0, 1e-12);
}

TEST(Heading, ABallRestingOnTheCornerHasTurnedOnceItsWindowIsOver) {
    // Keys: the corner (place 1/2) at 1 s, a rest there until 2 s (a hold span between two keys
    // on the same place), the end at 3 s. During the rest the ball sits at the joint; after the
    // 6-frame window around 1 s the heading is the outgoing pi / 2, before it 0.
    Scene scene = elbow();
    scene.motion.keys = {{0.0, KeyPlace::at_fraction(0.0)},
                         {1.0, KeyPlace::at_fraction(0.5)},
                         {2.0, KeyPlace::at_fraction(0.5)},
                         {3.0, KeyPlace::at_fraction(1.0)}};
    scene.motion.spans = std::vector<TimingFunction>(3);
    scene.motion.spans[1].kind = ProfileKind::hold;
    ASSERT_TRUE(validate(scene)) << validate(scene).error().describe();
    const Motion motion(scene);
    const HeadingTrack track = make_heading_track(motion, {0.0, 6});
    ASSERT_EQ(track.corners.size(), 1u);
    // The sine span arrives with zero speed, so s(t) = 1/2 - c (t - t_k)^2 reaches 1/2 in doubles
    // about sqrt(eps) early: the corner's time is found to ~1e-9, not to an ulp.
    EXPECT_NEAR(track.corners[0].t, 1.0 / 3.0, 1e-8);
    EXPECT_NEAR(heading_at(track, motion, 0.2).angle, 0.0, 1e-12);
    EXPECT_NEAR(heading_at(track, motion, 1.0 / 3.0).angle, pi / 4.0, 1e-6);
    for (const double seconds : {1.2, 1.5, 1.99}) {
        const MotionSample m = motion.at(seconds / 3.0);
        EXPECT_NEAR(m.s, 0.5, 1e-15) << seconds;
        EXPECT_NEAR(heading_at(track, motion, m).angle, pi / 2.0, 1e-12) << seconds;
        EXPECT_EQ(heading_at(track, motion, m).angular_speed, 0.0) << seconds;
    }
    EXPECT_NEAR(heading_at(track, motion, 0.9).angle, pi / 2.0, 1e-12);
}

TEST(Heading, UnwrapsAcrossPlusMinusPi) {
    // Leftwards (heading pi), then a small left turn... downwards-left: raw atan2 of (-100, -10)
    // is -pi + 0.0997, the unwrapped heading pi + 0.0997 (a turn of +0.0997, not -2 pi).
    const Scene scene = scene_of(CurveKind::linear, {{300.0, 100.0}, {100.0, 100.0}, {0.0, 90.0}});
    const Motion motion(scene);
    const HeadingTrack track = make_heading_track(motion, {0.0, 0});
    ASSERT_EQ(track.corners.size(), 1u);
    const double turn = std::atan2(10.0, 100.0);
    EXPECT_NEAR(track.corners[0].turn, turn, 1e-14);
    EXPECT_NEAR(heading_at(track, motion, 0.99).angle, pi + turn, 1e-12);
}

TEST(Heading, IsContinuousOverOneAndAHalfTurnsOfACircle) {
    // 36 Bezier arcs of 15 degrees: 540 degrees counter-clockwise, crossing +-pi twice. The
    // heading rises monotonically by exactly 3 pi (the end tangents are exact) and never jumps.
    const Scene scene =
        scene_of(CurveKind::bezier, bezier_circle({-250.0, 380.0}, 90.0, 2.0, pi / 12.0, 36));
    const Motion motion(scene);
    const HeadingTrack track = make_heading_track(motion, {});
    EXPECT_TRUE(track.corners.empty());
    double previous = heading_at(track, motion, 0.0).angle;
    const double start = previous;
    for (int i = 1; i <= 5000; ++i) {
        const double a = heading_at(track, motion, i / 5000.0).angle;
        EXPECT_GE(a, previous - 1e-12) << i;
        EXPECT_LT(a - previous, 0.05) << i;
        previous = a;
    }
    EXPECT_NEAR(previous - start, 3.0 * pi, 1e-12);
}

} // namespace
} // namespace mp
