// Recovery copies (issue 5, "nothing lost"; issue 12, several editors at once): while the document
// has unsaved changes the editor writes it every `interval` seconds to its OWN recovery copy,
// <state dir>/recovery/<id>.json, where <id> is unique to the editor process (pid, start time,
// counter). The copy is one file holding the scene and the file it belongs to, written atomically
// (write_file_atomically), so a kill can never pair one scene with another's file name.
// Each editor holds a lock, <id>.lock (io/file_lock.hpp), for as long as it runs; the kernel drops
// it when the process ends, however it ends. A copy whose lock is held belongs to a live editor:
// it is never offered to, or removed by, another editor. Every other copy was left by an editor
// that is gone with unsaved changes, and is offered on the next start, one after another.
// Copy format: the line "motionpath recovery copy 1", the line "source: <path>" (empty when
// untitled; %, CR and LF as %25, %0D, %0A), then the scene JSON (docs/scene-format.md).
// The single recovery.json + recovery-source.txt of earlier versions is still offered (its editor
// is gone: those versions ran one copy per user).
#pragma once

#include "document.hpp"

#include "core/expected.hpp"
#include "io/file_lock.hpp"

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
    // Unlocks. The copy stays when there is one (unsaved changes: the next start offers it).
    ~Autosave();
    Autosave(const Autosave&) = delete;
    Autosave& operator=(const Autosave&) = delete;

    bool enabled() const { return !m_dir.empty(); }
    // This editor's own copy (empty when disabled).
    std::filesystem::path recovery_path() const;

    // Call every frame. Writes when the document is dirty, its content differs from the last copy,
    // and `interval` seconds have passed since it became dirty or since the last attempt. A failed
    // write is retried `interval` seconds later, edit or not. Returns the outcome when it wrote
    // (an Error names the file), nothing otherwise.
    std::optional<Status> tick(double now, const Document& doc);

    // Removes this editor's own copy (after a save, or when the user discards or quits without
    // saving). Never touches another editor's.
    void clear();

    struct Recovery {
        Scene scene;
        std::filesystem::path source; // the file the unsaved scene belonged to; empty: untitled
        std::string saved_at;         // local time of the copy, "2024-05-01 14:03"
        std::filesystem::path copy;   // the recovery copy itself
    };
    // A recovery copy left by an editor that is gone, if any (never this editor's own, never a
    // live editor's). A copy that does not parse is reported as an Error (and left on disk for
    // the user to inspect) when no readable one is left.
    std::optional<Expected<Recovery>> find_recovery() const;
    // The user restored `r` into `doc`: this editor writes its own copy of it at once, then removes
    // `r`'s, so a copy exists at every moment.
    Status adopt(const Recovery& r, const Document& doc);
    // The user discarded `r`: its copy is removed (unless its editor has come back to life).
    void discard(const Recovery& r);

private:
    Status write_copy(const Document& doc);

    std::filesystem::path m_dir;
    std::string m_id;
    FileLock m_lock;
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
