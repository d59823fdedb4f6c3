// validate(Scene) and check_curve_complete(): every limit, with the JSON path of the field.
#include "core/scene.hpp"

#include <gtest/gtest.h>

#include <cstdint>

#include <cmath>
#include <limits>
#include <string>

namespace mp {
namespace {

Scene good_scene() {
    Scene scene;
    scene.curve.kind = CurveKind::hermite;
    scene.curve.points = {{120.5, 80.25}, {300, 420}, {520, 160}};
    scene.curve.tangents = {{200, 50}, {150, -100}, {90, 240}};
    scene.motion.spans.front().kind = ProfileKind::trapezoid;
    return scene;
}

// The field and a piece of the message of the first problem validate() finds.
std::pair<std::string, std::string> problem(const Scene& scene) {
    const Status s = validate(scene);
    if (s) return {"", ""};
    return {s.error().field, s.error().message};
}

TEST(Scene, DefaultsAndAGoodSceneValidate) {
    EXPECT_TRUE(validate(Scene{}));
    EXPECT_TRUE(validate(good_scene()));
}

TEST(Scene, CoordinatesMustBeFiniteAndWithinTheLimit) {
    Scene scene = good_scene();
    scene.curve.points[2].x = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(problem(scene).first, "/curve/points/2/0");
    EXPECT_EQ(problem(scene).second, "must be a finite number, got nan");

    scene = good_scene();
    scene.curve.points[1].y = -2 * max_coordinate;
    EXPECT_EQ(problem(scene).first, "/curve/points/1/1");
    EXPECT_EQ(problem(scene).second,
              "-2000000000000 is outside the coordinate limit of +-1000000000000");

    scene = good_scene();
    scene.curve.points[1].y = max_coordinate; // the limit itself is allowed
    EXPECT_TRUE(validate(scene));

    scene = good_scene();
    scene.curve.tangents[0].x = std::numeric_limits<double>::infinity();
    EXPECT_EQ(problem(scene).first, "/curve/tangents/0/0");
}

TEST(Scene, PointCountIsLimited) {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    scene.curve.points.assign(max_control_points, glm::dvec2(1.0, 2.0));
    EXPECT_TRUE(validate(scene));
    scene.curve.points.emplace_back(3.0, 4.0);
    EXPECT_EQ(problem(scene).first, "/curve/points");
    EXPECT_EQ(problem(scene).second, "has 100001 entries, more than the limit of 100000");
}

TEST(Scene, HermiteNeedsOneTangentPerPoint) {
    Scene scene = good_scene();
    scene.curve.tangents.pop_back();
    EXPECT_EQ(problem(scene).first, "/curve/tangents");
    EXPECT_EQ(problem(scene).second,
              "a hermite curve needs one tangent per point: 3 points but 2 tangents");
    // Other kinds keep whatever tangents they have (the editor switches kinds back and forth).
    scene.curve.kind = CurveKind::catmull_rom;
    EXPECT_TRUE(validate(scene));
}

TEST(Scene, AlphaDurationAndResolutionRanges) {
    Scene scene = good_scene();
    scene.curve.alpha = -0.1;
    EXPECT_EQ(problem(scene).first, "/curve/alpha");

    scene = good_scene();
    // Too long: the duration; not after the first key: the last key's time.
    for (double d : {2e6, std::numeric_limits<double>::infinity()}) {
        scene.motion.set_duration(d);
        EXPECT_EQ(problem(scene).first, "/motion/duration") << d;
    }
    for (double d : {0.0, -1.0}) {
        scene.motion.set_duration(d);
        EXPECT_EQ(problem(scene).first, "/motion/keys/1/time") << d;
    }
    scene.motion.set_duration(max_duration);
    EXPECT_TRUE(validate(scene));

    scene = good_scene();
    for (double r : {0.0, -0.05, 5e-5, 1.5, std::numeric_limits<double>::quiet_NaN()}) {
        scene.motion.arc_length.resolution = r;
        EXPECT_EQ(problem(scene).first, "/motion/arc_length/resolution") << r;
    }
    for (double r : {min_resolution, 0.05, max_resolution}) {
        scene.motion.arc_length.resolution = r;
        EXPECT_TRUE(validate(scene)) << r;
    }
}

TEST(Scene, TimingErrorsGetTheMotionPrefix) {
    Scene scene = good_scene();
    scene.motion.spans.front().sine_constant = {0.7, 0.6};
    EXPECT_EQ(problem(scene).first, "/motion/spans/0/k1");
    scene = good_scene();
    scene.motion.spans.front().trapezoid = {0.2, 0.8, 1.5};
    EXPECT_EQ(problem(scene).first, "/motion/spans/0/v");
    EXPECT_NE(problem(scene).second.find("eq. 14"), std::string::npos);
}

TEST(Scene, DegenerateCurvesValidateButAreNotComplete) {
    Scene scene;
    scene.curve.kind = CurveKind::linear;
    EXPECT_TRUE(validate(scene));
    EXPECT_FALSE(check_curve_complete(scene.curve));
    scene.curve.points = {{1, 2}};
    EXPECT_TRUE(validate(scene));
    EXPECT_EQ(check_curve_complete(scene.curve).error().message,
              "a linear curve needs at least 2 points, got 1");
    scene.curve.points.push_back({3, 4});
    EXPECT_TRUE(check_curve_complete(scene.curve));

    scene.curve.kind = CurveKind::bezier;
    scene.curve.points = {{1, 2}, {3, 4}, {5, 2}};
    EXPECT_EQ(check_curve_complete(scene.curve).error().field, "/curve/points");
    scene.curve.points.push_back({7, 3});
    EXPECT_TRUE(check_curve_complete(scene.curve));
}

} // namespace
} // namespace mp

namespace mp {
namespace {

// The one frame rule: every frame whose time n / fps is within the duration, and no other.
TEST(FrameRule, LastFrameIsTheLastFrameTimeWithinTheDuration) {
    EXPECT_EQ(last_frame_of(4.0, 24.0), 96);
    EXPECT_EQ(last_frame_of(0.7, 30.0), 21) << "0.7 x 30 = 20.999999999999996 in doubles";
    EXPECT_EQ(last_frame_of(2.3, 10.0), 23) << "2.3 x 10 = 22.999999999999996 in doubles";
    EXPECT_EQ(last_frame_of(1.0 / 24.0 - 1e-12, 24.0), 0);
    EXPECT_EQ(last_frame_of(0.0, 24.0), 0);
    EXPECT_EQ(last_frame_of(3.0, 0.0), 0);
    std::uint64_t state = 12345;
    auto next = [&state] {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return static_cast<double>(state >> 11) / 9007199254740992.0;
    };
    for (int i = 0; i < 20000; ++i) {
        const double d = 1e-3 + 50.0 * next(), fps = 1.0 + 119.0 * next();
        const long n = last_frame_of(d, fps);
        ASSERT_LE(frame_time(n, fps), d) << d << " s at " << fps;
        ASSERT_GT(frame_time(n + 1, fps), d) << d << " s at " << fps;
    }
}

} // namespace
} // namespace mp
