// Recovery copies (issue 5, "nothing lost"): while the document has unsaved changes the editor
// writes it every `interval` seconds to <state dir>/recovery.json with mp::write_scene_file
// (atomic), and the file it belongs to in recovery-source.txt. On the next start a recovery copy
// is offered for restore; a save, or discarding it, removes it.
#pragma once

#include "document.hpp"

#include "core/expected.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace mp {

// $XDG_STATE_HOME/motionpath, else $HOME/.local/state/motionpath; empty when neither is set
// (then nothing is autosaved or remembered).
std::filesystem::path default_state_dir();

class Autosave {
public:
    static constexpr double default_interval = 30.0; // seconds

    // `state_dir` empty disables autosave.
    explicit Autosave(std::filesystem::path state_dir, double interval = default_interval);

    bool enabled() const { return !m_dir.empty(); }
    std::filesystem::path recovery_path() const;

    // Call every frame. Writes when the document is dirty, its content differs from the last copy,
    // and `interval` seconds have passed since it became dirty or since the last copy. Returns the
    // outcome when it wrote (an Error names the file), nothing otherwise.
    std::optional<Status> tick(double now, const Document& doc);

    // Removes the recovery copy (after a save, or when the user discards or quits without saving).
    void clear();

    struct Recovery {
        Scene scene;
        std::filesystem::path source; // the file the unsaved scene belonged to; empty: untitled
        std::string saved_at;         // local time of the copy, "2024-05-01 14:03"
    };
    // The recovery copy left by an earlier session, if any. A copy that does not parse is reported
    // as an Error (and left on disk for the user to inspect).
    std::optional<Expected<Recovery>> find_recovery() const;

private:
    std::filesystem::path m_dir;
    double m_interval;
    std::uint64_t m_written_revision = 0;
    double m_dirty_since = -1.0;
    double m_last_write = -1.0;
};

// The recent-files list of File > Open, kept in <state dir>/recent-files.txt (one path a line,
// newest first, at most `max_entries`).
class RecentFiles {
public:
    static constexpr std::size_t max_entries = 10;
    explicit RecentFiles(std::filesystem::path state_dir);
    const std::vector<std::filesystem::path>& entries() const { return m_entries; }
    // Moves `path` to the front (made absolute) and writes the list; errors are ignored (a
    // missing recent list costs nothing).
    void add(const std::filesystem::path& path);

private:
    std::filesystem::path m_file;
    std::vector<std::filesystem::path> m_entries;
};

} // namespace mp
