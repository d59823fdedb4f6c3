// Recovery copies and the recent-files list.
#include "ui/autosave.hpp"

#include "ui_test_support.hpp"

#include "io/scene_file.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace mp {
namespace {

Scene one_point() {
    Scene s;
    s.curve.points = {{12.0, -3.0}}; // a curve still being built: one point
    return s;
}

TEST(Autosave, WritesOnlyWhileDirtyAndAfterTheInterval) {
    test::TempDir dir;
    Autosave autosave(dir.path(), 30.0);
    Document doc(one_point(), "/somewhere/scene.json");
    EXPECT_FALSE(autosave.tick(0.0, doc)) << "clean: nothing to save";
    doc.apply("edit", [](Scene& s) { s.curve.points.push_back({40.0, 2.0}); });
    EXPECT_FALSE(autosave.tick(1.0, doc));
    EXPECT_FALSE(autosave.tick(30.5, doc)) << "30 s after it became dirty, not yet";
    const auto written = autosave.tick(31.0, doc);
    ASSERT_TRUE(written);
    EXPECT_TRUE(*written) << written->error().describe();
    EXPECT_FALSE(autosave.tick(70.0, doc)) << "unchanged since the last copy";
    doc.apply("edit", [](Scene& s) { s.curve.points.push_back({50.0, 9.0}); });
    EXPECT_FALSE(autosave.tick(60.0, doc));
    EXPECT_TRUE(autosave.tick(61.0, doc));

    const auto found = autosave.find_recovery();
    ASSERT_TRUE(found);
    ASSERT_TRUE(*found) << found->error().describe();
    EXPECT_EQ((*found)->scene, doc.scene());
    EXPECT_EQ((*found)->source, "/somewhere/scene.json");
    EXPECT_FALSE((*found)->saved_at.empty());

    autosave.clear();
    EXPECT_FALSE(autosave.find_recovery());
}

TEST(Autosave, AnIncompleteCurveIsRecoverable) {
    test::TempDir dir;
    Autosave autosave(dir.path(), 0.0);
    Document doc(Scene{}, {});
    doc.apply("edit", [](Scene& s) { s.curve = one_point().curve; });
    ASSERT_TRUE(autosave.tick(1.0, doc));
    const auto found = autosave.find_recovery();
    ASSERT_TRUE(found && *found);
    EXPECT_EQ((*found)->scene.curve.points.size(), 1u);
    EXPECT_TRUE((*found)->source.empty()) << "untitled";
}

TEST(Autosave, AnUnreadableCopyIsReportedNotLost) {
    test::TempDir dir;
    Autosave autosave(dir.path());
    test::write_text(autosave.recovery_path(), "{ not json");
    const auto found = autosave.find_recovery();
    ASSERT_TRUE(found);
    EXPECT_FALSE(*found);
    EXPECT_TRUE(std::filesystem::exists(autosave.recovery_path()));
}

TEST(Autosave, DisabledWithoutAStateDirectory) {
    Autosave autosave({}, 0.0);
    Document doc(one_point(), {});
    doc.mark_dirty();
    EXPECT_FALSE(autosave.enabled());
    EXPECT_FALSE(autosave.tick(100.0, doc));
    EXPECT_FALSE(autosave.find_recovery());
}

TEST(DefaultStateDir, FollowsXdgStateHome) {
    const char* old = std::getenv("XDG_STATE_HOME");
    const std::string saved = old ? old : "";
    setenv("XDG_STATE_HOME", "/tmp/xdg-state-test", 1);
    EXPECT_EQ(default_state_dir(), std::filesystem::path("/tmp/xdg-state-test/motionpath"));
    setenv("XDG_STATE_HOME", "relative/is/ignored", 1);
    const char* home = std::getenv("HOME");
    if (home != nullptr && home[0] != '\0') {
        EXPECT_EQ(default_state_dir(), std::filesystem::path(home) / ".local/state/motionpath");
    }
    if (old)
        setenv("XDG_STATE_HOME", saved.c_str(), 1);
    else
        unsetenv("XDG_STATE_HOME");
}

TEST(RecentFiles, NewestFirstWithoutDuplicatesAndPersisted) {
    test::TempDir dir;
    {
        RecentFiles recent(dir.path());
        recent.add("/a/one.json");
        recent.add("/a/two.json");
        recent.add("/a/one.json");
        ASSERT_EQ(recent.entries().size(), 2u);
        EXPECT_EQ(recent.entries()[0], "/a/one.json");
        for (int i = 0; i < 20; ++i)
            recent.add("/b/" + std::to_string(i) + ".json");
        EXPECT_EQ(recent.entries().size(), RecentFiles::max_entries);
    }
    const RecentFiles again(dir.path());
    ASSERT_EQ(again.entries().size(), RecentFiles::max_entries);
    EXPECT_EQ(again.entries()[0], "/b/19.json");
}

} // namespace
} // namespace mp
