// The SPACING section of the left panel: the spacing display (dots per frame along the path,
// frame numbers, colour by speed), on ones / twos / threes, the onion skin (N and step), and the
// spacing chart of the selected span, whose in-between ticks can be dragged (SpacingChartDrag).
// J toggles the dots and O the onion skin.
#pragma once

#include "document.hpp"
#include "playback.hpp"
#include "spacing_chart.hpp"
#include "spacing_view.hpp"
#include "status_bar.hpp"

#include "core/motion.hpp"

namespace mp {

// Where the chart was drawn this frame (window pixels): local place l is at x0 + l (x1 - x0), y.
struct SpacingChartGeometry {
    bool shown = false;
    int span = 0;
    float x0 = 0.0f, x1 = 0.0f, y = 0.0f;
};

struct SpacingPanelContext {
    SpacingSettings& settings;
    Playback& playback;
    Document& doc;
    SpacingChartDrag& drag;
    StatusBar& status;
    const Motion* motion = nullptr; // built from doc's scene as it is now; null otherwise
    int selected_span = 0;
    double now = 0.0;
    bool committed = false;       // out: a chart drag ended with a change of the scene
    SpacingChartGeometry chart{}; // out

    void say(StatusMessage m) { status.set(std::move(m), now); }
};

void draw_spacing_panel(SpacingPanelContext& ctx);

// J: dots on/off; O: onion skin on/off (plain keys, when the keyboard is free).
void spacing_shortcuts(SpacingSettings& settings, StatusBar& status, double now);

} // namespace mp
