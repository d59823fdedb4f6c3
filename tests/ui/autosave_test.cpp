// Recovery copies and the recent-files list.
#include "ui/autosave.hpp"

#include "ui_test_support.hpp"

#include "io/scene_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace mp {
namespace {

Scene one_point() {
    Scene s;
    s.curve.points = {{12.0, -3.0}}; // a curve still being built: one point
    return s;
}

std::vector<std::filesystem::path> copies_in(const std::filesystem::path& state) {
    std::vector<std::filesystem::path> out;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(state / "recovery", ec))
        if (e.path().extension() == ".json") out.push_back(e.path());
    return out;
}

Document dirty_doc(Scene s, std::filesystem::path path) {
    Document doc(std::move(s), std::move(path));
    (void)doc.apply("edit", AppendPoint{{40.0, 2.0}});
    return doc;
}

TEST(Autosave, WritesOnlyWhileDirtyAndAfterTheInterval) {
    test::TempDir dir;
    Document doc(one_point(), "/somewhere/scene.json");
    {
        Autosave autosave(dir.path(), 30.0);
        EXPECT_FALSE(autosave.tick(0.0, doc)) << "clean: nothing to save";
        (void)doc.apply("edit", AppendPoint{{40.0, 2.0}});
        EXPECT_FALSE(autosave.tick(1.0, doc));
        EXPECT_FALSE(autosave.tick(30.5, doc)) << "30 s after it became dirty, not yet";
        const auto written = autosave.tick(31.0, doc);
        ASSERT_TRUE(written);
        EXPECT_TRUE(*written) << written->error().describe();
        EXPECT_FALSE(autosave.tick(70.0, doc)) << "unchanged since the last copy";
        (void)doc.apply("edit", AppendPoint{{50.0, 9.0}});
        EXPECT_FALSE(autosave.tick(60.0, doc));
        EXPECT_TRUE(autosave.tick(61.0, doc));
        EXPECT_FALSE(autosave.find_recovery()) << "an editor never offers its own live copy";
        EXPECT_TRUE(std::filesystem::exists(autosave.recovery_path()));
    } // the editor ends with unsaved changes: the copy stays
    Autosave next_start(dir.path());
    const auto found = next_start.find_recovery();
    ASSERT_TRUE(found);
    ASSERT_TRUE(*found) << found->error().describe();
    EXPECT_EQ((*found)->scene, doc.scene());
    EXPECT_EQ((*found)->source, "/somewhere/scene.json");
    EXPECT_FALSE((*found)->saved_at.empty());
}

TEST(Autosave, ClearRemovesOnlyTheEditorsOwnCopy) {
    test::TempDir dir;
    Autosave autosave(dir.path(), 0.0);
    const Document doc = dirty_doc(one_point(), {});
    ASSERT_TRUE(autosave.tick(1.0, doc));
    ASSERT_EQ(copies_in(dir.path()).size(), 1u);
    autosave.clear();
    EXPECT_TRUE(copies_in(dir.path()).empty());
}

// Issue 12: B's autosave overwrote A's copy, B's Save or Discard deleted it, and B offered A's
// live copy as "closed with unsaved changes".
TEST(Autosave, TwoEditorsAtOnceKeepTheirOwnCopies) {
    test::TempDir dir;
    Scene sa = one_point(), sb = one_point();
    sb.curve.points[0] = {-7.0, 8.0};
    const Document doc_a = dirty_doc(sa, "/scenes/a.json");
    const Document doc_b = dirty_doc(sb, "/scenes/b.json");
    auto a = std::make_unique<Autosave>(dir.path(), 0.0);
    Autosave b(dir.path(), 0.0);
    ASSERT_TRUE(a->tick(1.0, doc_a));
    ASSERT_TRUE(b.tick(1.0, doc_b));
    EXPECT_EQ(copies_in(dir.path()).size(), 2u) << "one copy per editor";
    EXPECT_NE(a->recovery_path(), b.recovery_path());

    EXPECT_FALSE(b.find_recovery()) << "A is alive: its copy is not B's to offer";
    b.clear(); // B saves
    ASSERT_EQ(copies_in(dir.path()).size(), 1u);
    EXPECT_TRUE(std::filesystem::exists(a->recovery_path())) << "B's save removed A's copy";

    a.reset(); // A is killed with unsaved changes
    const auto found = b.find_recovery();
    ASSERT_TRUE(found && *found);
    EXPECT_EQ((*found)->scene, doc_a.scene());
    EXPECT_EQ((*found)->source, "/scenes/a.json") << "A's scene with A's file name";
    b.discard(**found);
    EXPECT_TRUE(copies_in(dir.path()).empty());
    EXPECT_FALSE(b.find_recovery());
}

TEST(Autosave, EveryCopyWhoseEditorIsGoneIsOffered) {
    test::TempDir dir;
    for (int i = 0; i < 3; ++i) {
        Autosave gone(dir.path(), 0.0);
        Scene s = one_point();
        s.curve.points[0].x = i;
        ASSERT_TRUE(gone.tick(1.0, dirty_doc(s, {})));
    }
    Autosave now(dir.path());
    std::vector<double> offered;
    while (auto found = now.find_recovery()) {
        ASSERT_TRUE(*found);
        offered.push_back((*found)->scene.curve.points[0].x);
        now.discard(**found);
        ASSERT_LE(offered.size(), 3u) << "a discarded copy came back";
    }
    std::sort(offered.begin(), offered.end());
    EXPECT_EQ(offered, (std::vector<double>{0.0, 1.0, 2.0}));
}

TEST(Autosave, AnotherProcessesLiveCopyIsNotOfferedUntilItIsKilled) {
    test::TempDir dir;
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        Autosave theirs(dir.path(), 0.0);
        const char ok = theirs.tick(1.0, dirty_doc(one_point(), "/x/theirs.json")) ? 1 : 0;
        (void)::write(ready[1], &ok, 1);
        for (;;)
            ::pause();
    }
    char ok = 0;
    ASSERT_EQ(::read(ready[0], &ok, 1), 1);
    ASSERT_EQ(ok, 1);
    Autosave mine(dir.path());
    EXPECT_FALSE(mine.find_recovery()) << "the other editor is running";
    ::kill(child, SIGKILL);
    ASSERT_EQ(::waitpid(child, nullptr, 0), child);
    const auto found = mine.find_recovery();
    ASSERT_TRUE(found && *found);
    EXPECT_EQ((*found)->source, "/x/theirs.json");
    ::close(ready[0]);
    ::close(ready[1]);
}

// Issue 12: recovery.json and recovery-source.txt were renamed one after the other, so a kill
// between them paired the new scene with the old file name.
TEST(Autosave, TheCopyAndItsSourceAreOneFile) {
    test::TempDir dir;
    const std::filesystem::path odd = "/tmp/100%\nsure\r.json"; // %, LF and CR in a file name
    {
        Autosave autosave(dir.path(), 0.0);
        ASSERT_TRUE(autosave.tick(1.0, dirty_doc(one_point(), odd)));
        const std::vector<std::filesystem::path> files = copies_in(dir.path());
        ASSERT_EQ(files.size(), 1u);
        std::ifstream in(files[0]);
        std::string header, source;
        std::getline(in, header);
        std::getline(in, source);
        EXPECT_EQ(header, "motionpath recovery copy 1");
        EXPECT_EQ(source, "source: /tmp/100%25%0Asure%0D.json");
        EXPECT_FALSE(std::filesystem::exists(dir.path() / "recovery-source.txt"));
    }
    Autosave later(dir.path());
    const auto found = later.find_recovery();
    ASSERT_TRUE(found && *found);
    EXPECT_EQ((*found)->source, odd);
}

TEST(Autosave, AdoptingWritesTheOwnCopyBeforeRemovingTheDeadOne) {
    test::TempDir dir;
    {
        Autosave gone(dir.path(), 0.0);
        ASSERT_TRUE(gone.tick(1.0, dirty_doc(one_point(), {})));
    }
    Autosave mine(dir.path(), 0.0);
    const auto found = mine.find_recovery();
    ASSERT_TRUE(found && *found);
    Document restored((*found)->scene, (*found)->source);
    restored.mark_dirty();
    ASSERT_TRUE(mine.adopt(**found, restored));
    const std::vector<std::filesystem::path> files = copies_in(dir.path());
    ASSERT_EQ(files.size(), 1u);
    EXPECT_EQ(files[0], mine.recovery_path());
    EXPECT_FALSE(mine.find_recovery());
}

TEST(Autosave, AFailedCopyIsRetriedWithoutAnotherEdit) {
    test::TempDir dir;
    // A file where the copies' directory should be: every write fails.
    test::write_text(dir.path() / "recovery", "in the way");
    Autosave autosave(dir.path(), 5.0);
    const Document doc = dirty_doc(one_point(), {});
    EXPECT_FALSE(autosave.tick(0.0, doc));
    const auto failed = autosave.tick(5.0, doc);
    ASSERT_TRUE(failed);
    EXPECT_FALSE(*failed);
    EXPECT_FALSE(autosave.tick(6.0, doc)) << "not retried every frame";
    std::filesystem::remove(dir.path() / "recovery");
    const auto retried = autosave.tick(10.0, doc); // the same revision, an interval later
    ASSERT_TRUE(retried);
    EXPECT_TRUE(*retried) << retried->error().describe();
    EXPECT_EQ(copies_in(dir.path()).size(), 1u);
}

TEST(Autosave, TheSingleCopyOfEarlierVersionsIsStillOffered) {
    test::TempDir dir;
    Scene s = one_point();
    ASSERT_TRUE(write_scene_file(dir.path() / "recovery.json", s));
    test::write_text(dir.path() / "recovery-source.txt", "/old/scene.json\n");
    Autosave autosave(dir.path());
    const auto found = autosave.find_recovery();
    ASSERT_TRUE(found && *found);
    EXPECT_EQ((*found)->scene, s);
    EXPECT_EQ((*found)->source, "/old/scene.json");
    autosave.discard(**found);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "recovery.json"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "recovery-source.txt"));
}

TEST(Autosave, AnUnreadableCopyIsReportedNotLost) {
    test::TempDir dir;
    std::filesystem::create_directories(dir.path() / "recovery");
    const std::filesystem::path bad = dir.path() / "recovery" / "1-2-3.json";
    test::write_text(bad, "{ not json");
    Autosave autosave(dir.path());
    const auto found = autosave.find_recovery();
    ASSERT_TRUE(found);
    EXPECT_FALSE(*found);
    EXPECT_TRUE(std::filesystem::exists(bad));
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
