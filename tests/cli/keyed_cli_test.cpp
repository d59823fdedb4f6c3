// The CLI on keyed motions (issue 9): info lists keys, spans and the speeds at every key with
// jumps flagged; sample --fps prints one row per frame; bad --fps usage exits 2.
#include "process_support.hpp"

#include "core/motion.hpp"
#include "core/scene_json.hpp"
#include "io/scene_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace mp {
namespace {

using test::run_motionpath;
using test::source_path;

std::string write_temp(const std::string& name, const std::string& text) {
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() /
        ("motionpath-keyed-" + std::to_string(::getpid()) + "-" + name);
    std::ofstream(path) << text;
    return path.string();
}

TEST(KeyedInfo, KeysSpansAndSpeeds) {
    const std::string path = source_path("assets/scenes/keyed.json");
    const test::ProcessResult r = run_motionpath({"info", path});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const Motion motion(read_scene_file(path).value());
    EXPECT_EQ(j["fps"], 24.0);
    ASSERT_EQ(j["keys"].size(), 4u);
    const nlohmann::json& k1 = j["keys"][1];
    EXPECT_EQ(k1["time"], 1.5);
    EXPECT_EQ(k1["frame"], 36.0);
    EXPECT_EQ(k1["place"]["point"], 3);
    EXPECT_DOUBLE_EQ(k1["distance"].get<double>(), motion.timing().key(1).place * motion.length());
    EXPECT_EQ(k1["smooth"], true);
    // ease-in-out ends at rest and the hold does not move: a stop.
    EXPECT_EQ(k1["continuity"], "stop");
    EXPECT_EQ(k1["speed_before"], 0.0);
    EXPECT_EQ(k1["jump"], false);
    ASSERT_EQ(j["spans"].size(), 3u);
    EXPECT_EQ(j["spans"][0]["profile"], "cubic-bezier");
    EXPECT_EQ(j["spans"][0]["x1"], 0.42);
    EXPECT_EQ(j["spans"][1]["profile"], "hold");
    EXPECT_EQ(j["spans"][2]["derived"], "v");
    EXPECT_EQ(j["speed_jumps"], 0);
    EXPECT_EQ(j["duration"], 4.0);
}

TEST(KeyedInfo, SpeedJumpsAreFlagged) {
    // A 100-unit line; linear over the first half in 1 s (50 units/s), then sine (0 at its start).
    const std::string scene = write_temp("jump.json", R"({"version": 2,
      "curve": {"kind": "linear", "points": [[0, 0], [100, 0]]},
      "motion": {"keys": [{"time": 0, "at": 0}, {"time": 1, "at": 0.5}, {"time": 3, "at": 1}],
                 "spans": [{"profile": "linear"}, {"profile": "sine"}]}})");
    const test::ProcessResult r = run_motionpath({"info", scene});
    std::filesystem::remove(scene);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const nlohmann::json& k = j["keys"][1];
    EXPECT_DOUBLE_EQ(k["speed_before"].get<double>(), 50.0);
    EXPECT_EQ(k["speed_after"], 0.0);
    EXPECT_EQ(k["jump"], true);
    EXPECT_EQ(k["continuity"], "free");
    EXPECT_EQ(j["speed_jumps"], 1);
}

TEST(KeyedSample, FpsRowsAndUsage) {
    const std::string path = source_path("assets/scenes/keyed.json");
    const test::ProcessResult r = run_motionpath({"sample", path, "--fps", "10"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::istringstream lines(r.out);
    std::string line;
    std::getline(lines, line);
    EXPECT_EQ(line, "frame,seconds,t,s,u,x,y,v");
    int rows = 0;
    std::string last;
    while (std::getline(lines, line)) {
        ++rows;
        last = line;
    }
    EXPECT_EQ(rows, 41); // frames 0 .. floor(4 s x 10)
    EXPECT_EQ(last.substr(0, last.find(',', last.find(',') + 1)), "40,4");

    const test::ProcessResult both =
        run_motionpath({"sample", path, "--fps", "10", "--steps", "5"});
    EXPECT_EQ(both.exit_code, 2);
    EXPECT_NE(both.err.find("--fps: give --steps N or --fps F, not both"), std::string::npos)
        << both.err;
    const test::ProcessResult zero = run_motionpath({"sample", path, "--fps", "0"});
    EXPECT_EQ(zero.exit_code, 2);
    EXPECT_NE(zero.err.find("--fps"), std::string::npos) << zero.err;
}

TEST(KeyedSample, BadKeysExitTwoNamingThePath) {
    const std::string scene = write_temp("bad.json", R"({"version": 2,
      "curve": {"kind": "linear", "points": [[0, 0], [100, 0]]},
      "motion": {"keys": [{"time": 0, "at": 0}, {"time": 1.5, "at": 0.5}, {"time": 1.5, "at": 0.7},
                 {"time": 4, "at": 1}],
                 "spans": [{"profile": "linear"}, {"profile": "hold"}, {"profile": "linear"}]}})");
    const test::ProcessResult r = run_motionpath({"sample", scene});
    std::filesystem::remove(scene);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(
        r.err.find("/motion/keys/2/time: must be greater than the previous key's 1.5, got 1.5"),
        std::string::npos)
        << r.err;
}

} // namespace
} // namespace mp
