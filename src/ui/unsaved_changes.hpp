// The "save the changes first?" flow of File > New, File > Open and Quit, as an explicit state
// machine with no ImGui in it (tests/ui/unsaved_changes_test.cpp). The Editor feeds it the user's
// answers and carries out the Step each one returns; its modal is drawn from state().
//
//   Idle ──request(a), clean──────────────────────────────► run a
//   Idle ──request(a), dirty──► Asking(a)
//   Asking ──don't save──► run a          Asking ──cancel──► Idle
//   Asking ──save, file has a path──► Saving(a) ──saved ok──► run a;  ──failed──► Idle
//   Asking ──save, untitled──► ChoosingFile(a) ──saved ok──► run a;  ──failed / closed──► Idle
#pragma once

#include <optional>
#include <variant>

namespace mp {

enum class PendingAction { new_scene, open, quit };

class UnsavedChanges {
public:
    struct Idle {};
    struct Asking {
        PendingAction then; // the question is on screen
    };
    struct Saving {
        PendingAction then; // saving to the document's file, then `then`
    };
    struct ChoosingFile {
        PendingAction then; // the Save As dialog is open for the save that comes first
    };
    using State = std::variant<Idle, Asking, Saving, ChoosingFile>;

    // What the editor does next.
    enum class Step {
        none,
        run,         // carry out pending_run() now
        ask,         // open the "Unsaved changes" modal
        save,        // save to the document's file, then call saved()
        choose_file, // open the Save As dialog, then call saved() or dialog_closed()
    };

    Step request(PendingAction action, bool dirty);
    Step answer_save(bool has_path);
    Step answer_dont_save();
    void answer_cancel();
    // The save that was asked for finished. ok: Step::run with the pending action.
    Step saved(bool ok);
    // The Save As dialog closed without saving: what waited for it is abandoned.
    void dialog_closed();

    const State& state() const { return m_state; }
    bool idle() const { return std::holds_alternative<Idle>(m_state); }
    bool asking() const { return std::holds_alternative<Asking>(m_state); }
    // The action a Step::run is for; set from the step that returned run until the next event.
    std::optional<PendingAction> pending_run() const { return m_run; }
    // The action the current state waits to run (for the question's wording).
    std::optional<PendingAction> waiting() const;

private:
    Step run(PendingAction a);

    State m_state;
    std::optional<PendingAction> m_run;
};

} // namespace mp
