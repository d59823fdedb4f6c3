// The button panel on the left (the paper's section 4): curve, motion and playback controls.
// Each section is one function over a PanelContext: it reads the scene and returns typed edits
// (PanelContext::edits, undoable, one step per slider drag); what an edit did or why it was
// refused goes to the status bar.
#pragma once

#include "canvas_tools.hpp"
#include "document.hpp"
#include "playback.hpp"
#include "status_bar.hpp"

#include "core/motion.hpp"

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace mp {

// What a panel asks for, in order. The panels never write the document: the Editor applies these
// after drawing them (Editor::apply_panel_edits), so the views are functions of the model and the
// input that return edits.
struct PanelEdit {
    enum class Kind {
        once, // one undo step
        live, // part of the continuous edit `label` (a slider held down), opened if none is
        end,  // the widget was released: the continuous edit closes (one undo step)
    };
    Kind kind = Kind::once;
    std::string label;
    std::optional<SceneEdit> edit;
};

struct PanelContext {
    const Scene& scene;
    StatusBar& status;
    CanvasTools& tools;             // the selection (the panel shows the selected point)
    Playback& playback;             // play, pause, speed: the model's clock, not the document
    const Motion* motion = nullptr; // the motion built from the scene; null when it has none
    std::string_view continuity;    // summary of the curve's joint continuity ("8 x C2, 1 x G1")
    double now = 0.0;
    std::vector<PanelEdit> edits; // out
    // The timeline's selection (timeline.hpp): the motion panel edits this span and key.
    int selected_span = 0;
    int selected_key = -1;
    // Each joint's continuity (DerivedData::joints, kept in step while dragging): the curve
    // panel names the joints that are only C0 or G1 (joint_readout.hpp).
    std::span<const Continuity> joints{};

    void say(StatusMessage m) { status.set(std::move(m), now); }
    void apply(std::string label, SceneEdit edit) {
        edits.push_back({PanelEdit::Kind::once, std::move(label), std::move(edit)});
    }
    // A continuous widget's value: `held` while the widget is still active (a typed value, or
    // the frame it is released, closes the edit at once).
    void live(std::string label, SceneEdit edit, bool held) {
        edits.push_back({PanelEdit::Kind::live, label, std::move(edit)});
        if (!held) edits.push_back({PanelEdit::Kind::end, std::move(label), std::nullopt});
    }
    // Call right after a continuous widget: its release closes the edit it made.
    void end_if_released(const char* label);
};

// Curve kind (linear, Catmull-Rom + alpha, Bezier, Hermite), point list facts, the selected
// point's coordinates and tangent. Switching kind keeps the points (Hermite gets default
// tangents when it has none).
void draw_curve_panel(PanelContext& ctx);

// The selected span's profile (every profile: the paper's with their parameters, hold,
// cubic-bezier x1, y1, x2, y2, min-jerk, the named presets), the selected key (its frame, place,
// smooth toggle and the speeds on both sides), fps, duration, arc-length method and resolution.
void draw_motion_panel(PanelContext& ctx);

// Play/pause, rewind, once/loop/ping-pong, speed, and the time read-out: `shown_time` is the
// ball's time on the motion (EditorModel::shown_time, wrapped in loop and ping-pong).
void draw_playback_panel(PanelContext& ctx, double shown_time);

// What switching `curve` to `kind` (SetCurveKind, as the panel and the 1-4 shortcuts do) tells
// the user: "Curve kind: Hermite (points kept; default tangents from neighbouring points)".
StatusMessage curve_kind_message(const CurveSpec& curve, CurveKind kind);
// "Linear", "Catmull-Rom", "Bezier", "Hermite".
const char* curve_kind_label(CurveKind kind);

} // namespace mp
