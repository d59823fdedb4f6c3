// The velocity-time and distance-time plots beside the canvas (the paper's fig. 9), and the
// acceleration plot that can be switched on, drawn with ImGui draw lists: the profile's v(t) over
// the whole motion, the speed the ball really has on screen drawn over it (so an arc-length
// table's error is visible), a cursor at the current time, s(t) below, a(t) under that.
// The series are core's PlotSeries (the same the headless renderer draws), built by the model
// (editor_model.hpp) when the motion changes; the profile lines are sampled from its keyed
// timing over the visible time window (graph_view.hpp), so a zoomed graph is sharp, again
// whenever the timing or the window changes (GraphPanel::lines).
//
// The graphs are editable (graph_edit.hpp holds the gestures): the handles of the spans'
// parameters and the keys are drawn on them, a left drag on one edits it (one undo step, the value
// beside the pointer, a clamping reason in the status bar), the wheel zooms in time about the
// pointer, a middle drag pans, F over a graph fits it to the motion.
#pragma once

#include "document.hpp"
#include "graph_edit.hpp"
#include "graph_view.hpp"
#include "status_bar.hpp"

#include "core/keyed_timing.hpp"
#include "core/motion.hpp"
#include "core/motion_plot.hpp"

#include <glm/vec2.hpp>

#include <array>
#include <optional>
#include <vector>

namespace mp {

// What moves every frame.
struct PlotCursor {
    bool valid = false;
    double t = 0.0; // normalized time of the ball
    double v = 0.0; // profile velocity at t
    double s = 0.0; // profile distance at t
};

// Where a graph was drawn in the last frame (window pixels) and its y range: what maps graph
// coordinates to the screen, for tests and tools that point at a handle.
struct GraphRect {
    bool drawn = false;
    glm::dvec2 lo{0.0}, hi{0.0}; // top-left and bottom-right of the plot area
    double y_lo = 0.0, y_hi = 1.0;
    glm::dvec2 to_screen(const GraphView& view, glm::dvec2 g) const {
        return {view.x_of(g.x, lo.x, hi.x), hi.y - (g.y - y_lo) / (y_hi - y_lo) * (hi.y - lo.y)};
    }
};

// A profile line as last sampled (profile_series) and the window it covers: it is sampled again
// only when the timing, the window or the sample count changes, not every frame.
struct SampledLine {
    double t0 = 0.0, t1 = 0.0;
    int samples = 0; // 0: not sampled yet
    std::vector<glm::dvec2> points;
};

// The graphs' own state, kept by the editor between frames.
struct GraphPanel {
    GraphView view;
    GraphEditor editor;
    bool show_acceleration = false;
    bool hovered = false; // a graph was under the pointer in the last frame (F fits the graphs)
    bool panning = false;
    double pan_x = 0.0; // pointer x of the middle drag's last frame
    // The y range of the graph being dragged on, frozen for the drag so the scale does not run
    // away under the pointer (the plateau being dragged sets the scale otherwise).
    std::optional<glm::dvec2> frozen_y;
    // Indexed by GraphKind (velocity, distance, acceleration).
    std::array<GraphRect, 3> rects{};
    // The profile lines over the window, indexed by GraphKind, then the acceleration over the
    // whole motion (its graph's scale); and the timing they were sampled from.
    std::array<SampledLine, 4> lines{};
    KeyedTiming lines_timing;
};

// Where the graphs may edit: the document and the status bar. `doc` null: read-only.
struct GraphContext {
    Document* doc = nullptr;
    StatusBar* status = nullptr;
    double now = 0.0;
};

// The plots stacked in a region of `size` (logical pixels) at the cursor position of the current
// window. `live_v` are (t, v) samples measured from the positions the ball was actually drawn at
// in the frames shown so far (drawn as dots). `duration` labels the time axis in seconds.
// Returns true when a graph drag recorded an undo step this frame.
bool draw_motion_plots(const PlotSeries& data, const PlotCursor& cursor,
                       const std::vector<glm::dvec2>& live_v, double duration, float width,
                       float height, GraphPanel& panel, const GraphContext& ctx);

// A "nice" tick step (1, 2, 2.5 or 5 times a power of ten) giving about `target` ticks over
// `range`. Exposed for tests.
double nice_tick_step(double range, int target);

// The colour of the span-parameter handles on the graphs (e2e tests look for it).
inline constexpr unsigned graph_handle_rgb = 0x5ae6aa; // #5ae6aa

} // namespace mp
