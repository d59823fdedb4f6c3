// An advisory lock on a file, held for the lifetime of the object (flock(2), exclusive). The
// kernel drops it when the process ends however it ends (a kill included), so "locked" means
// "its owner is alive". The editor's recovery copies use it: a live editor's copy is never
// offered to, or removed by, another editor.
#pragma once

#include "core/expected.hpp"

#include <filesystem>

namespace mp {

class FileLock {
public:
    FileLock() = default;
    // Creates `path` if needed and locks it without waiting. An Error when another process
    // holds it (or the file cannot be created).
    static Expected<FileLock> acquire(const std::filesystem::path& path);
    // True when a live process holds the lock on `path` (a missing file is not locked).
    static bool held_by_other(const std::filesystem::path& path);

    FileLock(FileLock&& other) noexcept;
    FileLock& operator=(FileLock&& other) noexcept;
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;
    ~FileLock();

    bool held() const { return m_fd >= 0; }
    const std::filesystem::path& path() const { return m_path; }
    // Unlocks and deletes the lock file.
    void release_and_remove();

private:
    int m_fd = -1;
    std::filesystem::path m_path;
};

} // namespace mp
