// The document the editor edits: a Scene, the file it belongs to, whether it has unsaved changes,
// and an undo/redo history of Scene snapshots.
//
// Every change goes through the edit API below, so every change is undoable and bumps revision(),
// which is how derived data (the Motion, the plot series) knows to rebuild.
#pragma once

#include "core/expected.hpp"
#include "core/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace mp {

// What the edits since the last take_change() touched, so a rebuild can be as small as the edit.
struct DocumentChange {
    bool any = false;
    // Only point `moved_point` (and its tangent) changed position; counts, kind and motion are the
    // same. -1 when the change was anything else (then `structural` is true).
    int moved_point = -1;
    bool structural = false;
    bool motion = false; // the MotionSpec changed (timing, duration, arc length)
};

class Document {
public:
    // Undo history is bounded by both a step count and the control points it holds, so a 100 000
    // point scene cannot exhaust memory by being edited.
    static constexpr std::size_t max_undo_steps = 200;
    static constexpr std::size_t max_undo_points = 4'000'000;

    Document() = default;
    Document(Scene scene, std::filesystem::path path);

    const Scene& scene() const { return m_scene; }
    const std::filesystem::path& path() const { return m_path; }
    // "name.json", or "untitled" without a path.
    std::string display_name() const;
    bool dirty() const { return m_revision != m_saved_revision; }
    // Identifies the scene's content: every change (edit, undo, redo, reset) moves to a different
    // revision, and undo/redo return to the revision the restored scene had, so equal revisions
    // mean equal scenes. Derived data rebuilds when the revision it was built from differs.
    std::uint64_t revision() const { return m_revision; }

    // ---------------------------------------------------------------------------------------------
    // Edits
    // A one-shot edit: snapshot for undo, run `edit`, record it (no step when nothing changed).
    // Returns whether the scene changed.
    bool apply(std::string_view label, const std::function<void(Scene&)>& edit);

    // A continuous edit (a drag, a slider held down): begin_edit() snapshots the scene, any number
    // of modify_*() calls change it live (each bumps revision()), end_edit() records one undo step
    // when the scene differs from the snapshot. begin_edit() while editing is ignored (the outer
    // edit wins), so nested widgets cannot split a gesture into several steps.
    void begin_edit(std::string_view label);
    bool editing() const { return m_editing; }
    // Restores the snapshot and ends the edit without an undo step (Escape during a drag).
    void cancel_edit();
    // Returns whether the scene changed during the edit.
    bool end_edit();

    // Mutable access between begin_edit() and end_edit(). modify_point() says only one point (and
    // its tangent) moves, which lets the motion be rebuilt locally; modify() says anything may.
    Scene& modify_point(int point_index);
    Scene& modify();
    Scene& modify_motion();

    // ---------------------------------------------------------------------------------------------
    // Undo / redo
    bool can_undo() const { return !m_undo.empty(); }
    bool can_redo() const { return !m_redo.empty(); }
    // The label of the step undo() / redo() would take back ("Move point 3"), "" when none.
    std::string_view undo_label() const;
    std::string_view redo_label() const;
    // Returns false (and does nothing) when there is nothing to undo / redo or an edit is open.
    bool undo();
    bool redo();

    // ---------------------------------------------------------------------------------------------
    // Files
    // Replaces everything (File > New, File > Open, recovery): history cleared, not dirty.
    void reset(Scene scene, std::filesystem::path path);
    // Marks the document as having unsaved changes (a restored recovery copy).
    void mark_dirty();
    // Saves through mp::write_scene_file (atomic). On success the document belongs to `path` and
    // is clean; on failure nothing changes. An empty `path` saves to path() (an Error when unset).
    Status save(const std::filesystem::path& path = {});

    // What changed since the last call (see DocumentChange); resets the record.
    DocumentChange take_change();

private:
    struct Step {
        Scene scene;
        std::string label;
        std::uint64_t revision = 0;
    };
    void push_undo(Step step);
    void bump(int moved_point, bool structural, bool motion);
    static std::size_t point_load(const Scene& s);

    Scene m_scene;
    std::filesystem::path m_path;
    std::uint64_t m_revision = 1;
    std::uint64_t m_saved_revision = 1;
    std::uint64_t m_next_revision = 2;
    std::deque<Step> m_undo; // back() is the most recent
    std::deque<Step> m_redo; // back() is the next to redo
    std::size_t m_undo_points = 0;

    bool m_editing = false;
    Step m_edit_snapshot;
    DocumentChange m_change;
};

} // namespace mp
