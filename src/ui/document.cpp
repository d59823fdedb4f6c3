#include "document.hpp"

#include "io/scene_file.hpp"

#include <cassert>
#include <utility>

namespace mp {

Document::Document(Scene scene, std::filesystem::path path)
    : m_scene(std::move(scene)), m_path(std::move(path)) {}

std::string Document::display_name() const {
    if (m_path.empty()) return "untitled";
    return m_path.filename().string();
}

// -------------------------------------------------------------------------------------------------
// Edits

Expected<bool> Document::apply(std::string_view label, const SceneEdit& edit) {
    const bool outer = !m_editing;
    if (outer) begin_edit(label);
    Status s = apply_in_edit(edit);
    const bool changed = outer ? end_edit() : true;
    if (!s) return s.error();
    return changed;
}

Status Document::apply_in_edit(const SceneEdit& edit) {
    assert(m_editing && "apply_in_edit outside begin_edit / end_edit");
    Expected<SceneChange> change = apply_edit(m_scene, edit);
    if (!change) return change.error();
    if (change->any()) record(*change);
    return Status::ok();
}

void Document::begin_edit(std::string_view label) {
    if (m_editing) return;
    m_editing = true;
    m_edit_snapshot = Step{m_scene, std::string(label), m_revision};
}

void Document::cancel_edit() {
    if (!m_editing) return;
    m_editing = false;
    if (m_revision == m_edit_snapshot.revision) return;
    m_scene = std::move(m_edit_snapshot.scene);
    m_revision = m_edit_snapshot.revision;
    m_change = SceneChange::everything();
}

bool Document::end_edit() {
    if (!m_editing) return false;
    m_editing = false;
    // An edit bumps the revision even when it writes the values already there; the content
    // comparison keeps no-op gestures (a click that selects) out of the history.
    if (m_revision == m_edit_snapshot.revision) return false;
    if (m_scene == m_edit_snapshot.scene) {
        m_revision = m_edit_snapshot.revision;
        return false;
    }
    push_undo(std::move(m_edit_snapshot));
    m_redo.clear();
    return true;
}

void Document::record(const SceneChange& change) {
    m_revision = m_next_revision++;
    m_change.merge(change);
}

SceneChange Document::take_change() {
    SceneChange c = m_change;
    m_change = {};
    return c;
}

// -------------------------------------------------------------------------------------------------
// Edit scopes

Document::EditScope::EditScope(Document& doc, std::string_view label)
    : m_doc(&doc), m_owner(!doc.editing()) {
    doc.begin_edit(label);
}

Document::EditScope::EditScope(EditScope&& other) noexcept
    : m_doc(std::exchange(other.m_doc, nullptr)), m_owner(other.m_owner) {}

Document::EditScope& Document::EditScope::operator=(EditScope&& other) noexcept {
    if (this != &other) {
        commit();
        m_doc = std::exchange(other.m_doc, nullptr);
        m_owner = other.m_owner;
    }
    return *this;
}

Document::EditScope::~EditScope() {
    commit();
}

Status Document::EditScope::apply(const SceneEdit& edit) {
    assert(m_doc != nullptr && "EditScope::apply after commit or cancel");
    return m_doc->apply_in_edit(edit);
}

bool Document::EditScope::commit() {
    Document* doc = std::exchange(m_doc, nullptr);
    return doc != nullptr && m_owner && doc->end_edit();
}

void Document::EditScope::cancel() {
    Document* doc = std::exchange(m_doc, nullptr);
    if (doc != nullptr && m_owner) doc->cancel_edit();
}

// -------------------------------------------------------------------------------------------------
// Undo / redo

std::size_t Document::point_load(const Scene& s) {
    return s.curve.points.size() + s.curve.tangents.size() + s.curve.tangents_in.size() + 1;
}

void Document::push_undo(Step step) {
    m_undo_points += point_load(step.scene);
    m_undo.push_back(std::move(step));
    while (m_undo.size() > max_undo_steps ||
           (m_undo.size() > 1 && m_undo_points > max_undo_points)) {
        m_undo_points -= point_load(m_undo.front().scene);
        m_undo.pop_front();
    }
}

std::string_view Document::undo_label() const {
    return m_undo.empty() ? std::string_view{} : std::string_view{m_undo.back().label};
}

std::string_view Document::redo_label() const {
    return m_redo.empty() ? std::string_view{} : std::string_view{m_redo.back().label};
}

bool Document::undo() {
    if (m_editing || m_undo.empty()) return false;
    Step step = std::move(m_undo.back());
    m_undo.pop_back();
    m_undo_points -= point_load(step.scene);
    m_redo.push_back(Step{std::move(m_scene), step.label, m_revision});
    m_scene = std::move(step.scene);
    m_revision = step.revision;
    m_change = SceneChange::everything();
    return true;
}

bool Document::redo() {
    if (m_editing || m_redo.empty()) return false;
    Step step = std::move(m_redo.back());
    m_redo.pop_back();
    push_undo(Step{std::move(m_scene), step.label, m_revision});
    m_scene = std::move(step.scene);
    m_revision = step.revision;
    m_change = SceneChange::everything();
    return true;
}

// -------------------------------------------------------------------------------------------------
// Files

void Document::reset(Scene scene, std::filesystem::path path) {
    m_editing = false;
    m_scene = std::move(scene);
    m_path = std::move(path);
    m_undo.clear();
    m_redo.clear();
    m_undo_points = 0;
    m_revision = m_next_revision++;
    m_saved_revision = m_revision;
    m_change = SceneChange::everything();
}

void Document::mark_dirty() {
    // A revision no scene content has had yet: never equal to the saved one.
    if (m_revision == m_saved_revision) m_saved_revision = 0;
}

Status Document::save(const std::filesystem::path& path) {
    const std::filesystem::path target = path.empty() ? m_path : path;
    if (target.empty()) return Error{"", "", "no file name: use File > Save As"};
    if (Status s = write_scene_file(target, m_scene); !s) return s;
    m_path = target;
    m_saved_revision = m_revision;
    return Status::ok();
}

} // namespace mp
