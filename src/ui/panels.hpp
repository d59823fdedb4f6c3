// The button panel on the left (the paper's section 4): curve, motion and playback controls.
// Each section is one function over a PanelContext; edits go through the Document (undoable,
// one step per slider drag), and what an edit did or why it was refused goes to the status bar.
#pragma once

#include "canvas_tools.hpp"
#include "document.hpp"
#include "playback.hpp"
#include "status_bar.hpp"

#include "core/motion.hpp"

#include <string_view>

namespace mp {

struct PanelContext {
    Document& doc;
    StatusBar& status;
    CanvasTools& tools;
    Playback& playback;
    const Motion* motion = nullptr; // the motion built from doc's scene; null when it has none
    std::string_view continuity;    // summary of the curve's joint continuity ("8 x C2, 1 x G1")
    double now = 0.0;
    bool committed = false; // out: an edit was completed this frame (the motion restarts)

    void say(StatusMessage m) { status.set(std::move(m), now); }
};

// Curve kind (linear, Catmull-Rom + alpha, Bezier, Hermite), point list facts, the selected
// point's coordinates and tangent. Switching kind keeps the points (Hermite gets default
// tangents when it has none).
void draw_curve_panel(PanelContext& ctx);

// Profile (linear, sine, sine-constant k1/k2, trapezoid t1/t2/v with the derived one shown),
// duration, arc-length method and resolution.
void draw_motion_panel(PanelContext& ctx);

// Play/pause, rewind, once/loop/ping-pong, speed, and the time read-out: `shown_time` is the
// ball's time on the motion (EditorModel::shown_time, wrapped in loop and ping-pong).
void draw_playback_panel(PanelContext& ctx, double shown_time);

// Switches the curve kind as the panel and the 1-4 shortcuts do. Returns the status message.
StatusMessage switch_curve_kind(Document& doc, CurveKind kind);

} // namespace mp
