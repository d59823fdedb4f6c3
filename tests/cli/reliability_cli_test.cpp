// The command line against careless input (issue 12): a mistyped command is not taken for a scene,
// `info` prints a scene whose file name is not UTF-8, a duration too short for a finite speed is
// refused (never "average_speed": null), and special files given as scenes are refused at once.
#include "process_support.hpp"

#include "cli/cli.hpp"

#include "io/scene_file.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using mp::test::run_motionpath;

fs::path scratch(const std::string& name) {
    const fs::path d =
        fs::temp_directory_path() / ("motionpath-cli-" + name + "-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

mp::Scene small_scene() {
    mp::Scene s;
    s.curve.kind = mp::CurveKind::linear;
    s.curve.points = {{0.0, 0.0}, {3.0, 4.0}};
    return s;
}

TEST(CliTypos, MistypedCommandIsNotAScene) {
    for (const std::vector<std::string>& args :
         {std::vector<std::string>{"smaple", "x.json"}, std::vector<std::string>{"smaple"}}) {
        const auto r = run_motionpath(args);
        EXPECT_EQ(r.exit_code, 2) << r.err;
        EXPECT_NE(r.err.find("unknown command 'smaple' (did you mean sample?)"), std::string::npos)
            << r.err;
    }
    const auto far = run_motionpath({"frobnicate"});
    EXPECT_EQ(far.exit_code, 2);
    EXPECT_NE(far.err.find("unknown command 'frobnicate' (the commands are"), std::string::npos)
        << far.err;
    const auto info = run_motionpath({"inof"});
    EXPECT_NE(info.err.find("did you mean info?"), std::string::npos) << info.err;
}

TEST(CliTypos, AWordThatIsAnExistingFileStaysASceneName) {
    const fs::path dir = scratch("word");
    ASSERT_TRUE(mp::write_scene_file(dir / "smaple", small_scene()));
    const fs::path before = fs::current_path();
    fs::current_path(dir); // the word is looked up where the user typed it
    const bool existing_is_scene = !mp::cli::unknown_command_message("smaple");
    const bool other_is_typo = mp::cli::unknown_command_message("sampel").has_value();
    fs::current_path(before);
    EXPECT_TRUE(existing_is_scene);
    EXPECT_TRUE(other_is_typo);
    // Names with an extension or a directory are scenes, existing or to be created.
    EXPECT_FALSE(mp::cli::unknown_command_message("new-scene.json"));
    EXPECT_FALSE(mp::cli::unknown_command_message("dir/smaple"));
    EXPECT_FALSE(mp::cli::unknown_command_message("--frames"));
    fs::remove_all(dir);
}

TEST(CliInfo, FileNameThatIsNotUtf8IsPrintedWithReplacementCharacters) {
    const fs::path dir = scratch("utf8");
    const fs::path file = dir / "sc\xff\xfe"
                                "ne.json";
    ASSERT_TRUE(mp::write_scene_file(file, small_scene()));
    const auto r = run_motionpath({"info", file.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out); // valid UTF-8 JSON
    EXPECT_NE(j["file"].get<std::string>().find("sc\xef\xbf\xbd\xef\xbf\xbdne.json"),
              std::string::npos);
    EXPECT_DOUBLE_EQ(j["length"].get<double>(), 5.0);
    // `sample` on the same file works too.
    EXPECT_EQ(run_motionpath({"sample", file.string(), "--steps", "2"}).exit_code, 0);
    fs::remove_all(dir);
}

TEST(CliInfo, TinyDurationIsRefusedNeverNull) {
    const fs::path dir = scratch("tiny");
    const fs::path file = dir / "tiny.json";
    std::ofstream(file)
        << R"({"version": 1, "curve": {"kind": "linear", "points": [[0, 0], [1e12, 0]]},
 "motion": {"profile": "linear", "duration": 5e-324}})";
    const auto r = run_motionpath({"info", file.string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("/motion/duration: must be at least 0.000001"), std::string::npos)
        << r.err;
    EXPECT_EQ(r.out.find("null"), std::string::npos);
    // At the minimum the speed is a number: 1e12 / 1e-6.
    std::ofstream(file)
        << R"({"version": 1, "curve": {"kind": "linear", "points": [[0, 0], [1e12, 0]]},
 "motion": {"profile": "linear", "duration": 1e-6}})";
    const auto ok = run_motionpath({"info", file.string()});
    ASSERT_EQ(ok.exit_code, 0) << ok.err;
    EXPECT_DOUBLE_EQ(nlohmann::json::parse(ok.out)["average_speed"].get<double>(), 1e18);
    fs::remove_all(dir);
}

TEST(CliSpecialFiles, FifoSceneIsRefusedNotWaitedOn) {
    const fs::path dir = scratch("fifo");
    const fs::path fifo = dir / "scene.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const auto r = run_motionpath({"info", fifo.string()});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("is a FIFO (named pipe), not a regular file"), std::string::npos) << r.err;
    fs::remove_all(dir);
}

TEST(CliSpecialFiles, RenderOutOntoAFifoIsRefusedAndLeavesIt) {
    const fs::path dir = scratch("render");
    const fs::path scene = dir / "s.json";
    ASSERT_TRUE(mp::write_scene_file(scene, small_scene()));
    const fs::path fifo = dir / "frame.png";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const auto r = run_motionpath({"render", scene.string(), "--out", fifo.string()});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("not a regular file"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_fifo(fifo));
    fs::remove_all(dir);
}

} // namespace
