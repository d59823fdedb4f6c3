// Curve editing maths: the rules every kind of curve follows when points are added, inserted,
// removed or dragged. Pure functions over a CurveSpec (no document, no UI), so they are tested on
// their own (tests/core/curve_edit_test.cpp) and the editor's typed edits (src/ui/scene_edit.hpp)
// are thin wrappers around them.
#pragma once

#include "curve.hpp"
#include "curve_spec.hpp"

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

// Appends a point. Hermite: the new end point's tangent is the chord from its neighbour, and a
// neighbour with a zero tangent (the lone first point) gets the same chord, so the first segment
// is not a line with zero end speeds. Returns the new point's index.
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
// Returns the index of the new point (Bezier: the new anchor).
int insert_at(CurveSpec& spec, CurveParam at);

// The points a delete of point `index` removes (inclusive range), or nullopt when refused:
// Bezier: an anchor goes with the handles that belong to it so every later point keeps its role
// (the first anchor takes the next in handle along, the last one the previous out handle); a
// handle alone only when it is the last point. Other kinds: just the point.
// Precondition: 0 <= index < points.size().
struct PointRange {
    int first = 0;
    int last = -1;
    bool empty() const { return first > last; }
    bool operator==(const PointRange&) const = default;
};
std::optional<PointRange> deletion_range(const CurveSpec& spec, int index);
// Removes points first..last (and their tangents). Precondition: the range is inside the points.
void erase_points(CurveSpec& spec, PointRange range);

// -------------------------------------------------------------------------------------------------
// Handle rules for drags (the point count stays the same)

// What a drag needs to remember at the press: points index-1 .. index+1 as they were (zero where
// missing) and whether a Bezier handle's joint was mirrored then (the other handle of its anchor
// is the mirror image within 1e-9 of the handle's length), so it is kept mirrored.
struct DragBase {
    int index = -1;
    std::array<glm::dvec2, 3> around{};
    bool mirrored = false;
};
DragBase drag_base(const CurveSpec& spec, int index);

// The contiguous run of points a drag of `base.index` to `target` writes, under the rules:
// a Bezier anchor carries its handles by the same offset (unless `alone`); a handle of a mirrored
// joint moves the other handle to its mirror image (unless `alone`); anything else moves alone.
struct PointsWrite {
    int first = 0;
    std::vector<glm::dvec2> positions; // points first .. first + size - 1
};
PointsWrite drag_point(const CurveSpec& spec, const DragBase& base, glm::dvec2 target, bool alone);

// Sets the Hermite tangent at point `index` as a drag of its arrow does: the out tangent becomes
// `tangent`; a separate in tangent (tangents_in) keeps its length ratio to the out tangent so a
// joint made by an exact insert stays smooth (G1) while its arrow is dragged. Precondition:
// tangents_in_step(spec), 0 <= index < points.size().
void set_hermite_tangent(CurveSpec& spec, int index, glm::dvec2 tangent);

// The Bezier pen: on a curve of `base_count` points ending in `last` (as they were before the
// gesture), places the next anchor `anchor` with its out handle `handle` and the in handle
// mirrored (2 anchor - handle), so the joint is C1 whatever the pointer does; an anchor missing
// its out handle gets one a third of the way to the new anchor. Returns the points from index
// base_count - 1 (0 when base_count == 0) to the end, which replace that tail. O(1).
std::vector<glm::dvec2> bezier_pen_tail(int base_count, glm::dvec2 last, glm::dvec2 anchor,
                                        glm::dvec2 handle);

} // namespace mp
