// How the canvas looks: colours, sizes and what is shown. GL-free, so the editor, the renderer and
// the exports (which draw the same ball and path in other formats) share one description.
#pragma once

#include <glm/vec4.hpp>

namespace mp {

struct CanvasStyle {
    glm::vec4 background{0.13f, 0.14f, 0.16f, 1.0f};
    glm::vec4 grid{0.20f, 0.21f, 0.24f, 1.0f};
    glm::vec4 grid_major{0.25f, 0.26f, 0.30f, 1.0f}; // every grid_spacing().major units
    glm::vec4 grid_axis{0.34f, 0.35f, 0.40f, 1.0f};  // the scene's x = 0 and y = 0 lines
    glm::vec4 control_polygon{0.45f, 0.47f, 0.52f, 1.0f};
    glm::vec4 curve{0.30f, 0.75f, 0.95f, 1.0f};
    glm::vec4 point{0.95f, 0.95f, 0.95f, 1.0f};         // interpolated points / Bezier anchors
    glm::vec4 handle_point{0.95f, 0.70f, 0.25f, 1.0f};  // Bezier handles
    glm::vec4 pending_point{0.60f, 0.60f, 0.60f, 1.0f}; // Bezier points after the last segment
    glm::vec4 selected_point{1.00f, 0.35f, 0.35f, 1.0f};
    glm::vec4 tangent{0.55f, 0.90f, 0.45f, 1.0f}; // Hermite tangent arrows and handles
    glm::vec4 trace{0.95f, 0.55f, 0.20f, 1.0f};
    glm::vec4 trace_tick{1.00f, 0.90f, 0.75f, 1.0f}; // equal-time dots on the trace
    glm::vec4 ball{0.98f, 0.25f, 0.45f, 1.0f};
    float ball_radius_px = 9.0f;
    float point_radius_px = 5.0f;
    float curve_width_px = 2.5f;
    // A Hermite tangent T is drawn as the arrow P -> P + T * scale (1/3: the arrow tip is the
    // equivalent Bezier handle, P1 = P0 + T0 / 3).
    float tangent_scale = 1.0f / 3.0f;
    float control_polygon_width_px = 1.25f;
    float trace_width_px = 4.0f; // drawn over the curve, so wider than curve_width_px
    // Dots on the trace at t = k / trace_tick_count (k = 0..count, those <= t): equal time steps,
    // so their spacing shows the ease in and out. 0 draws none.
    int trace_tick_count = 20;
    float trace_tick_radius_px = 2.5f;
    double grid_min_step_px = 24.0; // the minor grid step is the smallest 1-2-5 step >= this
    bool show_grid = true;
    bool show_control_polygon = true;
    bool show_trace = true;
    bool show_tangents = true;
};

} // namespace mp
