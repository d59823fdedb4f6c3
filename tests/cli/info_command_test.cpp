// `motionpath info` through the real binary: one JSON object with the curve and motion facts,
// checked against the library; bad input and usage exit 2.
#include "process_support.hpp"

#include "core/motion.hpp"
#include "io/scene_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <unistd.h>

namespace mp {
namespace {

using test::run_motionpath;
using test::source_path;

nlohmann::json info(const std::string& scene, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"info", scene};
    args.insert(args.end(), extra.begin(), extra.end());
    const test::ProcessResult r = run_motionpath(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    return nlohmann::json::parse(r.out);
}

TEST(InfoCommand, BezierSceneWithDerivedT2) {
    const std::string path = source_path("assets/scenes/bezier.json");
    const nlohmann::json j = info(path);
    const Motion motion(read_scene_file(path).value());
    EXPECT_EQ(j["file"], path);
    EXPECT_EQ(j["kind"], "bezier");
    EXPECT_EQ(j["points"], 7);
    EXPECT_EQ(j["segments"], 2);
    EXPECT_EQ(j["pending_points"], 0);
    EXPECT_EQ(j["length"].get<double>(), motion.length());     // round-trip precision
    EXPECT_EQ(j["continuity"], nlohmann::json::array({"C1"})); // P4 - P3 = P3 - P2
    EXPECT_EQ(j["motion"]["profile"], "trapezoid");
    EXPECT_EQ(j["motion"]["t1"], 0.3);
    EXPECT_NEAR(j["motion"]["t2"].get<double>(), 2.0 / 1.6 + 0.3 - 1.0, 1e-15); // eq. 16
    EXPECT_EQ(j["motion"]["v"], 1.6);
    EXPECT_EQ(j["motion"]["derived"], "t2");
    EXPECT_EQ(j["duration"], 3.5);
    EXPECT_EQ(j["arc_length"]["method"], "exact");
    EXPECT_DOUBLE_EQ(j["average_speed"].get<double>(), motion.length() / 3.5);
}

TEST(InfoCommand, KindsProfilesAndContinuity) {
    const nlohmann::json linear = info(source_path("assets/scenes/linear.json"));
    EXPECT_EQ(linear["segments"], 4);
    EXPECT_EQ(linear["continuity"], nlohmann::json::array({"C0", "C0", "C0"})); // corners
    EXPECT_EQ(linear["motion"]["derived"], "v");
    EXPECT_DOUBLE_EQ(linear["motion"]["v"].get<double>(), 1.25); // eq. 17
    EXPECT_FALSE(linear.contains("alpha"));

    const nlohmann::json cr = info(source_path("assets/scenes/catmull-rom.json"));
    EXPECT_EQ(cr["alpha"], 0.5);
    EXPECT_EQ(cr["motion"], nlohmann::json({{"profile", "sine"}}));
    EXPECT_EQ(cr["continuity"].size(), 3u);

    const nlohmann::json hermite = info(source_path("assets/scenes/hermite.json"));
    EXPECT_EQ(hermite["motion"]["k1"], 0.2);
    EXPECT_EQ(hermite["motion"]["k2"], 0.8);
    EXPECT_EQ(hermite["arc_length"]["method"], "table");
}

TEST(InfoCommand, PendingBezierPointsAreCounted) {
    const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                       ("motionpath-info-" + std::to_string(::getpid()) + ".json");
    Scene scene;
    scene.curve.kind = CurveKind::bezier;
    scene.curve.points = {{10, 10}, {20, 40}, {60, 40}, {70, 10}, {80, -20}, {120, 0}};
    ASSERT_TRUE(write_scene_file(path, scene));
    const nlohmann::json j = info(path.string());
    std::filesystem::remove(path);
    EXPECT_EQ(j["segments"], 1);
    EXPECT_EQ(j["pending_points"], 2);
    EXPECT_EQ(j["continuity"], nlohmann::json::array());
}

TEST(InfoCommand, TableMethodReportsItsOwnLength) {
    const std::string path = source_path("assets/scenes/catmull-rom.json");
    const double exact = info(path)["length"];
    const double table = info(path, {"--method", "table", "--resolution", "0.25"})["length"];
    Scene s = read_scene_file(path).value();
    s.motion.arc_length = {ArcLengthMethod::table, 0.25};
    EXPECT_EQ(table, Motion(s).length());
    EXPECT_LT(table, exact); // chords are shorter than the arcs they cut
}

TEST(InfoCommand, BadInputAndUsageExitTwo) {
    const std::string bad = source_path("tests/data/bad_scenes/hermite_tangent_count.json");
    const test::ProcessResult r = run_motionpath({"info", bad});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "motionpath info: " + bad +
                         ": /curve/tangents: a hermite curve needs one tangent per point: 4 "
                         "points but 3 tangents\n");

    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"info"},
          {"info", source_path("assets/scenes/demo.json"), "--steps", "3"},
          {"info", source_path("assets/scenes/demo.json"), "extra.json"},
          {"info", source_path("assets/scenes/demo.json"), "--method"}}) {
        const test::ProcessResult u = run_motionpath(args);
        EXPECT_EQ(u.exit_code, 2) << args.size();
        EXPECT_EQ(u.out, "");
        EXPECT_EQ(u.err.rfind("motionpath info: ", 0), 0u) << u.err;
    }
}

} // namespace
} // namespace mp
