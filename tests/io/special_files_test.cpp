// Special files and odd names (issue 12): reading opens only regular files (a FIFO must not block,
// a device must not be read), writing refuses a target that is not a regular file and leaves
// links, read-only files and owners alone, and a target name of NAME_MAX bytes saves.
#include "io/file_io.hpp"
#include "io/scene_file.hpp"

#include "../temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

using mp::test::TempDir;

std::string contents(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void put(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

// Every name in `dir` (nothing left behind by a refused or failed write).
std::vector<std::string> names(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
        out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(ReadRegularFile, ReadsARegularFileWhole) {
    TempDir dir;
    const std::string text(200'000, 'a');
    put(dir.path() / "f", text);
    const mp::Expected<std::string> r = mp::read_regular_file(dir.path() / "f", 1 << 20);
    ASSERT_TRUE(r) << r.error().describe();
    EXPECT_EQ(*r, text);
    const mp::Expected<std::string> over = mp::read_regular_file(dir.path() / "f", 1000);
    ASSERT_FALSE(over);
    EXPECT_NE(over.error().message.find("limit of 1000"), std::string::npos);
}

TEST(ReadRegularFile, FifoIsRefusedWithoutBlocking) {
    TempDir dir;
    const fs::path fifo = dir.path() / "pipe.json";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    // Without O_NONBLOCK open() would wait for a writer forever (no writer ever comes).
    const mp::Expected<mp::Scene> r = mp::read_scene_file(fifo);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().file, fifo.string());
    EXPECT_EQ(r.error().message, "is a FIFO (named pipe), not a regular file");
}

TEST(ReadRegularFile, DevicesAndDirectoriesAreRefused) {
    const mp::Expected<std::string> zero = mp::read_regular_file("/dev/zero", 1 << 20);
    ASSERT_FALSE(zero);
    EXPECT_EQ(zero.error().message, "is a character device, not a regular file");
    TempDir dir;
    const mp::Expected<std::string> d = mp::read_regular_file(dir.path(), 1 << 20);
    ASSERT_FALSE(d);
    EXPECT_EQ(d.error().message, "is a directory, not a regular file");
}

TEST(WriteAtomically, FifoTargetIsRefusedAndStaysAFifo) {
    TempDir dir;
    const fs::path fifo = dir.path() / "out.csv";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const mp::Status s = mp::write_file_atomically(fifo, "t,s\n");
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("is a FIFO (named pipe), not a regular file"),
              std::string::npos)
        << s.error().message;
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_EQ(names(dir.path()), std::vector<std::string>{"out.csv"});
}

TEST(WriteAtomically, DeviceNodeTargetIsRefusedAndStaysADevice) {
    TempDir dir;
    const fs::path node = dir.path() / "null";
    // A private copy of /dev/null (1, 3): the real one is never a test subject.
    if (::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0) {
        GTEST_SKIP() << "cannot create a device node here (needs root)";
    }
    const mp::Status s = mp::write_scene_file(node, mp::Scene{});
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("character device"), std::string::npos);
    EXPECT_TRUE(fs::is_character_file(node));
    // And the real /dev/null is refused without being touched.
    struct stat before {
    }, after{};
    ASSERT_EQ(::stat("/dev/null", &before), 0);
    EXPECT_FALSE(mp::write_file_atomically("/dev/null", "x"));
    ASSERT_EQ(::stat("/dev/null", &after), 0);
    EXPECT_TRUE(S_ISCHR(after.st_mode));
    EXPECT_EQ(before.st_ino, after.st_ino);
}

TEST(WriteAtomically, SymbolicLinkIsWrittenThroughToItsTarget) {
    TempDir dir;
    fs::create_directory(dir.path() / "real");
    put(dir.path() / "real" / "scene.json", "old");
    const fs::path link = dir.path() / "link.json";
    fs::create_symlink("real/scene.json", link); // relative to the link's directory
    ASSERT_TRUE(mp::write_file_atomically(link, "new"));
    EXPECT_TRUE(fs::is_symlink(link));
    EXPECT_EQ(contents(dir.path() / "real" / "scene.json"), "new");
    // A dangling link creates its target.
    const fs::path dangling = dir.path() / "dangling.json";
    fs::create_symlink("real/later.json", dangling);
    ASSERT_TRUE(mp::write_file_atomically(dangling, "made"));
    EXPECT_TRUE(fs::is_symlink(dangling));
    EXPECT_EQ(contents(dir.path() / "real" / "later.json"), "made");
}

TEST(WriteAtomically, HardLinkedFileIsRefusedAndKeepsBothLinks) {
    TempDir dir;
    put(dir.path() / "a.json", "shared");
    fs::create_hard_link(dir.path() / "a.json", dir.path() / "b.json");
    const mp::Status s = mp::write_file_atomically(dir.path() / "a.json", "changed");
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("2 hard links"), std::string::npos) << s.error().message;
    EXPECT_EQ(fs::hard_link_count(dir.path() / "a.json"), 2u);
    EXPECT_EQ(contents(dir.path() / "b.json"), "shared");
}

TEST(WriteAtomically, ReadOnlyFileIsRefusedAndUnchanged) {
    TempDir dir;
    const fs::path p = dir.path() / "scene.json";
    put(p, "keep me");
    fs::permissions(p, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    EXPECT_TRUE(mp::is_read_only_file(p));
    const mp::Status s = mp::write_file_atomically(p, "overwritten");
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().message.find("read-only"), std::string::npos) << s.error().message;
    EXPECT_EQ(contents(p), "keep me");
    EXPECT_EQ(names(dir.path()), std::vector<std::string>{"scene.json"});
}

TEST(WriteAtomically, KeepsPermissionsAndOwner) {
    TempDir dir;
    const fs::path p = dir.path() / "scene.json";
    put(p, "old");
    ASSERT_EQ(::chmod(p.c_str(), 0640), 0);
    const bool root = ::geteuid() == 0;
    // As root, a file of another user (nobody) stays theirs after the save.
    if (root) {
        ASSERT_EQ(::chown(p.c_str(), 65534, 65534), 0);
    }
    ASSERT_TRUE(mp::write_file_atomically(p, "new"));
    struct stat st {};
    ASSERT_EQ(::stat(p.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0640u);
    EXPECT_EQ(contents(p), "new");
    if (!root) {
        GTEST_SKIP() << "owner part needs root (chown to another user)";
    }
    EXPECT_EQ(st.st_uid, 65534u);
    EXPECT_EQ(st.st_gid, 65534u);
}

TEST(WriteAtomically, NameOfNameMaxBytesSaves) {
    TempDir dir;
    const long name_max = ::pathconf(dir.path().c_str(), _PC_NAME_MAX);
    ASSERT_GT(name_max, 20);
    for (long length : {243L, 250L, name_max}) {
        const fs::path p =
            dir.path() / (std::string(static_cast<std::size_t>(length) - 5, 'n') + ".json");
        const mp::Status s = mp::write_scene_file(p, mp::Scene{});
        ASSERT_TRUE(s) << length << ": " << s.error().describe();
        EXPECT_EQ(mp::read_scene_file(p, mp::SceneReadOptions{false}).value(), mp::Scene{});
        fs::remove(p);
    }
    EXPECT_TRUE(names(dir.path()).empty());
}

} // namespace
