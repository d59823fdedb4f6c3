// Nothing lost (issue 5): saves are atomic. A forked child saves a large scene over and over
// (alternating two versions) while the parent SIGKILLs it at random moments; after every kill the
// file must read back as exactly one of the two versions, never a torn or empty file. Temporary
// files of killed writers must not pile up: after one uninterrupted save the directory holds the
// scene alone.
#include "io/scene_file.hpp"

#include "../temp_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

// About 100 kB of JSON. The kill delays scale with the measured save time, so a kill lands inside
// the save (serializing, write(2), fsync(2), rename(2)) whatever its length; a larger scene only
// makes each round slower (reading it back dominates under the sanitizers).
constexpr int scene_points = 2000;
constexpr int kill_rounds = 30;

mp::Scene large_scene(unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> coordinate(-5000.0, 5000.0);
    mp::Scene scene;
    scene.curve.kind = mp::CurveKind::hermite;
    for (int i = 0; i < scene_points; ++i) {
        scene.curve.points.emplace_back(coordinate(rng), coordinate(rng));
        scene.curve.tangents.emplace_back(coordinate(rng), coordinate(rng));
    }
    scene.motion.spans.front().kind = mp::ProfileKind::sine_constant;
    scene.motion.spans.front().sine_constant = {0.1 + 0.01 * (seed % 7), 0.9};
    scene.motion.set_duration(1.0 + seed);
    return scene;
}

using mp::test::TempDir;

std::vector<std::string> other_files(const fs::path& dir, const fs::path& keep) {
    std::vector<std::string> out;
    for (const fs::directory_entry& e : fs::directory_iterator(dir))
        if (e.path() != keep) out.push_back(e.path().filename().string());
    return out;
}

std::string join(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names)
        out += (out.empty() ? "" : ", ") + n;
    return out;
}

TEST(ReliabilityAtomicSave, KilledWriterLeavesTheOldOrTheNewScene) {
    TempDir dir;
    ASSERT_FALSE(dir.path().empty()) << "mkdtemp failed";
    const fs::path path = dir.path() / "scene.json";
    const mp::Scene first = large_scene(1), second = large_scene(2);
    ASSERT_NE(first, second);

    // One timed save sets the range of the kill delays.
    const auto started = std::chrono::steady_clock::now();
    const mp::Status saved = mp::write_scene_file(path, first);
    ASSERT_TRUE(saved.is_ok()) << saved.error().describe();
    const auto save_time = std::chrono::duration_cast<std::chrono::microseconds>(
        std::chrono::steady_clock::now() - started);
    std::mt19937 rng(20240517);
    std::uniform_int_distribution<long> delay_us(0,
                                                 3 * std::max<long>(save_time.count(), 1000) / 2);

    int saw_first = 0, saw_second = 0, killed_mid_save = 0;
    for (int round = 0; round < kill_rounds; ++round) {
        // The child reports each finished save on a pipe. The parent waits for 0, 1 or 2 of them
        // before a random delay (or, one round in four, for the temporary file), so that kills
        // land before, in and between saves however slow fork and the first save are on a loaded
        // machine (ASan makes both slow).
        int progress[2];
        ASSERT_EQ(::pipe(progress), 0);
        const std::vector<std::string> before = other_files(dir.path(), path);
        const pid_t child = ::fork();
        ASSERT_GE(child, 0) << "fork failed";
        if (child == 0) {
            // The writer: never returns into the test framework. Its first save alternates
            // between the versions from one group of four rounds to the next, so both versions
            // are seen after each kind of wait below.
            ::close(progress[0]);
            for (unsigned i = static_cast<unsigned>(round / 4);; ++i) {
                (void)mp::write_scene_file(path, i % 2 ? first : second);
                const char done = 1;
                if (::write(progress[1], &done, 1) != 1) ::_exit(1); // the parent reports it
            }
        }
        ::close(progress[1]);
        auto new_temporary = [&] {
            for (const std::string& name : other_files(dir.path(), path))
                if (std::find(before.begin(), before.end(), name) == before.end()) return true;
            return false;
        };
        if (round % 4 == 3) {
            // Aim at the file itself: wait until this writer's temporary exists (it is between
            // open(2) and rename(2)), then kill at once. Serializing, which comes first, is most
            // of a save under ASan, so random delays alone can miss this window.
            const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
            while (!new_temporary() && std::chrono::steady_clock::now() < give_up)
                std::this_thread::sleep_for(std::chrono::microseconds(20));
        } else {
            for (int wait = 0; wait < round % 4; ++wait) {
                char done = 0;
                ASSERT_EQ(::read(progress[0], &done, 1), 1)
                    << "the writer stopped in round " << round;
            }
            std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
        }
        ::kill(child, SIGKILL);
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        ::close(progress[0]);
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
            << "the writer ended on its own (status " << status << ") in round " << round;

        // A temporary file that was not there before this writer: it was killed inside a write.
        killed_mid_save += new_temporary();

        const mp::Expected<mp::Scene> read = mp::read_scene_file(path);
        ASSERT_TRUE(read.has_value()) << "round " << round << ": " << read.error().describe();
        const bool is_first = *read == first, is_second = *read == second;
        ASSERT_TRUE(is_first || is_second) << "round " << round << ": a mix of two saves";
        saw_first += is_first;
        saw_second += is_second;
    }
    // Both versions turned up and some kills interrupted a save: the test did hit the window.
    EXPECT_GT(saw_first, 0);
    EXPECT_GT(saw_second, 0);
    EXPECT_GT(killed_mid_save, 0);

    const std::vector<std::string> stale = other_files(dir.path(), path);
    const mp::Status clean = mp::write_scene_file(path, first);
    ASSERT_TRUE(clean.is_ok()) << clean.error().describe();
    const std::vector<std::string> left = other_files(dir.path(), path);
    EXPECT_TRUE(left.empty()) << left.size()
                              << " temporary files of killed writers are still there "
                              << "after an uninterrupted save (" << stale.size()
                              << " before it): " << join(left);
}

TEST(ReliabilityAtomicSave, FailedSaveLeavesNothingBehind) {
    TempDir dir;
    ASSERT_FALSE(dir.path().empty());
    const mp::Scene scene = large_scene(3);
    // The target is a directory: rename() fails after the temporary file was written.
    const fs::path target = dir.path() / "taken";
    fs::create_directory(target);
    const mp::Status onto_directory = mp::write_scene_file(target, scene);
    ASSERT_FALSE(onto_directory.is_ok());
    EXPECT_EQ(onto_directory.error().file, target.string());
    EXPECT_FALSE(onto_directory.error().message.empty());
    EXPECT_EQ(other_files(dir.path(), target), std::vector<std::string>{});

    // A directory that does not exist: nothing can be created at all.
    const fs::path nowhere = dir.path() / "missing" / "scene.json";
    const mp::Status no_dir = mp::write_scene_file(nowhere, scene);
    ASSERT_FALSE(no_dir.is_ok());
    EXPECT_EQ(no_dir.error().file, nowhere.string());
}

} // namespace
