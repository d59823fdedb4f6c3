// The scene reader's memory: a file near the 64 MiB limit is read in chunks (SceneTextSource), so
// reading it costs a bounded amount beyond what the process had, not its size. Each read runs in
// a forked child that reports its peak resident memory (VmHWM of /proc/self/status) before and
// after; the whole-text reader this replaced added the file's 64 MiB, and more for a tree.
#include "core/scene_json.hpp"
#include "io/scene_file.hpp"

#include "../temp_dir.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// kB of a "Name:   123 kB" line of /proc/self/status, or -1.
long status_kb(const char* name) {
    std::FILE* f = std::fopen("/proc/self/status", "r");
    if (!f) return -1;
    char line[256];
    long kb = -1;
    const std::size_t n = std::char_traits<char>::length(name);
    while (std::fgets(line, sizeof line, f))
        if (std::char_traits<char>::compare(line, name, n) == 0 && line[n] == ':')
            kb = std::strtol(line + n + 1, nullptr, 10);
    std::fclose(f);
    return kb;
}

struct ChildRead {
    long rss_before_kb = -1; // VmRSS just before the read
    long hwm_after_kb = -1;  // VmHWM just after it
    int ok = -1;             // 1: read, 0: refused
};

// read_scene_file(path) in a forked child; its memory figures through a pipe.
ChildRead read_in_child(const fs::path& path) {
    int fds[2];
    if (::pipe(fds) != 0) return {};
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        ChildRead r;
        r.rss_before_kb = status_kb("VmRSS");
        // The peak so far is the parent's; the child's own peak starts at its current RSS
        // (writing 5 to clear_refs resets VmHWM to VmRSS).
        if (std::FILE* c = std::fopen("/proc/self/clear_refs", "w")) {
            std::fputs("5", c);
            std::fclose(c);
        }
        const auto scene = mp::read_scene_file(path);
        r.ok = scene.has_value() ? 1 : 0;
        r.hwm_after_kb = status_kb("VmHWM");
        [[maybe_unused]] const ssize_t w = ::write(fds[1], &r, sizeof r);
        ::_exit(0);
    }
    ::close(fds[1]);
    ChildRead r;
    if (pid < 0 || ::read(fds[0], &r, sizeof r) != static_cast<ssize_t>(sizeof r)) r = {};
    ::close(fds[0]);
    int status = 0;
    if (pid > 0) ::waitpid(pid, &status, 0);
    return r;
}

using mp::test::TempDir;

// Written piece by piece, so this process never holds the text either.
void write_padded(const fs::path& path, const std::string& head, std::size_t pad_bytes, char pad,
                  const std::string& tail) {
    std::ofstream out(path, std::ios::binary);
    out << head;
    const std::string block(1 << 16, pad);
    for (std::size_t left = pad_bytes; left > 0;) {
        const std::size_t n = std::min(left, block.size());
        out.write(block.data(), static_cast<std::streamsize>(n));
        left -= n;
    }
    out << tail;
}

// Growth allowed beyond the RSS before the read: the 64 KiB chunk, the parser's state, the tree of
// 100 000 points (about 10 MB), allocator slack. A whole-text reader needs 64 MiB more.
constexpr long max_growth_kb = 24 * 1024;
constexpr std::size_t near_limit = mp::max_scene_file_bytes - 4096;

// 100 000 points (the most a scene may have), each on a line padded to ~670 bytes: a valid
// scene of ~64 MiB that every pass reads to its end and whose tree is built.
TEST(SceneReaderMemory, AValidSceneNearTheLimitIsReadInBoundedMemory) {
#if defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer keeps freed blocks in quarantine and pads each with red zones, so the
    // peak says nothing about the reader; the Release run measures it.
    GTEST_SKIP() << "memory bounds are measured without AddressSanitizer";
#endif
    TempDir dir;
    const fs::path file = dir.path() / "padded.json";
    {
        std::ofstream out(file, std::ios::binary);
        out << "{\"version\": 1, \"curve\": {\"kind\": \"linear\", \"points\": [";
        const std::size_t points = 100000;
        const std::string pad(near_limit / points - 40, ' ');
        for (std::size_t i = 0; i < points; ++i)
            out << (i ? "," : "") << "\n" << pad << "[" << i << ".125, " << (i % 977) << ".5]";
        out << "]}, \"motion\": {\"profile\": \"sine\", \"duration\": 2}}";
    }
    ASSERT_GT(fs::file_size(file), mp::max_scene_file_bytes - (2u << 20));
    ASSERT_LE(fs::file_size(file), mp::max_scene_file_bytes);
    const ChildRead r = read_in_child(file);
    ASSERT_EQ(r.ok, 1) << "the padded scene is valid";
    ASSERT_GT(r.rss_before_kb, 0);
    std::printf("valid 64 MiB scene, 100 000 points: RSS before %ld kB, peak after %ld kB\n",
                r.rss_before_kb, r.hwm_after_kb);
    EXPECT_LT(r.hwm_after_kb - r.rss_before_kb, max_growth_kb);
}

// 64 MiB of spaces inside a valid scene: the lexer would keep them all (it keeps the white
// space before each token), so a run over max_scene_blank_run is refused, at its start.
TEST(SceneReaderMemory, LongRunsOfWhiteSpaceAreRefusedWithTheirPlace) {
    TempDir dir;
    const fs::path file = dir.path() / "spaces.json";
    write_padded(file, "{\"version\": 1,\n \"curve\":", near_limit, ' ',
                 "{\"kind\": \"linear\", \"points\": [[0, 0], [1, 0]]}}");
    const auto r = mp::read_scene_file(file);
    ASSERT_FALSE(r.has_value());
    EXPECT_NE(r.error().message.find("white space in a row from line 2, column 10 (byte 24)"),
              std::string::npos)
        << r.error().describe();
    const ChildRead child = read_in_child(file);
    EXPECT_EQ(child.ok, 0);
    EXPECT_LT(child.hwm_after_kb - child.rss_before_kb, max_growth_kb);
    // A run at the limit is fine.
    write_padded(file, "{\"version\": 1, \"curve\":", mp::max_scene_blank_run, ' ',
                 "{\"kind\": \"linear\", \"points\": [[0, 0], [1, 0]]}, \"motion\": "
                 "{\"profile\": \"sine\", \"duration\": 2}}");
    const auto ok = mp::read_scene_file(file);
    EXPECT_TRUE(ok.has_value()) << ok.error().describe();
}

TEST(SceneReaderMemory, TwentyMillionEmptyArraysAreRefusedInBoundedMemory) {
    TempDir dir;
    const fs::path file = dir.path() / "arrays.json";
    std::string block;
    for (int i = 0; i < 4096; ++i)
        block += "[],";
    {
        std::ofstream out(file, std::ios::binary);
        out << "{\"version\":1,\"x\":[";
        for (std::size_t written = 0; written + block.size() < near_limit; written += block.size())
            out << block;
        out << "[]]}";
    }
    const ChildRead r = read_in_child(file);
    ASSERT_EQ(r.ok, 0) << "refused: too many values";
    std::printf("21 M empty arrays: RSS before %ld kB, peak after %ld kB\n", r.rss_before_kb,
                r.hwm_after_kb);
    EXPECT_LT(r.hwm_after_kb - r.rss_before_kb, max_growth_kb);
}

} // namespace
