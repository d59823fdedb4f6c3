// What each handle type (core/handle_type.hpp) does to a curve: the type a point has (stored, or
// inferred from its geometry for files written before types existed), the handles an auto or
// vector point gets from its neighbours, and what setting a type does. Pure functions over a
// CurveSpec, used by the structural and drag edits (core/curve_edit.hpp) and the editor's
// SetHandleTypes edit; tested in tests/core/handle_type_test.cpp.
//
// Bezier: the type belongs to an anchor (index 3k) and governs its in handle (3k - 1) and out
// handle (3k + 1). Hermite: the type belongs to the point and governs its in and out tangents
// (CurveSpec::tangents_in, tangents). Linear and Catmull-Rom points have no handles: every
// function here leaves them alone.
//
// The formulas, with A_k the anchors (Bezier) or points (Hermite) and h = 1/3 the Bezier handle
// length of a tangent (a Bezier handle is P + T/3 for the Hermite tangent T = dP/du):
//   auto:    T_k = (A_{k+1} - A_{k-1}) / 2 inside, the chord to the neighbour at an end
//            (A_1 - A_0, A_n - A_{n-1}); in = out = T_k, so every auto joint is C1 and a run of
//            auto points is the uniform Catmull-Rom spline through them.
//   vector:  out = A_{k+1} - A_k, in = A_k - A_{k-1}: each side points at its neighbour.
//   mirrored: in = out.   aligned: in = out direction, in keeps its own length.   free: nothing.
#pragma once

#include "curve_spec.hpp"
#include "handle_type.hpp"

#include <glm/vec2.hpp>

#include <optional>
#include <vector>

namespace mp {

// True when the curve stores one type per point (else every point has its inferred type).
bool handle_types_stored(const CurveSpec& spec);

// The point whose type governs control point `index`: itself, or for a Bezier handle its anchor
// (out handle 3k + 1 -> 3k, in handle 3k - 1 -> 3k; may be past the end for a pending in
// handle). -1 for an index outside the points.
int handle_type_owner(const CurveSpec& spec, int index);

// The type point `index`'s geometry shows (Bezier: its anchor's handles; Hermite: its tangents):
// mirrored when the two sides are equal (Hermite without tangents_in: always), aligned when
// they are collinear and opposite (Bezier) or point the same way (Hermite in and out tangents),
// free otherwise and for a side that is missing. Never auto or vector: those recompute the
// geometry, and a file's stored geometry must keep its exact shape.
HandleType inferred_handle_type(const CurveSpec& spec, int index);

// The type of point `index`: stored, or inferred. Free for kinds without handles.
HandleType handle_type(const CurveSpec& spec, int index);

// True when every stored type equals the inferred one (the scene writer then omits the field:
// reading it back infers the same types).
bool handle_types_are_inferred(const CurveSpec& spec);

// Stores one type per point (each point's current type). O(points) once, O(1) after.
void store_handle_types(CurveSpec& spec);

// The auto tangent at point `i` of `points` (dP/du, see the header comment); zero for a lone point.
glm::dvec2 auto_tangent(const std::vector<glm::dvec2>& points, int i);

// Recomputes the handles (Bezier) or tangents (Hermite) of the point that governs `index` when
// its type is auto or vector; any other type is left alone. Returns the control points written.
// A Hermite vector point gets explicit in tangents (they differ from the out ones).
PointRange apply_handle_type(CurveSpec& spec, int index);

// Recomputes the auto and vector points whose handles read the points in `changed` (Hermite: the
// points and their neighbours; Bezier: the anchors from one before to one after). Returns the
// points written. Cost: O(changed + 2).
PointRange recompute_handles_near(CurveSpec& spec, PointRange changed);

// A computed point whose handles were put somewhere by hand stops being computed, as in Blender:
// auto becomes aligned, vector free (the point governing `index`; other types are kept).
void stop_computing(CurveSpec& spec, int index);

// Sets the type of every point governing a point of `points` to `type` and applies it:
//   auto, vector: recomputed from the neighbours;
//   mirrored:     the in side becomes the out side (Bezier: the in handle the mirror image of the
//                 out handle);
//   aligned:      the in side turns to the out side's direction, keeping its length;
//   free:         no geometry changes.
// Stores types first. Returns the control points written (empty when only the type changed).
PointRange set_handle_type(CurveSpec& spec, PointRange points, HandleType type);

// A Bezier handle at `index` moved to `target` (its anchor `anchor` stays): where the other handle
// of that anchor goes under `type`: mirrored: the mirror image; aligned and auto: opposite the
// new handle, keeping its own length; free and vector: nowhere (nullopt: it stays).
// `other` is the other handle's current position.
std::optional<glm::dvec2> partner_handle(HandleType type, glm::dvec2 anchor, glm::dvec2 target,
                                         glm::dvec2 other);

} // namespace mp
