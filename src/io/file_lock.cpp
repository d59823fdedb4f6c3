#include "file_lock.hpp"

#include <cerrno>
#include <cstring>
#include <utility>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace mp {

Expected<FileLock> FileLock::acquire(const std::filesystem::path& path) {
    const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW, 0600);
    if (fd < 0)
        return Error{path.string(), "",
                     std::string("cannot create the lock: ") + std::strerror(errno)};
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
        const int saved = errno;
        ::close(fd);
        return Error{path.string(), "",
                     saved == EWOULDBLOCK ? std::string("is locked by another running editor")
                                          : std::string("cannot lock: ") + std::strerror(saved)};
    }
    FileLock lock;
    lock.m_fd = fd;
    lock.m_path = path;
    return lock;
}

bool FileLock::held_by_other(const std::filesystem::path& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) return false;
    // flock locks belong to the open file description: this probe conflicts even with a lock this
    // process holds through another descriptor, which is what "another editor" needs in tests
    // running two editors in one process.
    const bool locked = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    ::close(fd);
    return locked;
}

FileLock::FileLock(FileLock&& other) noexcept
    : m_fd(std::exchange(other.m_fd, -1)), m_path(std::move(other.m_path)) {}

FileLock& FileLock::operator=(FileLock&& other) noexcept {
    if (this != &other) {
        if (m_fd >= 0) ::close(m_fd);
        m_fd = std::exchange(other.m_fd, -1);
        m_path = std::move(other.m_path);
    }
    return *this;
}

FileLock::~FileLock() {
    if (m_fd >= 0) ::close(m_fd);
}

void FileLock::release_and_remove() {
    if (m_fd < 0) return;
    // Unlink while still holding it: no other process can take a lock on a name about to vanish
    // and then lose it.
    ::unlink(m_path.c_str());
    ::close(m_fd);
    m_fd = -1;
}

} // namespace mp
