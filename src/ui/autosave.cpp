#include "autosave.hpp"

#include "io/file_io.hpp"
#include "io/scene_file.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace mp {

std::filesystem::path default_state_dir() {
    if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg != nullptr && xdg[0] == '/')
        return std::filesystem::path(xdg) / "motionpath";
    if (const char* home = std::getenv("HOME"); home != nullptr && home[0] != '\0')
        return std::filesystem::path(home) / ".local" / "state" / "motionpath";
    return {};
}

namespace {

namespace fs = std::filesystem;

constexpr std::string_view copy_header = "motionpath recovery copy 1\n";
constexpr std::string_view source_prefix = "source: ";

fs::path copies_dir(const fs::path& state) {
    return state / "recovery";
}
// Earlier versions: one copy per user.
fs::path legacy_copy(const fs::path& state) {
    return state / "recovery.json";
}
fs::path legacy_source(const fs::path& state) {
    return state / "recovery-source.txt";
}
fs::path lock_of(const fs::path& copy) {
    fs::path p = copy;
    p.replace_extension(".lock");
    return p;
}

Status ensure_dir(const fs::path& dir) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return Error{dir.string(), "", "cannot create the directory: " + ec.message()};
    return Status::ok();
}

// A file name can hold any byte but NUL and '/': the three that would break the line are escaped.
std::string encode_source(const std::string& path) {
    std::string out;
    for (char c : path) {
        if (c == '%')
            out += "%25";
        else if (c == '\n')
            out += "%0A";
        else if (c == '\r')
            out += "%0D";
        else
            out += c;
    }
    return out;
}

std::string decode_source(std::string_view text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '%' && i + 2 < text.size()) {
            const std::string_view code = text.substr(i + 1, 2);
            if (code == "25" || code == "0A" || code == "0D") {
                out += code == "25" ? '%' : code == "0A" ? '\n' : '\r';
                i += 2;
                continue;
            }
        }
        out += text[i];
    }
    return out;
}

std::string local_time_of(const fs::path& file) {
    std::error_code ec;
    const auto when = fs::last_write_time(file, ec);
    if (ec) return {};
    // file_clock -> system_clock: through the difference of their "now"s (C++20's clock_cast
    // is not in libstdc++ 12 for file_clock on every platform).
    const auto sys = std::chrono::time_point_cast<std::chrono::system_clock::duration>(
        when - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
    const std::time_t t = std::chrono::system_clock::to_time_t(sys);
    std::tm tm{};
    localtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", &tm);
    return buf;
}

Expected<Autosave::Recovery> read_copy(const fs::path& copy) {
    Expected<std::string> text = read_regular_file(copy, max_scene_file_bytes + 8192);
    if (!text) return text.error();
    std::string_view rest = *text;
    if (rest.substr(0, copy_header.size()) != copy_header)
        return Error{copy.string(), "", "is not a motionpath recovery copy (no header line)"};
    rest.remove_prefix(copy_header.size());
    const std::size_t eol = rest.find('\n');
    if (eol == std::string_view::npos || rest.substr(0, source_prefix.size()) != source_prefix)
        return Error{copy.string(), "", "is not a motionpath recovery copy (no source line)"};
    Autosave::Recovery r;
    r.source = decode_source(rest.substr(source_prefix.size(), eol - source_prefix.size()));
    // A recovery copy may hold a curve still being built (one point, a short Bezier).
    Expected<Scene> scene =
        parse_scene(rest.substr(eol + 1), copy.string(), SceneReadOptions{false});
    if (!scene) return scene.error();
    r.scene = std::move(scene).value();
    r.saved_at = local_time_of(copy);
    r.copy = copy;
    return r;
}

Expected<Autosave::Recovery> read_legacy_copy(const fs::path& state) {
    Expected<Scene> scene = read_scene_file(legacy_copy(state), SceneReadOptions{false});
    if (!scene) return scene.error();
    Autosave::Recovery r{
        std::move(scene).value(), {}, local_time_of(legacy_copy(state)), legacy_copy(state)};
    std::ifstream in(legacy_source(state));
    std::string line;
    if (in && std::getline(in, line)) r.source = line;
    return r;
}

std::atomic<unsigned> editor_counter{0};

} // namespace

Autosave::Autosave(std::filesystem::path state_dir, double interval)
    : m_dir(std::move(state_dir)), m_interval(interval) {
    // Unique per editor, also across a reused pid: the start time and a counter (tests run
    // several editors in one process) go into it.
    const auto since_epoch = std::chrono::system_clock::now().time_since_epoch();
    m_id =
        std::to_string(::getpid()) + "-" +
        std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(since_epoch).count()) +
        "-" + std::to_string(editor_counter.fetch_add(1));
}

Autosave::~Autosave() {
    if (!m_lock.held()) return;
    std::error_code ec;
    if (!fs::exists(recovery_path(), ec)) m_lock.release_and_remove();
    // Otherwise the lock closes with the object and the copy waits for the next start.
}

std::filesystem::path Autosave::recovery_path() const {
    return m_dir.empty() ? fs::path{} : copies_dir(m_dir) / (m_id + ".json");
}

Status Autosave::write_copy(const Document& doc) {
    if (Status s = ensure_dir(copies_dir(m_dir)); !s) return s;
    // The lock before the first copy: no other editor may ever see this copy unlocked.
    if (!m_lock.held()) {
        Expected<FileLock> lock = FileLock::acquire(lock_of(recovery_path()));
        if (!lock) return lock.error();
        m_lock = std::move(lock).value();
    }
    // The path was made absolute when the document was opened; should it still be relative (the
    // working directory gone since), it is kept as it is rather than failing the copy.
    fs::path source = doc.path();
    if (!source.empty()) {
        if (Expected<fs::path> absolute = absolute_path(source)) source = *absolute;
    }
    std::string text(copy_header);
    text += source_prefix;
    text += encode_source(source.string());
    text += '\n';
    text += scene_to_json(doc.scene());
    return write_file_atomically(recovery_path(), text);
}

std::optional<Status> Autosave::tick(double now, const Document& doc) {
    if (!enabled()) return std::nullopt;
    if (!doc.dirty()) {
        m_dirty_since = -1.0;
        return std::nullopt;
    }
    if (m_dirty_since < 0.0) m_dirty_since = now;
    if (doc.revision() == m_written_revision) return std::nullopt;
    const double since = m_last_write > m_dirty_since ? m_last_write : m_dirty_since;
    if (now - since < m_interval) return std::nullopt;

    m_last_write = now; // success or not: the next attempt is an interval away
    Status s = write_copy(doc);
    if (s) m_written_revision = doc.revision();
    return s;
}

void Autosave::clear() {
    if (!enabled()) return;
    std::error_code ec;
    fs::remove(recovery_path(), ec);
    m_written_revision = 0;
    m_dirty_since = -1.0;
}

std::optional<Expected<Autosave::Recovery>> Autosave::find_recovery() const {
    if (!enabled()) return std::nullopt;
    std::optional<Expected<Recovery>> unreadable;
    std::error_code ec;
    std::vector<fs::path> copies;
    for (const auto& entry : fs::directory_iterator(copies_dir(m_dir), ec))
        if (entry.path().extension() == ".json") copies.push_back(entry.path());
    std::sort(copies.begin(), copies.end());
    for (const fs::path& copy : copies) {
        if (copy == recovery_path() || FileLock::held_by_other(lock_of(copy))) continue;
        Expected<Recovery> r = read_copy(copy);
        if (r) return r;
        if (!unreadable) unreadable = std::move(r);
    }
    if (fs::exists(legacy_copy(m_dir), ec)) {
        Expected<Recovery> r = read_legacy_copy(m_dir);
        if (r || !unreadable) return r;
    }
    return unreadable;
}

Status Autosave::adopt(const Recovery& r, const Document& doc) {
    if (!enabled()) return Status::ok();
    if (Status s = write_copy(doc); !s) return s; // theirs stays: nothing is lost
    m_written_revision = doc.revision();
    discard(r);
    return Status::ok();
}

void Autosave::discard(const Recovery& r) {
    if (!enabled() || r.copy.empty() || r.copy == recovery_path()) return;
    std::error_code ec;
    if (r.copy == legacy_copy(m_dir)) {
        fs::remove(legacy_copy(m_dir), ec);
        fs::remove(legacy_source(m_dir), ec);
        return;
    }
    // Take the dead editor's lock first, so that no one else is deciding about it meanwhile.
    Expected<FileLock> lock = FileLock::acquire(lock_of(r.copy));
    if (!lock) return; // its editor is alive after all
    fs::remove(r.copy, ec);
    FileLock held = std::move(lock).value();
    held.release_and_remove();
}

// -------------------------------------------------------------------------------------------------

RecentFiles::RecentFiles(std::filesystem::path state_dir) {
    if (state_dir.empty()) return;
    m_file = state_dir / "recent-files.txt";
    std::ifstream in(m_file);
    std::string line;
    while (m_entries.size() < max_entries && std::getline(in, line))
        if (!line.empty()) m_entries.emplace_back(line);
}

void RecentFiles::add(const std::filesystem::path& path) {
    std::error_code ec;
    std::filesystem::path p = std::filesystem::absolute(path, ec);
    if (ec) p = path;
    p = p.lexically_normal();
    std::erase(m_entries, p);
    m_entries.insert(m_entries.begin(), p);
    if (m_entries.size() > max_entries) m_entries.resize(max_entries);
    if (m_file.empty()) return;
    if (!ensure_dir(m_file.parent_path())) return;
    std::ostringstream out;
    for (const auto& e : m_entries)
        out << e.string() << "\n";
    (void)write_file_atomically(m_file, out.str());
}

} // namespace mp
