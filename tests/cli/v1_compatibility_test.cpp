// Version 1 scenes sample as they did before keyed timing: tests/data/v1_samples/ holds the
// `motionpath sample` output of every shipped scene made by the build before the change
// (exact and --method table), run again through the binary; positions must agree within 1e-12
// of the path length (they are identical today).
#include "process_support.hpp"

#include "cli/cli.hpp"
#include "core/motion.hpp"
#include "core/sample_csv.hpp"
#include "core/scene_json.hpp"
#include "io/scene_file.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace mp;

std::vector<std::vector<double>> read_csv(std::istream& in) {
    std::vector<std::vector<double>> rows;
    std::string line;
    std::getline(in, line); // header
    while (std::getline(in, line)) {
        std::vector<double> row;
        std::stringstream cells(line);
        std::string cell;
        while (std::getline(cells, cell, ','))
            row.push_back(std::stod(cell));
        rows.push_back(row);
    }
    return rows;
}

TEST(Version1Compatibility, EveryShippedSceneSamplesAsBefore) {
    const fs::path data = fs::path(MOTIONPATH_SOURCE_DIR) / "tests/data/v1_samples";
    int compared = 0;
    for (const auto& entry : fs::directory_iterator(data)) {
        const std::string name = entry.path().filename().string();
        const bool table = name.find(".table.") != std::string::npos;
        const std::string scene_name = name.substr(0, name.find('.')) + ".json";
        Expected<Scene> scene =
            read_scene_file(fs::path(MOTIONPATH_SOURCE_DIR) / "assets/scenes" / scene_name);
        ASSERT_TRUE(scene) << scene.error().describe();
        Scene s = std::move(scene).value();
        if (table) s.motion.arc_length.method = ArcLengthMethod::table;
        const Motion motion(s);
        // The real command, as the data was made: `motionpath sample SCENE [--method table]`.
        std::vector<std::string> args{
            "sample", (fs::path(MOTIONPATH_SOURCE_DIR) / "assets/scenes" / scene_name).string()};
        if (table) args.insert(args.end(), {"--method", "table"});
        const test::ProcessResult run = test::run_motionpath(args);
        ASSERT_EQ(run.exit_code, 0) << run.err;
        std::stringstream now(run.out);
        std::ifstream before_file(entry.path());
        const auto before = read_csv(before_file);
        const auto after = read_csv(now);
        ASSERT_EQ(before.size(), after.size()) << name;
        const double tolerance = 1e-12 * motion.length();
        for (std::size_t i = 0; i < before.size(); ++i) {
            ASSERT_EQ(before[i].size(), 6u);
            EXPECT_EQ(after[i][0], before[i][0]) << name << " row " << i;              // t
            EXPECT_NEAR(after[i][1], before[i][1], 1e-12) << name << " row " << i;     // s
            EXPECT_NEAR(after[i][3], before[i][3], tolerance) << name << " row " << i; // x
            EXPECT_NEAR(after[i][4], before[i][4], tolerance) << name << " row " << i; // y
            EXPECT_NEAR(after[i][5], before[i][5], 1e-12 * std::max(1.0, std::fabs(before[i][5])))
                << name << " row " << i; // v
        }
        ++compared;
    }
    EXPECT_EQ(compared, 10); // 5 scenes, exact and table
}

TEST(SampleFps, OneRowPerFrameAtNOverF) {
    Expected<Scene> scene =
        read_scene_file(fs::path(MOTIONPATH_SOURCE_DIR) / "assets/scenes/keyed.json");
    ASSERT_TRUE(scene) << scene.error().describe();
    const Motion motion(*scene);
    std::stringstream out;
    mp::write_frame_csv(motion, 24.0, out);
    EXPECT_EQ(out.str().substr(0, out.str().find('\n')), "frame,seconds,t,s,u,x,y,v");
    const auto rows = read_csv(out);
    ASSERT_EQ(rows.size(), 97u); // frames 0 .. floor(4 * 24)
    for (std::size_t n = 0; n < rows.size(); ++n) {
        EXPECT_EQ(rows[n][0], static_cast<double>(n));
        EXPECT_EQ(rows[n][1], static_cast<double>(n) / 24.0);
    }
    // Frame 36 is key 1 at 1.5 s, on control point 3 (520, 220); frame 96 the path's end.
    EXPECT_NEAR(rows[36][5], 520.0, 1e-9);
    EXPECT_NEAR(rows[36][6], 220.0, 1e-9);
    EXPECT_EQ(rows[96][5], 730.0);
    EXPECT_EQ(rows[96][6], 470.0);
}

} // namespace
