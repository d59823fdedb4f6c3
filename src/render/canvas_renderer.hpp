// Draws a scene and its playback state into the current GL 3.3 core context: grid, control
// polygon, the curve, control points, tangent handles, the trace and the ball.
// GL state it changes (program, VAO, array buffer, blend enable/function/equation, viewport,
// scissor enable/box, depth/stencil/cull enables, polygon mode, clear colour) is restored
// afterwards so ImGui's renderer can run after it in the same frame. All drawing goes through
// Painter (painter.hpp) and the shaders of shaders/, the same in the editor and headless.
#pragma once

#include "object_drawing.hpp"
#include "onion_skin.hpp"
#include "reference_layer.hpp"
#include "spacing_overlay.hpp"

#include <view/canvas_style.hpp>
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
    // Which handle of that point: its arrow's tip (false) or its in handle (true), drawn at
    // P - T_in * tangent_scale where hermite_in_handle_shown (core/curve_edit.hpp).
    bool selected_tangent_in = false;
    bool hovered_tangent_in = false;
    // Optional: the spacing display (frame dots; replaces the trace's equal-time ticks) and the
    // onion skin's ghosts (under the ball), both computed by the caller (spacing_overlay.hpp,
    // onion_skin.hpp).
    const SpacingOverlay* spacing = nullptr;
    const OnionSkin* onion = nullptr;
    // Optional: the reference image under the path, and the moving object as an arrow or a
    // sprite turned to its heading (without it, or with the ball shape, the ball is drawn).
    const ReferenceLayer* reference = nullptr;
    const ObjectDrawing* object = nullptr;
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
