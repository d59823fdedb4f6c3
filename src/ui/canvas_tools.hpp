// The drawing-board tools: place, drag, insert and delete points, draw Hermite tangents, and the
// Bezier pen. Pure logic over a Document, a ViewTransform and one frame of CanvasInput, so tests
// drive it without a window; the editor fills CanvasInput from ImGui.
//
// Gestures (left button unless said otherwise):
//   click empty canvas           append a point at the end (a drag before release positions it)
//   click the curve              insert a point there, keeping the shape (Bezier: de Casteljau
//                                split; Hermite: the exact split with in/out tangents)
//   Ctrl+click                   always append, even over the curve
//   drag a point                 move it (Bezier anchors carry their handles; a handle moves
//                                its partner as the anchor's handle type says: mirrored, aligned)
//   Alt+drag                     break the pair: the point (Bezier: its anchor) becomes free,
//                                then the drag moves the one thing grabbed (anchor, handle, or
//                                Hermite out tangent) alone
//   V (editor, handle_type_menu) the selected point's handle type: free, aligned, mirrored,
//                                auto, vector (set_selected_handle_type, one undo step)
//   Hermite: drag from a point   draw its tangent; drag the arrow's handle to change it again;
//                                Shift+drag moves the point instead; a free, aligned or vector
//                                point's in handle (P - T_in / 3) sets its in tangent
//   Bezier: click-drag on empty  place an anchor and pull out its two mirrored handles (C1 joint);
//                                a plain click places the next control point (a corner anchor when
//                                it is an anchor's turn)
//   right-click a point, Delete  remove it (Bezier: an anchor with its handles)
//   right-click a tangent's tip  reset that Hermite tangent to the finite-difference default
//   middle drag, Space+drag      pan;  wheel: zoom at the cursor;  Escape: cancel the gesture
// Every gesture that changes the scene is one undo step: the gesture's state (one struct per
// gesture, held in a std::variant) owns the Document::EditScope its typed edits go through.
// Escape cancels the scope (the scene is as before the press) and restores the selection the
// press replaced, so nothing points at a point the cancel removed.
#pragma once

#include "document.hpp"
#include "status_bar.hpp"

#include "core/curve.hpp"
#include "view/view_transform.hpp"

#include <glm/vec2.hpp>

#include <optional>
#include <string>
#include <variant>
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
    TangentSide side = TangentSide::out; // tangent handle: the arrow's tip, or the in handle
};

// The status bar's standing advice for the next step with this curve, e.g.
// "Bezier: 2 more points complete the next segment".
std::string next_step_advice(const CurveSpec& spec);

// Removes point `index` the way each kind needs (DeletePoint: a Bezier anchor with its handles; a
// handle only when it is the last point). Returns what happened, or a warning when refused.
StatusMessage delete_point(Document& doc, int index);

// True when the curve's points have handle types to set (Bezier or Hermite, with points).
bool has_handle_types(const CurveSpec& spec);

// Why point `index` has no handle type to choose (not a Bezier or Hermite curve, no such point),
// as a warning for the status bar; nothing when it has one (its anchor may still be missing).
std::optional<StatusMessage> handle_type_refusal(const CurveSpec& spec, int index);

// Sets the handle type of the point governing point `index` (Bezier: its anchor) as one undo step
// (SetHandleTypes). Returns what happened, or a warning naming why nothing did.
StatusMessage set_point_handle_type(Document& doc, int index, HandleType type);

// Sizes of the hit targets in logical pixels (multiplied by CanvasInput::pixel_scale).
inline constexpr double point_hit_radius = 9.0;
inline constexpr double curve_hit_radius = 6.0;
inline constexpr double drag_threshold = 4.0;

// The gestures, one struct each with only the fields it needs.
namespace gesture {
struct Idle {};
// Pressed on a point, not yet past the drag threshold: a click selects, a drag moves the point
// (or, on a Hermite point without Shift, draws its tangent).
struct PressOnPoint {
    int index = -1;
    glm::dvec2 press_px{0.0};
    glm::dvec2 grab_offset{0.0}; // scene: grabbed thing minus pointer, so it does not jump
    bool hermite_pull = false;
    int selected_before = -1;
    Document::EditScope edit;
};
// Moving a point (and, by the handle rules, its handles); also a point just added or inserted.
struct MovePoint {
    int index = -1;
    DragBase base;
    glm::dvec2 press_px{0.0};
    glm::dvec2 last_px{0.0};
    glm::dvec2 grab_offset{0.0};
    std::string done_text; // what the gesture says when it ends with a change
    bool report_position = false;
    int selected_before = -1;
    Document::EditScope edit;
};
// Drawing or dragging a Hermite tangent's arrow.
struct MoveTangent {
    int index = -1;
    glm::dvec2 grab_offset{0.0};
    std::string done_text;
    int selected_before = -1;
    Document::EditScope edit;
    TangentSide side = TangentSide::out; // the in handle: P - T_in * tangent_scale
};
// Bezier pen: a click places the next control point, a drag turns it into a smooth anchor.
struct BezierPen {
    int base_count = 0;   // points before the press
    glm::dvec2 last{0.0}; // the last of them as it was
    glm::dvec2 anchor{0.0};
    glm::dvec2 press_px{0.0};
    bool moved = false;
    int selected_before = -1;
    Document::EditScope edit;
};
struct Pan {
    bool with_middle = false;
    glm::dvec2 last_px{0.0};
};
} // namespace gesture
using Gesture = std::variant<gesture::Idle, gesture::PressOnPoint, gesture::MovePoint,
                             gesture::MoveTangent, gesture::BezierPen, gesture::Pan>;

class CanvasTools {
public:
    // `tangent_scale`: a Hermite tangent T is drawn as the arrow P -> P + T * tangent_scale (the
    // renderer's CanvasStyle::tangent_scale); its handle sits at the arrow's tip. A point whose in
    // tangent is its own (hermite_in_handle_shown) has a second handle at P - T_in * tangent_scale.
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

    // The V menu: the selected point's handle type; nullopt (nothing done) during a gesture.
    std::optional<StatusMessage> set_selected_handle_type(Document& doc, HandleType type);

    // Edit > Delete point: removes the selected point.
    std::optional<StatusMessage> delete_selected(Document& doc);

    // Call when the document was replaced or changed outside the tools (undo, open): ends any
    // gesture without touching the document and drops a selection that no longer exists.
    void on_document_changed(const Document& doc);

    int selected_point() const { return m_selected; }
    void select(int index) { m_selected = index; }
    const CanvasHit& hovered() const { return m_hover; }
    int hovered_point() const;
    bool dragging() const { return !std::holds_alternative<gesture::Idle>(m_gesture); }
    const Gesture& gesture() const { return m_gesture; }
    // The point whose Hermite tangent is being drawn or dragged, -1 otherwise, and which side.
    int active_tangent() const;
    TangentSide active_tangent_side() const;
    // True once the current Space press has been used to pan (so its release is not play/pause).
    bool space_panned() const { return m_space_panned; }

    // Hit test at `mouse` (canvas pixels): nearest point or tangent handle within the point
    // radius, else (with `curve`) the nearest curve point within the curve radius.
    CanvasHit hit_test(const Scene& scene, const ViewTransform& view, glm::dvec2 mouse,
                       double pixel_scale, const Curve* curve) const;

private:
    void press(Document& doc, const ViewTransform& view, const CanvasInput& in, const Curve* curve,
               Result& result);
    void drag(Document& doc, ViewTransform& view, const CanvasInput& in);
    void release(Document& doc, Result& result);
    void cancel();

    double m_tangent_scale;
    Gesture m_gesture;
    double m_step = 1e-2; // decimal rounding of positions this gesture places (see tidy())
    bool m_space_panned = false;
    int m_selected = -1;
    CanvasHit m_hover;
};

} // namespace mp
