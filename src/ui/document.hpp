// The document the editor edits: a Scene, the file it belongs to, whether it has unsaved changes,
// and an undo/redo history of Scene snapshots.
//
// Every change is a typed SceneEdit (scene_edit.hpp) applied through the API below, so every
// change is undoable, bumps revision(), and records exactly what it touched (take_change()), which
// is what the derived data (the Motion, the plot series) rebuilds from.
#pragma once

#include "scene_edit.hpp"

#include "core/expected.hpp"
#include "core/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <string>
#include <string_view>

namespace mp {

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
    // One undo step: applies `edit` (no step when it changed nothing) and returns whether the
    // scene changed. Inside an open edit it joins that edit instead (and returns true). An edit
    // refused by apply_edit changes nothing and returns its Error.
    Expected<bool> apply(std::string_view label, const SceneEdit& edit);

    // A continuous edit (a drag, a slider held down): begin_edit() snapshots the scene (O(points),
    // once per gesture), any number of apply_in_edit() change it live, end_edit() records one undo
    // step when the scene differs from the snapshot. begin_edit() while editing is ignored (the
    // outer edit wins), so nested widgets cannot split a gesture into several steps.
    void begin_edit(std::string_view label);
    bool editing() const { return m_editing; }
    // Precondition: editing(). Each call costs what apply_edit costs for `edit`.
    Status apply_in_edit(const SceneEdit& edit);
    // Restores the snapshot and ends the edit without an undo step (Escape during a drag).
    void cancel_edit();
    // Returns whether the scene changed during the edit.
    bool end_edit();

    // The RAII form for a gesture: opens an edit (or joins the open one), closes it when it dies
    // unless cancel() or commit() did already. Movable, so a gesture's state can own it.
    class EditScope {
    public:
        EditScope() = default;
        EditScope(Document& doc, std::string_view label);
        EditScope(EditScope&& other) noexcept;
        EditScope& operator=(EditScope&& other) noexcept;
        EditScope(const EditScope&) = delete;
        EditScope& operator=(const EditScope&) = delete;
        ~EditScope();

        Status apply(const SceneEdit& edit);
        // Ends the edit: one undo step when the scene changed (returns whether it did).
        bool commit();
        // Ends the edit, restoring the scene as it was at the start.
        void cancel();
        bool open() const { return m_doc != nullptr; }

    private:
        Document* m_doc = nullptr;
        bool m_owner = false; // false when it joined an edit opened by someone else
    };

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

    // What changed since the last call (the merged SceneChange of every edit; everything after
    // undo, redo, cancel or reset); resets the record.
    SceneChange take_change();

private:
    struct Step {
        Scene scene;
        std::string label;
        std::uint64_t revision = 0;
    };
    void push_undo(Step step);
    void record(const SceneChange& change);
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
    SceneChange m_change = SceneChange::everything();
};

} // namespace mp
