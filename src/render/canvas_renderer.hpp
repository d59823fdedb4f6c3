// Draws a scene and its playback state into the current GL 3.3 core context: grid, control
// polygon, the curve, control points, tangent handles, the trace and the ball.
// GL state it changes (program, VAO, array buffer, blend enable/function/equation, viewport,
// scissor enable/box, depth/stencil/cull enables, polygon mode, clear colour) is restored
// afterwards so ImGui's renderer can run after it in the same frame. All drawing goes through
// Painter (painter.hpp) and the shaders of shaders/, the same in the editor and headless.
#pragma once

#include <view/grid_spacing.hpp>
#include <view/point_role.hpp>
#include <view/scene_bounds.hpp>
#include <view/view_transform.hpp>

#include <core/motion.hpp>
#include <core/scene.hpp>

#include <glm/vec4.hpp>

#include <memory>
#include <string>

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

// What to draw this frame besides the scene's own curve.
struct CanvasFrame {
    const Scene* scene = nullptr;   // required
    const Motion* motion = nullptr; // optional: without it no ball and no trace
    double t = 0.0;                 // normalized time of the ball; the trace covers [0, t]
    // Optional: the ball at t as the caller already computed it (the editor's model does, once
    // per frame); without it the renderer evaluates motion->at(t) itself.
    const MotionSample* sample = nullptr;
    bool show_ball = true;
    int selected_point = -1;
    int hovered_point = -1;
    int selected_tangent = -1; // Hermite: index of the point whose tangent handle is selected
    int hovered_tangent = -1;
};

class CanvasRenderer {
public:
    // Precondition: load_gl() succeeded for the current context. Compiles the shaders; on failure
    // returns nullptr and sets `error` to the compile/link log with the shader's name.
    // The renderer's GL objects belong to that context: draw and destroy it while it is current.
    static std::unique_ptr<CanvasRenderer> create(std::string* error = nullptr);
    ~CanvasRenderer();
    CanvasRenderer(const CanvasRenderer&) = delete;
    CanvasRenderer& operator=(const CanvasRenderer&) = delete;

    // Draws into the framebuffer rectangle with lower-left corner `viewport_origin` (GL window
    // coordinates, pixels) and size view.canvas_size. Clears that rectangle to style.background.
    // Curve tessellation follows pixels, not a constant: every piece stays within 0.25 px of the
    // true curve on screen (a chord-error bound from the second derivative in pixels) and
    // vertices closer than 1 px are merged, so the vertex count follows on-screen length,
    // curvature and zoom; segments and points outside the canvas are culled, so cost follows
    // what is visible. Over [0, t] the trace is drawn instead of the
    // curve. When frame.motion is
    // given its curve is drawn (it must be built from frame.scene); otherwise the curve is built
    // from frame.scene.curve for this call. A Hermite spec whose tangent count differs from its
    // point count draws points only (no curve, no tangents) instead of breaking a precondition.
    void draw(const CanvasFrame& frame, const ViewTransform& view, const CanvasStyle& style,
              glm::ivec2 viewport_origin = {0, 0});

private:
    CanvasRenderer() = default;
    struct Gl;
    std::unique_ptr<Gl> m_gl;
};

} // namespace mp
