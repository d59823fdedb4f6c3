// How a control point is drawn and hit: the renderer and the canvas tools must agree on it.
#pragma once

#include <core/curve_spec.hpp>

namespace mp {

// Linear, Catmull-Rom and Hermite points are all `point`; Bezier points are anchors (on the curve,
// index 3k), handles (3k + 1, 3k + 2) or pending (after the last complete segment, or every point
// while there are fewer than 4). i out of range: point.
enum class PointRole { point, anchor, handle, pending };
PointRole point_role(const CurveSpec& spec, int i);

} // namespace mp
