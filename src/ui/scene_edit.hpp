// Typed edits: every change the editor makes to a Scene, as a value that says exactly what it
// touches. The Document applies them (undo, one step per gesture), and the SceneChange each one
// returns is what the model rebuilds from, so a drag of one point rebuilds only the segments that
// point touches and validates only the values it wrote.
//
// The curve maths behind them is core/curve_edit.hpp; these only add the bookkeeping.
#pragma once

#include "key_edits.hpp"

#include "core/curve_edit.hpp"
#include "core/expected.hpp"
#include "core/scene.hpp"

#include <glm/vec2.hpp>

#include <variant>
#include <vector>

namespace mp {

// -------------------------------------------------------------------------------------------------
// The edits

// Points first .. first + positions.size() - 1 move to `positions` (a drag under the handle rules
// of curve_edit.hpp writes a contiguous run: an anchor with its handles, a mirrored pair). The
// auto and vector handles that read them follow (core/curve_edit.hpp move_points), in the same
// change.
struct MovePoints {
    int first = 0;
    std::vector<glm::dvec2> positions;
};
// Hermite: the out (or in) tangent at `index`; the other side follows the handle type
// (set_hermite_tangent).
struct SetTangent {
    int index = 0;
    glm::dvec2 tangent{0.0};
    TangentSide side = TangentSide::out;
};
// Hermite: the point at `index` back to auto: its tangent the finite-difference default (both
// sides), recomputed from then on when a neighbour moves.
struct ResetTangent {
    int index = 0;
};
// Every Hermite point back to auto: every tangent the default (and the in tangents dropped: every
// joint C1).
struct ResetTangents {};
// The handle type of the points governing points.first .. points.last (Bezier: their anchors),
// applied at once (core/handle_type_rules.hpp set_handle_type): one undo step.
struct SetHandleTypes {
    PointRange points;
    HandleType type = HandleType::automatic;
};
struct AppendPoint {
    glm::dvec2 position{0.0};
};
// A shape-keeping insert at a curve parameter (curve_edit.hpp insert_at).
struct InsertPoint {
    CurveParam at;
};
// A point, or a Bezier anchor with its handles (curve_edit.hpp deletion_range).
struct DeletePoint {
    int index = 0;
};
// The Bezier pen: points from `first` to the end are replaced by `points`.
struct ReplaceTail {
    int first = 0;
    std::vector<glm::dvec2> points;
};
struct ClearPoints {};
// Hermite gets default tangents when it has none; the points are kept.
struct SetCurveKind {
    CurveKind kind = CurveKind::catmull_rom;
};
struct SetAlpha {
    double alpha = 0.5;
};
// A profile parameter, the duration or the arc-length options: the motion panel's edits, already
// clamped by ui/motion_edits.hpp. (The one place the editor writes MotionSpec.)
struct SetMotion {
    MotionSpec motion;
};
// The whole curve at once (File > Import SVG path); refused when the scene would not validate
// with it, e.g. a key pinned to a point the new curve does not have.
struct SetCurve {
    CurveSpec curve;
};

// The moving object (shape, sprite, angle offset, corner frames) and the reference image (none,
// or its file, opacity and placement): what is drawn, not how the ball moves.
struct SetObject {
    MovingObject object;
};
struct SetReferenceImage {
    std::optional<ReferenceImageSpec> image;
};

using SceneEdit =
    std::variant<MovePoints, SetTangent, ResetTangent, ResetTangents, SetHandleTypes, AppendPoint,
                 InsertPoint, DeletePoint, ReplaceTail, ClearPoints, SetCurveKind, SetAlpha,
                 SetMotion, SetCurve, AddKey, RetimeKey, MoveKeyPlace, SetKeySmooth, DeleteKey,
                 SetSpan, SetObject, SetReferenceImage>;

// -------------------------------------------------------------------------------------------------
// What an edit changed

struct SceneChange {
    // Points (and their tangents) whose values changed while the point count stayed the same;
    // empty when none. Only the segments they touch need rebuilding.
    PointRange points;
    bool curve = false;  // anything else about the curve changed: rebuild it whole
    bool motion = false; // the MotionSpec changed
    // With `motion`: when only one key (time, place, smooth) or only one span's profile changed,
    // its index (the model then re-solves its neighbours only, Motion::update_key/update_span);
    // -1 when more or anything else of the motion changed (the timing is rebuilt).
    int key = -1;
    int span = -1;
    bool look = false; // the object or the reference image changed: nothing to rebuild
    bool any() const { return curve || motion || look || !points.empty(); }
    // The union of two changes (point runs merge into the run that covers both).
    void merge(const SceneChange& other);
    static SceneChange everything() { return {{}, true, true}; }
    bool operator==(const SceneChange&) const = default;
};

// The segments a point run touches (segments_touched_by_point at both ends, and all between).
SegmentRange segments_touched_by_points(const CurveSpec& spec, PointRange points);

// Applies `edit` to `scene`. Checks only what the edit writes (a moved coordinate must be finite
// and within max_edit_coordinate; indices must exist; a Bezier handle cannot be deleted alone):
// an Error naming the field ("/curve/points/3/0") and nothing changed when refused.
// Cost: MovePoints / SetTangent / ResetTangent / SetHandleTypes O(points written); the rest
// O(points).
Expected<SceneChange> apply_edit(Scene& scene, const SceneEdit& edit);

// Edited coordinates are kept within this, far inside max_coordinate, whatever the zoom.
inline constexpr double max_edit_coordinate = 1e9;

} // namespace mp
