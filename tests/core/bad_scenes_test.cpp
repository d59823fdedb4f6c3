// The folder of malformed scenes (tests/data/bad_scenes): each file must be refused with one
// message naming the file, the field path and the problem. expected.json maps every file name to
// a piece of its expected message ("/motion/t1: must be <= t2 ..."); a file without an entry, or
// an entry without a file, fails the test too, so the folder and the map cannot drift apart.
#include "io/scene_file.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

namespace mp {
namespace {

const std::filesystem::path folder =
    std::filesystem::path(MOTIONPATH_SOURCE_DIR) / "tests" / "data" / "bad_scenes";

nlohmann::json expected_messages() {
    std::ifstream in(folder / "expected.json");
    return nlohmann::json::parse(in);
}

TEST(BadScenes, EveryFileIsRefusedWithItsMessage) {
    const nlohmann::json expected = expected_messages();
    std::set<std::string> seen;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (name == "expected.json" || entry.path().extension() != ".json") continue;
        seen.insert(name);
        SCOPED_TRACE(name);
        ASSERT_TRUE(expected.contains(name)) << "no expected message for " << name;
        const Expected<Scene> scene = read_scene_file(entry.path());
        ASSERT_FALSE(scene) << name << " was accepted";
        const Error& e = scene.error();
        EXPECT_EQ(e.file, entry.path().string());
        const std::string text = e.describe();
        EXPECT_NE(text.find(expected[name].get<std::string>()), std::string::npos)
            << "got:      " << text << "\nexpected: " << expected[name].get<std::string>();
        // One message, one line: no stack of errors, no exception text leaking through.
        EXPECT_EQ(text.find('\n'), std::string::npos) << text;
        EXPECT_EQ(text.find("json.exception"), std::string::npos) << text;
    }
    for (const auto& [name, message] : expected.items())
        EXPECT_TRUE(seen.count(name)) << "expected.json names " << name << ", which is missing";
    EXPECT_GE(seen.size(), 40u);
}

TEST(BadScenes, MessagesStartWithTheFileAndThePath) {
    const Expected<Scene> scene = read_scene_file(folder / "k1_greater_than_k2.json");
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.error().describe(), (folder / "k1_greater_than_k2.json").string() +
                                            ": /motion/k1: must be <= k2 (0.3), got 0.9; valid k1 "
                                            "is in [0, 0.3]");
}

} // namespace
} // namespace mp
