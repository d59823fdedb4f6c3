// Curve editing maths: the rules every kind of curve follows when points are added, inserted,
// removed or dragged. Pure functions over a CurveSpec (no document, no UI), so they are tested on
// their own (tests/core/curve_edit_test.cpp) and the editor's typed edits (src/ui/scene_edit.hpp)
// are thin wrappers around them.
#pragma once

#include "curve.hpp"
#include "curve_spec.hpp"
#include "handle_type_rules.hpp"

#include <glm/vec2.hpp>

#include <array>
#include <optional>
#include <vector>

namespace mp {

// -------------------------------------------------------------------------------------------------
// Roles and defaults

// Role of a control point in a composite Bezier (3k + 1 points: anchor, out handle, in handle,
// anchor, ...). Precondition: index >= 0.
enum class BezierRole { anchor, handle_out, handle_in };
BezierRole bezier_role(int index);

// Tangents for a Hermite curve that has none (dP/du per point): Catmull-Rom-like finite
// differences, (P[i+1] - P[i-1]) / 2 inside, one-sided chords at the ends, zero for a lone point.
std::vector<glm::dvec2> default_hermite_tangents(const std::vector<glm::dvec2>& points);

// Tangents are kept one per point when the curve is Hermite, or when it has some (kept from an
// earlier Hermite life, so switching back finds them). A curve that never had tangents gets none,
// so switching to Hermite later makes the finite-difference defaults.
bool tangents_in_step(const CurveSpec& spec);

// -------------------------------------------------------------------------------------------------
// Structural edits (the point count changes). Each keeps `tangents` and `tangents_in` one per
// point when they were. Cost: O(points) (a vector insert or erase).

// Appends a point. Hermite: the new point is auto (handle_type_rules.hpp): its tangent is the
// chord from its neighbour, and the neighbour, when auto too, is recomputed from its new
// neighbours, so three clicks give the smooth curve (the middle tangent (P2 - P0) / 2) instead of
// a straight first segment; a neighbour of another type keeps its tangent (an old file's points
// keep their shape), except a zero one (a lone first point), which gets the same chord. Types are
// stored from here on. Other kinds: a stored type list grows by a free entry. Returns the new
// point's index.
int append_point(CurveSpec& spec, glm::dvec2 position);

// Inserts a point on segment `at.segment` at local parameter `at.u` (clamped to [0, 1]).
// Precondition: 0 <= at.segment < segment_count(spec).
//   linear:      the point at u; the shape is unchanged.
//   bezier:      de Casteljau split at u; the shape is unchanged and the new anchor is C1 with
//                mirrored-in-direction handles (the segment becomes two).
//   hermite:     the exact split: the left part keeps P_i, gets out tangent u T_i and arrives at
//                P(u) with u P'(u); the right part leaves with (1 - u) P'(u) and arrives with
//                (1 - u) T_{i+1}. Both halves trace the old segment (a reparameterization), so
//                the shape is unchanged; the in and out tangents at P_i, P(u) and P_{i+1} now
//                differ in length, which is what `tangents_in` stores (it is created here).
//   catmull-rom: the point at u; the spline through the new point set differs slightly (no
//                interpolating spline can keep its shape under an insert).
// Handle types (when stored): the new point, and the ends of the split segment when they were
// auto or vector, become aligned (vector: free), because the split scales their handles by u and
// 1 - u and recomputing them would change the shape.
// Returns the index of the new point (Bezier: the new anchor).
int insert_at(CurveSpec& spec, CurveParam at);

// The points a delete of point `index` removes (inclusive range), or nullopt when refused:
// Bezier: an anchor goes with the handles that belong to it so every later point keeps its role
// (the first anchor takes the next in handle along, the last one the previous out handle); a
// handle alone only when it is the last point. Other kinds: just the point.
// Precondition: 0 <= index < points.size().
std::optional<PointRange> deletion_range(const CurveSpec& spec, int index);
// Removes points first..last (and their tangents and types); the auto and vector points beside
// the gap are recomputed from their new neighbours. Precondition: the range is inside the points.
void erase_points(CurveSpec& spec, PointRange range);

// -------------------------------------------------------------------------------------------------
// Handle rules for drags (the point count stays the same)

// What a drag needs to remember at the press: points index-1 .. index+1 as they were (zero where
// missing) and, for a Bezier handle, its anchor's handle type then (handle_type_rules.hpp; a file
// without stored types infers mirrored when the other handle is the mirror image within 1e-9).
struct DragBase {
    int index = -1;
    std::array<glm::dvec2, 3> around{};
    HandleType type = HandleType::free;
};
DragBase drag_base(const CurveSpec& spec, int index);

// The contiguous run of points a drag of `base.index` to `target` writes, under the rules:
// a Bezier anchor carries its handles by the same offset (unless `alone`); a handle moves the
// other handle of its anchor as the anchor's type says (partner_handle: mirrored mirrors it,
// aligned and auto keep it opposite) unless `alone`; anything else moves alone. The auto and
// vector handles that depend on the moved points follow in move_points.
struct PointsWrite {
    int first = 0;
    std::vector<glm::dvec2> positions; // points first .. first + size - 1
};
PointsWrite drag_point(const CurveSpec& spec, const DragBase& base, glm::dvec2 target, bool alone);

// Writes points first .. first + positions.size() - 1 (a drag's PointsWrite, a typed value): a
// Bezier handle that moves while its anchor stays stops being computed (stop_computing: auto ->
// aligned, vector -> free), and the auto and vector points that read the moved points are
// recomputed (recompute_handles_near). Returns every point written. Precondition: the run is
// inside the points. O(run).
PointRange move_points(CurveSpec& spec, int first, const std::vector<glm::dvec2>& positions);

// Which of a Hermite point's two tangents: the one leaving it (`tangents`) or arriving (the in
// tangent, `tangents_in`).
enum class TangentSide { out, in };

// Sets the Hermite tangent at point `index` as a drag of its arrow (out) or of its in handle does:
// that side becomes `tangent`, and the other side follows the point's handle type: mirrored: the
// same; aligned (and auto, which becomes aligned, as in Blender): the same direction, keeping its
// length ratio to the side set, so a joint made by an exact insert stays smooth (G1); free (and
// vector, which becomes free): unchanged (tangents_in is stored). Precondition:
// tangents_in_step(spec), 0 <= index < points.size().
void set_hermite_tangent(CurveSpec& spec, int index, glm::dvec2 tangent,
                         TangentSide side = TangentSide::out);

// True when point `index`'s in tangent is its own handle on the canvas: a Hermite point of type
// free, aligned or vector, whose in tangent may differ from the out one in direction or length.
// Mirrored and auto points show one arrow: their in tangent is the out tangent.
bool hermite_in_handle_shown(const CurveSpec& spec, int index);

// The Bezier pen: on a curve of `base_count` points ending in `last` (as they were before the
// gesture), places the next anchor `anchor` with its out handle `handle` and the in handle
// mirrored (2 anchor - handle), so the joint is C1 whatever the pointer does; an anchor missing
// its out handle gets one a third of the way to the new anchor. Returns the points from index
// base_count - 1 (0 when base_count == 0) to the end, which replace that tail. O(1).
std::vector<glm::dvec2> bezier_pen_tail(int base_count, glm::dvec2 last, glm::dvec2 anchor,
                                        glm::dvec2 handle);

} // namespace mp
