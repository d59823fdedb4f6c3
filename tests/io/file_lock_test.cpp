// Recovery-copy locks (issue 12): a lock held by a live process is seen by every other one, and
// vanishes with its owner however it ends (a SIGKILL included).
#include "io/file_io.hpp"
#include "io/file_lock.hpp"

#include "../temp_dir.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

using mp::test::TempDir;

TEST(FileLock, SecondHolderIsRefusedUntilTheFirstLetsGo) {
    const TempDir dir;
    ASSERT_FALSE(dir.path().empty());
    const fs::path p = dir.path() / "copy.lock";
    mp::Expected<mp::FileLock> acquired = mp::FileLock::acquire(p);
    ASSERT_TRUE(acquired) << acquired.error().describe();
    mp::FileLock first = std::move(acquired).value();
    EXPECT_TRUE(mp::FileLock::held_by_other(p));
    const mp::Expected<mp::FileLock> second = mp::FileLock::acquire(p);
    ASSERT_FALSE(second);
    EXPECT_NE(second.error().message.find("locked by another"), std::string::npos);
    first.release_and_remove();
    EXPECT_FALSE(fs::exists(p));
    EXPECT_FALSE(mp::FileLock::held_by_other(p));
    EXPECT_TRUE(mp::FileLock::acquire(p));
}

TEST(FileLock, KilledOwnerReleasesTheLock) {
    const TempDir dir;
    ASSERT_FALSE(dir.path().empty());
    const fs::path p = dir.path() / "copy.lock";
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        mp::Expected<mp::FileLock> lock = mp::FileLock::acquire(p);
        const char ok = lock ? 1 : 0;
        (void)::write(ready[1], &ok, 1);
        for (;;)
            ::pause();
    }
    char ok = 0;
    ASSERT_EQ(::read(ready[0], &ok, 1), 1);
    ASSERT_EQ(ok, 1);
    EXPECT_TRUE(mp::FileLock::held_by_other(p));
    EXPECT_FALSE(mp::FileLock::acquire(p));
    ::kill(child, SIGKILL);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    // The file stays (the owner had no chance to remove it) but nobody holds it.
    EXPECT_TRUE(fs::exists(p));
    EXPECT_FALSE(mp::FileLock::held_by_other(p));
    EXPECT_TRUE(mp::FileLock::acquire(p));
    ::close(ready[0]);
    ::close(ready[1]);
}

TEST(AbsolutePath, DeletedWorkingDirectoryIsAnErrorNotAnException) {
    // In a child: the working directory of the test process stays where it is.
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        const TempDir dir; // removed here (rmdir), as _exit runs no destructor
        if (::chdir(dir.path().c_str()) != 0) ::_exit(10);
        if (::rmdir(dir.path().c_str()) != 0) ::_exit(11);
        try {
            const mp::Expected<fs::path> p = mp::absolute_path("scene.json");
            if (p) ::_exit(12);
            if (p.error().message.find("working directory is gone") == std::string::npos)
                ::_exit(13);
            // An absolute path needs no working directory.
            if (!mp::absolute_path("/tmp/x.json")) ::_exit(14);
        } catch (...) {
            ::_exit(15);
        }
        ::_exit(0);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "child step " << WEXITSTATUS(status) << " failed";
}

} // namespace
