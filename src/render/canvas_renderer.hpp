// Draws a scene and its playback state into the current GL 3.3 core context: grid, control
// polygon, the curve, control points, tangent handles, the trace and the ball.
// GL state it changes (program, VAO, buffers, blend, viewport, scissor) is restored afterwards so
// ImGui's renderer can run after it in the same frame.
#pragma once

#include "view_transform.hpp"

#include <core/motion.hpp>
#include <core/scene.hpp>

#include <glm/vec4.hpp>

#include <memory>
#include <string>

namespace mp {

struct CanvasStyle {
    glm::vec4 background{0.13f, 0.14f, 0.16f, 1.0f};
    glm::vec4 grid{0.20f, 0.21f, 0.24f, 1.0f};
    glm::vec4 control_polygon{0.45f, 0.47f, 0.52f, 1.0f};
    glm::vec4 curve{0.30f, 0.75f, 0.95f, 1.0f};
    glm::vec4 point{0.95f, 0.95f, 0.95f, 1.0f};        // interpolated points / Bezier anchors
    glm::vec4 handle_point{0.95f, 0.70f, 0.25f, 1.0f}; // Bezier handles
    glm::vec4 pending_point{0.60f, 0.60f, 0.60f, 1.0f}; // Bezier points after the last segment
    glm::vec4 selected_point{1.00f, 0.35f, 0.35f, 1.0f};
    glm::vec4 tangent{0.55f, 0.90f, 0.45f, 1.0f};       // Hermite tangent arrows and handles
    glm::vec4 trace{0.95f, 0.55f, 0.20f, 1.0f};
    glm::vec4 ball{0.98f, 0.25f, 0.45f, 1.0f};
    float ball_radius_px = 9.0f;
    float point_radius_px = 5.0f;
    float curve_width_px = 2.5f;
    float tangent_scale = 1.0f / 3.0f; // a Hermite tangent T is drawn as the arrow P -> P + T * scale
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
    bool show_ball = true;
    int selected_point = -1;
    int hovered_point = -1;
};

class CanvasRenderer {
public:
    // Precondition: load_gl() succeeded for the current context. Compiles the shaders; on failure
    // returns nullptr and sets `error` to the compile/link log with the shader's name.
    static std::unique_ptr<CanvasRenderer> create(std::string* error = nullptr);
    ~CanvasRenderer();
    CanvasRenderer(const CanvasRenderer&) = delete;
    CanvasRenderer& operator=(const CanvasRenderer&) = delete;

    // Draws into the framebuffer rectangle with lower-left corner `viewport_origin` (GL window
    // coordinates, pixels) and size view.canvas_size. Clears that rectangle to style.background.
    // Curve tessellation follows pixels (about one vertex per 2 px), not a constant.
    void draw(const CanvasFrame& frame, const ViewTransform& view, const CanvasStyle& style,
              glm::ivec2 viewport_origin = {0, 0});

private:
    CanvasRenderer() = default;
    struct Gl;
    std::unique_ptr<Gl> m_gl;
};

} // namespace mp
