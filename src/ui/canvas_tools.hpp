// The drawing-board tools: place, drag, insert and delete points, draw Hermite tangents, and the
// Bezier pen. Pure logic over a Document, a ViewTransform and one frame of CanvasInput, so tests
// drive it without a window; the editor fills CanvasInput from ImGui.
//
// Gestures (left button unless said otherwise):
//   click empty canvas           append a point at the end (a drag before release positions it)
//   click the curve              insert a point there (Bezier: exact de Casteljau split)
//   Ctrl+click                   always append, even over the curve
//   drag a point                 move it (Bezier anchors carry their handles; Alt: the anchor
//   alone;
//                                a handle of a mirrored joint keeps the other handle mirrored)
//   Hermite: drag from a point   draw its tangent; drag the arrow's handle to change it again;
//                                Shift+drag moves the point instead
//   Bezier: click-drag on empty  place an anchor and pull out its two mirrored handles (C1 joint);
//                                a plain click places the next control point (a corner anchor when
//                                it is an anchor's turn)
//   right-click a point, Delete  remove it (Bezier: an anchor with its handles)
//   right-click a tangent's tip  reset that Hermite tangent to the finite-difference default
//   middle drag, Space+drag      pan;  wheel: zoom at the cursor;  Escape: cancel the gesture
// Every gesture that changes the scene is one undo step.
#pragma once

#include "document.hpp"
#include "status_bar.hpp"

#include "core/curve.hpp"
#include "view/view_transform.hpp"

#include <glm/vec2.hpp>

#include <optional>
#include <string>
#include <vector>

namespace mp {

// One frame of input over the canvas. Positions are canvas pixels (framebuffer pixels, origin at
// the canvas's top-left corner, y down), the space ViewTransform maps to.
struct CanvasInput {
    glm::dvec2 mouse{0.0};
    bool hovered = false; // the pointer is over the canvas and no widget or popup has it
    bool left_pressed = false;
    bool left_down = false;
    bool left_released = false;
    bool right_pressed = false;
    bool middle_pressed = false;
    bool middle_down = false;
    double wheel = 0.0; // notches this frame, positive zooms in
    bool space_down = false;
    bool shift = false;
    bool ctrl = false;
    bool alt = false;
    bool delete_pressed = false;
    bool escape_pressed = false;
    // Framebuffer pixels per logical pixel (2 on a HiDPI screen): hit radii and the drag threshold
    // are given in logical pixels and scaled by this, so they feel the same on every screen.
    double pixel_scale = 1.0;
};

// What is under the pointer.
struct CanvasHit {
    enum class Kind { none, point, tangent_handle, curve };
    Kind kind = Kind::none;
    int index = -1;           // point / tangent handle: the point; curve: the segment
    double u = 0.0;           // curve: local parameter of the closest curve point
    glm::dvec2 position{0.0}; // scene position of what was hit (curve: the closest curve point)
};

// Role of a control point in a composite Bezier (3k + 1 points: anchor, out handle, in handle,
// anchor, ...).
enum class BezierRole { anchor, handle_out, handle_in };
BezierRole bezier_role(int index);

// Tangents for a Hermite curve that has none (dP/du per point): Catmull-Rom-like finite
// differences, (P[i+1] - P[i-1]) / 2 inside, one-sided chords at the ends, zero for a lone point.
std::vector<glm::dvec2> default_hermite_tangents(const std::vector<glm::dvec2>& points);

// The status bar's standing advice for the next step with this curve, e.g.
// "Bezier: 2 more points complete the next segment".
std::string next_step_advice(const CurveSpec& spec);

// Removes point `index` the way each kind needs (Bezier: an anchor and its handles; a handle only
// when it is the last point). Returns what happened, or an Error-like warning when refused.
// Precondition: 0 <= index < points.size().
StatusMessage delete_point(Document& doc, int index);

// Sizes of the hit targets in logical pixels (multiplied by CanvasInput::pixel_scale).
inline constexpr double point_hit_radius = 9.0;
inline constexpr double curve_hit_radius = 6.0;
inline constexpr double drag_threshold = 4.0;
// Edited coordinates are kept within this, far inside max_coordinate, whatever the zoom.
inline constexpr double max_edit_coordinate = 1e9;

class CanvasTools {
public:
    // `tangent_scale`: a Hermite tangent T is drawn as the arrow P -> P + T * tangent_scale (the
    // renderer's CanvasStyle::tangent_scale); its handle sits at the arrow's tip.
    explicit CanvasTools(double tangent_scale = 1.0 / 3.0) : m_tangent_scale(tangent_scale) {}

    struct Result {
        std::optional<StatusMessage> message;
        bool edit_committed = false; // a gesture ended and changed the scene
        bool view_changed = false;   // pan or zoom
    };

    // Handles one frame. `curve` is the curve built from the document's scene (for inserting on
    // it); nullptr or a curve whose segment count disagrees with the scene disables insertion.
    // Cost: O(points) for hovering; a press over the curve adds O(segments) sampling.
    Result update(Document& doc, ViewTransform& view, const CanvasInput& in, const Curve* curve);

    // Edit > Delete point: removes the selected point.
    std::optional<StatusMessage> delete_selected(Document& doc);

    // Call when the document was replaced or changed outside the tools (undo, open): ends any
    // gesture without touching the document and drops a selection that no longer exists.
    void on_document_changed(const Document& doc);

    int selected_point() const { return m_selected; }
    void select(int index) { m_selected = index; }
    const CanvasHit& hovered() const { return m_hover; }
    int hovered_point() const;
    bool dragging() const { return m_drag != Drag::none; }
    // The point whose Hermite tangent is being drawn or dragged, -1 otherwise.
    int active_tangent() const { return m_drag == Drag::move_tangent ? m_index : -1; }
    // True once the current Space press has been used to pan (so its release is not play/pause).
    bool space_panned() const { return m_space_panned; }

    // Hit test at `mouse` (canvas pixels): nearest point or tangent handle within the point
    // radius, else (with `curve`) the nearest curve point within the curve radius.
    CanvasHit hit_test(const Scene& scene, const ViewTransform& view, glm::dvec2 mouse,
                       double pixel_scale, const Curve* curve) const;

private:
    enum class Drag { none, press_on_point, move_point, move_tangent, bezier_pen, pan };

    void press(Document& doc, const ViewTransform& view, const CanvasInput& in, const Curve* curve,
               Result& result);
    void drag(Document& doc, ViewTransform& view, const CanvasInput& in);
    void release(Document& doc, Result& result);
    void move_point_to(Document& doc, glm::dvec2 target, bool alt);
    void set_tangent_towards(Document& doc, glm::dvec2 tip);

    double m_tangent_scale;
    Drag m_drag = Drag::none;
    int m_index = -1;
    glm::dvec2 m_press_px{0.0};
    glm::dvec2 m_last_px{0.0};
    glm::dvec2 m_grab_offset{0.0}; // scene: grabbed thing minus pointer, so it does not jump
    bool m_moved = false;
    double m_step = 1e-2; // decimal rounding of positions this gesture places (see tidy())
    bool m_pan_with_middle = false;
    bool m_space_panned = false;
    bool m_hermite_pull = false; // press on a Hermite point draws its tangent (no Shift)
    std::string m_done_text;     // what the gesture says when it ends with a change

    // Bezier: positions at the press (anchor drags carry handles; pen re-applies from the base).
    std::vector<glm::dvec2> m_base_points;
    bool m_mirrored = false;

    int m_selected = -1;
    CanvasHit m_hover;
};

} // namespace mp
