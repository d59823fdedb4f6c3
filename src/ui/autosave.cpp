#include "autosave.hpp"

#include "io/file_io.hpp"
#include "io/scene_file.hpp"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <sstream>
#include <system_error>

namespace mp {

std::filesystem::path default_state_dir() {
    if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg != nullptr && xdg[0] == '/')
        return std::filesystem::path(xdg) / "motionpath";
    if (const char* home = std::getenv("HOME"); home != nullptr && home[0] != '\0')
        return std::filesystem::path(home) / ".local" / "state" / "motionpath";
    return {};
}

namespace {

std::filesystem::path source_file(const std::filesystem::path& dir) {
    return dir / "recovery-source.txt";
}

Status ensure_dir(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return Error{dir.string(), "", "cannot create the directory: " + ec.message()};
    return Status::ok();
}

} // namespace

Autosave::Autosave(std::filesystem::path state_dir, double interval)
    : m_dir(std::move(state_dir)), m_interval(interval) {}

std::filesystem::path Autosave::recovery_path() const {
    return m_dir.empty() ? std::filesystem::path{} : m_dir / "recovery.json";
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

    m_last_write = now;
    m_written_revision = doc.revision();
    if (Status s = ensure_dir(m_dir); !s) return s;
    if (Status s = write_scene_file(recovery_path(), doc.scene()); !s) return s;
    const std::filesystem::path source =
        doc.path().empty() ? std::filesystem::path{} : std::filesystem::absolute(doc.path());
    return write_file_atomically(source_file(m_dir), source.string() + "\n");
}

void Autosave::clear() {
    if (!enabled()) return;
    std::error_code ec;
    std::filesystem::remove(recovery_path(), ec);
    std::filesystem::remove(source_file(m_dir), ec);
    m_written_revision = 0;
    m_dirty_since = -1.0;
}

std::optional<Expected<Autosave::Recovery>> Autosave::find_recovery() const {
    if (!enabled()) return std::nullopt;
    std::error_code ec;
    if (!std::filesystem::exists(recovery_path(), ec)) return std::nullopt;
    // A recovery copy may hold a curve still being built (one point, a short Bezier).
    Expected<Scene> scene = read_scene_file(recovery_path(), SceneReadOptions{false});
    if (!scene) return Expected<Recovery>(scene.error());

    Recovery r{std::move(scene).value(), {}, {}};
    std::ifstream in(source_file(m_dir));
    std::string line;
    if (in && std::getline(in, line)) r.source = line;

    const auto when = std::filesystem::last_write_time(recovery_path(), ec);
    if (!ec) {
        // file_clock -> system_clock: through the difference of their "now"s (C++20's clock_cast
        // is not in libstdc++ 12 for file_clock on every platform).
        const auto sys = std::chrono::time_point_cast<std::chrono::system_clock::duration>(
            when - std::filesystem::file_time_type::clock::now() +
            std::chrono::system_clock::now());
        const std::time_t t = std::chrono::system_clock::to_time_t(sys);
        std::tm tm{};
        localtime_r(&t, &tm);
        char buf[32];
        std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", &tm);
        r.saved_at = buf;
    }
    return Expected<Recovery>(std::move(r));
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
