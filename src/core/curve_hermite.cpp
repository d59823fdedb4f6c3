#include "curve.hpp"

#include <cassert>

namespace mp {

// Composite cubic Hermite: segment i from P_i to P_{i+1} with tangents T_i, T_{i+1} as dP/du
// (matrix M_H, section 1). Consecutive segments share the tangent, so every joint is C1.
CubicSegment hermite_segment(const CurveSpec& spec, int i) {
    assert(spec.tangents.size() == spec.points.size() && "hermite needs one tangent per point");
    assert(i >= 0 && i + 1 < static_cast<int>(spec.points.size()) && "segment index in range");
    const auto k = static_cast<std::size_t>(i);
    // Release builds: a missing tangent reads as zero rather than out of bounds.
    const auto tangent = [&](std::size_t j) {
        return j < spec.tangents.size() ? spec.tangents[j] : glm::dvec2(0.0);
    };
    return hermite_segment(spec.points[k], spec.points[k + 1], tangent(k), tangent(k + 1));
}

} // namespace mp
