// The curve panel's joint readout: which joints are only C0 or G1, named by the point they sit
// at, so a speed jump at a joint is never silent. At such a joint dP/du changes length (G1) or
// direction too (C0): whatever moves by the curve parameter jumps in speed there, and the
// exact arc-length motion turns (C0) or keeps its profile speed only because it re-times by
// distance. Pure text from the joints DerivedData already keeps in step while dragging.
#pragma once

#include "core/curve.hpp"
#include "core/curve_spec.hpp"

#include <span>
#include <string>

namespace mp {

// The control point joint `joint` sits at: point joint + 1, or anchor 3 (joint + 1) for Bezier.
int joint_point(const CurveSpec& spec, int joint);

// "Corners (C0) at point 5; Only G1 at point 2, point 3" naming at most `listed` joints ("... and
// 3 more"); "" when every joint is C1 or better. O(joints).
std::string speed_jump_readout(const CurveSpec& spec, std::span<const Continuity> joints,
                               int listed = 6);

} // namespace mp
