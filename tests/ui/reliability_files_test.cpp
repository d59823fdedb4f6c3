// The editor against special and protected files (issue 12): File > Open on a FIFO does not freeze
// the UI thread, and Save leaves a read-only scene as it is and says why.
#include "ui/editor.hpp"

#include "ui_test_support.hpp"

#include "io/scene_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/stat.h>

namespace mp {
namespace {

std::string text_of(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

TEST(EditorFiles, OpeningAFifoIsRefusedWithoutBlocking) {
    test::TempDir dir;
    test::ImGuiHarness ui;
    const std::filesystem::path fifo = dir.path() / "pipe.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    Editor e(test::test_options(dir.path()));
    ui.frames(e, 2);
    e.open_file(fifo); // would wait for a writer forever without O_NONBLOCK
    EXPECT_NE(e.status().message().text.find("is a FIFO (named pipe), not a regular file"),
              std::string::npos)
        << e.status().message().text;
    EXPECT_TRUE(e.document().path().empty());
}

TEST(EditorFiles, SaveRefusesAReadOnlySceneAndKeepsTheChanges) {
    test::TempDir dir;
    const std::filesystem::path p = dir.path() / "locked.json";
    Scene s;
    s.curve.points = {{0.0, 0.0}, {10.0, 5.0}};
    ASSERT_TRUE(write_scene_file(p, s));
    const std::string before = text_of(p);
    ASSERT_EQ(::chmod(p.c_str(), 0444), 0);
    Document doc(s, p);
    (void)doc.apply("edit", AppendPoint{{20.0, 0.0}});
    const Status saved = doc.save();
    ASSERT_FALSE(saved);
    EXPECT_NE(saved.error().message.find("read-only"), std::string::npos) << saved.error().message;
    EXPECT_TRUE(doc.dirty()) << "the changes are still unsaved";
    EXPECT_EQ(text_of(p), before);
    struct stat st {};
    ASSERT_EQ(::stat(p.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0444u);
}

} // namespace
} // namespace mp
