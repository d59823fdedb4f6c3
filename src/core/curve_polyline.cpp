#include "curve.hpp"

#include <cassert>

namespace mp {

// The paper's linear interpolation (fig. 1a): segment i is the chord from P_i to P_{i+1}.
CubicSegment polyline_segment(const CurveSpec& spec, int i) {
    assert(i >= 0 && i + 1 < static_cast<int>(spec.points.size()) && "segment index in range");
    const auto k = static_cast<std::size_t>(i);
    return line_segment(spec.points[k], spec.points[k + 1]);
}

} // namespace mp
