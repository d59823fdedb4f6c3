#include "curve.hpp"

#include <cassert>

namespace mp {

// Composite cubic Bezier: segment j uses points 3j .. 3j + 3 (matrix M_B, section 1).
CubicSegment bezier_segment(const CurveSpec& spec, int j) {
    assert(j >= 0 && 3 * j + 3 < static_cast<int>(spec.points.size()) && "segment index in range");
    const auto k = static_cast<std::size_t>(3 * j);
    const auto& p = spec.points;
    return bezier_segment(p[k], p[k + 1], p[k + 2], p[k + 3]);
}

} // namespace mp
