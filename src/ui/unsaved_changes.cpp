#include "unsaved_changes.hpp"

namespace mp {

UnsavedChanges::Step UnsavedChanges::run(PendingAction a) {
    m_state = Idle{};
    m_run = a;
    return Step::run;
}

UnsavedChanges::Step UnsavedChanges::request(PendingAction action, bool dirty) {
    m_run.reset();
    // A request while one is under way (Quit from the window while the question is up) replaces
    // what waits: the user's latest intent is the one the answer applies to.
    if (!dirty) return run(action);
    m_state = Asking{action};
    return Step::ask;
}

UnsavedChanges::Step UnsavedChanges::answer_save(bool has_path) {
    m_run.reset();
    const auto* a = std::get_if<Asking>(&m_state);
    if (a == nullptr) return Step::none;
    const PendingAction then = a->then;
    if (has_path) {
        m_state = Saving{then};
        return Step::save;
    }
    m_state = ChoosingFile{then};
    return Step::choose_file;
}

UnsavedChanges::Step UnsavedChanges::answer_dont_save() {
    m_run.reset();
    const auto* a = std::get_if<Asking>(&m_state);
    if (a == nullptr) return Step::none;
    return run(a->then);
}

void UnsavedChanges::answer_cancel() {
    m_run.reset();
    if (asking()) m_state = Idle{};
}

UnsavedChanges::Step UnsavedChanges::saved(bool ok) {
    m_run.reset();
    std::optional<PendingAction> then;
    if (const auto* s = std::get_if<Saving>(&m_state)) then = s->then;
    if (const auto* c = std::get_if<ChoosingFile>(&m_state)) then = c->then;
    if (!then) return Step::none; // a save nothing waited for
    if (!ok) {
        m_state = Idle{};
        return Step::none;
    }
    return run(*then);
}

void UnsavedChanges::dialog_closed() {
    if (std::holds_alternative<ChoosingFile>(m_state)) m_state = Idle{};
}

std::optional<PendingAction> UnsavedChanges::waiting() const {
    return std::visit(
        [](const auto& s) -> std::optional<PendingAction> {
            if constexpr (requires { s.then; })
                return s.then;
            else
                return std::nullopt;
        },
        m_state);
}

} // namespace mp
