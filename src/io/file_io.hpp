// Reading and writing whole files, the POSIX way the editor and the CLI need (docs/reliability.md):
// only regular files are read (a FIFO or a device never blocks or floods the caller), and every
// write is atomic and leaves what is not an ordinary file alone.
#pragma once

#include "core/expected.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace mp {

// The whole file, at most `max_bytes` of it (more is an Error naming the limit). Opened with
// O_NONBLOCK and checked with fstat() after the open, so there is no window in which a FIFO could
// be swapped in: anything but a regular file (directory, FIFO, device, socket) is refused with
// what it is. Errors name the file; nothing throws.
Expected<std::string> read_regular_file(const std::filesystem::path& path, std::size_t max_bytes);

// The same opening and checks, without reading: a regular file of at most `max_bytes`, open for
// blocking reads, for a reader that reads it in chunks (the scene reader). Closed by the
// destructor.
class RegularFile {
public:
    static Expected<RegularFile> open(const std::filesystem::path& path, std::size_t max_bytes);
    RegularFile(RegularFile&& other) noexcept
        : m_fd(other.m_fd), m_size(other.m_size), m_path(std::move(other.m_path)) {
        other.m_fd = -1;
    }
    RegularFile& operator=(RegularFile&&) = delete;
    RegularFile(const RegularFile&) = delete;
    ~RegularFile();
    // Up to `capacity` bytes from `offset` (pread, EINTR retried); 0 at the end.
    Expected<std::size_t> read_at(std::uint64_t offset, char* buffer, std::size_t capacity) const;
    const std::filesystem::path& path() const { return m_path; }
    std::uint64_t size_when_opened() const { return m_size; }

private:
    RegularFile(int fd, std::uint64_t size, std::filesystem::path path)
        : m_fd(fd), m_size(size), m_path(std::move(path)) {}
    int m_fd = -1;
    std::uint64_t m_size = 0;
    std::filesystem::path m_path;
};

// Atomic: writes a temporary file in the same directory (a short name, ".mp-<pid>-<n>.tmp", so a
// target name of up to NAME_MAX bytes saves), fsyncs it, renames it over the target and fsyncs
// the directory. An interrupted write leaves the old file intact; temporaries of killed writers
// are removed by the next write in that directory.
// What is replaced:
//   - a symbolic link is followed: the file it points to is replaced, the link stays;
//   - an existing target that is not a regular file (FIFO, device, socket, directory) is refused,
//     as is one with more than one hard link (replacing it would split the links) and one without
//     any write permission bit (a read-only file is not replaced behind its owner's back);
//   - the replaced file keeps its permissions, and its owner and group where the process may set
//     them (root, or a group the user belongs to).
// Errors name `path` (as given) and the problem.
// WriteSync::unflushed skips both fsyncs and the sweep of temporaries, for many cheap files
// written in a row (rendered frames: a crash costs a re-render, while 841 frames spent 0.84 s in
// their 1682 fsyncs and 1706 directory reads, about what rendering them took; strace -c of
// `motionpath render ... --fps 240 --size 320x240`). Still atomic, and as careful about what it
// replaces.
enum class WriteSync { durable, unflushed };
Status write_file_atomically(const std::filesystem::path& path, std::string_view contents,
                             WriteSync sync = WriteSync::durable);

// True when `path` exists and write_file_atomically would refuse it as read-only (no write bit).
bool is_read_only_file(const std::filesystem::path& path);

// `path` made absolute against the working directory, without throwing: an Error when the
// working directory is gone (deleted under the process) or unreadable.
Expected<std::filesystem::path> absolute_path(const std::filesystem::path& path);

} // namespace mp
