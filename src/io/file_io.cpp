#include "file_io.hpp"

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

namespace mp {

namespace {

namespace fs = std::filesystem;

Error io_error(const fs::path& path, const std::string& what, int error_number) {
    return Error{path.string(), "", what + ": " + std::strerror(error_number)};
}

const char* kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
    if (S_ISCHR(mode)) return "a character device";
    if (S_ISBLK(mode)) return "a block device";
    if (S_ISSOCK(mode)) return "a socket";
    if (S_ISLNK(mode)) return "a symbolic link";
    return "not a regular file";
}

// Closes a descriptor on every path out of a function.
class Fd {
public:
    explicit Fd(int fd) : m_fd(fd) {}
    ~Fd() {
        if (m_fd >= 0) ::close(m_fd);
    }
    Fd(const Fd&) = delete;
    Fd& operator=(const Fd&) = delete;
    int get() const { return m_fd; }
    int release() {
        const int fd = m_fd;
        m_fd = -1;
        return fd;
    }

private:
    int m_fd;
};

std::atomic<unsigned> temp_counter{0};
constexpr std::string_view temp_prefix = ".mp-";
constexpr std::string_view temp_suffix = ".tmp";

// Removes the temporaries that writers killed mid-write left in `dir` (a kill cannot be cleaned
// up after by the process itself). Only those whose process is gone: another live process may be
// writing right now. A reused PID merely postpones the cleanup to a later write.
void remove_stale_temporaries(const fs::path& dir) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.size() <= temp_prefix.size() + temp_suffix.size() ||
            name.compare(0, temp_prefix.size(), temp_prefix) != 0 ||
            name.compare(name.size() - temp_suffix.size(), temp_suffix.size(), temp_suffix) != 0)
            continue;
        const char* first = name.data() + temp_prefix.size();
        const char* last = name.data() + name.size();
        long pid = 0;
        const auto [end, error] = std::from_chars(first, last, pid);
        if (error != std::errc() || end == first || *end != '-' || pid <= 0) continue;
        if (pid == ::getpid()) continue;
        if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) {
            std::error_code ignored;
            fs::remove(entry.path(), ignored);
        }
    }
}

// The file a write to `requested` replaces: a symbolic link's target (resolved relative to the
// link's directory, chains followed), else `requested` itself.
fs::path write_target(const fs::path& requested) {
    std::error_code ec;
    fs::path path = requested;
    for (int hops = 0; hops < 40 && fs::is_symlink(path, ec); ++hops) {
        const fs::path target = fs::read_symlink(path, ec);
        if (ec) break;
        path = target.is_absolute() ? target : path.parent_path() / target;
    }
    return path;
}

} // namespace

Expected<RegularFile> RegularFile::open(const fs::path& path, std::size_t max_bytes) {
    Fd fd(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY));
    if (fd.get() < 0) return io_error(path, "cannot open", errno);
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0) return io_error(path, "cannot inspect", errno);
    if (!S_ISREG(st.st_mode))
        return Error{path.string(), "",
                     std::string("is ") + kind_of(st.st_mode) + ", not a regular file"};
    if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
        return Error{path.string(), "",
                     "is " + std::to_string(st.st_size) + " bytes, more than the limit of " +
                         std::to_string(max_bytes)};
    // Blocking reads from here on: a regular file never blocks for long, and O_NONBLOCK has no
    // meaning for it anyway.
    const int flags = ::fcntl(fd.get(), F_GETFL);
    if (flags >= 0) ::fcntl(fd.get(), F_SETFL, flags & ~O_NONBLOCK);
    return RegularFile(fd.release(), static_cast<std::uint64_t>(st.st_size), path);
}

RegularFile::~RegularFile() {
    if (m_fd >= 0) ::close(m_fd);
}

Expected<std::size_t> RegularFile::read_at(std::uint64_t offset, char* buffer,
                                           std::size_t capacity) const {
    for (;;) {
        const ssize_t n = ::pread(m_fd, buffer, capacity, static_cast<off_t>(offset));
        if (n >= 0) return static_cast<std::size_t>(n);
        if (errno != EINTR) return io_error(m_path, "cannot read", errno);
    }
}

Expected<std::string> read_regular_file(const fs::path& path, std::size_t max_bytes) {
    Expected<RegularFile> file = RegularFile::open(path, max_bytes);
    if (!file) return file.error();
    std::string text;
    text.reserve(static_cast<std::size_t>(file->size_when_opened()));
    char buffer[1 << 16];
    for (;;) {
        const Expected<std::size_t> n = file->read_at(text.size(), buffer, sizeof buffer);
        if (!n) return n.error();
        if (*n == 0) break;
        text.append(buffer, *n);
        // The file may grow while it is read.
        if (text.size() > max_bytes)
            return Error{path.string(), "",
                         "is larger than the limit of " + std::to_string(max_bytes) + " bytes"};
    }
    return text;
}

bool is_read_only_file(const fs::path& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && (st.st_mode & 0222) == 0;
}

Expected<fs::path> absolute_path(const fs::path& path) {
    if (path.is_absolute()) return path;
    std::error_code ec;
    const fs::path cwd = fs::current_path(ec);
    if (ec || cwd.empty())
        return Error{path.string(), "",
                     "cannot be made absolute: the working directory is gone (" +
                         (ec ? ec.message() : std::string("unknown")) + ")"};
    return cwd / path;
}

Status write_file_atomically(const fs::path& requested, std::string_view contents, WriteSync sync) {
    const fs::path path = write_target(requested);
    struct stat existing {};
    const bool exists = ::lstat(path.c_str(), &existing) == 0;
    if (!exists && errno != ENOENT) return io_error(requested, "cannot inspect", errno);
    if (exists) {
        if (!S_ISREG(existing.st_mode))
            return Error{requested.string(), "",
                         std::string("is ") + kind_of(existing.st_mode) +
                             ", not a regular file; it was left as it is (nothing written)"};
        if ((existing.st_mode & 0222) == 0)
            return Error{requested.string(), "",
                         "is read-only; it was left as it is (make it writable, or save under "
                         "another name)"};
        if (existing.st_nlink > 1)
            return Error{requested.string(), "",
                         "has " + std::to_string(existing.st_nlink) +
                             " hard links; replacing it would split them, so it was left as it "
                             "is (save under another name)"};
    }
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    // A hidden temporary beside the target (rename() is atomic only within one file system), with
    // a short name of its own: the target's name may already be NAME_MAX bytes long.
    const fs::path temp =
        dir / (std::string(temp_prefix) + std::to_string(::getpid()) + "-" +
               std::to_string(temp_counter.fetch_add(1)) + std::string(temp_suffix));

    Fd fd(::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666));
    if (fd.get() < 0) return io_error(requested, "cannot create file " + temp.string(), errno);
    auto fail = [&](const std::string& what) {
        const int saved = errno;
        ::close(fd.release());
        ::unlink(temp.c_str());
        return io_error(requested, what, saved);
    };
    if (exists) {
        // The owner first (fchown may clear set-id bits), then the permissions. Not allowed to
        // give the file away (an ordinary user saving another's group-writable file): the new
        // file is the writer's, as with any editor that saves by rename.
        if (existing.st_uid != ::geteuid() || existing.st_gid != ::getegid())
            (void)::fchown(fd.get(), existing.st_uid, existing.st_gid);
        ::fchmod(fd.get(), existing.st_mode & 07777);
    }

    const char* data = contents.data();
    std::size_t left = contents.size();
    while (left > 0) {
        const ssize_t written = ::write(fd.get(), data, left);
        if (written < 0) {
            if (errno == EINTR) continue;
            return fail("cannot write " + temp.string());
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
    const bool durable = sync == WriteSync::durable;
    if (durable && ::fsync(fd.get()) != 0) return fail("cannot flush " + temp.string());
    if (::close(fd.release()) != 0) {
        const int saved = errno;
        ::unlink(temp.c_str());
        return io_error(requested, "cannot close " + temp.string(), saved);
    }
    if (::rename(temp.c_str(), path.c_str()) != 0) {
        const int saved = errno;
        ::unlink(temp.c_str());
        return io_error(requested, "cannot replace the file", saved);
    }
    if (!durable) return Status::ok();
    // The rename itself is durable only once the directory is flushed.
    Fd dir_fd(::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (dir_fd.get() >= 0) {
        const int result = ::fsync(dir_fd.get());
        const int saved = errno;
        // Some file systems cannot fsync a directory (EINVAL); the data is safe regardless.
        if (result != 0 && saved != EINVAL)
            return io_error(requested, "cannot flush the directory", saved);
    }
    remove_stale_temporaries(dir);
    return Status::ok();
}

} // namespace mp
